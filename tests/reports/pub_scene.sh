#!/bin/sh
# A scene report of a validated configuration (system 1) puts the papers'
# numbers beside the model's: the figures-of-merit table's paper column and a
# Findings row with the worst deviation, both from the work folder's
# validation table (made by the report, never in the run folder). The same
# scene with --set rotor.speed_rpm=3000 says it has no published counterpart;
# under another name (--set name=mycopy) it is still system 1, every resolved
# parameter being the same, and its Findings row says which case it matches.
# usage: pub_scene.sh ROTOCHUTE SOURCE_DIR WORK_DIR
set -eu
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "pub_scene: $*" >&2; exit 1; }
"$bin" run "$src/scenes/system1.yaml" --out s1 --no-snapshots >/dev/null
"$bin" run "$src/scenes/system1.yaml" --set rotor.speed_rpm=3000 --out s3k --no-snapshots >/dev/null
"$bin" run "$src/scenes/system1.yaml" --set name=mycopy --out mc --no-snapshots >/dev/null
"$bin" run "$src/scenes/system1.yaml" --set name=mycopy --set rotor.speed_rpm=3000 --out mc3k --no-snapshots >/dev/null
ls -R s1 > s1.before
"$bin" report s1 --out s1.pdf --work w --data "$src" --no-keyframes >/dev/null 2>&1
"$bin" report s3k --out s3k.pdf --work w --data "$src" --no-keyframes >/dev/null 2>&1
"$bin" report mc --out mc.pdf --work w --data "$src" --no-keyframes >/dev/null 2>&1
"$bin" report mc3k --out mc3k.pdf --work w --data "$src" --no-keyframes >/dev/null 2>&1
ls -R s1 | cmp -s - s1.before || fail "the report wrote into the run folder s1"
test -s w/validation/validation.csv || fail "no validation table in the work folder"
qpdf --check s1.pdf >/dev/null || fail "s1.pdf fails qpdf --check"
pdftotext -layout s1.pdf s1.txt
pdftotext -layout s3k.pdf s3k.txt
# the published values, read from the validation table the report used
pub() { awk -F, -v q="$1" '$1 == "system1" && $2 == q { print $4 }' w/validation/validation.csv; }
thrust=$(pub "peak thrust")
hpb=$(pub "hops per battery")
[ -n "$thrust" ] && [ -n "$hpb" ] || fail "validation.csv lacks system1's peak thrust / hops per battery"
grep -q "system1: paper" s1.txt || fail "s1: no paper column in the figures-of-merit table"
fmt() { printf '%.4g' "$1"; }
grep -E "^ *peak thrust \(N\) +[-0-9.e+]+ +$(fmt "$thrust")\$" s1.txt >/dev/null ||
    fail "s1: peak thrust row lacks the published $(fmt "$thrust")"
grep -E "^ *hops per battery +[-0-9.e+]+ +$(fmt "$hpb")\$" s1.txt >/dev/null ||
    fail "s1: hops per battery row lacks the published $(fmt "$hpb")"
# the Findings page (page 2): the run against the papers, with its worst deviation
pdftotext -f 2 -l 2 s1.pdf - | tr '\n' ' ' | grep -q "compared quantities within tolerance; worst: \|quantities outside tolerance; worst: " ||
    fail "s1: no worst deviation on the Findings page"
grep -q "published counterpart" s1.txt && fail "s1 claims it has no published counterpart"
# the changed scene: no paper column, no markers, and the Findings say why
grep -q "system1: paper" s3k.txt && fail "s3k shows the paper's column"
grep -q "Black diamonds" s3k.txt && fail "s3k shows the paper's markers"
pdftotext -f 2 -l 2 s3k.pdf - | tr '\n' ' ' | grep -q "no published counterpart: parameters differ from the paper's system1 (rotor.speed_rpm = 3000 here" ||
    fail "s3k: the Findings do not say it has no published counterpart"
# system 1 under another name: the case by its parameters, named on the Findings page
pdftotext -layout mc.pdf mc.txt
grep -q "paper (system1)" mc.txt || fail "mc: no paper (system1) column in the figures-of-merit table"
grep -E "^ *peak thrust \(N\) +[-0-9.e+]+ +$(fmt "$thrust")\$" mc.txt >/dev/null ||
    fail "mc: peak thrust row lacks the published $(fmt "$thrust")"
pdftotext -f 2 -l 2 mc.pdf - | tr '\n' ' ' | grep -q "mycopy vs the papers *matches system1 (published): all [0-9]* compared quantities within tolerance; worst: " ||
    fail "mc: the Findings do not say it matches system1 (published)"
grep -q "published counterpart" mc.txt && fail "mc claims it has no published counterpart"
# another name and other parameters: none of the cases
pdftotext -f 2 -l 2 mc3k.pdf - | tr '\n' ' ' | grep -q "no published counterpart: mycopy is none of the validated configurations" ||
    fail "mc3k: the Findings do not say it is none of the validated configurations"
pdftotext -layout mc3k.pdf mc3k.txt
grep -q "paper (system1)\|mycopy: paper\|Black diamonds" mc3k.txt && fail "mc3k shows the paper's column"
# a run folder of another engine version beside the table: said on the Findings page
cp -R s1 s1old
sed 's/^  "engine_version": [0-9]*,$/  "engine_version": 1,/' s1/summary.json >s1old/summary.json
grep -q '"engine_version": 1,' s1old/summary.json || fail "the test's edit of summary.json did nothing"
"$bin" report s1old --out s1old.pdf --work w --data "$src" --no-keyframes >/dev/null 2>&1
pdftotext -f 2 -l 2 s1old.pdf - | tr '\n' ' ' | grep -q "run made by engine version 1, the validation table by version [0-9]*: the model" ||
    fail "s1old: the Findings do not say the run is of another engine version"
pdftotext -f 2 -l 2 s1.pdf - | grep -q "run made by engine version" && fail "s1: an engine-version note for a current run"
echo "pub_scene: system1 shows the papers' numbers; the 3000 r/min variant says it has no counterpart"
