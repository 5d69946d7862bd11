/* calib_internal.h - shared pieces of librc_calib (not a public API). */
#ifndef RC_CALIB_INTERNAL_H
#define RC_CALIB_INTERNAL_H

#include "calib.h"

typedef struct rc_case_run {
    rc_scene *scene;
    rc_run_options opt;
    rc_summary sum;
    rc_error err;
    int rc;
} rc_case_run;

/* Run n cases on up to `threads` threads (rc_run is reentrant). */
void rc_calib_run_many(rc_case_run *c, int n, int threads);

/* Quantities read from history.csv over one hop's flight (lift-off to
 * touchdown); u is the body-axis forward velocity (the papers' "forward
 * velocity": at system 2's touchdown it is the 2.86 m/s of B2). */
typedef struct rc_hist_hop {
    double u_max_flight, u_max_climb, u_min_flight, u_touchdown;
    double pitch_max_flight, pitch_min_flight, pitch_touchdown;
    int ok;
} rc_hist_hop;

/* The numbers of one comma-separated line (stops at the first non-number field). */
int rc_calib_csv_numbers(char *line, double *v, int max);

/* Parse DIR/history.csv; fill h[i] for the hops of sum.  0 ok. */
int rc_calib_history(const char *dir, const rc_summary *sum, rc_hist_hop *h, int nh);

/* Format with %.17g into a static-size buffer and rc_scene_set. */
int rc_calib_setd(rc_scene *s, const char *key, double v, rc_error *err);

#endif
