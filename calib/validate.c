/* validate.c - every docs/data.md B1-B4 number the model predicts, against
 * the scenes as committed (docs/calibration.md lists the choices).
 *
 * Tolerances: launch pitch 0.3 deg; max altitude 10 %; range / distance 20 %;
 * hops per battery and total range 15 %; peak thrust 15 %; climb rates 15 %;
 * touchdown speed 15 %; pitch and forward-velocity extremes 30 % (read off
 * the papers' plots; shapes of the lagged rotor response); times 0.05 s / 20 %.  Informational rows (shown, not counted):
 *  - quantities in a tension: published numbers that no model can meet
 *    together within their tolerances (B3's measured vs sim pitch);
 *  - B4's distances and total ranges (B4: "trend checks only"); B4's trends
 *    and its hop counts (the current law's data) are counted.
 * Values from the runs' samples (in memory, rc_run's sample callback) are
 * taken at the instant or over the window the paper names (docs/calibration.md,
 * "Windows"). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib_internal.h"
#include "rc_base.h"

static const char *case_file[4] = {"system1.yaml", "system2.yaml", "jgcd_validation.yaml",
                                   "hop_sequence.yaml"};
static const char *case_label[4] = {"system1", "system2", "jgcd2009", "hop_sequence"};

const char *rc_calib_case(int i, const char **label)
{
    if (i < 0 || i >= 4)
        return NULL;
    if (label)
        *label = case_label[i];
    return case_file[i];
}

#define ADD rc_calib_table_add

/* rc_calib_validate with key scaled by factor in every scene that has it
 * (key NULL: as committed); "rotor.pulse_s" only on the 2009 validation hop. */
static int validate_scaled(const char *scene_dir, const char *assets_dir, const char *out_dir,
                           const char *key, double factor, rc_calib_table *t, rc_error *err);

int rc_calib_validate(const char *scene_dir, const char *assets_dir, const char *out_dir,
                      rc_calib_table *t, rc_error *err)
{
    return validate_scaled(scene_dir, assets_dir, out_dir, NULL, 1, t, err);
}

static const struct {
    const char *key, *what;
} sens_keys[] = {
    {"rotor.thrust_coeff_N_per_rpm2", "k_T"},
    {"rotor.ge_gain", "a"},
    {"rotor.ge_length", "b"},
    {"rotor.power_coeff_W", "k_P"},
    {"rotor.power_exp", "n_P"},
    {"rotor.current_coeff_A", "k_I"},
    {"rotor.current_exp", "n_I"},
    {"rotor.current_ge_gain", "a_I"},
    {"rotor.pulse_s", "pulse09"},
};
#define N_SENS (sizeof sens_keys / sizeof sens_keys[0])

int rc_calib_sensitivity(const char *scene_dir, const char *assets_dir, const char *out_dir,
                         FILE *f, rc_error *err)
{
    rc_calib_table base = {0}, tk[N_SENS];
    memset(tk, 0, sizeof tk);
    /* the runs write no files: only sensitivity.csv is an output */
    int rc = validate_scaled(scene_dir, assets_dir, NULL, NULL, 1, &base, err);
    for (size_t k = 0; k < N_SENS && !rc; k++)
        rc = validate_scaled(scene_dir, assets_dir, NULL, sens_keys[k].key, 1.01, &tk[k], err);
    if (!rc) {
        char path[4300];
        snprintf(path, sizeof path, "%s/sensitivity.csv", out_dir);
        rc_out *out = rc_out_open(path, 0, err->msg, sizeof err->msg);
        FILE *csv = out ? rc_out_fp(out) : NULL;
        if (!csv) {
            err->code = rc = RC_ERR_RUNTIME;
        } else {
            fprintf(f,
                    "Change of each validation quantity (%% of its value) for +1 %% of each fitted "
                    "parameter:\n%-13s %-44s",
                    "case", "quantity");
            fprintf(csv, "case,quantity,simulated");
            for (size_t k = 0; k < N_SENS; k++) {
                fprintf(f, " %8.8s", sens_keys[k].what);
                fprintf(csv, ",%s", sens_keys[k].key);
            }
            fprintf(f, "\n");
            fprintf(csv, "\n");
            for (int i = 0; i < base.n; i++) {
                const rc_vrow *r = &base.rows[i];
                fprintf(f, "%-13s %-44.44s", r->case_name, r->quantity);
                fprintf(csv, "%s,\"%s\",%.9g", r->case_name, r->quantity, r->simulated);
                for (size_t k = 0; k < N_SENS; k++) {
                    double v = i < tk[k].n ? tk[k].rows[i].simulated : NAN;
                    double d = fabs(r->simulated) > 0
                                   ? 100 * (v - r->simulated) / fabs(r->simulated)
                                   : (v == r->simulated ? 0 : NAN);
                    fprintf(f, " %+8.2f", d);
                    fprintf(csv, ",%.6g", d);
                }
                fprintf(f, "\n");
                fprintf(csv, "\n");
            }
            if (rc_out_commit(out, err->msg, sizeof err->msg) != 0)
                err->code = rc = RC_ERR_RUNTIME;
            else
                fprintf(f, "wrote %s\n", path);
        }
    }
    /* the fit's own residual per target, as recorded in fitted.yaml */
    if (!rc) {
        char path[4300], line[512];
        snprintf(path, sizeof path, "%s/params/fitted.yaml", scene_dir);
        FILE *fy = fopen(path, "r");
        int on = 0;
        while (fy && fgets(line, sizeof line, fy)) {
            if (strstr(line, "# Residuals of the fit")) {
                on = 1;
                fprintf(f, "\nResiduals of the fit (%s):\n", path);
                continue;
            }
            if (on && !strncmp(line, "#   ", 4))
                fputs(line + 4, f);
        }
        if (fy)
            fclose(fy);
    }
    rc_calib_table_free(&base);
    for (size_t k = 0; k < N_SENS; k++)
        rc_calib_table_free(&tk[k]);
    return rc;
}

/* ---- the rows: B1-B3 as tables, B4 in code (its trends span the hops) ---- */
enum { Q_FIELD, Q_SINCE_ON, Q_PITCH_REVERSES, Q_U_MAX_CLIMB };
typedef struct qspec {
    const char *quantity, *unit;
    double published;
    int what;   /* Q_*: a summary field, a summary time after power-on, or from the trace */
    size_t off; /* Q_FIELD, Q_SINCE_ON: the double of rc_hop_summary */
    double tol;
    int relative, informational;
    const char *note;
} qspec;
#define FLD(f) Q_FIELD, offsetof(rc_hop_summary, f)
#define SINCE_ON(f) Q_SINCE_ON, offsetof(rc_hop_summary, f)
#define TRACE(q) q, 0

/* Each history value at the instant or over the window the paper names
 * (docs/calibration.md, "Windows"): "while powered" = power-on to power-off,
 * "in flight" = lift-off to touchdown, "at touchdown" = the located first
 * contact. */
static const qspec b1[] = {
    /* system 1 */
    {"launch pitch", "deg", -0.8, FLD(launch_pitch_deg), 0.3, 0, 0,
     "at rest before the pulse; hull geometry and mass properties, not fitted"},
    {"max altitude", "m", 3.2, FLD(max_altitude_m), 0.10, 1, 0, "fit target; over the hop"},
    {"range", "m", 0.9, FLD(range_m), 0.20, 1, 0, "fit target; launch to rest"},
    {"min pitch while powered", "deg", -7.6, FLD(min_pitch_powered_deg), 0.30, 1, 0,
     "power-on to power-off"},
    {"pitch reverses before impact", "1=yes", 1, TRACE(Q_PITCH_REVERSES), 0, 0, 0,
     "pitch at touchdown at least 1 deg above its flight minimum"},
    {"max body u (forward velocity)", "m/s", 0.58, FLD(max_body_u_mps), 0.30, 1, 0,
     "in flight (B1 names no window)"},
    {"max climb rate while powered", "m/s", 5.35, FLD(max_climb_rate_powered_mps), 0.15, 1, 0,
     "fit target; B1: -5.35 m/s while powered; power-on to power-off"},
    {"touchdown speed", "m/s", 5.9, FLD(touchdown_speed_mps), 0.15, 1, 0, "at touchdown"},
    {"peak thrust", "N", 2.6, FLD(peak_thrust_N), 0.15, 1, 0, "fit target, in ground effect"},
    {"time of peak thrust after power-on", "s", 0.33, SINCE_ON(t_peak_thrust_s), 0.05, 0, 0,
     "B1 tension note: peak at 2.33 s, power on at 2.0 s"},
    {"peak power", "W", 111, FLD(peak_power_W), 0.15, 1, 0,
     "tension: a ground-effect peak; fitted with its own power law, current fitted separately"},
    {"hops per battery", "-", 228, FLD(hops_per_battery), 0.15, 1, 0, "fit target (current law)"},
    {"total range", "m", 205, FLD(total_range_m), 0.15, 1, 0, "hops x distance"},
};
static const qspec b2[] = {
    /* system 2 */
    {"launch pitch", "deg", -2.4, FLD(launch_pitch_deg), 0.3, 0, 0,
     "at rest before the pulse; hull geometry and mass properties, not fitted"},
    {"max altitude", "m", 17.4, FLD(max_altitude_m), 0.10, 1, 0, "fit target; over the hop"},
    {"range", "m", 11.9, FLD(range_m), 0.20, 1, 0, "fit target; launch to rest"},
    {"max body u while climbing", "m/s", 2.49, TRACE(Q_U_MAX_CLIMB), 0.30, 1, 0,
     "in flight while the climb rate is positive"},
    {"body u at touchdown", "m/s", 2.86, FLD(touchdown_body_u_mps), 0.30, 1, 0, "at touchdown"},
    {"max climb rate while powered", "m/s", 3.6, FLD(max_climb_rate_powered_mps), 0.15, 1, 0,
     "fit target; B2: about -3.6 m/s, nearly constant while powered; power-on to power-off"},
    {"touchdown speed", "m/s", 6.2, FLD(touchdown_speed_mps), 0.15, 1, 0, "at touchdown"},
    {"peak thrust", "N", 1.61, FLD(peak_thrust_N), 0.15, 1, 0, "fit target, in ground effect"},
    {"time of peak thrust after power-on", "s", 0.25, SINCE_ON(t_peak_thrust_s), 0.05, 0, 0,
     "B1 tension note: peak at 2.25 s"},
    {"peak power", "W", 39, FLD(peak_power_W), 0.15, 1, 0, "fit target (power law)"},
    {"hops per battery", "-", 33, FLD(hops_per_battery), 0.15, 1, 0, "fit target (current law)"},
    {"total range", "m", 391, FLD(total_range_m), 0.15, 1, 0, "hops x distance"},
};
static const qspec b3[] = {
    /* the 2009 validation hop (its 289 hops and 237 m are B4 hop 1's) */
    {"max altitude (measured)", "m", 0.77, FLD(max_altitude_m), 0.10, 1, 0,
     "fit target; over the hop"},
    {"distance (paper's sim)", "m", 1.57, FLD(distance_m), 0.20, 1, 0,
     "fit target (sets the unpublished pulse with the apex time and u at power-off); launch to "
     "rest; flies aft"},
    {"distance (measured)", "m", 1.73, FLD(distance_m), 0.20, 1, 0, "launch to rest"},
    {"max pitch in flight (paper's sim)", "deg", 14.5, FLD(max_pitch_deg), 0.30, 1, 0,
     "power-on to touchdown"},
    {"max pitch in flight (measured)", "deg", 8.5, FLD(max_pitch_deg), 0.30, 1, 1,
     "tension: sim 14.5 vs measured 8.5 deg; the model follows the paper's sim"},
    {"min body u while powered (sim)", "m/s", -1.66, FLD(min_body_u_powered_mps), 0.30, 1, 0,
     "fit target; power-on to power-off (B3: falls almost linearly while powered)"},
    {"min body u while powered (measured)", "m/s", -1.6, FLD(min_body_u_powered_mps), 0.30, 1, 0,
     "power-on to power-off"},
    {"time of max altitude after power-on (measured)", "s", 1.6, SINCE_ON(t_max_altitude_s), 0.20,
     1, 0, "fit target"},
    {"climb-rate plateau while powered", "m/s", 0.9, FLD(max_climb_rate_powered_mps), 0.15, 1, 0,
     "fit target; power-on to power-off"},
    {"peak thrust", "N", 1.17, FLD(peak_thrust_N), 0.15, 1, 0, "fit target, in ground effect"},
    {"time of peak thrust after power-on", "s", 0.26, SINCE_ON(t_peak_thrust_s), 0.05, 0, 0, ""},
    {"peak power", "W", 22.2, FLD(peak_power_W), 0.15, 1, 0, "fit target (power law)"},
};

static double qvalue(const qspec *q, const rc_hop_summary *s, const rc_hist_hop *h)
{
    double v = 0;
    if (q->what == Q_FIELD || q->what == Q_SINCE_ON)
        memcpy(&v, (const char *)s + q->off, sizeof v);
    switch (q->what) {
    case Q_SINCE_ON:
        return v - s->t_on_s;
    case Q_PITCH_REVERSES:
        return (h->pitch_touchdown - h->pitch_min_flight) > 1.0 ? 1 : 0;
    case Q_U_MAX_CLIMB:
        return h->u_max_climb;
    default:
        return v;
    }
}

static void add_rows(rc_calib_table *t, const char *cs, const qspec *q, size_t n,
                     const rc_hop_summary *s, const rc_hist_hop *h)
{
    for (size_t i = 0; i < n; i++)
        ADD(t, cs, q[i].quantity, q[i].unit, q[i].published, qvalue(&q[i], s, h), q[i].tol,
            q[i].relative, q[i].informational, q[i].note);
}

/* B4: the hop sequence, hop by hop and its trends */
static void add_sequence(rc_calib_table *t, const rc_summary *q)
{
    const char *cs = "hop_sequence";
    static const double alt[4] = {1.07, 1.83, 2.55, 3.11}, dist[4] = {0.82, 1.00, 1.20, 1.31},
                        hops[4] = {289, 245, 214, 191}, tr[4] = {237, 245, 257, 250};
    int nh = q->n_hops < RC_CALIB_NSEQ ? q->n_hops : RC_CALIB_NSEQ;
    int up_alt = nh == 4, up_dist = nh == 4, down_hops = nh == 4;
    double yaw = 0;
    for (int i = 0; i < 4; i++) {
        char name[64];
        const rc_hop_summary *hs = i < nh ? &q->hop[i] : NULL;
        double nan = NAN;
        snprintf(name, sizeof name, "hop %d max altitude", i + 1);
        ADD(t, cs, name, "m", alt[i], hs ? hs->max_altitude_m : nan, 0.10, 1, 0,
            "fitted by this hop's rotor speed");
        snprintf(name, sizeof name, "hop %d distance", i + 1);
        ADD(t, cs, name, "m", dist[i], hs ? hs->distance_m : nan, 0.20, 1, 1,
            "B4: trend checks only");
        snprintf(name, sizeof name, "hop %d hops per battery", i + 1);
        ADD(t, cs, name, "-", hops[i], hs ? hs->hops_per_battery : nan, 0.15, 1, 0,
            i == 0 ? "fit target (current law); B3's 289 hops are this hop's"
                   : "fit target (current law)");
        snprintf(name, sizeof name, "hop %d total range", i + 1);
        ADD(t, cs, name, "m", tr[i], hs ? hs->total_range_m : nan, 0.15, 1, 1,
            i == 0 ? "hops x distance; B3's 237 m are this hop's; B4 distances: trend checks only"
                   : "hops x distance; B4 distances: trend checks only");
        if (hs && i > 0) {
            if (!(hs->max_altitude_m > q->hop[i - 1].max_altitude_m))
                up_alt = 0;
            if (!(hs->distance_m > q->hop[i - 1].distance_m))
                up_dist = 0;
            if (!(hs->hops_per_battery < q->hop[i - 1].hops_per_battery))
                down_hops = 0;
        }
        if (hs)
            yaw += fabs(hs->yaw_change_deg);
    }
    ADD(t, cs, "altitude rises hop to hop", "1=yes", 1, up_alt, 0, 0, 0, "B4 trend");
    ADD(t, cs, "distance rises hop to hop", "1=yes", 1, up_dist, 0, 0, 0, "B4 trend");
    ADD(t, cs, "hops per battery fall hop to hop", "1=yes", 1, down_hops, 0, 0, 0, "B4 trend");
    ADD(t, cs, "mean |yaw| per hop", "deg", 1.32, nh ? yaw / nh : NAN, 0.5, 1, 1,
        "B4: trend checks only; no rotor torque in the model (docs/spec.md 5.5); the yaw comes "
        "from the landing");
}

/* Case i's scene from scene_dir, with key scaled by factor (see validate_scaled). */
static rc_scene *load_case(const char *scene_dir, int i, const char *key, double factor,
                           rc_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", scene_dir, case_file[i]);
    rc_scene *s = rc_scene_load(path, err);
    if (!s || !key || (!strcmp(key, "rotor.pulse_s") && i != 2))
        return s;
    double v = rc_scene_get_number(s, key);
    /* the current's height factor a_I (an additive gain, possibly at its
     * bound) moves by factor - 1 (+0.01) instead */
    double nv = strcmp(key, "rotor.current_ge_gain") ? v * factor : v + factor - 1;
    if (isfinite(v) && rc_calib_setd(s, key, nv, err)) {
        rc_scene_free(s);
        return NULL;
    }
    return s;
}

/* out_dir NULL: no files (the runs' samples are read in memory either way) */
static int validate_scaled(const char *scene_dir, const char *assets_dir, const char *out_dir,
                           const char *key, double factor, rc_calib_table *t, rc_error *err)
{
    rc_case_run c[4];
    char dirs[4][4096];
    memset(c, 0, sizeof c);
    int rc = 0;
    for (int i = 0; i < 4 && !rc; i++) {
        c[i].trace = i < 3; /* B4's rows are the summary's */
        c[i].opt.quiet = 1;
        c[i].opt.assets_dir = assets_dir;
        if (out_dir) {
            snprintf(dirs[i], sizeof dirs[i], "%s/%s", out_dir, case_label[i]);
            c[i].opt.out_dir = dirs[i];
            c[i].opt.write_history = 1;
        }
        /* bad input (a scene, the hull file) is refused before any folder exists */
        if (!(c[i].scene = load_case(scene_dir, i, key, factor, err)) ||
            rc_run_validate(c[i].scene, &c[i].opt, err))
            rc = err->code ? err->code : RC_ERR_INPUT;
    }
    if (!rc && out_dir && rc_mkdir_p(out_dir, err->msg, sizeof err->msg))
        rc = err->code = RC_ERR_RUNTIME;
    if (!rc)
        rc = rc_calib_run_many(c, 4, 2, err);
    if (!rc) {
        static const struct {
            const qspec *q;
            size_t n;
        } rows[3] = {{b1, sizeof b1 / sizeof b1[0]},
                     {b2, sizeof b2 / sizeof b2[0]},
                     {b3, sizeof b3 / sizeof b3[0]}};
        for (int i = 0; i < 3; i++) {
            rc_hist_hop h;
            rc_calib_hops(&c[i].tr, &c[i].sum, &h, 1);
            add_rows(t, case_label[i], rows[i].q, rows[i].n, &c[i].sum.hop[0], &h);
        }
        add_sequence(t, &c[3].sum);
        if (t->oom) {
            rc = err->code = RC_ERR_RUNTIME;
            snprintf(err->msg, sizeof err->msg, "out of memory for the validation table");
        }
    }
    for (int i = 0; i < 4; i++) {
        rc_scene_free(c[i].scene);
        rc_calib_trace_free(&c[i].tr);
    }
    return rc;
}
