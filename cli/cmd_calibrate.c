/* cmd_calibrate.c - `rotochute calibrate`: fit the rotor, power and current
 * curves, the base-vehicle mass properties and the unpublished 2009 pulse
 * (calib/, docs/calibration.md) and write the parameter files. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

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

enum { O_OUT = 256, O_SCENES, O_QUICK, O_QUIET, O_DT, O_PULSE, O_GE, O_AERO };

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"scenes", required_argument, NULL, O_SCENES},
                                         {"quick", no_argument, NULL, O_QUICK},
                                         {"quiet", no_argument, NULL, O_QUIET},
                                         {"dt", required_argument, NULL, O_DT},
                                         {"pulse-definition", required_argument, NULL, O_PULSE},
                                         {"ge-model", required_argument, NULL, O_GE},
                                         {"aero-state", required_argument, NULL, O_AERO},
                                         {NULL, 0, NULL, 0}};

/* One of CHOICES (NULL-terminated) for option OPT into *out: 0 or -1 (printed). */
static int calibrate_choice(const char *opt, const char *v, const char *const *choices,
                            const char **out)
{
    int k;
    if (opt_choice("calibrate", opt, v, choices, &k))
        return -1;
    *out = choices[k];
    return 0;
}

/* One option into o and *out: 0, 1 after --help, or 2 (bad, one line printed). */
static int calibrate_option(int c, const char *v, rc_calib_fit_options *o, const char **out)
{
    static const char *const defs[] = {"profile", "powered", NULL};
    static const char *const forms[] = {"exp", "capped", NULL};
    static const char *const srcs[] = {"power", "rotor", NULL};
    int bad = 0;
    switch (c) {
    case 'h':
        usage(stdout);
        return 1;
    case O_OUT:
        *out = v;
        break;
    case O_SCENES:
        o->scene_dir = v;
        break;
    case O_QUICK:
        o->quick = 1;
        break;
    case O_QUIET:
        o->log = NULL;
        break;
    case O_DT:
        bad = opt_scene_number("calibrate", "--dt", v, "sim.dt_s", &o->dt_s);
        break;
    case O_PULSE:
        bad = calibrate_choice("--pulse-definition", v, defs, &o->pulse_definition);
        break;
    case O_GE:
        bad = calibrate_choice("--ge-model", v, forms, &o->ge_model);
        break;
    case O_AERO:
        bad = calibrate_choice("--aero-state", v, srcs, &o->aero_state_source);
        break;
    default:
        return 2;
    }
    return bad ? 2 : 0;
}

int cmd_calibrate(int argc, char **argv)
{
    const char *out = "scenes/params/fitted.yaml", *v;
    rc_calib_fit_options o = {0};
    o.scene_dir = "scenes";
    o.assets_dir = getenv("ROTOCHUTE_ASSETS"); /* the libraries read no environment */
    o.log = stderr;
    int c, state = 0;
    while ((c = opt_next("calibrate", argc, argv, "h", longopts, &state, &v)) != -1) {
        int r = calibrate_option(c, v, &o, &out);
        if (r)
            return r == 1 ? 0 : 2;
    }
    if (state < argc) {
        fprintf(stderr,
                "rotochute calibrate: unexpected argument '%s'; expected options only (--out "
                "FILE names the output)\n",
                argv[state]);
        return 2;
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
