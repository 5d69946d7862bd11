#!/bin/sh
# options.sh ROTOCHUTE SOURCE_DIR WORK_DIR
# The option scan of every command (getopt_long through cli/opt.c opt_next,
# docs/cli.md): an unknown option and an option without its value are one
# line naming the option, exit status 2, nothing written; options and the
# positional argument in any order; --name=VALUE; what follows
# `run --video FILE` belongs to the renderer; calibrate and validate take no
# positional argument.
set -u
RC=$1 SRC=$2 WORK=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot create $WORK"
cd "$WORK" || fail "cd $WORK"
T=$SRC/tests/studies/data

# refuse CASE NEEDLE ARGS...: exit 2, one line holding NEEDLE, no file left
refuse() {
  name=$1 needle=$2
  shift 2
  mkdir "$name" && (cd "$name" && "$RC" "$@" >/dev/null 2>../"$name.err")
  st=$?
  [ $st -eq 2 ] || fail "$name: exit $st, expected 2 ($(cat "$name.err"))"
  [ "$(wc -l <"$name.err")" -eq 1 ] || fail "$name: $(wc -l <"$name.err") lines: $(cat "$name.err")"
  grep -qF -- "$needle" "$name.err" || fail "$name: message lacks '$needle': $(cat "$name.err")"
  [ -z "$(ls -A "$name")" ] || fail "$name: left $(ls -A "$name")"
  echo "ok $name: $(cat "$name.err")"
}
refuse sweep_unknown "rotochute sweep: unknown option '--jobz'; expected one of --help, --jobs" sweep "$T/tiny.yaml" --jobz 2
refuse sweep_short   "unknown option '-x'"                       sweep -x "$T/tiny.yaml"
refuse sweep_noval   "rotochute sweep: --out: no value; expected --out VALUE" sweep "$T/tiny.yaml" --out
refuse sweep_extra   "one study only; 'b.yaml' is extra"         sweep a.yaml b.yaml
refuse run_unknown   "rotochute run: unknown option '--outt'"    run "$SRC/scenes/system1.yaml" --outt o
refuse run_noval     "rotochute run: --snapshot-hz: no value"    run "$SRC/scenes/system1.yaml" --snapshot-hz
refuse run_video     "rotochute run: --video: no value"          run "$SRC/scenes/system1.yaml" --out o --video
refuse run_after_video "rotochute render: unknown option '--sise'" run "$SRC/scenes/system1.yaml" --out o --video v.mp4 --sise 64x64
refuse report_noval  "rotochute report: --work: no value"        report paper --out r.pdf --work
refuse report_unknown "rotochute report: unknown option '--pages'" report paper --out r.pdf --pages 3
refuse regress_unknown "rotochute regress: unknown option '--scen'" regress --scen drop_flat
refuse render_noval  "rotochute render: --fps: no value"         render s.rcs --out o.mp4 --fps
refuse render_unknown "rotochute render: unknown option '--size2'" render s.rcs --size2 64x64

refuse calib_unknown "rotochute calibrate: unknown option '--quik'; expected one of --help, --out" calibrate --quik
refuse calib_noval   "rotochute calibrate: --scenes: no value; expected --scenes VALUE" calibrate --quick --scenes
refuse calib_bad_dt  "rotochute calibrate: --dt 'abc': not a finite number; expected" calibrate --dt abc --out f.yaml
refuse calib_bad_ge  "rotochute calibrate: --ge-model 'exp2': unknown value; expected one of exp, capped" calibrate --ge-model=exp2
refuse calib_extra   "rotochute calibrate: unexpected argument 'f.yaml'" calibrate --quick f.yaml
refuse valid_unknown "rotochute validate: unknown option '--sensitive'; expected one of --help, --out, --scenes, --sensitivity" validate --sensitive
refuse valid_noval   "rotochute validate: --out: no value; expected --out VALUE" validate --scenes "$SRC/scenes" --out
refuse valid_extra   "rotochute validate: unexpected argument 'scenes'" validate scenes

# the same study, options before and after it, --name=VALUE, -j N
"$RC" sweep --dry-run "$T/tiny.yaml" >a.txt 2>&1 || fail "sweep --dry-run STUDY"
"$RC" sweep "$T/tiny.yaml" --dry-run --jobs=2 >b.txt 2>&1 || fail "sweep STUDY --dry-run --jobs=2"
"$RC" sweep -j 2 "$T/tiny.yaml" --dry-run >c.txt 2>&1 || fail "sweep -j 2 STUDY --dry-run"
cmp a.txt b.txt && cmp a.txt c.txt || fail "the dry runs differ"
grep -q "^tiny: 6 cases" a.txt || fail "dry run: $(cat a.txt)"
# run: the scene after its options; --no-snap is --no-snapshots
"$RC" run --out r1 --no-history --no-snap "$SRC/scenes/system1.yaml" 2>/dev/null || fail "run OPTIONS SCENE"
[ -f r1/summary.json ] && [ ! -e r1/history.csv ] && [ ! -e r1/snapshots.rcs ] || fail "run r1: $(ls r1)"
# validate and calibrate: a good option still works (--out=DIR, the scenes after it)
"$RC" validate --out=v --scenes "$SRC/scenes" >v.txt 2>&1 || fail "validate --out=v --scenes: $(tail -3 v.txt)"
[ -s v/validation.csv ] && grep -q "^wrote v/validation.csv" v.txt || fail "validate --out v: $(ls v)"
"$RC" calibrate --help >h.txt 2>&1 && grep -q "^usage: rotochute calibrate" h.txt || fail "calibrate --help"
"$RC" validate -h >h.txt 2>&1 && grep -q "^usage: rotochute validate" h.txt || fail "validate -h"
echo "options: all checks passed"
