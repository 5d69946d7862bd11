/*
 * bench_engine - wall time of whole hops (settle, pulse, flight, landing,
 * rest) on one core: median of N runs per scene, plus steps and time per
 * step, and the median of the thread's CPU time (which the other work on a
 * loaded machine moves far less than the wall time).  Target (issue 16):
 * system 1 under 10 ms per hop.
 *
 *   bench_engine [--runs N] [--set KEY=VALUE]... [SCENE...]
 *   (default scenes: scenes/system1.yaml scenes/system2.yaml; --set applies to each)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "rotochute.h"

/* Seconds of CPU time of the calling thread. */
static double thread_cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int runs = 5;
    const char *scenes[64], *sets[64];
    int ns = 0, nset = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--set") && i + 1 < argc && nset < 64)
            sets[nset++] = argv[++i];
        else if (ns < 64)
            scenes[ns++] = argv[i];
    }
    if (runs < 1 || runs > 1000)
        runs = 5;
    if (ns == 0) {
        scenes[ns++] = RC_BENCH_SOURCE "/scenes/system1.yaml";
        scenes[ns++] = RC_BENCH_SOURCE "/scenes/system2.yaml";
    }
    printf("%-14s %6s %10s %10s %10s %12s %10s %10s\n", "scene", "runs", "median_ms", "min_ms",
           "max_ms", "steps", "ns/step", "cpu_ms");
    for (int k = 0; k < ns; k++) {
        rc_error err;
        rc_scene *s = rc_scene_load(scenes[k], &err);
        if (!s) {
            fprintf(stderr, "bench_engine: %s\n", err.msg);
            return 2;
        }
        for (int j = 0; j < nset; j++)
            if (rc_scene_set_arg(s, sets[j], &err)) {
                fprintf(stderr, "bench_engine: %s\n", err.msg);
                return 2;
            }
        double *t = malloc((size_t)runs * sizeof *t), *cpu = malloc((size_t)runs * sizeof *cpu);
        rc_summary sum;
        rc_run_options opt = {0};
        for (int r = 0; r < runs; r++) {
            double t0 = bench_now(), c0 = thread_cpu_now();
            if (rc_run(s, &opt, &sum, &err)) {
                fprintf(stderr, "bench_engine: %s\n", err.msg);
                return 1;
            }
            t[r] = bench_now() - t0;
            cpu[r] = thread_cpu_now() - c0;
        }
        qsort(t, (size_t)runs, sizeof *t, bench_cmp);
        double med = t[runs / 2];
        double cpu_med = bench_median(cpu, runs);
        printf("%-14s %6d %10.2f %10.2f %10.2f %12ld %10.0f %10.2f\n", rc_scene_name(s), runs,
               med * 1e3, t[0] * 1e3, t[runs - 1] * 1e3, sum.steps, med / (double)sum.steps * 1e9,
               cpu_med * 1e3);
        free(t);
        free(cpu);
        rc_scene_free(s);
    }
    return 0;
}
