/* test_render.c - renderer tests (issue 5).  One executable, one ctest entry
 * per test (argv[1] selects it with cmocka's test filter).
 * Golden images: tests/render/golden/; re-bless with RC_BLESS=1 (see
 * docs/render.md, "Golden images"). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>

#include "cli.h"
#include "rc_base.h"
#include "rc_render.h"
#include "rr_fxaa.h"
#include "rr_png.h"
#include "rt_synth.h"

#ifndef RT_GOLDEN_DIR
#define RT_GOLDEN_DIR "golden"
#endif

static char tmpdir[512];

static void tpath(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static int setup(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "%s/rr_test_XXXXXX",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(tmpdir))
        return -1;
    char p[600];
    tpath(p, sizeof p, "hop.rcs");
    return rt_synth_write(p, 3.0, 200.0);
}

static int teardown(void **state)
{
    (void)state;
    char cmd[700];
    if (!getenv("RC_KEEP_TMP")) {
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
        if (system(cmd) != 0)
            return -1;
    }
    return 0;
}

static void small_opts(rc_render_opts *o)
{
    rc_render_opts_init(o);
    o->width = 320;
    o->height = 180;
    o->shadow_size = 1024;
    o->fps = 15;
}

/* The start of most tests: the synthetic hop's path into snap, that of
 * output `name` in the temporary folder into out (both 600 bytes), and
 * small options. */
static void start(char *snap, char *out, const char *name, rc_render_opts *o)
{
    tpath(snap, 600, "hop.rcs");
    tpath(out, 600, name);
    small_opts(o);
}

/* ---- golden image of a known pose ------------------------------------- */
static void test_golden(void **state)
{
    (void)state;
    char snap[600], dir[600], got[700], gold[700], err[512];
    rc_render_opts o;
    start(snap, dir, "golden_frames", &o);
    o.width = 480;
    o.height = 270;
    const double t[1] = {1.6};
    o.frames_dir = dir;
    o.frame_times = t;
    o.n_frame_times = 1;
    rc_render_parse_cameras("follow,side,top,contact", &o);
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    snprintf(got, sizeof got, "%s/t_0001.6000.png", dir);
    snprintf(gold, sizeof gold, "%s/pose_t1.6_split.png", RT_GOLDEN_DIR);
    assert_true(exists(got));
    if (getenv("RC_BLESS") && strcmp(getenv("RC_BLESS"), "0") != 0) {
        size_t n = 0;
        unsigned char *b = rt_slurp(got, &n);
        FILE *fp = fopen(gold, "wb");
        assert_non_null(fp);
        assert_int_equal(fwrite(b, 1, n, fp), n);
        fclose(fp);
        free(b);
        fprintf(stderr, "blessed %s\n", gold);
        return;
    }
    uint8_t *a = NULL, *b = NULL;
    int wa, ha, wb, hb;
    if (rr_png_read_rgb(gold, &b, &wb, &hb, err, sizeof err) != 0)
        fail_msg("no golden image (%s); create it with RC_BLESS=1", err);
    assert_int_equal(rr_png_read_rgb(got, &a, &wa, &ha, err, sizeof err), 0);
    assert_int_equal(wa, wb);
    assert_int_equal(ha, hb);
    /* exact on the build that blessed it; elsewhere RC_GOLDEN_TOL (per-channel
     * levels) and RC_GOLDEN_FRAC (fraction of pixels allowed beyond it) */
    int tol = getenv("RC_GOLDEN_TOL") ? atoi(getenv("RC_GOLDEN_TOL")) : 0;
    double frac = getenv("RC_GOLDEN_FRAC") ? atof(getenv("RC_GOLDEN_FRAC")) : 0.0;
    long bad = 0, npx = (long)wa * ha;
    int maxd = 0;
    for (long i = 0; i < npx; i++) {
        int d = 0;
        for (int c = 0; c < 3; c++) {
            int e = abs((int)a[3 * i + c] - (int)b[3 * i + c]);
            d = e > d ? e : d;
        }
        maxd = d > maxd ? d : maxd;
        if (d > tol)
            bad++;
    }
    free(a);
    free(b);
    if ((double)bad > frac * (double)npx)
        fail_msg("%ld of %ld pixels differ by more than %d (max %d) from %s", bad, npx, tol, maxd,
                 gold);
}

/* ---- MP4 checks via libavformat ------------------------------------------ */
static void probe(const char *path, int w, int h, int fps, int64_t frames)
{
    AVFormatContext *fc = NULL;
    assert_int_equal(avformat_open_input(&fc, path, NULL, NULL), 0);
    assert_true(avformat_find_stream_info(fc, NULL) >= 0);
    assert_int_equal(fc->nb_streams, 1);
    AVStream *st = fc->streams[0];
    AVCodecParameters *cp = st->codecpar;
    assert_int_equal(cp->codec_id, AV_CODEC_ID_H264);
    assert_int_equal(cp->width, w);
    assert_int_equal(cp->height, h);
    assert_int_equal(cp->format, AV_PIX_FMT_YUV420P);
    assert_int_equal(cp->color_primaries, AVCOL_PRI_BT709);
    assert_int_equal(cp->color_trc, AVCOL_TRC_BT709);
    assert_int_equal(cp->color_space, AVCOL_SPC_BT709);
    assert_int_equal(cp->color_range, AVCOL_RANGE_MPEG);
    assert_int_equal(st->nb_frames, frames);
    double dur = (double)st->duration * av_q2d(st->time_base);
    assert_true(fabs(dur - (double)frames / fps) < 1e-6);
    assert_int_equal(st->avg_frame_rate.num * 1, fps * st->avg_frame_rate.den);
    int64_t n = 0;
    AVPacket *pkt = av_packet_alloc();
    while (av_read_frame(fc, pkt) >= 0) {
        n++;
        av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
    assert_int_equal(n, frames);
    avformat_close_input(&fc);
    /* faststart: the moov box comes before mdat */
    size_t len = 0;
    unsigned char *b = rt_slurp(path, &len);
    assert_non_null(b);
    long moov = -1, mdat = -1;
    for (size_t i = 0; i + 4 < len && (moov < 0 || mdat < 0); i++) {
        if (moov < 0 && !memcmp(b + i, "moov", 4))
            moov = (long)i;
        if (mdat < 0 && !memcmp(b + i, "mdat", 4))
            mdat = (long)i;
    }
    free(b);
    assert_true(moov > 0 && mdat > 0 && moov < mdat);
}

static void test_mp4(void **state)
{
    (void)state;
    char snap[600], mp4[600], err[512];
    rc_render_opts o;
    start(snap, mp4, "probe.mp4", &o);
    o.width = 160;
    o.height = 90;
    o.fps = 24;
    o.speed = 2.0; /* 3 s at 2x, 24 fps: 36 frames */
    o.video = mp4;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    assert_false(rc_out_has_temporary(mp4)); /* no temporary */
    probe(mp4, 160, 90, 24, 36);
    /* slow motion: 0.25x at 10 fps: round(3 * 10 / 0.25) = 120 frames */
    o.speed = 0.25;
    o.fps = 10;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    probe(mp4, 160, 90, 10, 120);
}

static void test_frame_count(void **state)
{
    (void)state;
    assert_int_equal(rc_render_frame_count(10.0, 30, 1.0), 300);
    assert_int_equal(rc_render_frame_count(10.0, 30, 0.25), 1200);
    assert_int_equal(rc_render_frame_count(3.0, 24, 2.0), 36);
    assert_int_equal(rc_render_frame_count(1.01, 30, 1.0), 30);
    assert_int_equal(rc_render_frame_count(0.0, 30, 1.0), 1);
}

/* ---- identical bytes on two runs, whatever the worker count ------------ */
static void same_files(const char *a, const char *b)
{
    size_t na = 0, nb = 0;
    unsigned char *x = rt_slurp(a, &na), *y = rt_slurp(b, &nb);
    assert_non_null(x);
    assert_non_null(y);
    assert_int_equal(na, nb);
    assert_memory_equal(x, y, na);
    free(x);
    free(y);
}

static void test_deterministic(void **state)
{
    (void)state;
    char snap[600], m1[600], m2[600], d1[600], d2[600], p1[700], p2[700], err[512];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(m1, sizeof m1, "det1.mp4");
    tpath(m2, sizeof m2, "det2.mp4");
    tpath(d1, sizeof d1, "det1");
    tpath(d2, sizeof d2, "det2");
    rc_render_opts o;
    small_opts(&o);
    o.speed = 3.0;
    rc_render_parse_cameras("follow,orbit", &o);
    /* the frames are drawn by two workers, then by one, then by three: the
     * bytes do not depend on which worker drew which frame */
    o.workers = 2;
    o.video = m1;
    o.frames_dir = d1;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    o.workers = 1;
    o.video = m2;
    o.frames_dir = d2;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    same_files(m1, m2);
    o.workers = 3;
    o.frames_dir = NULL;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    same_files(m1, m2);
    /* every video frame as PNG: 3 s at 3x, 15 fps = 15 frames */
    snprintf(p1, sizeof p1, "%s/frame_%06d.png", d1, 14);
    assert_true(exists(p1));
    snprintf(p1, sizeof p1, "%s/frame_%06d.png", d1, 15);
    assert_false(exists(p1));
    probe(m1, 320, 180, 15, 15);
    for (int i = 0; i < 15; i += 7) {
        snprintf(p1, sizeof p1, "%s/frame_%06d.png", d1, i);
        snprintf(p2, sizeof p2, "%s/frame_%06d.png", d2, i);
        same_files(p1, p2);
    }
}

/* ---- bad inputs -------------------------------------------------------- */
static void test_bad_snapshots(void **state)
{
    (void)state;
    char snap[600], bad[600], mp4[600], err[512];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(bad, sizeof bad, "bad.rcs");
    tpath(mp4, sizeof mp4, "bad.mp4");
    size_t n = 0;
    unsigned char *b = rt_slurp(snap, &n);
    assert_non_null(b);
    rc_render_opts o;
    small_opts(&o);
    o.video = mp4;
    /* truncated: the end trailer and part of the last frame missing */
    FILE *fp = fopen(bad, "wb");
    assert_int_equal(fwrite(b, 1, n - 100, fp), n - 100);
    fclose(fp);
    err[0] = 0;
    assert_int_equal(rc_render(bad, &o, err, sizeof err), 2);
    assert_non_null(strstr(err, "truncated"));
    assert_false(exists(mp4));
    assert_false(rc_out_has_temporary(mp4)); /* no temporary */
    /* wrong version */
    b[8] = 7;
    fp = fopen(bad, "wb");
    assert_int_equal(fwrite(b, 1, n, fp), n);
    fclose(fp);
    err[0] = 0;
    assert_int_equal(rc_render(bad, &o, err, sizeof err), 2);
    assert_non_null(strstr(err, "version"));
    assert_false(exists(mp4));
    /* missing file */
    assert_int_equal(rc_render("/nonexistent/x.rcs", &o, err, sizeof err), 2);
    assert_non_null(strstr(err, "cannot open"));
    free(b);
}

/* OSMesa without a context (the LD_PRELOAD shim osmesa_fail_shim.c in
 * front of the CLI): exit 1, one message naming OSMesa, no output. */
static void test_osmesa_fail(void **state)
{
    (void)state;
    const char *exe = getenv("RT_ROTOCHUTE"), *shim = getenv("RT_OSMESA_FAIL_SHIM");
    if (!exe || !shim)
        fail_msg("RT_ROTOCHUTE or RT_OSMESA_FAIL_SHIM is not set (run through ctest)");
    char snap[600], mp4[600], cmd[3000], out[2048];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(mp4, sizeof mp4, "nogl.mp4");
    const char *ao = getenv("ASAN_OPTIONS");
    snprintf(cmd, sizeof cmd,
             "LD_PRELOAD='%s' ASAN_OPTIONS='%s:verify_asan_link_order=0' '%s' render '%s' "
             "--out '%s' --size 160x90 2>&1",
             shim, ao ? ao : "", exe, snap, mp4);
    FILE *fp = popen(cmd, "r");
    assert_non_null(fp);
    size_t n = fread(out, 1, sizeof out - 1, fp);
    out[n] = 0;
    int st = pclose(fp);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 1);
    assert_non_null(strstr(out, "OSMesa"));
    assert_non_null(strstr(out, "rotochute render: "));
    assert_false(exists(mp4));
    assert_false(rc_out_has_temporary(mp4)); /* no temporary */
}

/* ---- memory stays flat over a long render ------------------------------ */
static long rss_kb(void)
{
    FILE *fp = fopen("/proc/self/statm", "r");
    long pages = 0, res = 0;
    if (!fp)
        return -1;
    if (fscanf(fp, "%ld %ld", &pages, &res) != 2)
        res = -1;
    fclose(fp);
    return res * (sysconf(_SC_PAGESIZE) / 1024);
}

typedef struct mem_probe {
    long at100, at1000, peak;
} mem_probe;

static void on_frame(void *user, uint64_t i, uint64_t n)
{
    (void)n;
    mem_probe *m = user;
    long r = rss_kb();
    if (r > m->peak)
        m->peak = r;
    if (i == 100)
        m->at100 = r;
    if (i == 1000)
        m->at1000 = r;
}

static void test_memory_flat(void **state)
{
    (void)state;
    char snap[600], mp4[600], err[512];
    tpath(snap, sizeof snap, "long.rcs");
    tpath(mp4, sizeof mp4, "long.mp4");
    assert_int_equal(rt_synth_write(snap, 36.0, 100.0), 0); /* 1080 frames at 30 fps */
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.width = 128;
    o.height = 72;
    o.shadow_size = 256;
    o.video = mp4;
    o.preset = "ultrafast";
    mem_probe m = {0, 0, 0};
    o.on_frame = on_frame;
    o.user = &m;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    fprintf(stderr, "RSS: frame 100 %ld kB, frame 1000 %ld kB, peak %ld kB\n", m.at100, m.at1000,
            m.peak);
    assert_true(m.at100 > 0 && m.at1000 > 0);
    /* < 4 MB growth over 900 frames: a leaked frame buffer (36 kB here)
     * would be 32 MB.  What does grow: the MP4 index (about 60 bytes a
     * frame, kept for the moov box) and, early on, the render workers'
     * heaps, which settle in steps of about 1 MB over the first few hundred
     * frames (1.7-2.1 MB in all with two workers, 1.0 MB with one) */
    long slack = 4096;
#if defined(__SANITIZE_ADDRESS__)
    /* ASan's quarantine keeps freed blocks (RSS grows ~8 MB here); the strict
     * bound holds with ASAN_OPTIONS=quarantine_size_mb=0 */
    const char *ao = getenv("ASAN_OPTIONS");
    if (!ao || !strstr(ao, "quarantine_size_mb=0"))
        slack = 64 * 1024;
#endif
    assert_true(m.at1000 - m.at100 < slack);
}

/* ---- contact sheet and CLI usage ---------------------------------------- */
static void test_contact_sheet(void **state)
{
    (void)state;
    char snap[600], png[600], err[512];
    rc_render_opts o;
    start(snap, png, "sheet.png", &o);
    o.contact_sheet = png;
    rc_render_parse_cameras("side", &o);
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    uint8_t *px;
    int w, h;
    assert_int_equal(rr_png_read_rgb(png, &px, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 320);
    assert_int_equal(h, 180);
    free(px);
}

/* The shaping_over climb (about 40 m) in a side contact sheet, framed from
 * some 80 m away: the ground in view stays green, not washed out to the
 * fog's blue-grey.  Per tile, the mean colour of a patch of ground at the
 * bottom left (clear of the rulers and the inset) has green above blue by
 * more than 30 levels: near ground is about (137, 168, 118), the fog
 * (204, 219, 237), and before the fog followed the framing this patch was
 * (184, 204, 204). */
static void test_wide_fog(void **state)
{
    (void)state;
    const char *d = getenv("RT_SHAPING");
    if (!d)
        fail_msg("RT_SHAPING is not set (run through ctest)");
    char snap[600], png[600], err[512];
    snprintf(snap, sizeof snap, "%s/snapshots.rcs", d);
    tpath(png, sizeof png, "wide_sheet.png");
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.contact_sheet = png;
    o.workers = 1;
    rc_render_parse_cameras("side", &o);
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    uint8_t *px;
    int w, h;
    assert_int_equal(rr_png_read_rgb(png, &px, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 1280);
    assert_int_equal(h, 720);
    for (int t = 0; t < 4; t++) {
        int x0 = (t % 2) * 640, y0 = (t / 2) * 360;
        double sum[3] = {0, 0, 0};
        int n = 0;
        for (int y = y0 + 306; y < y0 + 346; y++)
            for (int x = x0 + 20; x < x0 + 160; x++, n++)
                for (int c = 0; c < 3; c++)
                    sum[c] += px[3 * ((size_t)y * 1280 + (size_t)x) + (size_t)c];
        double r = sum[0] / n, g = sum[1] / n, b = sum[2] / n;
        fprintf(stderr, "tile %d: ground (%.0f, %.0f, %.0f)\n", t, r, g, b);
        if (!(g - b > 30 && g > r))
            fail_msg("tile %d: the ground at the bottom left is (%.0f, %.0f, %.0f), fogged", t, r,
                     g, b);
    }
    free(px);
}

/* Label boxes of one still that overlap one another (touching is fine). */
typedef struct {
    long labels, overlaps;
} pile_check;

static void on_pile(void *user, uint64_t i, const double veh[4], const double *lab, int n)
{
    (void)i;
    (void)veh;
    pile_check *c = user;
    c->labels += n;
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++) {
            const double *p = lab + 4 * a, *q = lab + 4 * b;
            c->overlaps += p[0] < q[2] - 1 && q[0] < p[2] - 1 && p[1] < q[3] - 1 && q[1] < p[3] - 1;
        }
}

/* The follow camera under shaping_over's apex looks along the range labels
 * end-on: they used to pile up on one another (17 labels in a 30 px
 * staircase); now a label that would cover the last one drawn is left out,
 * and several still show. */
static void test_wide_labels(void **state)
{
    (void)state;
    const char *d = getenv("RT_SHAPING");
    if (!d)
        fail_msg("RT_SHAPING is not set (run through ctest)");
    char snap[600], dir[600], err[512];
    snprintf(snap, sizeof snap, "%s/snapshots.rcs", d);
    tpath(dir, sizeof dir, "wide_labels");
    static const double apex[1] = {11.354};
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.frames_dir = dir;
    o.frame_times = apex;
    o.n_frame_times = 1;
    o.workers = 1;
    pile_check c = {0, 0};
    o.on_boxes = on_pile;
    o.user = &c;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    fprintf(stderr, "apex: %ld labels, %ld overlapping pairs\n", c.labels, c.overlaps);
    assert_true(c.labels >= 4);
    assert_int_equal(c.overlaps, 0);
}

/* ---- FXAA on the CPU (--aa fxaa) ---------------------------------------- */
static void fill(uint8_t *img, int w, int h, int (*dark)(int x, int y))
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t v = dark(x, y) ? 20 : 230, *p = img + 4 * (y * w + x);
            p[0] = v;
            p[1] = v;
            p[2] = v;
            p[3] = (uint8_t)(x + y); /* alpha must pass through */
        }
}
static int flat(int x, int y)
{
    return (void)x, (void)y, 0;
}
static int vertical(int x, int y)
{
    return (void)y, x < 20;
}
static int shallow(int x, int y)
{
    return 5 * y < 2 * x + 30;
} /* staircase, slope 0.4 */

static void test_fxaa(void **state)
{
    (void)state;
    enum { W = 48, H = 32 };
    static uint8_t a[W * H * 4], b[W * H * 4], c[W * H * 4];
    rr_fxaa *f = rr_fxaa_create(W, H, 2, 0), *f1 = rr_fxaa_create(W, H, 1, 0);
    assert_non_null(f);
    assert_non_null(f1);
    /* flat image and an axis-aligned edge: nothing to smooth */
    fill(a, W, H, flat);
    rr_fxaa_apply(f, a, b, 4 * W);
    assert_memory_equal(a, b, sizeof a);
    fill(a, W, H, vertical);
    rr_fxaa_apply(f, a, b, 4 * W);
    assert_memory_equal(a, b, sizeof a);
    /* a staircase: the steps get intermediate levels, within the input's
     * range; pixels two or more away from the boundary keep their bytes */
    fill(a, W, H, shallow);
    rr_fxaa_apply(f, a, b, 4 * W);
    int blended = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = a + 4 * (y * W + x), *q = b + 4 * (y * W + x);
            assert_int_equal(p[3], q[3]);
            assert_true(q[0] >= 20 && q[0] <= 230);
            int near = 0;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && xx < W && yy >= 0 && yy < H)
                        near |= shallow(xx, yy) != shallow(x, y);
                }
            if (!near)
                assert_memory_equal(p, q, 4);
            blended += q[0] > 20 && q[0] < 230;
        }
    assert_true(blended >= 30); /* about two per step along 48 columns */
    /* the same bytes again, and on one thread */
    rr_fxaa_apply(f, a, c, 4 * W);
    assert_memory_equal(b, c, sizeof b);
    memset(c, 0, sizeof c);
    rr_fxaa_apply(f1, a, c, 4 * W);
    assert_memory_equal(b, c, sizeof b);
    rr_fxaa_destroy(f);
    rr_fxaa_destroy(f1);
}

/* The oracle for rr_fxaa_apply: the straightforward scalar FXAA of
 * rr_fxaa.h (the filter's code before it was vectorised), per pixel and
 * channel.  The filter must give exactly its bytes. */
static float oracle_mn(float a, float b)
{
    return a < b ? a : b;
}
static float oracle_mx(float a, float b)
{
    return a > b ? a : b;
}
static float oracle_luma(const uint8_t *p) /* BGRA */
{
    return (0.299f * (float)p[2] + 0.587f * (float)p[1] + 0.114f * (float)p[0]) * (1.0f / 255);
}
/* bilinear sample at (x, y) (pixel centres at i + 0.5), clamped: c = B, G, R */
static void oracle_sample(const uint8_t *src, int w, int h, int stride, float x, float y,
                          float c[3])
{
    float fx = x - 0.5f, fy = y - 0.5f;
    int x0 = (int)floorf(fx), y0 = (int)floorf(fy);
    float ax = fx - (float)x0, ay = fy - (float)y0;
    int xa = x0 < 0 ? 0 : x0 >= w ? w - 1 : x0, xb = x0 + 1 < 0 ? 0 : x0 + 1 >= w ? w - 1 : x0 + 1;
    int ya = y0 < 0 ? 0 : y0 >= h ? h - 1 : y0, yb = y0 + 1 < 0 ? 0 : y0 + 1 >= h ? h - 1 : y0 + 1;
    const uint8_t *p00 = src + (size_t)ya * (size_t)stride + 4 * (size_t)xa;
    const uint8_t *p10 = src + (size_t)ya * (size_t)stride + 4 * (size_t)xb;
    const uint8_t *p01 = src + (size_t)yb * (size_t)stride + 4 * (size_t)xa;
    const uint8_t *p11 = src + (size_t)yb * (size_t)stride + 4 * (size_t)xb;
    for (int k = 0; k < 3; k++) {
        float top = (float)p00[k] + ax * ((float)p10[k] - (float)p00[k]);
        float bot = (float)p01[k] + ax * ((float)p11[k] - (float)p01[k]);
        c[k] = (top + ay * (bot - top)) * (1.0f / 255);
    }
}
static uint8_t oracle_u8(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return (uint8_t)lrintf(v * 255);
}
static void fxaa_oracle(const uint8_t *src, uint8_t *dst, int w, int h, int stride)
{
    float *L = malloc((size_t)w * (size_t)h * sizeof *L);
    assert_non_null(L);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            L[(size_t)y * (size_t)w + (size_t)x] =
                oracle_luma(src + (size_t)y * (size_t)stride + 4 * (size_t)x);
    for (int y = 0; y < h; y++) {
        const float *Lu = L + (size_t)(y > 0 ? y - 1 : 0) * (size_t)w;
        const float *Lc = L + (size_t)y * (size_t)w;
        const float *Ld = L + (size_t)(y + 1 < h ? y + 1 : h - 1) * (size_t)w;
        uint8_t *drow = dst + (size_t)y * (size_t)stride;
        memcpy(drow, src + (size_t)y * (size_t)stride, 4 * (size_t)w);
        for (int x = 0; x < w; x++) {
            int xl = x > 0 ? x - 1 : 0, xr = x + 1 < w ? x + 1 : w - 1;
            float lNW = Lu[xl], lNE = Lu[xr], lSW = Ld[xl], lSE = Ld[xr], lM = Lc[x];
            float lMin = oracle_mn(lM, oracle_mn(oracle_mn(lNW, lNE), oracle_mn(lSW, lSE)));
            float lMax = oracle_mx(lM, oracle_mx(oracle_mx(lNW, lNE), oracle_mx(lSW, lSE)));
            if (lMax - lMin < oracle_mx(0.0312f, lMax * 0.125f))
                continue;
            float dx = -((lNW + lNE) - (lSW + lSE)), dy = (lNW + lSW) - (lNE + lSE);
            float red = oracle_mx((lNW + lNE + lSW + lSE) * 0.03125f, 1.0f / 128);
            float sc = 1.0f / (oracle_mn(fabsf(dx), fabsf(dy)) + red);
            dx = oracle_mn(8.0f, oracle_mx(-8.0f, dx * sc));
            dy = oracle_mn(8.0f, oracle_mx(-8.0f, dy * sc));
            float cx = (float)x + 0.5f, cy = (float)y + 0.5f;
            float s1[3], s2[3], s3[3], s4[3], a[3], b[3];
            oracle_sample(src, w, h, stride, cx - dx / 6, cy - dy / 6, s1);
            oracle_sample(src, w, h, stride, cx + dx / 6, cy + dy / 6, s2);
            oracle_sample(src, w, h, stride, cx - dx * 0.5f, cy - dy * 0.5f, s3);
            oracle_sample(src, w, h, stride, cx + dx * 0.5f, cy + dy * 0.5f, s4);
            for (int k = 0; k < 3; k++) {
                a[k] = 0.5f * (s1[k] + s2[k]);
                b[k] = 0.5f * a[k] + 0.25f * (s3[k] + s4[k]);
            }
            float lB = 0.299f * b[2] + 0.587f * b[1] + 0.114f * b[0];
            const float *o = (lB < lMin || lB > lMax) ? a : b;
            for (int k = 0; k < 3; k++)
                drow[4 * x + k] = oracle_u8(o[k]);
        }
    }
    free(L);
}

/* An aliased test card: coloured spokes (every direction) over rings, a
 * rotated checkerboard, thin lines of many slopes, a gradient, a noise
 * block and a faint one (contrasts about the threshold), saturated
 * colours; random alpha; content up to the borders. */
static void oracle_card(uint8_t *img, int w, int h, int stride)
{
    static const uint8_t pal[8][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},     {255, 255, 0},
                                      {0, 255, 255}, {255, 0, 255}, {250, 250, 250}, {5, 5, 5}};
    unsigned s = 12345;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = img + (size_t)y * (size_t)stride + 4 * (size_t)x;
            double cx = x + 0.5 - 0.4 * w, cy = y + 0.5 - 0.45 * h;
            double ang = atan2(cy, cx), r = sqrt(cx * cx + cy * cy);
            int k = ((int)floor(ang * 36 / 6.283185307179586) & 7) ^ ((int)(r / 11) & 3);
            int c[3] = {pal[k][0], pal[k][1], pal[k][2]};
            double u = 0.866 * x + 0.5 * y, v = -0.5 * x + 0.866 * y;
            if (x > 3 * w / 4) { /* rotated checkerboard, shaded */
                int chk = ((int)floor(u / 7) + (int)floor(v / 7)) & 1;
                for (int q = 0; q < 3; q++)
                    c[q] = chk ? 30 + q * 40 : 220 - (y % 50);
            }
            if (y > 3 * h / 4 && x < w / 3) /* a smooth gradient */
                for (int q = 0; q < 3; q++)
                    c[q] = (x * 255 / (w / 3) + q * 60) % 256;
            s = s * 1103515245u + 12345u;
            if (y > 3 * h / 4 && x >= w / 3 && x < w / 2) /* noise */
                for (int q = 0; q < 3; q++)
                    c[q] = (int)(s >> (8 + 5 * q)) & 255;
            if (y > 3 * h / 4 && x >= w / 2 && x < 3 * w / 4) /* faint: near the threshold */
                for (int q = 0; q < 3; q++)
                    c[q] = 20 + ((int)(s >> (8 + 5 * q)) & 15);
            for (int q = 0; q < 3; q++)
                p[q] = (uint8_t)c[q];
            p[3] = (uint8_t)(s >> 24);
        }
    /* thin lines of many slopes, dark and light */
    for (int l = 0; l < 40; l++) {
        double a = l * 0.157, x0 = (l * 37) % w, y0 = (l * 53) % h;
        for (int t = 0; t < 2 * (w + h); t++) {
            int x = (int)floor(x0 + 0.5 * t * cos(a)), y = (int)floor(y0 + 0.5 * t * sin(a));
            if (x < 0 || y < 0 || x >= w || y >= h)
                break;
            uint8_t *p = img + (size_t)y * (size_t)stride + 4 * (size_t)x;
            p[0] = p[1] = p[2] = l & 1 ? 0 : 255;
        }
    }
}

/* rr_fxaa_apply against the oracle on the test card (odd size, padded
 * stride): the same bytes on 1 and 2 threads and on 4 lanes as well as the
 * lanes the CPU takes; nothing written past the rows. */
static void test_fxaa_oracle(void **state)
{
    (void)state;
    enum { W = 333, H = 187, STRIDE = 4 * W + 12 };
    size_t n = (size_t)STRIDE * H;
    uint8_t *src = malloc(n), *want = malloc(n), *got = malloc(n);
    assert_non_null(src);
    assert_non_null(want);
    assert_non_null(got);
    memset(src, 0x77, n);
    oracle_card(src, W, H, STRIDE);
    memset(want, 0xa5, n);
    fxaa_oracle(src, want, W, H, STRIDE);
    long changed = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            changed += memcmp(src + (size_t)y * STRIDE + 4 * (size_t)x,
                              want + (size_t)y * STRIDE + 4 * (size_t)x, 4) != 0;
    assert_true(changed > (long)W * H / 10); /* plenty of edges */
    for (int lanes4 = 0; lanes4 < 2; lanes4++)
        for (int threads = 1; threads <= 2; threads++) {
            rr_fxaa *f = rr_fxaa_create(W, H, threads, lanes4 ? 4 : 0);
            assert_non_null(f);
            memset(got, 0xa5, n);
            rr_fxaa_apply(f, src, got, STRIDE);
            assert_memory_equal(want, got, n);
            rr_fxaa_destroy(f);
        }
    free(src);
    free(want);
    free(got);
}

/* --aa fxaa through rc_render: the frame differs from --aa none only at
 * edges (a few per cent of the pixels), and is the same on a second run. */
static void test_fxaa_render(void **state)
{
    (void)state;
    char snap[600], dn[600], df[600], pn[700], pf[700], err[512];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(dn, sizeof dn, "aa_none");
    tpath(df, sizeof df, "aa_fxaa");
    const double t[1] = {1.6};
    uint8_t *img[3];
    int w = 0, h = 0;
    for (int k = 0; k < 3; k++) {
        rc_render_opts o;
        small_opts(&o);
        o.msaa = 0;
        o.fxaa = k > 0;
        o.frames_dir = k ? df : dn;
        o.frame_times = t;
        o.n_frame_times = 1;
        rc_render_parse_cameras("follow", &o);
        assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
        snprintf(k ? pf : pn, 700, "%s/t_0001.6000.png", k ? df : dn);
        assert_int_equal(rr_png_read_rgb(k ? pf : pn, &img[k], &w, &h, err, sizeof err), 0);
    }
    long diff = 0, npx = (long)w * h;
    for (long i = 0; i < npx; i++)
        diff += memcmp(img[0] + 3 * i, img[1] + 3 * i, 3) != 0;
    assert_true(diff > npx / 1000);
    assert_true(diff < npx / 5);
    assert_memory_equal(img[1], img[2], (size_t)npx * 3);
    for (int k = 0; k < 3; k++)
        free(img[k]);
}

static int cli(const char *a0, ...)
{
    char *argv[32];
    int argc = 0;
    va_list ap;
    va_start(ap, a0);
    for (const char *a = a0; a && argc < 31; a = va_arg(ap, const char *))
        argv[argc++] = (char *)(uintptr_t)a;
    va_end(ap);
    argv[argc] = NULL;
    return cmd_render(argc, argv);
}

static void test_cli(void **state)
{
    (void)state;
    char snap[600], mp4[600];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(mp4, sizeof mp4, "cli.mp4");
    assert_int_equal(cli("render", NULL), 2);
    assert_int_equal(cli("render", snap, NULL), 2);
    /* one bad option each: exit 2 */
    static const char *const bad_opts[][2] = {
        {"--size", "321x180"}, {"--size", "abc"},      {"--size", "64x64junk"},
        {"--camera", "drone"}, {"--fps", "0"},         {"--speed", "-1"},
        {"--bogus", NULL},     {"--preset", "warp"},   {"--speed", "nan"},
        {"--speed", "inf"},    {"--speed", "2x"},      {"--time", "fast"},
        {"--time", NULL},      {"--preview", "p.png"}, {"--poster", "p.gif"},
    };
    for (size_t k = 0; k < sizeof bad_opts / sizeof bad_opts[0]; k++)
        assert_int_equal(cli("render", snap, "--out", mp4, bad_opts[k][0], bad_opts[k][1], NULL),
                         2);
    assert_int_equal(cli("render", snap, "--out", NULL), 2);
    assert_false(exists(mp4));
    assert_false(rc_out_has_temporary(mp4)); /* no temporary */
    assert_int_equal(cli("render", snap, "--out", mp4, "--size", "160x90", "--fps", "10", "--speed",
                         "3", "--camera", "side,top", "--quiet", NULL),
                     0);
    assert_true(exists(mp4));
    probe(mp4, 160, 90, 10, 10);
    /* the `run --video` hook */
    remove(mp4);
    char *opts[] = {"--size", "160x90", "--fps", "5", "--speed", "3"};
    assert_int_equal(cli_render_video(snap, mp4, 6, opts), 0);
    probe(mp4, 160, 90, 5, 5);
    char *badopts[] = {"--size", "7x7"};
    assert_int_equal(cli_render_video(snap, mp4, 2, badopts), 2);
    /* `run --video` defaults to the event-aware time: its frames file says
     * so (factors other than 1), and --speed makes it constant */
    remove(mp4);
    char longsnap[600];
    tpath(longsnap, sizeof longsnap, "hop6.rcs");
    assert_int_equal(rt_synth_write(longsnap, 6.0, 200.0), 0);
    char *autoopts[] = {"--size", "160x90", "--fps", "5", "--quiet"};
    assert_int_equal(cli_render_video(longsnap, mp4, 5, autoopts), 0);
    char csv[700];
    snprintf(csv, sizeof csv, "%s.times.csv", mp4);
    FILE *fp = fopen(csv, "r");
    assert_non_null(fp);
    char line[128];
    double fmin_ = 1e9, fmax_ = 0, ts, f;
    unsigned long idx;
    assert_non_null(fgets(line, sizeof line, fp));
    while (fgets(line, sizeof line, fp)) {
        assert_int_equal(sscanf(line, "%lu,%lf,%lf", &idx, &ts, &f), 3);
        fmin_ = fmin(fmin_, f);
        fmax_ = fmax(fmax_, f);
    }
    fclose(fp);
    assert_true(fabs(fmin_ - 0.125) < 1e-9); /* slow motion at the landing */
    assert_true(fabs(fmax_ - 8) < 1e-9);     /* fast-forward at rest */
}

/* ---- the system-1 hop as `.ci/main` makes it (fixture render_system1_setup:
 * `rotochute run scenes/system1.yaml --video hop.mp4 --preview hop.gif
 * --poster poster.png`, default options otherwise) --------------------- */
static const char *s1_dir(void)
{
    const char *d = getenv("RT_SYSTEM1");
    if (!d)
        fail_msg("RT_SYSTEM1 is not set (run through ctest)");
    return d;
}

static double s1_touchdown(void)
{
    char p[600];
    snprintf(p, sizeof p, "%s/summary.json", s1_dir());
    size_t n = 0;
    unsigned char *b = rt_slurp(p, &n);
    assert_non_null(b);
    b[n] = 0;
    const char *k = strstr((const char *)b, "\"touchdown_t_s\":");
    assert_non_null(k);
    double t = strtod(k + strlen("\"touchdown_t_s\":"), NULL);
    free(b);
    assert_true(t > 0);
    return t;
}

/* hop.mp4.times.csv: the frame times; returns the count. */
static size_t s1_times(double **t)
{
    char p[600], line[128];
    snprintf(p, sizeof p, "%s/hop.mp4.times.csv", s1_dir());
    FILE *fp = fopen(p, "r");
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "frame,t_s,playback\n");
    size_t n = 0, cap = 1024;
    *t = malloc(cap * sizeof **t);
    unsigned long idx;
    double ts, f;
    while (fgets(line, sizeof line, fp)) {
        assert_int_equal(sscanf(line, "%lu,%lf,%lf", &idx, &ts, &f), 3);
        assert_int_equal(idx, n);
        assert_true(f > 0);
        if (n == cap)
            *t = realloc(*t, (cap *= 2) * sizeof **t);
        (*t)[n++] = ts;
    }
    fclose(fp);
    return n;
}

/* Decodes video frame k of an MP4 to RGB (BT.709 limited range). */
static uint8_t *decode_frame(const char *path, int64_t k, int *w, int *h)
{
    AVFormatContext *fc = NULL;
    assert_int_equal(avformat_open_input(&fc, path, NULL, NULL), 0);
    assert_true(avformat_find_stream_info(fc, NULL) >= 0);
    const AVCodec *dec = avcodec_find_decoder(fc->streams[0]->codecpar->codec_id);
    assert_non_null(dec);
    AVCodecContext *cc = avcodec_alloc_context3(dec);
    avcodec_parameters_to_context(cc, fc->streams[0]->codecpar);
    cc->thread_count = 1;
    assert_int_equal(avcodec_open2(cc, dec, NULL), 0);
    AVPacket *pkt = av_packet_alloc();
    AVFrame *fr = av_frame_alloc();
    int64_t got = -1;
    uint8_t *rgb = NULL;
    int eof = 0;
    while (!rgb) {
        if (!eof) {
            if (av_read_frame(fc, pkt) >= 0) {
                assert_true(avcodec_send_packet(cc, pkt) >= 0);
                av_packet_unref(pkt);
            } else {
                eof = 1;
                avcodec_send_packet(cc, NULL);
            }
        }
        for (;;) {
            int r = avcodec_receive_frame(cc, fr);
            if (r == AVERROR(EAGAIN))
                break;
            if (r == AVERROR_EOF)
                fail_msg("%s has no frame %lld", path, (long long)k);
            assert_int_equal(r, 0);
            if (++got == k) {
                *w = fr->width;
                *h = fr->height;
                rgb = malloc((size_t)*w * (size_t)*h * 3);
                for (int y = 0; y < *h; y++)
                    for (int x = 0; x < *w; x++) {
                        double Y = fr->data[0][y * fr->linesize[0] + x] - 16.0;
                        double U = fr->data[1][(y / 2) * fr->linesize[1] + x / 2] - 128.0;
                        double V = fr->data[2][(y / 2) * fr->linesize[2] + x / 2] - 128.0;
                        double c[3] = {1.164 * Y + 1.793 * V, 1.164 * Y - 0.213 * U - 0.533 * V,
                                       1.164 * Y + 2.112 * U};
                        for (int q = 0; q < 3; q++)
                            rgb[3 * ((size_t)y * (size_t)*w + (size_t)x) + (size_t)q] =
                                (uint8_t)fmin(255, fmax(0, c[q] + 0.5));
                    }
                break;
            }
        }
    }
    av_frame_free(&fr);
    av_packet_free(&pkt);
    avcodec_free_context(&cc);
    avformat_close_input(&fc);
    return rgb;
}

/* Pixels of the stick markers' saturated green (the ground's green has
 * G/R about 1.25, the markers, lit or in the hull's shadow, over 2). */
static long stick_pixels(const uint8_t *rgb, int w, int h)
{
    long n = 0;
    for (long i = 0; i < (long)w * h; i++) {
        int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
        n += g > 70 && 10 * g > 17 * r && 10 * g > 13 * b;
    }
    return n;
}

static void test_system1_hop(void **state)
{
    (void)state;
    double td = s1_touchdown(), *t = NULL;
    size_t n = s1_times(&t);
    char mp4[600];
    snprintf(mp4, sizeof mp4, "%s/hop.mp4", s1_dir());
    probe(mp4, 1280, 720, 30, (int64_t)n);
    /* slow motion at the impact: >= 10 frames in the first 50 ms */
    size_t in = 0, k = n;
    for (size_t i = 0; i < n; i++) {
        if (i > 0)
            assert_true(t[i] > t[i - 1]);
        in += t[i] >= td && t[i] < td + 0.050;
        if (k == n && t[i] >= td)
            k = i;
    }
    fprintf(stderr, "touchdown %.5f s: frame %zu at %.5f s, %zu frames in 50 ms\n", td, k,
            k < n ? t[k] : -1.0, in);
    assert_true(in >= 10);
    assert_true(k >= 8 && k < n);
    /* the frame at touchdown shows the contact markers; six frames before
     * (airborne) none */
    int w, h;
    uint8_t *at = decode_frame(mp4, (int64_t)k, &w, &h);
    long m_at = stick_pixels(at, w, h);
    free(at);
    uint8_t *before = decode_frame(mp4, (int64_t)k - 6, &w, &h);
    long m_before = stick_pixels(before, w, h);
    free(before);
    fprintf(stderr, "marker pixels: %ld at touchdown, %ld six frames before\n", m_at, m_before);
    assert_true(m_at >= 100);
    assert_true(m_before * 20 < m_at);
    free(t);
}

typedef struct box_check {
    long frames, labels, bad;
    uint64_t last;
} box_check;

static void on_boxes(void *user, uint64_t i, const double veh[4], const double *lab, int n)
{
    box_check *c = user;
    if (c->frames == 0 || i != c->last)
        c->frames++;
    c->last = i;
    assert_true(veh[2] > veh[0] && veh[3] > veh[1]);
    for (int k = 0; k < n; k++) {
        const double *b = lab + 4 * k;
        c->labels++;
        if (b[0] < veh[2] && veh[0] < b[2] && b[1] < veh[3] && veh[1] < b[3])
            c->bad++;
    }
}

/* No ground label meets the vehicle's projected box over the whole
 * system-1 video (default size and time map). */
static void test_system1_labels(void **state)
{
    (void)state;
    char snap[600], err[512];
    snprintf(snap, sizeof snap, "%s/snapshots.rcs", s1_dir());
    double *t = NULL;
    size_t n = s1_times(&t);
    free(t);
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.time_auto = 1;
    o.render_only = 1;
    o.msaa = 0;
    o.fxaa = 1;
    o.workers = 1; /* on_boxes comes from the worker that drew the frame */
    box_check c = {0, 0, 0, 0};
    o.on_boxes = on_boxes;
    o.user = &c;
    assert_int_equal(rc_render(snap, &o, err, sizeof err), 0);
    fprintf(stderr, "%ld frames, %ld labels, %ld over the vehicle\n", c.frames, c.labels, c.bad);
    assert_int_equal(c.frames, (long)n);
    assert_true(c.labels > 2 * c.frames); /* labels were drawn */
    assert_int_equal(c.bad, 0);
}

/* The preview decodes, has the stated size, loops for ever, is < 2 MB. */
static void test_system1_preview(void **state)
{
    (void)state;
    char gif[600];
    snprintf(gif, sizeof gif, "%s/hop.gif", s1_dir());
    size_t len = 0;
    unsigned char *b = rt_slurp(gif, &len);
    assert_non_null(b);
    assert_true(len > 10000 && len < 2000000);
    assert_memory_equal(b, "GIF89a", 6);
    /* the NETSCAPE2.0 application extension, loop count 0 = for ever */
    int loops = 0;
    for (size_t i = 0; i + 16 < len && !loops; i++)
        loops = !memcmp(b + i, "NETSCAPE2.0\x03\x01\x00\x00", 15);
    free(b);
    assert_true(loops);
    AVFormatContext *fc = NULL;
    assert_int_equal(avformat_open_input(&fc, gif, NULL, NULL), 0);
    assert_true(avformat_find_stream_info(fc, NULL) >= 0);
    AVCodecParameters *cp = fc->streams[0]->codecpar;
    assert_int_equal(cp->codec_id, AV_CODEC_ID_GIF);
    assert_int_equal(cp->width, 480);
    assert_int_equal(cp->height, 270);
    const AVCodec *dec = avcodec_find_decoder(cp->codec_id);
    AVCodecContext *cc = avcodec_alloc_context3(dec);
    avcodec_parameters_to_context(cc, cp);
    assert_int_equal(avcodec_open2(cc, dec, NULL), 0);
    AVPacket *pkt = av_packet_alloc();
    AVFrame *fr = av_frame_alloc();
    int frames = 0;
    while (av_read_frame(fc, pkt) >= 0) {
        assert_true(avcodec_send_packet(cc, pkt) >= 0);
        av_packet_unref(pkt);
        while (avcodec_receive_frame(cc, fr) == 0) {
            assert_int_equal(fr->width, 480);
            assert_int_equal(fr->height, 270);
            frames++;
        }
    }
    fprintf(stderr, "preview: %d frames\n", frames);
    assert_true(frames >= 20);
    av_frame_free(&fr);
    av_packet_free(&pkt);
    avcodec_free_context(&cc);
    avformat_close_input(&fc);
    /* the poster */
    char png[600], err[256];
    snprintf(png, sizeof png, "%s/poster.png", s1_dir());
    uint8_t *px;
    int w, h;
    assert_int_equal(rr_png_read_rgb(png, &px, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 1280);
    assert_int_equal(h, 720);
    assert_true(stick_pixels(px, w, h) >= 100); /* the touchdown with its contacts */
    free(px);
}

/* ---- progress lines when stderr is a pipe; none with --quiet ------------- */
static void test_progress(void **state)
{
    (void)state;
    const char *exe = getenv("RT_ROTOCHUTE");
    if (!exe)
        fail_msg("RT_ROTOCHUTE is not set (run through ctest)");
    char snap[600], mp4[600], cmd[2000], line[512];
    tpath(snap, sizeof snap, "hop.rcs");
    tpath(mp4, sizeof mp4, "progress.mp4");
    for (int quiet = 0; quiet < 2; quiet++) {
        snprintf(cmd, sizeof cmd,
                 "'%s' render '%s' --out '%s' --size 160x90 --fps 10 --jobs 1 %s 2>&1", exe, snap,
                 mp4, quiet ? "--quiet" : "");
        FILE *fp = popen(cmd, "r");
        assert_non_null(fp);
        int pct[11] = {0}, final = 0, other = 0;
        while (fgets(line, sizeof line, fp)) {
            int p = -1;
            char tail[64];
            if (sscanf(line, "render: %d %% (%63[^)])", &p, tail) == 2 && p % 10 == 0 && p >= 10 &&
                p <= 100 && strstr(tail, "frames/s"))
                pct[p / 10]++;
            else if (!strncmp(line, "render: ", 8) && strstr(line, mp4) && strstr(line, "MB"))
                final++;
            else
                other++;
        }
        assert_int_equal(pclose(fp), 0);
        for (int k = 1; k <= 10; k++)
            assert_int_equal(pct[k], quiet ? 0 : 1);
        assert_int_equal(final, quiet ? 0 : 1);
        if (quiet)
            assert_int_equal(other, 0);
        assert_true(exists(mp4));
        char csv[700];
        snprintf(csv, sizeof csv, "%s.times.csv", mp4);
        assert_true(exists(csv));
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_golden),
        cmocka_unit_test(test_mp4),
        cmocka_unit_test(test_frame_count),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_bad_snapshots),
        cmocka_unit_test(test_osmesa_fail),
        cmocka_unit_test(test_memory_flat),
        cmocka_unit_test(test_contact_sheet),
        cmocka_unit_test(test_cli),
        cmocka_unit_test(test_fxaa),
        cmocka_unit_test(test_fxaa_render),
        cmocka_unit_test(test_fxaa_oracle),
        cmocka_unit_test(test_system1_hop),
        cmocka_unit_test(test_system1_labels),
        cmocka_unit_test(test_system1_preview),
        cmocka_unit_test(test_wide_fog),
        cmocka_unit_test(test_wide_labels),
        cmocka_unit_test(test_progress),
    };
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);
    return cmocka_run_group_tests_name("render", tests, setup, teardown);
}
