/* fit.c - linear least squares and the direct least-squares ellipse fit (see fit.h). */
#include "fit.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int rc_lstsq(const double *A, const double *y, size_t m, size_t n, double *x)
{
    if (!A || !y || !x || n < 1 || n > RC_LSTSQ_MAX || m < n)
        return -1;
    double N[RC_LSTSQ_MAX][RC_LSTSQ_MAX + 1]; /* [A^T A | A^T y] */
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            N[i][j] = 0;
            for (size_t k = 0; k < m; k++)
                N[i][j] += A[k * n + i] * A[k * n + j];
        }
        N[i][n] = 0;
        for (size_t k = 0; k < m; k++)
            N[i][n] += A[k * n + i] * y[k];
    }
    for (size_t i = 0; i < n; i++) {
        if (!(fabs(N[i][i]) > 0))
            return -1;
        for (size_t j = 0; j < n; j++)
            if (j != i) {
                double f = N[j][i] / N[i][i];
                for (size_t k = 0; k <= n; k++)
                    N[j][k] -= f * N[i][k];
            }
    }
    for (size_t i = 0; i < n; i++)
        x[i] = N[i][n] / N[i][i];
    return 0;
}

static int inv3(const double a[3][3], double r[3][3])
{
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (!(fabs(det) > 1e-300))
        return -1;
    double id = 1.0 / det;
    r[0][0] = c00 * id;
    r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
    r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
    r[1][0] = c01 * id;
    r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
    r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
    r[2][0] = c02 * id;
    r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
    r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
    return 0;
}

/* Real roots of x^3 + p2 x^2 + p1 x + p0, Newton-polished. */
static int cubic_roots(double p2, double p1, double p0, double r[3])
{
    double q = (p2 * p2 - 3.0 * p1) / 9.0;
    double rr = (2.0 * p2 * p2 * p2 - 9.0 * p2 * p1 + 27.0 * p0) / 54.0;
    int n;
    if (rr * rr < q * q * q) {
        double th = acos(fmax(-1.0, fmin(1.0, rr / sqrt(q * q * q))));
        double sq = -2.0 * sqrt(q);
        r[0] = sq * cos(th / 3.0) - p2 / 3.0;
        r[1] = sq * cos((th + 2.0 * M_PI) / 3.0) - p2 / 3.0;
        r[2] = sq * cos((th - 2.0 * M_PI) / 3.0) - p2 / 3.0;
        n = 3;
    } else {
        double A = -copysign(cbrt(fabs(rr) + sqrt(rr * rr - q * q * q)), rr);
        double B = A != 0.0 ? q / A : 0.0;
        r[0] = A + B - p2 / 3.0;
        n = 1;
    }
    for (int i = 0; i < n; i++) {
        for (int it = 0; it < 4; it++) {
            double x = r[i];
            double f = ((x + p2) * x + p1) * x + p0, df = (3.0 * x + 2.0 * p2) * x + p1;
            if (df == 0.0)
                break;
            r[i] = x - f / df;
        }
    }
    return n;
}

static void set_nan(rc_ellipse *e)
{
    double nan = NAN;
    e->center_x = e->center_y = e->semi_major = e->semi_minor = e->angle_deg = e->residual = nan;
    for (int i = 0; i < 6; i++)
        e->conic[i] = nan;
}

int rc_fit_ellipse(const double *x, const double *y, size_t n, rc_ellipse *e)
{
    set_nan(e);
    if (n < 5)
        return -1;
    double mx = 0, my = 0;
    for (size_t i = 0; i < n; i++)
        mx += x[i], my += y[i];
    mx /= (double)n;
    my /= (double)n;
    double sc = 0;
    for (size_t i = 0; i < n; i++)
        sc += (x[i] - mx) * (x[i] - mx) + (y[i] - my) * (y[i] - my);
    sc = sqrt(sc / (double)n);
    if (!(sc > 0) || !isfinite(sc))
        return -1;
    /* scatter matrices of D1 = [u^2 uv v^2], D2 = [u v 1] */
    double S1[3][3] = {{0}}, S2[3][3] = {{0}}, S3[3][3] = {{0}};
    for (size_t i = 0; i < n; i++) {
        double u = (x[i] - mx) / sc, v = (y[i] - my) / sc;
        double d1[3] = {u * u, u * v, v * v}, d2[3] = {u, v, 1.0};
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) {
                S1[r][c] += d1[r] * d1[c];
                S2[r][c] += d1[r] * d2[c];
                S3[r][c] += d2[r] * d2[c];
            }
    }
    double S3i[3][3], T[3][3], M[3][3], Mp[3][3];
    if (inv3(S3, S3i))
        return -1;
    for (int r = 0; r < 3; r++) /* T = -S3^-1 S2^T */
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += S3i[r][k] * S2[c][k];
            T[r][c] = -s;
        }
    for (int r = 0; r < 3; r++) /* M = S1 + S2 T */
        for (int c = 0; c < 3; c++) {
            double s = S1[r][c];
            for (int k = 0; k < 3; k++)
                s += S2[r][k] * T[k][c];
            M[r][c] = s;
        }
    for (int c = 0; c < 3; c++) { /* C1^-1 M */
        Mp[0][c] = M[2][c] / 2.0;
        Mp[1][c] = -M[1][c];
        Mp[2][c] = M[0][c] / 2.0;
    }
    double tr = Mp[0][0] + Mp[1][1] + Mp[2][2];
    double c1 = Mp[0][0] * Mp[1][1] - Mp[0][1] * Mp[1][0] + Mp[0][0] * Mp[2][2] -
                Mp[0][2] * Mp[2][0] + Mp[1][1] * Mp[2][2] - Mp[1][2] * Mp[2][1];
    double det = Mp[0][0] * (Mp[1][1] * Mp[2][2] - Mp[1][2] * Mp[2][1]) -
                 Mp[0][1] * (Mp[1][0] * Mp[2][2] - Mp[1][2] * Mp[2][0]) +
                 Mp[0][2] * (Mp[1][0] * Mp[2][1] - Mp[1][1] * Mp[2][0]);
    double lam[3];
    int nr = cubic_roots(-tr, c1, -det, lam);
    double best[3] = {0}, best_cond = 0;
    int found = 0;
    for (int k = 0; k < nr; k++) {
        double A[3][3];
        memcpy(A, Mp, sizeof A);
        for (int i = 0; i < 3; i++)
            A[i][i] -= lam[k];
        /* null vector: the largest cross product of two rows */
        double v[3] = {0}, vn = 0;
        for (int i = 0; i < 3; i++) {
            const double *p = A[i], *q = A[(i + 1) % 3];
            double w[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                           p[0] * q[1] - p[1] * q[0]};
            double wn = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
            if (wn > vn)
                vn = wn, v[0] = w[0], v[1] = w[1], v[2] = w[2];
        }
        if (!(vn > 0))
            continue;
        double cond = 4.0 * v[0] * v[2] - v[1] * v[1];
        double nrm = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if (cond / nrm > best_cond) {
            best_cond = cond / nrm;
            memcpy(best, v, sizeof best);
            found = 1;
        }
    }
    if (!found)
        return -1;
    double a[6];
    a[0] = best[0], a[1] = best[1], a[2] = best[2];
    for (int r = 0; r < 3; r++)
        a[3 + r] = T[r][0] * best[0] + T[r][1] * best[1] + T[r][2] * best[2];
    double A = a[0], B = a[1], C = a[2], D = a[3], E = a[4], F = a[5];
    double den = B * B - 4.0 * A * C;
    if (!(den < 0))
        return -1;
    double u0 = (2.0 * C * D - B * E) / den, v0 = (2.0 * A * E - B * D) / den;
    double F0 = A * u0 * u0 + B * u0 * v0 + C * v0 * v0 + D * u0 + E * v0 + F;
    double mean = 0.5 * (A + C), R = sqrt(0.25 * (A - C) * (A - C) + 0.25 * B * B);
    double l1 = mean - R, l2 = mean + R; /* l1 <= l2 */
    double ax1 = -F0 / l1, ax2 = -F0 / l2;
    if (!(ax1 > 0 && ax2 > 0))
        return -1;
    double phi = atan2(B, A - C); /* direction of the larger eigenvalue: 2 theta */
    /* with F0 < 0 the eigenvalues are positive and the smaller one (l1) is
     * the major axis; with F0 > 0 both are negative and l2 is the major axis */
    double major_u = sqrt(fmax(ax1, ax2)), minor_u = sqrt(fmin(ax1, ax2));
    double th = 0.5 * phi; /* direction of l2 */
    if (ax1 > ax2)         /* major along l1: perpendicular to l2 */
        th += 0.5 * M_PI;
    double deg = th * 180.0 / M_PI;
    while (deg > 90.0)
        deg -= 180.0;
    while (deg <= -90.0)
        deg += 180.0;
    /* Sampson residual in the original units */
    double ss = 0;
    for (size_t i = 0; i < n; i++) {
        double u = (x[i] - mx) / sc, v = (y[i] - my) / sc;
        double q = A * u * u + B * u * v + C * v * v + D * u + E * v + F;
        double gx = 2.0 * A * u + B * v + D, gy = B * u + 2.0 * C * v + E;
        double g2 = gx * gx + gy * gy;
        double d = g2 > 0 ? q / sqrt(g2) : 0.0;
        ss += d * d;
    }
    e->center_x = mx + sc * u0;
    e->center_y = my + sc * v0;
    e->semi_major = sc * major_u;
    e->semi_minor = sc * minor_u;
    e->angle_deg = deg;
    e->residual = sc * sqrt(ss / (double)n);
    /* conic in original coordinates: substitute u = (x - mx)/sc, v = (y - my)/sc */
    double s2 = sc * sc;
    double cA = A / s2, cB = B / s2, cC = C / s2;
    double cD = D / sc - 2.0 * A * mx / s2 - B * my / s2;
    double cE = E / sc - 2.0 * C * my / s2 - B * mx / s2;
    double cF =
        A * mx * mx / s2 + B * mx * my / s2 + C * my * my / s2 - D * mx / sc - E * my / sc + F;
    double nn = sqrt(cA * cA + cB * cB + cC * cC + cD * cD + cE * cE + cF * cF);
    double cc[6] = {cA, cB, cC, cD, cE, cF};
    for (int i = 0; i < 6; i++)
        e->conic[i] = cc[i] / nn;
    return 0;
}
