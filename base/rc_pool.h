/* rc_pool.h - the one worker pool: run FN(0) .. FN(n-1) on up to JOBS
 * threads (the calling thread is one of them).
 *
 * Items are handed out in index order, one at a time, through an atomic
 * counter, so a caller that sorts its items longest first gets the usual
 * longest-processing-time balance. FN must be safe to call from several
 * threads at once on different indices; it returns 0 to go on, non-zero to
 * stop the pool: items already started finish, no new item starts.
 * When a thread cannot be created the pool runs with the threads it has
 * (at the least the caller's), so it never fails for lack of threads. */
#ifndef RC_POOL_H
#define RC_POOL_H

#include <stddef.h>

typedef int (*rc_pool_fn)(size_t index, void *user);

/* The most threads rc_pool_run starts (JOBS above it is clamped). */
#define RC_POOL_MAX_JOBS 256

/* Returns 0 when every item ran, 1 when FN stopped the pool early (the
 * indices that did not start are then not run). JOBS < 1 counts as 1. */
int rc_pool_run(size_t n, int jobs, rc_pool_fn fn, void *user);

#endif
