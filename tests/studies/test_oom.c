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

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);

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

static void test_scene_keys_fail(void **state)
{
    (void)state;
    rc_error err;
    rc_scene *s = rc_scene_load(RC_SOURCE_DIR "/scenes/system1.yaml", &err);
    if (!s)
        fail_msg("%s", err.msg);
    for (int f = 0; f < 2; f++) {
        const char *name = f ? "rc_run_identity" : "rc_hash_scene";
        for (long i = -1;; i++) {
            n_alloc = 0;
            fail_at = i;
            char *k = f ? rc_run_identity(s) : rc_hash_scene(s);
            long total = n_alloc;
            fail_at = -1;
            if (i < 0 && !k)
                fail_msg("%s: NULL without a failed allocation", name);
            if (i >= 0 && k)
                fail_msg("%s: allocation %ld of %ld failed, yet a key (%.40s)", name, i + 1, total,
                         k);
            free(k);
            if (i + 1 >= total)
                break;
        }
    }
    rc_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_keys_fail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
