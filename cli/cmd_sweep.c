/* cmd_sweep.c - `rotochute sweep STUDY [--jobs N] [--out DIR] ...` and
 * `rotochute sweep --shape around|over ...` (docs/studies.md). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "opt.h"
#include "shape.h"
#include "studies.h"

static void usage(FILE *f)
{
    fputs("usage: rotochute sweep STUDY.yaml [--jobs N] [--out DIR] [--no-cache] [--quiet] "
          "[--progress lines]\n"
          "                       [--dry-run] [--max-new N] [--no-shared-settle]\n"
          "       rotochute sweep --shape around|over [--base SCENE] [--out SCENE.yaml] [--evals "
          "N] [--jobs N]\n"
          "Runs every case of a study (scenes/studies/*.yaml) into DIR/results.csv (default\n"
          "out/studies/NAME), reusing DIR/cache; identical bytes for any --jobs and under mpirun.\n"
          "--shape searches rotor-speed and IM histories that take the vehicle around / over the\n"
          "cylinder of scenes/shaping_*.yaml and writes the shaped scene.\n",
          f);
}

enum {
    O_OUT = 256,
    O_DRY,
    O_NOCACHE,
    O_NOSHARE,
    O_QUIET,
    O_PROGRESS,
    O_MAXNEW,
    O_SHAPE,
    O_BASE,
    O_EVALS
};

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"jobs", required_argument, NULL, 'j'},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"dry-run", no_argument, NULL, O_DRY},
                                         {"no-cache", no_argument, NULL, O_NOCACHE},
                                         {"no-shared-settle", no_argument, NULL, O_NOSHARE},
                                         {"quiet", no_argument, NULL, O_QUIET},
                                         {"progress", required_argument, NULL, O_PROGRESS},
                                         {"max-new", required_argument, NULL, O_MAXNEW},
                                         {"shape", required_argument, NULL, O_SHAPE},
                                         {"base", required_argument, NULL, O_BASE},
                                         {"evals", required_argument, NULL, O_EVALS},
                                         {NULL, 0, NULL, 0}};

int cmd_sweep(int argc, char **argv)
{
    const char *study_path = NULL, *out = NULL, *shape = NULL, *base = NULL, *v;
    long jobs = sysconf(_SC_NPROCESSORS_ONLN), max_new = 0, evals = 0;
    int use_cache = 1, progress = 0, dry_run = 0, state = 0, c;
    if (jobs < 1)
        jobs = 1;
    static const char *const modes[] = {"none", "auto", "lines", NULL};
    while ((c = opt_next("sweep", argc, argv, "hj:", longopts, &state, &v)) != -1) {
        int k = 1, bad = 0;
        switch (c) {
        case 'h':
            usage(stdout);
            return 0;
        case 'j':
            bad = opt_long("sweep", "--jobs", v, 1, 1024, &jobs);
            break;
        case O_OUT:
            out = v;
            break;
        case O_DRY:
            dry_run = 1;
            break;
        case O_NOCACHE:
            use_cache = 0;
            break;
        case O_NOSHARE:
            rc_settle_share_enable(0); /* every case settles afresh (same bytes, slower) */
            break;
        case O_QUIET:
            progress = -1;
            break;
        case O_PROGRESS:
            bad = opt_choice("sweep", "--progress", v, modes, &k);
            progress = k - 1;
            break;
        case O_MAXNEW:
            bad = opt_long("sweep", "--max-new", v, 1, 1000000000L, &max_new);
            break;
        case O_SHAPE:
            shape = v;
            break;
        case O_BASE:
            base = v;
            break;
        case O_EVALS:
            bad = opt_long("sweep", "--evals", v, 1, 1000000L, &evals);
            break;
        default:
            return 2;
        }
        if (bad)
            return 2;
    }
    if (state < argc)
        study_path = argv[state];
    if (state + 1 < argc) {
        fprintf(stderr, "rotochute sweep: one study only; '%s' is extra\n", argv[state + 1]);
        return 2;
    }
    rc_error err = {0};
    if (shape) {
        rc_shape_options so = {0};
        so.kind = shape;
        so.base = base;
        so.out = out;
        so.max_evals = (int)evals;
        so.verbose = progress >= 0;
        so.assets_dir = getenv("ROTOCHUTE_ASSETS"); /* the libraries read no environment */
        int rc = rc_shape_run(&so, &err);
        if (rc != RC_OK)
            fprintf(stderr, "rotochute sweep --shape: %s\n", err.msg);
        return rc;
    }
    if (!study_path) {
        usage(stderr);
        return 2;
    }
    rc_study *st = rc_study_load(study_path, &err);
    if (!st) {
        fprintf(stderr, "%s\n", err.msg);
        return 2;
    }
    if (dry_run) {
        printf("%s: %zu cases\n", rc_study_name(st), rc_study_n_cases(st));
        for (size_t k = 0; k < rc_study_n_keys(st); k++)
            printf("  %s\n", rc_study_key(st, k));
        rc_study_free(st);
        return 0;
    }
    char dflt[1024];
    if (!out) {
        snprintf(dflt, sizeof dflt, "out/studies/%s", rc_study_name(st));
        out = dflt;
    }
    rc_sweep_options opt = {0};
    opt.jobs = (int)jobs;
    opt.out_dir = out;
    opt.use_cache = use_cache;
    opt.max_new = max_new;
    opt.progress = progress;
    opt.assets_dir = getenv("ROTOCHUTE_ASSETS");
    opt.mpi = getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") ||
              getenv("PMIX_RANK"); /* under mpirun */
    int rc = rc_sweep_run(st, &opt, &err);
    if (rc != RC_OK)
        fprintf(stderr, "rotochute sweep: %s\n", err.msg);
    rc_study_free(st);
    rc_studies_finalize();
    return rc == RC_OK ? 0 : rc == RC_ERR_INPUT ? 2 : 1;
}
