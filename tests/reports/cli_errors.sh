#!/bin/sh
# cli_errors.sh ROTOCHUTE WORKDIR - `rotochute report` on a missing or
# malformed input exits 2 with one clear message and leaves no PDF.
set -u
bin=$1
work=$2
rm -rf "$work"
mkdir -p "$work/run"
printf 'name: tiny\nsim:\n  t_end_s: 0.5\n' > "$work/tiny.yaml"
fail() { echo "FAIL: $*"; exit 1; }

# a run directory whose history.csv is malformed
printf '{"scene": "bad", "engine_version": 1}\n' > "$work/run/summary.json"
printf 't_s,x_m,y_m,altitude_m\n0,0,0,0\n1,2\n' > "$work/run/history.csv"
"$bin" report "$work/run" --out "$work/r.pdf" --no-render --work "$work/w" 2> "$work/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "exit $rc, expected 2"
grep -q "history.csv:3: expected 4 fields" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
[ ! -e "$work/r.pdf" ] && [ -z "$(ls "$work" | grep '^r\.pdf\..*\.part$')" ] || fail "a PDF was left behind"

# neither a scene nor a run directory
"$bin" report "$work/nothing" --out "$work/r.pdf" --no-render --work "$work/w" 2> "$work/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "exit $rc for a missing input, expected 2"
grep -q "nothing: neither a scene file nor a run directory" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
[ ! -e "$work/r.pdf" ] || fail "a PDF was left behind"

# a run folder made with --no-history, after a scene: refused before the
# scene runs, before validate and the renderer, before the work folder exists
mkdir -p "$work/nohist"
"$bin" run "$work/tiny.yaml" --out "$work/nohist" --no-history >/dev/null 2>&1 ||
    fail "the --no-history run failed"
test -e "$work/nohist/history.csv" && fail "a --no-history run wrote history.csv"
"$bin" report "$work/tiny.yaml" "$work/nohist" --out "$work/r.pdf" --work "$work/wn" \
    2> "$work/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "exit $rc for a run folder without history.csv, expected 2"
grep -q "nohist/history.csv: missing: a run made with --no-history writes none" "$work/err.txt" ||
    fail "message: $(cat "$work/err.txt")"
[ "$(wc -l < "$work/err.txt")" -eq 1 ] || fail "more than one message: $(cat "$work/err.txt")"
[ ! -e "$work/wn" ] || fail "the work folder was made: $(ls -R "$work/wn")"
[ ! -e "$work/r.pdf" ] || fail "a PDF was left behind"

# no --out
"$bin" report "$work/run" 2> "$work/err.txt"
[ $? -eq 2 ] || fail "no --out should exit 2"
# a good run directory: the report builds, byte-identical under SOURCE_DATE_EPOCH
mkdir -p "$work/good"
printf '{"scene": "good", "engine_version": 1, "max_altitude_m": 1.5, "parameters": {"rotor.speed_rpm": 3000}}\n' > "$work/good/summary.json"
{
  echo "t_s,x_m,y_m,altitude_m,theta_deg,vx_mps,vy_mps,vz_mps,rotor_speed_rpm,thrust_N,power_W"
  i=0
  while [ $i -le 50 ]; do
    echo "$i,$((i * 2)),0,$((i * (50 - i))),0,1,0,0,3000,1,20"
    i=$((i + 1))
  done
} > "$work/good/history.csv"
for k in 1 2; do
  # same command line (it is printed on the title page), copied aside
  SOURCE_DATE_EPOCH=1700000000 "$bin" report "$work/good" --out "$work/good.pdf" --no-render \
      --work "$work/w" 2> "$work/err.txt" || fail "good report: $(cat "$work/err.txt")"
  mv "$work/good.pdf" "$work/good$k.pdf"
done
cmp -s "$work/good1.pdf" "$work/good2.pdf" || fail "PDFs differ under SOURCE_DATE_EPOCH"
echo "ok"
