/* rc_render.h - public API of the renderer: snapshot stream -> MP4 / PNG.
 * Links rc_snapshot, OSMesa, FFmpeg, libpng and cairo; never the engine. */
#ifndef RC_RENDER_H
#define RC_RENDER_H

#include <stddef.h>
#include <stdint.h>

#define RC_RENDER_MAX_CAMERAS 4
#define RC_RENDER_MAX_WORKERS 8

typedef struct rc_render_opts {
    const char *video;         /* MP4 output, or NULL */
    const char *frames_dir;    /* PNG frames into this directory, or NULL */
    const double *frame_times; /* with frames_dir: only these snapshot times */
    int n_frame_times;
    const char *contact_sheet; /* PNG of launch, apex, touchdown, rest, or NULL */
    const char *preview;       /* looping GIF preview (launch, apex, landing), or NULL */
    const char *poster;        /* PNG of the touchdown frame, or NULL */
    int preview_width, preview_height, preview_fps; /* default 480x270, 10 fps */
    int width, height;                              /* default 1280x720; even */
    int fps;                                        /* default 30 */
    double speed;                       /* playback speed, default 1 (0.25 = slow motion) */
    int time_auto;                      /* 1: event-aware time (slow motion around
                                * contact events, fast-forward at rest; see
                                * rr_timemap.h); 0 (default): constant speed */
    int cameras[RC_RENDER_MAX_CAMERAS]; /* rr_cam_kind values; several = split screen */
    int n_cameras;
    int crf;                /* default 20 */
    const char *preset;     /* default "superfast" */
    int threads;            /* x264 threads, default 1 (the bytes depend on it) */
    int bframes;            /* x264 B-frames, default 0; -1 = the preset's */
    int workers;            /* frames drawn in parallel, each on its own OSMesa
                         * context; 0 = one per CPU (at most 8); the bytes do
                         * not depend on it */
    int msaa;               /* samples (>= 2: MSAA); default 0 */
    int supersample;        /* 1 (default) .. 4: draw at that many times the width
                         * and height and average blocks (a reference picture
                         * for bench_aa; 4 = 16 samples a pixel) */
    int fxaa;               /* with msaa 0: FXAA post-process; default 1 */
    int shadow_size;        /* default 1024 (a 7 m square); 0 = none */
    int hud;                /* default 1 */
    const char *assets_dir; /* hull_visual.obj and hull_visual_lod.obj; NULL =
                             * the build's assets folder (the CLI passes
                             * $ROTOCHUTE_ASSETS) */
    int verbose;            /* progress on stderr: a line per 10 % (updated in place
                         * on a terminal) and a final line */
    uint64_t max_frames;    /* 0 = all (benchmarks) */
    int render_only;        /* benchmarks: draw every video frame, write nothing */
    /* called after each video/every-frame frame is complete (tests: RSS);
     * from a render worker's thread, one call at a time, in frame order */
    void (*on_frame)(void *user, uint64_t i, uint64_t n);
    void *user;
    /* tests: for every video frame (i its index) or still (i UINT64_MAX) and
     * view, the vehicle's projected box and the boxes of the ground labels
     * drawn in the frame, in image pixels (x0, y0, x1, y1); called from the
     * worker that drew the frame, possibly while other workers call it too
     * (use one worker) */
    void (*on_boxes)(void *user, uint64_t i, const double vehicle[4], const double *labels,
                     int n_labels);
} rc_render_opts;

void rc_render_opts_init(rc_render_opts *o);
/* rc_render_opts_init, then PNG frames into dir at w x h from the cameras
 * of the list (rc_render_parse_cameras), on one worker: at the n snapshot
 * times given (t_%09.4f.png), or with n = 0 every video frame; the stills
 * of the regression tool and the benchmarks.  -1 on an unknown camera. */
int rc_render_opts_frames(rc_render_opts *o, const char *cameras, int w, int h, const char *dir,
                          const double *times, int n);
/* Video frames for a stream of this duration: round(duration * fps / speed), >= 1. */
uint64_t rc_render_frame_count(double duration_s, int fps, double speed);
/* The number of render workers o asks for (o->workers, or one per CPU). */
int rc_render_workers(const rc_render_opts *o);
/* Parses "follow" or "side,top,..." into o->cameras; -1 on an unknown name. */
int rc_render_parse_cameras(const char *list, rc_render_opts *o);
/* Renders; returns 0, 1 on a runtime failure (OSMesa, encoder, I/O) or 2 on
 * bad input (unreadable, truncated or wrong-version snapshots, bad options);
 * err holds one line.  Outputs appear under their final names only when
 * complete. */
int rc_render(const char *snapshots, const rc_render_opts *o, char *err, size_t errlen);

#endif
