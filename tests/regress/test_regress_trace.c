/* test_regress_trace.c - the golden files and the event-aligned trace
 * comparator (regress/rg_trace.c), on analytic traces. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rg_trace.h"

#define DT 0.002
#define NR 1000 /* 2 s */

/* a landing: touchdown at 0.5 s, an impact peak of the normal force at
 * 0.52 s (10 ms wide), a bounce from 0.56 s, stick at 0.8 s, rest at 1.6 s;
 * shift moves all of it later */
static void make_run(double shift, rc_trace_row *rows, rc_contact_event *ev, size_t *nev)
{
    for (int i = 0; i < NR; i++) {
        double t = i * DT, u = t - shift;
        rc_trace_row *r = &rows[i];
        memset(r, 0, sizeof *r);
        r->t_s = t;
        double z = (u - 0.52) / 0.01;
        r->v[RC_TR_NORMAL_N] = 10 * exp(-z * z) + (u > 0.5 ? 0.9 : 0);
        r->v[RC_TR_CONTACTS] = u > 0.5 ? 20 : 0;
        r->v[RC_TR_STICK] = u > 0.8 ? 20 : 0;
        r->v[RC_TR_SLIP] = u > 0.5 && u <= 0.8 ? 20 : 0;
        r->v[RC_TR_PEN_MM] = 5 * exp(-z * z);
        r->v[RC_TR_HEIGHT_M] =
            0.05 + (u < 0.5 ? 0.5 * 9.81 * (0.5 - u) * (0.5 - u) : 0.01 * exp(-(u - 0.5) * 4));
        r->v[RC_TR_TILT_DEG] = 10 * exp(-u) * cos(12 * u);
        r->v[RC_TR_X_M] = 0.3 * u;
        r->v[RC_TR_SPEED_MPS] = fabs(cos(3 * u));
        r->v[RC_TR_RATE_DPS] = 50 * fabs(sin(5 * u));
        r->quat[0] = 1;
        r->z_m = -r->v[RC_TR_HEIGHT_M];
    }
    const rc_contact_event e[5] = {{RC_EV_TOUCHDOWN, 1, 0.5 + shift, 2.0},
                                   {RC_EV_MAX_PENETRATION, 1, 0.52 + shift, 0.005},
                                   {RC_EV_LIFTOFF, 1, 0.56 + shift, 0},
                                   {RC_EV_STICK, 1, 0.8 + shift, 0},
                                   {RC_EV_REST, 1, 1.6 + shift, 0}};
    memcpy(ev, e, sizeof e);
    *nev = 5;
}

static rc_trace_row g_rows[NR], a_rows[NR];
static rc_contact_event g_ev[8], a_ev[8];
static size_t g_nev, a_nev;

static void golden_of(rg_golden *g)
{
    make_run(0, g_rows, g_ev, &g_nev);
    rg_golden_defaults(g, "synthetic", g_ev, g_nev);
    g->trace_hz = 200;
    g->window[0] = 0.4;
    g->window[1] = 1.8;
    assert_int_equal(rg_golden_set_traces(g, g_rows, NR), 0);
    assert_int_equal(g->n_events, 5);
}

static const rg_event_result *event_result(const rg_trace_result *r, const char *label)
{
    for (int i = 0; i < r->n_events; i++)
        if (!strcmp(r->ev[i].label, label))
            return &r->ev[i];
    return NULL;
}

static void test_identical_and_within_tolerance(void **state)
{
    (void)state;
    rg_golden g;
    golden_of(&g);
    rg_trace_result r;
    make_run(0, a_rows, a_ev, &a_nev);
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_true(r.pass);
    /* every quantity moved by 80 % of its tolerance still passes */
    for (int i = 0; i < NR; i++)
        for (int q = 0; q < RC_TR_COUNT; q++)
            a_rows[i].v[q] +=
                0.8 * (g.tol[q].abs + g.tol[q].rel * fabs(a_rows[i].v[q])) / (1 + g.tol[q].rel);
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_true(r.pass);
    for (int q = 0; q < RC_TR_COUNT; q++)
        assert_int_equal(r.q[q].n_fail, 0);
    rg_golden_free(&g);
}

static void test_value_beyond_tolerance_names_quantity(void **state)
{
    (void)state;
    rg_golden g;
    golden_of(&g);
    make_run(0, a_rows, a_ev, &a_nev);
    for (int i = 0; i < NR; i++)
        if (a_rows[i].t_s > 1.0 && a_rows[i].t_s < 1.2)
            a_rows[i].v[RC_TR_TILT_DEG] += 3; /* tolerance 1 deg + 5 % */
    rg_trace_result r;
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_false(r.pass);
    for (int q = 0; q < RC_TR_COUNT; q++)
        if (q != RC_TR_TILT_DEG)
            assert_int_equal(r.q[q].n_fail, 0);
    assert_true(r.q[RC_TR_TILT_DEG].n_fail > 30 && r.q[RC_TR_TILT_DEG].n_fail < 45);
    assert_true(r.q[RC_TR_TILT_DEG].worst_t > 1.0 && r.q[RC_TR_TILT_DEG].worst_t < 1.2);
    assert_true(fabs(r.q[RC_TR_TILT_DEG].worst_actual - r.q[RC_TR_TILT_DEG].worst_expected - 3) <
                0.05);
    rg_golden_free(&g);
}

/* A small shift of the whole landing is reported on the touchdown only: the
 * traces, aligned on the events, still pass (without the alignment the
 * 10 ms-wide impact peak would fail). */
static void test_time_shift_is_aligned(void **state)
{
    (void)state;
    rg_golden g;
    golden_of(&g);
    make_run(0.003, a_rows, a_ev, &a_nev);
    rg_trace_result r;
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_true(r.pass);
    const rg_event_result *td = event_result(&r, "touchdown");
    assert_non_null(td);
    assert_true(fabs(td->t_actual - td->t_expected - 0.003) < 1e-9);
    assert_true(fabs(rg_warp(&r, 0.52) - 0.523) < 1e-9);
    /* 10 ms: beyond the touchdown's 4 ms; no cascade into the traces */
    make_run(0.010, a_rows, a_ev, &a_nev);
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_false(r.pass);
    td = event_result(&r, "touchdown");
    assert_false(td->time_ok);
    for (int i = 0; i < r.n_events; i++)
        if (strcmp(r.ev[i].label, "touchdown"))
            assert_true(r.ev[i].time_ok);
    for (int q = 0; q < RC_TR_COUNT; q++)
        assert_int_equal(r.q[q].n_fail, 0);
    /* the same shift with the events ignored would fail the impact peak */
    rg_golden g2 = g;
    g2.n_events = 0;
    rg_compare_traces(&g2, a_rows, NR, a_ev, a_nev, &r);
    assert_true(r.q[RC_TR_NORMAL_N].n_fail > 0);
    rg_golden_free(&g);
}

static void test_shifted_event_fails_and_is_named(void **state)
{
    (void)state;
    rg_golden g;
    golden_of(&g);
    make_run(0, a_rows, a_ev, &a_nev);
    for (size_t i = 0; i < a_nev; i++)
        if (a_ev[i].kind == RC_EV_LIFTOFF)
            a_ev[i].t_s += 0.02; /* allowed 6 ms + 2 % of 60 ms */
    rg_trace_result r;
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_false(r.pass);
    const rg_event_result *lo = event_result(&r, "liftoff");
    assert_non_null(lo);
    assert_false(lo->time_ok);
    assert_true(fabs(lo->t_allowed - (0.006 + 0.02 * 0.06)) < 1e-12);
    assert_true(event_result(&r, "touchdown")->time_ok);
    assert_true(event_result(&r, "rest")->time_ok);
    /* a missing event fails too */
    a_nev = 4; /* drops rest */
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_false(event_result(&r, "rest")->found);
    /* a deeper penetration fails on its value */
    make_run(0, a_rows, a_ev, &a_nev);
    a_ev[1].value = 0.006; /* 0.005 golden, 0.2 mm + 5 % allowed */
    rg_compare_traces(&g, a_rows, NR, a_ev, a_nev, &r);
    assert_false(r.pass);
    assert_false(event_result(&r, "max_penetration")->value_ok);
    assert_true(event_result(&r, "max_penetration")->time_ok);
    rg_golden_free(&g);
}

static void test_golden_files(void **state)
{
    (void)state;
    rg_golden g, h;
    golden_of(&g);
    char dir[512], err[1024];
    snprintf(dir, sizeof dir, "%s/golden_rt", RG_TEST_TMP);
    mkdir(dir, 0777);
    assert_int_equal(rg_golden_save(&g, dir, err, sizeof err), 0);
    assert_int_equal(rg_golden_load(&h, dir, err, sizeof err), 0);
    assert_string_equal(h.scene, "synthetic");
    assert_int_equal(h.n_events, g.n_events);
    assert_int_equal(h.n_images, g.n_images);
    assert_int_equal((int)h.n_rows, (int)g.n_rows);
    assert_true(fabs(h.ev[1].value - 0.005) < 1e-9);
    for (size_t i = 0; i < h.n_rows; i++)
        assert_true(fabs(h.rows[i].v[RC_TR_NORMAL_N] - g.rows[i].v[RC_TR_NORMAL_N]) <=
                    1e-5 * fabs(g.rows[i].v[RC_TR_NORMAL_N]) + 1e-9);
    /* the reloaded golden passes its own run */
    rg_trace_result r;
    make_run(0, a_rows, a_ev, &a_nev);
    rg_compare_traces(&h, a_rows, NR, a_ev, a_nev, &r);
    assert_true(r.pass);
    rg_golden_free(&h);
    /* no golden: 1; a bad one: a message naming the file and the key */
    char none[600];
    snprintf(none, sizeof none, "%s/none", dir);
    assert_int_equal(rg_golden_load(&h, none, err, sizeof err), 1);
    char path[600];
    snprintf(path, sizeof path, "%s/golden.json", dir);
    FILE *fp = fopen(path, "w");
    fputs(
        "{\"format\": 1, \"scene\": \"s\", \"trace_hz\": 100, \"window_s\": [0, 1], \"slack_s\": 0,"
        " \"tolerances\": {}}",
        fp);
    fclose(fp);
    assert_int_equal(rg_golden_load(&h, dir, err, sizeof err), -1);
    assert_non_null(strstr(err, "golden.json"));
    assert_non_null(strstr(err, "tolerances.contacts"));
    rg_golden_free(&g);
}

static void test_labels(void **state)
{
    (void)state;
    int k, i;
    assert_int_equal(rg_event_label_parse("stick#3", &k, &i), 0);
    assert_int_equal(k, RC_EV_STICK);
    assert_int_equal(i, 3);
    assert_int_equal(rg_event_label_parse("rest", &k, &i), 0);
    assert_int_equal(i, 1);
    assert_int_equal(rg_event_label_parse("bounce", &k, &i), -1);
    assert_int_equal(rg_event_label_parse("stick#0", &k, &i), -1);
    char b[64];
    rg_event_label(RC_EV_LIFTOFF, 2, b, sizeof b);
    assert_string_equal(b, "liftoff#2");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical_and_within_tolerance),
        cmocka_unit_test(test_value_beyond_tolerance_names_quantity),
        cmocka_unit_test(test_time_shift_is_aligned),
        cmocka_unit_test(test_shifted_event_fails_and_is_named),
        cmocka_unit_test(test_golden_files),
        cmocka_unit_test(test_labels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
