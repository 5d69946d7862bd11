#!/bin/sh
# cli_errors.sh ROTOCHUTE WORKDIR - `rotochute report` on a missing or
# malformed input exits 2 with one clear message and leaves no PDF.
set -u
bin=$1
work=$2
rm -rf "$work"
mkdir -p "$work/run"
fail() { echo "FAIL: $*"; exit 1; }

# a run directory whose history.csv is malformed
printf '{"scene": "bad", "engine_version": 1}\n' > "$work/run/summary.json"
printf 't_s,x_m,y_m,altitude_m\n0,0,0,0\n1,2\n' > "$work/run/history.csv"
"$bin" report "$work/run" --out "$work/r.pdf" --no-render --work "$work/w" 2> "$work/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "exit $rc, expected 2"
grep -q "history.csv:3: expected 4 fields" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
[ ! -e "$work/r.pdf" ] && [ ! -e "$work/r.pdf.part" ] || fail "a PDF was left behind"

# neither a scene nor a run directory
"$bin" report "$work/nothing" --out "$work/r.pdf" --no-render --work "$work/w" 2> "$work/err.txt"
rc=$?
[ $rc -eq 2 ] || fail "exit $rc for a missing input, expected 2"
grep -q "nothing: neither a scene file nor a run directory" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
[ ! -e "$work/r.pdf" ] || fail "a PDF was left behind"

# no --out
"$bin" report "$work/run" 2> "$work/err.txt"
[ $? -eq 2 ] || fail "no --out should exit 2"
echo "ok"
