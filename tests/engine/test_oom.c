/* test_oom.c - a run out of memory returns RC_ERR_RUNTIME with a message
 * that says so and writes nothing that looks complete; it never crashes.
 * The program is linked with --wrap=malloc,calloc,realloc, so every
 * allocation of the engine and base libraries goes through the wrappers
 * below, which fail the one chosen allocation. */
#include "common.h"

#include "rc_base.h"

char *rc_scene_params_json(const rc_scene *s, const char *indent); /* engine/scene.c */

#include "../oom_each.h" /* the wrappers' prototypes, oom_each */

static long fail_at = -1; /* the index of the allocation that fails, -1 none */
static size_t fail_size;  /* or every allocation of this many bytes, 0 none */
static long n_alloc, n_failed;

static int fails(size_t bytes)
{
    long i = n_alloc++;
    if (i == fail_at || (fail_size && bytes == fail_size)) {
        n_failed++;
        return 1;
    }
    return 0;
}

void *__wrap_malloc(size_t n)
{
    return fails(n) ? NULL : __real_malloc(n);
}

void *__wrap_calloc(size_t k, size_t n)
{
    return fails(k * n) ? NULL : __real_calloc(k, n);
}

void *__wrap_realloc(void *p, size_t n)
{
    return fails(n) ? NULL : __real_realloc(p, n);
}

static void arm(long at, size_t size)
{
    n_alloc = n_failed = 0;
    fail_at = at;
    fail_size = size;
}

static void disarm(void)
{
    fail_at = -1;
    fail_size = 0;
}

static rc_scene *system1(void)
{
    rc_error err;
    rc_scene *s = rc_scene_load(RC_TEST_SOURCE "/scenes/system1.yaml", &err);
    if (!s)
        fail_msg("%s", err.msg);
    return s;
}

static void expect_oom(int rc, const rc_error *err, const char *what)
{
    if (rc != RC_ERR_RUNTIME || !strstr(err->msg, "out of memory"))
        fail_msg("%s: rc_run returned %d (%s); expected %d and 'out of memory'", what, rc, err->msg,
                 RC_ERR_RUNTIME);
}

/* Without files: each of the run's allocations fails in turn. */
static void test_every_allocation_fails(void **state)
{
    (void)state;
    rc_scene *s = system1();
    rc_summary sum;
    rc_error err;
    arm(-1, 0);
    assert_int_equal(rc_run(s, NULL, &sum, &err), RC_OK);
    long total = n_alloc;
    assert_true(total >= 4); /* the model, the state, the contacts, the contact index */
    for (long i = 0; i < total; i++) {
        arm(i, 0);
        int rc = rc_run(s, NULL, &sum, &err);
        disarm();
        assert_int_equal(n_failed, 1);
        char what[64];
        snprintf(what, sizeof what, "allocation %ld of %ld", i + 1, total);
        expect_oom(rc, &err, what);
    }
    rc_scene_free(s);
}

static int exists(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (fp)
        fclose(fp);
    return fp != NULL;
}

/* With all three files: the run's own buffers (the model, the state and
 * contacts, the contact index, a snapshot frame's contacts) fail one at a
 * time; the folder is left without summary.json or a temporary. */
static void test_run_buffers_fail_with_files(void **state)
{
    (void)state;
    rc_scene *s = system1();
    rc_model *m = calloc(1, sizeof *m);
    rc_error err;
    assert_int_equal(rc_model_setup(m, &s->p, rc_scene_path(s), &err), 0);
    int nmax = RC_NX_BODY + RC_NX_CONTACT * RC_MAX_CONTACTS;
    const size_t sizes[] = {sizeof(rc_model), (size_t)nmax * 8 * sizeof(double),
                            RC_MAX_CONTACTS * sizeof(rc_contact),
                            (size_t)m->nv * (size_t)m->n_faces * sizeof(int),
                            RC_MAX_CONTACTS * sizeof(rc_snap_contact)};
    free(m);
    const char *dir = test_path("oom");
    rc_run_options opt = {.out_dir = dir, .write_history = 1, .write_snapshots = 1};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        rc_summary sum;
        arm(-1, sizes[k]);
        int rc = rc_run(s, &opt, &sum, &err);
        disarm();
        char what[64];
        snprintf(what, sizeof what, "buffer %zu (%zu bytes)", k, sizes[k]);
        if (n_failed == 0)
            fail_msg("%s: no allocation of that size", what);
        expect_oom(rc, &err, what);
        static const char *const files[] = {"summary.json", "history.csv", "snapshots.rcs"};
        for (int f = 0; f < 3; f++) {
            char path[1300];
            snprintf(path, sizeof path, "%s/%s", dir, files[f]);
            if (exists(path) || rc_out_has_temporary(path))
                fail_msg("%s: the failed run left %s or a temporary of it", what, path);
        }
    }
    rc_scene_free(s);
}

static void oom_arm(long at)
{
    arm(at, 0);
}

static long oom_count(void)
{
    return n_alloc;
}

static rc_summary texts_sum; /* one null (no obstacle) for rc_summary_nulls */

static void *text(int which, void *s)
{
    switch (which) {
    case 0:
        return rc_scene_clone(s);
    case 1:
        return rc_scene_canonical(s);
    case 2:
        return rc_scene_params_json(s, "  ");
    case 3:
        return rc_summary_json(s, &texts_sum);
    default:
        return rc_summary_nulls(&texts_sum);
    }
}

/* The scene's copy and texts, and the summary's: each allocation fails in
 * turn and the function returns NULL. */
static void test_scene_and_summary_texts_fail(void **state)
{
    (void)state;
    rc_scene *s = system1();
    texts_sum.n_hops = 1;
    texts_sum.min_obstacle_clearance_m = INFINITY;
    static const char *const names[] = {"rc_scene_clone", "rc_scene_canonical",
                                        "rc_scene_params_json", "rc_summary_json",
                                        "rc_summary_nulls"};
    for (int f = 0; f < 5; f++)
        oom_each(names[f], text, f, s);
    rc_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_allocation_fails),
        cmocka_unit_test(test_run_buffers_fail_with_files),
        cmocka_unit_test(test_scene_and_summary_texts_fail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
