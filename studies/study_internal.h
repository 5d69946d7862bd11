/* study_internal.h - the parsed study, shared by the parser and the runner. */
#ifndef RC_STUDY_INTERNAL_H
#define RC_STUDY_INTERNAL_H

#include "studies.h"

typedef struct rc_kv {
    char *key;
    char *value; /* YAML flow text */
} rc_kv;

typedef struct rc_derived_spec {
    char *name;
    int maximise;   /* 1 argmax, 0 argmin */
    char *quantity; /* result column */
    size_t over;    /* swept key index */
    size_t n_per;
    size_t *per; /* swept key indices */
} rc_derived_spec;

typedef struct rc_ellipse_spec {
    char *name;  /* output file stem: DIR/<name>.csv */
    size_t per;  /* swept key index */
    char *x, *y; /* result columns */
} rc_ellipse_spec;
#define RC_MAX_ELLIPSES 4

typedef struct rc_breakeven_spec {
    int enabled;
    char *per_key; /* scene key, e.g. vehicle.im_mass_g */
    char *column;  /* CSV column name for it, e.g. im_mass_g */
    size_t n_values;
    char **values;
    char *wind_key;    /* the key searched, e.g. wind.speed_mps */
    char *wind_column; /* e.g. head_wind_mps */
    size_t n_set;
    rc_kv *set;     /* extra overrides (wind.azimuth_deg: 180) */
    char *quantity; /* result column driven to zero, e.g. range_m */
    double lo, hi, tol;
    int max_iter;
} rc_breakeven_spec;

struct rc_study {
    char *path;
    char *name;
    rc_scene *base; /* base scene with `set:` applied */
    size_t n_keys;
    char **keys;
    size_t *key_axis; /* axis of each key */
    char ***values;   /* values[k][i], i < axis_len[key_axis[k]] */
    size_t n_axes;
    size_t *axis_len;
    size_t n_cases;
    size_t n_collect;
    char **collect;
    size_t n_derived;
    rc_derived_spec *derived;
    rc_ellipse_spec ellipse[RC_MAX_ELLIPSES];
    size_t n_ellipses;
    rc_breakeven_spec breakeven;
};

/* index of a swept value along its axis for case c */
size_t rc_study_axis_index(const rc_study *st, size_t c, size_t axis);
/* column index by name, or (size_t)-1 */
size_t rc_result_column_index(const char *name);

#endif
