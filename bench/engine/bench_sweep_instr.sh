#!/bin/sh
# bench_sweep_instr.sh ROTOCHUTE [ROTOCHUTE...]
# Instructions executed (valgrind --tool=callgrind, Ir) by a whole
# `rotochute sweep` of a sample of the C2 study (scenes/studies/
# c2_battery_im.yaml): one battery, IM 4 g at 0 and 6 cm, the 21 rotor
# speeds, 42 cases that share 2 settles (the study: 2646 cases, 126 settles),
# with the cache off, for each build given; and the count per case. A sweep
# case's cost, free of the shared machine's load, to compare builds.
# The source folder (SRC, default: this script's repository) can be set.
set -u
command -v valgrind >/dev/null || { echo "bench_sweep_instr: valgrind is not installed" >&2; exit 1; }
SRC=${SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cat >"$TMP/sample.yaml" <<END
name: c2_sample
base: $SRC/scenes/system2.yaml
set:
  rotor.pulse_s: 1.0
sweep:
  vehicle.battery_mAh: [300]
  vehicle.im_mass_g: [4]
  vehicle.im_offset_cm: [0, 6]
  rotor.speed_rpm: {from: 2000, to: 4000, step: 100}
collect: [range_m, launch_pitch_deg, max_altitude_m, hops_per_battery, total_range_m, charge_mAh]
END
printf "%-10s %14s %14s  %s\n" sample instructions per_case build
for bin in "$@"; do
  valgrind --tool=callgrind --callgrind-out-file="$TMP/cg" "$bin" sweep "$TMP/sample.yaml" \
    --no-cache --jobs 1 --quiet --out "$TMP/out" >/dev/null 2>"$TMP/log" ||
    { echo "bench_sweep_instr: $bin failed" >&2; cat "$TMP/log" >&2; exit 1; }
  n=$(sed -n 's/.*Collected : *\([0-9]*\).*/\1/p' "$TMP/log")
  awk -v n="$n" -v bin="$bin" 'BEGIN { printf "%-10s %14.0f %14.0f  %s\n", "c2 x42", n, n / 42, bin }'
done
