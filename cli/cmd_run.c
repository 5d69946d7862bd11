/* cmd_run.c - `rotochute run SCENE [--set KEY=VALUE]... [--out DIR] [--video FILE [render options]]` */
#include <getopt.h>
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
    fprintf(
        fp,
        "usage: rotochute run SCENE.yaml [--set KEY=VALUE]... [--out DIR] [--no-history]\n"
        "                     [--no-snapshots] [--snapshot-hz HZ] [--video FILE [RENDER OPTIONS]]\n"
        "       rotochute run --schema     (print every scene key as a Markdown table)\n"
        "Writes DIR/summary.json, DIR/history.csv and DIR/snapshots.rcs (default DIR:\n"
        "out/SCENE-NAME). Exit status: 0 ok, 2 bad input, 3 diverged.\n");
}

/* More --set options than any scene has keys, many times over. */
#define MAX_SETS 4096

enum { O_SET = 256, O_OUT, O_NOHIST, O_NOSNAP, O_SNAPHZ, O_VIDEO, O_SCHEMA };

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"schema", no_argument, NULL, O_SCHEMA},
                                         {"set", required_argument, NULL, O_SET},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"no-history", no_argument, NULL, O_NOHIST},
                                         {"no-snapshots", no_argument, NULL, O_NOSNAP},
                                         {"snapshot-hz", required_argument, NULL, O_SNAPHZ},
                                         {"video", required_argument, NULL, O_VIDEO},
                                         {NULL, 0, NULL, 0}};

/* Where --video is: what follows its value are render options, which the
 * run's scan must not see. argc when there is none. */
static int video_at(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--"))
            break;
        if (strncmp(a, "--", 2))
            continue;
        size_t n = strcspn(a + 2, "=");
        for (const struct option *lo = longopts; lo->name; lo++)
            if (strlen(lo->name) == n && !strncmp(lo->name, a + 2, n)) {
                if (lo->val == O_VIDEO)
                    return i;
                if (lo->has_arg == required_argument && !a[2 + n])
                    i++; /* its value */
            }
    }
    return argc;
}

int cmd_run(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL, *video = NULL, *v;
    int hist = 1, snaps = 1, video_argi = argc, c, state = 0;
    double snap_hz = 0;
    const char *sets[MAX_SETS];
    int nsets = 0;
    int vi = video_at(argc, argv);
    if (vi < argc) { /* --video FILE or --video=FILE, then the render options */
        const char *eq = strchr(argv[vi], '=');
        video = eq ? eq + 1 : vi + 1 < argc ? argv[vi + 1] : NULL;
        video_argi = eq ? vi + 1 : vi + 2;
        if (!video)
            return opt_refuse("run", "--video", NULL, "no value; expected --video VALUE"), 2;
    }
    while ((c = opt_next("run", vi, argv, "h", longopts, &state, &v)) != -1) {
        switch (c) {
        case 'h':
            usage(stdout);
            return 0;
        case O_SCHEMA: {
            char *md = rc_schema_markdown();
            if (!md) {
                fprintf(stderr, "rotochute run: --schema: out of memory\n");
                return 1;
            }
            fputs(md, stdout);
            free(md);
            return 0;
        }
        case O_SET:
            if (nsets >= MAX_SETS) {
                fprintf(stderr, "rotochute run: --set: more than %d options; expected at most %d\n",
                        MAX_SETS, MAX_SETS);
                return 2;
            }
            sets[nsets++] = v;
            break;
        case O_OUT:
            out = v;
            break;
        case O_NOHIST:
            hist = 0;
            break;
        case O_NOSNAP:
            snaps = 0;
            break;
        case O_SNAPHZ:
            if (opt_scene_number("run", "--snapshot-hz", v, "sim.snapshot_hz", &snap_hz))
                return 2;
            break;
        default:
            return 2;
        }
    }
    if (state < vi)
        scene_path = argv[state];
    if (state + 1 < vi) {
        fprintf(stderr, "rotochute run: unexpected argument '%s'; expected one SCENE file\n",
                argv[state + 1]);
        return 2;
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
        if (rc_same_file(f, scene_path) || rc_same_file(video, f) ||
            rc_same_file(video, scene_path)) {
            fprintf(
                stderr, "rotochute run: %s would overwrite %s; expected another --out or --video\n",
                rc_same_file(f, scene_path) ? f : video, rc_same_file(video, f) ? f : scene_path);
            rc_scene_free(s);
            return 2;
        }
    }
    /* the engine reads no environment: the default hull's folder is given */
    rc_run_options opt = {.out_dir = out,
                          .write_history = hist,
                          .write_snapshots = snaps,
                          .snapshot_hz = snap_hz,
                          .assets_dir = getenv("ROTOCHUTE_ASSETS")};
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
    char *nulls = rc_summary_nulls(&sum); /* why summary.json holds a null */
    fputs(nulls ? nulls : "rotochute run: out of memory listing the nulls of summary.json\n",
          stderr);
    free(nulls);
    const rc_hop_summary *h = &sum.hop[0];
    fprintf(stderr,
            "%s: %d hop%s; hop 1: max altitude %.3f m, range %.3f m, distance %.3f m, launch pitch "
            "%.2f deg, %.1f hops per battery; %ld steps in %.1f ms -> %s/\n",
            rc_scene_name(s), sum.n_hops, sum.n_hops == 1 ? "" : "s", h->max_altitude_m, h->range_m,
            h->distance_m, h->launch_pitch_deg, h->hops_per_battery, sum.steps,
            sum.wall_time_s * 1e3, out);
    rc_scene_free(s);
    if (video) {
        char snap[1100];
        snprintf(snap, sizeof snap, "%s/snapshots.rcs", out);
        return cli_render_video(snap, video, argc - video_argi, argv + video_argi);
    }
    return 0;
}
