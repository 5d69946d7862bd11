/* rp_axes3d.c - oblique 3-D axes: paths with their ground track, cylinders
 * and boxes, hidden parts faded. */
#include "rp_plot_priv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- oblique 3-D axes -------------------------------------------------- */

struct rp_axes3d {
    char *title, *label[3];
    int equal_xy, legend;
    series *s;
    size_t ns, cap;
    /* projection of the last drawing */
    double lo[3], hi[3], ox, oy, sc, L[3], cth, sth;
};

void rp_axes3d_title(rp_axes3d *ax, const char *t)
{
    rpp_set_str(&ax->title, t);
}
void rp_axes3d_equal_xy(rp_axes3d *ax, int on)
{
    ax->equal_xy = on;
}
void rp_axes3d_legend(rp_axes3d *ax, int loc)
{
    ax->legend = loc;
}

void rp_axes3d_labels(rp_axes3d *ax, const char *x, const char *y, const char *z)
{
    rpp_set_str(&ax->label[0], x);
    rpp_set_str(&ax->label[1], y);
    rpp_set_str(&ax->label[2], z);
}

static series *add3(rp_axes3d *ax, int kind)
{
    return rpp_series_push(&ax->s, &ax->ns, &ax->cap, kind);
}

/* An obstacle: a filled solid of colour c. */
static series *solid3(rp_axes3d *ax, int kind, rp_color c, const char *label)
{
    series *s = add3(ax, kind);
    if (!s)
        return NULL;
    s->st.color = c;
    s->st.width = 0.8;
    s->st.fill = 1;
    s->label = label ? strdup(label) : NULL;
    return s;
}

int rp_axes3d_line(rp_axes3d *ax, const double *x, const double *y, const double *z, size_t n,
                   rp_style st, const char *label)
{
    return rpp_series_line(add3(ax, S_LINE), x, y, z, n, st, label);
}

int rp_axes3d_cylinder(rp_axes3d *ax, double cx, double cy, double r, double z0, double h,
                       rp_color c, const char *label)
{
    series *s = solid3(ax, S_CYL, c, label);
    if (!s)
        return -1;
    s->e[0] = cx;
    s->e[1] = cy;
    s->e[2] = r;
    s->e[3] = z0;
    s->e[4] = h;
    return 0;
}

int rp_axes3d_box(rp_axes3d *ax, const double lo[3], const double hi[3], rp_color c,
                  const char *label)
{
    series *s = solid3(ax, S_BOX, c, label);
    if (!s)
        return -1;
    for (int k = 0; k < 3; k++) {
        s->e[k] = lo[k];
        s->e[3 + k] = hi[k];
    }
    return 0;
}

void rpp_axes3d_free(rp_axes3d *ax)
{
    if (!ax)
        return;
    rpp_series_free(ax->s, ax->ns);
    free(ax->title);
    for (int k = 0; k < 3; k++)
        free(ax->label[k]);
    free(ax);
}

/* oblique (cabinet-like) projection of a data point into device space */
static void proj(const rp_axes3d *ax, double x, double y, double z, double *X, double *Y)
{
    double n[3] = {(x - ax->lo[0]) / (ax->hi[0] - ax->lo[0]),
                   (y - ax->lo[1]) / (ax->hi[1] - ax->lo[1]),
                   (z - ax->lo[2]) / (ax->hi[2] - ax->lo[2])};
    double u = n[0] * ax->L[0] + n[1] * ax->L[1] * ax->cth;
    double v = n[2] * ax->L[2] + n[1] * ax->L[1] * ax->sth;
    *X = ax->ox + u * ax->sc;
    *Y = ax->oy - v * ax->sc;
}

static void seg3(cairo_t *cr, const rp_axes3d *ax, double x0, double y0, double z0, double x1,
                 double y1, double z1)
{
    double X, Y;
    proj(ax, x0, y0, z0, &X, &Y);
    cairo_move_to(cr, X, Y);
    proj(ax, x1, y1, z1, &X, &Y);
    cairo_line_to(cr, X, Y);
}

static void draw_cylinder(cairo_t *cr, const rp_axes3d *ax, const series *s)
{
    enum { N = 144 };
    double bx[N], by[N], tx[N], ty[N];
    double cx = s->e[0], cy = s->e[1], r = s->e[2], z0 = s->e[3], z1 = s->e[3] + s->e[4];
    int kmin = 0, kmax = 0;
    for (int k = 0; k < N; k++) {
        double t = 2 * RP_PI * k / N;
        proj(ax, cx + r * cos(t), cy + r * sin(t), z0, &bx[k], &by[k]);
        proj(ax, cx + r * cos(t), cy + r * sin(t), z1, &tx[k], &ty[k]);
        if (bx[k] < bx[kmin])
            kmin = k;
        if (bx[k] > bx[kmax])
            kmax = k;
    }
    /* front arc: the one through t = -90 deg (nearest y, lowest on screen) */
    int kfront = (3 * N) / 4;
    int forward = 1; /* walk kmin -> kmax increasing k passes kfront? */
    {
        int k = kmin, passes = 0;
        while (k != kmax) {
            if (k == kfront)
                passes = 1;
            k = (k + 1) % N;
        }
        forward = passes;
    }
    rp_color fillc = s->st.color;
    fillc.a = 0.35;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    /* side silhouette */
    cairo_new_path(cr);
    int k = kmin;
    cairo_move_to(cr, bx[k], by[k]);
    while (k != kmax) {
        k = forward ? (k + 1) % N : (k + N - 1) % N;
        cairo_line_to(cr, bx[k], by[k]);
    }
    cairo_line_to(cr, tx[kmax], ty[kmax]);
    k = kmax;
    while (k != kmin) {
        k = forward ? (k + 1) % N : (k + N - 1) % N;
        cairo_line_to(cr, tx[k], ty[k]);
    }
    cairo_close_path(cr);
    rpp_set_color(cr, fillc);
    cairo_fill(cr);
    /* top face */
    cairo_move_to(cr, tx[0], ty[0]);
    for (k = 1; k < N; k++)
        cairo_line_to(cr, tx[k], ty[k]);
    cairo_close_path(cr);
    fillc.a = 0.2;
    rpp_set_color(cr, fillc);
    cairo_fill_preserve(cr);
    rp_color edge = s->st.color;
    rpp_set_color(cr, edge);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    /* visible bottom arc and silhouettes */
    k = kmin;
    cairo_move_to(cr, bx[k], by[k]);
    while (k != kmax) {
        k = forward ? (k + 1) % N : (k + N - 1) % N;
        cairo_line_to(cr, bx[k], by[k]);
    }
    cairo_move_to(cr, bx[kmin], by[kmin]);
    cairo_line_to(cr, tx[kmin], ty[kmin]);
    cairo_move_to(cr, bx[kmax], by[kmax]);
    cairo_line_to(cr, tx[kmax], ty[kmax]);
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void draw_box3(cairo_t *cr, const rp_axes3d *ax, const series *s)
{
    const double *a = s->e, *b = s->e + 3;
    double c[8][3];
    for (int k = 0; k < 8; k++) {
        c[k][0] = (k & 1) ? b[0] : a[0];
        c[k][1] = (k & 2) ? b[1] : a[1];
        c[k][2] = (k & 4) ? b[2] : a[2];
    }
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    cairo_save(cr);
    rp_color fc = s->st.color;
    fc.a = 0.15;
    for (int f = 0; f < 6; f++) {
        for (int v = 0; v < 4; v++) {
            double X, Y;
            const double *p = c[faces[f][v]];
            proj(ax, p[0], p[1], p[2], &X, &Y);
            if (v)
                cairo_line_to(cr, X, Y);
            else
                cairo_move_to(cr, X, Y);
        }
        cairo_close_path(cr);
        rpp_set_color(cr, fc);
        cairo_fill_preserve(cr);
        rpp_set_color(cr, s->st.color);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

/* Is data point (px, py, pz) hidden behind (or inside) a cylinder of the
 * axes?  The oblique projection keeps u, v fixed along the view direction
 * d = (-L1 cos / L0, 1, -L1 sin / L2) in normalised units (toward +y is away
 * from the viewer); the point is hidden when the ray back toward the viewer,
 * P - t d with t > 0, passes through a cylinder. */
static int hidden3d(const rp_axes3d *ax, double px, double py, double pz)
{
    double dx = -ax->L[1] * ax->cth / ax->L[0] * (ax->hi[0] - ax->lo[0]);
    double dy = ax->hi[1] - ax->lo[1];
    double dz = -ax->L[1] * ax->sth / ax->L[2] * (ax->hi[2] - ax->lo[2]);
    for (size_t i = 0; i < ax->ns; i++) {
        const series *s = &ax->s[i];
        if (s->kind != S_CYL)
            continue;
        double cx = s->e[0], cy = s->e[1], r = s->e[2], z0 = s->e[3], z1 = s->e[3] + s->e[4];
        /* |(P - t d - c)_xy|^2 = r^2 */
        double ox = px - cx, oy = py - cy;
        double A = dx * dx + dy * dy, B = -2 * (ox * dx + oy * dy), C = ox * ox + oy * oy - r * r;
        double disc = B * B - 4 * A * C;
        if (A <= 0 || disc < 0)
            continue;
        double sq = sqrt(disc), t1 = (-B - sq) / (2 * A), t2 = (-B + sq) / (2 * A);
        if (t1 < 0)
            t1 = 0;
        if (t2 <= t1)
            continue;
        /* z along the ray within [z0, z1] */
        double za = pz - t1 * dz, zb = pz - t2 * dz;
        double zlo = fmin(za, zb), zhi = fmax(za, zb);
        if (zhi >= z0 && zlo <= z1)
            return 1;
    }
    return 0;
}

/* The data box: every series, a flat axis given 5 % of the largest span,
 * x and y widened to one span when equal_xy. */
static void axes3d_bounds(const rp_axes3d *ax, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = INFINITY;
        hi[k] = -INFINITY;
    }
    for (size_t i = 0; i < ax->ns; i++) {
        const series *s = &ax->s[i];
        if (s->kind == S_LINE) {
            for (size_t k = 0; k < s->n; k++) {
                rpp_grow(&lo[0], &hi[0], s->x[k]);
                rpp_grow(&lo[1], &hi[1], s->y[k]);
                rpp_grow(&lo[2], &hi[2], s->z[k]);
            }
        } else if (s->kind == S_CYL) {
            rpp_grow(&lo[0], &hi[0], s->e[0] - s->e[2]);
            rpp_grow(&lo[0], &hi[0], s->e[0] + s->e[2]);
            rpp_grow(&lo[1], &hi[1], s->e[1] - s->e[2]);
            rpp_grow(&lo[1], &hi[1], s->e[1] + s->e[2]);
            rpp_grow(&lo[2], &hi[2], s->e[3]);
            rpp_grow(&lo[2], &hi[2], s->e[3] + s->e[4]);
        } else {
            for (int k = 0; k < 3; k++) {
                rpp_grow(&lo[k], &hi[k], s->e[k]);
                rpp_grow(&lo[k], &hi[k], s->e[3 + k]);
            }
        }
    }
    for (int k = 0; k < 3; k++) {
        if (!isfinite(lo[k])) {
            lo[k] = 0;
            hi[k] = 1;
        }
        /* a flat axis (no cross range) still gets a sensible span */
        double minspan = 0.05 * fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
        if (hi[k] - lo[k] < minspan) {
            double c = 0.5 * (lo[k] + hi[k]);
            lo[k] = c - minspan;
            hi[k] = c + minspan;
        }
    }
    if (ax->equal_xy) {
        double span = fmax(hi[0] - lo[0], hi[1] - lo[1]);
        for (int k = 0; k < 2; k++) {
            double c = 0.5 * (lo[k] + hi[k]);
            lo[k] = c - span / 2;
            hi[k] = c + span / 2;
        }
    }
}

typedef struct ticks3 {
    double t[3][64], step[3];
    int n[3];
} ticks3;

/* Nice ticks on the three axes, the box rounded out to them (x and y to a
 * common nice span when equal_xy). */
static void axes3d_ticks(const rp_axes3d *ax, double lo[3], double hi[3], ticks3 *tk)
{
    for (int k = 0; k < 3; k++) {
        double tol = 0.005 * (hi[k] - lo[k]);
        tk->n[k] =
            rp_nice_ticks(lo[k] + tol, hi[k] - tol, k == 1 ? 4 : 6, tk->t[k], 64, &tk->step[k]);
        if (tk->n[k] >= 2 && !(ax->equal_xy && k < 2)) {
            lo[k] = tk->t[k][0];
            hi[k] = tk->t[k][tk->n[k] - 1];
        }
    }
    if (ax->equal_xy) {
        double s0 =
            fmax(tk->t[0][tk->n[0] - 1] - tk->t[0][0], tk->t[1][tk->n[1] - 1] - tk->t[1][0]);
        for (int k = 0; k < 2; k++) {
            double c = 0.5 * (tk->t[k][0] + tk->t[k][tk->n[k] - 1]);
            lo[k] = c - s0 / 2;
            hi[k] = c + s0 / 2;
            tk->n[k] = rpp_ticks_within(lo[k], hi[k], 6, tk->t[k], 64, &tk->step[k]);
        }
    }
}

/* The oblique projection that fits the box into (x, y, w, h) below mtop. */
static void axes3d_fit(rp_axes3d *ax, const double lo[3], const double hi[3], double x, double y,
                       double w, double h, double mtop)
{
    memcpy(ax->lo, lo, sizeof ax->lo);
    memcpy(ax->hi, hi, sizeof ax->hi);
    ax->cth = cos(35 * RP_PI / 180);
    ax->sth = sin(35 * RP_PI / 180);
    ax->L[0] = 1.0;
    ax->L[1] = ax->equal_xy ? 0.6 : 0.45;
    double mleft = 58, mright = 58, mbottom = 40;
    double aw = w - mleft - mright, ah = h - mtop - mbottom;
    ax->sc = aw / (ax->L[0] + ax->L[1] * ax->cth);
    ax->L[2] = ah / ax->sc - ax->L[1] * ax->sth;
    if (ax->L[2] < 0.35) {
        ax->L[2] = 0.35;
        ax->sc = ah / (ax->L[2] + ax->L[1] * ax->sth);
    } else if (ax->L[2] > 1.1) {
        ax->L[2] = 1.1;
        ax->sc = fmin(ax->sc, ah / (ax->L[2] + ax->L[1] * ax->sth));
    }
    double usedw = ax->sc * (ax->L[0] + ax->L[1] * ax->cth);
    ax->ox = x + mleft + 0.5 * (aw - usedw);
    ax->oy = y + mtop + ah;
}

/* Panes: floor (z = lo), back (y = hi), left (x = lo), with their grid. */
static void axes3d_panes(cairo_t *cr, const rp_axes3d *ax, const ticks3 *tk)
{
    const double *lo = ax->lo, *hi = ax->hi;
    double X, Y;
    double pane[3][4][3] = {{{lo[0], lo[1], lo[2]},
                             {hi[0], lo[1], lo[2]},
                             {hi[0], hi[1], lo[2]},
                             {lo[0], hi[1], lo[2]}},
                            {{lo[0], hi[1], lo[2]},
                             {hi[0], hi[1], lo[2]},
                             {hi[0], hi[1], hi[2]},
                             {lo[0], hi[1], hi[2]}},
                            {{lo[0], lo[1], lo[2]},
                             {lo[0], hi[1], lo[2]},
                             {lo[0], hi[1], hi[2]},
                             {lo[0], lo[1], hi[2]}}};
    for (int p = 0; p < 3; p++) {
        for (int v = 0; v < 4; v++) {
            proj(ax, pane[p][v][0], pane[p][v][1], pane[p][v][2], &X, &Y);
            if (v)
                cairo_line_to(cr, X, Y);
            else
                cairo_move_to(cr, X, Y);
        }
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, 0.95, 0.95, 0.96);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
        cairo_set_line_width(cr, 0.6);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.84, 0.84, 0.84);
    cairo_set_line_width(cr, 0.5);
    for (int i = 0; i < tk->n[0]; i++) {
        seg3(cr, ax, tk->t[0][i], lo[1], lo[2], tk->t[0][i], hi[1], lo[2]);
        seg3(cr, ax, tk->t[0][i], hi[1], lo[2], tk->t[0][i], hi[1], hi[2]);
    }
    for (int i = 0; i < tk->n[1]; i++) {
        seg3(cr, ax, lo[0], tk->t[1][i], lo[2], hi[0], tk->t[1][i], lo[2]);
        seg3(cr, ax, lo[0], tk->t[1][i], lo[2], lo[0], tk->t[1][i], hi[2]);
    }
    for (int i = 0; i < tk->n[2]; i++) {
        seg3(cr, ax, lo[0], hi[1], tk->t[2][i], hi[0], hi[1], tk->t[2][i]);
        seg3(cr, ax, lo[0], lo[1], tk->t[2][i], lo[0], hi[1], tk->t[2][i]);
    }
    cairo_stroke(cr);
}

/* Ticks of axis k along its edge: a tick mark of (dx, dy) points at each,
 * the label beyond it; returns the widest label. */
static double axis3_ticks(cairo_t *cr, const rp_axes3d *ax, const ticks3 *tk, int k,
                          const double at[3], double dx, double dy, int ha, int va)
{
    double maxw = 0, X, Y, p[3] = {at[0], at[1], at[2]};
    char buf[64];
    for (int i = 0; i < tk->n[k]; i++) {
        p[k] = tk->t[k][i];
        proj(ax, p[0], p[1], p[2], &X, &Y);
        cairo_move_to(cr, X, Y);
        cairo_line_to(cr, X + dx, Y + dy);
        cairo_stroke(cr);
        rp_tick_label(tk->t[k][i], tk->step[k], buf, sizeof buf);
        double tw = rp_text(cr, X + dx / 3.5 * 5, Y + dy / 3.5 * 5, buf, TICK_FONT, ha, va, 0, 0);
        maxw = fmax(maxw, tw);
    }
    return maxw;
}

/* Axis edges, ticks, axis labels and the title. */
static void axes3d_axes(cairo_t *cr, const rp_axes3d *ax, const ticks3 *tk, double x, double y,
                        double w)
{
    const double *lo = ax->lo, *hi = ax->hi;
    double X, Y;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    seg3(cr, ax, lo[0], lo[1], lo[2], hi[0], lo[1], lo[2]);
    seg3(cr, ax, hi[0], lo[1], lo[2], hi[0], hi[1], lo[2]);
    seg3(cr, ax, lo[0], lo[1], lo[2], lo[0], lo[1], hi[2]);
    cairo_stroke(cr);
    double ax0[3] = {lo[0], lo[1], lo[2]}, ax1[3] = {hi[0], lo[1], lo[2]};
    axis3_ticks(cr, ax, tk, 0, ax0, 0, 3.5, RP_CENTER, RP_TOP);
    double ymaxw = axis3_ticks(cr, ax, tk, 1, ax1, 3.5, 0, RP_LEFT, RP_MIDDLE);
    double zmaxw = axis3_ticks(cr, ax, tk, 2, ax0, -3.5, 0, RP_RIGHT, RP_MIDDLE);
    if (ax->label[0]) {
        proj(ax, 0.5 * (lo[0] + hi[0]), lo[1], lo[2], &X, &Y);
        rp_text(cr, X, Y + 18, ax->label[0], LABEL_FONT, RP_CENTER, RP_TOP, 0, 0);
    }
    if (ax->label[1]) {
        proj(ax, hi[0], 0.5 * (lo[1] + hi[1]), lo[2], &X, &Y);
        rp_text(cr, X + 10 + ymaxw, Y + 6, ax->label[1], LABEL_FONT, RP_LEFT, RP_TOP, 35, 0);
    }
    if (ax->label[2]) {
        proj(ax, lo[0], lo[1], 0.5 * (lo[2] + hi[2]), &X, &Y);
        rp_text(cr, X - 8 - zmaxw, Y, ax->label[2], LABEL_FONT, RP_CENTER, RP_BOTTOM, 90, 0);
    }
    if (ax->title)
        rp_text(cr, x + w / 2, y + 14, ax->title, TITLE_FONT, RP_CENTER, RP_BASELINE, 0, 1);
}

static void map_floor(const void *ctx, double x, double y, double *X, double *Y)
{
    const rp_axes3d *ax = ctx;
    proj(ax, x, y, ax->lo[2], X, Y);
}

/* A path: its ground track in grey, then the parts in view in the line's
 * colour and the parts behind an obstacle faded. */
static void draw_path3(cairo_t *cr, const rp_axes3d *ax, const series *s)
{
    double X, Y;
    cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.6);
    cairo_set_line_width(cr, 0.6);
    cairo_set_dash(cr, NULL, 0, 0);
    rpp_polyline(cr, s->x, s->y, s->n, map_floor, ax);
    cairo_stroke(cr);
    rpp_apply_line(cr, &s->st);
    int pen;
    for (int pass = 0; pass < 2; pass++) {
        rp_color col = s->st.color;
        if (pass == 1)
            col.a *= 0.3;
        rpp_set_color(cr, col);
        pen = 0;
        int prev_h = -1;
        for (size_t k = 0; k < s->n; k++) {
            if (!isfinite(s->x[k]) || !isfinite(s->y[k]) || !isfinite(s->z[k])) {
                pen = 0;
                continue;
            }
            int hid = hidden3d(ax, s->x[k], s->y[k], s->z[k]);
            proj(ax, s->x[k], s->y[k], s->z[k], &X, &Y);
            if (hid != pass) { /* end the run here (drawn up to this point) */
                if (pen && prev_h == pass)
                    cairo_line_to(cr, X, Y);
                pen = 0;
                prev_h = hid;
                continue;
            }
            if (!pen && k > 0 && prev_h == !pass && isfinite(s->x[k - 1])) {
                double X0, Y0; /* start from the previous point: no gap */
                proj(ax, s->x[k - 1], s->y[k - 1], s->z[k - 1], &X0, &Y0);
                cairo_move_to(cr, X0, Y0);
                pen = 1;
            }
            if (pen)
                cairo_line_to(cr, X, Y);
            else
                cairo_move_to(cr, X, Y);
            pen = 1;
            prev_h = hid;
        }
        cairo_stroke(cr);
    }
}

void rpp_axes3d_draw(rp_axes3d *ax, cairo_t *cr, double x, double y, double w, double h)
{
    double lo[3], hi[3];
    ticks3 tk;
    axes3d_bounds(ax, lo, hi);
    axes3d_ticks(ax, lo, hi, &tk);
    double mtop = ax->title ? 22 : 8;
    axes3d_fit(ax, lo, hi, x, y, w, h, mtop);

    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    axes3d_panes(cr, ax, &tk);
    axes3d_axes(cr, ax, &tk, x, y, w);
    /* obstacles, then paths (with their ground track) */
    for (size_t i = 0; i < ax->ns; i++) {
        if (ax->s[i].kind == S_CYL)
            draw_cylinder(cr, ax, &ax->s[i]);
        else if (ax->s[i].kind == S_BOX)
            draw_box3(cr, ax, &ax->s[i]);
    }
    for (size_t i = 0; i < ax->ns; i++)
        if (ax->s[i].kind == S_LINE && ax->s[i].n > 0)
            draw_path3(cr, ax, &ax->s[i]);
    legend_entry le[32];
    int nle = 0;
    for (size_t i = 0; i < ax->ns && nle < 32; i++) {
        if (!ax->s[i].label || !*ax->s[i].label)
            continue;
        le[nle].st = &ax->s[i].st;
        le[nle].label = ax->s[i].label;
        le[nle].patch = ax->s[i].kind != S_LINE;
        nle++;
    }
    if (nle && ax->legend != RP_LEGEND_NONE) {
        double lw, lh;
        rpp_legend_size(cr, le, nle, &lw, &lh);
        rpp_legend_draw(cr, le, nle, x + w - lw - 4, y + mtop);
    }
    cairo_restore(cr);
}

rp_axes3d *rpp_axes3d_new(void)
{
    return calloc(1, sizeof(rp_axes3d));
}
