/* shape.c - trajectory shaping (placeholder until the engine runs). */
#include "shape.h"
#include <stdio.h>

int rc_shape_run(const rc_shape_options *o, rc_error *err)
{
    (void)o;
    err->code = RC_ERR_RUNTIME;
    snprintf(err->msg, sizeof err->msg, "shaping not built yet");
    return RC_ERR_RUNTIME;
}
