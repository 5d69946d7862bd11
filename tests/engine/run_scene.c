/*
 * run_scene - runs one scene into a directory with whichever engine build it
 * is linked to; test engine_clones_agree links it twice (rc_engine with its
 * per-CPU clones, rc_engine_noclones without) and compares the outputs.
 *
 *   run_scene SCENE OUTDIR
 */
#include <stdio.h>

#include "rotochute.h"

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: run_scene SCENE OUTDIR\n");
        return 2;
    }
    rc_error err;
    rc_scene *s = rc_scene_load(argv[1], &err);
    if (!s) {
        fprintf(stderr, "run_scene: %s\n", err.msg);
        return 2;
    }
    rc_run_options opt = {.out_dir = argv[2], .write_history = 1, .write_snapshots = 1, .quiet = 1};
    rc_summary sum;
    int rc = rc_run(s, &opt, &sum, &err);
    if (rc)
        fprintf(stderr, "run_scene: %s\n", err.msg);
    rc_scene_free(s);
    return rc ? 1 : 0;
}
