/* rc_csv.h - the one CSV reader (library rc_base: the C library only).
 *
 * A header row names the columns, so that readers look columns up by name
 * and column order does not matter. Fields follow RFC 4180: quoted fields
 * may hold commas, newlines and doubled quotes; lines end in LF or CRLF;
 * blank lines and a UTF-8 byte-order mark are skipped; with RC_CSV_COMMENTS
 * a line whose first byte is '#' is a comment. Every row has as many fields
 * as the header. Each cell is also read as a number with strtod (exact: a
 * %.17g double reads back bit for bit), NaN when it is not one.
 *
 * Errors are one line in ERR (ERRLEN bytes): "NAME:LINE: what is wrong",
 * with "; expected ..." where there is one thing to expect. The functions
 * that can fail return 0, RC_CSV_BAD for bad content or RC_CSV_NOREAD when
 * the file cannot be read or memory is short. */
#ifndef RC_CSV_H
#define RC_CSV_H

#include <stdio.h>
#include <stddef.h>

enum {
    RC_CSV_BAD = -1,    /* the text is not a table of the kind asked for */
    RC_CSV_NOREAD = -2, /* cannot open or read the file, or out of memory */
};

enum {
    RC_CSV_COMMENTS = 1, /* lines starting with '#' are comments */
};

typedef struct rc_csv {
    char *path; /* the name used in messages */
    size_t ncols, nrows;
    size_t header_line; /* the file line of the header (1-based) */
    char **header;      /* ncols */
    char **cells;       /* nrows * ncols, row-major; never NULL */
    double *num;        /* same shape: the cell as a number, NaN when not numeric */
    size_t *line;       /* nrows: file line where each row starts (1-based) */
} rc_csv;

/* Reads PATH. T is left empty (rc_csv_free is harmless) on failure. */
int rc_csv_load(rc_csv *t, const char *path, unsigned flags, char *err, size_t errlen);
/* Reads an open stream to its end (NAME in messages); FP stays open. */
int rc_csv_read(rc_csv *t, FILE *fp, const char *name, unsigned flags, char *err, size_t errlen);
/* Parses LEN bytes of TEXT held in memory. */
int rc_csv_parse(rc_csv *t, const char *text, size_t len, const char *name, unsigned flags,
                 char *err, size_t errlen);
void rc_csv_free(rc_csv *t);

int rc_csv_col(const rc_csv *t, const char *name); /* -1 when absent */
/* Fails with "PATH:LINE: missing column 'NAME' (header has: ...)" unless
 * every one of the N NAMES is a column. */
int rc_csv_require(const rc_csv *t, const char *const *names, size_t n, char *err, size_t errlen);
/* As rc_csv_require, and every row passing rc_csv_row_ok must hold a number
 * (or nan, -nan, NaN as a printf writes them) in these columns. */
int rc_csv_require_numeric(const rc_csv *t, const char *const *names, size_t n, char *err,
                           size_t errlen);
double rc_csv_num(const rc_csv *t, size_t row, int col);      /* NaN when col < 0 */
const char *rc_csv_str(const rc_csv *t, size_t row, int col); /* "" when col < 0 */
/* A row counts unless it has a `status` column whose value is not "ok". */
int rc_csv_row_ok(const rc_csv *t, size_t row);
/* Sorted distinct numeric values of a column over ok rows (values within
 * 1e-9 relative are one); at most CAP of them into OUT; returns the count. */
size_t rc_csv_unique(const rc_csv *t, int col, double *out, size_t cap);

#endif
