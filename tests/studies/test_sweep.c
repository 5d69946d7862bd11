/* test_sweep.c - the sweep runner: identical bytes for any --jobs, error rows,
 * cache hits and resume after an interrupted sweep. */
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "studies.h"
#include "sweep_internal.h"
#include "../common/test_file.h"

/* dir/name read whole; the test fails when it cannot be read */
static char *slurp_in(const char *dir, const char *name)
{
    char p[2100];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    char *t = test_slurp(p, NULL);
    if (!t)
        fail_msg("cannot read %s", p);
    return t;
}

static void rm_rf(const char *dir)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "rm -rf '%.2000s'", dir);
    assert_int_equal(system(cmd), 0);
}

static size_t count_files(const char *dir)
{
    DIR *d = opendir(dir);
    size_t n = 0;
    if (!d)
        return 0;
    for (struct dirent *e; (e = readdir(d));)
        if (strstr(e->d_name, ".sum") && !strstr(e->d_name, ".tmp"))
            n++;
    closedir(d);
    return n;
}

static size_t count(const char *s, const char *needle)
{
    size_t n = 0;
    for (const char *p = s; (p = strstr(p, needle)); p++)
        n++;
    return n;
}

static rc_study *load(const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/tests/studies/data/%s", RC_SOURCE_DIR, name);
    rc_error err = {0};
    rc_study *st = rc_study_load(path, &err);
    if (!st)
        fail_msg("%s", err.msg);
    return st;
}

/* tests/studies/data/NAME does not load: an input error whose message holds
 * needle */
static void expect_load_error(const char *name, const char *needle)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/tests/studies/data/%s", RC_SOURCE_DIR, name);
    rc_error err = {0};
    assert_null(rc_study_load(path, &err));
    assert_int_equal(err.code, RC_ERR_INPUT);
    if (!strstr(err.msg, needle))
        fail_msg("%s: \"%s\" does not say \"%s\"", name, err.msg, needle);
}

static int run(const rc_study *st, const char *dir, int jobs, int cache, long max_new)
{
    rc_sweep_options o = {
        .jobs = jobs, .out_dir = dir, .use_cache = cache, .max_new = max_new, .progress = -1};
    rc_error err = {0};
    return rc_sweep_run(st, &o, &err);
}

static void test_expansion(void **state)
{
    (void)state;
    rc_study *st = load("tiny.yaml");
    assert_int_equal(rc_study_n_cases(st), 6);
    assert_int_equal(rc_study_n_keys(st), 2);
    assert_string_equal(rc_study_key(st, 0), "rotor.speed_rpm");
    assert_string_equal(rc_study_value(st, 0, 0), "2500"); /* first key slowest */
    assert_string_equal(rc_study_value(st, 2, 1), "999");
    assert_string_equal(rc_study_value(st, 3, 0), "3500");
    assert_string_equal(rc_study_value(st, 3, 1), "250");
    rc_study_free(st);
    st = load("medium.yaml");
    assert_int_equal(rc_study_n_cases(st), 24);
    assert_string_equal(rc_study_value(st, 22, 0), "3600");
    rc_study_free(st);
}

/* Studies that do not load: each an input error that says what is wrong. */
static void test_bad_studies(void **state)
{
    (void)state;
    static const char *const bad[][2] = {
        {"bad_key.yaml", "bad_key.yaml:4: rotor.no_such_key:"}, /* with file and line */
        {"dup_ellipses.yaml", "ellipses.name"},                 /* two sets of one name */
        {"relative_bad.yaml", "xFACTOR"},                       /* a bare x */
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        expect_load_error(bad[i][0], bad[i][1]);
}

/* The study run twice from scratch, into RC_WORK_DIR/NA with JA jobs and
 * RC_WORK_DIR/NB with JB jobs (A and B: 2048 bytes each). */
static void run_pair(const rc_study *st, const char *na, int ja, char *a, const char *nb, int jb,
                     char *b)
{
    snprintf(a, 2048, "%s/%s", RC_WORK_DIR, na);
    snprintf(b, 2048, "%s/%s", RC_WORK_DIR, nb);
    rm_rf(a);
    rm_rf(b);
    assert_int_equal(run(st, a, ja, 0, 0), RC_OK);
    assert_int_equal(run(st, b, jb, 0, 0), RC_OK);
}

static void test_jobs_identical_and_errors(void **state)
{
    (void)state;
    rc_study *st = load("tiny.yaml");
    char a[2048], b[2048];
    run_pair(st, "sweep_j1", 1, a, "sweep_j2", 2, b);
    const char *files[] = {"results.csv", "derived.csv"};
    for (int i = 0; i < 2; i++) {
        char *ta = slurp_in(a, files[i]), *tb = slurp_in(b, files[i]);
        assert_string_equal(ta, tb);
        if (i == 0) {
            /* header by name, 4 ok rows, 2 error rows with the message */
            assert_true(strncmp(ta, "case,rotor.speed_rpm,vehicle.battery_mAh,status,error,", 54) ==
                        0);
            assert_int_equal(count(ta, ",ok,"), 4);
            assert_int_equal(count(ta, ",999,error,"), 2);
            assert_non_null(strstr(ta, "\n2,2500,999,error,"));
            assert_non_null(strstr(ta, "\n5,3500,999,error,"));
            assert_non_null(strstr(ta, "\n3,3500,250,ok,,"));
            /* the class column holds the class's name: the four ok cases hop */
            assert_non_null(strstr(ta, ",class,"));
            assert_int_equal(count(ta, ",hop,"), 4);
        }
        free(ta);
        free(tb);
    }
    rc_study_free(st);
}

static void test_cache_and_resume(void **state)
{
    (void)state;
    rc_study *st = load("medium.yaml");
    char fresh[2048], resumed[2048], cache[2100], f2[2100];
    snprintf(fresh, sizeof fresh, "%s/sweep_fresh", RC_WORK_DIR);
    snprintf(resumed, sizeof resumed, "%s/sweep_resumed", RC_WORK_DIR);
    rm_rf(fresh);
    rm_rf(resumed);
    assert_int_equal(run(st, fresh, 2, 0, 0), RC_OK);
    /* interrupted after 5 new cases: no results.csv, 5 (or 6 in flight) cached */
    assert_int_equal(run(st, resumed, 1, 1, 5), RC_ERR_RUNTIME);
    snprintf(f2, sizeof f2, "%s/results.csv", resumed);
    assert_null(fopen(f2, "rb"));
    snprintf(cache, sizeof cache, "%s/cache", resumed);
    assert_int_equal(count_files(cache), 5);
    /* resume: the rest is computed, the bytes equal the fresh run */
    assert_int_equal(run(st, resumed, 2, 1, 0), RC_OK);
    assert_int_equal(count_files(cache), 24);
    char *t1 = slurp_in(fresh, "results.csv"), *t2 = slurp_in(resumed, "results.csv");
    assert_string_equal(t1, t2);
    free(t1);
    free(t2);
    /* a cache hit returns the exact numbers of a fresh run */
    rc_error err = {0};
    rc_scene *sc = rc_study_case_scene(st, 7, &err);
    assert_non_null(sc);
    rc_case_result hit, miss;
    rc_eval_scene(sc, cache, NULL, &hit);
    rc_eval_scene(sc, NULL, NULL, &miss);
    assert_true(hit.cached);
    assert_false(miss.cached);
    assert_int_equal(hit.code, miss.code);
    if (hit.code == RC_OK)
        assert_memory_equal(hit.vals, miss.vals, rc_result_n_columns() * sizeof(double));
    /* another hull file is another entry: the same vertices with another
     * comment (the same numbers), then one vertex moved (others) */
    char assets[2100], cmd[8800];
    snprintf(assets, sizeof assets, "%s/sweep_assets", RC_WORK_DIR);
    snprintf(cmd, sizeof cmd,
             "rm -rf '%s' && mkdir -p '%s' && (echo '# another copy'; cat "
             "'%s/assets/hull_contact.csv') > '%s/hull_contact.csv'",
             assets, assets, RC_SOURCE_DIR, assets);
    assert_int_equal(system(cmd), 0);
    rc_case_result copy, moved;
    rc_eval_scene(sc, cache, assets, &copy);
    assert_false(copy.cached);
    assert_int_equal(copy.code, miss.code);
    if (copy.code == RC_OK)
        assert_memory_equal(copy.vals, miss.vals, rc_result_n_columns() * sizeof(double));
    rc_case_result_clear(&copy);
    rc_eval_scene(sc, cache, assets, &copy); /* now cached under that hull */
    assert_true(copy.cached);
    snprintf(cmd, sizeof cmd, "sed -i 's/^0\\.048047617,/0.058047617,/' '%s/hull_contact.csv'",
             assets);
    assert_int_equal(system(cmd), 0);
    rc_eval_scene(sc, cache, assets, &moved);
    assert_false(moved.cached);
    rc_case_result_clear(&copy);
    rc_case_result_clear(&moved);
    /* another parameter value is another cache entry */
    assert_int_equal(rc_scene_set(sc, "rotor.speed_rpm", "2550", &err), RC_OK);
    rc_case_result other;
    rc_eval_scene(sc, cache, NULL, &other);
    assert_false(other.cached);
    rc_case_result_clear(&hit);
    rc_case_result_clear(&miss);
    rc_case_result_clear(&other);
    rc_scene_free(sc);
    rc_study_free(st);
}

/* ellipses may be a list: one file per point set (C5: rest and first
 * touchdown); each file has the one row per group with its own points. */
static void test_two_ellipse_sets(void **state)
{
    (void)state;
    rc_study *st = load("two_ellipses.yaml");
    char d[2048];
    snprintf(d, sizeof d, "%s/sweep_ellipses", RC_WORK_DIR);
    rm_rf(d);
    assert_int_equal(run(st, d, 2, 0, 0), RC_OK);
    char *a = slurp_in(d, "ellipses.csv"), *b = slurp_in(d, "ellipses_touchdown.csv");
    const char *hdr = "wind_speed_mps,n_points,center_x_m,";
    assert_true(strncmp(a, hdr, strlen(hdr)) == 0 && strncmp(b, hdr, strlen(hdr)) == 0);
    /* one group of six points in both, fitted */
    assert_non_null(strstr(a, "\n1.0,6,"));
    assert_non_null(strstr(b, "\n1.0,6,"));
    assert_null(strstr(a, "nan"));
    assert_null(strstr(b, "nan"));
    /* the touchdown points are not the rest points: the ellipses differ */
    assert_string_not_equal(a, b);
    free(a);
    free(b);
    rc_study_free(st);
}

/* xF values (set: and sweep:) are F times the base scene's value, resolved
 * to numbers when the study loads (a bare x: test_bad_studies). */
static void test_relative_values(void **state)
{
    (void)state;
    rc_study *st = load("relative.yaml");
    assert_int_equal(rc_study_n_cases(st), 3);
    assert_string_equal(rc_study_value(st, 0, 0), "1");
    assert_string_equal(rc_study_value(st, 1, 0), "2.5");
    assert_string_equal(rc_study_value(st, 2, 0), "3");
    rc_error err = {0};
    rc_scene *sc = rc_study_case_scene(st, 1, &err);
    assert_non_null(sc);
    assert_true(rc_scene_get_number(sc, "rotor.speed_rpm") == 2000); /* system 1: 4000 x 0.5 */
    assert_true(rc_scene_get_number(sc, "rotor.pulse_s") == 2.5);
    rc_scene_free(sc);
    rc_study_free(st);
}

/* The first case of each vehicle goes first (sweep_order.c), the rest in
 * case order; and the order does not change the bytes at any --jobs. */
static void test_settle_order(void **state)
{
    (void)state;
    rc_study *st = load("settle_order.yaml");
    size_t todo[6] = {0, 1, 2, 3, 4, 5};
    rc_sweep_order(st, todo, 6);
    const size_t want[6] = {0, 2, 4, 1, 3, 5};
    for (int i = 0; i < 6; i++)
        assert_int_equal(todo[i], want[i]);
    size_t part[3] = {1, 3, 5}; /* an MPI rank's share: each case leads its vehicle */
    rc_sweep_order(st, part, 3);
    assert_int_equal(part[0], 1);
    assert_int_equal(part[2], 5);
    char a[2048], b[2048];
    run_pair(st, "order_j1", 1, a, "order_j3", 3, b);
    char *ta = slurp_in(a, "results.csv"), *tb = slurp_in(b, "results.csv");
    assert_string_equal(ta, tb);
    assert_int_equal(count(ta, ",ok,"), 6);
    free(ta);
    free(tb);
    rc_study_free(st);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_expansion),
        cmocka_unit_test(test_bad_studies),
        cmocka_unit_test(test_jobs_identical_and_errors),
        cmocka_unit_test(test_settle_order),
        cmocka_unit_test(test_cache_and_resume),
        cmocka_unit_test(test_two_ellipse_sets),
        cmocka_unit_test(test_relative_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
