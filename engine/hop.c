/*
 * hop.c - the figures of merit of one hop (docs/spec.md 8.3, 8.4, docs/model.md "Settle,
 * rest and hops"): lift-off and touchdown, the class of the hop, and the
 * extremes of each quantity over the window its name says.
 *
 * Lift-off: every contact unloaded (no loaded contact: separated contacts
 * carry no force) for at least sim.liftoff_min_s, or while the CG is
 * sim.liftoff_height_cm above its launch height; the lift-off time is the
 * start of that airborne interval.  Shorter unloadings (the contact patch
 * chattering as the thrust builds up) are not a flight.  Touchdown: the first
 * loaded contact after lift-off, at the located entry.  Class: no lift-off and
 * the CG moved less than sim.skid_distance_cm launch to rest: no_liftoff;
 * no lift-off but it moved: skid; lift-off: hop, or tumble when the body axis
 * is beyond 90 deg from the vertical at touchdown or at any time while the
 * rotor turns (a vehicle that lands upright and rolls over unpowered, as
 * system 2 does, still hopped; one that flips under power did not).
 *
 * Windows: "flight" is lift-off to touchdown (the airborne states and the
 * touchdown instant); "powered" is power-on to power-off (the first state
 * after power-off ends the step that contains it); pitch extremes are over
 * power-on to touchdown.
 */
#include <math.h>
#include <string.h>

#include "run.h"

#define DEG (180.0 / M_PI)

const char *rc_hop_class_name(int c)
{
    switch (c) {
    case RC_CLASS_NO_LIFTOFF:
        return "no_liftoff";
    case RC_CLASS_SKID:
        return "skid";
    case RC_CLASS_HOP:
        return "hop";
    case RC_CLASS_TUMBLE:
        return "tumble";
    }
    return "unknown";
}

/* Angle of the body axis from the vertical and the azimuth (from +x toward
 * +y) toward which the top of the vehicle leans (-K_B, T: body to inertial). */
static double tilt_deg_of(const double T[9])
{
    double c = T[8];
    if (c > 1)
        c = 1;
    if (c < -1)
        c = -1;
    return acos(c) * DEG;
}

static void tilt_of(const double T[9], double *tilt_deg, double *azimuth_deg)
{
    *tilt_deg = tilt_deg_of(T);
    double ax = -T[2], ay = -T[5];
    *azimuth_deg = ax * ax + ay * ay > 0 ? atan2(ay, ax) * DEG : 0;
}

void rc_hop_begin(rc_hop_summary *h, rc_hop_track *k, const rc_data *d)
{
    const double *x = d->x;
    const double *q = x + RC_X_QUAT;
    double phi, th, psi, T[9];
    rc_quat_to_euler321(q, &phi, &th, &psi);
    rc_quat_to_dcm(q, T);
    memset(h, 0, sizeof *h);
    memset(k, 0, sizeof *k);
    k->air_start = NAN;
    k->min_cos_spin = 1;
    h->t_on_s = d->t_on;
    h->launch_pitch_deg = th * DEG;
    tilt_of(T, &h->launch_tilt_deg, &h->launch_tilt_azimuth_deg);
    h->launch_x_m = x[RC_X_POS];
    h->launch_y_m = x[RC_X_POS + 1];
    h->launch_alt_m = -x[RC_X_POS + 2];
    h->min_pitch_deg = h->max_pitch_deg = th * DEG;
    h->min_pitch_powered_deg = h->max_pitch_powered_deg = th * DEG;
    h->min_body_u_powered_mps = INFINITY;
    h->max_body_u_powered_mps = h->max_climb_rate_powered_mps = -INFINITY;
    h->yaw_change_deg = psi * DEG; /* initial yaw; difference taken at the end */
    h->touchdown_x_m = h->touchdown_y_m = h->touchdown_t_s = NAN;
    h->touchdown_speed_mps = h->touchdown_vertical_mps = h->touchdown_horizontal_mps = NAN;
    h->touchdown_body_u_mps = h->touchdown_tilt_deg = NAN;
    h->climb_rate_at_power_off_mps = NAN;
    h->class_ = RC_CLASS_NO_LIFTOFF;
}

/* The flight-window extremes of the current airborne interval start afresh. */
static void flight_reset(rc_hop_track *k)
{
    k->u_min = k->hs_min = INFINITY;
    k->u_max = k->hs_max = k->vh_max = k->climb_max = -INFINITY;
}

/* Adds the state (body velocity v, inertial velocity vi, attitude T). */
static void flight_add(rc_hop_track *k, const double v[3], const double vi[3], const double T[9])
{
    k->u_min = fmin(k->u_min, v[0]);
    k->u_max = fmax(k->u_max, v[0]);
    double hx = T[0], hy = T[3], hn = hypot(hx, hy);
    double hs = hn > 1e-9 ? (vi[0] * hx + vi[1] * hy) / hn : 0;
    k->hs_min = fmin(k->hs_min, hs);
    k->hs_max = fmax(k->hs_max, hs);
    k->vh_max = fmax(k->vh_max, hypot(vi[0], vi[1]));
    k->climb_max = fmax(k->climb_max, -vi[2]);
}

void rc_hop_update(rc_hop_summary *h, rc_hop_track *k, const rc_model *m, const rc_data *d,
                   double bn_prev, double h_step)
{
    const rc_params *p = m->p;
    const double *x = d->x;
    const double *q = x + RC_X_QUAT;
    double T[9], vi[3];
    rc_quat_to_dcm(q, T);
    double th = rc_dcm_pitch321(T); /* roll and yaw are not needed per step */
    rc_mv(T, x + RC_X_VEL, vi);
    double alt = -x[RC_X_POS + 2] - h->launch_alt_m;
    if (alt > h->max_altitude_m) {
        h->max_altitude_m = alt;
        h->t_max_altitude_s = d->t;
    }
    if (d->f.thrust > h->peak_thrust_N) {
        h->peak_thrust_N = d->f.thrust;
        h->t_peak_thrust_s = d->t;
    }
    if (d->f.power > h->peak_power_W)
        h->peak_power_W = d->f.power;
    double pd = th * DEG;
    if (!k->touched) {
        h->min_pitch_deg = fmin(h->min_pitch_deg, pd);
        h->max_pitch_deg = fmax(h->max_pitch_deg, pd);
    }
    if (d->powered || k->was_powered) {
        /* powered, or the step in which the power went off */
        if (d->powered) {
            h->min_pitch_powered_deg = fmin(h->min_pitch_powered_deg, pd);
            h->max_pitch_powered_deg = fmax(h->max_pitch_powered_deg, pd);
        }
        h->min_body_u_powered_mps = fmin(h->min_body_u_powered_mps, x[RC_X_VEL]);
        h->max_body_u_powered_mps = fmax(h->max_body_u_powered_mps, x[RC_X_VEL]);
        h->max_climb_rate_powered_mps = fmax(h->max_climb_rate_powered_mps, -vi[2]);
    }
    if (!d->powered && isnan(h->climb_rate_at_power_off_mps) && d->t > d->t_on)
        h->climb_rate_at_power_off_mps = -vi[2];
    k->was_powered = d->powered;
    if (d->omega_rpm > 0 && T[8] < k->min_cos_spin)
        k->min_cos_spin = T[8];
    if (k->touched) {
        h->max_landing_tilt_deg = fmax(h->max_landing_tilt_deg, tilt_deg_of(T));
        return;
    }
    int airborne = d->f.n_loaded == 0;
    if (airborne) {
        if (isnan(k->air_start)) {
            /* the last contact unloaded inside the step: where the largest b_n,
             * positive at its start and not at its end, crosses zero (linear) */
            double bn = d->f.bn_max, f = 1;
            if (bn_prev > 0 && isfinite(bn) && bn <= 0)
                f = bn_prev / (bn_prev - bn);
            k->air_start = d->t - (1 - f) * h_step;
            flight_reset(k);
        }
        flight_add(k, x + RC_X_VEL, vi, T);
        if (!k->lifted &&
            (d->t - k->air_start >= p->liftoff_min_s - 1e-12 || alt >= m->liftoff_height)) {
            k->lifted = 1;
            h->t_liftoff_s = k->air_start;
        }
        return;
    }
    if (isnan(k->air_start))
        return;
    if (!k->lifted) { /* a short unloading, not a flight */
        k->air_start = NAN;
        return;
    }
    /* touchdown: at the located first entry of the step (the instant of
     * contact), not the step's end, by which the impact has begun */
    const double *xe = x;
    double te = d->t;
    if (!isnan(d->entry_t)) {
        xe = d->entry_x;
        te = d->entry_t;
        rc_quat_to_dcm(xe + RC_X_QUAT, T);
        rc_mv(T, xe + RC_X_VEL, vi);
    }
    flight_add(k, xe + RC_X_VEL, vi, T);
    k->touched = 1;
    h->touchdown_t_s = te;
    h->touchdown_x_m = xe[RC_X_POS];
    h->touchdown_y_m = xe[RC_X_POS + 1];
    h->touchdown_speed_mps = sqrt(rc_dot(vi, vi));
    h->touchdown_vertical_mps = vi[2];
    h->touchdown_horizontal_mps = hypot(vi[0], vi[1]);
    h->touchdown_body_u_mps = xe[RC_X_VEL];
    h->flight_time_s = te - k->air_start;
    double az;
    tilt_of(T, &h->touchdown_tilt_deg, &az);
    h->max_landing_tilt_deg = h->touchdown_tilt_deg;
}

static double finite_or(double v, double alt)
{
    return isfinite(v) ? v : alt;
}

void rc_hop_end(rc_hop_summary *h, const rc_hop_track *k, const rc_model *m, const rc_data *d,
                double charge0, int rested)
{
    const rc_params *p = m->p;
    const double *x = d->x;
    const double *q = x + RC_X_QUAT;
    double T[9], phi, th, psi;
    rc_quat_to_dcm(q, T);
    rc_quat_to_euler321(q, &phi, &th, &psi);
    h->t_rest_s = d->t;
    h->range_m = x[RC_X_POS] - h->launch_x_m;
    h->cross_range_m = x[RC_X_POS + 1] - h->launch_y_m;
    h->distance_m = hypot(h->range_m, h->cross_range_m);
    h->charge_mAh = x[RC_X_CHARGE] - charge0;
    h->hops_per_battery = h->charge_mAh > 0 ? p->battery_mAh / h->charge_mAh : 0;
    h->total_range_m = h->hops_per_battery * h->distance_m;
    h->yaw_change_deg = remainder(psi * DEG - h->yaw_change_deg, 360.0);
    h->max_tilt_spinning_deg = acos(fmax(-1, fmin(1, k->min_cos_spin))) * DEG;
    h->landed_upright = T[8] > cos(30 / DEG);
    h->rested = rested;
    if (k->lifted) {
        /* the flight window: lift-off to touchdown (or to the end of the run) */
        h->min_body_u_mps = k->u_min;
        h->max_body_u_mps = k->u_max;
        h->min_heading_speed_mps = k->hs_min;
        h->max_heading_speed_mps = k->hs_max;
        h->max_horizontal_speed_mps = k->vh_max;
        h->max_climb_rate_mps = k->climb_max;
        h->class_ = (k->touched && h->touchdown_tilt_deg > 90) || h->max_tilt_spinning_deg > 90
                        ? RC_CLASS_TUMBLE
                        : RC_CLASS_HOP;
    } else {
        h->t_liftoff_s = NAN;
        h->class_ = h->distance_m > m->skid_distance ? RC_CLASS_SKID : RC_CLASS_NO_LIFTOFF;
    }
    h->min_body_u_mps = finite_or(h->min_body_u_mps, 0);
    h->max_body_u_mps = finite_or(h->max_body_u_mps, 0);
    h->min_heading_speed_mps = finite_or(h->min_heading_speed_mps, 0);
    h->max_heading_speed_mps = finite_or(h->max_heading_speed_mps, 0);
    h->max_horizontal_speed_mps = finite_or(h->max_horizontal_speed_mps, 0);
    h->max_climb_rate_mps = finite_or(h->max_climb_rate_mps, 0);
    h->min_body_u_powered_mps = finite_or(h->min_body_u_powered_mps, 0);
    h->max_body_u_powered_mps = finite_or(h->max_body_u_powered_mps, 0);
    h->max_climb_rate_powered_mps = finite_or(h->max_climb_rate_powered_mps, 0);
}

/* ---- the run's obstacle figures (rc_summary) ------------------------------ */
static double obstacle_clearance(const rc_model *m, const rc_data *d)
{
    double best = INFINITY;
    if (m->n_faces <= 1)
        return best;
    const double *q = d->x + RC_X_QUAT;
    double T[9];
    rc_quat_to_dcm(q, T);
    for (int face = 1; face < m->n_faces; face++) {
        double n[3];
        double cdist = rc_face_distance(m, face, d->x + RC_X_POS, n);
        if (cdist > m->hull_radius + best && isfinite(best))
            continue;
        if (cdist - m->hull_radius > 0.5) { /* far: the centre bound is enough */
            best = fmin(best, cdist - m->hull_radius);
            continue;
        }
        for (int iv = 0; iv < m->nv; iv++) {
            double rb[3] = {m->vert_F[iv][0] - d->mass.cg_F[0], m->vert_F[iv][1] - d->mass.cg_F[1],
                            m->vert_F[iv][2] - d->mass.cg_F[2]};
            double ri[3], pt[3];
            rc_mv(T, rb, ri);
            for (int k = 0; k < 3; k++)
                pt[k] = d->x[RC_X_POS + k] + ri[k];
            best = fmin(best, rc_face_distance(m, face, pt, n));
        }
    }
    return best;
}

/* After each grid step: any contact with an obstacle that carried load, and
 * every 10 steps the least clearance of the hull to the obstacles. */
void rc_obstacles_update(rc_loop *r)
{
    const rc_model *m = r->m;
    const rc_data *d = &r->d;
    if (m->n_faces > 1) {
        for (int i = 0; i < d->nc; i++)
            if (d->contact[i].face > 0 && d->contact[i].last != RC_CONTACT_SEPARATING)
                r->obstacle_contact = 1;
        if (r->step % 10 == 0)
            r->min_clear = fmin(r->min_clear, obstacle_clearance(m, d));
    }
}
