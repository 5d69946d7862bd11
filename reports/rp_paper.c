/* rp_paper.c - `rotochute report paper`: every figure of docs/data.md
 * section C from the sweep results, plus the validation table. */
#include "rp_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXU 256

typedef struct filter {
    const char *key;
    double value; /* NaN: no filter */
} filter;

static int near(double a, double b)
{
    return fabs(a - b) <= 1e-6 * (1.0 + fabs(b));
}

static int row_passes(const rc_csv *t, size_t r, const filter *f, size_t nf)
{
    if (!rc_csv_row_ok(t, r))
        return 0;
    for (size_t k = 0; k < nf; k++) {
        int c = rc_csv_col(t, f[k].key);
        if (c < 0 || isnan(f[k].value))
            continue;
        if (!near(rc_csv_num(t, r, c), f[k].value))
            return 0;
    }
    return 1;
}

/* distinct values of key over rows passing the filters */
static size_t uniq(const rc_csv *t, const char *key, const filter *f, size_t nf, double *out)
{
    int c = rc_csv_col(t, key);
    size_t n = 0;
    if (c < 0)
        return 0;
    for (size_t r = 0; r < t->nrows; r++) {
        if (!row_passes(t, r, f, nf))
            continue;
        double v = rc_csv_num(t, r, c);
        if (isnan(v))
            continue;
        size_t k = 0;
        while (k < n && !near(out[k], v))
            k++;
        if (k == n && n < MAXU)
            out[n++] = v;
    }
    for (size_t i = 1; i < n; i++) /* insertion sort */
        for (size_t j = i; j > 0 && out[j - 1] > out[j]; j--) {
            double tmp = out[j];
            out[j] = out[j - 1];
            out[j - 1] = tmp;
        }
    return n;
}

/* The study value closest to `want` (NaN when the key is not swept). */
static double pick(const rc_csv *t, const char *key, double want)
{
    double u[MAXU];
    size_t n = uniq(t, key, NULL, 0, u);
    if (n == 0)
        return NAN;
    double best = u[0];
    for (size_t k = 1; k < n; k++)
        if (fabs(u[k] - want) < fabs(best - want))
            best = u[k];
    return best;
}

static const char *row_class(const rc_csv *t, size_t r);

/* z(x, y) on the grid of distinct x and y; cells without a row, or whose
 * case did not lift off, are NaN (hatched on the maps). */
typedef struct grid {
    double x[MAXU], y[MAXU];
    size_t nx, ny;
    double *z;
    unsigned char *have; /* a case at the node (the design points) */
} grid;

static int make_grid(const rc_csv *t, const char *xk, const char *yk, const char *zk,
                     const filter *f, size_t nf, grid *g)
{
    memset(g, 0, sizeof *g);
    g->nx = uniq(t, xk, f, nf, g->x);
    g->ny = uniq(t, yk, f, nf, g->y);
    int cx = rc_csv_col(t, xk), cy = rc_csv_col(t, yk), cz = rc_csv_col(t, zk);
    if (g->nx == 0 || g->ny == 0 || cz < 0)
        return -1;
    g->z = malloc(g->nx * g->ny * sizeof *g->z);
    g->have = calloc(g->nx * g->ny, 1);
    if (!g->z || !g->have)
        return -1;
    for (size_t k = 0; k < g->nx * g->ny; k++)
        g->z[k] = NAN;
    for (size_t r = 0; r < t->nrows; r++) {
        if (!row_passes(t, r, f, nf))
            continue;
        double xv = rc_csv_num(t, r, cx), yv = rc_csv_num(t, r, cy);
        size_t i = 0, j = 0;
        while (i < g->nx && !near(g->x[i], xv))
            i++;
        while (j < g->ny && !near(g->y[j], yv))
            j++;
        if (i < g->nx && j < g->ny) {
            g->z[j * g->nx + i] =
                strcmp(row_class(t, r), "no_liftoff") ? rc_csv_num(t, r, cz) : NAN;
            g->have[j * g->nx + i] = 1;
        }
    }
    return 0;
}

typedef struct heat_opt {
    double zlo, zhi; /* zlo >= zhi: from the data */
    int log;         /* log colour scale */
    int mark_max;    /* mark the largest value (the optimum) */
} heat_opt;

static void heat_panel_opt(rp_fig *fig, int idx, const rc_csv *t, const char *xk, const char *xl,
                           const char *yk, const char *yl, const char *zk, const char *zl,
                           const char *title, const filter *f, size_t nf, int cmap, heat_opt o)
{
    rp_axes *ax = rp_fig_axes(fig, idx);
    rp_axes_title(ax, title);
    rp_axes_xlabel(ax, xl);
    rp_axes_ylabel(ax, yl);
    grid g;
    if (make_grid(t, xk, yk, zk, f, nf, &g) < 0 || g.nx < 2 || g.ny < 2) {
        rp_axes_text(ax, 0.5, 0.5, "not enough cases for a map", 9, RP_CENTER, RP_MIDDLE);
        rp_axes_xlim(ax, 0, 1);
        rp_axes_ylim(ax, 0, 1);
    } else {
        rp_axes_heatmap(ax, g.x, g.nx, g.y, g.ny, g.z, cmap, 8, o.zlo, o.zhi, zl);
        rp_axes_heatmap_points(ax, g.have);
        if (o.log)
            rp_axes_heatmap_log(ax, 1);
        if (o.mark_max) {
            size_t best = (size_t)-1;
            for (size_t k = 0; k < g.nx * g.ny; k++)
                if (isfinite(g.z[k]) && (best == (size_t)-1 || g.z[k] > g.z[best]))
                    best = k;
            if (best != (size_t)-1) {
                double bx = g.x[best % g.nx], by = g.y[best / g.nx];
                /* inside the frame: a node on the edge is marked just inside it */
                double ix = fmin(fmax(bx, g.x[0] + 0.03 * (g.x[g.nx - 1] - g.x[0])),
                                 g.x[g.nx - 1] - 0.03 * (g.x[g.nx - 1] - g.x[0]));
                double iy = fmin(fmax(by, g.y[0] + 0.03 * (g.y[g.ny - 1] - g.y[0])),
                                 g.y[g.ny - 1] - 0.03 * (g.y[g.ny - 1] - g.y[0]));
                rp_axes_scatter(ax, &ix, &iy, 1, RP_MARK_DIAMOND, rp_rgb(1, 1, 1), 8, NULL);
                rp_axes_scatter(ax, &ix, &iy, 1, RP_MARK_CROSS, rp_rgb(0, 0, 0), 5, NULL);
            }
        }
    }
    free(g.z);
    free(g.have);
}

static void heat_panel(rp_fig *fig, int idx, const rc_csv *t, const char *xk, const char *xl,
                       const char *yk, const char *yl, const char *zk, const char *zl,
                       const char *title, const filter *f, size_t nf, int cmap)
{
    heat_opt o = {0, 0, 0, 0};
    heat_panel_opt(fig, idx, t, xk, xl, yk, yl, zk, zl, title, f, nf, cmap, o);
}

/* y(x) along one swept key, one line per value of a grouping key */
static void line_family(rp_axes *ax, const rc_csv *t, const char *xk, const char *yk,
                        const char *gk, const char *gfmt, const filter *f, size_t nf)
{
    double gv[MAXU];
    size_t ng = gk ? uniq(t, gk, f, nf, gv) : 0;
    if (ng == 0) {
        gv[0] = NAN;
        ng = 1;
    }
    int cx = rc_csv_col(t, xk), cy = rc_csv_col(t, yk);
    for (size_t g = 0; g < ng; g++) {
        filter ff[8];
        size_t n = 0;
        for (; n < nf && n < 7; n++)
            ff[n] = f[n];
        if (gk && !isnan(gv[g]))
            ff[n++] = (filter){gk, gv[g]};
        double xs[MAXU];
        size_t nx = uniq(t, xk, ff, n, xs);
        double ys[MAXU];
        for (size_t i = 0; i < nx; i++) {
            ys[i] = NAN;
            for (size_t r = 0; r < t->nrows; r++)
                if (row_passes(t, r, ff, n) && near(rc_csv_num(t, r, cx), xs[i])) {
                    ys[i] = rc_csv_num(t, r, cy);
                    break;
                }
        }
        char label[96] = "";
        if (gk && !isnan(gv[g]))
            snprintf(label, sizeof label, "%g%s", gv[g], gfmt);
        rp_style st = rp_line_style((int)g, RP_SOLID);
        st.marker = RP_MARK_CIRCLE + (int)(g % 5);
        st.marker_size = 4;
        rp_axes_line(ax, xs, ys, nx, st, label[0] ? label : NULL);
    }
}

static int load_study(rc_csv *t, const char *path, const char *const *need, size_t nneed,
                      rp_error *err)
{
    if (rc_csv_load(t, path, 0, err->msg, sizeof err->msg) < 0)
        return -1;
    if (rc_csv_require(t, (const char *const[]){"status"}, 1, err->msg, sizeof err->msg) < 0 ||
        rc_csv_require_numeric(t, need, nneed, err->msg, sizeof err->msg) < 0) {
        rc_csv_free(t);
        return -1;
    }
    size_t ok = 0;
    for (size_t r = 0; r < t->nrows; r++)
        ok += (size_t)rc_csv_row_ok(t, r);
    if (ok == 0) {
        rp_error_set(err, "%s: no case with status ok (%zu rows)", path, t->nrows);
        rc_csv_free(t);
        return -1;
    }
    return 0;
}

static void count_note(rp_ctx *c, const rc_csv *t)
{
    size_t bad = 0;
    for (size_t r = 0; r < t->nrows; r++)
        bad += (size_t)!rc_csv_row_ok(t, r);
    char buf[512];
    snprintf(buf, sizeof buf, "%zu cases swept, %zu failed (skipped in the figures).", t->nrows,
             bad);
    cairo_set_source_rgb(rp_doc_cr(c->doc), 0.2, 0.2, 0.2);
    rp_doc_paragraph(c->doc, buf, 8.5);
}

/* What a case did: the sweep's class column (no_liftoff, skid, hop,
 * tumble) when present, else from its numbers: no lift-off below 1 cm, a
 * skid when it travels more than ten times as far as it climbs and stays
 * below 0.5 m. */
static const char *row_class(const rc_csv *t, size_t r)
{
    int cc = rc_csv_col(t, "class");
    if (cc >= 0 && *rc_csv_str(t, r, cc))
        return rc_csv_str(t, r, cc);
    double alt = rc_csv_num(t, r, rc_csv_col(t, "max_altitude_m"));
    double dist = rc_csv_num(t, r, rc_csv_col(t, "distance_m"));
    if (isnan(alt))
        return "hop";
    if (alt < 0.01)
        return "no_liftoff";
    if (!isnan(dist) && alt < 0.5 && dist > 10 * alt)
        return "skid";
    return "hop";
}

/* A swept key's value as a reader says it: "2000 r/min", "IM 6 cm". */
static const char *key_value(const char *key, double v, char *buf, size_t cap)
{
    static const struct {
        const char *key, *before, *after;
    } words[] = {{"rotor.speed_rpm", "", " r/min"},   {"vehicle.im_offset_cm", "IM at ", " cm"},
                 {"vehicle.im_mass_g", "", " g IM"},  {"vehicle.battery_mAh", "", " mAh"},
                 {"rotor.pulse_s", "", " s pulse"},   {"vehicle.mass_scale", "mass x", ""},
                 {"wind.speed_mps", "wind ", " m/s"}, {"wind.azimuth_deg", "wind toward ", " deg"}};
    for (size_t k = 0; k < sizeof words / sizeof words[0]; k++)
        if (!strcmp(key, words[k].key)) {
            snprintf(buf, cap, "%s%g%s", words[k].before, v, words[k].after);
            return buf;
        }
    snprintf(buf, cap, "%s = %g", key, v);
    return buf;
}

/* Flag the cases that skid or tumble instead of hopping (one line, with
 * the worst example). */
static void flag_classes(rp_ctx *c, const char *area, const rc_csv *t, const char *const *keys,
                         size_t nkeys)
{
    static const char *const bad[] = {"skid", "tumble"};
    for (int b = 0; b < 2; b++) {
        size_t n = 0, ex = 0;
        double worst = -1;
        int cd = rc_csv_col(t, "distance_m"), ca = rc_csv_col(t, "max_altitude_m");
        for (size_t r = 0; r < t->nrows; r++) {
            if (!rc_csv_row_ok(t, r) || strcmp(row_class(t, r), bad[b]))
                continue;
            n++;
            double d = rc_csv_num(t, r, cd);
            if (!isnan(d) && d > worst) {
                worst = d;
                ex = r;
            }
        }
        if (!n)
            continue;
        char where[256] = "", what[64];
        size_t used = 0;
        for (size_t k = 0; k < nkeys && used + 40 < sizeof where; k++) {
            int col = rc_csv_col(t, keys[k]);
            if (col >= 0)
                used +=
                    (size_t)snprintf(where + used, sizeof where - used, "%s%s", used ? ", " : "",
                                     key_value(keys[k], rc_csv_num(t, ex, col), what, sizeof what));
        }
        rpi_flag(c, area, RP_FIND_FLAG,
                 "%zu case%s %s instead of hopping, e.g. %s: %.2g m altitude, %.3g m distance.", n,
                 n > 1 ? "s" : "", b == 0 ? "skid along the ground" : "tumble", where,
                 rc_csv_num(t, ex, ca), rc_csv_num(t, ex, cd));
    }
}

/* An optimum on the edge of the swept range of a key. */
static int on_edge(const rc_csv *t, const char *key, double v, double *lo, double *hi)
{
    double u[MAXU];
    size_t n = uniq(t, key, NULL, 0, u);
    if (n < 3)
        return 0;
    *lo = u[0];
    *hi = u[n - 1];
    return near(v, u[0]) || near(v, u[n - 1]);
}

#define K_RPM "rotor.speed_rpm"
#define K_OFF "vehicle.im_offset_cm"
#define K_IMM "vehicle.im_mass_g"
#define K_BAT "vehicle.battery_mAh"
#define K_WS "wind.speed_mps"
#define K_WAZ "wind.azimuth_deg"
#define K_PULSE "rotor.pulse_s"
#define K_MS "vehicle.mass_scale"
#define L_RPM "rotor speed (r/min)"
#define L_OFF "IM offset (cm)"

/* ---- C2: battery / IM ----------------------------------------------------- */
static void c2_maps(rp_ctx *c, const rc_csv *t, double bat, double imm)
{
    filter f[2] = {{K_BAT, bat}, {K_IMM, imm}};
    char title[200], cap[480];
    snprintf(title, sizeof title, "Single hop: %g mAh, %g g IM", bat, imm);
    rpi_subsection(c, title);
    rp_fig *fig = rp_fig_new(2, 2);
    heat_panel(fig, 0, t, K_OFF, L_OFF, K_RPM, L_RPM, "distance_m", "single-hop range (m)",
               "single-hop range", f, 2, RP_CMAP_VIRIDIS);
    heat_panel(fig, 1, t, K_OFF, L_OFF, K_RPM, L_RPM, "launch_pitch_deg", "launch pitch (deg)",
               "launch pitch angle", f, 2, RP_CMAP_COOLWARM);
    heat_panel(fig, 2, t, K_OFF, L_OFF, K_RPM, L_RPM, "max_altitude_m", "max altitude (m)",
               "max altitude", f, 2, RP_CMAP_VIRIDIS);
    heat_panel_opt(fig, 3, t, K_OFF, L_OFF, K_RPM, L_RPM, "total_range_m", "total range (m)",
                   "total range", f, 2, RP_CMAP_MAGMA, (heat_opt){0, 0, 0, 1});
    snprintf(cap, sizeof cap,
             "C2: single-hop range, launch pitch, max altitude and total range vs IM offset and "
             "rotor speed (%g mAh battery, %g g IM, 1 s pulse). Filled contours, bilinear between "
             "the swept cases (the dots: the design points); hatched: no lift-off (or no case); "
             "the cross marks the best total range.",
             bat, imm);
    rpi_emit(c, fig, "c2_maps", 0, cap);
}

/* The best total range per IM mass at the battery bat, over offsets and
 * speeds (NaN where no case is ok). */
typedef struct c2_best {
    double ms[MAXU], rpm[MAXU], tr[MAXU], off[MAXU];
    size_t nm;
} c2_best;

static void c2_optimum(const rc_csv *t, double bat, c2_best *b)
{
    filter fb[1] = {{K_BAT, bat}};
    b->nm = uniq(t, K_IMM, fb, 1, b->ms);
    int cr = rc_csv_col(t, K_RPM), ctr = rc_csv_col(t, "total_range_m"), co = rc_csv_col(t, K_OFF);
    for (size_t k = 0; k < b->nm; k++) {
        b->rpm[k] = b->tr[k] = b->off[k] = NAN;
        filter fm[2] = {{K_BAT, bat}, {K_IMM, b->ms[k]}};
        for (size_t r = 0; r < t->nrows; r++) {
            if (!row_passes(t, r, fm, 2))
                continue;
            double tr = rc_csv_num(t, r, ctr);
            if (isnan(b->tr[k]) || tr > b->tr[k]) {
                b->tr[k] = tr;
                b->rpm[k] = rc_csv_num(t, r, cr);
                b->off[k] = rc_csv_num(t, r, co);
            }
        }
    }
}

/* The optimum on the edge of the swept speeds or offsets: a flag, with the
 * IM mass of the best total range among those on the edge as the example. */
static void c2_flags(rp_ctx *c, const rc_csv *t, const c2_best *b)
{
    size_t nedge = 0, kedge = 0, kbest = 0;
    double lo = NAN, hi = NAN, olo = NAN, ohi = NAN;
    for (size_t k = 0; k < b->nm; k++) {
        if (!isfinite(b->tr[k]))
            continue;
        if (!isfinite(b->tr[kbest]) || b->tr[k] > b->tr[kbest])
            kbest = k;
        if (on_edge(t, K_RPM, b->rpm[k], &lo, &hi) | on_edge(t, K_OFF, b->off[k], &olo, &ohi)) {
            if (!nedge || b->tr[k] > b->tr[kedge])
                kedge = k;
            nedge++;
        }
    }
    if (nedge)
        rpi_flag(c, "C2 battery / IM", RP_FIND_FLAG,
                 "the best total range lies on the edge of the swept range for %zu of %zu IM "
                 "masses (e.g. %g g IM: %.4g m at %g r/min, %g cm; swept %g-%g r/min, %g-%g cm): "
                 "the true optimum may lie outside.",
                 nedge, b->nm, b->ms[kedge], b->tr[kedge], b->rpm[kedge], b->off[kedge], lo, hi,
                 olo, ohi);
    else if (b->nm)
        rpi_flag(c, "C2 battery / IM", RP_FIND_OK,
                 "best total range %.4g m (%g g IM, %g r/min, %g cm), inside the swept ranges.",
                 b->tr[kbest], b->ms[kbest], b->rpm[kbest], b->off[kbest]);
    static const char *const keys[] = {K_RPM, K_OFF, K_IMM, K_BAT};
    flag_classes(c, "C2 battery / IM", t, keys, 4);
}

/* The uncertainty band of the optimum per IM mass: the min..max of the
 * optimum speed (best_value) and the total range there (best) over the rows
 * of derived.csv whose group (`per`) holds that IM mass. */
static size_t c2_band(const rc_csv *unc, double *ms, double *slo, double *shi, double *rlo,
                      double *rhi)
{
    int cper = rc_csv_col(unc, "per"), cbv = rc_csv_col(unc, "best_value"),
        cb = rc_csv_col(unc, "best");
    size_t n = 0;
    for (size_t r = 0; r < unc->nrows; r++) {
        const char *m = strstr(rc_csv_str(unc, r, cper), K_IMM "=");
        double sp = rc_csv_num(unc, r, cbv), tr = rc_csv_num(unc, r, cb);
        if (!m || !isfinite(sp) || !isfinite(tr))
            continue;
        double mv = strtod(m + strlen(K_IMM "="), NULL);
        size_t k = 0;
        while (k < n && !near(ms[k], mv))
            k++;
        if (k == n) {
            if (n == MAXU)
                continue;
            ms[n] = mv;
            slo[n] = shi[n] = sp;
            rlo[n] = rhi[n] = tr;
            n++;
            continue;
        }
        slo[k] = fmin(slo[k], sp);
        shi[k] = fmax(shi[k], sp);
        rlo[k] = fmin(rlo[k], tr);
        rhi[k] = fmax(rhi[k], tr);
    }
    for (size_t a = 1; a < n; a++) /* by IM mass */
        for (size_t q = a; q > 0 && ms[q - 1] > ms[q]; q--) {
            double *v[5] = {ms, slo, shi, rlo, rhi};
            for (int w = 0; w < 5; w++) {
                double tmp = v[w][q];
                v[w][q] = v[w][q - 1];
                v[w][q - 1] = tmp;
            }
        }
    return n;
}

static void c2_lines(rp_ctx *c, const rc_csv *t, const rc_csv *unc, double bat, double imm)
{
    double off6 = pick(t, K_OFF, 6);
    rpi_subsection(c, "Hops per battery and the optimum per IM mass");
    c2_best b;
    c2_optimum(t, bat, &b);
    c2_flags(c, t, &b);
    rp_fig *fig = rp_fig_new(2, 2);
    rp_axes *a = rp_fig_axes(fig, 0);
    rp_axes_title(a, "hops vs rotor speed, per battery");
    rp_axes_xlabel(a, L_RPM);
    rp_axes_ylabel(a, "hops per battery");
    filter fh[2] = {{K_IMM, imm}, {K_OFF, off6}};
    line_family(a, t, K_RPM, "hops_per_battery", K_BAT, " mAh", fh, 2);
    rp_axes *sp = rp_fig_axes(fig, 1), *d = rp_fig_axes(fig, 2);
    double um[MAXU], slo[MAXU], shi[MAXU], rlo[MAXU], rhi[MAXU];
    size_t nu = unc ? c2_band(unc, um, slo, shi, rlo, rhi) : 0;
    if (nu) {
        const char *lab = "thrust coeff. \u00B12 %, current exp. \u00B15 %";
        rp_axes_band(sp, um, slo, shi, nu, rp_cycle(0), lab);
        rp_axes_band(d, um, rlo, rhi, nu, rp_cycle(1), lab);
        rp_axes_legend(sp, RP_LEGEND_SE);
    }
    rp_axes_title(sp, "optimum rotor speed per IM mass");
    rp_axes_xlabel(sp, "IM mass (g)");
    rp_axes_ylabel(sp, "optimum rotor speed (r/min)");
    rp_style st = rp_line_style(0, RP_SOLID);
    st.marker = RP_MARK_CIRCLE;
    rp_axes_line(sp, b.ms, b.rpm, b.nm, st, nu ? "nominal" : NULL);
    rp_axes_title(d, "best total range per IM mass");
    rp_axes_xlabel(d, "IM mass (g)");
    rp_axes_ylabel(d, "total range (m)");
    st = rp_line_style(1, RP_SOLID);
    st.marker = RP_MARK_SQUARE;
    rp_axes_line(d, b.ms, b.tr, b.nm, st, "at the optimum");
    rp_axes_margin(d, 0.08, 0.08);
    for (size_t k = 0; k < b.nm; k++) { /* the optimum offset; none without an IM */
        char lab[32];
        snprintf(lab, sizeof lab, "%g cm", b.off[k]);
        if (isfinite(b.tr[k]) && b.ms[k] > 0)
            rp_axes_text(d, b.ms[k], b.tr[k], lab, 7, k + 1 == b.nm ? RP_RIGHT : RP_LEFT,
                         RP_BOTTOM);
    }
    rp_axes_legend(d, RP_LEGEND_NW);
    rp_axes *e = rp_fig_axes(fig, 3);
    double r4000 = pick(t, K_RPM, 4000);
    char title[160], cap[900];
    snprintf(title, sizeof title, "total range per battery at %g r/min", r4000);
    rp_axes_title(e, title);
    rp_axes_xlabel(e, L_OFF);
    rp_axes_ylabel(e, "total range (m)");
    filter fr[2] = {{K_RPM, r4000}, {K_IMM, imm}};
    line_family(e, t, K_OFF, "total_range_m", K_BAT, " mAh", fr, 2);
    snprintf(cap, sizeof cap,
             "C2: number of hops vs rotor speed for each battery (%g g IM at %g cm); the rotor "
             "speed maximising total range, and that range, per IM mass (%g mAh, optimum over "
             "offsets and speeds; labels: the optimum offset); total range per battery at %g "
             "r/min.%s",
             imm, off6, bat, r4000,
             nu ? " Shaded: the uncertainty of the optimum, the least and the greatest over the "
                  "fitted parameters' plausible range, one at a time (thrust coefficient "
                  "\u00B12 %, current-law exponent \u00B15 %; the c2_uncertainty study at 250 "
                  "mAh, IM 6 cm forward)."
                : "");
    rpi_emit(c, fig, "c2_lines", 0, cap);
}

static void c2_section(rp_ctx *c, const rc_csv *t, const rc_csv *unc)
{
    count_note(c, t);
    double bat = pick(t, K_BAT, 250), imm = pick(t, K_IMM, 6);
    c2_maps(c, t, bat, imm);
    rp_doc_new_page(c->doc);
    c2_lines(c, t, unc, bat, imm);
}

/* ---- C3: mass ----------------------------------------------------------------- */
/* The optimum per mass fraction: best total range, its speed and offset. */
static void c3_optimum(const rc_csv *t, const double *m, size_t nm, double *best, double *brpm,
                       double *boff)
{
    int co = rc_csv_col(t, K_OFF), cr = rc_csv_col(t, K_RPM), ctr = rc_csv_col(t, "total_range_m");
    for (size_t k = 0; k < nm; k++) {
        best[k] = brpm[k] = boff[k] = NAN;
        filter f[1] = {{K_MS, m[k]}};
        for (size_t r = 0; r < t->nrows; r++) {
            if (!row_passes(t, r, f, 1))
                continue;
            double v = rc_csv_num(t, r, ctr);
            if (isnan(best[k]) || v > best[k]) {
                best[k] = v;
                brpm[k] = rc_csv_num(t, r, cr);
                boff[k] = rc_csv_num(t, r, co);
            }
        }
    }
}

static double pct_of(double m)
{
    return m <= 2 ? m * 100 : m;
}

static void c3_section(rp_ctx *c, const rc_csv *t)
{
    count_note(c, t);
    double m[MAXU];
    size_t nm = uniq(t, K_MS, NULL, 0, m);
    if (nm == 0) {
        m[0] = NAN;
        nm = 1;
    }
    size_t shown = nm > 7 ? 7 : nm;
    double pct[MAXU], best[MAXU], brpm[MAXU], boff[MAXU];
    for (size_t k = 0; k < nm; k++)
        pct[k] = pct_of(m[k]);
    c3_optimum(t, m, nm, best, brpm, boff);
    rpi_subsection(c, "Total range vs IM offset and rotor speed, per mass, and the optimum");
    size_t nedge = 0, kedge = 0;
    double lo = NAN, hi = NAN, olo = NAN, ohi = NAN;
    for (size_t k = 0; k < nm; k++)
        if (isfinite(best[k]) &&
            (on_edge(t, K_RPM, brpm[k], &lo, &hi) | on_edge(t, K_OFF, boff[k], &olo, &ohi)) &&
            !nedge++)
            kedge = k;
    if (nedge)
        rpi_flag(c, "C3 mass", RP_FIND_FLAG,
                 "the optimum lies on the edge of the swept range (%g-%g r/min, %g-%g cm) for "
                 "%zu of %zu masses (e.g. %.0f %%: %g r/min, %g cm): the true optimum may lie "
                 "outside.",
                 lo, hi, olo, ohi, nedge, nm, pct[kedge], brpm[kedge], boff[kedge]);
    else if (nm)
        rpi_flag(c, "C3 mass", RP_FIND_OK,
                 "the optimum lies inside the swept ranges for every "
                 "mass.");
    static const char *const keys[] = {K_MS, K_RPM, K_OFF};
    flag_classes(c, "C3 mass", t, keys, 3);
    /* the maps, and the optimum per mass in the panel after them */
    rp_fig *fig = rp_fig_new((int)(shown + 2) / 2, 2);
    /* one colour scale for the panels the reader compares */
    double zlo = INFINITY, zhi = -INFINITY;
    int ctr0 = rc_csv_col(t, "total_range_m");
    for (size_t r = 0; r < t->nrows; r++) {
        double v = rc_csv_row_ok(t, r) ? rc_csv_num(t, r, ctr0) : NAN;
        if (isfinite(v)) {
            zlo = fmin(zlo, v);
            zhi = fmax(zhi, v);
        }
    }
    for (size_t k = 0; k < shown; k++) {
        filter f[1] = {{K_MS, m[k]}};
        char title[96];
        snprintf(title, sizeof title, "%.0f %% mass", pct[k]);
        heat_panel_opt(fig, (int)k, t, K_OFF, L_OFF, K_RPM, L_RPM, "total_range_m",
                       "total range (m)", isnan(m[k]) ? "total range" : title, f, 1, RP_CMAP_MAGMA,
                       (heat_opt){zlo < zhi ? zlo : 0, zlo < zhi ? zhi : 0, 0, 1});
    }
    rp_axes *a = rp_fig_axes(fig, (int)shown);
    rp_axes_title(a, "the optimum per mass");
    rp_axes_xlabel(a, "mass (% of the 250 mAh, 6 g IM system)");
    rp_axes_ylabel(a, "best total range (m)");
    rp_style st = rp_line_style(0, RP_SOLID);
    st.marker = RP_MARK_CIRCLE;
    rp_axes_line(a, pct, best, nm, st, NULL);
    rp_axes_margin(a, 0.12, 0.12);
    for (size_t k = 0; k < nm; k++) { /* the optimum's rotor speed and offset */
        char lab[48];
        snprintf(lab, sizeof lab, "%g r/min, %g cm", brpm[k], boff[k]);
        if (isfinite(best[k]))
            rp_axes_text(a, pct[k], best[k], lab, 6.5, k + 1 == nm ? RP_RIGHT : RP_LEFT,
                         k + 1 == nm ? RP_TOP : RP_BOTTOM); /* the last below the line */
    }
    rpi_emit(c, fig, "c3_maps", 0,
             "C3: total range vs IM offset and rotor speed for each mass fraction (vehicle and IM "
             "scaled together), on one colour scale; the dots are the swept cases (design "
             "points), the cross marks each panel's best total range; hatched: no lift-off. Last "
             "panel: the best total range per mass, labelled with its rotor speed and IM offset.");
}

/* ---- C4: pulse width ----------------------------------------------------------- */
static void c4_section(rp_ctx *c, const rc_csv *t)
{
    count_note(c, t);
    double imm = pick(t, K_IMM, 6);
    filter f[1] = {{K_IMM, imm}};
    char title[160], cap[400];
    snprintf(title, sizeof title, "Pulse width vs rotor speed, %g g IM at 6 cm", imm);
    rpi_subsection(c, title);
    static const char *const keys[] = {K_RPM, K_PULSE, K_IMM};
    flag_classes(c, "C4 pulse width", t, keys, 3);
    size_t nbad = 0;
    for (size_t r = 0; r < t->nrows; r++)
        nbad += rc_csv_row_ok(t, r) && strcmp(row_class(t, r), "hop") ? 1u : 0u;
    if (!nbad)
        rpi_flag(c, "C4 pulse width", RP_FIND_OK, "every case hops.");
    rp_fig *fig = rp_fig_new(2, 2);
    heat_panel_opt(fig, 0, t, K_PULSE, "pulse width (s)", K_RPM, L_RPM, "hops_per_battery",
                   "hops per battery (log scale)", "number of hops", f, 1, RP_CMAP_VIRIDIS,
                   (heat_opt){0, 0, 1, 0});
    heat_panel_opt(fig, 1, t, K_PULSE, "pulse width (s)", K_RPM, L_RPM, "total_range_m",
                   "total range (m)", "total range", f, 1, RP_CMAP_MAGMA, (heat_opt){0, 0, 0, 1});
    heat_panel(fig, 2, t, K_PULSE, "pulse width (s)", K_RPM, L_RPM, "max_altitude_m",
               "max altitude (m)", "max altitude", f, 1, RP_CMAP_VIRIDIS);
    rp_axes *a = rp_fig_axes(fig, 3);
    double p2 = pick(t, K_PULSE, 2);
    snprintf(title, sizeof title, "total range vs max altitude, %g s pulse", p2);
    rp_axes_title(a, title);
    rp_axes_xlabel(a, "max altitude (m)");
    rp_axes_ylabel(a, "total range (m)");
    filter fp[1] = {{K_PULSE, p2}};
    double mm[MAXU];
    size_t nm = uniq(t, K_IMM, fp, 1, mm);
    int ca = rc_csv_col(t, "max_altitude_m"), ctr = rc_csv_col(t, "total_range_m"),
        cr = rc_csv_col(t, K_RPM);
    for (size_t k = 0; k < (nm ? nm : 1); k++) {
        filter fm[2] = {{K_PULSE, p2}, {K_IMM, nm ? mm[k] : NAN}};
        double rpm[MAXU];
        size_t nr = uniq(t, K_RPM, fm, 2, rpm);
        double xs[MAXU], ys[MAXU];
        for (size_t i = 0; i < nr; i++) {
            xs[i] = ys[i] = NAN;
            for (size_t r = 0; r < t->nrows; r++)
                if (row_passes(t, r, fm, 2) && near(rc_csv_num(t, r, cr), rpm[i])) {
                    xs[i] = rc_csv_num(t, r, ca);
                    ys[i] = rc_csv_num(t, r, ctr);
                    break;
                }
        }
        char label[64];
        snprintf(label, sizeof label, "%g g IM", nm ? mm[k] : imm);
        rp_style st = rp_line_style((int)k, RP_SOLID);
        st.marker = RP_MARK_CIRCLE + (int)(k % 5);
        rp_axes_line(a, xs, ys, nr, st, label);
        /* r/min on the trade-off points of the last IM mass (the top curve,
         * clear of the others): every point */
        for (size_t i = 0; k + 1 == (nm ? nm : 1) && i < nr; i++) {
            if (!isfinite(xs[i]) || !isfinite(ys[i]))
                continue;
            char lab[32];
            snprintf(lab, sizeof lab, " %g r/min ", rpm[i]);
            rp_axes_text(a, xs[i], ys[i], lab, 6.5, i + 1 == nr ? RP_RIGHT : RP_LEFT, RP_BOTTOM);
        }
    }
    rp_axes_margin(a, 0.12, 0.1);
    snprintf(cap, sizeof cap,
             "C4: number of hops, total range and max altitude vs pulse width and rotor speed "
             "(250 mAh, %g g IM at 6 cm; dots: the swept cases); total range vs max altitude at "
             "a %g s pulse, per IM mass (points along rotor speed, labelled in r/min on the "
             "heaviest IM's curve; the others follow the same order).",
             imm, p2);
    rpi_emit(c, fig, "c4_pulse", 0, cap);
}

/* ---- C5: wind ---------------------------------------------------------------- */
/* The landing points of every wind speed (rest points from the origin
 * launch, as the ellipses are fitted); returns the largest distance. */
static double c5_points(rp_axes *ax, const rc_csv *t, const double *ws, size_t nw)
{
    int cx = rc_csv_col(t, "range_m"), cy = rc_csv_col(t, "cross_range_m");
    double maxr = 0;
    for (size_t k = 0; k < nw; k++) {
        filter f[1] = {{K_WS, ws[k]}};
        double *xs = malloc((t->nrows + 1) * sizeof *xs), *ys = malloc((t->nrows + 1) * sizeof *ys);
        size_t n = 0;
        for (size_t r = 0; xs && ys && r < t->nrows; r++)
            if (row_passes(t, r, f, 1)) {
                xs[n] = rc_csv_num(t, r, cx);
                ys[n] = rc_csv_num(t, r, cy);
                if (isfinite(xs[n]) && isfinite(ys[n]))
                    maxr = fmax(maxr, hypot(xs[n], ys[n]));
                n++;
            }
        char label[64];
        snprintf(label, sizeof label, "%g m/s", ws[k]);
        if (xs && ys)
            rp_axes_scatter(ax, xs, ys, n, RP_MARK_CIRCLE, rp_cycle((int)k), 3.2, label);
        free(xs);
        free(ys);
    }
    return maxr;
}

/* The fitted ellipses, each in its wind speed's colour. */
static void c5_ellipses(rp_axes *ax, const rc_csv *ell, const double *ws, size_t nw)
{
    int e_ws = rc_csv_col(ell, "wind_speed_mps"), e_cx = rc_csv_col(ell, "center_x_m"),
        e_cy = rc_csv_col(ell, "center_y_m"), e_a = rc_csv_col(ell, "semi_major_m"),
        e_b = rc_csv_col(ell, "semi_minor_m"), e_ang = rc_csv_col(ell, "angle_deg");
    for (size_t r = 0; r < ell->nrows; r++) {
        double w = rc_csv_num(ell, r, e_ws);
        size_t k = 0;
        while (k < nw && !near(ws[k], w))
            k++;
        rp_style st = rp_line_style((int)k, RP_SOLID);
        st.width = 1.2;
        rp_axes_ellipse(ax, rc_csv_num(ell, r, e_cx), rc_csv_num(ell, r, e_cy),
                        rc_csv_num(ell, r, e_a), rc_csv_num(ell, r, e_b), rc_csv_num(ell, r, e_ang),
                        st, NULL);
    }
}

/* Start point, still-air landing point and the wind directions (azimuth
 * from +x toward +y), arrows of length L. */
static void c5_marks(rp_axes *ax, const rc_csv *t, const double *ws, size_t nw, double L)
{
    int cx = rc_csv_col(t, "range_m"), cy = rc_csv_col(t, "cross_range_m");
    double zx = 0, zy = 0;
    rp_axes_scatter(ax, &zx, &zy, 1, RP_MARK_DIAMOND, rp_rgb(0, 0, 0), 8, "start");
    /* still air: the rows at 0 m/s when the study has them, else the mean
     * landing point over the azimuths of the lightest wind (the wind's
     * first-order effect cancels over a full circle) */
    if (nw) {
        filter f0[1] = {{K_WS, ws[0]}};
        double sx = 0, sy = 0;
        size_t n0 = 0;
        for (size_t r = 0; r < t->nrows; r++)
            if (row_passes(t, r, f0, 1) && isfinite(rc_csv_num(t, r, cx))) {
                sx += rc_csv_num(t, r, cx);
                sy += rc_csv_num(t, r, cy);
                n0++;
            }
        if (n0) {
            sx /= (double)n0;
            sy /= (double)n0;
            char lab[96];
            snprintf(lab, sizeof lab, ws[0] == 0 ? "still air" : "still air (mean at %g m/s)",
                     ws[0]);
            rp_axes_scatter(ax, &sx, &sy, 1, RP_MARK_PLUS, rp_rgb(0, 0, 0), 9, lab);
        }
    }
    double azs[MAXU];
    size_t na = uniq(t, K_WAZ, NULL, 0, azs);
    rp_style ast;
    memset(&ast, 0, sizeof ast);
    ast.color = rp_rgb(0.4, 0.4, 0.4);
    ast.width = 0.8;
    int first = 1;
    for (size_t k = 0; k < na; k++) {
        if (fmod(azs[k] + 360.0, 90.0) > 1e-6)
            continue;
        double a = azs[k] * 3.14159265358979323846 / 180;
        rp_axes_arrow(ax, 0, 0, L * cos(a), L * sin(a), ast, first ? "wind blowing toward" : NULL);
        char lab[32];
        snprintf(lab, sizeof lab, "%g\u00B0", azs[k]);
        double ca = cos(a), sa = sin(a);
        /* above a horizontal arrow's head, beyond a vertical one's: inside
         * the data's extent, so never cut by the frame */
        if (fabs(sa) < 0.5)
            rp_axes_text(ax, 0.85 * L * ca, 0.08 * L, lab, 7, RP_CENTER, RP_BOTTOM);
        else
            rp_axes_text(ax, 0, 1.12 * L * sa, lab, 7, RP_CENTER, sa > 0 ? RP_BOTTOM : RP_TOP);
        first = 0;
    }
}

/* The fitted ellipses as a table, and a flag for a residual far above its
 * neighbours' (the fit, or the sweep, is suspect there). */
static void c5_ellipse_table(rp_ctx *c, const rc_csv *ell)
{
    int cols[8] = {rc_csv_col(ell, "wind_speed_mps"), rc_csv_col(ell, "n_points"),
                   rc_csv_col(ell, "center_x_m"),     rc_csv_col(ell, "center_y_m"),
                   rc_csv_col(ell, "semi_major_m"),   rc_csv_col(ell, "semi_minor_m"),
                   rc_csv_col(ell, "angle_deg"),      rc_csv_col(ell, "residual_m")};
    const char *hdr[] = {"wind (m/s)",     "points",         "centre x (m)", "centre y (m)",
                         "semi-major (m)", "semi-minor (m)", "angle (deg)",  "residual (m)"};
    size_t ne = ell->nrows;
    char **cells = calloc(ne * 8 + 1, sizeof *cells);
    double *res = calloc(ne + 1, sizeof *res);
    for (size_t r = 0; cells && res && r < ne; r++) {
        for (int k = 0; k < 8; k++) {
            char v[64];
            double x = rc_csv_num(ell, r, cols[k]);
            snprintf(v, sizeof v, isnan(x) ? "-" : k == 1 ? "%.0f" : "%.3g", x);
            if ((k == 2 || k == 3 || k == 6) && fabs(x) < 5e-4) /* 1e-7 m is a zero */
                snprintf(v, sizeof v, "0");
            cells[r * 8 + (size_t)k] = strdup(v);
        }
        res[r] = rc_csv_num(ell, r, cols[7]);
    }
    if (cells && res)
        rp_doc_table(c->doc, 8, NULL, hdr, (const char *const *)cells, ne, 7.5, NULL, NULL);
    size_t worst = 0, flagged = 0;
    for (size_t r = 0; cells && res && r < ne; r++) {
        double nb = 0;
        int nn = 0;
        if (r > 0 && isfinite(res[r - 1])) {
            nb += res[r - 1];
            nn++;
        }
        if (r + 1 < ne && isfinite(res[r + 1])) {
            nb += res[r + 1];
            nn++;
        }
        if (isfinite(res[r]) && (!isfinite(res[worst]) || res[r] > res[worst]))
            worst = r;
        if (nn && isfinite(res[r]) && res[r] > 3 * nb / nn && res[r] > 0.02 && ++flagged)
            rpi_flag(c, "C5 wind", RP_FIND_FLAG,
                     "the ellipse at %g m/s fits its landing points with a residual of %.3g m, "
                     "%.0f times its neighbours' (%.3g m): the landing points are not an "
                     "ellipse there.",
                     rc_csv_num(ell, r, cols[0]), res[r], res[r] / (nb / nn), nb / nn);
    }
    if (ne && res && !flagged && isfinite(res[worst]))
        rpi_flag(c, "C5 wind", RP_FIND_OK,
                 "%zu dispersion ellipses fitted; the largest residual %.3g m (at %g m/s).", ne,
                 res[worst], rc_csv_num(ell, worst, cols[0]));
    for (size_t k = 0; cells && k < ne * 8; k++)
        free(cells[k]);
    free(cells);
    free(res);
}

/* The dispersion's growth with the wind: the fitted semi-axes per speed. */
static void c5_axes_panel(rp_axes *a, const rc_csv *ell)
{
    rp_axes_title(a, "dispersion vs wind speed");
    rp_axes_xlabel(a, "wind speed (m/s)");
    rp_axes_ylabel(a, "ellipse semi-axis (m)");
    int cw = rc_csv_col(ell, "wind_speed_mps");
    static const char *const cols[2] = {"semi_major_m", "semi_minor_m"};
    static const char *const labs[2] = {"semi-major", "semi-minor"};
    for (int k = 0; k < 2; k++) {
        double xs[MAXU], ys[MAXU];
        size_t n = 0;
        int cc = rc_csv_col(ell, cols[k]);
        for (size_t r = 0; r < ell->nrows && n < MAXU; r++, n++) {
            xs[n] = rc_csv_num(ell, r, cw);
            ys[n] = rc_csv_num(ell, r, cc);
        }
        rp_style st = rp_line_style(k, k ? RP_DASHED : RP_SOLID);
        st.marker = k ? RP_MARK_SQUARE : RP_MARK_CIRCLE;
        rp_axes_line(a, xs, ys, n, st, labs[k]);
    }
    rp_axes_legend(a, RP_LEGEND_NW);
}

static void c5_breakeven(rp_ctx *c, const rc_csv *be, const rc_csv *ell)
{
    rp_fig *f2 = rp_fig_new(1, ell ? 2 : 1);
    rp_axes *b = rp_fig_axes(f2, 0);
    rp_axes_title(b, "break-even head wind");
    rp_axes_xlabel(b, "IM mass (g), at 6 cm");
    rp_axes_ylabel(b, "head wind to land at the start (m/s)");
    int cm = rc_csv_col(be, "im_mass_g"), ch = rc_csv_col(be, "head_wind_mps");
    double xs[MAXU], ys[MAXU];
    size_t n = 0;
    for (size_t r = 0; r < be->nrows && n < MAXU; r++) {
        xs[n] = rc_csv_num(be, r, cm);
        ys[n] = rc_csv_num(be, r, ch);
        n++;
    }
    rp_style st = rp_line_style(3, RP_SOLID);
    st.marker = RP_MARK_CIRCLE;
    rp_axes_line(b, xs, ys, n, st, NULL);
    if (ell)
        c5_axes_panel(rp_fig_axes(f2, 1), ell);
    rpi_emit(c, f2, "c5_breakeven", 340,
             ell ? "C5: the head wind at which the vehicle lands where it started, per IM mass "
                   "(root search on the wind speed); the fitted ellipses' semi-axes per wind "
                   "speed (the table above)."
                 : "C5: the head wind at which the vehicle lands where it started, per IM mass "
                   "(root search on the wind speed).");
}

static void c5_section(rp_ctx *c, const rc_csv *t, const rc_csv *ell, const rc_csv *be)
{
    count_note(c, t);
    rpi_subsection(c, "Landing points and dispersion ellipses");
    rp_fig *fig = rp_fig_new(1, 1);
    rp_axes *ax = rp_fig_axes(fig, 0);
    rp_axes_xlabel(ax, "range x (m), initial heading");
    rp_axes_ylabel(ax, "cross range y (m)");
    rp_axes_equal(ax, 1);
    double ws[MAXU];
    size_t nw = uniq(t, K_WS, NULL, 0, ws);
    double maxr = c5_points(ax, t, ws, nw);
    if (ell)
        c5_ellipses(ax, ell, ws, nw);
    c5_marks(ax, t, ws, nw, maxr > 0 ? maxr * 0.25 : 0.5);
    rp_axes_legend(ax, RP_LEGEND_OUTSIDE);
    rpi_emit(c, fig, "c5_dispersion", 470,
             "C5: landing points for each wind speed (all azimuths), the least-squares dispersion "
             "ellipse of each wind speed drawn from its fitted centre, semi-axes and orientation, "
             "the start point, the still-air landing point and the directions the wind blows "
             "toward (azimuth from +x toward +y). 250 mAh, 10 g IM at 6 cm, 1 s at 4000 r/min.");
    rp_doc_new_page(c->doc);
    if (ell) {
        rpi_subsection(c, "Dispersion ellipses");
        c5_ellipse_table(c, ell);
    }
    if (be) {
        rpi_subsection(c, "Break-even head wind");
        c5_breakeven(c, be, ell);
    }
}

/* ---- C7: 2009 altitude study ---------------------------------------------- */
static void c7_study(rp_ctx *c, const rc_csv *t)
{
    count_note(c, t);
    rp_fig *fig = rp_fig_new(1, 1);
    rp_axes *a = rp_fig_axes(fig, 0);
    rp_axes_title(a, "max altitude vs rotor speed and pulse width");
    rp_axes_xlabel(a, L_RPM);
    rp_axes_ylabel(a, "max altitude (m)");
    line_family(a, t, K_RPM, "max_altitude_m", K_PULSE, " s pulse", NULL, 0);
    static const char *const keys[] = {K_RPM, K_PULSE};
    flag_classes(c, "C7 altitude study", t, keys, 2);
    int ca = rc_csv_col(t, "max_altitude_m");
    double amax = NAN;
    size_t nok = 0;
    for (size_t r = 0; r < t->nrows; r++)
        if (rc_csv_row_ok(t, r) && ++nok && !(rc_csv_num(t, r, ca) <= amax))
            amax = rc_csv_num(t, r, ca);
    rpi_flag(c, "C7 altitude study", RP_FIND_OK, "%zu cases flown; max altitude up to %.3g m.", nok,
             amax);
    /* the rest of the page when it holds a readable plot, else 280 pt on the next */
    double rest = RP_PAGE_H - RP_MARGIN - rp_doc_y(c->doc) - 24;
    rpi_emit(c, fig, "c7_altitude", rest >= 210 ? fmin(rest, 330) : 280,
             "C7: max altitude vs rotor speed, one line per pulse width (validation vehicle).");
}

/* ---- validation table ------------------------------------------------------- */
typedef struct vctx {
    const rp_pub *p;
} vctx;

/* pass green, fail red, informational rows outside their tolerance grey text
 * (as `rotochute validate` prints them: outside (informational)) */
static int vcolor(const void *ctx, size_t row, size_t col, rp_color *c)
{
    const vctx *v = ctx;
    const char *pass = rc_csv_str(v->p->t, row, v->p->cpass);
    (void)col;
    if (!strcmp(pass, "1")) {
        *c = rp_rgb(0.85, 0.94, 0.85);
        return 1;
    }
    if (rpi_pub_informational(v->p, row)) {
        *c = rp_rgb(0.45, 0.45, 0.45);
        return 2;
    }
    if (!strcmp(pass, "0")) {
        *c = rp_rgb(0.98, 0.78, 0.76);
        return 1;
    }
    return 0;
}

static void validation_section(rp_ctx *c, const rc_csv *t)
{
    const rp_pub *p = c->pub;
    if (!p)
        return;
    enum { NC = 7 };
    double wid[NC] = {0.95, 2.2, 0.8, 0.8, 0.75, 1.1, 2.45};
    size_t pass = 0, fail = 0, info = 0;
    char **cells = calloc(t->nrows * NC + 1, sizeof *cells);
    if (!cells)
        return;
    for (size_t r = 0; r < t->nrows; r++) {
        const char *unit = rc_csv_str(t, r, p->cu), *ps = rc_csv_str(t, r, p->cpass);
        double pub = rc_csv_num(t, r, p->cp), sim = rc_csv_num(t, r, p->cs),
               err = rc_csv_num(t, r, p->ce), tol = rc_csv_num(t, r, p->ctol);
        int rel = rpi_pub_relative(p, r), inf = rpi_pub_informational(p, r);
        char b[5][128];
        rpi_with_unit(b[0], sizeof b[0], pub, unit);
        rpi_with_unit(b[1], sizeof b[1], sim, unit);
        if (isnan(err))
            snprintf(b[2], sizeof b[2], "-");
        else if (rel)
            snprintf(b[2], sizeof b[2], "%+.1f %%", 100 * err);
        else if (!strncmp(unit, "1=", 2))
            snprintf(b[2], sizeof b[2], "%+.3g", err);
        else
            snprintf(b[2], sizeof b[2], "%+.3g %s", err, unit);
        if (isnan(tol))
            snprintf(b[3], sizeof b[3], "-");
        else if (rel)
            snprintf(b[3], sizeof b[3], "%.0f %%", 100 * tol);
        else
            rpi_with_unit(b[3], sizeof b[3], tol, !strncmp(unit, "1=", 2) ? "" : unit);
        int ok = !strcmp(ps, "1");
        snprintf(b[4], sizeof b[4], "%s", ok ? "pass" : inf ? "outside (informational)" : "FAIL");
        cells[r * NC] = strdup(rc_csv_str(t, r, p->cc));
        cells[r * NC + 1] = strdup(rc_csv_str(t, r, p->cq));
        cells[r * NC + 2] = strdup(b[0]);
        cells[r * NC + 3] = strdup(b[1]);
        cells[r * NC + 4] = strdup(b[2]);
        cells[r * NC + 5] = strdup(b[4]);
        char note[512];
        snprintf(note, sizeof note, "tolerance %s; %s", b[3], rc_csv_str(t, r, p->cnote));
        cells[r * NC + 6] = strdup(note);
        pass += ok ? 1u : 0u;
        fail += !ok && !inf ? 1u : 0u;
        info += !ok && inf ? 1u : 0u;
    }
    char buf[512];
    snprintf(buf, sizeof buf,
             "%zu published quantities: %zu within tolerance, %zu outside, %zu informational rows "
             "outside theirs (grey: tensions between the papers' own numbers, shown but not "
             "required). paper: the published value; model: ours; relative errors in per cent, "
             "absolute ones in the quantity's unit, as rotochute validate states them.",
             t->nrows, pass, fail, info);
    rp_doc_paragraph(c->doc, buf, 9);
    /* per case: the worst deviation, for the Findings page */
    for (int k = 0; k < p->ncase; k++) {
        char area[96];
        snprintf(area, sizeof area, "%s (validation)", p->scenes[k]);
        rpi_pub_case_flag(c, k, area, NULL);
    }
    vctx v = {p};
    static const char *const shown[NC] = {"case",    "quantity",          "paper", "model", "error",
                                          "verdict", "tolerance and note"};
    rp_doc_table(c->doc, NC, wid, shown, (const char *const *)cells, t->nrows, 6.5, vcolor, &v);
    for (size_t k = 0; k < t->nrows * NC; k++)
        free(cells[k]);
    free(cells);
}

/* ---- the paper report ------------------------------------------------------ */
typedef struct paper {
    rp_run runs[6];
    int have[6];
    rc_csv c2, c3, c4, c5, c7, ell, be, val, unc;
    int hc2, hc3, hc4, hc5, hc7, hell, hbe, hval, hunc;
    rp_pub pub;
} paper;

static void paper_free(paper *p)
{
    for (int k = 0; k < 6; k++)
        if (p->have[k])
            rp_run_free(&p->runs[k]);
    if (p->hc2)
        rc_csv_free(&p->c2);
    if (p->hc3)
        rc_csv_free(&p->c3);
    if (p->hc4)
        rc_csv_free(&p->c4);
    if (p->hc5)
        rc_csv_free(&p->c5);
    if (p->hc7)
        rc_csv_free(&p->c7);
    if (p->hell)
        rc_csv_free(&p->ell);
    if (p->hbe)
        rc_csv_free(&p->be);
    if (p->hval)
        rc_csv_free(&p->val);
    if (p->hval)
        rpi_pub_free(&p->pub);
    if (p->hunc)
        rc_csv_free(&p->unc);
}

static int load_plain(rc_csv *t, const char *path, const char *const *need, size_t n, rp_error *err)
{
    if (rc_csv_load(t, path, 0, err->msg, sizeof err->msg) < 0)
        return -1;
    if (rc_csv_require_numeric(t, need, n, err->msg, sizeof err->msg) < 0) {
        rc_csv_free(t);
        return -1;
    }
    return 0;
}

static void missing(rp_ctx *c, const char *what)
{
    char buf[512];
    snprintf(buf, sizeof buf, "Not available: %s.", what);
    rpi_note(c, buf);
}

static void paper_body(rp_ctx *c, void *arg)
{
    paper *p = arg;
    rp_run list[6];
    size_t nl = 0;
    for (int k = 0; k < 6; k++)
        if (p->have[k])
            list[nl++] = p->runs[k];
    rpi_title_page(c, "Hopping rotochute: the papers' figures",
                   "Beyer & Costello: performance paper and JGCD 2009, regenerated", list, nl,
                   "Each area of the report against the papers: the worst deviation of the model "
                   "from a published number (validation), and what a reviewer must not miss in "
                   "the studies (an optimum on the edge of the swept range, cases that skid or "
                   "tumble instead of hopping, a fit far worse than its neighbours, a trajectory "
                   "that towers over its obstacle, a landing on the side). Red: check it; amber: "
                   "a note (such as a tension between the papers' own numbers); green: agrees.");

    rpi_section(c, "Validation against the published numbers");
    if (p->hval)
        validation_section(c, &p->val);
    else
        missing(c, "the validation table (rotochute validate --out WORK/validation)");

    rpi_section(c, "Parameters of the scenes");
    rp_run *pl[6];
    for (size_t k = 0; k < nl; k++)
        pl[k] = &list[k];
    if (nl)
        rpi_param_compare(c, pl, nl);
    else
        missing(c, "every scene run");

    rpi_section(c, "C1. Example trajectories: systems 1 and 2");
    rp_run *sys[2];
    size_t ns = 0;
    if (p->have[0])
        sys[ns++] = &p->runs[0];
    if (p->have[1])
        sys[ns++] = &p->runs[1];
    if (ns) {
        rpi_summary_table(c, sys, ns);
        for (size_t k = 0; k < ns; k++)
            rpi_run_findings(c, sys[k]);
        /* the path below the table when the page has room for it */
        rpi_trajectories(c, sys, ns, "c1", "Systems 1 (solid) and 2 (dashed)");
    } else {
        missing(c, "the system 1 and system 2 runs");
    }

    rpi_section(c, "C2. Battery and internal-mass study");
    if (p->hc2)
        c2_section(c, &p->c2, p->hunc ? &p->unc : NULL);
    else
        missing(c, "C2 results");
    rpi_section(c, "C3. Mass study");
    if (p->hc3)
        c3_section(c, &p->c3);
    else
        missing(c, "C3 results");
    rpi_section(c, "C4. Pulse-width study");
    if (p->hc4)
        c4_section(c, &p->c4);
    else
        missing(c, "C4 results");
    rpi_section(c, "C5. Wind sensitivity");
    if (p->hc5)
        c5_section(c, &p->c5, p->hell ? &p->ell : NULL, p->hbe ? &p->be : NULL);
    else
        missing(c, "C5 results");
    rpi_section(c, "C6. Trajectory shaping around and over a cylinder");
    if (p->have[4])
        rpi_shaping(c, &p->runs[4], "c6_around");
    else
        missing(c, "the shaping_around run");
    if (p->have[5]) {
        rp_doc_new_page(c->doc);
        rpi_shaping(c, &p->runs[5], "c6_over");
    } else {
        missing(c, "the shaping_over run");
    }
    rp_run *sh[2];
    size_t nsh = 0;
    for (int k = 4; k < 6; k++)
        if (p->have[k])
            sh[nsh++] = &p->runs[k];
    if (nsh) {
        rp_doc_new_page(c->doc);
        rpi_shaping_controls(c, sh, nsh, "c6");
    }
    rpi_section(c, "C7. JGCD 2009: validation hop and hop sequence");
    if (p->have[2]) {
        rp_run *v[1] = {&p->runs[2]};
        rpi_summary_table(c, v, 1);
        rpi_run_findings(c, v[0]);
        /* the altitude study of the same vehicle, beside its figures of merit */
        if (p->hc7) {
            rpi_subsection(c, "Max altitude vs rotor speed and pulse width");
            c7_study(c, &p->c7);
        }
        rp_doc_new_page(c->doc);
        rpi_trajectories(c, v, 1, "c7_validation", "Validation hop");
    } else {
        missing(c, "the jgcd_validation run");
    }
    if (p->have[3]) {
        rp_doc_new_page(c->doc);
        rp_run *v[1] = {&p->runs[3]};
        rpi_subsection(c, "Hop sequence: figures of merit per hop");
        rpi_summary_table(c, v, 1);
        rpi_run_findings(c, v[0]);
        rp_doc_new_page(c->doc);
        rpi_trajectories(c, v, 1, "c7_sequence", "Hop sequence");
    } else {
        missing(c, "the hop_sequence run");
    }
    if (p->hc7 && !p->have[2]) {
        rp_doc_new_page(c->doc);
        rpi_subsection(c, "Max altitude vs rotor speed and pulse width");
        c7_study(c, &p->c7);
    }
    rpi_section(c, "Key frames");
    rp_run *kl[6];
    for (size_t k = 0; k < nl; k++)
        kl[k] = &list[k];
    rpi_keyframes(c, kl, nl);
}

int rp_report_paper(const rp_options *opt, const rp_paper_inputs *in, rp_error *err)
{
    paper p;
    memset(&p, 0, sizeof p);
    const char *dirs[6] = {in->system1,      in->system2,        in->jgcd_validation,
                           in->hop_sequence, in->shaping_around, in->shaping_over};
    for (int k = 0; k < 6; k++) {
        if (!dirs[k])
            continue;
        if (rp_run_load(&p.runs[k], dirs[k], err) < 0)
            goto fail;
        p.have[k] = 1;
    }
    static const char *const need_c2[] = {K_RPM,
                                          K_OFF,
                                          "distance_m",
                                          "launch_pitch_deg",
                                          "max_altitude_m",
                                          "total_range_m",
                                          "hops_per_battery"};
    static const char *const need_c3[] = {K_RPM, K_OFF, "total_range_m"};
    static const char *const need_c4[] = {K_RPM, K_PULSE, "hops_per_battery", "total_range_m",
                                          "max_altitude_m"};
    static const char *const need_c5[] = {K_WS, K_WAZ, "range_m", "cross_range_m"};
    static const char *const need_c7[] = {K_RPM, "max_altitude_m"};
    static const char *const need_ell[] = {"wind_speed_mps", "center_x_m",   "center_y_m",
                                           "semi_major_m",   "semi_minor_m", "angle_deg"};
    static const char *const need_be[] = {"im_mass_g", "head_wind_mps"};
    static const char *const need_val[] = {"case", "quantity", "published", "simulated", "pass"};
    if (in->c2_results && !(p.hc2 = !load_study(&p.c2, in->c2_results, need_c2, 7, err)))
        goto fail;
    if (in->c3_results && !(p.hc3 = !load_study(&p.c3, in->c3_results, need_c3, 3, err)))
        goto fail;
    if (in->c4_results && !(p.hc4 = !load_study(&p.c4, in->c4_results, need_c4, 5, err)))
        goto fail;
    if (in->c5_results && !(p.hc5 = !load_study(&p.c5, in->c5_results, need_c5, 4, err)))
        goto fail;
    if (in->c7_results && !(p.hc7 = !load_study(&p.c7, in->c7_results, need_c7, 2, err)))
        goto fail;
    if (in->c5_ellipses && !(p.hell = !load_plain(&p.ell, in->c5_ellipses, need_ell, 6, err)))
        goto fail;
    if (in->c5_breakeven && !(p.hbe = !load_plain(&p.be, in->c5_breakeven, need_be, 2, err)))
        goto fail;
    static const char *const need_unc[] = {"best_value", "best"};
    if (in->c2_uncertainty) {
        if (load_plain(&p.unc, in->c2_uncertainty, need_unc, 2, err) < 0)
            goto fail;
        p.hunc = 1;
        if (rc_csv_require(&p.unc, (const char *const[]){"per"}, 1, err->msg, sizeof err->msg) < 0)
            goto fail;
    }
    if (in->validation_csv) {
        if (rc_csv_load(&p.val, in->validation_csv, 0, err->msg, sizeof err->msg) < 0)
            goto fail;
        p.hval = 1;
        if (rc_csv_require(&p.val, need_val, 5, err->msg, sizeof err->msg) < 0)
            goto fail;
        rpi_pub_init(&p.pub, &p.val, in->validation_csv);
    }

    int rc = rpi_two_pass(opt, "Hopping rotochute: the papers' figures", err, paper_body, &p,
                          p.hval ? &p.pub : NULL);
    paper_free(&p);
    return rc;
fail:
    paper_free(&p);
    return -1;
}
