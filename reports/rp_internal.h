/* rp_internal.h - pieces shared by the scene report and the paper report. */
#ifndef RP_INTERNAL_H
#define RP_INTERNAL_H

#include "rp_doc.h"
#include "rp_report.h"
#include "rp_run.h"

#define RP_MAX_TOC 200

typedef struct rp_toc {
    char title[160];
    int level, page;
} rp_toc;

typedef struct rp_ctx {
    rp_doc *doc;
    const rp_options *opt;
    rp_error *err;
    int failed; /* first export error; reported at the end */
    int nfig;
    int dry;    /* layout pass: no file, no figure export */
    rp_toc toc[RP_MAX_TOC]; /* sections as laid out by this pass */
    int ntoc;
    const rp_toc *prev;     /* the layout pass's sections, for the contents page */
    int nprev;
} rp_ctx;

/* Lay the document out once (dry), then write it with a contents page that
 * knows every section's page. body draws everything after rpi_begin. */
typedef void (*rpi_body_fn)(rp_ctx *c, void *arg);
int rpi_two_pass(const rp_options *opt, const char *title, rp_error *err, rpi_body_fn body,
                 void *arg);
/* Draw a figure into the document (h <= 0: rest of the page), export it when
 * --figures is set, free it. */
void rpi_emit(rp_ctx *c, rp_fig *f, const char *name, double h, const char *caption);
void rpi_note(rp_ctx *c, const char *text);
void rpi_section(rp_ctx *c, const char *title);    /* new page + level-0 bookmark */
void rpi_subsection(rp_ctx *c, const char *title); /* heading + level-1 bookmark */
void rpi_title_page(rp_ctx *c, const char *title, const char *subtitle, rp_run *runs, size_t n);
void rpi_param_tables(rp_ctx *c, rp_run *runs, size_t n);
void rpi_summary_table(rp_ctx *c, rp_run *const *runs, size_t n);
/* 3-D path + altitude/cross range, then the eight time histories. */
void rpi_trajectories(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag,
                      const char *what);
/* A shaped trajectory: path with obstacles, rotor speed and IM angles. */
void rpi_shaping(rp_ctx *c, rp_run *r, const char *tag);
void rpi_keyframes(rp_ctx *c, rp_run *const *runs, size_t n);
const char *rpi_date(char *buf, size_t cap);

#endif
