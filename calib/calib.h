/* calib.h - calibration against the published data (librc_calib, issue 3).
 *
 * Three parts, documented in docs/calibration.md:
 *  - the base-vehicle mass properties, derived in closed form from the two
 *    composite configurations of the performance paper's Table 2;
 *  - the fit of the rotor thrust (k_T, ground-effect gain and length), power
 *    (k_P, n_P, power ground-effect gain), current (k_I, n_I) curves and the
 *    unpublished power-off time of the 2009 validation hop to the targets of
 *    docs/data.md section B, and the four rotor speeds of the 2009 hop
 *    sequence (B4) fitted to its published altitudes;
 *  - the validation table: every B1-B4 number the model predicts, with its
 *    tolerance and pass/fail.
 * Nothing here special-cases a scene: the scenes are run as they are, with the
 * fitted parameters set key by key (rc_scene_set). */
#ifndef RC_CALIB_H
#define RC_CALIB_H

#include <stdio.h>

#include "rotochute.h"

/* ---- base vehicle (docs/data.md A3/A4 -> base.* and battery.* keys) ---- */
typedef struct rc_calib_base {
    double mass_g, cg_sl_cm, cg_wl_cm;   /* base vehicle: no IM, no battery */
    double ixx, iyy, izz, ixz;           /* about its own CG, tensor elements, g cm^2 */
    double battery_sl_cm, battery_wl_cm; /* battery mass centre */
    double kxx, kyy, kzz;                /* battery own inertia per gram, cm^2 */
} rc_calib_base;

/* Table 2 of the performance paper (the two composite configurations). */
typedef struct rc_calib_composite {
    double mass_g, cg_sl_cm, cg_wl_cm, ixx, iyy, izz, ixz; /* about the CG, tensor elements */
    double battery_g, im_g, im_offset_cm;                  /* IM forward (azimuth 0) */
} rc_calib_composite;
extern const rc_calib_composite rc_calib_table2[2];
#define RC_CALIB_PIVOT_WL_CM 22.0

void rc_calib_base_from_table2(rc_calib_base *b);
/* Compose base + battery + IM (IM at the pivot WL, forward offset, azimuth 0)
 * the way engine/mass.c does; out: mass, cg sl, cg wl, ixx, iyy, izz, ixz. */
void rc_calib_compose(const rc_calib_base *b, double battery_g, double im_g, double im_offset_cm,
                      double out[7]);

/* ---- fitted parameters ---- */
#define RC_CALIB_NSEQ 4
typedef struct rc_calib_params {
    double kT, ge_a, ge_b;         /* thrust: T = kT W^2 (1 + a exp(-h/(b R))) */
    double kP, nP, aP;             /* power: P = kP (W/1000)^nP (1 + aP exp(-h/(b R))) */
    double kI, nI, aI;             /* current: I = kI (W/1000)^nI (1 + aI g(h)) */
    double jgcd_t_off_s;           /* powered time of the 2009 validation hop */
    double jgcd_pulse_s;           /* its rotor.pulse_s under pulse_definition (also B4's) */
    double seq_rpm[RC_CALIB_NSEQ]; /* B4 hop-sequence rotor speeds */
    rc_calib_base base;
    char pulse_definition[16];  /* "profile" (chosen) or "powered" */
    char ge_model[16];          /* rotor.ge_model: "exp" or "capped" */
    char aero_state_source[16]; /* aero.state_source: "power" or "rotor" */
    /* fit diagnostics */
    double f_dyn, f_cur, f_pow;
    int evals_dyn;
    double dt_fit_s;
    char residuals[4096]; /* one line per fit target: published, fitted, error */
} rc_calib_params;

/* Set every fitted key of p on a loaded scene (rotor curves, base, battery). */
int rc_calib_apply(rc_scene *s, const rc_calib_params *p, rc_error *err);

typedef struct rc_calib_fit_options {
    const char *scene_dir; /* where system1.yaml, system2.yaml, jgcd_validation.yaml are */
    const char
        *assets_dir; /* rc_run_options.assets_dir: the default hull's folder (NULL: the build's) */
    int quick;       /* few evaluations (tests, smoke runs) */
    double dt_s;     /* integration step inside the fit (0: RC_DEFAULT_DT_S, the engine's) */
    const char *pulse_definition;  /* NULL: "profile" */
    const char *ge_model;          /* NULL: "capped" (the committed choice) */
    const char *aero_state_source; /* NULL: "power" */
    FILE *log;                     /* progress (NULL: quiet) */
} rc_calib_fit_options;

/* The whole fit from a fixed start; deterministic. 0 ok, else RC_ERR_*. */
int rc_calib_fit(const rc_calib_fit_options *o, rc_calib_params *p, rc_error *err);

/* Write fitted.yaml at path (temp + rename) and, next to it,
 * jgcd2009.yaml (validation-hop pulse) and jgcd2009_sequence.yaml (B4 pulses). */
int rc_calib_write(const char *path, const rc_calib_params *p, const char *residual_text,
                   rc_error *err);

/* ---- the validation table ---- */
typedef struct rc_vrow {
    char case_name[32];
    char quantity[64];
    char unit[16];
    double published, simulated, error, tolerance;
    int relative;      /* error and tolerance are fractions of |published| */
    int pass;          /* |error| <= tolerance */
    int informational; /* shown, not counted in the exit status */
    char note[200];
} rc_vrow;

/* error = rel ? (sim - pub) / |pub| : sim - pub; pass = finite and |error| <= tol. */
void rc_calib_compare(double published, double simulated, double tol, int relative, double *error,
                      int *pass);

typedef struct rc_calib_table {
    rc_vrow *rows;
    int n, cap;
    int n_fail; /* non-informational rows that fail */
    int n_info_fail;
    int oom; /* a row could not be stored: the table is incomplete */
} rc_calib_table;

void rc_calib_table_add(rc_calib_table *t, const char *case_name, const char *quantity,
                        const char *unit, double published, double simulated, double tol,
                        int relative, int informational, const char *note);
void rc_calib_table_free(rc_calib_table *t);
int rc_calib_table_write_csv(const rc_calib_table *t, const char *path, rc_error *err);
void rc_calib_table_print(const rc_calib_table *t, FILE *f);

/* Run systems 1 and 2, the validation hop and the hop sequence from scene_dir
 * (with whatever parameters their files include) into out_dir/<case>/, and
 * fill the table.  assets_dir: the default hull's folder, as
 * rc_run_options.assets_dir (NULL: the build's).  0 ok (even with failing
 * rows), else RC_ERR_*. */
int rc_calib_validate(const char *scene_dir, const char *assets_dir, const char *out_dir,
                      rc_calib_table *t, rc_error *err);

/* Case i of rc_calib_validate (0, 1, ...): its scene file in scene_dir
 * ("system1.yaml"), and in *label its name in the table and its folder
 * under out_dir ("system1"); NULL past the last case. */
const char *rc_calib_case(int i, const char **label);

/* The version of the table itself: bump it when what validate measures
 * changes (a quantity, a published number, a tolerance, a window), since the
 * table then differs with the same engine and scenes. `rotochute report`
 * recomputes a cached table of another version (cli/cmd_report.c). */
#define RC_CALIB_TABLE_VERSION 1

/* `validate --sensitivity`: the table again with each fitted parameter
 * (k_T, ground effect a and b, k_P, n_P, k_I, n_I, a_I, the 2009 pulse width)
 * raised by 1 % (a_I by +0.01), printed to f as the % change of every quantity and written to
 * out_dir/sensitivity.csv; then the fit's residual per target (fitted.yaml). */
int rc_calib_sensitivity(const char *scene_dir, const char *assets_dir, const char *out_dir,
                         FILE *f, rc_error *err);

#endif
