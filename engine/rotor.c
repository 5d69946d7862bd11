/*
 * rotor.c - rotor speed schedule, thrust, power and current (docs/spec.md 5).
 *
 * Pulse: power on at t_on; Omega ramps at +ramp to Omega_max and holds; power
 * off; Omega ramps down at -ramp to 0.  rotor.pulse_definition "profile"
 * (default) makes pulse_s the whole profile, so power is cut at
 * t_on + pulse - Omega_max / ramp (docs/data.md "Known tensions": the
 * published altitudes favour it); "powered" makes pulse_s the powered time.
 * A pulse too short for both ramps is a triangle.  With rotor.speed_table the
 * motor is powered while the table's speed is above zero.
 *
 * Curves: T = k_T Omega^2 G(h), G = 1 + a g(h) with g = exp(-h / (b R))
 * (rotor.ge_model exp) or (1 - h / (b R))^2 below b R and 0 above (capped);
 * both bounded by 1 + a, unlike Cheeseman-Bennett; P = k_P (Omega/1000)^n_P G_P(h);
 * I = k_I (Omega/1000)^n_I (1 + a_I g(h)) with the thrust's shape g, or P / V
 * when k_I = 0.  h is the hub height above the ground plane.
 */
#include <math.h>

#include "model.h"

double rc_series_eval(const rc_series *s, double t)
{
    if (s->n == 0)
        return s->value;
    if (t <= s->t[0])
        return s->v[0];
    for (int i = 1; i < s->n; i++)
        if (t < s->t[i]) {
            double u = (t - s->t[i - 1]) / (s->t[i] - s->t[i - 1]);
            return s->v[i - 1] + (s->v[i] - s->v[i - 1]) * u;
        }
    return s->v[s->n - 1];
}

/* The trapezoid of the current hop: time to full speed, powered time (both
 * from power-on) and the speed at power-off. */
static void pulse_times(const rc_model *m, const rc_data *d, double *t_up, double *t_off,
                        double *w_off)
{
    const rc_params *p = m->p;
    double wmax = m->hop_speed_rpm[d->hop], pulse = m->hop_pulse_s[d->hop];
    double ramp = p->ramp_rpm_per_s;
    *t_up = wmax / ramp;
    if (p->pulse_definition[0] == 'p' && p->pulse_definition[1] == 'o') { /* "powered" */
        *t_off = pulse;
    } else {
        *t_off = pulse - *t_up;
        if (*t_off < *t_up)
            *t_off = 0.5 * pulse; /* triangle */
    }
    if (*t_off < 0)
        *t_off = 0;
    *w_off = fmin(wmax, ramp * *t_off);
}

/* Sets d->omega_rpm, d->powered and (once per hop) d->t_off for time t. */
void rc_rotor_schedule(const rc_model *m, rc_data *d, double t)
{
    const rc_params *p = m->p;
    d->powered = 0;
    d->omega_rpm = 0;
    if (!(t >= d->t_on))
        return;
    double tau = t - d->t_on;
    /* The powered flag jumps at events. A substep that ends at one sees the
     * state before it, also at its end point; the next substep, starting
     * there, sees the state after it. */
    double tau_p = tau;
    if (d->event_side && fabs(t - d->t_event) < 1e-12)
        tau_p = d->t_event - d->t_on + d->event_side * 1e-9;
    if (p->speed_table.n > 0) {
        double w = rc_series_eval(&p->speed_table, tau);
        d->omega_rpm = w > 0 ? w : 0;
        d->powered = rc_series_eval(&p->speed_table, tau_p) > 0 &&
                     tau_p < p->speed_table.t[p->speed_table.n - 1];
        if (tau > p->speed_table.t[p->speed_table.n - 1]) {
            /* past the table: coast down from its last value */
            double w_end = p->speed_table.v[p->speed_table.n - 1];
            double tw = tau - p->speed_table.t[p->speed_table.n - 1];
            d->omega_rpm = fmax(0, w_end - p->ramp_rpm_per_s * tw);
        }
        return;
    }
    double wmax = m->hop_speed_rpm[d->hop], ramp = p->ramp_rpm_per_s, t_up, t_off, w_off;
    pulse_times(m, d, &t_up, &t_off, &w_off);
    d->powered = tau_p < t_off;
    if (tau < t_off)
        d->omega_rpm = fmin(wmax, ramp * tau);
    else
        d->omega_rpm = fmax(0, w_off - ramp * (tau - t_off));
}

void rc_rotor_curves(const rc_model *m, double w, double h, double *T, double *P, double *I,
                     double *ge)
{
    const rc_params *p = m->p;
    double R = m->R; /* SI, set once by rc_model_build */
    if (h < 0)
        h = 0;
    double g, gP; /* ground-effect shapes, 1 on the ground, 0 far from it */
    if (p->ge_model[0] == 'c') {
        /* capped: no ground effect beyond b R (C1 there) */
        double u = 1 - h / (p->ge_length * R), uP = 1 - h / (p->power_ge_length * R);
        g = u > 0 ? u * u : 0;
        gP = uP > 0 ? uP * uP : 0;
    } else {
        g = exp(-h / (p->ge_length * R));
        gP = exp(-h / (p->power_ge_length * R));
    }
    double G = 1 + p->ge_gain * g, GP = 1 + p->power_ge_gain * gP;
    double x = w / 1000.0;
    *ge = G;
    *T = p->thrust_coeff * w * w * G;
    *P = w > 0 ? p->power_coeff_W * pow(x, p->power_exp) * GP : 0;
    if (p->current_coeff_A > 0)
        *I = w > 0 ? p->current_coeff_A * pow(x, p->current_exp) * (1 + p->current_ge_gain * g) : 0;
    else
        *I = *P / p->battery_voltage_V;
}

/* The next time after t at which the rotor schedule is not smooth (power on
 * or off, the end of a ramp, a table breakpoint), or +inf.  The integrator
 * ends a step there: RK4 straddling a jump in drag, CP or current, or a kink
 * in the speed, would be first-order accurate. */
double rc_rotor_next_event(const rc_model *m, const rc_data *d, double t)
{
    const rc_params *p = m->p;
    double best = INFINITY;
    if (!isfinite(d->t_on))
        return best;
    double ev[RC_SERIES_MAX + 4];
    int n = 0;
    ev[n++] = d->t_on;
    if (p->speed_table.n > 0) {
        for (int i = 0; i < p->speed_table.n; i++)
            ev[n++] = d->t_on + p->speed_table.t[i];
        double w_end = p->speed_table.v[p->speed_table.n - 1];
        ev[n++] = d->t_on + p->speed_table.t[p->speed_table.n - 1] + w_end / p->ramp_rpm_per_s;
    } else {
        double t_up, t_off, w_off;
        pulse_times(m, d, &t_up, &t_off, &w_off);
        double ramp = p->ramp_rpm_per_s;
        ev[n++] = d->t_on + fmin(t_up, t_off);
        ev[n++] = d->t_on + t_off;
        ev[n++] = d->t_on + t_off + w_off / ramp;
    }
    for (int i = 0; i < n; i++)
        if (ev[i] > t && ev[i] < best)
            best = ev[i];
    return best;
}
