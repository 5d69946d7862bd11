/* rr_track.h - whole-run facts scanned once from a snapshot stream: the CG
 * path, a smoothed path for chase cameras, bounds and key moments. */
#ifndef RR_TRACK_H
#define RR_TRACK_H

#include <stddef.h>

#include "snapshot.h"

typedef struct rr_track {
    double t0, t1;       /* first and last snapshot time */
    double dt;           /* path sample spacing (s) */
    size_t n;            /* path samples */
    double *pos;         /* 3n: CG at t0 + k dt (decimated snapshots) */
    double *smooth;      /* 3n: low-passed CG (centred window), for cameras */
    double lo[3], hi[3]; /* CG bounds over the run */
    double dir[2];       /* unit horizontal direction of travel (x, y) */
    double launch_xyz[3];
    /* key moments (s): launch, apex, touchdown, rest; -1 if absent */
    double t_launch, t_apex, t_touchdown, t_rest;
    double t_power; /* the first powered snapshot (s); -1 if the motor never runs */
    double touchdown_xyz[3];
    int has_touchdown;
} rr_track;

int rr_track_build(rc_snap_reader *r, rr_track *tr, char *err, size_t errlen);
void rr_track_free(rr_track *tr);
/* Interpolated smoothed CG at time t. */
void rr_track_smooth_at(const rr_track *tr, double t, double out[3]);
/* Number of path samples at or before time t. */
size_t rr_track_count_at(const rr_track *tr, double t);

/* The path tube's rings among n CG samples pos (3 per sample): a sample is
 * kept once the samples since the last kept one no longer all lie within
 * RR_PATH_TOL_M of the straight chord to the next, or that chord would
 * exceed RR_PATH_MAX_M (the tube's head then trails the CG by at most that,
 * inside the hull) or RR_PATH_MAX_SPAN samples.  The first and last samples
 * are always kept.  Writes the rings to kept (3n doubles of room) and, for
 * k = 0..n, how many rings the first k samples give (kept_at, n + 1 entries);
 * returns the ring count. */
#define RR_PATH_TOL_M 0.00025
#define RR_PATH_MAX_M 0.03
#define RR_PATH_MAX_SPAN 256
size_t rr_track_simplify(const double *pos, size_t n, double *kept, size_t *kept_at);
/* Squared distance from p to the segment a-b. */
double rr_seg_dist2(const double p[3], const double a[3], const double b[3]);

#endif
