/* bench_regress.c - the speed of `rotochute regress` (docs/regress.md):
 *   1. the whole suite against the committed goldens, --jobs 2, no clips
 *      (target < 60 s on the 2-core machine);
 *   2. one 1280x720 comparison (YIQ pixel test with anti-aliasing detection,
 *      the difference picture and SSIM) of two frames that differ by a moved
 *      object and a one-pixel shift of everything else (target < 10 ms).
 * Prints medians and ranges.  Usage: bench_regress [SUITE_RUNS [COMPARE_RUNS]] */
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <time.h>

#include "bench.h"
#include "rg_image.h"
#include "rg_suite.h"

#define W 1280
#define H 720

/* a frame-like picture: sky and ground gradients, a grid, a few discs */
/* CPU seconds of this thread: the host's load moves the wall clock by
 * tens of per cent on the shared 2-core machine */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static rg_image picture(double dx, double obj_x)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_pattern_t *g = cairo_pattern_create_linear(0, 0, 0, H);
    cairo_pattern_add_color_stop_rgb(g, 0, 0.45, 0.6, 0.85);
    cairo_pattern_add_color_stop_rgb(g, 0.5, 0.85, 0.9, 0.95);
    cairo_pattern_add_color_stop_rgb(g, 0.501, 0.45, 0.6, 0.35);
    cairo_pattern_add_color_stop_rgb(g, 1, 0.5, 0.65, 0.4);
    cairo_set_source(cr, g);
    cairo_paint(cr);
    cairo_pattern_destroy(g);
    cairo_set_line_width(cr, 1.5);
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    for (int k = -20; k <= 20; k++) {
        cairo_move_to(cr, W / 2.0 + dx + k * 20, H / 2.0);
        cairo_line_to(cr, W / 2.0 + dx + k * 150, H);
    }
    cairo_stroke(cr);
    for (int k = 0; k < 12; k++) {
        cairo_set_source_rgb(cr, 0.2 + 0.05 * k, 0.3, 0.5 - 0.03 * k);
        cairo_arc(cr, 80 + 100 * k + dx, 300 + 20 * sin(k), 30, 0, 2 * M_PI);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.8, 0.2, 0.2);
    cairo_arc(cr, obj_x, 500, 60, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    rg_image im = {W, H, malloc((size_t)W * H * 3)};
    const unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned v = ((const unsigned *)(const void *)(d + (size_t)y * (size_t)stride))[x];
            unsigned char *o = im.rgb + ((size_t)y * W + (size_t)x) * 3;
            o[0] = (unsigned char)(v >> 16);
            o[1] = (unsigned char)(v >> 8);
            o[2] = (unsigned char)v;
        }
    cairo_surface_destroy(s);
    return im;
}

int main(int argc, char **argv)
{
    int suite_runs = argc > 1 ? atoi(argv[1]) : 3, cmp_runs = argc > 2 ? atoi(argv[2]) : 21;
    if (suite_runs < 0 || cmp_runs < 1 || suite_runs > 50 || cmp_runs > 1000) {
        fprintf(stderr, "usage: bench_regress [SUITE_RUNS 0..50 [COMPARE_RUNS 1..1000]]\n");
        return 2;
    }
    /* 2. the comparison */
    rg_image a = picture(0, 400), b = picture(1, 470);
    unsigned char *diff = malloc((size_t)W * H * 3);
    double *t = malloc((size_t)(cmp_runs > suite_runs ? cmp_runs : suite_runs + 1) * sizeof *t);
    double *c = malloc((size_t)cmp_runs * sizeof *c);
    rg_image_result r;
    char err[256];
    for (int i = 0; i < cmp_runs; i++) {
        double t0 = bench_now(), c0 = cpu_now();
        if (rg_image_compare(&a, &b, NULL, diff, &r, err, sizeof err)) {
            fprintf(stderr, "bench_regress: %s\n", err);
            return 1;
        }
        t[i] = bench_now() - t0;
        c[i] = cpu_now() - c0;
    }
    double lo = t[0], hi = t[0];
    for (int i = 0; i < cmp_runs; i++) {
        lo = fmin(lo, t[i]);
        hi = fmax(hi, t[i]);
    }
    double clo = c[0], chi = c[0];
    for (int i = 0; i < cmp_runs; i++) {
        clo = fmin(clo, c[i]);
        chi = fmax(chi, c[i]);
    }
    printf(
        "1280x720 comparison (%ld differing, %ld anti-aliased pixels, SSIM %.4f): median %.2f ms "
        "wall (%.2f-%.2f), %.2f ms CPU (%.2f-%.2f) over %d runs\n",
        r.n_diff, r.n_aa, r.ssim, 1e3 * bench_median(t, cmp_runs), 1e3 * lo, 1e3 * hi,
        1e3 * bench_median(c, cmp_runs), 1e3 * clo, 1e3 * chi, cmp_runs);
    /* the same without the difference picture (only failing images need it) */
    for (int i = 0; i < cmp_runs; i++) {
        double c0 = cpu_now(), t0 = bench_now();
        rg_image_compare(&a, &b, NULL, NULL, &r, err, sizeof err);
        c[i] = cpu_now() - c0;
        t[i] = bench_now() - t0;
    }
    printf("  without the difference picture: median %.2f ms wall, %.2f ms CPU\n",
           1e3 * bench_median(t, cmp_runs), 1e3 * bench_median(c, cmp_runs));
    free(c);
    /* 1. the suite */
    if (suite_runs > 0) {
        rg_suite_opts o;
        rg_suite_opts_init(&o);
        o.jobs = 2;
        o.clips = 0;
        o.quiet = 1;
        o.out_dir = "out/bench_regress";
        for (int i = 0; i < suite_runs; i++) {
            double t0 = bench_now();
            int rc = rg_suite_run(&o, err, sizeof err);
            t[i] = bench_now() - t0;
            if (rc == 2) {
                fprintf(stderr, "bench_regress: %s\n", err);
                return 1;
            }
            if (rc)
                fprintf(stderr, "bench_regress: note: the suite did not pass (exit %d)\n", rc);
        }
        lo = hi = t[0];
        for (int i = 0; i < suite_runs; i++) {
            lo = fmin(lo, t[i]);
            hi = fmax(hi, t[i]);
        }
        printf("regress suite, --jobs 2, no clips: median %.2f s (%.2f-%.2f) over %d runs\n",
               bench_median(t, suite_runs), lo, hi, suite_runs);
    }
    free(t);
    free(diff);
    rg_image_free(&a);
    rg_image_free(&b);
    return 0;
}
