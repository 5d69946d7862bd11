/* rr_fxaa.c - see rr_fxaa.h.
 *
 * The same IEEE float operations, in the same order per pixel and channel,
 * as the straightforward code (the oracle in tests/render/test_render.c,
 * which checks the bytes), arranged to be fast:
 *  - each thread makes the luma of its rows itself (and copies them into
 *    dst on the way) into a ring of rows padded so that the edges' clamping
 *    is plain indexing: one pass over the image, no barrier between threads;
 *  - the contrast test runs on a vector of pixels at a time and lists the
 *    ~8 % that pass without a branch;
 *  - the filter runs on a vector of listed pixels at a time, one per lane,
 *    channel by channel; floor() by truncation and a correction (the same
 *    value for these magnitudes), texel clamping only near the image's
 *    edges, and rounding by cvtps2dq, which rounds like lrintf (both by the
 *    current rounding mode).
 * The kernel (rr_fxaa_lanes.h) is built for 4 lanes (SSE2, always there on
 * x86-64; plain C elsewhere) and, with GCC on x86-64, for 8 (AVX2), taken
 * when the CPU has it.  The lanes do not change the bytes (same operations
 * per lane; no FMA); rr_fxaa_create's lanes = 4 takes the 4 lanes
 * anyway (for the tests). */
#include "rr_fxaa.h"

#include "rc_pool.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#if defined(__SSE2__) && !defined(RR_FXAA_GENERIC)
#include <emmintrin.h>
#define RR_SSE2 1
#else
#define RR_SSE2 0
#endif
#if RR_SSE2 && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define RR_AVX2 1
#else
#define RR_AVX2 0
#endif
#define RR_LE (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__)
/* floats (and list entries) a ring row has past the image's row */
#define RR_PAD 24

typedef int v4i __attribute__((vector_size(16)));

static inline v4i ld4i(const int *p)
{
    v4i v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* the bytes of pixel p as an int, B in the low byte */
static inline int px32(const uint8_t *p)
{
#if RR_LE
    int u;
    memcpy(&u, p, 4);
    return u;
#else
    return (int)((unsigned)p[0] | (unsigned)p[1] << 8 | (unsigned)p[2] << 16 |
                 (unsigned)p[3] << 24);
#endif
}

static inline float luma_of(const uint8_t *p) /* BGRA */
{
    return (0.299f * (float)p[2] + 0.587f * (float)p[1] + 0.114f * (float)p[0]) * (1.0f / 255);
}

/* the set lanes of a 4-bit mask, lowest first, and their count */
static const int lanes[16][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0},
                                 {2, 0, 0, 0}, {0, 2, 0, 0}, {1, 2, 0, 0}, {0, 1, 2, 0},
                                 {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
                                 {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};
static const int nlanes[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

/* Where the listed pixels of a row are: those before np are of row y - 1,
 * the others of row y; the luma of a row's pixel x is at ring[W2 + l + x],
 * with l = lp for row y - 1 and lc for row y (ring rows W2 floats apart). */
typedef struct rows {
    int y, np, lp, lc, W2;
} rows;

/* A thread's rows [y0, y1).  Luma row r (-1 <= r <= h, clamped to the
 * image) is kept in ring rows r % 4 and r % 4 + 4, each padded by the
 * clamped columns left and right: rows y - 1, y, y + 1 are three adjacent
 * ring rows, for rows y - 1 and y alike, and a pixel's neighbours are
 * fixed offsets from it. */
typedef struct job {
    const uint8_t *src;
    uint8_t *dst;
    float *ring; /* 8 rows of w + RR_PAD floats */
    int *xs;     /* w + RR_PAD: the listed pixels' columns */
    int w, h, stride, y0, y1;
} job;

#define RR_N 4
#include "rr_fxaa_lanes.h"
#undef RR_N
#if RR_AVX2
#pragma GCC push_options
#pragma GCC target("avx2")
#define RR_N 8
#include "rr_fxaa_lanes.h"
#undef RR_N
#pragma GCC pop_options
#endif

struct rr_fxaa {
    int w, h, threads;
    void *(*run)(void *);
    float *ring; /* 2 x 8 x (w + RR_PAD): each thread's luma rows */
    int *xs;     /* 2 x (w + RR_PAD): each thread's listed pixels */
};

rr_fxaa *rr_fxaa_create(int w, int h, int threads, int n_lanes)
{
    rr_fxaa *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->w = w;
    f->h = h;
    f->threads = threads > 1 ? 2 : 1;
    f->run = run4;
#if RR_AVX2
    if (__builtin_cpu_supports("avx2") && n_lanes != 4)
        f->run = run8;
#else
    (void)n_lanes;
#endif
    size_t W2 = (size_t)w + RR_PAD;
    f->ring = calloc(16 * W2, sizeof *f->ring);
    f->xs = calloc(2 * W2, sizeof *f->xs);
    if (!f->ring || !f->xs) {
        rr_fxaa_destroy(f);
        return NULL;
    }
    return f;
}

void rr_fxaa_destroy(rr_fxaa *f)
{
    if (!f)
        return;
    free(f->ring);
    free(f->xs);
    free(f);
}

typedef struct halves {
    void *(*run)(void *);
    job jb[2];
} halves;

static int run_half(size_t i, void *user)
{
    halves *hv = user;
    hv->run(&hv->jb[i]);
    return 0;
}

void rr_fxaa_apply(rr_fxaa *f, const uint8_t *src, uint8_t *dst, int stride)
{
    /* one thread, or two halves on two threads (the rows do not depend on
     * each other, so the bytes do not depend on the split) */
    int w = f->w, h = f->h;
    size_t W2 = (size_t)w + RR_PAD;
    halves hv = {.run = f->run};
    for (int k = 0; k < 2; k++)
        hv.jb[k] = (job){src, dst,    f->ring + 8 * (size_t)k * W2, f->xs + (size_t)k * W2, w,
                         h,   stride, k == 0 ? 0 : h / 2,           k == 0 ? h / 2 : h};
    if (f->threads == 1) {
        hv.jb[0].y1 = h;
        f->run(&hv.jb[0]);
        return;
    }
    rc_pool_run(2, 2, run_half, &hv);
}
