/* shape.h - trajectory shaping (CALIBRATION.md C6) with Nelder-Mead. */
#ifndef RC_SHAPE_H
#define RC_SHAPE_H

#include "rotochute.h"

typedef struct rc_shape_options {
    const char *kind;  /* "around" or "over" */
    const char *base;  /* base scene (default scenes/studies/base_shaping.yaml) */
    const char *out;   /* shaped scene to write (default scenes/shaping_KIND.yaml) */
    int max_evals;     /* optimiser budget (0: default) */
    int verbose;
} rc_shape_options;

int rc_shape_run(const rc_shape_options *o, rc_error *err);

#endif
