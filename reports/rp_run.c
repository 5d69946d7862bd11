/* rp_run.c - load a run directory for the report. */
#include "rp_run.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const required_cols[] = {"t_s", "x_m", "y_m", "altitude_m"};

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void list_keyframes(rp_run *r)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/keyframes", r->dir);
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
            r->keyframes[r->n_keyframes++] = rp_strdup(full);
        }
        closedir(dp);
        if (r->n_keyframes)
            qsort(r->keyframes, r->n_keyframes, sizeof *r->keyframes, cmp_str);
    }
}

static uint32_t rd_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static double rd_f64(const unsigned char *p)
{
    uint64_t u = 0;
    for (int k = 7; k >= 0; k--)
        u = u << 8 | p[k];
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

int rp_read_obstacles(const char *rcs_path, rp_obstacle *obs, int cap, rp_error *err)
{
    FILE *fp = fopen(rcs_path, "rb");
    if (!fp)
        return 0;
    unsigned char h[212];
    if (fread(h, 1, sizeof h, fp) != sizeof h || memcmp(h, "RCSNAP\r\n", 8) != 0) {
        fclose(fp);
        rp_error_set(err, "%s: not a snapshot stream (bad magic or short header)", rcs_path);
        return -1;
    }
    uint32_t version = rd_u32(h + 8), hsize = rd_u32(h + 12), n = rd_u32(h + 208);
    if (version != 1 || hsize != 212 + 88 * n || n > 64) {
        fclose(fp);
        rp_error_set(err, "%s: unsupported snapshot header (version %u, %u obstacles)", rcs_path,
                     version, n);
        return -1;
    }
    int got = 0;
    for (uint32_t i = 0; i < n; i++) {
        unsigned char o[88];
        if (fread(o, 1, sizeof o, fp) != sizeof o) {
            fclose(fp);
            rp_error_set(err, "%s: truncated obstacle table", rcs_path);
            return -1;
        }
        if (got < cap) {
            obs[got].kind = rd_u32(o);
            for (int k = 0; k < 10; k++)
                obs[got].p[k] = rd_f64(o + 8 + 8 * k);
            got++;
        }
    }
    fclose(fp);
    return got;
}

int rp_run_load(rp_run *r, const char *dir, rp_error *err)
{
    memset(r, 0, sizeof *r);
    r->dir = rp_strdup(dir);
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
    if (rp_table_load(&r->hist, path, err) < 0)
        goto fail;
    if (rp_table_require_numeric(&r->hist, required_cols, 4, err) < 0)
        goto fail;
    const char *nm = rp_json_str(r->summary, "scene", NULL);
    if (!nm) {
        const char *slash = strrchr(dir, '/');
        nm = slash && slash[1] ? slash + 1 : dir;
    }
    r->name = rp_strdup(nm);
    r->scene_file = rp_strdup(rp_json_str(r->summary, "scene_file", ""));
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
    rp_table_free(&r->hist);
    for (size_t i = 0; i < r->n_keyframes; i++)
        free(r->keyframes[i]);
    free(r->keyframes);
    memset(r, 0, sizeof *r);
}

double *rp_run_col(const rp_run *r, const char *name, size_t *n)
{
    int c = rp_table_col(&r->hist, name);
    *n = r->hist.nrows;
    if (c < 0)
        return NULL;
    double *v = malloc((r->hist.nrows + 1) * sizeof *v);
    if (!v)
        return NULL;
    for (size_t i = 0; i < r->hist.nrows; i++)
        v[i] = rp_table_num(&r->hist, i, c);
    return v;
}
