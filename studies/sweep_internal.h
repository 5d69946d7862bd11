/* sweep_internal.h - the parts of the sweep runner (sweep.c) in their own
 * files: the cache (sweep_cache.c), the output files (sweep_write.c), the
 * break-even search (breakeven.c) and MPI (sweep_mpi.c). */
#ifndef RC_SWEEP_INTERNAL_H
#define RC_SWEEP_INTERNAL_H

#include "study_internal.h"

/* Fills *err with "out of memory for WHAT" and returns RC_ERR_RUNTIME. */
int rc_sweep_nomem(rc_error *err, const char *what);

/* A failed case: code and a copy of msg ("simulation failed" when empty).
 * Returns the code. When memory is short the result is marked out of
 * memory instead (rc_case_result_nomem: RC_ERR_RUNTIME, error NULL). */
int rc_case_result_fail(rc_case_result *r, int code, const char *msg);
int rc_case_result_nomem(rc_case_result *r);
int rc_case_result_oom(const rc_case_result *r); /* 1: marked out of memory */

/* "nan", "inf", "-inf" or %.9g (no "-0") */
void rc_write_num(FILE *f, double v);
int rc_sweep_write_results(const rc_study *st, const rc_case_result *res, const char *dir,
                           rc_error *err);
int rc_sweep_write_derived(const rc_study *st, const rc_case_result *res, const char *dir,
                           rc_error *err);
int rc_sweep_write_ellipses(const rc_study *st, const rc_ellipse_spec *es,
                            const rc_case_result *res, const char *dir, rc_error *err);

/* One break-even search: the wind (breakeven.wind_key) at which the quantity
 * crosses zero for breakeven.values[v]. */
typedef struct rc_be_item {
    const rc_study *st;
    const char *cache_dir;
    const char *assets_dir;
    size_t v; /* index into breakeven.values */
    double root, q_at_root;
    int evals, status; /* RC_BE_* */
    int oom;           /* memory ran short: the search is void */
    char *error;
} rc_be_item;
enum { RC_BE_OK, RC_BE_NO_BRACKET, RC_BE_ERROR, RC_BE_NOT_CONVERGED, RC_BE_BELOW_LOW_END };
void rc_breakeven_solve(rc_be_item *it);
int rc_sweep_write_breakeven(const rc_study *st, const rc_be_item *items, const char *dir,
                             rc_error *err);

/* Reorders the n case indices of todo so that the first case of each
 * vehicle (settle) comes first (sweep_order.c); results do not depend on it. */
void rc_sweep_order(const rc_study *st, size_t *todo, size_t n);

/* MPI (sweep_mpi.c): rank 0 of 1 without mpirun or without MPI support. */
void rc_sweep_mpi_setup(int use, int *rank, int *size);
/* The largest `stopped` over the ranks. */
int rc_sweep_mpi_any(int stopped, int size);
/* Every rank's results into rank 0's res (the other ranks send theirs).
 * RC_OK, or RC_ERR_RUNTIME with *err when memory is short on any rank. */
int rc_sweep_mpi_gather(rc_case_result *res, size_t n_cases, int rank, int size, rc_error *err);

#endif
