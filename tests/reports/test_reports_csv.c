/* test_reports_csv.c - the CSV and JSON readers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "rp_csv.h"
#include "rp_json.h"

static void test_quoted_fields(void **state)
{
    (void)state;
    const char *text = "case,status,error,x\r\n"
                       "0,ok,,1.5\r\n"
                       "1,error,\"diverged, at t=\"\"3\"\"\nsecond line\",2\r\n"
                       "\n"
                       "2,ok,\"\",nan\n";
    rp_table t;
    rp_error e;
    assert_int_equal(rp_table_parse(&t, text, strlen(text), "mem.csv", &e), 0);
    assert_int_equal(t.ncols, 4);
    assert_int_equal(t.nrows, 3);
    int ce = rp_table_col(&t, "error"), cx = rp_table_col(&t, "x");
    assert_int_equal(ce, 2);
    assert_string_equal(rp_table_str(&t, 1, ce), "diverged, at t=\"3\"\nsecond line");
    assert_true(rp_table_num(&t, 0, cx) == 1.5);
    assert_true(isnan(rp_table_num(&t, 2, cx)));
    assert_true(rp_table_row_ok(&t, 0));
    assert_false(rp_table_row_ok(&t, 1));
    assert_int_equal(t.line[2], 6); /* after a two-line quoted field and a blank line */
    const char *need[] = {"x"};
    assert_int_equal(rp_table_require_numeric(&t, need, 1, &e), 0);
    double u[8];
    assert_int_equal(rp_table_unique(&t, rp_table_col(&t, "case"), u, 8), 2); /* ok rows only */
    assert_int_equal(rp_table_col(&t, "nope"), -1);
    rp_table_free(&t);
}

static void expect_error(const char *text, const char *needle)
{
    rp_table t;
    rp_error e;
    e.msg[0] = '\0';
    assert_int_equal(rp_table_parse(&t, text, strlen(text), "bad.csv", &e), -1);
    if (!strstr(e.msg, needle))
        fail_msg("message '%s' lacks '%s'", e.msg, needle);
}

static void test_malformed(void **state)
{
    (void)state;
    expect_error("", "bad.csv: empty file");
    expect_error("a,b\n1,2\n3\n", "bad.csv:3: expected 2 fields");
    expect_error("a,b\n1,\"2\n", "bad.csv:2: unterminated quoted field");
    expect_error("a,b\n1,2\"x\n", "bad.csv:2: stray quote");
    expect_error("a,,b\n", "bad.csv:1: column 2 has an empty name");
}

static void test_missing_and_non_numeric(void **state)
{
    (void)state;
    const char *text = "case,status,range_m\n0,ok,abc\n1,error,\n";
    rp_table t;
    rp_error e;
    assert_int_equal(rp_table_parse(&t, text, strlen(text), "r.csv", &e), 0);
    const char *need[] = {"range_m"};
    assert_int_equal(rp_table_require_numeric(&t, need, 1, &e), -1);
    assert_non_null(strstr(e.msg, "r.csv:2: column 'range_m': 'abc' is not a number"));
    const char *need2[] = {"max_altitude_m"};
    assert_int_equal(rp_table_require(&t, need2, 1, &e), -1);
    assert_non_null(strstr(e.msg, "missing column 'max_altitude_m'"));
    rp_table_free(&t);
    assert_int_equal(rp_table_load(&t, "/nonexistent/results.csv", &e), -1);
    assert_non_null(strstr(e.msg, "/nonexistent/results.csv: cannot open"));
}

static void test_json(void **state)
{
    (void)state;
    rp_error e;
    rp_json *j = rp_json_parse("{\"scene\": \"system1\", \"max_altitude_m\": 3.2e0, \"hops\": "
                               "[{\"range_m\": 0.9}, {}], \"parameters\": {\"rotor.speed_rpm\": "
                               "4000, \"name\": \"a\\\"b\\u00e9\", \"x\": null, \"ok\": true},"
                               " \"clear\": Infinity}",
                               "s.json", &e);
    assert_non_null(j);
    assert_string_equal(rp_json_str(j, "scene", ""), "system1");
    assert_true(rp_json_num(j, "max_altitude_m", 0) == 3.2);
    const rp_json *h = rp_json_get(j, "hops");
    assert_int_equal(h->type, RP_JARR);
    assert_int_equal(h->n, 2);
    const rp_json *p = rp_json_get(j, "parameters");
    assert_string_equal(rp_json_str(p, "name", ""), "a\"b\xc3\xa9");
    assert_true(rp_json_num(p, "ok", 0) == 1);
    assert_true(isinf(rp_json_num(j, "clear", 0)));
    char buf[64];
    rp_json_format(rp_json_get(p, "rotor.speed_rpm"), buf, sizeof buf);
    assert_string_equal(buf, "4000");
    rp_json_free(j);
    assert_null(rp_json_parse("{\"a\": 1,\n \"b\" 2}", "bad.json", &e));
    assert_non_null(strstr(e.msg, "bad.json:2: malformed JSON"));
    assert_null(rp_json_parse("[1, 2", "t.json", &e));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quoted_fields),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_missing_and_non_numeric),
        cmocka_unit_test(test_json),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
