/* test_reports_build.c - whole reports from tiny synthetic runs and studies:
 * the paper and scene reports build (with bookmarks and per-figure export),
 * are byte-identical under SOURCE_DATE_EPOCH, and a missing or malformed
 * results file gives one clear error and no PDF (nor a temporary). */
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

#include "rp_plot.h"
#include "rp_report.h"
#include "rp_test_util.h"
#include "snapshot.h"
#include "rp_util.h"
#include "rc_base.h"

static char tmp[2048];

static void path(char *buf, size_t cap, const char *rel)
{
    snprintf(buf, cap, "%s/%s", tmp, rel);
}

static FILE *create(const char *rel)
{
    return rp_test_create(tmp, rel);
}

static void make_run(const char *name, double alt, double range, int cylinder)
{
    FILE *fp = rp_test_run_file(tmp, name, "summary.json");
    fprintf(fp,
            "{\n  \"rotochute_version\": \"0.1.0\", \"engine_version\": 1,\n"
            "  \"scene\": \"%s\", \"scene_file\": \"scenes/%s.yaml\",\n"
            "  \"max_altitude_m\": %g, \"range_m\": %g, \"launch_pitch_deg\": -0.8,\n"
            "  \"hops_per_battery\": 228, \"total_range_m\": 205,\n"
            "  \"min_obstacle_clearance_m\": 0.4, \"obstacle_contact\": 0,\n"
            "  \"hops\": [{\"range_m\": %g}],\n"
            "  \"parameters\": {\"rotor.speed_rpm\": 4000, \"vehicle.im_mass_g\": 6, "
            "\"name\": \"%s\", \"obstacles\": []}\n}\n",
            name, name, alt, range, range, name);
    fclose(fp);
    fp = rp_test_run_file(tmp, name, "history.csv");
    /* columns deliberately not in the engine's order */
    fprintf(fp, "altitude_m,t_s,hop,x_m,y_m,theta_deg,psi_deg,vx_mps,vy_mps,vz_mps,"
                "rotor_speed_rpm,thrust_N,power_W,im_azimuth_deg,im_pitch_deg\n");
    for (int i = 0; i <= 200; i++) {
        double t = 0.02 * i, s = t / 4.0;
        double z = alt * 4 * s * (1 - s), x = range * s, y = cylinder ? 6 * sin(3.14159 * s) : 0;
        fprintf(fp, "%.9g,%.9g,0,%.9g,%.9g,%.9g,0,%.9g,0,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", z, t, x,
                y, -5 * sin(6 * t), range / 4, -alt * (1 - 2 * s), t < 1 ? 4000.0 : 0.0,
                t < 1 ? 2.6 : 0.0, t < 1 ? 40.0 : 0.0, 90 * s, -10 * s);
    }
    fclose(fp);
}

static void make_studies(void)
{
    char p[4096];
    path(p, sizeof p, "studies");
    mkdir(p, 0777);
    /* C2: quoted error text, columns in any order */
    FILE *fp = create("studies/c2.csv");
    fprintf(fp, "case,vehicle.battery_mAh,vehicle.im_mass_g,vehicle.im_offset_cm,rotor.speed_rpm,"
                "status,error,distance_m,launch_pitch_deg,max_altitude_m,total_range_m,"
                "hops_per_battery\n");
    int k = 0;
    for (int bat = 250; bat <= 300; bat += 50)
        for (int m = 0; m <= 6; m += 6)
            for (int off = 0; off <= 6; off += 2)
                for (int rpm = 2000; rpm <= 4000; rpm += 500, k++) {
                    double d = 0.1 * off * rpm / 4000.0,
                           hops = 1e6 / (rpm * (1 + 0.1 * m)) * bat / 250.0;
                    if (k == 7)
                        fprintf(fp,
                                "%d,%d,%d,%d,%d,error,\"diverged at t=3.1 s, step 6200\",,,,,\n", k,
                                bat, m, off, rpm);
                    else
                        fprintf(fp, "%d,%d,%d,%d,%d,ok,,%g,%g,%g,%g,%g\n", k, bat, m, off, rpm, d,
                                -0.2 * off, rpm / 1250.0, d * hops, hops);
                }
    fclose(fp);
    fp = create("studies/c3.csv");
    fprintf(fp, "case,vehicle.mass_scale,vehicle.im_offset_cm,rotor.speed_rpm,status,error,total_"
                "range_m\n");
    k = 0;
    for (int ms = 6; ms <= 10; ms += 2)
        for (int off = 0; off <= 6; off += 3)
            for (int rpm = 2000; rpm <= 4000; rpm += 1000, k++)
                fprintf(fp, "%d,%g,%d,%d,ok,,%g\n", k, ms / 10.0, off, rpm,
                        off * rpm / (100.0 * ms));
    fclose(fp);
    fp = create("studies/c4.csv");
    fprintf(fp, "case,vehicle.im_mass_g,rotor.pulse_s,rotor.speed_rpm,status,error,"
                "hops_per_battery,total_range_m,max_altitude_m\n");
    k = 0;
    for (int m = 2; m <= 10; m += 4)
        for (int pw = 1; pw <= 4; pw++)
            for (int rpm = 2500; rpm <= 4000; rpm += 500, k++)
                fprintf(fp, "%d,%d,%d,%d,ok,,%g,%g,%g\n", k, m, pw, rpm, 300.0 / pw,
                        300.0 / pw * pw * rpm / 3000.0, pw * rpm / 1000.0);
    fclose(fp);
    fp = create("studies/c5.csv");
    rp_test_wind_points(fp, 2, 0.9, 0.8, 0.4);
    fclose(fp);
    fp = create("studies/ellipses.csv");
    rp_test_wind_ellipses(fp, 2, 0.9, 0.8, 0.4, (const double[]){0.001, 0.002});
    fclose(fp);
    fp = create("studies/breakeven.csv");
    fprintf(fp, "im_mass_g,head_wind_mps\n0,0.3\n2,0.45\n4,0.6\n6,0.7\n8,0.8\n10,0.85\n");
    fclose(fp);
    fp = create("studies/c7.csv");
    fprintf(fp, "case,rotor.speed_rpm,rotor.pulse_s,status,error,max_altitude_m\n");
    k = 0;
    for (int pw = 1; pw <= 2; pw++)
        for (int rpm = 2400; rpm <= 3000; rpm += 200, k++)
            fprintf(fp, "%d,%d,%d,ok,,%g\n", k, rpm, pw, (rpm - 2300) / 300.0 * pw);
    fclose(fp);
    fp = create("studies/validation.csv");
    fprintf(fp, "case,quantity,unit,published,simulated,error,tolerance,pass,note\n"
                "system1,max_altitude_m,m,3.2,3.05,-0.15,0.3,1,\n"
                "system1,launch_pitch_deg,deg,-0.8,-1.4,-0.6,0.3,0,\"pitch, too low\"\n");
    fclose(fp);
}

static int setup(void **state)
{
    (void)state;
    snprintf(tmp, sizeof tmp, "%s/build_test", RP_TEST_TMP);
    mkdir(tmp, 0777);
    make_run("system1", 3.0, 0.9, 0);
    make_run("system2", 17.0, 12.0, 0);
    make_run("around", 4.0, 14.0, 1);
    make_studies();
    /* a cylinder in around/snapshots.rcs, written by the one snapshot writer */
    rc_snap_obstacle cyl = {.kind = RC_OBS_CYLINDER, .p = {7, 0, 5, 5, 0, 0, 0, 0, 0, 0}};
    rp_test_run_obstacle(tmp, "around", &cyl);
    return 0;
}

static rp_paper_inputs full_inputs(char bufs[][4096])
{
    rp_paper_inputs in;
    memset(&in, 0, sizeof in);
    const char *rel[] = {"system1",
                         "system2",
                         "studies/c2.csv",
                         "studies/c3.csv",
                         "studies/c4.csv",
                         "studies/c5.csv",
                         "studies/ellipses.csv",
                         "studies/breakeven.csv",
                         "studies/c7.csv",
                         "studies/validation.csv",
                         "around"};
    for (int k = 0; k < 11; k++)
        path(bufs[k], 4096, rel[k]);
    in.system1 = bufs[0];
    in.system2 = bufs[1];
    in.jgcd_validation = bufs[0];
    in.hop_sequence = bufs[1];
    in.c2_results = bufs[2];
    in.c3_results = bufs[3];
    in.c4_results = bufs[4];
    in.c5_results = bufs[5];
    in.c5_ellipses = bufs[6];
    in.c5_breakeven = bufs[7];
    in.c7_results = bufs[8];
    in.validation_csv = bufs[9];
    in.shaping_around = bufs[10];
    in.shaping_over = bufs[10];
    return in;
}

static char *slurp(const char *p, size_t *n)
{
    rp_error e;
    return rp_read_file(p, n, &e);
}

/* memmem is a GNU extension: a portable one */
static const char *find_bytes(const char *hay, size_t n, const char *needle, size_t m)
{
    for (size_t i = 0; i + m <= n; i++)
        if (!memcmp(hay + i, needle, m))
            return hay + i;
    return NULL;
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static rp_options options(const char *out, const char *figs, const char *formats)
{
    rp_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_pdf = out;
    opt.figures_dir = figs;
    opt.formats = formats;
    opt.version = "0.1.0-test";
    return opt;
}

static void test_paper_builds_and_reproducible(void **state)
{
    (void)state;
    char bufs[11][4096], out1[4096], out2[4096], figs[4096];
    rp_paper_inputs in = full_inputs(bufs);
    path(out1, sizeof out1, "paper1.pdf");
    path(out2, sizeof out2, "paper2.pdf");
    path(figs, sizeof figs, "figs");
    rp_options opt = options(out1, figs, "pdf,svg,png");
    opt.notes = "synthetic study";
    opt.fixed_time = 1; /* as the command line passes SOURCE_DATE_EPOCH */
    opt.time_s = 1700000000;
    rp_error e;
    if (rp_report_paper(&opt, &in, &e) != 0)
        fail_msg("%s", e.msg);
    opt.out_pdf = out2;
    opt.figures_dir = NULL;
    if (rp_report_paper(&opt, &in, &e) != 0)
        fail_msg("%s", e.msg);
    size_t n1, n2;
    char *a = slurp(out1, &n1), *b = slurp(out2, &n2);
    assert_non_null(a);
    assert_non_null(b);
    assert_true(n1 > 10000);
    assert_memory_equal(a, "%PDF-", 5);
    assert_int_equal(n1, n2);
    assert_memory_equal(a, b, n1); /* byte-identical at a fixed time */
    /* a sound file: what `qpdf --check` reports, no warning (cairo 1.16's
     * link annotations alone leave a broken cross-reference table) */
    char qmsg[1024];
    if (rp_pdf_check(out1, qmsg, sizeof qmsg) != 0)
        fail_msg("%s: qpdf check: %s", out1, qmsg);
    assert_non_null(find_bytes(a, n1, "/Outlines", 9));
    /* bookmarks per section, and the contents page links to them */
    assert_non_null(find_bytes(a, n1, "/Title (Contents)", 17));
    assert_non_null(find_bytes(a, n1, "/Title (C5. Wind sensitivity)", 29));
    assert_non_null(find_bytes(a, n1, "/Title (C2. Battery and internal-mass study)", 44));
    int links = 0;
    for (const char *s = a; (s = find_bytes(s, n1 - (size_t)(s - a), "/Subtype /Link", 14)) != NULL;
         s++)
        links++;
    assert_true(links >= 15);
    assert_non_null(find_bytes(a, n1, "/CreationDate (20231114221320", 29));
    /* pages: many sections */
    int pages = 0;
    for (const char *s = a; (s = find_bytes(s, n1 - (size_t)(s - a), "/Type /Page", 11)) != NULL;
         s++)
        if (s[11] != 's')
            pages++;
    assert_true(pages >= 15);
    free(a);
    free(b);
    assert_false(rc_out_has_temporary(out1));
    /* per-figure export: every format of the first figure */
    char f1[4200];
    snprintf(f1, sizeof f1, "%s/fig01_c1_path.pdf", figs);
    assert_true(exists(f1));
    if (rp_pdf_check(f1, qmsg, sizeof qmsg) != 0)
        fail_msg("%s: qpdf check: %s", f1, qmsg);
    snprintf(f1, sizeof f1, "%s/fig01_c1_path.svg", figs);
    assert_true(exists(f1));
    snprintf(f1, sizeof f1, "%s/fig01_c1_path.png", figs);
    assert_true(exists(f1));
}

static void expect_failure(rp_paper_inputs *in, const char *needle)
{
    char out[4096];
    path(out, sizeof out, "bad.pdf");
    remove(out);
    rp_options opt = options(out, NULL, NULL);
    rp_error e;
    e.msg[0] = '\0';
    assert_int_equal(rp_report_paper(&opt, in, &e), -1);
    if (!strstr(e.msg, needle))
        fail_msg("message '%s' lacks '%s'", e.msg, needle);
    assert_false(exists(out));
    assert_false(rc_out_has_temporary(out));
}

static void test_missing_and_malformed(void **state)
{
    (void)state;
    char bufs[11][4096], bad[4096];
    rp_paper_inputs in = full_inputs(bufs);
    path(bad, sizeof bad, "studies/nope/results.csv");
    in.c4_results = bad;
    expect_failure(&in, "studies/nope/results.csv: cannot open");

    static const struct {
        const char *name, *text, *needle;
    } bad_c3[] = {
        {"broken", "0,2000,0,ok,,1\n1,2000,1,ok,\"unterminated\n",
         "broken.csv:3: unterminated quoted field"},
        {"short", "0,2000,0,ok,,1\n1,2000,1,ok\n",
         "short.csv:3: expected 6 fields as in the header, found 4"},
        {"nocol", NULL, "nocol.csv:1: missing column 'vehicle.im_offset_cm'"},
        {"text", "0,2000,0,ok,,12.5\n1,fast,1,ok,,3\n",
         "text.csv:3: column 'rotor.speed_rpm': 'fast' is not a number"},
    };
    for (size_t k = 0; k < sizeof bad_c3 / sizeof bad_c3[0]; k++) {
        char rel[256];
        snprintf(rel, sizeof rel, "studies/%s.csv", bad_c3[k].name);
        FILE *fp = create(rel);
        if (bad_c3[k].text)
            fprintf(fp, "case,rotor.speed_rpm,vehicle.im_offset_cm,status,error,total_range_m\n%s",
                    bad_c3[k].text);
        else
            fprintf(fp, "case,rotor.speed_rpm,status,error\n0,2000,ok,\n");
        fclose(fp);
        in = full_inputs(bufs);
        path(bad, sizeof bad, rel);
        in.c3_results = bad;
        expect_failure(&in, bad_c3[k].needle);
    }

    in = full_inputs(bufs);
    path(bad, sizeof bad, "no_such_run");
    in.system2 = bad;
    expect_failure(&in, "no_such_run/summary.json: cannot open");
}

static void test_scene_report(void **state)
{
    (void)state;
    char d[3][4096], out[4096], figs[4096];
    path(d[0], sizeof d[0], "system1");
    path(d[1], sizeof d[1], "system2");
    path(d[2], sizeof d[2], "around");
    path(out, sizeof out, "scenes.pdf");
    path(figs, sizeof figs, "scene_figs");
    const char *dirs[3] = {d[0], d[1], d[2]};
    rp_options opt = options(out, figs, "svg");
    opt.command = "rotochute report ...";
    rp_error e;
    if (rp_report_scenes(&opt, dirs, 3, &e) != 0)
        fail_msg("%s", e.msg);
    assert_true(exists(out));
    char f[4200];
    snprintf(f, sizeof f, "%s/fig01_scenes1_path.svg", figs);
    assert_true(exists(f));
    snprintf(f, sizeof f, "%s/fig01_scenes1_path.png", figs);
    assert_false(exists(f)); /* only the formats asked for */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_builds_and_reproducible),
        cmocka_unit_test(test_missing_and_malformed),
        cmocka_unit_test(test_scene_report),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
