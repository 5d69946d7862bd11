#!/bin/sh
# boundaries.sh CMAKE BUILD_DIR NAME:HEADER:ok|hidden...
# Builds each probe target: "ok" must compile, "hidden" must fail because
# the header is not found (any other failure is a failure of this test).
cmake=$1 bin=$2
shift 2
fail=0
for p in "$@"; do
  name=${p%%:*} rest=${p#*:}
  hdr=${rest%%:*} want=${rest#*:}
  out=$("$cmake" --build "$bin" --target "$name" 2>&1)
  rc=$?
  if [ "$want" = ok ]; then
    if [ $rc -ne 0 ]; then echo "FAIL $name: $hdr should be visible:"; echo "$out" | tail -5; fail=1
    else echo "ok   $name: $hdr visible"; fi
  else
    if [ $rc -eq 0 ]; then echo "FAIL $name: $hdr is reachable from the library's public include folders"; fail=1
    elif echo "$out" | grep -q "$hdr: No such file"; then echo "ok   $name: $hdr hidden"
    else echo "FAIL $name: failed for another reason:"; echo "$out" | tail -5; fail=1; fi
  fi
done
exit $fail
