/*
 * studies.h - trade studies on top of the engine API (librc_studies).
 *
 * A study file (docs/studies.md) names a base scene, fixed overrides, swept
 * keys (ranges, lists, zipped lists) and optional post-processing (derived
 * optima, dispersion ellipses, a break-even root search).  rc_sweep_run()
 * expands the cases in a fixed order, runs them on N threads (and over MPI
 * ranks), reuses a content-addressed cache and writes results.csv whose bytes
 * do not depend on N.
 */
#ifndef RC_STUDIES_H
#define RC_STUDIES_H

#include <stddef.h>
#include <stdio.h>
#include "rotochute.h"

typedef struct rc_study rc_study;

/* Load and validate a study file.  NULL with *err (RC_ERR_INPUT, one line
 * "file:line: key: problem; expected ...") on bad input. */
rc_study *rc_study_load(const char *path, rc_error *err);
void rc_study_free(rc_study *st);

const char *rc_study_name(const rc_study *st);
size_t rc_study_n_cases(const rc_study *st);
size_t rc_study_n_keys(const rc_study *st);
const char *rc_study_key(const rc_study *st, size_t k);
/* Value text (YAML flow syntax) of swept key k in case c. */
const char *rc_study_value(const rc_study *st, size_t c, size_t k);
/* A fresh scene for case c (base + set + swept values); NULL with *err. */
rc_scene *rc_study_case_scene(const rc_study *st, size_t c, rc_error *err);

/* Result columns: rc_summary_fields() then a few whole-run figures. */
size_t rc_result_n_columns(void);
const char *rc_result_column(size_t i);

typedef struct rc_case_result {
    int done;     /* 0 until computed */
    int code;     /* RC_OK or RC_ERR_* */
    int cached;   /* taken from the cache */
    char *error;  /* malloc'd message when code != RC_OK */
    double *vals; /* rc_result_n_columns() values when code == RC_OK */
} rc_case_result;

/* rc_run, but a run without files starts from the state at the end of the
 * first settle of an earlier scene with the same rc_settle_key, kept per
 * process, and keeps its own for the next (settle_share.c): the same bytes.
 * rc_settle_share_enable(0) turns the sharing off (`sweep --no-shared-settle`). */
int rc_run_shared(const rc_scene *sc, const rc_run_options *opt, rc_summary *sum, rc_error *err);
void rc_settle_share_enable(int on);

/* Evaluate one scene with the cache in cache_dir (NULL: no cache);
 * assets_dir as rc_run_options.assets_dir (NULL: the build's). */
int rc_eval_scene(const rc_scene *sc, const char *cache_dir, const char *assets_dir,
                  rc_case_result *res);
void rc_case_result_clear(rc_case_result *r);
/* Value of named column in a result; NAN when missing / error. */
double rc_result_get(const rc_case_result *r, const char *column);

typedef struct rc_sweep_options {
    int jobs;               /* threads per process (>= 1) */
    const char *out_dir;    /* results.csv and friends; cache under out_dir/cache */
    int use_cache;          /* 1: read and write the cache */
    long max_new;           /* > 0: stop (exit status 1) after that many new cases (tests) */
    int progress;           /* -1 none, 0 auto (bar on a TTY, lines otherwise), 1 lines */
    const char *assets_dir; /* rc_run_options.assets_dir of every case (NULL: the build's) */
    int mpi;                /* 1: started by mpirun (the caller looks: OMPI_COMM_WORLD_SIZE,
                           * PMI_SIZE, PMIX_RANK); the cases are shared over the ranks */
} rc_sweep_options;

/* Run the whole study: results.csv, then derived.csv / ellipses.csv /
 * breakeven.csv when the study asks for them.  Returns RC_OK (case errors
 * are rows, not failures), RC_ERR_INPUT, or RC_ERR_RUNTIME. */
int rc_sweep_run(const rc_study *st, const rc_sweep_options *opt, rc_error *err);

/* Call once before exit after rc_sweep_run (finalises MPI when it was used). */
void rc_studies_finalize(void);

/* Small helpers shared with the tests. */
void rc_csv_write_field(FILE *f, const char *s); /* quoted when it must be */
/* The hash of the engine version and the resolved parameters (32 hex
 * digits, malloc'd; NULL: no memory); the cache's key adds the hull file's
 * bytes (docs/studies.md "Cache and resume"). */
char *rc_hash_scene(const rc_scene *sc);
/* The 128-bit hash of the text a then the text b (32 hex digits and a NUL
 * into out): the sweep cache's names; `rotochute report` keys its
 * validation table with it. */
void rc_hash_text(const char *a, const char *b, char out[33]);
/* "HASH-LENGTH" of the bytes of the file PATH (rc_hash_text of its text and
 * its length in bytes), or "missing" when it cannot be read: how the sweep
 * cache and the report's keys name an input file's contents. */
void rc_hash_file(const char *path, char *val, size_t cap);
/* What a run's outputs depend on: the engine version line, then the
 * canonical scene (rc_scene_canonical). Two scenes with the same identity
 * give the same bytes: the sweep's cache entries (named by its hash) and the
 * run folders of `rotochute report` (WORK/NAME/scene.canonical) are keyed on
 * it. malloc'd; NULL when memory is short. */
char *rc_run_identity(const rc_scene *sc);

#endif
