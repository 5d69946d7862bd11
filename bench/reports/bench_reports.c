/* bench_reports.c - `bench_reports WORK [RUNS]`: the paper report from the
 * results cached in WORK (as `rotochute report paper --work WORK` leaves
 * them), median wall time of RUNS builds and the PDF size; then the same
 * figures drawn by matplotlib (bench/reports/mpl_figures.py) from the same
 * files, median of 3, and the ratio. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

#include "bench.h"
#include "rp_report.h"

/* Runs the report `runs` times; wall and CPU seconds of each, sorted, into
 * t and cpu. Returns -1 (message printed) if a run fails. */
static int time_report(const rp_options *opt, const rp_paper_inputs *in, int runs, double *t,
                       double *cpu)
{
    for (int i = 0; i < runs; i++) {
        rp_error e;
        double c0 = (double)clock() / CLOCKS_PER_SEC, t0 = bench_now();
        if (rp_report_paper(opt, in, &e) != 0) {
            fprintf(stderr, "bench_reports: %s\n", e.msg);
            return -1;
        }
        t[i] = bench_now() - t0;
        cpu[i] = (double)clock() / CLOCKS_PER_SEC - c0;
    }
    qsort(t, (size_t)runs, sizeof *t, bench_cmp);
    qsort(cpu, (size_t)runs, sizeof *cpu, bench_cmp);
    return 0;
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static char bufs[16][4096];
static int nb;

static const char *in_work(const char *work, const char *rel)
{
    char *b = bufs[nb++];
    snprintf(b, 4096, "%s/%s", work, rel);
    return exists(b) ? b : NULL;
}

/* WORK/studies/NAME/FILE: the papers' studies by name, as `report paper`
 * takes them (scenes/studies also holds variants that share a prefix) */
static const char *study(const char *work, const char *name, const char *file)
{
    char rel[1024];
    snprintf(rel, sizeof rel, "studies/%.200s/%s", name, file);
    return in_work(work, rel);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_reports WORK [RUNS [--no-mpl]]\n"
                        "WORK as left by `rotochute report paper --work WORK`\n");
        return 2;
    }
    const char *work = argv[1];
    int runs = argc > 2 ? atoi(argv[2]) : 5;
    int mpl = !(argc > 3 && !strcmp(argv[3], "--no-mpl")); /* our figures only */
    if (runs < 1)
        runs = 1;
    rp_paper_inputs in;
    memset(&in, 0, sizeof in);
    in.system1 = in_work(work, "system1");
    in.system2 = in_work(work, "system2");
    in.jgcd_validation = in_work(work, "jgcd_validation");
    in.hop_sequence = in_work(work, "hop_sequence");
    in.shaping_around = in_work(work, "shaping_around");
    in.shaping_over = in_work(work, "shaping_over");
    in.c2_results = study(work, "c2_battery_im", "results.csv");
    in.c3_results = study(work, "c3_mass", "results.csv");
    in.c4_results = study(work, "c4_pulse", "results.csv");
    in.c5_results = study(work, "c5_wind", "results.csv");
    in.c5_ellipses = study(work, "c5_wind", "ellipses.csv");
    in.c5_breakeven = study(work, "c5_wind", "breakeven.csv");
    in.c7_results = study(work, "c7_altitude", "results.csv");
    in.c2_uncertainty = study(work, "c2_uncertainty", "derived.csv");
    in.validation_csv = in_work(work, "validation/validation.csv");
    char out[4096];
    snprintf(out, sizeof out, "%s/bench_report.pdf", work);
    rp_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_pdf = out;
    opt.version = "bench";
    /* the full report once more without key frames: the figures alone are
     * what matplotlib draws below */
    char out2[4200];
    snprintf(out2, sizeof out2, "%s/bench_report_figures.pdf", work);
    rp_options fig_only = opt;
    fig_only.out_pdf = out2;
    fig_only.no_keyframes = 1;
    double *tf = calloc((size_t)runs, sizeof *tf), *cf = calloc((size_t)runs, sizeof *cf);
    if (time_report(&fig_only, &in, runs, tf, cf) != 0)
        return 1;
    struct stat st2;
    stat(out2, &st2);
    double fig_wall = tf[runs / 2], fig_cpu = cf[runs / 2];
    printf("report without key frames (the figures matplotlib also draws): median %.3f s wall, "
           "%.3f s CPU; PDF %.1f kB\n",
           fig_wall, fig_cpu, (double)st2.st_size / 1024.0);
    free(tf);
    free(cf);
    double *t = calloc((size_t)runs, sizeof *t), *cpu = calloc((size_t)runs, sizeof *cpu);
    if (time_report(&opt, &in, runs, t, cpu) != 0)
        return 1;
    struct stat st;
    stat(out, &st);
    double med = t[runs / 2];
    printf("report (cairo, from cache): median %.3f s over %d runs (min %.3f, max %.3f); PDF %.1f "
           "kB\n",
           med, runs, t[0], t[runs - 1], (double)st.st_size / 1024.0);
    double cpu_med = cpu[runs / 2];
    printf("report CPU time (this process): median %.3f s\n", cpu_med);
    free(t);
    free(cpu);

    if (!mpl)
        return 0;
    /* matplotlib: the same figures from the same files */
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s %s %s/bench_mpl.pdf > %s/bench_mpl.log 2>&1",
             RP_MPL_SCRIPT, work, work, work);
    double m[3];
    for (int i = 0; i < 3; i++) {
        double t0 = bench_now();
        int rc = system(cmd);
        m[i] = bench_now() - t0;
        if (rc != 0) {
            fprintf(stderr, "bench_reports: matplotlib run failed (see %s/bench_mpl.log)\n", work);
            return 1;
        }
    }
    qsort(m, 3, sizeof *m, bench_cmp);
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    double mcpu = ((double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
                   (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec) /
                  3.0;
    snprintf(cmd, sizeof cmd, "%s/bench_mpl.pdf", work);
    stat(cmd, &st);
    printf("matplotlib (same figures, same CSVs): median %.3f s over 3 runs; PDF %.1f kB\n", m[1],
           (double)st.st_size / 1024.0);
    printf("ratio matplotlib / cairo, full report: %.1fx wall; CPU %.3f s vs %.3f s: %.1fx\n",
           m[1] / med, mcpu, cpu_med, mcpu / cpu_med);
    printf("ratio matplotlib / cairo, same figures (no key frames): %.1fx wall, %.1fx CPU\n",
           m[1] / fig_wall, mcpu / fig_cpu);
    snprintf(cmd, sizeof cmd, "%s/bench_mpl.log", work);
    FILE *fp = fopen(cmd, "r");
    char line[256];
    double draw = 0;
    while (fp && fgets(line, sizeof line, fp))
        if (sscanf(line, "mpl_draw_s %lf", &draw) == 1)
            printf("matplotlib drawing alone (after its imports, last run): %.3f s; ratio to the "
                   "figures-only report %.1fx\n",
                   draw, draw / fig_wall);
    if (fp)
        fclose(fp);
    return 0;
}
