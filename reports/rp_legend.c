/* rp_legend.c - legends of 2-D and 3-D axes and where a 2-D legend goes. */
#include "rp_plot_priv.h"

#include <math.h>
#include <stdint.h>

/* ---- legend (shared by 2-D and 3-D) ------------------------------------ */
void rpp_legend_size(cairo_t *cr, const legend_entry *e, int n, double *w, double *h)
{
    double mw = 0;
    for (int i = 0; i < n; i++) {
        double tw = rp_text_width(cr, e[i].label, LEGEND_FONT, 0);
        if (tw > mw)
            mw = tw;
    }
    *w = mw + 34;
    *h = n * 12.0 + 6;
}

void rpp_legend_draw(cairo_t *cr, const legend_entry *e, int n, double x, double y)
{
    double w, h;
    rpp_legend_size(cr, e, n, &w, &h);
    rpp_record_extent(cr, RP_EXTENT_LEGEND, x, y, x + w, y + h, NULL);
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_rectangle(cr, x, y, w, h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    for (int i = 0; i < n; i++) {
        double yy = y + 9 + 12.0 * i;
        const rp_style *st = e[i].st;
        if (e[i].patch) {
            rp_color c = st->color;
            c.a = 0.5;
            rpp_set_color(cr, c);
            cairo_rectangle(cr, x + 5, yy - 4, 20, 8);
            cairo_fill(cr);
        } else {
            if (st->dash != RP_NOLINE) {
                rpp_apply_line(cr, st);
                rpp_set_color(cr, st->color);
                cairo_move_to(cr, x + 5, yy);
                cairo_line_to(cr, x + 25, yy);
                cairo_stroke(cr);
            }
            if (st->marker)
                rpp_draw_marker(cr, x + 15, yy, st->marker,
                                st->marker_size > 0 ? st->marker_size : 4, st->color);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        rp_text(cr, x + 30, yy, e[i].label, LEGEND_FONT, RP_LEFT, RP_MIDDLE, 0, 0);
    }
    cairo_restore(cr);
}

int rpp_collect_legend(const rp_axes *ax, legend_entry *e, int cap)
{
    int n = 0;
    for (size_t i = 0; i < ax->ns && n < cap; i++) {
        const series *s = &ax->s[i];
        if (s->kind == S_TEXT || s->kind == S_HEAT || !s->label || !*s->label)
            continue;
        e[n].st = &s->st;
        e[n].label = s->label;
        e[n].patch = (s->kind == S_ELLIPSE && s->st.fill) || s->kind == S_BAND;
        n++;
    }
    return n;
}

/* Top-left of a w x h legend in a corner of the plot (RP_LEGEND_NE ... SW). */
void rpp_legend_corner(const rp_axes *ax, int loc, double w, double h, double *lx, double *ly)
{
    *lx = (loc == RP_LEGEND_NE || loc == RP_LEGEND_SE) ? ax->px + ax->pw - w - 6 : ax->px + 6;
    *ly = (loc == RP_LEGEND_NE || loc == RP_LEGEND_NW) ? ax->py + 6 : ax->py + ax->ph - h - 6;
}

/* matplotlib's "best": the corner whose box covers the fewest data points */
int rpp_legend_best(const rp_axes *ax, double w, double h)
{
    int best = RP_LEGEND_NE;
    size_t best_count = SIZE_MAX;
    for (int loc = RP_LEGEND_NE; loc <= RP_LEGEND_SW; loc++) {
        double lx, ly;
        rpp_legend_corner(ax, loc, w, h, &lx, &ly);
        size_t count = 0;
        for (size_t i = 0; i < ax->ns; i++) {
            const series *s = &ax->s[i];
            if (s->kind == S_LINE || s->kind == S_BAND) {
                for (size_t k = 0; k < s->n; k++) {
                    double X = rpp_map_x(ax, s->x[k]), Y = rpp_map_y(ax, s->y[k]);
                    if (X >= lx && X <= lx + w && Y >= ly && Y <= ly + h)
                        count++;
                }
            } else if (s->kind == S_ELLIPSE) {
                for (int k = 0; k < 36; k++) {
                    double t = k * RP_PI / 18, c = cos(s->e[4] * RP_PI / 180),
                           sn = sin(s->e[4] * RP_PI / 180);
                    double ex = s->e[0] + s->e[2] * cos(t) * c - s->e[3] * sin(t) * sn;
                    double ey = s->e[1] + s->e[2] * cos(t) * sn + s->e[3] * sin(t) * c;
                    double X = rpp_map_x(ax, ex), Y = rpp_map_y(ax, ey);
                    if (X >= lx && X <= lx + w && Y >= ly && Y <= ly + h)
                        count += 4;
                }
            }
        }
        if (count < best_count) {
            best_count = count;
            best = loc;
        }
    }
    return best;
}
