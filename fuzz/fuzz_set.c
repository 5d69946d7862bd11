/* fuzz_set.c - `--set KEY=VALUE`: each input line is one option, applied in
 * turn to the system-1 scene as `rotochute run --set` does. */
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "rotochute.h"

static rc_scene *base;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rc_error err = {0};
    if (!base && !(base = rc_scene_load(RC_FUZZ_SCENES "/system1.yaml", &err)))
        abort();
    char *text = fuzz_string(data, size);
    rc_scene *s = rc_scene_clone(base);
    char *save = NULL;
    int n = 0;
    for (char *line = strtok_r(text, "\n", &save); line && n < 64;
         line = strtok_r(NULL, "\n", &save), n++)
        if (rc_scene_set_arg(s, line, &err) != RC_OK)
            fuzz_expect_input_error(err.code, err.msg);
    free(rc_scene_canonical(s));
    rc_scene_free(s);
    free(text);
    return 0;
}
