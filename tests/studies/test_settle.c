/* test_settle.c - a sweep's shared settle (engine/settle.c,
 * studies/settle_share.c): a run started from the kept end of an
 * earlier scene's first settle gives the same summary, bit for bit, as the
 * same scene settled afresh, for scenes with obstacles, several hops, IM
 * schedules and a tilted start; the settle key tells apart what the settle
 * depends on and only that; and the kept state is really used (a state from
 * another vehicle changes the result). */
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

static rc_scene *load(const char *name, const char *const *sets, int nsets)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/scenes/%s.yaml", RC_SOURCE_DIR, name);
    rc_error err;
    rc_scene *s = rc_scene_load(path, &err);
    if (!s)
        fail_msg("%s: %s", path, err.msg);
    for (int i = 0; i < nsets; i++)
        if (rc_scene_set_arg(s, sets[i], &err))
            fail_msg("%s: %s", sets[i], err.msg);
    return s;
}

/* everything but the wall time */
static void assert_same_summary(rc_summary *a, rc_summary *b, const char *what)
{
    a->wall_time_s = b->wall_time_s = 0;
    if (memcmp(a, b, sizeof *a) != 0)
        fail_msg("%s: the summary from the kept settle differs from a fresh settle's "
                 "(hop 1 range %.17g vs %.17g, steps %ld vs %ld)",
                 what, a->hop[0].range_m, b->hop[0].range_m, a->steps, b->steps);
}

static void run(const rc_scene *s, const rc_settled *from, rc_settled **keep, rc_summary *sum)
{
    rc_run_options o = {0};
    o.settled = from;
    o.settle_out = keep;
    rc_error err;
    memset(sum, 0, sizeof *sum);
    int rc = rc_run(s, &o, sum, &err);
    if (rc)
        fail_msg("rc_run: %s", err.msg);
}

/* a settles and keeps its end state (returned); b runs settled afresh
 * (fresh) and from a's kept state (from_a) */
static rc_settled *settle_and_share(const rc_scene *a, rc_summary *sa, const rc_scene *b,
                                    rc_summary *fresh, rc_summary *from_a)
{
    rc_settled *st = NULL;
    run(a, NULL, &st, sa);
    assert_non_null(st);
    run(b, NULL, NULL, fresh);
    run(b, st, NULL, from_a);
    return st;
}

/* scene with `donor` sets settles; scene with `taker` sets starts from it */
static void check_pair(const char *scene, const char *const *donor, int nd,
                       const char *const *taker, int nt)
{
    rc_scene *a = load(scene, donor, nd), *b = load(scene, taker, nt);
    char *ka = rc_settle_key(a), *kb = rc_settle_key(b);
    assert_non_null(ka);
    assert_string_equal(ka, kb);
    rc_summary sa, fresh, shared;
    rc_settled *st = settle_and_share(a, &sa, b, &fresh, &shared);
    assert_same_summary(&shared, &fresh, scene);
    /* the donor from its own kept state, too */
    run(a, st, NULL, &shared);
    assert_same_summary(&shared, &sa, scene);
    rc_settled_free(st);
    free(ka);
    free(kb);
    rc_scene_free(a);
    rc_scene_free(b);
}

static void test_same_bytes(void **state)
{
    (void)state;
    const char *d1[] = {"rotor.speed_rpm=3000"},
               *t1[] = {"rotor.speed_rpm=3700", "rotor.pulse_s=2.5"};
    check_pair("system1", d1, 1, t1, 2);
    check_pair("system2", d1, 1, t1, 2);
    const char *t2[] = {"rotor.pulse_s=4", "rotor.ramp_rpm_per_s=9000"};
    check_pair("jgcd_validation", NULL, 0, t2, 2);
    /* several hops, obstacles, IM schedules */
    const char *t3[] = {"rotor.thrust_coeff_N_per_rpm2=1.5e-7"};
    check_pair("hop_sequence", NULL, 0, t3, 1);
    check_pair("shaping_around", NULL, 0, t3, 1);
    /* a tilted start that rocks before it rests */
    const char *d4[] = {"sim.initial_pitch_deg=12", "sim.initial_roll_deg=-5"};
    const char *t4[] = {"sim.initial_pitch_deg=12", "sim.initial_roll_deg=-5",
                        "rotor.speed_rpm=2500"};
    check_pair("system1", d4, 2, t4, 3);
}

static void test_key(void **state)
{
    (void)state;
    const char *none[] = {"rotor.speed_rpm=3000"};
    const char *differ[][1] = {{"vehicle.im_offset_cm=3"},
                               {"wind.speed_mps=0.5"},
                               {"contact.mu=0.4"},
                               {"sim.dt_s=0.0005"},
                               {"rotor.lag_tau_s=0.1"}};
    rc_scene *a = load("system2", none, 1);
    char *ka = rc_settle_key(a);
    for (size_t i = 0; i < sizeof differ / sizeof differ[0]; i++) {
        rc_scene *b = load("system2", differ[i], 1);
        char *kb = rc_settle_key(b);
        if (!strcmp(ka, kb))
            fail_msg("%s: the settle key ignores it", differ[i][0]);
        free(kb);
        rc_scene_free(b);
    }
    free(ka);
    rc_scene_free(a);
}

static void test_kept_state_is_used(void **state)
{
    (void)state;
    /* the same hull, another IM: a different rest; started from it, system 2
     * hops differently than when it settles itself */
    const char *other[] = {"vehicle.im_offset_cm=0", "vehicle.im_mass_g=0"};
    rc_scene *a = load("system2", other, 2), *b = load("system2", NULL, 0);
    rc_summary sa, fresh, foreign;
    rc_settled *st = settle_and_share(a, &sa, b, &fresh, &foreign);
    assert_true(foreign.hop[0].range_m != fresh.hop[0].range_m ||
                foreign.hop[0].launch_pitch_deg != fresh.hop[0].launch_pitch_deg);
    /* with files the kept state is neither used nor made */
    rc_settled *none = (rc_settled *)1;
    char dir[2048];
    snprintf(dir, sizeof dir, "%s/settle_files", RC_WORK_DIR);
    rc_run_options o = {.out_dir = dir, .settled = st, .settle_out = &none};
    rc_error err;
    rc_summary withfiles;
    assert_int_equal(rc_run(b, &o, &withfiles, &err), 0);
    assert_null(none);
    assert_same_summary(&withfiles, &fresh, "with files");
    rc_settled_free(st);
    rc_scene_free(a);
    rc_scene_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_bytes),
        cmocka_unit_test(test_key),
        cmocka_unit_test(test_kept_state_is_used),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
