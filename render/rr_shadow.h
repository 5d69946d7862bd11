/* rr_shadow.h - the 2-D geometry of where shadows can fall (no GL): boxes
 * in the inertial frame (z down), whether one box's shadow can reach
 * another, and the convex polygon on the ground z = 0 that holds a box's
 * shadow along the sun, clipped to the shadow map's footprint.  The scene
 * (rr_scene.c) draws the ground with the shadow taps only inside those
 * polygons, and an obstacle with the taps only when a shadow can reach it. */
#ifndef RR_SHADOW_H
#define RR_SHADOW_H

#include "snapshot.h"

/* An axis-aligned box in the inertial frame (empty when lo > hi). */
typedef struct rr_box3 {
    double lo[3], hi[3];
} rr_box3;

/* vertices of room a shadow polygon needs (the hull of 8 corners, clipped
 * four times) */
#define RR_SHADOW_POLY_MAX 16

void rr_box_empty(rr_box3 *b);
/* Grows b to hold the ball of radius r about p. */
void rr_box_point(rr_box3 *b, const double p[3], double r);
/* Corner k (0..7: bit 0 x, bit 1 y, bit 2 z at hi) of box b. */
void rr_box_corner(const rr_box3 *b, int k, double p[3]);
/* The bounds in inertial axes of box `body` (body axes) posed by x -> R x + t. */
void rr_box_posed(const rr_box3 *body, const double R[9], const double t[3], rr_box3 *out);
/* Inertial bounds of an obstacle as the scene draws it. */
void rr_box_obstacle(const rc_snap_obstacle *ob, rr_box3 *b);

/* Whether the shadow of caster box c can fall on receiver box r under the
 * unit sun direction ldir (toward the sun): the caster swept away from the
 * sun down to the ground is inside the bounds of c and of c moved by that
 * sweep; those bounds must meet r's.  1 when unsure (an empty box, no sun
 * above). */
int rr_shadow_reaches(const double ldir[3], const rr_box3 *c, const rr_box3 *r);

/* The rectangle [lo, hi] on the ground that holds the footprint of the
 * shadow map (an orthographic light centred on ctr, half-side E, looking
 * along -ldir with x up), with a 4 % margin. */
void rr_shadow_footprint(const double ldir[3], const double ctr[3], double E, double lo[2],
                         double hi[2]);

/* The polygon on z = 0 where box b (grown by pad, its part above the
 * ground) can cast a shadow along the sun, clipped to the rectangle
 * [lo, hi]: into out (RR_SHADOW_POLY_MAX vertices of room), counter-
 * clockwise; returns the count (0 when empty).  A shadow of the grown box
 * covers every point within pad of the box's own shadow, the margin for the
 * filter taps. */
int rr_shadow_poly(const double ldir[3], const rr_box3 *b, double pad, const double lo[2],
                   const double hi[2], double out[][2]);

#endif
