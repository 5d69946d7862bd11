/* rg_image.h - perceptual image comparison for the contact regression:
 * per-pixel colour distance in YIQ with anti-aliasing detection (the method
 * of pixelmatch, Mapbox), plus the mean SSIM of the luma (Wang et al. 2004).
 * Written from the published method; images are 8-bit RGB, top row first. */
#ifndef RG_IMAGE_H
#define RG_IMAGE_H

#include <stddef.h>
#include <stdint.h>

typedef struct rg_image {
    int w, h;
    uint8_t *rgb; /* w * h * 3 */
} rg_image;

typedef struct rg_image_opts {
    double threshold; /* 0..1, colour distance above which a pixel differs (pixelmatch: 0.1) */
    int include_aa;   /* 1: count anti-aliased pixels as differences too */
    double fade;      /* alpha of the faded expected image under the marks (0.1) */
} rg_image_opts;

typedef struct rg_image_result {
    long n_diff;          /* pixels that differ (not counting anti-aliasing) */
    long n_aa;            /* pixels that differ but are anti-aliasing */
    double diff_fraction; /* n_diff / (w h) */
    double ssim;          /* mean SSIM of the luma, 8x8 windows at a stride of 4; 1 = identical */
    int bbox[4];          /* x0, y0, x1, y1 of the differing pixels (x1 < x0 when none) */
} rg_image_result;

void rg_image_opts_init(rg_image_opts *o);

/* Compares a (expected) with b (actual).  diff (may be NULL): w * h * 3
 * bytes, the difference picture: differing pixels red, anti-aliasing yellow,
 * the rest a faded grey copy of a.  Returns 0, or -1 with err (size
 * mismatch, no memory). */
int rg_image_compare(const rg_image *a, const rg_image *b, const rg_image_opts *o, uint8_t *diff,
                     rg_image_result *r, char *err, size_t errlen);

/* Mean SSIM of the luma of two same-size images (8x8 windows, stride 4). */
double rg_ssim(const rg_image *a, const rg_image *b);

/* PNG I/O through cairo.  Load returns 0 or -1 with err. */
int rg_image_load_png(const char *path, rg_image *img, char *err, size_t errlen);
/* Writes PATH.part and renames it to PATH. */
int rg_image_save_png(const char *path, const rg_image *img, char *err, size_t errlen);
void rg_image_free(rg_image *img);

#endif
