/* rr_render.c - the render job: open the stream, scan it (the track and
 * the time map, rr_timemap.h, which gives every video frame's snapshot
 * time), then render the
 * video frames on a pool of workers, each with its own OSMesa context, scene
 * and stream reader (frame i is a function of its time only, so the frames
 * do not depend on which worker drew them).  A worker claims the next frame,
 * samples it, draws every camera tile, overlays the HUD, writes its PNG, then
 * waits for its turn and hands the frame to the encoder: frames reach the
 * encoder in order.  Worker 0 then draws the stills, the poster, the GIF
 * preview (its own scene at the preview's size) and the contact sheet.
 * Each worker reuses one frame buffer, so memory does not grow with the
 * video's length. */
#include "rc_render.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "rc_base.h"
#include "rc_pool.h"
#include "rr_camera.h"
#include "rr_encoder.h"
#include "rr_gif.h"
#include "rr_gl.h"
#include "rr_hud.h"
#include "rr_png.h"
#include "rr_scene.h"
#include "rr_timemap.h"
#include "rr_track.h"
#include "snapshot.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void rc_render_opts_init(rc_render_opts *o)
{
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 720;
    o->fps = 30;
    o->speed = 1.0;
    o->cameras[0] = RR_CAM_FOLLOW;
    o->n_cameras = 1;
    o->crf = 20;
    o->preset = "superfast";
    o->threads = 1;
    o->bframes = 0;
    o->msaa = 0; /* FXAA: as close to a 16x supersampled reference as 4x MSAA
                  * (docs/render.md, "Anti-aliasing") at about twice the speed */
    o->fxaa = 1;
    o->shadow_size = 1024;
    o->hud = 1;
    o->preview_width = 480;
    o->preview_height = 270;
    o->preview_fps = 10;
}

int rc_render_opts_frames(rc_render_opts *o, const char *cameras, int w, int h, const char *dir,
                          const double *times, int n)
{
    rc_render_opts_init(o);
    o->width = w;
    o->height = h;
    o->workers = 1;
    o->frames_dir = dir;
    o->frame_times = times;
    o->n_frame_times = n;
    return rc_render_parse_cameras(cameras, o) != 0 ? -1 : 0;
}

uint64_t rc_render_frame_count(double duration_s, int fps, double speed)
{
    double n = floor(duration_s * fps / speed + 0.5);
    return n < 1 ? 1 : (uint64_t)n;
}

int rc_render_parse_cameras(const char *list, rc_render_opts *o)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    int n = 0;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        int k = rr_cam_parse(tok);
        if (k < 0 || n >= RC_RENDER_MAX_CAMERAS)
            return -1;
        o->cameras[n++] = k;
    }
    if (n == 0)
        return -1;
    o->n_cameras = n;
    return 0;
}

/* Tiles: 1 full; 2 side by side; 3 one wide on top, two below; 4 a 2x2
 * grid.  With the HUD a split screen leaves the band at the bottom of the
 * frame to the main HUD. */
static void layout(int n, int W, int H, int hud, rr_view *v)
{
    memset(v, 0, sizeof(rr_view) * (size_t)n);
    if (hud)
        H -= rr_hud_band(W, H, n);
    int hw = W / 2, hh = H / 2;
    if (n == 1) {
        v[0].w = W;
        v[0].h = H;
    } else if (n == 2) {
        v[0].w = hw;
        v[0].h = H;
        v[1].x = hw;
        v[1].w = W - hw;
        v[1].h = H;
    } else if (n == 3) {
        v[0].w = W;
        v[0].h = hh;
        v[1].y = v[2].y = hh;
        v[1].h = v[2].h = H - hh;
        v[1].w = hw;
        v[2].x = hw;
        v[2].w = W - hw;
    } else {
        for (int i = 0; i < 4; i++) {
            v[i].x = (i % 2) ? hw : 0;
            v[i].y = (i / 2) ? hh : 0;
            v[i].w = (i % 2) ? W - hw : hw;
            v[i].h = (i / 2) ? H - hh : hh;
        }
    }
}

/* Each tile's box that the overlay covers (rr_hud_keep_clear), for the
 * side camera; the tiles are laid out at ss times the W x H image the
 * overlay is drawn on. */
static void keep_clear(int n, int W, int H, int ss, int hud, const int *cams,
                       const char *const *captions, rr_view *v)
{
    for (int i = 0; i < n; i++) {
        rr_view v1 = v[i];
        v1.h /= ss;
        int box[2];
        rr_hud_keep_clear(W, H, n, i, &v1, (rr_cam_kind)cams[i], hud, captions ? captions[i] : NULL,
                          box);
        v[i].clear_w = ss * box[0];
        v[i].clear_h = ss * box[1];
    }
}

typedef struct pool pool;

/* One worker: its context, scene and reader; the header and the track are
 * the pool's, shared read-only. */
typedef struct job {
    const rc_render_opts *o;
    rc_snap_reader *rd;
    const rc_snap_header *h;
    const rr_track *tr;
    const rr_timemap *tm;
    rr_gl *gl;
    rr_scene *sc;
    rc_snap_frame f;
    uint8_t *ss_buf; /* with supersampling: the averaged frame */
    pool *P;
    int id;
} job;

struct pool {
    const rc_render_opts *o;
    const char *snapshots;
    const rc_snap_header *h;
    const rr_track *tr;
    const rr_timemap *tm;
    uint64_t n; /* video / every-frame frames */
    int nw;     /* workers */
    int every_frame_png, stills;
    rr_encoder *enc;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    uint64_t claimed, emitted; /* next frame to draw; next to hand over */
    int failed, rc, tty;
    char err[512];
    double t_start;
    int last_decile; /* progress: the last 10 % step printed */
    job jobs[RC_RENDER_MAX_WORKERS];
};

static void hud_info(const job *j, const rc_snap_frame *f, rr_hud_info *hi)
{
    memset(hi, 0, sizeof *hi);
    hi->scene = j->h->scene_name;
    hi->t_s = f->t_s;
    hi->altitude_m = -f->cg_m[2];
    hi->vz_mps = -f->vel_mps[2];
    hi->thrust_N = f->thrust_N;
    hi->power_W = f->power_W;
    hi->range_m = f->cg_m[0] - j->tr->pos[0];
    hi->rotor_rpm = f->rotor_speed_rpm;
    double phi, th, psi;
    rc_quat_to_euler321(f->quat, &phi, &th, &psi);
    hi->pitch_deg = th * 180 / M_PI;
    hi->charge_mAh = f->charge_mAh;
    hi->wind_mps =
        sqrt(j->h->wind_mps[0] * j->h->wind_mps[0] + j->h->wind_mps[1] * j->h->wind_mps[1] +
             j->h->wind_mps[2] * j->h->wind_mps[2]);
    hi->factor = rr_timemap_factor(j->tm, f->t_s);
    hi->phase = rr_timemap_phase(j->tm, f->t_s, f->flags);
    hi->powered = (f->flags & RC_SNAP_POWERED) != 0;
    hi->hop = (int)f->hop;
    for (uint32_t i = 0; i < f->n_contacts; i++) {
        if (f->contacts[i].state == RC_CONTACT_STICK)
            hi->n_stick++;
        else if (f->contacts[i].state == RC_CONTACT_SLIP)
            hi->n_slip++;
        else
            hi->n_sep++;
    }
}

/* Block average of an (ss w) x (ss h) BGRA image into w x h. */
static void downsample(const uint8_t *src, int stride, int ss, uint8_t *dst, int w, int h)
{
    int n = ss * ss;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 4; c++) {
                int sum = 0;
                for (int dy = 0; dy < ss; dy++)
                    for (int dx = 0; dx < ss; dx++)
                        sum += src[(size_t)(ss * y + dy) * (size_t)stride +
                                   4 * (size_t)(ss * x + dx) + (size_t)c];
                dst[4 * ((size_t)y * (size_t)w + (size_t)x) + (size_t)c] =
                    (uint8_t)((sum + n / 2) / n);
            }
}

/* Camera cam's view v (viewport set) of the sampled and prepared frame at
 * time t, with the side view's inset close-up; the vehicle's box and the
 * inset for the HUD into hv. */
static void draw_view(job *j, rr_view *v, rr_cam_kind cam, double t, rr_hud_view *hv)
{
    rr_cam_setup(v, cam, j->tr, j->f.cg_m, t);
    rr_scene_draw_view(j->sc, &j->f, v);
    rr_scene_vehicle_rect(j->sc, &j->f, v, hv->vehicle);
    rr_view in;
    if (rr_cam_inset(v, &in)) {
        rr_cam_closeup(&in, j->tr, j->f.cg_m);
        rr_scene_draw_view(j->sc, &j->f, &in);
        hv->inset[0] = in.x;
        hv->inset[1] = in.y;
        hv->inset[2] = in.w;
        hv->inset[3] = in.h;
    }
}

/* Renders the picture at snapshot time t into the scene's buffer (frame i of
 * the video, or UINT64_MAX for a still). */
static int render_at(job *j, double t, uint64_t i, uint8_t **px, int *stride, char *err,
                     size_t errlen)
{
    const rc_render_opts *o = j->o;
    if (rc_snap_reader_sample(j->rd, t, &j->f, err, errlen) != 0)
        return 2;
    rr_view views[RC_RENDER_MAX_CAMERAS];
    rr_hud_view hv[RC_RENDER_MAX_CAMERAS];
    memset(hv, 0, sizeof hv);
    int ss = o->supersample > 1 ? o->supersample : 1;
    layout(o->n_cameras, ss * o->width, ss * o->height, o->hud, views);
    if (o->hud)
        keep_clear(o->n_cameras, o->width, o->height, ss, 1, o->cameras, NULL, views);
    rr_scene_prepare(j->sc, &j->f);
    for (int k = 0; k < o->n_cameras; k++)
        draw_view(j, &views[k], (rr_cam_kind)o->cameras[k], t, &hv[k]);
    *px = rr_scene_finish(j->sc, stride);
    if (ss > 1) {
        downsample(*px, *stride, ss, j->ss_buf, o->width, o->height);
        *px = j->ss_buf;
        *stride = 4 * o->width;
        for (int k = 0; k < o->n_cameras; k++) {
            views[k].x /= ss;
            views[k].y /= ss;
            views[k].w /= ss;
            views[k].h /= ss;
            for (int q = 0; q < 4; q++) {
                hv[k].vehicle[q] /= ss;
                hv[k].inset[q] /= ss;
            }
        }
    }
    if (o->hud) {
        rr_hud_info hi;
        hud_info(j, &j->f, &hi);
        double boxes[4 * 64];
        int nb = 0;
        rr_hud_draw(*px, o->width, o->height, *stride, &hi, views, hv, o->n_cameras, j->tr, j->h,
                    boxes, 64, &nb);
        if (o->on_boxes)
            for (int k = 0; k < o->n_cameras; k++)
                o->on_boxes(o->user, i, hv[k].vehicle, boxes, nb < 64 ? nb : 64);
    }
    return 0;
}

/* Launch, apex, touchdown and rest in a 2x2 sheet from the first camera,
 * with the side view's inset close-up (so the vehicle shows in a wide
 * frame, e.g. a 39 m climb); captions give the time and, once the motor
 * runs, the time from power-on. */
static int contact_sheet(job *j, char *err, size_t errlen)
{
    const rc_render_opts *o = j->o;
    const rr_track *tr = j->tr;
    const double times[4] = {tr->t_launch, tr->t_apex, tr->t_touchdown, tr->t_rest};
    const char *names[4] = {"launch", "apex", "touchdown", "rest"};
    rr_view v[4];
    rr_hud_view hv[4];
    memset(hv, 0, sizeof hv);
    char cap[4][160];
    const char *caps[4];
    for (int k = 0; k < 4; k++) {
        if (tr->t_power >= 0)
            snprintf(cap[k], sizeof cap[k], "%s  %.3f s, power-on %+.3f s", names[k], times[k],
                     times[k] - tr->t_power);
        else
            snprintf(cap[k], sizeof cap[k], "%s  t = %.3f s  (%s)", names[k], times[k],
                     j->h->scene_name);
        caps[k] = cap[k];
    }
    layout(4, o->width, o->height, 0, v);
    const int cams[4] = {o->cameras[0], o->cameras[0], o->cameras[0], o->cameras[0]};
    keep_clear(4, o->width, o->height, 1, 0, cams, caps, v);
    rr_cam_kind cam = (rr_cam_kind)o->cameras[0];
    for (int k = 0; k < 4; k++) {
        if (rc_snap_reader_sample(j->rd, times[k], &j->f, err, errlen) != 0)
            return 2;
        rr_scene_prepare(j->sc, &j->f);
        draw_view(j, &v[k], cam, times[k], &hv[k]);
        hv[k].caption = caps[k];
    }
    int stride;
    uint8_t *px = rr_scene_finish(j->sc, &stride);
    rr_hud_draw(px, o->width, o->height, stride, NULL, v, hv, 4, tr, j->h, NULL, 0, NULL);
    return rr_png_write(o->contact_sheet, px, o->width, o->height, stride, err, errlen) ? 1 : 0;
}

int rc_render_workers(const rc_render_opts *o)
{
    int n = o->workers;
    if (n <= 0) {
        long c = sysconf(_SC_NPROCESSORS_ONLN);
        n = c > 0 ? (int)c : 1;
    }
    return n < 1 ? 1 : n > RC_RENDER_MAX_WORKERS ? RC_RENDER_MAX_WORKERS : n;
}

/* Records the pool's first failure and wakes everyone. */
static void fail(pool *P, int rc, const char *msg)
{
    pthread_mutex_lock(&P->mu);
    if (!P->failed) {
        P->failed = 1;
        P->rc = rc;
        snprintf(P->err, sizeof P->err, "%s", msg);
    }
    pthread_cond_broadcast(&P->cv);
    pthread_mutex_unlock(&P->mu);
}

/* The scene's options for images of w x h pixels (ss: supersampled). */
static rr_scene_opts scene_opts(const rc_render_opts *o, int w, int h, int fxaa_threads, int ss)
{
    rr_scene_opts so = {.width = w,
                        .height = h,
                        .msaa = o->msaa,
                        .shadow_size = o->shadow_size,
                        .fxaa = o->fxaa,
                        .fxaa_threads = fxaa_threads,
                        .fxaa_lanes = 0,
                        .assets_dir = o->assets_dir,
                        .px_scale = ss};
    return so;
}

/* A worker's context, scene and reader (made on its own thread: an OSMesa
 * context is current in the thread that made it). */
static int job_open(job *j, char *err, size_t errlen)
{
    pool *P = j->P;
    const rc_render_opts *o = P->o;
    j->o = o;
    j->h = P->h;
    j->tr = P->tr;
    j->tm = P->tm;
    j->rd = rc_snap_reader_open(P->snapshots, err, errlen);
    if (!j->rd)
        return 2;
    j->gl = rr_gl_create(err, errlen);
    if (!j->gl)
        return 1;
    if (o->verbose && j->id == 0)
        fprintf(stderr, "rotochute render: %s\n", rr_gl_describe(j->gl));
    /* one FXAA thread per worker when there are several workers */
    int ss = o->supersample > 1 ? o->supersample : 1;
    rr_scene_opts so = scene_opts(o, ss * o->width, ss * o->height, P->nw > 1 ? 1 : 2, ss);
    if (ss > 1) {
        j->ss_buf = malloc(4 * (size_t)o->width * (size_t)o->height);
        if (!j->ss_buf) {
            snprintf(err, errlen, "out of memory");
            return 1;
        }
    }
    j->sc = rr_scene_create(j->h, j->tr, &so, err, errlen);
    return j->sc ? 0 : 1;
}

static void job_close(job *j)
{
    rr_scene_destroy(j->sc);
    free(j->ss_buf);
    rr_gl_destroy(j->gl);
    rc_snap_reader_close(j->rd);
}

/* After `done` frames: on a terminal one line updated in place, otherwise a
 * line per 10 %. */
static void progress(pool *P, uint64_t done)
{
    int decile = (int)(done * 10 / P->n);
    double dt = now_s() - P->t_start;
    double fps = dt > 0 ? (double)done / dt : 0;
    if (P->tty) {
        if (done % 15 == 0 || done == P->n)
            fprintf(stderr, "\rrender: %3d %% (%llu/%llu frames, %.0f frames/s)",
                    (int)(done * 100 / P->n), (unsigned long long)done, (unsigned long long)P->n,
                    fps);
    } else if (decile > P->last_decile) {
        P->last_decile = decile;
        fprintf(stderr, "render: %d %% (%llu/%llu frames, %.0f frames/s)\n", decile * 10,
                (unsigned long long)done, (unsigned long long)P->n, fps);
    }
}

/* Frame i, drawn by any worker, handed over in order. */
static int job_frame(job *j, uint64_t i, char *err, size_t errlen)
{
    pool *P = j->P;
    const rc_render_opts *o = P->o;
    double t = P->tm->t[i];
    uint8_t *px;
    int stride;
    int r = render_at(j, t, i, &px, &stride, err, errlen);
    if (r != 0)
        return r;
    if (P->every_frame_png) {
        char path[4096];
        snprintf(path, sizeof path, "%s/frame_%06llu.png", o->frames_dir, (unsigned long long)i);
        if (rr_png_write(path, px, o->width, o->height, stride, err, errlen) != 0)
            return 1;
    }
    pthread_mutex_lock(&P->mu);
    while (P->emitted != i && !P->failed)
        pthread_cond_wait(&P->cv, &P->mu);
    int stop = P->failed;
    pthread_mutex_unlock(&P->mu);
    if (stop)
        return 0; /* another worker's failure is the pool's */
    /* our turn: nobody else touches the encoder or the progress line */
    if (P->enc && rr_encoder_frame(P->enc, px, stride, err, errlen) != 0)
        return 1;
    if (o->on_frame)
        o->on_frame(o->user, i, P->n);
    if (o->verbose)
        progress(P, i + 1);
    pthread_mutex_lock(&P->mu);
    P->emitted++;
    pthread_cond_broadcast(&P->cv);
    pthread_mutex_unlock(&P->mu);
    return 0;
}

/* The preview's frames: the event-aware map at the preview's rate, kept
 * only around launch, apex and landing (the whole run, at most 6 s, when the
 * run has no hop). */
static int preview_times(const job *j, int fps, double **out, size_t *n, char *err, size_t errlen)
{
    rr_tm_sample *smp = NULL;
    size_t ns = 0;
    smp = rr_tm_scan(j->rd, &ns, err, errlen);
    if (!smp)
        return 2;
    rr_tm_params tp;
    rr_tm_params_default(&tp, fps, j->h->rate_hz);
    rr_timemap pm;
    int r = rr_timemap_build(smp, ns, &tp, &pm);
    free(smp);
    if (r != 0) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    double seg[3][2];
    int nseg = 0;
    const rr_tm_events *e = &pm.e;
    if (e->t_launch >= 0) {
        seg[nseg][0] = e->t_launch - 0.3;
        seg[nseg++][1] = e->t_launch + 0.6;
    }
    if (e->t_touchdown >= 0 && j->tr->t_apex > 0) {
        seg[nseg][0] = j->tr->t_apex - 0.4;
        seg[nseg++][1] = j->tr->t_apex + 0.4;
    }
    if (e->t_touchdown >= 0) {
        double a, b;
        rr_timemap_window(&pm, 0, &a, &b);
        seg[nseg][0] = e->t_touchdown - 0.35;
        seg[nseg++][1] = b + 0.05;
    }
    double *t = malloc((pm.n ? pm.n : 1) * sizeof *t);
    if (!t) {
        rr_timemap_free(&pm);
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    size_t k = 0;
    for (size_t i = 0; i < pm.n; i++) {
        int keep = nseg == 0 ? i < (size_t)(6 * fps) : 0;
        for (int q = 0; q < nseg; q++)
            keep |= pm.t[i] >= seg[q][0] && pm.t[i] <= seg[q][1];
        if (keep)
            t[k++] = pm.t[i];
    }
    rr_timemap_free(&pm);
    *out = t;
    *n = k;
    return 0;
}

static int preview(job *j, char *err, size_t errlen)
{
    const rc_render_opts *o = j->o;
    rc_render_opts po = *o;
    po.width = o->preview_width;
    po.height = o->preview_height;
    po.fps = o->preview_fps;
    po.on_boxes = NULL;
    double *t = NULL;
    size_t n = 0;
    int r = preview_times(j, po.fps, &t, &n, err, errlen);
    if (r != 0)
        return r;
    rr_scene_opts so = scene_opts(&po, po.width, po.height, 2, 1);
    job pj = *j;
    pj.o = &po;
    pj.sc = rr_scene_create(j->h, j->tr, &so, err, errlen);
    rr_gif *g = pj.sc ? rr_gif_open(o->preview, po.width, po.height, po.fps, err, errlen) : NULL;
    r = g ? 0 : 1;
    for (size_t i = 0; i < n && r == 0; i++) {
        uint8_t *px;
        int stride;
        r = render_at(&pj, t[i], UINT64_MAX, &px, &stride, err, errlen);
        if (r == 0 && rr_gif_frame(g, px, stride, err, errlen) != 0)
            r = 1;
    }
    if (g && rr_gif_close(g, r == 0, r == 0 ? err : NULL, r == 0 ? errlen : 0) != 0 && r == 0)
        r = 1;
    rr_scene_destroy(pj.sc);
    free(t);
    if (r == 0 && o->verbose) {
        struct stat st;
        double mb = stat(o->preview, &st) == 0 ? (double)st.st_size / 1e6 : 0;
        fprintf(stderr, "render: %s: %.2f MB, %dx%d, %zu frames at %d fps (%.1f s), looping\n",
                o->preview, mb, po.width, po.height, n, po.fps, (double)n / po.fps);
    }
    return r;
}

/* Worker 0, after the video: the frames at given times, the poster, the
 * preview, the contact sheet. */
static int job_stills(job *j, char *err, size_t errlen)
{
    const rc_render_opts *o = j->o;
    if (o->poster) {
        /* the touchdown snapshot (contacts on the ground), else the apex */
        double t = j->tr->has_touchdown ? j->tr->t_touchdown : j->tr->t_apex;
        uint8_t *px;
        int stride;
        int r = render_at(j, t, UINT64_MAX, &px, &stride, err, errlen);
        if (r != 0)
            return r;
        if (rr_png_write(o->poster, px, o->width, o->height, stride, err, errlen) != 0)
            return 1;
        if (o->verbose)
            fprintf(stderr, "render: %s: poster, t = %.4f s\n", o->poster, t);
    }
    if (o->preview) {
        int r = preview(j, err, errlen);
        if (r != 0)
            return r;
    }
    if (o->frames_dir && o->n_frame_times > 0) {
        for (int k = 0; k < o->n_frame_times; k++) {
            uint8_t *px;
            int stride;
            int r = render_at(j, o->frame_times[k], UINT64_MAX, &px, &stride, err, errlen);
            if (r != 0)
                return r;
            char path[4096];
            snprintf(path, sizeof path, "%s/t_%09.4f.png", o->frames_dir, o->frame_times[k]);
            if (rr_png_write(path, px, o->width, o->height, stride, err, errlen) != 0)
                return 1;
        }
    }
    return o->contact_sheet ? contact_sheet(j, err, errlen) : 0;
}

/* Worker k of the pool (rc_pool_run: one item a worker): its context,
 * then video frames until none is left, then (worker 0) the stills.  A
 * failure is the pool's (fail), so the item always returns 0. */
static int work(size_t k, void *user)
{
    pool *P = user;
    job *j = &P->jobs[k];
    j->P = P;
    j->id = (int)k;
    char err[512] = "";
    int r = job_open(j, err, sizeof err);
    while (r == 0) {
        pthread_mutex_lock(&P->mu);
        int done = P->failed || P->claimed >= P->n;
        uint64_t i = P->claimed++;
        pthread_mutex_unlock(&P->mu);
        if (done)
            break;
        r = job_frame(j, i, err, sizeof err);
    }
    if (r == 0 && j->id == 0) {
        /* the stills wait for the video, so a failure there leaves no stills */
        pthread_mutex_lock(&P->mu);
        while (P->emitted < P->n && !P->failed)
            pthread_cond_wait(&P->cv, &P->mu);
        int stop = P->failed;
        pthread_mutex_unlock(&P->mu);
        if (!stop && P->stills)
            r = job_stills(j, err, sizeof err);
    }
    if (r != 0)
        fail(P, r, err);
    job_close(j);
    return 0;
}

/* The most work a render may plan; beyond it the request is refused (exit 2)
 * before anything is created: about 9 hours of 30 fps video, 8K frames.
 * Checked on the linear estimate before the time map is built (its size) and
 * on the map's own frame count after (the event-aware map slows down). */
#define MAX_PLANNED_FRAMES 1e6
#define MAX_FRAME_PIXELS (7680.0 * 4320.0)
static int plan_within_bounds(double duration_s, double frames, const rc_render_opts *o, char *err,
                              size_t errlen)
{
    if (o->max_frames && frames > (double)o->max_frames)
        frames = (double)o->max_frames;
    if (!(frames <= MAX_PLANNED_FRAMES)) {
        snprintf(err, errlen,
                 "%.6g s of snapshots at %d fps and %.6gx speed is %.3g frames; "
                 "expected at most %.0f (raise --speed or lower --fps)",
                 duration_s, o->fps, o->speed, frames, MAX_PLANNED_FRAMES);
        return -1;
    }
    if (!((double)o->width * o->height <= MAX_FRAME_PIXELS) || o->width < 1 || o->height < 1) {
        snprintf(err, errlen, "frame size %dx%d; expected at most %.0f pixels (7680x4320)",
                 o->width, o->height, MAX_FRAME_PIXELS);
        return -1;
    }
    return 0;
}

/* Options a render cannot start with: 2 and a message in err. */
static int check_opts(const rc_render_opts *o, char *err, size_t errlen)
{
    if (o->width < 16 || o->height < 16 || o->width > 7680 || o->height > 4320) {
        snprintf(err, errlen, "size %dx%d out of range (16x16 .. 7680x4320)", o->width, o->height);
        return 2;
    }
    if ((o->width & 1) || (o->height & 1)) {
        snprintf(err, errlen,
                 "size %dx%d: width and height must be even (H.264 yuv420p); try %dx%d", o->width,
                 o->height, o->width + (o->width & 1), o->height + (o->height & 1));
        return 2;
    }
    if (o->supersample < 0 || o->supersample > 4 ||
        (long)o->width * (o->supersample > 1 ? o->supersample : 1) > 8192 ||
        (long)o->height * (o->supersample > 1 ? o->supersample : 1) > 8192) {
        snprintf(err, errlen, "supersample %d at %dx%d: 1 .. 4, at most 8192 pixels a side",
                 o->supersample, o->width, o->height);
        return 2;
    }
    if (o->fps < 1 || o->fps > 240 || !(o->speed > 0) || o->speed > 1000 || o->n_cameras < 1 ||
        o->n_cameras > RC_RENDER_MAX_CAMERAS) {
        snprintf(err, errlen, "bad fps (1..240), speed (>0) or camera list");
        return 2;
    }
    if (!o->video && !o->frames_dir && !o->contact_sheet && !o->render_only && !o->poster &&
        !o->preview) {
        snprintf(err, errlen,
                 "nothing to write: give a video, a frames directory or a contact sheet");
        return 2;
    }
    return 0;
}

/* The stream's track and the video's time map: 0, 2 on bad input (or a
 * plan beyond the bounds), 1 when out of memory; err. */
static int plan(rc_snap_reader *rd, const rc_render_opts *o, rr_track *tr, rr_timemap *tm,
                char *err, size_t errlen)
{
    if (rr_track_build(rd, tr, err, errlen) != 0)
        return 2;
    double dur = tr->t1 - tr->t0;
    if (plan_within_bounds(dur, dur * o->fps / o->speed, o, err, errlen) != 0)
        return 2;
    size_t ns = 0;
    rr_tm_sample *smp = rr_tm_scan(rd, &ns, err, errlen);
    if (!smp)
        return 2;
    rr_tm_params tp;
    rr_tm_params_default(&tp, o->fps, rc_snap_reader_header(rd)->rate_hz);
    tp.speed = o->speed;
    tp.automatic = o->time_auto;
    int r = rr_timemap_build(smp, ns, &tp, tm);
    free(smp);
    if (r != 0) {
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    return plan_within_bounds(dur, (double)tm->n, o, err, errlen) != 0 ? 2 : 0;
}

/* Draws the frames on nw workers (rc_pool_run) into the pool's outputs:
 * 0, or the first failure's status with its message in err. */
static int run_workers(pool *P, int nw, char *err, size_t errlen)
{
    pthread_mutex_init(&P->mu, NULL);
    pthread_cond_init(&P->cv, NULL);
    P->tty = isatty(2);
    P->t_start = now_s();
    rc_pool_run((size_t)nw, nw, work, P);
    pthread_mutex_destroy(&P->mu);
    pthread_cond_destroy(&P->cv);
    if (P->failed) {
        snprintf(err, errlen, "%s", P->err);
        return P->rc;
    }
    return 0;
}

/* The video complete: the encoder closed, then the frame-time table beside
 * it (0, or 1 and nothing under the video's name). */
static int finish_video(pool *P, const rr_timemap *tm, char *err, size_t errlen)
{
    int r = rr_encoder_close(P->enc, 1, err, errlen);
    P->enc = NULL;
    if (r != 0)
        return 1;
    char csv[4200];
    snprintf(csv, sizeof csv, "%s.times.csv", P->o->video);
    if (rr_timemap_write_csv(tm, csv, err, errlen) != 0) {
        remove(P->o->video);
        return 1;
    }
    return 0;
}

/* The final progress line: the file, its size and duration, the speed. */
static void report_done(const pool *P, int nw, double dt)
{
    const rc_render_opts *o = P->o;
    if (P->tty)
        fprintf(stderr, "\n");
    struct stat st;
    double mb = o->video && stat(o->video, &st) == 0 ? (double)st.st_size / 1e6 : 0;
    fprintf(stderr,
            "render: %s: %.2f MB, %.2f s of video (%llu frames at %dx%d, %d fps, %s) "
            "in %.1f s (%.1f frames/s, %d workers)\n",
            o->video        ? o->video
            : o->frames_dir ? o->frames_dir
                            : "-",
            mb, (double)P->n / o->fps, (unsigned long long)P->n, o->width, o->height, o->fps,
            o->time_auto ? "time auto" : "constant speed", dt, dt > 0 ? (double)P->n / dt : 0.0,
            nw);
}

int rc_render(const char *snapshots, const rc_render_opts *o, char *err, size_t errlen)
{
    int rc = check_opts(o, err, errlen);
    if (rc != 0)
        return rc;
    pool P;
    memset(&P, 0, sizeof P);
    P.o = o;
    P.snapshots = snapshots;
    rr_track tr;
    memset(&tr, 0, sizeof tr);
    rr_timemap tm;
    memset(&tm, 0, sizeof tm);
    rc_snap_reader *rd = rc_snap_reader_open(snapshots, err, errlen);
    if (!rd)
        return 2;
    P.h = rc_snap_reader_header(rd);
    rc = plan(rd, o, &tr, &tm, err, errlen);
    if (rc != 0)
        goto end;
    rc = 1;
    P.tr = &tr;
    P.tm = &tm;
    if (o->frames_dir && rc_mkdir_p(o->frames_dir, err, errlen) != 0)
        goto end;
    P.every_frame_png = o->frames_dir && o->n_frame_times == 0;
    P.stills =
        (o->frames_dir && o->n_frame_times > 0) || o->contact_sheet || o->poster || o->preview;
    if (o->video || P.every_frame_png || o->render_only) {
        P.n = tm.n;
        if (o->max_frames && P.n > o->max_frames)
            P.n = o->max_frames;
    }
    int nw = rc_render_workers(o);
    if ((uint64_t)nw > P.n)
        nw = P.n > 0 ? (int)P.n : 1;
    /* llvmpipe rasterises one scene at a time for all contexts (one
     * rasteriser per screen, on its own threads); a second worker overlaps
     * its binning, read-back, FXAA, HUD and colour conversion with the
     * other's rasterisation */
    P.nw = nw;
    if (o->video) {
        rr_encoder_opts eo = {o->width,  o->height,  o->fps,    o->crf,
                              o->preset, o->threads, o->bframes};
        P.enc = rr_encoder_open(o->video, &eo, err, errlen);
        if (!P.enc)
            goto end;
    }
    rc = run_workers(&P, nw, err, errlen);
    if (rc != 0)
        goto end;
    rc = 1;
    double dt = now_s() - P.t_start;
    if (P.enc && finish_video(&P, &tm, err, errlen) != 0)
        goto end;
    if (o->verbose && P.n > 0)
        report_done(&P, nw, dt);
    rc = 0;
end:
    if (P.enc)
        rr_encoder_close(P.enc, 0, NULL, 0);
    rr_timemap_free(&tm);
    rr_track_free(&tr);
    rc_snap_reader_close(rd);
    return rc;
}
