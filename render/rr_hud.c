/* rr_hud.c - cairo drawing over each rendered frame. */
#include "rr_hud.h"

#include <cairo.h>
#include <math.h>
#include <stdio.h>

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

static void ground_labels(cairo_t *cr, const rr_view *v, const rr_track *tr, double fs,
                          const rc_snap_header *h)
{
    cairo_save(cr);
    cairo_rectangle(cr, v->x, v->y, v->w, v->h);
    cairo_clip(cr);
    cairo_set_font_size(cr, fs);
    long k0 = (long)floor(fmin(tr->lo[0], tr->launch_xyz[0])) - 2;
    long k1 = (long)ceil(tr->hi[0]) + 3;
    double yl = tr->launch_xyz[1];
    if (v->kind == RR_CAM_SIDE)
        yl += 0.3; /* just in front of the track */
    for (long k = k0; k <= k1; k++) {
        const double p[3] = {(double)k, yl, -0.005};
        if (occluded(h, v->eye, p))
            continue;
        double c[3];
        double wc = rr_mat4_apply(v->vp, p, c);
        if (wc <= 0.05)
            continue;
        double nx = c[0] / wc, ny = c[1] / wc;
        if (nx < -1.1 || nx > 1.1 || ny < -1.1 || ny > 1.1)
            continue;
        double sx = v->x + (nx + 1) * 0.5 * v->w, sy = v->y + (ny + 1) * 0.5 * v->h;
        char txt[32];
        snprintf(txt, sizeof txt, "%ld m", k - (long)floor(tr->launch_xyz[0] + 0.5));
        cairo_text_extents_t te;
        cairo_text_extents(cr, txt, &te);
        double tx = sx - te.width / 2, ty = sy + te.height + 4;
        cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
        cairo_rectangle(cr, tx - 3, ty - te.height - 2, te.width + 6, te.height + 5);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_move_to(cr, tx, ty);
        cairo_show_text(cr, txt);
    }
    cairo_restore(cr);
}

void rr_hud_draw(uint8_t *bgra, int w, int h, int stride, const rr_hud_info *hi,
                 const rr_view *views, int nviews, const rr_track *tr, const rc_snap_header *hdr)
{
    cairo_surface_t *surf;
    cairo_t *cr = begin(bgra, w, h, stride, &surf);
    double fs = fmax(9.0, h / 48.0);
    for (int i = 0; i < nviews; i++) {
        const rr_view *v = &views[i];
        ground_labels(cr, v, tr, fmax(8.0, v->h / 50.0), hdr);
        if (nviews > 1) {
            cairo_set_font_size(cr, fs);
            cairo_text_extents_t te;
            const char *nm = rr_cam_name(v->kind);
            cairo_text_extents(cr, nm, &te);
            double x = v->x + v->w - te.width - 12, y = v->y + 6;
            panel(cr, x - 6, y, te.width + 12, fs * 1.5);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_move_to(cr, x, y + fs * 1.1);
            cairo_show_text(cr, nm);
            /* tile borders */
            cairo_set_source_rgba(cr, 0, 0, 0, 0.8);
            cairo_set_line_width(cr, 2);
            cairo_rectangle(cr, v->x, v->y, v->w, v->h);
            cairo_stroke(cr);
        }
    }
    if (hi) {
        char lines[10][96];
        int n = 0;
        snprintf(lines[n++], 96, "%s  hop %d", hi->scene, hi->hop + 1);
        snprintf(lines[n++], 96, "t        %7.3f s  (%.3gx)", hi->t_s, hi->speed_x);
        snprintf(lines[n++], 96, "altitude %7.3f m", hi->altitude_m);
        snprintf(lines[n++], 96, "range    %7.3f m", hi->range_m);
        snprintf(lines[n++], 96, "rotor    %7.0f r/min %s", hi->rotor_rpm,
                 hi->powered ? "ON" : "off");
        snprintf(lines[n++], 96, "pitch    %7.1f deg", hi->pitch_deg);
        snprintf(lines[n++], 96, "charge   %7.2f mAh", hi->charge_mAh);
        snprintf(lines[n++], 96, "contacts %3d stick %3d slip", hi->n_stick, hi->n_slip);
        if (hi->wind_mps > 0.01)
            snprintf(lines[n++], 96, "wind     %7.2f m/s", hi->wind_mps);
        cairo_set_font_size(cr, fs);
        double lh = fs * 1.3, pw = fs * 0.62 * 29 + 16;
        panel(cr, 8, 8, pw, lh * n + 10);
        for (int i = 0; i < n; i++) {
            if (i == 0)
                cairo_set_source_rgb(cr, 1.0, 0.85, 0.4);
            else
                cairo_set_source_rgb(cr, 0.95, 0.97, 1.0);
            cairo_move_to(cr, 16, 8 + 5 + lh * (i + 1) - fs * 0.3);
            cairo_show_text(cr, lines[i]);
        }
    }
    end(cr, surf);
}

void rr_hud_caption(uint8_t *bgra, int w, int h, int stride, int x, int y, int rw, int rh,
                    const char *text)
{
    cairo_surface_t *surf;
    cairo_t *cr = begin(bgra, w, h, stride, &surf);
    double fs = fmax(9.0, rh / 18.0);
    cairo_set_font_size(cr, fs);
    cairo_text_extents_t te;
    cairo_text_extents(cr, text, &te);
    panel(cr, x + 6, y + 6, te.x_advance + 16, fs * 1.6);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, x + 14, y + 6 + fs * 1.15);
    cairo_show_text(cr, text);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.9);
    cairo_set_line_width(cr, 2);
    cairo_rectangle(cr, x, y, rw, rh);
    cairo_stroke(cr);
    end(cr, surf);
}
