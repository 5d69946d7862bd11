/* shape.h - trajectory shaping (docs/data.md C6) by Nelder-Mead over a few
 * piecewise-linear knots of the rotor-speed and IM-angle histories. */
#ifndef RC_SHAPE_H
#define RC_SHAPE_H

#include "rotochute.h"

typedef struct rc_shape_options {
    const char *kind; /* "around" (rotor speed + IM azimuth) or "over" (rotor speed + IM pitch) */
    const char *base; /* base scene (default scenes/shaping_base.yaml) */
    const char *out;  /* shaped scene to write (default scenes/shaping_KIND.yaml) */
    int max_evals;    /* optimiser budget per start (0: 800) */
    const char *assets_dir; /* rc_run_options.assets_dir of every flight (NULL: the build's) */
    int verbose;
} rc_shape_options;

/* Search and write the shaped scene.  RC_OK, or RC_ERR_* with *err. */
int rc_shape_run(const rc_shape_options *o, rc_error *err);

/* The first vertical cylinder of a scene, or -1. */
typedef struct rc_shape_geometry {
    double x_m, y_m, radius_m, height_m;
} rc_shape_geometry;
int rc_shape_cylinder(const rc_scene *sc, rc_shape_geometry *g);

/* Clearance of the vehicle, taken as a sphere about its CG at (x, y,
 * altitude), from the cylinder g ("around": from its footprint, as if
 * infinitely tall; else from the solid).  Negative inside. */
double rc_shape_point_clearance(const rc_shape_geometry *g, int around, double x_m, double y_m,
                                double altitude_m);

/* Fly sc and give the smallest rc_shape_point_clearance of its CG path,
 * sampled at 50 Hz (rc_run's on_sample), with the summary.  Returns rc_run's
 * code; *clearance NAN unless RC_OK; assets_dir as rc_run_options.assets_dir.  Reentrant: the optimiser calls it from
 * several threads at once. */
int rc_shape_fly(const rc_scene *sc, const rc_shape_geometry *g, int around, const char *assets_dir,
                 rc_summary *sum, double *clearance, rc_error *err);

#endif
