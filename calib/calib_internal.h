/* calib_internal.h - shared pieces of librc_calib (not a public API). */
#ifndef RC_CALIB_INTERNAL_H
#define RC_CALIB_INTERNAL_H

#include <stddef.h>

#include "calib.h"

/* The sample values calibration and validation read from a run, kept in
 * memory as the run delivers them (rc_run_options.on_sample): the full
 * doubles of the samples history.csv would hold, no file. */
typedef struct rc_trace_pt {
    double t_s, u_mps, theta_deg, vz_mps;  /* body u, pitch, inertial vz (z down) */
    double rotor_speed_rpm, ground_effect; /* ground_effect: the thrust factor G */
    int powered;
} rc_trace_pt;
typedef struct rc_trace {
    rc_trace_pt *pt;
    size_t n, cap;
    int oom; /* a sample could not be stored: the trace is incomplete */
} rc_trace;
void rc_calib_trace_free(rc_trace *t);

typedef struct rc_case_run {
    rc_scene *scene;
    rc_run_options opt; /* on_sample and user: set by rc_calib_run_many when trace */
    int trace;          /* 1: record the run's samples into tr */
    rc_trace tr;        /* the caller frees it (rc_calib_trace_free) */
    rc_summary sum;
    rc_error err;
    int rc;
} rc_case_run;

/* Run n cases on up to `threads` threads (rc_run is reentrant); a trace that
 * ran out of memory makes its case fail with RC_ERR_RUNTIME. Returns 0, or
 * the first failed case's code with its message in *err (every case ran). */
int rc_calib_run_many(rc_case_run *c, int n, int threads, rc_error *err);

/* Quantities of one hop's flight (lift-off to touchdown) from its trace; u is
 * the body-axis forward velocity (the papers' "forward velocity": at system
 * 2's touchdown it is the 2.86 m/s of B2). */
typedef struct rc_hist_hop {
    double u_max_flight, u_max_climb, u_min_flight, u_touchdown;
    double pitch_max_flight, pitch_min_flight, pitch_touchdown;
    int ok; /* the flight holds a sample */
} rc_hist_hop;

/* Fill h[i] for the first nh hops of sum from the run's trace. */
void rc_calib_hops(const rc_trace *tr, const rc_summary *sum, rc_hist_hop *h, int nh);

/* Format with %.17g into a static-size buffer and rc_scene_set. */
int rc_calib_setd(rc_scene *s, const char *key, double v, rc_error *err);

#endif
