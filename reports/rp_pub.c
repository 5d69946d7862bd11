/* rp_pub.c - the papers' numbers as `rotochute validate` tabulates them
 * (validation.csv), looked up by run and by the wording of the quantity, so
 * that every page can show them beside the model's.  Nothing here knows the
 * rows: a quantity is matched by the words it starts with ("peak thrust",
 * "max altitude (measured)"), a case by the scene its run used
 * (VALIDATION_DIR/CASE/summary.json "scene"). */
#include "rp_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int rpi_pub_init(rp_pub *p, const rc_csv *val, const char *val_csv)
{
    memset(p, 0, sizeof *p);
    p->t = val;
    p->cc = rc_csv_col(val, "case");
    p->cq = rc_csv_col(val, "quantity");
    p->cu = rc_csv_col(val, "unit");
    p->cp = rc_csv_col(val, "published");
    p->cs = rc_csv_col(val, "simulated");
    p->ce = rc_csv_col(val, "error");
    p->ctol = rc_csv_col(val, "tolerance");
    p->cpass = rc_csv_col(val, "pass");
    p->cnote = rc_csv_col(val, "note");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", val_csv);
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = '\0';
    else
        snprintf(dir, sizeof dir, ".");
    for (size_t r = 0; r < val->nrows; r++) {
        const char *cs = rc_csv_str(val, r, p->cc);
        int k = 0;
        while (k < p->ncase && strcmp(p->cases[k], cs))
            k++;
        if (k < p->ncase || p->ncase >= RP_MAX_CASES)
            continue;
        snprintf(p->cases[k], sizeof p->cases[k], "%s", cs);
        snprintf(p->scenes[k], sizeof p->scenes[k], "%s", cs);
        char sj[4400];
        snprintf(sj, sizeof sj, "%s/%s/summary.json", dir, cs);
        rp_error e;
        rp_json *j = rp_file_exists(sj) ? rp_json_load(sj, &e) : NULL;
        if (j)
            snprintf(p->scenes[k], sizeof p->scenes[k], "%s", rp_json_str(j, "scene", cs));
        p->sums[k] = j;
        p->ncase++;
    }
    return 0;
}

void rpi_pub_free(rp_pub *p)
{
    for (int k = 0; k < p->ncase; k++)
        rp_json_free(p->sums[k]);
    memset(p->sums, 0, sizeof p->sums);
}

/* The first key whose value differs between the two parameter sets (the
 * scene's own name aside), in the case's order, then keys only the run has:
 * 1 and the key and both values in buf, or 0 when they are the same. */
static int param_diff(const rp_json *mine, const rp_json *theirs, char *buf, size_t cap)
{
    for (int pass = 0; pass < 2; pass++) {
        const rp_json *a = pass ? mine : theirs, *b = pass ? theirs : mine;
        for (size_t k = 0; k < a->n; k++) {
            if (!strcmp(a->keys[k], "name"))
                continue;
            char va[256], vb[256] = "(not set)";
            rp_json_format(&a->items[k], va, sizeof va);
            const rp_json *o = rp_json_get(b, a->keys[k]);
            if (o)
                rp_json_format(o, vb, sizeof vb);
            if (o && !strcmp(va, vb))
                continue;
            snprintf(buf, cap, "%s = %s here, %s in the validation run", a->keys[k], pass ? va : vb,
                     pass ? vb : va);
            return 1;
        }
    }
    return 0;
}

/* The parameters of case k (NULL when its folder gives none). */
static const rp_json *case_params(const rp_pub *p, int k)
{
    const rp_json *o = p->sums[k] ? rp_json_get(p->sums[k], "parameters") : NULL;
    return o && o->type == RP_JOBJ ? o : NULL;
}

int rpi_pub_counterpart(const rp_pub *p, const rp_run *r, char *why, size_t cap)
{
    char tmp[8], d[600];
    if (!why) {
        why = tmp;
        cap = sizeof tmp;
    }
    snprintf(why, cap, "no published counterpart: %s is none of the validated configurations",
             r->name);
    const rp_json *mine = rp_json_get(r->summary, "parameters");
    if (mine && mine->type != RP_JOBJ)
        mine = NULL;
    /* every resolved parameter the same (the name aside): that case, physically,
     * under any name */
    for (int k = 0; p && mine && k < p->ncase; k++) {
        if (case_params(p, k) && !param_diff(mine, case_params(p, k), d, sizeof d)) {
            why[0] = '\0';
            return k;
        }
    }
    /* the case of the run's name: why it is not that one, or (a case folder
     * without parameters) that one by the name alone */
    for (int k = 0; p && k < p->ncase; k++) {
        if (strcmp(p->scenes[k], r->name))
            continue;
        const rp_json *theirs = case_params(p, k);
        if (theirs && !mine) {
            snprintf(why, cap,
                     "no published counterpart: the run's summary.json gives no "
                     "parameters to compare with the paper's %s",
                     r->name);
            return -1;
        }
        if (theirs && param_diff(mine, theirs, d, sizeof d)) {
            snprintf(why, cap,
                     "no published counterpart: parameters differ from the paper's %s "
                     "(%s)",
                     r->name, d);
            return -1;
        }
        why[0] = '\0';
        return k;
    }
    return -1;
}

const char *rpi_pub_case(const rp_pub *p, const rp_run *r)
{
    int k = rpi_pub_counterpart(p, r, NULL, 0);
    return k < 0 ? NULL : p->cases[k];
}

/* "hop 2 max altitude" -> hop 2, "max altitude" */
static const char *strip_hop(const char *q, int *hop)
{
    *hop = 0;
    if (!strncmp(q, "hop ", 4) && isdigit((unsigned char)q[4])) {
        *hop = atoi(q + 4);
        q += 4;
        while (isdigit((unsigned char)*q))
            q++;
        while (*q == ' ')
            q++;
    }
    return q;
}

int rpi_pub_match(const char *quantity, const char *prefix)
{
    size_t n = strlen(prefix);
    if (strncmp(quantity, prefix, n))
        return 0;
    /* "max forward velocity (body u)" is that quantity, "max forward velocity
     * while climbing" another one */
    return quantity[n] == '\0' || !strncmp(quantity + n, " (", 2) || quantity[n] == ',';
}

size_t rpi_pub_find(const rp_pub *p, const rp_run *run, int hop, const char *prefix, size_t *rows,
                    size_t cap)
{
    const char *cs = rpi_pub_case(p, run);
    size_t n = 0;
    if (!cs)
        return 0;
    for (size_t r = 0; r < p->t->nrows && n < cap; r++) {
        if (strcmp(rc_csv_str(p->t, r, p->cc), cs))
            continue;
        int h;
        const char *q = strip_hop(rc_csv_str(p->t, r, p->cq), &h);
        if (h != hop || !rpi_pub_match(q, prefix))
            continue;
        /* "max forward velocity" must not take "max forward velocity while climbing"
         * when an exact row exists: exact and parenthesised forms first */
        rows[n++] = r;
    }
    return n;
}

int rpi_pub_informational(const rp_pub *p, size_t row)
{
    return strstr(rc_csv_str(p->t, row, p->cnote), "informational") != NULL;
}

int rpi_pub_relative(const rp_pub *p, size_t row)
{
    return strncmp(rc_csv_str(p->t, row, p->cnote), "absolute", 8) != 0;
}

/* "(measured)" of "max altitude (measured)", or "" */
const char *rpi_pub_qualifier(const rp_pub *p, size_t row, char *buf, size_t cap)
{
    const char *q = rc_csv_str(p->t, row, p->cq), *o = strchr(q, '(');
    buf[0] = '\0';
    if (o) {
        const char *e = strchr(o, ')');
        size_t len = e ? (size_t)(e - o - 1) : strlen(o + 1);
        snprintf(buf, cap, "%.*s", (int)len, o + 1);
    }
    return buf;
}

void rpi_pub_cell(const rp_pub *p, const rp_run *run, int hop, const char *prefix, char *buf,
                  size_t cap)
{
    size_t rows[4];
    size_t n = p ? rpi_pub_find(p, run, hop, prefix, rows, 4) : 0;
    buf[0] = '\0';
    if (n == 0) {
        snprintf(buf, cap, "-");
        return;
    }
    size_t used = 0;
    for (size_t k = 0; k < n && used + 40 < cap; k++) {
        char qual[64];
        rpi_pub_qualifier(p, rows[k], qual, sizeof qual);
        double v = rc_csv_num(p->t, rows[k], p->cp);
        used += (size_t)snprintf(buf + used, cap - used, "%s%.4g%s%s%s", k ? ", " : "", v,
                                 qual[0] ? " (" : "", qual, qual[0] ? ")" : "");
    }
}

/* "3.2 m", "228", "1 (yes)" */
void rpi_with_unit(char *buf, size_t cap, double v, const char *unit)
{
    if (isnan(v))
        snprintf(buf, cap, "-");
    else if (!*unit || !strcmp(unit, "-"))
        snprintf(buf, cap, "%.4g", v);
    else if (!strncmp(unit, "1=", 2)) /* a yes/no check */
        snprintf(buf, cap, "%s", v == 1 ? "yes" : v == 0 ? "no" : "?");
    else
        snprintf(buf, cap, "%.4g %s", v, unit);
}

void rpi_pub_case_flag(rp_ctx *c, int k, const char *area, const char *lead)
{
    const rp_pub *p = c->pub;
    const rc_csv *t = p->t;
    size_t worst = (size_t)-1, nrow = 0, nout = 0, ninf = 0;
    double wr = -1;
    for (size_t r = 0; r < t->nrows; r++) {
        if (strcmp(rc_csv_str(t, r, p->cc), p->cases[k]))
            continue;
        int inf = rpi_pub_informational(p, r), ok = !strcmp(rc_csv_str(t, r, p->cpass), "1");
        nrow += inf ? 0u : 1u;
        nout += !ok && !inf ? 1u : 0u;
        ninf += !ok && inf ? 1u : 0u;
        double ratio = fabs(rc_csv_num(t, r, p->ce)) / rc_csv_num(t, r, p->ctol);
        if (inf || !isfinite(ratio))
            continue;
        if (ratio > wr) {
            wr = ratio;
            worst = r;
        }
    }
    char what[200] = "no compared quantity";
    if (worst != (size_t)-1) {
        const char *unit = rc_csv_str(t, worst, p->cu);
        char pb[64], mb[64];
        rpi_with_unit(pb, sizeof pb, rc_csv_num(t, worst, p->cp), unit);
        rpi_with_unit(mb, sizeof mb, rc_csv_num(t, worst, p->cs), unit);
        snprintf(what, sizeof what, "worst: %s, model %s vs paper %s (%.0f %% of its tolerance)",
                 rc_csv_str(t, worst, p->cq), mb, pb, 100 * wr);
    }
    char inf_s[96] = "";
    if (ninf)
        snprintf(inf_s, sizeof inf_s, "; %zu informational outside (tensions in the papers)", ninf);
    lead = lead ? lead : "";
    if (nout)
        rpi_flag(c, area, RP_FIND_FLAG, "%s%zu of %zu quantities outside tolerance; %s%s.", lead,
                 nout, nrow, what, inf_s);
    else
        rpi_flag(c, area, ninf ? RP_FIND_NOTE : RP_FIND_OK,
                 "%sall %zu compared quantities within tolerance; %s%s.", lead, nrow, what, inf_s);
}
