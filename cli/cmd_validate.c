/* cmd_validate.c - `rotochute validate`: the model against every published
 * number of docs/data.md B1-B4 it predicts (calib/, docs/calibration.md). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

int cmd_validate(int argc, char **argv)
{
    const char *out = "out/validation", *scenes = "scenes";
    int sensitivity = 0;
    for (int i = 1; i < argc; i++) {
        const char *v;
        int m;
        if ((m = opt_arg("validate", argc, argv, &i, "--out", NULL, &v))) {
            if (m < 0)
                return 2;
            out = v;
        } else if ((m = opt_arg("validate", argc, argv, &i, "--scenes", NULL, &v))) {
            if (m < 0)
                return 2;
            scenes = v;
        } else if (!strcmp(argv[i], "--sensitivity")) {
            sensitivity = 1;
        } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            usage(stdout);
            return 0;
        } else {
            fprintf(stderr, "rotochute validate: unknown argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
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
