/* rr_yuv.c - the encoder's colour conversion, in its own file so that it is
 * built with -O3 and, with GCC on x86-64, also for AVX2 (picked by CPU at
 * load time).  Integer arithmetic only: every build gives the same bytes. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "rr_encoder.h"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(RC_NO_CLONES)
#define RR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RR_CLONES
#endif

/* B, G, R of the BGRA pixel at p: one 32-bit load on little-endian targets,
 * which GCC vectorises across a row (4x faster than byte loads). */
static inline uint32_t pixel(const uint8_t *p)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
#else
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
#endif
}

/* BGRA (full range) -> BT.709 limited-range Y'CbCr 4:2:0, chroma from the
 * 2x2 mean.  Our own integer code rather than libswscale: sws with
 * sws_setColorspaceDetails was seen to read uninitialised memory (output
 * bytes changed with MALLOC_PERTURB_), which broke run-to-run identity. */
RR_CLONES void rr_bgra_to_yuv420_bt709(const uint8_t *bgra, int stride, int w, int h,
                                       uint8_t *const dst[3], const int ls[3])
{
    for (int y = 0; y < h; y++) {
        const uint8_t *s = bgra + (size_t)y * (size_t)stride;
        uint8_t *Y = dst[0] + (size_t)y * (size_t)ls[0];
        for (int x = 0; x < w; x++) {
            uint32_t p = pixel(s + 4 * x);
            int32_t b = (int32_t)(p & 255), g = (int32_t)(p >> 8 & 255),
                    r = (int32_t)(p >> 16 & 255);
            Y[x] = (uint8_t)((11966 * r + 40254 * g + 4064 * b + (16 << 16) + 32768) >> 16);
        }
    }
    for (int y = 0; y < h / 2; y++) {
        const uint8_t *s0 = bgra + (size_t)(2 * y) * (size_t)stride, *s1 = s0 + stride;
        uint8_t *U = dst[1] + (size_t)y * (size_t)ls[1], *V = dst[2] + (size_t)y * (size_t)ls[2];
        for (int x = 0; x < w / 2; x++) {
            uint32_t p0 = pixel(s0 + 8 * x), p1 = pixel(s0 + 8 * x + 4);
            uint32_t q0 = pixel(s1 + 8 * x), q1 = pixel(s1 + 8 * x + 4);
            /* B and R of the four pixels summed in two 16-bit fields at once
             * (4 x 255 cannot carry into the next field) */
            uint32_t br = (p0 & 0xff00ff) + (p1 & 0xff00ff) + (q0 & 0xff00ff) + (q1 & 0xff00ff);
            uint32_t g4 = (p0 >> 8 & 255) + (p1 >> 8 & 255) + (q0 >> 8 & 255) + (q1 >> 8 & 255);
            int32_t b = (int32_t)(br & 0xffff), r = (int32_t)(br >> 16), g = (int32_t)g4;
            U[x] = (uint8_t)((-6596 * r - 22189 * g + 28785 * b + (128 << 18) + (1 << 17)) >> 18);
            V[x] = (uint8_t)((28785 * r - 26146 * g - 2639 * b + (128 << 18) + (1 << 17)) >> 18);
        }
    }
}
