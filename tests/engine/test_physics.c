/* Physics against analytic cases and invariants (docs/spec.md 3, 4, 6). */
#include "common.h"

#include <unistd.h>

#define VEHICLE90                                                                      \
    "vehicle: {mass_g: 90, cg_sl_cm: 0, cg_wl_cm: 20, ixx_gcm2: 4000, iyy_gcm2: 4300," \
    " izz_gcm2: 1000, ixy_gcm2: 0, ixz_gcm2: 0, iyz_gcm2: 0, battery_mAh: 250}\n"
static const char *body90 = VEHICLE90 "rotor: {speed_rpm: 0}\n";

static rc_scene *body_scene(const char *extra)
{
    char buf[2048];
    snprintf(buf, sizeof buf, "%s%s", body90, extra);
    return scene_from(buf);
}

/* The body upright and still at altitude -z_m (extra: more scene text). */
static sim *upright_body(const char *extra, double z_m, rc_scene **s)
{
    char buf[512];
    snprintf(buf, sizeof buf,
             "%ssim: {initial_z_m: %g, initial_pitch_deg: 0, initial_roll_deg: 0}\n", extra, z_m);
    *s = body_scene(buf);
    sim *k = sim_new(*s);
    k->d.x[2] = z_m;
    return k;
}

/* The body upright, no air (its scene in *s). */
static sim *airless_upright(rc_scene **s)
{
    *s = body_scene("aero: {rho_kgpm3: 0}\nsim: {initial_pitch_deg: 0, initial_roll_deg: 0}\n");
    return sim_new(*s);
}

/* A 5 x 5 flat-bottomed box hull (2 cm spacing, bottom at WL 25.4 cm) in a
 * new file named after the mkstemp template path. */
static void box_hull_tmp(char *path)
{
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    write_box_hull(path, 5, 2.0, 25.4);
}

/* No aero, no contact: the CG follows the parabola exactly (RK4 is exact for
 * a quadratic) and the mechanical energy is conserved. */
static void test_free_flight_parabola(void **state)
{
    (void)state;
    rc_scene *s;
    sim *k = upright_body("aero: {rho_kgpm3: 0}\n", -100, &s);
    double *x = k->d.x;
    x[7] = 2.0;  /* u */
    x[8] = -1.0; /* v */
    x[9] = -5.0; /* w: climbing */
    double g = s->p.gravity, m = k->d.mass.m;
    double E0 = 0.5 * m * (4 + 1 + 25) + m * g * 100;
    double dt = 1e-3;
    for (int i = 1; i <= 2000; i++) {
        sim_steps(k, dt, 1);
        double t = i * dt;
        if (i % 250)
            continue;
        assert_near(x[0], 2.0 * t, 1e-9);
        assert_near(x[1], -1.0 * t, 1e-9);
        assert_near(x[2], -100 - 5.0 * t + 0.5 * g * t * t, 1e-9);
        double v2 = x[7] * x[7] + x[8] * x[8] + x[9] * x[9];
        assert_near(0.5 * m * v2 - m * g * x[2], E0, 1e-9 * E0);
    }
    sim_free(k);
    rc_scene_free(s);
}

/* Falling along the axis with drag: v(t) = v_t tanh(g t / v_t),
 * v_t = sqrt(2 m g / (rho S C_D)). */
static void test_terminal_velocity(void **state)
{
    (void)state;
    rc_scene *s;
    sim *k = upright_body("", -1000, &s);
    double *x = k->d.x;
    double m = k->d.mass.m, g = s->p.gravity;
    double vt = sqrt(2 * m * g / (s->p.rho * k->m.S * s->p.cd_unpowered));
    double dt = 1e-3;
    sim_steps(k, dt, 1000);
    assert_near(x[9], vt * tanh(g * 1.0 / vt), 1e-7);
    sim_steps(k, dt, 9000);
    assert_near(x[9], vt, 1e-6);
    assert_near(x[7], 0, 1e-12); /* no sideways force, no moment */
    assert_near(x[11], 0, 1e-12);
    sim_free(k);
    rc_scene_free(s);
}

/* A flat-bottomed hull at rest: every bottom vertex carries W / N, so its
 * deflection is W / (N k) with k = k1 k2 / (k1 + k2), split k1 s1 = k2 s2. */
static void test_resting_deflection(void **state)
{
    (void)state;
    char path[] = "/tmp/rc_test_box_XXXXXX";
    box_hull_tmp(path);
    char extra[512];
    snprintf(extra, sizeof extra,
             "vehicle.hull: %s\nsim: {initial_pitch_deg: 0, initial_roll_deg: 0, settle_height_cm: "
             "0.1}\n",
             path);
    rc_scene *s = body_scene(extra);
    sim *k = sim_new(s);
    double *x = k->d.x;
    x[2] = -(0.254 - 0.20) - 0.001; /* bottom 1 mm above the ground */
    double dt = 5e-4;
    sim_steps(k, dt, 8000);
    const rc_params *p = &s->p;
    double ks = p->k1n * p->k2n / (p->k1n + p->k2n);
    double W = k->d.mass.m * p->gravity;
    int n_bottom = 0;
    for (int i = 0; i < k->d.nc; i++) {
        double s1n = x[rc_cstate(k->d.nc, 0, i)], s2n = x[rc_cstate(k->d.nc, 1, i)];
        assert_true(k->d.contact[i].iv < 25); /* only bottom vertices touch */
        assert_near(s1n + s2n, W / (25 * ks), 1e-4 * W / (25 * ks));
        assert_near(p->k1n * s1n, p->k2n * s2n, 1e-4 * W / 25);
        n_bottom++;
    }
    assert_int_equal(n_bottom, 25);
    /* the CG sank by the same amount */
    assert_near(x[2], -(0.254 - 0.20) + W / (25 * ks), 1e-6);
    sim_free(k);
    rc_scene_free(s);
    remove(path);
}

/* A flat hull on a slope of angle alpha with friction mu sticks below
 * atan(mu) and slides above it, at about g (sin a - mu cos a). */
static double slope_run(double alpha_deg, double mu, double seconds, double *speed)
{
    char path[] = "/tmp/rc_test_slope_XXXXXX";
    box_hull_tmp(path);
    double a = alpha_deg * M_PI / 180;
    char extra[1024];
    snprintf(extra, sizeof extra,
             "vehicle.hull: %s\naero: {rho_kgpm3: 0}\ncontact: {mu: %g}\n"
             "sim: {initial_pitch_deg: %.17g, initial_roll_deg: 0}\n"
             "obstacles: [{type: plane, point_m: [0, 0, -1], normal: [%.17g, 0, %.17g]}]\n",
             path, mu, -alpha_deg, sin(a), -cos(a));
    rc_scene *s = body_scene(extra);
    sim *k = sim_new(s);
    double *x = k->d.x;
    double c = cos(-a / 2), sn = sin(-a / 2);
    x[3] = c;
    x[4] = 0;
    x[5] = sn;
    x[6] = 0;
    double n[3] = {sin(a), 0, -cos(a)}, h = 0.054 + 0.0005;
    x[0] = n[0] * h;
    x[1] = 0;
    x[2] = -1 + n[2] * h;
    double x0[3] = {x[0], x[1], x[2]};
    double dt = 5e-4;
    sim_steps(k, dt, (long)(seconds / dt));
    double d[3] = {x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]};
    double T[9], vi[3];
    rc_quat_to_dcm(x + 3, T);
    rc_mv(T, x + 7, vi);
    *speed = sqrt(rc_dot(vi, vi));
    sim_free(k);
    rc_scene_free(s);
    remove(path);
    return sqrt(rc_dot(d, d));
}

static void test_slope_stick_and_slide(void **state)
{
    (void)state;
    double mu = 0.5, v; /* atan(0.5) = 26.6 deg */
    double d_stick = slope_run(20, mu, 2.0, &v);
    assert_true(d_stick < 2e-3);
    assert_true(v < 1e-3);
    double d_slide = slope_run(35, mu, 1.0, &v);
    double a = 35 * M_PI / 180, acc = 9.81 * (sin(a) - mu * cos(a));
    assert_true(d_slide > 0.3);
    assert_near(v, acc * 1.0, 0.15 * acc); /* spring and damper transients at the start */
}

/* The real hull rights itself from any landing attitude. */
static void righting(double pitch_deg, double roll_deg)
{
    rc_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/system1.yaml", RC_TEST_SOURCE);
    rc_scene *s = rc_scene_load(path, &err);
    if (!s)
        fail_msg("%s", err.msg);
    char kv[128];
    set_or_fail(s, "rotor.speed_rpm=0");
    set_or_fail(s, "sim.t_on_s=0");
    set_or_fail(s, "sim.t_end_s=60");
    snprintf(kv, sizeof kv, "sim.initial_pitch_deg=%g", pitch_deg);
    set_or_fail(s, kv);
    snprintf(kv, sizeof kv, "sim.initial_roll_deg=%g", roll_deg);
    set_or_fail(s, kv);
    rc_summary sum;
    rc_run_options opt = {0};
    int rc = rc_run(s, &opt, &sum, &err);
    if (rc)
        fail_msg("pitch %g roll %g: %s", pitch_deg, roll_deg, err.msg);
    assert_int_equal(sum.n_hops, 1);
    if (!sum.hop[0].landed_upright || fabs(sum.hop[0].launch_pitch_deg) > 5)
        fail_msg("from pitch %g roll %g: came to rest at pitch %g deg (upright %d)", pitch_deg,
                 roll_deg, sum.hop[0].launch_pitch_deg, sum.hop[0].landed_upright);
    rc_scene_free(s);
}

static void test_self_righting(void **state)
{
    (void)state;
    const double angles[] = {0, 45, 90, 135, 180};
    for (int i = 0; i < 5; i++)
        righting(angles[i], 0);
    righting(0, 90); /* on its side */
    righting(0, -135);
}

static rc_scene *system1(void)
{
    rc_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/system1.yaml", RC_TEST_SOURCE);
    rc_scene *s = rc_scene_load(path, &err);
    if (!s)
        fail_msg("%s", err.msg);
    return s;
}

static void run_ok(rc_scene *s, rc_summary *sum)
{
    rc_error err;
    rc_run_options opt = {0};
    if (rc_run(s, &opt, sum, &err))
        fail_msg("%s", err.msg);
}

/* docs/spec.md 9.3: halving the default step changes range and max altitude by
 * < 0.5 %.  The touchdown figures come from the located first contact, so
 * they agree far closer; the liftoff is interpolated inside its step. */
static void test_step_convergence(void **state)
{
    (void)state;
    rc_scene *a = system1(), *b = system1();
    char set[64];
    snprintf(set, sizeof set, "sim.dt_s=%.17g", RC_DEFAULT_DT_S / 2);
    set_or_fail(b, set);
    rc_summary sa, sb;
    run_ok(a, &sa);
    run_ok(b, &sb);
    const rc_hop_summary *ha = &sa.hop[0], *hb = &sb.hop[0];
    assert_near(ha->distance_m, hb->distance_m, 5e-3 * hb->distance_m);
    assert_near(ha->max_altitude_m, hb->max_altitude_m, 5e-3 * hb->max_altitude_m);
    assert_near(ha->touchdown_t_s, hb->touchdown_t_s, 1e-6);
    assert_near(ha->touchdown_speed_mps, hb->touchdown_speed_mps, 1e-4 * hb->touchdown_speed_mps);
    assert_near(ha->touchdown_x_m, hb->touchdown_x_m, 1e-5);
    assert_near(ha->flight_time_s, hb->flight_time_s, 2e-4);
    rc_scene_free(a);
    rc_scene_free(b);
}

/* A table that traces the trapezoid gives the trapezoid's hop. */
static void test_speed_table_equals_trapezoid(void **state)
{
    (void)state;
    rc_scene *a = system1(), *b = system1();
    set_or_fail(
        b, "rotor.speed_table=[[0, 0], [0.33333333333333333, 4000], [0.66666666666666667, 4000]]");
    rc_summary sa, sb;
    run_ok(a, &sa);
    run_ok(b, &sb);
    /* The charge depends on the schedule alone (current is a function of the
     * speed, drawn while powered): it must agree to rounding. The flight
     * starts from a contact phase whose stick/slip switching amplifies
     * rounding differences (table lerp vs ramp product), hence 0.1 mm. */
    assert_near(sb.hop[0].charge_mAh, sa.hop[0].charge_mAh, 1e-10 * sa.hop[0].charge_mAh);
    assert_near(sb.hop[0].max_altitude_m, sa.hop[0].max_altitude_m, 1e-4);
    assert_near(sb.hop[0].peak_thrust_N, sa.hop[0].peak_thrust_N, 1e-6);
    rc_scene_free(a);
    rc_scene_free(b);
}

/* Two pulses: two hops, the second launched where the first came to rest. */
static void test_hop_sequence(void **state)
{
    (void)state;
    rc_scene *s = system1();
    set_or_fail(s, "rotor.pulses=[[3000, 1], [3600, 1]]");
    rc_summary sum;
    run_ok(s, &sum);
    assert_int_equal(sum.n_hops, 2);
    const rc_hop_summary *h0 = &sum.hop[0], *h1 = &sum.hop[1];
    /* the first hop ends at sub-degree rocking; the second waits for strict rest */
    assert_near(h1->launch_x_m, h0->launch_x_m + h0->range_m, 1e-3);
    assert_true(h1->t_on_s >= h0->t_rest_s + s->p.hop_wait_s - 1e-9);
    assert_true(h1->max_altitude_m > h0->max_altitude_m); /* faster rotor, higher hop */
    assert_true(h0->rested && h1->rested);
    rc_scene_free(s);
}

/* Wind toward +y carries the hop to +y; more mass IM forward, more range. */
static void test_wind_and_im_trends(void **state)
{
    (void)state;
    rc_scene *s = system1();
    set_or_fail(s, "wind.speed_mps=1.0");
    set_or_fail(s, "wind.azimuth_deg=90");
    rc_summary w;
    run_ok(s, &w);
    assert_true(w.hop[0].cross_range_m > 0.2);
    rc_scene_free(s);
    rc_scene *a = system1(), *b = system1();
    set_or_fail(b, "vehicle.im_offset_cm=6");
    rc_summary sa, sb;
    run_ok(a, &sa);
    run_ok(b, &sb);
    assert_true(sb.hop[0].launch_pitch_deg < sa.hop[0].launch_pitch_deg); /* tilts further */
    assert_true(sb.hop[0].touchdown_x_m > sa.hop[0].touchdown_x_m);
    rc_scene_free(a);
    rc_scene_free(b);
}

/* Re-engagement is geometric: a contact that separated with its vertex out of
 * the face carries no force while the vertex is above the face, however its
 * leftover deflections and approach speed make b_n positive, and loads again
 * once the vertex is back on or in the face. */
static void contact_case(const rc_model *m, rc_data *d, double zlow, double alt_mm, double w)
{
    d->x[2] = -zlow - alt_mm * 1e-3;
    d->x[9] = w;
    rc_contact_detect(m, d);
    rc_derivative(m, d, 0, d->x, d->k1, 0);
}

static void test_separated_contact_reloads_in_face(void **state)
{
    (void)state;
    rc_scene *s;
    sim *k = airless_upright(&s);
    rc_model *m = &k->m;
    rc_data *d = &k->d;
    int iv = 0;
    for (int i = 1; i < m->nv; i++)
        if (m->vert_F[i][2] > m->vert_F[iv][2])
            iv = i;
    double zlow = m->vert_F[iv][2] - d->mass.cg_F[2]; /* upright: T = identity */
    /* 1 mm into the ground, at rest: one loaded contact */
    d->x[2] = -zlow + 1e-3;
    assert_int_equal(rc_contact_enter(m, d, 0, iv), 0);
    assert_int_equal(d->nc, 1);
    contact_case(m, d, zlow, -1.0, 0);
    assert_true(d->f.n_loaded >= 1);
    /* leaving fast: separating while still in the face */
    contact_case(m, d, zlow, -1.0, -1.0);
    assert_true(d->f.n_loaded == 0);
    /* 1 mm above the ground with the deflections kept: still tracked */
    contact_case(m, d, zlow, 1.0, -1.0);
    assert_int_equal(d->cidx[iv * m->n_faces], 0);
    /* coming back down above the face: b_n > 0, yet no force */
    const rc_params *p = &s->p;
    double s1n = d->x[rc_cstate(d->nc, 0, 0)], s2n = d->x[rc_cstate(d->nc, 1, 0)];
    double cn = p->c1n + p->c2n, un = 1.0;
    double bn = (p->c2n * p->k1n * s1n + p->c1n * p->k2n * s2n + p->c1n * p->c2n * un) / cn;
    assert_true(bn > 0);
    contact_case(m, d, zlow, 1.0, un);
    assert_true(d->f.n_loaded == 0);
    assert_true(d->f.Fc_inertial[2] == 0);
    /* back in the face: loads */
    contact_case(m, d, zlow, -0.5, un);
    assert_true(d->f.n_loaded >= 1);
    assert_true(d->f.Fc_inertial[2] < 0); /* pushes up (z down) */
    sim_free(k);
    rc_scene_free(s);
}

/* The contact states are arrays of fields (rc_cstate): adding a contact
 * moves each field's array up, dropping one compacts them (the state and
 * the derivative k1 alike), and every contact keeps its own values, vertex
 * and flags through both. */
static double layout_value(int iv, int f)
{
    return 1e-3 * (iv + 1) + 1e-5 * f;
}

static void test_contact_state_layout(void **state)
{
    (void)state;
    rc_scene *s;
    sim *k = airless_upright(&s);
    rc_model *m = &k->m;
    rc_data *d = &k->d;
    d->x[RC_X_POS + 2] = -100; /* far above the ground: every vertex clear */
    for (int c = 0; c < 3; c++) {
        assert_int_equal(rc_contact_enter(m, d, 0, c), 0);
        assert_int_equal(d->nc, c + 1);
        for (int f = 0; f < RC_NX_CONTACT; f++) {
            for (int o = 0; o < c; o++) /* the earlier ones moved with the growth */
                assert_true(d->x[rc_cstate(d->nc, f, o)] == layout_value(o, f));
            d->x[rc_cstate(d->nc, f, c)] = layout_value(c, f);
            d->k1[rc_cstate(d->nc, f, c)] = -layout_value(c, f);
        }
        /* k1 is moved on a drop only (an added contact recomputes it): set
         * the earlier ones' again in the new layout */
        for (int o = 0; o < c; o++)
            for (int f = 0; f < RC_NX_CONTACT; f++)
                d->k1[rc_cstate(d->nc, f, o)] = -layout_value(o, f);
    }
    /* the middle one relaxed and clear: dropped, the last moves down */
    for (int f = 0; f < RC_NX_CONTACT; f++)
        d->x[rc_cstate(3, f, 1)] = 0;
    rc_contact_detect(m, d);
    assert_int_equal(d->nc, 2);
    int kept[2] = {0, 2};
    for (int c = 0; c < 2; c++) {
        assert_int_equal(d->contact[c].iv, kept[c]);
        assert_int_equal(d->cidx[kept[c] * m->n_faces], c);
        for (int j = 0; j < 3; j++)
            assert_true(d->cvert[j][c] == m->vert_F[kept[c]][j]);
        for (int f = 0; f < RC_NX_CONTACT; f++) {
            assert_true(d->x[rc_cstate(2, f, c)] == layout_value(kept[c], f));
            assert_true(d->k1[rc_cstate(2, f, c)] == -layout_value(kept[c], f));
            /* contact-major numbering, as error messages count */
            assert_int_equal(rc_state_slot(RC_NX_BODY + RC_NX_CONTACT * c + f, 2),
                             rc_cstate(2, f, c));
        }
    }
    assert_int_equal(d->cidx[1 * m->n_faces], -1);
    assert_true(d->vground[1] == 0 && d->vground[0] == 1 && d->vground[2] == 1);
    sim_free(k);
    rc_scene_free(s);
}

/* The entry check finds the first vertex to cross into the ground of all
 * that cross in a step, wherever it stands in the vertex order, and when it
 * crossed: the body, tilted, sinks 10 mm at 1 m/s without turning, so each
 * vertex's gap is linear in time (the Hermite exact) and the lowest one,
 * 1 mm above the ground at the start, crosses at a tenth of the step; the
 * roots of the others, later, are not needed (contact.c, root_after). */
static void test_entry_finds_earliest(void **state)
{
    (void)state;
    rc_scene *s;
    sim *k = airless_upright(&s);
    rc_model *m = &k->m;
    rc_data *d = &k->d;
    double *x = d->x, q[4] = {1, 0.031, -0.017, 0.2};
    rc_quat_normalize(q);
    memcpy(x + RC_X_QUAT, q, sizeof q);
    double T[9];
    rc_quat_to_dcm(q, T);
    int low = 0, n_in = 0, first_in = -1;
    double z[RC_MAX_VERTICES], h = 0.01, w = 1.0, lead = 1e-3;
    for (int i = 0; i < m->nv; i++) {
        double rb[3] = {m->vert_F[i][0] - d->mass.cg_F[0], m->vert_F[i][1] - d->mass.cg_F[1],
                        m->vert_F[i][2] - d->mass.cg_F[2]};
        z[i] = T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2];
        if (z[i] > z[low])
            low = i;
    }
    for (int i = 0; i < m->nv; i++)
        if (z[low] - z[i] < w * h - lead) {
            n_in++;
            if (first_in < 0)
                first_in = i;
        }
    assert_true(n_in >= 3);      /* several cross in the step */
    assert_true(first_in < low); /* and the first to cross is not the first listed */
    double vi[3] = {0, 0, w};    /* sinking (z down), inertial */
    rc_mtv(T, vi, x + RC_X_VEL);
    double x0[RC_NX_BODY];
    x[RC_X_POS + 2] = -z[low] - lead;
    memcpy(x0, x, sizeof x0);
    x[RC_X_POS + 2] += w * h;
    int face = -1, iv = -1;
    double sc = rc_contact_entry(m, d, x0, h, &face, &iv);
    assert_int_equal(face, 0);
    assert_int_equal(iv, low);
    assert_true(fabs(sc - lead / (w * h)) < 1e-9);
    sim_free(k);
    rc_scene_free(s);
}

/* The rotor curves' forms (docs/model.md, Rotor): the capped ground effect
 * 1 + a (1 - h / (b R))^2 vanishes beyond b R; the current's height factor
 * (1 + a_I g(h)) uses the thrust's shape g, in both forms. */
static void test_rotor_curve_forms(void **state)
{
    (void)state;
    rc_scene *s = scene_from(
        VEHICLE90 "rotor: {thrust_coeff_N_per_rpm2: 1.4e-7, ge_gain: 1.5, ge_length: 1.8,"
                  " current_coeff_A: 0.1, current_exp: 3, current_ge_gain: -0.5,"
                  " power_coeff_W: 0.8, power_exp: 3.5, power_ge_gain: 0.4,"
                  " power_ge_length: 1.8, ge_model: capped}\n");
    const rc_params *p = &s->p;
    /* the curves read the model's SI radius, not the scene's centimetres: a
     * model whose R is twice the scene's shows the ground effect at twice the
     * height */
    rc_model *m = calloc(1, sizeof *m);
    assert_non_null(m);
    m->p = p;
    double R = p->rotor_radius_cm * 0.02, w = 3000, x = 3;
    m->R = R;
    double T, P, I, G;
    for (int i = 0; i < 2; i++) {
        double h = i == 0 ? 0.5 * R : 2.0 * R; /* inside, then beyond 1.8 R */
        double u = 1 - h / (1.8 * R), g = u > 0 ? u * u : 0;
        rc_rotor_curves(m, w, h, &T, &P, &I, &G);
        assert_near(G, 1 + 1.5 * g, 1e-12);
        assert_near(T, 1.4e-7 * w * w * (1 + 1.5 * g), 1e-12);
        assert_near(P, 0.8 * pow(x, 3.5) * (1 + 0.4 * g), 1e-9);
        assert_near(I, 0.1 * x * x * x * (1 - 0.5 * g), 1e-12);
        if (i == 1)
            assert_true(G == 1 && I == 0.1 * x * x * x);
    }
    set_or_fail(s, "rotor.ge_model=exp");
    double h = 1.2 * R, g = exp(-h / (1.8 * R));
    rc_rotor_curves(m, w, h, &T, &P, &I, &G);
    assert_near(G, 1 + 1.5 * g, 1e-12);
    assert_near(I, 0.1 * x * x * x * (1 - 0.5 * g), 1e-12);
    free(m);
    rc_scene_free(s);
}

/* aero.state_source: with 'rotor' the powered drag holds through the
 * spin-down (motor off, rotor turning); with 'power' it ends at power-off. */
static void test_aero_state_source(void **state)
{
    (void)state;
    for (int src = 0; src < 2; src++) {
        rc_scene *s = scene_from(
            src ? VEHICLE90 "rotor: {speed_rpm: 3000, pulse_s: 1, thrust_coeff_N_per_rpm2: 0}\n"
                            "aero: {state_source: rotor}\n"
                : VEHICLE90 "rotor: {speed_rpm: 3000, pulse_s: 1, thrust_coeff_N_per_rpm2: 0}\n");
        sim *k = sim_new(s);
        rc_data *d = &k->d;
        d->x[2] = -100;
        d->x[9] = 5; /* falling along the axis */
        d->t_on = 0;
        double dx[RC_NX_BODY];
        /* profile pulse: power off at 0.75 s, rotor stopped at 1.0 s */
        rc_derivative(&k->m, d, 0.9, d->x, dx, 0);
        assert_true(!d->powered && d->omega_rpm > 0);
        double m = d->mass.m, qS = 0.5 * s->p.rho * k->m.S;
        double cd = src ? s->p.cd_powered : s->p.cd_unpowered;
        assert_near(dx[9], s->p.gravity - qS * cd * 25 / m, 1e-9);
        sim_free(k);
        rc_scene_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_free_flight_parabola),
        cmocka_unit_test(test_terminal_velocity),
        cmocka_unit_test(test_resting_deflection),
        cmocka_unit_test(test_contact_state_layout),
        cmocka_unit_test(test_slope_stick_and_slide),
        cmocka_unit_test(test_self_righting),
        cmocka_unit_test(test_step_convergence),
        cmocka_unit_test(test_speed_table_equals_trapezoid),
        cmocka_unit_test(test_hop_sequence),
        cmocka_unit_test(test_wind_and_im_trends),
        cmocka_unit_test(test_separated_contact_reloads_in_face),
        cmocka_unit_test(test_entry_finds_earliest),
        cmocka_unit_test(test_rotor_curve_forms),
        cmocka_unit_test(test_aero_state_source),
    };
    return cmocka_run_group_tests_name("physics", tests, NULL, NULL);
}
