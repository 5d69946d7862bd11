/* rr_fxaa_lanes.h - the FXAA filter's kernel on RR_N float lanes: 4 (SSE2,
 * or plain C elsewhere) or 8 (AVX2).  Included by rr_fxaa.c once per lane
 * count, with RR_N set; defines run4 / run8 (see rr_fxaa.c for the plan).
 * Per lane, every float operation is the oracle's, in its order. */
#define RR_C2(a, b) a##b
#define RR_C(a, b) RR_C2(a, b)
#define RR_X(name) RR_C(name, RR_N)
#define vf RR_X(vf)
#define vi RR_X(vi)
#define vmn RR_X(vmn)
#define vmx RR_X(vmx)
#define splat RR_X(splat)
#define vabs RR_X(vabs)
#define tof RR_X(tof)
#define sel RR_X(sel)
#define ldf RR_X(ldf)
#define ldi RR_X(ldi)
#define rnd RR_X(rnd)
#define movemask RR_X(movemask)
#define luma_row RR_X(luma_row)
#define corners RR_X(corners)
#define filter RR_X(filter)
#define contrast RR_X(contrast)
#define run RR_X(run)

typedef float vf __attribute__((vector_size(4 * RR_N)));
typedef int vi __attribute__((vector_size(4 * RR_N)));

#if RR_N == 8
#define RR_IOTA                \
    {                          \
        0, 1, 2, 3, 4, 5, 6, 7 \
    }
static inline vf splat(float v)
{
    return (vf){v, v, v, v, v, v, v, v};
}
#else
#define RR_IOTA    \
    {              \
        0, 1, 2, 3 \
    }
static inline vf splat(float v)
{
    return (vf){v, v, v, v};
}
#endif

/* min and max by comparison (fminf and fmaxf are libm calls without
 * -ffinite-math-only); minps and maxps are exactly these */
#if RR_N == 8
#define RR_MINMAX(op, cmp) return (vf)_mm256_##op##_ps((__m256)a, (__m256)b)
#elif RR_SSE2
#define RR_MINMAX(op, cmp) return (vf)_mm_##op##_ps((__m128)a, (__m128)b)
#else
#define RR_MINMAX(op, cmp) \
    vi m = a cmp b;        \
    return (vf)((m & (vi)a) | (~m & (vi)b))
#endif
static inline vf vmn(vf a, vf b)
{
    RR_MINMAX(min, <);
}
static inline vf vmx(vf a, vf b)
{
    RR_MINMAX(max, >);
}
#undef RR_MINMAX
/* to int like lrintf: by the current rounding mode */
static inline vi rnd(vf v)
{
#if RR_N == 8
    return (vi)_mm256_cvtps_epi32((__m256)v);
#elif RR_SSE2
    return (vi)_mm_cvtps_epi32((__m128)v);
#else
    vi r;
    for (int k = 0; k < RR_N; k++)
        r[k] = (int)lrintf(v[k]);
    return r;
#endif
}
static inline int movemask(vi m) /* bit k: lane k is set */
{
#if RR_N == 8
    return _mm256_movemask_ps((__m256)m);
#elif RR_SSE2
    return _mm_movemask_ps((__m128)m);
#else
    int r = 0;
    for (int k = 0; k < RR_N; k++)
        r |= (m[k] & 1) << k;
    return r;
#endif
}
static inline vf vabs(vf v)
{
    return (vf)((vi)v & 0x7fffffff);
}
static inline vf tof(vi v)
{
    return __builtin_convertvector(v, vf);
}
static inline vf sel(vi m, vf a, vf b)
{
    return (vf)((m & (vi)a) | (~m & (vi)b));
}
static inline vf ldf(const float *p)
{
    vf v;
    memcpy(&v, p, sizeof v);
    return v;
}
static inline vi ldi(const int *p)
{
    vi v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* One row of luma, RR_N pixels at a time, into L[0, w) and its copy L2,
 * with the padding (L[-1] = L[0], L[w..] = L[w-1]); the row's bytes copied
 * into d unless NULL. */
static void luma_row(const uint8_t *s, float *L, float *L2, uint8_t *d, int w)
{
    int x = 0;
    for (; x + RR_N <= w; x += RR_N) {
        vi p;
#if RR_LE
        memcpy(&p, s + 4 * x, sizeof p);
#else
        for (int k = 0; k < RR_N; k++)
            p[k] = px32(s + 4 * (x + k));
#endif
        if (d)
            memcpy(d + 4 * x, s + 4 * x, sizeof p);
        vf r = tof(p >> 16 & 0xff), g = tof(p >> 8 & 0xff), b = tof(p & 0xff);
        vf l = (0.299f * r + 0.587f * g + 0.114f * b) * (1.0f / 255);
        memcpy(L + x, &l, sizeof l);
    }
    for (; x < w; x++) {
        if (d)
            memcpy(d + 4 * x, s + 4 * x, 4);
        L[x] = luma_of(s + 4 * x);
    }
    L[-1] = L[0];
    for (int k = 0; k < RR_PAD - 1; k++)
        L[w + k] = L[w - 1];
    memcpy(L2 - 1, L - 1, ((size_t)w + RR_PAD) * sizeof *L);
}

/* The bilinear corners of the lanes' texels p[k] (pixels as px32): t[0]
 * (x0, y0), t[1] (x0 + 1, y0), t[2] (x0, y0 + 1), t[3] (x0 + 1, y0 + 1). */
static inline void corners(const uint8_t *const p[RR_N], int stride, vi t[4])
{
#if RR_SSE2 && RR_LE
    for (int r = 0; r < 2; r++) { /* (x0, x0 + 1): 8 adjacent bytes */
        ptrdiff_t o = r ? stride : 0;
        __m128 lo[RR_N / 4], hi[RR_N / 4];
        for (int q = 0; q < RR_N / 4; q++) {
            const uint8_t *const *pq = p + 4 * q;
            __m128i q0 = _mm_loadl_epi64((const __m128i *)(const void *)(pq[0] + o));
            __m128i q1 = _mm_loadl_epi64((const __m128i *)(const void *)(pq[1] + o));
            __m128i q2 = _mm_loadl_epi64((const __m128i *)(const void *)(pq[2] + o));
            __m128i q3 = _mm_loadl_epi64((const __m128i *)(const void *)(pq[3] + o));
            __m128 l01 = _mm_castsi128_ps(_mm_unpacklo_epi64(q0, q1));
            __m128 l23 = _mm_castsi128_ps(_mm_unpacklo_epi64(q2, q3));
            lo[q] = _mm_shuffle_ps(l01, l23, _MM_SHUFFLE(2, 0, 2, 0));
            hi[q] = _mm_shuffle_ps(l01, l23, _MM_SHUFFLE(3, 1, 3, 1));
        }
#if RR_N == 8
        t[2 * r] = (vi)_mm256_castps_si256(_mm256_set_m128(lo[1], lo[0]));
        t[2 * r + 1] = (vi)_mm256_castps_si256(_mm256_set_m128(hi[1], hi[0]));
#else
        t[2 * r] = (vi)_mm_castps_si128(lo[0]);
        t[2 * r + 1] = (vi)_mm_castps_si128(hi[0]);
#endif
    }
#else
    for (int c = 0; c < 4; c++) {
        ptrdiff_t o = (c & 2 ? stride : 0) + (c & 1 ? 4 : 0);
        for (int k = 0; k < RR_N; k++)
            t[c][k] = px32(p[k] + o);
    }
#endif
}

/* The filter of the listed pixels xs[i .. i + RR_N) (one per lane; a pixel
 * may come twice), of the rows r. */
static void filter(const uint8_t *src, uint8_t *dst, const float *ring, int w, int h, int stride,
                   const int *xs, int i, const rows *r)
{
    vi xv = ldi(xs + i), prev = (i + (vi)RR_IOTA) < r->np;
    vi yv = r->y + prev, lv = xv + ((prev & r->lp) | (~prev & r->lc));
    const float *r1 = ring + r->W2, *r2 = ring + 2 * (ptrdiff_t)r->W2;
    vf nw, ne, sw, se, c;
    for (int k = 0; k < RR_N; k++) {
        int l = lv[k];
        nw[k] = ring[l - 1];
        ne[k] = ring[l + 1];
        sw[k] = r2[l - 1];
        se[k] = r2[l + 1];
        c[k] = r1[l];
    }
    vf lMin = vmn(c, vmn(vmn(nw, ne), vmn(sw, se)));
    vf lMax = vmx(c, vmx(vmx(nw, ne), vmx(sw, se)));
    vf dx = -((nw + ne) - (sw + se)), dy = (nw + sw) - (ne + se);
    vf red = vmx((nw + ne + sw + se) * 0.03125f, splat(1.0f / 128));
    vf sc = 1.0f / (vmn(vabs(dx), vabs(dy)) + red);
    dx = vmn(splat(8.0f), vmx(splat(-8.0f), dx * sc));
    dy = vmn(splat(8.0f), vmx(splat(-8.0f), dy * sc));
    vf cx = tof(xv) + 0.5f, cy = tof(yv) + 0.5f;
    vf dx6 = dx / 6.0f, dy6 = dy / 6.0f, dx2 = dx * 0.5f, dy2 = dy * 0.5f;
    /* |d| <= 8, so the samples are within 4 pixels (d / 2) of the centre
     * and their texels within [x - 4, x + 5] x [y - 4, y + 5] */
    int inside = movemask((xv >= 5) & (xv < w - 6) & (yv >= 5) & (yv < h - 6)) == (1 << RR_N) - 1;
    vf sb[4], sg[4], sr[4];
    for (int s = 0; s < 4; s++) {
        /* sample s at -d/6, +d/6, -d/2, +d/2, less the half pixel */
        vf ox = s < 2 ? dx6 : dx2, oy = s < 2 ? dy6 : dy2;
        vf fx = (s & 1 ? cx + ox : cx - ox) - 0.5f, fy = (s & 1 ? cy + oy : cy - oy) - 0.5f;
        /* floor: truncate, then one less where that went up (|f| < 2^31,
         * and integers below 2^24 convert back exactly) */
        vi ix = __builtin_convertvector(fx, vi), iy = __builtin_convertvector(fy, vi);
        ix += tof(ix) > fx;
        iy += tof(iy) > fy;
        vf ax = fx - tof(ix), ay = fy - tof(iy);
        vi t[4];
        if (inside) {
            const uint8_t *p[RR_N];
            for (int k = 0; k < RR_N; k++)
                p[k] = src + (ptrdiff_t)iy[k] * stride + 4 * (ptrdiff_t)ix[k];
            corners(p, stride, t);
        } else { /* clamped to the image */
            for (int k = 0; k < RR_N; k++) {
                int x0 = ix[k], y0 = iy[k];
                int xa = x0 < 0 ? 0 : x0 >= w ? w - 1 : x0;
                int xb = x0 + 1 < 0 ? 0 : x0 + 1 >= w ? w - 1 : x0 + 1;
                int ya = y0 < 0 ? 0 : y0 >= h ? h - 1 : y0;
                int yb = y0 + 1 < 0 ? 0 : y0 + 1 >= h ? h - 1 : y0 + 1;
                const uint8_t *ra = src + (size_t)ya * (size_t)stride;
                const uint8_t *rb = src + (size_t)yb * (size_t)stride;
                t[0][k] = px32(ra + 4 * (size_t)xa);
                t[1][k] = px32(ra + 4 * (size_t)xb);
                t[2][k] = px32(rb + 4 * (size_t)xa);
                t[3][k] = px32(rb + 4 * (size_t)xb);
            }
        }
        /* per channel: top = p00 + ax (p10 - p00), bot likewise, then
         * (top + ay (bot - top)) / 255 */
        vf v[3];
        for (int ch = 0; ch < 3; ch++) {
            vf c00 = tof(t[0] >> 8 * ch & 0xff), c10 = tof(t[1] >> 8 * ch & 0xff);
            vf c01 = tof(t[2] >> 8 * ch & 0xff), c11 = tof(t[3] >> 8 * ch & 0xff);
            vf top = c00 + ax * (c10 - c00);
            vf bot = c01 + ax * (c11 - c01);
            v[ch] = (top + ay * (bot - top)) * (1.0f / 255);
        }
        sb[s] = v[0];
        sg[s] = v[1];
        sr[s] = v[2];
    }
    vf ab = 0.5f * (sb[0] + sb[1]), ag = 0.5f * (sg[0] + sg[1]), ar = 0.5f * (sr[0] + sr[1]);
    vf bb = 0.5f * ab + 0.25f * (sb[2] + sb[3]);
    vf bg = 0.5f * ag + 0.25f * (sg[2] + sg[3]);
    vf br = 0.5f * ar + 0.25f * (sr[2] + sr[3]);
    vf lB = 0.299f * br + 0.587f * bg + 0.114f * bb;
    /* a where lB leaves [lMin, lMax], else b; then clamped to [0, 1],
     * times 255 and rounded like lrintf */
    vi out = (lB < lMin) | (lB > lMax);
    vf ob = sel(out, ab, bb), og = sel(out, ag, bg), orr = sel(out, ar, br);
    ob = vmn(vmx(ob, splat(0.0f)), splat(1.0f)) * 255.0f;
    og = vmn(vmx(og, splat(0.0f)), splat(1.0f)) * 255.0f;
    orr = vmn(vmx(orr, splat(0.0f)), splat(1.0f)) * 255.0f;
    vi q = rnd(ob) | rnd(og) << 8 | rnd(orr) << 16;
    for (int k = 0; k < RR_N; k++) { /* B, G, R; alpha kept */
        uint8_t *d = dst + (size_t)yv[k] * (size_t)stride + 4 * (size_t)xv[k];
        d[0] = (uint8_t)q[k];
        d[1] = (uint8_t)(q[k] >> 8);
        d[2] = (uint8_t)(q[k] >> 16);
    }
}

/* The contrast test of pixels x .. x + RR_N - 1 (bit k: pixel x + k
 * passes) of the ring rows Lu, Lc, Ld (whose padding clamps the edge
 * columns). */
static inline int contrast(const float *Lu, const float *Lc, const float *Ld, int x)
{
    vf c = ldf(Lc + x), nw = ldf(Lu + x - 1), ne = ldf(Lu + x + 1);
    vf sw = ldf(Ld + x - 1), se = ldf(Ld + x + 1);
    vf lMin = vmn(c, vmn(vmn(nw, ne), vmn(sw, se)));
    vf lMax = vmx(c, vmx(vmx(nw, ne), vmx(sw, se)));
    return movemask(lMax - lMin >= vmx(splat(0.0312f), lMax * 0.125f));
}

/* The filter of rows [y0, y1) of job j. */
static void *run(void *arg)
{
    const job *j = arg;
    const uint8_t *src = j->src;
    uint8_t *dst = j->dst;
    int *xs = j->xs;
    int w = j->w, h = j->h, stride = j->stride, y0 = j->y0, y1 = j->y1;
    int W2 = w + RR_PAD;
    float *ring = j->ring;
    if (y0 >= y1)
        return NULL;
#define RR_RING(r) (ring + (size_t)((unsigned)(r)&3) * (size_t)W2 + 1)
#define RR_LUMA(r)                                                                             \
    do {                                                                                       \
        int r_ = (r), c_ = r_ < 0 ? 0 : r_ >= h ? h - 1 : r_;                                  \
        luma_row(src + (size_t)c_ * (size_t)stride, RR_RING(r_), RR_RING(r_) + 4 * (size_t)W2, \
                 r_ >= y0 && r_ < y1 ? dst + (size_t)r_ * (size_t)stride : NULL, w);           \
    } while (0)
    RR_LUMA(y0 - 1);
    RR_LUMA(y0);
    int n = 0, lc = 0; /* listed pixels xs[0, n) wait for the filter */
    for (int y = y0; y < y1; y++) {
        RR_LUMA(y + 1);
        /* the samples read rows up to y + 5: ask for them ahead of time */
        if (y + 6 < h)
            for (size_t o = 0; o < 4 * (size_t)w; o += 64)
                __builtin_prefetch(src + (size_t)(y + 6) * (size_t)stride + o);
        /* the contrast test, RR_N pixels at a time, listing those that pass
         * without a branch (few do) */
        const float *Lu = RR_RING(y - 1), *Lc = Lu + W2, *Ld = Lu + 2 * W2;
        rows r = {y, n, lc, (int)(Lu - ring), W2};
        for (int x = 0; x < w; x += RR_N) {
            int m = contrast(Lu, Lc, Ld, x);
            if (x + RR_N > w) /* less the columns past the row's end */
                m &= (1 << (w - x)) - 1;
            for (int q = 0; q < RR_N; q += 4, m >>= 4) {
                v4i l = ld4i(lanes[m & 15]) + (x + q);
                memcpy(xs + n, &l, sizeof l);
                n += nlanes[m & 15];
            }
        }
        /* the filter, RR_N at a time; fewer wait for the next row, unless
         * some have waited a row already or this is the last row: then a
         * short group, its last pixel repeated */
        int i = 0;
        for (; i + RR_N <= n; i += RR_N)
            filter(src, dst, ring, w, h, stride, xs, i, &r);
        if (i < n && (i < r.np || y + 1 == y1)) {
            for (int k = n; k < i + RR_N; k++)
                xs[k] = xs[n - 1];
            if (n <= r.np) /* all of row y - 1, the repeats too */
                r.np = i + RR_N;
            filter(src, dst, ring, w, h, stride, xs, i, &r);
            i = n;
        }
        for (int k = i; k < n; k++)
            xs[k - i] = xs[k];
        n -= i;
        lc = r.lc;
    }
#undef RR_LUMA
#undef RR_RING
    return NULL;
}

#undef RR_IOTA
#undef vf
#undef vi
#undef vmn
#undef vmx
#undef splat
#undef vabs
#undef tof
#undef sel
#undef ldf
#undef ldi
#undef rnd
#undef movemask
#undef luma_row
#undef corners
#undef filter
#undef contrast
#undef run
#undef RR_X
#undef RR_C
#undef RR_C2
