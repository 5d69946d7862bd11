/* rp_util.h - small shared pieces of the reports layer: error buffer. */
#ifndef RP_UTIL_H
#define RP_UTIL_H

#include <stddef.h>

/* One-line message, "file:line: what is wrong", filled by any failing rp_ call. */
typedef struct rp_error {
    char msg[1024];
} rp_error;

#if defined(__GNUC__)
#define RP_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define RP_PRINTF(a, b)
#endif

void rp_error_set(rp_error *err, const char *fmt, ...) RP_PRINTF(2, 3);
char *rp_strdup(const char *s);
/* Read a whole file; NULL and *err filled when it cannot be read. */
char *rp_read_file(const char *path, size_t *len, rp_error *err);
int rp_file_exists(const char *path);

#endif
