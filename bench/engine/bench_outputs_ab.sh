#!/bin/sh
# bench_outputs_ab.sh OLD_BENCH NEW_BENCH [ROUNDS]
# bench_outputs of two builds in interleaved rounds (old, new, old, new ...;
# each round bench_outputs --runs 5, so the shared machine's drift falls on
# both alike), then per configuration the median over the rounds of each
# round's median, its range, and the overhead over that build's "simulation
# only" row. OLD_BENCH and NEW_BENCH are the bench_outputs programs
# (build/bench/engine/bench_outputs of each tree); ROUNDS default 8.
set -u
OLD=$1 NEW=$2 ROUNDS=${3:-8}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
r=0
while [ "$r" -lt "$ROUNDS" ]; do
  for b in old new; do
    bin=$OLD
    [ "$b" = new ] && bin=$NEW
    "$bin" --runs 5 --out "$TMP" >"$TMP/out" 2>&1 || { cat "$TMP/out" >&2; exit 1; }
    # rows from "simulation only" to the first empty field block: name, median, cpu
    awk -v b="$b" '/^outputs / {on = 1; next} /^formatting/ {on = 0} on {
        n = NF; name = $1; for (i = 2; i <= n - 6; i++) name = name "_" $i
        print b, name, $(n - 5), $(n - 1) }' "$TMP/out" >>"$TMP/rows"
  done
  r=$((r + 1))
done
printf "%-24s %-4s %12s %16s %9s %10s %9s   (%d interleaved rounds of bench_outputs --runs 5)\n" \
  configuration build "median_ms" "range" "vs_sim" "cpu_ms" "vs_sim" "$ROUNDS"
for b in old new; do
  awk -v b="$b" '$1 == b' "$TMP/rows" | awk -v b="$b" '
    function med(a, n,   i, j, t) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
        if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    { k = $2; if (!(k in n)) order[++no] = k; n[k]++; w[k, n[k]] = $3; c[k, n[k]] = $4 }
    END { for (o = 1; o <= no; o++) { k = order[o]; m = n[k]
        lo = hi = w[k, 1]; for (i = 1; i <= m; i++) { x[i] = w[k, i]; y[i] = c[k, i]
          if (x[i] < lo) lo = x[i]; if (x[i] > hi) hi = x[i] }
        mw[k] = med(x, m); mc[k] = med(y, m); lo_[k] = lo; hi_[k] = hi }
      base = mw["simulation_only"]; cb = mc["simulation_only"]
      for (o = 1; o <= no; o++) { k = order[o]; label = k; gsub("_", " ", label)
        printf "%-24s %-4s %12.2f %7.2f-%-8.2f %+8.0f%% %10.2f %+8.0f%%\n", label, b, mw[k], lo_[k], hi_[k],
          (mw[k] / base - 1) * 100, mc[k], (mc[k] / cb - 1) * 100 } }'
done
