/* test_vec.c - the shared vector helpers (base/rc_vec.h): the cross product
 * of the axes and its aliasing (the renderer calls it in place), dot, and the
 * row-major matrix times a vector and its transpose, exactly. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "rc_vec.h"

static void test_cross_dot(void **state)
{
    (void)state;
    const double x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
    double z[3];
    rc_cross(x, y, z);
    assert_true(z[0] == 0 && z[1] == 0 && z[2] == 1);
    double a[3] = {1, 2, 3};
    const double b[3] = {-4, 5, 0.5};
    double ref[3];
    rc_cross(a, b, ref);
    assert_true(ref[0] == 2 * 0.5 - 3 * 5 && ref[1] == 3 * -4 - 1 * 0.5 &&
                ref[2] == 1 * 5 - 2 * -4);
    assert_true(rc_dot(ref, a) == 0 && rc_dot(ref, b) == 0); /* small integers: exact */
    rc_cross(a, b, a); /* in place: the same as into another array */
    assert_memory_equal(a, ref, sizeof ref);
    assert_true(rc_dot(b, b) == 16 + 25 + 0.25);
}

static void test_matrix_vector(void **state)
{
    (void)state;
    const double M[9] = {1, 2, 3, 4, 5, 6, 7, 8, 10}, v[3] = {1, -1, 2};
    double o[3], t[3];
    rc_mv(M, v, o);
    assert_true(o[0] == 1 - 2 + 6 && o[1] == 4 - 5 + 12 && o[2] == 7 - 8 + 20);
    rc_mtv(M, v, t);
    assert_true(t[0] == 1 - 4 + 14 && t[1] == 2 - 5 + 16 && t[2] == 3 - 6 + 20);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cross_dot),
        cmocka_unit_test(test_matrix_vector),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
