/* test_trace.c - the runs' samples in memory (calib_internal.h): the trace
 * holds exactly the samples of history.csv at full precision, each case of a
 * pool its own whatever the thread count, and the flight windows of
 * rc_calib_hops on a hand-made trace. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "calib_internal.h"
#include "rc_csv.h"

/* two hops, flights [1, 2] and [5, 6] s; samples every 0.25 s with u = t,
 * pitch = 10 - (t - 1.5)^2 (its flight-1 minimum at both ends), climbing
 * (vz < 0) before 1.5 s and before 5.5 s */
static void hops_windows(void **st)
{
    (void)st;
    rc_trace tr = {0};
    rc_trace_pt pt[29];
    for (int k = 0; k < 29; k++) {
        double t = 0.25 * k;
        pt[k] = (rc_trace_pt){
            t, t, 10 - (t - 1.5) * (t - 1.5), (t < 1.5 || (t > 4 && t < 5.5)) ? -1 : 1, 0, 1, 0};
    }
    tr.pt = pt;
    tr.n = tr.cap = 29;
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    sum.n_hops = 2;
    sum.hop[0].touchdown_t_s = 2.0;
    sum.hop[0].flight_time_s = 1.0;
    sum.hop[1].touchdown_t_s = 6.0;
    sum.hop[1].flight_time_s = 1.0;
    rc_hist_hop h[3];
    rc_calib_hops(&tr, &sum, h, 3);
    assert_true(h[0].ok && h[1].ok);
    assert_true(h[0].u_min_flight == 1.0 && h[0].u_max_flight == 2.0); /* both ends inside */
    assert_true(h[0].u_touchdown == 2.0 && h[0].u_max_climb == 1.25);
    assert_true(h[0].pitch_max_flight == 10 && h[0].pitch_min_flight == 9.75);
    assert_true(h[0].pitch_touchdown == 9.75);
    assert_true(h[1].u_min_flight == 5.0 && h[1].u_max_flight == 6.0);
    assert_true(h[1].u_touchdown == 6.0 && h[1].u_max_climb == 5.25);
    /* a hop the summary does not have: no sample, NaN at touchdown */
    assert_false(h[2].ok);
    assert_true(isnan(h[2].u_touchdown) && isnan(h[2].pitch_touchdown));
}

static rc_scene *short_scene(void)
{
    char path[1024];
    rc_error err = {0};
    snprintf(path, sizeof path, "%s/scenes/system1.yaml", RC_SOURCE_DIR);
    rc_scene *s = rc_scene_load(path, &err);
    assert_non_null(s);
    assert_int_equal(rc_scene_set(s, "sim.t_end_s", "3.5", &err), 0); /* settle, pulse, flight */
    return s;
}

/* the trace is history.csv's samples: same rows, and each value printed as
 * the file prints it (%.9g) gives the file's text */
static void trace_is_history(void **st)
{
    (void)st;
    char dir[1024], path[1100];
    snprintf(dir, sizeof dir, "%s/trace_run", RC_WORK_DIR);
    rc_case_run c;
    memset(&c, 0, sizeof c);
    c.scene = short_scene();
    c.trace = 1;
    c.opt.out_dir = dir;
    c.opt.write_history = 1;
    c.opt.history_hz = 1000;
    c.opt.quiet = 1;
    rc_error err = {0};
    assert_int_equal(rc_calib_run_many(&c, 1, 1, &err), 0);
    assert_int_equal(c.rc, 0);
    assert_true(c.tr.n > 1000);
    snprintf(path, sizeof path, "%s/history.csv", dir);
    rc_csv h;
    char e[1024];
    if (rc_csv_load(&h, path, 0, e, sizeof e))
        fail_msg("%s", e);
    static const char *names[7] = {
        "t_s", "u_mps", "theta_deg", "vz_mps", "rotor_speed_rpm", "ground_effect", "powered"};
    int col[7];
    for (int j = 0; j < 7; j++) {
        col[j] = rc_csv_col(&h, names[j]);
        assert_true(col[j] >= 0);
    }
    size_t row = 0;
    int powered = 0;
    for (; row < h.nrows; row++) {
        assert_true(row < c.tr.n);
        const rc_trace_pt *p = &c.tr.pt[row];
        double v[7] = {p->t_s,           p->u_mps,  p->theta_deg, p->vz_mps, p->rotor_speed_rpm,
                       p->ground_effect, p->powered};
        powered += p->powered;
        for (int j = 0; j < 7; j++) {
            const char *t = rc_csv_str(&h, row, col[j]);
            char want[64];
            snprintf(want, sizeof want, j == 6 ? "%.0f" : "%.9g", v[j]);
            if (strcmp(t, want))
                fprintf(stderr, "row %zu %s: file %s, trace %s\n", row + 1, names[j], t, want);
            assert_string_equal(t, want);
        }
    }
    rc_csv_free(&h);
    assert_int_equal(row, c.tr.n);
    assert_true(powered > 100); /* the pulse is in it */
    rc_calib_trace_free(&c.tr);
    assert_null(c.tr.pt);
    rc_scene_free(c.scene);
}

/* each case of the pool records into its own trace: three runs of one scene
 * on two threads give the one-thread run's samples, bit for bit */
static void trace_per_case(void **st)
{
    (void)st;
    rc_case_run c[4];
    memset(c, 0, sizeof c);
    for (int i = 0; i < 4; i++) {
        c[i].scene = short_scene();
        c[i].trace = 1;
        c[i].opt.quiet = 1;
    }
    rc_error err = {0};
    assert_int_equal(rc_calib_run_many(c, 1, 1, &err), 0);
    assert_int_equal(rc_calib_run_many(c + 1, 3, 2, &err), 0);
    for (int i = 0; i < 4; i++) {
        assert_int_equal(c[i].rc, 0);
        assert_int_equal(c[i].tr.n, c[0].tr.n);
        /* field by field: the padding after `powered` is not the run's */
        for (size_t k = 0; k < c[0].tr.n; k++) {
            const rc_trace_pt *a = &c[i].tr.pt[k], *b = &c[0].tr.pt[k];
            assert_memory_equal(&a->t_s, &b->t_s, offsetof(rc_trace_pt, powered));
            assert_int_equal(a->powered, b->powered);
        }
        assert_memory_equal(&c[i].sum, &c[0].sum, offsetof(rc_summary, wall_time_s));
    }
    for (int i = 0; i < 4; i++) {
        rc_calib_trace_free(&c[i].tr);
        rc_scene_free(c[i].scene);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hops_windows),
        cmocka_unit_test(trace_is_history),
        cmocka_unit_test(trace_per_case),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
