/* cmd_render.c - `rotochute render SNAPSHOTS --out hop.mp4 [options]` and the
 * `rotochute run SCENE --video FILE` hook.  Options are described in
 * docs/render.md; bad usage is one line on stderr and exit status 2. */
#include <errno.h>
#include <getopt.h>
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

enum {
    O_CAMERA = 256,
    O_SIZE,
    O_FPS,
    O_SPEED,
    O_TIME,
    O_PREVIEW,
    O_POSTER,
    O_FRAMES,
    O_FRAME_TIMES,
    O_SHEET,
    O_CRF,
    O_PRESET,
    O_THREADS,
    O_BFRAMES,
    O_JOBS,
    O_MSAA,
    O_AA,
    O_SHADOW,
    O_NOHUD,
    O_QUIET
};

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"out", required_argument, NULL, 'o'},
                                         {"camera", required_argument, NULL, O_CAMERA},
                                         {"size", required_argument, NULL, O_SIZE},
                                         {"fps", required_argument, NULL, O_FPS},
                                         {"speed", required_argument, NULL, O_SPEED},
                                         {"time", required_argument, NULL, O_TIME},
                                         {"preview", required_argument, NULL, O_PREVIEW},
                                         {"poster", required_argument, NULL, O_POSTER},
                                         {"frames", required_argument, NULL, O_FRAMES},
                                         {"frame-times", required_argument, NULL, O_FRAME_TIMES},
                                         {"contact-sheet", required_argument, NULL, O_SHEET},
                                         {"crf", required_argument, NULL, O_CRF},
                                         {"preset", required_argument, NULL, O_PRESET},
                                         {"threads", required_argument, NULL, O_THREADS},
                                         {"bframes", required_argument, NULL, O_BFRAMES},
                                         {"jobs", required_argument, NULL, O_JOBS},
                                         {"msaa", required_argument, NULL, O_MSAA},
                                         {"aa", required_argument, NULL, O_AA},
                                         {"shadow-size", required_argument, NULL, O_SHADOW},
                                         {"no-hud", no_argument, NULL, O_NOHUD},
                                         {"quiet", no_argument, NULL, O_QUIET},
                                         {NULL, 0, NULL, 0}};

static int size_option(const char *v, rc_render_opts *o)
{
    int w, h;
    if (opt_size("render", "--size", v, 16, 7680, &w, &h) != 0)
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
    return 0;
}

/* A file name option with the suffix it must have (".gif", ".png"). */
static int file_option(const char *v, const char *suffix, const char *what, const char **out)
{
    size_t l = strlen(v);
    if (l < 5 || strcmp(v + l - 4, suffix) != 0)
        return bad(what, v);
    *out = v;
    return 0;
}

static int preset_option(const char *v, rc_render_opts *o)
{
    static const char *const presets[] = {"ultrafast", "superfast", "veryfast", "faster",  "fast",
                                          "medium",    "slow",      "slower",   "veryslow"};
    int ok = 0;
    for (size_t k = 0; k < sizeof presets / sizeof presets[0]; k++)
        ok |= !strcmp(v, presets[k]);
    if (!ok)
        return bad("unknown --preset (ultrafast .. veryslow)", v);
    o->preset = v;
    return 0;
}

static int aa_option(const char *v, rc_render_opts *o)
{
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
    return 0;
}

/* One option into o: 0, 1 after --help, or 2 (bad, one line printed). */
static int render_option(int c, const char *v, rc_render_opts *o, double *times)
{
    int n;
    switch (c) {
    case 'h':
        printf("%s\n", USAGE);
        return 1;
    case 'o':
        o->video = v;
        return 0;
    case O_CAMERA:
        return rc_render_parse_cameras(v, o) != 0
                   ? bad("unknown camera list (follow, side, top, orbit, contact; up to 4)", v)
                   : 0;
    case O_SIZE:
        return size_option(v, o);
    case O_FPS:
        return opt_int("render", "--fps", v, 1, 240, &o->fps) != 0 ? 2 : 0;
    case O_SPEED:
        o->time_auto = 0; /* a constant factor */
        return opt_double("render", "--speed", v, 1e-6, 1000, "a playback speed", &o->speed) != 0
                   ? 2
                   : 0;
    case O_TIME:
        if (strcmp(v, "auto") && strcmp(v, "constant"))
            return bad("unknown --time (auto, constant)", v);
        o->time_auto = !strcmp(v, "auto");
        return 0;
    case O_PREVIEW:
        return file_option(v, ".gif", "bad --preview (a FILE.gif)", &o->preview);
    case O_POSTER:
        return file_option(v, ".png", "bad --poster (a FILE.png)", &o->poster);
    case O_FRAMES:
        o->frames_dir = v;
        return 0;
    case O_FRAME_TIMES:
        if (opt_doubles("render", "--frame-times", v, -RC_SNAP_MAX_TIME_S, RC_SNAP_MAX_TIME_S,
                        times, MAX_TIMES, &n) != 0)
            return 2;
        o->frame_times = times;
        o->n_frame_times = n;
        return 0;
    case O_SHEET:
        o->contact_sheet = v;
        return 0;
    case O_CRF:
        return opt_int("render", "--crf", v, 0, 51, &o->crf) != 0 ? 2 : 0;
    case O_PRESET:
        return preset_option(v, o);
    case O_THREADS:
        return opt_int("render", "--threads", v, 1, 64, &o->threads) != 0 ? 2 : 0;
    case O_BFRAMES:
        if (!strcmp(v, "preset")) {
            o->bframes = -1;
            return 0;
        }
        return opt_int("render", "--bframes", v, 0, 16, &o->bframes) != 0 ? 2 : 0;
    case O_JOBS:
        return opt_int("render", "--jobs", v, 1, RC_RENDER_MAX_WORKERS, &o->workers) != 0 ? 2 : 0;
    case O_MSAA:
        o->fxaa = 0; /* N samples, or 0: no anti-aliasing */
        return opt_int("render", "--msaa", v, 0, 16, &o->msaa) != 0 ? 2 : 0;
    case O_AA:
        return aa_option(v, o);
    case O_SHADOW:
        return opt_int("render", "--shadow-size", v, 0, 8192, &o->shadow_size) != 0 ? 2 : 0;
    case O_NOHUD:
        o->hud = 0;
        return 0;
    case O_QUIET:
        o->verbose = 0;
        return 0;
    default:
        return 2;
    }
}

/* Parses the render options of argv[1..argc) (argv[0] names the command);
 * snap NULL: no SNAPSHOTS argument is expected (`run --video`). */
static int parse(int argc, char **argv, rc_render_opts *o, const char **snap, double *times)
{
    const char *v;
    int c, state = 0;
    while ((c = opt_next("render", argc, argv, "ho:", longopts, &state, &v)) != -1) {
        int r = render_option(c, v, o, times);
        if (r)
            return r;
    }
    for (int i = state; i < argc; i++) {
        if (snap && !*snap)
            *snap = argv[i];
        else
            return bad("unexpected argument", argv[i]);
    }
    if (o->n_frame_times > 0 && !o->frames_dir)
        return bad("--frame-times needs --frames DIR", NULL);
    return 0;
}

/* parse() of the render options after `run ... --video FILE`: argv[0] is
 * already an option, so a name is put before them. */
static int parse_after_video(int argc, char **argv, rc_render_opts *o, double *times)
{
    char **av = malloc(((size_t)argc + 2) * sizeof *av);
    if (!av) {
        fprintf(stderr, "rotochute render: out of memory for the options\n");
        return 2; /* not 1: that is --help */
    }
    av[0] = "render";
    memcpy(av + 1, argv, (size_t)argc * sizeof *av);
    av[argc + 1] = NULL;
    int r = parse(argc + 1, av, o, NULL, times);
    free(av);
    return r;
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
    int r = parse(argc, argv, &o, &snap, times);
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
    int r = parse_after_video(argc, argv, &o, times);
    return r == 1 ? -1 : r; /* -1: --help was printed */
}

int cli_render_video(const char *snapshots, const char *video, int argc, char **argv)
{
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.verbose = 1;
    o.time_auto = 1; /* the default for `run --video` */
    double times[MAX_TIMES];
    int r = parse_after_video(argc, argv, &o, times);
    if (r == 1)
        return 0;
    if (r != 0)
        return r;
    o.video = video;
    return run(snapshots, &o);
}
