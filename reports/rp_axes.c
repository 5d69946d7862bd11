/* rp_axes.c - 2-D axes: series, limits and ticks, frame, labels and legend. */
#include "rp_plot_priv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

rp_axes *rpp_axes_new(void)
{
    rp_axes *ax = calloc(1, sizeof *ax);
    if (ax)
        ax->grid = 1;
    return ax;
}

void rpp_set_str(char **dst, const char *s)
{
    free(*dst);
    *dst = s ? strdup(s) : NULL;
}

void rp_axes_title(rp_axes *ax, const char *t)
{
    rpp_set_str(&ax->title, t);
}
void rp_axes_xlabel(rp_axes *ax, const char *t)
{
    rpp_set_str(&ax->xlabel, t);
}
void rp_axes_ylabel(rp_axes *ax, const char *t)
{
    rpp_set_str(&ax->ylabel, t);
}
void rp_axes_equal(rp_axes *ax, int on)
{
    ax->equal = on;
}
void rp_axes_grid(rp_axes *ax, int on)
{
    ax->grid = on;
}
void rp_axes_legend(rp_axes *ax, int loc)
{
    ax->legend = loc;
}

void rp_axes_margin(rp_axes *ax, double xfrac, double yfrac)
{
    ax->xmargin = xfrac > 0 ? xfrac : 0;
    ax->ymargin = yfrac > 0 ? yfrac : 0;
}

void rp_axes_xlim(rp_axes *ax, double lo, double hi)
{
    ax->xfixed = 1;
    ax->xlo = lo;
    ax->xhi = hi;
}

void rp_axes_ylim(rp_axes *ax, double lo, double hi)
{
    ax->yfixed = 1;
    ax->ylo = lo;
    ax->yhi = hi;
}

series *rpp_series_push(series **s, size_t *n, size_t *cap, int kind)
{
    if (*n == *cap) {
        size_t nc = *cap ? *cap * 2 : 8;
        series *ns = realloc(*s, nc * sizeof *ns);
        if (!ns)
            return NULL;
        *s = ns;
        *cap = nc;
    }
    series *e = &(*s)[(*n)++];
    memset(e, 0, sizeof *e);
    e->kind = kind;
    return e;
}

void rpp_series_free(series *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(s[i].x);
        free(s[i].y);
        free(s[i].z);
        free(s[i].label);
        free(s[i].mask);
    }
    free(s);
}

int rpp_series_line(series *s, const double *x, const double *y, const double *z, size_t n,
                    rp_style st, const char *label)
{
    if (!s)
        return -1;
    s->st = st;
    s->n = n;
    s->x = rpp_dup_doubles(x, n);
    s->y = rpp_dup_doubles(y, n);
    s->z = z ? rpp_dup_doubles(z, n) : NULL;
    s->label = label ? strdup(label) : NULL;
    return s->x && s->y && (s->z || !z) ? 0 : -1;
}

series *rpp_add_series(rp_axes *ax, int kind)
{
    return rpp_series_push(&ax->s, &ax->ns, &ax->cap, kind);
}

double *rpp_dup_doubles(const double *v, size_t n)
{
    double *d = malloc((n ? n : 1) * sizeof *d);
    if (d && n)
        memcpy(d, v, n * sizeof *d);
    return d;
}

int rp_axes_line(rp_axes *ax, const double *x, const double *y, size_t n, rp_style st,
                 const char *label)
{
    return rpp_series_line(rpp_add_series(ax, S_LINE), x, y, NULL, n, st, label);
}

int rp_axes_band(rp_axes *ax, const double *x, const double *ylo, const double *yhi, size_t n,
                 rp_color c, const char *label)
{
    rp_style st;
    memset(&st, 0, sizeof st);
    st.color = c;
    st.fill = 1;
    /* the band's z holds the upper edge */
    return rpp_series_line(rpp_add_series(ax, S_BAND), x, ylo, yhi, n, st, label);
}

int rp_axes_scatter(rp_axes *ax, const double *x, const double *y, size_t n, int marker, rp_color c,
                    double size_pt, const char *label)
{
    rp_style st;
    memset(&st, 0, sizeof st);
    st.color = c;
    st.dash = RP_NOLINE;
    st.marker = marker ? marker : RP_MARK_CIRCLE;
    st.marker_size = size_pt;
    return rp_axes_line(ax, x, y, n, st, label);
}

int rp_axes_ellipse(rp_axes *ax, double cx, double cy, double a, double b, double angle_deg,
                    rp_style st, const char *label)
{
    series *s = rpp_add_series(ax, S_ELLIPSE);
    if (!s)
        return -1;
    s->st = st;
    s->e[0] = cx;
    s->e[1] = cy;
    s->e[2] = fabs(a);
    s->e[3] = fabs(b);
    s->e[4] = angle_deg;
    s->label = label ? strdup(label) : NULL;
    return 0;
}

int rp_axes_arrow(rp_axes *ax, double x0, double y0, double x1, double y1, rp_style st,
                  const char *label)
{
    series *s = rpp_add_series(ax, S_ARROW);
    if (!s)
        return -1;
    s->st = st;
    s->e[0] = x0;
    s->e[1] = y0;
    s->e[2] = x1;
    s->e[3] = y1;
    s->label = label ? strdup(label) : NULL;
    return 0;
}

int rp_axes_text(rp_axes *ax, double x, double y, const char *str, double size_pt, int halign,
                 int valign)
{
    series *s = rpp_add_series(ax, S_TEXT);
    if (!s)
        return -1;
    s->e[0] = x;
    s->e[1] = y;
    s->e[2] = size_pt > 0 ? size_pt : 8;
    s->ha = halign;
    s->va = valign;
    s->label = strdup(str ? str : "");
    return 0;
}

void rpp_axes_free(rp_axes *ax)
{
    if (!ax)
        return;
    rpp_series_free(ax->s, ax->ns);
    free(ax->title);
    free(ax->xlabel);
    free(ax->ylabel);
    free(ax->cbar_label);
    free(ax);
}

void rpp_grow(double *lo, double *hi, double v)
{
    if (!isfinite(v))
        return;
    if (v < *lo)
        *lo = v;
    if (v > *hi)
        *hi = v;
}

const series *rpp_find_heat(const rp_axes *ax)
{
    for (size_t i = 0; i < ax->ns; i++)
        if (ax->s[i].kind == S_HEAT)
            return &ax->s[i];
    return NULL;
}

static void data_bounds(const rp_axes *ax, double *xlo, double *xhi, double *ylo, double *yhi)
{
    *xlo = *ylo = INFINITY;
    *xhi = *yhi = -INFINITY;
    for (size_t i = 0; i < ax->ns; i++) {
        const series *s = &ax->s[i];
        switch (s->kind) {
        case S_LINE:
        case S_BAND: /* z: the band's upper edge */
            for (size_t k = 0; k < s->n; k++) {
                if (!isfinite(s->x[k]) || !isfinite(s->y[k]))
                    continue;
                rpp_grow(xlo, xhi, s->x[k]);
                rpp_grow(ylo, yhi, s->y[k]);
                if (s->z)
                    rpp_grow(ylo, yhi, s->z[k]);
            }
            break;
        case S_ELLIPSE: {
            double c = cos(s->e[4] * RP_PI / 180), sn = sin(s->e[4] * RP_PI / 180);
            double hx = sqrt(s->e[2] * s->e[2] * c * c + s->e[3] * s->e[3] * sn * sn);
            double hy = sqrt(s->e[2] * s->e[2] * sn * sn + s->e[3] * s->e[3] * c * c);
            rpp_grow(xlo, xhi, s->e[0] - hx);
            rpp_grow(xlo, xhi, s->e[0] + hx);
            rpp_grow(ylo, yhi, s->e[1] - hy);
            rpp_grow(ylo, yhi, s->e[1] + hy);
            break;
        }
        case S_ARROW:
            rpp_grow(xlo, xhi, s->e[0]);
            rpp_grow(xlo, xhi, s->e[2]);
            rpp_grow(ylo, yhi, s->e[1]);
            rpp_grow(ylo, yhi, s->e[3]);
            break;
        case S_TEXT:
            rpp_grow(xlo, xhi, s->e[0]);
            rpp_grow(ylo, yhi, s->e[1]);
            break;
        case S_HEAT:
            rpp_grow(xlo, xhi, s->x[0]);
            rpp_grow(xlo, xhi, s->x[s->nx - 1]);
            rpp_grow(ylo, yhi, s->y[0]);
            rpp_grow(ylo, yhi, s->y[s->ny - 1]);
            break;
        }
    }
    if (!isfinite(*xlo)) {
        *xlo = 0;
        *xhi = 1;
    }
    if (!isfinite(*ylo)) {
        *ylo = 0;
        *yhi = 1;
    }
}

int rp_axes_data_to_device(const rp_axes *ax, double x, double y, double *dx, double *dy)
{
    if (!ax->drawn)
        return -1;
    *dx = rpp_map_x(ax, x);
    *dy = rpp_map_y(ax, y);
    return 0;
}

/* The plot rectangle inside (x, y, w, h): room for the tick labels, the
 * axis labels, the title, a colour bar and an outside legend. */
static void axes_place(rp_axes *ax, double x, double y, double w, double h, int heat,
                       double legend_w)
{
    double left = 50, right = 10, top = ax->title ? 20 : 8, bottom = ax->xlabel ? 34 : 20;
    if (!ax->ylabel)
        left = 38;
    if (heat)
        right = 72;
    if (legend_w > 0 && ax->legend == RP_LEGEND_OUTSIDE)
        right += legend_w + 8;
    ax->px = x + left;
    ax->py = y + top;
    ax->pw = w - left - right;
    ax->ph = h - top - bottom;
    if (ax->pw < 10)
        ax->pw = 10;
    if (ax->ph < 10)
        ax->ph = 10;
}

/* One axis's view: fixed limits as given, else the data rounded out to nice
 * ticks, then the headroom frac of the raw data span [rlo, rhi] (applied
 * after the rounding, as matplotlib's margins): above the data, and below
 * it only where it goes negative (a quantity that starts at zero keeps its
 * zero on the frame), on every side for markers; the y axis grows upward
 * only over positive data. */
static void axis_view(int fixed, double dlo, double dhi, double rlo, double rhi, int nmax,
                      double frac, int markers, int is_x, double *v0, double *v1)
{
    if (fixed) {
        if (!(dhi > dlo)) {
            dlo -= 0.5;
            dhi += 0.5;
        }
        *v0 = dlo;
        *v1 = dhi;
        return;
    }
    /* data a hair past a tick (-0.01 on a 13 m axis) does not earn a tick */
    double t[64], step, tol = 0.005 * (dhi - dlo);
    int n = rp_nice_ticks(dlo + tol, dhi - tol, nmax, t, 64, &step);
    *v0 = n ? t[0] : dlo;
    *v1 = n ? t[n - 1] : dhi;
    if (frac > 0 && rhi > rlo) {
        double m = frac * (rhi - rlo);
        if (rlo < 0 || markers)
            *v0 = fmin(*v0, rlo - m);
        if (is_x || rhi > 0 || markers)
            *v1 = fmax(*v1, rhi + m);
    }
}

typedef struct axis_ticks {
    double t[64], step;
    int n;
} axis_ticks;

/* View limits and ticks of both axes (a map keeps its grid's extent). */
static void axes_view(rp_axes *ax, int heat, axis_ticks *xt, axis_ticks *yt)
{
    double dxlo, dxhi, dylo, dyhi;
    data_bounds(ax, &dxlo, &dxhi, &dylo, &dyhi);
    int markers = 0; /* markers get room on every side, so that none is cut */
    for (size_t i = 0; i < ax->ns && !heat; i++)
        markers |= ax->s[i].kind == S_LINE && ax->s[i].st.marker;
    double mk = markers ? 0.04 : 0, mxf = fmax(ax->xmargin, mk), myf = fmax(ax->ymargin, mk);
    double rxlo = dxlo, rxhi = dxhi, rylo = dylo, ryhi = dyhi;
    int mx = rpp_max_intervals(ax->pw, 36), my = rpp_max_intervals(ax->ph, 28);
    if (ax->xfixed) {
        dxlo = ax->xlo;
        dxhi = ax->xhi;
    }
    if (ax->yfixed) {
        dylo = ax->ylo;
        dyhi = ax->yhi;
    }
    axis_view(ax->xfixed || heat, dxlo, dxhi, rxlo, rxhi, mx, mxf, markers, 1, &ax->vx0, &ax->vx1);
    axis_view(ax->yfixed || heat, dylo, dyhi, rylo, ryhi, my, myf, markers, 0, &ax->vy0, &ax->vy1);
    if (ax->equal) {
        double sx = ax->pw / (ax->vx1 - ax->vx0), sy = ax->ph / (ax->vy1 - ax->vy0);
        if (sx > sy) { /* widen x */
            double c = 0.5 * (ax->vx0 + ax->vx1), half = 0.5 * ax->pw / sy;
            ax->vx0 = c - half;
            ax->vx1 = c + half;
        } else {
            double c = 0.5 * (ax->vy0 + ax->vy1), half = 0.5 * ax->ph / sx;
            ax->vy0 = c - half;
            ax->vy1 = c + half;
        }
    }
    xt->n = rpp_ticks_within(ax->vx0, ax->vx1, mx, xt->t, 64, &xt->step);
    yt->n = rpp_ticks_within(ax->vy0, ax->vy1, my, yt->t, 64, &yt->step);
    ax->drawn = 1;
}

/* White plot area, the map, the grid and the series, clipped to the frame. */
static void axes_plot_area(const rp_axes *ax, cairo_t *cr, const series *heat, const heat_scale *hs,
                           const axis_ticks *xt, const axis_ticks *yt)
{
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
    cairo_save(cr);
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    cairo_clip(cr);
    if (heat)
        rpp_draw_heat(ax, heat, cr, hs);
    if (ax->grid && !heat) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_set_line_width(cr, 0.6);
        for (int i = 0; i < xt->n; i++) {
            double X = rpp_map_x(ax, xt->t[i]);
            cairo_move_to(cr, X, ax->py);
            cairo_line_to(cr, X, ax->py + ax->ph);
        }
        for (int i = 0; i < yt->n; i++) {
            double Y = rpp_map_y(ax, yt->t[i]);
            cairo_move_to(cr, ax->px, Y);
            cairo_line_to(cr, ax->px + ax->pw, Y);
        }
        cairo_stroke(cr);
    }
    for (size_t i = 0; i < ax->ns; i++)
        if (ax->s[i].kind != S_HEAT)
            rpp_draw_series(ax, &ax->s[i], cr);
    cairo_restore(cr); /* clip */
}

/* Frame, ticks and their labels, axis labels and the title; x is the left
 * edge of the panel (the y label stays inside it). */
static void axes_frame(const rp_axes *ax, cairo_t *cr, double x, const axis_ticks *xt,
                       const axis_ticks *yt)
{
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    cairo_stroke(cr);
    double ylab_w = 0;
    char buf[64];
    for (int i = 0; i < xt->n; i++) {
        double X = rpp_map_x(ax, xt->t[i]);
        cairo_move_to(cr, X, ax->py + ax->ph);
        cairo_line_to(cr, X, ax->py + ax->ph + 3.5);
        cairo_stroke(cr);
        rp_tick_label(xt->t[i], xt->step, buf, sizeof buf);
        rp_text(cr, X, ax->py + ax->ph + 5, buf, TICK_FONT, RP_CENTER, RP_TOP, 0, 0);
    }
    for (int i = 0; i < yt->n; i++) {
        double Y = rpp_map_y(ax, yt->t[i]);
        cairo_move_to(cr, ax->px, Y);
        cairo_line_to(cr, ax->px - 3.5, Y);
        cairo_stroke(cr);
        rp_tick_label(yt->t[i], yt->step, buf, sizeof buf);
        double tw = rp_text(cr, ax->px - 5, Y, buf, TICK_FONT, RP_RIGHT, RP_MIDDLE, 0, 0);
        if (tw > ylab_w)
            ylab_w = tw;
    }
    if (ax->xlabel)
        rp_text(cr, ax->px + ax->pw / 2, ax->py + ax->ph + 17, ax->xlabel, LABEL_FONT, RP_CENTER,
                RP_TOP, 0, 0);
    if (ax->ylabel) {
        double lx = ax->px - 8 - ylab_w;
        if (lx < x + 2)
            lx = x + 2 + LABEL_FONT;
        rp_text(cr, lx, ax->py + ax->ph / 2, ax->ylabel, LABEL_FONT, RP_CENTER, RP_BOTTOM, 90, 0);
    }
    if (ax->title)
        rp_text(cr, ax->px + ax->pw / 2, ax->py - 6, ax->title, TITLE_FONT, RP_CENTER, RP_BOTTOM, 0,
                1);
}

void rpp_axes_draw(rp_axes *ax, cairo_t *cr, double x, double y, double w, double h)
{
    const series *heat = rpp_find_heat(ax);
    heat_scale hs;
    memset(&hs, 0, sizeof hs);
    if (heat)
        rpp_heat_scale_init(heat, &hs);
    legend_entry le[32];
    int nle = rpp_collect_legend(ax, le, 32);
    double lw = 0, lh = 0;
    if (nle > 0)
        rpp_legend_size(cr, le, nle, &lw, &lh);
    axes_place(ax, x, y, w, h, heat != NULL, nle > 0 ? lw : 0);
    axis_ticks xt, yt;
    axes_view(ax, heat != NULL, &xt, &yt);

    cairo_save(cr);
    axes_plot_area(ax, cr, heat, &hs, &xt, &yt);
    axes_frame(ax, cr, x, &xt, &yt);
    if (heat)
        rpp_draw_colorbar(heat, &hs, cr, ax->px + ax->pw + 10, ax->py, 12, ax->ph, ax->cbar_label);
    if (nle > 0 && ax->legend == RP_LEGEND_OUTSIDE) {
        rpp_legend_draw(cr, le, nle, ax->px + ax->pw + (heat ? 72 : 8), ax->py);
    } else if (nle > 0 && ax->legend != RP_LEGEND_NONE) {
        int loc = ax->legend == RP_LEGEND_BEST ? rpp_legend_best(ax, lw, lh) : ax->legend;
        double lx, ly;
        rpp_legend_corner(ax, loc, lw, lh, &lx, &ly);
        rpp_legend_draw(cr, le, nle, lx, ly);
    }
    cairo_restore(cr);
}
