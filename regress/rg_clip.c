/*
 * rg_clip.c - the clip of a failing scene: its contact window, expected on
 * the left, actual on the right, in slow motion (docs/regress.md).
 *
 * The expected side is redrawn from the golden's pose track (CG position
 * and attitude at trace_hz in traces.csv), so nothing but text is
 * committed for it.  Both sides are drawn the same way for a fair look:
 * each is a snapshot stream of poses at the golden's sample times (the
 * actual one taken at the event-aligned times), with the actual run's
 * header, mass centre and rotor state and no contact markers, rendered by
 * the renderer's public API into PNG frames; the frames are put side by
 * side and encoded with the renderer's H.264 writer.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cairo.h>

#include "rc_base.h"
#include "rc_render.h"
#include "rg_suite.h"
#include "rp_plot.h"
#include "rr_encoder.h"
#include "snapshot.h"

#define CLIP_W 640
#define CLIP_H 360
#define CLIP_FPS 30
#define CLIP_SPEED 0.5
#define CLIP_MAX_S 1.2 /* of the contact window, from 0.1 s before the touchdown */

static int write_stream(const char *path, const rc_snap_header *h0, rc_snap_reader *rd,
                        const rg_golden *g, size_t i0, size_t i1, const rc_trace_row *rows,
                        size_t n, const rg_trace_result *tr, int expected, char *err, size_t errlen)
{
    rc_snap_header h = *h0;
    h.rate_hz = g->trace_hz;
    rc_snap_writer *w = rc_snap_writer_open(path, &h, err, errlen);
    if (!w)
        return -1;
    for (size_t i = i0; i <= i1; i++) {
        double te = g->rows[i].t_s, ta = rg_warp(tr, te);
        rc_snap_frame f;
        if (rc_snap_reader_sample(rd, ta, &f, err, errlen)) {
            rc_snap_writer_close(w, 0, err, errlen);
            return -1;
        }
        f.t_s = te;
        f.n_contacts = 0;
        f.contacts = NULL;
        if (expected) {
            const rc_trace_row *r = &g->rows[i];
            f.cg_m[0] = r->v[RC_TR_X_M];
            f.cg_m[1] = r->v[RC_TR_Y_M];
            f.cg_m[2] = r->z_m;
            memcpy(f.quat, r->quat, sizeof f.quat);
        } else {
            f.cg_m[0] = rg_rows_at(rows, n, RC_TR_X_M, ta);
            f.cg_m[1] = rg_rows_at(rows, n, RC_TR_Y_M, ta);
            f.cg_m[2] = -rg_rows_at(rows, n, RC_TR_HEIGHT_M, ta);
        }
        if (rc_snap_writer_frame(w, &f)) {
            snprintf(err, errlen, "%s: cannot write", path);
            rc_snap_writer_close(w, 0, err, errlen);
            return -1;
        }
    }
    return rc_snap_writer_close(w, 1, err, errlen) ? -1 : 0;
}

static int render_frames(const char *snap, const char *dir, const char *assets, char *err,
                         size_t errlen)
{
    rc_render_opts ro;
    rc_render_opts_frames(&ro, "side", CLIP_W, CLIP_H, dir, NULL, 0);
    ro.fps = CLIP_FPS;
    ro.speed = CLIP_SPEED;
    ro.assets_dir = assets;
    return rc_render(snap, &ro, err, errlen);
}

int rg_make_clip(const char *path, const rg_golden *g, const char *snapshots,
                 const rc_trace_row *rows, size_t n, const rg_trace_result *tr, const char *work,
                 const char *assets, char *err, size_t errlen);
int rg_make_clip(const char *path, const rg_golden *g, const char *snapshots,
                 const rc_trace_row *rows, size_t n, const rg_trace_result *tr, const char *work,
                 const char *assets, char *err, size_t errlen)
{
    if (g->n_rows < 2)
        return snprintf(err, errlen, "the golden has no trace rows"), -1;
    /* the window: the golden's, from its first row, at most CLIP_MAX_S */
    size_t i0 = 0, i1 = 0;
    for (int k = 0; k < g->n_events; k++)
        if (g->ev[k].kind == RC_EV_TOUCHDOWN && g->ev[k].index == 1)
            while (i0 + 1 < g->n_rows && g->rows[i0 + 1].t_s <= g->ev[k].t_s - 0.1)
                i0++;
    i1 = i0;
    while (i1 + 1 < g->n_rows && g->rows[i1 + 1].t_s - g->rows[i0].t_s <= CLIP_MAX_S)
        i1++;
    rc_snap_reader *rd = rc_snap_reader_open(snapshots, err, errlen);
    if (!rd)
        return -1;
    char se[RG_PATH + 32], sa[RG_PATH + 32], de[RG_PATH + 32], da[RG_PATH + 32];
    snprintf(se, sizeof se, "%s/clip_expected.rcs", work);
    snprintf(sa, sizeof sa, "%s/clip_actual.rcs", work);
    snprintf(de, sizeof de, "%s/clip_expected", work);
    snprintf(da, sizeof da, "%s/clip_actual", work);
    int rc =
        write_stream(se, rc_snap_reader_header(rd), rd, g, i0, i1, rows, n, tr, 1, err, errlen);
    if (!rc)
        rc =
            write_stream(sa, rc_snap_reader_header(rd), rd, g, i0, i1, rows, n, tr, 0, err, errlen);
    rc_snap_reader_close(rd);
    if (rc)
        return -1;
    rc_mkdir_p(de, NULL, 0);
    rc_mkdir_p(da, NULL, 0);
    if (render_frames(se, de, assets, err, errlen) || render_frames(sa, da, assets, err, errlen))
        return -1;
    uint64_t nf = rc_render_frame_count(g->rows[i1].t_s - g->rows[i0].t_s, CLIP_FPS, CLIP_SPEED);
    rr_encoder_opts eo = {2 * CLIP_W, CLIP_H, CLIP_FPS, 23, "superfast", 1, 0};
    rr_encoder *enc = rr_encoder_open(path, &eo, err, errlen);
    if (!enc)
        return -1;
    uint8_t *bgra = malloc((size_t)2 * CLIP_W * CLIP_H * 4);
    rc = bgra ? 0 : -1;
    for (uint64_t f = 0; f < nf && rc == 0; f++) {
        for (int side = 0; side < 2 && rc == 0; side++) {
            char png[RG_PATH + 64];
            snprintf(png, sizeof png, "%s/frame_%06llu.png", side ? da : de, (unsigned long long)f);
            rg_image im;
            if (rg_image_load_png(png, &im, err, errlen) || im.w != CLIP_W || im.h != CLIP_H) {
                if (im.rgb)
                    snprintf(err, errlen, "%s: not %dx%d", png, CLIP_W, CLIP_H);
                rg_image_free(&im);
                rc = -1;
                break;
            }
            for (int y = 0; y < CLIP_H; y++)
                for (int x = 0; x < CLIP_W; x++) {
                    const uint8_t *p = im.rgb + ((size_t)y * CLIP_W + (size_t)x) * 3;
                    uint8_t *o = bgra + ((size_t)y * 2 * CLIP_W + (size_t)(side * CLIP_W + x)) * 4;
                    /* a 2-pixel divider between the halves */
                    int edge = (side == 0 && x >= CLIP_W - 1) || (side == 1 && x < 1);
                    o[0] = edge ? 255 : p[2];
                    o[1] = edge ? 255 : p[1];
                    o[2] = edge ? 255 : p[0];
                    o[3] = 255;
                }
            rg_image_free(&im);
        }
        if (rc == 0) {
            /* name the halves (the reports layer's text) */
            cairo_surface_t *cs = cairo_image_surface_create_for_data(
                bgra, CAIRO_FORMAT_RGB24, 2 * CLIP_W, CLIP_H, 2 * CLIP_W * 4);
            cairo_t *cr = cairo_create(cs);
            for (int side = 0; side < 2; side++) {
                const char *label = side ? "actual" : "expected (golden)";
                double x = side * CLIP_W + 10, y = CLIP_H - 10;
                double tw = rp_text_width(cr, label, 13, 1);
                cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
                cairo_rectangle(cr, x - 4, y - 18, tw + 8, 22);
                cairo_fill(cr);
                cairo_set_source_rgb(cr, 1, 1, 1);
                rp_text(cr, x, y, label, 13, RP_LEFT, RP_BASELINE, 0, 1);
            }
            cairo_destroy(cr);
            cairo_surface_flush(cs);
            cairo_surface_destroy(cs);
        }
        if (rc == 0 && rr_encoder_frame(enc, bgra, 2 * CLIP_W * 4, err, errlen))
            rc = -1;
    }
    free(bgra);
    char e2[256];
    if (rr_encoder_close(enc, rc == 0, e2, sizeof e2) && rc == 0) {
        snprintf(err, errlen, "%s", e2);
        rc = -1;
    }
    return rc;
}
