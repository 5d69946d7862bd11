/* test_optim.c - Nelder-Mead on Rosenbrock, Brent on known roots. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "optim.h"

static double rosenbrock(const double *x, void *ctx)
{
    int *calls = ctx;
    (*calls)++;
    double a = 1.0 - x[0], b = x[1] - x[0] * x[0];
    return a * a + 100.0 * b * b;
}

static void test_rosenbrock_2d(void **state)
{
    (void)state;
    double x[2] = {-1.2, 1.0};
    int calls = 0;
    rc_nm_options o = {.max_evals = 5000, .ftol = 1e-14, .xtol = 1e-9};
    rc_nm_result r;
    assert_int_equal(rc_nelder_mead(rosenbrock, &calls, 2, x, NULL, &o, &r), 0);
    assert_true(r.converged);
    assert_int_equal(r.evals, calls);
    assert_true(fabs(x[0] - 1.0) < 1e-5);
    assert_true(fabs(x[1] - 1.0) < 1e-5);
    assert_true(r.fmin < 1e-10);
}

static double rosen_nd(const double *x, void *ctx)
{
    (void)ctx;
    double s = 0;
    for (int i = 0; i < 3; i++) {
        double a = 1.0 - x[i], b = x[i + 1] - x[i] * x[i];
        s += a * a + 100.0 * b * b;
    }
    return s;
}

static void test_rosenbrock_4d_deterministic(void **state)
{
    (void)state;
    double x1[4] = {0, 0, 0, 0}, x2[4] = {0, 0, 0, 0}, step[4] = {0.5, 0.5, 0.5, 0.5};
    rc_nm_options o = {.max_evals = 20000, .ftol = 1e-16, .xtol = 1e-10};
    rc_nm_result r1, r2;
    rc_nelder_mead(rosen_nd, NULL, 4, x1, step, &o, &r1);
    rc_nelder_mead(rosen_nd, NULL, 4, x2, step, &o, &r2);
    for (int i = 0; i < 4; i++) {
        assert_true(fabs(x1[i] - 1.0) < 1e-4);
        assert_true(x1[i] == x2[i]);
    }
    assert_int_equal(r1.evals, r2.evals);
}

static double nan_wall(const double *x, void *ctx)
{
    (void)ctx;
    if (x[0] < 0.5)
        return NAN; /* treated as +inf */
    return (x[0] - 2.0) * (x[0] - 2.0);
}

static void test_nan_is_infinite(void **state)
{
    (void)state;
    double x[1] = {3.0};
    rc_nm_result r;
    rc_nelder_mead(nan_wall, NULL, 1, x, NULL, NULL, &r);
    assert_true(fabs(x[0] - 2.0) < 1e-4);
}

static double cubic(double x, void *ctx)
{
    (void)ctx;
    return x * x * x - 2.0 * x - 5.0; /* root 2.0945514815423265 */
}

static void test_brent(void **state)
{
    (void)state;
    double root;
    int ne;
    assert_int_equal(
        rc_brent(cubic, NULL, 2, 3, cubic(2, NULL), cubic(3, NULL), 1e-12, 100, &root, &ne), 0);
    assert_true(fabs(root - 2.0945514815423265) < 1e-10);
    assert_true(ne < 15);
    /* not bracketed */
    assert_int_equal(
        rc_brent(cubic, NULL, 3, 4, cubic(3, NULL), cubic(4, NULL), 1e-12, 100, &root, &ne), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rosenbrock_2d),
        cmocka_unit_test(test_rosenbrock_4d_deterministic),
        cmocka_unit_test(test_nan_is_infinite),
        cmocka_unit_test(test_brent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
