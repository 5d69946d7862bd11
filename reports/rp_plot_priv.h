/* rp_plot_priv.h - what the files of the plotting layer share: the series
 * and axes structures, and the drawing helpers each file lends the others.
 * Not part of the public API (rp_plot.h). */
#ifndef RP_PLOT_PRIV_H
#define RP_PLOT_PRIV_H

#include "rp_plot.h"

#include <stddef.h>

#define RP_PI 3.14159265358979323846
#define RP_MAX_PANELS 16
#define TICK_FONT 8.0
#define LABEL_FONT 9.0
#define TITLE_FONT 10.0
#define LEGEND_FONT 8.0

/* ---- style (rp_style.c) --------------------------------------------------- */
void rpp_set_color(cairo_t *cr, rp_color c);
void rpp_apply_line(cairo_t *cr, const rp_style *st);
void rpp_draw_marker(cairo_t *cr, double x, double y, int marker, double size, rp_color c);

/* ---- extents (rp_text.c): a user-space box, reported in device space ------ */
void rpp_record_extent(cairo_t *cr, int kind, double x0, double y0, double x1, double y1,
                       const char *what);

/* ---- ticks (rp_ticks.c) ---------------------------------------------------- */
int rpp_max_intervals(double len_pt, double per_tick);
/* Ticks inside fixed limits [lo, hi]. */
int rpp_ticks_within(double lo, double hi, int maxi, double *t, int cap, double *step);

/* ---- small helpers (rp_axes.c) -------------------------------------------- */
void rpp_set_str(char **dst, const char *s);
double *rpp_dup_doubles(const double *v, size_t n);
void rpp_grow(double *lo, double *hi, double v); /* NaN and inf are skipped */

/* ---- legends (rp_legend.c) ------------------------------------------------- */
typedef struct legend_entry {
    const rp_style *st;
    const char *label;
    int patch; /* filled rectangle sample */
} legend_entry;
void rpp_legend_size(cairo_t *cr, const legend_entry *e, int n, double *w, double *h);
void rpp_legend_draw(cairo_t *cr, const legend_entry *e, int n, double x, double y);

/* ---- 2-D axes --------------------------------------------------------------- */
/* 2-D kinds, then the 3-D solids (3-D lines are S_LINE with z) */
enum { S_LINE, S_ELLIPSE, S_ARROW, S_TEXT, S_HEAT, S_BAND, S_CYL, S_BOX };

typedef struct series {
    int kind;
    rp_style st;
    char *label;
    double *x, *y, *z;
    size_t n, nx, ny;
    double e[6]; /* ellipse cx cy a b angle; text size; cylinder cx cy r z0 h; box lo, hi */
    int cmap, levels, ha, va, log;
    double zlo, zhi;
    unsigned char *mask; /* heat map: nx * ny, the nodes with a case (design points) */
} series;

struct rp_axes {
    char *title, *xlabel, *ylabel, *cbar_label;
    int xfixed, yfixed, equal, grid, legend;
    double xmargin, ymargin; /* headroom as a fraction of the data span */
    double xlo, xhi, ylo, yhi;
    series *s;
    size_t ns, cap;
    /* last layout */
    int drawn;
    double px, py, pw, ph;     /* plot rectangle */
    double vx0, vx1, vy0, vy1; /* view limits */
};

/* data -> device on the last layout */
static inline double rpp_map_x(const rp_axes *ax, double x)
{
    return ax->px + (x - ax->vx0) / (ax->vx1 - ax->vx0) * ax->pw;
}

static inline double rpp_map_y(const rp_axes *ax, double y)
{
    return ax->py + ax->ph - (y - ax->vy0) / (ax->vy1 - ax->vy0) * ax->ph;
}

/* rp_axes.c: a zeroed series of that kind at the end of the array (NULL:
 * out of memory); the arrays' storage freed */
series *rpp_series_push(series **s, size_t *n, size_t *cap, int kind);
void rpp_series_free(series *s, size_t n);
/* s (NULL: -1) as a line through copies of x, y and z (z may be NULL) */
int rpp_series_line(series *s, const double *x, const double *y, const double *z, size_t n,
                    rp_style st, const char *label);
rp_axes *rpp_axes_new(void);
void rpp_axes_free(rp_axes *ax);
series *rpp_add_series(rp_axes *ax, int kind);
void rpp_axes_draw(rp_axes *ax, cairo_t *cr, double x, double y, double w, double h);
/* rp_lines.c */
typedef void (*rpp_map_fn)(const void *ctx, double x, double y, double *X, double *Y);
void rpp_polyline(cairo_t *cr, const double *x, const double *y, size_t n, rpp_map_fn map,
                  const void *ctx);
void rpp_draw_series(const rp_axes *ax, const series *s, cairo_t *cr);
/* rp_legend.c: the labelled series; matplotlib's "best" corner */
int rpp_collect_legend(const rp_axes *ax, legend_entry *e, int cap);
int rpp_legend_best(const rp_axes *ax, double w, double h);
void rpp_legend_corner(const rp_axes *ax, int loc, double w, double h, double *lx, double *ly);

/* ---- heat maps (rp_heat.c) -------------------------------------------------- */
typedef struct heat_scale {
    int log;        /* colours and bands in log10(z) */
    double lo, hi;  /* colour range (log10 when log) */
    double lev[64]; /* band edges when banded */
    int nlev;       /* number of edges (bands = nlev - 1), 0 continuous */
    double step;
} heat_scale;
const series *rpp_find_heat(const rp_axes *ax);
void rpp_heat_scale_init(const series *s, heat_scale *hs);
void rpp_draw_heat(const rp_axes *ax, const series *s, cairo_t *cr, const heat_scale *hs);
void rpp_draw_colorbar(const series *s, const heat_scale *hs, cairo_t *cr, double x, double y,
                       double w, double h, const char *label);

/* ---- oblique 3-D axes (rp_axes3d.c) ------------------------------------------ */
rp_axes3d *rpp_axes3d_new(void);
void rpp_axes3d_free(rp_axes3d *ax);
void rpp_axes3d_draw(rp_axes3d *ax, cairo_t *cr, double x, double y, double w, double h);

#endif
