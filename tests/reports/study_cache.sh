#!/bin/sh
# The studies of `rotochute report paper` (WORK/studies/NAME/results.csv) are
# reused exactly while their key (study.key: the engine version, the study
# file's bytes, its base scene's resolved parameters and hull, the files the
# report reads) matches, and remade again, with the reason on stderr, when any
# of them changed: the study file, its base scene, the hull, the engine
# version (faked in the key), a key of an older format, a results file
# written over. A small C3
# study (8 cases) stands for the papers'; the other studies and the shaping
# scenes are absent (notes in the report).
# usage: study_cache.sh ROTOCHUTE SOURCE_DIR WORK_DIR
set -eu
bin=$1 src=$2 work=$3 here=$(cd "$(dirname "$0")" && pwd)
name=study_cache
. "$here/cache_common.sh"
mkdir -p data/scenes/studies
for s in system1 system2 jgcd_validation hop_sequence; do
    cp "$src/scenes/$s.yaml" data/scenes/
done
cp -R "$src/scenes/params" data/scenes/
cp data/scenes/system2.yaml system2.orig
# the C3 study of the papers on a 2 x 2 x 2 grid
sed -e 's/^  vehicle.mass_scale: .*/  vehicle.mass_scale: [0.8, 1.0]/' \
    -e 's/^  vehicle.im_offset_cm: .*/  vehicle.im_offset_cm: [2, 4]/' \
    -e 's/^  rotor.speed_rpm: .*/  rotor.speed_rpm: [3000, 3500]/' \
    "$src/scenes/studies/c3_mass.yaml" >study.orig
grep -q '^  rotor.speed_rpm: \[3000, 3500\]$' study.orig || fail "the test's C3 study was not made"
cp study.orig data/scenes/studies/c3_mass.yaml
unset ROTOCHUTE_ASSETS
report() { rep -- paper --no-render --jobs 2; }
res=w/studies/c3_mass/results.csv
file=$res key=w/studies/c3_mass/study.key
reuse="using the results of c3_mass in w/studies/c3_mass: its key study.key matches"
remake="sweeping c3_mass"
report
remade "first report" "there is no w/studies/c3_mass/results.csv"
head -n 1 "$key" | grep -qx "rotochute-study-key 1" || fail "the key file's first line is not its format"
report
reused "nothing changed"
touch data/scenes/studies/c3_mass.yaml data/scenes/system2.yaml
report
reused "touched files"
# the study file: another rotor speed, and its rows are there
sed 's/^  rotor.speed_rpm: .*/  rotor.speed_rpm: [3000, 3600]/' study.orig >data/scenes/studies/c3_mass.yaml
report
remade "3600 r/min" "the study file data/scenes/studies/c3_mass.yaml changed"
grep -q ',3600,' "$res" || fail "results.csv has no 3600 r/min rows after the study changed"
grep -q ',3500,' "$res" && fail "results.csv still has the 3500 r/min rows"
cp "$res" res.3600
# the base scene: a key the study does not set or sweep
sed 's/^  izz_gcm2: 1075$/  izz_gcm2: 1200/' system2.orig >data/scenes/system2.yaml
cmp -s data/scenes/system2.yaml system2.orig && fail "the test's edit of system2.yaml did nothing"
report
remade "system2's izz" "the resolved parameters and hull of its base scene"
cmp -s "$res" res.3600 && fail "results.csv did not change with the base scene"
cp system2.orig data/scenes/system2.yaml
report
remade "system2 back" "the resolved parameters and hull of its base scene"
cmp -s "$res" res.3600 || fail "the original base scene does not give the same results again"
# another contact hull (ROTOCHUTE_ASSETS): 2 % larger
mkdir -p assets2
awk -F, -v OFS=, '/^[-0-9]/ { $1 = sprintf("%.9f", $1 * 1.02); $2 = sprintf("%.9f", $2 * 1.02)
    $3 = sprintf("%.9f", $3 * 1.02) } { print }' "$src/assets/hull_contact.csv" >assets2/hull_contact.csv
cmp -s assets2/hull_contact.csv "$src/assets/hull_contact.csv" && fail "the test's hull edit did nothing"
rep ROTOCHUTE_ASSETS="$PWD/assets2" -- paper --no-render --jobs 2
remade "another hull" "the resolved parameters and hull of its base scene"
cmp -s "$res" res.3600 && fail "results.csv did not change with the hull"
report
remade "the hull back" "the resolved parameters and hull of its base scene"
cmp -s "$res" res.3600 || fail "the original hull does not give the same results again"
# the engine version, faked in the key; a key of an older format; none
key_checks rotochute-study-key
# results written over after the key
printf '\n' >>"$res"
before=$(ident)
report
remade "results written over" "w/studies/c3_mass/results.csv changed since its key was written"
cmp -s "$res" res.3600 || fail "the re-sweep does not give the same results"
report
reused "after the re-sweep"
echo "study_cache: reused while its key matches; remade again after each change, saying why"
