/* rr_encoder.h - H.264 MP4 writer (libavcodec/libavformat). */
#ifndef RR_ENCODER_H
#define RR_ENCODER_H

#include <stddef.h>
#include <stdint.h>

typedef struct rr_encoder rr_encoder;

typedef struct rr_encoder_opts {
    int width, height; /* even */
    int fps;
    int crf;            /* x264 constant rate factor, 0..51 */
    const char *preset; /* x264 preset: ultrafast ... veryslow */
    int threads;        /* fixed x264 thread count: output bytes depend on it */
    int bframes;        /* consecutive B-frames (0..16); -1 = the preset's */
} rr_encoder_opts;

/* Opens PATH.part; yuv420p, BT.709 primaries/transfer/matrix, limited range,
 * +faststart, bit-exact muxing. */
rr_encoder *rr_encoder_open(const char *path, const rr_encoder_opts *o, char *err, size_t errlen);
/* One BGRA frame, top row first: converted to Y'CbCr on the caller's thread
 * into one of three slots (blocking while all three wait), then encoded on
 * the encoder's thread.  One caller at a time, frames in order. */
int rr_encoder_frame(rr_encoder *e, const uint8_t *bgra, int stride, char *err, size_t errlen);
/* The colour conversion used (exposed for tests). */
void rr_bgra_to_yuv420_bt709(const uint8_t *bgra, int stride, int w, int h, uint8_t *const dst[3],
                             const int linesize[3]);
/* commit: flush, write the trailer, rename PATH.part to PATH; else delete. */
int rr_encoder_close(rr_encoder *e, int commit, char *err, size_t errlen);

#endif
