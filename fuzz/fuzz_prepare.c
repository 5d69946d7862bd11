/* fuzz_prepare.c - `fuzz_prepare DIR` writes what the fuzzers start from and
 * that is better made by the program than kept in the tree:
 *   DIR/scene.dict, DIR/study.dict, DIR/csv.dict, DIR/json.dict  (libFuzzer
 *       dictionaries: every scene key, section and leaf name, the study
 *       schema, the result columns, YAML / CSV / JSON tokens)
 *   DIR/snapshot/ *.rcs  (small valid streams: no contacts, contacts and
 *       obstacles, several blocks, contacts repeated frame after frame) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "model.h"
#include "snapshot.h"
#include "studies.h"

static FILE *open_out(const char *dir, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) {
        perror(path);
        exit(1);
    }
    return fp;
}

static void word(FILE *fp, const char *w)
{
    fputc('"', fp);
    for (const char *c = w; *c; c++) {
        if (*c == '"' || *c == '\\')
            fprintf(fp, "\\%c", *c);
        else if ((unsigned char)*c < 32)
            fprintf(fp, "\\x%02x", (unsigned char)*c);
        else
            fputc(*c, fp);
    }
    fputs("\"\n", fp);
}

static void scene_words(FILE *fp)
{
    size_t n;
    const rc_key *k = rc_schema(&n);
    for (size_t i = 0; i < n; i++) {
        word(fp, k[i].key);
        const char *dot = strchr(k[i].key, '.');
        if (dot) {
            char sect[64];
            snprintf(sect, sizeof sect, "%.*s", (int)(dot - k[i].key), k[i].key);
            word(fp, sect);
            word(fp, dot + 1);
        }
    }
    static const char *const more[] = {
        "include",  "type",          "plane",    "box",     "cylinder", "point_m",
        "normal",   "half_extent_m", "center_m", "half_m",  "x_m",      "y_m",
        "radius_m", "height_m",      "base_z_m", "profile", "powered",  NULL};
    for (int i = 0; more[i]; i++)
        word(fp, more[i]);
}

static void yaml_words(FILE *fp)
{
    static const char *const t[] = {
        ": ",   "- ",    "\n  ",  "[",     "]",           "{",        "}",     ", ", "&a ",
        "*a",   "---\n", "...\n", "? ",    "!!str ",      "!!float ", "\"",    "'",  "|\n",
        ">\n",  "#",     ".inf",  "-.inf", ".nan",        "nan",      "1e308", "-0", "0x10",
        "null", "~",     "true",  "<<: ",  "%YAML 1.1\n", NULL};
    for (int i = 0; t[i]; i++)
        word(fp, t[i]);
}

static void result_words(FILE *fp)
{
    size_t n = rc_result_n_columns();
    for (size_t i = 0; i < n; i++)
        word(fp, rc_result_column(i));
}

/* FRAMES frames of up to CONTACTS contacts (all of them in each frame when
 * REPEAT: the contacts then repeat the previous frame's, the writer's
 * RC_SNAP_SAME_CONTACTS) before OBSTACLES obstacles' header. */
static void write_stream(const char *path, int frames, int contacts, int obstacles, int repeat)
{
    rc_snap_header h;
    memset(&h, 0, sizeof h);
    snprintf(h.scene_name, sizeof h.scene_name, "seed");
    h.rate_hz = 100;
    h.dt_s = 1e-3;
    h.vehicle_height_m = 0.254;
    h.cage_diameter_m = 0.248;
    h.rotor_radius_m = 0.106;
    h.rotor_hub_F_m[2] = 0.127;
    h.im_pivot_F_m[2] = 0.22;
    h.wind_mps[0] = 0.5;
    h.gravity_mps2 = 9.81;
    h.n_obstacles = (uint32_t)obstacles;
    for (int i = 0; i < obstacles; i++) {
        h.obstacles[i].kind = (uint32_t)(1 + i % 3);
        double *p = h.obstacles[i].p;
        p[0] = 2 + i;
        if (i % 3 == 0) { /* plane: point, unit normal, half-extent */
            p[3] = -1;
            p[6] = 3;
        } else if (i % 3 == 1) { /* box: centre, half sizes */
            p[3] = p[4] = p[5] = 0.5;
        } else { /* cylinder: x, y, radius, height */
            p[2] = 0.5;
            p[3] = 1;
        }
    }
    char err[512];
    rc_snap_writer *w = rc_snap_writer_open(path, &h, err, sizeof err);
    if (!w) {
        fprintf(stderr, "%s\n", err);
        exit(1);
    }
    rc_snap_contact c[4];
    memset(c, 0, sizeof c);
    for (int k = 0; k < 4; k++) {
        c[k].point_m[0] = 0.01 * k;
        c[k].normal_N[2] = -0.2;
        c[k].state = (uint32_t)(k % 3);
    }
    for (int i = 0; i < frames; i++) {
        rc_snap_frame f;
        memset(&f, 0, sizeof f);
        f.t_s = 0.01 * i;
        f.cg_m[0] = 0.01 * i;
        f.cg_m[2] = -0.1 - 0.001 * i;
        f.quat[0] = cos(0.01 * i);
        f.quat[2] = sin(0.01 * i);
        f.cg_F_m[2] = 0.19;
        f.im_F_m[2] = 0.22;
        f.rotor_speed_rpm = 3000;
        f.flags = (uint32_t)(i % 4);
        f.hop = (uint32_t)(i / 100);
        f.n_contacts = (uint32_t)(repeat ? contacts : i % (contacts + 1));
        f.contacts = c;
        rc_snap_writer_frame(w, &f);
    }
    if (rc_snap_writer_close(w, 1, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(1);
    }
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: fuzz_prepare DIR\n");
        return 2;
    }
    const char *dir = argv[1];
    FILE *fp = open_out(dir, "scene.dict");
    scene_words(fp);
    yaml_words(fp);
    fclose(fp);
    fp = open_out(dir, "study.dict");
    static const char *const study[] = {"name",
                                        "description",
                                        "base",
                                        "set",
                                        "sweep",
                                        "collect",
                                        "derived",
                                        "ellipses",
                                        "breakeven",
                                        "from",
                                        "to",
                                        "step",
                                        "zip",
                                        "argmax",
                                        "argmin",
                                        "over",
                                        "per",
                                        "x",
                                        "y",
                                        "values",
                                        "search",
                                        "column",
                                        "quantity",
                                        "bracket",
                                        "tol",
                                        "max_iter",
                                        "../system1.yaml",
                                        "../system2.yaml",
                                        NULL};
    for (int i = 0; study[i]; i++)
        word(fp, study[i]);
    scene_words(fp);
    result_words(fp);
    yaml_words(fp);
    fclose(fp);
    fp = open_out(dir, "csv.dict");
    static const char *const csv[] = {",",      "\"",    "\"\"", "\r\n", "\n",   "status",
                                      "ok",     "error", "nan",  "inf",  "-inf", "1e308",
                                      "1e-320", "t_s",   "x_m",  NULL};
    for (int i = 0; csv[i]; i++)
        word(fp, csv[i]);
    result_words(fp);
    fclose(fp);
    fp = open_out(dir, "json.dict");
    static const char *const js[] = {
        "{",     "}",    "[",       "]",         ":",        ",",          "\"",
        "\\\"",  "\\\\", "\\u0000", "\\ud800",   "true",     "false",      "null",
        "1e400", "-0",   "0.5e-3",  "\"scene\"", "\"hops\"", "\"params\"", NULL};
    for (int i = 0; js[i]; i++)
        word(fp, js[i]);
    result_words(fp);
    fclose(fp);
    char sd[1024], path[1100];
    snprintf(sd, sizeof sd, "%s/snapshot", dir);
    mkdir(sd, 0777);
    snprintf(path, sizeof path, "%s/plain.rcs", sd);
    write_stream(path, 3, 0, 0, 0);
    snprintf(path, sizeof path, "%s/contacts.rcs", sd);
    write_stream(path, 6, 3, 3, 0);
    snprintf(path, sizeof path, "%s/blocks.rcs", sd);
    write_stream(path, 300, 1, 1, 0);
    snprintf(path, sizeof path, "%s/same.rcs", sd);
    write_stream(path, 40, 3, 1, 1);
    return 0;
}
