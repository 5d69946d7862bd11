/* rr_hud.c - cairo drawing over each rendered frame. */
#include "rr_hud.h"

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static cairo_t *begin(uint8_t *bgra, int w, int h, int stride, cairo_surface_t **surf)
{
    *surf = cairo_image_surface_create_for_data(bgra, CAIRO_FORMAT_ARGB32, w, h, stride);
    cairo_t *cr = cairo_create(*surf);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_SLIGHT);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_ON);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
    cairo_select_font_face(cr, "DejaVu Sans Mono", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    return cr;
}

static void end(cairo_t *cr, cairo_surface_t *surf)
{
    cairo_destroy(cr);
    cairo_surface_flush(surf);
    cairo_surface_destroy(surf);
}

static void panel(cairo_t *cr, double x, double y, double w, double h)
{
    double r = 6;
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
    cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
    cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
    cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 0.05, 0.07, 0.10, 0.62);
    cairo_fill(cr);
}

/* Does the segment a->b pass through an obstacle (labels behind walls)? */
static int occluded(const rc_snap_header *h, const double a[3], const double b[3])
{
    if (!h)
        return 0;
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    for (uint32_t i = 0; i < h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++) {
        const double *p = h->obstacles[i].p;
        uint32_t kind = h->obstacles[i].kind;
        if (kind == RC_OBS_BOX) {
            double t0 = 0, t1 = 0.995;
            int hit = 1;
            for (int k = 0; k < 3 && hit; k++) {
                double lo = p[k] - p[3 + k], hi = p[k] + p[3 + k];
                if (fabs(d[k]) < 1e-12) {
                    if (a[k] < lo || a[k] > hi)
                        hit = 0;
                } else {
                    double u0 = (lo - a[k]) / d[k], u1 = (hi - a[k]) / d[k];
                    if (u0 > u1) {
                        double tmp = u0;
                        u0 = u1;
                        u1 = tmp;
                    }
                    t0 = fmax(t0, u0);
                    t1 = fmin(t1, u1);
                    if (t0 > t1)
                        hit = 0;
                }
            }
            if (hit)
                return 1;
        } else if (kind == RC_OBS_CYLINDER) {
            /* circle in x, y; z between base - height and base */
            double ox = a[0] - p[0], oy = a[1] - p[1];
            double A = d[0] * d[0] + d[1] * d[1], B = 2 * (ox * d[0] + oy * d[1]),
                   C = ox * ox + oy * oy - p[2] * p[2];
            double disc = B * B - 4 * A * C;
            if (A > 1e-12 && disc >= 0) {
                double sq = sqrt(disc);
                for (int sgn = -1; sgn <= 1; sgn += 2) {
                    double u = (-B + sgn * sq) / (2 * A);
                    double z = a[2] + u * d[2];
                    if (u > 0 && u < 0.995 && z <= p[4] && z >= p[4] - p[3])
                        return 1;
                }
            }
        } else if (kind == RC_OBS_PLANE) {
            const double *n = p + 3;
            double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
            if (fabs(dn) < 1e-12)
                continue;
            double u = ((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) / dn;
            if (u <= 0 || u >= 0.995)
                continue;
            double q[3] = {a[0] + u * d[0] - p[0], a[1] + u * d[1] - p[1], a[2] + u * d[2] - p[2]};
            double ext = p[6] > 0 ? p[6] : 40.0;
            /* inside the drawn square (basis-free test: distance from the point) */
            if (sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) <= ext * 1.4142)
                return 1;
        }
    }
    return 0;
}

/* Label boxes drawn this frame (for the caller's check). */
typedef struct label_log {
    double *box;
    int cap, n;
} label_log;

static int meets(const double a[4], const double b[4], double pad)
{
    return a[0] < b[2] + pad && b[0] < a[2] + pad && a[1] < b[3] + pad && b[1] < a[3] + pad;
}

/* The box of a label centred on (sx, sy) (below it with below = 1): the
 * text at (*tx, *ty), a dark box 3 px around it. */
static void label_box(cairo_t *cr, const char *txt, double sx, double sy, int below, double *tx,
                      double *ty, double box[4])
{
    cairo_text_extents_t te;
    cairo_text_extents(cr, txt, &te);
    *tx = sx - te.width / 2;
    *ty = below ? sy + te.height + 4 : sy + te.height / 2;
    box[0] = *tx - 3;
    box[1] = *ty - te.height - 2;
    box[2] = *tx + te.width + 3;
    box[3] = *ty + 3;
}

/* Does a box fit view `within` whole, clear of the box at its top left
 * that the overlay covers? */
static int fits_view(const double box[4], const rr_view *within)
{
    if (box[0] < within->x || box[1] < within->y || box[2] > within->x + within->w ||
        box[3] > within->y + within->h)
        return 0;
    const double r[4] = {within->x, within->y, within->x + within->clear_w,
                         within->y + within->clear_h};
    return !(within->clear_w > 0 && within->clear_h > 0 && meets(box, r, 0));
}

/* A label with a dark box centred on (sx, sy) (below it with below = 1),
 * unless its box meets the vehicle's or an inset, or (with `within`) is
 * not wholly inside that view clear of its overlay; 1 if drawn. */
static int label_in(cairo_t *cr, const char *txt, double sx, double sy, int below,
                    const rr_hud_view *hv, label_log *log, const rr_view *within)
{
    double tx, ty, box[4];
    label_box(cr, txt, sx, sy, below, &tx, &ty, box);
    if (within && !fits_view(box, within))
        return 0;
    if (hv) {
        if (meets(box, hv->vehicle, 3))
            return 0;
        if (hv->inset[2] > 0) {
            const double r[4] = {hv->inset[0], hv->inset[1], hv->inset[0] + hv->inset[2],
                                 hv->inset[1] + hv->inset[3]};
            if (meets(box, r, 2))
                return 0;
        }
    }
    cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
    cairo_rectangle(cr, box[0], box[1], box[2] - box[0], box[3] - box[1]);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, tx, ty);
    cairo_show_text(cr, txt);
    if (log && log->n < log->cap)
        memcpy(log->box + 4 * log->n, box, sizeof box);
    if (log)
        log->n++;
    return 1;
}

static int label(cairo_t *cr, const char *txt, double sx, double sy, int below,
                 const rr_hud_view *hv, label_log *log)
{
    return label_in(cr, txt, sx, sy, below, hv, log, NULL);
}

/* World point -> image pixels; 0 if behind the eye or far outside. */
static int project(const rr_view *v, const double p[3], double *sx, double *sy)
{
    double c[3];
    double wc = rr_mat4_apply(v->vp, p, c);
    if (wc <= 0.05)
        return 0;
    double nx = c[0] / wc, ny = c[1] / wc;
    if (nx < -1.1 || nx > 1.1 || ny < -1.1 || ny > 1.1)
        return 0;
    *sx = v->x + (nx + 1) * 0.5 * v->w;
    *sy = v->y + (ny + 1) * 0.5 * v->h;
    return 1;
}

static void ground_labels(cairo_t *cr, const rr_view *v, const rr_track *tr, double fs,
                          const rc_snap_header *h, const rr_hud_view *hv, label_log *log)
{
    cairo_save(cr);
    cairo_rectangle(cr, v->x, v->y, v->w, v->h);
    cairo_clip(cr);
    cairo_set_font_size(cr, fs);
    long k0 = (long)floor(fmin(tr->lo[0], tr->launch_xyz[0])) - 2;
    long k1 = (long)ceil(tr->hi[0]) + 3;
    double yl = tr->launch_xyz[1], last[4];
    int have_last = 0;
    for (long k = k0; k <= k1; k++) {
        const double p[3] = {(double)k, yl, -0.005};
        if (occluded(h, v->eye, p))
            continue;
        double sx, sy, tx, ty, box[4];
        if (!project(v, p, &sx, &sy))
            continue;
        char txt[32];
        snprintf(txt, sizeof txt, "%ld m", k - (long)floor(tr->launch_xyz[0] + 0.5));
        /* seen end-on the metres crowd together: a label that would cover
         * the last one drawn is left out, not piled on it */
        label_box(cr, txt, sx, sy, 1, &tx, &ty, box);
        if (have_last && meets(box, last, -1)) /* touching is fine */
            continue;
        if (label(cr, txt, sx, sy, 1, hv, log)) {
            memcpy(last, box, sizeof box);
            have_last = 1;
        }
    }
    cairo_restore(cr);
}

/* A round step for a ruler of this span: 1, 2 or 5 times a power of ten,
 * about n ticks. */
static double nice_step(double span, int n)
{
    double raw = span / n, p = pow(10, floor(log10(raw))), m = raw / p;
    return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
}

static void fmt_m(char *buf, size_t n, double v, double step)
{
    if (step >= 1)
        snprintf(buf, n, "%.0f m", v);
    else if (step >= 0.1)
        snprintf(buf, n, "%.1f m", v);
    else
        snprintf(buf, n, "%.2f m", v);
}

double rr_hud_label_font(double h, double fs)
{
    return fmax(8.0, fs > 0 ? fmin(h / 50.0, fs) : h / 50.0);
}

/* the range ruler below the ground line: its line half a font size down,
 * ticks as long, labels under them (label(): 4 px below, a box 3 px
 * around text under 0.8 font sizes tall), 2 px to spare */
#define RULER_OFF 0.5
#define RULER_TICK 0.5
double rr_hud_ruler_depth(double h)
{
    double fs = rr_hud_label_font(h, 0);
    return (RULER_OFF + RULER_TICK + 0.8) * fs + 4 + 3 + 2;
}

/* the altitude labels: a tick of 0.6 font sizes, 4 px, the text (0.602
 * font sizes a character in DejaVu Sans Mono), its box's 3 px, 2 to spare */
double rr_hud_ruler_width(double h)
{
    double fs = rr_hud_label_font(h, 0);
    return (0.6 + 6 * 0.602) * fs + 4 + 3 + 2;
}

double rr_hud_range_step(double range, double ppm, double fs)
{
    double rs = nice_step(range, 4);
    while (rs * ppm < 5.5 * fs && rs < 100)
        rs = nice_step(rs * 2.01, 1);
    return rs;
}

double rr_hud_tick_step(double span, double ppm, double min_px)
{
    span = fmax(span, 1e-3);
    double p = pow(10, floor(log10(span / 7)));
    for (int k = 0; k < 40; k++, p *= 10) {
        static const double m[3] = {1, 2, 5};
        for (int i = 0; i < 3; i++)
            if (span / (m[i] * p) <= 7 + 1e-9 && m[i] * p * ppm >= min_px)
                return m[i] * p;
    }
    return p;
}

/* Pixels a metre in the side view's plane of the hop (the camera looks
 * along y, so the scale is the same all over it): from 1 cm at the point
 * it looks at, which is always in view. */
static double plane_ppm(const rr_view *v)
{
    const double p1[3] = {v->at[0], v->at[1], v->at[2] - 0.01};
    double a[2], b[2];
    if (!project(v, v->at, &a[0], &a[1]) || !project(v, p1, &b[0], &b[1]))
        return 0;
    return fabs(b[1] - a[1]) / 0.01;
}

/* The altitude ruler's label of the tick at (sx, sy), left of the tick. */
static double alt_label_x(cairo_t *cr, const char *txt, double sx, double fs)
{
    cairo_text_extents_t te;
    cairo_text_extents(cr, txt, &te);
    return sx - fs * 0.6 - 4 - te.width / 2 - 3;
}

/* Do the label of the tick at altitude z and, with title, the ruler's
 * title above it fit the view clear of its overlay? */
static int alt_tick_fits(cairo_t *cr, const rr_view *v, double xr, double yc, double z, double as,
                         double fs, int title)
{
    double sx, sy, tx, ty, box[4];
    const double p[3] = {xr, yc, -z};
    if (!project(v, p, &sx, &sy))
        return 0;
    char txt[32];
    fmt_m(txt, sizeof txt, z, as);
    label_box(cr, txt, alt_label_x(cr, txt, sx, fs), sy, 0, &tx, &ty, box);
    if (!fits_view(box, v))
        return 0;
    label_box(cr, "altitude", sx, sy - 1.4 * fs, 0, &tx, &ty, box);
    return !title || fits_view(box, v);
}

/* The altitude ruler 0.35 m left of the path: its step from the span in
 * view (up to the apex, rr_hud_tick_step), ending at the highest tick whose
 * label and the title above it fit the view clear of its overlay. */
static void alt_ruler(cairo_t *cr, const rr_view *v, const rr_track *tr, double fs, double ppm,
                      const rr_hud_view *hv, label_log *log)
{
    double yc = 0.5 * (tr->lo[1] + tr->hi[1]);
    double apex = fmax(-tr->lo[2], 0.3);
    double xr = fmin(tr->lo[0], tr->launch_xyz[0]) - 0.35;
    const double pa[3] = {xr, yc, 0};
    double a[2], b[2];
    if (ppm <= 0 || !project(v, pa, &a[0], &a[1]))
        return;
    double span = fmin(apex, (a[1] - v->y) / ppm);
    double as = rr_hud_tick_step(span, ppm, 1.8 * fs);
    double top = fmax(ceil(apex / as - 1e-9), 1) * as;
    while (top > as + 1e-9 && !alt_tick_fits(cr, v, xr, yc, top, as, fs, 1))
        top -= as;
    const double pb[3] = {xr, yc, -top};
    if (!project(v, pb, &b[0], &b[1]))
        return;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_move_to(cr, a[0], a[1]);
    cairo_line_to(cr, b[0], b[1]);
    cairo_stroke(cr);
    for (int k = 0; k * as <= top + 1e-9; k++) {
        for (int half = 0; half < 2; half++) {
            double z = (k + 0.5 * half) * as, sx, sy;
            if (z > top + 1e-9)
                break;
            const double p[3] = {xr, yc, -z};
            if (!project(v, p, &sx, &sy))
                continue;
            double len = half ? fs * 0.3 : fs * 0.6;
            cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
            cairo_move_to(cr, sx - len, sy);
            cairo_line_to(cr, sx, sy);
            cairo_stroke(cr);
            if (!half) {
                char txt[32];
                fmt_m(txt, sizeof txt, z, as);
                label_in(cr, txt, alt_label_x(cr, txt, sx, fs), sy, 0, hv, log, v);
            }
        }
    }
    label_in(cr, "altitude", b[0], b[1] - 1.4 * fs, 0, hv, log, v);
}

/* The range ruler from the launch point along the ground, just under the
 * ground line (the camera keeps room for it): steps of 1, 2 or 5 x 10^k
 * with room for the labels between ticks, ending at the first tick at or
 * past the hop's range, or before it at the last whose label fits. */
static void range_ruler(cairo_t *cr, const rr_view *v, const rr_track *tr, double fs, double ppm,
                        const rr_hud_view *hv, label_log *log)
{
    double yc = 0.5 * (tr->lo[1] + tr->hi[1]);
    double x0 = tr->launch_xyz[0], range = fmax(tr->hi[0] - x0, 0.2);
    double rs = rr_hud_range_step(range, ppm, fs);
    double rend = ceil(range / rs - 1e-9) * rs, a[2], b[2], off = fs * RULER_OFF;
    const double ra[3] = {x0, yc, 0};
    if (!project(v, ra, &a[0], &a[1]))
        return;
    /* a last tick past the view's edge would take the whole ruler out: end
     * it at the last tick whose label fits */
    for (; rend > rs + 1e-9; rend -= rs) {
        double sx, sy, tx, ty, box[4];
        const double p[3] = {x0 + rend, yc, 0};
        char txt[32];
        fmt_m(txt, sizeof txt, rend, rs);
        if (!project(v, p, &sx, &sy))
            continue;
        label_box(cr, txt, sx, sy + off + fs * RULER_TICK, 1, &tx, &ty, box);
        if (fits_view(box, v))
            break;
    }
    const double rb[3] = {x0 + rend, yc, 0};
    if (!project(v, rb, &b[0], &b[1]))
        return;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_move_to(cr, a[0], a[1] + off);
    cairo_line_to(cr, b[0], b[1] + off);
    cairo_stroke(cr);
    for (int k = 0; k * rs <= rend + 1e-9; k++) {
        double sx, sy;
        const double p[3] = {x0 + k * rs, yc, 0};
        if (!project(v, p, &sx, &sy))
            continue;
        cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
        cairo_move_to(cr, sx, sy + off);
        cairo_line_to(cr, sx, sy + off + fs * RULER_TICK);
        cairo_stroke(cr);
        char txt[32];
        fmt_m(txt, sizeof txt, k * rs, rs);
        label_in(cr, txt, sx, sy + off + fs * RULER_TICK, 1, hv, log, v);
    }
    label_in(cr, "range", b[0] + 5 * fs, b[1] + off + fs * RULER_TICK, 1, hv, log, v);
}

/* The side view's rulers in the plane of the hop: altitude (left of the
 * path) and range from the launch point (along the ground); a ruler label
 * that would not fit in the view whole, or would meet the overlay's box at
 * its top left, is left out. */
static void side_rulers(cairo_t *cr, const rr_view *v, const rr_track *tr, double fs,
                        const rr_hud_view *hv, label_log *log)
{
    cairo_save(cr);
    cairo_rectangle(cr, v->x, v->y, v->w, v->h);
    cairo_clip(cr);
    cairo_set_font_size(cr, fs);
    cairo_set_line_width(cr, fmax(1.0, fs / 8));
    double ppm = plane_ppm(v);
    alt_ruler(cr, v, tr, fs, ppm, hv, log);
    range_ruler(cr, v, tr, fs, ppm, hv, log);
    cairo_restore(cr);
}

void rr_hud_factor_str(double f, char *buf, size_t n)
{
    if (fabs(f - 1) < 0.005)
        snprintf(buf, n, "1x");
    else if (f < 1 && fabs(1 / f - floor(1 / f + 0.5)) < 0.01 / f)
        snprintf(buf, n, "1/%.0fx", floor(1 / f + 0.5));
    else if (f < 1)
        snprintf(buf, n, "%.2fx", f);
    else
        snprintf(buf, n, "%.3gx", f);
}

int rr_hud_band(int w, int h, int nviews)
{
    (void)w;
    if (nviews <= 1)
        return 0;
    double fs = fmax(9.0, h / 48.0);
    return (int)ceil(2 * 1.3 * fs + 10);
}

static void text_at(cairo_t *cr, double x, double y, const char *s, int title)
{
    if (title)
        cairo_set_source_rgb(cr, 1.0, 0.85, 0.4);
    else
        cairo_set_source_rgb(cr, 0.95, 0.97, 1.0);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, s);
}

/* The main panel of one view (two columns, or below 300 px one of five
 * rows) for `rows` rows of readouts at font size fs. */
static void panel_size(int h, double fs, int rows, double *pw, double *ph)
{
    double cw = fs * 0.602, lh = fs * 1.3;
    *pw = h < 300 ? cw * 17 + 16 : cw * 19 + cw * 25 + 16;
    *ph = lh * ((h < 300 ? 5 : rows) + 1) + 10;
}

/* Text advance at font size fs as the overlay draws it. */
static double advance(const char *txt, double fs)
{
    uint8_t px[4] = {0};
    cairo_surface_t *surf;
    cairo_t *cr = begin(px, 1, 1, 4, &surf);
    cairo_set_font_size(cr, fs);
    cairo_text_extents_t te;
    cairo_text_extents(cr, txt, &te);
    end(cr, surf);
    return te.x_advance;
}

/* The playback tag's box for font size fs: its longest text. */
#define TAG_LONGEST ">> fast-forward 88.8x"
#define TAG_H 1.8
static double tag_w(double fs)
{
    return advance(TAG_LONGEST, fs * 1.15) + 16;
}

/* A split screen tile's label font; a contact sheet caption's. */
static double tile_font(double fs, double vh)
{
    return fmax(9.0, fmin(fs, vh / 24.0));
}
/* The caption's font beside a tile label lw wide: 1/18 of the tile's
 * height, at least 9 px, smaller where it would not fit the tile's width
 * (down to 6 px: a 320x180 sheet's 160 px tiles). */
static double caption_font(const rr_view *v, double lw, const char *text)
{
    double fs = fmax(9.0, v->h / 18.0), room = v->w - 8 - lw - 6 - 16 - 4;
    while (fs > 6 && advance(text, fs) > room)
        fs -= 0.5;
    return fs;
}

void rr_hud_keep_clear(int w, int h, int nviews, int i, const rr_view *v, rr_cam_kind kind, int hud,
                       const char *caption, int out[2])
{
    (void)w;
    double fs = fmax(9.0, h / 48.0), bw = 0, bh = 0;
    if (nviews <= 1 && hud) {
        double pw, ph;
        panel_size(h, fs, 7, &pw, &ph);
        bw = 8 + fmax(pw, tag_w(fs));
        bh = 8 + ph + 6 + TAG_H * fs;
    } else if (nviews > 1) {
        double tfs = tile_font(fs, v->h), lw = advance(rr_cam_name(kind), tfs) + 12;
        bw = 8 + lw;
        bh = 6 + tfs * 1.5;
        if (hud && i == 0) {
            bw = fmax(bw, 8 + tag_w(tfs));
            bh += 4 + TAG_H * tfs;
        }
        if (caption) {
            double cfs = caption_font(v, lw, caption);
            bw = fmax(bw, 8 + lw + 6 + advance(caption, cfs) + 16);
            bh = fmax(bh, 6 + cfs * 1.6);
        }
    }
    out[0] = bw > 0 ? (int)ceil(bw + 4) : 0;
    out[1] = bh > 0 ? (int)ceil(bh + 4) : 0;
}

/* The playback tag: slow motion or fast-forward, in a bright box. */
static void tag(cairo_t *cr, double x, double y, double fs, double f)
{
    if (f > 0.7 && f < 1.5)
        return;
    char fb[32], txt[64];
    rr_hud_factor_str(f, fb, sizeof fb);
    snprintf(txt, sizeof txt, f < 1 ? "slow motion %s" : ">> fast-forward %s", fb);
    cairo_set_font_size(cr, fs * 1.15);
    cairo_text_extents_t te;
    cairo_text_extents(cr, txt, &te);
    cairo_new_sub_path(cr);
    cairo_rectangle(cr, x, y, te.x_advance + 16, fs * TAG_H);
    if (f < 1)
        cairo_set_source_rgba(cr, 0.75, 0.15, 0.10, 0.85);
    else
        cairo_set_source_rgba(cr, 0.10, 0.35, 0.75, 0.85);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, x + 8, y + fs * 1.3);
    cairo_show_text(cr, txt);
    cairo_set_font_size(cr, fs);
}

static void main_hud(cairo_t *cr, int w, int h, int nviews, const rr_hud_info *hi)
{
    double fs = fmax(9.0, h / 48.0);
    char fb[32];
    rr_hud_factor_str(hi->factor, fb, sizeof fb);
    char L[8][64], R[8][64], title[96];
    int nl = 0, nr = 0;
    snprintf(title, sizeof title, "%s  hop %d", hi->scene, hi->hop + 1);
    snprintf(L[nl++], 64, "t      %7.3f s", hi->t_s);
    snprintf(L[nl++], 64, "play   %7s", fb);
    snprintf(L[nl++], 64, "phase  %s", hi->phase ? hi->phase : "-");
    snprintf(L[nl++], 64, "alt    %7.3f m", hi->altitude_m);
    snprintf(L[nl++], 64, "vz     %7.2f m/s", hi->vz_mps);
    snprintf(L[nl++], 64, "range  %7.3f m", hi->range_m);
    snprintf(R[nr++], 64, "rotor  %6.0f r/min %s", hi->rotor_rpm, hi->powered ? "on" : "off");
    snprintf(R[nr++], 64, "thrust %6.2f N", hi->thrust_N);
    snprintf(R[nr++], 64, "power  %6.1f W", hi->power_W);
    snprintf(R[nr++], 64, "charge %6.3f mAh", hi->charge_mAh);
    snprintf(R[nr++], 64, "pitch  %6.1f deg", hi->pitch_deg);
    snprintf(R[nr++], 64, "stick  %d  slip %d", hi->n_stick, hi->n_slip);
    if (hi->wind_mps > 0.01)
        snprintf(R[nr++], 64, "wind   %6.2f m/s", hi->wind_mps);
    cairo_set_font_size(cr, fs);
    double cw = fs * 0.602, lh = fs * 1.3;
    if (nviews <= 1 && h < 300) {
        /* small pictures (the preview): one column of the essentials */
        int rows = 5;
        double pw, ph;
        panel_size(h, fs, rows, &pw, &ph);
        panel(cr, 8, 8, pw, ph);
        text_at(cr, 16, 8 + 5 + lh - fs * 0.3, hi->scene, 1);
        for (int i = 0; i < rows; i++)
            text_at(cr, 16, 8 + 5 + lh * (i + 2) - fs * 0.3, L[i], 0);
        tag(cr, 8, 8 + ph + 6, fs, hi->factor);
    } else if (nviews <= 1) {
        /* a two-column panel at the top left */
        double colw = cw * 19, pw, ph;
        panel_size(h, fs, nl > nr ? nl : nr, &pw, &ph);
        panel(cr, 8, 8, pw, ph);
        text_at(cr, 16, 8 + 5 + lh - fs * 0.3, title, 1);
        for (int i = 0; i < nl; i++)
            text_at(cr, 16, 8 + 5 + lh * (i + 2) - fs * 0.3, L[i], 0);
        for (int i = 0; i < nr; i++)
            text_at(cr, 16 + colw, 8 + 5 + lh * (i + 2) - fs * 0.3, R[i], 0);
        tag(cr, 8, 8 + ph + 6, fs, hi->factor);
    } else {
        /* split screen: one HUD in the band below the tiles, two rows */
        int band = rr_hud_band(w, h, nviews);
        double y0 = h - band;
        cairo_set_source_rgb(cr, 0.05, 0.07, 0.10);
        cairo_rectangle(cr, 0, y0, w, band);
        cairo_fill(cr);
        char r1[400], r2[400];
        snprintf(r1, sizeof r1, "t %.3f s | %s | %s | alt %.3f m | vz %.2f m/s | range %.3f m",
                 hi->t_s, fb, hi->phase ? hi->phase : "-", hi->altitude_m, hi->vz_mps, hi->range_m);
        snprintf(r2, sizeof r2,
                 "rotor %.0f r/min %s | thrust %.2f N | power %.1f W | charge "
                 "%.3f mAh | pitch %.1f deg | stick %d  slip %d",
                 hi->rotor_rpm, hi->powered ? "on" : "off", hi->thrust_N, hi->power_W,
                 hi->charge_mAh, hi->pitch_deg, hi->n_stick, hi->n_slip);
        /* shrink to fit the width */
        double need = cw * (double)(strlen(r2) > strlen(title) + 3 + strlen(r1)
                                        ? strlen(r2)
                                        : strlen(title) + 3 + strlen(r1));
        if (need > w - 20) {
            fs *= (w - 20) / need;
            cw = fs * 0.602;
            cairo_set_font_size(cr, fs);
        }
        text_at(cr, 10, y0 + 5 + lh - fs * 0.3, title, 1);
        text_at(cr, 10 + cw * ((double)strlen(title) + 3), y0 + 5 + lh - fs * 0.3, r1, 0);
        text_at(cr, 10, y0 + 5 + 2 * lh - fs * 0.3, r2, 0);
    }
}

/* A split screen tile's label at its top left, the playback tag under it
 * (factor f; none at 1), its caption (hv's) beside it, and its border. */
static void tile_label(cairo_t *cr, const rr_view *v, const rr_hud_view *vh, double fs, double f)
{
    double tfs = tile_font(fs, v->h);
    cairo_set_font_size(cr, tfs);
    cairo_text_extents_t te;
    const char *nm = rr_cam_name(v->kind);
    cairo_text_extents(cr, nm, &te);
    double x = v->x + 8, y = v->y + 6, lw = te.x_advance + 12;
    panel(cr, x, y, lw, tfs * 1.5);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, x + 6, y + tfs * 1.1);
    cairo_show_text(cr, nm);
    tag(cr, x, y + tfs * 1.5 + 4, tfs, f);
    if (vh && vh->caption) {
        double cfs = caption_font(v, lw, vh->caption), cx = x + lw + 6;
        cairo_save(cr); /* a caption too long even at 6 px stays in its tile */
        cairo_rectangle(cr, v->x, v->y, v->w, v->h);
        cairo_clip(cr);
        cairo_set_font_size(cr, cfs);
        cairo_text_extents(cr, vh->caption, &te);
        panel(cr, cx, y, te.x_advance + 16, cfs * 1.6);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_move_to(cr, cx + 8, y + cfs * 1.15);
        cairo_show_text(cr, vh->caption);
        cairo_restore(cr);
    }
    cairo_set_source_rgba(cr, 0, 0, 0, 0.8);
    cairo_set_line_width(cr, 2);
    cairo_rectangle(cr, v->x, v->y, v->w, v->h);
    cairo_stroke(cr);
}

void rr_hud_draw(uint8_t *bgra, int w, int h, int stride, const rr_hud_info *hi,
                 const rr_view *views, const rr_hud_view *hv, int nviews, const rr_track *tr,
                 const rc_snap_header *hdr, double *labels, int cap, int *n_labels)
{
    cairo_surface_t *surf;
    cairo_t *cr = begin(bgra, w, h, stride, &surf);
    double fs = fmax(9.0, h / 48.0);
    label_log log = {labels, labels ? cap : 0, 0};
    for (int i = 0; i < nviews; i++) {
        const rr_view *v = &views[i];
        const rr_hud_view *vh = hv ? &hv[i] : NULL;
        double lfs = rr_hud_label_font(v->h, fs);
        if (v->kind == RR_CAM_SIDE)
            side_rulers(cr, v, tr, lfs, vh, &log);
        else
            ground_labels(cr, v, tr, lfs, hdr, vh, &log);
        if (vh && vh->inset[2] > 0) {
            cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
            cairo_set_line_width(cr, 2);
            cairo_rectangle(cr, vh->inset[0], vh->inset[1], vh->inset[2], vh->inset[3]);
            cairo_stroke(cr);
            cairo_set_font_size(cr, lfs);
            cairo_text_extents_t te;
            cairo_text_extents(cr, "close-up", &te);
            panel(cr, vh->inset[0] + 4, vh->inset[1] + 4, te.x_advance + 10, lfs * 1.5);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_move_to(cr, vh->inset[0] + 9, vh->inset[1] + 4 + lfs * 1.1);
            cairo_show_text(cr, "close-up");
        }
        if (nviews > 1)
            tile_label(cr, v, vh, fs, hi && i == 0 ? hi->factor : 1);
    }
    if (hi)
        main_hud(cr, w, h, nviews, hi);
    if (n_labels)
        *n_labels = log.n;
    end(cr, surf);
}
