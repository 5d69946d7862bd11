/* cmd_regress.c - `rotochute regress [--scene NAME]... [--set KEY=VALUE]... [--update]
 * [--out DIR] [--jobs N]` (docs/regress.md); the work is regress/rg_suite.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "opt.h"
#include "rg_suite.h"

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: rotochute regress [--scene NAME]... [--set KEY=VALUE]... [--update] [--out DIR]\n"
            "                         [--jobs N] [--no-clips] [--scenes DIR] [--goldens DIR] [--quiet]\n"
            "Runs the contact scenes (default: every NAME.yaml of scenes/contact/) and compares\n"
            "their events, traces and key-moment images with tests/golden/contact/NAME/. Writes\n"
            "DIR/summary.pdf, DIR/summary.json, DIR/junit.xml (default DIR: out/regress) and, per\n"
            "failing scene, DIR/NAME/{expected,actual,diff}_*.png, traces.png and clip.mp4.\n"
            "--update re-blesses the goldens and prints what moved.\n"
            "Exit status: 0 all pass (or blessed), 1 a regression or runtime failure, 2 bad input.\n");
}

int cmd_regress(int argc, char **argv)
{
    rg_suite_opts o;
    rg_suite_opts_init(&o);
    const char *v;
    int m;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--scene", NULL, &v))) {
            if (m < 0)
                return 2;
            if (o.n_only >= RG_MAX_SCENES) {
                fprintf(stderr, "rotochute regress: --scene: more than %d; expected at most %d\n",
                        RG_MAX_SCENES, RG_MAX_SCENES);
                return 2;
            }
            if (!*v || strchr(v, '/') || strchr(v, '.')) {
                fprintf(stderr, "rotochute regress: --scene '%s': not a scene name; expected the NAME "
                                "of scenes/contact/NAME.yaml\n", v);
                return 2;
            }
            o.only[o.n_only++] = v;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--set", NULL, &v))) {
            if (m < 0)
                return 2;
            if (o.n_sets >= RG_MAX_SETS) {
                fprintf(stderr, "rotochute regress: --set: more than %d; expected at most %d\n",
                        RG_MAX_SETS, RG_MAX_SETS);
                return 2;
            }
            o.sets[o.n_sets++] = v;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--out", NULL, &v))) {
            if (m < 0)
                return 2;
            o.out_dir = v;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--scenes", NULL, &v))) {
            if (m < 0)
                return 2;
            o.scenes_dir = v;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--goldens", NULL, &v))) {
            if (m < 0)
                return 2;
            o.golden_dir = v;
        } else if ((m = opt_arg("regress", argc, argv, &i, "--jobs", NULL, &v))) {
            if (m < 0 || opt_int("regress", "--jobs", v, 1, 64, &o.jobs))
                return 2;
        } else if (!strcmp(a, "--update")) {
            o.update = 1;
        } else if (!strcmp(a, "--no-clips")) {
            o.clips = 0;
        } else if (!strcmp(a, "--quiet")) {
            o.quiet = 1;
        } else {
            fprintf(stderr, "rotochute regress: unknown option or argument '%s'; expected --scene NAME, "
                            "--set KEY=VALUE, --update, --out DIR, --jobs N, --no-clips, "
                            "--scenes DIR, --goldens DIR, --quiet\n", a);
            return 2;
        }
    }
    char err[1024] = "";
    o.assets_dir = getenv("ROTOCHUTE_ASSETS"); /* the library reads no environment */
    int rc = rg_suite_run(&o, err, sizeof err);
    if (err[0])
        fprintf(stderr, "rotochute regress: %s\n", err);
    return rc;
}
