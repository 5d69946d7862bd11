/* rr_fxaa.c - see rr_fxaa.h. */
#include "rr_fxaa.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* min and max by comparison: fminf and fmaxf are libm calls without
 * -ffinite-math-only, ten per pixel */
static inline float mn(float a, float b) { return a < b ? a : b; }
static inline float mx(float a, float b) { return a > b ? a : b; }

static float luma_of(const uint8_t *p) /* BGRA */
{
    return (0.299f * (float)p[2] + 0.587f * (float)p[1] + 0.114f * (float)p[0]) * (1.0f / 255);
}

/* Bilinear sample of channel-interleaved src at pixel coordinates (x, y)
 * (pixel centres at i + 0.5), clamped to the edges, into c[0..2] (B, G, R). */
static inline void sample(const uint8_t *src, int w, int h, int stride, float x, float y, float c[3])
{
    float fx = x - 0.5f, fy = y - 0.5f;
    int x0 = (int)floorf(fx), y0 = (int)floorf(fy);
    float ax = fx - (float)x0, ay = fy - (float)y0;
    int xa = x0 < 0 ? 0 : x0 >= w ? w - 1 : x0, xb = x0 + 1 < 0 ? 0 : x0 + 1 >= w ? w - 1 : x0 + 1;
    int ya = y0 < 0 ? 0 : y0 >= h ? h - 1 : y0, yb = y0 + 1 < 0 ? 0 : y0 + 1 >= h ? h - 1 : y0 + 1;
    const uint8_t *p00 = src + (size_t)ya * (size_t)stride + 4 * (size_t)xa;
    const uint8_t *p10 = src + (size_t)ya * (size_t)stride + 4 * (size_t)xb;
    const uint8_t *p01 = src + (size_t)yb * (size_t)stride + 4 * (size_t)xa;
    const uint8_t *p11 = src + (size_t)yb * (size_t)stride + 4 * (size_t)xb;
    for (int k = 0; k < 3; k++) {
        float top = (float)p00[k] + ax * ((float)p10[k] - (float)p00[k]);
        float bot = (float)p01[k] + ax * ((float)p11[k] - (float)p01[k]);
        c[k] = (top + ay * (bot - top)) * (1.0f / 255);
    }
}

static uint8_t to_u8(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return (uint8_t)lrintf(v * 255);
}

typedef struct job {
    const uint8_t *src;
    uint8_t *dst;
    float *L;
    uint8_t *edge; /* w bytes */
    int w, h, stride, y0, y1, phase;
} job;

/* Phase 0: the luma plane for rows [y0, y1); phase 1: the filter of those
 * rows (which reads the luma of the rows next to them). */
static void *run(void *arg)
{
    const job *j = arg;
    const uint8_t *src = j->src;
    uint8_t *dst = j->dst;
    float *L = j->L;
    uint8_t *edge = j->edge;
    int w = j->w, h = j->h, stride = j->stride;
    if (j->phase == 0) {
        for (int y = j->y0; y < j->y1; y++)
            for (int x = 0; x < w; x++)
                L[(size_t)y * (size_t)w + (size_t)x] =
                    luma_of(src + (size_t)y * (size_t)stride + 4 * (size_t)x);
        return NULL;
    }
    for (int y = j->y0; y < j->y1; y++) {
        const float *Lu = L + (size_t)(y > 0 ? y - 1 : 0) * (size_t)w;
        const float *Lc = L + (size_t)y * (size_t)w;
        const float *Ld = L + (size_t)(y + 1 < h ? y + 1 : h - 1) * (size_t)w;
        const uint8_t *srow = src + (size_t)y * (size_t)stride;
        uint8_t *drow = dst + (size_t)y * (size_t)stride;
        memcpy(drow, srow, 4 * (size_t)w);
        /* the contrast test for the row: branch-free, so it vectorises
         * (interior columns; the two edge columns clamp) */
        for (int x = 1; x + 1 < w; x++) {
            float lMin = mn(Lc[x], mn(mn(Lu[x - 1], Lu[x + 1]), mn(Ld[x - 1], Ld[x + 1])));
            float lMax = mx(Lc[x], mx(mx(Lu[x - 1], Lu[x + 1]), mx(Ld[x - 1], Ld[x + 1])));
            edge[x] = lMax - lMin >= mx(0.0312f, lMax * 0.125f);
        }
        edge[0] = edge[w - 1] = 1; /* decided below, with clamping */
        for (int x = 0; x < w; x++) {
            if (!edge[x])
                continue;
            int xl = x > 0 ? x - 1 : 0, xr = x + 1 < w ? x + 1 : w - 1;
            float lNW = Lu[xl], lNE = Lu[xr], lSW = Ld[xl], lSE = Ld[xr], lM = Lc[x];
            float lMin = mn(lM, mn(mn(lNW, lNE), mn(lSW, lSE)));
            float lMax = mx(lM, mx(mx(lNW, lNE), mx(lSW, lSE)));
            if (lMax - lMin < mx(0.0312f, lMax * 0.125f))
                continue;
            float dx = -((lNW + lNE) - (lSW + lSE)), dy = (lNW + lSW) - (lNE + lSE);
            float red = mx((lNW + lNE + lSW + lSE) * 0.03125f, 1.0f / 128);
            float sc = 1.0f / (mn(fabsf(dx), fabsf(dy)) + red);
            dx = mn(8.0f, mx(-8.0f, dx * sc));
            dy = mn(8.0f, mx(-8.0f, dy * sc));
            float cx = (float)x + 0.5f, cy = (float)y + 0.5f;
            float s1[3], s2[3], s3[3], s4[3], a[3], b[3];
            sample(src, w, h, stride, cx - dx / 6, cy - dy / 6, s1);
            sample(src, w, h, stride, cx + dx / 6, cy + dy / 6, s2);
            sample(src, w, h, stride, cx - dx * 0.5f, cy - dy * 0.5f, s3);
            sample(src, w, h, stride, cx + dx * 0.5f, cy + dy * 0.5f, s4);
            for (int k = 0; k < 3; k++) {
                a[k] = 0.5f * (s1[k] + s2[k]);
                b[k] = 0.5f * a[k] + 0.25f * (s3[k] + s4[k]);
            }
            float lB = 0.299f * b[2] + 0.587f * b[1] + 0.114f * b[0];
            const float *o = (lB < lMin || lB > lMax) ? a : b;
            for (int k = 0; k < 3; k++)
                drow[4 * x + k] = to_u8(o[k]);
        }
    }
    return NULL;
}

struct rr_fxaa {
    int w, h, threads;
    float *L;      /* w x h luma plane */
    uint8_t *edge; /* 2 x w: each thread's contrast-test row */
};

rr_fxaa *rr_fxaa_create(int w, int h, int threads)
{
    rr_fxaa *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->w = w;
    f->h = h;
    f->threads = threads > 1 ? 2 : 1;
    f->L = malloc((size_t)w * (size_t)h * sizeof *f->L);
    f->edge = malloc(2 * (size_t)w);
    if (!f->L || !f->edge) {
        rr_fxaa_destroy(f);
        return NULL;
    }
    return f;
}

void rr_fxaa_destroy(rr_fxaa *f)
{
    if (!f)
        return;
    free(f->L);
    free(f->edge);
    free(f);
}

void rr_fxaa_apply(rr_fxaa *f, const uint8_t *src, uint8_t *dst, int stride)
{
    /* one thread, or two halves on two threads (the rows do not depend on
     * each other, so the bytes do not depend on the split) */
    int w = f->w, h = f->h;
    job jb[2];
    for (int k = 0; k < 2; k++) {
        jb[k] = (job){src, dst, f->L, f->edge + (size_t)k * (size_t)w, w, h, stride,
                      k == 0 ? 0 : h / 2, k == 0 ? h / 2 : h, 0};
    }
    for (int phase = 0; phase < 2; phase++) {
        pthread_t th;
        jb[0].phase = jb[1].phase = phase;
        int threaded = f->threads > 1 && pthread_create(&th, NULL, run, &jb[1]) == 0;
        run(&jb[0]);
        if (threaded)
            pthread_join(th, NULL);
        else
            run(&jb[1]);
    }
}
