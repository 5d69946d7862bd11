#!/bin/sh
# bench_studies.sh ROTOCHUTE SOURCE_DIR WORK_DIR [JOBS...]
# Wall time of every study of CALIBRATION.md section C (scenes/studies/c*.yaml)
# with the cache off, for each job count (default: 1 2); prints cases, wall
# time, cases per second and the speed-up over the first job count.
# BENCH_STUDIES="c5_wind c7_altitude" limits the set (default: all c*.yaml).
set -u
RC=$1 SRC=$2 WORK=$3
shift 3
JOBS=${*:-1 2}
STUDIES=${BENCH_STUDIES:-$(cd "$SRC/scenes/studies" && ls c*.yaml | sed 's/\.yaml$//')}
now() { date +%s.%N; }
mkdir -p "$WORK"
first=""
printf '%-16s %5s %7s %9s %9s %9s\n' study jobs cases wall_s cases/s cpu_s
TIME=""
[ -x /usr/bin/time ] && TIME="/usr/bin/time -f %U+%S -o $WORK/cpu.txt"
for j in $JOBS; do
  total_cases=0
  t0=$(now)
  for s in $STUDIES; do
    out="$WORK/j$j/$s"
    rm -rf "$out"
    a=$(now)
    echo 0+0 >"$WORK/cpu.txt"
    $TIME "$RC" sweep "$SRC/scenes/studies/$s.yaml" --jobs "$j" --no-cache --quiet --out "$out" || echo "  ($s failed)"
    b=$(now)
    cpu=$(awk -F+ 'NR == 1 { print $1 + $2 }' "$WORK/cpu.txt")
    n=$(($(wc -l <"$out/results.csv") - 1))
    if [ -f "$out/breakeven.csv" ]; then
      e=$(awk -F, 'NR > 1 { s += $4 } END { print s + 0 }' "$out/breakeven.csv")
      n=$((n + e))
    fi
    total_cases=$((total_cases + n))
    awk -v s="$s" -v j="$j" -v n="$n" -v a="$a" -v b="$b" -v c="$cpu" \
      'BEGIN { printf "%-16s %5d %7d %9.2f %9.1f %9.1f\n", s, j, n, b - a, n / (b - a), c }'
  done
  t1=$(now)
  awk -v j="$j" -v n="$total_cases" -v a="$t0" -v b="$t1" \
    'BEGIN { printf "%-16s %5d %7d %9.2f %9.1f\n", "ALL", j, n, b - a, n / (b - a) }'
  w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
  if [ -z "$first" ]; then first=$w; first_j=$j; else
    awk -v f="$first" -v w="$w" -v j="$j" -v fj="$first_j" \
      'BEGIN { printf "speed-up jobs %d -> %d: %.2f\n", fj, j, f / w }'
  fi
  for s in $STUDIES; do
    if [ -n "${prev:-}" ] && ! cmp -s "$WORK/j$prev/$s/results.csv" "$WORK/j$j/$s/results.csv"; then
      echo "WARNING: $s results.csv differs between jobs $prev and $j"
    fi
  done
  prev=$j
done
