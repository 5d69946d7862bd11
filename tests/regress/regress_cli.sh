#!/usr/bin/env bash
# regress_cli.sh ROTOCHUTE SOURCE_DIR WORK - `rotochute regress` end to end on
# a copy of the goldens (the committed ones are never written).
set -euo pipefail
R=$1; SRC=$2; W=$3
rm -rf "$W"; mkdir -p "$W"
cp -r "$SRC/tests/golden/contact" "$W/golden"
SC=(--scene drop_upright --scene skid --scene slope_above)
reg() { "$R" regress --goldens "$W/golden" --jobs 2 --quiet "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
# perturbed NAME KEY=VALUE: the three scenes with one parameter set, report
# in $W/NAME.txt and $W/NAME/; they must fail (exit 1)
perturbed() {
  local name=$1 rc=0
  "$R" regress --goldens "$W/golden" --jobs 2 "${SC[@]}" --no-clips --out "$W/$name" \
      --set "$2" >"$W/$name.txt" 2>&1 || rc=$?
  [ $rc -eq 1 ] || fail "$name: exit $rc, expected 1"
}
# the three as blessed: pass
reg "${SC[@]}" --no-clips --out "$W/base" || fail "the committed goldens do not pass"
grep -q '"result": "pass"' "$W/base/summary.json" || fail "summary.json: not pass"
xmllint --noout "$W/base/junit.xml"
grep -q 'tests="3" failures="0" errors="0"' "$W/base/junit.xml" || fail "junit counts (pass)"

# k1n doubled: every landing changes (penetration, bounces, rest), so all three fail
perturbed k1n contact.k1n_Npm=424
for s in drop_upright skid slope_above; do
  grep -q "^$s *FAIL" "$W/k1n.txt" || fail "k1n: $s not reported as failing"
done
grep -q '"failed_scenes": \["drop_upright", "skid", "slope_above"\]' "$W/k1n/summary.json" \
  || fail "k1n: summary.json failed_scenes"
# the quantities are named, with by how much
grep -Eq '^    (contacts|normal_N|penetration_mm|tilt_deg|rate_dps): [0-9]+ of [0-9]+ samples' "$W/k1n.txt" \
  || fail "k1n: no quantity named"
grep -q 'beyond by' "$W/k1n.txt" || fail "k1n: no amount"
xmllint --noout "$W/k1n/junit.xml"
grep -q 'tests="3" failures="3" errors="0"' "$W/k1n/junit.xml" || fail "k1n: junit counts"
[ "$(grep -c '<failure ' "$W/k1n/junit.xml")" -eq 3 ] || fail "k1n: junit failure elements"
# failure pictures and the PDF (a summary page plus one or more per scene)
ls "$W"/k1n/skid/diff_contact_*.png >/dev/null || fail "k1n: no difference PNG"
[ -s "$W/k1n/skid/traces.png" ] || fail "k1n: no trace plot"
pages=$(pdfinfo "$W/k1n/summary.pdf" | awk '/^Pages:/ {print $2}')
[ "$pages" -ge 4 ] || fail "k1n: summary.pdf has $pages pages"

# mu halved: the vertical drop does not care; the skid and the slide do
perturbed mu contact.mu=1.5
grep -q '^drop_upright *pass' "$W/mu.txt" || fail "mu: drop_upright should pass"
grep -q '^skid *FAIL' "$W/mu.txt" || fail "mu: skid should fail"
grep -q '^slope_above *FAIL' "$W/mu.txt" || fail "mu: slope_above should fail"
grep -q 'tests="3" failures="2" errors="0"' "$W/mu/junit.xml" || fail "mu: junit counts"

# a clip of a failing scene: expected | actual, 1280x360
set +e
reg --scene drop_upright --set contact.k1n_Npm=424 --out "$W/clip"
set -e
[ "$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 \
      "$W/clip/drop_upright/clip.mp4")" = "1280,360" ] || fail "clip: not 1280x360"

# --update re-blesses the copy (and says what moved); then k1n passes and the
# old parameters fail
"$R" regress --goldens "$W/golden" --jobs 2 "${SC[@]}" --no-clips --out "$W/upd" \
    --set contact.k1n_Npm=424 --update >"$W/upd.txt" 2>&1 || fail "update: exit $?"
grep -q '^skid *blessed' "$W/upd.txt" || fail "update: not blessed"
grep -q 'samples out of tolerance' "$W/upd.txt" || fail "update: what moved not printed"
grep -Eq '[0-9]+ pixels (differ|moved)' "$W/upd.txt" || fail "update: the pixels that moved not printed"
reg "${SC[@]}" --no-clips --out "$W/after" --set contact.k1n_Npm=424 || fail "after update: k1n fails"
set +e
reg "${SC[@]}" --no-clips --out "$W/old"
rc=$?
set -e
[ $rc -eq 1 ] || fail "after update: the old parameters pass (exit $rc)"
cmp -s "$SRC/tests/golden/contact/skid/golden.json" "$W/golden/skid/golden.json" \
  && fail "update: the copy did not change"

# bad input: exit 2, one message, no summary
for args in "--set nosuch.key=1" "--scene nosuch" "--jobs 0" "--frobnicate"; do
  set +e
  # shellcheck disable=SC2086
  "$R" regress --goldens "$W/golden" --out "$W/bad" $args 2>"$W/bad.txt"
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "bad input '$args': exit $rc, expected 2"
  [ "$(wc -l <"$W/bad.txt")" -eq 1 ] || fail "bad input '$args': not one line"
  [ ! -e "$W/bad/summary.json" ] || fail "bad input '$args': a summary was written"
done
# a malformed golden: exit 2 naming the file and the key, nothing run
sed -i 's/"trace_hz": 100/"trace_hz": -1/' "$W/golden/skid/golden.json"
set +e
"$R" regress --goldens "$W/golden" --scene skid --out "$W/bad" 2>"$W/bad.txt"
rc=$?
set -e
[ $rc -eq 2 ] || fail "bad golden: exit $rc, expected 2"
grep -q 'skid/golden.json: trace_hz' "$W/bad.txt" || fail "bad golden: message: $(cat "$W/bad.txt")"
[ ! -e "$W/bad/summary.json" ] || fail "bad golden: a summary was written"
echo "regress_cli: ok"
