/* rr_fxaa.h - FXAA-style anti-aliasing of a read-back BGRA image, on the CPU.
 *
 * llvmpipe pays about 36 ms of CPU per 1280x720 frame for the same filter as
 * a fragment shader (its nine bilinear fetches per pixel); here most pixels
 * leave after a contrast test on a luma plane, and the few on an edge take
 * four bilinear samples along it. */
#ifndef RR_FXAA_H
#define RR_FXAA_H

#include <stdint.h>

/* The filter's buffers for w x h images (per thread, a few rows of luma
 * and a row's list of edge pixels), made once per video, and the threads
 * it runs on (1 or 2: two halves of the image; the bytes are the same
 * either way) and its vector width (lanes 4: the 4-lane kernel even where
 * the CPU has 8; 0: the widest it has; the bytes are the same); NULL when
 * out of memory. */
typedef struct rr_fxaa rr_fxaa;
rr_fxaa *rr_fxaa_create(int w, int h, int threads, int lanes);
void rr_fxaa_destroy(rr_fxaa *f);

/* Filters src (w x h BGRA, rows stride bytes apart) into dst (same layout;
 * not src).  Per pixel: the luma (0.299 R + 0.587 G + 0.114 B) of it and its
 * four diagonal neighbours (edges clamped); below a contrast of
 * max(0.0312, 0.125 max luma) the pixel is copied.  Otherwise the edge
 * direction d = (-(NW + NE - SW - SE), NW + SW - NE - SE), scaled by
 * 1 / (min |d_i| + max(sum / 32, 1/128)) and clamped to 8 pixels, gives
 * a = mean of the bilinear samples at -+d/6 and b = a/2 + mean of those at
 * -+d/2 over 2; b is taken unless its luma leaves the neighbourhood's range.
 * Alpha is copied.  Deterministic: the same input gives the same bytes. */
void rr_fxaa_apply(rr_fxaa *f, const uint8_t *src, uint8_t *dst, int stride);

#endif
