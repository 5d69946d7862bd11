/* rp_text.c - text through pango, and the drawing extents a layout checker
 * records (every text, marker and legend box). */
#include "rp_plot_priv.h"

#include <pango/pangocairo.h>
#include <math.h>

/* ---- extents (the layout checker's view of the drawing) ------------------ */
static rp_extent_fn extent_fn;
static void *extent_ctx;
static int extent_page;

void rp_extent_set_page(int page)
{
    extent_page = page;
}

void rp_set_extent_hook(rp_extent_fn fn, void *ctx)
{
    extent_fn = fn;
    extent_ctx = ctx;
}

/* A user-space box as device-space bounds b[4] = x0, y0, x1, y1. */
static void device_box(cairo_t *cr, double x0, double y0, double x1, double y1, double b[4])
{
    double px[4] = {x0, x1, x1, x0}, py[4] = {y0, y0, y1, y1};
    b[0] = b[1] = INFINITY;
    b[2] = b[3] = -INFINITY;
    for (int k = 0; k < 4; k++) {
        cairo_user_to_device(cr, &px[k], &py[k]);
        b[0] = fmin(b[0], px[k]);
        b[2] = fmax(b[2], px[k]);
        b[1] = fmin(b[1], py[k]);
        b[3] = fmax(b[3], py[k]);
    }
}

/* User-space box -> device-space bounds, with the current clip (device). */
void rpp_record_extent(cairo_t *cr, int kind, double x0, double y0, double x1, double y1,
                       const char *what)
{
    if (!extent_fn)
        return;
    rp_extent e;
    e.kind = kind;
    e.what = what;
    e.page = extent_page;
    double b[4], c[4];
    device_box(cr, x0, y0, x1, y1, b);
    cairo_clip_extents(cr, &c[0], &c[1], &c[2], &c[3]);
    e.x0 = b[0];
    e.y0 = b[1];
    e.x1 = b[2];
    e.y1 = b[3];
    device_box(cr, c[0], c[1], c[2], c[3], c);
    e.cx0 = c[0];
    e.cy0 = c[1];
    e.cx1 = c[2];
    e.cy1 = c[3];
    extent_fn(extent_ctx, &e);
}

/* ---- text (pango: shaping, kerning, Unicode, wrapping) ------------------ */
/* One pango context and layout for the whole process (the reports are drawn
 * on one thread at a time); metrics are unhinted so that a PDF, an SVG and a
 * PNG of the same figure lay out alike. */
typedef struct text_state {
    PangoContext *ctx;
    PangoLayout *layout;
    PangoFontDescription *font[2];
} text_state;
static _Thread_local text_state ts;

static PangoLayout *text_layout(cairo_t *cr, const char *s, double size_pt, int bold, double wrap_w)
{
    if (!ts.ctx) {
        PangoFontMap *fm = pango_cairo_font_map_get_default();
        ts.ctx = pango_font_map_create_context(fm);
        cairo_font_options_t *fo = cairo_font_options_create();
        cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
        cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
        pango_cairo_context_set_font_options(ts.ctx, fo);
        cairo_font_options_destroy(fo);
        pango_context_set_round_glyph_positions(ts.ctx, FALSE);
        ts.layout = pango_layout_new(ts.ctx);
        for (int b = 0; b < 2; b++) {
            ts.font[b] = pango_font_description_from_string("DejaVu Sans");
            pango_font_description_set_weight(ts.font[b],
                                              b ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
        }
    }
    (void)cr;
    PangoFontDescription *fd = ts.font[bold ? 1 : 0];
    pango_font_description_set_absolute_size(fd, size_pt * PANGO_SCALE);
    pango_layout_set_font_description(ts.layout, fd);
    pango_layout_set_width(ts.layout, wrap_w > 0 ? (int)(wrap_w * PANGO_SCALE) : -1);
    pango_layout_set_wrap(ts.layout, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_text(ts.layout, s, -1);
    return ts.layout;
}

double rp_text_width(cairo_t *cr, const char *s, double size_pt, int bold)
{
    if (!s || !*s)
        return 0;
    PangoRectangle lr;
    pango_layout_get_extents(text_layout(cr, s, size_pt, bold, 0), NULL, &lr);
    return (double)lr.width / PANGO_SCALE;
}

double rp_text(cairo_t *cr, double x, double y, const char *s, double size_pt, int halign,
               int valign, double angle_deg, int bold)
{
    if (!s || !*s)
        return 0;
    PangoLayout *l = text_layout(cr, s, size_pt, bold, 0);
    PangoRectangle lr;
    pango_layout_get_extents(l, NULL, &lr);
    double w = (double)lr.width / PANGO_SCALE;
    double base = (double)pango_layout_get_baseline(l) / PANGO_SCALE;
    double dx = halign == RP_CENTER ? -w / 2 : halign == RP_RIGHT ? -w : 0;
    /* vertical anchors from the font size, not the glyphs: labels line up */
    double asc = size_pt * 0.76, desc = size_pt * 0.24;
    double dy = valign == RP_TOP      ? asc
                : valign == RP_MIDDLE ? (asc - desc) / 2 + desc * 0.5
                : valign == RP_BOTTOM ? -desc
                                      : 0;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    if (angle_deg != 0)
        cairo_rotate(cr, -angle_deg * RP_PI / 180.0);
    /* the ink of DejaVu stays within the ascent/descent box around the baseline */
    rpp_record_extent(cr, RP_EXTENT_TEXT, dx, dy - asc, dx + w, dy + desc, s);
    cairo_move_to(cr, dx, dy - base);
    pango_cairo_show_layout(cr, l);
    cairo_new_path(cr);
    cairo_restore(cr);
    return w;
}

double rp_text_wrapped(cairo_t *cr, double x, double y, const char *s, double size_pt, int bold,
                       double width, int draw)
{
    if (!s || !*s)
        return 0;
    PangoLayout *l = text_layout(cr, s, size_pt, bold, width);
    pango_layout_set_spacing(l, (int)(size_pt * 0.2 * PANGO_SCALE));
    PangoRectangle lr;
    pango_layout_get_extents(l, NULL, &lr);
    double h = (double)lr.height / PANGO_SCALE;
    if (draw) {
        cairo_save(cr);
        rpp_record_extent(cr, RP_EXTENT_TEXT, x, y, x + (double)lr.width / PANGO_SCALE, y + h, s);
        cairo_move_to(cr, x, y);
        pango_cairo_show_layout(cr, l);
        cairo_new_path(cr);
        cairo_restore(cr);
    }
    pango_layout_set_spacing(l, 0);
    return h;
}
