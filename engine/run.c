/*
 * run.c - one simulation (rc_run): the loop of docs/model.md "The simulation
 * loop", whose steps are numbered as there; the parts live in the files that
 * run.h lists.  The hop state machine: settle, pulse, flight, landing, rest,
 * repeated per pulse (docs/spec.md 8).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "run.h"

/* The run writes no files and no samples. */
static int no_files(const rc_loop *r)
{
    return !r->o.dir[0] && !r->o.on_sample;
}

/* The run starts from a sweep's shared settle (outputs open). */
static int starts_settled(const rc_loop *r, const rc_run_options *opt)
{
    return no_files(r) && opt && rc_settle_fits(opt->settled, r->m);
}

/* Loop step 1: a sweep's shared settle (settle.c), started from or kept. */
static void settle_shared(rc_loop *r, const rc_run_options *opt)
{
    r->settle_out = opt ? opt->settle_out : NULL;
    if (r->settle_out)
        *r->settle_out = NULL;
    if (!no_files(r))
        r->settle_out = NULL;
    if (starts_settled(r, opt)) {
        rc_settle_loop sl;
        rc_settle_restore(opt->settled, &r->d, &sl);
        r->step = sl.step;
        r->last_lively = sl.last_lively;
        r->last_good_t = sl.last_good_t;
        r->min_clear = sl.min_clear;
        r->charge0 = sl.charge0;
        r->obstacle_contact = sl.obstacle_contact;
        r->sum->max_contacts = sl.max_contacts;
        r->sum->hop[0] = sl.hop0;
        r->track = sl.track;
        r->phase = RC_PHASE_HOP; /* as the settle left it: rest_since = -1 */
    }
}

/* Loop step 1: the initial state (docs/spec.md 8.1), evaluated and written. */
static int run_start(rc_loop *r, const rc_run_options *opt, rc_error *err)
{
    rc_data *d = &r->d;
    if (rc_data_init(d, r->m))
        return rc_set_error(err, RC_ERR_RUNTIME, "%s: out of memory for the run's state",
                            r->p->name);
    int rc = rc_outputs_open(&r->o, r->m, opt, err);
    if (rc)
        return rc;
    r->clog = opt ? opt->contact_log : NULL; /* events.c */
    if (!r->clog && starts_settled(r, opt)) {
        /* the settled state replaces all of the initial one (settle.c):
         * only a contact log would see it */
        r->force_k1 = 1;
        settle_shared(r, opt);
        r->rest_since = -1;
        return RC_OK;
    }
    rc_initial_state(r->m, d);
    d->t = 0;
    rc_evaluate(r->m, d, rc_outputs_want(&r->o) || r->clog ? RC_WANT_ALL : 0);
    if (r->clog)
        rc_contact_log_step(r->clog, r->m, d);
    rc_outputs_start(&r->o, r->m, d);
    r->phase = RC_PHASE_SETTLE;
    r->rest_since = -1;
    r->last_lively = 0;
    memset(&r->track, 0, sizeof r->track);
    r->charge0 = 0;
    r->last_good_t = 0;
    r->min_clear = INFINITY;
    r->obstacle_contact = 0;
    r->force_k1 = 1;
    settle_shared(r, opt);
    return RC_OK;
}

/* Loop step 2: the IM's position at t (docs/spec.md 7.6) and the contact
 * set (6.7); the state before the step kept.  Whether k1 is still valid. */
static int step_prepare(rc_loop *r)
{
    const rc_model *m = r->m;
    rc_data *d = &r->d;
    int k1_ready = !r->force_k1;
    r->force_k1 = 0;
    if (r->p->im_azimuth_deg.n || r->p->im_pitch_deg.n) {
        rc_compose_at(m, d, d->t);
        k1_ready = 0;
    }
    if (rc_contact_detect(m, d) == RC_DETECT_NEW_K1)
        k1_ready = 0;
    if (d->nc > r->sum->max_contacts)
        r->sum->max_contacts = d->nc;
    memcpy(d->xgood, d->x, RC_NX_BODY * sizeof(double)); /* rc_check_state's message */
    rc_outputs_keep_frame(&r->o);
    return k1_ready;
}

/* Loop steps 5 and 6: the new state evaluated (forces, contact states; the
 * next step's k1) and written. */
static void step_outputs(rc_loop *r)
{
    rc_evaluate(r->m, &r->d,
                r->clog ? RC_WANT_ALL : rc_outputs_want_at(&r->o, r->d.t, r->step, r->p->dt_s));
    if (r->clog)
        rc_contact_log_step(r->clog, r->m, &r->d);
    rc_obstacles_update(r);
    rc_outputs_step(&r->o, r->m, &r->d, r->step);
}

/* Loop step 8: the hop's figures of merit (docs/spec.md 8.3, 8.4); the hop
 * ends at rest or when quiet, 50 ms after power-on at the earliest (8.2), and
 * the next pulse's settle begins (8.5).  1 when the run is over. */
static int hop_phase(rc_loop *r, const rc_rest *rs, double bn_prev)
{
    const rc_params *p = r->p;
    rc_data *d = &r->d;
    rc_summary *sum = r->sum;
    rc_hop_update(&sum->hop[sum->n_hops], &r->track, r->m, d, bn_prev, p->dt_s);
    if (!((rs->at_rest || rs->hop_over) && d->t > d->t_on + 0.05))
        return 0;
    rc_hop_end(&sum->hop[sum->n_hops], &r->track, r->m, d, r->charge0, 1);
    sum->n_hops++;
    if (d->hop + 1 >= r->m->n_hops || sum->n_hops >= RC_MAX_HOPS) {
        r->phase = RC_PHASE_DONE;
        return 1;
    }
    d->hop++;
    r->force_k1 = 1;
    r->phase = RC_PHASE_SETTLE;
    d->t_on = INFINITY;
    r->rest_since = d->t - p->rest_time_s; /* stays at rest */
    return 0;
}

/* Loop step 9: at rest, power comes on at the first step time not before
 * sim.t_on_s (later hops: sim.hop_wait_s from now), the state held until
 * then (docs/spec.md 8.2); the first settle's end state kept if asked. */
static void settle_phase(rc_loop *r)
{
    const rc_params *p = r->p;
    rc_data *d = &r->d;
    rc_summary *sum = r->sum;
    double dt = p->dt_s;
    double earliest = d->hop == 0 ? p->t_on_s : d->t + p->hop_wait_s;
    long on_step = (long)ceil(fmax(earliest, d->t) / dt - 1e-9);
    if (p->sleep_at_rest && on_step > r->step) {
        rc_hold(r, on_step); /* asleep */
    }
    if (r->step >= on_step) {
        d->t_on = (double)on_step * dt;
        r->force_k1 = 1;
        r->charge0 = d->x[RC_X_CHARGE];
        rc_hop_begin(&sum->hop[sum->n_hops], &r->track, d);
        r->phase = RC_PHASE_HOP;
        r->rest_since = -1;
        if (r->settle_out && d->hop == 0) {
            rc_settle_loop sl = {r->step,           r->last_lively, r->last_good_t,
                                 r->min_clear,      r->charge0,     r->obstacle_contact,
                                 sum->max_contacts, sum->hop[0],    r->track};
            *r->settle_out = rc_settle_capture(r->m, d, &sl);
        }
    }
}

/* The loop (docs/model.md "The simulation loop"): RC_OK, or the error of the
 * step that failed. */
static int run_loop(rc_loop *r, rc_error *err)
{
    const rc_params *p = r->p;
    rc_data *d = &r->d;
    rc_summary *sum = r->sum;
    while (r->phase != RC_PHASE_DONE) {
        if (d->t >= p->t_end_s - 1e-12) { /* the run ends at sim.t_end_s (8.2) */
            if (r->phase == RC_PHASE_HOP && sum->n_hops < RC_MAX_HOPS) {
                rc_hop_end(&sum->hop[sum->n_hops], &r->track, r->m, d, r->charge0, 0);
                sum->n_hops++;
            }
            break;
        }
        int k1_ready = step_prepare(r); /* 2: IM, contacts */
        double bn_prev = d->f.bn_max;
        rc_grid_step(r->m, d, r->step, k1_ready); /* 3: RK4, events, entries */
        if (d->nc > sum->max_contacts)
            sum->max_contacts = d->nc;
        r->step++;
        int rc = rc_check_state(r->m, d, d->xgood, r->last_good_t, err); /* 4 */
        if (rc)
            return rc;
        r->last_good_t = d->t;
        step_outputs(r);                                            /* 5, 6: evaluate, write */
        rc_rest rs = rc_rest_update(r);                             /* 7: rest, quiet, sleep */
        if (r->phase == RC_PHASE_HOP && hop_phase(r, &rs, bn_prev)) /* 8 */
            break;
        if (r->phase == RC_PHASE_SETTLE && rs.at_rest) /* 9 */
            settle_phase(r);
    }
    return RC_OK;
}

int rc_run_validate(const rc_scene *s, const rc_run_options *opt, rc_error *err)
{
    rc_model *m = malloc(sizeof *m);
    if (!m)
        return rc_set_error(err, RC_ERR_RUNTIME, "%s: out of memory for the model", s->p.name);
    int rc = rc_model_build(m, &s->p, rc_scene_path(s), opt ? opt->assets_dir : NULL, err);
    free(m);
    return rc;
}

int rc_run(const rc_scene *s, const rc_run_options *opt, rc_summary *sum, rc_error *err)
{
    const rc_params *p = &s->p;
    rc_loop r;
    memset(&r, 0, sizeof r);
    memset(sum, 0, sizeof *sum);
    err->code = 0;
    err->msg[0] = 0;
    struct timespec w0, w1;
    clock_gettime(CLOCK_MONOTONIC, &w0);
    rc_model *m = malloc(sizeof *m);
    if (!m)
        return rc_set_error(err, RC_ERR_RUNTIME, "%s: out of memory for the model", p->name);
    int rc = rc_model_build(m, p, rc_scene_path(s), opt ? opt->assets_dir : NULL, err); /* 1 */
    if (rc) {
        free(m);
        return rc;
    }
    r.m = m;
    r.p = p;
    r.sum = sum;
    rc = run_start(&r, opt, err); /* 1 */
    if (!rc)
        rc = run_loop(&r, err); /* 2-9 */
    if (rc)
        goto fail;
    /* 10: the run's figures, then the files */
    sum->sim_time_s = r.d.t;
    sum->steps = r.step;
    sum->min_obstacle_clearance_m = r.min_clear;
    sum->obstacle_contact = r.obstacle_contact;
    if (sum->n_hops == 0) {
        rc = rc_set_error(err, RC_ERR_RUNTIME,
                          "%s: the vehicle never came to rest before sim.t_end_s = %g s, so no "
                          "hop started; expected a larger sim.t_end_s or a stable initial attitude",
                          p->name, p->t_end_s);
        goto fail;
    }
    clock_gettime(CLOCK_MONOTONIC, &w1);
    sum->wall_time_s = (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec);
    rc = rc_outputs_commit(&r.o, s, sum, err);
    if (rc)
        goto fail;
    rc_data_free(&r.d);
    free(m);
    return RC_OK;
fail:
    /* a failed run leaves nothing that looks complete: its temporaries go,
     * and the folder has no summary.json (withdrawn in rc_outputs_open) */
    rc_outputs_abort(&r.o);
    rc_data_free(&r.d);
    free(m);
    return rc ? rc : RC_ERR_RUNTIME;
}
