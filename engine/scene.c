/*
 * scene.c - the scene schema, YAML loading (libyaml), --set overrides and the
 * canonical parameter text.  docs/scene.md is generated from the schema
 * (`rotochute run --schema`), so the two cannot drift apart.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "model.h"
#include "yaml_doc.h"
#include "snapshot.h"
#include "rc_sb.h"

#define P(f) offsetof(rc_params, f)
#define NO NAN

/* Every key a scene may hold. Sorted by key (canonical order). */
/* The schema is a table: one key a line. */
/* clang-format off */
static const rc_key schema[] = {
    {"aero.cd_powered", RC_T_NUM, P(cd_powered), 1.0, 0, 10, "-", "body drag coefficient while the motor is powered"},
    {"aero.cd_unpowered", RC_T_NUM, P(cd_unpowered), 0.6, 0, 10, "-", "body drag coefficient unpowered"},
    {"aero.state_source", RC_T_STR, P(aero_state_source), NO, 0, 0, "-", "what switches C_D and the CP between their powered and unpowered values: 'power' (the motor switch, default) or 'rotor' (the rotor turning)"},
    {"aero.clp", RC_T_NUM, P(clp), -0.3, -10, 10, "-", "roll damping coefficient C_lp"},
    {"aero.cmq", RC_T_NUM, P(cmq), -0.3, -10, 10, "-", "pitch damping coefficient C_mq"},
    {"aero.cnr", RC_T_NUM, P(cnr), -0.3, -10, 10, "-", "yaw damping coefficient C_nr"},
    {"aero.ref_diameter_cm", RC_T_NUM, P(ref_diameter_cm), 25.4, 0.1, 1000, "cm", "aero reference length D (S = pi D^2 / 4)"},
    {"aero.rho_kgpm3", RC_T_NUM, P(rho), 1.225, 0, 100, "kg/m^3", "air density"},
    {"base.cg_sl_cm", RC_T_NUM, P(base_cg_sl_cm), 0.0, -30, 30, "cm", "base vehicle (no IM, no battery) CG station line"},
    {"base.cg_wl_cm", RC_T_NUM, P(base_cg_wl_cm), 19.30, 0, 25.4, "cm", "base vehicle CG water line"},
    {"base.ixx_gcm2", RC_T_NUM, P(base_ixx), 2800, 0, 1e7, "g cm^2", "base vehicle Ixx about its CG"},
    {"base.ixz_gcm2", RC_T_NUM, P(base_ixz), 0, -1e7, 1e7, "g cm^2", "base vehicle Ixz (tensor element) about its CG"},
    {"base.iyy_gcm2", RC_T_NUM, P(base_iyy), 3000, 0, 1e7, "g cm^2", "base vehicle Iyy about its CG"},
    {"base.izz_gcm2", RC_T_NUM, P(base_izz), 700, 0, 1e7, "g cm^2", "base vehicle Izz about its CG"},
    {"base.mass_g", RC_T_NUM, P(base_mass_g), 64.6, 1, 1e5, "g", "base vehicle mass (no IM, no battery)"},
    {"battery.kxx_cm2", RC_T_NUM, P(battery_kxx_cm2), 0, -1e4, 1e4, "cm^2", "battery own inertia Ixx per gram"},
    {"battery.kyy_cm2", RC_T_NUM, P(battery_kyy_cm2), 0, -1e4, 1e4, "cm^2", "battery own inertia Iyy per gram"},
    {"battery.kzz_cm2", RC_T_NUM, P(battery_kzz_cm2), 0, -1e4, 1e4, "cm^2", "battery own inertia Izz per gram"},
    {"battery.sl_cm", RC_T_NUM, P(battery_sl_cm), 0, -30, 30, "cm", "battery mass centre station line"},
    {"battery.wl_cm", RC_T_NUM, P(battery_wl_cm), 24.4, 0, 25.4, "cm", "battery mass centre water line"},
    {"contact.c1n_Nspm", RC_T_NUM, P(c1n), 0.5, 1e-6, 1e4, "N s/m", "body-side normal damper per vertex"},
    {"contact.c1t_Nspm", RC_T_NUM, P(c1t), 0.5, 1e-6, 1e4, "N s/m", "body-side tangential damper per vertex"},
    {"contact.c2n_Nspm", RC_T_NUM, P(c2n), 0.5, 1e-6, 1e4, "N s/m", "ground-side normal damper per vertex"},
    {"contact.c2t_Nspm", RC_T_NUM, P(c2t), 0.5, 1e-6, 1e4, "N s/m", "ground-side tangential damper per vertex"},
    {"contact.k1n_Npm", RC_T_NUM, P(k1n), 212, 1e-6, 1e7, "N/m", "body-side normal spring per vertex"},
    {"contact.k1t_Npm", RC_T_NUM, P(k1t), 212, 1e-6, 1e7, "N/m", "body-side tangential spring per vertex"},
    {"contact.k2n_Npm", RC_T_NUM, P(k2n), 120, 1e-6, 1e7, "N/m", "ground-side normal spring per vertex"},
    {"contact.k2t_Npm", RC_T_NUM, P(k2t), 120, 1e-6, 1e7, "N/m", "ground-side tangential spring per vertex"},
    {"contact.mu", RC_T_NUM, P(mu), 3.0, 0, 100, "-", "friction coefficient"},
    {"name", RC_T_STR, P(name), NO, 0, 0, "-", "scene name (default: the file name)"},
    {"obstacles", RC_T_OBSTACLES, P(n_obstacles), NO, 0, 0, "-", "list of {type: plane|box|cylinder, ...} (docs/scene.md)"},
    {"rotor.current_coeff_A", RC_T_NUM, P(current_coeff_A), 0, 0, 1e3, "A", "current k_I at 1000 r/min: I = k_I (Omega/1000)^n_I; 0 = P / V"},
    {"rotor.current_ge_gain", RC_T_NUM, P(current_ge_gain), 0, -0.95, 10, "-", "current height factor a_I: I = k_I (Omega/1000)^n_I (1 + a_I g(h)), g the thrust's ground-effect shape (exp(-h / (b R)) or capped)"},
    {"rotor.current_exp", RC_T_NUM, P(current_exp), 2.0, 0, 10, "-", "current exponent n_I"},
    {"rotor.ge_gain", RC_T_NUM, P(ge_gain), 0.35, 0, 10, "-", "thrust ground effect: G = 1 + a exp(-h / (b R)), a"},
    {"rotor.ge_model", RC_T_STR, P(ge_model), NO, 0, 0, "-", "ground-effect form: 'exp' (1 + a exp(-h / (b R)), default) or 'capped' (1 + a (1 - h / (b R))^2 below b R, 1 above)"},
    {"rotor.ge_length", RC_T_NUM, P(ge_length), 0.8, 0.01, 100, "-", "thrust ground effect decay length b (rotor radii)"},
    {"rotor.gyro", RC_T_INT, P(rotor_gyro), 0, 0, 1, "-", "must be 0: the coaxial rotors' torque and gyroscopic moments cancel (docs/spec.md 5.5); 1 is refused"},
    {"rotor.lag_tau_s", RC_T_NUM, P(lag_tau_s), 0.17, 0, 100, "s", "rotor lag time constant (0 = disc follows the shaft)"},
    {"rotor.power_coeff_W", RC_T_NUM, P(power_coeff_W), 0.6, 0, 1e4, "W", "power k_P at 1000 r/min: P = k_P (Omega/1000)^n_P G_P(h)"},
    {"rotor.power_exp", RC_T_NUM, P(power_exp), 3.0, 0, 10, "-", "power exponent n_P"},
    {"rotor.power_ge_gain", RC_T_NUM, P(power_ge_gain), 0.0, -1, 10, "-", "power ground-effect gain a_P (same decay length as thrust)"},
    {"rotor.power_ge_length", RC_T_NUM, P(power_ge_length), 0.8, 0.01, 100, "-", "power ground effect decay length (rotor radii)"},
    {"rotor.pulse_definition", RC_T_STR, P(pulse_definition), NO, 0, 0, "-", "'profile': pulse_s spans ramp up, hold and ramp down (default); 'powered': power on for pulse_s"},
    {"rotor.pulse_s", RC_T_NUM, P(pulse_s), 1.0, 0, 3600, "s", "pulse width"},
    {"rotor.pulses", RC_T_TABLE, P(pulses), NO, 0, 20000, "[r/min, s]", "several hops: [[speed_rpm, pulse_s], ...], each after coming to rest"},
    {"rotor.radius_cm", RC_T_NUM, P(rotor_radius_cm), 10.6, 0.1, 100, "cm", "rotor radius"},
    {"rotor.ramp_rpm_per_s", RC_T_NUM, P(ramp_rpm_per_s), 12000, 1, 1e7, "r/min/s", "spin-up and spin-down rate"},
    {"rotor.speed_rpm", RC_T_NUM, P(speed_rpm), 3000, 0, 20000, "r/min", "rotor speed held during the pulse"},
    {"rotor.speed_table", RC_T_SERIES, P(speed_table), NO, 0, 20000, "[s, r/min]", "rotor speed history [[t_s, rpm], ...] from power-on (replaces the trapezoid)"},
    {"rotor.thrust_coeff_N_per_rpm2", RC_T_NUM, P(thrust_coeff), 1.4e-7, 0, 1, "N/(r/min)^2", "thrust out of ground effect T = k_T Omega^2"},
    {"sim.dt_s", RC_T_NUM, P(dt_s), RC_DEFAULT_DT_S, 1e-6, 0.01, "s", "RK4 step; steps also end where a vertex enters a face (convergence study: docs/model.md)"},
    {"sim.gravity_mps2", RC_T_NUM, P(gravity), 9.81, 0, 100, "m/s^2", "gravity"},
    {"sim.history_hz", RC_T_NUM, P(history_hz), 100, 1, 1e5, "Hz", "history.csv sample rate"},
    {"sim.hop_wait_s", RC_T_NUM, P(hop_wait_s), 1.0, 0, 3600, "s", "wait at rest between hops"},
    {"sim.initial_pitch_deg", RC_T_NUM, P(initial_pitch_deg), NO, -180, 180, "deg", "initial pitch; default: the elastic rest attitude on the ground"},
    {"sim.initial_roll_deg", RC_T_NUM, P(initial_roll_deg), NO, -180, 180, "deg", "initial roll; default: the elastic rest attitude"},
    {"sim.initial_x_m", RC_T_NUM, P(initial_x_m), 0, -1e6, 1e6, "m", "initial CG x"},
    {"sim.initial_y_m", RC_T_NUM, P(initial_y_m), 0, -1e6, 1e6, "m", "initial CG y"},
    {"sim.initial_z_m", RC_T_NUM, P(initial_z_m), NO, -1e6, 1e6, "m", "initial CG z (down); default: lowest vertex settle_height_cm above the ground"},
    {"sim.initial_vx_mps", RC_T_NUM, P(initial_vx_mps), 0, -100, 100, "m/s", "initial CG velocity, inertial x"},
    {"sim.initial_vy_mps", RC_T_NUM, P(initial_vy_mps), 0, -100, 100, "m/s", "initial CG velocity, inertial y"},
    {"sim.initial_vz_mps", RC_T_NUM, P(initial_vz_mps), 0, -100, 100, "m/s", "initial CG velocity, inertial z (down)"},
    {"sim.initial_yaw_deg", RC_T_NUM, P(initial_yaw_deg), 0, -360, 360, "deg", "initial heading of I_B from +x"},
    {"sim.liftoff_height_cm", RC_T_NUM, P(liftoff_height_cm), 1.0, 0, 100, "cm", "lift-off: every contact unloaded while the CG is this far above its launch height, or ..."},
    {"sim.liftoff_min_s", RC_T_NUM, P(liftoff_min_s), 0.05, 0, 10, "s", "... for at least this long (shorter unloadings are not a flight)"},
    {"sim.rest_kinetic_J", RC_T_NUM, P(rest_kinetic_J), 2e-5, 0, 1e3, "J", "a hop is over when the kinetic energy stays below this (about 1 deg of rocking left)"},
    {"sim.rest_rate_dps", RC_T_NUM, P(rest_rate_dps), 2.0, 0, 1e4, "deg/s", "at rest (before a pulse): body rate below this"},
    {"sim.rest_speed_mps", RC_T_NUM, P(rest_speed_mps), 0.005, 0, 100, "m/s", "at rest (before a pulse): CG speed below this"},
    {"sim.rest_time_s", RC_T_NUM, P(rest_time_s), 0.2, 0, 100, "s", "at rest (before a pulse): for this long"},
    {"sim.rest_window_s", RC_T_NUM, P(rest_window_s), 1.0, 0, 100, "s", "a hop is over after this long below sim.rest_kinetic_J"},
    {"sim.settle_height_cm", RC_T_NUM, P(settle_height_cm), 0.2, 0, 100, "cm", "initial clearance of the lowest vertex"},
    {"sim.skid_distance_cm", RC_T_NUM, P(skid_distance_cm), 1.0, 0, 1e4, "cm", "a hop without lift-off that moves the CG this far, launch to rest, is a skid (else no_liftoff)"},
    {"sim.sleep_at_rest", RC_T_INT, P(sleep_at_rest), 1, 0, 1, "-", "1: skip integration while at rest and unpowered (state is held)"},
    {"sim.snapshot_hz", RC_T_NUM, P(snapshot_hz), 240, 1, 1e5, "Hz", "snapshot stream rate"},
    {"sim.t_end_s", RC_T_NUM, P(t_end_s), 120, 0, 1e5, "s", "stop the run here even if not at rest"},
    {"sim.t_on_s", RC_T_NUM, P(t_on_s), 2.0, 0, 1e5, "s", "earliest power-on of the first hop (after settling)"},
    {"vehicle.battery_mAh", RC_T_NUM, P(battery_mAh), 250, 1, 1e6, "mAh", "battery capacity (250/300/480 give 13.7/19.8/24.6 g)"},
    {"vehicle.battery_mass_g", RC_T_NUM, P(battery_mass_g), NO, 0, 1e4, "g", "battery mass (default: from the capacity table)"},
    {"vehicle.battery_voltage_V", RC_T_NUM, P(battery_voltage_V), 7.4, 0.1, 1000, "V", "battery voltage"},
    {"vehicle.cage_diameter_cm", RC_T_NUM, P(cage_diameter_cm), 24.8, 1, 1000, "cm", "max cage diameter"},
    {"vehicle.cg_bl_cm", RC_T_NUM, P(cg_bl_cm), NO, -30, 30, "cm", "composite CG butt line (with cg_sl_cm, cg_wl_cm, mass_g, i*: composite given directly)"},
    {"vehicle.cg_sl_cm", RC_T_NUM, P(cg_sl_cm), NO, -30, 30, "cm", "composite CG station line"},
    {"vehicle.cg_wl_cm", RC_T_NUM, P(cg_wl_cm), NO, 0, 25.4, "cm", "composite CG water line"},
    {"vehicle.composite_battery_mAh", RC_T_NUM, P(ref_battery_mAh), NO, 1, 1e6, "mAh", "battery the composite values include (default: the scene's own)"},
    {"vehicle.composite_im_azimuth_deg", RC_T_NUM, P(ref_im_azimuth_deg), NO, -720, 720, "deg", "IM azimuth the composite values include"},
    {"vehicle.composite_im_mass_g", RC_T_NUM, P(ref_im_mass_g), NO, 0, 1000, "g", "IM mass the composite values include"},
    {"vehicle.composite_im_offset_cm", RC_T_NUM, P(ref_im_offset_cm), NO, 0, 12, "cm", "IM offset the composite values include"},
    {"vehicle.composite_im_pitch_deg", RC_T_NUM, P(ref_im_pitch_deg), NO, -90, 90, "deg", "IM pitch the composite values include"},
    {"vehicle.cp_powered_wl_cm", RC_T_NUM, P(cp_powered_wl_cm), 16.0, 0, 25.4, "cm", "centre of pressure WL, powered"},
    {"vehicle.cp_unpowered_wl_cm", RC_T_NUM, P(cp_unpowered_wl_cm), 19.0, 0, 25.4, "cm", "centre of pressure WL, unpowered"},
    {"vehicle.height_cm", RC_T_NUM, P(height_cm), 25.4, 1, 1000, "cm", "overall height (F to cushion bottom)"},
    {"vehicle.hub_wl_cm", RC_T_NUM, P(hub_wl_cm), 12.7, 0, 25.4, "cm", "rotor hub R water line"},
    {"vehicle.hull", RC_T_STR, P(hull), NO, 0, 0, "-", "contact vertex file (default hull_contact.csv in the asset directory)"},
    {"vehicle.im_azimuth_deg", RC_T_SERIES, P(im_azimuth_deg), 0, -720, 720, "deg", "IM azimuth about K_B from I_B: number or [[t_s, deg], ...] from power-on"},
    {"vehicle.im_mass_g", RC_T_NUM, P(im_mass_g), 0, 0, 1000, "g", "internal mass"},
    {"vehicle.im_offset_cm", RC_T_NUM, P(im_offset_cm), 0, 0, 12, "cm", "IM distance from the pivot S"},
    {"vehicle.im_pitch_deg", RC_T_SERIES, P(im_pitch_deg), 0, -90, 90, "deg", "IM pitch about J_B: number or [[t_s, deg], ...]"},
    {"vehicle.ixx_gcm2", RC_T_NUM, P(ixx), NO, 0, 1e7, "g cm^2", "composite Ixx about the CG"},
    {"vehicle.ixy_gcm2", RC_T_NUM, P(ixy), NO, -1e7, 1e7, "g cm^2", "composite Ixy (tensor element)"},
    {"vehicle.ixz_gcm2", RC_T_NUM, P(ixz), NO, -1e7, 1e7, "g cm^2", "composite Ixz (tensor element: -sum m x z)"},
    {"vehicle.iyy_gcm2", RC_T_NUM, P(iyy), NO, 0, 1e7, "g cm^2", "composite Iyy"},
    {"vehicle.iyz_gcm2", RC_T_NUM, P(iyz), NO, -1e7, 1e7, "g cm^2", "composite Iyz (tensor element)"},
    {"vehicle.izz_gcm2", RC_T_NUM, P(izz), NO, 0, 1e7, "g cm^2", "composite Izz"},
    {"vehicle.mass_g", RC_T_NUM, P(mass_g), NO, 1, 1e5, "g", "composite mass (with the battery and IM of composite_*)"},
    {"vehicle.mass_scale", RC_T_NUM, P(mass_scale), 1.0, 0.05, 20, "-", "scales every mass and inertia (CG fixed), C3 mass study"},
    {"vehicle.pivot_wl_cm", RC_T_NUM, P(pivot_wl_cm), 22.0, 0, 25.4, "cm", "IM pivot S water line"},
    {"wind.azimuth_deg", RC_T_NUM, P(wind_azimuth_deg), 0, -360, 360, "deg", "direction the wind blows toward, 0 = +x, 90 = +y"},
    {"wind.down_mps", RC_T_NUM, P(wind_down_mps), 0, -50, 50, "m/s", "vertical wind, positive down"},
    {"wind.speed_mps", RC_T_NUM, P(wind_speed_mps), 0, 0, 100, "m/s", "horizontal wind speed"},
};
/* clang-format on */
#define NKEYS (sizeof schema / sizeof schema[0])

const rc_key *rc_schema(size_t *n)
{
    *n = NKEYS;
    return schema;
}

static const rc_key *find_key(const char *k, size_t *idx)
{
    for (size_t i = 0; i < NKEYS; i++)
        if (!strcmp(schema[i].key, k)) {
            if (idx)
                *idx = i;
            return &schema[i];
        }
    return NULL;
}

int rc_scene_key_range(const char *key, double *min, double *max, const char **unit)
{
    const rc_key *k = find_key(key, NULL);
    if (!k || (k->type != RC_T_NUM && k->type != RC_T_INT))
        return -1;
    *min = k->min;
    *max = k->max;
    *unit = k->unit;
    return 0;
}

void rc_params_defaults(rc_params *p)
{
    memset(p, 0, sizeof *p);
    for (size_t i = 0; i < NKEYS; i++) {
        const rc_key *k = &schema[i];
        char *base = (char *)p + k->offset;
        switch (k->type) {
        case RC_T_NUM:
            *(double *)base = k->def;
            break;
        case RC_T_INT:
            *(int *)base = (int)k->def;
            break;
        case RC_T_SERIES:
        case RC_T_TABLE:
            ((rc_series *)base)->value = isnan(k->def) ? 0 : k->def;
            ((rc_series *)base)->n = 0;
            break;
        default:
            break;
        }
    }
    strcpy(p->pulse_definition, "profile");
    strcpy(p->ge_model, "exp");
    strcpy(p->aero_state_source, "power");
}

/* ---- errors ------------------------------------------------------------ */
typedef struct ctx {
    rc_scene *s;
    const char *file; /* for messages; NULL for a --set value */
    rc_error *err;
    int depth;
    const yaml_node_t *seen[NKEYS]; /* where this file gave each key (rotor.x and rotor: {x}) */
} ctx;

/* every message through the one helper: "FILE:LINE: KEY: what is wrong; expected ..." */
#define fail(c, n, key, ...) rc_yaml_fail((c)->err, (c)->file, n, key, __VA_ARGS__)

static void expect_text(const rc_key *k, char *buf, size_t n)
{
    switch (k->type) {
    case RC_T_NUM:
        snprintf(buf, n, "a number in [%g, %g] %s", k->min, k->max, k->unit);
        break;
    case RC_T_INT:
        snprintf(buf, n, "an integer in [%g, %g]", k->min, k->max);
        break;
    case RC_T_STR:
        snprintf(buf, n, "a string");
        break;
    case RC_T_SERIES:
        snprintf(buf, n,
                 "a number or a table [[t_s, value], ...] with rising t and values in [%g, %g] %s",
                 k->min, k->max, k->unit);
        break;
    case RC_T_TABLE:
        snprintf(buf, n, "a list of pairs %s", k->unit);
        break;
    case RC_T_OBSTACLES:
        snprintf(buf, n, "a list of obstacles {type: plane|box|cylinder, ...}");
        break;
    }
}

static int parse_number(const yaml_node_t *n, double *out)
{
    if (n->type != YAML_SCALAR_NODE)
        return -1;
    const char *s = (const char *)n->data.scalar.value;
    if (!*s)
        return -1;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (*end || errno || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static const char *node_text(const yaml_node_t *n)
{
    if (n->type == YAML_SCALAR_NODE)
        return (const char *)n->data.scalar.value;
    if (n->type == YAML_SEQUENCE_NODE)
        return "a list";
    return "a mapping";
}

static int parse_pairs(ctx *c, yaml_document_t *doc, yaml_node_t *n, const rc_key *k,
                       rc_series *out, int check_t)
{
    char exp[256];
    expect_text(k, exp, sizeof exp);
    int cnt = 0;
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
         it++) {
        yaml_node_t *row = yaml_document_get_node(doc, *it);
        if (row->type != YAML_SEQUENCE_NODE ||
            row->data.sequence.items.top - row->data.sequence.items.start != 2)
            return fail(c, row, k->key, "row %d is not a pair; expected %s", cnt + 1, exp);
        double a, b;
        yaml_node_t *na = yaml_document_get_node(doc, row->data.sequence.items.start[0]);
        yaml_node_t *nb = yaml_document_get_node(doc, row->data.sequence.items.start[1]);
        if (parse_number(na, &a) || parse_number(nb, &b))
            return fail(c, row, k->key, "row %d holds a non-number; expected %s", cnt + 1, exp);
        if (cnt >= RC_SERIES_MAX)
            return fail(c, row, k->key, "more than %d rows; expected at most %d", RC_SERIES_MAX,
                        RC_SERIES_MAX);
        if (check_t) {
            if (cnt > 0 && !(a > out->t[cnt - 1]))
                return fail(c, row, k->key, "row %d: time %g does not rise; expected %s", cnt + 1,
                            a, exp);
            if (b < k->min || b > k->max)
                return fail(c, row, k->key, "row %d: value %g out of range; expected %s", cnt + 1,
                            b, exp);
        } else if (a < 0 || b < 0 || a > 20000 || b > 3600) {
            return fail(c, row, k->key,
                        "row %d: (%g, %g) out of range; expected %s with speed in [0, 20000] r/min "
                        "and pulse in [0, 3600] s",
                        cnt + 1, a, b, exp);
        }
        out->t[cnt] = a;
        out->v[cnt] = b;
        cnt++;
    }
    if (cnt == 0)
        return fail(c, n, k->key, "empty table; expected %s", exp);
    out->n = cnt;
    return 0;
}

/* obstacle coordinates and sizes, as the initial position sim.initial_*_m */
#define RC_OBSTACLE_MAX_M 1e6

static int get_vec3(ctx *c, yaml_document_t *doc, yaml_node_t *n, const char *key, double v[3])
{
    if (n->type != YAML_SEQUENCE_NODE ||
        n->data.sequence.items.top - n->data.sequence.items.start != 3)
        return fail(c, n, key,
                    "not a list of three; expected a list of three numbers [x, y, z] in metres");
    for (int i = 0; i < 3; i++)
        if (parse_number(yaml_document_get_node(doc, n->data.sequence.items.start[i]), &v[i]) ||
            fabs(v[i]) > RC_OBSTACLE_MAX_M)
            return fail(c, n, key,
                        "a coordinate is not a number within %g m; expected a list of three "
                        "numbers [x, y, z] in metres",
                        RC_OBSTACLE_MAX_M);
    return 0;
}

static int parse_obstacle(ctx *c, yaml_document_t *doc, yaml_node_t *n, rc_obstacle *o)
{
    const char *key = "obstacles";
    if (n->type != YAML_MAPPING_NODE)
        return fail(c, n, key,
                    "an obstacle is not a mapping; expected {type: plane|box|cylinder, ...}");
    const char *type = NULL;
    for (yaml_node_pair_t *pr = n->data.mapping.pairs.start; pr < n->data.mapping.pairs.top; pr++) {
        yaml_node_t *kn = yaml_document_get_node(doc, pr->key);
        yaml_node_t *vn = yaml_document_get_node(doc, pr->value);
        if (!strcmp((char *)kn->data.scalar.value, "type") && vn->type == YAML_SCALAR_NODE)
            type = (const char *)vn->data.scalar.value;
    }
    if (!type)
        return fail(c, n, key, "obstacle without a type; expected type: plane, box or cylinder");
    memset(o, 0, sizeof *o);
    int have = 0, need;
    if (!strcmp(type, "plane")) {
        o->kind = RC_OBS_PLANE;
        need = 2;
    } else if (!strcmp(type, "box")) {
        o->kind = RC_OBS_BOX;
        need = 2;
    } else if (!strcmp(type, "cylinder")) {
        o->kind = RC_OBS_CYLINDER;
        need = 4;
    } else
        return fail(c, n, key, "unknown obstacle type '%s'; expected plane, box or cylinder", type);
    for (yaml_node_pair_t *pr = n->data.mapping.pairs.start; pr < n->data.mapping.pairs.top; pr++) {
        yaml_node_t *kn = yaml_document_get_node(doc, pr->key);
        yaml_node_t *vn = yaml_document_get_node(doc, pr->value);
        const char *k = (const char *)kn->data.scalar.value;
        char full[128];
        snprintf(full, sizeof full, "obstacles.%s.%s", type, k);
        double d;
        if (!strcmp(k, "type"))
            continue;
        if (o->kind == RC_OBS_PLANE && !strcmp(k, "point_m")) {
            if (get_vec3(c, doc, vn, full, o->p))
                return -1;
            have++;
        } else if (o->kind == RC_OBS_PLANE && !strcmp(k, "normal")) {
            if (get_vec3(c, doc, vn, full, o->p + 3))
                return -1;
            double l = sqrt(rc_dot(o->p + 3, o->p + 3));
            if (!(l > 0))
                return fail(c, vn, full, "zero normal; expected a non-zero vector");
            for (int i = 3; i < 6; i++)
                o->p[i] /= l;
            have++;
        } else if (o->kind == RC_OBS_PLANE && !strcmp(k, "half_extent_m")) {
            if (parse_number(vn, &o->p[6]) || o->p[6] < 0 || o->p[6] > RC_OBSTACLE_MAX_M)
                return fail(c, vn, full,
                            "not a number in range; expected a number in [0, %g] m (0 = infinite)",
                            RC_OBSTACLE_MAX_M);
        } else if (o->kind == RC_OBS_BOX && !strcmp(k, "center_m")) {
            if (get_vec3(c, doc, vn, full, o->p))
                return -1;
            have++;
        } else if (o->kind == RC_OBS_BOX && !strcmp(k, "half_m")) {
            if (get_vec3(c, doc, vn, full, o->p + 3))
                return -1;
            if (!(o->p[3] > 0 && o->p[4] > 0 && o->p[5] > 0))
                return fail(c, vn, full,
                            "a half size is not positive; expected three half sizes > 0 in m");
            have++;
        } else if (o->kind == RC_OBS_CYLINDER &&
                   (!strcmp(k, "x_m") || !strcmp(k, "y_m") || !strcmp(k, "radius_m") ||
                    !strcmp(k, "height_m") || !strcmp(k, "base_z_m"))) {
            int slot = !strcmp(k, "x_m")        ? 0
                       : !strcmp(k, "y_m")      ? 1
                       : !strcmp(k, "radius_m") ? 2
                       : !strcmp(k, "height_m") ? 3
                                                : 4;
            if (parse_number(vn, &d) || ((slot == 2 || slot == 3) && !(d > 0)) ||
                fabs(d) > RC_OBSTACLE_MAX_M)
                return fail(c, vn, full, "not a number in range; expected a number%s within %g m",
                            (slot == 2 || slot == 3) ? " > 0" : "", RC_OBSTACLE_MAX_M);
            o->p[slot] = d;
            if (slot < 4)
                have++;
        } else {
            return fail(c, kn, full, "unknown key; expected %s",
                        o->kind == RC_OBS_PLANE ? "point_m, normal, half_extent_m"
                        : o->kind == RC_OBS_BOX ? "center_m, half_m"
                                                : "x_m, y_m, radius_m, height_m, base_z_m");
        }
    }
    if (have < need)
        return fail(c, n, key, "%s obstacle is missing keys; expected %s", type,
                    o->kind == RC_OBS_PLANE ? "point_m and normal"
                    : o->kind == RC_OBS_BOX ? "center_m and half_m"
                                            : "x_m, y_m, radius_m and height_m");
    return 0;
}

static int apply_value(ctx *c, yaml_document_t *doc, const char *key, yaml_node_t *n)
{
    size_t idx;
    const rc_key *k = find_key(key, &idx);
    if (!k) {
        /* suggest the section's keys */
        char sect[64] = "";
        const char *dot = strchr(key, '.');
        if (dot && (size_t)(dot - key) + 1 < sizeof sect) {
            memcpy(sect, key, (size_t)(dot - key + 1));
            sect[dot - key + 1] = 0;
        }
        char list[400] = "";
        size_t used = 0;
        for (size_t i = 0; i < NKEYS && sect[0]; i++)
            if (!strncmp(schema[i].key, sect, strlen(sect)) && used + 40 < sizeof list)
                used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", used ? ", " : "",
                                         schema[i].key + strlen(sect));
        if (list[0])
            return fail(c, n, key, "unknown key; expected one of %s under '%.*s'", list,
                        (int)strlen(sect) - 1, sect);
        return fail(c, n, key,
                    "unknown key; expected a section (vehicle, rotor, aero, contact, wind, sim, "
                    "base, battery, obstacles) or name");
    }
    char exp[256];
    expect_text(k, exp, sizeof exp);
    char *base = (char *)&c->s->p + k->offset;
    double v;
    switch (k->type) {
    case RC_T_NUM:
    case RC_T_INT:
        if (parse_number(n, &v))
            return fail(c, n, key, "'%s' is not a number; expected %s", node_text(n), exp);
        if (v < k->min || v > k->max || (k->type == RC_T_INT && v != floor(v)))
            return fail(c, n, key, "%g is out of range; expected %s", v, exp);
        if (!strcmp(key, "rotor.gyro") && v != 0)
            return fail(c, n, key,
                        "%g: the rotors' torque and gyroscopic moments are not modelled (no rotor "
                        "inertia or speed difference of the coaxial pair is published); expected 0 "
                        "(they cancel, docs/spec.md 5.5)",
                        v);
        if (!strcmp(key, "sim.dt_s") && !(v > 0))
            return fail(c, n, key, "%g is not positive; expected dt > 0", v);
        if (k->type == RC_T_NUM)
            *(double *)base = v;
        else
            *(int *)base = (int)v;
        break;
    case RC_T_STR:
        if (n->type != YAML_SCALAR_NODE)
            return fail(c, n, key, "%s; expected a string", node_text(n));
        if (strlen((char *)n->data.scalar.value) >= RC_STR_MAX)
            return fail(c, n, key, "longer than %d characters; expected at most %d", RC_STR_MAX - 1,
                        RC_STR_MAX - 1);
        if (!strcmp(key, "rotor.pulse_definition") &&
            strcmp((char *)n->data.scalar.value, "profile") &&
            strcmp((char *)n->data.scalar.value, "powered"))
            return fail(c, n, key, "'%s'; expected 'profile' or 'powered'", node_text(n));
        if (!strcmp(key, "aero.state_source") && strcmp((char *)n->data.scalar.value, "power") &&
            strcmp((char *)n->data.scalar.value, "rotor"))
            return fail(c, n, key, "'%s'; expected 'power' or 'rotor'", node_text(n));
        if (!strcmp(key, "rotor.ge_model") && strcmp((char *)n->data.scalar.value, "exp") &&
            strcmp((char *)n->data.scalar.value, "capped"))
            return fail(c, n, key, "'%s'; expected 'exp' or 'capped'", node_text(n));
        strcpy(base, (char *)n->data.scalar.value);
        break;
    case RC_T_SERIES: {
        rc_series *s = (rc_series *)base;
        if (n->type == YAML_SCALAR_NODE) {
            if (!strcmp(key, "rotor.speed_table"))
                return fail(c, n, key, "'%s' is a single value; expected %s", node_text(n), exp);
            if (parse_number(n, &v))
                return fail(c, n, key, "'%s' is not a number; expected %s", node_text(n), exp);
            if (v < k->min || v > k->max)
                return fail(c, n, key, "%g is out of range; expected %s", v, exp);
            s->value = v;
            s->n = 0;
        } else if (n->type == YAML_SEQUENCE_NODE) {
            rc_series tmp = *s;
            if (parse_pairs(c, doc, n, k, &tmp, 1))
                return -1;
            *s = tmp;
        } else
            return fail(c, n, key, "%s; expected %s", node_text(n), exp);
        break;
    }
    case RC_T_TABLE: {
        rc_series tmp;
        memset(&tmp, 0, sizeof tmp);
        if (n->type != YAML_SEQUENCE_NODE)
            return fail(c, n, key, "%s; expected %s", node_text(n), exp);
        if (parse_pairs(c, doc, n, k, &tmp, 0))
            return -1;
        if (tmp.n > RC_MAX_HOPS)
            return fail(c, n, key, "%d hops; expected at most %d", tmp.n, RC_MAX_HOPS);
        *(rc_series *)base = tmp;
        break;
    }
    case RC_T_OBSTACLES: {
        if (n->type != YAML_SEQUENCE_NODE)
            return fail(c, n, key, "%s; expected %s", node_text(n), exp);
        int cnt = 0;
        rc_obstacle tmp[RC_MAX_OBSTACLES];
        for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
             it++) {
            if (cnt >= RC_MAX_OBSTACLES)
                return fail(c, n, key, "more than %d obstacles; expected at most %d",
                            RC_MAX_OBSTACLES, RC_MAX_OBSTACLES);
            if (parse_obstacle(c, doc, yaml_document_get_node(doc, *it), &tmp[cnt]))
                return -1;
            cnt++;
        }
        c->s->p.n_obstacles = cnt;
        memcpy(c->s->p.obstacles, tmp, sizeof tmp[0] * (size_t)cnt);
        break;
    }
    }
    c->s->given[idx] = 1;
    return 0;
}

static int load_file_into(rc_scene *s, const char *path, rc_error *err, int depth);

static int walk(ctx *c, yaml_document_t *doc, yaml_node_t *map, const char *prefix, int pass)
{
    if (map->type != YAML_MAPPING_NODE)
        return fail(c, map, prefix[0] ? prefix : NULL, "not a mapping; expected a mapping of keys");
    for (yaml_node_pair_t *pr = map->data.mapping.pairs.start; pr < map->data.mapping.pairs.top;
         pr++) {
        yaml_node_t *kn = yaml_document_get_node(doc, pr->key);
        yaml_node_t *vn = yaml_document_get_node(doc, pr->value);
        /* rc_yaml_load checked the keys: scalars, short, each once per mapping */
        char key[256];
        int kl = snprintf(key, sizeof key, "%s%s%s", prefix, prefix[0] ? "." : "",
                          (char *)kn->data.scalar.value);
        if (kl < 0 || (size_t)kl >= sizeof key)
            return fail(c, kn, prefix, "key path longer than %zu characters; expected a scene key",
                        sizeof key - 1);
        if (!prefix[0] && !strcmp(key, "include")) {
            if (pass != 0)
                continue;
            if (vn->type != YAML_SCALAR_NODE)
                return fail(c, vn, key, "%s; expected a file name relative to this scene",
                            node_text(vn));
            char inc[2048];
            const char *v = (const char *)vn->data.scalar.value;
            const char *slash = strrchr(c->file, '/');
            if (v[0] == '/' || !slash)
                snprintf(inc, sizeof inc, "%s", v);
            else
                snprintf(inc, sizeof inc, "%.*s/%s", (int)(slash - c->file), c->file, v);
            if (c->depth > 8)
                return fail(c, vn, key,
                            "includes nested deeper than 8 (a loop?); expected at most 8 levels");
            if (load_file_into(c->s, inc, c->err, c->depth + 1))
                return -1;
            continue;
        }
        if (pass == 0)
            continue;
        if (vn->type == YAML_MAPPING_NODE && !find_key(key, NULL)) {
            if (walk(c, doc, vn, key, pass))
                return -1;
            continue;
        }
        size_t idx;
        if (find_key(key, &idx)) {
            /* the same key twice in one file, as rotor.x and as rotor: {x} */
            if (c->seen[idx])
                return fail(c, kn, key, "given twice (first on line %zu); expected each key once",
                            (size_t)c->seen[idx]->start_mark.line + 1);
            c->seen[idx] = kn;
        }
        if (apply_value(c, doc, key, vn))
            return -1;
    }
    return 0;
}

static int parse_doc(ctx *c, yaml_parser_t *parser)
{
    yaml_document_t doc;
    if (rc_yaml_load(parser, &doc, c->file, "scene", c->err))
        return -1;
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    int rc = 0;
    if (!root) {
        rc = fail(c, NULL, NULL, "empty scene; expected a mapping of keys (docs/scene.md)");
    } else {
        rc = walk(c, &doc, root, "", 0);
        if (!rc)
            rc = walk(c, &doc, root, "", 1);
    }
    yaml_document_delete(&doc);
    return rc;
}

static int load_file_into(rc_scene *s, const char *path, rc_error *err, int depth)
{
    FILE *fp = rc_yaml_open(path, "scene", err);
    if (!fp)
        return -1;
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, fp);
    ctx c = {.s = s, .file = path, .err = err, .depth = depth};
    int rc = parse_doc(&c, &parser);
    yaml_parser_delete(&parser);
    fclose(fp);
    return rc;
}

static void finish_load(rc_scene *s, const char *display)
{
    rc_params *p = &s->p;
    if (!p->name[0]) {
        const char *b = strrchr(display, '/');
        b = b ? b + 1 : display;
        snprintf(p->name, sizeof p->name, "%s", b);
        char *dot = strrchr(p->name, '.');
        if (dot)
            *dot = 0;
    }
    /* Composite values describe the scene's own configuration unless told. */
    if (!isnan(p->mass_g)) {
        if (isnan(p->ref_battery_mAh))
            p->ref_battery_mAh = p->battery_mAh;
        if (isnan(p->ref_im_mass_g))
            p->ref_im_mass_g = p->im_mass_g;
        if (isnan(p->ref_im_offset_cm))
            p->ref_im_offset_cm = p->im_offset_cm;
        if (isnan(p->ref_im_azimuth_deg))
            p->ref_im_azimuth_deg =
                p->im_azimuth_deg.n ? p->im_azimuth_deg.v[0] : p->im_azimuth_deg.value;
        if (isnan(p->ref_im_pitch_deg))
            p->ref_im_pitch_deg = p->im_pitch_deg.n ? p->im_pitch_deg.v[0] : p->im_pitch_deg.value;
    }
}

static int check_scene(rc_scene *s, const char *file, rc_error *err)
{
    rc_params *p = &s->p;
    int nc = !isnan(p->mass_g) + !isnan(p->cg_sl_cm) + !isnan(p->cg_wl_cm) + !isnan(p->ixx) +
             !isnan(p->iyy) + !isnan(p->izz);
    if (nc != 0 && nc != 6) {
        snprintf(err->msg, sizeof err->msg,
                 "%s: vehicle: composite mass properties are partial; expected all of mass_g, "
                 "cg_sl_cm, cg_wl_cm, ixx_gcm2, iyy_gcm2, izz_gcm2 (or none, to compose from "
                 "base + battery + IM)",
                 file);
        rc_text_one_line(err->msg);
        err->code = RC_ERR_INPUT;
        return -1;
    }
    return 0;
}

rc_scene *rc_scene_load(const char *path, rc_error *err)
{
    rc_scene *s = calloc(1, sizeof *s);
    rc_params_defaults(&s->p);
    err->code = 0;
    err->msg[0] = 0;
    if (load_file_into(s, path, err, 0) || check_scene(s, path, err)) {
        free(s);
        return NULL;
    }
    snprintf(s->path, sizeof s->path, "%s", path);
    finish_load(s, path);
    return s;
}

rc_scene *rc_scene_load_string(const char *yaml, const char *display_name, rc_error *err)
{
    rc_scene *s = calloc(1, sizeof *s);
    rc_params_defaults(&s->p);
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)yaml, strlen(yaml));
    ctx c = {.s = s, .file = display_name, .err = err};
    int rc = parse_doc(&c, &parser);
    yaml_parser_delete(&parser);
    if (rc || check_scene(s, display_name, err)) {
        free(s);
        return NULL;
    }
    finish_load(s, display_name);
    return s;
}

rc_scene *rc_scene_clone(const rc_scene *s)
{
    rc_scene *c = malloc(sizeof *c);
    if (c) /* NULL when out of memory: the callers check */
        memcpy(c, s, sizeof *c);
    return c;
}

void rc_scene_free(rc_scene *s)
{
    free(s);
}

int rc_scene_validate(const rc_scene *s, rc_error *err)
{
    return rc_run_validate(s, NULL, err);
}
double rc_scene_get_number(const rc_scene *s, const char *key)
{
    size_t idx;
    const rc_key *k = find_key(key, &idx);
    if (!k)
        return NAN;
    const char *base = (const char *)&s->p + k->offset;
    if (k->type == RC_T_NUM)
        return *(const double *)base;
    if (k->type == RC_T_INT)
        return *(const int *)base;
    if (k->type == RC_T_SERIES && ((const rc_series *)base)->n == 0)
        return ((const rc_series *)base)->value;
    return NAN;
}

int rc_scene_get_table(const rc_scene *s, const char *key, double *a, double *b, int max)
{
    size_t idx;
    const rc_key *k = find_key(key, &idx);
    if (!k || (k->type != RC_T_SERIES && k->type != RC_T_TABLE))
        return -1;
    const rc_series *t = (const rc_series *)((const char *)&s->p + k->offset);
    for (int i = 0; i < t->n && i < max; i++) {
        a[i] = t->t[i];
        b[i] = t->v[i];
    }
    return t->n;
}

int rc_scene_obstacle_count(const rc_scene *s)
{
    return s->p.n_obstacles;
}

int rc_scene_get_obstacle(const rc_scene *s, int i, int *kind, double p[10])
{
    if (i < 0 || i >= s->p.n_obstacles)
        return -1;
    *kind = s->p.obstacles[i].kind;
    memcpy(p, s->p.obstacles[i].p, sizeof s->p.obstacles[i].p);
    return 0;
}

const char *rc_scene_name(const rc_scene *s)
{
    return s->p.name;
}
const char *rc_scene_path(const rc_scene *s)
{
    return s->path[0] ? s->path : NULL;
}

/* Prefixes the message in *err with "--set ". */
static int set_fail(rc_error *err)
{
    char m[sizeof err->msg];
    snprintf(m, sizeof m, "%s", err->msg);
    snprintf(err->msg, sizeof err->msg, "--set %.*s", (int)(sizeof err->msg - 8), m);
    err->code = RC_ERR_INPUT;
    return -1;
}

int rc_scene_set(rc_scene *s, const char *key, const char *value, rc_error *err)
{
    if (strlen(key) > RC_YAML_MAX_KEY) {
        rc_yaml_fail(err, NULL, NULL, key,
                     "key of %zu bytes; expected a scene key (rotochute run --schema)",
                     strlen(key));
        return set_fail(err);
    }
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)value, strlen(value));
    yaml_document_t doc;
    int rc = rc_yaml_load(&parser, &doc, NULL, key, err);
    yaml_parser_delete(&parser);
    if (rc)
        return set_fail(err);
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    if (!root) {
        rc = rc_yaml_fail(err, NULL, NULL, key, "empty value; expected KEY=VALUE");
    } else {
        rc_scene tmp = *s;
        ctx c = {.s = &tmp, .file = NULL, .err = err};
        rc = apply_value(&c, &doc, key, root);
        if (!rc)
            *s = tmp;
    }
    yaml_document_delete(&doc);
    return rc ? set_fail(err) : 0;
}

int rc_scene_set_arg(rc_scene *s, const char *kv, rc_error *err)
{
    const char *eq = strchr(kv, '=');
    if (!eq || eq == kv) {
        snprintf(err->msg, sizeof err->msg,
                 "--set %.200s: expected KEY=VALUE (e.g. rotor.speed_rpm=3500)", kv);
        rc_text_one_line(err->msg);
        err->code = RC_ERR_INPUT;
        return -1;
    }
    size_t kn = (size_t)(eq - kv);
    if (kn > RC_YAML_MAX_KEY) {
        rc_yaml_fail(err, NULL, NULL, kv,
                     "key of %zu bytes; expected a scene key (rotochute run --schema)", kn);
        return set_fail(err);
    }
    char key[RC_YAML_MAX_KEY + 1];
    memcpy(key, kv, kn);
    key[kn] = 0;
    return rc_scene_set(s, key, eq + 1, err);
}

/* ---- canonical text ----------------------------------------------------- */
/* A number: round-trip exact; in JSON a non-finite value is null (JSON has
 * no infinity; the canonical text keeps inf so that it still tells runs apart). */
static void sb_num(rc_sb *sb, double v, int json)
{
    if (isnan(v) || (json && !isfinite(v)))
        rc_sb_printf(sb, "null");
    else
        rc_sb_printf(sb, "%.17g", v);
}

static void sb_series(rc_sb *sb, const rc_series *s, int json)
{
    rc_sb_printf(sb, "[");
    for (int i = 0; i < s->n; i++) {
        rc_sb_printf(sb, "%s[", i ? ", " : "");
        sb_num(sb, s->t[i], json);
        rc_sb_printf(sb, ", ");
        sb_num(sb, s->v[i], json);
        rc_sb_printf(sb, "]");
    }
    rc_sb_printf(sb, "]");
}

/* Writes the value of schema entry i in YAML flow syntax (json: as JSON).
 * Strings are quoted and escaped as JSON strings, which YAML also reads. */
static void sb_value(rc_sb *sb, const rc_params *p, const rc_key *k, int json)
{
    const char *base = (const char *)p + k->offset;
    switch (k->type) {
    case RC_T_NUM:
        sb_num(sb, *(const double *)base, json);
        break;
    case RC_T_INT:
        rc_sb_printf(sb, "%d", *(const int *)base);
        break;
    case RC_T_STR: {
        char *q = rc_json_quote(base);
        if (q)
            rc_sb_puts(sb, q);
        else
            sb->failed = 1; /* out of memory: rc_sb_take returns NULL */
        free(q);
        break;
    }
    case RC_T_SERIES: {
        const rc_series *s = (const rc_series *)base;
        if (s->n)
            sb_series(sb, s, json);
        else if (!strcmp(k->key, "rotor.speed_table"))
            rc_sb_printf(sb, "null");
        else
            sb_num(sb, s->value, json);
        break;
    }
    case RC_T_TABLE: {
        const rc_series *s = (const rc_series *)base;
        if (s->n)
            sb_series(sb, s, json);
        else
            rc_sb_printf(sb, "null");
        break;
    }
    case RC_T_OBSTACLES:
        rc_sb_printf(sb, "[");
        for (int i = 0; i < p->n_obstacles; i++) {
            const rc_obstacle *o = &p->obstacles[i];
            rc_sb_printf(sb, "%s{type: %d, p: [", i ? ", " : "", o->kind);
            for (int j = 0; j < 10; j++)
                rc_sb_printf(sb, "%s%.17g", j ? ", " : "", o->p[j]);
            rc_sb_printf(sb, "]}");
        }
        rc_sb_printf(sb, "]");
        break;
    }
}

char *rc_scene_canonical(const rc_scene *s)
{
    rc_sb sb = {0};
    for (size_t i = 0; i < NKEYS; i++) {
        rc_sb_printf(&sb, "%s = ", schema[i].key);
        sb_value(&sb, &s->p, &schema[i], 0);
        rc_sb_printf(&sb, "\n");
    }
    return rc_sb_take(&sb);
}

/* JSON object of every parameter (for summary.json). */
char *rc_scene_params_json(const rc_scene *s, const char *indent);
char *rc_scene_params_json(const rc_scene *s, const char *indent)
{
    rc_sb sb = {0};
    rc_sb_printf(&sb, "{\n");
    for (size_t i = 0; i < NKEYS; i++) {
        const rc_key *k = &schema[i];
        rc_sb_printf(&sb, "%s  \"%s\": ", indent, k->key);
        if (k->type == RC_T_OBSTACLES) {
            rc_sb_printf(&sb, "[");
            for (int j = 0; j < s->p.n_obstacles; j++) {
                const rc_obstacle *o = &s->p.obstacles[j];
                const char *t = o->kind == RC_OBS_PLANE ? "plane"
                                : o->kind == RC_OBS_BOX ? "box"
                                                        : "cylinder";
                rc_sb_printf(&sb, "%s{\"type\": \"%s\", \"p\": [", j ? ", " : "", t);
                for (int q = 0; q < 10; q++) {
                    rc_sb_printf(&sb, "%s", q ? ", " : "");
                    sb_num(&sb, o->p[q], 1);
                }
                rc_sb_printf(&sb, "]}");
            }
            rc_sb_printf(&sb, "]");
        } else
            sb_value(&sb, &s->p, k, 1);
        rc_sb_printf(&sb, "%s\n", i + 1 < NKEYS ? "," : "");
    }
    rc_sb_printf(&sb, "%s}", indent);
    return rc_sb_take(&sb);
}

/* Markdown table of the schema (docs/scene.md). */
char *rc_schema_markdown(void);
char *rc_schema_markdown(void)
{
    rc_sb sb = {0};
    rc_sb_printf(
        &sb,
        "| key | type | unit | default | valid range | meaning |\n|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < NKEYS; i++) {
        const rc_key *k = &schema[i];
        const char *t = k->type == RC_T_NUM      ? "number"
                        : k->type == RC_T_INT    ? "integer"
                        : k->type == RC_T_STR    ? "string"
                        : k->type == RC_T_SERIES ? "number or table"
                        : k->type == RC_T_TABLE  ? "table"
                                                 : "list";
        char def[64], range[64];
        if (isnan(k->def))
            snprintf(def, sizeof def, "%s",
                     k->type != RC_T_STR                         ? "(none)"
                     : !strcmp(k->key, "rotor.pulse_definition") ? "profile"
                     : !strcmp(k->key, "rotor.ge_model")         ? "exp"
                     : !strcmp(k->key, "aero.state_source")      ? "power"
                                                                 : "-");
        else
            snprintf(def, sizeof def, "%g", k->def);
        if (k->type == RC_T_NUM || k->type == RC_T_INT || k->type == RC_T_SERIES)
            snprintf(range, sizeof range, "[%g, %g]", k->min, k->max);
        else
            snprintf(range, sizeof range, "-");
        rc_sb_printf(&sb, "| `%s` | %s | %s | %s | %s | %s |\n", k->key, t, k->unit, def, range,
                     k->doc);
    }
    return rc_sb_take(&sb);
}
