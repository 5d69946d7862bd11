/* rr_shadow.c - where shadows can fall (see rr_shadow.h). */
#include "rr_shadow.h"

#include <math.h>

#include "rr_math.h"

void rr_box_empty(rr_box3 *b)
{
    for (int i = 0; i < 3; i++) {
        b->lo[i] = INFINITY;
        b->hi[i] = -INFINITY;
    }
}

void rr_box_point(rr_box3 *b, const double p[3], double r)
{
    for (int i = 0; i < 3; i++) {
        b->lo[i] = fmin(b->lo[i], p[i] - r);
        b->hi[i] = fmax(b->hi[i], p[i] + r);
    }
}

void rr_box_corner(const rr_box3 *b, int k, double p[3])
{
    for (int i = 0; i < 3; i++)
        p[i] = k & (1 << i) ? b->hi[i] : b->lo[i];
}

void rr_box_posed(const rr_box3 *body, const double R[9], const double t[3], rr_box3 *out)
{
    rr_box_empty(out);
    for (int k = 0; k < 8; k++) {
        double q[3], p[3];
        rr_box_corner(body, k, q);
        for (int i = 0; i < 3; i++)
            p[i] = t[i] + R[3 * i] * q[0] + R[3 * i + 1] * q[1] + R[3 * i + 2] * q[2];
        rr_box_point(out, p, 0);
    }
}

void rr_box_obstacle(const rc_snap_obstacle *ob, rr_box3 *b)
{
    const double *p = ob->p;
    rr_box_empty(b);
    if (ob->kind == RC_OBS_PLANE) { /* the slab: a square of half-side ext */
        double ext = (p[6] > 0 ? p[6] : 40.0) * 1.4143 + 0.02;
        rr_box_point(b, p, ext);
    } else if (ob->kind == RC_OBS_BOX) {
        for (int i = 0; i < 3; i++) {
            b->lo[i] = p[i] - fabs(p[3 + i]);
            b->hi[i] = p[i] + fabs(p[3 + i]);
        }
    } else if (ob->kind == RC_OBS_CYLINDER) {
        const double lo[3] = {p[0], p[1], fmin(p[4] - p[3], p[4])};
        const double hi[3] = {p[0], p[1], fmax(p[4] - p[3], p[4])};
        rr_box_point(b, lo, fabs(p[2]));
        rr_box_point(b, hi, fabs(p[2]));
    }
}

int rr_shadow_reaches(const double ldir[3], const rr_box3 *c, const rr_box3 *r)
{
    if (!(c->lo[0] <= c->hi[0]) || !(r->lo[0] <= r->hi[0]) || ldir[2] >= 0)
        return 1;                             /* empty or no sun above: be conservative */
    double T = fmax(c->lo[2] / ldir[2], 0.0); /* the highest point reaches z = 0 */
    for (int i = 0; i < 3; i++) {
        double a = c->lo[i] - T * ldir[i], b = c->hi[i] - T * ldir[i];
        double lo = fmin(c->lo[i], fmin(a, b)), hi = fmax(c->hi[i], fmax(a, b));
        if (hi < r->lo[i] || lo > r->hi[i])
            return 0;
    }
    return 1;
}

void rr_shadow_footprint(const double ldir[3], const double ctr[3], double E, double lo[2],
                         double hi[2])
{
    lo[0] = lo[1] = INFINITY;
    hi[0] = hi[1] = -INFINITY;
    double f[3] = {-ldir[0], -ldir[1], -ldir[2]}, sx[3], u[3];
    const double up[3] = {1, 0, 0};
    rc_cross(f, up, sx);
    rr_v3_normalize(sx);
    rc_cross(sx, f, u);
    for (int k = 0; k < 4; k++) {
        double a = (k & 1 ? 1.04 : -1.04) * E, b = (k & 2 ? 1.04 : -1.04) * E, p[3];
        for (int i = 0; i < 3; i++)
            p[i] = ctr[i] + a * sx[i] + b * u[i];
        double t = p[2] / ldir[2];
        for (int i = 0; i < 2; i++) {
            double q = p[i] - t * ldir[i];
            lo[i] = fmin(lo[i], q);
            hi[i] = fmax(hi[i], q);
        }
    }
}

/* 2-D cross product of (a - o) and (b - o). */
static double cross2(const double o[2], const double a[2], const double b[2])
{
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/* The convex hull of n <= 8 points (monotone chain), counter-clockwise, into
 * h (room for n + 1); returns its vertex count. */
static int hull2(double p[][2], int n, double h[][2])
{
    for (int i = 1; i < n; i++) /* insertion sort by x, then y */
        for (int j = i;
             j > 0 && (p[j][0] < p[j - 1][0] || (p[j][0] == p[j - 1][0] && p[j][1] < p[j - 1][1]));
             j--) {
            double t0 = p[j][0], t1 = p[j][1];
            p[j][0] = p[j - 1][0];
            p[j][1] = p[j - 1][1];
            p[j - 1][0] = t0;
            p[j - 1][1] = t1;
        }
    int k = 0;
    for (int i = 0; i < n; i++) { /* lower chain */
        while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0)
            k--;
        h[k][0] = p[i][0];
        h[k++][1] = p[i][1];
    }
    for (int i = n - 2, lo = k + 1; i >= 0; i--) { /* upper chain */
        while (k >= lo && cross2(h[k - 2], h[k - 1], p[i]) <= 0)
            k--;
        h[k][0] = p[i][0];
        h[k++][1] = p[i][1];
    }
    return k > 1 ? k - 1 : k; /* the last point repeats the first */
}

/* Clips the convex polygon q (n vertices) to the half-plane sgn * (x_axis -
 * c) <= 0 into r; returns the new count (at most n + 1). */
static int clip2(double q[][2], int n, int axis, double c, double sgn, double r[][2])
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const double *a = q[i], *b = q[(i + 1) % n];
        double da = sgn * (a[axis] - c), db = sgn * (b[axis] - c);
        if (da <= 0) {
            r[m][0] = a[0];
            r[m++][1] = a[1];
        }
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
            double t = da / (da - db);
            r[m][0] = a[0] + t * (b[0] - a[0]);
            r[m++][1] = a[1] + t * (b[1] - a[1]);
        }
    }
    return m;
}

int rr_shadow_poly(const double ldir[3], const rr_box3 *b, double pad, const double lo[2],
                   const double hi[2], double out[][2])
{
    if (!(b->lo[0] <= b->hi[0]))
        return 0;
    rr_box3 g = *b;
    for (int i = 0; i < 3; i++) {
        g.lo[i] -= pad;
        g.hi[i] += pad;
    }
    double pts[8][2], A[RR_SHADOW_POLY_MAX][2], B[RR_SHADOW_POLY_MAX][2];
    for (int k = 0; k < 8; k++) {
        double p[3];
        rr_box_corner(&g, k, p);
        p[2] = fmin(p[2], 0.0);
        double t = p[2] / ldir[2];
        pts[k][0] = p[0] - t * ldir[0];
        pts[k][1] = p[1] - t * ldir[1];
    }
    int n = hull2(pts, 8, A); /* <= 8 vertices; each clip adds at most one */
    n = clip2(A, n, 0, lo[0], -1, B);
    n = clip2(B, n, 0, hi[0], 1, A);
    n = clip2(A, n, 1, lo[1], -1, B);
    n = clip2(B, n, 1, hi[1], 1, out);
    return n >= 3 ? n : 0;
}
