/*
 * rotochute.h - public API of the engine library (librc_engine).
 *
 * Scene in, results out.  A scene is a resolved parameter set loaded from a
 * YAML file (docs/scene.md) and optionally overridden key by key; rc_run()
 * simulates it and fills an rc_summary, optionally writing summary.json,
 * history.csv and snapshots.rcs into a directory.  Nothing here knows about
 * rendering or reports.
 */
#ifndef ROTOCHUTE_H
#define ROTOCHUTE_H

#include <stddef.h>
#include <stdint.h>

#define RC_VERSION_STRING "0.1.0"
/* Bumped whenever a change can alter simulated numbers; sweep caches key on it. */
#define RC_ENGINE_VERSION 6
/* the default RK4 step (sim.dt_s), from the convergence study of docs/model.md */
#define RC_DEFAULT_DT_S 0.002

/* Exit / return codes shared by the library and the command line. */
enum { RC_OK = 0, RC_ERR_RUNTIME = 1, RC_ERR_INPUT = 2, RC_ERR_DIVERGED = 3 };

typedef struct rc_error {
    int code;       /* RC_ERR_* */
    char msg[1024]; /* one line: "file:line: key: what is wrong; expected ..." */
} rc_error;

typedef struct rc_scene rc_scene;

/* Loading.  Both return NULL and fill *err (code RC_ERR_INPUT) on bad input. */
rc_scene *rc_scene_load(const char *path, rc_error *err);
rc_scene *rc_scene_load_string(const char *yaml, const char *display_name, rc_error *err);
rc_scene *rc_scene_clone(const rc_scene *s); /* NULL when out of memory */
void rc_scene_free(rc_scene *s);

/* Override one key, as `--set KEY=VALUE` does ("rotor.speed_rpm", "3500").
 * Lists and tables are given in YAML flow syntax ("[[0, 0], [1, 3000]]"). */
int rc_scene_set(rc_scene *s, const char *key, const char *value, rc_error *err);
/* Parse "KEY=VALUE" and call rc_scene_set. */
int rc_scene_set_arg(rc_scene *s, const char *key_eq_value, rc_error *err);
/* The valid range and unit of a numeric scene key (docs/scene.md), for
 * command-line options that stand for one; -1 if there is no such key. */
int rc_scene_key_range(const char *key, double *min, double *max, const char **unit);
/* What rc_run checks of the scene before it writes anything (the hull
 * vertex file, the mass properties): RC_OK, or RC_ERR_INPUT with *err; lets a
 * command refuse bad input before it creates its output folder. */
int rc_scene_validate(const rc_scene *s, rc_error *err);
const char *rc_scene_name(const rc_scene *s);
/* The value of a numeric key (a number, an integer or a constant series);
 * NAN for an unknown key, a string or a table. */
double rc_scene_get_number(const rc_scene *s, const char *key);
const char *rc_scene_path(const rc_scene *s); /* NULL for string scenes */
/* The contact hull file a run of S flies, with rc_run_options.assets_dir
 * ASSETS_DIR (NULL: the build's): vehicle.hull beside the scene file (or
 * absolute), else ASSETS_DIR/hull_contact.csv. */
void rc_scene_hull_path(const rc_scene *s, const char *assets_dir, char *path, size_t cap);
/* The rows of a table key ("rotor.speed_table", "vehicle.im_pitch_deg" given
 * as [[t_s, deg], ...]): the row count, the first max rows copied to a[] and
 * b[] (the two columns); 0 for a key given as a constant or not at all; -1
 * for a key that takes no table. */
int rc_scene_get_table(const rc_scene *s, const char *key, double *a, double *b, int max);
/* The declared obstacles (not the ground): their count, and obstacle i's
 * RC_OBS_* kind and its 10 numbers as in the snapshot header (docs/formats.md);
 * -1 if i is out of range. */
int rc_scene_obstacle_count(const rc_scene *s);
int rc_scene_get_obstacle(const rc_scene *s, int i, int *kind, double p[10]);

/* All resolved parameters as canonical "key = value" lines, sorted, with
 * numbers printed round-trip exact (%.17g).  Identical text <=> identical run:
 * the sweep cache hashes it together with RC_ENGINE_VERSION. */
char *rc_scene_canonical(const rc_scene *s); /* malloc'd; NULL when out of memory */

/* Per-hop figures of merit (docs/spec.md 8.4). */
typedef struct rc_hop_summary {
    double t_on_s;           /* power on */
    double t_rest_s;         /* at rest again (or end of run) */
    double launch_pitch_deg; /* pitch (3-2-1 theta) at rest before the pulse */
    double launch_tilt_deg; /* angle of the body axis from the vertical, at rest before the pulse */
    double launch_tilt_azimuth_deg; /* toward which the top leans, from +x toward +y */
    double launch_x_m, launch_y_m, launch_alt_m;
    double max_altitude_m; /* CG above its launch height */
    double t_max_altitude_s;
    double range_m;       /* signed, inertial x, launch to rest */
    double cross_range_m; /* signed, inertial y */
    double distance_m;    /* horizontal distance launch to rest */
    double touchdown_x_m, touchdown_y_m, touchdown_t_s;
    double touchdown_speed_mps, touchdown_vertical_mps, touchdown_horizontal_mps;
    double t_liftoff_s;          /* start of the flight (docs/model.md), NAN without one */
    double flight_time_s;        /* lift-off to first touchdown */
    double touchdown_body_u_mps; /* body-axis u at touchdown */
    double peak_thrust_N, t_peak_thrust_s;
    double peak_power_W;
    double charge_mAh;                   /* integral of current over the hop */
    double hops_per_battery;             /* capacity / charge */
    double total_range_m;                /* hops x distance */
    double min_pitch_deg, max_pitch_deg; /* over the hop */
    double min_pitch_powered_deg, max_pitch_powered_deg;
    double min_body_u_mps, max_body_u_mps;                 /* body-axis u (the papers' forward
                                                     velocity) over the flight */
    double min_body_u_powered_mps, max_body_u_powered_mps; /* ... from power-on to power-off */
    double min_heading_speed_mps, max_heading_speed_mps;   /* inertial horizontal velocity along
                                                     the body heading (I_B), over the flight */
    double max_horizontal_speed_mps;   /* |inertial horizontal velocity|, over the flight */
    double max_climb_rate_mps;         /* max of -vz_inertial over the flight */
    double max_climb_rate_powered_mps; /* ... from power-on to power-off */
    double climb_rate_at_power_off_mps;
    double yaw_change_deg;        /* rest to rest */
    int landed_upright;           /* |tilt| < 30 deg at rest */
    int rested;                   /* came to rest before t_end */
    double touchdown_tilt_deg;    /* tilt (body axis from vertical) at touchdown */
    double max_landing_tilt_deg;  /* largest tilt from touchdown to rest */
    double max_tilt_spinning_deg; /* largest tilt while the rotor turns */
    int class_;                   /* RC_CLASS_*; "class" in the files */
} rc_hop_summary;

/* What a hop was (docs/model.md): no lift-off; moved along the ground without
 * a flight; flew; flew and touched down, or turned while the rotor spun,
 * beyond 90 deg of tilt. */
enum { RC_CLASS_NO_LIFTOFF = 0, RC_CLASS_SKID = 1, RC_CLASS_HOP = 2, RC_CLASS_TUMBLE = 3 };
const char *rc_hop_class_name(int c); /* "no_liftoff", "skid", "hop", "tumble" */

#define RC_MAX_HOPS 16

typedef struct rc_summary {
    int n_hops;
    rc_hop_summary hop[RC_MAX_HOPS];
    double sim_time_s;
    double wall_time_s; /* not written to files: not deterministic */
    long steps;
    int max_contacts;
    double min_obstacle_clearance_m; /* min hull-vertex distance to any declared obstacle
                                        (not the ground), +inf when none */
    int obstacle_contact;            /* any contact with a declared obstacle */
} rc_summary;

/* The state of a run at the end of its first settle (engine/settle.c). */
typedef struct rc_settled rc_settled;

/* One sample of a run, at the history rate: the values of a history.csv
 * row (docs/formats.md), at full precision (the file rounds to 9 digits). */
typedef struct rc_sample {
    double t_s;
    int hop;
    double x_m, y_m, z_m, altitude_m;   /* CG, inertial (z down); altitude = -z */
    double phi_deg, theta_deg, psi_deg; /* 3-2-1 Euler angles */
    double u_mps, v_mps, w_mps;         /* body-axis velocity */
    double vx_mps, vy_mps, vz_mps;      /* inertial velocity */
    double p_dps, q_dps, r_dps;         /* body rates */
    double rotor_speed_rpm, thrust_N, power_W, current_A, charge_mAh, ground_effect;
    double rotor_phi_deg, rotor_theta_deg; /* rotor tilt */
    double im_azimuth_deg, im_pitch_deg, im_offset_cm, im_mass_g;
    double cg_sl_cm, cg_wl_cm;
    int n_contacts, n_slip;
    double contact_force_N;
    int powered;
} rc_sample;

typedef struct rc_run_options {
    const char *out_dir; /* NULL: write nothing */
    int write_history;   /* history.csv (default on when out_dir) */
    int write_snapshots; /* snapshots.rcs */
    double history_hz;   /* 0: scene's sim.history_hz */
    double snapshot_hz;  /* 0: scene's sim.snapshot_hz (default 240) */
    int quiet;
    /* Without out_dir only (the files would lack the settle's samples):
     * settled, if not NULL, is where the first hop starts instead of
     * settling (captured from a scene with the same rc_settle_key; the same
     * bytes as a fresh settle); settle_out, if not NULL, receives the state
     * at the end of this run's first settle (or NULL; rc_settled_free). */
    const rc_settled *settled;
    rc_settled **settle_out;
    struct rc_contact_log *contact_log; /* NULL, or filled per step (events.h) */
    /* NULL, or called with every sample history.csv would hold (at
     * history_hz, with or without out_dir; a run with it flies its own
     * settle: settled and settle_out are ignored).  user is passed back. */
    void (*on_sample)(const rc_sample *s, void *user);
    void *user;
    /* The folder of the default contact hull (hull_contact.csv) for a scene
     * without vehicle.hull; NULL or "": the build's assets folder. The
     * library reads no environment variable: the command line passes
     * $ROTOCHUTE_ASSETS here. */
    const char *assets_dir;
} rc_run_options;

/* What the first settle depends on: the scene's canonical text without the
 * keys that act only from power-on (engine/settle.c). Two scenes with the
 * same key settle identically. malloc'd; NULL on failure. */
char *rc_settle_key(const rc_scene *s);
void rc_settled_free(rc_settled *s);

/* What rc_run with these options checks of the scene before it writes
 * anything (rc_scene_validate with opt's assets_dir); opt may be NULL. */
int rc_run_validate(const rc_scene *s, const rc_run_options *opt, rc_error *err);

/* Simulate.  Returns RC_OK, or RC_ERR_* with *err filled.  With out_dir,
 * every file is written under a temporary name and renamed when complete;
 * on failure nothing that looks complete is left. */
int rc_run(const rc_scene *s, const rc_run_options *opt, rc_summary *sum, rc_error *err);

/* Summary fields by name, for CSV/JSON writers: hop-1 values of
 * rc_hop_summary under the names of docs/formats.md ("max_altitude_m", ...). */
typedef struct rc_summary_field {
    const char *name;
    size_t offset; /* into rc_hop_summary; doubles unless is_int */
    int is_int;    /* 1: an int; RC_FIELD_CLASS: an int written as rc_hop_class_name() */
} rc_summary_field;
#define RC_FIELD_CLASS 2
const rc_summary_field *rc_summary_fields(size_t *n);

/* JSON text of a summary plus the scene's resolved parameters, malloc'd; NULL when
 * out of memory (nothing partial). */
char *rc_summary_json(const rc_scene *s, const rc_summary *sum);

/* The numbers of SUM that rc_summary_json writes as null, one log line each
 * ("summary.json: KEY is not finite (inf: no obstacle); written as null"), for
 * the caller to print (the library prints nothing); "" when all are finite,
 * NULL when out of memory. malloc'd. */
char *rc_summary_nulls(const rc_summary *sum);

#endif
