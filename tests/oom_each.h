/* oom_each.h - the out-of-memory loop of the tests linked with
 * --wrap=malloc,calloc,realloc (tests/engine/test_oom.c,
 * tests/studies/test_oom.c). The including file defines
 * oom_arm(i) (make allocation i, counted from the arm, fail; -1 none) and
 * oom_count() (the allocations since the arm) and the three wrappers, and
 * includes this after <cmocka.h> and <stdlib.h>. */
#ifndef OOM_EACH_H
#define OOM_EACH_H

#include <stddef.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);

static void oom_arm(long at);
static long oom_count(void);

/* CALL(WHICH, USER) succeeds with no failure, and returns NULL with each of
 * its allocations failing in turn (never a crash, never a partial result). */
static void oom_each(const char *name, void *(*call)(int, void *), int which, void *user)
{
    for (long i = -1;; i++) {
        oom_arm(i);
        void *r = call(which, user);
        long total = oom_count();
        oom_arm(-1);
        int got = r != NULL;
        free(r);
        if (i < 0 && !got)
            fail_msg("%s: NULL without a failed allocation", name);
        if (i >= 0 && got)
            fail_msg("%s: allocation %ld of %ld failed, yet a result", name, i + 1, total);
        if (i + 1 >= total)
            break;
    }
}

#endif
