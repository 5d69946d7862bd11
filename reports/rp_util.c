/* rp_util.c - error buffer and file helpers. */
#include "rp_util.h"
#include "rc_base.h"
#include "rc_sb.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

cairo_status_t rp_out_write(void *fp, const unsigned char *data, unsigned int len)
{
    /* A failed write is not reported to cairo: its PDF surface asserts in
     * cairo_surface_finish after a stream error (cairo 1.16). The stream
     * keeps the error and its errno; rc_out_commit fails with them. */
    if (!ferror((FILE *)fp))
        fwrite(data, 1, len, fp);
    return CAIRO_STATUS_SUCCESS;
}

int rp_write_png(cairo_surface_t *surf, const char *path, char *err, size_t errlen)
{
    rc_out *out = rc_out_open(path, 0, err, errlen);
    if (!out)
        return -1;
    cairo_status_t st = cairo_surface_write_to_png_stream(surf, rp_out_write, rc_out_fp(out));
    if (st != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "%s: cannot write the PNG: %s", path, cairo_status_to_string(st));
        rc_out_abort(out);
        return -1;
    }
    return rc_out_commit(out, err, errlen);
}

void rp_error_set(rp_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
}

char *rp_read_file(const char *path, size_t *len, rp_error *err)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        rp_error_set(err, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    rc_sb text = {0};
    int bad = rc_sb_read(&text, fp) < 0 && ferror(fp);
    fclose(fp);
    size_t n = text.n;
    if (bad) {
        rc_sb_free(&text);
        rp_error_set(err, "%s: read error", path);
        return NULL;
    }
    char *buf = rc_sb_take(&text);
    if (!buf) {
        rp_error_set(err, "%s: out of memory", path);
        return NULL;
    }
    if (len)
        *len = n;
    return buf;
}

int rp_file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}
