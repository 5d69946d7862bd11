/* rp_doc.c - the PDF document (cairo PDF surface, one context per page). */
#include "rp_doc.h"

#include <cairo-pdf.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct rp_doc {
    char *path;
    cairo_surface_t *surf;
    cairo_t *cr;
    int page;       /* 1-based current page */
    int page_dirty; /* something drawn on it */
    double y;
    int outline[4]; /* outline ids per level */
    char *title;
    rp_pdf_sink *sink; /* the real pass: cairo writes here, qpdf writes PART */
};

static void page_footer(rp_doc *d)
{
    cairo_t *cr = d->cr;
    char buf[64];
    snprintf(buf, sizeof buf, "%d", d->page);
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    rp_text(cr, RP_PAGE_W / 2, RP_PAGE_H - 26, buf, 9, RP_CENTER, RP_BASELINE, 0, 0);
    if (d->title && d->page > 1) {
        rp_text(cr, RP_MARGIN, 30, d->title, 8, RP_LEFT, RP_BASELINE, 0, 0);
        cairo_set_line_width(cr, 0.5);
        cairo_move_to(cr, RP_MARGIN, 34);
        cairo_line_to(cr, RP_PAGE_W - RP_MARGIN, 34);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

rp_doc *rp_doc_open(const char *path, const char *title, const char *subject, rp_error *err)
{
    rp_doc *d = calloc(1, sizeof *d);
    if (!d) {
        rp_error_set(err, "%s: out of memory", path);
        return NULL;
    }
    if (!path) { /* dry run: lay the document out, write nothing */
        d->surf = cairo_pdf_surface_create_for_stream(NULL, NULL, RP_PAGE_W, RP_PAGE_H);
    } else {
        d->path = strdup(path);
        d->surf = rp_pdf_surface_create(RP_PAGE_W, RP_PAGE_H, -1, &d->sink);
    }
    if (!d->surf || cairo_surface_status(d->surf) != CAIRO_STATUS_SUCCESS) {
        rp_error_set(err, "%s: cannot create: %s", d->path ? d->path : "(dry run)",
                     d->surf ? cairo_status_to_string(cairo_surface_status(d->surf))
                             : "out of memory");
        cairo_surface_destroy(d->surf);
        rp_pdf_sink_free(d->sink);
        free(d->path);
        free(d);
        return NULL;
    }
    if (title)
        cairo_pdf_surface_set_metadata(d->surf, CAIRO_PDF_METADATA_TITLE, title);
    if (subject)
        cairo_pdf_surface_set_metadata(d->surf, CAIRO_PDF_METADATA_SUBJECT, subject);
    cairo_pdf_surface_set_metadata(d->surf, CAIRO_PDF_METADATA_CREATOR, "rotochute report");
    d->title = title ? strdup(title) : NULL;
    d->cr = cairo_create(d->surf);
    d->page = 1;
    d->y = RP_MARGIN;
    rp_extent_set_page(1);
    return d;
}

void rp_doc_set_time(rp_doc *d, long long time_s)
{
    rp_pdf_set_time(d->surf, time_s);
}

cairo_t *rp_doc_cr(rp_doc *d)
{
    d->page_dirty = 1;
    return d->cr;
}

int rp_doc_page_number(const rp_doc *d)
{
    return d->page;
}

void rp_doc_contents_line(rp_doc *d, int level, const char *title, int page)
{
    double size = level == 0 ? 10 : 9, lh = size * 1.6;
    rp_doc_need(d, lh);
    cairo_t *cr = rp_doc_cr(d);
    char link[64], num[16];
    snprintf(link, sizeof link, "page=%d", page);
    snprintf(num, sizeof num, "%d", page);
    double x = RP_MARGIN + (level ? 16 : 0), base = d->y + size;
    cairo_tag_begin(cr, CAIRO_TAG_LINK, link);
    cairo_set_source_rgb(cr, 0, 0, 0);
    double tw = rp_text(cr, x, base, title, size, RP_LEFT, RP_BASELINE, 0, level == 0);
    double nw = rp_text_width(cr, num, size, 0);
    rp_text(cr, RP_PAGE_W - RP_MARGIN, base, num, size, RP_RIGHT, RP_BASELINE, 0, 0);
    /* dotted leader */
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    double dash[2] = {0.8, 2.5};
    cairo_save(cr);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 0.8);
    if (x + tw + 6 < RP_PAGE_W - RP_MARGIN - nw - 6) {
        cairo_move_to(cr, x + tw + 6, base);
        cairo_line_to(cr, RP_PAGE_W - RP_MARGIN - nw - 6, base);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
    cairo_tag_end(cr, CAIRO_TAG_LINK);
    d->y += lh;
}
double rp_doc_y(const rp_doc *d)
{
    return d->y;
}
void rp_doc_set_y(rp_doc *d, double y)
{
    d->y = y;
}

void rp_doc_new_page(rp_doc *d)
{
    page_footer(d);
    cairo_show_page(d->cr);
    d->page++;
    rp_extent_set_page(d->page);
    d->page_dirty = 0;
    d->y = RP_MARGIN;
}

void rp_doc_need(rp_doc *d, double h)
{
    if (d->y + h > RP_PAGE_H - RP_MARGIN && d->y > RP_MARGIN + 1)
        rp_doc_new_page(d);
}

void rp_doc_bookmark(rp_doc *d, int level, const char *title)
{
    if (level < 0)
        level = 0;
    if (level > 2)
        level = 2;
    char link[64];
    snprintf(link, sizeof link, "page=%d pos=[0 %.0f]", d->page, d->y > 20 ? d->y - 20 : 0);
    int parent = level == 0 ? CAIRO_PDF_OUTLINE_ROOT : d->outline[level - 1];
    d->outline[level] = cairo_pdf_surface_add_outline(d->surf, parent, title, link,
                                                      level == 0 ? CAIRO_PDF_OUTLINE_FLAG_OPEN : 0);
    for (int k = level + 1; k < 4; k++)
        d->outline[k] = d->outline[level];
}

void rp_doc_heading(rp_doc *d, const char *text, double size)
{
    rp_doc_need(d, size * 3);
    cairo_t *cr = rp_doc_cr(d);
    cairo_set_source_rgb(cr, 0, 0, 0);
    rp_text(cr, RP_MARGIN, d->y + size, text, size, RP_LEFT, RP_BASELINE, 0, 1);
    d->y += size * 1.9;
}

/* Greedy word wrap; draws when draw != 0, returns the height used. */
static double paragraph(rp_doc *d, const char *text, double size, int draw)
{
    cairo_t *cr = d->cr;
    double maxw = RP_PAGE_W - 2 * RP_MARGIN, lh = size * 1.35, used = 0;
    const char *p = text;
    char line[1024];
    while (*p) {
        /* greedy wrap at spaces; explicit newlines break */
        size_t best = 0, k = 0;
        while (p[k] && p[k] != '\n' && k < sizeof line - 1) {
            if (p[k] == ' ') {
                memcpy(line, p, k);
                line[k] = '\0';
                if (rp_text_width(cr, line, size, 0) > maxw && best)
                    break;
                best = k;
            }
            k++;
        }
        if (!p[k] || p[k] == '\n' || k >= sizeof line - 1) {
            memcpy(line, p, k);
            line[k] = '\0';
            if (rp_text_width(cr, line, size, 0) <= maxw || !best)
                best = k;
        }
        memcpy(line, p, best);
        line[best] = '\0';
        if (draw) {
            rp_doc_need(d, lh);
            cr = rp_doc_cr(d);
            rp_text(cr, RP_MARGIN, d->y + size, line, size, RP_LEFT, RP_BASELINE, 0, 0);
            d->y += lh;
        }
        used += lh;
        p += best;
        while (*p == ' ')
            p++;
        if (*p == '\n')
            p++;
    }
    if (draw)
        d->y += size * 0.5;
    return used + size * 0.5;
}

void rp_doc_paragraph(rp_doc *d, const char *text, double size)
{
    paragraph(d, text, size, 1);
}

double rp_doc_text_height(rp_doc *d, const char *text, double size)
{
    return paragraph(d, text, size, 0);
}

/* Height of a row: every cell wrapped in its column. */
static double row_height(rp_doc *d, size_t ncols, const double *w, const char *const *cells,
                         double font, int header)
{
    double rh = font * 1.7;
    for (size_t c = 0; c < ncols; c++) {
        if (!cells[c] || !*cells[c])
            continue;
        double h = rp_text_wrapped(d->cr, 0, 0, cells[c], font, header, w[c] - 5, 0) + font * 0.7;
        if (h > rh)
            rh = h;
    }
    return rh;
}

static void table_row(rp_doc *d, size_t ncols, const double *x, const double *w,
                      const char *const *cells, double font, double rh, int header,
                      rp_cell_color_fn color, const void *ctx, size_t row)
{
    cairo_t *cr = rp_doc_cr(d);
    for (size_t c = 0; c < ncols; c++) {
        rp_color bg, fg = rp_rgb(0, 0, 0), got;
        int has = 0, kind = header || !color ? 0 : color(ctx, row, c, &got);
        if (header) {
            bg = rp_rgb(0.86, 0.89, 0.94);
            has = 1;
        } else if (kind == 1) {
            bg = got;
            has = 1;
        } else if (row % 2) {
            bg = rp_rgb(0.96, 0.96, 0.96);
            has = 1;
        }
        if (kind == 2)
            fg = got;
        if (has) {
            cairo_set_source_rgba(cr, bg.r, bg.g, bg.b, bg.a);
            cairo_rectangle(cr, x[c], d->y, w[c], rh);
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, fg.r, fg.g, fg.b);
        double th = rp_text_wrapped(cr, 0, 0, cells[c] ? cells[c] : "", font, header, w[c] - 5, 0);
        rp_text_wrapped(cr, x[c] + 3, d->y + (rh - th) / 2, cells[c] ? cells[c] : "", font, header,
                        w[c] - 5, 1);
    }
    cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
    cairo_set_line_width(cr, 0.4);
    cairo_move_to(cr, x[0], d->y + rh);
    cairo_line_to(cr, x[ncols - 1] + w[ncols - 1], d->y + rh);
    cairo_stroke(cr);
    d->y += rh;
}

void rp_doc_table(rp_doc *d, size_t ncols, const double *widths, const char *const *header,
                  const char *const *cells, size_t nrows, double font, rp_cell_color_fn color,
                  const void *ctx)
{
    if (ncols == 0 || ncols > 32)
        return;
    double x[32], w[32], total = 0, avail = RP_PAGE_W - 2 * RP_MARGIN;
    for (size_t c = 0; c < ncols; c++)
        total += widths ? widths[c] : 1.0;
    double cx = RP_MARGIN;
    for (size_t c = 0; c < ncols; c++) {
        w[c] = (widths ? widths[c] : 1.0) / total * avail;
        x[c] = cx;
        cx += w[c];
    }
    double hh = row_height(d, ncols, w, header, font, 1);
    rp_doc_need(d, hh + font * 1.7 * 2);
    table_row(d, ncols, x, w, header, font, hh, 1, NULL, NULL, 0);
    for (size_t r = 0; r < nrows; r++) {
        double rh = row_height(d, ncols, w, cells + r * ncols, font, 0);
        if (d->y + rh > RP_PAGE_H - RP_MARGIN) {
            rp_doc_new_page(d);
            table_row(d, ncols, x, w, header, font, hh, 1, NULL, NULL, 0);
        }
        table_row(d, ncols, x, w, cells + r * ncols, font, rh, 0, color, ctx, r);
    }
    d->y += font;
}

void rp_doc_figure(rp_doc *d, rp_fig *f, double h, const char *caption)
{
    double caph = (caption ? rp_doc_text_height(d, caption, 8.5) : 0) + 6;
    double avail = RP_PAGE_H - RP_MARGIN - d->y - caph;
    if (h <= 0) {
        if (avail < 300)
            rp_doc_new_page(d);
        h = RP_PAGE_H - RP_MARGIN - d->y - caph;
    } else if (h > avail) {
        rp_doc_new_page(d);
    }
    cairo_t *cr = rp_doc_cr(d);
    if (d->path) /* a dry run only needs the layout */
        rp_fig_draw(f, cr, RP_MARGIN - 6, d->y, RP_PAGE_W - 2 * RP_MARGIN + 12, h);
    d->y += h + 4;
    if (caption) {
        cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
        rp_doc_paragraph(d, caption, 8.5);
    }
}

/* Width and height from a PNG's IHDR chunk, without decoding it. */
static int png_size(const char *path, double *w, double *h)
{
    unsigned char b[24];
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return -1;
    size_t n = fread(b, 1, sizeof b, fp);
    fclose(fp);
    if (n != sizeof b || memcmp(b, "\x89PNG\r\n\x1a\n", 8) || memcmp(b + 12, "IHDR", 4))
        return -1;
    *w = (double)((uint32_t)b[16] << 24 | (uint32_t)b[17] << 16 | (uint32_t)b[18] << 8 | b[19]);
    *h = (double)((uint32_t)b[20] << 24 | (uint32_t)b[21] << 16 | (uint32_t)b[22] << 8 | b[23]);
    return *w > 0 && *h > 0 ? 0 : -1;
}

int rp_doc_image(rp_doc *d, const char *png_path, double max_h, const char *caption)
{
    cairo_surface_t *img = NULL;
    double iw, ih;
    if (!d->path) { /* dry run: the size is enough */
        if (png_size(png_path, &iw, &ih) < 0)
            return -1;
    } else {
        img = cairo_image_surface_create_from_png(png_path);
        if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(img);
            return -1;
        }
        iw = cairo_image_surface_get_width(img);
        ih = cairo_image_surface_get_height(img);
    }
    double maxw = RP_PAGE_W - 2 * RP_MARGIN;
    double s = maxw / iw;
    if (ih * s > max_h)
        s = max_h / ih;
    rp_doc_need(d, ih * s + (caption ? 24 : 4));
    cairo_t *cr = rp_doc_cr(d);
    if (img) {
        cairo_save(cr);
        cairo_translate(cr, RP_MARGIN + (maxw - iw * s) / 2, d->y);
        cairo_scale(cr, s, s);
        cairo_set_source_surface(cr, img, 0, 0);
        cairo_paint(cr);
        cairo_restore(cr);
    }
    if (img)
        cairo_surface_destroy(img);
    d->y += ih * s + 4;
    if (caption)
        rp_doc_paragraph(d, caption, 8.5);
    return 0;
}

static void doc_free(rp_doc *d)
{
    rp_pdf_sink_free(d->sink);
    free(d->path);
    free(d->title);
    free(d);
}

int rp_doc_close(rp_doc *d, rp_error *err)
{
    page_footer(d);
    cairo_show_page(d->cr);
    cairo_status_t st = cairo_status(d->cr);
    cairo_destroy(d->cr);
    cairo_surface_finish(d->surf);
    if (st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_status(d->surf);
    cairo_surface_destroy(d->surf);
    if (st != CAIRO_STATUS_SUCCESS) {
        rp_error_set(err, "%s: cannot write the PDF: %s", d->path ? d->path : "(dry run)",
                     cairo_status_to_string(st));
        doc_free(d);
        return -1;
    }
    if (!d->path) {
        doc_free(d);
        return 0;
    }
    rp_pdf_sink *sink = d->sink;
    d->sink = NULL;
    if (rp_pdf_sink_write(sink, d->path, err) < 0) { /* atomic (rc_base.h) */
        doc_free(d);
        return -1;
    }
    doc_free(d);
    return 0;
}

void rp_doc_abort(rp_doc *d)
{
    if (!d)
        return;
    cairo_destroy(d->cr);
    cairo_surface_finish(d->surf);
    cairo_surface_destroy(d->surf);
    doc_free(d);
}
