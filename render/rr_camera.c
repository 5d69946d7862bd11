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

int rr_cam_inset(const rr_view *v, rr_view *in)
{
    if (v->kind != RR_CAM_SIDE || v->w < 1.3 * v->h || v->h < 150)
        return 0;
    memset(in, 0, sizeof *in);
    in->w = (int)lround(0.27 * v->w);
    in->h = (int)lround(0.75 * in->w);
    in->x = v->x + v->w - in->w - 10;
    in->y = v->y + v->h - in->h - 10;
    return 1;
}

/* The side view's vertical framing: metres a pixel such that the view (h
 * pixels) holds altitudes alt_lo..alt_hi, the ground at least P pixels
 * above its bottom edge and, with Rt > 0, the apex at least Rt pixels
 * below its top edge (0 if that cannot be had); the altitude of the top
 * edge into *top. Each bound is one pair of the top (alt_hi, or the apex
 * Rt pixels down) and the bottom (alt_lo, or the ground P pixels up). */
static double side_mpp(double h, double apex, double alt_lo, double alt_hi, double P, double Rt,
                       double *top)
{
    double mpp = (alt_hi - alt_lo) / h;
    if (h > 2 * P)
        mpp = fmax(mpp, alt_hi / (h - P));
    if (Rt > 0) {
        if (h - Rt - (h > 2 * P ? P : 0) < 0.3 * h)
            return 0;
        mpp = fmax(mpp, (apex - alt_lo) / (h - Rt));
        if (h > 2 * P)
            mpp = fmax(mpp, apex / (h - Rt - P));
    }
    *top = fmax(alt_hi, apex + Rt * mpp);
    return mpp;
}

/* The papers' range-altitude view: fixed, framing the whole hop tightly
 * (the CG's range and altitude, the vehicle's size, the altitude ruler
 * 0.35 m left of the path with its labels, the range ruler under the
 * ground), the path a little right of centre.  Where the overlay's box at
 * the top left (v->clear_w x v->clear_h) would cover the ruler, the view
 * either keeps the rows above the apex free for it (the ruler's top under
 * the box) or moves the path right until the ruler's labels clear the box,
 * whichever frames the hop larger.  Returns the far plane. */
static double side_setup(rr_view *v, const rr_track *tr, double aspect)
{
    v->fovy = 30 * M_PI / 180;
    double w = v->w, h = v->h;
    double xc = 0.5 * (tr->lo[0] + tr->hi[0]), yc = 0.5 * (tr->lo[1] + tr->hi[1]);
    double apex = fmax(0, -tr->lo[2]);
    double alt_hi = apex + 0.32 + 0.03 * apex, alt_lo = -0.16 - 0.05 * apex;
    double tv = tan(v->fovy / 2), th = tv * aspect;
    /* room below the ground for the range ruler (rr_hud_ruler_depth), left
     * of the altitude ruler for its labels (rr_hud_ruler_width) */
    double P = rr_hud_ruler_depth(h), Q = rr_hud_ruler_width(h), range = tr->hi[0] - tr->lo[0];
    double top, mpp = side_mpp(h, apex, alt_lo, alt_hi, P, 0, &top);
    double wx = range + 1.5, hz = h * mpp;
    double D = fmax(wx / (2 * th), hz / (2 * tv));
    /* with the view's width Wv = 2 D th and its centre 0.06 Wv left of the
     * path's, the room left of the ruler is (0.56 Wv - 0.35 - range / 2) w / Wv */
    if (Q < 0.5 * w)
        D = fmax(D, (0.35 + range / 2) / (0.56 - Q / w) / (2 * th));
    D = fmax(D, 1.5);
    xc -= 0.06 * 2 * D * th;
    double xr = fmin(tr->lo[0], tr->launch_xyz[0]) - 0.35, Rw = v->clear_w;
    /* the ruler's labels start (xr - left edge) w / Wv - Q pixels in */
    if (v->clear_w > 0 && v->clear_h > 0 && (xr - (xc - D * th)) * w / (2 * D * th) - Q < Rw) {
        /* A: the apex Rt pixels under the top (the box, the top tick's
         * label and the title above it) */
        double fs = rr_hud_label_font(h, 0), topA = top;
        double mA = side_mpp(h, apex, alt_lo, alt_hi, P, v->clear_h + 1.8 * fs + 5, &topA);
        double DA = mA > 0 ? fmax(fmax(wx / (2 * th), h * mA / (2 * tv)), 1.5) : 1e30;
        /* B: the ruler's labels right of the box, the path 0.66 m from the
         * right edge, or with the inset close-up 0.45 m left of it, at least */
        rr_view in;
        int inset = rr_cam_inset(v, &in);
        double Rp = inset ? v->x + v->w - in.x + 6 : 0;
        double k = (Q + Rw + Rp) / w, need = tr->hi[0] + (inset ? 0.45 : 0.66) - xr;
        double DB = k < 0.9 ? fmax(fmax(need / (1 - k) / (2 * th), hz / (2 * tv)), 1.5) : 1e30;
        /* and the range ruler's first step with its label (half a label,
         * 2.5 font sizes, past it), whose length depends on the scale */
        double x0 = tr->launch_xyz[0], rr = fmax(tr->hi[0] - x0, 0.2);
        for (int it = 0; DB < 1e30; it++) {
            double ppm = w / (2 * DB * th), rs = rr_hud_range_step(rr, ppm, fs);
            double end = x0 + rs + 2.5 * fs / ppm;
            if (end - xr <= need)
                break;
            need = end - xr;
            DB = it < 4 ? fmax(DB, need / (1 - k) / (2 * th)) : 1e30; /* no room */
        }
        if (DA <= DB && DA < 1e30) {
            D = fmax(DA, D);
            xc = 0.5 * (tr->lo[0] + tr->hi[0]) - 0.06 * 2 * D * th;
            hz = h * mA;
            top = topA;
        } else if (DB < 1e30) {
            D = DB;
            double Wv = 2 * D * th, spare = Wv * (1 - k) - need;
            xc = xr - (Q + Rw) / w * Wv - 0.5 * spare + 0.5 * Wv;
        }
    }
    double zc = -(top - hz / 2);
    v->at[0] = xc;
    v->at[1] = yc;
    v->at[2] = zc;
    v->eye[0] = xc;
    v->eye[1] = yc + D;
    v->eye[2] = zc;
    return D + 100;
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
    case RR_CAM_SIDE:
        zfar = side_setup(v, tr, aspect);
        break;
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

double rr_fog_start(const rr_view *v)
{
    double d[3] = {v->at[0] - v->eye[0], v->at[1] - v->eye[1], v->at[2] - v->eye[2]};
    return fmax(25.0, sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 10.0);
}
