/* rc_render_process.h - what a program that renders sets in its own
 * process; the library sets nothing process-wide (docs/render.md, "Process
 * state").  Header-only, so that the CLI's front end (cli/gfx_load.c),
 * which does not link the renderer, and the benchmarks share it. */
#ifndef RC_RENDER_PROCESS_H
#define RC_RENDER_PROCESS_H

#include <stdlib.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

/* llvmpipe allocates and frees multi-megabyte blocks every frame; with
 * glibc's defaults each one is a fresh mmap and page faults (30 % of the
 * CPU time at 640x360).  Keep such blocks in the heap instead: memory stays
 * flat, at its working-set size.  Not when the user set glibc's own
 * MALLOC_MMAP_THRESHOLD_ or MALLOC_TRIM_THRESHOLD_. */
static inline void rc_render_malloc_setup(void)
{
#ifdef __GLIBC__
    if (!getenv("MALLOC_MMAP_THRESHOLD_") && !getenv("MALLOC_TRIM_THRESHOLD_")) {
        mallopt(M_MMAP_THRESHOLD, 64 << 20);
        mallopt(M_TRIM_THRESHOLD, 256 << 20);
        mallopt(M_TOP_PAD, 16 << 20);
    }
#endif
}

#endif
