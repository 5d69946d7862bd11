/* test_rows - rc_rows formats every record pushed exactly once, in the
 * order pushed, on its thread: the bytes equal FMT called in place, for
 * counts around the chunk size and for more records than the chunks in
 * flight hold (the producer then waits for the thread), with a slow
 * formatter too. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cmocka.h>

#include "rc_rows.h"

typedef struct {
    long i;
    double x;
    char tag[5];
} rec;

static int slow; /* the formatter sleeps now and then: the producer overtakes it */

static void fmt(FILE *fp, const void *p, void *ctx)
{
    const rec *r = p;
    long *calls = ctx;
    ++*calls;
    if (slow && r->i % 97 == 0) {
        struct timespec ts = {0, 200000};
        nanosleep(&ts, NULL);
    }
    fprintf(fp, "%ld,%.17g,%s\n", r->i, r->x, r->tag);
}

static void fill(rec *r, long i)
{
    memset(r, 0, sizeof *r);
    r->i = i;
    r->x = (double)i * 0.1 - 3.0;
    snprintf(r->tag, sizeof r->tag, "t%ld", i % 1000);
}

/* the text of n records through rc_rows (threaded), and in place */
static void compare(long n)
{
    char *a = NULL, *b = NULL;
    size_t na = 0, nb = 0;
    long calls = 0, calls_b = 0;
    FILE *fa = open_memstream(&a, &na);
    rc_rows *rows = rc_rows_open(fa, sizeof(rec), fmt, &calls);
    assert_non_null(rows);
    for (long i = 0; i < n; i++) {
        fill(rc_rows_next(rows), i);
        rc_rows_push(rows);
    }
    rc_rows_close(rows);
    fclose(fa);
    FILE *fb = open_memstream(&b, &nb);
    for (long i = 0; i < n; i++) {
        rec r;
        fill(&r, i);
        fmt(fb, &r, &calls_b);
    }
    fclose(fb);
    assert_int_equal(calls, n);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, na);
    free(a);
    free(b);
}

static void same_bytes_as_in_place(void **state)
{
    (void)state;
    static const long counts[] = {0, 1, 127, 128, 129, 1023, 1024, 1025, 20000};
    for (size_t k = 0; k < sizeof counts / sizeof *counts; k++)
        compare(counts[k]);
}

static void producer_outruns_formatter(void **state)
{
    (void)state;
    slow = 1;
    compare(5000);
    slow = 0;
}

static void close_null(void **state)
{
    (void)state;
    rc_rows_close(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_bytes_as_in_place),
        cmocka_unit_test(producer_outruns_formatter),
        cmocka_unit_test(close_null),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
