/* rr_track.c - one pass over the stream before rendering. */
#include "rr_track.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Pass 1: the first and last times, the bounds, the path samples (every
 * step-th frame), the first powered frame (*i_pow) and the highest CG of
 * the run (*i_apex, t_apex).  0 or -1 with err. */
static int scan_run(rc_snap_reader *r, rr_track *tr, uint64_t step, uint64_t *i_pow,
                    uint64_t *i_apex, char *err, size_t errlen)
{
    uint64_t nf = rc_snap_reader_count(r);
    double best_alt = -INFINITY;
    *i_apex = 0;
    *i_pow = UINT64_MAX;
    rc_snap_frame f;
    for (uint64_t i = 0; i < nf; i++) {
        if (rc_snap_reader_frame(r, i, &f, err, errlen) != 0)
            return -1;
        if (i == 0) {
            tr->t0 = f.t_s;
            memcpy(tr->lo, f.cg_m, sizeof tr->lo);
            memcpy(tr->hi, f.cg_m, sizeof tr->hi);
            memcpy(tr->launch_xyz, f.cg_m, sizeof tr->launch_xyz);
        }
        tr->t1 = f.t_s;
        for (int k = 0; k < 3; k++) {
            tr->lo[k] = fmin(tr->lo[k], f.cg_m[k]);
            tr->hi[k] = fmax(tr->hi[k], f.cg_m[k]);
        }
        if (i % step == 0 && i / step < tr->n)
            memcpy(tr->pos + 3 * (i / step), f.cg_m, 3 * sizeof(double));
        if ((f.flags & RC_SNAP_POWERED) && *i_pow == UINT64_MAX) {
            *i_pow = i;
            tr->t_power = f.t_s;
        }
        if (-f.cg_m[2] > best_alt) {
            best_alt = -f.cg_m[2];
            *i_apex = i;
            tr->t_apex = f.t_s;
        }
    }
    return 0;
}

static void set_touchdown(rr_track *tr, const rc_snap_frame *f)
{
    tr->t_touchdown = f->t_s;
    memcpy(tr->touchdown_xyz, f->cg_m, sizeof tr->touchdown_xyz);
    tr->has_touchdown = 1;
}

static void set_launch(rr_track *tr, const rc_snap_frame *f)
{
    tr->t_launch = f->t_s;
    memcpy(tr->launch_xyz, f->cg_m, sizeof tr->launch_xyz);
}

/* Pass 2, the hop: the first airborne stretch after the motor first
 * powers (frame i_pow; RC_SNAP_AIRBORNE set); launch = the last frame on
 * the ground before it, apex = its highest CG, touchdown = its first frame
 * back on the ground.  1 when found, 0 when not, -1 with err. */
static int find_hop(rc_snap_reader *r, rr_track *tr, uint64_t i_pow, char *err, size_t errlen)
{
    uint64_t nf = rc_snap_reader_count(r), i_air = UINT64_MAX;
    double hop_alt = -INFINITY;
    rc_snap_frame f;
    for (uint64_t i = i_pow; i < nf; i++) {
        if (rc_snap_reader_frame(r, i, &f, err, errlen) != 0)
            return -1;
        int air = (f.flags & RC_SNAP_AIRBORNE) != 0;
        if (i_air == UINT64_MAX) {
            if (air)
                i_air = i;
            else
                set_launch(tr, &f);
        }
        if (i_air != UINT64_MAX) {
            if (!air) {
                set_touchdown(tr, &f);
                return 1;
            }
            if (-f.cg_m[2] > hop_alt) {
                hop_alt = -f.cg_m[2];
                tr->t_apex = f.t_s;
            }
        }
    }
    return 0;
}

/* Without power or flight: launch and touchdown around the run's highest
 * CG (frame i_apex), the last frame on the ground before it and the first
 * after it.  0 or -1 with err. */
static int find_around_apex(rc_snap_reader *r, rr_track *tr, uint64_t i_apex, char *err,
                            size_t errlen)
{
    uint64_t nf = rc_snap_reader_count(r);
    tr->t_launch = tr->t_touchdown = -1;
    tr->has_touchdown = 0;
    rc_snap_frame f;
    if (rc_snap_reader_frame(r, i_apex, &f, err, errlen) != 0)
        return -1;
    tr->t_apex = f.t_s;
    for (uint64_t i = i_apex + 1; i-- > 0;) {
        if (rc_snap_reader_frame(r, i, &f, err, errlen) != 0)
            return -1;
        if (!(f.flags & RC_SNAP_AIRBORNE) || i == 0) {
            set_launch(tr, &f);
            break;
        }
    }
    for (uint64_t i = i_apex; i < nf; i++) {
        if (rc_snap_reader_frame(r, i, &f, err, errlen) != 0)
            return -1;
        if (!(f.flags & RC_SNAP_AIRBORNE)) {
            set_touchdown(tr, &f);
            break;
        }
    }
    return 0;
}

/* The smoothed path for the cameras: two passes of a centred box of
 * +-0.25 s (a triangle window).  0 or -1 when out of memory. */
static int smooth_path(rr_track *tr)
{
    long half = (long)floor(0.25 / tr->dt + 0.5);
    double *tmp = malloc(3 * tr->n * sizeof(double));
    if (!tmp)
        return -1;
    memcpy(tr->smooth, tr->pos, 3 * tr->n * sizeof(double));
    for (int pass = 0; pass < 2; pass++) {
        for (long k = 0; k < (long)tr->n; k++)
            for (int c = 0; c < 3; c++) {
                double s = 0;
                for (long j = k - half; j <= k + half; j++) {
                    long jj = j < 0 ? 0 : j >= (long)tr->n ? (long)tr->n - 1 : j;
                    s += tr->smooth[3 * jj + c];
                }
                tmp[3 * k + c] = s / (double)(2 * half + 1);
            }
        memcpy(tr->smooth, tmp, 3 * tr->n * sizeof(double));
    }
    free(tmp);
    return 0;
}

int rr_track_build(rc_snap_reader *r, rr_track *tr, char *err, size_t errlen)
{
    memset(tr, 0, sizeof *tr);
    const rc_snap_header *h = rc_snap_reader_header(r);
    uint64_t nf = rc_snap_reader_count(r);
    double rate = h->rate_hz > 0 ? h->rate_hz : 100;
    uint64_t step = (uint64_t)fmax(1.0, floor(rate / 100.0 + 0.5));
    tr->dt = (double)step / rate;
    tr->n = (size_t)((nf - 1) / step + 1);
    tr->pos = calloc(3 * tr->n, sizeof(double));
    tr->smooth = calloc(3 * tr->n, sizeof(double));
    if (!tr->pos || !tr->smooth)
        goto oom;
    tr->t_launch = tr->t_apex = tr->t_touchdown = tr->t_rest = tr->t_power = -1;
    uint64_t i_pow, i_apex;
    if (scan_run(r, tr, step, &i_pow, &i_apex, err, errlen) != 0)
        goto fail;
    int hop = 0;
    if (i_pow != UINT64_MAX && (hop = find_hop(r, tr, i_pow, err, errlen)) < 0)
        goto fail;
    if (!hop && find_around_apex(r, tr, i_apex, err, errlen) != 0)
        goto fail;
    tr->t_rest = tr->t1;
    if (tr->t_launch < 0)
        tr->t_launch = tr->t0;
    if (tr->t_touchdown < 0)
        tr->t_touchdown = tr->t1;
    /* direction of travel: first to last point, default +x */
    double dx = tr->pos[3 * (tr->n - 1)] - tr->pos[0],
           dy = tr->pos[3 * (tr->n - 1) + 1] - tr->pos[1];
    double d = hypot(dx, dy);
    tr->dir[0] = d > 0.05 ? dx / d : 1;
    tr->dir[1] = d > 0.05 ? dy / d : 0;
    if (smooth_path(tr) != 0)
        goto oom;
    return 0;
oom:
    snprintf(err, errlen, "out of memory");
fail:
    rr_track_free(tr);
    return -1;
}

void rr_track_free(rr_track *tr)
{
    free(tr->pos);
    free(tr->smooth);
    tr->pos = tr->smooth = NULL;
    tr->n = 0;
}

void rr_track_smooth_at(const rr_track *tr, double t, double out[3])
{
    double x = (t - tr->t0) / tr->dt;
    if (!(x > 0))
        x = 0;
    size_t i = (size_t)floor(x);
    if (i + 1 >= tr->n) {
        memcpy(out, tr->smooth + 3 * (tr->n - 1), 3 * sizeof(double));
        return;
    }
    double u = x - (double)i;
    for (int c = 0; c < 3; c++)
        out[c] = tr->smooth[3 * i + (size_t)c] * (1 - u) + tr->smooth[3 * (i + 1) + (size_t)c] * u;
}

size_t rr_track_count_at(const rr_track *tr, double t)
{
    double x = (t - tr->t0) / tr->dt;
    if (x < 0)
        return 0;
    size_t i = (size_t)floor(x + 1e-9) + 1;
    return i > tr->n ? tr->n : i;
}

/* Squared distance from p to the segment a-b. */
double rr_seg_dist2(const double p[3], const double a[3], const double b[3])
{
    double ab[3], ap[3];
    for (int i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ap[i] = p[i] - a[i];
    }
    double L2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    double u = L2 > 0 ? (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / L2 : 0;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    double d2 = 0;
    for (int i = 0; i < 3; i++) {
        double e = ap[i] - u * ab[i];
        d2 += e * e;
    }
    return d2;
}

static double dist2(const double a[3], const double b[3])
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

size_t rr_track_simplify(const double *pos, size_t n, double *kept, size_t *kept_at)
{
    size_t nk = 0, L = 0;
    kept_at[0] = 0;
    memcpy(kept, pos, 3 * sizeof *pos);
    kept_at[1] = nk = 1;
    for (size_t k = 1; k < n; k++) {
        const double *a = pos + 3 * L, *b = pos + 3 * k;
        int ok = k - L <= RR_PATH_MAX_SPAN && dist2(a, b) <= RR_PATH_MAX_M * RR_PATH_MAX_M;
        for (size_t j = L + 1; ok && j < k; j++)
            ok = rr_seg_dist2(pos + 3 * j, a, b) <= RR_PATH_TOL_M * RR_PATH_TOL_M;
        if (!ok && k - 1 > L) { /* the samples up to k - 1 fit a chord */
            L = k - 1;
            memcpy(kept + 3 * nk++, pos + 3 * L, 3 * sizeof *pos);
        }
        if ((!ok && dist2(pos + 3 * L, b) > RR_PATH_MAX_M * RR_PATH_MAX_M) || k + 1 == n) {
            L = k; /* a single step past the limit, or the end */
            memcpy(kept + 3 * nk++, b, 3 * sizeof *pos);
        }
        kept_at[k + 1] = nk;
    }
    return nk;
}
