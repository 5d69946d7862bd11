/* rr_png.h - PNG writing (libpng) of BGRA frames, via NAME.part. */
#ifndef RR_PNG_H
#define RR_PNG_H

#include <stddef.h>
#include <stdint.h>

/* bgra: top row first, 4 bytes per pixel (B, G, R, A; cairo ARGB32 on
 * little-endian); writes 8-bit RGB.  Returns 0 or -1 with err. */
int rr_png_write(const char *path, const uint8_t *bgra, int w, int h, int stride, char *err,
                 size_t errlen);
/* Reads an 8-bit RGB or RGBA PNG into *rgb (malloc'd, 3 bytes/pixel). */
int rr_png_read_rgb(const char *path, uint8_t **rgb, int *w, int *h, char *err, size_t errlen);

#endif
