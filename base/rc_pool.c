/* rc_pool.c - see rc_pool.h. */
#include "rc_pool.h"

#include <pthread.h>
#include <stdatomic.h>

typedef struct {
    size_t n;
    rc_pool_fn fn;
    void *user;
    atomic_size_t next;
    atomic_int stop;
} pool;

static void *pool_worker(void *arg)
{
    pool *p = arg;
    while (!atomic_load(&p->stop)) {
        size_t i = atomic_fetch_add(&p->next, 1);
        if (i >= p->n)
            break;
        if (p->fn(i, p->user))
            atomic_store(&p->stop, 1);
    }
    return NULL;
}

int rc_pool_run(size_t n, int jobs, rc_pool_fn fn, void *user)
{
    pool p = {.n = n, .fn = fn, .user = user};
    atomic_init(&p.next, 0);
    atomic_init(&p.stop, 0);
    if (jobs < 1)
        jobs = 1;
    if (jobs > RC_POOL_MAX_JOBS)
        jobs = RC_POOL_MAX_JOBS;
    if ((size_t)jobs > n)
        jobs = n > 0 ? (int)n : 1;
    pthread_t th[RC_POOL_MAX_JOBS];
    int started = 0;
    for (int i = 1; i < jobs; i++)
        if (pthread_create(&th[started], NULL, pool_worker, &p) == 0)
            started++;
    pool_worker(&p);
    for (int i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    return atomic_load(&p.stop) ? 1 : 0;
}
