/* cmd_calibrate.c - `rotochute calibrate`: fit the rotor, power and current
 * curves, the base-vehicle mass properties and the unpublished 2009 pulse
 * (calib/, docs/calibration.md) and write the parameter files. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib.h"
#include "cli.h"
#include "opt.h"

static void usage(FILE *f)
{
    fprintf(
        f,
        "usage: rotochute calibrate [--out FILE] [--scenes DIR] [--quick] [--dt S]\n"
        "                           [--pulse-definition profile|powered] [--ge-model exp|capped]\n"
        "                           [--aero-state power|rotor] [--quiet]\n"
        "Fits the rotor thrust, power and current curves, the base vehicle and the 2009\n"
        "validation hop's power-off time to docs/data.md section B from a fixed start\n"
        "(deterministic), prints the residuals and writes FILE (default\n"
        "scenes/params/fitted.yaml) plus jgcd2009.yaml and jgcd2009_sequence.yaml next to\n"
        "it (temporary name, then rename).  --scenes: where system1.yaml, system2.yaml and\n"
        "jgcd_validation.yaml are (default: scenes).  --quick: few evaluations (smoke test).\n"
        "--dt: integration step inside the fit (default: the engine's, 0.002 s).\n");
}

int cmd_calibrate(int argc, char **argv)
{
    const char *out = "scenes/params/fitted.yaml";
    rc_calib_fit_options o = {0};
    o.scene_dir = "scenes";
    o.assets_dir = getenv("ROTOCHUTE_ASSETS"); /* the libraries read no environment */
    o.log = stderr;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        int m;
        if ((m = opt_arg("calibrate", argc, argv, &i, "--out", NULL, &v))) {
            if (m < 0)
                return 2;
            out = v;
        } else if ((m = opt_arg("calibrate", argc, argv, &i, "--scenes", NULL, &v))) {
            if (m < 0)
                return 2;
            o.scene_dir = v;
        } else if (!strcmp(a, "--quick")) {
            o.quick = 1;
        } else if (!strcmp(a, "--quiet")) {
            o.log = NULL;
        } else if ((m = opt_arg("calibrate", argc, argv, &i, "--dt", NULL, &v))) {
            if (m < 0 || opt_scene_number("calibrate", "--dt", v, "sim.dt_s", &o.dt_s))
                return 2;
        } else if ((m = opt_arg("calibrate", argc, argv, &i, "--pulse-definition", NULL, &v))) {
            static const char *const defs[] = {"profile", "powered", NULL};
            int k;
            if (m < 0 || opt_choice("calibrate", "--pulse-definition", v, defs, &k))
                return 2;
            o.pulse_definition = defs[k];
        } else if ((m = opt_arg("calibrate", argc, argv, &i, "--ge-model", NULL, &v))) {
            static const char *const forms[] = {"exp", "capped", NULL};
            int k;
            if (m < 0 || opt_choice("calibrate", "--ge-model", v, forms, &k))
                return 2;
            o.ge_model = forms[k];
        } else if ((m = opt_arg("calibrate", argc, argv, &i, "--aero-state", NULL, &v))) {
            static const char *const srcs[] = {"power", "rotor", NULL};
            int k;
            if (m < 0 || opt_choice("calibrate", "--aero-state", v, srcs, &k))
                return 2;
            o.aero_state_source = srcs[k];
        } else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else {
            fprintf(stderr, "rotochute calibrate: unknown argument '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    rc_calib_params p;
    rc_error err = {0};
    int rc = rc_calib_fit(&o, &p, &err);
    if (rc) {
        fprintf(stderr, "rotochute calibrate: %s\n", err.msg);
        return rc;
    }
    printf("fitted (%s pulses, fit step %g s, %d stage-1 evaluations):\n", p.pulse_definition,
           p.dt_fit_s, p.evals_dyn);
    printf("  thrust  k_T %.6g N/(r/min)^2, ground effect a %.6g, b %.6g R\n", p.kT, p.ge_a,
           p.ge_b);
    printf("  power   k_P %.6g W, n_P %.6g, a_P %.6g\n", p.kP, p.nP, p.aP);
    printf("  current k_I %.6g A, n_I %.6g, height factor a_I %.6g\n", p.kI, p.nI, p.aI);
    printf("  ground effect %s, aero state from %s\n", p.ge_model, p.aero_state_source);
    printf("  2009 validation hop: powered %.6g s\n", p.jgcd_t_off_s);
    printf("  hop sequence speeds: %.1f %.1f %.1f %.1f r/min\n", p.seq_rpm[0], p.seq_rpm[1],
           p.seq_rpm[2], p.seq_rpm[3]);
    printf("  base %.6g g, CG SL %.4g WL %.6g cm, I %.6g %.6g %.6g Ixz %.4g g cm^2; battery WL "
           "%.6g cm, k %.4g %.4g %.4g cm^2\n",
           p.base.mass_g, p.base.cg_sl_cm, p.base.cg_wl_cm, p.base.ixx, p.base.iyy, p.base.izz,
           p.base.ixz, p.base.battery_wl_cm, p.base.kxx, p.base.kyy, p.base.kzz);
    printf("residuals (case, quantity, published, fitted, error), objective dyn %.4g current "
           "%.4g power %.4g:\n%s",
           p.f_dyn, p.f_cur, p.f_pow, p.residuals);
    rc = rc_calib_write(out, &p, p.residuals, &err);
    if (rc) {
        fprintf(stderr, "rotochute calibrate: %s\n", err.msg);
        return rc;
    }
    printf("wrote %s (run `rotochute validate` for the full table)\n", out);
    return 0;
}
