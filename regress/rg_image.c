/*
 * rg_image.c - the perceptual image comparator (rg_image.h).
 *
 * Pixel test (pixelmatch's method): the squared distance of two colours in
 * YIQ, weighted 0.5053 Y^2 + 0.299 I^2 + 0.1957 Q^2 (35215 for black against
 * white), differs when above 35215 threshold^2.  A differing pixel is
 * anti-aliasing when, in either image, it has at most two neighbours (of the
 * 3x3 around it, edges count as one) of its own brightness, has both a
 * darker and a brighter neighbour, and the darkest or the brightest of those
 * neighbours lies in a flat patch (more than two identical neighbours) in
 * both images: the pixel is then a blend on the border of two flat regions,
 * and a one-pixel shift of such a border is not a difference.
 *
 * SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of the 8-bit luma on 8x8
 * windows (box weights) at a stride of 4 pixels, C1 = (0.01 L)^2,
 * C2 = (0.03 L)^2, L = 255, averaged: the arrangement of x264's and FFmpeg's
 * SSIM, where each window is four 4x4 blocks whose exact integer sums are
 * taken once, so the cost is a few operations per pixel.
 */
#include "rg_image.h"

#include <cairo.h>
#include "rp_util.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_YIQ_DELTA 35215.0

void rg_image_opts_init(rg_image_opts *o)
{
    o->threshold = 0.1;
    o->include_aa = 0;
    o->fade = 0.1;
}

void rg_image_free(rg_image *img)
{
    free(img->rgb);
    img->rgb = NULL;
    img->w = img->h = 0;
}

/* integer luma (BT.601 weights in 1/256) */
static inline int luma8(const uint8_t *p)
{
    return (77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8;
}

/* the same Y in units of 1e-8: exact, so its equalities and order are those of Y */
static inline int64_t luma_y_int(const uint8_t *p)
{
    return (int64_t)p[0] * 29889531 + (int64_t)p[1] * 58662247 + (int64_t)p[2] * 11448223;
}

static inline double luma_y(const uint8_t *p)
{
    return p[0] * 0.29889531 + p[1] * 0.58662247 + p[2] * 0.11448223;
}

/* signed weighted YIQ distance of pixels p (image a) and q (image b):
 * negative when p is the brighter */
static inline double color_delta(const uint8_t *p, const uint8_t *q)
{
    double r1 = p[0], g1 = p[1], b1 = p[2], r2 = q[0], g2 = q[1], b2 = q[2];
    double y1 = r1 * 0.29889531 + g1 * 0.58662247 + b1 * 0.11448223;
    double y2 = r2 * 0.29889531 + g2 * 0.58662247 + b2 * 0.11448223;
    double y = y1 - y2;
    double i = (r1 * 0.59597799 - g1 * 0.27417610 - b1 * 0.32180189) -
               (r2 * 0.59597799 - g2 * 0.27417610 - b2 * 0.32180189);
    double qq = (r1 * 0.21147017 - g1 * 0.52261711 + b1 * 0.31114694) -
                (r2 * 0.21147017 - g2 * 0.52261711 + b2 * 0.31114694);
    double d = 0.5053 * y * y + 0.299 * i * i + 0.1957 * qq * qq;
    return y1 > y2 ? -d : d;
}

static inline int same_px(const uint8_t *p, const uint8_t *q)
{
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

/* more than two neighbours of (x, y) identical to it (edges count one) */
static int many_siblings(const rg_image *im, int x, int y)
{
    int x0 = x > 0 ? x - 1 : 0, y0 = y > 0 ? y - 1 : 0;
    int x2 = x < im->w - 1 ? x + 1 : im->w - 1, y2 = y < im->h - 1 ? y + 1 : im->h - 1;
    int zeroes = (x == x0 || x == x2 || y == y0 || y == y2) ? 1 : 0;
    const uint8_t *c = im->rgb + ((size_t)y * (size_t)im->w + (size_t)x) * 3;
    for (int j = y0; j <= y2; j++)
        for (int i = x0; i <= x2; i++) {
            if (i == x && j == y)
                continue;
            if (same_px(c, im->rgb + ((size_t)j * (size_t)im->w + (size_t)i) * 3) && ++zeroes > 2)
                return 1;
        }
    return 0;
}

/* is (x, y) of im an anti-aliased pixel (other: the other image)? */
static int antialiased(const rg_image *im, int x, int y, const rg_image *other)
{
    int x0 = x > 0 ? x - 1 : 0, y0 = y > 0 ? y - 1 : 0;
    int x2 = x < im->w - 1 ? x + 1 : im->w - 1, y2 = y < im->h - 1 ? y + 1 : im->h - 1;
    int zeroes = (x == x0 || x == x2 || y == y0 || y == y2) ? 1 : 0;
    int64_t lo = 0, hi = 0;
    int lox = 0, loy = 0, hix = 0, hiy = 0;
    int64_t yc = luma_y_int(im->rgb + ((size_t)y * (size_t)im->w + (size_t)x) * 3);
    for (int j = y0; j <= y2; j++)
        for (int i = x0; i <= x2; i++) {
            if (i == x && j == y)
                continue;
            int64_t d = yc - luma_y_int(im->rgb + ((size_t)j * (size_t)im->w + (size_t)i) * 3);
            if (d == 0) {
                if (++zeroes > 2)
                    return 0;
            } else if (d < lo) {
                lo = d;
                lox = i;
                loy = j;
            } else if (d > hi) {
                hi = d;
                hix = i;
                hiy = j;
            }
        }
    if (lo == 0 || hi == 0)
        return 0; /* no darker or no brighter neighbour */
    return (many_siblings(im, lox, loy) && many_siblings(other, lox, loy)) ||
           (many_siblings(im, hix, hiy) && many_siblings(other, hix, hiy));
}

int rg_image_compare(const rg_image *a, const rg_image *b, const rg_image_opts *o, uint8_t *diff,
                     rg_image_result *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    if (a->w != b->w || a->h != b->h) {
        snprintf(err, errlen, "image sizes differ: expected %dx%d, actual %dx%d", a->w, a->h, b->w,
                 b->h);
        return -1;
    }
    if (a->w <= 0 || a->h <= 0) {
        snprintf(err, errlen, "empty image (%dx%d)", a->w, a->h);
        return -1;
    }
    rg_image_opts dflt;
    if (!o) {
        rg_image_opts_init(&dflt);
        o = &dflt;
    }
    const double max_delta = MAX_YIQ_DELTA * o->threshold * o->threshold;
    const int w = a->w, h = a->h;
    r->bbox[0] = w;
    r->bbox[1] = h;
    r->bbox[2] = -1;
    r->bbox[3] = -1;
    /* the faded grey 255 + (Y - 255) fade, in 1/256 */
    const int fq = (int)lround(256 * fmin(1, fmax(0, o->fade)));
    const size_t row_bytes = (size_t)w * 3;
    for (int y = 0; y < h; y++) {
        size_t r0 = (size_t)y * row_bytes;
        if (!memcmp(a->rgb + r0, b->rgb + r0, row_bytes)) { /* the common case */
            if (diff)
                for (size_t k = r0; k < r0 + row_bytes; k += 3) {
                    uint8_t g = (uint8_t)(255 - (((255 - luma8(a->rgb + k)) * fq + 128) >> 8));
                    diff[k] = diff[k + 1] = diff[k + 2] = g;
                }
            continue;
        }
        for (int x = 0; x < w; x++) {
            size_t k = ((size_t)y * (size_t)w + (size_t)x) * 3;
            const uint8_t *p = a->rgb + k, *q = b->rgb + k;
            double d = same_px(p, q) ? 0 : color_delta(p, q);
            if (fabs(d) > max_delta) {
                int aa = !o->include_aa && (antialiased(a, x, y, b) || antialiased(b, x, y, a));
                if (aa) {
                    r->n_aa++;
                    if (diff) {
                        diff[k] = 255;
                        diff[k + 1] = 255;
                        diff[k + 2] = 0;
                    }
                } else {
                    r->n_diff++;
                    if (x < r->bbox[0])
                        r->bbox[0] = x;
                    if (y < r->bbox[1])
                        r->bbox[1] = y;
                    if (x > r->bbox[2])
                        r->bbox[2] = x;
                    if (y > r->bbox[3])
                        r->bbox[3] = y;
                    if (diff) {
                        diff[k] = 255;
                        diff[k + 1] = 0;
                        diff[k + 2] = 0;
                    }
                }
            } else if (diff) {
                uint8_t g = (uint8_t)(255 - (((255 - luma8(p)) * fq + 128) >> 8));
                diff[k] = diff[k + 1] = diff[k + 2] = g;
            }
        }
    }
    r->diff_fraction = (double)r->n_diff / ((double)w * (double)h);
    r->ssim = rg_ssim(a, b);
    return 0;
}

#define BLK 4 /* windows of 2x2 blocks of 4x4 pixels: 8x8, at a stride of 4 */

double rg_ssim(const rg_image *a, const rg_image *b)
{
    const int w = a->w, h = a->h;
    if (w != b->w || h != b->h || w < 2 * BLK || h < 2 * BLK)
        return NAN;
    const double C1 = (0.01 * 255) * (0.01 * 255), C2 = (0.03 * 255) * (0.03 * 255);
    const double N = 4 * BLK * BLK;
    const int bw = w / BLK, bh = h / BLK;
    /* exact integer sums of u, v, u^2, v^2, u v per 4x4 block */
    int32_t *blk = calloc((size_t)bw * (size_t)bh * 5, sizeof(int32_t));
    double *wv = malloc((size_t)bw * sizeof(double));
    if (!blk || !wv) {
        free(blk);
        free(wv);
        return NAN;
    }
    for (int y = 0; y < bh * BLK; y++) {
        const uint8_t *A = a->rgb + (size_t)y * (size_t)w * 3,
                      *B = b->rgb + (size_t)y * (size_t)w * 3;
        int32_t *row = blk + (size_t)(y / BLK) * (size_t)bw * 5;
        for (int bx = 0; bx < bw; bx++) {
            int32_t su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
            const uint8_t *pa = A + 3 * bx * BLK, *pb = B + 3 * bx * BLK;
            if (!memcmp(pa, pb, 3 * BLK)) { /* the common case: the same pixels */
                for (int k = 0; k < BLK; k++) {
                    int u = luma8(pa + 3 * k);
                    su += u;
                    suu += u * u;
                }
                sv = su;
                svv = suv = suu;
            } else {
                for (int k = 0; k < BLK; k++) {
                    int u = luma8(pa + 3 * k), v = luma8(pb + 3 * k);
                    su += u;
                    sv += v;
                    suu += u * u;
                    svv += v * v;
                    suv += u * v;
                }
            }
            int32_t *o = row + 5 * bx;
            o[0] += su;
            o[1] += sv;
            o[2] += suu;
            o[3] += svv;
            o[4] += suv;
        }
    }
    double total = 0;
    long count = 0;
    for (int by = 0; by + 1 < bh; by++) {
        const int32_t *r0 = blk + (size_t)by * (size_t)bw * 5, *r1 = r0 + (size_t)bw * 5;
        const int nx = bw - 1;
        for (int x = 0; x < nx; x++) {
            const int32_t *p0 = r0 + 5 * x, *p1 = r1 + 5 * x;
            double S[5];
            for (int k = 0; k < 5; k++)
                S[k] = p0[k] + p0[5 + k] + p1[k] + p1[5 + k];
            double mu_a = S[0] / N, mu_b = S[1] / N;
            double va = S[2] / N - mu_a * mu_a, vb = S[3] / N - mu_b * mu_b;
            double cov = S[4] / N - mu_a * mu_b;
            wv[x] = ((2 * mu_a * mu_b + C1) * (2 * cov + C2)) /
                    ((mu_a * mu_a + mu_b * mu_b + C1) * (va + vb + C2));
        }
        double acc = 0;
        for (int x = 0; x < nx; x++)
            acc += wv[x];
        total += acc;
        count += nx;
    }
    free(blk);
    free(wv);
    return total / (double)count;
}

int rg_image_load_png(const char *path, rg_image *img, char *err, size_t errlen)
{
    img->w = img->h = 0;
    img->rgb = NULL;
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "%s: cannot read the PNG (%s)", path,
                 cairo_status_to_string(cairo_surface_status(s)));
        cairo_surface_destroy(s);
        return -1;
    }
    cairo_surface_flush(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s);
    cairo_format_t f = cairo_image_surface_get_format(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    img->rgb = malloc((size_t)w * (size_t)h * 3 + 1);
    if (!img->rgb || (f != CAIRO_FORMAT_RGB24 && f != CAIRO_FORMAT_ARGB32)) {
        snprintf(err, errlen, "%s: unsupported PNG (format %d) or out of memory", path, (int)f);
        free(img->rgb);
        img->rgb = NULL;
        cairo_surface_destroy(s);
        return -1;
    }
    for (int y = 0; y < h; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(d + (size_t)y * (size_t)stride);
        for (int x = 0; x < w; x++) {
            uint32_t v = row[x];
            uint8_t *o = img->rgb + ((size_t)y * (size_t)w + (size_t)x) * 3;
            o[0] = (uint8_t)(v >> 16);
            o[1] = (uint8_t)(v >> 8);
            o[2] = (uint8_t)v;
        }
    }
    img->w = w;
    img->h = h;
    cairo_surface_destroy(s);
    return 0;
}

int rg_image_save_png(const char *path, const rg_image *img, char *err, size_t errlen)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img->w, img->h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "%s: cannot make a %dx%d image", path, img->w, img->h);
        cairo_surface_destroy(s);
        return -1;
    }
    cairo_surface_flush(s);
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < img->h; y++) {
        uint32_t *row = (uint32_t *)(void *)(d + (size_t)y * (size_t)stride);
        for (int x = 0; x < img->w; x++) {
            const uint8_t *p = img->rgb + ((size_t)y * (size_t)img->w + (size_t)x) * 3;
            row[x] = 0xff000000u | (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
        }
    }
    cairo_surface_mark_dirty(s);
    int rc = rp_write_png(s, path, err, errlen); /* atomic (rc_base.h) */
    cairo_surface_destroy(s);
    return rc;
}
