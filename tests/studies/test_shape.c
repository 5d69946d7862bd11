/* test_shape.c - the committed shaped trajectories (scenes/shaping_*.yaml)
 * clear the cylinder throughout and land beyond it. */
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "rc_csv.h"
#include "shape.h"
#include "studies.h"

/* A bundled scene (scenes/NAME); fails the test when it does not load. */
static rc_scene *bundled_scene(const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/scenes/%s", RC_SOURCE_DIR, name);
    rc_error err = {0};
    rc_scene *sc = rc_scene_load(path, &err);
    if (!sc)
        fail_msg("%s", err.msg);
    return sc;
}

static void check(const char *name)
{
    rc_scene *sc = bundled_scene(name);
    rc_error err = {0};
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
                  sum.min_obstacle_clearance_m, sum.obstacle_contact, xl, yl,
                  sum.hop[0].charge_mAh);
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

/* rc_shape_point_clearance against hand-computed distances: a cylinder of
 * radius 0.25 m and height 1.5 m at (1, 0), less the 0.2 m body sphere. */
#define NEAR(a, b) assert_true(fabs((a) - (b)) < 1e-12)
static void test_point_clearance(void **state)
{
    (void)state;
    rc_shape_geometry g = {.x_m = 1.0, .y_m = 0.0, .radius_m = 0.25, .height_m = 1.5};
    NEAR(rc_shape_point_clearance(&g, 1, 2.0, 0.0, 5.0), 1.0 - 0.25 - 0.2);
    NEAR(rc_shape_point_clearance(&g, 0, 1.0, 0.0, 2.0), 0.5 - 0.2); /* above the top */
    NEAR(rc_shape_point_clearance(&g, 0, 1.0, 0.0, 1.0),
         -0.25 - 0.2); /* inside: the side is nearer */
    NEAR(rc_shape_point_clearance(&g, 0, 1.0, 0.55, 1.9),
         0.5 - 0.2); /* by the rim: 0.3 out, 0.4 up */
    NEAR(rc_shape_point_clearance(&g, 1, 1.0, 0.55, 1.9),
         0.3 - 0.2); /* around: as if infinitely tall */
}

/* The clearance of a path, from rc_run's samples, equals the one computed
 * from the history.csv the same run writes (9 digits), row for row. */
typedef struct collect {
    rc_shape_geometry g;
    double best;
    int n;
} collect;

static void collect_sample(const rc_sample *s, void *user)
{
    collect *c = user;
    double d = rc_shape_point_clearance(&c->g, 0, s->x_m, s->y_m, s->altitude_m);
    c->best = fmin(c->best, d);
    c->n++;
}

static void test_samples_match_history(void **state)
{
    (void)state;
    rc_scene *sc = bundled_scene("shaping_over.yaml");
    rc_shape_geometry g;
    assert_int_equal(rc_shape_cylinder(sc, &g), 0);
    char dir[] = "/tmp/rc_test_shape_XXXXXX";
    assert_non_null(mkdtemp(dir));
    collect c = {g, HUGE_VAL, 0};
    rc_run_options o = {0};
    o.out_dir = dir;
    o.write_history = 1;
    o.history_hz = 50;
    o.quiet = 1;
    o.on_sample = collect_sample;
    o.user = &c;
    rc_summary sum;
    rc_error err = {0};
    if (rc_run(sc, &o, &sum, &err) != RC_OK)
        fail_msg("%s", err.msg);
    char path[256];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    rc_csv h;
    char e[1024];
    if (rc_csv_load(&h, path, 0, e, sizeof e))
        fail_msg("%s", e);
    int cx = rc_csv_col(&h, "x_m"), cy = rc_csv_col(&h, "y_m"), ca = rc_csv_col(&h, "altitude_m");
    assert_true(cx >= 0 && cy >= 0 && ca >= 0);
    double best = HUGE_VAL;
    int rows = (int)h.nrows;
    for (size_t r = 0; r < h.nrows; r++)
        best = fmin(best, rc_shape_point_clearance(&g, 0, rc_csv_num(&h, r, cx),
                                                   rc_csv_num(&h, r, cy), rc_csv_num(&h, r, ca)));
    rc_csv_free(&h);
    remove(path);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    remove(path);
    rmdir(dir);
    assert_true(rows > 100);
    assert_int_equal(c.n, rows);
    assert_float_equal(c.best, best, 1e-7);
    /* and rc_shape_fly gives the same without files */
    double d;
    assert_int_equal(rc_shape_fly(sc, &g, 0, NULL, &sum, &d, &err), RC_OK);
    assert_true(d == c.best);
    rc_scene_free(sc);
}

/* The optimiser scores candidates on 2-4 threads at once; the clearance of
 * one candidate must not depend on what the other threads fly meanwhile (it
 * once parsed history files with strtok, whose hidden state the threads
 * shared: a wrong column in about 0.2 % of header parses).  Four threads fly
 * the same scene many times, each result checked against the serial value. */
#define CLR_THREADS 4
#define CLR_CALLS 8
typedef struct clr_job {
    const rc_scene *sc;
    rc_shape_geometry g;
    double want[2];
    int bad;
} clr_job;

static void *clr_worker(void *arg)
{
    clr_job *j = arg;
    for (int i = 0; i < CLR_CALLS; i++) {
        int around = i & 1;
        rc_summary sum;
        rc_error err = {0};
        double d;
        if (rc_shape_fly(j->sc, &j->g, around, NULL, &sum, &d, &err) != RC_OK ||
            !(d == j->want[around]))
            j->bad++;
    }
    return NULL;
}

static void test_clearance_reentrant(void **state)
{
    (void)state;
    rc_scene *sc = bundled_scene("shaping_over.yaml");
    rc_shape_geometry g;
    assert_int_equal(rc_shape_cylinder(sc, &g), 0);
    rc_error err = {0};
    assert_int_equal(rc_scene_set(sc, "obstacles", "[]", &err), 0);
    assert_int_equal(rc_scene_obstacle_count(sc), 0);
    double want[2];
    rc_summary sum;
    for (int a = 0; a < 2; a++)
        assert_int_equal(rc_shape_fly(sc, &g, a, NULL, &sum, &want[a], &err), RC_OK);
    assert_true(isfinite(want[0]) && isfinite(want[1]));
    assert_true(want[0] != want[1]);
    clr_job job[CLR_THREADS];
    pthread_t th[CLR_THREADS];
    for (int t = 0; t < CLR_THREADS; t++) {
        job[t] = (clr_job){.sc = sc, .g = g, .want = {want[0], want[1]}, .bad = 0};
        assert_int_equal(pthread_create(&th[t], NULL, clr_worker, &job[t]), 0);
    }
    int bad = 0;
    for (int t = 0; t < CLR_THREADS; t++) {
        pthread_join(th[t], NULL);
        bad += job[t].bad;
    }
    rc_scene_free(sc);
    if (bad)
        fail_msg("%d of %d concurrent clearance evaluations differ from the serial value", bad,
                 CLR_THREADS * CLR_CALLS);
}

/* The scene getters that replaced parsing the canonical text: the tables
 * and the cylinder of the committed shaped scene. */
static void test_getters(void **state)
{
    (void)state;
    rc_scene *sc = bundled_scene("shaping_around.yaml");
    double a[8], b[8];
    int n = rc_scene_get_table(sc, "rotor.speed_table", a, b, 8);
    assert_int_equal(n, 3);
    assert_true(a[0] == 0 && b[0] == 0 && a[1] < a[2]);
    assert_int_equal(rc_scene_get_table(sc, "vehicle.im_azimuth_deg", a, b, 2),
                     4); /* count beyond max */
    assert_int_equal(rc_scene_get_table(sc, "vehicle.im_pitch_deg", a, b, 8), 0); /* a constant */
    assert_int_equal(rc_scene_get_table(sc, "contact.mu", a, b, 8), -1);
    assert_int_equal(rc_scene_get_table(sc, "no.such_key", a, b, 8), -1);
    rc_error err = {0};
    assert_int_equal(
        rc_scene_set(sc, "obstacles",
                     "[{type: box, center_m: [5, 0, -0.5], half_m: [0.5, 0.5, 0.5]}, "
                     "{type: cylinder, x_m: 2, y_m: -1, radius_m: 0.3, height_m: 1.2}]",
                     &err),
        0);
    assert_int_equal(rc_scene_obstacle_count(sc), 2);
    int kind;
    double p[10];
    assert_int_equal(rc_scene_get_obstacle(sc, 2, &kind, p), -1);
    rc_shape_geometry g;
    assert_int_equal(rc_shape_cylinder(sc, &g), 0); /* the second, the first cylinder */
    assert_true(g.x_m == 2 && g.y_m == -1 && g.radius_m == 0.3 && g.height_m == 1.2);
    assert_int_equal(rc_scene_set(sc, "obstacles", "[]", &err), 0);
    assert_int_equal(rc_shape_cylinder(sc, &g), -1);
    rc_scene_free(sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_point_clearance),
        cmocka_unit_test(test_getters),
        cmocka_unit_test(test_samples_match_history),
        cmocka_unit_test(test_clearance_reentrant),
        cmocka_unit_test(test_around),
        cmocka_unit_test(test_over),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
