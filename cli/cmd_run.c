/* cmd_run.c - `rotochute run SCENE [--set KEY=VALUE]... [--out DIR] [--video FILE [render options]]` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "opt.h"
#include "rc_base.h"
#include "rotochute.h"

char *rc_schema_markdown(void);

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: rotochute run SCENE.yaml [--set KEY=VALUE]... [--out DIR] [--no-history]\n"
            "                     [--no-snapshots] [--snapshot-hz HZ] [--video FILE [RENDER OPTIONS]]\n"
            "       rotochute run --schema     (print every scene key as a Markdown table)\n"
            "Writes DIR/summary.json, DIR/history.csv and DIR/snapshots.rcs (default DIR:\n"
            "out/SCENE-NAME). Exit status: 0 ok, 2 bad input, 3 diverged.\n");
}

/* More --set options than any scene has keys, many times over. */
#define MAX_SETS 4096

int cmd_run(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL, *video = NULL, *v;
    int hist = 1, snaps = 1, video_argi = argc, m;
    double snap_hz = 0;
    const char *sets[MAX_SETS];
    int nsets = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--schema")) {
            char *md = rc_schema_markdown();
            fputs(md, stdout);
            free(md);
            return 0;
        } else if ((m = opt_arg("run", argc, argv, &i, "--set", NULL, &v))) {
            if (m < 0)
                return 2;
            if (nsets >= MAX_SETS) {
                fprintf(stderr, "rotochute run: --set: more than %d options; expected at most %d\n",
                        MAX_SETS, MAX_SETS);
                return 2;
            }
            sets[nsets++] = v;
        } else if ((m = opt_arg("run", argc, argv, &i, "--out", NULL, &v))) {
            if (m < 0)
                return 2;
            out = v;
        } else if (!strcmp(a, "--no-history")) {
            hist = 0;
        } else if (!strcmp(a, "--no-snapshots")) {
            snaps = 0;
        } else if ((m = opt_arg("run", argc, argv, &i, "--snapshot-hz", NULL, &v))) {
            if (m < 0 || opt_scene_number("run", "--snapshot-hz", v, "sim.snapshot_hz", &snap_hz))
                return 2;
        } else if ((m = opt_arg("run", argc, argv, &i, "--video", NULL, &v))) {
            if (m < 0)
                return 2;
            video = v;
            video_argi = i + 1; /* the rest are render options */
            break;
        } else if (a[0] == '-') {
            fprintf(stderr, "rotochute run: unknown option '%s'; expected --set, --out, --video, "
                            "--no-history, --no-snapshots, --snapshot-hz\n", a);
            return 2;
        } else if (!scene_path) {
            scene_path = a;
        } else {
            fprintf(stderr, "rotochute run: unexpected argument '%s'; expected one SCENE file\n", a);
            return 2;
        }
    }
    if (!scene_path) {
        usage(stderr);
        return 2;
    }
    if (video) { /* every render option checked before any work */
        int r = cli_render_check(argc - video_argi, argv + video_argi);
        if (r)
            return r < 0 ? 0 : r;
    }
    rc_error err;
    rc_scene *s = rc_scene_load(scene_path, &err);
    if (!s) {
        fprintf(stderr, "rotochute: %s\n", err.msg);
        return 2;
    }
    for (int i = 0; i < nsets; i++)
        if (rc_scene_set_arg(s, sets[i], &err)) {
            fprintf(stderr, "rotochute: %s\n", err.msg);
            rc_scene_free(s);
            return 2;
        }
    char outbuf[1024], name[256];
    if (!out) {
        snprintf(outbuf, sizeof outbuf, "out/%s",
                 rc_folder_name(rc_scene_name(s), name, sizeof name));
        out = outbuf;
    }
    if (video)
        snaps = 1;
    /* no output may replace an input (the scene) or another output */
    static const char *const names[] = {"summary.json", "history.csv", "snapshots.rcs"};
    for (int k = 0; k < 3; k++) {
        char f[1100];
        snprintf(f, sizeof f, "%s/%s", out, names[k]);
        if (rc_same_file(f, scene_path) || rc_same_file(video, f) || rc_same_file(video, scene_path)) {
            fprintf(stderr, "rotochute run: %s would overwrite %s; expected another --out or --video\n",
                    rc_same_file(f, scene_path) ? f : video,
                    rc_same_file(video, f) ? f : scene_path);
            rc_scene_free(s);
            return 2;
        }
    }
    /* the engine reads no environment: the default hull's folder is given */
    rc_run_options opt = {.out_dir = out, .write_history = hist, .write_snapshots = snaps,
                          .snapshot_hz = snap_hz, .assets_dir = getenv("ROTOCHUTE_ASSETS")};
    /* bad input (a hull file, mass properties) is refused before the folder exists */
    if (rc_run_validate(s, &opt, &err) != RC_OK) {
        fprintf(stderr, "rotochute: %s\n", err.msg);
        rc_scene_free(s);
        return err.code == RC_ERR_INPUT ? 2 : 1;
    }
    /* one run at a time in a folder (another waits), so the set is one run's */
    int lock = rc_mkdir_p(out, err.msg, sizeof err.msg) == 0
                   ? rc_lock_dir(out, "rotochute run", err.msg, sizeof err.msg)
                   : -1;
    if (lock < 0) {
        fprintf(stderr, "rotochute run: %s\n", err.msg);
        rc_scene_free(s);
        return 1;
    }
    rc_summary sum;
    int rc = rc_run(s, &opt, &sum, &err);
    close(lock);
    if (rc) {
        fprintf(stderr, "rotochute: %s\n", err.msg);
        rc_scene_free(s);
        return rc;
    }
    const rc_hop_summary *h = &sum.hop[0];
    fprintf(stderr,
            "%s: %d hop%s; hop 1: max altitude %.3f m, range %.3f m, distance %.3f m, launch pitch "
            "%.2f deg, %.1f hops per battery; %ld steps in %.1f ms -> %s/\n",
            rc_scene_name(s), sum.n_hops, sum.n_hops == 1 ? "" : "s", h->max_altitude_m,
            h->range_m, h->distance_m, h->launch_pitch_deg, h->hops_per_battery, sum.steps,
            sum.wall_time_s * 1e3, out);
    rc_scene_free(s);
    if (video) {
        char snap[1100];
        snprintf(snap, sizeof snap, "%s/snapshots.rcs", out);
        return cli_render_video(snap, video, argc - video_argi, argv + video_argi);
    }
    return 0;
}
