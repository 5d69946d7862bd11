/* test_units.c - renderer pieces on their own: the path tube's ring
 * selection (rr_track_simplify), the encoder's colour conversion and the
 * video's time map (rr_timemap). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rr_encoder.h"
#include "rr_hud.h"
#include "rr_timemap.h"
#include "rr_track.h"
#include "rt_synth.h"

/* A hop as the renderer sees it at 100 Hz: 0.4 s still, a ballistic arc of
 * 1.2 s (3 m, 1.5 m up), then 2 s of decaying rocking of +-3 mm, then rest. */
static size_t hop(double *p, size_t cap)
{
    size_t n = 0;
    for (int k = 0; k < 400 && n < cap; k++, n++) {
        double t = 0.01 * k, x = 0, z = 0, y = 0;
        if (t >= 0.4 && t < 1.6) {
            double u = t - 0.4;
            x = 2.5 * u;
            z = -(5.0 * u - 0.5 * 9.81 * u * u) * 1.5 / 1.7657;
            y = 0.02 * sin(3 * u);
        } else if (t >= 1.6) {
            double u = t - 1.6;
            x = 3.0 + 0.003 * exp(-1.5 * u) * sin(12 * u);
            z = -0.001 * exp(-1.5 * u) * fabs(sin(12 * u));
        }
        p[3 * n] = x;
        p[3 * n + 1] = y;
        p[3 * n + 2] = z;
    }
    return n;
}

static void test_rings(void **state)
{
    (void)state;
    enum { CAP = 400 };
    static double pos[3 * CAP], kept[3 * CAP];
    static size_t at[CAP + 1];
    size_t n = hop(pos, CAP);
    size_t nk = rr_track_simplify(pos, n, kept, at);
    /* few rings, the ends among them, counts that only grow */
    assert_true(nk >= 3 && nk < n / 3);
    assert_memory_equal(kept, pos, 3 * sizeof(double));
    assert_memory_equal(kept + 3 * (nk - 1), pos + 3 * (n - 1), 3 * sizeof(double));
    assert_int_equal(at[0], 0);
    assert_int_equal(at[1], 1);
    assert_int_equal(at[n], nk);
    for (size_t k = 0; k < n; k++)
        assert_true(at[k + 1] >= at[k] && at[k + 1] - at[k] <= 2);
    /* every sample lies within the tolerance of the tube's polyline, and
     * the rings are samples, at most RR_PATH_MAX_M apart (unless one step
     * is longer) */
    for (size_t k = 0; k < n; k++) {
        double best = INFINITY;
        for (size_t r = 0; r + 1 < nk; r++) {
            double d = rr_seg_dist2(pos + 3 * k, kept + 3 * r, kept + 3 * r + 3);
            best = d < best ? d : best;
        }
        assert_true(best <= RR_PATH_TOL_M * RR_PATH_TOL_M * (1 + 1e-9));
    }
    double step2 = 0; /* the longest single step between samples */
    for (size_t k = 0; k + 1 < n; k++) {
        double d2 = rr_seg_dist2(pos + 3 * k + 3, pos + 3 * k, pos + 3 * k);
        step2 = d2 > step2 ? d2 : step2;
    }
    double lim2 = fmax(RR_PATH_MAX_M * RR_PATH_MAX_M, step2) * (1 + 1e-9);
    for (size_t r = 0; r + 1 < nk; r++)
        assert_true(rr_seg_dist2(kept + 3 * r + 3, kept + 3 * r, kept + 3 * r) <= lim2);
    /* a straight line at rest: only the two ends and the span limit */
    for (size_t k = 0; k < n; k++) {
        pos[3 * k] = 1e-5 * (double)k;
        pos[3 * k + 1] = pos[3 * k + 2] = 0;
    }
    nk = rr_track_simplify(pos, n, kept, at);
    assert_int_equal(nk, 2 + (n - 1) / (RR_PATH_MAX_SPAN + 1));
}

/* BT.709 limited range from full-range R'G'B' in floating point: the
 * conversion's integer coefficients must round to the same codes (within
 * one code: they are 16-bit fixed point) and, exactly, agree with a plain
 * per-pixel rendering of the same integer formula (the oracle). */
static uint8_t oracle_y(const uint8_t *p)
{
    int32_t b = p[0], g = p[1], r = p[2];
    return (uint8_t)((11966 * r + 40254 * g + 4064 * b + (16 << 16) + 32768) >> 16);
}

static void oracle_uv(const uint8_t *a, const uint8_t *c, uint8_t *u, uint8_t *v)
{
    int32_t b = a[0] + a[4] + c[0] + c[4], g = a[1] + a[5] + c[1] + c[5],
            r = a[2] + a[6] + c[2] + c[6];
    *u = (uint8_t)((-6596 * r - 22189 * g + 28785 * b + (128 << 18) + (1 << 17)) >> 18);
    *v = (uint8_t)((28785 * r - 26146 * g - 2639 * b + (128 << 18) + (1 << 17)) >> 18);
}

static void test_yuv(void **state)
{
    (void)state;
    enum { W = 198, H = 46, STRIDE = 4 * W + 12 }; /* odd half-width, padded rows */
    static uint8_t px[STRIDE * H], Y[W * H], U[W * H / 4], V[W * H / 4];
    uint32_t x = 12345;
    for (size_t i = 0; i < sizeof px; i++) {
        x = x * 1664525u + 1013904223u;
        px[i] = (uint8_t)(x >> 24);
    }
    /* known colours in the first 2x2 blocks: black, white, pure R, G, B */
    const uint8_t known[5][3] = {{0, 0, 0}, {255, 255, 255}, {0, 0, 255}, {0, 255, 0}, {255, 0, 0}};
    const int ky[5] = {16, 235, 63, 173, 32}, ku[5] = {128, 128, 102, 42, 240},
              kv[5] = {128, 128, 240, 26, 118};
    for (int k = 0; k < 5; k++)
        for (int dy = 0; dy < 2; dy++)
            for (int dx = 0; dx < 2; dx++)
                memcpy(px + (size_t)dy * STRIDE + 4 * (size_t)(2 * k + dx), known[k], 3);
    uint8_t *dst[3] = {Y, U, V};
    const int ls[3] = {W, W / 2, W / 2};
    rr_bgra_to_yuv420_bt709(px, STRIDE, W, H, dst, ls);
    for (int k = 0; k < 5; k++) {
        assert_int_equal(Y[2 * k], ky[k]);
        assert_int_equal(U[k], ku[k]);
        assert_int_equal(V[k], kv[k]);
    }
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            const uint8_t *p = px + (size_t)j * STRIDE + 4 * (size_t)i;
            assert_int_equal(Y[j * W + i], oracle_y(p));
            /* and the fixed point against the real-valued BT.709 matrix */
            double r = p[2] / 255.0, g = p[1] / 255.0, b = p[0] / 255.0;
            double yf = 16 + 219 * (0.2126 * r + 0.7152 * g + 0.0722 * b);
            assert_true(fabs(Y[j * W + i] - yf) <= 0.5 + 1e-3);
        }
    for (int j = 0; j < H / 2; j++)
        for (int i = 0; i < W / 2; i++) {
            uint8_t u, v;
            const uint8_t *a = px + (size_t)(2 * j) * STRIDE + 8 * (size_t)i;
            oracle_uv(a, a + STRIDE, &u, &v);
            assert_int_equal(U[j * (W / 2) + i], u);
            assert_int_equal(V[j * (W / 2) + i], v);
        }
}

/* ---- the time map ---------------------------------------------------------
 * A hop's snapshots as the map sees them, at `rate` Hz: on the ground
 * unpowered for 1 s, powered 0.2 s, airborne to 2.5 s (touchdown: three
 * snapshots slipping, then sticking), airborne again 2.55-2.70 s (a bounce),
 * then on the ground to 8 s, with a 2-snapshot blip of no load at 4 s
 * (shorter than RR_TM_MIN_AIR_S at 240 Hz: no landing). */
static size_t tm_hop(rr_tm_sample *s, size_t cap, double rate)
{
    size_t n = 0;
    for (size_t k = 0; n < cap; k++) {
        double t = (double)k / rate;
        if (t > 8.0)
            break;
        rr_tm_sample *p = &s[n++];
        memset(p, 0, sizeof *p);
        p->t = t;
        int air = (t >= 1.2 && t < 2.5) || (t >= 2.55 && t < 2.70) ||
                  (rate > 200 && t >= 4.0 && t < 4.0 + 1.5 / rate);
        p->flags = (air ? RC_SNAP_AIRBORNE : 0u) | (t >= 1.0 && t < 1.25 ? RC_SNAP_POWERED : 0u);
        if (!air) {
            p->n_contacts = 5;
            p->n_slip = t >= 2.5 && t < 2.5 + 2.5 / rate ? 2 : 0;
        }
    }
    return n;
}

/* Checks one map against the invariants the renderer promises. */
static void tm_check(const rr_timemap *tm, const rr_tm_sample *s, size_t n, double rate, int fps)
{
    assert_true(tm->n > 10);
    for (size_t i = 0; i < tm->n; i++) {
        assert_true(tm->t[i] >= s[0].t - 1e-12 && tm->t[i] <= s[n - 1].t + 1e-9);
        assert_true(tm->factor[i] >= tm->slow_eff * (1 - 1e-12));
        if (i == 0)
            continue;
        /* monotonic, and no snapshot shown twice: the nearest (and the
         * earlier) snapshot index strictly grows from frame to frame */
        assert_true(tm->t[i] > tm->t[i - 1]);
        double a = (tm->t[i - 1] - s[0].t) * rate, b = (tm->t[i] - s[0].t) * rate;
        assert_true(lrint(b) > lrint(a));
        assert_true(floor(b + 1e-9) > floor(a + 1e-9));
    }
    /* every contact window lasts at least 1 s of video */
    int nwin = 0;
    for (int k = 0; k < tm->e.n; k++) {
        if (tm->e.ev[k].kind == RR_EV_REST)
            continue;
        double a, b;
        rr_timemap_window(tm, k, &a, &b);
        size_t in = 0;
        for (size_t i = 0; i < tm->n; i++)
            in += tm->t[i] >= a && tm->t[i] <= b;
        assert_true(in >= (size_t)fps);
        nwin++;
    }
    assert_true(nwin >= 2);
    /* one frame shows the touchdown snapshot itself */
    int at_td = 0;
    for (size_t i = 0; i < tm->n; i++)
        at_td |= tm->t[i] == tm->e.t_touchdown;
    assert_true(at_td);
}

static void test_timemap(void **state)
{
    (void)state;
    enum { CAP = 8 * 240 + 2 };
    static rr_tm_sample s[CAP];
    size_t n = tm_hop(s, CAP, 240);
    /* the events */
    rr_tm_events e;
    rr_tm_find_events(s, n, &e);
    assert_true(fabs(e.t_power - 1.0) < 1e-9);
    assert_true(fabs(e.t_launch - 1.2) < 1.5 / 240);
    assert_true(fabs(e.t_touchdown - 2.5) < 1.5 / 240);
    int nb = 0, nst = 0;
    for (int k = 0; k < e.n; k++) {
        nb += e.ev[k].kind == RR_EV_BOUNCE;
        if (e.ev[k].kind == RR_EV_STICK) {
            nst++;
            assert_true(fabs(e.ev[k].t - (2.5 + 3.0 / 240)) < 1.5 / 240);
        }
    }
    assert_int_equal(nb, 1); /* the 2.7 s landing, not the blip at 4 s */
    assert_int_equal(nst, 1);
    /* the map at 30 fps */
    rr_tm_params p;
    rr_tm_params_default(&p, 30, 240);
    rr_timemap a, b;
    assert_int_equal(rr_timemap_build(s, n, &p, &a), 0);
    tm_check(&a, s, n, 240, 30);
    /* slow at touchdown (1/8), real time in flight, fast before the motor
     * and at rest; the video is shorter than the run */
    assert_true(fabs(a.slow_eff - 1.001 * 30 / 240) < 1e-12); /* 1/8 is just below fps/rate */
    assert_true(fabs(rr_timemap_factor(&a, 2.5) - a.slow_eff) < 1e-12);
    assert_true(fabs(rr_timemap_factor(&a, 1.8) - 1) < 1e-12);
    assert_true(fabs(rr_timemap_factor(&a, 0.0) - 8) < 1e-12);
    assert_true(rr_timemap_factor(&a, 0.25) > 1 && rr_timemap_factor(&a, 0.25) < 8);
    assert_true(fabs(rr_timemap_factor(&a, 0.6) - 1) < 1e-12);
    assert_true(fabs(rr_timemap_factor(&a, 7.9) - 8) < 1e-12);
    assert_true(a.e.t_rest > 2.7 && a.e.t_rest < 3.0);
    assert_string_equal(rr_timemap_phase(&a, 0.5, 0), "settling");
    assert_string_equal(rr_timemap_phase(&a, 1.1, RC_SNAP_POWERED), "powered");
    assert_string_equal(rr_timemap_phase(&a, 1.8, RC_SNAP_AIRBORNE), "coasting");
    assert_string_equal(rr_timemap_phase(&a, 2.52, 0), "contact");
    assert_string_equal(rr_timemap_phase(&a, 5.0, 0), "rest");
    /* the same bytes twice (arrays and CSV) */
    assert_int_equal(rr_timemap_build(s, n, &p, &b), 0);
    assert_int_equal(a.n, b.n);
    assert_memory_equal(a.t, b.t, a.n * sizeof *a.t);
    assert_memory_equal(a.factor, b.factor, a.n * sizeof *a.factor);
    char dir[] = "/tmp/rr_tm_XXXXXX", p1[64], p2[64], err[256];
    assert_non_null(mkdtemp(dir));
    snprintf(p1, sizeof p1, "%s/a.csv", dir);
    snprintf(p2, sizeof p2, "%s/b.csv", dir);
    assert_int_equal(rr_timemap_write_csv(&a, p1, err, sizeof err), 0);
    assert_int_equal(rr_timemap_write_csv(&b, p2, err, sizeof err), 0);
    size_t l1, l2;
    unsigned char *c1 = rt_slurp(p1, &l1), *c2 = rt_slurp(p2, &l2);
    assert_non_null(c1);
    assert_non_null(c2);
    assert_int_equal(l1, l2);
    assert_memory_equal(c1, c2, l1);
    assert_true(!memcmp(c1, "frame,t_s,playback\n0,", 21));
    free(c1);
    free(c2);
    remove(p1);
    remove(p2);
    rmdir(dir);
    rr_timemap_free(&b);
    /* at 100 Hz the slow factor is bounded by fps / rate (0.3), and the
     * windows grow to keep 1 s of video */
    size_t n100 = tm_hop(s, CAP, 100);
    rr_tm_params_default(&p, 30, 100);
    assert_int_equal(rr_timemap_build(s, n100, &p, &b), 0);
    assert_true(b.slow_eff >= 0.3);
    tm_check(&b, s, n100, 100, 30);
    rr_timemap_free(&b);
    /* --speed 1: the identity (frame i at t0 + i / fps, factor 1) */
    rr_tm_params_default(&p, 30, 240);
    p.automatic = 0;
    p.speed = 1;
    assert_int_equal(rr_timemap_build(s, n, &p, &b), 0);
    assert_int_equal(b.n, 240); /* round(8 s * 30) */
    for (size_t i = 0; i < b.n; i++) {
        assert_true(b.t[i] == s[0].t + (double)i / 30);
        assert_true(b.factor[i] == 1);
    }
    rr_timemap_free(&b);
    rr_timemap_free(&a);
}

/* The side view's rulers fit in their view: for hops of several shapes
 * (system 1's tall one, a long low one, a drop) and views from the
 * 480x270 split screen's tiles to 720p, every ruler label drawn lies
 * inside the view, and the range ruler's are there (at least two). */
static void test_side_ruler(void **state)
{
    (void)state;
    /* apex (m), range (m) */
    static const double hops[3][2] = {{3.38, 0.55}, {1.5, 3.0}, {0.3, 0.0}};
    /* image W x H, view w x h (the 4- and 2-tile splits of 480x270 and
     * 1280x720 above their HUD bands, single views) */
    static const int sizes[6][4] = {{480, 270, 240, 118},  {480, 270, 240, 236},
                                    {480, 270, 480, 270},  {640, 360, 640, 360},
                                    {1280, 720, 640, 335}, {1280, 720, 1280, 720}};
    double pos[6], smooth[6];
    uint8_t *buf = calloc(1280 * 720, 4);
    assert_non_null(buf);
    rc_snap_header hdr;
    memset(&hdr, 0, sizeof hdr);
    for (int k = 0; k < 3; k++)
        for (int z = 0; z < 6; z++) {
            rr_track tr;
            memset(&tr, 0, sizeof tr);
            const double p0[3] = {0, 0, -0.12}, p1[3] = {hops[k][1], 0.01, -0.12};
            memcpy(pos, p0, sizeof p0);
            memcpy(pos + 3, p1, sizeof p1);
            memcpy(smooth, pos, sizeof pos);
            tr.t0 = 0;
            tr.t1 = tr.dt = 1;
            tr.n = 2;
            tr.pos = pos;
            tr.smooth = smooth;
            tr.lo[0] = 0;
            tr.lo[1] = -0.01;
            tr.lo[2] = -hops[k][0];
            tr.hi[0] = hops[k][1];
            tr.hi[1] = 0.01;
            tr.hi[2] = -0.12;
            tr.dir[0] = 1;
            tr.launch_xyz[2] = -0.12;
            rr_view v;
            memset(&v, 0, sizeof v);
            v.w = sizes[z][2];
            v.h = sizes[z][3];
            rr_cam_setup(&v, RR_CAM_SIDE, &tr, p1, 0.5);
            double box[4 * 64];
            int n = 0;
            int W = sizes[z][0], H = sizes[z][1];
            rr_hud_draw(buf, W, H, 4 * W, NULL, &v, NULL, 1, &tr, &hdr, box, 64, &n);
            assert_true(n <= 64);
            /* the ground line at the launch point, in pixels */
            double c[3];
            const double g0[3] = {0, 0, 0};
            double w = rr_mat4_apply(v.vp, g0, c), yg = (c[1] / w + 1) * 0.5 * v.h;
            int below = 0;
            for (int i = 0; i < n; i++) {
                const double *b = box + 4 * i;
                if (!(b[0] >= v.x && b[1] >= v.y && b[2] <= v.x + v.w && b[3] <= v.y + v.h))
                    fail_msg(
                        "hop %d, view %dx%d: label %d (%.1f, %.1f)-(%.1f, %.1f) leaves the view", k,
                        v.w, v.h, i, b[0], b[1], b[2], b[3]);
                below += b[1] > yg; /* the range ruler's */
            }
            if (below < 2)
                fail_msg("hop %d, view %dx%d: %d range ruler labels; expected at least 2", k, v.w,
                         v.h, below);
        }
    free(buf);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rings), cmocka_unit_test(test_yuv),
                                       cmocka_unit_test(test_timemap),
                                       cmocka_unit_test(test_side_ruler)};
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
