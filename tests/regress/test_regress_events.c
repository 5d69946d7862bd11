/* test_regress_events.c - the engine's contact event log (engine/events.c)
 * against free fall, and its invariants on the contact scenes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "events.h"
#include "rotochute.h"

static rc_scene *load(const char *name, const char *const *sets, int n)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/contact/%s.yaml", RG_SOURCE_DIR, name);
    rc_error e;
    rc_scene *s = rc_scene_load(path, &e);
    if (!s)
        fail_msg("%s", e.msg);
    for (int i = 0; i < n; i++)
        if (rc_scene_set_arg(s, sets[i], &e))
            fail_msg("%s", e.msg);
    return s;
}

static const rc_contact_event *find(const rc_contact_log *l, int kind, int index)
{
    for (size_t i = 0; i < l->n_ev; i++)
        if (l->ev[i].kind == kind && l->ev[i].index == index)
            return &l->ev[i];
    return NULL;
}

/* In vacuum the lowest vertex, 5 cm up, touches at sqrt(2 h / g), the CG
 * moving at g t; horizontally it has kept 1 m/s. The entry is located inside
 * the step, so the time is far finer than the 2 ms step. */
static void test_free_fall_touchdown(void **state)
{
    (void)state;
    const char *sets[] = {"aero.rho_kgpm3=0", "sim.settle_height_cm=5", "sim.initial_vx_mps=1"};
    rc_scene *s = load("drop_upright", sets, 3);
    rc_contact_log log;
    rc_contact_log_init(&log);
    rc_run_options o = {.contact_log = &log};
    rc_summary sum;
    rc_error e;
    assert_int_equal(rc_run(s, &o, &sum, &e), 0);
    assert_int_equal(rc_contact_log_finish(&log), 0);
    const rc_contact_event *td = find(&log, RC_EV_TOUCHDOWN, 1);
    assert_non_null(td);
    double t = sqrt(2 * 0.05 / 9.81);
    assert_true(fabs(td->t_s - t) < 2e-5);
    /* the CG speed at the instant of contact */
    assert_true(fabs(td->value - hypot(9.81 * t, 1.0)) < 2e-4);
    /* before it, nothing touched: no contact rows, height falls as a parabola */
    for (size_t i = 0; i < log.n_rows && log.rows[i].t_s < td->t_s - 0.002; i++) {
        assert_int_equal((int)log.rows[i].v[RC_TR_CONTACTS], 0);
        double ti = log.rows[i].t_s;
        assert_true(fabs(log.rows[i].v[RC_TR_X_M] - ti) < 1e-9);
        assert_true(fabs((log.rows[0].v[RC_TR_HEIGHT_M] - log.rows[i].v[RC_TR_HEIGHT_M]) -
                         0.5 * 9.81 * ti * ti) < 1e-9);
    }
    rc_contact_log_free(&log);
    rc_scene_free(s);
}

/* On every contact scene: the events in time order, numbered per kind, the
 * first touchdown before everything else of the contact, rest last; the
 * rows one per step with contacts = stick + slip; and the log changes
 * nothing in the run (the same summary with and without it). */
static void test_invariants(void **state)
{
    (void)state;
    const char *scenes[] = {"drop_upright", "drop_inverted", "skid",
                            "slope_above",  "edge",          "system1_landing"};
    for (size_t k = 0; k < sizeof scenes / sizeof scenes[0]; k++) {
        rc_scene *s = load(scenes[k], NULL, 0);
        rc_contact_log log;
        rc_contact_log_init(&log);
        rc_run_options o = {.contact_log = &log}, plain = {0};
        rc_summary sum, sum0;
        rc_error e;
        assert_int_equal(rc_run(s, &o, &sum, &e), 0);
        assert_int_equal(rc_run(s, &plain, &sum0, &e), 0);
        char *j1 = rc_summary_json(s, &sum), *j0 = rc_summary_json(s, &sum0);
        assert_string_equal(j1, j0);
        free(j1);
        free(j0);
        assert_int_equal(rc_contact_log_finish(&log), 0);
        assert_true(log.n_rows > 100);
        for (size_t i = 1; i < log.n_rows; i++) {
            const rc_trace_row *r = &log.rows[i];
            assert_true(r->t_s > log.rows[i - 1].t_s);
            assert_true(r->v[RC_TR_CONTACTS] == r->v[RC_TR_STICK] + r->v[RC_TR_SLIP]);
            assert_true(r->v[RC_TR_PEN_MM] >= 0);
            assert_true(r->v[RC_TR_TILT_DEG] >= 0 && r->v[RC_TR_TILT_DEG] <= 180);
        }
        const rc_contact_event *td = find(&log, RC_EV_TOUCHDOWN, 1);
        const rc_contact_event *mp = find(&log, RC_EV_MAX_PENETRATION, 1);
        const rc_contact_event *rest = find(&log, RC_EV_REST, 1);
        assert_non_null(td);
        assert_non_null(mp);
        assert_non_null(rest);
        assert_true(mp->t_s >= td->t_s && mp->value > 0 && mp->value < 0.05);
        assert_true(rest->t_s > mp->t_s);
        int count[RC_EV_COUNT] = {0};
        for (size_t i = 0; i < log.n_ev; i++) {
            const rc_contact_event *ev = &log.ev[i];
            if (i > 0)
                assert_true(ev->t_s >= log.ev[i - 1].t_s);
            assert_int_equal(ev->index, ++count[ev->kind]);
            if (ev->kind != RC_EV_TOUCHDOWN || ev->index > 1)
                assert_true(ev->t_s >= td->t_s);
            /* no deeper vertex in the rows than the event says */
        }
        for (size_t i = 0; i < log.n_rows; i++)
            if (log.rows[i].t_s >= td->t_s)
                assert_true(log.rows[i].v[RC_TR_PEN_MM] <= mp->value * 1e3 + 1e-9);
        /* a bounce is a liftoff between two touchdowns */
        const rc_contact_event *lo = find(&log, RC_EV_LIFTOFF, 1),
                               *td2 = find(&log, RC_EV_TOUCHDOWN, 2);
        if (lo)
            assert_true(td2 && lo->t_s > td->t_s && td2->t_s > lo->t_s);
        assert_int_equal(count[RC_EV_REST], 1);
        assert_int_equal(count[RC_EV_MAX_PENETRATION], 1);
        rc_contact_log_free(&log);
        rc_scene_free(s);
    }
}

static void test_names(void **state)
{
    (void)state;
    for (int k = 0; k < RC_EV_COUNT; k++)
        assert_int_equal(rc_event_kind_parse(rc_event_kind_name(k)), k);
    assert_int_equal(rc_event_kind_parse("bounce"), -1);
    assert_string_equal(rc_trace_name(RC_TR_NORMAL_N), "normal_N");
    assert_string_equal(rc_trace_unit(RC_TR_PEN_MM), "mm");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_free_fall_touchdown),
        cmocka_unit_test(test_invariants),
        cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
