#!/bin/sh
# sweep_cli.sh ROTOCHUTE SOURCE_DIR WORK_DIR [MPIRUN]
# `rotochute sweep` end to end: --jobs 1, --jobs 2 and mpirun -np 2 write the
# same bytes; bad input exits 2 and leaves no results.csv; a sweep killed
# mid-way resumes from its cache to the same bytes.
set -u
RC=$1 SRC=$2 WORK=$3 MPIRUN=${4:-}
T=$SRC/tests/studies/data
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot create $WORK"

"$RC" sweep "$T/tiny.yaml" --jobs 1 --no-cache --out "$WORK/j1" --progress lines 2>"$WORK/j1.log" || fail "jobs 1 ($(cat "$WORK/j1.log"))"
"$RC" sweep "$T/tiny.yaml" --jobs 2 --out "$WORK/j2" --quiet || fail "jobs 2"
cmp "$WORK/j1/results.csv" "$WORK/j2/results.csv" || fail "jobs 1 and jobs 2 differ"
cmp "$WORK/j1/derived.csv" "$WORK/j2/derived.csv" || fail "derived.csv differs"
grep -q "cases" "$WORK/j1.log" || fail "no progress lines"
# second run: every case from the cache, same bytes
"$RC" sweep "$T/tiny.yaml" --jobs 2 --out "$WORK/j2" --progress lines 2>"$WORK/j2b.log" || fail "cached rerun"
grep -q "6/6 cases.*cached 6" "$WORK/j2b.log" || fail "rerun did not hit the cache: $(cat "$WORK/j2b.log")"
cmp "$WORK/j1/results.csv" "$WORK/j2/results.csv" || fail "cached rerun differs"

if [ -n "$MPIRUN" ]; then
  # leak checks off under mpirun only: Open MPI's dlopen'ed plugins leak at exit
  # (sanitizer builds); our code is leak-checked by the serial runs above
  "$MPIRUN" --allow-run-as-root --oversubscribe -np 2 -x ASAN_OPTIONS=detect_leaks=0 \
      "$RC" sweep "$T/tiny.yaml" --jobs 1 --no-cache \
      --out "$WORK/mpi" --quiet || fail "mpirun"
  cmp "$WORK/j1/results.csv" "$WORK/mpi/results.csv" || fail "mpirun -np 2 differs from serial"
  cmp "$WORK/j1/derived.csv" "$WORK/mpi/derived.csv" || fail "mpirun derived.csv differs"
fi

# bad input: one line, exit 2, nothing written
"$RC" sweep "$T/bad_key.yaml" --out "$WORK/bad" 2>"$WORK/bad.log"
st=$?
[ $st -eq 2 ] || fail "bad study exit $st, expected 2"
[ "$(wc -l <"$WORK/bad.log")" -eq 1 ] || fail "bad study message is not one line"
grep -q "bad_key.yaml:4: rotor.no_such_key:" "$WORK/bad.log" || fail "message: $(cat "$WORK/bad.log")"
[ ! -e "$WORK/bad/results.csv" ] || fail "results.csv left after bad input"

# interrupted for real (SIGKILL) then resumed
# 442 cases (a second or more on one job), so that the kill lands mid-way however
# fast the engine is (medium.yaml's 24 cases now end within one poll).
cat >"$WORK/long.yaml" <<EOF
base: $SRC/scenes/system1.yaml
set:
  rotor.pulse_s: 0.5
sweep:
  rotor.speed_rpm: {from: 2500, to: 3600, step: 5}
  vehicle.im_offset_cm: [2, 4]
EOF
"$RC" sweep "$WORK/long.yaml" --jobs 2 --no-cache --out "$WORK/fresh" --quiet || fail "fresh long"
"$RC" sweep "$WORK/long.yaml" --jobs 1 --out "$WORK/killed" --quiet &
pid=$!
i=0
while [ $i -lt 300 ]; do   # kill it once a few cases are in the cache (30 s at most)
  n=$(ls "$WORK/killed/cache" 2>/dev/null | grep -c '\.sum$')
  [ "$n" -ge 3 ] && break
  sleep 0.1
  i=$((i + 1))
done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
n=$(ls "$WORK/killed/cache" 2>/dev/null | grep -c '\.sum$')
echo "killed after $n cached cases"
[ "$n" -ge 3 ] && [ "$n" -lt 442 ] || fail "kill came too late or too early ($n cases cached)"
[ ! -e "$WORK/killed/results.csv" ] || fail "results.csv exists after the kill"
"$RC" sweep "$WORK/long.yaml" --jobs 2 --out "$WORK/killed" --quiet || fail "resume"
cmp "$WORK/fresh/results.csv" "$WORK/killed/results.csv" || fail "resumed sweep differs"
echo "sweep_cli: all checks passed"
