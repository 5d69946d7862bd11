/*
 * dynamics.c - the equations of motion (docs/spec.md 3-5) and the RK4 step.
 *
 * State (RC_NX_BODY): inertial CG position, body-to-inertial quaternion
 * (w, x, y, z), body velocity, body rates, the rotor disc's inertial axis
 * K_R (rotor lag), charge drawn (mAh); then RC_NX_CONTACT per contact.
 */
#include <math.h>
#include <string.h>

#include "model.h"

void rc_quat_normalize(double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; i++)
        q[i] /= n;
}

/* Rotor tilt (phi_R, theta_R) of disc axis k (body axes): K_R = (s0 c6, -s6, c0 c6). */
static void disc_tilt(const double kb[3], double tilt[2])
{
    double s = -kb[1];
    if (s > 1)
        s = 1;
    if (s < -1)
        s = -1;
    tilt[0] = asin(s);
    tilt[1] = atan2(kb[0], kb[2]);
}

RC_HOT void rc_derivative(const rc_model *m, rc_data *d, double t, const double *x, double *dx,
                          unsigned want)
{
    rc_contact *out = want & RC_WANT_CONTACTS ? d->contact : NULL;
    const rc_params *p = m->p;
    const rc_mass *ms = &d->mass;
    double q[4] = {x[3], x[4], x[5], x[6]};
    rc_quat_normalize(q);
    double T[9];
    rc_quat_to_dcm(q, T);
    const double *v = x + 7, *w = x + 10;
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
    rc_forces *f = &d->f;

    /* weight */
    double mg = ms->m * p->gravity;
    F[0] += mg * T[6];
    F[1] += mg * T[7];
    F[2] += mg * T[8];

    /* rotor: thrust along -K_R of the lagged disc, moment about the CG */
    rc_rotor_schedule(m, d, t);
    double r_hub[3] = {m->hub_F[0] - ms->cg_F[0], m->hub_F[1] - ms->cg_F[1],
                       m->hub_F[2] - ms->cg_F[2]};
    double hub_i[3];
    rc_mv(T, r_hub, hub_i);
    double h = -(x[2] + hub_i[2]);
    double thrust = 0, power = 0, current = 0, ge = 1;
    if (d->omega_rpm != 0 || want) /* the curves' exp and pow calls, only when they count */
        rc_rotor_curves(m, d->omega_rpm, h, &thrust, &power, &current, &ge);
    if (!d->powered) {
        power = 0;
        current = 0;
    }
    double disc[3] = {x[13], x[14], x[15]};
    double dn = sqrt(rc_dot(disc, disc));
    for (int k = 0; k < 3; k++)
        disc[k] /= dn;
    double kshaft[3] = {T[2], T[5], T[8]};
    if (p->lag_tau_s > 0) {
        /* the disc axis relaxes toward the shaft on the unit sphere; for small
         * angles this is the papers' pair of first-order filters */
        double c = rc_dot(kshaft, disc);
        for (int k = 0; k < 3; k++)
            dx[13 + k] = (kshaft[k] - c * disc[k]) / p->lag_tau_s;
    } else {
        memcpy(disc, kshaft, sizeof disc);
        dx[13] = dx[14] = dx[15] = 0;
    }
    double kb[3];
    rc_mtv(T, disc, kb);
    double Fr[3] = {-thrust * kb[0], -thrust * kb[1], -thrust * kb[2]}, Mr[3];
    rc_cross(r_hub, Fr, Mr);
    for (int k = 0; k < 3; k++) {
        F[k] += Fr[k];
        M[k] += Mr[k];
    }
    f->thrust = thrust;
    f->power = power;
    f->current = current;
    f->ge = ge;
    if (want)
        disc_tilt(kb, f->rotor_tilt); /* an output only */

    /* body aerodynamics: drag at the CP with wind, damping moments */
    /* powered-state drag and CP: while the motor is on, or (aero.state_source:
     * rotor) while the rotor turns, through its spin-down (docs/model.md) */
    int aero_on = p->aero_state_source[0] == 'r' ? d->omega_rpm > 0 : d->powered;
    double cp_wl = aero_on ? m->cp_powered_wl : m->cp_unpowered_wl;
    double cd = aero_on ? p->cd_powered : p->cd_unpowered;
    double r_cp[3] = {-ms->cg_F[0], -ms->cg_F[1], cp_wl - ms->cg_F[2]};
    double wr[3], wind_b[3], V[3];
    rc_cross(w, r_cp, wr);
    rc_mtv(T, m->wind, wind_b);
    for (int k = 0; k < 3; k++)
        V[k] = v[k] + wr[k] - wind_b[k];
    double Vm = sqrt(rc_dot(V, V));
    double qS = 0.5 * p->rho * m->S;
    double Fa[3] = {-qS * cd * Vm * V[0], -qS * cd * Vm * V[1], -qS * cd * Vm * V[2]}, Ma[3];
    rc_cross(r_cp, Fa, Ma);
    double damp = 0.25 * p->rho * Vm * m->S * m->D * m->D;
    Ma[0] += damp * p->clp * w[0];
    Ma[1] += damp * p->cmq * w[1];
    Ma[2] += damp * p->cnr * w[2];
    for (int k = 0; k < 3; k++) {
        F[k] += Fa[k];
        M[k] += Ma[k];
    }

    /* contact */
    rc_contact_forces(m, d, x, dx, T, ms->cg_F, F, M, f, out);

    /* kinematics and dynamics */
    double vi[3];
    rc_mv(T, v, vi);
    dx[0] = vi[0];
    dx[1] = vi[1];
    dx[2] = vi[2];
    dx[3] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
    dx[4] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    dx[5] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    dx[6] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
    double wv[3];
    rc_cross(w, v, wv);
    for (int k = 0; k < 3; k++)
        dx[7 + k] = F[k] / ms->m - wv[k];
    double Iw[3], wIw[3], rhs[3];
    rc_mv(ms->I, w, Iw);
    rc_cross(w, Iw, wIw);
    for (int k = 0; k < 3; k++)
        rhs[k] = M[k] - wIw[k];
    rc_mv(ms->Iinv, rhs, dx + 10); /* full tensor: never divide by the diagonal */
    dx[16] = current / 3.6;        /* A -> mAh/s */
    memcpy(f->F, F, sizeof F);
    memcpy(f->M, M, sizeof M);
}

RC_HOT void rc_step(const rc_model *m, rc_data *d, double dt, int k1_ready)
{
    int n = RC_NX_BODY + RC_NX_CONTACT * d->nc;
    double *x = d->x, *xt = d->xt;
    double t = d->t;
    if (!k1_ready)
        rc_derivative(m, d, t, x, d->k1, 0);
    for (int i = 0; i < n; i++)
        xt[i] = x[i] + 0.5 * dt * d->k1[i];
    rc_derivative(m, d, t + 0.5 * dt, xt, d->k2, 0);
    for (int i = 0; i < n; i++)
        xt[i] = x[i] + 0.5 * dt * d->k2[i];
    rc_derivative(m, d, t + 0.5 * dt, xt, d->k3, 0);
    for (int i = 0; i < n; i++)
        xt[i] = x[i] + dt * d->k3[i];
    rc_derivative(m, d, t + dt, xt, d->k4, 0);
    for (int i = 0; i < n; i++)
        x[i] += dt / 6.0 * (d->k1[i] + 2 * d->k2[i] + 2 * d->k3[i] + d->k4[i]);
    rc_quat_normalize(x + 3);
    double dn = sqrt(x[13] * x[13] + x[14] * x[14] + x[15] * x[15]);
    for (int k = 13; k < 16; k++)
        x[k] /= dn;
}

RC_HOT void rc_step_dense(rc_data *d, int n, const double *x0, double dt, double th)
{
    /* Hairer, Norsett and Wanner, Solving ODEs I, II.6: the continuous
     * extension of the classical RK4, of order 3 */
    double th2 = th * th, th3 = th2 * th;
    double b1 = th - 1.5 * th2 + 2.0 / 3.0 * th3, b23 = th2 - 2.0 / 3.0 * th3,
           b4 = -0.5 * th2 + 2.0 / 3.0 * th3;
    double *x = d->x;
    for (int i = 0; i < n; i++)
        x[i] = x0[i] + dt * (b1 * d->k1[i] + b23 * (d->k2[i] + d->k3[i]) + b4 * d->k4[i]);
    rc_quat_normalize(x + 3);
    double dn = sqrt(x[13] * x[13] + x[14] * x[14] + x[15] * x[15]);
    for (int k = 13; k < 16; k++)
        x[k] /= dn;
}
