/* common.h - helpers shared by the engine tests (cmocka). */
#ifndef RC_TEST_COMMON_H
#define RC_TEST_COMMON_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "model.h"
#include "rotochute.h"

#define assert_near(a, b, tol)                                                                    \
    do {                                                                                          \
        double a_ = (a), b_ = (b), t_ = (tol);                                                    \
        if (!(fabs(a_ - b_) <= t_))                                                               \
            fail_msg("%s = %.10g, expected %s = %.10g within %.3g (off by %.3g)", #a, a_, #b, b_, \
                     t_, fabs(a_ - b_));                                                          \
    } while (0)

/* This test program's own temporary folder, made once under the build tree
 * (RC_TEST_TMP) so that parallel ctest runs and other users' /tmp files never
 * meet; test_path("x") is a file or folder name inside it (static storage,
 * four slots in rotation). */
static inline const char *test_path(const char *name)
{
    static char dir[1024];
    static char slot[4][1200];
    static int next;
    if (!dir[0]) {
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "mkdir -p '%s'", RC_TEST_TMP);
        if (system(cmd) != 0)
            fail_msg("cannot create %s", RC_TEST_TMP);
        snprintf(dir, sizeof dir, "%s/t_XXXXXX", RC_TEST_TMP);
        if (!mkdtemp(dir))
            fail_msg("mkdtemp %s failed", dir);
    }
    char *p = slot[next++ & 3];
    snprintf(p, sizeof slot[0], "%s/%s", dir, name);
    return p;
}

/* A scene from YAML text; fails the test on error. */
static inline rc_scene *scene_from(const char *yaml)
{
    rc_error err;
    rc_scene *s = rc_scene_load_string(yaml, "test.yaml", &err);
    if (!s)
        fail_msg("scene did not load: %s", err.msg);
    return s;
}

static inline void set_or_fail(rc_scene *s, const char *kv)
{
    rc_error err;
    if (rc_scene_set_arg(s, kv, &err))
        fail_msg("%s: %s", kv, err.msg);
}

/* Model and data for direct stepping. */
typedef struct sim {
    rc_model m;
    rc_data d;
} sim;

static inline sim *sim_new(const rc_scene *s)
{
    sim *k = calloc(1, sizeof *k);
    rc_error err;
    if (rc_model_setup(&k->m, &s->p, NULL, &err))
        fail_msg("model setup: %s", err.msg);
    rc_data_init(&k->d, &k->m);
    rc_compose_at(&k->m, &k->d, 0);
    return k;
}

static inline void sim_free(sim *k)
{
    rc_data_free(&k->d);
    free(k);
}

static inline void sim_steps(sim *k, double dt, long n)
{
    for (long i = 0; i < n; i++) {
        rc_contact_detect(&k->m, &k->d);
        rc_step(&k->m, &k->d, dt, 0);
        k->d.t += dt;
    }
}

/* Writes a flat-bottomed box hull: an n x n grid at WL bottom_wl_cm with
 * spacing_cm, plus the four top corners; returns its path. */
static inline const char *write_box_hull(const char *path, int n, double spacing_cm,
                                         double bottom_wl_cm)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "sl_m,bl_m,wl_m,part\n");
    double h = 0.5 * (n - 1) * spacing_cm;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            fprintf(fp, "%.9f,%.9f,%.9f,cushion\n", (-h + i * spacing_cm) / 100,
                    (-h + j * spacing_cm) / 100, bottom_wl_cm / 100);
    for (int c = 0; c < 4; c++)
        fprintf(fp, "%.9f,%.9f,%.9f,cage\n", (c & 1 ? h : -h) / 100, (c & 2 ? h : -h) / 100, 0.0);
    fclose(fp);
    return path;
}

#endif
