/* rg_suite.h - `rotochute regress`: runs the contact scenes, compares them
 * with their goldens, writes the failure pictures, the summary (PDF,
 * summary.json, junit.xml) and, with update, re-blesses the goldens
 * (docs/regress.md).  A client of the engine, the renderer and the reports
 * layer. */
#ifndef RG_SUITE_H
#define RG_SUITE_H

#include <stddef.h>

#include "rg_image.h"
#include "rg_trace.h"

#define RG_MAX_SCENES 64
#define RG_MAX_SETS 64
#define RG_PATH 1024

typedef struct rg_suite_opts {
    const char *scenes_dir; /* default: the source tree's scenes/contact */
    const char *golden_dir; /* default: tests/golden/contact */
    const char *out_dir;    /* default: out/regress */
    const char *only[RG_MAX_SCENES];
    int n_only;
    const char *sets[RG_MAX_SETS]; /* KEY=VALUE, applied to every scene */
    int n_sets;
    int update;
    int jobs;
    int clips; /* MP4 of each failing scene's contact window */
    int quiet;
    long long time_s;       /* summary.pdf's date (s since 1970); < 0: now (the CLI
                             * passes SOURCE_DATE_EPOCH) */
    const char *assets_dir; /* the hull assets, for the engine's runs and the renderer
                             * (rc_run_options and rc_render_opts.assets_dir); NULL =
                             * the build's */
} rg_suite_opts;

void rg_suite_opts_init(rg_suite_opts *o);

enum rg_status { RG_PASS = 0, RG_FAIL, RG_ERROR, RG_UPDATED };

/* one failed check, as the summaries list it */
typedef struct rg_failure {
    char kind[8];   /* "event", "trace", "image" */
    char what[96];  /* "max_penetration value", "normal_N", "contact@touchdown" */
    char text[320]; /* one line: expected, actual, allowed, by how much */
} rg_failure;

typedef struct rg_image_outcome {
    rg_image_spec spec;
    int found, pass;
    double t_actual; /* the time drawn: the first snapshot at or after the event */
    rg_image_result r;
    char note[256];
    char expected[RG_PATH], actual[RG_PATH], diff[RG_PATH]; /* written on failure */
} rg_image_outcome;

typedef struct rg_scene_result {
    char name[RG_NAME];
    int status;
    char error[2048];
    int have_golden;
    rg_trace_result tr;
    int n_images;
    rg_image_outcome img[RG_MAX_IMAGES];
    int n_fail;
    rg_failure *fail;   /* n_fail */
    char plot[RG_PATH]; /* trace plot PNG, "" when none */
    char clip[RG_PATH]; /* MP4, "" when none */
    char *moved;        /* --update: what changed, text */
    double seconds;
} rg_scene_result;

/* Runs the suite.  Returns the exit status: 0 all pass (or updated), 1 a
 * regression or a runtime failure, 2 bad input (msg in err, nothing run). */
int rg_suite_run(const rg_suite_opts *o, char *err, size_t errlen);

/* summaries (rg_report.c), into out_dir; 0 or -1 with err */
int rg_write_summary_json(const char *path, const rg_scene_result *r, int n, int update, char *err,
                          size_t errlen);
int rg_write_junit(const char *path, const rg_scene_result *r, int n, char *err, size_t errlen);
int rg_write_pdf(const char *path, const rg_scene_result *r, int n, int update, long long time_s,
                 int *pages, char *err, size_t errlen);
/* trace plot of the failed quantities (expected, actual, tolerance band) */
int rg_plot_traces(const char *png, const rg_golden *g, const rc_trace_row *rows, size_t n,
                   const rg_trace_result *tr, char *err, size_t errlen);

#endif
