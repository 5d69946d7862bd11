/* bench_process.h - the renderer's benchmarks set up their process as the
 * CLI does for a graphics command (cli/gfx_load.c), since the library sets
 * no process-wide state: glibc's malloc keeps llvmpipe's per-frame
 * multi-megabyte blocks in the heap (no mmap and page faults each frame),
 * and FFmpeg prints errors only.  Header-only. */
#ifndef RC_BENCH_PROCESS_H
#define RC_BENCH_PROCESS_H

#include <stdlib.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <libavutil/log.h>

static inline void bench_process_setup(void)
{
#ifdef __GLIBC__
    if (!getenv("MALLOC_MMAP_THRESHOLD_") && !getenv("MALLOC_TRIM_THRESHOLD_")) {
        mallopt(M_MMAP_THRESHOLD, 64 << 20);
        mallopt(M_TRIM_THRESHOLD, 256 << 20);
        mallopt(M_TOP_PAD, 16 << 20);
    }
#endif
    av_log_set_level(AV_LOG_ERROR);
}

#endif
