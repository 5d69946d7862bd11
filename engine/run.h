/*
 * run.h - the parts of one run, private to the engine: rc_run (run.c) is the
 * loop of docs/model.md "The simulation loop"; its steps live in
 *
 *   setup.c      the model built from the scene, the run's data (rc_model_setup, ...)
 *   initial.c    the initial state: the elastic rest attitude (docs/spec.md 8.1)
 *   integrate.c  one grid step: schedule events, located entries (9.1, 9.2), divergence (9.5)
 *   rest.c       at rest, quiet, body sleep and the held state (8.1, 8.2)
 *   hop.c        the figures of merit of a hop and of the run (8.3, 8.4)
 *   outputs.c    history.csv, snapshots.rcs, summary.json and the samples
 */
#ifndef RC_RUN_H
#define RC_RUN_H

#include "events.h"
#include "model.h"
#include "rc_base.h"

/* ---- outputs.c --------------------------------------------------------- */
typedef struct rc_outputs {
    char dir[1024];
    FILE *hist;
    rc_out *hist_out;
    struct rc_rows *rows; /* history.csv's rows, formatted on their own thread */
    rc_snap_writer *snap;
    double next_snap_t;
    double snap_dt;
    long hist_every;
    int samples; /* history rows or on_sample: the sample's forces are needed */
    void (*on_sample)(const rc_sample *, void *);
    void *user;
    rc_snap_contact *sc; /* the contacts of fcur */
    rc_snap_frame frame[2];
    rc_snap_frame *fprev, *fcur; /* frame[]: the frames at the start and the end of the step */
    double blade_in, blade_out;  /* the last blade angle and its fmod (make_frame) */
    int blade_known;
    char hist_buf[1 << 16];
} rc_outputs;

/* Opens the files opt asks for (none with opt NULL). */
int rc_outputs_open(rc_outputs *o, const rc_model *m, const rc_run_options *opt, rc_error *err);
/* The outputs want the contacts' points and forces of each evaluation. */
static inline int rc_outputs_want(const rc_outputs *o)
{
    return o->samples || o->snap;
}
/* After grid step `step` (d->t = t = step dt): a history sample falls due;
 * a snapshot frame falls due (one or more, interpolated inside the step);
 * the next step (ending at (step + 1) dt, integrate.c) may hold a frame, so
 * this one lends it its start frame (the margin only builds more). */
static inline int rc_outputs_sample_due(const rc_outputs *o, long step)
{
    return o->samples && step % o->hist_every == 0;
}
static inline int rc_outputs_frame_due(const rc_outputs *o, double t)
{
    return o->snap && t >= o->next_snap_t - 1e-12;
}
static inline int rc_outputs_frame_lent(const rc_outputs *o, long step, double dt)
{
    return o->snap && (double)(step + 1) * dt >= o->next_snap_t - 1e-9;
}
/* What rc_outputs_step wants of the evaluation after grid step `step`,
 * RC_WANT_*: the forces for a sample and for a lent frame, the contacts too
 * only for a frame written there. */
static inline unsigned rc_outputs_want_at(const rc_outputs *o, double t, long step, double dt)
{
    if (rc_outputs_frame_due(o, t))
        return RC_WANT_ALL;
    return rc_outputs_sample_due(o, step) || rc_outputs_frame_lent(o, step, dt) ? RC_WANT_FORCES
                                                                                : 0;
}
/* The sample and the frame of the initial state (d evaluated). */
void rc_outputs_start(rc_outputs *o, const rc_model *m, const rc_data *d);
/* Before a grid step: its start frame, for the snapshots inside the step. */
void rc_outputs_keep_frame(rc_outputs *o);
/* After grid step `step`, at the new state (d evaluated): the history sample
 * if one falls due, the snapshots between the two frames. */
void rc_outputs_step(rc_outputs *o, const rc_model *m, const rc_data *d, long step);
/* While the state is held (rest.c): the frame of the held state ... */
void rc_outputs_hold_begin(rc_outputs *o, const rc_data *d);
/* ... and the outputs of held step `step` (d->t its time). */
void rc_outputs_hold_step(rc_outputs *o, const rc_model *m, const rc_data *d, long step);
/* The files complete: history and snapshots renamed, then summary.json. */
int rc_outputs_commit(rc_outputs *o, const rc_scene *s, const rc_summary *sum, rc_error *err);
/* A failed run: the temporaries removed, nothing left that looks complete. */
void rc_outputs_abort(rc_outputs *o);

/* ---- the run's own variables (run.c, rest.c) ---------------------------- */
enum rc_phase { RC_PHASE_SETTLE, RC_PHASE_HOP, RC_PHASE_DONE };

typedef struct rc_loop {
    const rc_model *m;
    const rc_params *p;
    rc_data d;
    rc_outputs o;
    rc_contact_log *clog; /* NULL, or the per-step contact log (events.h) */
    rc_summary *sum;
    long step; /* grid steps taken; d.t = step * dt */
    enum rc_phase phase;
    int force_k1;         /* the schedule changed: the next step recomputes k1 */
    double rest_since;    /* start of the present still stretch (8.1), -1 if not still */
    double last_lively;   /* last time the kinetic energy was above sim.rest_kinetic_J (8.2) */
    double charge0;       /* charge drawn at the hop's power-on */
    double last_good_t;   /* the last state that passed the divergence check */
    double min_clear;     /* run figures: least obstacle clearance ... */
    int obstacle_contact; /* ... and any contact with an obstacle */
    rc_hop_track track;
    rc_settled **settle_out; /* NULL, or where the first settle's end state goes */
} rc_loop;

/* Into k1, which the next step reuses when neither contacts nor mass change;
 * want: the outputs beside it (RC_WANT_*). */
static inline void rc_evaluate(const rc_model *m, rc_data *d, unsigned want)
{
    rc_derivative(m, d, d->t, d->x, d->k1, want);
}

/* ---- initial.c ---------------------------------------------------------- */
/* The state at t = 0 (docs/spec.md 8.1): attitude and sink of the elastic
 * rest state unless the scene gives them, the scene's position and velocity.
 * Composes the mass properties at t = 0. */
void rc_initial_state(const rc_model *m, rc_data *d);

/* ---- integrate.c -------------------------------------------------------- */
/* One grid step from d->t (docs/spec.md 9.1, 9.2): a rotor-schedule event
 * inside it ends a substep exactly there, a vertex entry cuts it at the
 * crossing. Ends at (step + 1) dt with the blade angle advanced. */
void rc_grid_step(const rc_model *m, rc_data *d, long step, int k1_ready);
/* The divergence check (9.5) of the state after a step; xgood the body state (RC_NX_BODY)
 * before it, at last_good_t. RC_OK, or RC_ERR_DIVERGED with *err. */
int rc_check_state(const rc_model *m, const rc_data *d, const double *xgood, double last_good_t,
                   rc_error *err);

/* ---- rest.c ------------------------------------------------------------- */
typedef struct rc_rest {
    int still;    /* slow, rotor stopped, some contact loaded (8.1) */
    int at_rest;  /* still for sim.rest_time_s */
    int hop_over; /* quiet for sim.rest_window_s (8.2) */
} rc_rest;
/* At the new state: the rest tests, and with sim.sleep_at_rest the landed
 * body put to sleep (held) until the hop would end. */
rc_rest rc_rest_update(rc_loop *r);
/* The state held, the step count going on to `until`, the outputs written. */
void rc_hold(rc_loop *r, long until);

/* ---- hop.c: the run's obstacle figures ----------------------------------- */
void rc_obstacles_update(rc_loop *r);

/* shared by the files of the run */
int rc_set_error(rc_error *e, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif
