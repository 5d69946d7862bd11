/* test_table.c - the comparison code of the validation table. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "calib.h"

static void compare(void **st)
{
    (void)st;
    double e;
    int pass;
    rc_calib_compare(3.2, 3.4, 0.10, 1, &e, &pass); /* +6.25 % of 10 % */
    assert_true(pass);
    assert_true(fabs(e - 0.0625) < 1e-12);
    rc_calib_compare(3.2, 3.6, 0.10, 1, &e, &pass); /* +12.5 % */
    assert_false(pass);
    rc_calib_compare(-0.8, -1.2, 0.3, 0, &e, &pass); /* 0.4 deg off of 0.3 */
    assert_false(pass);
    assert_true(fabs(e + 0.4) < 1e-12);
    rc_calib_compare(-0.8, -0.6, 0.3, 0, &e, &pass);
    assert_true(pass);
    rc_calib_compare(-1.66, -1.5, 0.25, 1, &e, &pass); /* relative to |published| */
    assert_true(e > 0 && pass);
    rc_calib_compare(228, 228 * 1.15, 0.15, 1, &e, &pass); /* on the edge */
    assert_true(pass);
    rc_calib_compare(228, NAN, 0.15, 1, &e, &pass); /* missing value never passes */
    assert_false(pass);
    rc_calib_compare(228, INFINITY, 0.15, 1, &e, &pass);
    assert_false(pass);
}

static void table_counts(void **st)
{
    (void)st;
    rc_calib_table t = {0};
    rc_calib_table_add(&t, "c", "in", "m", 1.0, 1.05, 0.1, 1, 0, "");
    rc_calib_table_add(&t, "c", "out", "m", 1.0, 1.5, 0.1, 1, 0, "");
    rc_calib_table_add(&t, "c", "info out", "W", 111, 50, 0.15, 1, 1, "tension");
    assert_int_equal(t.n, 3);
    assert_int_equal(t.n_fail, 1);
    assert_int_equal(t.n_info_fail, 1);
    assert_int_equal(t.rows[0].pass, 1);
    assert_int_equal(t.rows[1].pass, 0);
    char path[1024];
    snprintf(path, sizeof path, "%s/table.csv", RC_WORK_DIR);
    rc_error err = {0};
    assert_int_equal(rc_calib_table_write_csv(&t, path, &err), 0);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[1024];
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "case,quantity,unit,published,simulated,error,tolerance,pass,note\n");
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "c,in,m,1,1.05,"));
    assert_non_null(strstr(line, ",1,relative"));
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, ",0,relative"));
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, ",0,relative; informational (tension)"));
    fclose(f);
    rc_calib_table_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(compare), cmocka_unit_test(table_counts)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
