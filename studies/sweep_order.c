/*
 * sweep_order.c - the order in which the pool hands out the cases.
 *
 * Cases that differ only in the pulse share one settle (settle_share.c):
 * the first case of a vehicle settles, the others start from its state. In
 * case order the cases of one vehicle come in a row, so at each new vehicle
 * the two threads took its first two cases at once and both settled it
 * (58 of c2_battery_im's 126 vehicles with --jobs 2). Here the first case of
 * every vehicle goes first, then the rest in case order: the vehicles settle
 * side by side, each once, and every later case finds its settle kept.
 *
 * The order never changes a result (each lands in its slot; a shared settle
 * is the same bytes as a fresh one), so the grouping may be approximate: an
 * axis counts for the settle when moving it from its first to its second
 * value changes rc_settle_key of case 0 (one probe scene per axis).
 */
#include "sweep_internal.h"

#include <stdlib.h>
#include <string.h>

/* Does axis a (with at least two values) change case 0's settle? 1 when in
 * doubt (a probe that cannot be built). */
static int axis_settles(const rc_study *st, size_t a, const char *key0)
{
    size_t stride = 1;
    for (size_t b = st->n_axes; b-- > a + 1;)
        stride *= st->axis_len[b];
    rc_error err = {0};
    rc_scene *sc =
        rc_study_case_scene(st, stride, &err); /* axis a at its second value, the rest first */
    char *key = sc ? rc_settle_key(sc) : NULL;
    int differs = !key || strcmp(key, key0) != 0;
    free(key);
    rc_scene_free(sc);
    return differs;
}

/* The settle group of case c: its indices along the axes that count, as
 * one mixed-radix number. */
static size_t group_of(const rc_study *st, const int *counts, size_t c)
{
    size_t g = 0;
    for (size_t a = 0; a < st->n_axes; a++)
        if (counts[a])
            g = g * st->axis_len[a] + rc_study_axis_index(st, c, a);
    return g;
}

void rc_sweep_order(const rc_study *st, size_t *todo, size_t n)
{
    if (n < 3 || st->n_axes == 0)
        return;
    rc_error err = {0};
    rc_scene *sc0 = rc_study_case_scene(st, 0, &err);
    char *key0 = sc0 ? rc_settle_key(sc0) : NULL;
    rc_scene_free(sc0);
    int *counts = calloc(st->n_axes, sizeof *counts);
    size_t n_groups = 1;
    for (size_t a = 0; key0 && counts && a < st->n_axes; a++)
        if (st->axis_len[a] > 1 && axis_settles(st, a, key0)) {
            counts[a] = 1;
            n_groups *= st->axis_len[a];
        }
    free(key0);
    unsigned char *seen = counts && n_groups > 1 ? calloc(n_groups, 1) : NULL;
    size_t *out = seen ? malloc(n * sizeof *out) : NULL;
    if (out) { /* (short of memory: case order, which is only slower) */
        size_t k = 0;
        for (size_t i = 0; i < n; i++) {
            size_t g = group_of(st, counts, todo[i]);
            if (!seen[g]) {
                seen[g] = 1;
                out[k++] = todo[i];
            }
        }
        memset(seen, 0, n_groups);
        for (size_t i = 0; i < n; i++) {
            size_t g = group_of(st, counts, todo[i]);
            if (seen[g])
                out[k++] = todo[i];
            seen[g] = 1;
        }
        memcpy(todo, out, n * sizeof *out);
    }
    free(out);
    free(seen);
    free(counts);
}
