/*
 * integrate.c - one grid step of the integration (docs/spec.md 9.1, 9.2) and
 * the divergence check after it (9.5).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "run.h"

/* The first entry of the grid step and the state there (the touchdown figures). */
static void note_entry(rc_data *d, double t)
{
    if (isnan(d->entry_t)) {
        d->entry_t = t;
        memcpy(d->entry_x, d->x, sizeof d->entry_x);
    }
}

/* Advances the state by h from t0.  Contact makes the right-hand side
 * non-smooth in one place only: a vertex entering a face, where its damper
 * force jumps from zero to c u_n (stick, slip and separation switches are
 * continuous in the forces, docs/model.md).  A step across an entry is cut
 * at the crossing time, found on a cubic Hermite of the vertex's gap: the
 * state there comes from the step's own stages (RK4's third-order dense
 * output, no new evaluations), the contact is added, and the rest of the
 * step is taken from it; so the error of an entry is O(h^4), as for RK4's
 * global error, instead of the O(h) of stepping across it. */
static void advance(const rc_model *m, rc_data *d, double t0, double h, int k1_ready)
{
    double t = t0, t1 = t0 + h, tiny = 1e-9 * h;
    double *save = d->xsave;
    for (int split = 0;; split++) {
        int n = RC_NX_BODY + RC_NX_CONTACT * d->nc, face, iv;
        double hs = t1 - t;
        memcpy(save, d->x, (size_t)n * sizeof(double));
        d->t = t;
        rc_step(m, d, hs, k1_ready);
        d->clear = 0;
        if (split >= RC_MAX_ENTRIES)
            break;
        double s = rc_contact_entry(m, d, save, hs, &face, &iv);
        d->clear = s == INFINITY;
        if (s == INFINITY)
            break;
        if (!(s * hs < hs - tiny)) { /* at the very end: the next detection adds it */
            note_entry(d, t1);
            break;
        }
        if (s * hs > tiny) {
            rc_step_dense(d, n, save, hs, s); /* the state at the crossing, from the stages */
            t += s * hs;
        } else
            memcpy(d->x, save, (size_t)n * sizeof(double));
        note_entry(d, t);
        rc_contact_detect(m, d);
        rc_contact_enter(m, d, face, iv); /* if the detection left it just outside */
        k1_ready = 0;
    }
}

void rc_grid_step(const rc_model *m, rc_data *d, long step, int k1_ready)
{
    double dt = m->p->dt_s;
    d->entry_t = NAN;
    double t_ev = rc_rotor_next_event(m, d, d->t);
    if (t_ev < d->t + dt - 1e-12) {
        /* a schedule event inside the step: end a substep exactly there */
        double t0 = d->t;
        d->t_event = t_ev;
        d->event_side = -1;
        advance(m, d, t0, t_ev - t0, k1_ready);
        d->event_side = +1;
        rc_contact_detect(m, d);
        advance(m, d, t_ev, t0 + dt - t_ev, 0);
        d->event_side = 0;
    } else {
        /* an event at the end of the step: its last stage sees the state before */
        if (t_ev <= d->t + dt + 1e-12) {
            d->t_event = t_ev;
            d->event_side = -1;
        }
        advance(m, d, d->t, dt, k1_ready);
        d->event_side = 0;
    }
    d->t = (double)(step + 1) * dt;
    d->blade_angle += d->omega_rpm * (2 * M_PI / 60) * dt;
}

static const char *state_name(int i)
{
    static const char *names[RC_NX_BODY] = {[RC_X_POS] = "x",
                                            "y",
                                            "z",
                                            [RC_X_QUAT] = "q0",
                                            "q1",
                                            "q2",
                                            "q3",
                                            [RC_X_VEL] = "u",
                                            "v",
                                            "w",
                                            [RC_X_RATE] = "p",
                                            "q",
                                            "r",
                                            [RC_X_DISC] = "disc_x",
                                            "disc_y",
                                            "disc_z",
                                            [RC_X_CHARGE] = "charge"};
    if (i < RC_NX_BODY)
        return names[i];
    static const char *cn[RC_NX_CONTACT] = {[RC_C_S1N] = "s1n",
                                            [RC_C_S2N] = "s2n",
                                            [RC_C_S1T] = "s1t_x",
                                            "s1t_y",
                                            "s1t_z",
                                            [RC_C_S2T] = "s2t_x",
                                            "s2t_y",
                                            "s2t_z"};
    return cn[(i - RC_NX_BODY) % RC_NX_CONTACT];
}

/* A state not finite or a deflection beyond lim, in one branch-free pass:
 * it vectorises, so it is built per CPU like the step (model.h, RC_HOT; it
 * only compares, so every clone gives the same answer). */
RC_HOT static int any_bad(const double *x, int n, double lim)
{
    int any = 0;
    for (int i = 0; i < RC_NX_BODY; i++)
        any |= !(fabs(x[i]) <= DBL_MAX);
    for (int i = RC_NX_BODY; i < n; i++)
        any |= !(fabs(x[i]) <= lim);
    return any;
}

int rc_check_state(const rc_model *m, const rc_data *d, const double *xgood, double last_good_t,
                   rc_error *err)
{
    const rc_params *p = m->p;
    int n = RC_NX_BODY + RC_NX_CONTACT * d->nc;
    double lim = m->height;
    int any = any_bad(d->x, n, lim);
    for (int i = 0; any && i < n; i++) { /* names the culprit, contact-major (rc_state_slot) */
        double xi = d->x[rc_state_slot(i, d->nc)];
        int bad = !isfinite(xi);
        if (!bad && i >= RC_NX_BODY && fabs(xi) > lim)
            bad = 2;
        if (bad) {
            char st[600];
            snprintf(st, sizeof st,
                     "pos (%.6g, %.6g, %.6g) m, vel (%.6g, %.6g, %.6g) m/s, "
                     "rates (%.6g, %.6g, %.6g) rad/s",
                     xgood[RC_X_POS], xgood[RC_X_POS + 1], xgood[RC_X_POS + 2], xgood[RC_X_VEL],
                     xgood[RC_X_VEL + 1], xgood[RC_X_VEL + 2], xgood[RC_X_RATE],
                     xgood[RC_X_RATE + 1], xgood[RC_X_RATE + 2]);
            char which[64];
            if (i < RC_NX_BODY)
                snprintf(which, sizeof which, "%s", state_name(i));
            else
                snprintf(which, sizeof which, "%s of contact %d", state_name(i),
                         (i - RC_NX_BODY) / RC_NX_CONTACT);
            return rc_set_error(err, RC_ERR_DIVERGED,
                                "%s: simulation diverged at t = %.6f s: state %s is %s (%.6g); "
                                "last good state at t = %.6f s: %s; try a smaller sim.dt_s",
                                p->name, d->t, which,
                                bad == 2 ? "a deflection beyond the hull's size" : "not finite", xi,
                                last_good_t, st);
        }
    }
    return RC_OK;
}
