/*
 * sleep.c - when a body that has landed may be put to sleep (docs/model.md,
 * "Body sleep"): the integration of the last of the rocking is skipped and
 * the state held until the hop would end (rest.c).
 *
 * The hop ends once the kinetic energy has stayed below sim.rest_kinetic_J
 * for sim.rest_window_s. The body sleeps at the start of that window, once
 * it has been quiet for sim.rest_time_s and, as island sleeping in Bullet,
 * PhysX or MuJoCo checks, nothing is about to move it: the rotor is still,
 * every loaded contact sticks, the contact forces carry the weight, and the
 * kinetic energy extrapolated over sim.rest_time_s with the present linear
 * and angular accelerations stays below the threshold too (a rocking body
 * at a turning point has no speed but a large angular acceleration).
 */
#include <math.h>

#include "model.h"

int rc_body_can_sleep(const rc_model *m, const rc_data *d, double quiet_s)
{
    const rc_params *p = m->p;
    if (!(quiet_s >= p->rest_time_s - 1e-12))
        return 0;
    if (d->powered || d->omega_rpm != 0 || d->f.n_loaded == 0 || d->f.n_slip > 0)
        return 0;
    /* the contacts carry the weight (z down: weight +z, contact force -z) */
    double W = d->mass.m * p->gravity;
    const double *Fc = d->f.Fc_inertial;
    double r[3] = {Fc[0], Fc[1], Fc[2] + W};
    if (!(sqrt(rc_dot(r, r)) <= 0.01 * W))
        return 0;
    /* and keep it still: the energy in rest_time_s at the present
     * accelerations (d->k1: the derivative at this state) */
    double tau = p->rest_time_s, v[3], w[3], Iw[3];
    for (int k = 0; k < 3; k++) {
        v[k] = d->x[RC_X_VEL + k] + tau * d->k1[RC_X_VEL + k];
        w[k] = d->x[RC_X_RATE + k] + tau * d->k1[RC_X_RATE + k];
    }
    rc_mv(d->mass.I, w, Iw);
    double ke = 0.5 * d->mass.m * rc_dot(v, v) + 0.5 * rc_dot(w, Iw);
    return ke < p->rest_kinetic_J;
}
