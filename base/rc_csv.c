/* rc_csv.c - the one CSV reader (see rc_csv.h). */
#include "rc_csv.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rc_base.h"
#include "rc_sb.h"

static char *dup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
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
    unsigned flags;
    rc_sb cur; /* the field being read */
    char *err;
    size_t errlen;
} csv_parser;

static int oom(csv_parser *p)
{
    rc_set_err(p->err, p->errlen, "%s: out of memory", p->name);
    return RC_CSV_NOREAD;
}

static int field_end(const csv_parser *p)
{
    return p->i >= p->len || p->text[p->i] == ',' || p->text[p->i] == '\n' || p->text[p->i] == '\r';
}

/* A quoted field from the opening quote: doubled quotes are one, newlines
 * inside are kept (and counted). */
static int read_quoted(csv_parser *p)
{
    size_t qline = p->line;
    p->i++;
    for (;;) {
        if (p->i >= p->len) {
            rc_set_err(p->err, p->errlen,
                       "%s:%zu: unterminated quoted field; expected a closing quote", p->name,
                       qline);
            return RC_CSV_BAD;
        }
        char c = p->text[p->i];
        if (c == '"') {
            if (p->i + 1 < p->len && p->text[p->i + 1] == '"') {
                rc_sb_putc(&p->cur, '"');
                p->i += 2;
                continue;
            }
            p->i++;
            break;
        }
        if (c == '\n')
            p->line++;
        rc_sb_putc(&p->cur, c);
        p->i++;
    }
    if (!field_end(p)) {
        rc_set_err(
            p->err, p->errlen,
            "%s:%zu: unexpected character '%c' after a closing quote; expected ',' or the end "
            "of the line",
            p->name, p->line, p->text[p->i]);
        return RC_CSV_BAD;
    }
    return 0;
}

static int read_plain(csv_parser *p)
{
    size_t start = p->i;
    while (!field_end(p)) {
        if (p->text[p->i] == '"') {
            rc_set_err(
                p->err, p->errlen,
                "%s:%zu: stray quote inside an unquoted field; expected the whole field quoted",
                p->name, p->line);
            return RC_CSV_BAD;
        }
        p->i++;
    }
    rc_sb_append(&p->cur, p->text + start, p->i - start);
    return 0;
}

/* Another field (a copy of TEXT) onto FIELDS. */
static int push_field(csv_parser *p, ptrvec *fields, const char *text, size_t *row_fields)
{
    char *f = dup(text);
    if (!f || pv_push(fields, f) < 0) {
        free(f);
        return oom(p);
    }
    (*row_fields)++;
    return 0;
}

/* One field onto fields; returns 1 when another field of the row follows,
 * 0 at the end of the row (the line ending consumed), < 0 on error. */
static int read_field(csv_parser *p, ptrvec *fields, size_t *row_fields)
{
    p->cur.n = 0;
    rc_sb_append(&p->cur, "", 0);
    int rc = p->text[p->i] == '"' ? read_quoted(p) : read_plain(p);
    if (rc < 0)
        return rc;
    if (p->cur.failed)
        return oom(p);
    if ((rc = push_field(p, fields, p->cur.s, row_fields)) < 0)
        return rc;
    if (p->i < p->len && p->text[p->i] == ',') {
        p->i++;
        if (!(p->i >= p->len || p->text[p->i] == '\n' || p->text[p->i] == '\r'))
            return 1;
        /* trailing comma: one more empty field */
        if ((rc = push_field(p, fields, "", row_fields)) < 0)
            return rc;
    }
    if (p->i < p->len && p->text[p->i] == '\r')
        p->i++;
    if (p->i < p->len && p->text[p->i] == '\n')
        p->i++;
    p->line++;
    return 0;
}

/* Skips blank lines (and comments); 1 when a row starts at p->i, 0 at the end. */
static int skip_blank(csv_parser *p)
{
    while (p->i < p->len) {
        const char *c = p->text + p->i;
        if (*c == '#' && (p->flags & RC_CSV_COMMENTS)) {
            const char *nl = memchr(c, '\n', p->len - p->i);
            p->i = nl ? (size_t)(nl - p->text) + 1 : p->len;
            p->line++;
            continue;
        }
        if (*c != '\n' && !(*c == '\r' && p->i + 1 < p->len && c[1] == '\n'))
            return 1;
        p->i += *c == '\r' ? 2 : 1;
        p->line++;
    }
    return 0;
}

/* Every row into fields (the header first), the line each data row starts
 * on into *lines; the column count from the header. */
static int read_rows(csv_parser *p, rc_csv *t, ptrvec *fields, size_t **lines, size_t *nlines)
{
    size_t caplines = 0;
    while (skip_blank(p)) {
        size_t row_line = p->line, row_fields = 0;
        int more;
        while ((more = read_field(p, fields, &row_fields)) > 0)
            ;
        if (more < 0)
            return more;
        if (t->ncols == 0) {
            t->ncols = row_fields;
            t->header_line = row_line;
            continue;
        }
        if (row_fields != t->ncols) {
            rc_set_err(p->err, p->errlen, "%s:%zu: expected %zu fields as in the header, found %zu",
                       p->name, row_line, t->ncols, row_fields);
            return RC_CSV_BAD;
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
        rc_set_err(p->err, p->errlen, "%s: empty file; expected a header line", p->name);
        return RC_CSV_BAD;
    }
    return 0;
}

/* The header's names, the numbers of the cells: once every row is read. */
static int finish(rc_csv *t, char *err, size_t errlen)
{
    for (size_t c = 0; c < t->ncols; c++) {
        if (!t->header[c][0]) {
            rc_set_err(err, errlen, "%s:%zu: column %zu has an empty name; expected a name",
                       t->path, t->header_line, c + 1);
            return RC_CSV_BAD;
        }
    }
    t->num = malloc((t->nrows * t->ncols + 1) * sizeof *t->num);
    if (!t->num) {
        rc_set_err(err, errlen, "%s: out of memory", t->path);
        return RC_CSV_NOREAD;
    }
    for (size_t k = 0; k < t->nrows * t->ncols; k++)
        t->num[k] = parse_number(t->cells[k]);
    return 0;
}

int rc_csv_parse(rc_csv *t, const char *text, size_t len, const char *name, unsigned flags,
                 char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    ptrvec fields = {0};
    size_t *lines = NULL, nlines = 0;
    csv_parser p = {text, name, len, 0, 1, flags, {0}, err, errlen};
    /* skip a UTF-8 byte-order mark */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF)
        p.i = 3;
    int rc = (t->path = dup(name)) ? read_rows(&p, t, &fields, &lines, &nlines) : oom(&p);
    rc_sb_free(&p.cur);
    if (rc < 0) {
        for (size_t k = 0; k < fields.n; k++)
            free(fields.v[k]);
        free(fields.v);
        free(lines);
        free(t->path);
        memset(t, 0, sizeof *t);
        return rc;
    }
    t->header = fields.v;
    t->nrows = nlines;
    t->cells = fields.v + t->ncols;
    t->line = lines;
    if ((rc = finish(t, err, errlen)) < 0)
        rc_csv_free(t);
    return rc;
}

int rc_csv_read(rc_csv *t, FILE *fp, const char *name, unsigned flags, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    rc_sb text = {0};
    if (rc_sb_read(&text, fp) < 0 && ferror(fp)) {
        rc_set_err(err, errlen, "%s: read error: %s", name, strerror(errno));
        rc_sb_free(&text);
        return RC_CSV_NOREAD;
    }
    size_t len = text.n;
    char *s = rc_sb_take(&text);
    if (!s) {
        rc_set_err(err, errlen, "%s: out of memory", name);
        return RC_CSV_NOREAD;
    }
    int rc = rc_csv_parse(t, s, len, name, flags, err, errlen);
    free(s);
    return rc;
}

int rc_csv_load(rc_csv *t, const char *path, unsigned flags, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        rc_set_err(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return RC_CSV_NOREAD;
    }
    int rc = rc_csv_read(t, fp, path, flags, err, errlen);
    fclose(fp);
    return rc;
}

void rc_csv_free(rc_csv *t)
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

int rc_csv_col(const rc_csv *t, const char *name)
{
    for (size_t c = 0; c < t->ncols; c++)
        if (!strcmp(t->header[c], name))
            return (int)c;
    return -1;
}

int rc_csv_require(const rc_csv *t, const char *const *names, size_t n, char *err, size_t errlen)
{
    for (size_t k = 0; k < n; k++) {
        if (rc_csv_col(t, names[k]) >= 0)
            continue;
        char cols[400] = "";
        size_t used = 0;
        for (size_t c = 0; c < t->ncols && used + 1 < sizeof cols; c++) {
            int w = snprintf(cols + used, sizeof cols - used, "%s%s", c ? ", " : "", t->header[c]);
            if (w < 0)
                break;
            used += (size_t)w;
        }
        if (used >= sizeof cols - 1)
            strcpy(cols + sizeof cols - 5, "...");
        rc_set_err(err, errlen, "%s:%zu: missing column '%s' (header has: %s)", t->path,
                   t->header_line, names[k], cols);
        return RC_CSV_BAD;
    }
    return 0;
}

int rc_csv_require_numeric(const rc_csv *t, const char *const *names, size_t n, char *err,
                           size_t errlen)
{
    if (rc_csv_require(t, names, n, err, errlen) < 0)
        return RC_CSV_BAD;
    for (size_t k = 0; k < n; k++) {
        int c = rc_csv_col(t, names[k]);
        for (size_t r = 0; r < t->nrows; r++) {
            if (!rc_csv_row_ok(t, r))
                continue;
            const char *s = rc_csv_str(t, r, c);
            double v = rc_csv_num(t, r, c);
            /* "nan"/"inf" written by a printf are numbers; empty or text is not */
            if (isnan(v) && strcmp(s, "nan") && strcmp(s, "-nan") && strcmp(s, "NaN")) {
                rc_set_err(err, errlen,
                           "%s:%zu: column '%s': '%s' is not a number; expected a number", t->path,
                           t->line[r], names[k], s);
                return RC_CSV_BAD;
            }
        }
    }
    return 0;
}

double rc_csv_num(const rc_csv *t, size_t row, int col)
{
    if (col < 0 || row >= t->nrows)
        return NAN;
    return t->num[row * t->ncols + (size_t)col];
}

const char *rc_csv_str(const rc_csv *t, size_t row, int col)
{
    if (col < 0 || row >= t->nrows)
        return "";
    return t->cells[row * t->ncols + (size_t)col];
}

int rc_csv_row_ok(const rc_csv *t, size_t row)
{
    int c = rc_csv_col(t, "status");
    if (c < 0)
        return 1;
    return !strcmp(rc_csv_str(t, row, c), "ok");
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

size_t rc_csv_unique(const rc_csv *t, int col, double *out, size_t cap)
{
    size_t n = 0;
    if (col < 0)
        return 0;
    for (size_t r = 0; r < t->nrows; r++) {
        if (!rc_csv_row_ok(t, r))
            continue;
        double v = rc_csv_num(t, r, col);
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
