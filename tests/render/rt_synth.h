/* rt_synth.h - synthetic snapshot streams for the render tests and bench
 * (a parabolic hop with tilt, spinning rotors and contacts at landing). */
#ifndef RT_SYNTH_H
#define RT_SYNTH_H

/* Writes PATH (via the snapshot writer): duration_s of a hop at rate_hz.
 * Returns 0 or -1. */
int rt_synth_write(const char *path, double duration_s, double rate_hz);

#endif
