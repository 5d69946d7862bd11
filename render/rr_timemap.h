/* rr_timemap.h - which snapshot time each video frame shows: a pure function
 * of the snapshots' flags and contact states (and the options), so the bytes
 * stay deterministic.
 *
 * Linear (--speed X): frame i shows t0 + i * X / fps.
 * Auto (--time auto): a playback factor f(t) (simulation seconds per video
 * second) that is 1 in flight, slows smoothly to `slow` (1/8) over a window
 * around every contact event (touchdown, bounce, slip-to-stick) so that the
 * window lasts at least 1 s of video, and speeds up to `fast` (8) before the
 * motor starts and after 1 s of rest.  The frames are stepped from the
 * touchdown snapshot forwards and backwards, so one frame shows touchdown
 * exactly, and f never falls below fps / rate (no snapshot is shown twice).
 * docs/render.md ("Time") draws the map. */
#ifndef RR_TIMEMAP_H
#define RR_TIMEMAP_H

#include <stddef.h>
#include <stdint.h>

#include "snapshot.h"

/* What the map needs of one snapshot. */
typedef struct rr_tm_sample {
    double t;
    uint32_t flags; /* RC_SNAP_* */
    uint32_t n_contacts;
    uint32_t n_slip; /* contacts in RC_CONTACT_SLIP */
} rr_tm_sample;

enum rr_tm_event_kind { RR_EV_TOUCHDOWN = 0, RR_EV_BOUNCE, RR_EV_STICK, RR_EV_REST };
#define RR_TM_MAX_EVENTS 64

typedef struct rr_tm_event {
    int kind;
    double t; /* the snapshot time of the event */
} rr_tm_event;

/* Contact events and key times of a run (-1 where absent). */
typedef struct rr_tm_events {
    rr_tm_event ev[RR_TM_MAX_EVENTS];
    int n;
    double t_power;     /* first powered snapshot */
    double t_launch;    /* first airborne snapshot after power */
    double t_touchdown; /* first landing after launch */
    double t_rest;      /* rest: after the last landing's window; -1 if none */
} rr_tm_events;

/* A contact with the ground counts as a landing after an airborne stretch of
 * at least this long (shorter ones are a contact patch flickering). */
#define RR_TM_MIN_AIR_S 0.010

typedef struct rr_tm_params {
    int fps;
    double speed;   /* linear mode: the constant factor */
    int automatic;  /* 1: event-aware map; 0: linear */
    double slow;    /* auto: factor in contact windows, default 1/8 */
    double fast;    /* auto: factor before power and at rest, default 8 */
    double rate_hz; /* snapshot rate (bounds the slow factor) */
} rr_tm_params;

typedef struct rr_timemap {
    size_t n;       /* frames */
    double *t;      /* n: snapshot time of frame i */
    double *factor; /* n: playback factor at frame i */
    rr_tm_events e;
    rr_tm_params p;
    double slow_eff; /* the slow factor used: max(slow, 1.001 fps / rate) */
    double t0, t1;
} rr_timemap;

void rr_tm_params_default(rr_tm_params *p, int fps, double rate_hz);
/* The events of n samples (time order). */
void rr_tm_find_events(const rr_tm_sample *s, size_t n, rr_tm_events *e);
/* Builds the map; 0, or -1 (out of memory / no samples). */
int rr_timemap_build(const rr_tm_sample *s, size_t n, const rr_tm_params *p, rr_timemap *tm);
void rr_timemap_free(rr_timemap *tm);
/* The playback factor at snapshot time t. */
double rr_timemap_factor(const rr_timemap *tm, double t);
/* The sim-time interval [*a, *b] of event k's slow window. */
void rr_timemap_window(const rr_timemap *tm, int k, double *a, double *b);
/* The flight phase at time t for a snapshot with these flags: "settling",
 * "powered", "coasting", "contact", "rest". */
const char *rr_timemap_phase(const rr_timemap *tm, double t, uint32_t flags);
/* Reads the samples of a whole stream (malloc'ed; *n). */
rr_tm_sample *rr_tm_scan(rc_snap_reader *r, size_t *n, char *err, size_t errlen);
/* frame,t_s,playback rows to path (through path.part). */
int rr_timemap_write_csv(const rr_timemap *tm, const char *path, char *err, size_t errlen);

#endif
