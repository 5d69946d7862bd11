/* rc_rows.h - fixed-size records formatted and written in order on a thread
 * of their own, so that the thread producing them (a simulation writing
 * history.csv) pays for a copy, not for the formatting.
 *
 * The producer fills the slot rc_rows_next gives and hands it over with
 * rc_rows_push; records go to the formatting thread in chunks of 128, and
 * FMT(fp, record, ctx) runs for each, in the order pushed, on that one
 * thread, so the bytes are those of FMT called in place (which rc_rows
 * does itself when the thread cannot be started). Only the formatting
 * thread touches FP between rc_rows_open and rc_rows_close; write errors
 * are FP's (ferror, or the rc_out under it), reported by its owner. */
#ifndef RC_ROWS_H
#define RC_ROWS_H

#include <stddef.h>
#include <stdio.h>

typedef struct rc_rows rc_rows;
typedef void (*rc_rows_fmt)(FILE *fp, const void *record, void *ctx);

/* NULL when out of memory (the caller formats in place instead). */
rc_rows *rc_rows_open(FILE *fp, size_t record_bytes, rc_rows_fmt fmt, void *ctx);
/* The slot of the next record: the caller's until rc_rows_push. */
void *rc_rows_next(rc_rows *r);
void rc_rows_push(rc_rows *r);
/* Every record pushed formatted (FP not flushed), the thread stopped, R
 * freed. NULL is fine. */
void rc_rows_close(rc_rows *r);

#endif
