/*
 * bench_schedule.c - how well the sweep's hand-out order keeps N threads
 * busy, apart from the machine: each item of a study (its cases, its
 * break-even searches) is run once on one thread and its CPU time taken
 * (CLOCK_THREAD_CPUTIME_ID: little moved by other load on the machine); then
 * the pool is replayed with those times on N workers, each taking the next
 * item when it is free, for the hand-out orders
 *   before: the cases in case order, then (after a barrier) the searches;
 *   after:  the searches first, then the cases with each vehicle's first
 *           case first (studies/sweep.c, sweep_order.c).
 * Prints per study the items' CPU time, the replayed makespans and the
 * speed-up over one thread they allow (the ideal is N). What the machine
 * adds (two threads sharing caches and memory) is not in these figures: the
 * wall-clock bench (bench_studies.sh) has it.
 *   bench_schedule JOBS STUDY.yaml...
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sweep_internal.h"

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Greedy list scheduling of t[order[0..n)] on `jobs` workers from the
 * given start times; returns the makespan, and the workers' free times in
 * free_at. */
static double replay(const double *t, const size_t *order, size_t n, int jobs, double *free_at)
{
    for (size_t i = 0; i < n; i++) {
        int w = 0;
        for (int k = 1; k < jobs; k++)
            if (free_at[k] < free_at[w])
                w = k;
        free_at[w] += t[order[i]];
    }
    double m = 0;
    for (int k = 0; k < jobs; k++)
        m = free_at[k] > m ? free_at[k] : m;
    return m;
}

static void bench(const char *path, int jobs)
{
    rc_error err = {0};
    rc_study *st = rc_study_load(path, &err);
    if (!st) {
        fprintf(stderr, "%s\n", err.msg);
        exit(2);
    }
    size_t nc = st->n_cases, nb = st->breakeven.enabled ? st->breakeven.n_values : 0;
    double *t = calloc(nc + nb, sizeof *t); /* cases 0..nc-1, then the searches */
    size_t *order = calloc(nc + nb, sizeof *order);
    if (!t || !order)
        exit(1);
    for (size_t i = 0; i < nc; i++)
        order[i] = i;
    rc_sweep_order(st, order, nc); /* timed in the order the sweep runs them (the settles) */
    double total = 0;
    for (size_t i = 0; i < nc; i++) {
        size_t c = order[i];
        double t0 = cpu_now();
        rc_scene *sc = rc_study_case_scene(st, c, &err);
        rc_case_result r = {0};
        if (sc)
            rc_eval_scene(sc, NULL, NULL, &r);
        rc_scene_free(sc);
        rc_case_result_clear(&r);
        t[c] = cpu_now() - t0;
        total += t[c];
    }
    for (size_t i = 0; i < nb; i++) {
        rc_be_item it = {.st = st, .v = i};
        double t0 = cpu_now();
        rc_breakeven_solve(&it);
        t[nc + i] = cpu_now() - t0;
        total += t[nc + i];
        free(it.error);
    }
    double free_at[256] = {0};
    /* before: case order, a barrier, the searches */
    size_t *natural = calloc(nc + nb, sizeof *natural);
    if (!natural)
        exit(1);
    for (size_t i = 0; i < nc + nb; i++)
        natural[i] = i;
    double m1 = replay(t, natural, nc, jobs, free_at);
    for (int k = 0; k < jobs; k++)
        free_at[k] = m1;
    double before = nb ? replay(t, natural + nc, nb, jobs, free_at) : m1;
    /* after: the searches, then the cases in the sweep's order */
    size_t *after = calloc(nc + nb, sizeof *after);
    if (!after)
        exit(1);
    for (size_t i = 0; i < nb; i++)
        after[i] = nc + i;
    memcpy(after + nb, order, nc * sizeof *order);
    memset(free_at, 0, sizeof free_at);
    double aft = replay(t, after, nc + nb, jobs, free_at);
    printf("%-20s %6zu %4zu %9.3f %9.3f %7.3f %9.3f %7.3f\n", rc_study_name(st), nc, nb, total,
           before, total / before, aft, total / aft);
    free(t), free(order), free(natural), free(after);
    rc_study_free(st);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: bench_schedule JOBS STUDY.yaml...\n");
        return 2;
    }
    int jobs = atoi(argv[1]);
    if (jobs < 1 || jobs > 256)
        return 2;
    printf("%-20s %6s %4s %9s %9s %7s %9s %7s   (CPU s; replayed on %d workers)\n", "study",
           "cases", "srch", "cpu_s", "before_s", "speedup", "after_s", "speedup", jobs);
    for (int i = 2; i < argc; i++)
        bench(argv[i], jobs);
    return 0;
}
