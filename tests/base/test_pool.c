/* test_pool - rc_pool_run runs every index exactly once whatever the job
 * count, stops taking new items when an item asks it to, and clamps its
 * job count (0, negative, more jobs than items, more than the maximum). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdatomic.h>
#include <cmocka.h>

#include "rc_pool.h"

#define N 5000

typedef struct {
    atomic_int hits[N];
    atomic_int calls;
    size_t stop_at;
} counts;

static int count_fn(size_t i, void *user)
{
    counts *c = user;
    atomic_fetch_add(&c->hits[i], 1);
    atomic_fetch_add(&c->calls, 1);
    return c->stop_at != 0 && i == c->stop_at;
}

static void each_index_once(void **state)
{
    (void)state;
    static const int jobs[] = {-3, 0, 1, 2, 3, 8, 64, 100000};
    for (size_t j = 0; j < sizeof jobs / sizeof *jobs; j++) {
        static counts c;
        for (int i = 0; i < N; i++)
            atomic_init(&c.hits[i], 0);
        atomic_init(&c.calls, 0);
        c.stop_at = 0;
        assert_int_equal(rc_pool_run(N, jobs[j], count_fn, &c), 0);
        assert_int_equal(atomic_load(&c.calls), N);
        for (int i = 0; i < N; i++)
            assert_int_equal(atomic_load(&c.hits[i]), 1);
    }
}

static void stop_early(void **state)
{
    (void)state;
    for (int jobs = 1; jobs <= 4; jobs++) {
        static counts c;
        for (int i = 0; i < N; i++)
            atomic_init(&c.hits[i], 0);
        atomic_init(&c.calls, 0);
        c.stop_at = 100;
        assert_int_equal(rc_pool_run(N, jobs, count_fn, &c), 1);
        /* Item 100 ran; at most one item per other thread started after it. */
        assert_int_equal(atomic_load(&c.hits[100]), 1);
        assert_true(atomic_load(&c.calls) <= 101 + jobs);
        assert_int_equal(atomic_load(&c.hits[N - 1]), 0);
    }
}

static void no_items(void **state)
{
    (void)state;
    static counts c;
    atomic_init(&c.calls, 0);
    assert_int_equal(rc_pool_run(0, 4, count_fn, &c), 0);
    assert_int_equal(atomic_load(&c.calls), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_index_once),
        cmocka_unit_test(stop_early),
        cmocka_unit_test(no_items),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
