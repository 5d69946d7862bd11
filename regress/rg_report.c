/*
 * rg_report.c - the summaries of `rotochute regress`: summary.json,
 * junit.xml, summary.pdf (a page per scene, through the reports layer), and
 * the trace plots of a failing scene.  No wall times in the files: the same
 * results give the same bytes.
 */
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rc_base.h"
#include "rg_suite.h"
#include "rp_doc.h"
#include "rp_plot.h"
#include "rp_util.h"

static const char *const status_name[] = {"pass", "fail", "error", "updated"};

static void json_str(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(fp, "\\%c", c);
        else if (c < 0x20)
            fprintf(fp, "\\u%04x", c);
        else
            fputc(c, fp);
    }
    fputc('"', fp);
}

static void xml_str(FILE *fp, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<':
            fputs("&lt;", fp);
            break;
        case '>':
            fputs("&gt;", fp);
            break;
        case '&':
            fputs("&amp;", fp);
            break;
        case '"':
            fputs("&quot;", fp);
            break;
        case '\'':
            fputs("&apos;", fp);
            break;
        default:
            if ((unsigned char)*s >= 0x20 || *s == '\n' || *s == '\t')
                fputc(*s, fp);
        }
    }
}

/* through a temporary renamed into place (rc_base.h) */
static FILE *open_part(const char *path, rc_out **part, char *err, size_t errlen)
{
    *part = rc_out_open(path, 0, err, errlen);
    return *part ? rc_out_fp(*part) : NULL;
}

static int close_part(FILE *fp, rc_out *part, const char *path, char *err, size_t errlen)
{
    (void)fp;
    (void)path;
    return rc_out_commit(part, err, errlen);
}

/* How many scenes failed and how many could not be run. */
static void count_status(const rg_scene_result *r, int n, int *nf, int *ne)
{
    *nf = *ne = 0;
    for (int i = 0; i < n; i++) {
        *nf += r[i].status == RG_FAIL;
        *ne += r[i].status == RG_ERROR;
    }
}

/* A summary file (through a temporary) and the tallies it reports. */
static FILE *open_summary(const char *path, const rg_scene_result *r, int n, rc_out **part, int *nf,
                          int *ne, char *err, size_t errlen)
{
    count_status(r, n, nf, ne);
    return open_part(path, part, err, errlen);
}

int rg_write_summary_json(const char *path, const rg_scene_result *r, int n, int update, char *err,
                          size_t errlen)
{
    rc_out *part;
    int nf, ne;
    FILE *fp = open_summary(path, r, n, &part, &nf, &ne, err, errlen);
    if (!fp)
        return -1;
    /* the verdict and what failed first, so that its first lines tell */
    fprintf(fp,
            "{\n  \"result\": \"%s\",\n  \"scenes\": %d,\n  \"passed\": %d,\n  \"failed\": %d,\n  "
            "\"errors\": %d,\n  \"update\": %s,\n",
            ne       ? "error"
            : nf     ? "fail"
            : update ? "updated"
                     : "pass",
            n, update ? 0 : n - nf - ne, nf, ne, update ? "true" : "false");
    fprintf(fp, "  \"failed_scenes\": [");
    for (int i = 0, k = 0; i < n; i++)
        if (r[i].status == RG_FAIL || r[i].status == RG_ERROR) {
            fputs(k++ ? ", " : "", fp);
            json_str(fp, r[i].name);
        }
    fprintf(fp, "],\n  \"results\": [\n");
    for (int i = 0; i < n; i++) {
        const rg_scene_result *s = &r[i];
        fprintf(fp, "    {\"scene\": ");
        json_str(fp, s->name);
        fprintf(fp, ", \"status\": \"%s\"", status_name[s->status]);
        if (s->status == RG_ERROR) {
            fprintf(fp, ", \"error\": ");
            json_str(fp, s->error);
        }
        fprintf(fp, ", \"failures\": [");
        for (int k = 0; k < s->n_fail; k++) {
            fprintf(fp, "%s\n      {\"kind\": \"%s\", \"what\": ", k ? "," : "", s->fail[k].kind);
            json_str(fp, s->fail[k].what);
            fprintf(fp, ", \"detail\": ");
            json_str(fp, s->fail[k].text);
            fputc('}', fp);
        }
        fprintf(fp, "%s]", s->n_fail ? "\n    " : "");
        fprintf(fp, ", \"events\": [");
        for (int k = 0; k < s->tr.n_events; k++) {
            const rg_event_result *e = &s->tr.ev[k];
            fprintf(fp, "%s{\"event\": \"%s\", \"expected_s\": %.4f, ", k ? ", " : "", e->label,
                    e->t_expected);
            if (e->found)
                fprintf(fp, "\"actual_s\": %.4f}", e->t_actual);
            else
                fprintf(fp, "\"actual_s\": null}");
        }
        fprintf(fp, "], \"images\": [");
        for (int k = 0, m = 0; k < s->n_images; k++) {
            const rg_image_outcome *io = &s->img[k];
            if (!io->found || !s->have_golden)
                continue;
            fprintf(fp,
                    "%s{\"image\": \"%s@%s\", \"diff_pixels\": %ld, \"aa_pixels\": %ld, \"ssim\": "
                    "%.6f}",
                    m++ ? ", " : "", io->spec.camera, io->spec.moment, io->r.n_diff, io->r.n_aa,
                    io->r.ssim);
        }
        fprintf(fp, "]}%s\n", i + 1 < n ? "," : "");
    }
    fprintf(fp, "  ]\n}\n");
    return close_part(fp, part, path, err, errlen);
}

int rg_write_junit(const char *path, const rg_scene_result *r, int n, char *err, size_t errlen)
{
    rc_out *part;
    int nf, ne;
    FILE *fp = open_summary(path, r, n, &part, &nf, &ne, err, errlen);
    if (!fp)
        return -1;
    fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(fp,
            "<testsuites name=\"rotochute regress\" tests=\"%d\" failures=\"%d\" errors=\"%d\">\n",
            n, nf, ne);
    fprintf(
        fp,
        "  <testsuite name=\"contact\" tests=\"%d\" failures=\"%d\" errors=\"%d\" skipped=\"0\">\n",
        n, nf, ne);
    for (int i = 0; i < n; i++) {
        const rg_scene_result *s = &r[i];
        fprintf(fp, "    <testcase classname=\"regress.contact\" name=\"");
        xml_str(fp, s->name);
        fprintf(fp, "\"");
        if (s->status == RG_FAIL) {
            fprintf(fp,
                    ">\n      <failure type=\"regression\" message=\"%d check%s out of tolerance: ",
                    s->n_fail, s->n_fail == 1 ? "" : "s");
            for (int k = 0; k < s->n_fail && k < 8; k++) {
                fputs(k ? ", " : "", fp);
                xml_str(fp, s->fail[k].what);
            }
            fprintf(fp, "%s\">", s->n_fail > 8 ? ", ..." : "");
            for (int k = 0; k < s->n_fail; k++) {
                xml_str(fp, s->fail[k].text);
                fputc('\n', fp);
            }
            fprintf(fp, "</failure>\n    </testcase>\n");
        } else if (s->status == RG_ERROR) {
            fprintf(fp, ">\n      <error type=\"error\" message=\"");
            xml_str(fp, s->error);
            fprintf(fp, "\"/>\n    </testcase>\n");
        } else
            fprintf(fp, "/>\n");
    }
    fprintf(fp, "  </testsuite>\n</testsuites>\n");
    return close_part(fp, part, path, err, errlen);
}

/* ---- trace plots ---------------------------------------------------------- */
#define PLOT_MAX 6

int rg_plot_traces(const char *png, const rg_golden *g, const rc_trace_row *rows, size_t n,
                   const rg_trace_result *tr, char *err, size_t errlen)
{
    int qs[PLOT_MAX], nq = 0;
    for (int q = 0; q < RC_TR_COUNT && nq < PLOT_MAX; q++)
        if (tr->q[q].n_fail)
            qs[nq++] = q;
    if (nq == 0) /* events only: show the height and the normal force */
        qs[nq++] = RC_TR_HEIGHT_M, qs[nq++] = RC_TR_NORMAL_N;
    int cols = nq > 1 ? 2 : 1, rowsn = (nq + cols - 1) / cols;
    size_t m = g->n_rows;
    double *t = malloc(m * 4 * sizeof(double));
    if (!t) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    double *e = t + m, *a = t + 2 * m, *band = t + 3 * m;
    rp_fig *f = rp_fig_new(rowsn, cols);
    rp_fig_title(f, "expected (golden) vs actual, event-aligned; shaded: tolerance");
    for (int k = 0; k < nq; k++) {
        int q = qs[k];
        rp_axes *ax = rp_fig_axes(f, k);
        for (size_t i = 0; i < m; i++) {
            t[i] = g->rows[i].t_s;
            e[i] = g->rows[i].v[q];
            a[i] = rg_rows_at(rows, n, q, rg_warp(tr, t[i]));
        }
        char lab[64];
        snprintf(lab, sizeof lab, "%s (%s)", rc_trace_name(q), rc_trace_unit(q));
        rp_axes_title(ax, lab);
        rp_axes_xlabel(ax, "golden time (s)");
        rp_axes_line(ax, t, e, m, rp_line_style(0, RP_SOLID), "expected");
        rp_axes_line(ax, t, a, m, rp_line_style(3, RP_DASHED), "actual");
        rp_axes_legend(ax, RP_LEGEND_BEST);
    }
    /* draw, then shade the bands over the laid-out axes */
    const int W = 1200, H = 330 * rowsn + 40;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    rp_fig_draw(f, cr, 0, 0, W, H);
    for (int k = 0; k < nq; k++) {
        int q = qs[k];
        rp_axes *ax = rp_fig_axes(f, k);
        cairo_new_path(cr);
        for (size_t i = 0; i < m; i++) {
            double v = g->rows[i].v[q];
            band[i] = g->tol[q].abs + g->tol[q].rel * fabs(v);
            double x, y;
            rp_axes_data_to_device(ax, g->rows[i].t_s, v + band[i], &x, &y);
            cairo_line_to(cr, x, y);
        }
        for (size_t i = m; i-- > 0;) {
            double x, y;
            rp_axes_data_to_device(ax, g->rows[i].t_s, g->rows[i].v[q] - band[i], &x, &y);
            cairo_line_to(cr, x, y);
        }
        cairo_close_path(cr);
        rp_color c = rp_cycle(0);
        cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.2);
        cairo_fill(cr);
    }
    cairo_destroy(cr);
    int rc = rp_write_png(s, png, err, errlen); /* atomic (rc_base.h) */
    cairo_surface_destroy(s);
    rp_fig_free(f);
    free(t);
    return rc;
}

/* ---- PDF ------------------------------------------------------------------ */
int rg_write_pdf(const char *path, const rg_scene_result *r, int n, int update, long long time_s,
                 int *pages, char *err, size_t errlen)
{
    rp_error e;
    rp_doc *d =
        rp_doc_open(path, "rotochute regress: contact behaviour", "contact regression summary", &e);
    if (!d) {
        snprintf(err, errlen, "%s", e.msg);
        return -1;
    }
    if (time_s >= 0)
        rp_doc_set_time(d, time_s);
    int nf, ne;
    count_status(r, n, &nf, &ne);
    char buf[RG_PATH + 128];
    rp_doc_bookmark(d, 0, "Summary");
    rp_doc_heading(d, "Contact regression", 18);
    snprintf(buf, sizeof buf,
             "%s. %d scenes: %d passed, %d failed, %d errors. Each scene page lists the failed "
             "checks (events, traces, images) with the amount by which each missed its "
             "tolerance, the difference images (red: differing pixels, yellow: anti-aliasing, "
             "not counted; over a faded copy of the expected image) and the traces (expected, "
             "actual aligned on the events, tolerance shaded).",
             update ? "Goldens blessed (--update)"
             : ne   ? "ERROR"
             : nf   ? "REGRESSION"
                    : "All pass",
             n, n - nf - ne, nf, ne);
    rp_doc_paragraph(d, buf, 10);
    const char *hdr[3] = {"scene", "verdict", "failed checks"};
    char **cells = calloc((size_t)n * 3, sizeof *cells);
    for (int i = 0; i < n && cells; i++) {
        cells[3 * i] = strdup(r[i].name);
        cells[3 * i + 1] = strdup(status_name[r[i].status]);
        buf[0] = 0;
        for (int k = 0; k < r[i].n_fail && strlen(buf) < 200; k++)
            snprintf(buf + strlen(buf), sizeof buf - strlen(buf), "%s%s", k ? ", " : "",
                     r[i].fail[k].what);
        if (r[i].status == RG_ERROR)
            snprintf(buf, sizeof buf, "%.200s", r[i].error);
        cells[3 * i + 2] = strdup(buf);
    }
    const double widths[3] = {1.2, 0.7, 4};
    if (cells)
        rp_doc_table(d, 3, widths, hdr, (const char *const *)cells, (size_t)n, 9, NULL, NULL);
    for (int i = 0; cells && i < n * 3; i++)
        free(cells[i]);
    free(cells);

    for (int i = 0; i < n; i++) {
        const rg_scene_result *s = &r[i];
        rp_doc_new_page(d);
        rp_doc_bookmark(d, 0, s->name);
        snprintf(buf, sizeof buf, "%s: %s", s->name, status_name[s->status]);
        rp_doc_heading(d, buf, 16);
        if (s->status == RG_ERROR) {
            rp_doc_paragraph(d, s->error, 10);
            continue;
        }
        if (s->moved) {
            rp_doc_paragraph(d, s->moved, 9);
        }
        if (s->n_fail == 0) {
            snprintf(buf, sizeof buf,
                     "Every event, trace sample and image within its tolerance (%d events, %d "
                     "images).",
                     s->tr.n_events, s->n_images);
            rp_doc_paragraph(d, buf, 10);
        } else {
            for (int k = 0; k < s->n_fail; k++) {
                snprintf(buf, sizeof buf, "- %s", s->fail[k].text);
                rp_doc_paragraph(d, buf, 8);
            }
        }
        if (s->plot[0])
            rp_doc_image(d, s->plot, 330,
                         "traces: expected (blue), actual (red, dashed), tolerance band");
        for (int k = 0; k < s->n_images; k++) {
            const rg_image_outcome *io = &s->img[k];
            if (!io->diff[0])
                continue;
            snprintf(buf, sizeof buf, "%s@%s: difference (%ld pixels, SSIM %.4f)", io->spec.camera,
                     io->spec.moment, io->r.n_diff, io->r.ssim);
            rp_doc_image(d, io->diff, 200, buf);
        }
        if (s->clip[0]) {
            snprintf(buf, sizeof buf,
                     "clip of the contact window (expected left, actual right): %s", s->clip);
            rp_doc_paragraph(d, buf, 8);
        }
    }
    *pages = rp_doc_page_number(d);
    if (rp_doc_close(d, &e)) {
        snprintf(err, errlen, "%s", e.msg);
        return -1;
    }
    return 0;
}
