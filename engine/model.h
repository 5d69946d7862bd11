/*
 * model.h - engine internals: the parameter set (scene), the model built from
 * it (constants, SI units) and the data of one run (changing state).  MuJoCo's
 * split: functions take (const rc_model *, rc_data *).
 */
#ifndef RC_MODEL_H
#define RC_MODEL_H

#include <stddef.h>
#include <stdio.h>

#include "rc_vec.h" /* rc_cross, rc_dot, rc_mv, rc_mtv */
#include "rotochute.h"
#include "snapshot.h"

/* The continuous state, flattened for RK4 (docs/spec.md 3.1): the body's
 * slots, then RC_NX_CONTACT per contact as arrays of fields (rc_cstate).
 * x + RC_X_VEL is the body velocity. */
enum rc_slot {
    RC_X_POS = 0,     /* CG in frame I: x, y, z (z down), m */
    RC_X_QUAT = 3,    /* body-to-inertial unit quaternion: w, x, y, z */
    RC_X_VEL = 7,     /* CG velocity in body axes: u, v, w, m/s */
    RC_X_RATE = 10,   /* body rates p, q, r, rad/s */
    RC_X_DISC = 13,   /* the rotor disc's axis K_R, inertial, unit (5.4) */
    RC_X_CHARGE = 16, /* charge drawn, mAh (5.6) */
    RC_NX_BODY = 17
};
/* A contact's fields, x[rc_cstate(nc, field, i)] (docs/spec.md 6.2): the
 * normal deflections, then the tangential ones as inertial vectors, m. */
enum rc_contact_slot {
    RC_C_S1N = 0,
    RC_C_S2N = 1,
    RC_C_S1T = 2, /* 3 */
    RC_C_S2T = 5, /* 3 */
    RC_NX_CONTACT = 8
};
#define RC_SERIES_MAX 64
#define RC_MAX_OBSTACLES 32
#define RC_MAX_VERTICES 1024
#define RC_MAX_CONTACTS 1024
#define RC_STR_MAX 256
#define RC_MAX_ENTRIES 256 /* located vertex entries per step, at most */

/* The integrator's hot functions are built three times, for baseline x86-64,
 * AVX2 and x86-64-v4 (AVX-512), and the loader picks by CPU (GCC function
 * multiversioning).  The build keeps -ffp-contract=off and the code calls no
 * fma(), so every clone does the same IEEE operations in the same order and
 * writes the same bytes (checked on the four bundled scenes' outputs); the
 * wider vectors make the system-1 hop about 20 % faster (bench/engine).  Test
 * engine_clones_agree compares against a build without clones (RC_NO_CLONES). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(RC_NO_CLONES)
#define RC_HOT __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define RC_HOT
#endif
/* for the static helpers of RC_HOT functions: inlined into each clone (a
 * plain call would run their baseline build from the AVX2 clone) */
#define RC_INLINE inline __attribute__((always_inline))

/* A quantity that is either constant (n == 0: value) or a piecewise-linear
 * table of (t, value) rows, t in seconds from the current hop's power-on. */
typedef struct rc_series {
    double value;
    int n;
    double t[RC_SERIES_MAX];
    double v[RC_SERIES_MAX];
} rc_series;

typedef struct rc_obstacle {
    int kind;     /* RC_OBS_* of snapshot.h */
    double p[10]; /* as in snapshot.h */
} rc_obstacle;

/* Every scene key lives here, in the unit its name says. NAN = "not given". */
typedef struct rc_params {
    char name[RC_STR_MAX];
    /* vehicle */
    double mass_g, cg_sl_cm, cg_bl_cm, cg_wl_cm;
    double ixx, iyy, izz, ixy, ixz, iyz; /* g cm^2, tensor elements as published */
    double ref_battery_mAh, ref_im_mass_g, ref_im_offset_cm, ref_im_azimuth_deg,
        ref_im_pitch_deg; /* configuration the composite values describe */
    double battery_mAh, battery_mass_g, battery_voltage_V;
    double im_mass_g, im_offset_cm;
    rc_series im_azimuth_deg, im_pitch_deg;
    double mass_scale;
    double height_cm, cage_diameter_cm;
    double pivot_wl_cm, hub_wl_cm, cp_powered_wl_cm, cp_unpowered_wl_cm;
    char hull[RC_STR_MAX];
    /* base vehicle (composition model, no IM, no battery) */
    double base_mass_g, base_cg_sl_cm, base_cg_wl_cm;
    double base_ixx, base_iyy, base_izz, base_ixz;
    double battery_sl_cm, battery_wl_cm;
    double battery_kxx_cm2, battery_kyy_cm2, battery_kzz_cm2; /* own inertia / mass */
    /* aero */
    double rho, gravity, ref_diameter_cm;
    double cd_powered, cd_unpowered, clp, cmq, cnr;
    char aero_state_source[RC_STR_MAX]; /* "power" or "rotor" ("" = power) */
    /* rotor */
    double speed_rpm, pulse_s, ramp_rpm_per_s, lag_tau_s, rotor_radius_cm;
    char pulse_definition[RC_STR_MAX];       /* "profile" or "powered" */
    char ge_model[RC_STR_MAX];               /* "exp" or "capped" ("" = exp) */
    rc_series speed_table;                   /* n > 0 replaces the trapezoid */
    rc_series pulses;                        /* multi-hop: t = speed_rpm, v = pulse_s per hop */
    double thrust_coeff, ge_gain, ge_length; /* T = k Omega^2 (1 + a exp(-h/(b R))) */
    double power_coeff_W, power_exp, power_ge_gain, power_ge_length;
    double current_coeff_A,
        current_exp;        /* I = k_I (Omega/1000)^n_I (1 + a_I g(h)); k_I = 0 -> P/V */
    double current_ge_gain; /* a_I */
    int rotor_gyro;
    /* wind */
    double wind_speed_mps, wind_azimuth_deg, wind_down_mps;
    /* contact */
    double k1n, k1t, k2n, k2t, c1n, c1t, c2n, c2t, mu;
    /* obstacles */
    int n_obstacles;
    rc_obstacle obstacles[RC_MAX_OBSTACLES];
    /* sim */
    double dt_s, t_on_s, t_end_s, hop_wait_s, settle_height_cm;
    double rest_speed_mps, rest_rate_dps, rest_time_s, rest_kinetic_J, rest_window_s;
    double liftoff_min_s, liftoff_height_cm, skid_distance_cm;
    double snapshot_hz, history_hz;
    double initial_pitch_deg, initial_roll_deg, initial_yaw_deg;
    double initial_x_m, initial_y_m, initial_z_m;
    double initial_vx_mps, initial_vy_mps, initial_vz_mps; /* inertial */
    int sleep_at_rest;
} rc_params;

struct rc_scene {
    char path[1024]; /* "" for string scenes */
    rc_params p;
    unsigned char given[256]; /* per schema entry: set by file or --set */
};

/* Schema entry (scene.c). */
typedef enum { RC_T_NUM, RC_T_INT, RC_T_STR, RC_T_SERIES, RC_T_TABLE, RC_T_OBSTACLES } rc_type;
typedef struct rc_key {
    const char *key;
    rc_type type;
    size_t offset;
    double def; /* NAN = no default (derived or optional) */
    double min, max;
    const char *unit;
    const char *doc;
} rc_key;
const rc_key *rc_schema(size_t *n);

/* ---- the model: constants of one run, SI units, body axes about F ---- */
typedef struct rc_mass {
    double m;       /* kg */
    double cg_F[3]; /* CG from F, body, m */
    double I[9];    /* inertia tensor about the CG, kg m^2, row-major */
    double Iinv[9];
    double im_F[3]; /* IM position from F */
} rc_mass;

typedef struct rc_model {
    const rc_params *p;
    int nv;
    double vert_F[RC_MAX_VERTICES][3];   /* contact vertices from F, m */
    double vert_soa[3][RC_MAX_VERTICES]; /* the same, one array per axis (vectorised scans) */
    double hull_radius;                  /* max vertex distance from F, m (for broad phase) */
    double hub_F[3], pivot_F[3];
    double S, D, R; /* aero reference area, length, rotor radius */
    /* the scene's other lengths and masses that the run uses, in SI (the
     * scene's cm and g converted here once: the step converts no units) */
    double height;                         /* vehicle.height_cm: the largest deflection (9.5), m */
    double cage_diameter;                  /* vehicle.cage_diameter_cm, m */
    double cp_powered_wl, cp_unpowered_wl; /* aero.cp_*_wl_cm, m */
    double im_mass;                        /* vehicle.im_mass_g times vehicle.mass_scale, kg */
    double im_offset;                      /* vehicle.im_offset_cm, m */
    double settle_height;                  /* sim.settle_height_cm, m */
    double liftoff_height;                 /* sim.liftoff_height_cm, m */
    double skid_distance;                  /* sim.skid_distance_cm, m */
    /* base for composition, SI, body about F */
    double base_m, base_cg_F[3], base_I[9]; /* base inertia about its own CG */
    double batt_m, batt_F[3], batt_I[9];
    double wind[3];
    int n_hops;
    double hop_speed_rpm[RC_MAX_HOPS], hop_pulse_s[RC_MAX_HOPS];
    int n_faces; /* 0 ground, then obstacles */
} rc_model;

/* A contact point: vertex iv against face (0 ground, k obstacle k-1). */
typedef struct rc_contact {
    int iv, face; /* its deflections live in rc_data.x (rc_cstate) */
    int last;     /* state at its latest force evaluation, -1 before the first */
    /* outputs of the last force evaluation */
    double point[3], n[3], Fn[3], Ft[3];
    int state; /* RC_CONTACT_* */
} rc_contact;

typedef struct rc_forces {
    double F[3], M[3]; /* body axes, about CG */
    double thrust, power, current, ge;
    double rotor_tilt[2];
    double n_contacts, n_slip, n_loaded;
    double Fc_inertial[3];
    double min_clear; /* min vertex clearance to obstacles (not ground) */
    double bn_max;    /* largest signed normal series force b_n of the contacts, -inf if none */
} rc_forces;

typedef struct rc_data {
    double t;
    double *x; /* state, RC_NX_BODY + RC_NX_CONTACT * nc (rc_cstate) */
    int nc;
    /* per contact, as arrays that the force kernel reads 4 or 8 at a time:
     * its vertex from F (body axes: vert_F[iv]), and 1 while it is separated
     * with the vertex out of the face (no force until the vertex is back on
     * or in it; set and cleared between steps), else 0 */
    double cvert[3][RC_MAX_CONTACTS];
    double csep[RC_MAX_CONTACTS];
    /* per vertex: 1 while it has a ground contact (cidx[iv * n_faces] >= 0),
     * else 0, for the vectorised scan for new ground contacts */
    double vground[RC_MAX_VERTICES];
    int clear;      /* set by advance(): no vertex lies in a face it has no contact with */
    double entry_t; /* the first located vertex entry of the grid step, or NAN */
    double entry_x[RC_NX_BODY]; /* and the body state there */
    rc_contact *contact;
    int *cidx; /* nv x n_faces: index into contact[] or -1 */
    /* scratch for RK4 (no allocation inside the step) */
    double *k1, *k2, *k3, *k4, *xt, *xgood;
    double *xsave; /* the state at the start of a step, for redoing it to an entry */
    /* rotor and IM schedule of the current hop */
    int hop;
    double t_on;      /* power-on time of the current hop, +inf before */
    double t_off;     /* power-off time */
    double omega_rpm; /* rotor speed at t */
    int powered;
    double t_event; /* a schedule event a substep starts or ends at ... */
    int event_side; /* ... and which side of it times within 1 ps of it are on (-1, +1) */
    double blade_angle;
    rc_mass mass;
    rc_forces f;
} rc_data;

/* hop.c: figures of merit of one hop (rc_hop_summary) */
typedef struct rc_hop_track {
    int lifted, touched, was_powered;
    double air_start; /* start of the current airborne interval, NAN while loaded */
    double u_min, u_max, hs_min, hs_max, vh_max, climb_max; /* over that interval */
    double min_cos_spin; /* smallest cosine of the tilt while the rotor turns */
} rc_hop_track;
void rc_hop_begin(rc_hop_summary *h, rc_hop_track *k, const rc_data *d);
/* after each grid step; bn_prev: d->f.bn_max at the previous step's end, h_step the step */
void rc_hop_update(rc_hop_summary *h, rc_hop_track *k, const rc_model *m, const rc_data *d,
                   double bn_prev, double h_step);
void rc_hop_end(rc_hop_summary *h, const rc_hop_track *k, const rc_model *m, const rc_data *d,
                double charge0, int rested);

/* settle.c: the first settle's end state (rotochute.h rc_run_options) */
typedef struct rc_settle_loop { /* rc_run's own variables at that step */
    long step;
    double last_lively, last_good_t, min_clear, charge0;
    int obstacle_contact, max_contacts;
    rc_hop_summary hop0;
    rc_hop_track track;
} rc_settle_loop;
rc_settled *rc_settle_capture(const rc_model *m, const rc_data *d, const rc_settle_loop *loop);
int rc_settle_fits(const rc_settled *s, const rc_model *m); /* made for this model's hull? */
void rc_settle_restore(const rc_settled *s, rc_data *d, rc_settle_loop *loop);

/* scene.c */
void rc_params_defaults(rc_params *p);
/* s as a quoted JSON string (RFC 8259: quote, backslash and control
 * characters escaped; valid UTF-8 kept, invalid bytes as U+FFFD); malloc'd. */
char *rc_json_quote(const char *s);

/* setup.c: the model and the data of a run, also used by tests and tools */
/* The model of p; a relative vehicle.hull is found beside scene_file (NULL:
 * from the working folder), the default hull in assets_dir (NULL or "": the
 * build's RC_ASSET_DIR). RC_OK, or RC_ERR_INPUT with *err. */
int rc_model_build(rc_model *m, const rc_params *p, const char *scene_file, const char *assets_dir,
                   rc_error *err);
/* rc_model_build with the build's assets folder */
int rc_model_setup(rc_model *m, const rc_params *p, const char *scene_file, rc_error *err);
/* Allocates the state and the buffers (the state at the origin, level, at
 * rest); 0, or -1 out of memory (nothing left allocated). */
int rc_data_init(rc_data *d, const rc_model *m);
void rc_data_free(rc_data *d);
void rc_compose_at(const rc_model *m, rc_data *d, double t); /* mass properties at t */

/* mass.c */
void rc_mass_setup(rc_model *m, const rc_params *p, rc_error *err);
void rc_mass_compose(const rc_model *m, double im_mass_kg, double im_offset_m, double az_rad,
                     double pitch_rad, rc_mass *out);
int rc_mat3_inverse(const double A[9], double out[9]);

/* hull.c: the contact vertices of PATH (a CSV with columns sl_m, bl_m, wl_m).
 * 0, or -1 with err (code RC_ERR_INPUT, RC_ERR_RUNTIME when out of memory). */
int rc_hull_load(rc_model *m, const char *path, rc_error *err);

/* rotor.c */
double rc_series_eval(const rc_series *s, double t);
void rc_rotor_schedule(const rc_model *m, rc_data *d, double t);
double rc_rotor_next_event(const rc_model *m, const rc_data *d, double t);
void rc_rotor_curves(const rc_model *m, double omega_rpm, double h_m, double *thrust, double *power,
                     double *current, double *ge);

/* dynamics.c */
/* What an evaluation writes beside dx (the integrator's own evaluations
 * want none): RC_WANT_FORCES the rotor tilt into d->f, and the rotor's
 * thrust, power and current while it stands still; RC_WANT_CONTACTS each
 * contact's point, forces and state into d->contact. */
enum { RC_WANT_FORCES = 1, RC_WANT_CONTACTS = 2, RC_WANT_ALL = 3 };
/* dx = f(t, x), with the outputs WANT asks for. */
void rc_derivative(const rc_model *m, rc_data *d, double t, const double *x, double *dx,
                   unsigned want);
/* k1_ready: d->k1 already holds the derivative at (t, x) with this contact set */
void rc_step(const rc_model *m, rc_data *d, double dt, int k1_ready);
/* After rc_step from x0 (n states) over dt: the state at t + th dt, 0 <= th <= 1,
 * from the step's stages (third order), into d->x */
void rc_step_dense(rc_data *d, int n, const double *x0, double dt, double th);
void rc_quat_normalize(double q[4]);

/* contact.c */
/* Drops relaxed contacts that are clear of their face and adds vertices found
 * inside one.  Returns 0 if the set is unchanged, RC_DETECT_DROPPED if only
 * contacts that carried no force were dropped (d->k1 is compacted with the
 * state and stays valid), RC_DETECT_NEW_K1 otherwise. */
int rc_contact_detect(const rc_model *m, rc_data *d);
#define RC_DETECT_DROPPED 1
#define RC_DETECT_NEW_K1 2
/* After a step of h from state x0 to d->x: the fraction of the step (0..1]
 * at which the first vertex not in contact, or of a separated contact,
 * crossed into a face, and which (cubic Hermite on its gap and gap rate);
 * +inf when none crossed. */
double rc_contact_entry(const rc_model *m, const rc_data *d, const double *x0, double h, int *face,
                        int *iv);
/* Adds the contact of vertex iv with face (if absent), at its penetration;
 * a separated contact of that vertex (rc_data.csep) re-engages. */
int rc_contact_enter(const rc_model *m, rc_data *d, int face, int iv);
void rc_contact_forces(const rc_model *m, rc_data *d, const double *x, double *dx,
                       const double T[9], const double cg_F[3], double F_body[3], double M_body[3],
                       rc_forces *f, rc_contact *out);
double rc_face_distance(const rc_model *m, int face, const double p[3], double n[3]);

/* sleep.c: may the landed body sleep? quiet_s: how long its kinetic energy
 * has been below sim.rest_kinetic_J; d evaluated at its state (d->k1, d->f) */
int rc_body_can_sleep(const rc_model *m, const rc_data *d, double quiet_s);

/* history.c: history.csv (docs/formats.md) */
void rc_history_header(FILE *fp);
void rc_history_sample(const rc_model *m, const rc_data *d, rc_sample *s); /* the sample at d->t */
void rc_history_row(FILE *fp, const rc_sample *s);
/* v as printf("%.9g") writes it, into buf (>= 32 bytes); returns its length */
size_t rc_fmt_g9(char *buf, double v);
size_t rc_fmt_int(char *buf, int v); /* as "%d" */

/* vector helpers */
/* The contact states follow the body's as arrays of fields, one array of nc
 * per field: field f (0 s1n, 1 s2n, 2-4 s1t, 5-7 s2t, inertial) of contact i
 * is x[rc_cstate(nc, f, i)]. RK4 sees one flat vector either way; the force
 * kernel reads and writes each field 4 or 8 contacts at a time. */
static inline int rc_cstate(int nc, int f, int i)
{
    return RC_NX_BODY + f * nc + i;
}
/* The storage index of state k in contact-major order (RC_NX_BODY +
 * RC_NX_CONTACT * contact + field, the order that error messages count in). */
static inline int rc_state_slot(int k, int nc)
{
    if (k < RC_NX_BODY)
        return k;
    return rc_cstate(nc, (k - RC_NX_BODY) % RC_NX_CONTACT, (k - RC_NX_BODY) / RC_NX_CONTACT);
}

#endif
