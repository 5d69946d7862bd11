/* rr_hud.h - the cairo overlay: readouts, camera names, ground distance labels. */
#ifndef RR_HUD_H
#define RR_HUD_H

#include <stddef.h>
#include <stdint.h>

#include "rr_camera.h"
#include "rr_track.h"
#include "snapshot.h"

typedef struct rr_hud_info {
    const char *scene;
    const char *phase;  /* settling, powered, coasting, contact, rest */
    double t_s, factor; /* simulation time; playback factor (sim s per video s) */
    double altitude_m, vz_mps, range_m, rotor_rpm, thrust_N, power_W, pitch_deg, charge_mAh,
        wind_mps;
    int n_stick, n_slip, n_sep, powered, hop;
} rr_hud_info;

/* What the overlay needs of each view besides its matrices: the vehicle's
 * projected box (image pixels x0, y0, x1, y1), which labels keep clear of,
 * and an inset close-up inside it (w = 0: none). */
typedef struct rr_hud_view {
    double vehicle[4];
    int inset[4];        /* x, y, w, h */
    const char *caption; /* a split screen's tile: drawn beside its label (NULL: none) */
} rr_hud_view;

/* The box at the top-left corner of view v (kind, v->h; view i of nviews
 * in a w x h image) that the overlay covers, 4 px of margin included, as
 * width and height from the view's corner into out: one view with the HUD,
 * the main panel and the playback tag under it (room for the longest
 * panel, with wind, and the longest tag); a split screen's tile, its
 * label, on the first tile with the HUD the tag under it, and beside the
 * label the tile's caption (NULL: none). */
void rr_hud_keep_clear(int w, int h, int nviews, int i, const rr_view *v, rr_cam_kind kind, int hud,
                       const char *caption, int out[2]);

/* The range ruler's step for `range` metres at ppm pixels a metre and
 * label font fs: 1, 2 or 5 x 10^k, about 4 steps, labels 5.5 fs apart. */
double rr_hud_range_step(double range, double ppm, double fs);

/* A ruler's tick step for span metres shown at ppm pixels a metre, labels
 * at least min_px apart: the smallest 1, 2 or 5 x 10^k with at most 7
 * steps over the span (so 3 to 8 ticks where the labels leave room) and
 * labels min_px apart. */
double rr_hud_tick_step(double span, double ppm, double min_px);

/* The band at the bottom of a split screen that holds its one main HUD
 * (rows of image height h); 0 for a single view. */
int rr_hud_band(int w, int h, int nviews);

/* The font size of a view's labels and rulers in a view h pixels tall of
 * an image whose HUD font is fs (fs 0: unknown, the largest it can be). */
double rr_hud_label_font(double h, double fs);
/* Pixels the side view's range ruler (its line, ticks and labels) takes
 * below the ground line in a view h pixels tall: the side camera keeps the
 * ground at least that far above the view's bottom edge. */
double rr_hud_ruler_depth(double h);
/* Pixels the altitude ruler's labels take left of its line (up to six
 * characters, "2.25 m") in a view h pixels tall. */
double rr_hud_ruler_width(double h);

/* Draws over a BGRA (cairo ARGB32) image, top row first. hi may be NULL
 * (labels only); hdr's obstacles hide the distance labels behind them; hv
 * (one per view) may be NULL.  The boxes of the labels drawn go to
 * labels (4 doubles each, up to cap) and their count to *n_labels, when
 * given. */
void rr_hud_draw(uint8_t *bgra, int w, int h, int stride, const rr_hud_info *hi,
                 const rr_view *views, const rr_hud_view *hv, int nviews, const rr_track *tr,
                 const rc_snap_header *hdr, double *labels, int cap, int *n_labels);
/* The playback factor as shown: "1x", "1/8x", "8x", "0.37x". */
void rr_hud_factor_str(double f, char *buf, size_t n);

#endif
