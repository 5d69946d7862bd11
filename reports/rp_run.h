/* rp_run.h - one run's output directory as the report reads it:
 * summary.json, history.csv, the snapshot header's obstacles, key frames. */
#ifndef RP_RUN_H
#define RP_RUN_H

#include <stdint.h>
#include "rc_csv.h"
#include "rp_json.h"

#include "snapshot.h"

/* every obstacle a snapshot stream can declare */
#define RP_MAX_OBSTACLES RC_SNAP_MAX_OBSTACLES

typedef struct rp_obstacle {
    uint32_t kind; /* 1 plane, 2 box, 3 vertical cylinder (docs/formats.md) */
    double p[10];
} rp_obstacle;

typedef struct rp_run {
    char *dir;
    char *name;       /* summary "scene", else the directory's basename */
    char *scene_file; /* summary "scene_file" or "" */
    rp_json *summary;
    rc_csv hist;
    int n_obs;
    rp_obstacle obs[RP_MAX_OBSTACLES];
    char **keyframes; /* sorted PNG paths in DIR/keyframes/ (and DIR/contact_sheet.png) */
    size_t n_keyframes;
} rp_run;

/* Loads DIR/summary.json and DIR/history.csv (both required) and, when
 * present, the header of DIR/snapshots.rcs and DIR/keyframes/\*.png. */
int rp_run_load(rp_run *r, const char *dir, rp_error *err);
void rp_run_free(rp_run *r);
/* Take the key frames from DIR (sorted *.png) instead of RUN/keyframes. */
void rp_run_keyframes_from(rp_run *r, const char *dir);
/* History column by name as a malloc'd array of *n rows; NULL when absent. */
double *rp_run_col(const rp_run *r, const char *name, size_t *n);

/* The obstacles declared in a snapshot stream, read through the one snapshot
 * reader (snapshot/snapshot.h). Returns the count (0 when the file is absent),
 * -1 with err on a malformed or truncated stream or more than cap obstacles. */
int rp_read_obstacles(const char *rcs_path, rp_obstacle *obs, int cap, rp_error *err);

#endif
