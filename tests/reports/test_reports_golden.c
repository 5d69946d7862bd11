/* test_reports_golden.c - the plotting layer against reference images
 * (cairo-style: draw, render to an image, compare with golden/NAME.png).
 * Re-bless after an intended change: RC_BLESS=1 ctest -R report_golden */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "rp_plot.h"
#include "rp_test_util.h"

static long draw_and_compare(rp_fig *f, int w, int h, const char *name)
{
    cairo_t *cr;
    cairo_surface_t *img = rp_test_canvas(w, h, &cr);
    rp_fig_draw(f, cr, 0, 0, w, h);
    assert_int_equal(cairo_status(cr), CAIRO_STATUS_SUCCESS);
    long d = rp_golden_compare(img, name);
    cairo_destroy(cr);
    cairo_surface_destroy(img);
    rp_fig_free(f);
    return d;
}

static void test_lines(void **state)
{
    (void)state;
    enum { N = 60 };
    double t[N], a[N], b[N], c[N];
    for (int i = 0; i < N; i++) {
        t[i] = 3.2 * i / (N - 1);
        a[i] = sin(2 * t[i]);
        b[i] = 0.8 * cos(2 * t[i]);
        c[i] = 0.5 * exp(-t[i]) - 0.2;
    }
    double mx[6] = {0.2, 0.8, 1.4, 2.0, 2.6, 3.2}, my[6] = {-0.9, -0.5, 0.1, 0.4, 0.7, 0.9};
    rp_fig *f = rp_fig_new(1, 1);
    rp_axes *ax = rp_fig_axes(f, 0);
    rp_axes_title(ax, "line styles");
    rp_axes_xlabel(ax, "time (s)");
    rp_axes_ylabel(ax, "value (m)");
    rp_axes_line(ax, t, a, N, rp_line_style(0, RP_SOLID), "solid");
    rp_axes_line(ax, t, b, N, rp_line_style(1, RP_DASHED), "dashed");
    rp_axes_line(ax, t, c, N, rp_line_style(2, RP_DOTTED), "dotted");
    rp_axes_scatter(ax, mx, my, 6, RP_MARK_SQUARE, rp_cycle(3), 5, "markers");
    assert_int_equal(draw_and_compare(f, 360, 260, "lines"), 0);
}

static void test_heatmap(void **state)
{
    (void)state;
    double x[7], y[21], z[21 * 7];
    for (int i = 0; i < 7; i++)
        x[i] = i;
    for (int j = 0; j < 21; j++)
        y[j] = 2000 + 100 * j;
    for (int j = 0; j < 21; j++)
        for (int i = 0; i < 7; i++)
            z[j * 7 + i] = (y[j] - 2000) / 100.0 * (1 + 0.1 * i) - 0.3 * (i - 3) * (i - 3);
    z[3 * 7 + 2] = NAN; /* a failed case */
    rp_fig *f = rp_fig_new(1, 1);
    rp_axes *ax = rp_fig_axes(f, 0);
    rp_axes_title(ax, "total range");
    rp_axes_xlabel(ax, "IM offset (cm)");
    rp_axes_ylabel(ax, "rotor speed (r/min)");
    rp_axes_heatmap(ax, x, 7, y, 21, z, RP_CMAP_VIRIDIS, 8, 0, 0, "total range (m)");
    assert_int_equal(draw_and_compare(f, 360, 280, "heatmap"), 0);
}

static void test_oblique3d(void **state)
{
    (void)state;
    enum { N = 80 };
    double x[N], y[N], z[N];
    for (int i = 0; i < N; i++) {
        double s = (double)i / (N - 1);
        x[i] = 14 * s;
        y[i] = 7 * sin(3.14159265358979 * s);
        z[i] = 6 * sin(3.14159265358979 * s);
    }
    rp_fig *f = rp_fig_new(1, 1);
    rp_axes3d *a = rp_fig_axes3d(f, 0);
    rp_axes3d_title(a, "around the cylinder");
    rp_axes3d_labels(a, "range x (m)", "cross range y (m)", "altitude (m)");
    rp_axes3d_equal_xy(a, 1);
    rp_axes3d_cylinder(a, 7, 0, 5, 0, 5, rp_rgb(0.45, 0.45, 0.5), "cylinder");
    rp_axes3d_line(a, x, y, z, N, rp_line_style(0, RP_SOLID), "path");
    assert_int_equal(draw_and_compare(f, 400, 300, "oblique3d"), 0);
}

static void test_equal_ellipses(void **state)
{
    (void)state;
    double px[5] = {1.0, 1.5, 2.2, 2.0, 1.2}, py[5] = {0.1, 0.6, 0.2, -0.4, -0.3};
    rp_fig *f = rp_fig_new(1, 1);
    rp_axes *ax = rp_fig_axes(f, 0);
    rp_axes_xlabel(ax, "x (m)");
    rp_axes_ylabel(ax, "y (m)");
    rp_axes_equal(ax, 1);
    rp_style st = rp_line_style(0, RP_SOLID);
    st.fill = 1;
    rp_axes_scatter(ax, px, py, 5, RP_MARK_CIRCLE, rp_cycle(0), 4, "landing points");
    rp_axes_ellipse(ax, 1.6, 0.0, 0.8, 0.45, 30, st, "fitted ellipse");
    rp_style ar = rp_line_style(7, RP_SOLID);
    ar.width = 0.8;
    rp_axes_arrow(ax, 0, 0, 0.6, 0, ar, "wind");
    rp_axes_text(ax, 0, -0.1, "start", 8, RP_CENTER, RP_TOP);
    assert_int_equal(draw_and_compare(f, 360, 260, "ellipses"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lines),
        cmocka_unit_test(test_heatmap),
        cmocka_unit_test(test_oblique3d),
        cmocka_unit_test(test_equal_ellipses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
