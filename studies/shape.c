/*
 * shape.c - trajectory shaping (docs/data.md C6).
 *
 * Unknowns (7): rotor speed at the end of the ramp-up and at power-off
 * (linear in between), the pulse length T, and the IM angle (azimuth for
 * "around", pitch for "over") at t = 0, T/3, 2T/3 and T, all piecewise linear
 * from power-on.  The speed history ramps up at 12,000 r/min/s and coasts down
 * after T (engine/rotor.c).
 *
 * Each candidate is flown with the obstacle removed (no contact jumps) and
 * scored on its CG path (rc_run's samples at 50 Hz), the vehicle taken as a sphere
 * of 0.2 m about the CG: d = the smallest distance from the cylinder's
 * footprint ("around": the cylinder as if infinitely tall, so the path may not
 * pass over it) or from the solid cylinder ("over"), negative inside.
 * Objective (minimised by rc_nelder_mead; exact linear penalties):
 *   J = charge_mAh + 200 max(0, 0.6 m - d)
 *     + 50 max(0, x_c + r + 1.1 m - x_rest)       land beyond the cylinder
 *     + 20 max(0, |y_rest - y_c| - r / 2)        ... behind it, not beside it
 * The starts: first NSAMPLE points of a Halton sequence over the unknowns'
 * box are flown (on two threads); Nelder-Mead then runs, four starts on
 * threads, from one start by hand, the two best samples and the previously
 * written scene when there is one (else the third best sample).  With four
 * starts by hand, three of four "over" searches stayed on the penalty
 * plateau (J ~ 600); the samples took "over" from 30 to 17 mAh.  The best point is written as a scene and flown
 * again with the real cylinder: its min_obstacle_clearance_m and contact flag
 * (real contacts in the engine) are what the scene's header reports and what
 * tests/studies/test_shape.c checks.
 */
#include "shape.h"
#include "optim.h"
#include "rc_base.h"
#include "rc_pool.h"
#include "snapshot.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NPAR 7
#define MARGIN_M 0.6
#define BODY_RADIUS_M 0.2 /* CG to the farthest hull point (F, 20 cm above it), rounded up */

typedef struct shape_ctx {
    const rc_scene *base; /* with the real cylinder */
    const char *assets;   /* rc_run_options.assets_dir */
    rc_shape_geometry cyl;
    int around;
    int evals;
    double best_j;
    double best_x[NPAR];
} shape_ctx;

int rc_shape_cylinder(const rc_scene *sc, rc_shape_geometry *g)
{
    for (int i = 0; i < rc_scene_obstacle_count(sc); i++) {
        int kind;
        double p[10];
        if (rc_scene_get_obstacle(sc, i, &kind, p) == 0 && kind == RC_OBS_CYLINDER) {
            *g = (rc_shape_geometry){.x_m = p[0], .y_m = p[1], .radius_m = p[2], .height_m = p[3]};
            return 0;
        }
    }
    return -1;
}

/* Path of `target` relative to the directory of `from_file` (both resolved
 * with realpath; the absolute path when that fails). */
static void relative_path(const char *target, const char *from_file, char *out, size_t n)
{
    char t[PATH_MAX], d[PATH_MAX], dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", from_file);
    char *sl = strrchr(dir, '/');
    if (sl)
        *sl = '\0';
    else
        snprintf(dir, sizeof dir, ".");
    if (!realpath(target, t) || !realpath(dir, d)) {
        snprintf(out, n, "%s", target);
        return;
    }
    size_t i = 0, common = 0;
    while (t[i] && d[i] && t[i] == d[i]) {
        if (t[i] == '/')
            common = i;
        i++;
    }
    if (d[i] == '\0' && t[i] == '/')
        common = i;
    out[0] = '\0';
    size_t len = 0;
    for (const char *c = d + common; *c; c++)
        if (*c == '/')
            len += (size_t)snprintf(out + len, len < n ? n - len : 0, "../");
    snprintf(out + len, len < n ? n - len : 0, "%s", t + common + 1);
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* The unknowns' box (the Halton samples span it; decode() clamps to it):
 * [w1 krpm, w2 krpm, T s, angle knots deg]. */
static void box(int around, double lo[NPAR], double hi[NPAR])
{
    const double l[3] = {1.5, 1.0, 0.6}, h[3] = {6.0, 6.0, 10.0};
    double lim = around ? 360.0 : 85.0;
    for (int i = 0; i < NPAR; i++) {
        lo[i] = i < 3 ? l[i] : -lim;
        hi[i] = i < 3 ? h[i] : lim;
    }
}

/* Decode the unknowns into the two history tables (flow syntax). */
static void decode(const double *x, int around, char *speed, size_t ns, char *angle, size_t na,
                   double *pulse)
{
    double lo[NPAR], hi[NPAR], c[NPAR];
    box(around, lo, hi);
    for (int i = 0; i < NPAR; i++)
        c[i] = clampd(x[i], lo[i], hi[i]);
    double w1 = 1000.0 * c[0], w2 = 1000.0 * c[1], T = c[2];
    double ramp = 12000.0, tr = w1 / ramp;
    if (tr > 0.5 * T)
        tr = 0.5 * T;
    snprintf(speed, ns, "[[0, 0], [%.6g, %.6g], [%.6g, %.6g]]", tr, w1, T, w2);
    snprintf(angle, na, "[[0, %.6g], [%.6g, %.6g], [%.6g, %.6g], [%.6g, %.6g]]", c[3], T / 3.0,
             c[4], 2.0 * T / 3.0, c[5], T, c[6]);
    *pulse = T;
}

typedef struct shape_eval {
    double j, clearance, charge, x_rest, y_rest, max_alt;
    int contact, code;
    char msg[256];
} shape_eval;

static rc_scene *make_scene(const rc_scene *base, const double *x, int around,
                            const rc_shape_geometry *g, rc_error *err)
{
    char speed[256], angle[512];
    double T;
    (void)g;
    decode(x, around, speed, sizeof speed, angle, sizeof angle, &T);
    rc_scene *sc = rc_scene_clone(base);
    if (!sc)
        return NULL;
    if (rc_scene_set(sc, "rotor.speed_table", speed, err) ||
        rc_scene_set(sc, around ? "vehicle.im_azimuth_deg" : "vehicle.im_pitch_deg", angle, err)) {
        rc_scene_free(sc);
        return NULL;
    }
    return sc;
}

double rc_shape_point_clearance(const rc_shape_geometry *g, int around, double x_m, double y_m,
                                double altitude_m)
{
    double dr = hypot(x_m - g->x_m, y_m - g->y_m) - g->radius_m;
    double d;
    if (around) {
        d = dr;
    } else {
        double dz = altitude_m - g->height_m;
        if (dr < 0 && dz < 0)
            d = fmax(dr, dz); /* inside: minus the depth */
        else
            d = hypot(fmax(dr, 0.0), fmax(dz, 0.0));
    }
    return d - BODY_RADIUS_M;
}

typedef struct path_min {
    const rc_shape_geometry *g;
    int around;
    double best;
} path_min;

static void path_sample(const rc_sample *s, void *user)
{
    path_min *pm = user;
    double d = rc_shape_point_clearance(pm->g, pm->around, s->x_m, s->y_m, s->altitude_m);
    if (d < pm->best)
        pm->best = d;
}

int rc_shape_fly(const rc_scene *sc, const rc_shape_geometry *g, int around, const char *assets_dir,
                 rc_summary *sum, double *clearance, rc_error *err)
{
    path_min pm = {g, around, HUGE_VAL};
    rc_run_options o = {0};
    o.history_hz = 50;
    o.quiet = 1;
    o.on_sample = path_sample;
    o.user = &pm;
    o.assets_dir = assets_dir;
    int rc = rc_run(sc, &o, sum, err);
    *clearance = rc == RC_OK ? pm.best : NAN;
    return rc;
}

static void evaluate(const rc_scene *base, const char *assets, const rc_shape_geometry *g,
                     int around, const double *x, shape_eval *e)
{
    memset(e, 0, sizeof *e);
    rc_error err = {0};
    /* optimised on the free flight (obstacle removed: no contact jumps) and the
     * path's geometric clearance; the result is verified on the real scene */
    rc_scene *sc = make_scene(base, x, around, g, &err);
    if (!sc || rc_scene_set(sc, "obstacles", "[]", &err)) {
        if (sc)
            rc_scene_free(sc);
        e->j = 1e9;
        e->code = RC_ERR_INPUT;
        snprintf(e->msg, sizeof e->msg, "%.250s", err.msg);
        return;
    }
    rc_summary sum;
    double d;
    e->code = rc_shape_fly(sc, g, around, assets, &sum, &d, &err);
    rc_scene_free(sc);
    if (e->code != RC_OK || isnan(d)) {
        e->j = 1e8;
        snprintf(e->msg, sizeof e->msg, "%.250s", err.msg);
        return;
    }
    const rc_hop_summary *h = &sum.hop[0];
    e->clearance = d;
    e->charge = h->charge_mAh;
    e->x_rest = h->launch_x_m + h->range_m;
    e->y_rest = h->launch_y_m + h->cross_range_m;
    e->max_alt = h->max_altitude_m;
    double beyond = g->x_m + g->radius_m + MARGIN_M + 0.5;
    double ytol = 0.5 * g->radius_m;
    e->j = e->charge + 200.0 * fmax(0.0, MARGIN_M - d) + 50.0 * fmax(0.0, beyond - e->x_rest) +
           20.0 * fmax(0.0, fabs(e->y_rest - g->y_m) - ytol);
}

static double objective(const double *x, void *vctx)
{
    shape_ctx *c = vctx;
    shape_eval e;
    evaluate(c->base, c->assets, &c->cyl, c->around, x, &e);
    c->evals++;
    if (e.j < c->best_j) {
        c->best_j = e.j;
        memcpy(c->best_x, x, sizeof c->best_x);
    }
    return e.j;
}

#define NSAMPLE 256
static double halton(int index, int base)
{
    double f = 1, r = 0;
    for (int i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

typedef struct sampler {
    const rc_scene *base;
    const char *assets;
    rc_shape_geometry cyl;
    int around;
    double x[NSAMPLE][NPAR], j[NSAMPLE];
} sampler;

static int run_sample(size_t i, void *user)
{
    sampler *s = user;
    shape_eval e;
    evaluate(s->base, s->assets, &s->cyl, s->around, s->x[i], &e);
    s->j[i] = e.j; /* each index written by one thread: the same whatever the order */
    return 0;
}

typedef struct start {
    shape_ctx ctx;
    double x[NPAR];
    int max_evals;
    rc_nm_result res;
} start;

static int run_start(size_t index, void *user)
{
    start *s = (start *)user + index;
    double step[NPAR] = {0.4, 0.4, 0.8, 30, 30, 30, 30};
    if (!s->ctx.around)
        for (int i = 3; i < NPAR; i++)
            step[i] = 15;
    rc_nm_options o = {.max_evals = s->max_evals, .ftol = 1e-4, .xtol = 1e-4};
    rc_nelder_mead(objective, &s->ctx, NPAR, s->x, step, &o, &s->res);
    return 0;
}

/* The unknowns of a previously written shaped scene (a warm start), or -1. */
static int warm_start(const char *path, int around, double *x)
{
    rc_error err = {0};
    rc_scene *sc = rc_scene_load(path, &err);
    if (!sc)
        return -1;
    double st[4], sv[4], at[4], av[4];
    int ns = rc_scene_get_table(sc, "rotor.speed_table", st, sv, 4);
    int na = rc_scene_get_table(sc, around ? "vehicle.im_azimuth_deg" : "vehicle.im_pitch_deg", at,
                                av, 4);
    rc_scene_free(sc);
    if (ns != 3 || na != 4) /* the tables decode() writes */
        return -1;
    x[0] = sv[1] / 1000.0;
    x[1] = sv[2] / 1000.0;
    x[2] = st[2];
    for (int k = 0; k < 4; k++)
        x[3 + k] = av[k];
    return 0;
}

/* The kind ("around" 1, "over" 0), the base scene and its cylinder; -1
 * with *err. */
static int shape_setup(const rc_shape_options *o, int *around, rc_scene **base,
                       rc_shape_geometry *g, rc_error *err)
{
    if (o->kind && !strcmp(o->kind, "around"))
        *around = 1;
    else if (o->kind && !strcmp(o->kind, "over"))
        *around = 0;
    else {
        err->code = RC_ERR_INPUT;
        snprintf(err->msg, sizeof err->msg, "--shape: '%s'; expected around or over",
                 o->kind ? o->kind : "");
        return -1;
    }
    const char *base_path = o->base ? o->base : "scenes/shaping_base.yaml";
    *base = rc_scene_load(base_path, err);
    if (!*base)
        return -1;
    if (rc_shape_cylinder(*base, g)) {
        rc_scene_free(*base);
        err->code = RC_ERR_INPUT;
        snprintf(err->msg, sizeof err->msg,
                 "%.900s: no cylinder obstacle; expected obstacles: [{type: cylinder, ...}]",
                 base_path);
        return -1;
    }
    return 0;
}

enum { NS = 4 }; /* Nelder-Mead starts */

/* The starts: start 0 by hand, the others the best points of a
 * quasi-random sample of the box ([w1 krpm, w2 krpm, T s, angle knots...])
 * flown on two threads. -1 when memory is short. */
static int pick_starts(const rc_shape_options *o, const rc_scene *base, const rc_shape_geometry *g,
                       int around, start st[NS])
{
    sampler *smp = calloc(1, sizeof *smp);
    if (!smp)
        return -1;
    smp->base = base;
    smp->assets = o->assets_dir;
    smp->cyl = *g;
    smp->around = around;
    static const int primes[NPAR] = {2, 3, 5, 7, 11, 13, 17};
    double lo[NPAR], hi[NPAR];
    box(around, lo, hi);
    for (int i = 0; i < NSAMPLE; i++)
        for (int k = 0; k < NPAR; k++)
            smp->x[i][k] = lo[k] + (hi[k] - lo[k]) * halton(i + 20, primes[k]);
    rc_pool_run(NSAMPLE, 2, run_sample, smp);
    /* start 0 by hand, from the physics: an IM azimuth sweeping from ahead-left
     * to behind curves the path around the back; a forward IM pitch tips the
     * thrust forward.  (From scratch it is the best start for "around", whose
     * box of azimuths is too large for 256 samples; the samples are for "over".) */
    static const double by_hand[2][NPAR] = {{3.5, 2.8, 5.0, 20, 20, 20, 20},
                                            {2.8, 3.1, 9.5, 120, 80, 0, -60}};
    int pick[NS];
    for (int k = 0; k < NS - 1; k++) { /* the best samples, ties to the lower index */
        int b = -1;
        for (int i = 0; i < NSAMPLE; i++) {
            int used = 0;
            for (int q = 0; q < k; q++)
                used |= pick[q] == i;
            if (!used && (b < 0 || smp->j[i] < smp->j[b]))
                b = i;
        }
        pick[k] = b;
        if (o->verbose)
            fprintf(stderr, "shape %s: start %d from sample %d, J = %.6g\n", o->kind, k + 1, b,
                    smp->j[b]);
    }
    memset(st, 0, NS * sizeof *st);
    for (int i = 0; i < NS; i++) {
        st[i].ctx.base = base;
        st[i].ctx.assets = o->assets_dir;
        st[i].ctx.cyl = *g;
        st[i].ctx.around = around;
        st[i].ctx.best_j = HUGE_VAL;
        if (i == 0)
            memcpy(st[i].x, by_hand[around], sizeof st[i].x);
        else
            memcpy(st[i].x, smp->x[pick[i - 1]], sizeof st[i].x);
        st[i].max_evals = o->max_evals > 0 ? o->max_evals : 800;
    }
    free(smp);
    return 0;
}

/* The figures of x flown with the real cylinder (what the scene's header
 * reports). */
static void fly_real(const rc_scene *base, const char *assets, const rc_shape_geometry *g,
                     int around, const double *x, shape_eval *real)
{
    rc_error e2 = {0};
    rc_scene *fin = make_scene(base, x, around, g, &e2);
    memset(real, 0, sizeof *real);
    if (!fin)
        return;
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    rc_run_options ro = {0};
    ro.quiet = 1;
    ro.assets_dir = assets;
    real->code = rc_run(fin, &ro, &sum, &e2);
    real->clearance = sum.min_obstacle_clearance_m;
    real->contact = sum.obstacle_contact;
    real->charge = sum.hop[0].charge_mAh;
    real->x_rest = sum.hop[0].launch_x_m + sum.hop[0].range_m;
    real->y_rest = sum.hop[0].launch_y_m + sum.hop[0].cross_range_m;
    real->max_alt = sum.hop[0].max_altitude_m;
    rc_scene_free(fin);
}

/* The shaped scene file: a header with the figures, the base included by a
 * path relative to it, the two history tables. */
static int write_shaped(const rc_shape_options *o, const char *out, const rc_shape_geometry *g,
                        int around, const double *x, int total, const shape_eval *opt,
                        const shape_eval *real, rc_error *err)
{
    char speed[256], angle[512];
    double T;
    decode(x, around, speed, sizeof speed, angle, sizeof angle, &T);
    /* include path of the base relative to the output file's directory */
    char inc[2048];
    relative_path(o->base ? o->base : "scenes/shaping_base.yaml", out, inc, sizeof inc);
    rc_out *of = rc_out_open(out, 0, err->msg, sizeof err->msg);
    if (!of) {
        err->code = RC_ERR_RUNTIME;
        return RC_ERR_RUNTIME;
    }
    FILE *f = rc_out_fp(of);
    fprintf(
        f,
        "# Trajectory shaping (docs/data.md C6%s): %s the %g m x %g m cylinder with\n"
        "# rotor-speed and IM-%s histories.  GENERATED by\n"
        "#   build/rotochute sweep --shape %s%s%s   (from the repository root)\n"
        "# (%d Halton samples, then Nelder-Mead over 7 knots, %d evaluations from 4 starts, "
        "objective in\n"
        "# studies/shape.c and docs/studies.md).  Do not edit by hand.\n"
        "# Result: J = %.6g; clearance %.3f m (optimised on the %s: %.3f m),\n"
        "# obstacle contact %d, rest at (%.2f, %.2f) m, max altitude %.2f m, charge %.3f mAh.\n",
        around ? "a" : "b", around ? "around the back of" : "over", 2.0 * g->radius_m, g->height_m,
        around ? "azimuth" : "pitch", around ? "around" : "over", o->base ? " --base " : "",
        o->base ? o->base : "", NSAMPLE, total, opt->j, real->clearance,
        around ? "free path vs the footprint" : "free path vs the solid", opt->clearance,
        real->contact, real->x_rest, real->y_rest, real->max_alt, real->charge);
    fprintf(f, "name: shaping_%s\ninclude: %s\nrotor:\n  speed_table: %s\nvehicle:\n  %s: %s\n",
            around ? "around" : "over", inc, speed, around ? "im_azimuth_deg" : "im_pitch_deg",
            angle);
    if (rc_out_commit(of, err->msg, sizeof err->msg) != 0) {
        err->code = RC_ERR_RUNTIME;
        return RC_ERR_RUNTIME;
    }
    return RC_OK;
}

/* Fly the written file itself: it must give the figures reported in it
 * (catches scene-file semantics that differ from rc_scene_set). */
static int verify_written(const char *out, const char *assets, const shape_eval *real,
                          rc_error *err)
{
    rc_error e2 = {0};
    rc_scene *back = rc_scene_load(out, &e2);
    if (!back)
        return RC_OK;
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    rc_run_options ro = {0};
    ro.quiet = 1;
    ro.assets_dir = assets;
    int rc2 = rc_run(back, &ro, &sum, &e2);
    rc_scene_free(back);
    if (rc2 != RC_OK || sum.obstacle_contact != real->contact ||
        fabs(sum.min_obstacle_clearance_m - real->clearance) > 1e-6) {
        err->code = RC_ERR_RUNTIME;
        snprintf(
            err->msg, sizeof err->msg,
            "%.600s: flying the written file gives clearance %.3f m, contact %d, not %.3f m, %d",
            out, sum.min_obstacle_clearance_m, sum.obstacle_contact, real->clearance,
            real->contact);
        return RC_ERR_RUNTIME;
    }
    return RC_OK;
}

int rc_shape_run(const rc_shape_options *o, rc_error *err)
{
    int around;
    rc_scene *base;
    rc_shape_geometry g;
    if (shape_setup(o, &around, &base, &g, err))
        return RC_ERR_INPUT;
    char out_dflt[256];
    snprintf(out_dflt, sizeof out_dflt, "scenes/shaping_%s.yaml", around ? "around" : "over");
    const char *out = o->out ? o->out : out_dflt;
    start st[NS];
    if (pick_starts(o, base, &g, around, st)) {
        rc_scene_free(base);
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "out of memory for the shaping samples");
        return RC_ERR_RUNTIME;
    }
    /* the scene written last time, if any, replaces the last start */
    int warm = warm_start(out, around, st[NS - 1].x) == 0;
    if (warm && o->verbose)
        fprintf(stderr, "shape %s: warm start from %s\n", o->kind, out);
    rc_pool_run(NS, NS, run_start, st);
    int b = 0, total = 0;
    for (int i = 0; i < NS; i++) {
        total += st[i].ctx.evals;
        if (o->verbose)
            fprintf(stderr, "shape %s: start %d: J = %.6g after %d evaluations\n", o->kind, i,
                    st[i].ctx.best_j, st[i].ctx.evals);
        if (st[i].ctx.best_j < st[b].ctx.best_j)
            b = i;
    }
    const double *x = st[b].ctx.best_x;
    shape_eval real, opt;
    evaluate(base, o->assets_dir, &g, around, x, &opt);
    fly_real(base, o->assets_dir, &g, around, x,
             &real); /* the committed scene has the real cylinder */
    int rc = write_shaped(o, out, &g, around, x, total, &opt, &real, err);
    rc_scene_free(base);
    if (rc != RC_OK)
        return rc;
    if (o->verbose)
        fprintf(stderr,
                "shape %s: wrote %s: clearance %.3f m, contact %d, rest (%.2f, %.2f) m, alt %.2f "
                "m, charge %.3f mAh\n",
                o->kind, out, real.clearance, real.contact, real.x_rest, real.y_rest, real.max_alt,
                real.charge);
    if (verify_written(out, o->assets_dir, &real, err) != RC_OK)
        return RC_ERR_RUNTIME;
    if (real.code == RC_OK && !real.contact && real.clearance > 0)
        return RC_OK;
    err->code = RC_ERR_RUNTIME;
    snprintf(err->msg, sizeof err->msg,
             "%.600s written, but the best path found does not clear the cylinder (clearance %.3f "
             "m, contact %d); "
             "try more --evals",
             out, real.clearance, real.contact);
    return RC_ERR_RUNTIME;
}
