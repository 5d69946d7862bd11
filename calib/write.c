/* write.c - the parameter files written by `rotochute calibrate`. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib.h"
#include "rc_base.h"

static int put_file(const char *path, const char *text, rc_error *err)
{
    if (rc_out_write_file(path, text, strlen(text), 0, err->msg, sizeof err->msg) != 0) {
        err->code = RC_ERR_RUNTIME;
        return err->code;
    }
    return 0;
}

int rc_calib_write(const char *path, const rc_calib_params *p, const char *residuals, rc_error *err)
{
    size_t cap = 16384 + (residuals ? 2 * strlen(residuals) : 0);
    char *b = malloc(cap);
    if (!b) {
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "out of memory");
        return err->code;
    }
    const rc_calib_base *m = &p->base;
    size_t n = (size_t)snprintf(
        b, cap,
        "# Fitted rotor, power and current curves and base-vehicle mass properties.\n"
        "# Written by `rotochute calibrate` (calib/, docs/calibration.md); do not edit by\n"
        "# hand: re-run it.  Fixed start, deterministic; fit integration step %g s.\n"
        "rotor:\n"
        "  # Stage 1 (Nelder-Mead, %d engine evaluations of systems 1, 2 and the 2009 hop):\n"
        "  # max altitude, range, peak thrust (in ground effect) and the 2009 apex time (stated\n"
        "  # in the text, weight 1), the climb rate while powered and the 2009 hop's body u at\n"
        "  # power-off (read off plots, weight 0.5), docs/data.md B1-B3; objective %.4g.\n"
        "  thrust_coeff_N_per_rpm2: %.6g   # k_T, out of ground effect\n"
        "  ge_gain: %-27.6g# a in G = 1 + a exp(-h / (b R)) (or capped, ge_model)\n"
        "  ge_length: %-25.6g# b, rotor radii\n"
        "  # Stage 2: the three published power peaks (111, 39, 22.2 W; B1-B3) on the fitted\n"
        "  # motion; same decay length as the thrust.  Objective %.4g.\n"
        "  power_coeff_W: %.6g             # k_P at 1000 r/min\n"
        "  power_exp: %-25.6g# n_P\n"
        "  power_ge_gain: %-21.6g# a_P\n"
        "  power_ge_length: %.6g\n"
        "  # Current law fitted to the six hop counts (228, 33; B4: 289, 245, 214, 191 at the\n"
        "  # fitted B4 speeds), not to the power (Known tensions: the 111 W peak is not the\n"
        "  # level during the pulse).  Objective %.4g.\n"
        "  current_coeff_A: %.6g           # k_I at 1000 r/min\n"
        "  current_exp: %-23.6g# n_I\n"
        "  current_ge_gain: %-19.6g# a_I: I = k_I (W/1000)^n_I (1 + a_I g(h)), g the thrust's "
        "shape\n"
        "  pulse_definition: %s           # docs/calibration.md: the published numbers favour it\n"
        "  ge_model: %s                    # ground-effect form (docs/calibration.md)\n"
        "aero:\n"
        "  state_source: %s              # what switches C_D and the CP (docs/calibration.md)\n"
        "# Base vehicle (no IM, no battery) and battery, in closed form from the two composite\n"
        "# configurations of the performance paper's Table 2 (docs/data.md A3/A4; A2 is\n"
        "# inconsistent with them and not used).  Battery masses from A5 (13.7 / 19.8 / 24.6 g).\n"
        "base:\n"
        "  mass_g: %-28.6g# 90.4 - 19.8 - 6 = 88.3 - 13.7 - 10\n"
        "  cg_sl_cm: %-26.6g# least squares with battery SL and Ixz (2 SL, 2 Ixz equations)\n"
        "  cg_wl_cm: %-26.6g# the two WL moment balances, solved with the battery WL\n"
        "  ixx_gcm2: %.6g         # about the base CG\n"
        "  iyy_gcm2: %.6g\n"
        "  izz_gcm2: %.6g\n"
        "  ixz_gcm2: %.6g         # tensor element; same least squares\n"
        "battery:\n"
        "  sl_cm: %-29.6g# same least squares\n"
        "  wl_cm: %-29.6g# solved with the base WL\n"
        "  kxx_cm2: %.6g          # own inertia per gram (negative solutions clamped to 0)\n"
        "  kyy_cm2: %.6g\n"
        "  kzz_cm2: %.6g\n",
        p->dt_fit_s, p->evals_dyn, p->f_dyn, p->kT, p->ge_a, p->ge_b, p->f_pow, p->kP, p->nP, p->aP,
        p->ge_b, p->f_cur, p->kI, p->nI, p->aI, p->pulse_definition, p->ge_model,
        p->aero_state_source, m->mass_g, m->cg_sl_cm, m->cg_wl_cm, m->ixx, m->iyy, m->izz, m->ixz,
        m->battery_sl_cm, m->battery_wl_cm, m->kxx, m->kyy, m->kzz);
    if (residuals && n < cap) {
        n += (size_t)snprintf(
            b + n, cap - n,
            "# Residuals of the fit (at the fit step; `rotochute validate` gives the full table "
            "at\n# the scenes' step): case, quantity, published, fitted, error.\n");
        for (const char *s = residuals; *s && n + 4 < cap;) {
            const char *e = strchr(s, '\n');
            size_t len = e ? (size_t)(e - s) : strlen(s);
            n += (size_t)snprintf(b + n, cap - n, "#   %.*s\n", (int)len, s);
            s += len + (e ? 1 : 0);
        }
    }
    int rc = put_file(path, b, err);
    /* the 2009 files next to it */
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    if (slash)
        slash[1] = 0;
    else
        dir[0] = 0;
    double pulse = p->jgcd_pulse_s;
    if (!rc) {
        char f[4200];
        snprintf(b, cap,
                 "# The 2009 validation hop (docs/data.md B3): its pulse width is not\n"
                 "# published.  Written by `rotochute calibrate`: powered time %.6g s fitted in\n"
                 "# stage 1 (docs/calibration.md), as a %s pulse at 2540 r/min.\n"
                 "include: %s\n"
                 "rotor:\n"
                 "  pulse_s: %.6g\n",
                 p->jgcd_t_off_s, p->pulse_definition, base, pulse);
        snprintf(f, sizeof f, "%sjgcd2009.yaml", dir);
        rc = put_file(f, b, err);
    }
    if (!rc) {
        char f[4200];
        int k =
            snprintf(b, cap,
                     "# The 2009 hop sequence (docs/data.md B4): rotor speeds not published.\n"
                     "# Written by `rotochute calibrate`: each speed found by Brent's method so\n"
                     "# that the hop's max altitude is 1.07, 1.83, 2.55, 3.11 m, with the\n"
                     "# validation hop's pulse width (%.6g s).\n"
                     "include: %s\n"
                     "rotor:\n"
                     "  pulses: [",
                     pulse, base);
        for (int i = 0; i < RC_CALIB_NSEQ; i++)
            k += snprintf(b + k, cap - (size_t)k, "%s[%.1f, %.6g]", i ? ", " : "", p->seq_rpm[i],
                          pulse);
        snprintf(b + k, cap - (size_t)k, "]\n");
        snprintf(f, sizeof f, "%sjgcd2009_sequence.yaml", dir);
        rc = put_file(f, b, err);
    }
    free(b);
    return rc;
}
