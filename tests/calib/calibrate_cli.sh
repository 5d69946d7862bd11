#!/bin/sh
# `rotochute calibrate --quick` twice from the same start: identical files, and
# the written parameter file loads as a scene include.
set -eu
exe=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work/a" "$work/b"
"$exe" calibrate --quick --quiet --scenes "$src/scenes" --out "$work/a/fitted.yaml" > "$work/a.log"
"$exe" calibrate --quick --quiet --scenes "$src/scenes" --out "$work/b/fitted.yaml" > "$work/b.log"
for f in fitted.yaml jgcd2009.yaml jgcd2009_sequence.yaml; do
  cmp "$work/a/$f" "$work/b/$f"
done
grep -q '^  thrust_coeff_N_per_rpm2: ' "$work/a/fitted.yaml"
grep -q '^  mass_g: 64.6 ' "$work/a/fitted.yaml"
printf 'name: t\ninclude: %s\nrotor:\n  pulse_s: 1.0\n' "$work/a/jgcd2009.yaml" > "$work/scene.yaml"
"$exe" run "$work/scene.yaml" --set sim.t_end_s=2.5 --out "$work/run" > /dev/null
echo ok
