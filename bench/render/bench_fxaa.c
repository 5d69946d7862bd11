/* bench_fxaa.c - the CPU FXAA filter (rr_fxaa_apply) at 1280x720: the median
 * ms per frame over RUNS runs of REPS frames each, on 1 and 2 threads (runs
 * interleaved).  The input is a synthetic aliased frame (a ground grid in
 * perspective, a shaded sphere, a rotated box, thin text-like strokes), or
 * the PNG frames given (e.g. `rotochute render ... --aa none --frames DIR`,
 * the filter's input), each filtered in turn.
 * usage: bench_fxaa [runs=9] [reps=20] [frame.png ...]
 * (RR_FXAA_LANES=4 in the environment times the 4-lane kernel on a CPU
 * with AVX2, which otherwise takes the 8-lane one.) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "rr_fxaa.h"
#include "rr_png.h"

static void put(uint8_t *img, int w, int h, int x, int y, int r, int g, int b)
{
    if (x < 0 || y < 0 || x >= w || y >= h)
        return;
    uint8_t *p = img + 4 * ((size_t)y * (size_t)w + (size_t)x);
    p[0] = (uint8_t)b;
    p[1] = (uint8_t)g;
    p[2] = (uint8_t)r;
}

static uint8_t u8(double v)
{
    return (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v + 0.5);
}

/* An aliased w x h BGRA frame, as an unfiltered render looks. */
static void synth(uint8_t *img, int w, int h)
{
    int hz = (int)(0.42 * h);
    double f = 0.9 * w, cam = 2.0;
    double sx = 0.64 * w, sy = 0.52 * h, sr = 0.2 * h;
    double ca = cos(0.3), sa = sin(0.3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double r, g, b;
            if (y < hz) { /* sky: a smooth gradient */
                double t = (double)y / hz;
                r = 110 + 70 * t;
                g = 150 + 60 * t;
                b = 220 + 20 * t;
            } else { /* ground with 1 m grid lines in perspective */
                double z = cam * f / ((double)(y - hz) + 0.5), X = ((double)x - 0.5 * w) * z / f;
                double gx = X - floor(X), gz = z - floor(z), lw = 0.04 * (1 + 0.05 * z);
                int line = gx < lw || gz < lw;
                double shade = 0.75 + 0.25 * exp(-z / 40);
                r = line ? 40 : 70 * shade;
                g = line ? 45 : 140 * shade;
                b = line ? 50 : 60 * shade;
            }
            double dx = (x + 0.5 - sx) / sr, dy = (y + 0.5 - sy) / sr, rr = dx * dx + dy * dy;
            if (rr < 1) { /* a lit sphere: Lambert + ambient */
                double nz = sqrt(1 - rr), l = -0.5 * dx - 0.6 * dy + 0.62 * nz;
                l = 0.2 + 0.8 * (l > 0 ? l : 0);
                r = 230 * l;
                g = 110 * l;
                b = 40 * l;
            }
            double u = (x + 0.5 - 0.3 * w) * ca + (y + 0.5 - 0.6 * h) * sa;
            double v = -(x + 0.5 - 0.3 * w) * sa + (y + 0.5 - 0.6 * h) * ca;
            if (fabs(u) < 0.12 * w && fabs(v) < 0.08 * h) { /* a rotated box */
                r = 50;
                g = 80 + 60 * (u > 0);
                b = 200;
            }
            uint8_t *p = img + 4 * ((size_t)y * (size_t)w + (size_t)x);
            p[0] = u8(b);
            p[1] = u8(g);
            p[2] = u8(r);
            p[3] = 255;
        }
    /* a HUD panel of text-like strokes: short 1 px segments at many angles */
    int bx = w / 40, by = h / 30, bw = w / 3, bh = h / 6;
    for (int y = by; y < by + bh; y++)
        for (int x = bx; x < bx + bw; x++)
            put(img, w, h, x, y, 20, 25, 40);
    unsigned s = 12345;
    for (int cy = by + 6; cy + 14 < by + bh; cy += 18)
        for (int cx = bx + 6; cx + 8 < bx + bw; cx += 10)
            for (int k = 0; k < 3; k++) {
                s = s * 1103515245u + 12345u;
                double a = (double)(s >> 8 & 1023) / 1024 * 6.2831853, len = 4 + (s >> 20 & 7);
                double x0 = cx + (double)(s >> 4 & 7), y0 = cy + (double)(s >> 12 & 7);
                for (int t = 0; t <= 2 * (int)len; t++)
                    put(img, w, h, (int)(x0 + 0.5 * t * cos(a)), (int)(y0 + 0.5 * t * sin(a)), 240,
                        240, 220);
            }
}

static int load(const char *path, uint8_t **out, int W, int H)
{
    uint8_t *rgb;
    int w, h;
    char err[512];
    if (rr_png_read_rgb(path, &rgb, &w, &h, err, sizeof err) != 0 || w != W || h != H) {
        fprintf(stderr, "bench_fxaa: %s: not a %dx%d PNG\n", path, W, H);
        return -1;
    }
    *out = malloc(4 * (size_t)w * (size_t)h);
    for (size_t i = 0; *out && i < (size_t)w * (size_t)h; i++) {
        (*out)[4 * i] = rgb[3 * i + 2];
        (*out)[4 * i + 1] = rgb[3 * i + 1];
        (*out)[4 * i + 2] = rgb[3 * i];
        (*out)[4 * i + 3] = 255;
    }
    free(rgb);
    return *out ? 0 : -1;
}

int main(int argc, char **argv)
{
    enum { W = 1280, H = 720, MAXRUNS = 101 };
    int runs = argc > 1 ? atoi(argv[1]) : 9, reps = argc > 2 ? atoi(argv[2]) : 20;
    if (runs < 1 || runs > MAXRUNS || reps < 1) {
        fprintf(stderr, "usage: bench_fxaa [runs=9] [reps=20] [frame.png ...]\n");
        return 2;
    }
    int nimg = argc > 3 ? argc - 3 : 1;
    uint8_t **src = calloc((size_t)nimg, sizeof *src), *dst = malloc(4 * (size_t)W * H);
    if (!src || !dst)
        return 1;
    for (int i = 0; i < nimg; i++) {
        if (argc > 3) {
            if (load(argv[3 + i], &src[i], W, H) != 0)
                return 1;
        } else if ((src[i] = malloc(4 * (size_t)W * H)) != NULL) {
            synth(src[i], W, H);
        } else {
            return 1;
        }
    }
    /* the benchmark owns its process: RR_FXAA_LANES=4 asks for the 4 lanes */
    const char *le = getenv("RR_FXAA_LANES");
    int lanes = le && !strcmp(le, "4") ? 4 : 0;
    rr_fxaa *f[2] = {rr_fxaa_create(W, H, 1, lanes), rr_fxaa_create(W, H, 2, lanes)};
    if (!f[0] || !f[1])
        return 1;
    long changed = 0;
    for (int i = 0; i < nimg; i++) {
        rr_fxaa_apply(f[0], src[i], dst, 4 * W);
        for (size_t p = 0; p < (size_t)W * H; p++)
            changed += memcmp(src[i] + 4 * p, dst + 4 * p, 4) != 0;
    }
    double ms[2][MAXRUNS];
    for (int r = 0; r < runs; r++)
        for (int t = 0; t < 2; t++) {
            double t0 = bench_now();
            for (int k = 0; k < reps; k++)
                rr_fxaa_apply(f[t], src[k % nimg], dst, 4 * W);
            ms[t][r] = 1e3 * (bench_now() - t0) / reps;
        }
    printf("bench_fxaa: %dx%d, %s (%d frame%s; %.1f %% of the pixels changed), "
           "%d runs x %d frames\n",
           W, H, argc > 3 ? "PNG input" : "synthetic input", nimg, nimg > 1 ? "s" : "",
           100.0 * (double)changed / ((double)nimg * W * H), runs, reps);
    printf("1 thread:  %.2f ms per frame (median)\n", bench_median(ms[0], runs));
    printf("2 threads: %.2f ms per frame (median)\n", bench_median(ms[1], runs));
    for (int i = 0; i < nimg; i++)
        free(src[i]);
    free(src);
    free(dst);
    rr_fxaa_destroy(f[0]);
    rr_fxaa_destroy(f[1]);
    return 0;
}
