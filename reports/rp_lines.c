/* rp_lines.c - 2-D series drawn on their axes: lines and markers, ellipses,
 * arrows, text. */
#include "rp_plot_priv.h"

#include <math.h>

static void map2(const void *ctx, double x, double y, double *X, double *Y)
{
    *X = rpp_map_x(ctx, x);
    *Y = rpp_map_y(ctx, y);
}

/* The path through (x[k], y[k]) mapped by map, broken at NaN points. */
void rpp_polyline(cairo_t *cr, const double *x, const double *y, size_t n, rpp_map_fn map,
                  const void *ctx)
{
    int pen = 0;
    for (size_t k = 0; k < n; k++) {
        if (!isfinite(x[k]) || !isfinite(y[k])) {
            pen = 0;
            continue;
        }
        double X, Y;
        map(ctx, x[k], y[k], &X, &Y);
        if (pen)
            cairo_line_to(cr, X, Y);
        else
            cairo_move_to(cr, X, Y);
        pen = 1;
    }
}

/* The area between y (lower) and z (upper), one polygon per run of finite
 * points. */
static void draw_band(const rp_axes *ax, const series *s, cairo_t *cr)
{
    rp_color c = s->st.color;
    c.a *= 0.25;
    rpp_set_color(cr, c);
    size_t a = 0;
    while (a < s->n) {
        while (a < s->n && !(isfinite(s->x[a]) && isfinite(s->y[a]) && isfinite(s->z[a])))
            a++;
        size_t b = a;
        while (b < s->n && isfinite(s->x[b]) && isfinite(s->y[b]) && isfinite(s->z[b]))
            b++;
        if (b > a + 1) {
            cairo_new_path(cr);
            for (size_t k = a; k < b; k++)
                cairo_line_to(cr, rpp_map_x(ax, s->x[k]), rpp_map_y(ax, s->z[k]));
            for (size_t k = b; k-- > a;)
                cairo_line_to(cr, rpp_map_x(ax, s->x[k]), rpp_map_y(ax, s->y[k]));
            cairo_close_path(cr);
            cairo_fill(cr);
        }
        a = b;
    }
}

void rpp_draw_series(const rp_axes *ax, const series *s, cairo_t *cr)
{
    switch (s->kind) {
    case S_BAND:
        draw_band(ax, s, cr);
        break;
    case S_LINE: {
        if (s->st.dash != RP_NOLINE) {
            rpp_apply_line(cr, &s->st);
            rpp_set_color(cr, s->st.color);
            rpp_polyline(cr, s->x, s->y, s->n, map2, ax);
            cairo_stroke(cr);
        }
        if (s->st.marker) {
            size_t every = 1;
            if (s->st.dash != RP_NOLINE && s->n > 25)
                every = s->n / 20;
            for (size_t k = 0; k < s->n; k += every)
                if (isfinite(s->x[k]) && isfinite(s->y[k]))
                    rpp_draw_marker(cr, rpp_map_x(ax, s->x[k]), rpp_map_y(ax, s->y[k]),
                                    s->st.marker, s->st.marker_size > 0 ? s->st.marker_size : 4,
                                    s->st.color);
        }
        break;
    }
    case S_ELLIPSE: {
        /* the data->device map is affine, so the ellipse is drawn exactly */
        double sx = ax->pw / (ax->vx1 - ax->vx0), sy = ax->ph / (ax->vy1 - ax->vy0);
        if (s->e[2] <= 0 || s->e[3] <= 0)
            break;
        cairo_save(cr);
        cairo_translate(cr, rpp_map_x(ax, s->e[0]), rpp_map_y(ax, s->e[1]));
        cairo_scale(cr, sx, -sy);
        cairo_rotate(cr, s->e[4] * RP_PI / 180);
        cairo_scale(cr, s->e[2], s->e[3]);
        cairo_new_path(cr);
        cairo_arc(cr, 0, 0, 1, 0, 2 * RP_PI);
        cairo_close_path(cr);
        cairo_restore(cr);
        if (s->st.fill) {
            rp_color c = s->st.color;
            c.a *= 0.25;
            rpp_set_color(cr, c);
            cairo_fill_preserve(cr);
        }
        rpp_apply_line(cr, &s->st);
        rpp_set_color(cr, s->st.color);
        cairo_stroke(cr);
        break;
    }
    case S_ARROW: {
        double X0 = rpp_map_x(ax, s->e[0]), Y0 = rpp_map_y(ax, s->e[1]);
        double X1 = rpp_map_x(ax, s->e[2]), Y1 = rpp_map_y(ax, s->e[3]);
        double L = hypot(X1 - X0, Y1 - Y0);
        if (L < 1e-6)
            break;
        double ux = (X1 - X0) / L, uy = (Y1 - Y0) / L, hl = 7, hw = 3;
        rpp_apply_line(cr, &s->st);
        rpp_set_color(cr, s->st.color);
        cairo_move_to(cr, X0, Y0);
        cairo_line_to(cr, X1 - ux * hl * 0.8, Y1 - uy * hl * 0.8);
        cairo_stroke(cr);
        cairo_move_to(cr, X1, Y1);
        cairo_line_to(cr, X1 - ux * hl - uy * hw, Y1 - uy * hl + ux * hw);
        cairo_line_to(cr, X1 - ux * hl + uy * hw, Y1 - uy * hl - ux * hw);
        cairo_close_path(cr);
        cairo_fill(cr);
        break;
    }
    case S_TEXT:
        cairo_set_source_rgb(cr, 0, 0, 0);
        rp_text(cr, rpp_map_x(ax, s->e[0]), rpp_map_y(ax, s->e[1]), s->label, s->e[2], s->ha, s->va,
                0, 0);
        break;
    default:
        break;
    }
}
