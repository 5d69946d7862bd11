/* test_shape.c - the committed shaped trajectories (scenes/shaping_*.yaml)
 * clear the cylinder throughout and land beyond it. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "shape.h"
#include "studies.h"

static void check(const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/scenes/%s", RC_SOURCE_DIR, name);
    rc_error err = {0};
    rc_scene *sc = rc_scene_load(path, &err);
    if (!sc)
        fail_msg("%s", err.msg);
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    rc_run_options o = {0};
    o.quiet = 1;
    int rc = rc_run(sc, &o, &sum, &err);
    if (rc != RC_OK)
        fail_msg("%s: %s", name, err.msg);
    rc_shape_geometry g;
    assert_int_equal(rc_shape_cylinder(sc, &g), 0);
    double xl = sum.hop[0].launch_x_m + sum.hop[0].range_m;
    double yl = sum.hop[0].launch_y_m + sum.hop[0].cross_range_m;
    print_message("%s: clearance %.3f m, contact %d, rest at (%.2f, %.2f), charge %.2f mAh\n", name,
                  sum.min_obstacle_clearance_m, sum.obstacle_contact, xl, yl, sum.hop[0].charge_mAh);
    assert_false(sum.obstacle_contact);
    assert_true(sum.min_obstacle_clearance_m > 0.0);
    assert_true(isfinite(sum.min_obstacle_clearance_m));
    /* at rest behind the cylinder, as seen from the launch point */
    assert_true(xl > g.x_m + g.radius_m);
    rc_scene_free(sc);
}

static void test_around(void **state)
{
    (void)state;
    check("shaping_around.yaml");
}

static void test_over(void **state)
{
    (void)state;
    check("shaping_over.yaml");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_around),
        cmocka_unit_test(test_over),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
