/* Attitude kinematics and rotor lag (docs/spec.md 3.2, 5.4). */
#include "common.h"

/* Torque-free, gravity-free, drag-free vehicle with a spherical inertia: the
 * body rates stay constant, so the Euler-angle ODE can be integrated beside. */
static const char *free_body =
    "vehicle: {mass_g: 90, cg_sl_cm: 0, cg_wl_cm: 20, ixx_gcm2: 4000, iyy_gcm2: 4000,"
    " izz_gcm2: 4000, ixy_gcm2: 0, ixz_gcm2: 0, iyz_gcm2: 0, battery_mAh: 250}\n"
    "sim: {gravity_mps2: 0, initial_z_m: -100, initial_pitch_deg: 10, initial_roll_deg: 5}\n"
    "aero: {rho_kgpm3: 0}\nrotor: {speed_rpm: 0}\n";

static void euler_rates(const double e[3], const double w[3], double de[3])
{
    double sp = sin(e[0]), cp = cos(e[0]), tt = tan(e[1]), ct = cos(e[1]);
    de[0] = w[0] + (w[1] * sp + w[2] * cp) * tt;
    de[1] = w[1] * cp - w[2] * sp;
    de[2] = (w[1] * sp + w[2] * cp) / ct;
}

static void test_quaternion_matches_euler(void **state)
{
    (void)state;
    rc_scene *s = scene_from(free_body);
    sim *k = sim_new(s);
    double *x = k->d.x;
    /* start from the scene's attitude */
    double e[3] = {5 * M_PI / 180, 10 * M_PI / 180, 0};
    double c0 = cos(e[0] / 2), s0 = sin(e[0] / 2), c1 = cos(e[1] / 2), s1 = sin(e[1] / 2);
    x[3] = c0 * c1;
    x[4] = s0 * c1;
    x[5] = c0 * s1;
    x[6] = -s0 * s1;
    x[2] = -100;
    double w[3] = {0.3, -0.2, 0.5}; /* rad/s */
    memcpy(x + 10, w, sizeof w);
    double dt = 1e-3;
    for (int i = 0; i < 2000; i++) {
        /* RK4 on the Euler ODE, same step */
        double k1[3], k2[3], k3[3], k4[3], t[3];
        euler_rates(e, w, k1);
        for (int j = 0; j < 3; j++)
            t[j] = e[j] + 0.5 * dt * k1[j];
        euler_rates(t, w, k2);
        for (int j = 0; j < 3; j++)
            t[j] = e[j] + 0.5 * dt * k2[j];
        euler_rates(t, w, k3);
        for (int j = 0; j < 3; j++)
            t[j] = e[j] + dt * k3[j];
        euler_rates(t, w, k4);
        for (int j = 0; j < 3; j++)
            e[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        sim_steps(k, dt, 1);
    }
    double phi, th, psi;
    rc_quat_to_euler321(x + 3, &phi, &th, &psi);
    assert_near(x[10], w[0], 1e-12); /* spherical inertia: rates constant */
    assert_near(phi, e[0], 1e-8);
    assert_near(th, e[1], 1e-8);
    assert_near(remainder(psi - e[2], 2 * M_PI), 0, 1e-8);
    /* the quaternion stays unit */
    assert_near(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6], 1, 1e-12);
    sim_free(k);
    rc_scene_free(s);
}

static void test_quaternion_through_gimbal_lock(void **state)
{
    (void)state;
    /* Pitch through +90 deg at a constant rate: Euler integration is singular
     * there, the quaternion is not; after pi/2 / q seconds the attitude is
     * exactly the rotation by q t about J_B. */
    rc_scene *s = scene_from(free_body);
    sim *k = sim_new(s);
    double *x = k->d.x;
    x[2] = -100;
    x[3] = 1;
    x[4] = x[5] = x[6] = 0;
    x[11] = 1.0; /* q = 1 rad/s */
    double dt = 1e-3;
    sim_steps(k, dt, 3000); /* 3 rad: past 90 deg */
    assert_near(x[3], cos(1.5), 1e-9);
    assert_near(x[5], sin(1.5), 1e-9);
    assert_near(x[4], 0, 1e-12);
    assert_near(x[6], 0, 1e-12);
    sim_free(k);
    rc_scene_free(s);
}

/* Rotor lag: the disc axis relaxes toward the shaft; for small angles the
 * tilt follows the papers' filters, theta_R = theta_F - theta with
 * dtheta_F/dt = (theta - theta_F) / tau, i.e. theta_R = -theta0 exp(-t/tau)
 * after a pitch step theta0 with the disc left level. */
static void test_rotor_lag_small_angles(void **state)
{
    (void)state;
    rc_scene *s = scene_from(free_body);
    sim *k = sim_new(s);
    double *x = k->d.x;
    double th0 = 1.0 * M_PI / 180, ph0 = -0.5 * M_PI / 180;
    double c0 = cos(ph0 / 2), s0 = sin(ph0 / 2), c1 = cos(th0 / 2), s1 = sin(th0 / 2);
    x[2] = -100;
    x[3] = c0 * c1;
    x[4] = s0 * c1;
    x[5] = c0 * s1;
    x[6] = -s0 * s1;
    memset(x + 10, 0, 3 * sizeof(double));
    x[13] = 0; /* disc axis still vertical (inertial K) */
    x[14] = 0;
    x[15] = 1;
    double tau = s->p.lag_tau_s, dt = 1e-3;
    for (int i = 1; i <= 500; i++) {
        sim_steps(k, dt, 1);
        if (i % 100)
            continue;
        rc_derivative(&k->m, &k->d, k->d.t, x, k->d.k1, RC_WANT_ALL); /* outputs wanted */
        double t = i * dt;
        /* small-angle filters: relative tilt decays from -theta0, -phi0 */
        assert_near(k->d.f.rotor_tilt[1], -th0 * exp(-t / tau), 2e-4 * th0);
        assert_near(k->d.f.rotor_tilt[0], -ph0 * exp(-t / tau), 2e-3 * fabs(ph0));
    }
    sim_free(k);
    rc_scene_free(s);
}

static void test_rotor_lag_zero_tau_follows_shaft(void **state)
{
    (void)state;
    rc_scene *s = scene_from(free_body);
    set_or_fail(s, "rotor.lag_tau_s=0");
    sim *k = sim_new(s);
    double *x = k->d.x;
    x[2] = -100;
    x[3] = cos(0.2);
    x[5] = sin(0.2);
    x[13] = 0;
    x[14] = 0;
    x[15] = 1;
    rc_derivative(&k->m, &k->d, 0, x, k->d.k1, RC_WANT_ALL);
    assert_near(k->d.f.rotor_tilt[0], 0, 1e-15);
    assert_near(k->d.f.rotor_tilt[1], 0, 1e-15);
    sim_free(k);
    rc_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quaternion_matches_euler),
        cmocka_unit_test(test_quaternion_through_gimbal_lock),
        cmocka_unit_test(test_rotor_lag_small_angles),
        cmocka_unit_test(test_rotor_lag_zero_tau_follows_shaft),
    };
    return cmocka_run_group_tests_name("kinematics", tests, NULL, NULL);
}
