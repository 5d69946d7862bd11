/* fit.c - the calibration fit (docs/calibration.md).
 *
 * Stage 1 (dynamics, Nelder-Mead over k_T, ge gain a, ge length b and the
 * powered time t_off of the 2009 validation hop): systems 1, 2 and the 2009
 * hop are simulated with the engine; residuals (sim - pub) / pub, the numbers
 * stated in the papers' text (altitudes, ranges, peak thrust, the 2009 apex
 * time) weighted 1, those read off plots (climb-rate plateaus and the 2009
 * hop's body u at power-off) 0.5, each taken over the window the paper names.
 * The 2009 pulse is thereby set by the distance, the apex time and the speed
 * at power-off together, not by the altitude alone (docs/data.md B3).
 * Stage 2 (power, Nelder-Mead over k_P, n_P and the power ground-effect gain
 * a_P with the thrust's decay length): the three published power peaks,
 * evaluated on 1 kHz samples of the stage-1 motion (power does not feed back
 * on the motion).
 * Stage 3 (B4): Brent's method on each hop's rotor speed to its altitude.
 * Stage 4 (current law k_I, n_I and its height factor a_I): the six
 * published hop counts, systems 1 and 2 and the four B4 hops at their stage-3
 * speeds (B3's 289 hops are B4 hop 1's); current does not feed back on the
 * motion, so each hop's charge is the sum of k_I (W/1000)^n_I (1 + a_I g(h))
 * over its powered samples at 1 kHz (the engine's own charge is checked by
 * `rotochute validate`).
 * The samples come from rc_run's sample callback, in memory at full
 * precision: no run writes a file.
 * Every start value is fixed in this file: the fit is reproducible. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib_internal.h"
#include "optim.h"

#define NCASE 3
static const char *fit_file[NCASE] = {"system1.yaml", "system2.yaml", "jgcd_validation.yaml"};
static const double fit_rpm[NCASE] = {4000, 3000, 2540};
static const double fit_pulse[NCASE] = {1.0, 6.0, NAN}; /* NAN: the fitted t_off */
/* published targets (docs/data.md B1-B3) and weights: stated in the text 1,
 * read off plots 0.5 (docs/data.md "Known tensions") */
static const double tgt_alt[NCASE] = {3.2, 17.4, 0.77};
static const double tgt_climb[NCASE] = {5.35, 3.6, 0.9}; /* while powered */
static const double tgt_thrust[NCASE] = {2.6, 1.61, 1.17};
static const double tgt_range[NCASE] = {0.9, 11.9, 1.57};
static const double tgt_power[NCASE] = {111, 39, 22.2};
#define TGT_APEX_2009 1.6   /* s after power-on, measured (text) */
#define TGT_UOFF_2009 -1.66 /* min body u while powered, the paper's sim (plot) */
#define W_ALT 1.0
#define W_CLIMB 0.5
#define W_THRUST 1.0
#define W_RANGE 1.0
#define W_APEX 1.0
#define W_UOFF 0.5
#define W_HOPS 1.0
/* the current law's data: systems 1, 2, then B4 hops 1-4 (with the 2009 hop's battery) */
#define NHOPS (2 + RC_CALIB_NSEQ)
static const double tgt_hops[NHOPS] = {228, 33, 289, 245, 214, 191};

/* pulse_s that gives powered time t_off at speed rpm under p's pulse
 * definition ("profile": the pulse spans the ramp up at ramp r/min/s,
 * docs/scene.md rotor.pulse_definition) */
static double pulse_for(const rc_calib_params *p, double rpm, double t_off, double ramp)
{
    if (!strcmp(p->pulse_definition, "powered"))
        return t_off;
    return t_off + rpm / ramp;
}

int rc_calib_apply(rc_scene *s, const rc_calib_params *p, rc_error *err)
{
    const struct {
        const char *k;
        double v;
    } kv[] = {
        {"rotor.thrust_coeff_N_per_rpm2", p->kT},
        {"rotor.ge_gain", p->ge_a},
        {"rotor.ge_length", p->ge_b},
        {"rotor.power_coeff_W", p->kP},
        {"rotor.power_exp", p->nP},
        {"rotor.power_ge_gain", p->aP},
        {"rotor.power_ge_length", p->ge_b},
        {"rotor.current_coeff_A", p->kI},
        {"rotor.current_exp", p->nI},
        {"rotor.current_ge_gain", p->aI},
        {"base.mass_g", p->base.mass_g},
        {"base.cg_sl_cm", p->base.cg_sl_cm},
        {"base.cg_wl_cm", p->base.cg_wl_cm},
        {"base.ixx_gcm2", p->base.ixx},
        {"base.iyy_gcm2", p->base.iyy},
        {"base.izz_gcm2", p->base.izz},
        {"base.ixz_gcm2", p->base.ixz},
        {"battery.sl_cm", p->base.battery_sl_cm},
        {"battery.wl_cm", p->base.battery_wl_cm},
        {"battery.kxx_cm2", p->base.kxx},
        {"battery.kyy_cm2", p->base.kyy},
        {"battery.kzz_cm2", p->base.kzz},
    };
    for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
        if (rc_calib_setd(s, kv[i].k, kv[i].v, err))
            return err->code ? err->code : RC_ERR_INPUT;
    if (rc_scene_set(s, "rotor.pulse_definition", p->pulse_definition, err))
        return err->code ? err->code : RC_ERR_INPUT;
    if (rc_scene_set(s, "rotor.ge_model", p->ge_model, err) ||
        rc_scene_set(s, "aero.state_source", p->aero_state_source, err))
        return err->code ? err->code : RC_ERR_INPUT;
    return 0;
}

typedef struct fitctx {
    rc_scene *scene[NCASE];
    rc_calib_params p;
    double dt;
    const char *assets_dir; /* rc_run_options.assets_dir of every run */
    FILE *log;
    int evals;
    rc_summary sum[NCASE];
    double ramp;     /* the 2009 scene's rotor.ramp_rpm_per_s */
    double ge_b_max; /* capped ground effect: no effect beyond 2 R (Cheeseman-Bennett data) */
} fitctx;

/* ---- current law on the six hops' samples ---- */
typedef struct curctx {
    const rc_trace *tr[NHOPS];  /* 1 kHz samples: systems 1 and 2 (the power fit's), B4 1-4 */
    double cap_mAh[NHOPS];      /* the scenes' vehicle.battery_mAh (B4: the 2009 hop's) */
    rc_trace b4[RC_CALIB_NSEQ]; /* the B4 hops' own */
    double a;                   /* the thrust's ground-effect gain: the shape g = (G - 1) / a */
} curctx;

/* the hop count of hop i: its charge is the current summed over its powered
 * samples, each standing for the time since the sample before it */
static double hops_of(const curctx *c, int i, double kI, double n, double aI)
{
    const rc_trace *tr = c->tr[i];
    double q = 0, t_prev = NAN; /* A s */
    for (size_t k = 0; k < tr->n; k++) {
        const rc_trace_pt *s = &tr->pt[k];
        if (s->powered && s->rotor_speed_rpm > 0 && isfinite(t_prev)) {
            double g = c->a > 0 ? (s->ground_effect - 1) / c->a : 0;
            q += pow(s->rotor_speed_rpm / 1000, n) * (1 + aI * g) * (s->t_s - t_prev);
        }
        t_prev = s->t_s;
    }
    return c->cap_mAh[i] * 3.6 / (kI * q);
}

static double cur_obj(const double *y, void *vc)
{
    const curctx *c = vc;
    double kI = y[0], n = y[1], aI = y[2];
    if (!(kI > 0) || !(n > 0.2) || !(n < 8) || !(aI > -0.95) || !(aI < 10))
        return HUGE_VAL;
    double f = 0;
    for (int i = 0; i < NHOPS; i++) {
        double r = W_HOPS * (hops_of(c, i, kI, n, aI) - tgt_hops[i]) / tgt_hops[i];
        f += r * r;
    }
    return f;
}

static double fit_current(const curctx *c, rc_calib_params *p)
{
    double y[3] = {0.2, 2.5, 0}, step[3] = {0.05, 0.5, 0.2};
    rc_nm_options o = {8000, 1e-14, 1e-10};
    rc_nm_result r;
    rc_nelder_mead(cur_obj, (void *)c, 3, y, step, &o, &r);
    p->kI = y[0];
    p->nI = y[1];
    p->aI = y[2];
    return r.fmin;
}

/* the cases' pulse widths: as published, or the 2009 hop's from its powered time */
static void case_pulses(const fitctx *c, const rc_calib_params *p, double pulse[NCASE])
{
    for (int i = 0; i < NCASE; i++)
        pulse[i] =
            isnan(fit_pulse[i]) ? pulse_for(p, fit_rpm[i], p->jgcd_t_off_s, c->ramp) : fit_pulse[i];
}

/* fit case i's scene with p, the fit's step, pulse and (unless NaN) rotor
 * speed; NULL with *err on failure */
static rc_scene *fit_scene(const fitctx *c, int i, const rc_calib_params *p, double pulse,
                           double rpm, rc_error *err)
{
    rc_scene *s = rc_scene_clone(c->scene[i]);
    if (!s) {
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "out of memory");
        return NULL;
    }
    if (rc_calib_apply(s, p, err) || rc_calib_setd(s, "sim.dt_s", c->dt, err) ||
        rc_calib_setd(s, "rotor.pulse_s", pulse, err) ||
        (!isnan(rpm) && rc_calib_setd(s, "rotor.speed_rpm", rpm, err))) {
        rc_scene_free(s);
        return NULL;
    }
    return s;
}

/* simulate the three cases with p; tr (NULL, or NCASE traces the caller
 * frees): also their 1 kHz samples */
static int run_cases(fitctx *c, const rc_calib_params *p, rc_trace *tr, rc_error *err)
{
    rc_case_run cr[NCASE];
    memset(cr, 0, sizeof cr);
    double pulse[NCASE];
    case_pulses(c, p, pulse);
    int rc = 0;
    for (int i = 0; i < NCASE && !rc; i++) {
        if (!(cr[i].scene = fit_scene(c, i, p, pulse[i], NAN, err)))
            rc = err->code ? err->code : RC_ERR_INPUT;
        cr[i].opt.quiet = 1;
        cr[i].opt.assets_dir = c->assets_dir;
        cr[i].trace = tr != NULL;
        cr[i].opt.history_hz = tr ? 1000 : 0;
    }
    if (!rc)
        rc = rc_calib_run_many(cr, NCASE, 2, err);
    for (int i = 0; i < NCASE; i++) {
        c->sum[i] = cr[i].sum;
        if (tr)
            tr[i] = cr[i].tr;
        rc_scene_free(cr[i].scene);
    }
    return rc;
}

#define NRES (4 * NCASE + 2)
static double dyn_residuals(const fitctx *c, double *r, int *n)
{
    int k = 0;
    for (int i = 0; i < NCASE; i++) {
        const rc_hop_summary *h = &c->sum[i].hop[0];
        double range = i == 2 ? h->distance_m : h->range_m;
        r[k++] = W_ALT * (h->max_altitude_m - tgt_alt[i]) / tgt_alt[i];
        r[k++] = W_CLIMB * (h->max_climb_rate_powered_mps - tgt_climb[i]) / tgt_climb[i];
        r[k++] = W_THRUST * (h->peak_thrust_N - tgt_thrust[i]) / tgt_thrust[i];
        r[k++] = W_RANGE * (range - tgt_range[i]) / tgt_range[i];
    }
    const rc_hop_summary *h = &c->sum[2].hop[0];
    r[k++] = W_APEX * (h->t_max_altitude_s - h->t_on_s - TGT_APEX_2009) / TGT_APEX_2009;
    r[k++] = W_UOFF * (h->min_body_u_powered_mps - TGT_UOFF_2009) / fabs(TGT_UOFF_2009);
    *n = k;
    double f = 0;
    for (int i = 0; i < k; i++)
        f += r[i] * r[i];
    return f;
}

static double dyn_obj(const double *x, void *vc)
{
    fitctx *c = vc;
    rc_calib_params p = c->p;
    p.kT = x[0] * 1e-7;
    p.ge_a = x[1];
    p.ge_b = x[2];
    p.jgcd_t_off_s = x[3];
    if (!(x[0] > 0.3 && x[0] < 5) || !(p.ge_a >= 0 && p.ge_a <= 10) ||
        !(p.ge_b >= 0.05 && p.ge_b <= (c->ge_b_max > 0 ? c->ge_b_max : 5)) ||
        !(p.jgcd_t_off_s >= 0.3 && p.jgcd_t_off_s <= 3))
        return HUGE_VAL;
    rc_error err = {0};
    c->evals++;
    if (run_cases(c, &p, NULL, &err))
        return HUGE_VAL;
    double r[NRES];
    int n;
    double f = dyn_residuals(c, r, &n);
    if (c->log)
        fprintf(c->log,
                "  eval %3d: kT %.5g a %.4g b %.4g t_off %.4g | alt %.3g %.3g %.3g climb %.3g %.3g "
                "%.3g | f %.5g\n",
                c->evals, p.kT, p.ge_a, p.ge_b, p.jgcd_t_off_s, c->sum[0].hop[0].max_altitude_m,
                c->sum[1].hop[0].max_altitude_m, c->sum[2].hop[0].max_altitude_m,
                c->sum[0].hop[0].max_climb_rate_powered_mps,
                c->sum[1].hop[0].max_climb_rate_powered_mps,
                c->sum[2].hop[0].max_climb_rate_powered_mps, f);
    return f;
}

/* ---- power law on the stage-1 samples ---- */
typedef struct powctx {
    rc_trace tr[NCASE]; /* 1 kHz samples of the fitted motion */
    double a_thrust;
} powctx;

static double pow_peak(const powctx *c, int i, double kP, double nP, double aP)
{
    double pk = 0;
    for (size_t k = 0; k < c->tr[i].n; k++) {
        double w = c->tr[i].pt[k].rotor_speed_rpm;
        if (!(w > 0))
            continue;
        /* exp(-h/(bR)) = (G - 1) / a with the thrust's own G and decay length */
        double e = c->a_thrust > 0 ? (c->tr[i].pt[k].ground_effect - 1) / c->a_thrust : 0;
        double P = kP * pow(w / 1000, nP) * (1 + aP * e);
        if (P > pk)
            pk = P;
    }
    return pk;
}

static double pow_obj(const double *x, void *vc)
{
    const powctx *c = vc;
    if (!(x[0] > 0) || !(x[1] > 1 && x[1] < 6) || !(x[2] >= 0 && x[2] <= 10))
        return HUGE_VAL;
    double f = 0;
    for (int i = 0; i < NCASE; i++) {
        double r = (pow_peak(c, i, x[0], x[1], x[2]) - tgt_power[i]) / tgt_power[i];
        f += r * r;
    }
    return f;
}

static void residual_text(const fitctx *c, rc_calib_params *p, const powctx *pw, const curctx *cur)
{
    static const char *cname[NCASE] = {"system1", "system2", "jgcd2009"};
    size_t n = 0, cap = sizeof p->residuals;
    p->residuals[0] = 0;
    for (int i = 0; i < NCASE; i++) {
        const rc_hop_summary *h = &c->sum[i].hop[0];
        double pk = pow_peak(pw, i, p->kP, p->nP, p->aP);
        const struct {
            const char *q;
            double pub, sim;
        } r[7] = {
            {"max altitude m", tgt_alt[i], h->max_altitude_m},
            {"climb powered m/s", tgt_climb[i], h->max_climb_rate_powered_mps},
            {"peak thrust N", tgt_thrust[i], h->peak_thrust_N},
            {i == 2 ? "distance m" : "range m", tgt_range[i], i == 2 ? h->distance_m : h->range_m},
            {"peak power W", tgt_power[i], pk},
            {"apex time s", TGT_APEX_2009, h->t_max_altitude_s - h->t_on_s},
            {"min u powered m/s", TGT_UOFF_2009, h->min_body_u_powered_mps}};
        for (int k = 0; k < (i == 2 ? 7 : 5) && n + 100 < cap; k++)
            n += (size_t)snprintf(p->residuals + n, cap - n, "%-9s %-20s %9.4g %9.4g %+6.1f%%\n",
                                  cname[i], r[k].q, r[k].pub, r[k].sim,
                                  100 * (r[k].sim - r[k].pub) / fabs(r[k].pub));
    }
    static const char *hname[NHOPS] = {"system1",  "system2",  "B4 hop 1",
                                       "B4 hop 2", "B4 hop 3", "B4 hop 4"};
    for (int i = 0; i < NHOPS && n + 100 < cap; i++) {
        double hops = hops_of(cur, i, p->kI, p->nI, p->aI);
        n += (size_t)snprintf(p->residuals + n, cap - n, "%-9s %-20s %9.4g %9.4g %+6.1f%%\n",
                              hname[i], "hops per battery", tgt_hops[i], hops,
                              100 * (hops - tgt_hops[i]) / tgt_hops[i]);
    }
}

/* ---- B4 speeds ---- */
typedef struct seqctx {
    rc_scene *scene; /* the validation-hop scene with the fitted parameters and step */
    const char *assets_dir;
    double target;
    int evals;
} seqctx;

static double seq_alt(double rpm, void *vc)
{
    seqctx *c = vc;
    rc_scene *s = rc_scene_clone(c->scene);
    rc_error err = {0};
    rc_summary sum;
    rc_run_options o = {0};
    o.quiet = 1;
    o.assets_dir = c->assets_dir;
    c->evals++;
    double v = NAN;
    if (s && !rc_calib_setd(s, "rotor.speed_rpm", rpm, &err) && !rc_run(s, &o, &sum, &err))
        v = sum.hop[0].max_altitude_m - c->target;
    rc_scene_free(s);
    return v;
}

/* the fixed start (placeholders of the seed parameter file; docs/spec.md 5.3) */
static void fit_start(const rc_calib_fit_options *o, fitctx *c)
{
    memset(c, 0, sizeof *c);
    c->dt = o->dt_s > 0 ? o->dt_s : RC_DEFAULT_DT_S;
    c->log = o->log;
    c->assets_dir = o->assets_dir;
    /* the committed choice (docs/calibration.md, "Model choices") */
    const char *ge_model = o->ge_model ? o->ge_model : "capped";
    int capped = !strcmp(ge_model, "capped");
    /* thrust and the 2009 power-off time (stage 1; capped: G = 1.24 at the
     * resting hub height, 1.2 R), power (stage 2), current (stage 4) */
    c->p = (rc_calib_params){.kT = 1.45e-7,
                             .ge_a = capped ? 1.5 : 0.5,
                             .ge_b = capped ? 1.8 : 1.0,
                             .jgcd_t_off_s = 1.1,
                             .kP = 0.5,
                             .nP = 3.5,
                             .aP = 0.3,
                             .kI = 0.2,
                             .nI = 2.5,
                             .aI = 0,
                             .dt_fit_s = c->dt};
    rc_calib_params *p = &c->p;
    snprintf(p->pulse_definition, sizeof p->pulse_definition, "%s",
             o->pulse_definition ? o->pulse_definition : "profile");
    snprintf(p->ge_model, sizeof p->ge_model, "%s", ge_model);
    snprintf(p->aero_state_source, sizeof p->aero_state_source, "%s",
             o->aero_state_source ? o->aero_state_source : "power");
    rc_calib_base_from_table2(&p->base);
    c->ge_b_max = capped ? 2.0 : 0;
}

/* stage 1: thrust law and the 2009 power-off time, on the summaries alone */
static void fit_dynamics(fitctx *c, int quick)
{
    rc_calib_params *p = &c->p;
    double x[4] = {p->kT / 1e-7, p->ge_a, p->ge_b, p->jgcd_t_off_s};
    double step[4] = {0.1, 0.3, 0.3, 0.15};
    rc_nm_options nmo = {quick ? 16 : 300, 1e-7, 1e-4};
    rc_nm_result nmr;
    if (c->log)
        fprintf(c->log, "stage 1: thrust law and the 2009 power-off time (dt %g s)\n", c->dt);
    rc_nelder_mead(dyn_obj, c, 4, x, step, &nmo, &nmr);
    p->kT = x[0] * 1e-7;
    p->ge_a = x[1];
    p->ge_b = x[2];
    p->jgcd_t_off_s = x[3];
    p->jgcd_pulse_s = pulse_for(p, fit_rpm[2], p->jgcd_t_off_s, c->ramp);
    p->evals_dyn = nmr.evals;
}

/* stage 2: power, on 1 kHz samples of the fitted motion (kept in pw for the
 * residuals; systems 1 and 2 are also the current law's first two hops) */
static int fit_power(fitctx *c, powctx *pw, curctx *cur, rc_error *err)
{
    rc_calib_params *p = &c->p;
    int rc = run_cases(c, p, pw->tr, err);
    double r[NRES];
    int n;
    p->f_dyn = dyn_residuals(c, r, &n);
    pw->a_thrust = cur->a = p->ge_a;
    cur->tr[0] = &pw->tr[0];
    cur->tr[1] = &pw->tr[1];
    if (rc)
        return rc;
    double y[3] = {p->kP, p->nP, p->aP}, st[3] = {0.1, 0.3, 0.2};
    rc_nm_options po = {6000, 1e-14, 1e-10};
    rc_nm_result pr;
    rc_nelder_mead(pow_obj, pw, 3, y, st, &po, &pr);
    p->kP = y[0];
    p->nP = y[1];
    p->aP = y[2] < 1e-9 ? 0 : y[2]; /* at its bound: no power ground effect */
    p->f_pow = pr.fmin;
    if (c->log)
        fprintf(c->log, "stage 2: power kP %.5g nP %.5g aP %.5g (f %.3g)\n", p->kP, p->nP, p->aP,
                p->f_pow);
    return 0;
}

/* stage 3: the B4 rotor speeds, each by Brent's method to its hop's altitude */
static int fit_sequence(fitctx *c, int quick, rc_error *err)
{
    static const double seq_alt_tgt[RC_CALIB_NSEQ] = {1.07, 1.83, 2.55, 3.11};
    rc_calib_params *p = &c->p;
    int rc = 0;
    seqctx sc = {fit_scene(c, 2, p, p->jgcd_pulse_s, NAN, err), c->assets_dir, 0, 0};
    if (!sc.scene)
        rc = err->code ? err->code : RC_ERR_INPUT;
    double lo = fit_rpm[2], hi = 5000;
    for (int k = 0; k < RC_CALIB_NSEQ && !rc; k++) {
        sc.target = seq_alt_tgt[k];
        double flo = seq_alt(lo, &sc), fhi = seq_alt(hi, &sc);
        while (flo > 0 && lo > 1000) {
            lo -= 300;
            flo = seq_alt(lo, &sc);
        }
        while (fhi < 0 && hi < 9000) {
            hi += 1000;
            fhi = seq_alt(hi, &sc);
        }
        double root = NAN;
        int ne = 0;
        if (rc_brent(seq_alt, &sc, lo, hi, flo, fhi, quick ? 20 : 1.0, 60, &root, &ne) &&
            !isfinite(root)) {
            err->code = rc = RC_ERR_RUNTIME;
            snprintf(err->msg, sizeof err->msg,
                     "hop sequence: no rotor speed in %g..%g r/min gives %g m", lo, hi, sc.target);
        }
        p->seq_rpm[k] = root;
        if (c->log)
            fprintf(c->log, "stage 3: hop %d: %.1f r/min for %.2f m (%d runs)\n", k + 1, root,
                    sc.target, ne + 2);
        lo = root; /* altitudes rise: the next speed is higher */
    }
    rc_scene_free(sc.scene);
    return rc;
}

/* the four B4 hops, each from rest at its stage-3 speed, with 1 kHz samples
 * (the current law's hops 3-6) */
static int fly_sequence(fitctx *c, curctx *cur, rc_error *err)
{
    const rc_calib_params *p = &c->p;
    rc_case_run cr[RC_CALIB_NSEQ];
    memset(cr, 0, sizeof cr);
    int rc = 0;
    for (int k = 0; k < RC_CALIB_NSEQ && !rc; k++) {
        if (!(cr[k].scene = fit_scene(c, 2, p, p->jgcd_pulse_s, p->seq_rpm[k], err)))
            rc = err->code ? err->code : RC_ERR_INPUT;
        cr[k].trace = 1;
        cr[k].opt.history_hz = 1000;
        cr[k].opt.quiet = 1;
        cr[k].opt.assets_dir = c->assets_dir;
    }
    if (!rc)
        rc = rc_calib_run_many(cr, RC_CALIB_NSEQ, 2, err);
    for (int k = 0; k < RC_CALIB_NSEQ; k++) {
        cur->b4[k] = cr[k].tr;
        cur->tr[2 + k] = &cur->b4[k];
        rc_scene_free(cr[k].scene);
    }
    return rc;
}

int rc_calib_fit(const rc_calib_fit_options *o, rc_calib_params *out, rc_error *err)
{
    fitctx c;
    fit_start(o, &c);
    rc_calib_params *p = &c.p;
    const char *sd = o->scene_dir ? o->scene_dir : "scenes";
    for (int i = 0; i < NCASE; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", sd, fit_file[i]);
        c.scene[i] = rc_scene_load(path, err);
        if (!c.scene[i]) {
            for (int j = 0; j < i; j++)
                rc_scene_free(c.scene[j]);
            return err->code ? err->code : RC_ERR_INPUT;
        }
    }
    c.ramp = rc_scene_get_number(c.scene[2], "rotor.ramp_rpm_per_s");
    powctx pw;
    curctx cur;
    memset(&pw, 0, sizeof pw);
    memset(&cur, 0, sizeof cur);
    for (int i = 0; i < NHOPS; i++)
        cur.cap_mAh[i] = rc_scene_get_number(c.scene[i < 2 ? i : 2], "vehicle.battery_mAh");
    fit_dynamics(&c, o->quick);
    int rc = fit_power(&c, &pw, &cur, err);
    if (!rc)
        rc = fit_sequence(&c, o->quick, err);
    if (!rc)
        rc = fly_sequence(&c, &cur, err);
    /* stage 4: the current law on the six hop counts */
    if (!rc) {
        p->f_cur = fit_current(&cur, p);
        residual_text(&c, p, &pw, &cur);
        if (c.log)
            fprintf(c.log, "stage 4: current kI %.5g nI %.5g aI %.5g (f %.3g)\n", p->kI, p->nI,
                    p->aI, p->f_cur);
    }
    for (int i = 0; i < RC_CALIB_NSEQ; i++)
        rc_calib_trace_free(&cur.b4[i]);
    for (int i = 0; i < NCASE; i++) {
        rc_calib_trace_free(&pw.tr[i]);
        rc_scene_free(c.scene[i]);
    }
    *out = *p;
    return rc;
}
