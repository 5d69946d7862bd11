/*
 * sweep_write.c - the files of a finished sweep (docs/formats.md):
 * results.csv, derived.csv, the dispersion ellipses and breakeven.csv.
 * Each is written to a temporary and renamed when complete (rc_out); the
 * bytes depend on the results only, never on the threads or ranks.
 */
#include "sweep_internal.h"
#include "fit.h"
#include "rc_base.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NO_INDEX ((size_t)-1)

void rc_csv_write_field(FILE *f, const char *s)
{
    int q = 0;
    for (const char *c = s; *c; c++)
        if (*c == ',' || *c == '"' || *c == '\n' || *c == '\r')
            q = 1;
    if (s[0] == ' ' || (s[0] && s[strlen(s) - 1] == ' '))
        q = 1;
    if (!q) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (const char *c = s; *c; c++) {
        if (*c == '"')
            fputc('"', f);
        fputc(*c == '\n' || *c == '\r' ? ' ' : *c, f);
    }
    fputc('"', f);
}

void rc_write_num(FILE *f, double v)
{
    if (isnan(v))
        fputs("nan", f);
    else if (isinf(v))
        fputs(v > 0 ? "inf" : "-inf", f);
    else
        fprintf(f, "%.9g", v == 0.0 ? 0.0 : v); /* no "-0" */
}

/* 128-bit content hash (two independent 64-bit FNV-1a/mix streams). */

static FILE *open_part(const char *dir, const char *name, rc_out **out, rc_error *err)
{
    char final[4200];
    snprintf(final, sizeof final, "%s/%s", dir, name);
    *out = rc_out_open(final, 0, err->msg, sizeof err->msg);
    if (!*out)
        err->code = RC_ERR_RUNTIME;
    return *out ? rc_out_fp(*out) : NULL;
}

static int close_part(rc_out *out, rc_error *err)
{
    if (rc_out_commit(out, err->msg, sizeof err->msg) != 0) {
        err->code = RC_ERR_RUNTIME;
        return RC_ERR_RUNTIME;
    }
    return RC_OK;
}

int rc_sweep_write_results(const rc_study *st, const rc_case_result *res, const char *dir,
                           rc_error *err)
{
    rc_out *of;
    FILE *f = open_part(dir, "results.csv", &of, err);
    if (!f)
        return RC_ERR_RUNTIME;
    size_t nc = rc_result_n_columns(), class_col = rc_result_column_index("class");
    fputs("case", f);
    for (size_t k = 0; k < st->n_keys; k++) {
        fputc(',', f);
        rc_csv_write_field(f, st->keys[k]);
    }
    fputs(",status,error", f);
    for (size_t i = 0; i < nc; i++)
        fprintf(f, ",%s", rc_result_column(i));
    fputc('\n', f);
    for (size_t c = 0; c < st->n_cases; c++) {
        const rc_case_result *r = &res[c];
        fprintf(f, "%zu", c);
        for (size_t k = 0; k < st->n_keys; k++) {
            fputc(',', f);
            rc_csv_write_field(f, rc_study_value(st, c, k));
        }
        if (r->code == RC_OK && r->vals) {
            fputs(",ok,", f);
            for (size_t i = 0; i < nc; i++) {
                fputc(',', f);
                if (i == class_col)
                    fputs(rc_hop_class_name((int)r->vals[i]), f);
                else
                    rc_write_num(f, r->vals[i]);
            }
        } else {
            fputs(",error,", f);
            rc_csv_write_field(f, r->error ? r->error : "not computed");
            for (size_t i = 0; i < nc; i++)
                fputc(',', f);
        }
        fputc('\n', f);
    }
    return close_part(of, err);
}

int rc_sweep_nomem(rc_error *err, const char *what)
{
    err->code = RC_ERR_RUNTIME;
    snprintf(err->msg, sizeof err->msg, "out of memory for %s", what);
    return RC_ERR_RUNTIME;
}

/* group[c]: the first case index with the same per-key values as case c,
 * in one pass: the per keys' axis indices as one mixed-radix number index
 * first[] (n_cases entries; their product is at most n_cases). */
static int per_axis(const rc_study *st, const rc_derived_spec *d, size_t a)
{
    for (size_t j = 0; j < d->n_per; j++)
        if (st->key_axis[d->per[j]] == a)
            return 1;
    return 0;
}

static void derived_groups(const rc_study *st, const rc_derived_spec *d, size_t *group,
                           size_t *first)
{
    size_t n_groups = 1;
    for (size_t a = 0; a < st->n_axes; a++)
        if (per_axis(st, d, a))
            n_groups *= st->axis_len[a];
    for (size_t g = 0; g < n_groups; g++)
        first[g] = NO_INDEX;
    for (size_t c = 0; c < st->n_cases; c++) {
        size_t k = 0;
        for (size_t a = 0; a < st->n_axes; a++)
            if (per_axis(st, d, a))
                k = k * st->axis_len[a] + rc_study_axis_index(st, c, a);
        if (first[k] == NO_INDEX)
            first[k] = c;
        group[c] = first[k];
    }
}

/* The rows of one derived optimum; tmp holds 5 arrays of n_cases. */
static void write_derived_one(FILE *f, const rc_study *st, const rc_derived_spec *d,
                              const rc_case_result *res, size_t *tmp)
{
    size_t n = st->n_cases, *best = tmp, *nok = tmp + n, *ncase = tmp + 2 * n, *group = tmp + 3 * n;
    size_t qi = rc_result_column_index(d->quantity);
    derived_groups(st, d, group, tmp + 4 * n);
    for (size_t c = 0; c < n; c++) {
        best[c] = NO_INDEX;
        nok[c] = ncase[c] = 0;
    }
    for (size_t c = 0; c < n; c++) {
        size_t g = group[c];
        ncase[g]++;
        if (res[c].code != RC_OK || !res[c].vals || isnan(res[c].vals[qi]))
            continue;
        nok[g]++;
        double v = res[c].vals[qi];
        if (best[g] == NO_INDEX ||
            (d->maximise ? v > res[best[g]].vals[qi] : v < res[best[g]].vals[qi]))
            best[g] = c;
    }
    for (size_t g = 0; g < n; g++) {
        if (group[g] != g)
            continue;
        char per[2048] = "";
        size_t len = 0;
        for (size_t j = 0; j < d->n_per; j++)
            len += (size_t)snprintf(per + len, len < sizeof per ? sizeof per - len : 0, "%s%s=%s",
                                    j ? ";" : "", st->keys[d->per[j]],
                                    rc_study_value(st, g, d->per[j]));
        rc_csv_write_field(f, d->name);
        fputc(',', f);
        rc_csv_write_field(f, per);
        fputc(',', f);
        rc_csv_write_field(f, st->keys[d->over]);
        fputc(',', f);
        if (best[g] != NO_INDEX) {
            rc_csv_write_field(f, rc_study_value(st, best[g], d->over));
            fprintf(f, ",%s,", d->quantity);
            rc_write_num(f, res[best[g]].vals[qi]);
        } else {
            fprintf(f, ",%s,nan", d->quantity);
        }
        fprintf(f, ",%zu,%zu\n", nok[g], ncase[g]);
    }
}

int rc_sweep_write_derived(const rc_study *st, const rc_case_result *res, const char *dir,
                           rc_error *err)
{
    size_t *tmp = calloc(5 * (st->n_cases ? st->n_cases : 1), sizeof *tmp);
    if (!tmp)
        return rc_sweep_nomem(err, "derived.csv");
    rc_out *of;
    FILE *f = open_part(dir, "derived.csv", &of, err);
    if (!f) {
        free(tmp);
        return RC_ERR_RUNTIME;
    }
    fputs("derived,per,over,best_value,quantity,best,n_ok,n_cases\n", f);
    for (size_t di = 0; di < st->n_derived; di++)
        write_derived_one(f, st, &st->derived[di], res, tmp);
    free(tmp);
    return close_part(of, err);
}

int rc_sweep_write_ellipses(const rc_study *st, const rc_ellipse_spec *es,
                            const rc_case_result *res, const char *dir, rc_error *err)
{
    char file[300];
    snprintf(file, sizeof file, "%s.csv", es->name);
    double *xs = calloc(st->n_cases ? st->n_cases : 1, sizeof *xs),
           *ys = calloc(st->n_cases ? st->n_cases : 1, sizeof *ys);
    rc_out *of;
    FILE *f = xs && ys ? open_part(dir, file, &of, err) : NULL;
    if (!f) {
        free(xs), free(ys);
        return xs && ys ? RC_ERR_RUNTIME : rc_sweep_nomem(err, file);
    }
    size_t k = es->per, ax = st->key_axis[k];
    char col[256];
    snprintf(col, sizeof col, "%s", st->keys[k]);
    for (char *c = col; *c; c++)
        if (*c == '.')
            *c = '_';
    fprintf(f, "%s,n_points,center_x_m,center_y_m,semi_major_m,semi_minor_m,angle_deg,residual_m\n",
            col);
    size_t xi = rc_result_column_index(es->x), yi = rc_result_column_index(es->y);
    for (size_t v = 0; v < st->axis_len[ax]; v++) {
        size_t n = 0;
        for (size_t c = 0; c < st->n_cases; c++) {
            if (rc_study_axis_index(st, c, ax) != v || res[c].code != RC_OK || !res[c].vals)
                continue;
            xs[n] = res[c].vals[xi];
            ys[n] = res[c].vals[yi];
            if (isfinite(xs[n]) && isfinite(ys[n]))
                n++;
        }
        rc_ellipse e;
        rc_fit_ellipse(xs, ys, n, &e);
        rc_csv_write_field(f, st->values[k][v]);
        fprintf(f, ",%zu", n);
        double out[6] = {e.center_x,   e.center_y,  e.semi_major,
                         e.semi_minor, e.angle_deg, e.residual};
        for (int i = 0; i < 6; i++) {
            fputc(',', f);
            rc_write_num(f, out[i]);
        }
        fputc('\n', f);
    }
    free(xs), free(ys);
    return close_part(of, err);
}

int rc_sweep_write_breakeven(const rc_study *st, const rc_be_item *items, const char *dir,
                             rc_error *err)
{
    static const char *const status[] = {"ok", "no_bracket", "error", "not_converged",
                                         "below_low_end"};
    const rc_breakeven_spec *b = &st->breakeven;
    rc_out *of;
    FILE *f = open_part(dir, "breakeven.csv", &of, err);
    if (!f)
        return RC_ERR_RUNTIME;
    fprintf(f, "%s,%s,%s_at_root,evaluations,status,error\n", b->column, b->wind_column,
            b->quantity);
    for (size_t i = 0; i < b->n_values; i++) {
        const rc_be_item *it = &items[i];
        rc_csv_write_field(f, b->values[i]);
        fputc(',', f);
        rc_write_num(f, it->root);
        fputc(',', f);
        rc_write_num(f, it->q_at_root);
        fprintf(f, ",%d,%s,", it->evals, status[it->status]);
        rc_csv_write_field(f, it->status == RC_BE_ERROR && it->error ? it->error : "");
        fputc('\n', f);
    }
    return close_part(of, err);
}
