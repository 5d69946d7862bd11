/* test_reports_json.c - the JSON reader (the CSV reader is base/rc_csv: tests/base/test_csv.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "rp_json.h"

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
        cmocka_unit_test(test_json),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
