/*
 * events.h - the contact event log and per-step contact traces of one run.
 *
 * Filled by rc_run() when rc_run_options.contact_log points at a log (after
 * rc_contact_log_init); read by `rotochute regress` (docs/regress.md).  One
 * row per integrator step (not the snapshot rate) and the key moments of the
 * contact behaviour, located at the step's resolution:
 *
 *   touchdown        airborne -> some contact carries load (the step's first
 *                    located vertex entry, as the hop figures use)
 *   max_penetration  the deepest vertex penetration of the run after the
 *                    first touchdown (value: metres)
 *   stick            a step whose loaded contacts all stick after one where
 *                    some slipped (after the first touchdown)
 *   liftoff          loaded -> airborne after the first touchdown (a bounce)
 *   rest             from here to the end of the log the vehicle stays in
 *                    contact and still by the run's own tests: kinetic
 *                    energy below sim.rest_kinetic_J, or CG speed and body
 *                    rate below sim.rest_speed_mps and sim.rest_rate_dps
 *                    (set by rc_contact_log_finish)
 *
 * touchdown, stick and liftoff are logged at every occurrence, numbered from
 * 1 in their kind; max_penetration and rest once.  The first row (the
 * initial state, before the first contact detection) starts no event.  Depends on the C library.
 */
#ifndef RC_EVENTS_H
#define RC_EVENTS_H

#include <stddef.h>

enum rc_event_kind {
    RC_EV_TOUCHDOWN = 0,
    RC_EV_MAX_PENETRATION,
    RC_EV_STICK,
    RC_EV_LIFTOFF,
    RC_EV_REST,
    RC_EV_COUNT
};

typedef struct rc_contact_event {
    int kind;  /* enum rc_event_kind */
    int index; /* 1-based occurrence of its kind */
    double t_s;
    double value; /* max_penetration: metres; touchdown: CG speed at the contact, m/s; else 0 */
} rc_contact_event;

/* The traced quantities, in this order (names: rc_trace_names). */
enum rc_trace_quantity {
    RC_TR_CONTACTS = 0, /* loaded contact points */
    RC_TR_STICK,        /* of which sticking */
    RC_TR_SLIP,         /* of which slipping */
    RC_TR_NORMAL_N,     /* |sum of the normal forces on the body|, N */
    RC_TR_FRICTION_N,   /* |sum of the friction forces|, N */
    RC_TR_PEN_MM,       /* deepest vertex penetration into its face, mm */
    RC_TR_HEIGHT_M,     /* CG height above the ground plane (-z), m */
    RC_TR_TILT_DEG,     /* angle of the body axis K_B from the vertical, deg */
    RC_TR_X_M,          /* CG x, m */
    RC_TR_Y_M,          /* CG y, m */
    RC_TR_SPEED_MPS,    /* CG speed, m/s */
    RC_TR_RATE_DPS,     /* body rate magnitude, deg/s */
    RC_TR_COUNT
};

typedef struct rc_trace_row {
    double t_s;
    double v[RC_TR_COUNT];
    double quat[4]; /* attitude body -> inertial (w, x, y, z), for redrawing */
    double z_m;     /* CG z (down) */
    int still;      /* in contact and still (the rest test above) */
} rc_trace_row;

typedef struct rc_contact_log {
    rc_trace_row *rows;
    size_t n_rows, cap_rows;
    rc_contact_event *ev;
    size_t n_ev, cap_ev;
    int oom; /* an allocation failed: the log is incomplete */
    /* tracking */
    int loaded_prev; /* previous row had loaded contacts (-1 before the first) */
    int slip_prev;
    int touched; /* first touchdown seen */
    int count[RC_EV_COUNT];
    double pen_max, t_pen_max;
} rc_contact_log;

void rc_contact_log_init(rc_contact_log *log);
void rc_contact_log_free(rc_contact_log *log);
/* After the run: adds max_penetration and rest, sorts the events by time.
 * Returns 0, or -1 when the log is incomplete (out of memory). */
int rc_contact_log_finish(rc_contact_log *log);

const char *rc_event_kind_name(int kind);  /* "touchdown", ... */
int rc_event_kind_parse(const char *name); /* -1 when unknown */
const char *rc_trace_name(int q);          /* "contacts", "normal_N", ... */
const char *rc_trace_unit(int q);

/* engine side (run.c): one row at the state d->t of d after an evaluation
 * with contact outputs */
struct rc_model;
struct rc_data;
void rc_contact_log_step(rc_contact_log *log, const struct rc_model *m, const struct rc_data *d);

#endif
