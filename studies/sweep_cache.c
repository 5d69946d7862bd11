/*
 * sweep_cache.c - one case's result and the content-addressed cache.
 *
 * A result is the row of rc_result_column() values of a finished run (or its
 * error). The cache keeps one file per scene under DIR/cache, named by a
 * hash of the engine version, the canonical scene and the hull file's bytes
 * (keyed_text); the file ends with that text itself, so a hash collision
 * reads as a miss.
 */
#include "sweep_internal.h"
#include "rc_base.h"
#include "rc_sb.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define NO_INDEX ((size_t)-1)

/* 128-bit content hash (two independent 64-bit FNV-1a/mix streams); 33
 * bytes of out. */
void rc_hash_text(const char *a, const char *b, char out[33])
{
    uint64_t h1 = 0xcbf29ce484222325ULL, h2 = 0x84222325cbf29ce4ULL;
    const char *parts[2] = {a, b};
    for (int p = 0; p < 2; p++) {
        for (const unsigned char *c = (const unsigned char *)parts[p]; *c; c++) {
            h1 = (h1 ^ *c) * 0x100000001b3ULL;
            h2 = (h2 ^ *c) * 0x9e3779b97f4a7c15ULL;
            h2 ^= h2 >> 29;
        }
        h1 = (h1 ^ 0xff) * 0x100000001b3ULL;
        h2 = (h2 ^ 0xff) * 0x9e3779b97f4a7c15ULL;
    }
    h2 ^= h1 >> 31;
    h2 *= 0xbf58476d1ce4e5b9ULL;
    h2 ^= h2 >> 27;
    snprintf(out, 33, "%016llx%016llx", (unsigned long long)h1, (unsigned long long)h2);
}

static void engine_tag(char *ver, size_t n)
{
    snprintf(ver, n, "rotochute engine_version %d\n", RC_ENGINE_VERSION);
}

char *rc_hash_scene(const rc_scene *sc)
{
    /* no text, no key: hashing "" would give every such scene the same one */
    char *canon = rc_scene_canonical(sc), ver[96], *h = canon ? malloc(33) : NULL;
    engine_tag(ver, sizeof ver);
    if (h)
        rc_hash_text(ver, canon, h);
    free(canon);
    return h;
}

char *rc_run_identity(const rc_scene *sc)
{
    char *canon = rc_scene_canonical(sc), ver[96];
    if (!canon)
        return NULL;
    engine_tag(ver, sizeof ver);
    size_t nv = strlen(ver), nc = strlen(canon);
    char *id = malloc(nv + nc + 1);
    if (id) {
        memcpy(id, ver, nv);
        memcpy(id + nv, canon, nc + 1);
    }
    free(canon);
    return id;
}

void rc_case_result_clear(rc_case_result *r)
{
    free(r->error);
    free(r->vals);
    memset(r, 0, sizeof *r);
}

double rc_result_get(const rc_case_result *r, const char *column)
{
    size_t i = rc_result_column_index(column);
    if (i == NO_INDEX || r->code != RC_OK || !r->vals)
        return NAN;
    return r->vals[i];
}

int rc_case_result_nomem(rc_case_result *r)
{
    free(r->vals);
    free(r->error);
    memset(r, 0, sizeof *r);
    r->done = 1;
    r->code = RC_ERR_RUNTIME;
    return RC_ERR_RUNTIME;
}

int rc_case_result_fail(rc_case_result *r, int code, const char *msg)
{
    memset(r, 0, sizeof *r);
    r->done = 1;
    r->code = code ? code : RC_ERR_RUNTIME;
    r->error = strdup(msg && msg[0] ? msg : "simulation failed");
    return r->error ? r->code : rc_case_result_nomem(r);
}

int rc_case_result_oom(const rc_case_result *r)
{
    return r->done && r->code != RC_OK && !r->error;
}

static void fill_vals(const rc_summary *sum, double *v)
{
    size_t nf;
    const rc_summary_field *f = rc_summary_fields(&nf);
    const char *hop = (const char *)&sum->hop[0];
    for (size_t i = 0; i < nf; i++) {
        if (f[i].is_int) {
            int iv;
            memcpy(&iv, hop + f[i].offset, sizeof iv);
            v[i] = (double)iv;
        } else {
            memcpy(&v[i], hop + f[i].offset, sizeof v[i]);
        }
    }
    v[nf + 0] = (double)sum->n_hops;
    v[nf + 1] = (double)sum->steps;
    v[nf + 2] = sum->sim_time_s;
    v[nf + 3] = sum->min_obstacle_clearance_m;
    v[nf + 4] = (double)sum->obstacle_contact;
}

/* A whole file as text; NULL when it is missing, empty or memory is short. */
static char *slurp(const char *file)
{
    FILE *f = fopen(file, "rb");
    if (!f)
        return NULL;
    rc_sb b = {0};
    int bad = rc_sb_read(&b, f) < 0;
    fclose(f);
    if (bad || b.n == 0) {
        rc_sb_free(&b);
        return NULL;
    }
    return rc_sb_take(&b);
}

/* One "name value" line of an entry into *res (vals allocated once "code 0"
 * is read). Returns -1 when memory is short. */
static int cache_line(char *line, rc_case_result *res, size_t *seen)
{
    char *sp = strchr(line, ' ');
    if (!sp)
        return 0;
    *sp = '\0';
    const char *k = line, *v = sp + 1;
    if (strcmp(k, "code") == 0) {
        res->code = atoi(v);
        if (res->code == RC_OK && !res->vals &&
            !(res->vals = calloc(rc_result_n_columns(), sizeof *res->vals)))
            return -1;
    } else if (strcmp(k, "error") == 0) {
        free(res->error);
        if (!(res->error = strdup(v)))
            return -1;
    } else if (res->vals) {
        size_t i = rc_result_column_index(k);
        if (i != NO_INDEX) {
            res->vals[i] = strtod(v, NULL);
            (*seen)++;
        }
    }
    return 0;
}

/* Cache entry: text, one "name value" per line, values as C99 hex floats
 * (exact), the canonical scene at the end to rule out hash collisions.
 * 0 and *res filled, or -1 (a miss: the case is run). */
static int cache_read(const char *file, const char *canon, rc_case_result *res)
{
    char *buf = slurp(file);
    if (!buf)
        return -1;
    rc_case_result r = {.code = -1};
    char *canon_at = strstr(buf, "\ncanonical\n");
    int ok = canon_at && strcmp(canon_at + 11, canon) == 0 &&
             strncmp(buf, "rotochute-cache 1\n", 18) == 0;
    size_t seen = 0;
    if (ok) {
        *canon_at = '\0';
        for (char *line = buf + 18; ok && *line;) {
            char *nl = strchr(line, '\n');
            if (nl)
                *nl = '\0';
            ok = cache_line(line, &r, &seen) == 0;
            line = nl ? nl + 1 : line + strlen(line);
        }
    }
    free(buf);
    ok = ok && ((r.code == RC_OK && seen == rc_result_n_columns()) || (r.code > 0 && r.error));
    if (!ok) {
        rc_case_result_clear(&r);
        return -1;
    }
    if (r.code != RC_OK) {
        free(r.vals);
        r.vals = NULL;
    } else {
        free(r.error);
        r.error = NULL;
    }
    r.cached = 1;
    r.done = 1;
    *res = r;
    return 0;
}

static void cache_write(const char *file, const char *canon, const rc_case_result *res)
{
    /* an entry is committed whole or not at all; the reader checks the
     * header and the canonical scene, so a lost entry is only recomputed */
    rc_out *out = rc_out_open(file, RC_OUT_NOSYNC, NULL, 0);
    if (!out)
        return;
    FILE *f = rc_out_fp(out);
    fprintf(f, "rotochute-cache 1\ncode %d\n", res->code);
    if (res->code != RC_OK) {
        fputs("error ", f);
        for (const char *c = res->error; *c; c++)
            fputc(*c == '\n' ? ' ' : *c, f);
        fputc('\n', f);
    } else {
        size_t nc = rc_result_n_columns();
        for (size_t i = 0; i < nc; i++)
            fprintf(f, "%s %a\n", rc_result_column(i), res->vals[i]);
    }
    fprintf(f, "canonical\n%s", canon);
    rc_out_commit(out, NULL, 0);
}

/* Run sc without files into *res. */
static int run_case(const rc_scene *sc, const char *assets_dir, rc_case_result *res)
{
    rc_summary sum;
    memset(&sum, 0, sizeof sum);
    rc_error err = {0};
    rc_run_options opt = {0};
    opt.quiet = 1;
    opt.assets_dir = assets_dir;
    int rc = rc_run_shared(sc, &opt, &sum, &err);
    if (rc != RC_OK)
        return rc_case_result_fail(res, rc, err.msg);
    memset(res, 0, sizeof *res);
    res->done = 1;
    res->vals = calloc(rc_result_n_columns(), sizeof *res->vals);
    if (!res->vals)
        return rc_case_result_nomem(res); /* never cached */
    fill_vals(&sum, res->vals);
    return RC_OK;
}

void rc_hash_file(const char *path, char *val, size_t cap)
{
    FILE *f = fopen(path, "rb");
    rc_sb b = {0};
    char h[33];
    int bad = !f || rc_sb_read(&b, f) < 0;
    if (f)
        fclose(f);
    if (bad)
        snprintf(val, cap, "missing");
    else {
        rc_hash_text(b.s ? b.s : "", "", h); /* text: a NUL would end it, the length counts */
        snprintf(val, cap, "%s-%zu", h, b.n);
    }
    rc_sb_free(&b);
}

/* What an entry is keyed on: the canonical scene, then "hull HASH-LENGTH"
 * of the contact hull file the case flies (or "hull missing"), so that
 * another hull (vehicle.hull's file edited, another assets folder) is
 * another entry. malloc'd; NULL when memory is short. */
static char *keyed_text(const rc_scene *sc, const char *assets_dir)
{
    char *canon = rc_scene_canonical(sc), path[2048], line[80];
    if (!canon)
        return NULL;
    rc_scene_hull_path(sc, assets_dir, path, sizeof path);
    int k = snprintf(line, sizeof line, "hull ");
    rc_hash_file(path, line + k, sizeof line - (size_t)k - 1);
    strcat(line, "\n");
    size_t nc = strlen(canon), nl = strlen(line);
    char *t = realloc(canon, nc + nl + 1);
    if (!t) {
        free(canon);
        return NULL;
    }
    memcpy(t + nc, line, nl + 1);
    return t;
}

int rc_eval_scene(const rc_scene *sc, const char *cache_dir, const char *assets_dir,
                  rc_case_result *res)
{
    memset(res, 0, sizeof *res);
    if (!cache_dir) /* no canonical text and no hash: they only name the entry */
        return run_case(sc, assets_dir, res);
    char *canon = keyed_text(sc, assets_dir);
    if (!canon)
        return rc_case_result_nomem(res);
    char ver[96], h[33], file[4200];
    engine_tag(ver, sizeof ver);
    rc_hash_text(ver, canon, h);
    snprintf(file, sizeof file, "%s/%s.sum", cache_dir, h);
    if (cache_read(file, canon, res) == 0) {
        free(canon);
        return res->code;
    }
    int rc = run_case(sc, assets_dir, res);
    /* runtime failures (I/O, a missing engine, memory) may be transient: not cached */
    if (rc != RC_ERR_RUNTIME)
        cache_write(file, canon, res);
    free(canon);
    return rc;
}
