/* bench_aa.c - which anti-aliasing is closest to the picture: frames of a
 * hop rendered with --aa msaa, --aa fxaa and --aa none are compared with a
 * 16x supersampled reference of the same frames (rc_render_opts.supersample
 * = 4: the frame drawn at 4x the width and height without anti-aliasing, the
 * grid lines and level of detail sized in output pixels, then averaged over
 * 4 x 4 blocks).  Per camera (follow, side, contact) and mode: the mean SSIM of
 * luma (Gaussian window, sigma 1.5, 11 x 11, the usual constants) and the
 * fraction of pixels whose YIQ difference (pixelmatch's measure) exceeds the
 * threshold 0.1.  No HUD (its text is drawn at the output size).
 * usage: bench_aa SNAPSHOTS.rcs [WxH=1280x720] [t1,t2,...=2.6,3.3,4.2083,4.75] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench_process.h"
#include "rc_render.h"
#include "rr_png.h"

#define MAX_T 8

/* Renders the frames at times t into dir (PNG, t_%09.4f.png). */
static int render(const char *snap, const char *dir, const char *cam, int w, int h, int msaa,
                  int fxaa, int ss, const double *t, int nt)
{
    rc_render_opts o;
    if (rc_render_opts_frames(&o, cam, w, h, dir, t, nt) != 0)
        return -1;
    o.supersample = ss;
    o.msaa = msaa;
    o.fxaa = fxaa;
    o.hud = 0;
    char err[512];
    if (rc_render(snap, &o, err, sizeof err) != 0) {
        fprintf(stderr, "bench_aa: %s\n", err);
        return -1;
    }
    return 0;
}

static uint8_t *load(const char *dir, double t, int *w, int *h)
{
    char p[4200], err[256];
    snprintf(p, sizeof p, "%s/t_%09.4f.png", dir, t);
    uint8_t *px = NULL;
    if (rr_png_read_rgb(p, &px, w, h, err, sizeof err) != 0) {
        fprintf(stderr, "bench_aa: %s\n", err);
        return NULL;
    }
    return px;
}

static void luma(const uint8_t *rgb, int n, double *Y)
{
    for (int i = 0; i < n; i++)
        Y[i] = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
}

/* One pass of the blur below along x (along_x) or y, kernel k[11]. */
static void blur_pass(const double *in, double *out, int w, int h, const double k[11], int along_x)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double a = 0;
            for (int i = -5; i <= 5; i++) {
                int c = (along_x ? x : y) + i, n = along_x ? w : h;
                c = c < 0 ? 0 : c >= n ? n - 1 : c;
                a += k[i + 5] * in[along_x ? y * w + c : c * w + x];
            }
            out[y * w + x] = a;
        }
}

/* Separable Gaussian blur, sigma 1.5, radius 5, clamped edges. */
static void blur(const double *in, double *out, double *tmp, int w, int h)
{
    double k[11], s = 0;
    for (int i = -5; i <= 5; i++)
        s += k[i + 5] = exp(-(double)(i * i) / (2 * 1.5 * 1.5));
    for (int i = 0; i < 11; i++)
        k[i] /= s;
    blur_pass(in, tmp, w, h, k, 1);
    blur_pass(tmp, out, w, h, k, 0);
}

static double ssim(const uint8_t *a, const uint8_t *b, int w, int h)
{
    int n = w * h;
    double *x = malloc(sizeof(double) * (size_t)n * 9), *y = x + n, *t = y + n, *mx = t + n,
           *my = mx + n, *sxx = my + n, *syy = sxx + n, *sxy = syy + n, *p = sxy + n;
    luma(a, n, x);
    luma(b, n, y);
    blur(x, mx, t, w, h);
    blur(y, my, t, w, h);
    for (int i = 0; i < n; i++)
        p[i] = x[i] * x[i];
    blur(p, sxx, t, w, h);
    for (int i = 0; i < n; i++)
        p[i] = y[i] * y[i];
    blur(p, syy, t, w, h);
    for (int i = 0; i < n; i++)
        p[i] = x[i] * y[i];
    blur(p, sxy, t, w, h);
    const double C1 = (0.01 * 255) * (0.01 * 255), C2 = (0.03 * 255) * (0.03 * 255);
    double sum = 0;
    for (int i = 0; i < n; i++) {
        double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i],
               cxy = sxy[i] - mx[i] * my[i];
        sum += ((2 * mx[i] * my[i] + C1) * (2 * cxy + C2)) /
               ((mx[i] * mx[i] + my[i] * my[i] + C1) * (vx + vy + C2));
    }
    free(x);
    return sum / n;
}

/* pixelmatch's YIQ colour difference (0 .. 35215). */
static double yiq_delta(const uint8_t *p, const uint8_t *q)
{
    double r = p[0] - q[0], g = p[1] - q[1], b = p[2] - q[2];
    double Y = 0.29889531 * r + 0.58662247 * g + 0.11448223 * b;
    double I = 0.59597799 * r - 0.27417610 * g - 0.32180189 * b;
    double Q = 0.21147017 * r - 0.52261711 * g + 0.31114694 * b;
    return 0.5053 * Y * Y + 0.299 * I * I + 0.1957 * Q * Q;
}

static double yiq_frac(const uint8_t *a, const uint8_t *b, int n)
{
    const double lim = 35215 * 0.1 * 0.1;
    long bad = 0;
    for (int i = 0; i < n; i++)
        bad += yiq_delta(a + 3 * i, b + 3 * i) > lim;
    return (double)bad / n;
}

int main(int argc, char **argv)
{
    bench_process_setup();
    if (argc < 2) {
        fprintf(stderr, "usage: bench_aa SNAPSHOTS.rcs [WxH] [t1,t2,...]\n");
        return 2;
    }
    int W = 1280, H = 720;
    if (argc > 2 &&
        (sscanf(argv[2], "%dx%d", &W, &H) != 2 || W < 16 || H < 16 || W > 1920 || H > 1080)) {
        fprintf(stderr, "bench_aa: bad size '%s' (16x16 .. 1920x1080)\n", argv[2]);
        return 2;
    }
    double t[MAX_T] = {2.6, 3.3, 4.2083, 4.75};
    int nt = 4;
    if (argc > 3) {
        nt = 0;
        char buf[512];
        snprintf(buf, sizeof buf, "%s", argv[3]);
        for (char *sv = NULL, *tok = strtok_r(buf, ",", &sv); tok && nt < MAX_T;
             tok = strtok_r(NULL, ",", &sv))
            t[nt++] = atof(tok);
    }
    char dir[] = "/tmp/rr_bench_aa_XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    const char *cams[3] = {"follow", "side", "contact"};
    const char *modes[3] = {"msaa", "fxaa", "none"};
    printf(
        "| camera | AA | SSIM (mean of %d frames) | pixels beyond YIQ 0.1 |\n|---|---|---|---|\n",
        nt);
    double tot_s[3] = {0}, tot_y[3] = {0};
    for (int c = 0; c < 3; c++) {
        char d[5][64];
        for (int m = 0; m < 4; m++) {
            snprintf(d[m], sizeof d[m], "%s/%s_%d", dir, cams[c], m);
            if (render(argv[1], d[m], cams[c], W, H, m == 0 ? 4 : 0, m == 1, m == 3 ? 4 : 1, t,
                       nt) != 0)
                return 1;
        }
        double s[3] = {0}, y[3] = {0};
        for (int k = 0; k < nt; k++) {
            int w, h;
            uint8_t *ref = load(d[3], t[k], &w, &h);
            if (!ref)
                return 1;
            for (int m = 0; m < 3; m++) {
                uint8_t *img = load(d[m], t[k], &w, &h);
                if (!img)
                    return 1;
                s[m] += ssim(img, ref, W, H) / nt;
                y[m] += yiq_frac(img, ref, W * H) / nt;
                free(img);
            }
            free(ref);
        }
        for (int m = 0; m < 3; m++) {
            printf("| %s | %s | %.4f | %.2f %% |\n", cams[c], modes[m], s[m], 100 * y[m]);
            tot_s[m] += s[m] / 3;
            tot_y[m] += y[m] / 3;
        }
        fflush(stdout);
    }
    for (int m = 0; m < 3; m++)
        printf("| all three | %s | %.4f | %.2f %% |\n", modes[m], tot_s[m], 100 * tot_y[m]);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        return 1;
    return 0;
}
