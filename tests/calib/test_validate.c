/* test_validate.c - the validation on the committed parameters: every
 * quantity that is not informational is within its tolerance, the table holds
 * every B1-B4 quantity, and the must-pass ones of issue 3 are there. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "calib.h"

static const rc_vrow *find(const rc_calib_table *t, const char *c, const char *q)
{
    for (int i = 0; i < t->n; i++)
        if (!strcmp(t->rows[i].case_name, c) && !strcmp(t->rows[i].quantity, q))
            return &t->rows[i];
    return NULL;
}

static void validate(void **st)
{
    (void)st;
    rc_calib_table t = {0};
    rc_error err = {0};
    char scenes[1024], out[1024];
    snprintf(scenes, sizeof scenes, "%s/scenes", RC_SOURCE_DIR);
    snprintf(out, sizeof out, "%s/validate", RC_WORK_DIR);
    int rc = rc_calib_validate(scenes, NULL, out, &t, &err);
    if (rc)
        fprintf(stderr, "%s\n", err.msg);
    assert_int_equal(rc, 0);
    rc_calib_table_print(&t, stderr);
    /* the must-pass quantities (issue 3 tolerances) */
    static const char *must[][2] = {
        {"system1", "launch pitch"},
        {"system1", "max altitude"},
        {"system1", "range"},
        {"system1", "peak thrust"},
        {"system1", "hops per battery"},
        {"system1", "total range"},
        {"system2", "launch pitch"},
        {"system2", "max altitude"},
        {"system2", "range"},
        {"system2", "peak thrust"},
        {"system2", "hops per battery"},
        {"system2", "total range"},
        {"jgcd2009", "max altitude (measured)"},
        {"jgcd2009", "peak thrust"},
        {"jgcd2009", "climb-rate plateau while powered"},
        {"jgcd2009", "distance (paper's sim)"},
        {"jgcd2009", "distance (measured)"},
        /* B3's body u is its value while powered (down to power-off), not the
         * flight's minimum at the unpowered touchdown */
        {"jgcd2009", "min body u while powered (sim)"},
        {"jgcd2009", "time of max altitude after power-on (measured)"},
        {"system1", "max climb rate while powered"},
        {"system2", "max climb rate while powered"},
        /* B4's hop counts are the current law's data (B3's 289 hops are hop 1's) */
        {"hop_sequence", "hop 1 hops per battery"},
        {"hop_sequence", "hop 2 hops per battery"},
        {"hop_sequence", "hop 3 hops per battery"},
        {"hop_sequence", "hop 4 hops per battery"},
        {"hop_sequence", "hop 1 max altitude"},
        {"hop_sequence", "hop 4 max altitude"},
        {"hop_sequence", "altitude rises hop to hop"},
    };
    for (size_t i = 0; i < sizeof must / sizeof must[0]; i++) {
        const rc_vrow *r = find(&t, must[i][0], must[i][1]);
        if (!r)
            fprintf(stderr, "missing: %s %s\n", must[i][0], must[i][1]);
        assert_non_null(r);
        assert_false(r->informational);
        if (!r->pass)
            fprintf(stderr, "outside tolerance: %s %s\n", must[i][0], must[i][1]);
        assert_true(r->pass);
    }
    /* tension rows are shown, never dropped */
    assert_non_null(find(&t, "system1", "peak power"));
    assert_non_null(find(&t, "jgcd2009", "max pitch in flight (measured)"));
    assert_non_null(find(&t, "hop_sequence", "hop 1 total range"));
    /* the 289 hops and 237 m moved to B4 hop 1: no such rows for the 2009 hop */
    assert_null(find(&t, "jgcd2009", "hops per battery"));
    assert_null(find(&t, "jgcd2009", "total range"));
    assert_int_equal(t.n_fail, 0);
    rc_calib_table_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(validate)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
