/* rc_sb.c - the one growing string (see rc_sb.h). */
#include "rc_sb.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Room for NEED more bytes and the NUL; -1 (failed) when there is none. */
static int reserve(rc_sb *b, size_t need)
{
    if (b->failed)
        return -1;
    if (need < b->cap - b->n && b->s)
        return 0;
    if (need > ((size_t)-1) / 2 - b->n - 64) {
        b->failed = 1;
        return -1;
    }
    size_t cap = b->cap ? b->cap : 64;
    while (cap - b->n <= need)
        cap *= 2;
    char *s = realloc(b->s, cap);
    if (!s) {
        b->failed = 1;
        return -1;
    }
    b->s = s;
    b->cap = cap;
    return 0;
}

int rc_sb_append(rc_sb *b, const char *s, size_t n)
{
    if (reserve(b, n) < 0)
        return -1;
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = '\0';
    return 0;
}

int rc_sb_puts(rc_sb *b, const char *s)
{
    return rc_sb_append(b, s, strlen(s));
}

int rc_sb_putc(rc_sb *b, char c)
{
    return rc_sb_append(b, &c, 1);
}

/* Straight into the free space; a second vsnprintf only when it did not fit. */
int rc_sb_printf(rc_sb *b, const char *fmt, ...)
{
    if (reserve(b, 0) < 0)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
    va_end(ap);
    if (k < 0) {
        b->s[b->n] = '\0';
        b->failed = 1;
        return -1;
    }
    if ((size_t)k >= b->cap - b->n) {
        b->s[b->n] = '\0';
        if (reserve(b, (size_t)k) < 0)
            return -1;
        va_start(ap, fmt);
        vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
        va_end(ap);
    }
    b->n += (size_t)k;
    return 0;
}

int rc_sb_read(rc_sb *b, FILE *fp)
{
    char chunk[65536];
    size_t k;
    while ((k = fread(chunk, 1, sizeof chunk, fp)) > 0)
        if (rc_sb_append(b, chunk, k) < 0)
            return -1;
    return ferror(fp) ? -1 : 0;
}

char *rc_sb_take(rc_sb *b)
{
    if (b->failed || (!b->s && reserve(b, 0) < 0)) {
        rc_sb_free(b);
        return NULL;
    }
    if (!b->n)
        b->s[0] = '\0';
    char *s = b->s;
    memset(b, 0, sizeof *b);
    return s;
}

void rc_sb_free(rc_sb *b)
{
    free(b->s);
    memset(b, 0, sizeof *b);
}
