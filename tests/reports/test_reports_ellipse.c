/* test_reports_ellipse.c - a drawn ellipse lies where its fitted parameters
 * say: pixels on the parametric boundary are ink, pixels well inside and
 * outside are paper, on equal and unequal axis scales. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "rp_plot.h"
#include "rp_test_util.h"

static int dark_near(cairo_surface_t *img, double X, double Y, int r)
{
    int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    int stride = cairo_image_surface_get_stride(img);
    const unsigned char *d = cairo_image_surface_get_data(img);
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            int x = (int)floor(X) + dx, y = (int)floor(Y) + dy;
            if (x < 0 || y < 0 || x >= w || y >= h)
                continue;
            const unsigned char *p = d + (size_t)y * (size_t)stride + 4 * (size_t)x;
            if (p[0] < 170 && p[1] < 170 && p[2] < 170) /* ink (BGRx), antialiased */
                return 1;
        }
    return 0;
}

static void check(int equal, double cx, double cy, double a, double b, double ang_deg)
{
    rp_fig *f = rp_fig_new(1, 1);
    rp_axes *ax = rp_fig_axes(f, 0);
    rp_axes_grid(ax, 0);
    rp_axes_equal(ax, equal);
    rp_axes_xlim(ax, cx - 2 * a, cx + 2 * a);
    rp_axes_ylim(ax, cy - 1.5 * a, cy + 1.5 * a);
    rp_style st;
    memset(&st, 0, sizeof st);
    st.color = rp_rgb(0, 0, 0);
    st.width = 1.0;
    rp_axes_ellipse(ax, cx, cy, a, b, ang_deg, st, NULL);
    cairo_t *cr;
    cairo_surface_t *img = rp_test_canvas(400, 300, &cr);
    rp_fig_draw(f, cr, 0, 0, 400, 300);
    cairo_surface_flush(img);
    double th = ang_deg * 3.14159265358979323846 / 180;
    for (int k = 0; k < 72; k++) {
        double t = 2 * 3.14159265358979323846 * k / 72;
        for (int pass = 0; pass < 3; pass++) {
            double s = pass == 0 ? 1.0 : pass == 1 ? 0.75 : 1.25;
            double ex = cx + s * (a * cos(t) * cos(th) - b * sin(t) * sin(th));
            double ey = cy + s * (a * cos(t) * sin(th) + b * sin(t) * cos(th));
            double X, Y;
            assert_int_equal(rp_axes_data_to_device(ax, ex, ey, &X, &Y), 0);
            if (pass == 0) {
                if (!dark_near(img, X, Y, 1))
                    fail_msg("no ink on the boundary at t=%d deg (%.1f, %.1f)", k * 5, X, Y);
            } else if (dark_near(img, X, Y, 0)) {
                fail_msg("ink at %.2f x the radius, t=%d deg (%.1f, %.1f)", s, k * 5, X, Y);
            }
        }
    }
    cairo_destroy(cr);
    cairo_surface_destroy(img);
    rp_fig_free(f);
}

static void test_equal_axes(void **state)
{
    (void)state;
    check(1, 1.2, -0.4, 2.0, 0.9, 35);
}

static void test_unequal_axes(void **state)
{
    (void)state;
    check(0, -3.0, 2.0, 1.5, 0.5, -60);
    check(0, 0.0, 0.0, 1.0, 1.0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_equal_axes),
        cmocka_unit_test(test_unequal_axes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
