/*
 * sweep.c - the whole study: the cases on the worker pool, the progress
 * lines, then the files (sweep_write.c).
 *
 * Order of work: the break-even searches (breakeven.c, each a few dozen
 * cases in a row: the longest items, so they go first and the short cases
 * fill in behind them) and the cases of this process (all, or
 * i % size == rank under MPI, sweep_mpi.c; the first case of each vehicle
 * first, sweep_order.c) are handed to `jobs` threads one index at a time
 * (rc_pool_run); each result lands in its slot of an array
 * indexed by case, so the files written afterwards (by rank 0 only) do not
 * depend on the number of threads or ranks.
 */
#include "sweep_internal.h"
#include "rc_base.h"
#include "rc_pool.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- progress ----------------------------------------------------------- */

typedef struct progress {
    const char *name;
    int on, tty; /* on: print at all; tty: a bar redrawn in place */
    double t0, last;
    size_t last_decile;
} progress;

static void fmt_time(char *b, size_t n, double s)
{
    if (!isfinite(s) || s < 0)
        snprintf(b, n, "--");
    else if (s < 100)
        snprintf(b, n, "%.0f s", s);
    else
        snprintf(b, n, "%dm%02ds", (int)(s / 60), (int)fmod(s, 60));
}

static void progress_print(const progress *pg, size_t done, size_t total, size_t cached,
                           size_t failed, int final)
{
    double el = now_s() - pg->t0;
    double rate = el > 0 ? (double)done / el : 0;
    double pct = total ? 100.0 * (double)done / (double)total : 100.0;
    char eta[32];
    fmt_time(eta, sizeof eta, rate > 0 ? (double)(total - done) / rate : -1);
    if (pg->tty) {
        int w = 30, fill = total ? (int)((double)w * (double)done / (double)total) : w;
        char bar[40];
        for (int i = 0; i < w; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[w] = '\0';
        fprintf(stderr,
                "\r%s [%s] %zu/%zu %5.1f%% %7.1f cases/s ETA %-8s (cached %zu, errors %zu)%s",
                pg->name, bar, done, total, pct, rate, eta, cached, failed, final ? "\n" : "");
    } else {
        fprintf(stderr,
                "sweep %s: %zu/%zu cases (%.0f%%), %.1f cases/s, ETA %s, cached %zu, errors %zu\n",
                pg->name, done, total, pct, rate, eta, cached, failed);
    }
    fflush(stderr);
}

/* A line (or bar) when due: on a TTY every 0.2 s, otherwise at each tenth
 * done or every 10 s. */
static void progress_tick(progress *pg, size_t done, size_t total, size_t cached, size_t failed)
{
    if (!pg->on || done >= total)
        return;
    double t = now_s();
    size_t decile = total ? 10 * done / total : 10;
    if ((pg->tty && t - pg->last > 0.2) ||
        (!pg->tty && (decile > pg->last_decile || t - pg->last > 10.0))) {
        progress_print(pg, done, total, cached, failed, 0);
        pg->last = t;
        pg->last_decile = decile;
    }
}

/* ---- the cases on the pool ---------------------------------------------- */

typedef struct work {
    const rc_study *st;
    const char *cache_dir;
    const char *assets_dir;
    rc_case_result *res;
    size_t *todo; /* case indices of this process */
    size_t n_todo;
    rc_be_item *be; /* break-even searches, pool items 0 .. n_be-1 */
    size_t n_be;
    long max_new;
    pthread_mutex_t mu; /* guards what follows */
    size_t done, cached, failed, fresh;
    int stop, oom;
    progress pg;
} work;

static void eval_case(const work *w, size_t c, rc_case_result *r)
{
    rc_error err = {0};
    rc_scene *sc = rc_study_case_scene(w->st, c, &err);
    if (!sc && err.code == RC_ERR_RUNTIME) /* memory ran short (a bad value is RC_ERR_INPUT) */
        rc_case_result_nomem(r);
    if (!sc && err.code != RC_ERR_RUNTIME)
        rc_case_result_fail(r, err.code ? err.code : RC_ERR_INPUT, err.msg);
    if (!sc)
        return;
    rc_eval_scene(sc, w->cache_dir, w->assets_dir, r);
    rc_scene_free(sc);
}

static int work_item(size_t i, void *user)
{
    work *w = user;
    if (i < w->n_be) {
        rc_breakeven_solve(&w->be[i]);
        return w->be[i].oom; /* a void search stops the sweep */
    }
    size_t c = w->todo[i - w->n_be];
    rc_case_result r = {0};
    eval_case(w, c, &r);
    pthread_mutex_lock(&w->mu);
    w->res[c] = r;
    w->done++;
    if (r.cached)
        w->cached++;
    else
        w->fresh++;
    if (r.code != RC_OK)
        w->failed++;
    if (rc_case_result_oom(&r))
        w->oom = w->stop = 1;
    if (w->max_new > 0 && (long)w->fresh >= w->max_new)
        w->stop = 1;
    progress_tick(&w->pg, w->done, w->n_todo, w->cached, w->failed);
    int stop = w->stop;
    pthread_mutex_unlock(&w->mu);
    return stop;
}

/* Runs w's items on `jobs` threads. 1: stopped before every case ran. */
static int run_work(work *w, int jobs, int prog)
{
    pthread_mutex_init(&w->mu, NULL);
    w->pg.name = rc_study_name(w->st);
    w->pg.on = prog >= 0;
    w->pg.tty = prog == 0 && isatty(2);
    w->pg.t0 = w->pg.last = now_s();
    rc_pool_run(w->n_be + w->n_todo, jobs, work_item, w);
    if (w->pg.on)
        progress_print(&w->pg, w->done, w->n_todo, w->cached, w->failed, 1);
    pthread_mutex_destroy(&w->mu);
    for (size_t i = 0; i < w->n_be; i++)
        w->oom |= w->be[i].oom;
    return w->done < w->n_todo;
}

/* ---- the whole study -------------------------------------------------- */

/* DIR, DIR/cache when used, and no results.csv until the new set is
 * complete (it marks a complete folder, docs/formats.md). */
static int prepare_dir(const rc_sweep_options *opt, int rank, char *cache_dir, size_t cap,
                       rc_error *err)
{
    const char *dir = opt->out_dir;
    snprintf(cache_dir, cap, "%s/cache", dir);
    if (rc_mkdir_p(dir, err->msg, sizeof err->msg) != 0 ||
        (opt->use_cache && rc_mkdir_p(cache_dir, err->msg, sizeof err->msg) != 0)) {
        err->code = RC_ERR_RUNTIME;
        return RC_ERR_RUNTIME;
    }
    char marker[4200];
    snprintf(marker, sizeof marker, "%s/results.csv", dir);
    if (rank == 0 && unlink(marker) != 0 && errno != ENOENT) {
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "%.900s: cannot replace: %s", marker, strerror(errno));
        return RC_ERR_RUNTIME;
    }
    return RC_OK;
}

/* The range of each `collect:` quantity, on stderr. */
static void print_collect(const rc_study *st, const rc_case_result *res)
{
    for (size_t i = 0; i < st->n_collect; i++) {
        size_t qi = rc_result_column_index(st->collect[i]);
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (size_t c = 0; c < st->n_cases; c++)
            if (res[c].code == RC_OK && res[c].vals && isfinite(res[c].vals[qi])) {
                lo = fmin(lo, res[c].vals[qi]);
                hi = fmax(hi, res[c].vals[qi]);
            }
        fprintf(stderr, "  %-28s %12.6g .. %-12.6g\n", st->collect[i], lo, hi);
    }
}

/* rank 0's files; results.csv last: it marks a complete folder */
static int write_files(const rc_study *st, const rc_case_result *res, const rc_be_item *be,
                       const char *dir, rc_error *err)
{
    int rc = RC_OK;
    if (st->n_derived)
        rc = rc_sweep_write_derived(st, res, dir, err);
    for (size_t i = 0; i < st->n_ellipses && rc == RC_OK; i++)
        rc = rc_sweep_write_ellipses(st, &st->ellipse[i], res, dir, err);
    if (rc == RC_OK && be)
        rc = rc_sweep_write_breakeven(st, be, dir, err);
    if (rc == RC_OK)
        rc = rc_sweep_write_results(st, res, dir, err);
    return rc;
}

static void free_work(work *w, size_t n_cases)
{
    for (size_t c = 0; w->res && c < n_cases; c++)
        rc_case_result_clear(&w->res[c]);
    for (size_t i = 0; i < w->n_be; i++)
        free(w->be[i].error);
    free(w->res);
    free(w->todo);
    free(w->be);
}

/* The pool's items: this process's cases and (rank 0) the break-even
 * searches. */
static int plan_work(const rc_study *st, const char *cache_dir, const char *assets_dir, int rank,
                     int size, work *w, rc_error *err)
{
    size_t n = st->n_cases ? st->n_cases : 1;
    size_t *todo = calloc(n, sizeof *todo);
    w->todo = todo;
    w->res = calloc(n, sizeof *w->res);
    w->n_be = rank == 0 && st->breakeven.enabled ? st->breakeven.n_values : 0;
    w->be = w->n_be ? calloc(w->n_be, sizeof *w->be) : NULL;
    if (!todo || !w->res || (w->n_be && !w->be)) {
        w->n_be = 0;
        return rc_sweep_nomem(err, "the sweep's cases");
    }
    for (size_t c = (size_t)rank; c < st->n_cases; c += (size_t)size)
        todo[w->n_todo++] = c;
    rc_sweep_order(st, todo, w->n_todo);
    for (size_t i = 0; i < w->n_be; i++)
        w->be[i] = (rc_be_item){.st = st, .cache_dir = cache_dir, .assets_dir = assets_dir, .v = i};
    w->st = st;
    w->cache_dir = cache_dir;
    w->assets_dir = assets_dir;
    return RC_OK;
}

int rc_sweep_run(const rc_study *st, const rc_sweep_options *opt, rc_error *err)
{
    int rank, size;
    rc_sweep_mpi_setup(opt->mpi, &rank, &size);
    char cache_dir[4200];
    if (prepare_dir(opt, rank, cache_dir, sizeof cache_dir, err) != RC_OK)
        return RC_ERR_RUNTIME;
    work w;
    memset(&w, 0, sizeof w);
    w.max_new = opt->max_new;
    int rc = plan_work(st, opt->use_cache ? cache_dir : NULL, opt->assets_dir, rank, size, &w, err);
    int prog = rank == 0 ? opt->progress : -1;
    if (rc == RC_OK && rank == 0 && prog >= 0 && size > 1)
        fprintf(stderr, "sweep %s: %zu cases over %d MPI ranks x %d threads\n", st->name,
                st->n_cases, size, opt->jobs);
    int stopped = rc_sweep_mpi_any(rc != RC_OK || run_work(&w, opt->jobs, prog), size);
    if (rc == RC_OK && !stopped && size > 1)
        rc = rc_sweep_mpi_gather(w.res, st->n_cases, rank, size, err);
    if (rc == RC_OK && w.oom) {
        rc = rc_sweep_nomem(err, "a case's result");
    } else if (rc == RC_OK && stopped) {
        err->code = RC_ERR_RUNTIME;
        snprintf(
            err->msg, sizeof err->msg,
            "%s: stopped after %ld new cases as asked; the cache keeps them, run again to resume",
            st->name, opt->max_new);
        rc = RC_ERR_RUNTIME;
    } else if (rc == RC_OK && rank == 0) {
        rc = write_files(st, w.res, st->breakeven.enabled ? w.be : NULL, opt->out_dir, err);
        if (rc == RC_OK && prog >= 0)
            print_collect(st, w.res);
    }
    free_work(&w, st->n_cases);
    return rc;
}
