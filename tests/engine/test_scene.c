/* Scene loading, --set, composition and every class of bad input. */
#include <sys/stat.h>
#include <sys/wait.h>
#include <dirent.h>
#include <unistd.h>

#include "common.h"

/* Runs the CLI; returns its exit status and the first line of stderr. */
static int run_cli(const char *args, char *line, size_t n)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s 2>&1 >/dev/null", RC_TEST_BIN, args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    line[0] = 0;
    if (!fgets(line, (int)n, p))
        line[0] = 0;
    char rest[256];
    int extra = 0;
    while (fgets(rest, sizeof rest, p))
        extra++;
    int st = pclose(p);
    assert_int_equal(extra, 0); /* one clear message, not a cascade */
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int dir_is_empty(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 1;
    struct dirent *e;
    int n = 0;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n == 0;
}

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

typedef struct bad_case {
    const char *yaml;    /* NULL: missing file */
    const char *set;     /* extra --set, or NULL */
    const char *want[3]; /* substrings the message must hold */
} bad_case;

static void test_bad_input(void **state)
{
    (void)state;
    char dir[] = "/tmp/rc_test_bad_XXXXXX";
    assert_non_null(mkdtemp(dir));
    const bad_case cases[] = {
        {NULL, NULL, {"scene: cannot open", NULL, NULL}},
        {"rotor:\n  speed_rpm: [1, 2\n", NULL, {"scene.yaml:", "YAML syntax error", NULL}},
        {"rotor:\n  speed_rmp: 3000\n", NULL, {"scene.yaml:2:", "rotor.speed_rmp", "unknown key"}},
        {"vehicle:\n  im_mass_g: heavy\n",
         NULL,
         {"scene.yaml:2:", "vehicle.im_mass_g", "expected a number"}},
        {"vehicle:\n  im_mass_g: -3\n", NULL, {"scene.yaml:2:", "out of range", "[0, 1000] g"}},
        {"vehicle:\n  mass_g: -90\n", NULL, {"vehicle.mass_g", "out of range", NULL}},
        {"vehicle:\n  battery_mAh: 0\n",
         NULL,
         {"scene.yaml:2:", "vehicle.battery_mAh", "out of range"}},
        {"sim:\n  dt_s: 0\n", NULL, {"scene.yaml:2:", "sim.dt_s", "expected"}},
        {"sim:\n  dt_s: -0.001\n", NULL, {"sim.dt_s", "out of range", NULL}},
        {"rotor:\n  speed_table: [[0, 0], [0, 3000]]\n",
         NULL,
         {"rotor.speed_table", "does not rise", NULL}},
        {"obstacles:\n  - {type: sphere}\n",
         NULL,
         {"scene.yaml:2:", "unknown obstacle type", NULL}},
        {"rotor:\n  speed_rpm: 3000\n  speed_rpm: 4000\n",
         NULL,
         {"scene.yaml:3:", "given twice", NULL}},
        {"rotor:\n  speed_rpm: 3000\n",
         "rotor.speed_rpm=fast",
         {"--set rotor.speed_rpm", "expected a number", NULL}},
        {"rotor:\n  speed_rpm: 3000\n", "rotor.nope=1", {"--set rotor.nope", "unknown key", NULL}},
        {"rotor:\n  speed_rpm: 3000\n", "sim.dt_s", {"--set sim.dt_s", "expected KEY=VALUE", NULL}},
        {"rotor:\n  speed_rpm: 3000\n",
         "vehicle.battery_mAh=-5",
         {"--set vehicle.battery_mAh", "out of range", NULL}},
        /* a key that would do nothing is refused, in a file and with --set */
        {"rotor:\n  gyro: 1\n", NULL, {"scene.yaml:2:", "rotor.gyro", "expected 0"}},
        {"rotor:\n  speed_rpm: 3000\n", "rotor.gyro=1", {"--set rotor.gyro", "not modelled", NULL}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char scene[512], out[512], args[2048], line[2048];
        snprintf(scene, sizeof scene, "%s/scene.yaml", dir);
        snprintf(out, sizeof out, "%s/out%zu", dir, i);
        if (cases[i].yaml)
            write_file(scene, cases[i].yaml);
        else
            remove(scene);
        snprintf(args, sizeof args, "run %s --out %s%s%s", scene, out,
                 cases[i].set ? " --set " : "", cases[i].set ? cases[i].set : "");
        int st = run_cli(args, line, sizeof line);
        if (st != 2)
            fail_msg("case %zu: exit %d, expected 2 (%s)", i, st, line);
        for (int k = 0; k < 3 && cases[i].want[k]; k++)
            if (!strstr(line, cases[i].want[k]))
                fail_msg("case %zu: message '%s' lacks '%s'", i, line, cases[i].want[k]);
        assert_true(dir_is_empty(out)); /* no output files */
        rmdir(out);
    }
    remove(dir);
    rmdir(dir);
}

/* --set overrides reach the canonical text; the same overrides give the same text. */
static void test_set_and_canonical(void **state)
{
    (void)state;
    rc_scene *a = scene_from("rotor: {speed_rpm: 3000}\n");
    rc_scene *b = rc_scene_clone(a);
    set_or_fail(a, "rotor.speed_rpm=3500");
    set_or_fail(a, "vehicle.im_azimuth_deg=[[0, 0], [1, 90]]");
    char *ca = rc_scene_canonical(a), *cb = rc_scene_canonical(b);
    assert_non_null(strstr(ca, "rotor.speed_rpm = 3500\n"));
    assert_non_null(strstr(ca, "vehicle.im_azimuth_deg = [[0, 0], [1, 90]]\n"));
    assert_non_null(strstr(cb, "rotor.speed_rpm = 3000\n"));
    set_or_fail(b, "rotor.speed_rpm=3500");
    set_or_fail(b, "vehicle.im_azimuth_deg=[[0, 0], [1, 90]]");
    free(cb);
    cb = rc_scene_canonical(b);
    assert_string_equal(ca, cb);
    free(ca);
    free(cb);
    rc_scene_free(a);
    rc_scene_free(b);
}

/* Composite values given directly (system 1): unchanged keys reproduce them
 * exactly; changing the IM or battery recomputes them by parallel axes. */
static void test_composite_recomputed(void **state)
{
    (void)state;
    rc_error err;
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/system1.yaml", RC_TEST_SOURCE);
    rc_scene *s = rc_scene_load(path, &err);
    assert_non_null(s);
    sim *k = sim_new(s);
    const rc_mass *ms = &k->d.mass;
    assert_near(ms->m, 0.0904, 1e-12);
    assert_near(ms->cg_F[0], 0.00265, 1e-12);
    assert_near(ms->cg_F[2], 0.206, 1e-12);
    assert_near(ms->I[0], 3447e-7, 1e-15);
    assert_near(ms->I[4], 3714e-7, 1e-15);
    assert_near(ms->I[8], 854e-7, 1e-15);
    assert_near(ms->I[2], -32e-7, 1e-15);
    /* the inverse really inverts the full tensor */
    double e[3] = {1, 0, 0}, y[3], z[3];
    rc_mv(ms->Iinv, e, y);
    rc_mv(ms->I, y, z);
    assert_near(z[0], 1, 1e-12);
    assert_near(z[2], 0, 1e-12);
    sim_free(k);

    /* move the 6 g IM from 4 cm forward to 4 cm aft: CG SL -> 0.265 - 48/90.4 */
    set_or_fail(s, "vehicle.im_azimuth_deg=180");
    k = sim_new(s);
    assert_near(k->d.mass.m, 0.0904, 1e-12);
    assert_near(k->d.mass.cg_F[0], 0.00265 - 0.006 * 0.08 / 0.0904, 1e-12);
    /* Izz by parallel axes: take the IM out of the published composite, put it back aft */
    double M = 0.0904, mi = 0.006, mr = M - mi;
    double xr = (M * 0.00265 - mi * 0.04) / mr, c2 = k->d.mass.cg_F[0];
    double izz_rest = 854e-7 - mi * pow(0.04 - 0.00265, 2) - mr * pow(xr - 0.00265, 2);
    double izz_new = izz_rest + mi * pow(-0.04 - c2, 2) + mr * pow(xr - c2, 2);
    assert_near(k->d.mass.I[8], izz_new, 1e-15);
    sim_free(k);

    /* a lighter battery: mass drops by 19.8 - 13.7 g */
    set_or_fail(s, "vehicle.im_azimuth_deg=0");
    set_or_fail(s, "vehicle.battery_mAh=250");
    k = sim_new(s);
    assert_near(k->d.mass.m, 0.0904 - 0.0061, 1e-12);
    sim_free(k);
    /* no IM at all */
    set_or_fail(s, "vehicle.battery_mAh=300");
    set_or_fail(s, "vehicle.im_mass_g=0");
    k = sim_new(s);
    assert_near(k->d.mass.m, 0.0844, 1e-12);
    assert_near(k->d.mass.cg_F[0], (0.0904 * 0.00265 - 0.006 * 0.04) / 0.0844, 1e-12);
    sim_free(k);
    rc_scene_free(s);
}

/* Strings in summary.json are JSON strings (RFC 8259): quote, backslash and
 * control characters escaped, UTF-8 kept, a byte that is not UTF-8 replaced. */
static void test_json_quote(void **state)
{
    (void)state;
    static const struct {
        const char *in, *out;
    } cases[] = {
        {"system1", "\"system1\""},
        {"sys\"tem \\ 1", "\"sys\\\"tem \\\\ 1\""},
        {"a\tb\nc\rd\be\ff", "\"a\\tb\\nc\\rd\\be\\ff\""},
        {"\x01\x1f\x0b", "\"\\u0001\\u001f\\u000b\""},
        {"caf\xc3\xa9 \xce\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x81",
         "\"caf\xc3\xa9 \xce\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x81\""},
        {"bad\xff\xc0\xaf", "\"bad\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\""}, /* invalid, overlong */
        {"\xed\xa0\x80", "\"\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\""},       /* a surrogate */
        {"", "\"\""},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *q = rc_json_quote(cases[i].in);
        assert_non_null(q);
        if (strcmp(q, cases[i].out))
            fail_msg("case %zu: got %s, expected %s", i, q, cases[i].out);
        free(q);
    }
    /* the whole summary of such a scene: the name escaped once, where it belongs */
    rc_scene *s =
        scene_from("name: \"sys\\\"tem \\\\ 1\\t\\u0001 caf\xc3\xa9\"\nsim:\n  t_end_s: 0.05\n");
    assert_string_equal(rc_scene_name(s), "sys\"tem \\ 1\t\x01 caf\xc3\xa9");
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    sum.sim_time_s = INFINITY;
    char *j = rc_summary_json(s, &sum);
    assert_non_null(j);
    assert_non_null(strstr(j, "\"scene\": \"sys\\\"tem \\\\ 1\\t\\u0001 caf\xc3\xa9\","));
    assert_non_null(strstr(j, "\"name\": \"sys\\\"tem \\\\ 1\\t\\u0001 caf\xc3\xa9\""));
    assert_non_null(strstr(j, "\"sim_time_s\": null,"));
    assert_null(strstr(j, "inf"));
    free(j);
    rc_scene_free(s);
}

/* Every number summary.json writes as null is named in the run's log, with
 * its value and, where known, why (issue 17 item 2); finite ones are not. */
static void test_summary_nulls_logged(void **state)
{
    (void)state;
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    char *none = rc_summary_nulls(&sum);
    assert_non_null(none);
    assert_string_equal(none, "");
    free(none);
    sum.n_hops = 2;
    sum.hop[0].max_altitude_m = NAN;
    sum.hop[1].range_m = -INFINITY;
    sum.sim_time_s = 1.5;
    sum.min_obstacle_clearance_m = INFINITY;
    char *t = rc_summary_nulls(&sum);
    assert_non_null(t);
    assert_string_equal(t, "summary.json: max_altitude_m (top level and hops[0]) is not finite "
                           "(nan); written as null\n"
                           "summary.json: range_m (hops[1]) is not finite (-inf); written as null\n"
                           "summary.json: min_obstacle_clearance_m is not finite (inf: no "
                           "obstacle); written as null\n");
    free(t);
}

/* The default hull comes from rc_run_options.assets_dir or the build's
 * assets folder, never from the environment (a library reads none). */
static void test_assets_dir_option(void **state)
{
    (void)state;
    rc_error err;
    rc_scene *s = rc_scene_load(RC_TEST_SOURCE "/scenes/system1.yaml", &err);
    assert_non_null(s);
    setenv("ROTOCHUTE_ASSETS", "/nonexistent/rc-env-assets", 1);
    assert_int_equal(rc_run_validate(s, NULL, &err), RC_OK);
    assert_int_equal(rc_scene_validate(s, &err), RC_OK);
    rc_run_options opt = {.assets_dir = RC_TEST_ASSETS};
    assert_int_equal(rc_run_validate(s, &opt, &err), RC_OK);
    opt.assets_dir = "/nonexistent/rc-opt-assets";
    assert_int_equal(rc_run_validate(s, &opt, &err), RC_ERR_INPUT);
    assert_non_null(strstr(err.msg, "/nonexistent/rc-opt-assets/hull_contact.csv"));
    rc_summary sum;
    assert_int_equal(rc_run(s, &opt, &sum, &err), RC_ERR_INPUT);
    assert_non_null(strstr(err.msg, "/nonexistent/rc-opt-assets/hull_contact.csv"));
    unsetenv("ROTOCHUTE_ASSETS");
    rc_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_json_quote),
        cmocka_unit_test(test_summary_nulls_logged),
        cmocka_unit_test(test_set_and_canonical),
        cmocka_unit_test(test_composite_recomputed),
        cmocka_unit_test(test_assets_dir_option),
    };
    return cmocka_run_group_tests_name("scene", tests, NULL, NULL);
}
