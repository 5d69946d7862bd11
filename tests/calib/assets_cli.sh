#!/bin/sh
# The libraries read no environment: `rotochute validate` and `calibrate`
# pass $ROTOCHUTE_ASSETS (the default hull's folder) down to every run. A
# folder without the hull is refused with exit 2 naming the file, before any
# output exists; the real folder given that way validates.
set -u
exe=$1 src=$2 assets=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
bad=$work/no-assets
ROTOCHUTE_ASSETS=$bad "$exe" validate --scenes "$src/scenes" --out "$work/v" > /dev/null 2> "$work/v.err"
rc=$?
[ $rc -eq 2 ] || { echo "validate with a missing hull: exit $rc, expected 2"; exit 1; }
grep -q "$bad/hull_contact.csv" "$work/v.err" || { echo "validate does not name the hull:"; cat "$work/v.err"; exit 1; }
[ ! -e "$work/v" ] || { echo "validate left $work/v"; exit 1; }
ROTOCHUTE_ASSETS=$bad "$exe" calibrate --quick --quiet --scenes "$src/scenes" --out "$work/c/fitted.yaml" > /dev/null 2> "$work/c.err"
rc=$?
[ $rc -eq 2 ] || { echo "calibrate with a missing hull: exit $rc, expected 2"; exit 1; }
grep -q "$bad/hull_contact.csv" "$work/c.err" || { echo "calibrate does not name the hull:"; cat "$work/c.err"; exit 1; }
[ ! -e "$work/c" ] || { echo "calibrate left $work/c"; exit 1; }
ROTOCHUTE_ASSETS=$assets "$exe" validate --scenes "$src/scenes" --out "$work/v" > /dev/null ||
  { echo "validate with ROTOCHUTE_ASSETS=$assets failed"; exit 1; }
echo ok
