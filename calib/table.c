/* table.c - the validation table: comparison, CSV, printing; running the
 * cases on the worker pool with their samples in memory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib_internal.h"
#include "rc_base.h"
#include "rc_pool.h"

void rc_calib_compare(double published, double simulated, double tol, int relative, double *error,
                      int *pass)
{
    double e = simulated - published;
    if (relative)
        e = fabs(published) > 0 ? e / fabs(published) : (e == 0 ? 0 : HUGE_VAL);
    *error = e;
    *pass = isfinite(simulated) && isfinite(e) && fabs(e) <= tol * (1 + 1e-12);
}

void rc_calib_table_add(rc_calib_table *t, const char *case_name, const char *quantity,
                        const char *unit, double published, double simulated, double tol,
                        int relative, int informational, const char *note)
{
    if (t->n == t->cap) {
        int cap = t->cap ? 2 * t->cap : 64;
        rc_vrow *r = realloc(t->rows, (size_t)cap * sizeof *r);
        if (!r) {
            t->oom = 1;
            return;
        }
        t->rows = r;
        t->cap = cap;
    }
    rc_vrow *r = &t->rows[t->n++];
    memset(r, 0, sizeof *r);
    snprintf(r->case_name, sizeof r->case_name, "%s", case_name);
    snprintf(r->quantity, sizeof r->quantity, "%s", quantity);
    snprintf(r->unit, sizeof r->unit, "%s", unit);
    snprintf(r->note, sizeof r->note, "%s", note ? note : "");
    r->published = published;
    r->simulated = simulated;
    r->tolerance = tol;
    r->relative = relative;
    r->informational = informational;
    rc_calib_compare(published, simulated, tol, relative, &r->error, &r->pass);
    if (!r->pass) {
        if (informational)
            t->n_info_fail++;
        else
            t->n_fail++;
    }
}

void rc_calib_table_free(rc_calib_table *t)
{
    free(t->rows);
    memset(t, 0, sizeof *t);
}

/* CSV field: quoted when it holds a comma or quote */
static void csv_str(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

int rc_calib_table_write_csv(const rc_calib_table *t, const char *path, rc_error *err)
{
    rc_out *out = rc_out_open(path, 0, err->msg, sizeof err->msg);
    if (!out) {
        err->code = RC_ERR_RUNTIME;
        return err->code;
    }
    FILE *f = rc_out_fp(out);
    fputs("case,quantity,unit,published,simulated,error,tolerance,pass,note\n", f);
    for (int i = 0; i < t->n; i++) {
        const rc_vrow *r = &t->rows[i];
        char note[400];
        const char *rest = r->note;
        const char *info = "";
        if (r->informational && !strncmp(rest, "tension", 7)) {
            info = "; informational (tension)";
            rest += 7;
            while (*rest == ':' || *rest == ' ')
                rest++;
        } else if (r->informational) {
            info = "; informational";
        }
        snprintf(note, sizeof note, "%s%s%s%s", r->relative ? "relative" : "absolute", info,
                 rest[0] ? "; " : "", rest);
        csv_str(f, r->case_name);
        fputc(',', f);
        csv_str(f, r->quantity);
        fputc(',', f);
        csv_str(f, r->unit);
        fprintf(f, ",%.6g,%.6g,%.6g,%.6g,%d,", r->published, r->simulated, r->error, r->tolerance,
                r->pass);
        csv_str(f, note);
        fputc('\n', f);
    }
    if (rc_out_commit(out, err->msg, sizeof err->msg) != 0) {
        err->code = RC_ERR_RUNTIME;
        return err->code;
    }
    return 0;
}

void rc_calib_table_print(const rc_calib_table *t, FILE *f)
{
    fprintf(f, "%-14s %-48s %-6s %10s %10s %9s %8s  %s\n", "case", "quantity", "unit", "published",
            "simulated", "error", "tol", "result");
    for (int i = 0; i < t->n; i++) {
        const rc_vrow *r = &t->rows[i];
        char e[32], tol[32];
        if (r->relative) {
            snprintf(e, sizeof e, "%+.1f%%", 100 * r->error);
            snprintf(tol, sizeof tol, "%.0f%%", 100 * r->tolerance);
        } else {
            snprintf(e, sizeof e, "%+.3g", r->error);
            snprintf(tol, sizeof tol, "%.3g", r->tolerance);
        }
        fprintf(f, "%-14s %-48s %-6s %10.4g %10.4g %9s %8s  %s%s%s\n", r->case_name, r->quantity,
                r->unit, r->published, r->simulated, e, tol,
                r->pass ? "pass" : (r->informational ? "outside" : "FAIL"),
                r->informational ? " (informational)" : "", "");
    }
    int np = 0;
    for (int i = 0; i < t->n; i++)
        np += t->rows[i].pass;
    fprintf(f, "%d quantities: %d within tolerance, %d outside (%d of them informational)\n", t->n,
            np, t->n - np, t->n_info_fail);
}

/* ---- running cases, their samples in memory ---- */
static void trace_sample(const rc_sample *s, void *user)
{
    rc_trace *t = user;
    if (t->oom)
        return;
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 4096;
        rc_trace_pt *np = realloc(t->pt, cap * sizeof *np);
        if (!np) {
            t->oom = 1;
            return;
        }
        t->pt = np;
        t->cap = cap;
    }
    t->pt[t->n++] =
        (rc_trace_pt){s->t_s,           s->u_mps,  s->theta_deg, s->vz_mps, s->rotor_speed_rpm,
                      s->ground_effect, s->powered};
}

void rc_calib_trace_free(rc_trace *t)
{
    free(t->pt);
    memset(t, 0, sizeof *t);
}

static int run_case(size_t i, void *user)
{
    rc_case_run *c = (rc_case_run *)user + i;
    memset(&c->err, 0, sizeof c->err);
    memset(&c->sum, 0, sizeof c->sum);
    if (c->trace) {
        c->opt.on_sample = trace_sample;
        c->opt.user = &c->tr;
    }
    c->rc = rc_run(c->scene, &c->opt, &c->sum, &c->err);
    if (!c->rc && c->tr.oom) {
        c->rc = c->err.code = RC_ERR_RUNTIME;
        snprintf(c->err.msg, sizeof c->err.msg, "%s: out of memory for the run's samples",
                 rc_scene_name(c->scene));
    }
    return 0;
}

int rc_calib_run_many(rc_case_run *c, int n, int threads, rc_error *err)
{
    rc_pool_run((size_t)(n > 0 ? n : 0), threads, run_case, c);
    for (int i = 0; i < n; i++)
        if (c[i].rc) {
            *err = c[i].err;
            return c[i].rc;
        }
    return 0;
}

int rc_calib_setd(rc_scene *s, const char *key, double v, rc_error *err)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", v);
    return rc_scene_set(s, key, buf, err);
}

void rc_calib_hops(const rc_trace *tr, const rc_summary *sum, rc_hist_hop *h, int nh)
{
    for (int i = 0; i < nh; i++) {
        h[i].u_max_flight = h[i].u_max_climb = h[i].pitch_max_flight = -HUGE_VAL;
        h[i].u_min_flight = h[i].pitch_min_flight = HUGE_VAL;
        h[i].u_touchdown = h[i].pitch_touchdown = NAN;
        h[i].ok = 0;
    }
    for (size_t k = 0; k < tr->n; k++) {
        const rc_trace_pt *s = &tr->pt[k];
        double t = s->t_s, u = s->u_mps, th = s->theta_deg;
        for (int i = 0; i < nh && i < sum->n_hops; i++) {
            const rc_hop_summary *hs = &sum->hop[i];
            double t_lift = hs->touchdown_t_s - hs->flight_time_s;
            if (!(t >= t_lift && t <= hs->touchdown_t_s))
                continue;
            h[i].ok = 1;
            if (u > h[i].u_max_flight)
                h[i].u_max_flight = u;
            if (u < h[i].u_min_flight)
                h[i].u_min_flight = u;
            if (s->vz_mps < 0 && u > h[i].u_max_climb)
                h[i].u_max_climb = u;
            if (th > h[i].pitch_max_flight)
                h[i].pitch_max_flight = th;
            if (th < h[i].pitch_min_flight)
                h[i].pitch_min_flight = th;
            h[i].u_touchdown = u; /* last sample at or before touchdown */
            h[i].pitch_touchdown = th;
        }
    }
}
