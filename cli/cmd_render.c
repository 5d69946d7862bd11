/* cmd_render.c - `rotochute render SNAPSHOTS --out hop.mp4 [options]` and the
 * `rotochute run SCENE --video FILE` hook.  Options are described in
 * docs/render.md; bad usage is one line on stderr and exit status 2. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "opt.h"
#include "rc_base.h"
#include "rc_render.h"
#include "snapshot.h"

#define MAX_TIMES 256

static const char *USAGE =
    "usage: rotochute render SNAPSHOTS [--out hop.mp4] [--camera follow|side|top|orbit|contact"
    "[,...]] [--size WxH] [--fps N] [--speed X] [--frames DIR] [--frame-times t1,t2,...] "
    "[--contact-sheet FILE.png] [--crf N] [--preset P] [--bframes N] [--threads N] [--jobs N] "
    "[--aa msaa|fxaa|none] "
    "[--msaa N] "
    "[--shadow-size N] [--no-hud] [--quiet]";

static int bad(const char *msg, const char *arg)
{
    if (arg)
        fprintf(stderr, "rotochute render: %s '%s' (try --help)\n", msg, arg);
    else
        fprintf(stderr, "rotochute render: %s (try --help)\n", msg);
    return 2;
}

/* Parses render options from argv[i0..argc); snapshots/out may be preset. */
static int parse(int argc, char **argv, int i0, rc_render_opts *o, const char **snap,
                 double *times)
{
    for (int i = i0; i < argc; i++) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
#define NEED_ARG                                                                              \
    do {                                                                                      \
        if (!v)                                                                               \
            return bad("missing value after", a);                                             \
        i++;                                                                                  \
    } while (0)
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            printf("%s\n", USAGE);
            return 1;
        } else if (!strcmp(a, "--out") || !strcmp(a, "-o")) {
            NEED_ARG;
            o->video = v;
        } else if (!strcmp(a, "--camera")) {
            NEED_ARG;
            if (rc_render_parse_cameras(v, o) != 0)
                return bad("unknown camera list (follow, side, top, orbit, contact; up to 4)", v);
        } else if (!strcmp(a, "--size")) {
            NEED_ARG;
            int w, h;
            if (opt_size("render", a, v, 16, 7680, &w, &h) != 0)
                return 2;
            if (h > 4320)
                return bad("--size: height above 4320 (WxH, 16x16 .. 7680x4320)", v);
            if ((w & 1) || (h & 1)) {
                fprintf(stderr,
                        "rotochute render: --size %s: width and height must be even for H.264 "
                        "yuv420p; use %dx%d\n",
                        v, w + (w & 1), h + (h & 1));
                return 2;
            }
            o->width = w;
            o->height = h;
        } else if (!strcmp(a, "--fps")) {
            NEED_ARG;
            if (opt_int("render", a, v, 1, 240, &o->fps) != 0)
                return 2;
        } else if (!strcmp(a, "--speed")) {
            NEED_ARG;
            if (opt_double("render", a, v, 1e-6, 1000, "a playback speed", &o->speed) != 0)
                return 2;
            o->time_auto = 0; /* a constant factor */
        } else if (!strcmp(a, "--time")) {
            NEED_ARG;
            if (!strcmp(v, "auto"))
                o->time_auto = 1;
            else if (!strcmp(v, "constant"))
                o->time_auto = 0;
            else
                return bad("unknown --time (auto, constant)", v);
        } else if (!strcmp(a, "--preview")) {
            NEED_ARG;
            size_t l = strlen(v);
            if (l < 5 || strcmp(v + l - 4, ".gif") != 0)
                return bad("bad --preview (a FILE.gif)", v);
            o->preview = v;
        } else if (!strcmp(a, "--poster")) {
            NEED_ARG;
            size_t l = strlen(v);
            if (l < 5 || strcmp(v + l - 4, ".png") != 0)
                return bad("bad --poster (a FILE.png)", v);
            o->poster = v;
        } else if (!strcmp(a, "--frames")) {
            NEED_ARG;
            o->frames_dir = v;
        } else if (!strcmp(a, "--frame-times")) {
            NEED_ARG;
            int n;
            if (opt_doubles("render", a, v, -RC_SNAP_MAX_TIME_S, RC_SNAP_MAX_TIME_S, times, MAX_TIMES, &n) != 0)
                return 2;
            o->frame_times = times;
            o->n_frame_times = n;
        } else if (!strcmp(a, "--contact-sheet")) {
            NEED_ARG;
            o->contact_sheet = v;
        } else if (!strcmp(a, "--crf")) {
            NEED_ARG;
            if (opt_int("render", a, v, 0, 51, &o->crf) != 0)
                return 2;
        } else if (!strcmp(a, "--preset")) {
            NEED_ARG;
            static const char *const presets[] = {"ultrafast", "superfast", "veryfast",
                                                  "faster",    "fast",      "medium",
                                                  "slow",      "slower",    "veryslow"};
            int ok = 0;
            for (size_t k = 0; k < sizeof presets / sizeof presets[0]; k++)
                ok |= !strcmp(v, presets[k]);
            if (!ok)
                return bad("unknown --preset (ultrafast .. veryslow)", v);
            o->preset = v;
        } else if (!strcmp(a, "--threads")) {
            NEED_ARG;
            if (opt_int("render", a, v, 1, 64, &o->threads) != 0)
                return 2;
        } else if (!strcmp(a, "--bframes")) {
            NEED_ARG;
            if (!strcmp(v, "preset"))
                o->bframes = -1;
            else if (opt_int("render", a, v, 0, 16, &o->bframes) != 0)
                return 2;
        } else if (!strcmp(a, "--jobs")) {
            NEED_ARG;
            if (opt_int("render", a, v, 1, RC_RENDER_MAX_WORKERS, &o->workers) != 0)
                return 2;
        } else if (!strcmp(a, "--msaa")) {
            NEED_ARG;
            if (opt_int("render", a, v, 0, 16, &o->msaa) != 0)
                return 2;
            o->fxaa = 0; /* N samples, or 0: no anti-aliasing */
        } else if (!strcmp(a, "--aa")) {
            NEED_ARG;
            if (!strcmp(v, "msaa")) {
                o->msaa = o->msaa > 1 ? o->msaa : 4;
                o->fxaa = 0;
            } else if (!strcmp(v, "fxaa")) {
                o->msaa = 0;
                o->fxaa = 1;
            } else if (!strcmp(v, "none")) {
                o->msaa = 0;
                o->fxaa = 0;
            } else {
                return bad("unknown --aa (msaa, fxaa, none)", v);
            }
        } else if (!strcmp(a, "--shadow-size")) {
            NEED_ARG;
            if (opt_int("render", a, v, 0, 8192, &o->shadow_size) != 0)
                return 2;
        } else if (!strcmp(a, "--no-hud")) {
            o->hud = 0;
        } else if (!strcmp(a, "--quiet")) {
            o->verbose = 0;
        } else if (a[0] == '-' && a[1]) {
            return bad("unknown option", a);
        } else if (snap && !*snap) {
            *snap = a;
        } else {
            return bad("unexpected argument", a);
        }
#undef NEED_ARG
    }
    if (o->n_frame_times > 0 && !o->frames_dir)
        return bad("--frame-times needs --frames DIR", NULL);
    return 0;
}

static int run(const char *snap, const rc_render_opts *o)
{
    char err[1024] = "";
    const char *outs[] = {o->video, o->contact_sheet};
    for (int k = 0; k < 2; k++)
        if (rc_same_file(outs[k], snap)) {
            fprintf(stderr, "rotochute render: %s is the input %s; expected another output name\n",
                    outs[k], snap);
            return 2;
        }
    rc_render_opts ro = *o;
    ro.assets_dir = getenv("ROTOCHUTE_ASSETS"); /* the library reads no environment */
    int rc = rc_render(snap, &ro, err, sizeof err);
    if (rc != 0)
        fprintf(stderr, "rotochute render: %s\n", err[0] ? err : "failed");
    return rc;
}

int cmd_render(int argc, char **argv)
{
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.verbose = 1;
    o.time_auto = 1; /* --speed X or --time constant for a constant factor */
    double times[MAX_TIMES];
    const char *snap = NULL;
    int r = parse(argc, argv, 1, &o, &snap, times);
    if (r == 1)
        return 0; /* --help */
    if (r != 0)
        return r;
    if (!snap)
        return bad("missing SNAPSHOTS file", NULL);
    if (!o.video && !o.frames_dir && !o.contact_sheet && !o.preview && !o.poster)
        return bad("nothing to write: give --out FILE.mp4, --frames DIR, --preview FILE.gif, "
                   "--poster FILE.png or --contact-sheet FILE",
                   NULL);
    return run(snap, &o);
}

int cli_render_check(int argc, char **argv)
{
    rc_render_opts o;
    rc_render_opts_init(&o);
    double times[MAX_TIMES];
    int r = parse(argc, argv, 0, &o, NULL, times);
    return r == 1 ? -1 : r; /* -1: --help was printed */
}

int cli_render_video(const char *snapshots, const char *video, int argc, char **argv)
{
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.verbose = 1;
    o.time_auto = 1; /* the default for `run --video` */
    double times[MAX_TIMES];
    int r = parse(argc, argv, 0, &o, NULL, times);
    if (r == 1)
        return 0;
    if (r != 0)
        return r;
    o.video = video;
    return run(snapshots, &o);
}
