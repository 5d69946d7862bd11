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

/* The papers' numbers (validation.csv), rp_pub.c. */
#define RP_MAX_CASES 16
typedef struct rp_pub {
    const rc_csv *t;
    int cc, cq, cu, cp, cs, ce, ctol, cpass, cnote;
    char cases[RP_MAX_CASES][64], scenes[RP_MAX_CASES][64];
    rp_json *sums[RP_MAX_CASES]; /* each case's summary.json, or NULL */
    int ncase;
} rp_pub;
int rpi_pub_init(rp_pub *p, const rc_csv *val, const char *val_csv);
void rpi_pub_free(rp_pub *p);
/* The validation case a run is: the one whose summary.json gives the same
 * parameters (every resolved key but the scene's name: the same run
 * physically, under any name), else the one of the run's scene name when its
 * folder gives no parameters (a --set or an edited copy of the scene is not
 * the paper's configuration). -1: none, and why says why ("no published
 * counterpart: ..."; why may be NULL). */
int rpi_pub_counterpart(const rp_pub *p, const rp_run *r, char *why, size_t cap);
const char *rpi_pub_case(const rp_pub *p, const rp_run *r); /* NULL: no case */
/* "3.2 m", "228", "yes" */
void rpi_with_unit(char *buf, size_t cap, double v, const char *unit);
/* quantity starts with the words of prefix ("peak thrust" matches "peak thrust (N)") */
int rpi_pub_match(const char *quantity, const char *prefix);
/* Rows of the run's case whose quantity (after "hop N ", which must equal
 * hop; 0: none) starts with prefix. */
size_t rpi_pub_find(const rp_pub *p, const rp_run *r, int hop, const char *prefix, size_t *rows,
                    size_t cap);
int rpi_pub_informational(const rp_pub *p, size_t row);
int rpi_pub_relative(const rp_pub *p, size_t row);
const char *rpi_pub_qualifier(const rp_pub *p, size_t row, char *buf, size_t cap);
/* "2.6" or "1.57 (paper's sim), 1.73 (measured)" or "-" */
void rpi_pub_cell(const rp_pub *p, const rp_run *r, int hop, const char *prefix, char *buf,
                  size_t cap);

/* A finding for the first page: an area, a verdict, how serious. */
#define RP_MAX_FINDINGS 48
enum { RP_FIND_OK = 0, RP_FIND_NOTE, RP_FIND_FLAG };
typedef struct rp_finding {
    char area[64];
    char text[320];
    int level, page;
} rp_finding;

typedef struct rp_ctx {
    rp_doc *doc;
    const rp_options *opt;
    rp_error *err;
    int failed; /* first export error; reported at the end */
    int nfig;
    int dry;                /* layout pass: no file, no figure export */
    rp_toc toc[RP_MAX_TOC]; /* sections as laid out by this pass */
    int ntoc;
    const rp_toc *prev; /* the layout pass's sections, for the contents page */
    int nprev;
    const rp_pub *pub;                /* the papers' numbers, or NULL */
    rp_finding find[RP_MAX_FINDINGS]; /* found by this pass */
    int nfind;
    const rp_finding *prevf; /* the layout pass's findings, for the Findings page */
    int nprevf;
} rp_ctx;

/* Record a finding (area, level) and, for notes and flags, print it on the
 * current page in a framed box. */
void rpi_flag(rp_ctx *c, const char *area, int level, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Case k of c->pub against the papers, for the Findings page: how many
 * quantities are outside their tolerance and the worst deviation (area: the
 * Findings row's area; lead: NULL, or words before the text). */
void rpi_pub_case_flag(rp_ctx *c, int k, const char *area, const char *lead);
/* The Findings page (one page, from the layout pass). */
void rpi_findings_page(rp_ctx *c, const char *intro);

/* Lay the document out once (dry), then write it with a contents page that
 * knows every section's page. body draws everything after rpi_begin. */
typedef void (*rpi_body_fn)(rp_ctx *c, void *arg);
int rpi_two_pass(const rp_options *opt, const char *title, rp_error *err, rpi_body_fn body,
                 void *arg, const rp_pub *pub);
/* Draw a figure into the document (h <= 0: rest of the page), export it when
 * --figures is set, free it. */
void rpi_emit(rp_ctx *c, rp_fig *f, const char *name, double h, const char *caption);
void rpi_note(rp_ctx *c, const char *text);
void rpi_section(rp_ctx *c, const char *title);    /* new page + level-0 bookmark */
void rpi_subsection(rp_ctx *c, const char *title); /* heading + level-1 bookmark */
/* Title page, then the Findings page and the contents page. */
void rpi_title_page(rp_ctx *c, const char *title, const char *subtitle, rp_run *runs, size_t n,
                    const char *findings_intro);
/* Findings of one run (not a hop, on its side, obstacle touched), or "hops". */
void rpi_run_findings(rp_ctx *c, const rp_run *r);
void rpi_param_tables(rp_ctx *c, rp_run *runs, size_t n);
/* One table of the scenes side by side: the keys that differ, by section,
 * and one line for the rest. */
void rpi_param_compare(rp_ctx *c, rp_run *const *runs, size_t n);
/* What the rotor runs: a speed table or a pulse list, else speed_rpm and
 * pulse_s ("2460-2470", "10 (table)"). */
void rpi_effective_rotor(const rp_json *p, char *speed, size_t scap, char *pulse, size_t pcap);
void rpi_summary_table(rp_ctx *c, rp_run *const *runs, size_t n);
/* A hop's figure of merit by summary key, or derived (docs/reports.md):
 * t_max_altitude_after_on_s, t_peak_thrust_after_on_s, max_body_u_powered_mps,
 * max_body_u_mps, min_body_u_mps, body_u_touchdown_mps, max_heading_speed_mps. */
double rpi_fom(const rp_run *r, const rp_json *hop, const char *key);
/* The time window of a run's histories: power-on (t = 0 on the axes), and
 * the end of the crop (last touchdown + 1 s of rest, or the data's end). */
void rpi_time_window(const rp_run *r, double *ton, double *tend);
/* 3-D path + altitude/cross range, then the eight time histories. */
void rpi_trajectories(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag, const char *what);
/* A shaped trajectory: its flags and the path with its obstacles. */
void rpi_shaping(rp_ctx *c, rp_run *r, const char *tag);
/* The control histories (rotor speed, IM angles) of shaped runs on one page. */
void rpi_shaping_controls(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag);
void rpi_keyframes(rp_ctx *c, rp_run *const *runs, size_t n);
/* The report's time: opt->time_s when fixed, else now (-1 for rp_pdf_set_time). */
long long rpi_time(const rp_options *opt);
const char *rpi_date(const rp_options *opt, char *buf, size_t cap);

#endif
