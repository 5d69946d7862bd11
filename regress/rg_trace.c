/*
 * rg_trace.c - golden files of the contact scenes and the event-aligned
 * trace comparator (rg_trace.h, docs/regress.md).
 */
#include "rg_trace.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rc_base.h"
#include "rg_image.h"
#include "rc_csv.h"
#include "rp_json.h"

/* pose columns after the quantities in traces.csv */
static const char *const pose_cols[5] = {"z_m", "qw", "qx", "qy", "qz"};

void rg_event_label(int kind, int index, char *buf, size_t cap)
{
    if (index <= 1)
        snprintf(buf, cap, "%s", rc_event_kind_name(kind));
    else
        snprintf(buf, cap, "%s#%d", rc_event_kind_name(kind), index);
}

int rg_event_label_parse(const char *label, int *kind, int *index)
{
    char name[RG_NAME];
    const char *hash = strchr(label, '#');
    size_t len = hash ? (size_t)(hash - label) : strlen(label);
    if (len == 0 || len >= sizeof name)
        return -1;
    memcpy(name, label, len);
    name[len] = 0;
    *kind = rc_event_kind_parse(name);
    *index = 1;
    if (hash) {
        char *end;
        long v = strtol(hash + 1, &end, 10);
        if (*end || v < 1 || v > 100000)
            return -1;
        *index = (int)v;
    }
    return *kind < 0 ? -1 : 0;
}

const rc_contact_event *rg_find_event(const rc_contact_event *ev, size_t n, int kind, int index)
{
    for (size_t i = 0; i < n; i++)
        if (ev[i].kind == kind && ev[i].index == index)
            return &ev[i];
    return NULL;
}

/* default tolerances per quantity: {abs, rel} (docs/regress.md) */
static const rg_tol default_tol[RC_TR_COUNT] = {
    [RC_TR_CONTACTS] = {2, 0.1},      [RC_TR_STICK] = {3, 0.2},
    [RC_TR_SLIP] = {3, 0.2},          [RC_TR_NORMAL_N] = {0.05, 0.05},
    [RC_TR_FRICTION_N] = {0.05, 0.1}, [RC_TR_PEN_MM] = {0.3, 0.05},
    [RC_TR_HEIGHT_M] = {0.002, 0.02}, [RC_TR_TILT_DEG] = {1.0, 0.05},
    [RC_TR_X_M] = {0.005, 0.02},      [RC_TR_Y_M] = {0.005, 0.02},
    [RC_TR_SPEED_MPS] = {0.02, 0.05}, [RC_TR_RATE_DPS] = {5, 0.1},
};

static void default_event_tol(int kind, rg_tol *t, rg_tol *v)
{
    *v = (rg_tol){0, 0};
    switch (kind) {
    case RC_EV_TOUCHDOWN:
        *t = (rg_tol){0.004, 0.01};
        break;
    case RC_EV_MAX_PENETRATION:
        *t = (rg_tol){0.006, 0.02};
        *v = (rg_tol){0.0002, 0.05};
        break;
    case RC_EV_LIFTOFF:
        *t = (rg_tol){0.006, 0.02};
        break;
    case RC_EV_STICK:
        *t = (rg_tol){0.01, 0.05};
        break;
    default:
        *t = (rg_tol){0.2, 0.1};
        break; /* rest */
    }
}

void rg_golden_defaults(rg_golden *g, const char *scene, const rc_contact_event *ev, size_t nev)
{
    memset(g, 0, sizeof *g);
    snprintf(g->scene, sizeof g->scene, "%s", scene);
    g->trace_hz = 100;
    g->slack_s = 0.004;
    memcpy(g->tol, default_tol, sizeof g->tol);
    for (int k = 0; k < RC_EV_COUNT && g->n_events < RG_MAX_EVENTS; k++) {
        const rc_contact_event *e = rg_find_event(ev, nev, k, 1);
        if (!e)
            continue;
        rg_event_spec *s = &g->ev[g->n_events++];
        s->kind = k;
        s->index = 1;
        s->t_s = e->t_s;
        s->value = k == RC_EV_MAX_PENETRATION ? e->value : 0;
        default_event_tol(k, &s->t_tol, &s->v_tol);
    }
    static const int moments[3] = {RC_EV_TOUCHDOWN, RC_EV_MAX_PENETRATION, RC_EV_REST};
    static const char *const cams[2] = {"contact", "side"};
    rg_image_opts io;
    rg_image_opts_init(&io);
    for (int m = 0; m < 3; m++) {
        if (!rg_find_event(ev, nev, moments[m], 1))
            continue;
        for (int c = 0; c < 2; c++) {
            rg_image_spec *s = &g->img[g->n_images++];
            snprintf(s->moment, sizeof s->moment, "%s", rc_event_kind_name(moments[m]));
            snprintf(s->camera, sizeof s->camera, "%s", cams[c]);
            s->threshold = io.threshold; /* the comparator's default */
            s->max_diff_fraction = 0.001;
            s->min_ssim = 0.98;
        }
    }
}

void rg_golden_free(rg_golden *g)
{
    free(g->rows);
    g->rows = NULL;
    g->n_rows = 0;
}

/* the row before or at t */
static size_t row_index(const rc_trace_row *rows, size_t n, double t)
{
    size_t lo = 0, hi = n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (rows[mid].t_s <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double rg_rows_at(const rc_trace_row *rows, size_t n, int q, double t)
{
    if (n == 0)
        return NAN;
    if (t <= rows[0].t_s)
        return rows[0].v[q];
    if (t >= rows[n - 1].t_s)
        return rows[n - 1].v[q];
    size_t lo = row_index(rows, n, t), hi = lo + 1; /* rows[lo].t <= t < rows[hi].t */
    double u = (t - rows[lo].t_s) / (rows[hi].t_s - rows[lo].t_s);
    return rows[lo].v[q] + (rows[hi].v[q] - rows[lo].v[q]) * u;
}

int rg_golden_set_traces(rg_golden *g, const rc_trace_row *rows, size_t n)
{
    free(g->rows);
    g->rows = NULL;
    g->n_rows = 0;
    if (n == 0 || !(g->trace_hz > 0) || !(g->window[1] > g->window[0]))
        return -1;
    size_t m = (size_t)floor((g->window[1] - g->window[0]) * g->trace_hz + 1e-9) + 1;
    g->rows = calloc(m, sizeof *g->rows);
    if (!g->rows)
        return -1;
    for (size_t i = 0; i < m; i++) {
        double t = g->window[0] + (double)i / g->trace_hz;
        rc_trace_row *r = &g->rows[i];
        r->t_s = t;
        for (int q = 0; q < RC_TR_COUNT; q++)
            r->v[q] = rg_rows_at(rows, n, q, t);
        /* the pose of the nearest step (for redrawing; no interpolation of
         * the attitude needed at step resolution) */
        size_t k = row_index(rows, n, t);
        if (k + 1 < n && rows[k + 1].t_s - t < t - rows[k].t_s)
            k++;
        memcpy(r->quat, rows[k].quat, sizeof r->quat);
        r->z_m = rows[k].z_m;
    }
    g->n_rows = m;
    return 0;
}

/* ---- files ---------------------------------------------------------------- */
/* through a temporary renamed into place (rc_base.h) */
static FILE *open_part(const char *path, rc_out **part, char *err, size_t errlen)
{
    *part = rc_out_open(path, 0, err, errlen);
    return *part ? rc_out_fp(*part) : NULL;
}

static int commit(FILE *fp, rc_out *part, const char *path, char *err, size_t errlen)
{
    (void)fp;
    (void)path;
    return rc_out_commit(part, err, errlen);
}

int rg_golden_save(const rg_golden *g, const char *dir, char *err, size_t errlen)
{
    char path[2048];
    rc_out *part;
    snprintf(path, sizeof path, "%s/traces.csv", dir);
    FILE *fp = open_part(path, &part, err, errlen);
    if (!fp)
        return -1;
    fprintf(fp, "t_s");
    for (int q = 0; q < RC_TR_COUNT; q++)
        fprintf(fp, ",%s", rc_trace_name(q));
    for (int k = 0; k < 5; k++)
        fprintf(fp, ",%s", pose_cols[k]);
    fputc('\n', fp);
    for (size_t i = 0; i < g->n_rows; i++) {
        const rc_trace_row *r = &g->rows[i];
        fprintf(fp, "%.4f", r->t_s);
        for (int q = 0; q < RC_TR_COUNT; q++)
            fprintf(fp, ",%.6g", fabs(r->v[q]) < 1e-12 ? 0.0 : r->v[q]);
        fprintf(fp, ",%.6g,%.6f,%.6f,%.6f,%.6f\n", r->z_m, r->quat[0], r->quat[1], r->quat[2],
                r->quat[3]);
    }
    if (commit(fp, part, path, err, errlen))
        return -1;

    snprintf(path, sizeof path, "%s/golden.json", dir);
    fp = open_part(path, &part, err, errlen);
    if (!fp)
        return -1;
    fprintf(fp, "{\n  \"format\": 1,\n  \"scene\": \"%s\",\n", g->scene);
    fprintf(fp, "  \"trace_hz\": %g,\n  \"window_s\": [%.4f, %.4f],\n  \"slack_s\": %g,\n",
            g->trace_hz, g->window[0], g->window[1], g->slack_s);
    fprintf(fp, "  \"tolerances\": {\n");
    for (int q = 0; q < RC_TR_COUNT; q++)
        fprintf(fp, "    \"%s\": {\"abs\": %g, \"rel\": %g}%s\n", rc_trace_name(q), g->tol[q].abs,
                g->tol[q].rel, q + 1 < RC_TR_COUNT ? "," : "");
    fprintf(fp, "  },\n  \"events\": [\n");
    for (int i = 0; i < g->n_events; i++) {
        const rg_event_spec *e = &g->ev[i];
        char label[RG_NAME];
        rg_event_label(e->kind, e->index, label, sizeof label);
        fprintf(fp, "    {\"event\": \"%s\", \"t_s\": %.6f, \"t_abs_s\": %g, \"t_rel\": %g", label,
                e->t_s, e->t_tol.abs, e->t_tol.rel);
        if (e->kind == RC_EV_MAX_PENETRATION)
            fprintf(fp, ", \"value\": %.6g, \"value_abs\": %g, \"value_rel\": %g", e->value,
                    e->v_tol.abs, e->v_tol.rel);
        fprintf(fp, "}%s\n", i + 1 < g->n_events ? "," : "");
    }
    fprintf(fp, "  ],\n  \"images\": [\n");
    for (int i = 0; i < g->n_images; i++) {
        const rg_image_spec *s = &g->img[i];
        fprintf(fp,
                "    {\"moment\": \"%s\", \"camera\": \"%s\", \"threshold\": %g, "
                "\"max_diff_fraction\": %g, \"min_ssim\": %g}%s\n",
                s->moment, s->camera, s->threshold, s->max_diff_fraction, s->min_ssim,
                i + 1 < g->n_images ? "," : "");
    }
    fprintf(fp, "  ]\n}\n");
    return commit(fp, part, path, err, errlen);
}

static int bad(char *err, size_t errlen, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* "PATH: what is wrong; expected ...": -1 */
static int bad(char *err, size_t errlen, const char *path, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(err, errlen, "%s: %s", path, what);
    return -1;
}

static int read_tol(const rp_json *o, const char *ka, const char *kr, rg_tol *t)
{
    const rp_json *a = rp_json_get(o, ka), *r = rp_json_get(o, kr);
    if (!a || !r || a->type != RP_JNUM || r->type != RP_JNUM || !(a->num >= 0) || !(r->num >= 0))
        return -1;
    t->abs = a->num;
    t->rel = r->num;
    return 0;
}

/* golden.json's scene, rates, window and tolerances: 0 or -1 with err. */
static int read_header(const rp_json *j, rg_golden *g, const char *path, char *err, size_t errlen)
{
    snprintf(g->scene, sizeof g->scene, "%s", rp_json_str(j, "scene", ""));
    g->trace_hz = rp_json_num(j, "trace_hz", NAN);
    g->slack_s = rp_json_num(j, "slack_s", NAN);
    if (!g->scene[0])
        return bad(err, errlen, path, "scene: missing; expected the scene's name");
    if (!(g->trace_hz > 0 && g->trace_hz <= 1e5) || !(g->slack_s >= 0 && g->slack_s < 10))
        return bad(err, errlen, path,
                   "trace_hz / slack_s: missing or out of range; expected 0 < trace_hz <= 1e5, 0 "
                   "<= slack_s < 10");
    const rp_json *v = rp_json_get(j, "window_s");
    if (!v || v->type != RP_JARR || v->n != 2 || v->items[0].type != RP_JNUM ||
        v->items[1].type != RP_JNUM || !(v->items[1].num > v->items[0].num))
        return bad(err, errlen, path, "window_s: expected [t0, t1] with t1 > t0");
    g->window[0] = v->items[0].num;
    g->window[1] = v->items[1].num;
    v = rp_json_get(j, "tolerances");
    for (int q = 0; q < RC_TR_COUNT; q++) {
        const rp_json *t = v ? rp_json_get(v, rc_trace_name(q)) : NULL;
        if (!t || read_tol(t, "abs", "rel", &g->tol[q]))
            return bad(
                err, errlen, path,
                "tolerances.%s: missing or negative; expected {\"abs\": A, \"rel\": R}, A, R >= 0",
                rc_trace_name(q));
    }
    return 0;
}

/* golden.json's list at key, of at most max items; NULL with err ("key:
 * expected a list of at most max ITEM"). */
static const rp_json *list_at(const rp_json *j, const char *key, size_t max, const char *item,
                              const char *path, char *err, size_t errlen)
{
    const rp_json *v = rp_json_get(j, key);
    if (!v || v->type != RP_JARR || v->n > max) {
        bad(err, errlen, path, "%s: expected a list of at most %zu %s", key, max, item);
        return NULL;
    }
    return v;
}

/* golden.json's events: 0 or -1 with err. */
static int read_events(const rp_json *j, rg_golden *g, const char *path, char *err, size_t errlen)
{
    const rp_json *v =
        list_at(j, "events", RG_MAX_EVENTS, "{event, t_s, t_abs_s, t_rel}", path, err, errlen);
    if (!v)
        return -1;
    for (size_t i = 0; i < v->n; i++) {
        const rp_json *o = &v->items[i];
        rg_event_spec *s = &g->ev[g->n_events];
        const char *label = rp_json_str(o, "event", "");
        s->t_s = rp_json_num(o, "t_s", NAN);
        if (rg_event_label_parse(label, &s->kind, &s->index) || !isfinite(s->t_s) ||
            read_tol(o, "t_abs_s", "t_rel", &s->t_tol))
            return bad(err, errlen, path,
                       "events[%zu] ('%s'): expected {\"event\": "
                       "touchdown|max_penetration|stick|liftoff|rest[#N], \"t_s\", \"t_abs_s\", "
                       "\"t_rel\"}",
                       i, label);
        if (s->kind == RC_EV_MAX_PENETRATION) {
            s->value = rp_json_num(o, "value", NAN);
            if (!isfinite(s->value) || read_tol(o, "value_abs", "value_rel", &s->v_tol))
                return bad(err, errlen, path,
                           "events[%zu] (max_penetration): expected \"value\", \"value_abs\", "
                           "\"value_rel\"",
                           i);
        }
        g->n_events++;
    }
    return 0;
}

/* golden.json's images: 0 or -1 with err. */
static int read_images(const rp_json *j, rg_golden *g, const char *path, char *err, size_t errlen)
{
    const rp_json *v =
        list_at(j, "images", RG_MAX_IMAGES,
                "{moment, camera, threshold, max_diff_fraction, min_ssim}", path, err, errlen);
    if (!v)
        return -1;
    for (size_t i = 0; i < v->n; i++) {
        const rp_json *o = &v->items[i];
        rg_image_spec *s = &g->img[g->n_images];
        const char *mo = rp_json_str(o, "moment", ""), *cam = rp_json_str(o, "camera", "");
        int kind, index;
        s->threshold = rp_json_num(o, "threshold", NAN);
        s->max_diff_fraction = rp_json_num(o, "max_diff_fraction", NAN);
        s->min_ssim = rp_json_num(o, "min_ssim", NAN);
        if (rg_event_label_parse(mo, &kind, &index) ||
            (strcmp(cam, "contact") && strcmp(cam, "side")) ||
            !(s->threshold >= 0 && s->threshold <= 1) ||
            !(s->max_diff_fraction >= 0 && s->max_diff_fraction <= 1) ||
            !(s->min_ssim >= -1 && s->min_ssim <= 1))
            return bad(
                err, errlen, path,
                "images[%zu]: expected {\"moment\": an event label, \"camera\": contact|side, "
                "\"threshold\": 0..1, \"max_diff_fraction\": 0..1, \"min_ssim\": -1..1}",
                i);
        snprintf(s->moment, sizeof s->moment, "%s", mo);
        snprintf(s->camera, sizeof s->camera, "%s", cam);
        g->n_images++;
    }
    return 0;
}

/* DIR/traces.csv into g->rows: 0 or -1 with err. */
static int read_traces(rg_golden *g, const char *dir, char *err, size_t errlen)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/traces.csv", dir);
    rc_csv t;
    if (rc_csv_load(&t, path, 0, err, errlen))
        return -1;
    int rc = -1;
    const char *names[RC_TR_COUNT + 6];
    names[0] = "t_s";
    for (int q = 0; q < RC_TR_COUNT; q++)
        names[1 + q] = rc_trace_name(q);
    for (int k = 0; k < 5; k++)
        names[1 + RC_TR_COUNT + k] = pose_cols[k];
    if (rc_csv_require_numeric(&t, names, RC_TR_COUNT + 6, err, errlen))
        goto out;
    if (t.nrows < 2) {
        snprintf(err, errlen, "%s: %zu rows; expected at least two", path, t.nrows);
        goto out;
    }
    g->rows = calloc(t.nrows, sizeof *g->rows);
    if (!g->rows) {
        bad(err, errlen, path, "out of memory");
        goto out;
    }
    int col[RC_TR_COUNT + 6];
    for (int k = 0; k < RC_TR_COUNT + 6; k++)
        col[k] = rc_csv_col(&t, names[k]);
    for (size_t i = 0; i < t.nrows; i++) {
        rc_trace_row *r = &g->rows[i];
        r->t_s = rc_csv_num(&t, i, col[0]);
        for (int q = 0; q < RC_TR_COUNT; q++)
            r->v[q] = rc_csv_num(&t, i, col[1 + q]);
        r->z_m = rc_csv_num(&t, i, col[1 + RC_TR_COUNT]);
        for (int k = 0; k < 4; k++)
            r->quat[k] = rc_csv_num(&t, i, col[2 + RC_TR_COUNT + k]);
        if (i > 0 && !(r->t_s > g->rows[i - 1].t_s)) {
            snprintf(err, errlen, "%s:%zu: t_s: not increasing; expected strictly increasing times",
                     path, t.line[i]);
            goto out;
        }
    }
    g->n_rows = t.nrows;
    rc = 0;
out:
    rc_csv_free(&t);
    return rc;
}

int rg_golden_load(rg_golden *g, const char *dir, char *err, size_t errlen)
{
    memset(g, 0, sizeof *g);
    char path[2048];
    snprintf(path, sizeof path, "%s/golden.json", dir);
    FILE *probe = fopen(path, "r");
    if (!probe)
        return 1;
    fclose(probe);
    rp_error e;
    rp_json *j = rp_json_load(path, &e);
    if (!j) {
        snprintf(err, errlen, "%s", e.msg);
        return -1;
    }
    int rc = read_header(j, g, path, err, errlen) || read_events(j, g, path, err, errlen) ||
                     read_images(j, g, path, err, errlen) || read_traces(g, dir, err, errlen)
                 ? -1
                 : 0;
    rp_json_free(j);
    if (rc)
        rg_golden_free(g);
    return rc;
}

/* ---- comparison ----------------------------------------------------------- */
double rg_warp(const rg_trace_result *r, double t)
{
    int n = r->n_anchor;
    if (n == 0)
        return t;
    if (t <= r->anchor_e[0])
        return t + (r->anchor_a[0] - r->anchor_e[0]);
    for (int k = 1; k < n; k++)
        if (t <= r->anchor_e[k]) {
            double u = (t - r->anchor_e[k - 1]) / (r->anchor_e[k] - r->anchor_e[k - 1]);
            return r->anchor_a[k - 1] + (r->anchor_a[k] - r->anchor_a[k - 1]) * u;
        }
    return t + (r->anchor_a[n - 1] - r->anchor_e[n - 1]);
}

void rg_compare_traces(const rg_golden *g, const rc_trace_row *rows, size_t n_rows,
                       const rc_contact_event *ev, size_t nev, rg_trace_result *r)
{
    memset(r, 0, sizeof *r);
    r->pass = 1;
    /* events, timed from the first touchdown of each side */
    const rc_contact_event *td = rg_find_event(ev, nev, RC_EV_TOUCHDOWN, 1);
    double t0_e = 0, t0_a = td ? td->t_s : 0;
    for (int i = 0; i < g->n_events; i++)
        if (g->ev[i].kind == RC_EV_TOUCHDOWN && g->ev[i].index == 1)
            t0_e = g->ev[i].t_s;
    for (int i = 0; i < g->n_events; i++) {
        const rg_event_spec *s = &g->ev[i];
        rg_event_result *o = &r->ev[r->n_events++];
        rg_event_label(s->kind, s->index, o->label, sizeof o->label);
        o->t_expected = s->t_s;
        o->has_value = s->kind == RC_EV_MAX_PENETRATION;
        o->v_expected = s->value;
        const rc_contact_event *a = rg_find_event(ev, nev, s->kind, s->index);
        o->found = a != NULL;
        if (!a) {
            o->t_actual = NAN;
            o->v_actual = NAN;
            r->pass = 0;
            continue;
        }
        o->t_actual = a->t_s;
        double since = fabs(s->t_s - t0_e);
        o->t_allowed = s->t_tol.abs + s->t_tol.rel * since;
        /* the time since the first touchdown, so a shift of the touchdown
         * counts once, at the touchdown */
        double dt = (a->t_s - t0_a) - (s->t_s - t0_e);
        if (s->kind == RC_EV_TOUCHDOWN && s->index == 1)
            dt = a->t_s - s->t_s;
        o->time_ok = fabs(dt) <= o->t_allowed + 1e-12;
        o->value_ok = 1;
        if (o->has_value) {
            o->v_actual = a->value;
            o->v_allowed = s->v_tol.abs + s->v_tol.rel * fabs(s->value);
            o->value_ok = fabs(a->value - s->value) <= o->v_allowed + 1e-15;
        }
        if (!o->time_ok || !o->value_ok)
            r->pass = 0;
        /* anchor, keeping the map increasing */
        if (r->n_anchor < RG_MAX_EVENTS) {
            int k = r->n_anchor;
            while (k > 0 && r->anchor_e[k - 1] > s->t_s)
                k--;
            int ok = (k == 0 || (s->t_s > r->anchor_e[k - 1] && a->t_s > r->anchor_a[k - 1])) &&
                     (k == r->n_anchor || (s->t_s < r->anchor_e[k] && a->t_s < r->anchor_a[k]));
            if (ok) {
                memmove(r->anchor_e + k + 1, r->anchor_e + k,
                        (size_t)(r->n_anchor - k) * sizeof(double));
                memmove(r->anchor_a + k + 1, r->anchor_a + k,
                        (size_t)(r->n_anchor - k) * sizeof(double));
                r->anchor_e[k] = s->t_s;
                r->anchor_a[k] = a->t_s;
                r->n_anchor++;
            }
        }
    }
    /* traces */
    for (int q = 0; q < RC_TR_COUNT; q++)
        r->q[q].worst = -INFINITY;
    if (n_rows == 0) {
        r->pass = 0;
        return;
    }
    for (size_t i = 0; i < g->n_rows; i++) {
        double te = g->rows[i].t_s, ta = rg_warp(r, te);
        double lo_t = ta - g->slack_s, hi_t = ta + g->slack_s;
        size_t k0 = row_index(rows, n_rows, lo_t);
        for (int q = 0; q < RC_TR_COUNT; q++) {
            double e = g->rows[i].v[q];
            double lo = rg_rows_at(rows, n_rows, q, lo_t), hi = lo;
            double v1 = rg_rows_at(rows, n_rows, q, hi_t);
            lo = fmin(lo, v1);
            hi = fmax(hi, v1);
            for (size_t k = k0 + 1; k < n_rows && rows[k].t_s < hi_t; k++) {
                lo = fmin(lo, rows[k].v[q]);
                hi = fmax(hi, rows[k].v[q]);
            }
            double at = rg_rows_at(rows, n_rows, q, ta);
            double allowed = g->tol[q].abs + g->tol[q].rel * fabs(e);
            double off = e < lo ? lo - e : e > hi ? e - hi : 0;
            rg_quantity_result *o = &r->q[q];
            o->n_samples++;
            o->max_abs_diff = fmax(o->max_abs_diff, fabs(at - e));
            double excess = off - allowed;
            if (excess > 1e-12)
                o->n_fail++;
            if (excess > o->worst) {
                o->worst = excess;
                o->worst_t = te;
                o->worst_expected = e;
                o->worst_actual = at;
                o->worst_allowed = allowed;
            }
        }
    }
    for (int q = 0; q < RC_TR_COUNT; q++)
        if (r->q[q].n_fail)
            r->pass = 0;
}
