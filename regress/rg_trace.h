/* rg_trace.h - the golden file of a contact scene and the event-aligned
 * trace comparator (docs/regress.md).
 *
 * A golden is a directory: golden.json (tolerances, events, images),
 * traces.csv (the contact traces and the pose over the contact window at
 * trace_hz) and one 640x360 PNG per camera and key moment. */
#ifndef RG_TRACE_H
#define RG_TRACE_H

#include <stddef.h>

#include "events.h"

#define RG_MAX_EVENTS 16
#define RG_MAX_IMAGES 16
#define RG_NAME 64

typedef struct rg_tol {
    double abs, rel; /* allowed |actual - expected| <= abs + rel |expected| */
} rg_tol;

typedef struct rg_event_spec {
    int kind, index; /* rc_event_kind, occurrence (1-based) */
    double t_s;      /* golden time */
    double value;    /* golden value (max_penetration: m; else 0) */
    rg_tol t_tol;    /* on the time since the first touchdown */
    rg_tol v_tol;    /* on the value (max_penetration only) */
} rg_event_spec;

typedef struct rg_image_spec {
    char moment[RG_NAME]; /* event label, "touchdown", "stick#2" */
    char camera[16];      /* "contact" or "side" */
    double threshold;     /* pixelmatch colour threshold */
    double max_diff_fraction;
    double min_ssim;
} rg_image_spec;

typedef struct rg_golden {
    char scene[RG_NAME]; /* scene name (file scenes/contact/NAME.yaml) */
    double trace_hz;
    double window[2]; /* the contact window, s */
    double slack_s;   /* time slack of the trace comparison */
    rg_tol tol[RC_TR_COUNT];
    int n_events;
    rg_event_spec ev[RG_MAX_EVENTS];
    int n_images;
    rg_image_spec img[RG_MAX_IMAGES];
    /* traces */
    size_t n_rows;
    rc_trace_row *rows;
} rg_golden;

/* "touchdown" for index 1, else "touchdown#2" */
void rg_event_label(int kind, int index, char *buf, size_t cap);
/* parses a label; returns 0 or -1 */
int rg_event_label_parse(const char *label, int *kind, int *index);
/* the logged event of kind/index, or NULL */
const rc_contact_event *rg_find_event(const rc_contact_event *ev, size_t n, int kind, int index);

/* Defaults for a new golden: tolerances, the events present in the log
 * (first of each kind), images of touchdown, max_penetration and rest. */
void rg_golden_defaults(rg_golden *g, const char *scene, const rc_contact_event *ev, size_t nev);
/* Reads DIR/golden.json and DIR/traces.csv.  Returns 0; 1 when DIR has no
 * golden.json; -1 with err on a bad file ("FILE: KEY: what; expected ..."). */
int rg_golden_load(rg_golden *g, const char *dir, char *err, size_t errlen);
/* Writes golden.json and traces.csv (through .part files). */
int rg_golden_save(const rg_golden *g, const char *dir, char *err, size_t errlen);
void rg_golden_free(rg_golden *g);
/* Fills g->rows from a log: the rows resampled at g->trace_hz over g->window. */
int rg_golden_set_traces(rg_golden *g, const rc_trace_row *rows, size_t n);

/* ---- comparison --------------------------------------------------------- */
typedef struct rg_quantity_result {
    long n_fail; /* samples outside the tolerance */
    long n_samples;
    double worst; /* largest |actual - expected| - allowed (<= 0 when all pass) */
    double worst_t, worst_expected, worst_actual, worst_allowed;
    double max_abs_diff; /* largest |actual - expected| (for --update's report) */
} rg_quantity_result;

typedef struct rg_event_result {
    char label[RG_NAME];
    int found;
    double t_expected, t_actual, t_allowed;
    int time_ok;
    int has_value;
    double v_expected, v_actual, v_allowed;
    int value_ok;
} rg_event_result;

typedef struct rg_trace_result {
    int pass;
    rg_quantity_result q[RC_TR_COUNT];
    int n_events;
    rg_event_result ev[RG_MAX_EVENTS];
    /* the expected time -> actual time map (event anchors) */
    int n_anchor;
    double anchor_e[RG_MAX_EVENTS], anchor_a[RG_MAX_EVENTS];
} rg_trace_result;

/* Compares an actual run (its per-step rows and events) with a golden:
 * events first (time and value), then every trace sample of the golden
 * against the actual at the event-aligned time (piecewise linear between the
 * events found in both), passing when the expected value lies within the
 * tolerance of the actual's range over +-slack_s around that time. */
void rg_compare_traces(const rg_golden *g, const rc_trace_row *rows, size_t n_rows,
                       const rc_contact_event *ev, size_t nev, rg_trace_result *r);
/* Expected time -> actual time, through the anchors of r. */
double rg_warp(const rg_trace_result *r, double t_expected);
/* Linear interpolation of quantity q of rows at t (clamped). */
double rg_rows_at(const rc_trace_row *rows, size_t n, int q, double t);

#endif
