/* test_sb - rc_sb grows through appends of every size, keeps the text
 * NUL-terminated and byte-exact (also when reading a stream), and reports out of memory (a realloc made
 * to fail through -Wl,--wrap=realloc) as a failed builder whose take is
 * NULL, with nothing leaked. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "rc_sb.h"

void *__real_realloc(void *p, size_t n);
void *__wrap_realloc(void *p, size_t n);
static int fail_after = -1; /* reallocs to allow before one fails; -1: never */

void *__wrap_realloc(void *p, size_t n)
{
    if (fail_after == 0)
        return NULL;
    if (fail_after > 0)
        fail_after--;
    return __real_realloc(p, n);
}

static void empty_take_is_empty_string(void **state)
{
    (void)state;
    rc_sb b = {0};
    char *s = rc_sb_take(&b);
    assert_non_null(s);
    assert_string_equal(s, "");
    assert_null(b.s);
    free(s);
}

static void appends_match_a_reference(void **state)
{
    (void)state;
    rc_sb b = {0};
    char ref[20000];
    size_t n = 0;
    for (int i = 0; i < 300; i++) {
        int k = snprintf(ref + n, sizeof ref - n, "%d:%.17g,", i, i / 7.0);
        n += (size_t)k;
        assert_int_equal(rc_sb_printf(&b, "%d:%.17g,", i, i / 7.0), 0);
        assert_int_equal(b.n, n);
        assert_memory_equal(b.s, ref, n + 1);
    }
    /* one printf longer than the builder's stack buffer and its capacity */
    char big[5000];
    memset(big, 'x', sizeof big - 1);
    big[sizeof big - 1] = 0;
    assert_int_equal(rc_sb_printf(&b, "[%s]", big), 0);
    assert_int_equal(b.n, n + sizeof big + 1);
    assert_int_equal(b.s[n], '[');
    assert_int_equal(b.s[b.n - 1], ']');
    assert_int_equal(b.s[b.n], '\0');
    assert_int_equal(rc_sb_putc(&b, 'z'), 0);
    assert_int_equal(rc_sb_append(&b, "ab\0c", 4), 0);
    assert_int_equal(rc_sb_puts(&b, "end"), 0);
    assert_memory_equal(b.s + n + sizeof big + 1, "zab\0cend", 9);
    size_t len = b.n;
    char *s = rc_sb_take(&b);
    assert_non_null(s);
    assert_int_equal(s[len], '\0');
    assert_int_equal(b.n, 0);
    free(s);
}

static void out_of_memory_is_sticky(void **state)
{
    (void)state;
    for (int allow = 0; allow < 4; allow++) {
        rc_sb b = {0};
        fail_after = allow;
        int failed_at = -1;
        for (int i = 0; i < 2000 && failed_at < 0; i++)
            if (rc_sb_printf(&b, "%d,", i) < 0)
                failed_at = i;
        assert_true(failed_at >= 0);
        assert_true(b.failed);
        fail_after = -1;
        /* memory is back, but the builder stays failed: the text has a hole */
        assert_int_equal(rc_sb_puts(&b, "more"), -1);
        assert_null(rc_sb_take(&b));
        assert_null(b.s);
    }
}

/* a stream longer than one read chunk, NUL bytes and all */
static void reads_a_whole_stream(void **state)
{
    (void)state;
    FILE *fp = tmpfile();
    assert_non_null(fp);
    for (int i = 0; i < 200000; i++)
        fputc(i % 251, fp);
    rewind(fp);
    rc_sb b = {0};
    assert_int_equal(rc_sb_puts(&b, "head:"), 0);
    assert_int_equal(rc_sb_read(&b, fp), 0);
    fclose(fp);
    assert_int_equal(b.n, 5 + 200000);
    for (int i = 0; i < 200000; i++)
        if ((unsigned char)b.s[5 + i] != i % 251)
            fail_msg("byte %d differs", i);
    assert_int_equal(b.s[b.n], '\0');
    rc_sb_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(empty_take_is_empty_string),
        cmocka_unit_test(appends_match_a_reference),
        cmocka_unit_test(out_of_memory_is_sticky),
        cmocka_unit_test(reads_a_whole_stream),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
