/* rt_synth.h - synthetic snapshot streams for the render tests and bench
 * (a parabolic hop with tilt, spinning rotors and contacts at landing), and
 * the tests' file reader. */
#ifndef RT_SYNTH_H
#define RT_SYNTH_H

/* Writes PATH (via the snapshot writer): duration_s of a hop at rate_hz.
 * Returns 0 or -1. */
int rt_synth_write(const char *path, double duration_s, double rate_hz);

/* The whole file p, NUL-terminated, its length in *n; NULL (and *n = 0)
 * when it cannot be read. */
#include <stddef.h>
unsigned char *rt_slurp(const char *p, size_t *n);

#endif
