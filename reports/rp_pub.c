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
        rp_json_free(j);
        p->ncase++;
    }
    return 0;
}

const char *rpi_pub_case(const rp_pub *p, const char *scene)
{
    for (int k = 0; p && k < p->ncase; k++)
        if (!strcmp(p->scenes[k], scene))
            return p->cases[k];
    return NULL;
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

size_t rpi_pub_find(const rp_pub *p, const char *scene, int hop, const char *prefix, size_t *rows,
                    size_t cap)
{
    const char *cs = rpi_pub_case(p, scene);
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

void rpi_pub_cell(const rp_pub *p, const char *scene, int hop, const char *prefix, char *buf,
                  size_t cap)
{
    size_t rows[4];
    size_t n = p ? rpi_pub_find(p, scene, hop, prefix, rows, 4) : 0;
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
