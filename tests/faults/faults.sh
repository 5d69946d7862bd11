#!/bin/sh
# faults.sh ROTOCHUTE SOURCE_DIR WORK_DIR FAULTSHIM.so
# The output side of the program under faults (docs/formats.md "Complete
# files and folders"): a full disk or an I/O error at several points of every
# writer is exit 1 with the errno text, leaves no temporary and nothing under
# a final name; a read-only, missing or folder output is exit 1 with a
# message; an output that is an input is refused (exit 2, input unchanged);
# `run --video` checks the render options before it runs; a scene's name
# cannot lead a folder out of out/.
set -u
RC=$1 SRC=$2 W=$3 SHIM=$4
S=$SRC/scenes/system1.yaml
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$W" && mkdir -p "$W" || fail "cannot create $W"
# the shim is not built with the sanitizers: let ASan accept it first in line
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0"
export SOURCE_DATE_EPOCH=1700000000

# status CMD...: runs CMD, stderr to $W/err, echoes the exit status
status() { "$@" 2>"$W/err" >/dev/null; echo $?; }
# no_parts DIR: no temporary left anywhere under DIR
no_parts() {
  p=$(find "$1" -name '*.part' 2>/dev/null | head -3)
  [ -z "$p" ] || fail "temporaries left: $p"
}
expect() { # expect STATUS TEXT WHAT: the last command's status and message
  [ "$st" -eq "$1" ] || fail "$3: exit $st, expected $1 ($(cat "$W/err"))"
  grep -q -- "$2" "$W/err" || fail "$3: message lacks '$2': $(cat "$W/err")"
}

"$RC" run "$S" --out "$W/base" 2>/dev/null || fail "base run"
SNAP=$W/base/snapshots.rcs
cp -r "$W/base" "$W/base.orig"
R="--size 160x96 --fps 10 --speed 3 --quiet"

# ---- full disk, and an I/O error, at several points of each writer ----------
# Each writer once without faults, for its size: the disk then fills at the
# start (0 bytes), early (3000) and half-way through what it writes.
O=$W/ok
mkdir -p "$O"
run_()    { "$RC" run "$S" --out "$1/run"; }
mp4_()    { "$RC" render "$SNAP" --out "$1/v.mp4" $R; }
sheet_()  { "$RC" render "$SNAP" --contact-sheet "$1/c.png" $R; }
frames_() { "$RC" render "$SNAP" --frames "$1/fr" --frame-times 0.5,1,1.5 $R; }
pdf_()    { "$RC" report "$W/base" --out "$1/r.pdf" --work "$1/work" --no-render; }
figs_()   { "$RC" report "$W/base" --out "$1/r2.pdf" --work "$1/work2" --no-render \
              --figures "$1/figs" --formats svg,png,pdf; }
sweep_()  { "$RC" sweep "$SRC/tests/studies/data/tiny.yaml" --jobs 2 --out "$1/sw" --quiet; }
# the final names each writer makes, to check after a fault
finals() {
  case $1 in
    run_) echo "$2/run/summary.json $2/run/history.csv $2/run/snapshots.rcs" ;;
    mp4_) echo "$2/v.mp4" ;; sheet_) echo "$2/c.png" ;; frames_) echo "" ;;
    pdf_) echo "$2/r.pdf" ;; figs_) echo "$2/r2.pdf" ;; sweep_) echo "$2/sw/results.csv" ;;
  esac
}
# faulty N ERRNO CMD...: CMD with writes failing after N bytes
faulty() {
  (export LD_PRELOAD="$SHIM" RC_FAULT_WRITE_AFTER=$1 RC_FAULT_ERRNO=$2; shift 2; "$@")
}
n=0
for w in run_ mp4_ sheet_ frames_ pdf_ figs_ sweep_; do
  mkdir -p "$O/$w"
  $w "$O/$w" 2>/dev/null || fail "$w without faults"
  size=$(du -sb "$O/$w" | cut -f1)
  for after in 0 3000 $((size / 2)); do
    for err in ENOSPC EIO; do
      [ $err = EIO ] && [ $after != 3000 ] && continue
      text="No space left on device"
      [ $err = EIO ] && text="Input/output error"
      d=$W/full/$w$after$err
      mkdir -p "$d"
      st=$(status faulty $after $err $w "$d")
      expect 1 "$text" "$w, disk full after $after of $size bytes"
      for f in $(finals $w "$d"); do
        [ ! -e "$f" ] || fail "$w, full after $after: left $f"
      done
      n=$((n + 1))
    done
  done
  # what does carry a final name is whole
  for f in $(find "$W/full" -name '*.png' -o -name '*.pdf' -o -name '*.svg'); do
    case $f in
      *.pdf) pdfinfo "$f" >/dev/null 2>&1 || fail "$f is damaged" ;;
      *.png) ffprobe -v error "$f" || fail "$f is damaged" ;;
      *.svg) tail -c 16 "$f" | grep -q '</svg>' || fail "$f is damaged" ;;
    esac
  done
done
no_parts "$W/full"
cmp -s "$W/base/history.csv" "$W/base.orig/history.csv" || fail "an input changed"

# an fsync that fails is an I/O error too: the file is not renamed into place
st=$(status env LD_PRELOAD="$SHIM" RC_FAULT_FSYNC=1 "$RC" render "$SNAP" --out "$W/s.mp4" $R)
expect 1 "cannot sync: Input/output error" "render with a failing fsync"
[ ! -e "$W/s.mp4" ] || fail "s.mp4 left after a failed fsync"
st=$(status env LD_PRELOAD="$SHIM" RC_FAULT_FSYNC=1 "$RC" run "$S" --out "$W/srun")
expect 1 "cannot sync" "run with a failing fsync"
for f in summary.json history.csv snapshots.rcs; do
  [ ! -e "$W/srun/$f" ] || fail "$f after a failed fsync"
done
# over a complete folder: the old set leaves its names when the run starts
# (its files written over where they can be, RC_OUT_RECYCLE), so a failing
# sync leaves none of the old set and none of the new: nothing that looks
# like the new run's, nothing of the old run's that a new summary.json would
# seem to vouch for
"$RC" run "$S" --out "$W/srun2" >/dev/null 2>&1 || fail "run for the failing-fsync case"
st=$(status env LD_PRELOAD="$SHIM" RC_FAULT_FSYNC=1 "$RC" run "$S" --set sim.t_end_s=8 --out "$W/srun2")
expect 1 "cannot sync" "run over a complete folder with a failing fsync"
for f in summary.json history.csv snapshots.rcs; do
  [ ! -e "$W/srun2/$f" ] || fail "$f left after a failed fsync over a complete folder"
done
no_parts "$W"
# a run without history over a complete folder: the old history.csv goes,
# not left beside a summary.json that is not its own
"$RC" run "$S" --out "$W/srun3" >/dev/null 2>&1 || fail "run for the --no-history case"
"$RC" run "$S" --no-history --no-snapshots --set sim.t_end_s=3 --out "$W/srun3" >/dev/null 2>&1 ||
  fail "run --no-history over a complete folder"
[ -e "$W/srun3/summary.json" ] || fail "no summary.json after run --no-history"
for f in history.csv snapshots.rcs; do
  [ ! -e "$W/srun3/$f" ] || fail "the old $f left beside a new summary.json"
done

# a real full file system, when this machine lets us mount one
mkdir -p "$W/tiny"
if mount -t tmpfs -o size=256k tmpfs "$W/tiny" 2>/dev/null; then
  st=$(status "$RC" run "$S" --out "$W/tiny/run")
  expect 1 "No space left on device" "run on a full tmpfs"
  st=$(status "$RC" render "$SNAP" --out "$W/tiny/v.mp4" --size 640x384 --fps 30 --quiet)
  expect 1 "No space left on device" "render on a full tmpfs"
  left=$(find "$W/tiny" -type f)
  [ -z "$left" ] || fail "full tmpfs holds $left"
  umount "$W/tiny"
  # read-only: exit 1 with the errno text
  mount -t tmpfs -o ro tmpfs "$W/tiny"
  st=$(status "$RC" run "$S" --out "$W/tiny/run")
  expect 1 "Read-only file system" "run into a read-only folder"
  st=$(status "$RC" render "$SNAP" --out "$W/tiny/v.mp4" $R)
  expect 1 "Read-only file system" "render into a read-only folder"
  st=$(status "$RC" report "$W/base" --out "$W/tiny/r.pdf" --work "$W/work" --no-render)
  expect 1 "Read-only file system" "report into a read-only folder"
  umount "$W/tiny"
  echo "tmpfs checks done"
else
  echo "SKIP: cannot mount a tmpfs here (full and read-only file system checks)"
fi

# ---- missing folder, a folder as the output -----------------------------------
st=$(status "$RC" render "$SNAP" --out "$W/no/such/v.mp4" $R)
expect 1 "No such file or directory" "render into a missing folder"
mkdir -p "$W/adir"
st=$(status "$RC" render "$SNAP" --out "$W/adir" $R)
expect 1 "Is a directory" "render --out a folder"
st=$(status "$RC" report "$W/base" --out "$W/adir" --work "$W/work" --no-render)
expect 1 "Is a directory" "report --out a folder"
: >"$W/afile"
st=$(status "$RC" run "$S" --out "$W/afile/run")
expect 1 "Not a directory" "run --out under a file"

# ---- outputs that are inputs ------------------------------------------------------
st=$(status "$RC" render "$SNAP" --out "$SNAP" $R)
expect 2 "is the input" "render S --out S"
st=$(status "$RC" render "$SNAP" --contact-sheet "$W/base/../base/snapshots.rcs" $R)
expect 2 "is the input" "render --contact-sheet S (another spelling)"
st=$(status "$RC" report "$W/base" --out "$W/base/history.csv" --work "$W/work" --no-render)
expect 2 "would overwrite the input" "report RUN --out RUN/history.csv"
cp "$S" "$W/scene.yaml"
sed -i "s|^include: *\(.*\)|include: $SRC/scenes/\1|" "$W/scene.yaml"
cp "$W/scene.yaml" "$W/scene.orig"
st=$(status "$RC" report "$W/scene.yaml" --out "$W/scene.yaml" --work "$W/work" --no-render)
expect 2 "would overwrite the input" "report SCENE --out SCENE"
st=$(status "$RC" run "$W/scene.yaml" --out "$W/r" --video "$W/scene.yaml")
expect 2 "would overwrite" "run SCENE --video SCENE"
st=$(status "$RC" run "$S" --out "$W/base" --video "$W/base/snapshots.rcs")
expect 2 "would overwrite" "run --out D --video D/snapshots.rcs"
cmp -s "$W/base/snapshots.rcs" "$W/base.orig/snapshots.rcs" || fail "an input changed"
cmp -s "$W/base/history.csv" "$W/base.orig/history.csv" || fail "an input changed"
cmp -s "$W/scene.yaml" "$W/scene.orig" || fail "the scene changed"

# ---- run --video: every render option checked before any work --------------------
for bad in "--size 641x480" "--crf 99" "--camera nowhere" "--no-such-option"; do
  st=$(status "$RC" run "$S" --out "$W/vbad" --video "$W/vbad.mp4" $bad)
  [ "$st" -eq 2 ] || fail "run --video ... $bad: exit $st, expected 2"
  [ ! -e "$W/vbad" ] && [ ! -e "$W/vbad.mp4" ] || fail "run --video ... $bad wrote outputs"
done

# ---- a scene's name cannot make a folder outside out/ (nor the report's work) -----
mkdir -p "$W/cwd/a/b"
printf 'include: %s\nname: "../../../x"\n' "$S" >"$W/cwd/a/b/evil.yaml"
(cd "$W/cwd/a/b" && "$RC" run evil.yaml 2>/dev/null) || fail "run of the ../ scene"
[ -f "$W/cwd/a/b/out/_._.._.._x/summary.json" ] || fail "the ../ scene's run is not in out/: $(find "$W/cwd" -name summary.json)"
[ -z "$(find "$W" -maxdepth 2 -name x)" ] || fail "the ../ scene wrote outside out/"
(cd "$W/cwd/a/b" && "$RC" report evil.yaml --out r.pdf --work w --no-render 2>/dev/null) || fail "report of the ../ scene"
[ -f "$W/cwd/a/b/w/_._.._.._x/summary.json" ] || fail "the ../ scene's report run is not in w/"
no_parts "$W"
echo "faults: all checks passed ($n faulted writes)"
