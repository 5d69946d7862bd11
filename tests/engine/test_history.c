/* history.csv's number formatting (engine/history.c): rc_fmt_g9 writes the
 * bytes of printf's "%.9g" and rc_fmt_int those of "%d", for every kind of
 * value: random bit patterns over all exponents, the magnitudes a hop
 * produces, powers of ten and their neighbours, ties and near-ties of the
 * tenth digit, and the special values. */
#include <float.h>
#include <limits.h>

#include "common.h"

static uint64_t rng = 0x9E3779B97F4A7C15u;
static uint64_t next_u64(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static long checked;

static void same_as_printf(double v)
{
    char want[64], got[64];
    snprintf(want, sizeof want, "%.9g", v);
    size_t n = rc_fmt_g9(got, v);
    if (strcmp(want, got) != 0 || n != strlen(want))
        fail_msg("rc_fmt_g9(%a) = \"%s\" (length %zu), printf gives \"%s\"", v, got, n, want);
    checked++;
}

static void test_g9_random_bits(void **state)
{
    (void)state;
    for (int i = 0; i < 1000000; i++) {
        uint64_t b = next_u64();
        double v;
        memcpy(&v, &b, sizeof v);
        same_as_printf(v);
    }
}

static void test_g9_hop_magnitudes(void **state)
{
    (void)state;
    /* log-uniform over 1e-20 .. 1e7, either sign, as positions, rates,
     * forces and near-zero velocities at rest are */
    for (int i = 0; i < 1000000; i++) {
        double u = (double)(next_u64() >> 11) / 9007199254740992.0;
        double v = pow(10, -20 + 27 * u);
        same_as_printf(next_u64() & 1 ? -v : v);
    }
    /* short decimals (a dt grid, degrees): 0.0002 k and k / 8 */
    for (int k = -20000; k <= 20000; k++) {
        same_as_printf(k * 0.0002);
        same_as_printf(k / 8.0);
    }
}

static void test_g9_boundaries(void **state)
{
    (void)state;
    for (int e = -40; e <= 30; e++) {
        double p = pow(10, e);
        double vs[] = {p,
                       nextafter(p, 0),
                       nextafter(p, INFINITY),
                       p * 0.999999999,
                       p * 0.9999999995,
                       p * 0.99999999949,
                       p * 0.99999999951,
                       p * 1.000000005,
                       p * 9.999999995,
                       p * 1.5,
                       p * 0.00001};
        for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++) {
            same_as_printf(vs[i]);
            same_as_printf(-vs[i]);
        }
    }
    /* ties of the tenth digit, exact in binary, and their neighbours */
    double ties[] = {123456789.5, 123456788.5, 1234567895.0, 1234567885.0,   0.5, 2.5, 1e8 + 0.5,
                     999999999.5, 99999999.95, 0.1234567895, 0.0001234567895};
    for (size_t i = 0; i < sizeof ties / sizeof ties[0]; i++) {
        double t = ties[i];
        same_as_printf(t);
        same_as_printf(nextafter(t, 0));
        same_as_printf(nextafter(t, INFINITY));
    }
    double special[] = {0.0,
                        -0.0,
                        INFINITY,
                        -INFINITY,
                        NAN,
                        -NAN,
                        DBL_MAX,
                        -DBL_MAX,
                        DBL_MIN,
                        DBL_TRUE_MIN,
                        1e-30,
                        1e22,
                        nextafter(1e22, 0),
                        nextafter(1e-30, 0),
                        1e-5,
                        1e-4,
                        9.99999999e-5,
                        999999999.0,
                        1e9,
                        123456789.0,
                        1.0,
                        -1.0};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        same_as_printf(special[i]);
    assert_true(checked > 0);
}

static void test_int(void **state)
{
    (void)state;
    int vs[] = {0, 1, -1, 9, 10, 99, 100, 12345, -12345, INT_MAX, INT_MIN, 1000000000, -999999999};
    for (size_t i = 0; i < sizeof vs / sizeof vs[0]; i++) {
        char want[32], got[32];
        snprintf(want, sizeof want, "%d", vs[i]);
        size_t n = rc_fmt_int(got, vs[i]);
        assert_string_equal(got, want);
        assert_int_equal(n, strlen(want));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_g9_random_bits),
        cmocka_unit_test(test_g9_hop_magnitudes),
        cmocka_unit_test(test_g9_boundaries),
        cmocka_unit_test(test_int),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
