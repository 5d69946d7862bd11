/*
 * settle_share.c - a sweep settles each distinct vehicle once.
 *
 * The cases of a study mostly differ in the pulse (rotor.speed_rpm,
 * rotor.pulse_s), which acts only from power-on; their settles before it are
 * the same, state for state. rc_run_shared keeps, per process, the state at
 * the end of the first settle for each rc_settle_key (engine/settle.c) and
 * starts the next case with that key from it: the same bytes as settling
 * afresh (test studies_settle), for about a fifth of a system-1 case's time.
 * Threads share the table under a lock; a key first met by two threads at
 * once is settled by both and kept once, so results never depend on timing.
 */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "studies.h"

#define MAX_SETTLES 4096 /* distinct vehicles kept per process, at most */

typedef struct entry {
    uint64_t hash;
    char *key;
    rc_settled *st;
} entry;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static entry *tab;
static size_t n_tab;
static int enabled = 1;

void rc_settle_share_enable(int on)
{
    pthread_mutex_lock(&lock);
    enabled = on;
    pthread_mutex_unlock(&lock);
}

static uint64_t fnv1a(const char *s)
{
    uint64_t h = 1469598103934665603u;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211u;
    return h;
}

/* the kept state for key, or NULL; under the lock */
static const rc_settled *find(uint64_t h, const char *key)
{
    for (size_t i = 0; i < n_tab; i++)
        if (tab[i].hash == h && !strcmp(tab[i].key, key))
            return tab[i].st;
    return NULL;
}

int rc_run_shared(const rc_scene *sc, const rc_run_options *opt_in, rc_summary *sum, rc_error *err)
{
    rc_run_options opt = *opt_in;
    pthread_mutex_lock(&lock);
    int on = enabled;
    pthread_mutex_unlock(&lock);
    char *key = on && !opt.out_dir ? rc_settle_key(sc) : NULL;
    if (!key)
        return rc_run(sc, &opt, sum, err);
    uint64_t h = fnv1a(key);
    pthread_mutex_lock(&lock);
    const rc_settled *st = find(h, key);
    pthread_mutex_unlock(&lock); /* entries live until the process ends */
    rc_settled *fresh = NULL;
    if (st)
        opt.settled = st;
    else
        opt.settle_out = &fresh;
    int rc = rc_run(sc, &opt, sum, err);
    if (fresh) {
        pthread_mutex_lock(&lock);
        if (!find(h, key) && n_tab < MAX_SETTLES) {
            entry *t = realloc(tab, (n_tab + 1) * sizeof *tab);
            if (t) {
                tab = t;
                tab[n_tab++] = (entry){h, key, fresh};
                key = NULL;
                fresh = NULL;
            }
        }
        pthread_mutex_unlock(&lock);
        rc_settled_free(fresh);
    }
    free(key);
    return rc;
}
