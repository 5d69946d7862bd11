/* rp_doc.h - a multi-page PDF document: A4 portrait pages with a header
 * rule, page numbers, bookmarks (PDF outline), text, tables, figures and
 * embedded PNG images. Written to PATH.part and renamed on rp_doc_close. */
#ifndef RP_DOC_H
#define RP_DOC_H

#include <cairo.h>
#include "rp_plot.h"

#define RP_PAGE_W 595.276 /* A4, points */
#define RP_PAGE_H 841.89
#define RP_MARGIN 48.0

typedef struct rp_doc rp_doc;

/* path NULL: a dry run that lays the pages out and writes nothing. */
rp_doc *rp_doc_open(const char *path, const char *title, const char *subject, rp_error *err);
/* Date the PDF time_s (seconds since 1970); not called or < 0: now. */
void rp_doc_set_time(rp_doc *d, long long time_s);
/* One line of a table of contents, linked to the page. */
void rp_doc_contents_line(rp_doc *d, int level, const char *title, int page);
/* Current page's context; a page is begun implicitly. */
cairo_t *rp_doc_cr(rp_doc *d);
/* Bookmark at the current page: level 0 section, 1 subsection. */
void rp_doc_bookmark(rp_doc *d, int level, const char *title);
/* Finish the current page (footer with page number) and start a fresh one. */
void rp_doc_new_page(rp_doc *d);
/* Vertical cursor in points from the top; text and tables advance it. */
double rp_doc_y(const rp_doc *d);
void rp_doc_set_y(rp_doc *d, double y);
/* Make room for h points (new page when the rest is shorter). */
void rp_doc_need(rp_doc *d, double h);
void rp_doc_heading(rp_doc *d, const char *text, double size);
/* Wrapped paragraph. */
void rp_doc_paragraph(rp_doc *d, const char *text, double size);
/* Height the paragraph would take (points). */
double rp_doc_text_height(rp_doc *d, const char *text, double size);
/* Table: ncols columns with relative widths (NULL: equal), header row,
 * cells row-major, each wrapped in its column (rows grow to fit); color (may
 * be NULL) colours a cell: return 1 and fill *c for its background, 2 for
 * its text (default background), 0 for the defaults. */
typedef int (*rp_cell_color_fn)(const void *ctx, size_t row, size_t col, rp_color *c);
void rp_doc_table(rp_doc *d, size_t ncols, const double *widths, const char *const *header,
                  const char *const *cells, size_t nrows, double font, rp_cell_color_fn color,
                  const void *ctx);
/* Figure on the rest of the page (new page first when less than min_h is
 * left), with a caption under it; h <= 0: fill the rest of the page. */
void rp_doc_figure(rp_doc *d, rp_fig *f, double h, const char *caption);
/* PNG scaled into the content width (height at most max_h); returns -1 and
 * draws nothing when the file cannot be read. */
int rp_doc_image(rp_doc *d, const char *png_path, double max_h, const char *caption);
int rp_doc_page_number(const rp_doc *d);
/* Finish: footers, outline, status check, rename PATH.part -> PATH.
 * On any error removes the part file, returns -1 with err. */
int rp_doc_close(rp_doc *d, rp_error *err);
/* Abandon: remove the part file. */
void rp_doc_abort(rp_doc *d);

#endif
