/* rc_sb.h - the one growing string (library rc_base: the C library only).
 *
 * A builder starts zeroed (rc_sb b = {0}) and grows as text is appended; the
 * text is always NUL-terminated once anything was appended. Out of memory
 * never aborts: the first failed growth marks the builder failed, every later
 * append does nothing, and rc_sb_take returns NULL, so the caller checks once,
 * at the end, and reports the error through its own error struct. */
#ifndef RC_SB_H
#define RC_SB_H

#include <stddef.h>
#include <stdio.h>

typedef struct rc_sb {
    char *s;    /* the text (NULL before the first append) */
    size_t n;   /* its length, the NUL not counted */
    size_t cap; /* bytes allocated */
    int failed; /* set by the first failed allocation, never cleared */
} rc_sb;

#if defined(__GNUC__)
#define RC_SB_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define RC_SB_PRINTF(a, b)
#endif

/* Each returns 0, or -1 when the builder is (now) failed. */
int rc_sb_append(rc_sb *b, const char *s, size_t n); /* N bytes of S (may hold NULs) */
int rc_sb_puts(rc_sb *b, const char *s);
int rc_sb_putc(rc_sb *b, char c);
int rc_sb_printf(rc_sb *b, const char *fmt, ...) RC_SB_PRINTF(2, 3);

/* Appends the rest of the stream FP (read in chunks, any bytes). 0 at its
 * end; -1 on a read error (errno says which; ferror(FP) is set) or when the
 * builder is (now) failed. */
int rc_sb_read(rc_sb *b, FILE *fp);

/* The text, now the caller's to free ("" when nothing was appended); the
 * builder is reset. NULL when the builder failed (its memory is freed). */
char *rc_sb_take(rc_sb *b);
/* Frees the text and resets the builder. */
void rc_sb_free(rc_sb *b);

#endif
