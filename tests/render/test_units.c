/* test_units.c - renderer pieces on their own: the path tube's ring
 * selection (rr_track_simplify) and the encoder's colour conversion. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rr_encoder.h"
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

/* BT.709 limited range from full-range R'G'B' in floating point: the
 * conversion's integer coefficients must round to the same codes (within
 * one code: they are 16-bit fixed point) and, exactly, agree with a plain
 * per-pixel rendering of the same integer formula (the oracle). */
static uint8_t oracle_y(const uint8_t *p)
{
    int32_t b = p[0], g = p[1], r = p[2];
    return (uint8_t)((11966 * r + 40254 * g + 4064 * b + (16 << 16) + 32768) >> 16);
}

static void oracle_uv(const uint8_t *a, const uint8_t *c, uint8_t *u, uint8_t *v)
{
    int32_t b = a[0] + a[4] + c[0] + c[4], g = a[1] + a[5] + c[1] + c[5],
            r = a[2] + a[6] + c[2] + c[6];
    *u = (uint8_t)((-6596 * r - 22189 * g + 28785 * b + (128 << 18) + (1 << 17)) >> 18);
    *v = (uint8_t)((28785 * r - 26146 * g - 2639 * b + (128 << 18) + (1 << 17)) >> 18);
}

static void test_yuv(void **state)
{
    (void)state;
    enum { W = 198, H = 46, STRIDE = 4 * W + 12 }; /* odd half-width, padded rows */
    static uint8_t px[STRIDE * H], Y[W * H], U[W * H / 4], V[W * H / 4];
    uint32_t x = 12345;
    for (size_t i = 0; i < sizeof px; i++) {
        x = x * 1664525u + 1013904223u;
        px[i] = (uint8_t)(x >> 24);
    }
    /* known colours in the first 2x2 blocks: black, white, pure R, G, B */
    const uint8_t known[5][3] = {{0, 0, 0}, {255, 255, 255}, {0, 0, 255}, {0, 255, 0}, {255, 0, 0}};
    const int ky[5] = {16, 235, 63, 173, 32}, ku[5] = {128, 128, 102, 42, 240},
              kv[5] = {128, 128, 240, 26, 118};
    for (int k = 0; k < 5; k++)
        for (int dy = 0; dy < 2; dy++)
            for (int dx = 0; dx < 2; dx++)
                memcpy(px + (size_t)dy * STRIDE + 4 * (size_t)(2 * k + dx), known[k], 3);
    uint8_t *dst[3] = {Y, U, V};
    const int ls[3] = {W, W / 2, W / 2};
    rr_bgra_to_yuv420_bt709(px, STRIDE, W, H, dst, ls);
    for (int k = 0; k < 5; k++) {
        assert_int_equal(Y[2 * k], ky[k]);
        assert_int_equal(U[k], ku[k]);
        assert_int_equal(V[k], kv[k]);
    }
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            const uint8_t *p = px + (size_t)j * STRIDE + 4 * (size_t)i;
            assert_int_equal(Y[j * W + i], oracle_y(p));
            /* and the fixed point against the real-valued BT.709 matrix */
            double r = p[2] / 255.0, g = p[1] / 255.0, b = p[0] / 255.0;
            double yf = 16 + 219 * (0.2126 * r + 0.7152 * g + 0.0722 * b);
            assert_true(fabs(Y[j * W + i] - yf) <= 0.5 + 1e-3);
        }
    for (int j = 0; j < H / 2; j++)
        for (int i = 0; i < W / 2; i++) {
            uint8_t u, v;
            const uint8_t *a = px + (size_t)(2 * j) * STRIDE + 8 * (size_t)i;
            oracle_uv(a, a + STRIDE, &u, &v);
            assert_int_equal(U[j * (W / 2) + i], u);
            assert_int_equal(V[j * (W / 2) + i], v);
        }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rings), cmocka_unit_test(test_yuv)};
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
