/* bench_process.h - the renderer's benchmarks set up their process as the
 * CLI does for a graphics command (cli/gfx_load.c), since the library sets
 * no process-wide state: the malloc thresholds (rc_render_process.h) and
 * FFmpeg's errors-only log level.  Header-only. */
#ifndef RC_BENCH_PROCESS_H
#define RC_BENCH_PROCESS_H

#include <libavutil/log.h>

#include "rc_render_process.h"

static inline void bench_process_setup(void)
{
    rc_render_malloc_setup();
    av_log_set_level(AV_LOG_ERROR);
}

#endif
