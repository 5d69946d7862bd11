/*
 * rest.c - rest detection and sleep (docs/spec.md 8.1, 8.2; docs/model.md
 * "Settle, rest and hops"): whether the vehicle is at rest, whether the
 * hop's rocking has died down, and the held state of a sleeping body (the
 * tests of sleep.c decide whether it may sleep).
 */
#include <math.h>

#include "run.h"

#define DEG (180.0 / M_PI)

/* Asleep: the state is held while the step count goes on to `until`; the
 * samples the wait covers are written (history rows, snapshot frames). */
void rc_hold(rc_loop *r, long until)
{
    const rc_model *m = r->m;
    rc_data *d = &r->d;
    double dt = m->p->dt_s;
    rc_evaluate(m, d, rc_outputs_want(&r->o) ? RC_WANT_ALL : 0);
    rc_outputs_hold_begin(&r->o, d);
    while (r->step < until) {
        ++r->step;
        d->t = (double)r->step * dt;
        rc_outputs_hold_step(&r->o, m, d, r->step);
    }
}

rc_rest rc_rest_update(rc_loop *r)
{
    const rc_model *m = r->m;
    const rc_params *p = r->p;
    rc_data *d = &r->d;
    double dt = p->dt_s;
    rc_rest s;
    double T[9], vi[3];
    rc_quat_to_dcm(d->x + RC_X_QUAT, T);
    rc_mv(T, d->x + RC_X_VEL, vi);
    double speed = sqrt(rc_dot(vi, vi));
    double rate = sqrt(rc_dot(d->x + RC_X_RATE, d->x + RC_X_RATE)) * DEG;
    s.still = speed < p->rest_speed_mps && rate < p->rest_rate_dps && d->omega_rpm == 0 &&
              !d->powered && d->f.n_loaded > 0;
    if (s.still) {
        if (r->rest_since < 0)
            r->rest_since = d->t;
    } else
        r->rest_since = -1;
    s.at_rest = r->rest_since >= 0 && d->t - r->rest_since >= p->rest_time_s - 1e-12;
    /* A hop ends when the rocking has died down: the kinetic energy stayed
     * below sim.rest_kinetic_J for sim.rest_window_s (longer than a rocking
     * period, so it bounds the energy left in the rocking). */
    double Iw[3];
    rc_mv(d->mass.I, d->x + RC_X_RATE, Iw);
    double ke = 0.5 * d->mass.m * speed * speed + 0.5 * rc_dot(d->x + RC_X_RATE, Iw);
    if (ke >= p->rest_kinetic_J || d->omega_rpm > 0 || d->f.n_loaded == 0)
        r->last_lively = d->t;
    s.hop_over = d->t - r->last_lively >= p->rest_window_s - 1e-12;
    if (r->phase == RC_PHASE_HOP && p->sleep_at_rest && !s.hop_over && !s.at_rest &&
        d->t > d->t_on + 0.05 && rc_body_can_sleep(m, d, d->t - r->last_lively)) {
        /* the body sleeps (sleep.c): held until the hop would end */
        double t_wake = r->last_lively + p->rest_window_s;
        if (s.still)
            t_wake = fmin(t_wake, r->rest_since + p->rest_time_s);
        long wake = (long)ceil(fmin(t_wake, p->t_end_s) / dt - 1e-9);
        rc_hold(r, wake);
        s.at_rest = s.still && d->t - r->rest_since >= p->rest_time_s - 1e-12;
        s.hop_over = d->t - r->last_lively >= p->rest_window_s - 1e-12;
    }
    return s;
}
