/* optim.h - small derivative-free optimiser and root finder (librc_numerics).
 *
 * rc_nelder_mead: Nelder-Mead simplex (Lagarias et al. 1998 coefficients
 * 1, 2, 0.5, 0.5), deterministic, for a handful of unknowns.  Used by the
 * trajectory shaping (C6) and the calibration.
 * rc_brent: Brent's root finder on a bracketing interval. */
#ifndef RC_OPTIM_H
#define RC_OPTIM_H

#include <stddef.h>

typedef double (*rc_objective)(const double *x, void *ctx);

typedef struct rc_nm_options {
    int max_evals; /* 0: 200 * n */
    double ftol;   /* stop when the simplex's f spread is below (0: 1e-10) */
    double xtol;   /* and its vertices are within xtol of the best (0: 1e-8) */
} rc_nm_options;

typedef struct rc_nm_result {
    double fmin;
    int evals;
    int iterations;
    int converged; /* 1 when ftol and xtol were met before max_evals */
} rc_nm_result;

/* Minimise f from x (n values; on return the best point).  step[i] is the
 * initial simplex edge along coordinate i (NULL: 5 % of |x_i| or 0.00025).
 * A NaN objective is treated as +inf.  Returns 0, or -1 on bad arguments. */
int rc_nelder_mead(rc_objective f, void *ctx, size_t n, double *x, const double *step,
                   const rc_nm_options *opt, rc_nm_result *res);

typedef double (*rc_fun1)(double x, void *ctx);

/* Root of f on [a, b] with f(a) = fa and f(b) = fb of opposite signs (or one
 * zero).  Stops when the bracket is below tol.  Returns 0 and *root, or -1
 * when not bracketed, f returned NaN, or max_iter was reached (*root then the
 * best estimate).  *evals counts calls of f. */
int rc_brent(rc_fun1 f, void *ctx, double a, double b, double fa, double fb, double tol,
             int max_iter, double *root, int *evals);

#endif
