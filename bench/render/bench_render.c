/* bench_render.c - renderer speed at 1280x720, shadows (1024) and 4x MSAA,
 * follow camera with HUD: render only, and render + H.264 encode (superfast,
 * CRF 20, 1 x264 thread); the median of RUNS runs of FRAMES frames each;
 * peak RSS.  usage: bench_render [frames=150] [runs=3] [WxH=1280x720]
 * [msaa|fxaa|none] [shadow texels, 0 = off] [x264 preset] [workers, 0 = one
 * per CPU] [snapshots.rcs: a real hop instead of the synthetic one]
 * [time: constant (default) or auto, the event-aware map]; "-" keeps an
 * argument's default.  The synthetic hop (tests/render/rt_synth.c) has
 * three obstacles in view, among them the 10 m cylinder and its shadow, so
 * it costs more per frame than system 1's open ground. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "bench_process.h"
#include "rc_render.h"
#include "rt_synth.h"

static double cpu(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static void count_frames(void *user, uint64_t i, uint64_t n)
{
    (void)i;
    *(uint64_t *)user = n;
}

int main(int argc, char **argv)
{
    bench_process_setup();
    uint64_t seen = 0;
    int last_frames = 0;
    int frames = argc > 1 ? atoi(argv[1]) : 150, runs = argc > 2 ? atoi(argv[2]) : 3;
    int W = 1280, H = 720;
    if (argc > 3 && sscanf(argv[3], "%dx%d", &W, &H) != 2) {
        fprintf(stderr, "usage: bench_render [frames] [runs] [WxH]\n");
        return 2;
    }
    const char *aa = argc > 4 && strcmp(argv[4], "-") ? argv[4] : "msaa";
    int shadow = argc > 5 && strcmp(argv[5], "-") ? atoi(argv[5]) : 1024;
    const char *preset = argc > 6 && strcmp(argv[6], "-") ? argv[6] : NULL;
    int workers = argc > 7 && strcmp(argv[7], "-") ? atoi(argv[7]) : 0;
    const char *given = argc > 8 && strcmp(argv[8], "-") ? argv[8] : NULL;
    int time_auto = argc > 9 && !strcmp(argv[9], "auto");
    if (strcmp(aa, "msaa") && strcmp(aa, "fxaa") && strcmp(aa, "none")) {
        fprintf(stderr, "usage: bench_render [frames] [runs] [WxH] [msaa|fxaa|none] [shadow]\n");
        return 2;
    }
    if (frames < 1 || runs < 1 || runs > 50) {
        fprintf(stderr, "usage: bench_render [frames] [runs] [WxH]\n");
        return 2;
    }
    char dir[] = "/tmp/rr_bench_XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    char snap[4096], mp4[64], err[512];
    snprintf(snap, sizeof snap, "%s/hop.rcs", dir);
    snprintf(mp4, sizeof mp4, "%s/hop.mp4", dir);
    if (given)
        snprintf(snap, sizeof snap, "%s", given);
    else if (rt_synth_write(snap, 10.0, 500.0) != 0)
        return 1;
    double fr[50], fe[50], cr[50], ce[50];
    for (int pass = 0; pass < 2; pass++)
        for (int r = 0; r < runs; r++) {
            rc_render_opts o;
            rc_render_opts_init(&o);
            o.width = W;
            o.height = H;
            o.max_frames = (uint64_t)frames;
            o.shadow_size = shadow;
            o.msaa = strcmp(aa, "msaa") ? 0 : 4;
            o.fxaa = !strcmp(aa, "fxaa");
            o.time_auto = time_auto;
            if (preset)
                o.preset = preset;
            o.workers = workers;
            if (pass == 0)
                o.render_only = 1;
            else
                o.video = mp4;
            /* time only the frames: subtract a run of one frame per worker
             * (setup, scan, JIT in every worker's context) */
            int nw = rc_render_workers(&o);
            if (nw >= frames)
                nw = 1;
            o.on_frame = count_frames;
            o.user = &seen;
            rc_render_opts o1 = o;
            o1.on_frame = NULL;
            o1.max_frames = (uint64_t)nw;
            double c0 = cpu(), t0 = bench_now();
            if (rc_render(snap, &o1, err, sizeof err) != 0) {
                fprintf(stderr, "bench_render: %s\n", err);
                return 1;
            }
            double t1 = bench_now(), c1 = cpu();
            if (rc_render(snap, &o, err, sizeof err) != 0) {
                fprintf(stderr, "bench_render: %s\n", err);
                return 1;
            }
            double t2 = bench_now(), c2 = cpu();
            /* the frames the stream gave (fewer than asked for when it
             * ends first) */
            int got = (int)(seen < (uint64_t)frames ? seen : (uint64_t)frames);
            int dn = got - nw > 0 ? got - nw : 1;
            last_frames = got;
            double per = ((t2 - t1) - (t1 - t0)) / dn;
            (pass == 0 ? fr : fe)[r] = per > 0 ? 1.0 / per : 0;
            (pass == 0 ? cr : ce)[r] = 1e3 * ((c2 - c1) - (c1 - c0)) / dn;
        }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    double load[1] = {0};
    FILE *fp = fopen("/proc/loadavg", "r");
    if (fp) {
        if (fscanf(fp, "%lf", &load[0]) != 1)
            load[0] = -1;
        fclose(fp);
    }
    rc_render_opts d;
    rc_render_opts_init(&d);
    d.workers = workers;
    printf("bench_render: %s; %dx%d, shadows %d, AA %s, HUD, follow camera, %d render workers; "
           "%d frames x %d runs, time %s\n",
           given ? given : "synthetic hop with 3 obstacles", W, H, shadow, aa,
           rc_render_workers(&d), last_frames, runs, time_auto ? "auto" : "constant");
    printf("render only:     %.1f fps (median)\n", bench_median(fr, runs));
    printf("render + encode: %.1f fps (median; x264 %s crf %d, %d thread)\n",
           bench_median(fe, runs), preset ? preset : d.preset, d.crf, d.threads);
    printf("CPU time per frame (all threads): render %.1f ms, render + encode %.1f ms\n",
           bench_median(cr, runs), bench_median(ce, runs));
    printf("peak RSS:        %.1f MB\n", (double)ru.ru_maxrss / 1024.0);
    printf("load average at end: %.2f on %ld cores\n", load[0], sysconf(_SC_NPROCESSORS_ONLN));
    remove(mp4);
    if (!given)
        remove(snap);
    rmdir(dir);
    return 0;
}
