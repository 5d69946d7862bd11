/* rp_csv.h - a small robust CSV reader: header row, quoted fields (RFC 4180),
 * columns looked up by header name so that column order does not matter. */
#ifndef RP_CSV_H
#define RP_CSV_H

#include <stddef.h>
#include "rp_util.h"

typedef struct rp_table {
    char *path;
    size_t ncols, nrows;
    char **header;   /* ncols */
    char **cells;    /* nrows * ncols, row-major; never NULL */
    double *num;     /* same shape: the cell as a number, NaN when not numeric */
    size_t *line;    /* nrows: file line where each row starts (1-based) */
} rp_table;

/* Load PATH. Returns 0, or -1 with err = "PATH:LINE: what is wrong". */
int rp_table_load(rp_table *t, const char *path, rp_error *err);
/* Parse text held in memory (display name used in messages). */
int rp_table_parse(rp_table *t, const char *text, size_t len, const char *name, rp_error *err);
void rp_table_free(rp_table *t);

int rp_table_col(const rp_table *t, const char *name); /* -1 when absent */
/* Fail with "PATH: missing column 'NAME' (columns: ...)" unless all exist. */
int rp_table_require(const rp_table *t, const char *const *names, size_t n, rp_error *err);
/* Every row passing rp_table_row_ok must hold a number in these columns. */
int rp_table_require_numeric(const rp_table *t, const char *const *names, size_t n, rp_error *err);
double rp_table_num(const rp_table *t, size_t row, int col); /* NaN when col < 0 */
const char *rp_table_str(const rp_table *t, size_t row, int col);
/* A row counts unless it has a `status` column whose value is not "ok". */
int rp_table_row_ok(const rp_table *t, size_t row);

/* Sorted distinct numeric values of a column over ok rows; returns count. */
size_t rp_table_unique(const rp_table *t, int col, double *out, size_t cap);

#endif
