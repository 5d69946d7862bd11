/* test_oom.c - the studies' scene keys out of memory: with each allocation
 * failing in turn, rc_hash_scene and rc_run_identity return NULL, never the
 * key of an empty text (which two different scenes would share). Linked with
 * --wrap=malloc,calloc,realloc: the wrappers below fail the one chosen. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "studies.h"

#include "../oom_each.h" /* the wrappers' prototypes, oom_each */

static long fail_at = -1, n_alloc; /* the allocation that fails, -1 none */

static int fails(void)
{
    return n_alloc++ == fail_at;
}

void *__wrap_malloc(size_t n)
{
    return fails() ? NULL : __real_malloc(n);
}

void *__wrap_calloc(size_t k, size_t n)
{
    return fails() ? NULL : __real_calloc(k, n);
}

void *__wrap_realloc(void *p, size_t n)
{
    return fails() ? NULL : __real_realloc(p, n);
}

static void oom_arm(long at)
{
    n_alloc = 0;
    fail_at = at;
}

static long oom_count(void)
{
    return n_alloc;
}

static void *key(int which, void *s)
{
    return which ? rc_run_identity(s) : rc_hash_scene(s);
}

static void test_scene_keys_fail(void **state)
{
    (void)state;
    rc_error err;
    rc_scene *s = rc_scene_load(RC_SOURCE_DIR "/scenes/system1.yaml", &err);
    if (!s)
        fail_msg("%s", err.msg);
    oom_each("rc_hash_scene", key, 0, s);
    oom_each("rc_run_identity", key, 1, s);
    rc_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_keys_fail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
