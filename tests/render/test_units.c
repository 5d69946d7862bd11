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

/* A track of a hop as the side camera sees it: apex (m), range (m). */
static void hop_track(rr_track *tr, double *pos, double apex, double range)
{
    memset(tr, 0, sizeof *tr);
    const double p0[3] = {0, 0, -0.12}, p1[3] = {range, 0.01, -0.12};
    memcpy(pos, p0, sizeof p0);
    memcpy(pos + 3, p1, sizeof p1);
    tr->t0 = 0;
    tr->t1 = tr->dt = 1;
    tr->n = 2;
    tr->pos = pos;
    tr->smooth = pos;
    tr->lo[1] = -0.01;
    tr->lo[2] = -apex;
    tr->hi[0] = range;
    tr->hi[1] = 0.01;
    tr->hi[2] = -0.12;
    tr->dir[0] = 1;
    tr->launch_xyz[2] = -0.12;
}

/* Two 1280x720 BGRA images to draw the overlay into, and an empty header. */
static void two_images(uint8_t **a, uint8_t **b, rc_snap_header *hdr)
{
    *a = calloc(1280 * 720, 4);
    *b = calloc(1280 * 720, 4);
    assert_non_null(*a);
    assert_non_null(*b);
    memset(hdr, 0, sizeof *hdr);
}

/* Tiles as the renderer lays them out (1, 2 side by side, 4 in a 2x2 grid
 * above the HUD's band), side cameras, their overlay boxes (with the
 * contact sheet's captions caps, or NULL). */
static void side_tiles(int W, int H, int n, int hud, const char *const *caps, const rr_track *tr,
                       rr_view *v)
{
    int band = hud ? rr_hud_band(W, H, n) : 0, hh = (H - band) / 2;
    memset(v, 0, sizeof(rr_view) * (size_t)n);
    for (int i = 0; i < n; i++) {
        v[i].x = n == 1 ? 0 : (i % 2) * (W / 2);
        v[i].y = n == 4 ? (i / 2) * hh : 0;
        v[i].w = n == 1 ? W : (i % 2) ? W - W / 2 : W / 2;
        v[i].h = n == 1 ? H : n == 2 ? H - band : (i / 2) ? H - band - hh : hh;
        int box[2];
        rr_hud_keep_clear(W, H, n, i, &v[i], RR_CAM_SIDE, hud, caps ? caps[i] : NULL, box);
        v[i].clear_w = box[0];
        v[i].clear_h = box[1];
        const double cg[3] = {tr->hi[0], 0, -0.12};
        rr_cam_setup(&v[i], RR_CAM_SIDE, tr, cg, 0.5);
    }
}

/* The side view's rulers fit in their view, clear of the HUD: for hops of
 * several shapes (system 1's tall one, a long low one, a 25 cm drop) and
 * views from the 480x270 split screen's tiles to 720p, every ruler label
 * drawn lies inside its view and on no pixel of the overlay (the main
 * panel or the band, with wind and the slow-motion tag: where the image
 * drawn with the HUD differs from the one without; a tile's label: its
 * box), the range ruler's labels are there (at least two) and so is the
 * altitude ruler: at least three ticks labelled and its title. */
static void test_side_ruler(void **state)
{
    (void)state;
    /* apex (m), range (m) */
    static const double hops[3][2] = {{3.38, 0.55}, {1.5, 3.0}, {0.25, 0.0}};
    /* image W x H, tiles */
    static const int sizes[7][3] = {{480, 270, 4},  {480, 270, 2},  {480, 270, 1}, {640, 360, 1},
                                    {1280, 720, 2}, {1280, 720, 4}, {1280, 720, 1}};
    double pos[6];
    uint8_t *a, *b;
    rc_snap_header hdr;
    two_images(&a, &b, &hdr);
    rr_hud_info hi;
    memset(&hi, 0, sizeof hi);
    hi.scene = "system1_landing";
    hi.phase = "contact";
    hi.factor = 0.125;
    hi.wind_mps = 1.5;
    for (int k = 0; k < 3; k++)
        for (int z = 0; z < 7; z++) {
            int W = sizes[z][0], H = sizes[z][1], n = sizes[z][2];
            rr_track tr;
            hop_track(&tr, pos, hops[k][0], hops[k][1]);
            rr_view v[4];
            side_tiles(W, H, n, 1, NULL, &tr, v);
            double box[4 * 64];
            int nb = 0;
            memset(a, 0, (size_t)(W * H * 4));
            memset(b, 0, (size_t)(W * H * 4));
            rr_hud_draw(a, W, H, 4 * W, &hi, v, NULL, n, &tr, &hdr, NULL, 0, NULL);
            rr_hud_draw(b, W, H, 4 * W, NULL, v, NULL, n, &tr, &hdr, box, 64, &nb);
            assert_true(nb <= 64);
            for (int t = 0; t < n; t++) {
                /* the ground line at the launch point, in pixels */
                double c[3];
                const double g0[3] = {0, 0, 0};
                double w = rr_mat4_apply(v[t].vp, g0, c),
                       yg = v[t].y + (c[1] / w + 1) * 0.5 * v[t].h;
                /* the tile's label ("side", 4 characters of < 0.7 font sizes) */
                double tfs = fmax(9.0, fmin(fmax(9.0, H / 48.0), v[t].h / 24.0));
                const double tl[4] = {v[t].x + 8, v[t].y + 6, v[t].x + 8 + 12 + 4 * 0.7 * tfs,
                                      v[t].y + 6 + 1.5 * tfs};
                int below = 0, above = 0;
                for (int i = 0; i < nb; i++) {
                    const double *q = box + 4 * i;
                    if (q[2] <= v[t].x || q[0] >= v[t].x + v[t].w || q[3] <= v[t].y ||
                        q[1] >= v[t].y + v[t].h)
                        continue; /* another tile's */
                    if (!(q[0] >= v[t].x && q[1] >= v[t].y && q[2] <= v[t].x + v[t].w &&
                          q[3] <= v[t].y + v[t].h))
                        fail_msg("hop %d, %dx%d/%d: label (%.1f, %.1f)-(%.1f, %.1f) leaves the "
                                 "view",
                                 k, W, H, n, q[0], q[1], q[2], q[3]);
                    if (n > 1 && q[0] < tl[2] && q[2] > tl[0] && q[1] < tl[3] && q[3] > tl[1])
                        fail_msg("hop %d, %dx%d/%d: label (%.1f, %.1f)-(%.1f, %.1f) under the "
                                 "tile's label",
                                 k, W, H, n, q[0], q[1], q[2], q[3]);
                    for (int y = (int)q[1]; y < (int)ceil(q[3]); y++)
                        for (int x = (int)q[0]; x < (int)ceil(q[2]); x++)
                            if (memcmp(a + 4 * (size_t)(y * W + x), b + 4 * (size_t)(y * W + x), 4))
                                fail_msg("hop %d, %dx%d/%d: label (%.1f, %.1f)-(%.1f, %.1f) under "
                                         "the HUD at (%d, %d)",
                                         k, W, H, n, q[0], q[1], q[2], q[3], x, y);
                    below += q[1] > yg; /* the range ruler's */
                    above += q[1] < yg;
                }
                if (below < 2)
                    fail_msg("hop %d, %dx%d/%d: %d range ruler labels; expected at least 2", k, W,
                             H, n, below);
                /* the first 240x118 tile of the 480x270 split carries the
                 * playback tag under its label, 159 x 44 px: no layout
                 * keeps a 3.4 m ruler's three ticks and the range ruler
                 * clear of it, the ruler ends under it with two */
                int want = (n == 4 && W == 480 && t == 0) ? 3 : 4;
                if (above < want)
                    fail_msg("hop %d, %dx%d/%d: %d altitude ruler labels; expected at least %d "
                             "(ticks and the title)",
                             k, W, H, n, above, want);
            }
        }
    free(a);
    free(b);
}

/* A contact sheet's captions (the longest the renderer writes) cover
 * neither the tiles' labels nor the side view's ruler labels: in sheets of
 * 640x360 to 1280x720 (the CLI's default) of a 3.4 m hop and a 39 m climb, the pixels the
 * captions change (the sheet drawn with them against without) lie outside
 * each tile's label box ("side", 4 characters of < 0.7 font sizes) and
 * outside every ruler label drawn, and inside the box the camera keeps
 * clear (rr_hud_keep_clear). */
static void test_sheet_caption(void **state)
{
    (void)state;
    static const int sizes[3][2] = {{640, 360}, {960, 540}, {1280, 720}};
    static const double hops[2][2] = {{3.38, 0.55}, {39.0, 13.5}};
    static const char *const caps[4] = {
        "launch  2.183 s, power-on +0.179 s", "apex  11.354 s, power-on +9.350 s",
        "touchdown  18.062 s, power-on +16.058 s", "rest  27.437 s, power-on +25.433 s"};
    double pos[6];
    uint8_t *a, *b;
    rc_snap_header hdr;
    two_images(&a, &b, &hdr);
    for (int k = 0; k < 2; k++)
        for (int z = 0; z < 3; z++) {
            int W = sizes[z][0], H = sizes[z][1];
            rr_track tr;
            hop_track(&tr, pos, hops[k][0], hops[k][1]);
            rr_view v[4];
            rr_hud_view hv[4];
            memset(hv, 0, sizeof hv);
            side_tiles(W, H, 4, 0, caps, &tr, v);
            for (int i = 0; i < 4; i++) {
                hv[i].vehicle[0] = hv[i].vehicle[1] = -10; /* off the picture */
                hv[i].vehicle[2] = hv[i].vehicle[3] = -9;
            }
            double box[4 * 64];
            int nb = 0;
            memset(a, 0, (size_t)(W * H * 4));
            memset(b, 0, (size_t)(W * H * 4));
            rr_hud_draw(b, W, H, 4 * W, NULL, v, hv, 4, &tr, &hdr, NULL, 0, NULL);
            for (int i = 0; i < 4; i++)
                hv[i].caption = caps[i];
            rr_hud_draw(a, W, H, 4 * W, NULL, v, hv, 4, &tr, &hdr, box, 64, &nb);
            assert_true(nb > 8 && nb <= 64);
            long changed = 0;
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    if (!memcmp(a + 4 * (size_t)(y * W + x), b + 4 * (size_t)(y * W + x), 4))
                        continue;
                    changed++;
                    const rr_view *t = &v[(y >= v[2].y) * 2 + (x >= v[1].x)];
                    double tfs = fmax(9.0, fmin(fmax(9.0, H / 48.0), t->h / 24.0));
                    int lx = x - t->x, ly = y - t->y;
                    if (lx < 8 + 12 + 4 * 0.7 * tfs && ly < 6 + 1.5 * tfs)
                        fail_msg("%dx%d, hop %d: caption pixel (%d, %d) on the tile's label", W, H,
                                 k, x, y);
                    if (lx >= t->clear_w || ly >= t->clear_h)
                        fail_msg("%dx%d, hop %d: caption pixel (%d, %d) outside the box kept "
                                 "clear, %d x %d",
                                 W, H, k, x, y, t->clear_w, t->clear_h);
                    for (int i = 0; i < nb && i < 64; i++) {
                        const double *q = box + 4 * i;
                        if (x >= q[0] && x < q[2] && y >= q[1] && y < q[3])
                            fail_msg("%dx%d, hop %d: caption pixel (%d, %d) on a ruler label", W, H,
                                     k, x, y);
                    }
                }
            assert_true(changed > 200);
        }
    free(a);
    free(b);
}

/* The ruler's step: 1, 2 or 5 x 10^k, labels at least min_px apart, and
 * the smallest such with at most 7 steps over the span (3 to 8 ticks where
 * the labels leave room, 5 spacings fit the span): 30 cm of drop at
 * 424 px/m, a 3.4 m hop at 87 px/m, a 39 m climb at 8 px/m, spans from
 * 1 cm to 200 m. */
static void test_ruler_step(void **state)
{
    (void)state;
    assert_true(fabs(rr_hud_tick_step(0.3, 424, 17.6) - 0.05) < 1e-12);
    assert_true(fabs(rr_hud_tick_step(3.38, 87, 17.6) - 0.5) < 1e-12);
    assert_true(fabs(rr_hud_tick_step(39, 8, 17.6) - 10) < 1e-12);
    for (double span = 0.011; span < 200; span *= 1.37)
        for (double ppm = 2; ppm < 3000; ppm *= 1.9) {
            double s = rr_hud_tick_step(span, ppm, 17.6);
            double e = pow(10, floor(log10(s) + 1e-9)), m = s / e;
            if (!(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9))
                fail_msg("span %g, %g px/m: step %g", span, ppm, s);
            assert_true(s * ppm >= 17.6 - 1e-9);
            /* the next smaller step: too close, or too many */
            double prev = fabs(m - 1) < 1e-9 ? 0.5 * e : fabs(m - 2) < 1e-9 ? e : 2 * e;
            assert_true(prev * ppm < 17.6 || span / prev > 7);
            if (span / s > 7 + 1e-9)
                fail_msg("span %g, %g px/m: step %g gives %g steps", span, ppm, s, span / s);
            if (17.6 / ppm <= span / 5 && span / s < 2 - 1e-9)
                fail_msg("span %g, %g px/m: step %g gives under 3 ticks", span, ppm, s);
        }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rings),      cmocka_unit_test(test_yuv),
        cmocka_unit_test(test_timemap),    cmocka_unit_test(test_side_ruler),
        cmocka_unit_test(test_ruler_step), cmocka_unit_test(test_sheet_caption)};
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
