/* rp_style.c - colours, the line cycle, colour maps, line styles and markers. */
#include "rp_plot_priv.h"

#include <math.h>
#include <string.h>

/* ---- colours ------------------------------------------------------------ */
rp_color rp_rgb(double r, double g, double b)
{
    rp_color c = {r, g, b, 1.0};
    return c;
}

rp_color rp_cycle(int i)
{
    static const double tab10[10][3] = {
        {0.121569, 0.466667, 0.705882}, {1.000000, 0.498039, 0.054902},
        {0.172549, 0.627451, 0.172549}, {0.839216, 0.152941, 0.156863},
        {0.580392, 0.403922, 0.741176}, {0.549020, 0.337255, 0.294118},
        {0.890196, 0.466667, 0.760784}, {0.498039, 0.498039, 0.498039},
        {0.737255, 0.741176, 0.133333}, {0.090196, 0.745098, 0.811765}};
    int k = ((i % 10) + 10) % 10;
    return rp_rgb(tab10[k][0], tab10[k][1], tab10[k][2]);
}

rp_style rp_line_style(int i, int dash)
{
    rp_style s;
    memset(&s, 0, sizeof s);
    s.color = rp_cycle(i);
    s.width = 1.5;
    s.dash = dash;
    return s;
}

rp_color rp_cmap_eval(int cmap, double t)
{
    /* anchors sampled from matplotlib's viridis / coolwarm / magma (data) */
#include "rp_cmaps.inc"
    const double(*tab)[3] = cmap == RP_CMAP_COOLWARM ? coolwarm
                            : cmap == RP_CMAP_MAGMA  ? magma
                                                     : viridis;
    if (!(t >= 0))
        t = 0;
    if (t > 1)
        t = 1;
    double u = t * 10.0;
    int k = (int)floor(u);
    if (k >= 10)
        k = 9;
    double f = u - k;
    return rp_rgb(tab[k][0] + f * (tab[k + 1][0] - tab[k][0]),
                  tab[k][1] + f * (tab[k + 1][1] - tab[k][1]),
                  tab[k][2] + f * (tab[k + 1][2] - tab[k][2]));
}

void rpp_set_color(cairo_t *cr, rp_color c)
{
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void rpp_apply_line(cairo_t *cr, const rp_style *st)
{
    double w = st->width > 0 ? st->width : 1.5;
    cairo_set_line_width(cr, w);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    double d[4];
    switch (st->dash) {
    case RP_DASHED:
        d[0] = 3.7 * w;
        d[1] = 1.6 * w;
        cairo_set_dash(cr, d, 2, 0);
        break;
    case RP_DOTTED:
        d[0] = 1.0 * w;
        d[1] = 1.65 * w;
        cairo_set_dash(cr, d, 2, 0);
        break;
    case RP_DASHDOT:
        d[0] = 6.4 * w;
        d[1] = 1.6 * w;
        d[2] = 1.0 * w;
        d[3] = 1.6 * w;
        cairo_set_dash(cr, d, 4, 0);
        break;
    default:
        cairo_set_dash(cr, NULL, 0, 0);
        break;
    }
}

void rpp_draw_marker(cairo_t *cr, double x, double y, int marker, double size, rp_color c)
{
    double r = size * 0.5;
    rpp_record_extent(cr, RP_EXTENT_MARKER, x - r * 1.2, y - r * 1.2, x + r * 1.2, y + r * 1.2,
                      NULL);
    cairo_new_path(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_line_width(cr, 1.0);
    rpp_set_color(cr, c);
    switch (marker) {
    case RP_MARK_CIRCLE:
        cairo_arc(cr, x, y, r, 0, 2 * RP_PI);
        cairo_fill(cr);
        break;
    case RP_MARK_SQUARE:
        cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
        cairo_fill(cr);
        break;
    case RP_MARK_TRIANGLE:
        cairo_move_to(cr, x, y - r * 1.15);
        cairo_line_to(cr, x + r, y + r * 0.75);
        cairo_line_to(cr, x - r, y + r * 0.75);
        cairo_close_path(cr);
        cairo_fill(cr);
        break;
    case RP_MARK_DIAMOND:
        cairo_move_to(cr, x, y - r * 1.2);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + r * 1.2);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        cairo_fill(cr);
        break;
    case RP_MARK_CROSS:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        cairo_stroke(cr);
        break;
    case RP_MARK_PLUS:
        cairo_move_to(cr, x - r, y);
        cairo_line_to(cr, x + r, y);
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x, y + r);
        cairo_stroke(cr);
        break;
    default:
        break;
    }
}
