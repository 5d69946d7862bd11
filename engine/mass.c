/*
 * mass.c - composite mass properties (docs/spec.md 7).
 *
 * Vehicle = base (no IM, no battery) + battery + internal mass, combined by
 * the parallel-axis theorem about F.  A scene may give the composite values
 * of one configuration directly (systems 1 and 2); the base is then that
 * composite minus the battery and IM it includes, so changing the battery or
 * the IM recomputes the composite from the same model.  The IM is a point
 * mass; its motion relative to the body is quasi-static (its relative
 * velocity's contribution to angular momentum is neglected).
 *
 * Inertia values are tensor elements: off-diagonals are -sum(m x z) etc.
 * (Table 2's Ixz = -32 and -92 g cm^2 follow from the forward IM with this
 * sign; see docs/model.md).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

static void pa_add(double J[9], double m, const double r[3], double sign)
{
    /* J += sign * m (|r|^2 E - r r^T) */
    double rr = rc_dot(r, r);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            J[3 * i + j] += sign * m * ((i == j ? rr : 0) - r[i] * r[j]);
}

int rc_mat3_inverse(const double A[9], double o[9])
{
    double c0 = A[4] * A[8] - A[5] * A[7];
    double c1 = A[5] * A[6] - A[3] * A[8];
    double c2 = A[3] * A[7] - A[4] * A[6];
    double det = A[0] * c0 + A[1] * c1 + A[2] * c2;
    if (!(fabs(det) > 0) || !isfinite(det))
        return -1;
    double id = 1.0 / det;
    o[0] = c0 * id;
    o[1] = (A[2] * A[7] - A[1] * A[8]) * id;
    o[2] = (A[1] * A[5] - A[2] * A[4]) * id;
    o[3] = c1 * id;
    o[4] = (A[0] * A[8] - A[2] * A[6]) * id;
    o[5] = (A[2] * A[3] - A[0] * A[5]) * id;
    o[6] = c2 * id;
    o[7] = (A[1] * A[6] - A[0] * A[7]) * id;
    o[8] = (A[0] * A[4] - A[1] * A[3]) * id;
    return 0;
}

/* Battery mass from the published table (docs/data.md A5), linear between. */
static int battery_mass_for(double mAh, double *g)
{
    static const double cap[] = {250, 300, 480}, mass[] = {13.7, 19.8, 24.6};
    for (int i = 0; i < 3; i++)
        if (fabs(mAh - cap[i]) < 1e-9) {
            *g = mass[i];
            return 0;
        }
    if (mAh > cap[0] && mAh < cap[2]) {
        int i = mAh < cap[1] ? 0 : 1;
        *g = mass[i] + (mass[i + 1] - mass[i]) * (mAh - cap[i]) / (cap[i + 1] - cap[i]);
        return 0;
    }
    return -1;
}

void rc_im_position(const rc_model *m, double offset_m, double az, double pitch, double r[3]);
void rc_im_position(const rc_model *m, double offset_m, double az, double pitch, double r[3])
{
    r[0] = m->pivot_F[0] + offset_m * cos(pitch) * cos(az);
    r[1] = m->pivot_F[1] + offset_m * cos(pitch) * sin(az);
    r[2] = m->pivot_F[2] - offset_m * sin(pitch);
}

static void inertia_from(const rc_params *p, double I[9], int base)
{
    memset(I, 0, 9 * sizeof(double));
    const double k = 1e-7; /* g cm^2 -> kg m^2 */
    if (base) {
        I[0] = p->base_ixx * k;
        I[4] = p->base_iyy * k;
        I[8] = p->base_izz * k;
        I[2] = I[6] = p->base_ixz * k;
    } else {
        I[0] = p->ixx * k;
        I[4] = p->iyy * k;
        I[8] = p->izz * k;
        I[1] = I[3] = (isnan(p->ixy) ? 0 : p->ixy) * k;
        I[2] = I[6] = (isnan(p->ixz) ? 0 : p->ixz) * k;
        I[5] = I[7] = (isnan(p->iyz) ? 0 : p->iyz) * k;
    }
}

/* Part of the model build (rc_model_setup, once per run): the scene's g, cm
 * and g cm^2 become kg, m and kg m^2 here; rc_mass_compose, which the step
 * calls while the IM moves, takes SI values only. */
void rc_mass_setup(rc_model *m, const rc_params *p, rc_error *err)
{
    double bat_g;
    if (!isnan(p->battery_mass_g))
        bat_g = p->battery_mass_g;
    else if (battery_mass_for(p->battery_mAh, &bat_g)) {
        snprintf(err->msg, sizeof err->msg,
                 "vehicle.battery_mAh: %g mAh has no published mass; expected 250..480 mAh or "
                 "vehicle.battery_mass_g",
                 p->battery_mAh);
        err->code = RC_ERR_INPUT;
        return;
    }
    double s = p->mass_scale;
    m->batt_m = bat_g * 1e-3;
    m->batt_F[0] = p->battery_sl_cm * 0.01;
    m->batt_F[1] = 0;
    m->batt_F[2] = p->battery_wl_cm * 0.01;
    memset(m->batt_I, 0, sizeof m->batt_I);
    m->batt_I[0] = m->batt_m * p->battery_kxx_cm2 * 1e-4;
    m->batt_I[4] = m->batt_m * p->battery_kyy_cm2 * 1e-4;
    m->batt_I[8] = m->batt_m * p->battery_kzz_cm2 * 1e-4;

    if (isnan(p->mass_g)) {
        m->base_m = p->base_mass_g * 1e-3;
        m->base_cg_F[0] = p->base_cg_sl_cm * 0.01;
        m->base_cg_F[1] = 0;
        m->base_cg_F[2] = p->base_cg_wl_cm * 0.01;
        inertia_from(p, m->base_I, 1);
    } else {
        /* base = composite - reference battery - reference IM, all about F */
        double ref_bat_g;
        if (battery_mass_for(p->ref_battery_mAh, &ref_bat_g))
            ref_bat_g = bat_g;
        if (!isnan(p->battery_mass_g))
            ref_bat_g = p->battery_mass_g;
        double M = p->mass_g * 1e-3;
        double c[3] = {p->cg_sl_cm * 0.01, (isnan(p->cg_bl_cm) ? 0 : p->cg_bl_cm) * 0.01,
                       p->cg_wl_cm * 0.01};
        double Icg[9], J[9];
        inertia_from(p, Icg, 0);
        memcpy(J, Icg, sizeof J);
        pa_add(J, M, c, 1);
        double rb = ref_bat_g * 1e-3;
        double Jb[9] = {0};
        Jb[0] = rb * p->battery_kxx_cm2 * 1e-4;
        Jb[4] = rb * p->battery_kyy_cm2 * 1e-4;
        Jb[8] = rb * p->battery_kzz_cm2 * 1e-4;
        for (int i = 0; i < 9; i++)
            J[i] -= Jb[i];
        pa_add(J, rb, m->batt_F, -1);
        double mi = p->ref_im_mass_g * 1e-3, ri[3];
        rc_im_position(m, p->ref_im_offset_cm * 0.01, p->ref_im_azimuth_deg * M_PI / 180,
                       p->ref_im_pitch_deg * M_PI / 180, ri);
        pa_add(J, mi, ri, -1);
        double mb = M - rb - mi;
        if (!(mb > 0)) {
            snprintf(err->msg, sizeof err->msg,
                     "vehicle.mass_g: %g g leaves no base vehicle after the %g g battery and %g g "
                     "IM; expected more",
                     p->mass_g, ref_bat_g, p->ref_im_mass_g);
            err->code = RC_ERR_INPUT;
            return;
        }
        for (int i = 0; i < 3; i++)
            m->base_cg_F[i] = (M * c[i] - rb * m->batt_F[i] - mi * ri[i]) / mb;
        pa_add(J, mb, m->base_cg_F, -1);
        memcpy(m->base_I, J, sizeof J);
        m->base_m = mb;
    }
    /* mass scaling (C3): every mass and inertia, CG fixed */
    m->base_m *= s;
    m->batt_m *= s;
    for (int i = 0; i < 9; i++) {
        m->base_I[i] *= s;
        m->batt_I[i] *= s;
    }
}

void rc_mass_compose(const rc_model *m, double im_kg, double offset_m, double az, double pitch,
                     rc_mass *o)
{
    double r_im[3];
    rc_im_position(m, offset_m, az, pitch, r_im);
    double M = m->base_m + m->batt_m + im_kg;
    double c[3];
    for (int i = 0; i < 3; i++)
        c[i] = (m->base_m * m->base_cg_F[i] + m->batt_m * m->batt_F[i] + im_kg * r_im[i]) / M;
    double I[9];
    for (int i = 0; i < 9; i++)
        I[i] = m->base_I[i] + m->batt_I[i];
    double d[3];
    for (int i = 0; i < 3; i++)
        d[i] = m->base_cg_F[i] - c[i];
    pa_add(I, m->base_m, d, 1);
    for (int i = 0; i < 3; i++)
        d[i] = m->batt_F[i] - c[i];
    pa_add(I, m->batt_m, d, 1);
    for (int i = 0; i < 3; i++)
        d[i] = r_im[i] - c[i];
    pa_add(I, im_kg, d, 1);
    o->m = M;
    memcpy(o->cg_F, c, sizeof c);
    memcpy(o->I, I, sizeof I);
    memcpy(o->im_F, r_im, sizeof r_im);
    rc_mat3_inverse(I, o->Iinv);
}
