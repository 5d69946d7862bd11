/* test_fit.c - the conic fit recovers known ellipses from noisy points. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "fit.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* deterministic Gaussian noise (LCG + Box-Muller) */
static uint64_t seed = 12345;
static double uniform(void)
{
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((double)(seed >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void) { return sqrt(-2.0 * log(uniform())) * cos(2.0 * M_PI * uniform()); }

static void make(double cx, double cy, double a, double b, double ang_deg, double noise, size_t n, double *x,
                 double *y)
{
    double th = ang_deg * M_PI / 180.0;
    for (size_t i = 0; i < n; i++) {
        double t = 2.0 * M_PI * (double)i / (double)n;
        double u = a * cos(t), v = b * sin(t);
        x[i] = cx + u * cos(th) - v * sin(th) + noise * gauss();
        y[i] = cy + u * sin(th) + v * cos(th) + noise * gauss();
    }
}

static double angle_diff(double a, double b)
{
    double d = fmod(a - b, 180.0);
    if (d > 90)
        d -= 180;
    if (d < -90)
        d += 180;
    return fabs(d);
}

static void test_exact(void **state)
{
    (void)state;
    double x[36], y[36];
    make(3.0, -1.5, 2.0, 0.8, 30.0, 0.0, 36, x, y);
    rc_ellipse e;
    assert_int_equal(rc_fit_ellipse(x, y, 36, &e), 0);
    assert_true(fabs(e.center_x - 3.0) < 1e-9);
    assert_true(fabs(e.center_y + 1.5) < 1e-9);
    assert_true(fabs(e.semi_major - 2.0) < 1e-9);
    assert_true(fabs(e.semi_minor - 0.8) < 1e-9);
    assert_true(angle_diff(e.angle_deg, 30.0) < 1e-7);
    assert_true(e.residual < 1e-9);
}

static void test_noisy(void **state)
{
    (void)state;
    enum { N = 200 };
    double x[N], y[N];
    const double angles[] = {-60.0, 0.0, 45.0, 89.0};
    for (size_t k = 0; k < 4; k++) {
        make(-0.4, 12.0, 1.5, 0.6, angles[k], 0.01, N, x, y);
        rc_ellipse e;
        assert_int_equal(rc_fit_ellipse(x, y, N, &e), 0);
        assert_true(fabs(e.center_x + 0.4) < 0.01);
        assert_true(fabs(e.center_y - 12.0) < 0.01);
        assert_true(fabs(e.semi_major - 1.5) < 0.02);
        assert_true(fabs(e.semi_minor - 0.6) < 0.02);
        assert_true(angle_diff(e.angle_deg, angles[k]) < 1.0);
        assert_true(e.residual > 0.005 && e.residual < 0.02); /* about the noise level */
        assert_true(e.angle_deg > -90.0 && e.angle_deg <= 90.0);
    }
}

static void test_degenerate(void **state)
{
    (void)state;
    double x[10], y[10];
    for (int i = 0; i < 10; i++)
        x[i] = i, y[i] = 2.0 * i; /* a line */
    rc_ellipse e;
    assert_int_equal(rc_fit_ellipse(x, y, 10, &e), -1);
    assert_true(isnan(e.semi_major));
    assert_int_equal(rc_fit_ellipse(x, y, 3, &e), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact),
        cmocka_unit_test(test_noisy),
        cmocka_unit_test(test_degenerate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
