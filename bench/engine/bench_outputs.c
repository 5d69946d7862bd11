/*
 * bench_outputs - what each output of `rotochute run` costs: the system-1
 * hop in-process with no files, with summary.json only, with history.csv,
 * with snapshots.rcs, and with all three, each configuration writing over
 * its own folder's previous run (as a user re-running a scene does), and
 * all three into a new folder each time (the old one removed and the disk
 * synced before the clock starts). The configurations take turns run by
 * run, so the shared machine's drift falls on all alike. Then the number
 * formatting of history.csv alone (rc_fmt_g9 against snprintf "%.9g" on
 * the values of the hop's rows); then the commit floor: each file's bytes
 * written again through rc_out (write, fsync, rename, folder fsync) without
 * any formatting, what the file system alone costs, renamed over the old
 * copy and written over it (RC_OUT_RECYCLE), and the three committed as
 * one set, as rc_run does (rc_out_commit_set). Each configuration also
 * shows the CPU time of the simulating thread (cpu_ms): the writer and
 * formatting threads' work and the disk waits are not in it.
 * Medians and ranges.
 *
 *   bench_outputs [--runs N] [--out DIR] [SCENE]   (default scenes/system1.yaml, /tmp)
 * Target (issue 16): all three files cost at most 30 % over the simulation.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "model.h"
#include "rc_base.h"
#include "rotochute.h"

enum { NCFG_MAX = 8 };

/* CPU time of the calling thread (s): what the simulation's own thread
 * spends, the writer's thread and the waits for the disk left out, so less
 * moved by the shared machine's load than the wall time. */
static double thread_cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The whole of PATH (NULL when it cannot be read). */
static char *slurp(const char *path, size_t *n)
{
    FILE *in = fopen(path, "rb");
    char *data = NULL;
    *n = 0;
    if (in && fseek(in, 0, SEEK_END) == 0) {
        long len = ftell(in);
        data = len > 0 ? malloc((size_t)len) : NULL;
        rewind(in);
        *n = data && fread(data, 1, (size_t)len, in) == (size_t)len ? (size_t)len : 0;
    }
    if (in)
        fclose(in);
    if (!*n) {
        free(data);
        data = NULL;
    }
    return data;
}

/* The three files' bytes committed as rc_run commits them, a set
 * (rc_out_commit_set: write-back started for all, their syncs, the two
 * renames, a folder sync, the marker's rename, a folder sync), over the
 * old copies. Returns the seconds, or -1. */
static double commit_set_once(const char *out, const char *const files[3], char *const data[3],
                              const size_t n[3])
{
    rc_out *o[3];
    char path[1200], e2[1300];
    double t0 = bench_now();
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/floor.%s", out, files[i]);
        o[i] = rc_out_open(path, i < 2 ? RC_OUT_RECYCLE : 0, e2, sizeof e2); /* as rc_run */
        if (!o[i])
            return -1;
        fwrite(data[i], 1, n[i], rc_out_fp(o[i]));
        rc_out_writeback(o[i]);
    }
    return rc_out_commit_set(o, 2, o[2], e2, sizeof e2) ? -1 : bench_now() - t0;
}

/* A run folder's files and the folder (what bench_outputs wrote). */
static void remove_run(const char *d)
{
    static const char *const names[3] = {"history.csv", "snapshots.rcs", "summary.json"};
    char path[4400];
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", d, names[i]);
        remove(path);
    }
    remove(d);
}

/* The floor the file system sets: each file's bytes written again through
 * rc_out (write, fsync, rename over the old copy, fsync of the folder), one
 * file after the other, with no formatting at all; then the three as the
 * set rc_run commits. */
static void commit_floor(const char *out, const char *const files[3])
{
    char path[1300], copy[1300], e2[1400];
    char *data[3];
    size_t n[3];
    printf("%-28s %9s %9s %9s %9s   (write + fsync + rename + folder fsync, 5 runs)\n",
           "commit floor", "median_ms", "min_ms", "max_ms", "bytes");
    int ok = 1;
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", out, files[i]);
        data[i] = slurp(path, &n[i]);
        ok &= data[i] != NULL;
    }
    for (int i = 0; ok && i < 6; i++) {
        int f = i % 3, flags = i < 3 ? 0 : RC_OUT_RECYCLE;
        snprintf(copy, sizeof copy, "%s/floor.%s", out, files[f]);
        double tw[5];
        int fok =
            rc_out_write_file(copy, data[f], n[f], flags, e2, sizeof e2) == 0; /* the old copy */
        for (int r = 0; fok && r < 5; r++) {
            double t0 = bench_now();
            fok = rc_out_write_file(copy, data[f], n[f], flags, e2, sizeof e2) == 0;
            tw[r] = bench_now() - t0;
        }
        if (fok) {
            char label[64];
            snprintf(label, sizeof label, "%s, %s", files[f],
                     flags ? "written over" : "renamed over");
            double med = bench_median(tw, 5);
            printf("%-28s %9.2f %9.2f %9.2f %9zu\n", label, med * 1e3, tw[0] * 1e3, tw[4] * 1e3,
                   n[f]);
        }
        ok &= fok;
    }
    double ts[5];
    for (int r = 0; ok && r < 5; r++)
        ok = (ts[r] = commit_set_once(out, files, data, n)) >= 0;
    if (ok) {
        double med = bench_median(ts, 5);
        printf("%-28s %9.2f %9.2f %9.2f   (the three as one set, as rc_run: 3 file syncs "
               "sharing commits, 2 folder syncs)\n",
               "as a set", med * 1e3, ts[0] * 1e3, ts[4] * 1e3);
    }
    for (int i = 0; i < 3; i++) {
        snprintf(copy, sizeof copy, "%s/floor.%s", out, files[i]);
        remove(copy);
        free(data[i]);
    }
}

int main(int argc, char **argv)
{
    int runs = 11;
    const char *scene = RC_BENCH_SOURCE "/scenes/system1.yaml", *dir = "/tmp";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            dir = argv[++i];
        else
            scene = argv[i];
    }
    if (runs < 1 || runs > 1000)
        runs = 11;
    rc_error err;
    rc_scene *s = rc_scene_load(scene, &err);
    if (!s) {
        fprintf(stderr, "bench_outputs: %s\n", err.msg);
        return 2;
    }
    char out[1024], cdir[NCFG_MAX][1100];
    snprintf(out, sizeof out, "%s/bench_outputs.%d", dir, (int)getpid());
    enum { NCFG = 6 };
    static const char *names[NCFG] = {"simulation only", "summary.json", "+ history.csv",
                                      "+ snapshots.rcs", "all three",    "all three, new folder"};
    const int hist[NCFG] = {0, 0, 1, 0, 1, 1}, snap[NCFG] = {0, 0, 0, 1, 1, 1};
    for (int c = 0; c < NCFG; c++) /* each its own folder; the last is made anew each run */
        snprintf(cdir[c], sizeof cdir[c], "%s/c%d", out, c);
    double *t = malloc((size_t)runs * NCFG * sizeof *t),
           *cpu = malloc((size_t)runs * NCFG * sizeof *cpu);
    if (!t || !cpu)
        return 1;
    rc_summary sum;
    for (int r = -1; r < runs; r++) /* one warm-up round */
        for (int c = 0; c < NCFG; c++) {
            rc_run_options opt = {.out_dir = c ? cdir[c] : NULL,
                                  .write_history = hist[c],
                                  .write_snapshots = snap[c]};
            if (c == NCFG - 1) {
                remove_run(cdir[c]);
                sync(); /* the removal's frees committed before the clock starts */
            }
            double t0 = bench_now(), c0 = thread_cpu();
            if (rc_run(s, &opt, &sum, &err)) {
                fprintf(stderr, "bench_outputs: %s\n", err.msg);
                return 1;
            }
            if (r >= 0) {
                t[c * runs + r] = bench_now() - t0;
                cpu[c * runs + r] = thread_cpu() - c0;
            }
        }
    printf("%-22s %9s %9s %9s %8s %9s %8s   (%d interleaved runs, %s)\n", "outputs", "median_ms",
           "min_ms", "max_ms", "vs_sim", "cpu_ms", "vs_sim", runs, rc_scene_name(s));
    double base = 0, cbase = 0;
    for (int c = 0; c < NCFG; c++) {
        double med = bench_median(t + c * runs, runs), cmed = bench_median(cpu + c * runs, runs);
        if (c == 0) {
            base = med;
            cbase = cmed;
        }
        printf("%-22s %9.2f %9.2f %9.2f %+7.0f%% %9.2f %+7.0f%%\n", names[c], med * 1e3,
               t[c * runs] * 1e3, t[c * runs + runs - 1] * 1e3, (med / base - 1) * 100, cmed * 1e3,
               (cmed / cbase - 1) * 100);
    }
    /* the formatting alone, on the hop's own numbers */
    char path[1200];
    snprintf(path, sizeof path, "%s/history.csv", cdir[4]);
    FILE *fp = fopen(path, "r");
    size_t nv = 0, cap = 1 << 20;
    double *v = malloc(cap * sizeof *v);
    char line[4096];
    while (fp && fgets(line, sizeof line, fp) && nv + 64 < cap) {
        if (line[0] == 't')
            continue;
        for (char *p = line, *e; *p; p = *e ? e + 1 : e) {
            v[nv++] = strtod(p, &e);
            if (e == p)
                break;
        }
    }
    if (fp)
        fclose(fp);
    double tf[2][5];
    char buf[64];
    volatile size_t sink = 0;
    for (int r = 0; r < 5; r++) {
        double t0 = bench_now();
        for (size_t i = 0; i < nv; i++)
            sink += (size_t)snprintf(buf, sizeof buf, "%.9g", v[i]);
        double t1 = bench_now();
        for (size_t i = 0; i < nv; i++)
            sink += rc_fmt_g9(buf, v[i]);
        tf[0][r] = bench_now() - t1;
        tf[1][r] = t1 - t0;
    }
    double a = bench_median(tf[0], 5), b = bench_median(tf[1], 5);
    printf("formatting %zu history values: rc_fmt_g9 %.2f ms, snprintf %.2f ms (%.1fx)\n", nv,
           a * 1e3, b * 1e3, b / a);
    const char *files[] = {"history.csv", "snapshots.rcs", "summary.json"};
    commit_floor(cdir[4], files);
    for (int c = 1; c < NCFG; c++)
        remove_run(cdir[c]);
    remove(out);
    free(v);
    free(t);
    free(cpu);
    rc_scene_free(s);
    return 0;
}
