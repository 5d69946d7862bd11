/* shape.h - trajectory shaping (CALIBRATION.md C6) by Nelder-Mead over a few
 * piecewise-linear knots of the rotor-speed and IM-angle histories. */
#ifndef RC_SHAPE_H
#define RC_SHAPE_H

#include "rotochute.h"

typedef struct rc_shape_options {
    const char *kind;  /* "around" (rotor speed + IM azimuth) or "over" (rotor speed + IM pitch) */
    const char *base;  /* base scene (default scenes/studies/base_shaping.yaml) */
    const char *out;   /* shaped scene to write (default scenes/shaping_KIND.yaml) */
    int max_evals;     /* optimiser budget per start (0: 800) */
    int verbose;
} rc_shape_options;

/* Search and write the shaped scene.  RC_OK, or RC_ERR_* with *err. */
int rc_shape_run(const rc_shape_options *o, rc_error *err);

/* The first vertical cylinder of a scene (from its canonical text). */
typedef struct rc_shape_geometry {
    double x_m, y_m, radius_m, height_m;
} rc_shape_geometry;
int rc_shape_cylinder(const rc_scene *sc, rc_shape_geometry *g);

#endif
