/* test_reports_ticks.c - nice-number ticks and their labels. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "rp_plot.h"

static void expect_ticks(double lo, double hi, int maxi, const double *want, int nwant, double step)
{
    double t[64], s = 0;
    int n = rp_nice_ticks(lo, hi, maxi, t, 64, &s);
    assert_int_equal(n, nwant);
    assert_true(fabs(s - step) < 1e-12 * (1 + step));
    for (int i = 0; i < n; i++)
        assert_true(fabs(t[i] - want[i]) < 1e-9 * (1 + fabs(want[i])));
}

static void test_known_ranges(void **state)
{
    (void)state;
    const double a[] = {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5};
    expect_ticks(0, 3.2, 8, a, 8, 0.5);
    const double b[] = {0, 0.2, 0.4, 0.6, 0.8, 1.0};
    expect_ticks(0, 1, 8, b, 6, 0.2);
    const double c[] = {0, 2, 4, 6, 8, 10};
    expect_ticks(0, 10, 8, c, 6, 2);
    const double d[] = {2000, 2250, 2500, 2750, 3000, 3250, 3500, 3750, 4000};
    expect_ticks(2000, 4000, 8, d, 9, 250);
    const double e[] = {-2, -1, 0, 1, 2, 3};
    expect_ticks(-1.3, 2.7, 8, e, 6, 1);
    const double f[] = {0, 20, 40, 60, 80, 100};
    expect_ticks(0, 100, 5, f, 6, 20);
    const double g[] = {-8, -6, -4, -2, 0};
    expect_ticks(-7.6, -0.8, 4, g, 5, 2);
    const double h[] = {0.001, 0.0015, 0.002};
    expect_ticks(0.0011, 0.0019, 3, h, 3, 0.0005);
}

static void test_reversed_and_degenerate(void **state)
{
    (void)state;
    double t[64], s;
    int n = rp_nice_ticks(3.2, 0, 8, t, 64, &s);
    assert_int_equal(n, 8);
    assert_true(t[0] == 0 && fabs(t[7] - 3.5) < 1e-12);
    n = rp_nice_ticks(5, 5, 8, t, 64, &s); /* widened around the value */
    assert_true(n >= 2 && t[0] <= 5 && t[n - 1] >= 5);
    n = rp_nice_ticks(0, 0, 8, t, 64, &s);
    assert_true(n >= 2 && t[0] <= 0 && t[n - 1] >= 0);
    assert_int_equal(rp_nice_ticks(NAN, 1, 8, t, 64, &s), 0);
    assert_int_equal(rp_nice_ticks(0, INFINITY, 8, t, 64, &s), 0);
    /* no negative zero */
    n = rp_nice_ticks(-1, 1, 4, t, 64, &s);
    for (int i = 0; i < n; i++)
        if (t[i] == 0)
            assert_false(signbit(t[i]));
}

static void test_labels(void **state)
{
    (void)state;
    char b[64];
    rp_tick_label(0.5, 0.5, b, sizeof b);
    assert_string_equal(b, "0.5");
    rp_tick_label(3, 0.5, b, sizeof b);
    assert_string_equal(b, "3.0");
    rp_tick_label(2500, 250, b, sizeof b);
    assert_string_equal(b, "2500");
    rp_tick_label(0.25, 0.25, b, sizeof b);
    assert_string_equal(b, "0.25");
    rp_tick_label(7.5, 2.5, b, sizeof b);
    assert_string_equal(b, "7.5");
    rp_tick_label(-1, 1, b, sizeof b);
    assert_string_equal(b, "\xE2\x88\x92"
                           "1"); /* U+2212 minus */
    rp_tick_label(1e-17, 0.2, b, sizeof b);
    assert_string_equal(b, "0.0");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_ranges),
        cmocka_unit_test(test_reversed_and_degenerate),
        cmocka_unit_test(test_labels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
