/* rr_render.c - the render job: open the stream, scan it, then for each
 * video frame sample, draw every camera tile, overlay the HUD, encode and/or
 * write PNG; then the contact sheet.  One frame buffer is reused throughout,
 * so memory does not grow with the video's length. */
#include "rc_render.h"

#include <errno.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "rr_camera.h"
#include "rr_encoder.h"
#include "rr_gl.h"
#include "rr_hud.h"
#include "rr_png.h"
#include "rr_scene.h"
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
    o->msaa = 4;
    o->shadow_size = 1024;
    o->hud = 1;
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

/* Tiles: 1 full; 2 side by side; 3 one wide on top, two below; 4 a 2x2 grid. */
static void layout(int n, int W, int H, rr_view *v)
{
    memset(v, 0, sizeof(rr_view) * (size_t)n);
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

typedef struct job {
    const rc_render_opts *o;
    rc_snap_reader *rd;
    const rc_snap_header *h;
    rr_track tr;
    rr_gl *gl;
    rr_scene *sc;
    rc_snap_frame f;
} job;

static void hud_info(const job *j, const rc_snap_frame *f, rr_hud_info *hi)
{
    memset(hi, 0, sizeof *hi);
    hi->scene = j->h->scene_name;
    hi->t_s = f->t_s;
    hi->altitude_m = -f->cg_m[2];
    hi->range_m = f->cg_m[0] - j->tr.pos[0];
    hi->rotor_rpm = f->rotor_speed_rpm;
    double phi, th, psi;
    rc_quat_to_euler321(f->quat, &phi, &th, &psi);
    hi->pitch_deg = th * 180 / M_PI;
    hi->charge_mAh = f->charge_mAh;
    hi->wind_mps = sqrt(j->h->wind_mps[0] * j->h->wind_mps[0] +
                        j->h->wind_mps[1] * j->h->wind_mps[1] +
                        j->h->wind_mps[2] * j->h->wind_mps[2]);
    hi->speed_x = j->o->speed;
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

/* Renders the picture at snapshot time t into the scene's buffer. */
static int render_at(job *j, double t, uint8_t **px, int *stride, char *err, size_t errlen)
{
    const rc_render_opts *o = j->o;
    if (rc_snap_reader_sample(j->rd, t, &j->f, err, errlen) != 0)
        return 2;
    rr_view views[RC_RENDER_MAX_CAMERAS];
    layout(o->n_cameras, o->width, o->height, views);
    rr_scene_prepare(j->sc, &j->f);
    for (int i = 0; i < o->n_cameras; i++) {
        rr_cam_setup(&views[i], (rr_cam_kind)o->cameras[i], &j->tr, j->f.cg_m, t);
        rr_scene_draw_view(j->sc, &j->f, &views[i]);
    }
    *px = rr_scene_finish(j->sc, stride);
    if (o->hud) {
        rr_hud_info hi;
        hud_info(j, &j->f, &hi);
        rr_hud_draw(*px, o->width, o->height, *stride, &hi, views, o->n_cameras, &j->tr, j->h);
    }

    return 0;
}

static int contact_sheet(job *j, char *err, size_t errlen)
{
    const rc_render_opts *o = j->o;
    const double times[4] = {j->tr.t_launch, j->tr.t_apex, j->tr.t_touchdown, j->tr.t_rest};
    const char *names[4] = {"launch", "apex", "touchdown", "rest"};
    rr_view v[4];
    layout(4, o->width, o->height, v);
    rr_cam_kind cam = (rr_cam_kind)o->cameras[0];
    for (int k = 0; k < 4; k++) {
        if (rc_snap_reader_sample(j->rd, times[k], &j->f, err, errlen) != 0)
            return 2;
        rr_scene_prepare(j->sc, &j->f);
        rr_cam_setup(&v[k], cam, &j->tr, j->f.cg_m, times[k]);
        rr_scene_draw_view(j->sc, &j->f, &v[k]);
    }
    int stride;
    uint8_t *px = rr_scene_finish(j->sc, &stride);
    rr_hud_draw(px, o->width, o->height, stride, NULL, v, 4, &j->tr, j->h);
    for (int k = 0; k < 4; k++) {
        char cap[128];
        snprintf(cap, sizeof cap, "%s  t = %.3f s  (%s)", names[k], times[k], j->h->scene_name);
        rr_hud_caption(px, o->width, o->height, stride, v[k].x, v[k].y, v[k].w, v[k].h, cap);
    }
    return rr_png_write(o->contact_sheet, px, o->width, o->height, stride, err, errlen) ? 1 : 0;
}

static int ensure_dir(const char *d, char *err, size_t errlen)
{
    struct stat st;
    if (stat(d, &st) == 0 && S_ISDIR(st.st_mode))
        return 0;
    if (mkdir(d, 0777) != 0 && errno != EEXIST) {
        snprintf(err, errlen, "%s: cannot create frames directory: %s", d, strerror(errno));
        return -1;
    }
    return 0;
}

int rc_render(const char *snapshots, const rc_render_opts *o, char *err, size_t errlen)
{
    job J;
    memset(&J, 0, sizeof J);
    J.o = o;
    rr_encoder *enc = NULL;
    int rc = 1;
    if (o->width < 16 || o->height < 16 || o->width > 7680 || o->height > 4320) {
        snprintf(err, errlen, "size %dx%d out of range (16x16 .. 7680x4320)", o->width,
                 o->height);
        return 2;
    }
    if ((o->width & 1) || (o->height & 1)) {
        snprintf(err, errlen,
                 "size %dx%d: width and height must be even (H.264 yuv420p); try %dx%d",
                 o->width, o->height, o->width + (o->width & 1), o->height + (o->height & 1));
        return 2;
    }
    if (o->fps < 1 || o->fps > 240 || !(o->speed > 0) || o->speed > 1000 || o->n_cameras < 1 ||
        o->n_cameras > RC_RENDER_MAX_CAMERAS) {
        snprintf(err, errlen, "bad fps (1..240), speed (>0) or camera list");
        return 2;
    }
    if (!o->video && !o->frames_dir && !o->contact_sheet && !o->render_only) {
        snprintf(err, errlen, "nothing to write: give a video, a frames directory or a contact sheet");
        return 2;
    }
#ifdef __GLIBC__
    /* llvmpipe allocates and frees multi-megabyte blocks every frame; with
     * glibc's defaults each one is a fresh mmap and page faults (30 % of the
     * CPU time at 640x360).  Keep such blocks in the heap instead: memory
     * stays flat, at its working-set size. */
    if (!getenv("MALLOC_MMAP_THRESHOLD_") && !getenv("MALLOC_TRIM_THRESHOLD_")) {
        mallopt(M_MMAP_THRESHOLD, 64 << 20);
        mallopt(M_TRIM_THRESHOLD, 256 << 20);
        mallopt(M_TOP_PAD, 16 << 20);
    }
#endif
    J.rd = rc_snap_reader_open(snapshots, err, errlen);
    if (!J.rd)
        return 2;
    J.h = rc_snap_reader_header(J.rd);
    if (rr_track_build(J.rd, &J.tr, err, errlen) != 0) {
        rc = 2;
        goto end;
    }
    J.gl = rr_gl_create(err, errlen);
    if (!J.gl)
        goto end;
    if (o->verbose)
        fprintf(stderr, "rotochute render: %s\n", rr_gl_describe(J.gl));
    rr_scene_opts so = {o->width, o->height, o->msaa, o->shadow_size, o->fxaa, 2};
    J.sc = rr_scene_create(J.h, &J.tr, &so, err, errlen);
    if (!J.sc)
        goto end;
    if (o->frames_dir && ensure_dir(o->frames_dir, err, errlen) != 0)
        goto end;

    int every_frame_png = o->frames_dir && o->n_frame_times == 0;
    if (o->video || every_frame_png || o->render_only) {
        uint64_t n = rc_render_frame_count(J.tr.t1 - J.tr.t0, o->fps, o->speed);
        if (o->max_frames && n > o->max_frames)
            n = o->max_frames;
        if (o->video) {
            rr_encoder_opts eo = {o->width, o->height, o->fps, o->crf, o->preset, o->threads};
            enc = rr_encoder_open(o->video, &eo, err, errlen);
            if (!enc)
                goto end;
        }
        int tty = isatty(2);
        double t_start = now_s();
        for (uint64_t i = 0; i < n; i++) {
            double t = J.tr.t0 + (double)i * o->speed / o->fps;
            uint8_t *px;
            int stride;
            int r = render_at(&J, t, &px, &stride, err, errlen);
            if (r != 0) {
                rc = r;
                goto end;
            }
            if (enc && rr_encoder_frame(enc, px, stride, err, errlen) != 0)
                goto end;
            if (every_frame_png) {
                char path[4096];
                snprintf(path, sizeof path, "%s/frame_%06llu.png", o->frames_dir,
                         (unsigned long long)i);
                if (rr_png_write(path, px, o->width, o->height, stride, err, errlen) != 0)
                    goto end;
            }
            if (o->on_frame)
                o->on_frame(o->user, i, n);
            if (o->verbose && tty && (i % 15 == 0 || i + 1 == n))
                fprintf(stderr, "\rrotochute render: frame %llu/%llu",
                        (unsigned long long)(i + 1), (unsigned long long)n);
        }
        if (o->verbose) {
            double dt = now_s() - t_start;
            fprintf(stderr, "%srotochute render: %llu frames at %dx%d, %d fps, %.3gx speed in %.1f s "
                    "(%.1f frames/s)%s%s\n", tty ? "\r" : "", (unsigned long long)n, o->width,
                    o->height, o->fps, o->speed, dt, dt > 0 ? (double)n / dt : 0.0,
                    o->video ? " -> " : "", o->video ? o->video : "");
        }
        if (enc) {
            int r = rr_encoder_close(enc, 1, err, errlen);
            enc = NULL;
            if (r != 0)
                goto end;
        }
    }
    if (o->frames_dir && o->n_frame_times > 0) {
        for (int k = 0; k < o->n_frame_times; k++) {
            uint8_t *px;
            int stride;
            int r = render_at(&J, o->frame_times[k], &px, &stride, err, errlen);
            if (r != 0) {
                rc = r;
                goto end;
            }
            char path[4096];
            snprintf(path, sizeof path, "%s/t_%09.4f.png", o->frames_dir, o->frame_times[k]);
            if (rr_png_write(path, px, o->width, o->height, stride, err, errlen) != 0)
                goto end;
        }
    }
    if (o->contact_sheet) {
        int r = contact_sheet(&J, err, errlen);
        if (r != 0) {
            rc = r;
            goto end;
        }
    }
    rc = 0;
end:
    if (enc)
        rr_encoder_close(enc, 0, NULL, 0);
    rr_scene_destroy(J.sc);
    rr_gl_destroy(J.gl);
    rr_track_free(&J.tr);
    rc_snap_reader_close(J.rd);
    return rc;
}
