/* rp_plot.h - the plotting layer: matplotlib-grade 2-D axes, heat maps with
 * contour lines and a colour bar, oblique 3-D trajectory boxes, and figures
 * (grids of axes) that draw into any cairo context: a PDF page, an SVG or a
 * PNG.  Retained mode: series are copied in, everything is laid out and
 * drawn by rp_fig_draw, so the same figure can be drawn many times. */
#ifndef RP_PLOT_H
#define RP_PLOT_H

#include <stddef.h>
#include <cairo.h>
#include "rp_util.h"

/* ---- ticks ------------------------------------------------------------ */
/* "Nice number" ticks covering [lo, hi]: the smallest step of the form
 * {1, 2, 2.5, 5} x 10^k giving at most max_intervals intervals, the first
 * and last tick on or outside the data (0..3.2 -> 0, 0.5, ..., 3.5).
 * Writes up to cap ticks, returns the count (0 on bad input). */
int rp_nice_ticks(double lo, double hi, int max_intervals, double *ticks, int cap, double *step);
/* Tick label with as many decimals as the step needs ("0.5", "2500", "-1"). */
void rp_tick_label(double v, double step, char *buf, size_t cap);

/* ---- style -------------------------------------------------------------- */
typedef struct rp_color {
    double r, g, b, a;
} rp_color;

enum rp_dash { RP_SOLID = 0, RP_DASHED, RP_DOTTED, RP_DASHDOT, RP_NOLINE };
enum rp_marker {
    RP_MARK_NONE = 0,
    RP_MARK_CIRCLE,
    RP_MARK_SQUARE,
    RP_MARK_TRIANGLE,
    RP_MARK_CROSS,
    RP_MARK_PLUS,
    RP_MARK_DIAMOND
};

typedef struct rp_style {
    rp_color color;
    double width;       /* line width, pt (0: 1.5) */
    int dash;           /* enum rp_dash */
    int marker;         /* enum rp_marker */
    double marker_size; /* pt (0: 4) */
    int fill;           /* closed shapes: fill with color at alpha 0.25 */
} rp_style;

/* The matplotlib "tab10" cycle. */
rp_color rp_cycle(int i);
rp_style rp_line_style(int i, int dash);
rp_color rp_rgb(double r, double g, double b);

enum rp_cmap { RP_CMAP_VIRIDIS = 0, RP_CMAP_COOLWARM, RP_CMAP_MAGMA };
rp_color rp_cmap_eval(int cmap, double t); /* t in [0, 1], clamped */

/* ---- text -------------------------------------------------------------- */
enum rp_align {
    RP_LEFT = 0,
    RP_CENTER = 1,
    RP_RIGHT = 2,
    RP_TOP = 0,
    RP_MIDDLE = 1,
    RP_BOTTOM = 2,
    RP_BASELINE = 3
};
/* Draw UTF-8 text (DejaVu Sans) anchored at (x, y); angle in degrees,
 * counter-clockwise. Returns the advance width. */
double rp_text(cairo_t *cr, double x, double y, const char *s, double size_pt, int halign,
               int valign, double angle_deg, int bold);
double rp_text_width(cairo_t *cr, const char *s, double size_pt, int bold);
/* Text wrapped at width points, top-left at (x, y); draws when draw != 0.
 * Returns the height taken. */
double rp_text_wrapped(cairo_t *cr, double x, double y, const char *s, double size_pt, int bold,
                       double width, int draw);

/* ---- drawing extents (for a layout checker) ----------------------------- */
/* Every text, marker and legend box drawn through this layer is reported,
 * in device units, with the clip in force (device units) at the time. */
enum rp_extent_kind { RP_EXTENT_TEXT = 0, RP_EXTENT_MARKER, RP_EXTENT_LEGEND };
typedef struct rp_extent {
    int kind;
    const char *what;          /* the text, or NULL */
    int page;                  /* as last set by rp_extent_set_page (rp_doc sets it) */
    double x0, y0, x1, y1;     /* drawn box */
    double cx0, cy0, cx1, cy1; /* clip box */
} rp_extent;
typedef void (*rp_extent_fn)(void *ctx, const rp_extent *e);
/* NULL: off (the default). */
void rp_set_extent_hook(rp_extent_fn fn, void *ctx);
void rp_extent_set_page(int page);

/* ---- 2-D axes ---------------------------------------------------------- */
typedef struct rp_axes rp_axes;

/* RP_LEGEND_OUTSIDE: right of the plot, never over the data. */
enum rp_legend_loc {
    RP_LEGEND_BEST = 0,
    RP_LEGEND_NE,
    RP_LEGEND_NW,
    RP_LEGEND_SE,
    RP_LEGEND_SW,
    RP_LEGEND_NONE,
    RP_LEGEND_OUTSIDE
};

void rp_axes_title(rp_axes *ax, const char *title);
void rp_axes_xlabel(rp_axes *ax, const char *label);
void rp_axes_ylabel(rp_axes *ax, const char *label);
void rp_axes_xlim(rp_axes *ax, double lo, double hi); /* fixed limits, no tick rounding */
void rp_axes_ylim(rp_axes *ax, double lo, double hi);
/* Headroom: the data span grown by these fractions before the ticks are
 * rounded outward, so that no peak or marker sits on the frame; a side at
 * or beyond zero (data that start at 0) is not grown past it. */
void rp_axes_margin(rp_axes *ax, double xfrac, double yfrac);
void rp_axes_equal(rp_axes *ax, int on); /* one data unit = same length */
void rp_axes_grid(rp_axes *ax, int on);  /* default on */
void rp_axes_legend(rp_axes *ax, int loc);
/* Series. Data are copied. NaN points break a line. Returns 0 or -1 (OOM). */
int rp_axes_line(rp_axes *ax, const double *x, const double *y, size_t n, rp_style st,
                 const char *label);
int rp_axes_scatter(rp_axes *ax, const double *x, const double *y, size_t n, int marker, rp_color c,
                    double size_pt, const char *label);
/* Band: the area between ylo[k] and yhi[k] along x, filled in c at alpha
 * 0.25 (a NaN point breaks it); a patch in the legend. */
int rp_axes_band(rp_axes *ax, const double *x, const double *ylo, const double *yhi, size_t n,
                 rp_color c, const char *label);
/* Ellipse: centre, semi-axes, major axis at angle_deg from +x toward +y. */
int rp_axes_ellipse(rp_axes *ax, double cx, double cy, double a, double b, double angle_deg,
                    rp_style st, const char *label);
/* Arrow from (x0,y0) to (x1,y1) in data units. */
int rp_axes_arrow(rp_axes *ax, double x0, double y0, double x1, double y1, rp_style st,
                  const char *label);
int rp_axes_text(rp_axes *ax, double x, double y, const char *s, double size_pt, int halign,
                 int valign);
/* Heat map / filled contours of gridded data z[j * nx + i] at (x[i], y[j]),
 * x and y increasing. Bilinear between nodes; NaN cells hatched. levels > 1:
 * filled bands with contour lines; 0: continuous. A colour bar is drawn at
 * the right with the label. zlo >= zhi: range from the data. */
int rp_axes_heatmap(rp_axes *ax, const double *x, size_t nx, const double *y, size_t ny,
                    const double *z, int cmap, int levels, double zlo, double zhi,
                    const char *cbar_label);

/* The heat map of these axes on a log colour scale (bands at 1, 2, 5 x
 * 10^k; values <= 0 hatched). Call after rp_axes_heatmap. NaN cells are
 * always hatched, never a colour of the scale. */
void rp_axes_heatmap_log(rp_axes *ax, int on);

/* The heat map's design points: a small dot at every node (x[i], y[j]) with
 * mask[j * nx + i] != 0 (a case was run there; its value may be NaN). Call
 * after rp_axes_heatmap. Drawn as part of the map, clipped to its frame. */
int rp_axes_heatmap_points(rp_axes *ax, const unsigned char *mask);

/* ---- oblique 3-D axes -------------------------------------------------- */
typedef struct rp_axes3d rp_axes3d;
void rp_axes3d_title(rp_axes3d *ax, const char *title);
void rp_axes3d_labels(rp_axes3d *ax, const char *x, const char *y, const char *z);
void rp_axes3d_equal_xy(rp_axes3d *ax, int on);
void rp_axes3d_legend(rp_axes3d *ax, int loc);
int rp_axes3d_line(rp_axes3d *ax, const double *x, const double *y, const double *z, size_t n,
                   rp_style st, const char *label);
/* Vertical cylinder: axis (cx, cy), radius, base altitude z0, height h. */
int rp_axes3d_cylinder(rp_axes3d *ax, double cx, double cy, double r, double z0, double h,
                       rp_color c, const char *label);
/* Axis-aligned box from (x0,y0,z0) to (x1,y1,z1). */
int rp_axes3d_box(rp_axes3d *ax, const double lo[3], const double hi[3], rp_color c,
                  const char *label);

/* ---- figures ----------------------------------------------------------- */
typedef struct rp_fig rp_fig;
rp_fig *rp_fig_new(int rows, int cols);
void rp_fig_free(rp_fig *f);
void rp_fig_title(rp_fig *f, const char *title);
/* Panel i (row-major) as 2-D or 3-D axes; the first call decides its kind. */
rp_axes *rp_fig_axes(rp_fig *f, int i);
rp_axes3d *rp_fig_axes3d(rp_fig *f, int i);
/* Let panel i span `cols` columns (for a wide panel). */
void rp_fig_span(rp_fig *f, int i, int cols);
/* Draw the whole figure into the rectangle (x, y, w, h) of cr (points). */
void rp_fig_draw(rp_fig *f, cairo_t *cr, double x, double y, double w, double h);
/* Map of the last drawing of a 2-D panel: data -> device (for tests). */
int rp_axes_data_to_device(const rp_axes *ax, double x, double y, double *dx, double *dy);

/* Export on its own: format "pdf", "svg" or "png" (png at dpi); a PDF is
 * dated time_s (seconds since 1970; -1: now). */
int rp_fig_export(rp_fig *f, const char *path, const char *format, double w_pt, double h_pt,
                  double dpi, long long time_s, rp_error *err);

/* Every PDF goes through memory and libqpdf (rp_pdf.c): create the surface
 * with rp_pdf_surface_create, draw, cairo_surface_finish and destroy it,
 * then rp_pdf_sink_write(sink, path) writes the rewritten file (and frees
 * the sink); rp_pdf_sink_free abandons it. */
typedef struct rp_pdf_sink rp_pdf_sink;
cairo_surface_t *rp_pdf_surface_create(double w_pt, double h_pt, long long time_s,
                                       rp_pdf_sink **sink);
int rp_pdf_sink_write(rp_pdf_sink *s, const char *path, rp_error *err);
void rp_pdf_sink_free(rp_pdf_sink *s);
/* What `qpdf --check` does: 0 clean, the number of warnings (first in msg),
 * or -1 for an error (in msg). */
int rp_pdf_check(const char *path, char *msg, size_t cap);

/* Stamp a PDF surface's creation and modification dates with time_s
 * (seconds since 1970, such as SOURCE_DATE_EPOCH: reproducible output);
 * time_s < 0 leaves cairo's (now). The library reads no environment. */
void rp_pdf_set_time(cairo_surface_t *pdf, long long time_s);

#endif
