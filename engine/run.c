/* temporary: replaced by the engine proper within the hour */
#include "rotochute.h"
#include <stdio.h>
int rc_run(const rc_scene *s, const rc_run_options *opt, rc_summary *sum, rc_error *err)
{
    (void)s; (void)opt; (void)sum;
    snprintf(err->msg, sizeof err->msg, "engine not built yet");
    err->code = RC_ERR_RUNTIME;
    return RC_ERR_RUNTIME;
}
