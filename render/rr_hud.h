/* rr_hud.h - the cairo overlay: readouts, camera names, ground distance labels. */
#ifndef RR_HUD_H
#define RR_HUD_H

#include <stdint.h>

#include "rr_camera.h"
#include "rr_track.h"
#include "snapshot.h"

typedef struct rr_hud_info {
    const char *scene;
    double t_s, altitude_m, range_m, rotor_rpm, pitch_deg, charge_mAh, wind_mps, speed_x;
    int n_stick, n_slip, n_sep, powered, hop;
} rr_hud_info;

/* Draws over a BGRA (cairo ARGB32) image, top row first. hi may be NULL
 * (labels only); hdr's obstacles hide the distance labels behind them. */
void rr_hud_draw(uint8_t *bgra, int w, int h, int stride, const rr_hud_info *hi,
                 const rr_view *views, int nviews, const rr_track *tr, const rc_snap_header *hdr);
/* A caption box at the top-left corner of a rectangle. */
void rr_hud_caption(uint8_t *bgra, int w, int h, int stride, int x, int y, int rw, int rh,
                    const char *text);

#endif
