/* test_track.c - the path tube's ring selection (rr_track_simplify). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "rr_track.h"

/* A hop as the renderer sees it at 100 Hz: 0.4 s still, a ballistic arc of
 * 1.2 s (3 m, 1.5 m up), then 2 s of decaying rocking of +-3 mm, then rest. */
static size_t hop(double *p, size_t cap)
{
    size_t n = 0;
    for (int k = 0; k < 400 && n < cap; k++, n++) {
        double t = 0.01 * k, x = 0, z = 0, y = 0;
        if (t >= 0.4 && t < 1.6) {
            double u = t - 0.4;
            x = 2.5 * u;
            z = -(5.0 * u - 0.5 * 9.81 * u * u) * 1.5 / 1.7657;
            y = 0.02 * sin(3 * u);
        } else if (t >= 1.6) {
            double u = t - 1.6;
            x = 3.0 + 0.003 * exp(-1.5 * u) * sin(12 * u);
            z = -0.001 * exp(-1.5 * u) * fabs(sin(12 * u));
        }
        p[3 * n] = x;
        p[3 * n + 1] = y;
        p[3 * n + 2] = z;
    }
    return n;
}

static void test_rings(void **state)
{
    (void)state;
    enum { CAP = 400 };
    static double pos[3 * CAP], kept[3 * CAP];
    static size_t at[CAP + 1];
    size_t n = hop(pos, CAP);
    size_t nk = rr_track_simplify(pos, n, kept, at);
    /* few rings, the ends among them, counts that only grow */
    assert_true(nk >= 3 && nk < n / 3);
    assert_memory_equal(kept, pos, 3 * sizeof(double));
    assert_memory_equal(kept + 3 * (nk - 1), pos + 3 * (n - 1), 3 * sizeof(double));
    assert_int_equal(at[0], 0);
    assert_int_equal(at[1], 1);
    assert_int_equal(at[n], nk);
    for (size_t k = 0; k < n; k++)
        assert_true(at[k + 1] >= at[k] && at[k + 1] - at[k] <= 2);
    /* every sample lies within the tolerance of the tube's polyline, and
     * the rings are samples, at most RR_PATH_MAX_M apart (unless one step
     * is longer) */
    for (size_t k = 0; k < n; k++) {
        double best = INFINITY;
        for (size_t r = 0; r + 1 < nk; r++) {
            double d = rr_seg_dist2(pos + 3 * k, kept + 3 * r, kept + 3 * r + 3);
            best = d < best ? d : best;
        }
        assert_true(best <= RR_PATH_TOL_M * RR_PATH_TOL_M * (1 + 1e-9));
    }
    double step2 = 0; /* the longest single step between samples */
    for (size_t k = 0; k + 1 < n; k++) {
        double d2 = rr_seg_dist2(pos + 3 * k + 3, pos + 3 * k, pos + 3 * k);
        step2 = d2 > step2 ? d2 : step2;
    }
    double lim2 = fmax(RR_PATH_MAX_M * RR_PATH_MAX_M, step2) * (1 + 1e-9);
    for (size_t r = 0; r + 1 < nk; r++)
        assert_true(rr_seg_dist2(kept + 3 * r + 3, kept + 3 * r, kept + 3 * r) <= lim2);
    /* a straight line at rest: only the two ends and the span limit */
    for (size_t k = 0; k < n; k++) {
        pos[3 * k] = 1e-5 * (double)k;
        pos[3 * k + 1] = pos[3 * k + 2] = 0;
    }
    nk = rr_track_simplify(pos, n, kept, at);
    assert_int_equal(nk, 2 + (n - 1) / (RR_PATH_MAX_SPAN + 1));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rings)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
