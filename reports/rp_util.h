/* rp_util.h - small shared pieces of the reports layer: error buffer. */
#ifndef RP_UTIL_H
#define RP_UTIL_H

#include <stddef.h>

/* One-line message, "file:line: what is wrong", filled by any failing rp_ call. */
typedef struct rp_error {
    char msg[1024];
    int runtime; /* set (never cleared) by an I/O failure: exit 1, not 2 */
} rp_error;

#if defined(__GNUC__)
#define RP_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define RP_PRINTF(a, b)
#endif

void rp_error_set(rp_error *err, const char *fmt, ...) RP_PRINTF(2, 3);
/* Read a whole file; NULL and *err filled when it cannot be read. */
char *rp_read_file(const char *path, size_t *len, rp_error *err);
int rp_file_exists(const char *path);
/* cairo's write function onto the FILE of an rc_out (rc_base.h): a failed
 * write is kept by the stream and reported, with its errno, by rc_out_commit. */
#include <cairo.h>
cairo_status_t rp_out_write(void *fp, const unsigned char *data, unsigned int len);
/* SURF as the PNG file PATH, through a temporary renamed into place: 0, or -1
 * with err ("PATH: what failed: errno text"). */
int rp_write_png(cairo_surface_t *surf, const char *path, char *err, size_t errlen);

#endif
