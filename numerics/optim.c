/* optim.c - Nelder-Mead simplex and Brent's root finder (see optim.h). */
#include "optim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double eval(rc_objective f, void *ctx, const double *x, int *evals)
{
    double v = f(x, ctx);
    (*evals)++;
    return isnan(v) ? HUGE_VAL : v;
}

int rc_nelder_mead(rc_objective f, void *ctx, size_t n, double *x, const double *step,
                   const rc_nm_options *opt, rc_nm_result *res)
{
    if (!f || !x || n == 0 || n > 64)
        return -1;
    int max_evals = opt && opt->max_evals > 0 ? opt->max_evals : 200 * (int)n;
    double ftol = opt && opt->ftol > 0 ? opt->ftol : 1e-10;
    double xtol = opt && opt->xtol > 0 ? opt->xtol : 1e-8;
    size_t m = n + 1;
    double *s = calloc(m * n, sizeof *s); /* vertices, row-major */
    double *fv = calloc(m, sizeof *fv);
    double *c = calloc(n, sizeof *c), *xr = calloc(n, sizeof *xr), *xe = calloc(n, sizeof *xe);
    if (!s || !fv || !c || !xr || !xe) {
        free(s), free(fv), free(c), free(xr), free(xe);
        return -1;
    }
    int evals = 0, iter = 0, converged = 0;
    for (size_t i = 0; i < m; i++) {
        memcpy(s + i * n, x, n * sizeof *x);
        if (i > 0) {
            size_t j = i - 1;
            double h = step ? step[j] : (x[j] != 0.0 ? 0.05 * fabs(x[j]) : 0.00025);
            s[i * n + j] += h;
        }
        fv[i] = eval(f, ctx, s + i * n, &evals);
    }
    for (;;) {
        /* order vertices by f (insertion sort; stable so ties keep order) */
        for (size_t i = 1; i < m; i++) {
            for (size_t k = i; k > 0 && fv[k] < fv[k - 1]; k--) {
                double t = fv[k];
                fv[k] = fv[k - 1];
                fv[k - 1] = t;
                for (size_t j = 0; j < n; j++) {
                    double u = s[k * n + j];
                    s[k * n + j] = s[(k - 1) * n + j];
                    s[(k - 1) * n + j] = u;
                }
            }
        }
        double xspread = 0.0;
        for (size_t i = 1; i < m; i++)
            for (size_t j = 0; j < n; j++)
                xspread = fmax(xspread, fabs(s[i * n + j] - s[j]));
        if (fabs(fv[n] - fv[0]) <= ftol && xspread <= xtol) {
            converged = 1;
            break;
        }
        if (evals >= max_evals)
            break;
        iter++;
        for (size_t j = 0; j < n; j++) {
            double sum = 0.0;
            for (size_t i = 0; i < n; i++)
                sum += s[i * n + j];
            c[j] = sum / (double)n;
        }
        double *w = s + n * n; /* worst vertex */
        for (size_t j = 0; j < n; j++)
            xr[j] = c[j] + (c[j] - w[j]);
        double fr = eval(f, ctx, xr, &evals);
        if (fr < fv[0]) {
            for (size_t j = 0; j < n; j++)
                xe[j] = c[j] + 2.0 * (c[j] - w[j]);
            double fe = eval(f, ctx, xe, &evals);
            if (fe < fr) {
                memcpy(w, xe, n * sizeof *w);
                fv[n] = fe;
            } else {
                memcpy(w, xr, n * sizeof *w);
                fv[n] = fr;
            }
            continue;
        }
        if (fr < fv[n - 1]) {
            memcpy(w, xr, n * sizeof *w);
            fv[n] = fr;
            continue;
        }
        /* contraction: outside when the reflection improved on the worst */
        int outside = fr < fv[n];
        for (size_t j = 0; j < n; j++)
            xe[j] = outside ? c[j] + 0.5 * (xr[j] - c[j]) : c[j] + 0.5 * (w[j] - c[j]);
        double fc = eval(f, ctx, xe, &evals);
        if (fc < (outside ? fr : fv[n])) {
            memcpy(w, xe, n * sizeof *w);
            fv[n] = fc;
            continue;
        }
        /* shrink toward the best */
        for (size_t i = 1; i < m; i++) {
            for (size_t j = 0; j < n; j++)
                s[i * n + j] = s[j] + 0.5 * (s[i * n + j] - s[j]);
            fv[i] = eval(f, ctx, s + i * n, &evals);
        }
    }
    memcpy(x, s, n * sizeof *x);
    if (res) {
        res->fmin = fv[0];
        res->evals = evals;
        res->iterations = iter;
        res->converged = converged;
    }
    free(s), free(fv), free(c), free(xr), free(xe);
    return 0;
}

int rc_brent(rc_fun1 f, void *ctx, double a, double b, double fa, double fb, double tol,
             int max_iter, double *root, int *evals)
{
    int ne = 0;
    if (evals)
        *evals = 0;
    if (isnan(fa) || isnan(fb))
        return -1;
    if (fa == 0.0) {
        *root = a;
        return 0;
    }
    if (fb == 0.0) {
        *root = b;
        return 0;
    }
    if ((fa > 0) == (fb > 0))
        return -1;
    double c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < max_iter; it++) {
        if ((fb > 0) == (fc > 0)) {
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (fabs(fc) < fabs(fb)) {
            a = b, b = c, c = a;
            fa = fb, fb = fc, fc = fa;
        }
        double tol1 = 2.0 * 2.2e-16 * fabs(b) + 0.5 * tol;
        double xm = 0.5 * (c - b);
        if (fabs(xm) <= tol1 || fb == 0.0) {
            *root = b;
            if (evals)
                *evals = ne;
            return 0;
        }
        if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {
            double s = fb / fa, p, q;
            if (a == c) {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                double qq = fa / fc, r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0)
                q = -q;
            p = fabs(p);
            double m1 = 3.0 * xm * q - fabs(tol1 * q), m2 = fabs(e * q);
            if (2.0 * p < (m1 < m2 ? m1 : m2)) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol1 ? d : (xm > 0 ? tol1 : -tol1);
        fb = f(b, ctx);
        ne++;
        if (isnan(fb)) {
            *root = b;
            if (evals)
                *evals = ne;
            return -1;
        }
    }
    *root = b;
    if (evals)
        *evals = ne;
    return -1;
}
