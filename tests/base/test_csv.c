/* test_csv - the one CSV reader (base/rc_csv.h): RFC 4180 fields, lines
 * counted through quoted newlines, blank and comment lines, columns by name,
 * numbers exact, and a "FILE:LINE: what" message for each malformed input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rc_csv.h"

static void quoted_fields(void **state)
{
    (void)state;
    const char *text = "\xEF\xBB\xBF"
                       "case,status,error,x\r\n"
                       "0,ok,,1.5\r\n"
                       "1,error,\"diverged, at t=\"\"3\"\"\nsecond line\",2\r\n"
                       "\n"
                       "2,ok,\"\",nan\n"
                       "3,ok,last,\n";
    rc_csv t;
    char e[256];
    assert_int_equal(rc_csv_parse(&t, text, strlen(text), "mem.csv", 0, e, sizeof e), 0);
    assert_int_equal(t.ncols, 4);
    assert_int_equal(t.nrows, 4);
    assert_string_equal(t.header[0], "case"); /* the byte-order mark is not part of it */
    int ce = rc_csv_col(&t, "error"), cx = rc_csv_col(&t, "x");
    assert_int_equal(ce, 2);
    assert_string_equal(rc_csv_str(&t, 1, ce), "diverged, at t=\"3\"\nsecond line");
    assert_true(rc_csv_num(&t, 0, cx) == 1.5);
    assert_true(isnan(rc_csv_num(&t, 2, cx)));
    assert_string_equal(rc_csv_str(&t, 3, cx), ""); /* a trailing comma: one empty field */
    assert_true(rc_csv_row_ok(&t, 0));
    assert_false(rc_csv_row_ok(&t, 1));
    assert_int_equal(t.line[2], 6); /* after a two-line quoted field and a blank line */
    const char *need[] = {"x"};
    assert_int_equal(rc_csv_require_numeric(&t, need, 1, e, sizeof e), RC_CSV_BAD); /* "" */
    double u[8];
    assert_int_equal(rc_csv_unique(&t, rc_csv_col(&t, "case"), u, 8), 3); /* ok rows only */
    assert_true(u[0] == 0 && u[1] == 2 && u[2] == 3);
    assert_int_equal(rc_csv_col(&t, "nope"), -1);
    assert_true(isnan(rc_csv_num(&t, 0, -1)));
    assert_string_equal(rc_csv_str(&t, 99, 0), "");
    rc_csv_free(&t);
}

static void expect_error(const char *text, unsigned flags, int code, const char *needle)
{
    rc_csv t;
    char e[256] = "";
    assert_int_equal(rc_csv_parse(&t, text, strlen(text), "bad.csv", flags, e, sizeof e), code);
    assert_null(t.header);
    if (!strstr(e, needle))
        fail_msg("message '%s' lacks '%s'", e, needle);
}

static void malformed(void **state)
{
    (void)state;
    expect_error("", 0, RC_CSV_BAD, "bad.csv: empty file; expected a header line");
    expect_error("\n\r\n", 0, RC_CSV_BAD, "bad.csv: empty file");
    expect_error("a,b\n1,2\n3\n", 0, RC_CSV_BAD,
                 "bad.csv:3: expected 2 fields as in the header, found 1");
    expect_error("a,b\n1,\"2\n", 0, RC_CSV_BAD, "bad.csv:2: unterminated quoted field");
    expect_error("a,b\n1,2\"x\n", 0, RC_CSV_BAD, "bad.csv:2: stray quote");
    expect_error("a,b\n\"1\"x,2\n", 0, RC_CSV_BAD,
                 "bad.csv:2: unexpected character 'x' after a closing quote");
    expect_error("a,,b\n", 0, RC_CSV_BAD, "bad.csv:1: column 2 has an empty name");
    /* without RC_CSV_COMMENTS a '#' line is a row like any other */
    expect_error("a,b\n# note\n", 0, RC_CSV_BAD,
                 "bad.csv:2: expected 2 fields as in the header, found 1");
}

static void comments_and_header_line(void **state)
{
    (void)state;
    const char *text = "# made by a tool\n#, with a comma\nsl_m,bl_m\n1,2\n# inside\n3,4\n";
    rc_csv t;
    char e[256];
    assert_int_equal(rc_csv_parse(&t, text, strlen(text), "c.csv", RC_CSV_COMMENTS, e, sizeof e),
                     0);
    assert_int_equal(t.header_line, 3);
    assert_int_equal(t.nrows, 2);
    assert_int_equal(t.line[0], 4);
    assert_int_equal(t.line[1], 6);
    assert_true(rc_csv_num(&t, 1, rc_csv_col(&t, "bl_m")) == 4);
    const char *need[] = {"sl_m", "wl_m"};
    assert_int_equal(rc_csv_require(&t, need, 2, e, sizeof e), RC_CSV_BAD);
    assert_string_equal(e, "c.csv:3: missing column 'wl_m' (header has: sl_m, bl_m)");
    rc_csv_free(&t);
}

static void non_numeric(void **state)
{
    (void)state;
    const char *text = "case,status,range_m\n0,ok,abc\n1,error,\n2,ok,-nan\n";
    rc_csv t;
    char e[256];
    assert_int_equal(rc_csv_parse(&t, text, strlen(text), "r.csv", 0, e, sizeof e), 0);
    const char *need[] = {"range_m"};
    assert_int_equal(rc_csv_require_numeric(&t, need, 1, e, sizeof e), RC_CSV_BAD);
    assert_non_null(strstr(e, "r.csv:2: column 'range_m': 'abc' is not a number"));
    rc_csv_free(&t);
    /* the error row is skipped (status), -nan is a number */
    text = "case,status,range_m\n1,error,\n2,ok,-nan\n";
    assert_int_equal(rc_csv_parse(&t, text, strlen(text), "r.csv", 0, e, sizeof e), 0);
    assert_int_equal(rc_csv_require_numeric(&t, need, 1, e, sizeof e), 0);
    rc_csv_free(&t);
}

/* %.17g written, strtod read: every double comes back bit for bit */
static void numbers_round_trip(void **state)
{
    (void)state;
    char path[] = "/tmp/rc-test-csv-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *fp = fdopen(fd, "w+");
    assert_non_null(fp);
    double v[6] = {0.1, 1.0 / 3.0, -2.2250738585072014e-308, 4.9e-324, 1.7976931348623157e308,
                   -0.0};
    fprintf(fp, "v\n");
    for (int i = 0; i < 6; i++)
        fprintf(fp, " %.17g\t\n", v[i]);
    fflush(fp);
    rewind(fp);
    rc_csv t;
    char e[256];
    assert_int_equal(rc_csv_read(&t, fp, "stream", 0, e, sizeof e), 0);
    fclose(fp);
    assert_int_equal(t.nrows, 6);
    for (int i = 0; i < 6; i++)
        assert_memory_equal(&t.num[i], &v[i], sizeof v[i]);
    rc_csv_free(&t);
    assert_int_equal(rc_csv_load(&t, path, 0, e, sizeof e), 0);
    assert_string_equal(t.path, path);
    rc_csv_free(&t);
    remove(path);
    assert_int_equal(rc_csv_load(&t, path, 0, e, sizeof e), RC_CSV_NOREAD);
    assert_non_null(strstr(e, ": cannot open: "));
    assert_int_equal(rc_csv_load(&t, "/", 0, e, sizeof e), RC_CSV_NOREAD); /* a folder */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(quoted_fields),
        cmocka_unit_test(malformed),
        cmocka_unit_test(comments_and_header_line),
        cmocka_unit_test(non_numeric),
        cmocka_unit_test(numbers_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
