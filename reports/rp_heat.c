/* rp_heat.c - heat maps: colour scale (linear or log bands), the image,
 * contour lines and the colour bar. */
#include "rp_plot_priv.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void rp_axes_heatmap_log(rp_axes *ax, int on)
{
    for (size_t i = 0; i < ax->ns; i++)
        if (ax->s[i].kind == S_HEAT)
            ax->s[i].log = on;
}

int rp_axes_heatmap_points(rp_axes *ax, const unsigned char *mask)
{
    for (size_t i = 0; i < ax->ns; i++) {
        series *s = &ax->s[i];
        if (s->kind != S_HEAT)
            continue;
        free(s->mask);
        s->mask = malloc(s->nx * s->ny);
        if (!s->mask)
            return -1;
        memcpy(s->mask, mask, s->nx * s->ny);
        return 0;
    }
    return -1;
}

int rp_axes_heatmap(rp_axes *ax, const double *x, size_t nx, const double *y, size_t ny,
                    const double *z, int cmap, int levels, double zlo, double zhi,
                    const char *cbar_label)
{
    if (nx < 1 || ny < 1)
        return -1;
    series *s = rpp_add_series(ax, S_HEAT);
    if (!s)
        return -1;
    s->x = rpp_dup_doubles(x, nx);
    s->y = rpp_dup_doubles(y, ny);
    s->z = rpp_dup_doubles(z, nx * ny);
    s->nx = nx;
    s->ny = ny;
    s->cmap = cmap;
    s->levels = levels;
    s->zlo = zlo;
    s->zhi = zhi;
    rpp_set_str(&ax->cbar_label, cbar_label ? cbar_label : "");
    return s->x && s->y && s->z ? 0 : -1;
}

/* Bilinear interpolation on a rectilinear grid; NaN outside or next to NaN. */
static size_t bracket(const double *v, size_t n, double x)
{
    if (n < 2)
        return 0;
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (v[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static double heat_eval(const series *s, double x, double y)
{
    size_t i = bracket(s->x, s->nx, x), j = bracket(s->y, s->ny, y);
    double fx = 0, fy = 0;
    size_t i1 = i, j1 = j;
    if (s->nx > 1) {
        i1 = i + 1;
        fx = (x - s->x[i]) / (s->x[i1] - s->x[i]);
    }
    if (s->ny > 1) {
        j1 = j + 1;
        fy = (y - s->y[j]) / (s->y[j1] - s->y[j]);
    }
    fx = fx < 0 ? 0 : fx > 1 ? 1 : fx;
    fy = fy < 0 ? 0 : fy > 1 ? 1 : fy;
    double z00 = s->z[j * s->nx + i], z10 = s->z[j * s->nx + i1];
    double z01 = s->z[j1 * s->nx + i], z11 = s->z[j1 * s->nx + i1];
    return (1 - fy) * ((1 - fx) * z00 + fx * z10) + fy * ((1 - fx) * z01 + fx * z11);
}

/* z on the colour axis: log10 on a log scale (non-positive: no colour) */
static double heat_t(const heat_scale *hs, double z)
{
    return hs->log ? (z > 0 ? log10(z) : NAN) : z;
}

void rpp_heat_scale_init(const series *s, heat_scale *hs)
{
    memset(hs, 0, sizeof *hs);
    hs->log = s->log;
    double lo = heat_t(hs, s->zlo), hi = heat_t(hs, s->zhi);
    if (!(lo < hi)) {
        lo = INFINITY;
        hi = -INFINITY;
        for (size_t k = 0; k < s->nx * s->ny; k++)
            rpp_grow(&lo, &hi, heat_t(hs, s->z[k]));
        if (!isfinite(lo)) {
            lo = 0;
            hi = 1;
        }
    }
    if (hs->log) { /* bands at 1, 2, 5 x 10^k */
        int n = 0;
        for (int e = (int)floor(lo) - 1; e <= (int)ceil(hi) && n < 60; e++)
            for (int m = 0; m < 3 && n < 60; m++) {
                double v = e + log10((double[]){1, 2, 5}[m]);
                if (v >= lo - 1e-9 && v <= hi + 1e-9)
                    hs->lev[n++] = v;
            }
        /* the data's ends as the outer edges: round outward to 1-2-5 */
        double flo = floor(lo), fhi = ceil(hi);
        double below = flo, above = fhi;
        for (int m = 2; m >= 0; m--) {
            double v = flo + log10((double[]){1, 2, 5}[m]);
            if (v <= lo + 1e-9) {
                below = v;
                break;
            }
        }
        for (int m = 0; m < 3; m++) {
            double v = fhi - 1 + log10((double[]){1, 2, 5}[m]);
            if (v >= hi - 1e-9) {
                above = v;
                break;
            }
        }
        if (n == 0 || hs->lev[0] > below + 1e-9) {
            memmove(hs->lev + 1, hs->lev, (size_t)n * sizeof hs->lev[0]);
            hs->lev[0] = below;
            n++;
        }
        if (hs->lev[n - 1] < above - 1e-9 && n < 64)
            hs->lev[n++] = above;
        hs->nlev = n >= 2 ? n : 0;
        hs->lo = n >= 2 ? hs->lev[0] : lo;
        hs->hi = n >= 2 ? hs->lev[n - 1] : hi;
        if (!(hs->hi > hs->lo))
            hs->hi = hs->lo + 1;
        return;
    }
    if (s->levels > 1) {
        hs->nlev = rp_nice_ticks(lo, hi, s->levels, hs->lev, 64, &hs->step);
        if (hs->nlev >= 2) {
            lo = hs->lev[0];
            hi = hs->lev[hs->nlev - 1];
        } else {
            hs->nlev = 0;
        }
    }
    if (!(hi > lo))
        hi = lo + 1;
    hs->lo = lo;
    hs->hi = hi;
}

static rp_color heat_color(const series *s, const heat_scale *hs, double z)
{
    z = heat_t(hs, z);
    if (!isfinite(z))
        return rp_rgb(0.75, 0.75, 0.75);
    if (hs->nlev >= 2) {
        int b = 0;
        while (b < hs->nlev - 2 && z >= hs->lev[b + 1])
            b++;
        double t = hs->nlev > 2 ? (b + 0.5) / (hs->nlev - 1) : 0.5;
        return rp_cmap_eval(s->cmap, t);
    }
    return rp_cmap_eval(s->cmap, (z - hs->lo) / (hs->hi - hs->lo));
}

static void draw_contours(const rp_axes *ax, const series *s, cairo_t *cr, const heat_scale *hs);

/* The design points: a dot at each node where a case was run. */
static void draw_points(const rp_axes *ax, const series *s, cairo_t *cr)
{
    if (!s->mask)
        return;
    cairo_save(cr);
    for (int pass = 0; pass < 2; pass++) { /* a white ring, then black: seen on any colour */
        double r = pass ? 0.6 : 1.15;
        cairo_new_path(cr);
        for (size_t j = 0; j < s->ny; j++)
            for (size_t i = 0; i < s->nx; i++)
                if (s->mask[j * s->nx + i]) {
                    double X = rpp_map_x(ax, s->x[i]), Y = rpp_map_y(ax, s->y[j]);
                    cairo_move_to(cr, X + r, Y);
                    cairo_arc(cr, X, Y, r, 0, 2 * RP_PI);
                }
        cairo_set_source_rgba(cr, pass ? 0.0 : 1.0, pass ? 0.0 : 1.0, pass ? 0.0 : 1.0,
                              pass ? 0.8 : 0.6);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

void rpp_draw_heat(const rp_axes *ax, const series *s, cairo_t *cr, const heat_scale *hs)
{
    double x0 = rpp_map_x(ax, s->x[0]), x1 = rpp_map_x(ax, s->x[s->nx - 1]);
    double y0 = rpp_map_y(ax, s->y[s->ny - 1]), y1 = rpp_map_y(ax, s->y[0]);
    double w = x1 - x0, h = y1 - y0;
    if (w <= 0 || h <= 0)
        return;
    int iw = (int)ceil(w * 2), ih = (int)ceil(h * 2);
    if (iw > 900)
        iw = 900;
    if (ih > 900)
        ih = 900;
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, iw, ih);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return;
    }
    cairo_surface_flush(img);
    unsigned char *data = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    for (int py = 0; py < ih; py++) {
        double fy = (py + 0.5) / ih;
        double yv = s->y[s->ny - 1] + fy * (s->y[0] - s->y[s->ny - 1]);
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)py * (size_t)stride);
        for (int px = 0; px < iw; px++) {
            double xv = s->x[0] + (px + 0.5) / iw * (s->x[s->nx - 1] - s->x[0]);
            double zv = heat_eval(s, xv, yv);
            rp_color c = heat_color(s, hs, zv);
            if (!isfinite(heat_t(hs, zv))) { /* no value: hatched, not a colour of the scale */
                double g = (px + py) % 10 < 3 ? 0.55 : 0.94;
                c = rp_rgb(g, g, g);
            }
            uint32_t r = (uint32_t)lround(c.r * 255), g = (uint32_t)lround(c.g * 255),
                     b = (uint32_t)lround(c.b * 255);
            row[px] = (r << 16) | (g << 8) | b;
        }
    }
    cairo_surface_mark_dirty(img);
    cairo_save(cr);
    cairo_translate(cr, x0, y0);
    cairo_scale(cr, w / iw, h / ih);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_rectangle(cr, 0, 0, iw, ih);
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_surface_destroy(img);
    draw_contours(ax, s, cr, hs);
    draw_points(ax, s, cr);
}

/* Contour lines: marching squares at the interior band edges. */
static void draw_contours(const rp_axes *ax, const series *s, cairo_t *cr, const heat_scale *hs)
{
    if (hs->nlev < 3 || s->nx < 2 || s->ny < 2)
        return;
    cairo_save(cr);
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.55);
    cairo_set_line_width(cr, 0.6);
    cairo_set_dash(cr, NULL, 0, 0);
    for (int L = 1; L < hs->nlev - 1; L++) {
        double lv = hs->lev[L];
        for (size_t j = 0; j + 1 < s->ny; j++) {
            for (size_t i = 0; i + 1 < s->nx; i++) {
                double zc[4] = {heat_t(hs, s->z[j * s->nx + i]),
                                heat_t(hs, s->z[j * s->nx + i + 1]),
                                heat_t(hs, s->z[(j + 1) * s->nx + i + 1]),
                                heat_t(hs, s->z[(j + 1) * s->nx + i])};
                double xc[4] = {s->x[i], s->x[i + 1], s->x[i + 1], s->x[i]};
                double yc[4] = {s->y[j], s->y[j], s->y[j + 1], s->y[j + 1]};
                if (!isfinite(zc[0]) || !isfinite(zc[1]) || !isfinite(zc[2]) || !isfinite(zc[3]))
                    continue;
                double ex[4], ey[4];
                int ne = 0;
                for (int e = 0; e < 4; e++) {
                    int a = e, b = (e + 1) % 4;
                    if ((zc[a] < lv) != (zc[b] < lv)) {
                        double f = (lv - zc[a]) / (zc[b] - zc[a]);
                        ex[ne] = xc[a] + f * (xc[b] - xc[a]);
                        ey[ne] = yc[a] + f * (yc[b] - yc[a]);
                        ne++;
                    }
                }
                if (ne == 2 || ne == 4) {
                    for (int k = 0; k < ne; k += 2) {
                        cairo_move_to(cr, rpp_map_x(ax, ex[k]), rpp_map_y(ax, ey[k]));
                        cairo_line_to(cr, rpp_map_x(ax, ex[k + 1]), rpp_map_y(ax, ey[k + 1]));
                    }
                }
            }
        }
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

void rpp_draw_colorbar(const series *s, const heat_scale *hs, cairo_t *cr, double x, double y,
                       double w, double h, const char *label)
{
    cairo_save(cr);
    if (hs->nlev >= 2) {
        for (int b = 0; b + 1 < hs->nlev; b++) {
            double ya = y + h - (hs->lev[b] - hs->lo) / (hs->hi - hs->lo) * h;
            double yb = y + h - (hs->lev[b + 1] - hs->lo) / (hs->hi - hs->lo) * h;
            double mid = 0.5 * (hs->lev[b] + hs->lev[b + 1]);
            rpp_set_color(cr, heat_color(s, hs, hs->log ? pow(10, mid) : mid));
            cairo_rectangle(cr, x, yb, w, ya - yb);
            cairo_fill(cr);
        }
    } else {
        int n = 128;
        for (int k = 0; k < n; k++) {
            rpp_set_color(cr, rp_cmap_eval(s->cmap, (k + 0.5) / n));
            cairo_rectangle(cr, x, y + h - (k + 1) * h / n, w, h / n + 0.3);
            cairo_fill(cr);
        }
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, x, y, w, h);
    cairo_stroke(cr);
    double t[64], step;
    int n = hs->log ? hs->nlev
                    : rpp_ticks_within(hs->lo, hs->hi, rpp_max_intervals(h, 28), t, 64, &step);
    if (hs->log)
        memcpy(t, hs->lev, (size_t)n * sizeof t[0]);
    double maxw = 0;
    for (int i = 0; i < n; i++) {
        double ty = y + h - (t[i] - hs->lo) / (hs->hi - hs->lo) * h;
        cairo_move_to(cr, x + w, ty);
        cairo_line_to(cr, x + w + 3.5, ty);
        cairo_stroke(cr);
        char buf[64];
        if (hs->log)
            snprintf(buf, sizeof buf, "%.4g", pow(10, t[i]));
        else
            rp_tick_label(t[i], step, buf, sizeof buf);
        double tw = rp_text(cr, x + w + 5, ty, buf, TICK_FONT, RP_LEFT, RP_MIDDLE, 0, 0);
        if (tw > maxw)
            maxw = tw;
    }
    if (label && *label)
        rp_text(cr, x + w + 9 + maxw, y + h / 2, label, LABEL_FONT, RP_CENTER, RP_TOP, 90, 0);
    cairo_restore(cr);
}
