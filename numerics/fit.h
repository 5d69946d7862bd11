/* fit.h - least-squares fits (librc_numerics): a small linear system in the
 * least-squares sense, and the conic fit of an ellipse to scattered points. */
#ifndef RC_FIT_H
#define RC_FIT_H

#include <stddef.h>

typedef struct rc_ellipse {
    double center_x, center_y;
    double semi_major, semi_minor;
    double angle_deg; /* major axis from +x toward +y, in (-90, 90] */
    double residual;  /* RMS Sampson (first-order geometric) distance, units of x */
    double conic[6];  /* A x^2 + B xy + C y^2 + D x + E y + F = 0, unit norm */
} rc_ellipse;

/* Direct least-squares ellipse fit (Fitzgibbon et al. 1999, in the
 * numerically stable form of Halir & Flusser 1998) on centred, scaled
 * points.  Needs n >= 5 points not on a line.  Returns 0, or -1 when no
 * ellipse fits (fields then NaN). */
int rc_fit_ellipse(const double *x, const double *y, size_t n, rc_ellipse *e);

/* Least squares: x minimising |A x - y|^2 for m equations in n unknowns
 * (A row-major, m x n; 1 <= n <= RC_LSTSQ_MAX <= m), through the normal
 * equations A^T A x = A^T y, solved by Gauss-Jordan elimination without
 * pivoting (A^T A is symmetric positive definite when A has full column
 * rank).  For a handful of well-scaled unknowns (scale the rows to the
 * weights the caller wants).  Returns 0, or -1 on bad arguments or a zero
 * pivot (x then untouched). */
#define RC_LSTSQ_MAX 8
int rc_lstsq(const double *A, const double *y, size_t m, size_t n, double *x);

#endif
