/* rp_report.h - the design-review PDF: public entry points of rc_reports.
 *
 * The reports layer reads files only: run directories (summary.json,
 * history.csv, snapshots.rcs header, keyframes/\*.png), sweep results
 * (results.csv, ellipses.csv, breakeven.csv) and the validation table.
 * It never links the engine; the command line (cli/cmd_report.c) runs what
 * is missing and passes the directories in.  See docs/reports.md. */
#ifndef RP_REPORT_H
#define RP_REPORT_H

#include <stddef.h>
#include "rp_util.h"

typedef struct rp_options {
    const char *out_pdf;     /* written as OUT.part, renamed when complete */
    const char *figures_dir; /* NULL: no per-figure export */
    const char *formats;     /* comma list of pdf,svg,png (NULL: "pdf,svg,png") */
    const char *version;     /* program version for the title page */
    const char *command;     /* command line shown on the title page, or NULL */
    const char *notes;       /* extra lines for the title page (what was skipped), or NULL */
    int no_keyframes;        /* leave the key-frame images out */
    /* scene reports: per run directory, the folder of its key frames instead
     * of RUN/keyframes (NULL, or NULL entries: RUN/keyframes) */
    const char *const *keyframe_dirs;
    /* scene reports: the papers' numbers (`rotochute validate`'s
     * validation.csv, its case folders beside it), or NULL: a run that is
     * one of its cases gets them beside the model's, the others say that
     * they have no published counterpart */
    const char *validation_csv;
    const char *build;   /* "commit ..., built ..." for the title page, or NULL */
    const char *machine; /* the machine the report was made on, or NULL */
    int *pages_written;  /* out: the page count of the PDF written, or NULL */
    /* fixed_time: date the PDF and its title page time_s (seconds since
     * 1970; the command line passes SOURCE_DATE_EPOCH) instead of now, so
     * the same inputs give the same bytes */
    int fixed_time;
    long long time_s;
} rp_options;

/* `rotochute report SCENE...`: one report over the given run directories
 * (system 1 solid, system 2 dashed, ... in the order given). */
int rp_report_scenes(const rp_options *opt, const char *const *run_dirs, size_t n, rp_error *err);
/* A run directory read as rp_report_scenes reads it (summary.json,
 * history.csv and its columns, the snapshot header), then let go: 0, or -1
 * with *err, so that a bad one is refused before any work. */
int rp_run_check(const char *dir, rp_error *err);

/* `rotochute report paper`: every input optional (NULL: the section says so
 * and names the note); a path that is given must exist and parse. */
typedef struct rp_paper_inputs {
    const char *system1, *system2, *jgcd_validation, *hop_sequence; /* run dirs */
    const char *shaping_around, *shaping_over;                      /* run dirs */
    const char *c2_results, *c3_results, *c4_results, *c5_results, *c7_results;
    const char *c5_ellipses, *c5_breakeven;
    const char *c2_uncertainty; /* the c2_uncertainty study's derived.csv: the C2 band */
    const char *validation_csv;
} rp_paper_inputs;

int rp_report_paper(const rp_options *opt, const rp_paper_inputs *in, rp_error *err);

#endif
