/* cmd_validate.c - `rotochute validate`: the model against every published
 * number of docs/data.md B1-B4 it predicts (calib/, docs/calibration.md). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "calib.h"
#include "cli.h"
#include "opt.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: rotochute validate [--out DIR] [--scenes DIR] [--sensitivity]\n"
            "Runs systems 1 and 2, the 2009 validation hop and the 2009 hop sequence (scenes in\n"
            "DIR, default: scenes), prints quantity, published, simulated, error, tolerance and\n"
            "pass/fail, and writes DIR/validation.csv (default out/validation) with the runs in\n"
            "DIR/<case>/.  Exit status 1 when a quantity that is not informational is outside\n"
            "its tolerance.  --sensitivity: also the %% change of every quantity for +1 %% of\n"
            "each fitted parameter (DIR/sensitivity.csv) and the fit's residual per target.\n");
}

enum { O_OUT = 256, O_SCENES, O_SENS };

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"scenes", required_argument, NULL, O_SCENES},
                                         {"sensitivity", no_argument, NULL, O_SENS},
                                         {NULL, 0, NULL, 0}};

int cmd_validate(int argc, char **argv)
{
    const char *out = "out/validation", *scenes = "scenes", *v;
    int sensitivity = 0, c, state = 0;
    while ((c = opt_next("validate", argc, argv, "h", longopts, &state, &v)) != -1) {
        switch (c) {
        case 'h':
            usage(stdout);
            return 0;
        case O_OUT:
            out = v;
            break;
        case O_SCENES:
            scenes = v;
            break;
        case O_SENS:
            sensitivity = 1;
            break;
        default:
            return 2;
        }
    }
    if (state < argc) {
        fprintf(stderr,
                "rotochute validate: unexpected argument '%s'; expected options only (--scenes "
                "DIR names the scenes)\n",
                argv[state]);
        return 2;
    }
    rc_calib_table t = {0};
    rc_error err = {0};
    /* the libraries read no environment: the default hull's folder is given */
    const char *assets = getenv("ROTOCHUTE_ASSETS");
    int rc = rc_calib_validate(scenes, assets, out, &t, &err);
    if (rc) {
        fprintf(stderr, "rotochute validate: %s\n", err.msg);
        rc_calib_table_free(&t);
        return rc;
    }
    rc_calib_table_print(&t, stdout);
    char path[4096];
    snprintf(path, sizeof path, "%s/validation.csv", out);
    rc = rc_calib_table_write_csv(&t, path, &err);
    if (rc)
        fprintf(stderr, "rotochute validate: %s\n", err.msg);
    else
        printf("wrote %s\n", path);
    if (!rc && sensitivity) {
        printf("\n");
        rc = rc_calib_sensitivity(scenes, assets, out, stdout, &err);
        if (rc)
            fprintf(stderr, "rotochute validate: %s\n", err.msg);
    }
    int fail = t.n_fail;
    rc_calib_table_free(&t);
    if (rc)
        return rc;
    return fail ? 1 : 0;
}
