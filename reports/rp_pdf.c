/* rp_pdf.c - every PDF the reports write: cairo draws into memory, libqpdf
 * rewrites the file with a sound cross-reference table.
 *
 * cairo 1.16 numbers the objects of a page's link annotations before it
 * knows whether it will write them and leaves the numbers it did not use as
 * entries that point at the next object ("object 11 0 not found"): viewers
 * repair that silently, validators and signers do not.  qpdf reads the
 * stream, reconstructs the table and writes every object afresh.  The
 * rewrite is deterministic: the same cairo bytes give the same file (the
 * trailer ID is a hash of the content, no time stamp). */
#include "rp_plot.h"

#include <cairo-pdf.h>
#include <qpdf/qpdf-c.h>
#include "rc_base.h"
#include "rc_sb.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* cairo's PDF bytes, in memory until qpdf rewrites them */
struct rp_pdf_sink {
    rc_sb pdf;
};

static cairo_status_t sink_write(void *closure, const unsigned char *data, unsigned int n)
{
    rp_pdf_sink *s = closure;
    if (rc_sb_append(&s->pdf, (const char *)data, n) < 0)
        return CAIRO_STATUS_NO_MEMORY;
    return CAIRO_STATUS_SUCCESS;
}

void rp_pdf_set_time(cairo_surface_t *pdf, long long time_s)
{
    if (time_s < 0)
        return;
    time_t t = (time_t)time_s;
    struct tm tm;
    gmtime_r(&t, &tm);
    char buf[32];
    strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, buf);
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_MOD_DATE, buf);
}

cairo_surface_t *rp_pdf_surface_create(double w_pt, double h_pt, long long time_s,
                                       rp_pdf_sink **sink)
{
    *sink = calloc(1, sizeof **sink);
    if (!*sink)
        return NULL;
    cairo_surface_t *surf = cairo_pdf_surface_create_for_stream(sink_write, *sink, w_pt, h_pt);
    rp_pdf_set_time(surf, time_s);
    return surf;
}

void rp_pdf_sink_free(rp_pdf_sink *s)
{
    if (!s)
        return;
    rc_sb_free(&s->pdf);
    free(s);
}

int rp_pdf_sink_write(rp_pdf_sink *s, const char *path, rp_error *err)
{
    if (s->pdf.failed || s->pdf.n == 0) {
        rp_error_set(err, "%s: out of memory while writing the PDF", path);
        rp_pdf_sink_free(s);
        return -1;
    }
    qpdf_data q = qpdf_init();
    qpdf_silence_errors(q);
    /* the repair of cairo's table is expected: its warnings are not ours */
    qpdf_set_suppress_warnings(q, QPDF_TRUE);
    int rc = -1;
    if (qpdf_read_memory(q, path, s->pdf.s, (unsigned long long)s->pdf.n, NULL) & QPDF_ERRORS) {
        rp_error_set(err, "%s: cannot rewrite the PDF: %s", path,
                     qpdf_get_error_full_text(q, qpdf_get_error(q)));
        goto done;
    }
    while (qpdf_more_warnings(q))
        qpdf_next_warning(q);
    /* into memory, then through the one atomic output path (rc_base.h) */
    if (qpdf_init_write_memory(q) & QPDF_ERRORS) {
        rp_error_set(err, "%s: cannot write: %s", path,
                     qpdf_get_error_full_text(q, qpdf_get_error(q)));
        goto done;
    }
    qpdf_set_deterministic_ID(q, QPDF_TRUE);
    qpdf_set_suppress_original_object_IDs(q, QPDF_TRUE);
    qpdf_set_object_stream_mode(q, qpdf_o_preserve);
    if (qpdf_write(q) & QPDF_ERRORS) {
        rp_error_set(err, "%s: cannot write: %s", path,
                     qpdf_get_error_full_text(q, qpdf_get_error(q)));
        goto done;
    }
    if (rc_out_write_file(path, qpdf_get_buffer(q), qpdf_get_buffer_length(q), 0, err->msg,
                          sizeof err->msg) != 0) {
        err->runtime = 1;
        goto done;
    }
    rc = 0;
done:
    qpdf_cleanup(&q);
    rp_pdf_sink_free(s);
    return rc;
}

int rp_pdf_check(const char *path, char *msg, size_t cap)
{
    qpdf_data q = qpdf_init();
    qpdf_silence_errors(q);
    int rc = 0;
    msg[0] = '\0';
    if (qpdf_read(q, path, NULL) & QPDF_ERRORS) {
        snprintf(msg, cap, "%s", qpdf_get_error_full_text(q, qpdf_get_error(q)));
        rc = -1;
    } else if (qpdf_check_pdf(q) & QPDF_ERRORS) {
        snprintf(msg, cap, "%s", qpdf_get_error_full_text(q, qpdf_get_error(q)));
        rc = -1;
    }
    int nw = 0;
    while (qpdf_more_warnings(q)) {
        qpdf_error w = qpdf_next_warning(q);
        if (!nw++ && !rc)
            snprintf(msg, cap, "%s", qpdf_get_error_full_text(q, w));
    }
    qpdf_cleanup(&q);
    return rc < 0 ? -1 : nw;
}
