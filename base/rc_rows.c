/* rc_rows.c - records formatted in order on a thread of their own (rc_rows.h). */
#include "rc_rows.h"

#include <pthread.h>
#include <stdlib.h>

enum {
    CHUNK = 128, /* records per hand-over: one wake-up per chunk */
    NCHUNK = 4,  /* chunks in flight before the producer waits (few: each
                  * new page costs its first touch a fault) */
};

struct rc_rows {
    FILE *fp;
    size_t bytes;
    rc_rows_fmt fmt;
    void *ctx;
    unsigned char *buf;   /* NCHUNK chunks of CHUNK records */
    size_t count[NCHUNK]; /* records in each chunk */
    size_t fill;          /* records in the chunk being filled, tail % NCHUNK */
    /* under mu: chunks [head, tail) are the thread's */
    unsigned head, tail;
    int closing, waiting, threaded;
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
};

static unsigned char *chunk(const rc_rows *r, unsigned k)
{
    return r->buf + (size_t)(k % NCHUNK) * CHUNK * r->bytes;
}

static void format_chunk(const rc_rows *r, unsigned k, size_t n)
{
    const unsigned char *c = chunk(r, k);
    for (size_t i = 0; i < n; i++)
        r->fmt(r->fp, c + i * r->bytes, r->ctx);
}

static void *formatting(void *arg)
{
    rc_rows *r = arg;
    pthread_mutex_lock(&r->mu);
    for (;;) {
        while (r->head == r->tail && !r->closing)
            pthread_cond_wait(&r->cv, &r->mu);
        if (r->head == r->tail)
            break;
        unsigned k = r->head;
        size_t n = r->count[k % NCHUNK];
        pthread_mutex_unlock(&r->mu);
        format_chunk(r, k, n);
        pthread_mutex_lock(&r->mu);
        r->head++;
        if (r->waiting)
            pthread_cond_broadcast(&r->cv);
    }
    pthread_mutex_unlock(&r->mu);
    return NULL;
}

rc_rows *rc_rows_open(FILE *fp, size_t record_bytes, rc_rows_fmt fmt, void *ctx)
{
    rc_rows *r = calloc(1, sizeof *r);
    if (!r || !record_bytes || !(r->buf = malloc((size_t)NCHUNK * CHUNK * record_bytes))) {
        free(r);
        return NULL;
    }
    r->fp = fp;
    r->bytes = record_bytes;
    r->fmt = fmt;
    r->ctx = ctx;
    if (pthread_mutex_init(&r->mu, NULL) == 0) {
        if (pthread_cond_init(&r->cv, NULL) == 0) {
            r->threaded = pthread_create(&r->th, NULL, formatting, r) == 0;
            if (!r->threaded)
                pthread_cond_destroy(&r->cv);
        }
        if (!r->threaded)
            pthread_mutex_destroy(&r->mu);
    }
    return r;
}

void *rc_rows_next(rc_rows *r)
{
    return chunk(r, r->tail) + r->fill * r->bytes;
}

/* The chunk being filled to the thread (or formatted here, without one). */
static void hand_over(rc_rows *r)
{
    if (!r->threaded) {
        format_chunk(r, r->tail, r->fill);
        r->fill = 0;
        return;
    }
    pthread_mutex_lock(&r->mu);
    r->count[r->tail % NCHUNK] = r->fill;
    r->tail++;
    pthread_cond_broadcast(&r->cv);
    while (r->tail - r->head == NCHUNK) {
        r->waiting = 1;
        pthread_cond_wait(&r->cv, &r->mu);
        r->waiting = 0;
    }
    pthread_mutex_unlock(&r->mu);
    r->fill = 0;
}

void rc_rows_push(rc_rows *r)
{
    if (++r->fill == CHUNK)
        hand_over(r);
}

void rc_rows_finish(rc_rows *r)
{
    if (r && r->fill)
        hand_over(r);
}

void rc_rows_close(rc_rows *r)
{
    if (!r)
        return;
    rc_rows_finish(r);
    if (r->threaded) {
        pthread_mutex_lock(&r->mu);
        r->closing = 1;
        pthread_cond_broadcast(&r->cv);
        pthread_mutex_unlock(&r->mu);
        pthread_join(r->th, NULL);
        pthread_mutex_destroy(&r->mu);
        pthread_cond_destroy(&r->cv);
    }
    free(r->buf);
    free(r);
}
