/* bench_preview.c - wall time of the looping GIF preview alone (480x270,
 * 10 fps, launch, apex and landing; start-up included), median of RUNS.
 * usage: bench_preview SNAPSHOTS.rcs [runs=5] */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench.h"
#include "bench_process.h"
#include "rc_render.h"

int main(int argc, char **argv)
{
    bench_process_setup();
    if (argc < 2) {
        fprintf(stderr, "usage: bench_preview SNAPSHOTS.rcs [runs]\n");
        return 2;
    }
    int runs = argc > 2 ? atoi(argv[2]) : 5;
    if (runs < 1 || runs > 50) {
        fprintf(stderr, "bench_preview: runs 1 .. 50\n");
        return 2;
    }
    char dir[] = "/tmp/rr_bench_gif_XXXXXX", gif[64], err[512];
    if (!mkdtemp(dir))
        return 1;
    snprintf(gif, sizeof gif, "%s/p.gif", dir);
    double t[50];
    struct stat st = {0};
    for (int r = 0; r < runs; r++) {
        rc_render_opts o;
        rc_render_opts_init(&o);
        o.preview = gif;
        double t0 = bench_now();
        if (rc_render(argv[1], &o, err, sizeof err) != 0) {
            fprintf(stderr, "bench_preview: %s\n", err);
            return 1;
        }
        t[r] = bench_now() - t0;
        stat(gif, &st);
    }
    double lo = t[0], hi = t[0];
    for (int r = 1; r < runs; r++) {
        lo = t[r] < lo ? t[r] : lo;
        hi = t[r] > hi ? t[r] : hi;
    }
    printf("preview 480x270: median %.2f s (%.2f .. %.2f, %d runs), %.2f MB\n",
           bench_median(t, runs), lo, hi, runs, (double)st.st_size / 1e6);
    remove(gif);
    rmdir(dir);
    return 0;
}
