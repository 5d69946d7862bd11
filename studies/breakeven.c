/*
 * breakeven.c - the break-even search of a study (docs/studies.md): for each
 * breakeven.values[v], the wind at which the quantity (range_m) crosses zero,
 * bracketed from breakeven.bracket (the high end doubled up to four times)
 * and refined by Brent's method. Every evaluation is one case through the
 * sweep's cache (rc_eval_scene), so a second sweep finds them all cached.
 */
#include "sweep_internal.h"
#include "optim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void set_error(rc_be_item *it, const char *msg)
{
    free(it->error);
    it->error = strdup(msg && msg[0] ? msg : "error");
    if (!it->error)
        it->oom = 1;
}

static double be_eval(double w, void *ctx)
{
    rc_be_item *it = ctx;
    const rc_breakeven_spec *b = &it->st->breakeven;
    rc_error err = {0};
    it->evals++;
    rc_scene *sc = rc_scene_clone(it->st->base);
    if (!sc) {
        it->oom = 1;
        return NAN;
    }
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", w);
    int bad = rc_scene_set(sc, b->per_key, b->values[it->v], &err) != RC_OK;
    for (size_t i = 0; !bad && i < b->n_set; i++)
        bad = rc_scene_set(sc, b->set[i].key, b->set[i].value, &err) != RC_OK;
    if (!bad)
        bad = rc_scene_set(sc, b->wind_key, buf, &err) != RC_OK;
    double q = NAN;
    if (bad) {
        set_error(it, err.msg);
    } else {
        rc_case_result r;
        rc_eval_scene(sc, it->cache_dir, it->assets_dir, &r);
        if (r.code == RC_OK)
            q = rc_result_get(&r, b->quantity);
        else if (rc_case_result_oom(&r))
            it->oom = 1;
        else
            set_error(it, r.error);
        rc_case_result_clear(&r);
    }
    rc_scene_free(sc);
    return q;
}

void rc_breakeven_solve(rc_be_item *it)
{
    const rc_breakeven_spec *b = &it->st->breakeven;
    double lo = b->lo, hi = b->hi;
    double flo = be_eval(lo, it);
    it->root = NAN;
    it->q_at_root = NAN;
    if (isnan(flo)) {
        it->status = RC_BE_ERROR;
        return;
    }
    if (flo <= 0.0) { /* already at or behind the start with the lowest wind */
        it->root = lo;
        it->q_at_root = flo;
        it->status = flo == 0.0 ? RC_BE_OK : RC_BE_BELOW_LOW_END;
        return;
    }
    double fhi = be_eval(hi, it);
    for (int grow = 0; grow < 4 && !isnan(fhi) && fhi > 0.0; grow++) {
        lo = hi;
        flo = fhi;
        hi *= 2.0;
        fhi = be_eval(hi, it);
    }
    if (isnan(fhi)) {
        it->status = RC_BE_ERROR;
        return;
    }
    if (fhi > 0.0) {
        it->status = RC_BE_NO_BRACKET;
        return;
    }
    int ne = 0;
    double root;
    int r = rc_brent(be_eval, it, lo, hi, flo, fhi, b->tol, b->max_iter, &root, &ne);
    it->root = root;
    if (r != 0) {
        it->status = it->error ? RC_BE_ERROR : RC_BE_NOT_CONVERGED;
        return;
    }
    it->q_at_root = be_eval(root, it); /* cached: the last evaluation was near it */
    it->status = RC_BE_OK;
}
