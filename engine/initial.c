/*
 * initial.c - the state a run starts from (docs/spec.md 8.1, docs/model.md
 * "Settle, rest and hops"): the vehicle placed at its elastic rest state, or
 * at the attitude the scene gives.
 */
#include <math.h>
#include <string.h>

#include "run.h"

#define DEG (180.0 / M_PI)

/* ---- rest attitude ----------------------------------------------------------
 * Where the vehicle comes to rest on flat ground: the minimum of the
 * potential of gravity plus the series contact springs (frictionless
 * statics, docs/spec.md 6.3 and 8.1) over roll, pitch and sink.  The dynamic settle that
 * follows starts from it; friction in the stuck contact patch would
 * otherwise freeze the settle anywhere in a band of a degree or more. */
static void euler_quat(double phi, double th, double psi, double q[4])
{
    double c0 = cos(phi / 2), s0 = sin(phi / 2), c1 = cos(th / 2), s1 = sin(th / 2),
           c2 = cos(psi / 2), s2 = sin(psi / 2);
    q[0] = c0 * c1 * c2 + s0 * s1 * s2;
    q[1] = s0 * c1 * c2 - c0 * s1 * s2;
    q[2] = c0 * s1 * c2 + s0 * c1 * s2;
    q[3] = c0 * c1 * s2 - s0 * s1 * c2;
}

static double rest_energy(const rc_model *m, const rc_mass *ms, double phi, double th,
                          double *zc_out)
{
    const rc_params *p = m->p;
    double q[4], T[9];
    euler_quat(phi, th, 0, q);
    rc_quat_to_dcm(q, T);
    double k = p->k1n * p->k2n / (p->k1n + p->k2n), W = ms->m * p->gravity;
    double zr[RC_MAX_VERTICES], zmax = -INFINITY;
    for (int i = 0; i < m->nv; i++) {
        double rb[3] = {m->vert_F[i][0] - ms->cg_F[0], m->vert_F[i][1] - ms->cg_F[1],
                        m->vert_F[i][2] - ms->cg_F[2]};
        zr[i] = T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2];
        zmax = fmax(zmax, zr[i]);
    }
    /* CG z (down) where the springs carry the weight. The spring force is
     * convex and piecewise linear in the sink, so Newton's method started
     * where the lowest vertex alone carries W converges from above. */
    double zc = -zmax + W / k;
    for (int it = 0; it < 50; it++) {
        double F = 0, dF = 0;
        for (int i = 0; i < m->nv; i++)
            if (zc + zr[i] > 0) {
                F += k * (zc + zr[i]);
                dF += k;
            }
        double step = (F - W) / dF;
        zc -= step;
        if (step < 1e-13)
            break;
    }
    double U = -W * zc;
    for (int i = 0; i < m->nv; i++) {
        double pen = fmax(0, zc + zr[i]);
        U += 0.5 * k * pen * pen;
    }
    if (zc_out)
        *zc_out = zc;
    return U;
}

static double golden(const rc_model *m, const rc_mass *ms, double a, double b, double other,
                     int which)
{
    const double g = 0.5 * (sqrt(5.0) - 1);
    double c = b - g * (b - a), d = a + g * (b - a);
#define E(v) (which ? rest_energy(m, ms, other, v, NULL) : rest_energy(m, ms, v, other, NULL))
    double fc = E(c), fd = E(d);
    for (int it = 0; it < 32; it++) {
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = E(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = E(d);
        }
    }
#undef E
    return 0.5 * (a + b);
}

static void rest_attitude(const rc_model *m, const rc_mass *ms, double *phi, double *th, double *zc)
{
    const double lim = 30 / DEG;
    *phi = 0;
    *th = 0;
    for (int round = 0; round < 3; round++) {
        *th = golden(m, ms, -lim, lim, *phi, 1);
        *phi = golden(m, ms, -lim, lim, *th, 0);
    }
    rest_energy(m, ms, *phi, *th, zc);
}

void rc_initial_state(const rc_model *m, rc_data *d)
{
    const rc_params *p = m->p;
    double *x = d->x;
    rc_compose_at(m, d, 0);
    double phi0 = p->initial_roll_deg / DEG, th0 = p->initial_pitch_deg / DEG;
    double z_rest = NAN;
    if (isnan(phi0) && isnan(th0)) {
        /* placed at the elastic rest state, springs already carrying the
         * weight (each new contact starts with its penetration): no drop, so
         * the settle and the launch attitude do not depend on dt */
        rest_attitude(m, &d->mass, &phi0, &th0, &z_rest);
    } else if (isnan(phi0) || isnan(th0)) {
        double rp, rt, zr;
        rest_attitude(m, &d->mass, &rp, &rt, &zr);
        if (isnan(phi0))
            phi0 = rp;
        if (isnan(th0))
            th0 = rt;
    }
    euler_quat(phi0, th0, p->initial_yaw_deg / DEG, x + RC_X_QUAT);
    double T[9];
    rc_quat_to_dcm(x + RC_X_QUAT, T);
    double zmax = -INFINITY;
    for (int iv = 0; iv < m->nv; iv++) {
        double rb[3] = {m->vert_F[iv][0] - d->mass.cg_F[0], m->vert_F[iv][1] - d->mass.cg_F[1],
                        m->vert_F[iv][2] - d->mass.cg_F[2]};
        zmax = fmax(zmax, T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2]);
    }
    x[RC_X_POS] = p->initial_x_m;
    x[RC_X_POS + 1] = p->initial_y_m;
    if (!isnan(p->initial_z_m))
        x[RC_X_POS + 2] = p->initial_z_m;
    else if (!isnan(z_rest))
        x[RC_X_POS + 2] = z_rest;
    else
        x[RC_X_POS + 2] = -zmax - m->settle_height;
    x[RC_X_DISC] = T[2];
    x[RC_X_DISC + 1] = T[5];
    x[RC_X_DISC + 2] = T[8];
    double v0[3] = {p->initial_vx_mps, p->initial_vy_mps, p->initial_vz_mps};
    rc_mtv(T, v0, x + RC_X_VEL); /* body axes (u, v, w) of the initial inertial velocity */
}
