/* rr_camera.c - camera placement (inertial frame, z down: "up" is -z). */
#include "rr_camera.h"
#include "rr_hud.h"

#include <math.h>
#include <string.h>

static const char *const names[RR_CAM_COUNT] = {"follow", "side", "top", "orbit", "contact"};

int rr_cam_parse(const char *name)
{
    for (int i = 0; i < RR_CAM_COUNT; i++)
        if (strcmp(name, names[i]) == 0)
            return i;
    return -1;
}

static void rr_cam_matrices(rr_view *v, double aspect, double znear, double zfar);

const char *rr_cam_name(rr_cam_kind k)
{
    return (k >= 0 && k < RR_CAM_COUNT) ? names[k] : "?";
}

void rr_cam_setup(rr_view *v, rr_cam_kind k, const rr_track *tr, const double cg[3], double t)
{
    double aspect = (double)v->w / (double)(v->h > 0 ? v->h : 1);
    double sm[3];
    rr_track_smooth_at(tr, t, sm);
    const double *d = tr->dir;
    double side[2] = {-d[1], d[0]}; /* right of travel */
    v->kind = k;
    v->up[0] = 0;
    v->up[1] = 0;
    v->up[2] = -1;
    double znear = 0.03, zfar = 300;
    switch (k) {
    case RR_CAM_FOLLOW:
    default: {
        /* chase: behind and to the left of the (smoothed) vehicle, looking at
         * it; with altitude the camera backs off and rises, and the aim
         * moves toward the vehicle's shadow, so a piece of ground and the
         * shadow stay in view at the apex */
        double alt = fmax(0, -sm[2] - 0.05);
        double w = alt / (alt + 1.0);
        double sx = -RR_SUN_X / -RR_SUN_Z, sy = -RR_SUN_Y / -RR_SUN_Z; /* shadow per m of height */
        double back = 1 + 0.55 * alt;
        for (int i = 0; i < 2; i++) {
            double veh = 0.5 * (sm[i] + cg[i]);
            double shadow = sm[i] + (i ? sy : sx) * alt;
            v->at[i] = veh + 0.45 * w * (shadow - veh);
            v->eye[i] = v->at[i] - back * (1.25 * d[i] + 0.75 * side[i]);
        }
        double veh_z = 0.5 * (sm[2] + cg[2]);
        v->at[2] = veh_z + 0.45 * w * (0 - veh_z);
        v->eye[2] = fmin(sm[2] - 0.45 - 0.25 * alt, -0.15);
        v->fovy = (45 + 8 * w) * M_PI / 180;
        break;
    }
    case RR_CAM_SIDE: {
        /* the papers' range-altitude view: fixed, framing the whole hop
         * tightly (the CG's range and altitude, the vehicle's size, the
         * altitude ruler at the left), the path a little right of centre */
        v->fovy = 30 * M_PI / 180;
        double xc = 0.5 * (tr->lo[0] + tr->hi[0]), yc = 0.5 * (tr->lo[1] + tr->hi[1]);
        double apex = fmax(0, -tr->lo[2]);
        double alt_hi = apex + 0.32 + 0.03 * apex, alt_lo = -0.16 - 0.05 * apex;
        /* room below the ground for the range ruler (rr_hud_ruler_depth
         * pixels): where the height frames the view, the ground lies
         * -alt_lo h / (alt_hi - alt_lo) pixels above its bottom edge (and
         * higher where the width does) */
        double P = rr_hud_ruler_depth(v->h);
        if (v->h > 2 * P)
            alt_lo = fmin(alt_lo, -P * alt_hi / (v->h - P));
        double wx = (tr->hi[0] - tr->lo[0]) + 1.5, hz = alt_hi - alt_lo;
        double tv = tan(v->fovy / 2), th = tv * aspect;
        double D = fmax(wx / (2 * th), hz / (2 * tv));
        /* room left of the altitude ruler (0.35 m left of the path) for its
         * labels, rr_hud_ruler_width pixels: with the view's width Wv =
         * 2 D th and its centre 0.06 Wv left of the path's, that room is
         * (0.56 Wv - 0.35 - range / 2) w / Wv */
        double Q = rr_hud_ruler_width(v->h), range = tr->hi[0] - tr->lo[0];
        if (Q < 0.5 * v->w)
            D = fmax(D, (0.35 + range / 2) / (0.56 - Q / v->w) / (2 * th));
        D = fmax(D, 1.5);
        double zc = -(alt_lo + alt_hi) / 2;
        xc -= 0.06 * 2 * D * th;
        v->at[0] = xc;
        v->at[1] = yc;
        v->at[2] = zc;
        v->eye[0] = xc;
        v->eye[1] = yc + D;
        v->eye[2] = zc;
        zfar = D + 100;
        break;
    }
    case RR_CAM_TOP: {
        v->fovy = 35 * M_PI / 180;
        double xc = 0.5 * (tr->lo[0] + tr->hi[0]), yc = 0.5 * (tr->lo[1] + tr->hi[1]);
        double wx = (tr->hi[0] - tr->lo[0]) + 1.5, wy = (tr->hi[1] - tr->lo[1]) + 1.5;
        double tv = tan(v->fovy / 2), th = tv * aspect;
        double D = fmax(fmax(wx / (2 * th), wy / (2 * tv)), 2.0);
        D = fmax(D, -tr->lo[2] + 1.5); /* stay above the apex */
        v->at[0] = xc;
        v->at[1] = yc;
        v->at[2] = 0;
        v->eye[0] = xc;
        v->eye[1] = yc;
        v->eye[2] = -D;
        v->up[0] = 0;
        v->up[1] = -1;
        v->up[2] = 0;
        zfar = D + 50;
        break;
    }
    case RR_CAM_ORBIT: {
        v->fovy = 40 * M_PI / 180;
        double a = 2 * M_PI * (t - tr->t0) / 10.0 - M_PI / 2;
        double rad = 1.6;
        v->at[0] = sm[0];
        v->at[1] = sm[1];
        v->at[2] = 0.5 * (sm[2] + cg[2]);
        v->eye[0] = sm[0] + rad * cos(a);
        v->eye[1] = sm[1] + rad * sin(a);
        v->eye[2] = fmin(sm[2] - 0.5, -0.2);
        break;
    }
    case RR_CAM_CONTACT: {
        /* low close-up at the cushion, from the right of the direction of travel */
        v->fovy = 38 * M_PI / 180;
        v->at[0] = sm[0];
        v->at[1] = sm[1];
        v->at[2] = -0.09;
        v->eye[0] = sm[0] + 0.75 * side[0] - 0.25 * d[0];
        v->eye[1] = sm[1] + 0.75 * side[1] - 0.25 * d[1];
        v->eye[2] = -0.07;
        znear = 0.01;
        break;
    }
    }
    rr_cam_matrices(v, aspect, znear, zfar);
}

void rr_cam_closeup(rr_view *v, const rr_track *tr, const double cg[3])
{
    double aspect = (double)v->w / (double)(v->h > 0 ? v->h : 1);
    double yc = 0.5 * (tr->lo[1] + tr->hi[1]);
    v->kind = RR_CAM_SIDE;
    v->fovy = 20 * M_PI / 180;
    double D = 0.30 / tan(v->fovy / 2);
    /* keep the ground line in the picture near the ground */
    double zc = fmin(cg[2], -0.22);
    v->at[0] = cg[0];
    v->at[1] = yc;
    v->at[2] = zc;
    v->eye[0] = cg[0];
    v->eye[1] = yc + D;
    v->eye[2] = zc;
    v->up[0] = 0;
    v->up[1] = 0;
    v->up[2] = -1;
    rr_cam_matrices(v, aspect, 0.05, D + 100);
}

static void rr_cam_matrices(rr_view *v, double aspect, double znear, double zfar)
{
    v->view = rr_mat4_lookat(v->eye, v->at, v->up);
    rr_mat4 P = rr_mat4_perspective(v->fovy, aspect, znear, zfar);
    /* image rows top-first: flip y in clip space (the scene uses glFrontFace(GL_CW)) */
    P.m[1] = -P.m[1];
    P.m[5] = -P.m[5];
    P.m[9] = -P.m[9];
    P.m[13] = -P.m[13];
    v->proj = P;
    v->vp = rr_mat4_mul(P, v->view);
}
