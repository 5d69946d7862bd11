/* test_fit.c - linear least squares on analytic cases; the conic fit recovers
 * known ellipses from noisy points. */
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
static double gauss(void)
{
    return sqrt(-2.0 * log(uniform())) * cos(2.0 * M_PI * uniform());
}

static void make(double cx, double cy, double a, double b, double ang_deg, double noise, size_t n,
                 double *x, double *y)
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

/* a square system: the exact solution */
static void test_lstsq_square(void **state)
{
    (void)state;
    const double A[9] = {4, 1, 0, 1, 3, 1, 0, 1, 2}, want[3] = {1, -2, 3};
    double y[3], x[3];
    for (int i = 0; i < 3; i++)
        y[i] = A[3 * i] * want[0] + A[3 * i + 1] * want[1] + A[3 * i + 2] * want[2];
    assert_int_equal(rc_lstsq(A, y, 3, 3, x), 0);
    for (int i = 0; i < 3; i++)
        assert_true(fabs(x[i] - want[i]) < 1e-14);
}

/* the regression line through (0,0) (1,1) (2,1) (3,2): slope Sxy / Sxx = 3 / 5,
 * intercept 1 - 0.6 * 1.5 = 0.1 */
static void test_lstsq_line(void **state)
{
    (void)state;
    const double A[8] = {1, 0, 1, 1, 1, 2, 1, 3}, y[4] = {0, 1, 1, 2};
    double x[2];
    assert_int_equal(rc_lstsq(A, y, 4, 2, x), 0);
    assert_true(fabs(x[0] - 0.1) < 1e-14);
    assert_true(fabs(x[1] - 0.6) < 1e-14);
}

/* an overdetermined system: the residual is orthogonal to every column */
static void test_lstsq_normal(void **state)
{
    (void)state;
    enum { M = 7, N = 3 };
    double A[M * N], y[M], x[N];
    uint32_t r =
        1; /* a fixed pseudo-random matrix (its own LCG: the noise of the ellipse tests is untouched) */
    for (int i = 0; i < M * N + M; i++) {
        r = r * 1664525u + 1013904223u;
        double v = (double)(r >> 8) / 16777216.0 - 0.5;
        if (i < M * N)
            A[i] = v;
        else
            y[i - M * N] = v;
    }
    assert_int_equal(rc_lstsq(A, y, M, N, x), 0);
    for (int j = 0; j < N; j++) {
        double g = 0;
        for (int i = 0; i < M; i++)
            g +=
                A[i * N + j] * (A[i * N] * x[0] + A[i * N + 1] * x[1] + A[i * N + 2] * x[2] - y[i]);
        assert_true(fabs(g) < 1e-13);
    }
}

/* rank deficient (two equal columns) and bad sizes: -1, x untouched */
static void test_lstsq_refused(void **state)
{
    (void)state;
    const double A[6] = {1, 1, 2, 2, 3, 3}, y[3] = {1, 2, 3};
    double x[RC_LSTSQ_MAX + 1] = {7, 7};
    assert_int_equal(rc_lstsq(A, y, 3, 2, x), -1);
    assert_true(x[0] == 7 && x[1] == 7);
    assert_int_equal(rc_lstsq(A, y, 1, 2, x), -1);                 /* fewer equations */
    assert_int_equal(rc_lstsq(A, y, 3, 0, x), -1);                 /* no unknown */
    assert_int_equal(rc_lstsq(A, y, 20, RC_LSTSQ_MAX + 1, x), -1); /* too many */
    assert_true(x[0] == 7 && x[1] == 7);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lstsq_square), cmocka_unit_test(test_lstsq_line),
        cmocka_unit_test(test_lstsq_normal), cmocka_unit_test(test_lstsq_refused),
        cmocka_unit_test(test_exact),        cmocka_unit_test(test_noisy),
        cmocka_unit_test(test_degenerate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
