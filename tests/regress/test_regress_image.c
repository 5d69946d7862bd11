/* test_regress_image.c - the perceptual image comparator (regress/rg_image.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rg_image.h"

#define W 160
#define H 120

/* A grey background with an anti-aliased dark disc at (cx, cy), drawn by
 * cairo (so its edge pixels are blends, as a renderer's would be). */
static rg_image disc(double cx, double cy, double r)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.8);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0.15, 0.2, 0.55);
    cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    rg_image im = {W, H, malloc(W * H * 3)};
    const unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint32_t v = ((const uint32_t *)(const void *)(d + y * stride))[x];
            uint8_t *o = im.rgb + (y * W + x) * 3;
            o[0] = (uint8_t)(v >> 16);
            o[1] = (uint8_t)(v >> 8);
            o[2] = (uint8_t)v;
        }
    cairo_surface_destroy(s);
    return im;
}

static const uint8_t *px(const uint8_t *rgb, int x, int y)
{
    return rgb + (y * W + x) * 3;
}

static void test_identical(void **state)
{
    (void)state;
    rg_image a = disc(60.3, 50.7, 20), b = disc(60.3, 50.7, 20);
    rg_image_result r;
    char err[256];
    assert_int_equal(rg_image_compare(&a, &b, NULL, NULL, &r, err, sizeof err), 0);
    assert_int_equal(r.n_diff, 0);
    assert_int_equal(r.n_aa, 0);
    assert_true(r.diff_fraction == 0);
    assert_true(r.ssim == 1.0);
    assert_true(r.bbox[2] < r.bbox[0]); /* empty box */
    rg_image_free(&a);
    rg_image_free(&b);
}

/* A one-pixel shift of an anti-aliased edge: its pixels are anti-aliasing,
 * not differences; with include_aa they would all count. */
static void test_aa_shift_passes(void **state)
{
    (void)state;
    rg_image a = disc(60.3, 50.7, 20), b = disc(61.3, 50.7, 20);
    rg_image_opts o;
    rg_image_opts_init(&o);
    rg_image_result r, r_all;
    char err[256];
    assert_int_equal(rg_image_compare(&a, &b, &o, NULL, &r, err, sizeof err), 0);
    o.include_aa = 1;
    assert_int_equal(rg_image_compare(&a, &b, &o, NULL, &r_all, err, sizeof err), 0);
    assert_true(r.n_aa > 10);              /* the edge was seen as anti-aliasing */
    assert_true(r.diff_fraction <= 0.001); /* and does not count */
    assert_true(r_all.n_diff >= r.n_diff + r.n_aa);
    assert_true(r.ssim < 1 && r.ssim > 0.95);
    rg_image_free(&a);
    rg_image_free(&b);
}

static void test_moved_object_fails(void **state)
{
    (void)state;
    rg_image a = disc(50, 60, 18), b = disc(110, 60, 18);
    uint8_t *diff = malloc(W * H * 3);
    rg_image_result r;
    char err[256];
    assert_int_equal(rg_image_compare(&a, &b, NULL, diff, &r, err, sizeof err), 0);
    /* two discs of ~1018 pixels each differ */
    assert_true(r.n_diff > 1500);
    assert_true(r.diff_fraction > 0.05);
    assert_true(r.ssim < 0.95);
    /* the box spans both positions, and no further */
    assert_true(r.bbox[0] >= 30 && r.bbox[0] <= 35);
    assert_true(r.bbox[2] >= 125 && r.bbox[2] <= 129);
    assert_true(r.bbox[1] >= 41 && r.bbox[3] <= 79);
    /* red inside the old and the new disc, faded grey far from both */
    const uint8_t *p = px(diff, 50, 60), *q = px(diff, 110, 60), *g = px(diff, 5, 5);
    assert_int_equal(p[0], 255);
    assert_int_equal(p[1], 0);
    assert_int_equal(p[2], 0);
    assert_int_equal(q[0], 255);
    assert_int_equal(q[1], 0);
    assert_int_equal(g[0], g[1]);
    assert_int_equal(g[1], g[2]);
    assert_true(g[0] > 230); /* 255 + (Y - 255) * 0.1 */
    free(diff);
    rg_image_free(&a);
    rg_image_free(&b);
}

static void test_size_mismatch(void **state)
{
    (void)state;
    rg_image a = disc(50, 60, 18);
    rg_image b = {W - 2, H, malloc((W - 2) * H * 3)};
    memset(b.rgb, 0, (W - 2) * H * 3);
    rg_image_result r;
    char err[256] = "";
    assert_int_equal(rg_image_compare(&a, &b, NULL, NULL, &r, err, sizeof err), -1);
    assert_non_null(strstr(err, "sizes differ"));
    assert_non_null(strstr(err, "160x120"));
    assert_non_null(strstr(err, "158x120"));
    rg_image_free(&a);
    rg_image_free(&b);
}

static void test_ssim(void **state)
{
    (void)state;
    rg_image a = disc(70, 55, 25);
    assert_true(rg_ssim(&a, &a) == 1.0);
    /* a 3x3 box blur */
    rg_image b = {W, H, malloc(W * H * 3)};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 3; c++) {
                int s = 0, n = 0;
                for (int j = -1; j <= 1; j++)
                    for (int i = -1; i <= 1; i++)
                        if (x + i >= 0 && x + i < W && y + j >= 0 && y + j < H) {
                            s += px(a.rgb, x + i, y + j)[c];
                            n++;
                        }
                b.rgb[(y * W + x) * 3 + c] = (uint8_t)((s + n / 2) / n);
            }
    double s1 = rg_ssim(&a, &b);
    assert_true(s1 < 1.0);
    assert_true(s1 > 0.8);
    /* a stronger change scores lower */
    rg_image c = disc(90, 55, 25);
    assert_true(rg_ssim(&a, &c) < s1);
    rg_image_free(&a);
    rg_image_free(&b);
    rg_image_free(&c);
}

static void test_png_roundtrip(void **state)
{
    (void)state;
    rg_image a = disc(40, 40, 15), b;
    char err[256], path[512];
    snprintf(path, sizeof path, "%s/roundtrip.png", RG_TEST_TMP);
    assert_int_equal(rg_image_save_png(path, &a, err, sizeof err), 0);
    assert_int_equal(rg_image_load_png(path, &b, err, sizeof err), 0);
    assert_int_equal(b.w, W);
    assert_int_equal(b.h, H);
    assert_memory_equal(a.rgb, b.rgb, W * H * 3);
    rg_image c;
    assert_int_equal(rg_image_load_png(RG_TEST_TMP "/no-such.png", &c, err, sizeof err), -1);
    assert_non_null(strstr(err, "no-such.png"));
    rg_image_free(&a);
    rg_image_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical),
        cmocka_unit_test(test_aa_shift_passes),
        cmocka_unit_test(test_moved_object_fails),
        cmocka_unit_test(test_size_mismatch),
        cmocka_unit_test(test_ssim),
        cmocka_unit_test(test_png_roundtrip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
