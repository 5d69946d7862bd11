/* rp_csv.c - CSV reader: RFC 4180 quoting, CRLF or LF, header by name. */
#include "rp_csv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct strbuf {
    char *s;
    size_t n, cap;
} strbuf;

static int sb_put(strbuf *b, char c)
{
    if (b->n + 1 >= b->cap) {
        size_t cap = b->cap ? b->cap * 2 : 64;
        char *ns = realloc(b->s, cap);
        if (!ns)
            return -1;
        b->s = ns;
        b->cap = cap;
    }
    b->s[b->n++] = c;
    b->s[b->n] = '\0';
    return 0;
}

typedef struct ptrvec {
    char **v;
    size_t n, cap;
} ptrvec;

static int pv_push(ptrvec *p, char *s)
{
    if (p->n == p->cap) {
        size_t cap = p->cap ? p->cap * 2 : 32;
        char **nv = realloc(p->v, cap * sizeof *nv);
        if (!nv)
            return -1;
        p->v = nv;
        p->cap = cap;
    }
    p->v[p->n++] = s;
    return 0;
}

static double parse_number(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    if (!*s)
        return NAN;
    char *end;
    double v = strtod(s, &end);
    while (*end == ' ' || *end == '\t')
        end++;
    return *end ? NAN : v;
}

int rp_table_parse(rp_table *t, const char *text, size_t len, const char *name, rp_error *err)
{
    memset(t, 0, sizeof *t);
    t->path = rp_strdup(name);
    ptrvec fields = {0};
    size_t *lines = NULL, nlines = 0, caplines = 0;
    size_t line = 1, row_line = 1, row_fields = 0;
    strbuf cur = {0};
    size_t i = 0;
    int at_row_start = 1;
    /* skip a UTF-8 byte-order mark */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF)
        i = 3;
    while (i < len) {
        if (at_row_start) {
            /* blank lines are skipped */
            if (text[i] == '\n' || (text[i] == '\r' && i + 1 < len && text[i + 1] == '\n')) {
                i += text[i] == '\r' ? 2 : 1;
                line++;
                continue;
            }
            row_line = line;
            row_fields = 0;
            at_row_start = 0;
        }
        /* one field */
        cur.n = 0;
        if (sb_put(&cur, '\0') < 0)
            goto oom;
        cur.n = 0;
        cur.s[0] = '\0';
        if (text[i] == '"') {
            size_t qline = line;
            i++;
            for (;;) {
                if (i >= len) {
                    rp_error_set(err, "%s:%zu: unterminated quoted field", name, qline);
                    goto fail;
                }
                if (text[i] == '"') {
                    if (i + 1 < len && text[i + 1] == '"') {
                        if (sb_put(&cur, '"') < 0)
                            goto oom;
                        i += 2;
                        continue;
                    }
                    i++;
                    break;
                }
                if (text[i] == '\n')
                    line++;
                if (sb_put(&cur, text[i]) < 0)
                    goto oom;
                i++;
            }
            if (i < len && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
                rp_error_set(err, "%s:%zu: unexpected character '%c' after a closing quote", name,
                             line, text[i]);
                goto fail;
            }
        } else {
            while (i < len && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
                if (text[i] == '"') {
                    rp_error_set(err, "%s:%zu: stray quote inside an unquoted field", name, line);
                    goto fail;
                }
                if (sb_put(&cur, text[i]) < 0)
                    goto oom;
                i++;
            }
        }
        char *f = rp_strdup(cur.s);
        if (!f || pv_push(&fields, f) < 0)
            goto oom;
        row_fields++;
        if (i < len && text[i] == ',') {
            i++;
            if (i >= len || text[i] == '\n' || text[i] == '\r') {
                /* trailing comma: one more empty field */
                char *e = rp_strdup("");
                if (!e || pv_push(&fields, e) < 0)
                    goto oom;
                row_fields++;
            } else {
                continue;
            }
        }
        /* end of row */
        if (i < len && text[i] == '\r')
            i++;
        if (i < len && text[i] == '\n')
            i++;
        line++;
        at_row_start = 1;
        if (t->ncols == 0) {
            t->ncols = row_fields;
        } else if (row_fields != t->ncols) {
            rp_error_set(err, "%s:%zu: expected %zu fields as in the header, found %zu", name,
                         row_line, t->ncols, row_fields);
            goto fail;
        } else {
            if (nlines == caplines) {
                caplines = caplines ? caplines * 2 : 64;
                size_t *nl = realloc(lines, caplines * sizeof *nl);
                if (!nl)
                    goto oom;
                lines = nl;
            }
            lines[nlines++] = row_line;
        }
    }
    if (!at_row_start) { /* cannot happen: every row ends above */
        rp_error_set(err, "%s:%zu: truncated row", name, row_line);
        goto fail;
    }
    if (t->ncols == 0) {
        rp_error_set(err, "%s: empty file, expected a header line", name);
        goto fail;
    }
    free(cur.s);
    t->header = fields.v;
    t->nrows = nlines;
    t->cells = fields.v + t->ncols;
    t->line = lines;
    for (size_t c = 0; c < t->ncols; c++) {
        if (!t->header[c][0]) {
            rp_error_set(err, "%s:1: column %zu has an empty name", name, c + 1);
            fields.v = NULL;
            rp_table_free(t);
            return -1;
        }
    }
    t->num = malloc((t->nrows * t->ncols + 1) * sizeof *t->num);
    if (!t->num) {
        rp_table_free(t);
        rp_error_set(err, "%s: out of memory", name);
        return -1;
    }
    for (size_t k = 0; k < t->nrows * t->ncols; k++)
        t->num[k] = parse_number(t->cells[k]);
    return 0;
oom:
    rp_error_set(err, "%s: out of memory", name);
fail:
    for (size_t k = 0; k < fields.n; k++)
        free(fields.v[k]);
    free(fields.v);
    free(cur.s);
    free(lines);
    free(t->path);
    memset(t, 0, sizeof *t);
    return -1;
}

int rp_table_load(rp_table *t, const char *path, rp_error *err)
{
    size_t len;
    memset(t, 0, sizeof *t);
    char *text = rp_read_file(path, &len, err);
    if (!text)
        return -1;
    int rc = rp_table_parse(t, text, len, path, err);
    free(text);
    return rc;
}

void rp_table_free(rp_table *t)
{
    if (t->header) {
        for (size_t k = 0; k < t->ncols * (t->nrows + 1); k++)
            free(t->header[k]);
        free(t->header);
    }
    free(t->num);
    free(t->line);
    free(t->path);
    memset(t, 0, sizeof *t);
}

int rp_table_col(const rp_table *t, const char *name)
{
    for (size_t c = 0; c < t->ncols; c++)
        if (!strcmp(t->header[c], name))
            return (int)c;
    return -1;
}

int rp_table_require(const rp_table *t, const char *const *names, size_t n, rp_error *err)
{
    for (size_t k = 0; k < n; k++) {
        if (rp_table_col(t, names[k]) < 0) {
            char cols[400] = "";
            size_t used = 0;
            for (size_t c = 0; c < t->ncols && used + 1 < sizeof cols; c++) {
                int w = snprintf(cols + used, sizeof cols - used, "%s%s", c ? ", " : "",
                                 t->header[c]);
                if (w < 0)
                    break;
                used += (size_t)w;
            }
            if (used >= sizeof cols - 1)
                strcpy(cols + sizeof cols - 5, "...");
            rp_error_set(err, "%s:1: missing column '%s' (header has: %s)", t->path, names[k],
                         cols);
            return -1;
        }
    }
    return 0;
}

int rp_table_require_numeric(const rp_table *t, const char *const *names, size_t n, rp_error *err)
{
    if (rp_table_require(t, names, n, err) < 0)
        return -1;
    for (size_t k = 0; k < n; k++) {
        int c = rp_table_col(t, names[k]);
        for (size_t r = 0; r < t->nrows; r++) {
            if (!rp_table_row_ok(t, r))
                continue;
            const char *s = rp_table_str(t, r, c);
            double v = rp_table_num(t, r, c);
            /* "nan"/"inf" written by a printf are numbers; empty or text is not */
            if (isnan(v) && strcmp(s, "nan") && strcmp(s, "-nan") && strcmp(s, "NaN")) {
                rp_error_set(err, "%s:%zu: column '%s': '%s' is not a number", t->path,
                             t->line[r], names[k], s);
                return -1;
            }
        }
    }
    return 0;
}

double rp_table_num(const rp_table *t, size_t row, int col)
{
    if (col < 0 || row >= t->nrows)
        return NAN;
    return t->num[row * t->ncols + (size_t)col];
}

const char *rp_table_str(const rp_table *t, size_t row, int col)
{
    if (col < 0 || row >= t->nrows)
        return "";
    return t->cells[row * t->ncols + (size_t)col];
}

int rp_table_row_ok(const rp_table *t, size_t row)
{
    int c = rp_table_col(t, "status");
    if (c < 0)
        return 1;
    return !strcmp(rp_table_str(t, row, c), "ok");
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

size_t rp_table_unique(const rp_table *t, int col, double *out, size_t cap)
{
    size_t n = 0;
    if (col < 0)
        return 0;
    for (size_t r = 0; r < t->nrows; r++) {
        if (!rp_table_row_ok(t, r))
            continue;
        double v = rp_table_num(t, r, col);
        if (isnan(v))
            continue;
        int seen = 0;
        for (size_t k = 0; k < n; k++)
            if (fabs(out[k] - v) <= 1e-9 * (1.0 + fabs(v))) {
                seen = 1;
                break;
            }
        if (!seen && n < cap)
            out[n++] = v;
    }
    qsort(out, n, sizeof *out, cmp_double);
    return n;
}
