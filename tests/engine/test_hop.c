/* Hop detection, classes and the figures of merit of one hop (engine/hop.c,
 * docs/model.md "Settle, rest and hops"), checked against the history the
 * same run writes and against symmetry. */
#include <unistd.h>

#include "common.h"
#include "rc_csv.h"

/* The thrust law the cases below were chosen with (engine 3's fit), pinned so
 * that a recalibration does not move them across class boundaries. */
static const char *const pinned[] = {"rotor.thrust_coeff_N_per_rpm2=1.41923e-07",
                                     "rotor.ge_gain=0.472391", "rotor.ge_length=1.80482",
                                     "rotor.ge_model=exp", NULL};

static rc_scene *system_scene(const char *file, const char *const *sets)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/%s", RC_TEST_SOURCE, file);
    rc_error err;
    rc_scene *s = rc_scene_load(path, &err);
    if (!s)
        fail_msg("%s: %s", path, err.msg);
    for (const char *const *k = pinned; *k; k++)
        set_or_fail(s, *k);
    for (; sets && *sets; sets++)
        set_or_fail(s, *sets);
    return s;
}

static void run_to(const rc_scene *s, const char *dir, rc_summary *sum)
{
    rc_run_options opt = {0};
    opt.out_dir = dir;
    opt.write_history = dir != NULL;
    opt.history_hz = 500; /* every 2 ms step */
    opt.quiet = 1;
    rc_error err;
    if (rc_run(s, &opt, sum, &err))
        fail_msg("run: %s", err.msg);
}

/* The airborne intervals (no loaded contact) of history.csv after t_on. */
typedef struct interval {
    double t0, t1;
} interval;

static int airborne_intervals(const char *dir, double t_on, interval *iv, int max)
{
    char path[1100], err[1024];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    rc_csv h;
    if (rc_csv_load(&h, path, 0, err, sizeof err))
        fail_msg("%s", err);
    int ct = rc_csv_col(&h, "t_s"), cn = rc_csv_col(&h, "n_contacts");
    assert_true(ct >= 0 && cn > 0);
    int n = 0, air = 0;
    for (size_t r = 0; r < h.nrows && n < max; r++) {
        double t = rc_csv_num(&h, r, ct);
        int loaded = rc_csv_num(&h, r, cn) > 0;
        if (t < t_on)
            continue;
        if (!loaded && !air) {
            iv[n].t0 = t;
            air = 1;
        } else if (loaded && air) {
            iv[n++].t1 = t;
            air = 0;
        }
    }
    rc_csv_free(&h);
    return n;
}

/* A weak hop at 2200 r/min (system 2, 1 s pulse, 10 g IM 6 cm forward): the
 * contacts first unload for under 50 ms as the thrust builds up (the CG rises
 * by half a millimetre), then the vehicle flies.  Lift-off is the start of the
 * first airborne interval of at least sim.liftoff_min_s, touchdown its end. */
static void test_weak_hop_measured(void **state)
{
    (void)state;
    const char *sets[] = {"rotor.speed_rpm=2200",    "rotor.pulse_s=1",
                          "vehicle.im_mass_g=10",    "vehicle.im_offset_cm=6",
                          "vehicle.battery_mAh=250", NULL};
    rc_scene *s = system_scene("system2.yaml", sets);
    char dir[] = "/tmp/rc_test_hop_XXXXXX";
    assert_non_null(mkdtemp(dir));
    rc_summary sum;
    run_to(s, dir, &sum);
    const rc_hop_summary *h = &sum.hop[0];
    interval iv[64];
    int n = airborne_intervals(dir, h->t_on_s, iv, 64);
    assert_true(n >= 2);
    int first_long = -1;
    for (int i = 0; i < n && first_long < 0; i++)
        if (iv[i].t1 - iv[i].t0 >= s->p.liftoff_min_s)
            first_long = i;
    assert_true(first_long >= 1); /* a short unloading came first */
    assert_int_equal(h->class_, RC_CLASS_HOP);
    /* history rows are the step ends: the located instants lie within a step before */
    assert_true(h->t_liftoff_s > iv[first_long].t0 - 0.002 - 1e-9 &&
                h->t_liftoff_s <= iv[first_long].t0);
    assert_true(h->touchdown_t_s > iv[first_long].t1 - 0.002 - 1e-9 &&
                h->touchdown_t_s <= iv[first_long].t1);
    assert_near(h->flight_time_s, h->touchdown_t_s - h->t_liftoff_s, 1e-12);
    assert_true(h->flight_time_s >= s->p.liftoff_min_s);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
    rc_scene_free(s);
}

/* Below hover nothing flies; a little above it the vehicle slides along the
 * ground; the 2200 r/min case above hops; with a long pulse just above the
 * slide it flips over under power. */
static void test_classes(void **state)
{
    (void)state;
    static const struct {
        const char *speed, *pulse;
        int cls;
    } cases[] = {
        {"rotor.speed_rpm=1500", "rotor.pulse_s=5", RC_CLASS_NO_LIFTOFF},
        {"rotor.speed_rpm=1800", "rotor.pulse_s=5", RC_CLASS_SKID},
        {"rotor.speed_rpm=1900", "rotor.pulse_s=5", RC_CLASS_TUMBLE},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *sets[] = {cases[i].speed,
                              cases[i].pulse,
                              "vehicle.im_mass_g=10",
                              "vehicle.im_offset_cm=6",
                              "vehicle.battery_mAh=250",
                              NULL};
        rc_scene *s = system_scene("system2.yaml", sets);
        rc_summary sum;
        run_to(s, NULL, &sum);
        const rc_hop_summary *h = &sum.hop[0];
        if (h->class_ != cases[i].cls)
            fail_msg("%s: class %s, expected %s", cases[i].speed, rc_hop_class_name(h->class_),
                     rc_hop_class_name(cases[i].cls));
        if (cases[i].cls == RC_CLASS_NO_LIFTOFF || cases[i].cls == RC_CLASS_SKID) {
            assert_true(isnan(h->t_liftoff_s));
            assert_true(isnan(h->touchdown_t_s));
            assert_true(h->flight_time_s == 0);
        }
        if (cases[i].cls == RC_CLASS_NO_LIFTOFF)
            assert_true(h->distance_m <= s->p.skid_distance_cm * 0.01);
        if (cases[i].cls == RC_CLASS_SKID)
            assert_true(h->distance_m > s->p.skid_distance_cm * 0.01);
        if (cases[i].cls == RC_CLASS_TUMBLE)
            assert_true(h->max_tilt_spinning_deg > 90);
        rc_scene_free(s);
    }
    assert_string_equal(rc_hop_class_name(RC_CLASS_HOP), "hop");
    assert_string_equal(rc_hop_class_name(RC_CLASS_NO_LIFTOFF), "no_liftoff");
}

/* One name, one quantity: with the IM at azimuth 90 the launch tilts in roll
 * (pitch ~0, the tilt and its azimuth say so) and the hop goes along J_B:
 * body u and the heading speed stay near zero, the horizontal speed is that of
 * the same hop at azimuth 0, where u, heading and horizontal speed agree. */
static void test_im_azimuth_90(void **state)
{
    (void)state;
    const char *s0[] = {"vehicle.im_azimuth_deg=0", NULL};
    const char *s90[] = {"vehicle.im_azimuth_deg=90", NULL};
    rc_scene *a = system_scene("system1.yaml", s0), *b = system_scene("system1.yaml", s90);
    rc_summary sa, sb;
    run_to(a, NULL, &sa);
    run_to(b, NULL, &sb);
    const rc_hop_summary *h0 = &sa.hop[0], *h9 = &sb.hop[0];
    assert_int_equal(h0->class_, RC_CLASS_HOP);
    assert_int_equal(h9->class_, RC_CLASS_HOP);
    /* azimuth 0: leans forward (+x), in pitch */
    assert_near(h0->launch_tilt_deg, fabs(h0->launch_pitch_deg), 1e-6);
    assert_near(h0->launch_tilt_azimuth_deg, 0, 0.5);
    assert_true(h0->max_body_u_mps > 0.3);
    assert_near(h0->max_heading_speed_mps, h0->max_horizontal_speed_mps, 1e-3);
    /* azimuth 90: leans toward +y, in roll; the pitch says nothing */
    assert_near(h9->launch_pitch_deg, 0, 0.05);
    assert_near(h9->launch_tilt_deg, h0->launch_tilt_deg, 0.15);
    assert_near(h9->launch_tilt_azimuth_deg, 90, 0.5);
    assert_near(h9->cross_range_m, h0->range_m, 0.1 * h0->range_m);
    assert_near(h9->max_horizontal_speed_mps, h0->max_horizontal_speed_mps,
                0.1 * h0->max_horizontal_speed_mps);
    assert_true(fabs(h9->max_body_u_mps) < 0.05 && fabs(h9->min_body_u_mps) < 0.05);
    assert_true(fabs(h9->max_heading_speed_mps) < 0.05);
    rc_scene_free(a);
    rc_scene_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_weak_hop_measured),
        cmocka_unit_test(test_classes),
        cmocka_unit_test(test_im_azimuth_90),
    };
    return cmocka_run_group_tests_name("hop", tests, NULL, NULL);
}
