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

typedef struct csv_parser {
    const char *text, *name;
    size_t len, i, line;
    strbuf cur; /* the field being read */
    rp_error *err;
} csv_parser;

static int oom(csv_parser *p)
{
    rp_error_set(p->err, "%s: out of memory", p->name);
    return -1;
}

static int field_end(const csv_parser *p)
{
    return p->i >= p->len || p->text[p->i] == ',' || p->text[p->i] == '\n' ||
           p->text[p->i] == '\r';
}

/* A quoted field from the opening quote: doubled quotes are one, newlines
 * inside are kept (and counted). */
static int read_quoted(csv_parser *p)
{
    size_t qline = p->line;
    p->i++;
    for (;;) {
        if (p->i >= p->len) {
            rp_error_set(p->err, "%s:%zu: unterminated quoted field", p->name, qline);
            return -1;
        }
        char c = p->text[p->i];
        if (c == '"') {
            if (p->i + 1 < p->len && p->text[p->i + 1] == '"') {
                if (sb_put(&p->cur, '"') < 0)
                    return oom(p);
                p->i += 2;
                continue;
            }
            p->i++;
            break;
        }
        if (c == '\n')
            p->line++;
        if (sb_put(&p->cur, c) < 0)
            return oom(p);
        p->i++;
    }
    if (!field_end(p)) {
        rp_error_set(p->err, "%s:%zu: unexpected character '%c' after a closing quote", p->name,
                     p->line, p->text[p->i]);
        return -1;
    }
    return 0;
}

static int read_plain(csv_parser *p)
{
    while (!field_end(p)) {
        if (p->text[p->i] == '"') {
            rp_error_set(p->err, "%s:%zu: stray quote inside an unquoted field", p->name, p->line);
            return -1;
        }
        if (sb_put(&p->cur, p->text[p->i]) < 0)
            return oom(p);
        p->i++;
    }
    return 0;
}

/* One field onto fields; returns 1 when another field of the row follows,
 * 0 at the end of the row (the line ending consumed), -1 on error. */
static int read_field(csv_parser *p, ptrvec *fields, size_t *row_fields)
{
    p->cur.n = 0;
    if (sb_put(&p->cur, '\0') < 0)
        return oom(p);
    p->cur.n = 0;
    p->cur.s[0] = '\0';
    if ((p->text[p->i] == '"' ? read_quoted(p) : read_plain(p)) < 0)
        return -1;
    char *f = rp_strdup(p->cur.s);
    if (!f || pv_push(fields, f) < 0) {
        free(f);
        return oom(p);
    }
    (*row_fields)++;
    if (p->i < p->len && p->text[p->i] == ',') {
        p->i++;
        if (!(p->i >= p->len || p->text[p->i] == '\n' || p->text[p->i] == '\r'))
            return 1;
        /* trailing comma: one more empty field */
        char *e = rp_strdup("");
        if (!e || pv_push(fields, e) < 0) {
            free(e);
            return oom(p);
        }
        (*row_fields)++;
    }
    if (p->i < p->len && p->text[p->i] == '\r')
        p->i++;
    if (p->i < p->len && p->text[p->i] == '\n')
        p->i++;
    p->line++;
    return 0;
}

/* Skip blank lines; 1 when a row starts at p->i, 0 at the end of the text. */
static int skip_blank(csv_parser *p)
{
    while (p->i < p->len) {
        const char *c = p->text + p->i;
        if (*c != '\n' && !(*c == '\r' && p->i + 1 < p->len && c[1] == '\n'))
            return 1;
        p->i += *c == '\r' ? 2 : 1;
        p->line++;
    }
    return 0;
}

/* Every row into fields (the header first), the line each data row starts
 * on into *lines; the column count from the header. */
static int read_rows(csv_parser *p, rp_table *t, ptrvec *fields, size_t **lines, size_t *nlines)
{
    size_t caplines = 0;
    while (skip_blank(p)) {
        size_t row_line = p->line, row_fields = 0;
        int more;
        while ((more = read_field(p, fields, &row_fields)) > 0)
            ;
        if (more < 0)
            return -1;
        if (t->ncols == 0) {
            t->ncols = row_fields;
            continue;
        }
        if (row_fields != t->ncols) {
            rp_error_set(p->err, "%s:%zu: expected %zu fields as in the header, found %zu",
                         p->name, row_line, t->ncols, row_fields);
            return -1;
        }
        if (*nlines == caplines) {
            caplines = caplines ? caplines * 2 : 64;
            size_t *nl = realloc(*lines, caplines * sizeof *nl);
            if (!nl)
                return oom(p);
            *lines = nl;
        }
        (*lines)[(*nlines)++] = row_line;
    }
    if (t->ncols == 0) {
        rp_error_set(p->err, "%s: empty file, expected a header line", p->name);
        return -1;
    }
    return 0;
}

int rp_table_parse(rp_table *t, const char *text, size_t len, const char *name, rp_error *err)
{
    memset(t, 0, sizeof *t);
    t->path = rp_strdup(name);
    ptrvec fields = {0};
    size_t *lines = NULL, nlines = 0;
    csv_parser p = {text, name, len, 0, 1, {0}, err};
    /* skip a UTF-8 byte-order mark */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF)
        p.i = 3;
    if (read_rows(&p, t, &fields, &lines, &nlines) < 0) {
        for (size_t k = 0; k < fields.n; k++)
            free(fields.v[k]);
        free(fields.v);
        free(p.cur.s);
        free(lines);
        free(t->path);
        memset(t, 0, sizeof *t);
        return -1;
    }
    free(p.cur.s);
    t->header = fields.v;
    t->nrows = nlines;
    t->cells = fields.v + t->ncols;
    t->line = lines;
    for (size_t c = 0; c < t->ncols; c++) {
        if (!t->header[c][0]) {
            rp_error_set(err, "%s:1: column %zu has an empty name", name, c + 1);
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
