/* rt_synth.c - see rt_synth.h. */
#include "rt_synth.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "snapshot.h"
#include "../common/test_file.h"

static void quat_pitch_yaw(double theta, double psi, double q[4])
{
    /* 3-2-1: yaw psi about z, then pitch theta about y */
    double cy = cos(psi / 2), sy = sin(psi / 2), cp = cos(theta / 2), sp = sin(theta / 2);
    q[0] = cy * cp;
    q[1] = -sy * sp;
    q[2] = cy * sp;
    q[3] = sy * cp;
}

int rt_synth_write(const char *path, double duration_s, double rate_hz)
{
    rc_snap_header h;
    memset(&h, 0, sizeof h);
    h.version = RC_SNAP_VERSION;
    snprintf(h.scene_name, sizeof h.scene_name, "synthetic-hop");
    h.rate_hz = rate_hz;
    h.dt_s = 1e-4;
    h.vehicle_height_m = 0.254;
    h.cage_diameter_m = 0.248;
    h.rotor_radius_m = 0.106;
    h.rotor_hub_F_m[2] = 0.035;
    h.im_pivot_F_m[2] = 0.12;
    h.wind_mps[0] = 1.5;
    h.gravity_mps2 = 9.81;
    h.n_obstacles = 3;
    h.obstacles[0].kind = RC_OBS_BOX; /* a step ahead */
    double bx[6] = {3.6, 0.0, -0.1, 0.3, 0.8, 0.1};
    memcpy(h.obstacles[0].p, bx, sizeof bx);
    h.obstacles[1].kind = RC_OBS_CYLINDER; /* the 10 m cylinder */
    double cy[5] = {6.0, 4.0, 1.0, 10.0, 0.0};
    memcpy(h.obstacles[1].p, cy, sizeof cy);
    h.obstacles[2].kind = RC_OBS_PLANE; /* a wall facing back along -x */
    double pl[7] = {9.0, 0.0, -2.0, -1.0, 0.0, 0.0, 2.0};
    memcpy(h.obstacles[2].p, pl, sizeof pl);
    char err[256];
    rc_snap_writer *wr = rc_snap_writer_open(path, &h, err, sizeof err);
    if (!wr) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    const double cgF[3] = {0.004, 0.0, 0.15};
    const double rest_z = -(0.254 - cgF[2]);
    const double t_on = 0.3, t_land = 1.5, range = 2.0, apex = 1.1;
    rc_snap_contact ct[4];
    long n = (long)floor(duration_s * rate_hz + 0.5) + 1;
    double blade0 = 0, blade1 = 0, charge = 0;
    for (long i = 0; i < n; i++) {
        double t = (double)i / rate_hz;
        rc_snap_frame f;
        memset(&f, 0, sizeof f);
        f.t_s = t;
        memcpy(f.cg_F_m, cgF, sizeof cgF);
        double rpm = t < t_on ? 4000 * t / t_on : t < 1.0 ? 4000 : fmax(0, 4000 - 3000 * (t - 1.0));
        f.rotor_speed_rpm = rpm;
        double w = rpm * 2 * M_PI / 60;
        blade0 = fmod(blade0 + w / rate_hz, 2 * M_PI);
        blade1 = fmod(blade1 - w / rate_hz + 2 * M_PI, 2 * M_PI);
        f.blade_angle_rad[0] = blade0;
        f.blade_angle_rad[1] = blade1;
        f.thrust_N = 1.5e-7 * rpm * rpm;
        f.power_W = 1e-3 * rpm;
        charge += f.power_W / 7.4 / 3.6 / rate_hz;
        f.charge_mAh = charge;
        f.im_F_m[0] = 0.02 * sin(t);
        f.im_F_m[2] = 0.17;
        double theta = 0, x = 0, alt = 0;
        int air = 0;
        if (t >= t_on && t < t_land) {
            double u = (t - t_on) / (t_land - t_on);
            x = range * u;
            alt = 4 * apex * u * (1 - u);
            theta = -0.26 * sin(M_PI * u);
            air = 1;
            f.vel_mps[0] = range / (t_land - t_on);
            f.vel_mps[2] = -4 * apex * (1 - 2 * u) / (t_land - t_on);
        } else if (t >= t_land) {
            double s = fmin(1.0, (t - t_land) / 0.4);
            x = range + 0.15 * (1 - (1 - s) * (1 - s));
            theta = 0.10 * sin(M_PI * s) * (1 - s);
        }
        f.cg_m[0] = x;
        f.cg_m[1] = 0.05 * x;
        f.cg_m[2] = rest_z - alt;
        quat_pitch_yaw(theta, 0.05 * x, f.quat);
        f.flags = (rpm > 0 && t < 1.0 ? RC_SNAP_POWERED : 0) | (air ? RC_SNAP_AIRBORNE : 0);
        f.hop = 0;
        if (!air) {
            int slip = t >= t_land && t < t_land + 0.25;
            for (int k = 0; k < 4; k++) {
                double a = M_PI / 4 + k * M_PI / 2;
                memset(&ct[k], 0, sizeof ct[k]);
                ct[k].point_m[0] = x + 0.05 * cos(a);
                ct[k].point_m[1] = f.cg_m[1] + 0.05 * sin(a);
                ct[k].point_m[2] = 0;
                double fn = 0.22 + (slip ? 2.0 * (1 - (t - t_land) / 0.25) : 0);
                ct[k].normal_N[2] = -fn;
                ct[k].friction_N[0] = slip ? -0.5 * fn : 0.02 * cos(a);
                ct[k].state = slip ? RC_CONTACT_SLIP : RC_CONTACT_STICK;
                ct[k].face = 0;
            }
            f.n_contacts = 4;
            f.contacts = ct;
        }
        if (rc_snap_writer_frame(wr, &f) != 0) {
            rc_snap_writer_close(wr, 0, NULL, 0);
            return -1;
        }
    }
    if (rc_snap_writer_close(wr, 1, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}

unsigned char *rt_slurp(const char *p, size_t *n)
{
    return (unsigned char *)test_slurp(p, n);
}
