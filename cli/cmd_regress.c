/* cmd_regress.c - `rotochute regress [--scene NAME]... [--set KEY=VALUE]... [--update]
 * [--out DIR] [--jobs N]` (docs/regress.md); the work is regress/rg_suite.c. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "opt.h"
#include "rg_suite.h"

static void usage(FILE *fp)
{
    fprintf(
        fp,
        "usage: rotochute regress [--scene NAME]... [--set KEY=VALUE]... [--update] [--out DIR]\n"
        "                         [--jobs N] [--no-clips] [--scenes DIR] [--goldens DIR] "
        "[--quiet]\n"
        "Runs the contact scenes (default: every NAME.yaml of scenes/contact/) and compares\n"
        "their events, traces and key-moment images with tests/golden/contact/NAME/. Writes\n"
        "DIR/summary.pdf, DIR/summary.json, DIR/junit.xml (default DIR: out/regress) and, per\n"
        "failing scene, DIR/NAME/{expected,actual,diff}_*.png, traces.png and clip.mp4.\n"
        "--update re-blesses the goldens and prints what moved.\n"
        "Exit status: 0 all pass (or blessed), 1 a regression or runtime failure, 2 bad input.\n");
}

enum { O_SCENE = 256, O_SET, O_OUT, O_SCENES, O_GOLDENS, O_JOBS, O_UPDATE, O_NOCLIPS, O_QUIET };

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"scene", required_argument, NULL, O_SCENE},
                                         {"set", required_argument, NULL, O_SET},
                                         {"update", no_argument, NULL, O_UPDATE},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"jobs", required_argument, NULL, O_JOBS},
                                         {"no-clips", no_argument, NULL, O_NOCLIPS},
                                         {"scenes", required_argument, NULL, O_SCENES},
                                         {"goldens", required_argument, NULL, O_GOLDENS},
                                         {"quiet", no_argument, NULL, O_QUIET},
                                         {NULL, 0, NULL, 0}};

/* One option into o: 0, 1 after --help, or 2 (bad, one line printed). */
static int regress_option(int c, const char *v, rg_suite_opts *o)
{
    switch (c) {
    case 'h':
        usage(stdout);
        return 1;
    case O_SCENE:
        if (o->n_only >= RG_MAX_SCENES) {
            fprintf(stderr, "rotochute regress: --scene: more than %d; expected at most %d\n",
                    RG_MAX_SCENES, RG_MAX_SCENES);
            return 2;
        }
        if (!*v || strchr(v, '/') || strchr(v, '.')) {
            fprintf(stderr,
                    "rotochute regress: --scene '%s': not a scene name; expected the NAME "
                    "of scenes/contact/NAME.yaml\n",
                    v);
            return 2;
        }
        o->only[o->n_only++] = v;
        return 0;
    case O_SET:
        if (o->n_sets >= RG_MAX_SETS) {
            fprintf(stderr, "rotochute regress: --set: more than %d; expected at most %d\n",
                    RG_MAX_SETS, RG_MAX_SETS);
            return 2;
        }
        o->sets[o->n_sets++] = v;
        return 0;
    case O_OUT:
        o->out_dir = v;
        return 0;
    case O_SCENES:
        o->scenes_dir = v;
        return 0;
    case O_GOLDENS:
        o->golden_dir = v;
        return 0;
    case O_JOBS:
        return opt_int("regress", "--jobs", v, 1, 64, &o->jobs) ? 2 : 0;
    case O_UPDATE:
        o->update = 1;
        return 0;
    case O_NOCLIPS:
        o->clips = 0;
        return 0;
    case O_QUIET:
        o->quiet = 1;
        return 0;
    default:
        return 2;
    }
}

int cmd_regress(int argc, char **argv)
{
    rg_suite_opts o;
    rg_suite_opts_init(&o);
    const char *v;
    int c, state = 0;
    while ((c = opt_next("regress", argc, argv, "h", longopts, &state, &v)) != -1) {
        int r = regress_option(c, v, &o);
        if (r)
            return r == 1 ? 0 : 2;
    }
    if (state < argc) {
        fprintf(stderr,
                "rotochute regress: unexpected argument '%s'; expected options only (--scene NAME "
                "picks a scene)\n",
                argv[state]);
        return 2;
    }
    char err[1024] = "";
    o.assets_dir = getenv("ROTOCHUTE_ASSETS");     /* the library reads no environment */
    const char *sde = getenv("SOURCE_DATE_EPOCH"); /* reproducible summary.pdf dates */
    char *sde_end = NULL;
    long long sde_v = sde && *sde ? strtoll(sde, &sde_end, 10) : -1;
    o.time_s = sde_end && !*sde_end && sde_v >= 0 ? sde_v : -1;
    int rc = rg_suite_run(&o, err, sizeof err);
    if (err[0])
        fprintf(stderr, "rotochute regress: %s\n", err);
    return rc;
}
