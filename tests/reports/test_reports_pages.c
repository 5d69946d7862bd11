/* test_reports_pages.c - the paper report's pages as a reviewer reads them,
 * from a small synthetic set of results made to show every condition the
 * report must flag:
 *  - findings: each flagged condition appears on the Findings page (page 2);
 *  - layout: no text, marker or legend is drawn outside the page's content
 *    box or cut by the clip in force (the plotting layer reports every box
 *    it draws, rp_set_extent_hook), in the paper and the scene report;
 *  - golden pages: the Findings, time-history and wind pages, rendered by
 *    pdftoppm, match tests/reports/golden/page_*.png by the regression
 *    work's perceptual comparator (rg_image: YIQ distance, anti-aliasing
 *    apart, and SSIM; RC_BLESS=1 rewrites them). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rp_test_util.h"
#include "snapshot.h"
#include "rp_doc.h"
#include "rp_plot.h"
#include "rp_report.h"
#include "rg_image.h"

static char tmp[2048];

static void path(char *buf, size_t cap, const char *rel)
{
    snprintf(buf, cap, "%s/%s", tmp, rel);
}

static FILE *create(const char *rel)
{
    return rp_test_create(tmp, rel);
}

/* A hop from power-on at 1 s: climbs to alt, lands at 3 s, rests. The last
 * pitch is rest_pitch (90: on its side). */
static void make_run(const char *name, double alt, double range, double rest_pitch, const char *cls,
                     int cylinder)
{
    FILE *fp = rp_test_run_file(tmp, name, "summary.json");
    fprintf(fp,
            "{\"rotochute_version\": \"0.1.0\", \"engine_version\": 1, \"scene\": \"%s\",\n"
            " \"scene_file\": \"scenes/%s.yaml\", \"max_altitude_m\": %g, \"range_m\": %g,\n"
            " \"distance_m\": %g, \"t_on_s\": 1, \"touchdown_t_s\": 3, \"t_rest_s\": 6,\n"
            " \"t_max_altitude_s\": 2, \"peak_thrust_N\": 2.5, \"t_peak_thrust_s\": 1.3,\n"
            " \"touchdown_speed_mps\": 5, \"launch_pitch_deg\": -0.8, \"class\": \"%s\",\n"
            " \"landed_upright\": %d, \"hops_per_battery\": 228, \"total_range_m\": 205,\n"
            " \"min_obstacle_clearance_m\": 0.4, \"obstacle_contact\": 0,\n"
            " \"parameters\": {\"rotor.speed_rpm\": 4000, \"rotor.pulse_s\": 1, \"name\": \"%s\",\n"
            "   \"vehicle.im_mass_g\": %d, \"rotor.speed_table\": null, \"obstacles\": []}}\n",
            name, name, alt, range, range, cls, fabs(rest_pitch) < 45, name, cylinder ? 10 : 6);
    fclose(fp);
    fp = rp_test_run_file(tmp, name, "history.csv");
    fprintf(fp, "t_s,hop,x_m,y_m,altitude_m,phi_deg,theta_deg,u_mps,vz_mps,rotor_speed_rpm,"
                "thrust_N,power_W,powered,im_azimuth_deg,im_pitch_deg\n");
    for (int i = 0; i <= 600; i++) {
        double t = 0.01 * i, s = t < 1 ? 0 : t > 3 ? 1 : (t - 1) / 2;
        double z = alt * 4 * s * (1 - s), th = t > 3.5 ? rest_pitch : -5 * sin(3 * t);
        int on = t >= 1 && t < 2;
        fprintf(fp, "%.6g,0,%.6g,%.6g,%.6g,0,%.6g,%.6g,%.6g,%g,%g,%g,%d,0,0\n", t, range * s,
                cylinder ? 3 * sin(3.14159 * s) : 0.0, z, th, t > 1 && t < 3 ? range / 2 : 0.0,
                t > 1 && t < 3 ? -alt * (1 - 2 * s) : 0.0, on ? 4000.0 : 0.0, on ? 2.5 : 0.0,
                on ? 100.0 : 0.0, on);
    }
    fclose(fp);
    if (!cylinder)
        return;
    rc_snap_obstacle cyl = {
        .kind = RC_OBS_CYLINDER,
        .p = {range / 2, 0, 1, 5, 0, 0, 0, 0, 0, 0}}; /* 5 m high, on the ground */
    rp_test_run_obstacle(tmp, name, &cyl);
}

static void make_inputs(void)
{
    make_run("sys1", 3.2, 0.9, 0, "hop", 0);
    make_run("sideways", 1.0, 1.5, 90, "tumble", 0); /* lands on its side */
    make_run("tower", 39, 13, 0, "hop", 1);          /* 39 m over a 5 m cylinder */
    /* C2: the best total range at the highest swept speed (an edge) */
    FILE *fp = create("c2.csv");
    fprintf(fp, "case,vehicle.battery_mAh,vehicle.im_mass_g,vehicle.im_offset_cm,rotor.speed_rpm,"
                "status,error,distance_m,launch_pitch_deg,max_altitude_m,total_range_m,"
                "hops_per_battery,class\n");
    int k = 0;
    for (int off = 0; off <= 6; off += 2)
        for (int rpm = 2000; rpm <= 4000; rpm += 500, k++)
            fprintf(fp, "%d,250,6,%d,%d,ok,,%g,%g,%g,%g,%g,hop\n", k, off, rpm,
                    0.1 * (off + 1) * rpm / 4000.0, -0.2 * off, rpm / 1250.0,
                    0.1 * (off + 1) * rpm / 4000.0 * 300, 300.0);
    fclose(fp);
    /* C4: a skid (the class column) at 2000 r/min and a 10 s pulse */
    fp = create("c4.csv");
    fprintf(fp, "case,vehicle.im_mass_g,rotor.pulse_s,rotor.speed_rpm,status,error,"
                "hops_per_battery,total_range_m,max_altitude_m,distance_m,class\n");
    k = 0;
    for (int pw = 2; pw <= 10; pw += 4)
        for (int rpm = 2000; rpm <= 4000; rpm += 1000, k++) {
            int skid = pw == 10 && rpm == 2000;
            fprintf(fp, "%d,6,%d,%d,ok,,%g,%g,%g,%g,%s\n", k, pw, rpm, 600.0 / pw,
                    skid ? 600.0 / pw * 20.7 : 600.0 / pw * rpm / 4000.0,
                    skid ? 0.24 : pw * rpm / 1000.0, skid ? 20.7 : rpm / 4000.0,
                    skid ? "skid" : "hop");
        }
    fclose(fp);
    /* C5: landing points on circles; the ellipse at 1 m/s fits them badly */
    fp = create("c5.csv");
    rp_test_wind_points(fp, 4, 2, 0.5, 0.5);
    fclose(fp);
    fp = create("ellipses.csv");
    rp_test_wind_ellipses(fp, 4, 2, 0.5, 0.5, (const double[]){0.01, 0.75, 0.01, 0.01});
    fclose(fp);
    /* validation: sys1 with one row outside and one informational row */
    fp = create("validation.csv");
    fprintf(fp,
            "case,quantity,unit,published,simulated,error,tolerance,pass,note\n"
            "sys1,max altitude,m,3.2,3.2,0,0.1,1,relative; fit target\n"
            "sys1,peak thrust,N,2.6,2.5,-0.038,0.15,1,relative\n"
            "sys1,time of peak thrust after power-on,s,0.33,0.3,-0.03,0.05,1,absolute\n"
            "sys1,touchdown speed,m/s,5.9,5,-0.153,0.15,0,relative\n"
            "sys1,range,m,0.9,0.9,0,0.2,1,relative; launch to rest\n"
            "sys1,max body u (forward velocity),m/s,0.587,0.6,0.02,0.3,1,relative; in flight\n"
            "sys1,body u at touchdown,m/s,2.861,2.9,0.01,0.3,1,relative; at touchdown\n"
            "sys1,distance (measured),m,1.7,0.9,-0.47,0.2,0,relative; informational (tension)\n");
    fclose(fp);
}

static rp_paper_inputs inputs(char bufs[][4096])
{
    rp_paper_inputs in;
    memset(&in, 0, sizeof in);
    const char *rel[] = {"sys1",   "sideways", "tower",        "c2.csv",
                         "c4.csv", "c5.csv",   "ellipses.csv", "validation.csv"};
    for (int k = 0; k < 8; k++)
        path(bufs[k], 4096, rel[k]);
    in.system1 = bufs[0];
    in.system2 = bufs[1];
    in.shaping_over = bufs[2];
    in.c2_results = bufs[3];
    in.c4_results = bufs[4];
    in.c5_results = bufs[5];
    in.c5_ellipses = bufs[6];
    in.validation_csv = bufs[7];
    return in;
}

/* ---- what the plotting layer drew -------------------------------------- */
#define MAXREC 40000
typedef struct rec {
    rp_extent e;    /* as drawn; e.what points to text */
    char text[400]; /* a copy of the text ("" for none) */
} rec;
static rec *recs;
static int nrec;

static void hook(void *ctx, const rp_extent *e)
{
    (void)ctx;
    if (nrec >= MAXREC)
        return;
    rec *r = &recs[nrec++];
    r->e = *e;
    snprintf(r->text, sizeof r->text, "%s", e->what ? e->what : "");
    r->e.what = r->text;
}

static int build_paper(const char *out)
{
    char bufs[8][4096];
    rp_paper_inputs in = inputs(bufs);
    rp_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_pdf = out;
    opt.version = "0.1.0-test";
    opt.build = "commit test";
    opt.machine = "test machine";
    opt.fixed_time = 1; /* the title page's date, as SOURCE_DATE_EPOCH gives it */
    opt.time_s = 1700000000;
    rp_error e;
    nrec = 0;
    rp_set_extent_hook(hook, NULL);
    int rc = rp_report_paper(&opt, &in, &e);
    rp_set_extent_hook(NULL, NULL);
    if (rc)
        fail_msg("%s", e.msg);
    return rc;
}

/* the last pass's records only: the layout pass comes first */
static int last_pass_start(void)
{
    int start = 0;
    for (int i = 1; i < nrec; i++)
        if (recs[i].e.page < recs[i - 1].e.page)
            start = i;
    return start;
}

static int page_of(const char *text, int from)
{
    for (int i = from; i < nrec; i++)
        if (strstr(recs[i].e.what, text))
            return recs[i].e.page;
    return -1;
}

static void test_findings_flags(void **state)
{
    (void)state;
    char out[4096];
    path(out, sizeof out, "flags.pdf");
    build_paper(out);
    int s = last_pass_start();
    /* every condition, as a line of the Findings page (page 2) */
    static const char *const needles[] = {
        "on the edge of the swept range", /* C2 optimum at 4000 r/min, the highest swept */
        "skid along the ground",          /* C4 class skid: 0.24 m altitude, 20.7 m */
        "0.24 m altitude, 20.7 m",
        "residual of 0.75 m", /* C5 at 1 m/s */
        "climbs to 39 m over an obstacle 5 m high",
        "comes to rest on its side", /* sideways: pitch 90 at rest */
        "classed 'tumble'",
        "1 of 7 quantities outside tolerance", /* sys1: touchdown speed */
    };
    for (size_t k = 0; k < sizeof needles / sizeof needles[0]; k++) {
        int found = 0;
        for (int i = s; i < nrec && !found; i++)
            found = recs[i].e.page == 2 && strstr(recs[i].e.what, needles[k]) != NULL;
        if (!found)
            fail_msg("Findings page lacks '%s'", needles[k]);
    }
    /* the papers' numbers beside the model's in the figures-of-merit table,
     * matched by the quantities' first words as validate names them */
    static const char *const cells[] = {"0.587 (forward velocity)", "2.861"};
    for (size_t k = 0; k < sizeof cells / sizeof cells[0]; k++) {
        int found = 0;
        for (int i = s; i < nrec && !found; i++)
            found = !strcmp(recs[i].e.what, cells[k]);
        if (!found)
            fail_msg("no figures-of-merit cell '%s' (the paper's number)", cells[k]);
    }
    /* and the sys1 run itself is fine */
    int ok = 0;
    for (int i = s; i < nrec; i++)
        ok |= recs[i].e.page == 2 && strstr(recs[i].e.what, "sys1 hops and lands upright") != NULL;
    assert_true(ok);
}

/* Inside the page's content box (the margins, less the header and footer
 * band) and not cut by the clip; 0.5 pt of slack for rounding. */
static void check_layout(const char *what)
{
    const double slack = 0.5, left = RP_MARGIN - 14, right = RP_PAGE_W - RP_MARGIN + 14, top = 20,
                 bottom = RP_PAGE_H - 16;
    int bad = 0;
    for (int i = 0; i < nrec; i++) {
        const rp_extent *r = &recs[i].e;
        int outside = r->x0 < left - slack || r->x1 > right + slack || r->y0 < top - slack ||
                      r->y1 > bottom + slack;
        int clipped = r->x0 < r->cx0 - slack || r->x1 > r->cx1 + slack || r->y0 < r->cy0 - slack ||
                      r->y1 > r->cy1 + slack;
        if (outside || clipped) {
            if (bad++ < 12)
                fprintf(stderr,
                        "%s: page %d: %s %s '%s' at [%.1f %.1f %.1f %.1f], clip [%.1f %.1f "
                        "%.1f %.1f]\n",
                        what, r->page,
                        r->kind == RP_EXTENT_TEXT     ? "text"
                        : r->kind == RP_EXTENT_MARKER ? "marker"
                                                      : "legend",
                        outside ? "off the page's content box" : "cut by the clip", r->what, r->x0,
                        r->y0, r->x1, r->y1, r->cx0, r->cy0, r->cx1, r->cy1);
        }
    }
    if (bad)
        fail_msg("%s: %d boxes drawn outside the content box or cut", what, bad);
}

static void test_layout(void **state)
{
    (void)state;
    char out[4096];
    path(out, sizeof out, "layout.pdf");
    build_paper(out);
    assert_true(nrec > 1000);
    check_layout("paper report");
    /* the scene report of the three runs */
    char d[3][4096];
    path(d[0], sizeof d[0], "sys1");
    path(d[1], sizeof d[1], "sideways");
    path(d[2], sizeof d[2], "tower");
    const char *dirs[3] = {d[0], d[1], d[2]};
    rp_options opt;
    memset(&opt, 0, sizeof opt);
    path(out, sizeof out, "layout_scenes.pdf");
    opt.out_pdf = out;
    opt.version = "0.1.0-test";
    rp_error e;
    nrec = 0;
    rp_set_extent_hook(hook, NULL);
    int rc = rp_report_scenes(&opt, dirs, 3, &e);
    rp_set_extent_hook(NULL, NULL);
    if (rc)
        fail_msg("%s", e.msg);
    check_layout("scene report");
}

/* ---- golden pages ------------------------------------------------------ */
/* The page against its golden with the regression work's comparator
 * (docs/regress.md, Images): a pixel differs when its YIQ colour distance
 * exceeds 0.1 and it is not anti-aliasing; the page passes when at most
 * 0.1 % of its pixels differ and the mean SSIM of the luma is at least
 * 0.98. A mismatch leaves the page and its difference picture (red:
 * differs, yellow: anti-aliasing) beside it. */
static void page_compare(const char *png, const char *name, int page)
{
    char gold[4096], err[512];
    snprintf(gold, sizeof gold, "%s/page_%s.png", RP_GOLDEN_DIR, name);
    rg_image act, exp;
    if (rg_image_load_png(png, &act, err, sizeof err) != 0)
        fail_msg("%s", err);
    const char *bless = getenv("RC_BLESS");
    if (bless && !strcmp(bless, "1")) {
        if (rg_image_save_png(gold, &act, err, sizeof err) != 0)
            fail_msg("%s", err);
        fprintf(stderr, "blessed %s\n", gold);
        rg_image_free(&act);
        return;
    }
    if (rg_image_load_png(gold, &exp, err, sizeof err) != 0)
        fail_msg("%s: missing golden (RC_BLESS=1 writes it): %s", gold, err);
    rg_image_opts o;
    rg_image_opts_init(&o);
    rg_image_result r;
    uint8_t *diff = malloc((size_t)act.w * (size_t)act.h * 3 + 1);
    assert_non_null(diff);
    if (rg_image_compare(&exp, &act, &o, diff, &r, err, sizeof err) != 0)
        fail_msg("page %s (%d): %s", name, page, err);
    if (r.diff_fraction > 0.001 || r.ssim < 0.98) {
        char dpath[4300];
        snprintf(dpath, sizeof dpath, "%s.diff.png", png);
        rg_image d = {act.w, act.h, diff};
        rg_image_save_png(dpath, &d, err, sizeof err);
        fail_msg("page %s (%d): %ld pixels differ (%.3f %%, at most 0.1 %%), SSIM %.4f (at "
                 "least 0.98); see %s and %s",
                 name, page, r.n_diff, 100 * r.diff_fraction, r.ssim, png, dpath);
    }
    free(diff);
    rg_image_free(&act);
    rg_image_free(&exp);
}

static void test_golden_pages(void **state)
{
    (void)state;
    char out[4096];
    path(out, sizeof out, "golden.pdf");
    build_paper(out);
    int s = last_pass_start();
    struct {
        const char *name;
        int page;
    } pages[3] = {{"findings", 2},
                  {"histories", page_of("time from power-on (s)", s)},
                  {"wind", page_of("wind blowing toward", s)}};
    for (int k = 0; k < 3; k++) {
        assert_true(pages[k].page > 0);
        char cmd[16384], png[4200];
        snprintf(png, sizeof png, "%s/page_%s", tmp, pages[k].name);
        snprintf(cmd, sizeof cmd, "pdftoppm -r 60 -png -singlefile -f %d -l %d '%s' '%s'",
                 pages[k].page, pages[k].page, out, png);
        if (system(cmd) != 0)
            fail_msg("%s failed (poppler-utils)", cmd);
        strcat(png, ".png");
        page_compare(png, pages[k].name, pages[k].page);
    }
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s/pages", RP_TEST_TMP);
    mkdir(tmp, 0777);
    recs = calloc(MAXREC, sizeof *recs);
    if (!recs)
        return 1;
    make_inputs();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_findings_flags),
        cmocka_unit_test(test_layout),
        cmocka_unit_test(test_golden_pages),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    free(recs);
    return rc;
}
