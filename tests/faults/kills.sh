#!/bin/sh
# kills.sh ROTOCHUTE SOURCE_DIR WORK_DIR SNAPCHECK
# SIGKILL at several points of `run --video`, `render`, `report` and `sweep`
# leaves no final-named file that is incomplete (check_outputs.py: JSON
# parses, CSV rows whole, MP4/PNG probe, PDF opens, snapshots read, a run
# folder with summary.json holds its set), and the command then runs to the
# end in the same folder. SIGINT stops a sweep with exit 130, no temporary
# left, and the next run resumes to the same results.csv bytes.
set -u
RC=$1 SRC=$2 W=$3 SNAPCHECK=$4
S=$SRC/scenes/system1.yaml
T=$SRC/tests/studies/data
CHECK="python3 $SRC/tests/faults/check_outputs.py $SNAPCHECK"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$W" && mkdir -p "$W" || fail "cannot create $W"
export SOURCE_DATE_EPOCH=1700000000
"$RC" run "$S" --out "$W/base" 2>/dev/null || fail "base run"
mkdir -p "$W/good"
V="--size 320x192 --fps 15 --quiet"

runv()   { "$RC" run "$S" --out "$1/run" --video "$1/run/hop.mp4" $V; }
render() { "$RC" render "$W/base/snapshots.rcs" --out "$1/v.mp4" --frames "$1/fr" \
             --frame-times 0.5,1,2 --contact-sheet "$1/c.png" $V; }
report() { "$RC" report "$S" --out "$1/r.pdf" --work "$1/w" --figures "$1/figs" --formats pdf,png; }
sweep()  { "$RC" sweep "$T/medium.yaml" --out "$1/sw" --jobs 2 --quiet; }

# the checker itself: a damaged copy of each kind must fail it
render "$W/good" >/dev/null 2>&1 || fail "render"
cp -r "$W/base" "$W/good/run"
for f in good/v.mp4 good/c.png good/run/summary.json good/run/history.csv good/run/snapshots.rcs; do
  rm -rf "$W/bad" && cp -r "$W/good" "$W/bad"
  g=$W/bad/${f#good/}
  head -c $(($(wc -c <"$g") * 2 / 3)) "$g" >"$g.t" && mv "$g.t" "$g"
  ! $CHECK "$W/bad" >/dev/null 2>&1 || fail "check_outputs.py misses a truncated $f"
done
$CHECK "$W/good" >/dev/null || fail "check_outputs.py rejects whole files"
rm "$W/bad/run/snapshots.rcs" && cp "$W/good/run/snapshots.rcs" "$W/bad/run/" && rm "$W/bad/run/history.csv"
! $CHECK "$W/bad" >/dev/null 2>&1 || fail "check_outputs.py misses a run folder without history.csv"

now_ms() { echo $(($(date +%s%N) / 1000000)); }
mid=0
for c in runv render report sweep; do
  # kill points as fractions of this command's own uninterrupted time, so
  # that they fall mid-way on a fast machine as on a loaded one
  t0=$(now_ms)
  mkdir -p "$W/$c.full"
  $c "$W/$c.full" >/dev/null 2>&1 || fail "$c (uninterrupted)"
  full=$(($(now_ms) - t0))
  k=0
  for pct in 5 30 55 80; do
    d=$W/$c.k$pct
    delay=$(awk -v ms="$full" -v p="$pct" 'BEGIN { printf "%.3f", ms * p / 100000 }')
    mkdir -p "$d"
    $c "$d" >/dev/null 2>&1 &
    pid=$!
    sleep "$delay"
    if kill -9 $pid 2>/dev/null; then
      k=$((k + 1))
    fi
    wait $pid 2>/dev/null
    $CHECK "$d" >"$W/check.log" || fail "$c killed after $delay s: $(cat "$W/check.log")"
    # a results.csv has every case (medium.yaml: 24 and the header)
    [ ! -e "$d/sw/results.csv" ] || [ "$(wc -l <"$d/sw/results.csv")" -eq 25 ] ||
      fail "sweep killed after $delay s: results.csv has $(wc -l <"$d/sw/results.csv") lines"
  done
  [ $k -ge 2 ] || fail "$c: only $k of the kills (at 5-80 % of its $full ms) came before it ended"
  mid=$((mid + k))
  # the command runs to the end over what the kill left, and its files are whole
  $c "$W/$c.k30" >/dev/null 2>"$W/err" || fail "$c after a kill: $(cat "$W/err")"
  $CHECK "$W/$c.k30" >"$W/check.log" || fail "$c after a kill: $(cat "$W/check.log")"
done
echo "killed $mid times mid-way; every final-named file whole"

# SIGINT: exit 130, no temporary, and the resumed sweep has the same bytes.
# 884 cases (a second or more), so that the interrupt lands mid-way however
# fast the engine is (medium.yaml's 24 cases now end within one poll).
cat >"$W/long.yaml" <<EOF
base: $S
set:
  rotor.pulse_s: 0.5
sweep:
  rotor.speed_rpm: {from: 2500, to: 3600, step: 5}
  vehicle.im_offset_cm: [2, 3, 4, 5]
EOF
"$RC" sweep "$W/long.yaml" --jobs 2 --no-cache --out "$W/fresh" --quiet || fail "fresh long"
"$RC" sweep "$W/long.yaml" --jobs 2 --out "$W/int" --quiet &
pid=$!
i=0
while [ $i -lt 300 ]; do
  n=$(ls "$W/int/cache" 2>/dev/null | grep -c '\.sum$')
  [ "$n" -ge 3 ] && break
  sleep 0.1
  i=$((i + 1))
done
kill -INT $pid
wait $pid
st=$?
[ $st -eq 130 ] || fail "SIGINT: sweep exit $st, expected 130"
[ -z "$(find "$W/int" -name '*.part')" ] || fail "SIGINT left temporaries: $(find "$W/int" -name '*.part')"
[ ! -e "$W/int/results.csv" ] || fail "results.csv after SIGINT"
n=$(ls "$W/int/cache" | grep -c '\.sum$')
[ "$n" -lt 884 ] || fail "SIGINT came after the sweep's last case"
"$RC" sweep "$W/long.yaml" --jobs 2 --out "$W/int" --progress lines 2>"$W/resume.log" || fail "resume"
cmp "$W/fresh/results.csv" "$W/int/results.csv" || fail "resumed results.csv differs"
grep -q "cached $n" "$W/resume.log" || fail "resume did not reuse the $n cached cases: $(tail -1 "$W/resume.log")"
# SIGINT in the graphics module's code (render): its temporaries go too
"$RC" render "$W/base/snapshots.rcs" --out "$W/int.mp4" --frames "$W/intfr" --quiet &
pid=$!
i=0
while [ $i -lt 300 ] && [ -z "$(find "$W" -maxdepth 1 -name 'int.mp4.*.part')" ]; do
  sleep 0.1
  i=$((i + 1))
done
sleep 0.5
kill -INT $pid
wait $pid
st=$?
[ $st -eq 130 ] || fail "SIGINT: render exit $st, expected 130"
[ -z "$(find "$W" -name 'int*.part')" ] || fail "SIGINT left render temporaries: $(find "$W" -name 'int*.part')"
[ ! -e "$W/int.mp4" ] || fail "int.mp4 after SIGINT"
echo "kills: all checks passed (SIGINT after $n cases, resumed to the same bytes)"
