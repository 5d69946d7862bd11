/* rp_run.c - load a run directory for the report. */
#include "rp_run.h"
#include "rp_report.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "snapshot.h"

static const char *const required_cols[] = {"t_s", "x_m", "y_m", "altitude_m"};

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void list_keyframes_in(rp_run *r, const char *path)
{
    DIR *dp = opendir(path);
    size_t cap = 0;
    if (dp) {
        struct dirent *de;
        while ((de = readdir(dp))) {
            size_t n = strlen(de->d_name);
            if (n < 5 || strcmp(de->d_name + n - 4, ".png"))
                continue;
            if (r->n_keyframes == cap) {
                cap = cap ? cap * 2 : 16;
                char **nk = realloc(r->keyframes, cap * sizeof *nk);
                if (!nk)
                    break;
                r->keyframes = nk;
            }
            char full[4352];
            snprintf(full, sizeof full, "%s/%s", path, de->d_name);
            r->keyframes[r->n_keyframes++] = strdup(full);
        }
        closedir(dp);
        if (r->n_keyframes)
            qsort(r->keyframes, r->n_keyframes, sizeof *r->keyframes, cmp_str);
    }
}

int rp_read_obstacles(const char *rcs_path, rp_obstacle *obs, int cap, rp_error *err)
{
    if (access(rcs_path, F_OK) != 0)
        return 0;
    char msg[512];
    rc_snap_reader *rd = rc_snap_reader_open(rcs_path, msg, sizeof msg);
    if (!rd) {
        rp_error_set(err, "%s", msg);
        return -1;
    }
    const rc_snap_header *h = rc_snap_reader_header(rd);
    if (h->n_obstacles > (uint32_t)cap) {
        rp_error_set(err, "%s: %u obstacles; the report draws at most %d", rcs_path, h->n_obstacles,
                     cap);
        rc_snap_reader_close(rd);
        return -1;
    }
    int n = (int)h->n_obstacles;
    for (int i = 0; i < n; i++) {
        obs[i].kind = h->obstacles[i].kind;
        memcpy(obs[i].p, h->obstacles[i].p, sizeof obs[i].p);
    }
    rc_snap_reader_close(rd);
    return n;
}

static void list_keyframes(rp_run *r)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/keyframes", r->dir);
    list_keyframes_in(r, path);
}

void rp_run_keyframes_from(rp_run *r, const char *dir)
{
    for (size_t i = 0; i < r->n_keyframes; i++)
        free(r->keyframes[i]);
    free(r->keyframes);
    r->keyframes = NULL;
    r->n_keyframes = 0;
    list_keyframes_in(r, dir);
}

int rp_run_load(rp_run *r, const char *dir, rp_error *err)
{
    memset(r, 0, sizeof *r);
    r->dir = strdup(dir);
    char path[4096];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    r->summary = rp_json_load(path, err);
    if (!r->summary)
        goto fail;
    if (r->summary->type != RP_JOBJ) {
        rp_error_set(err, "%s: expected a JSON object", path);
        goto fail;
    }
    snprintf(path, sizeof path, "%s/history.csv", dir);
    if (rc_csv_load(&r->hist, path, 0, err->msg, sizeof err->msg) < 0)
        goto fail;
    if (rc_csv_require_numeric(&r->hist, required_cols, 4, err->msg, sizeof err->msg) < 0)
        goto fail;
    const char *nm = rp_json_str(r->summary, "scene", NULL);
    if (!nm) {
        const char *slash = strrchr(dir, '/');
        nm = slash && slash[1] ? slash + 1 : dir;
    }
    r->name = strdup(nm);
    r->scene_file = strdup(rp_json_str(r->summary, "scene_file", ""));
    snprintf(path, sizeof path, "%s/snapshots.rcs", dir);
    int no = rp_read_obstacles(path, r->obs, RP_MAX_OBSTACLES, err);
    if (no < 0)
        goto fail;
    r->n_obs = no;
    list_keyframes(r);
    return 0;
fail:
    rp_run_free(r);
    return -1;
}

void rp_run_free(rp_run *r)
{
    free(r->dir);
    free(r->name);
    free(r->scene_file);
    rp_json_free(r->summary);
    rc_csv_free(&r->hist);
    for (size_t i = 0; i < r->n_keyframes; i++)
        free(r->keyframes[i]);
    free(r->keyframes);
    memset(r, 0, sizeof *r);
}

double *rp_run_col(const rp_run *r, const char *name, size_t *n)
{
    int c = rc_csv_col(&r->hist, name);
    *n = r->hist.nrows;
    if (c < 0)
        return NULL;
    double *v = malloc((r->hist.nrows + 1) * sizeof *v);
    if (!v)
        return NULL;
    for (size_t i = 0; i < r->hist.nrows; i++)
        v[i] = rc_csv_num(&r->hist, i, c);
    return v;
}

int rp_run_check(const char *dir, rp_error *err)
{
    rp_run r;
    if (rp_run_load(&r, dir, err) < 0)
        return -1;
    rp_run_free(&r);
    return 0;
}
