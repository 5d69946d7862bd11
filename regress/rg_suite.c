/*
 * rg_suite.c - `rotochute regress` (rg_suite.h, docs/regress.md): for each
 * contact scene, run it with the contact event log, compare events and
 * traces with the golden, render the key moments through the renderer's
 * public API and compare them with the golden PNGs; write what failed, the
 * summaries, and with update the new goldens.
 */
#include "rc_base.h"
#include "rc_pool.h"
#include "rc_sb.h"
#include "rg_suite.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "rc_render.h"
#include "snapshot.h"
#include "rotochute.h"

#ifndef RG_SOURCE_DIR
#define RG_SOURCE_DIR "."
#endif

#define IMG_W 640
#define IMG_H 360

void rg_suite_opts_init(rg_suite_opts *o)
{
    memset(o, 0, sizeof *o);
    o->scenes_dir = RG_SOURCE_DIR "/scenes/contact";
    o->golden_dir = RG_SOURCE_DIR "/tests/golden/contact";
    o->out_dir = "out/regress";
    o->jobs = 1;
    o->clips = 1;
    o->time_s = -1;
}

static int mkdirs(const char *path)
{
    return rc_mkdir_p(path, NULL, 0);
}

static void add_failure(rg_scene_result *r, const char *kind, const char *what, const char *fmt,
                        ...) __attribute__((format(printf, 4, 5)));
static void add_failure(rg_scene_result *r, const char *kind, const char *what, const char *fmt,
                        ...)
{
    rg_failure *f = realloc(r->fail, (size_t)(r->n_fail + 1) * sizeof *f);
    if (!f)
        return;
    r->fail = f;
    f += r->n_fail++;
    snprintf(f->kind, sizeof f->kind, "%s", kind);
    snprintf(f->what, sizeof f->what, "%s", what);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->text, sizeof f->text, fmt, ap);
    va_end(ap);
}

/* file-name form of a moment label: "stick#2" -> "stick-2" */
static void moment_file(const char *moment, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s", moment);
    for (char *p = buf; *p; p++)
        if (*p == '#')
            *p = '-';
}

static int copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb");
    if (!a)
        return -1;
    rc_out *part = rc_out_open(to, 0, NULL, 0);
    FILE *b = part ? rc_out_fp(part) : NULL;
    if (!b) {
        fclose(a);
        return -1;
    }
    char buf[65536];
    size_t n;
    int ok = 1;
    while ((n = fread(buf, 1, sizeof buf, a)) > 0)
        ok &= fwrite(buf, 1, n, b) == n;
    ok &= !ferror(a);
    fclose(a);
    if (!ok) {
        rc_out_abort(part);
        return -1;
    }
    return rc_out_commit(part, NULL, 0);
}

/* ---- one scene -------------------------------------------------------------- */
typedef struct job {
    const rg_suite_opts *o;
    rc_scene *scene;
    rg_scene_result *res;
} job;

/* Renders camera cam at the given times into dir (t_%09.4f.png names). */
static int render_stills(const char *snap, const char *cam, const double *times, int n,
                         const char *dir, const char *assets, char *err, size_t errlen)
{
    rc_render_opts ro;
    if (rc_render_opts_frames(&ro, cam, IMG_W, IMG_H, dir, times, n) != 0) {
        snprintf(err, errlen, "unknown camera '%s'", cam);
        return 2;
    }
    ro.assets_dir = assets;
    return rc_render(snap, &ro, err, errlen);
}

/* The time a key moment is drawn at: the first snapshot at or after the
 * event (plus 0.1 us, safely past that frame's time stamp).  The renderer
 * takes a time's contacts from the frame at or before it, and an event falls
 * between two frames, so a still at the event's own time would show the
 * contacts of the frame before it: none, at a touchdown. */
static double still_time(double t_event, double rate_hz)
{
    return ceil(t_event * rate_hz - 1e-6) / rate_hz + 1e-7;
}

static void still_path(const char *dir, double t, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s/t_%09.4f.png", dir, t);
}

int rg_make_clip(const char *path, const rg_golden *g, const char *snapshots,
                 const rc_trace_row *rows, size_t n, const rg_trace_result *tr, const char *work,
                 const char *assets, char *err, size_t errlen);

/* The window a new golden records: from 0.1 s before the first touchdown
 * to 0.2 s after rest, at most 3 s after the touchdown. */
static void new_window(const rc_contact_log *log, double w[2])
{
    const rc_contact_event *td = rg_find_event(log->ev, log->n_ev, RC_EV_TOUCHDOWN, 1);
    const rc_contact_event *rest = rg_find_event(log->ev, log->n_ev, RC_EV_REST, 1);
    double t_end = log->rows[log->n_rows - 1].t_s;
    double t0 = td ? td->t_s : 0;
    w[0] = fmax(0, floor((t0 - 0.1) * 100) / 100);
    double t1 = rest ? rest->t_s + 0.2 : t_end;
    t1 = fmin(t1, t0 + 3.0);
    w[1] = fmin(ceil(t1 * 100) / 100, floor(t_end * 100) / 100);
    if (!(w[1] > w[0]))
        w[1] = w[0] + 0.01;
}

/* A scene's run: its contact log and its golden (or, with --update and no
 * golden, the defaults of a new one, in gnew).  0, or -1 with res->error. */
static int run_and_load(job *j, const char *rundir, const char *gdir, rc_contact_log *log,
                        rg_golden *g, rg_golden *gnew)
{
    const rg_suite_opts *o = j->o;
    rg_scene_result *res = j->res;
    char err[1024] = "";
    if (mkdirs(rundir)) {
        snprintf(res->error, sizeof res->error, "%s: cannot create: %s", rundir, strerror(errno));
        return -1;
    }
    rc_run_options ro = {.out_dir = rundir,
                         .write_history = 0,
                         .write_snapshots = 1,
                         .quiet = 1,
                         .contact_log = log,
                         .assets_dir = o->assets_dir};
    rc_summary sum;
    rc_error e;
    if (rc_run(j->scene, &ro, &sum, &e)) {
        snprintf(res->error, sizeof res->error, "run failed: %s", e.msg);
        return -1;
    }
    if (rc_contact_log_finish(log) || log->n_rows < 2) {
        snprintf(res->error, sizeof res->error, "the contact log is incomplete (out of memory)");
        return -1;
    }
    int gl = rg_golden_load(g, gdir, err, sizeof err);
    if (gl < 0) {
        snprintf(res->error, sizeof res->error, "%s", err);
        return -1;
    }
    res->have_golden = gl == 0;
    if (!res->have_golden && !o->update) {
        snprintf(res->error, sizeof res->error,
                 "no golden in %s; bless one with `rotochute regress --update --scene %s`", gdir,
                 res->name);
        return -1;
    }
    if (!res->have_golden)
        rg_golden_defaults(gnew, res->name, log->ev, log->n_ev);
    return 0;
}

/* The failures of the events and traces against golden g. */
static void check_traces(rg_scene_result *res, const rg_golden *g, const rc_contact_log *log)
{
    rg_compare_traces(g, log->rows, log->n_rows, log->ev, log->n_ev, &res->tr);
    for (int i = 0; i < res->tr.n_events; i++) {
        const rg_event_result *v = &res->tr.ev[i];
        char what[96];
        if (!v->found) {
            add_failure(res, "event", v->label,
                        "%s: missing (golden at t = %.4f s); the run has no such event", v->label,
                        v->t_expected);
            continue;
        }
        if (!v->time_ok) {
            snprintf(what, sizeof what, "%s time", v->label);
            add_failure(res, "event", what,
                        "%s at t = %.4f s, golden %.4f s: shifted %+.4f s (relative to the "
                        "first touchdown), allowed +-%.4f s",
                        v->label, v->t_actual, v->t_expected, v->t_actual - v->t_expected,
                        v->t_allowed);
        }
        if (v->has_value && !v->value_ok) {
            snprintf(what, sizeof what, "%s value", v->label);
            add_failure(res, "event", what,
                        "%s depth %.4f mm, golden %.4f mm: %+.4f mm (%+.1f %%), allowed "
                        "+-%.4f mm",
                        v->label, v->v_actual * 1e3, v->v_expected * 1e3,
                        (v->v_actual - v->v_expected) * 1e3,
                        100 * (v->v_actual - v->v_expected) / v->v_expected, v->v_allowed * 1e3);
        }
    }
    for (int q = 0; q < RC_TR_COUNT; q++) {
        const rg_quantity_result *v = &res->tr.q[q];
        if (!v->n_fail)
            continue;
        add_failure(res, "trace", rc_trace_name(q),
                    "%s: %ld of %ld samples out of tolerance; worst at t = %.3f s: "
                    "expected %.5g, actual %.5g%s%s, allowed +-%.3g, beyond by %.3g",
                    rc_trace_name(q), v->n_fail, v->n_samples, v->worst_t, v->worst_expected,
                    v->worst_actual, strcmp(rc_trace_unit(q), "-") ? " " : "",
                    strcmp(rc_trace_unit(q), "-") ? rc_trace_unit(q) : "", v->worst_allowed,
                    v->worst);
    }
}

/* The key moments of spec at the run's own event times, drawn by the
 * contact and side cameras into DIR/frames_CAMERA.  0, or -1 with
 * res->error. */
static int render_images(job *j, const rg_golden *spec, const rc_contact_log *log, const char *dir,
                         const char *snap)
{
    rg_scene_result *res = j->res;
    char err[1024] = "";
    res->n_images = spec->n_images;
    double rate_hz = 0;
    {
        char msg[512];
        rc_snap_reader *rd = rc_snap_reader_open(snap, msg, sizeof msg);
        if (!rd) {
            snprintf(res->error, sizeof res->error, "%.500s", msg);
            return -1;
        }
        rate_hz = rc_snap_reader_header(rd)->rate_hz;
        rc_snap_reader_close(rd);
    }
    for (int cam = 0; cam < 2; cam++) {
        const char *cname = cam ? "side" : "contact";
        double times[RG_MAX_IMAGES];
        int nt = 0;
        for (int i = 0; i < spec->n_images; i++) {
            rg_image_outcome *io = &res->img[i];
            io->spec = spec->img[i];
            if (strcmp(io->spec.camera, cname))
                continue;
            int kind, index;
            rg_event_label_parse(io->spec.moment, &kind, &index);
            const rc_contact_event *ev = rg_find_event(log->ev, log->n_ev, kind, index);
            io->found = ev != NULL;
            io->t_actual = ev ? still_time(ev->t_s, rate_hz) : NAN;
            if (ev)
                times[nt++] = io->t_actual;
        }
        if (nt == 0)
            continue;
        char fdir[RG_PATH + 16];
        snprintf(fdir, sizeof fdir, "%s/frames_%s", dir, cname);
        if (mkdirs(fdir)) {
            snprintf(res->error, sizeof res->error, "%s: cannot create", fdir);
            return -1;
        }
        if (render_stills(snap, cname, times, nt, fdir, j->o->assets_dir, err, sizeof err)) {
            snprintf(res->error, sizeof res->error, "render (%s camera): %s", cname, err);
            return -1;
        }
    }
    return 0;
}

/* Image i against its golden PNG in gdir; on a failure the expected, actual
 * and difference images into dir.  0, or -1 with res->error. */
static int compare_image(rg_scene_result *res, int i, const char *dir, const char *gdir)
{
    rg_image_outcome *io = &res->img[i];
    char err[1024] = "";
    char mf[RG_NAME], fdir[RG_PATH + 16], label[RG_NAME + 24], cam[16], mo[RG_NAME];
    /* copies: the paths written below live in the same result */
    snprintf(cam, sizeof cam, "%s", io->spec.camera);
    snprintf(mo, sizeof mo, "%s", io->spec.moment);
    moment_file(mo, mf, sizeof mf);
    snprintf(label, sizeof label, "%s@%s", cam, mo);
    snprintf(fdir, sizeof fdir, "%s/frames_%s", dir, cam);
    if (!io->found) {
        snprintf(io->note, sizeof io->note, "no %s event in the run", mo);
        if (res->have_golden)
            add_failure(res, "image", label, "%s: not rendered, the run has no %s event", label,
                        mo);
        return 0;
    }
    char act[RG_PATH + 64];
    still_path(fdir, io->t_actual, act, sizeof act);
    if (!res->have_golden)
        return 0;
    char expf[RG_PATH + 128];
    snprintf(expf, sizeof expf, "%s/%s_%s.png", gdir, cam, mf);
    rg_image a, b;
    if (rg_image_load_png(expf, &a, err, sizeof err)) {
        add_failure(res, "image", label, "%s: %s", label, err);
        return 0;
    }
    if (rg_image_load_png(act, &b, err, sizeof err)) {
        rg_image_free(&a);
        snprintf(res->error, sizeof res->error, "%s", err);
        return -1;
    }
    int r = 0;
    uint8_t *diff = malloc((size_t)a.w * (size_t)a.h * 3 + 1);
    rg_image_opts io_opts;
    rg_image_opts_init(&io_opts);
    io_opts.threshold = io->spec.threshold;
    if (!diff || rg_image_compare(&a, &b, &io_opts, diff, &io->r, err, sizeof err)) {
        add_failure(res, "image", label, "%s: %s", label, diff ? err : "out of memory");
        goto out;
    }
    io->pass = io->r.diff_fraction <= io->spec.max_diff_fraction && io->r.ssim >= io->spec.min_ssim;
    if (io->pass)
        goto out;
    add_failure(res, "image", label,
                "%s (t = %.4f s): %ld pixels differ (%.4f %%, allowed %.4f %%) in "
                "x %d-%d, y %d-%d; %ld anti-aliased not counted; SSIM %.4f (min %.4f)",
                label, io->t_actual, io->r.n_diff, 100 * io->r.diff_fraction,
                100 * io->spec.max_diff_fraction, io->r.bbox[0], io->r.bbox[2], io->r.bbox[1],
                io->r.bbox[3], io->r.n_aa, io->r.ssim, io->spec.min_ssim);
    snprintf(io->expected, sizeof io->expected, "%s/expected_%s_%s.png", dir, cam, mf);
    snprintf(io->actual, sizeof io->actual, "%s/actual_%s_%s.png", dir, cam, mf);
    snprintf(io->diff, sizeof io->diff, "%s/diff_%s_%s.png", dir, cam, mf);
    rg_image d = {a.w, a.h, diff};
    if (copy_file(expf, io->expected) || copy_file(act, io->actual) ||
        rg_image_save_png(io->diff, &d, err, sizeof err)) {
        snprintf(res->error, sizeof res->error, "%s: cannot write the failure images", dir);
        r = -1;
    }
out:
    rg_image_free(&a);
    rg_image_free(&b);
    free(diff);
    return r;
}

/* A failed scene's trace plot and (unless --update or --no-clips) clip. */
static void failure_pictures(job *j, const rg_golden *g, const rc_contact_log *log, const char *dir,
                             const char *snap)
{
    rg_scene_result *res = j->res;
    char err[1024] = "";
    snprintf(res->plot, sizeof res->plot, "%s/traces.png", dir);
    if (rg_plot_traces(res->plot, g, log->rows, log->n_rows, &res->tr, err, sizeof err))
        res->plot[0] = 0;
    if (j->o->clips && !j->o->update) {
        snprintf(res->clip, sizeof res->clip, "%s/clip.mp4", dir);
        if (rg_make_clip(res->clip, g, snap, log->rows, log->n_rows, &res->tr, dir,
                         j->o->assets_dir, err, sizeof err)) {
            fprintf(stderr, "rotochute regress: %s: no clip: %s\n", res->name, err);
            res->clip[0] = 0;
        }
    }
}

/* --update with a golden g: its events at the run's times (those the run
 * no longer has dropped), into gnew. */
static void moved_events(const rg_scene_result *res, const rg_golden *g, const rc_contact_log *log,
                         rg_golden *gnew)
{
    *gnew = *g;
    gnew->rows = NULL;
    gnew->n_rows = 0;
    for (int i = 0; i < gnew->n_events; i++) {
        rg_event_spec *s = &gnew->ev[i];
        const rc_contact_event *a = rg_find_event(log->ev, log->n_ev, s->kind, s->index);
        if (!a)
            continue; /* dropped below */
        s->t_s = a->t_s;
        if (s->kind == RC_EV_MAX_PENETRATION)
            s->value = a->value;
    }
    int w = 0;
    for (int i = 0; i < gnew->n_events; i++)
        if (res->tr.ev[i].found)
            gnew->ev[w++] = gnew->ev[i];
    gnew->n_events = w;
}

/* The lines of M as res->moved: 0, or -1 with res->error when out of memory. */
static int moved_text(rg_scene_result *res, rc_sb *m)
{
    res->moved = rc_sb_take(m);
    if (res->moved)
        return 0;
    snprintf(res->error, sizeof res->error, "out of memory listing what moved");
    return -1;
}

/* --update: what moved against golden g, as lines of res->moved.  0, or -1
 * with res->error. */
static int describe_moves(rg_scene_result *res, const rg_golden *g, const rg_golden *gnew)
{
    rc_sb m = {0};
    if (!res->have_golden) {
        rc_sb_printf(&m, "  new golden: %d events, %d images, %zu trace rows over %.2f-%.2f s\n",
                     gnew->n_events, gnew->n_images, gnew->n_rows, gnew->window[0],
                     gnew->window[1]);
        return moved_text(res, &m);
    }
    for (int i = 0; i < res->n_fail; i++)
        rc_sb_printf(&m, "  %s\n", res->fail[i].text);
    /* and what moved within its tolerance, by how much */
    char line[1024] = "";
    size_t len = 0;
    for (int i = 0; i < res->tr.n_events; i++) {
        const rg_event_result *v = &res->tr.ev[i];
        /* shifts below 0.05 ms are not moves */
        if (v->found && v->time_ok && fabs(v->t_actual - v->t_expected) >= 5e-5 && len < 900)
            len += (size_t)snprintf(line + len, sizeof line - len, "%s%s %+.4f s", len ? ", " : "",
                                    v->label, v->t_actual - v->t_expected);
    }
    for (int q = 0; q < RC_TR_COUNT; q++) {
        const rg_quantity_result *v = &res->tr.q[q];
        /* nor below 1 % of its absolute tolerance (the traces' six
         * significant digits) */
        if (!v->n_fail && v->max_abs_diff > 0.01 * g->tol[q].abs && len < 900)
            len += (size_t)snprintf(line + len, sizeof line - len, "%s%s by <= %.3g%s%s",
                                    len ? ", " : "", rc_trace_name(q), v->max_abs_diff,
                                    strcmp(rc_trace_unit(q), "-") ? " " : "",
                                    strcmp(rc_trace_unit(q), "-") ? rc_trace_unit(q) : "");
    }
    if (len)
        rc_sb_printf(&m, "  within tolerance: %s\n", line);
    else if (!res->n_fail)
        rc_sb_printf(&m, "  unchanged\n");
    /* every image that moved at all, even within tolerance */
    for (int i = 0; i < res->n_images; i++) {
        const rg_image_outcome *io = &res->img[i];
        if (io->found && io->pass && (io->r.n_diff || io->r.n_aa))
            rc_sb_printf(&m, "  %s@%s: %ld pixels moved (%ld anti-aliased), within tolerance\n",
                         io->spec.camera, io->spec.moment, io->r.n_diff, io->r.n_aa);
    }
    return moved_text(res, &m);
}

/* --update: the new golden (events, window, traces, images) into gdir.  0,
 * or -1 with res->error. */
static int bless(rg_scene_result *res, const rg_golden *g, rg_golden *gnew,
                 const rc_contact_log *log, const char *dir, const char *gdir)
{
    char err[1024] = "";
    if (res->have_golden)
        moved_events(res, g, log, gnew);
    /* the window follows the events: shift it with the first touchdown */
    new_window(log, gnew->window);
    if (mkdirs(gdir) || rg_golden_set_traces(gnew, log->rows, log->n_rows)) {
        snprintf(res->error, sizeof res->error, "%s: cannot make the golden", gdir);
        return -1;
    }
    int nimg = 0;
    for (int i = 0; i < res->n_images; i++) {
        rg_image_outcome *io = &res->img[i];
        if (!io->found)
            continue;
        char mf[RG_NAME], fdir[RG_PATH + 16], act[RG_PATH + 64], to[RG_PATH + 128];
        moment_file(io->spec.moment, mf, sizeof mf);
        snprintf(fdir, sizeof fdir, "%s/frames_%s", dir, io->spec.camera);
        still_path(fdir, io->t_actual, act, sizeof act);
        snprintf(to, sizeof to, "%s/%s_%s.png", gdir, io->spec.camera, mf);
        if (copy_file(act, to)) {
            snprintf(res->error, sizeof res->error, "%s: cannot write", to);
            return -1;
        }
        gnew->img[nimg++] = io->spec;
    }
    gnew->n_images = nimg;
    if (rg_golden_save(gnew, gdir, err, sizeof err)) {
        snprintf(res->error, sizeof res->error, "%s", err);
        return -1;
    }
    return describe_moves(res, g, gnew);
}

static void run_scene(job *j)
{
    const rg_suite_opts *o = j->o;
    rg_scene_result *res = j->res;
    struct timespec w0, w1;
    clock_gettime(CLOCK_MONOTONIC, &w0);
    char dir[512], rundir[520], gdir[512];
    snprintf(dir, sizeof dir, "%s/%s", o->out_dir, res->name);
    snprintf(rundir, sizeof rundir, "%s/run", dir);
    snprintf(gdir, sizeof gdir, "%s/%s", o->golden_dir, res->name);
    rc_contact_log log;
    rc_contact_log_init(&log);
    rg_golden g, gnew;
    memset(&g, 0, sizeof g);
    memset(&gnew, 0, sizeof gnew);
    res->status = RG_ERROR;
    if (run_and_load(j, rundir, gdir, &log, &g, &gnew) != 0)
        goto done;
    if (res->have_golden)
        check_traces(res, &g, &log);
    /* images: the key moments at the actual run's own event times */
    char snap[RG_PATH + 32];
    snprintf(snap, sizeof snap, "%s/snapshots.rcs", rundir);
    if (render_images(j, res->have_golden ? &g : &gnew, &log, dir, snap) != 0)
        goto done;
    for (int i = 0; i < res->n_images; i++)
        if (compare_image(res, i, dir, gdir) != 0)
            goto done;
    res->status = res->n_fail ? RG_FAIL : RG_PASS;
    if (res->have_golden && res->n_fail)
        failure_pictures(j, &g, &log, dir, snap);
    if (o->update) {
        res->status = RG_ERROR;
        if (bless(res, &g, &gnew, &log, dir, gdir) != 0)
            goto done;
        res->status = RG_UPDATED;
    }
done:
    clock_gettime(CLOCK_MONOTONIC, &w1);
    res->seconds = (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec);
    rg_golden_free(&g);
    rg_golden_free(&gnew);
    rc_contact_log_free(&log);
}

/* ---- the pool (rc_pool_run) ----------------------------------------------- */
typedef struct pool {
    job *jobs;
    pthread_mutex_t mu; /* one status line at a time */
    int quiet;
} pool;

static int run_one(size_t i, void *user)
{
    pool *p = user;
    run_scene(&p->jobs[i]);
    if (!p->quiet) {
        pthread_mutex_lock(&p->mu);
        const rg_scene_result *r = p->jobs[i].res;
        static const char *const st[] = {"pass", "FAIL", "ERROR", "updated"};
        fprintf(stderr, "rotochute regress: %-18s %-7s (%.1f s)\n", r->name, st[r->status],
                r->seconds);
        pthread_mutex_unlock(&p->mu);
    }
    return 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

int rg_suite_run(const rg_suite_opts *o, char *err, size_t errlen)
{
    /* the scenes: every NAME.yaml of scenes_dir, or those asked for */
    char *names[RG_MAX_SCENES];
    int n = 0;
    if (o->n_only > 0) {
        for (int i = 0; i < o->n_only && n < RG_MAX_SCENES; i++)
            names[n++] = strdup(o->only[i]);
    } else {
        DIR *d = opendir(o->scenes_dir);
        if (!d) {
            snprintf(err, errlen, "%s: cannot open the scene directory: %s", o->scenes_dir,
                     strerror(errno));
            return 2;
        }
        struct dirent *de;
        while ((de = readdir(d)) && n < RG_MAX_SCENES) {
            size_t len = strlen(de->d_name);
            if (len > 5 && !strcmp(de->d_name + len - 5, ".yaml"))
                names[n++] = strndup(de->d_name, len - 5);
        }
        closedir(d);
        qsort(names, (size_t)n, sizeof *names, cmp_str);
        if (n == 0) {
            snprintf(err, errlen, "%s: no scenes (NAME.yaml); expected at least one",
                     o->scenes_dir);
            return 2;
        }
    }
    rg_scene_result *res = calloc((size_t)n, sizeof *res);
    job *jobs = calloc((size_t)n, sizeof *jobs);
    int status = 0;
    /* bad input first: every scene loads and takes every --set */
    for (int i = 0; i < n; i++) {
        char path[RG_PATH + 80];
        snprintf(path, sizeof path, "%s/%s.yaml", o->scenes_dir, names[i]);
        rc_error e;
        jobs[i].o = o;
        jobs[i].res = &res[i];
        snprintf(res[i].name, sizeof res[i].name, "%s", names[i]);
        jobs[i].scene = rc_scene_load(path, &e);
        if (!jobs[i].scene) {
            snprintf(err, errlen, "%s", e.msg);
            status = 2;
            goto out;
        }
        for (int k = 0; k < o->n_sets; k++)
            if (rc_scene_set_arg(jobs[i].scene, o->sets[k], &e)) {
                snprintf(err, errlen, "--set %s: %s", o->sets[k], e.msg);
                status = 2;
                goto out;
            }
        /* a malformed golden is bad input too (a missing one is not: it
         * fails the scene, or --update writes it) */
        char gdir[RG_PATH + 80], gerr[1024];
        snprintf(gdir, sizeof gdir, "%s/%s", o->golden_dir, names[i]);
        rg_golden g;
        int gl = rg_golden_load(&g, gdir, gerr, sizeof gerr);
        if (gl == 0)
            rg_golden_free(&g);
        if (gl < 0) {
            snprintf(err, errlen, "%s", gerr);
            status = 2;
            goto out;
        }
    }
    if (mkdirs(o->out_dir)) {
        snprintf(err, errlen, "%s: cannot create: %s", o->out_dir, strerror(errno));
        status = 1;
        goto out;
    }
    /* the summaries of an earlier run must not pass for this one's */
    const char *outs[3] = {"summary.json", "junit.xml", "summary.pdf"};
    for (int k = 0; k < 3; k++) {
        char p[RG_PATH + 32];
        snprintf(p, sizeof p, "%s/%s", o->out_dir, outs[k]);
        remove(p);
    }
    pool P = {.jobs = jobs, .quiet = o->quiet};
    pthread_mutex_init(&P.mu, NULL);
    rc_pool_run((size_t)n, o->jobs < 1 ? 1 : o->jobs > 64 ? 64 : o->jobs, run_one, &P);
    pthread_mutex_destroy(&P.mu);

    int n_fail = 0, n_err = 0;
    for (int i = 0; i < n; i++) {
        const rg_scene_result *r = &res[i];
        if (r->status == RG_FAIL)
            n_fail++;
        if (r->status == RG_ERROR)
            n_err++;
        if (o->quiet)
            continue;
        if (r->status == RG_ERROR)
            printf("%-18s ERROR  %s\n", r->name, r->error);
        else if (r->status == RG_UPDATED)
            printf("%-18s blessed\n%s", r->name, r->moved ? r->moved : "");
        else if (r->status == RG_FAIL) {
            printf("%-18s FAIL   %d check%s\n", r->name, r->n_fail, r->n_fail == 1 ? "" : "s");
            for (int k = 0; k < r->n_fail; k++)
                printf("    %s\n", r->fail[k].text);
        } else
            printf("%-18s pass\n", r->name);
    }
    char path[RG_PATH + 32];
    int pages = 0;
    snprintf(path, sizeof path, "%s/summary.json", o->out_dir);
    int wr = rg_write_summary_json(path, res, n, o->update, err, errlen);
    snprintf(path, sizeof path, "%s/junit.xml", o->out_dir);
    if (!wr)
        wr = rg_write_junit(path, res, n, err, errlen);
    snprintf(path, sizeof path, "%s/summary.pdf", o->out_dir);
    if (!wr)
        wr = rg_write_pdf(path, res, n, o->update, o->time_s, &pages, err, errlen);
    if (wr) {
        status = 1;
        goto out;
    }
    if (!o->quiet)
        printf("%d scene%s: %d passed, %d failed, %d errors%s; summary: %s/summary.pdf (%d pages), "
               "summary.json, junit.xml\n",
               n, n == 1 ? "" : "s", n - n_fail - n_err, n_fail, n_err,
               o->update ? " (goldens blessed)" : "", o->out_dir, pages);
    status = n_fail || n_err ? 1 : 0;
out:
    for (int i = 0; i < n; i++) {
        rc_scene_free(jobs[i].scene);
        free(res[i].fail);
        free(res[i].moved);
        free(names[i]);
    }
    free(jobs);
    free(res);
    return status;
}
