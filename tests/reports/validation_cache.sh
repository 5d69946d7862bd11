#!/bin/sh
# The validation table of `rotochute report` (WORK/validation/validation.csv)
# is reused exactly while its key (validation.key: the engine's and the
# table's versions, each case's resolved scene and hull, the files the report
# reads) matches, and made again, with the reason on stderr, when any of them
# changed: a parameter of a scene or of a file it includes, the hull of the
# assets folder, the engine version (faked in the key), a key of an older
# format, no key, a table written over. A failed re-make leaves no table. A
# scene's cached run (WORK/NAME/scene.canonical) follows the hull as well.
# usage: validation_cache.sh ROTOCHUTE SOURCE_DIR WORK_DIR
set -eu
bin=$1 src=$2 work=$3 here=$(cd "$(dirname "$0")" && pwd)
name=validation_cache
. "$here/cache_common.sh"
cp -R "$src/scenes" scenes.orig
mkdir data
cp -R scenes.orig data/scenes
cp -R "$src/assets" data/assets # the report's hull folder: DATA/assets
"$bin" run data/scenes/system1.yaml --out s1 --no-snapshots >/dev/null 2>&1
unset ROTOCHUTE_ASSETS
# report [VAR=VALUE...]: the scene report of s1
report() { rep "$@" -- s1 --no-keyframes; }
v=w/validation/validation.csv
file=$v key=w/validation/validation.key
reuse="using the validation table in w/validation: its key validation.key matches"
remake="making the validation table"
report
remade "first report" "there is no w/validation/validation.csv"
head -n 1 "$key" | grep -qx "rotochute-validation-key 1" || fail "the key file's first line is not its format"
grep -qx "engine_version $("$bin" --version | sed 's/.*(engine \([0-9]*\)).*/\1/')" "$key" ||
    fail "the key file does not name the engine version of rotochute --version"
report
reused "nothing changed"
# the key is content, not dates: a touched scene or hull is the same input
touch data/scenes/system2.yaml data/scenes/params/fitted.yaml data/assets/hull_contact.csv
report
reused "touched files"
# nor words: a comment changes no resolved parameter
printf '# a comment\n' >>data/scenes/system2.yaml
report
reused "a comment in system2.yaml"
# a parameter of a case: made again, and its rows are the new run's
cp "$v" table.old
sed 's/^  speed_rpm: 3000$/  speed_rpm: 3100/' scenes.orig/system2.yaml >data/scenes/system2.yaml
cmp -s data/scenes/system2.yaml scenes.orig/system2.yaml && fail "the test's edit of system2.yaml did nothing"
report
remade "system2 at 3100 r/min" "the resolved parameters of data/scenes/system2.yaml changed"
grep '^system2,' table.old >s2.old
grep '^system2,' "$v" >s2.new
cmp -s s2.old s2.new && fail "system2's rows did not change with its rotor speed"
grep '^system1,' table.old >s1.old
grep '^system1,' "$v" >s1.new
cmp -s s1.old s1.new || fail "system1's rows changed with system2's rotor speed"
cp scenes.orig/system2.yaml data/scenes/system2.yaml
report
remade "system2 back" "the resolved parameters of data/scenes/system2.yaml changed"
cmp -s "$v" table.old || fail "the table of the original scenes is not the first one again"
# an included file counts: every case includes params/fitted.yaml
sed 's/^\(  ge_gain: \)[0-9.]*/\11.8/' scenes.orig/params/fitted.yaml >data/scenes/params/fitted.yaml
report
remade "fitted.yaml's ground effect" "the resolved parameters of data/scenes/system1.yaml changed"
cp scenes.orig/params/fitted.yaml data/scenes/params/fitted.yaml
report
remade "fitted.yaml back" "the resolved parameters of data/scenes/system1.yaml changed"
# the assets: another folder with the same hull is the same input, another hull is not
cp -R data/assets same_assets
report ROTOCHUTE_ASSETS=same_assets
reused "an identical hull in another folder"
cp -R data/assets other_assets
printf '# edited\n' >>other_assets/hull_contact.csv
report ROTOCHUTE_ASSETS=other_assets
remade "another hull" "the hull file other_assets/hull_contact.csv (of data/scenes/system1.yaml) changed"
report
remade "the hull of DATA/assets again" "the hull file data/assets/hull_contact.csv"
# a scene run into WORK (the run's cache, scene.canonical) follows the hull too
run() { rep "$@" -- data/scenes/system1.yaml --no-keyframes --no-render; }
run
grep -q "running data/scenes/system1.yaml into w/system1 (no complete run there)" err.txt ||
    { cat err.txt >&2; fail "the scene was not run into w/system1"; }
run ROTOCHUTE_ASSETS=same_assets
grep -q "data/scenes/system1.yaml: using the cached run in w/system1" err.txt ||
    { cat err.txt >&2; fail "the cached run was not reused with the same hull in another folder"; }
run ROTOCHUTE_ASSETS=other_assets
grep -q "running data/scenes/system1.yaml into w/system1 (its scene.canonical differs" err.txt ||
    { cat err.txt >&2; fail "the cached run was reused with another hull"; }
tail -n 1 w/system1/scene.canonical | grep -q "^hull [0-9a-f]*-[0-9]*$" ||
    fail "scene.canonical does not end with the hull's line"
# the engine version, faked in the key; a key of an older format; none at
# all (a table made before keys existed)
key_checks rotochute-validation-key
# a table written over after its key (by hand, `rotochute validate --out w/validation`)
printf 'system1,extra,-,1,1,0,1,1,x\n' >>"$v"
before=$(ident)
report
remade "a table written over" "w/validation/validation.csv changed since its key was written"
rm w/validation/system2/summary.json
report
remade "a case folder removed" "w/validation/system2/summary.json is missing"
rep -- s1 --no-keyframes --rerun
remade "--rerun" "--rerun"
# a re-make that fails leaves no table: the report then has no papers' numbers
printf 'rotor: [\n' >>data/scenes/system2.yaml
before=$(ident)
report
grep -q "making the validation table (the resolved parameters of data/scenes/system2.yaml cannot be read" err.txt ||
    { cat err.txt >&2; fail "an unreadable system2.yaml: no reason given"; }
test -e "$v" && fail "a failed validation left the old table"
test -e "$key" && fail "a failed validation left the old key"
pdftotext "r$n.pdf" - | grep -q "system1: paper" && fail "the report shows the papers' numbers without a table"
echo "validation_cache: reused while its key matches; made again after each change, saying why"
