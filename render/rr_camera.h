/* rr_camera.h - the cameras: follow, side, top, orbit, contact. */
#ifndef RR_CAMERA_H
#define RR_CAMERA_H

#include "rr_math.h"
#include "rr_track.h"

typedef enum rr_cam_kind {
    RR_CAM_FOLLOW = 0,
    RR_CAM_SIDE,
    RR_CAM_TOP,
    RR_CAM_ORBIT,
    RR_CAM_CONTACT,
    RR_CAM_COUNT
} rr_cam_kind;

/* A view: a viewport in image pixels (top-left origin) and its matrices.
 * clear_w x clear_h: the box at the viewport's top-left corner that the
 * overlay covers (rr_hud_keep_clear; 0 x 0: none), which the side camera
 * keeps its altitude ruler out of. */
typedef struct rr_view {
    int x, y, w, h;
    int clear_w, clear_h;
    rr_cam_kind kind;
    double eye[3], at[3], up[3];
    double fovy; /* rad */
    rr_mat4 view, proj, vp;
} rr_view;

/* The sun: unit vector toward it (inertial, z down) is the normalised
 * (RR_SUN_X, RR_SUN_Y, RR_SUN_Z); the scene lights with it and the follow
 * camera frames the shadow it casts. */
#define RR_SUN_X (-0.35)
#define RR_SUN_Y 0.45
#define RR_SUN_Z (-1.0)

/* Parses "follow" etc.; -1 if unknown. */
int rr_cam_parse(const char *name);
const char *rr_cam_name(rr_cam_kind k);
/* Fills v (viewport already set) for the vehicle CG at time t. */
void rr_cam_setup(rr_view *v, rr_cam_kind k, const rr_track *tr, const double cg[3], double t);
/* The side view's inset close-up: the same direction, following the CG,
 * 0.6 m of altitude high. */
void rr_cam_closeup(rr_view *v, const rr_track *tr, const double cg[3]);
/* The side view's inset close-up in a landscape view v at least 150 px
 * tall: a quarter of its width at its bottom right (viewport into in);
 * 0 if none. */
int rr_cam_inset(const rr_view *v, rr_view *in);

/* Where the distance fog begins (m from the eye; it is full 100 m
 * further): 25 m, or 10 m beyond the point a view looks at when that is
 * farther (a side or top view framing a tall climb from far away), so the
 * ground it frames stays clear. */
double rr_fog_start(const rr_view *v);

#endif
