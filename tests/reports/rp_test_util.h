/* rp_test_util.h - helpers for the reports tests: image comparison with
 * golden PNGs (RC_BLESS=1 rewrites them) and synthetic run directories. */
#ifndef RP_TEST_UTIL_H
#define RP_TEST_UTIL_H

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "snapshot.h"

/* Compare an image surface with golden/NAME.png exactly. Returns the number
 * of differing pixels (0: match); -1 when the golden is missing. With
 * RC_BLESS=1 the golden is (re)written and 0 returned. A mismatch leaves
 * RP_TEST_TMP/NAME.out.png for inspection. */
static inline long rp_golden_compare(cairo_surface_t *img, const char *name)
{
    char gold[4096], out[4096];
    snprintf(gold, sizeof gold, "%s/%s.png", RP_GOLDEN_DIR, name);
    snprintf(out, sizeof out, "%s/%s.out.png", RP_TEST_TMP, name);
    cairo_surface_flush(img);
    const char *bless = getenv("RC_BLESS");
    if (bless && !strcmp(bless, "1")) {
        cairo_surface_write_to_png(img, gold);
        fprintf(stderr, "blessed %s\n", gold);
        return 0;
    }
    cairo_surface_t *ref = cairo_image_surface_create_from_png(gold);
    if (cairo_surface_status(ref) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(ref);
        cairo_surface_write_to_png(img, out);
        fprintf(stderr, "%s: missing golden (RC_BLESS=1 writes it); actual in %s\n", gold, out);
        return -1;
    }
    int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    if (w != cairo_image_surface_get_width(ref) || h != cairo_image_surface_get_height(ref)) {
        cairo_surface_destroy(ref);
        cairo_surface_write_to_png(img, out);
        return (long)w * h;
    }
    /* compare through a common format: the PNG loader gives RGB24 or ARGB32 */
    cairo_surface_t *a = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_surface_t *b = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_t *ca = cairo_create(a), *cb = cairo_create(b);
    cairo_set_source_surface(ca, img, 0, 0);
    cairo_paint(ca);
    cairo_set_source_surface(cb, ref, 0, 0);
    cairo_paint(cb);
    cairo_destroy(ca);
    cairo_destroy(cb);
    cairo_surface_flush(a);
    cairo_surface_flush(b);
    long diff = 0;
    int sa = cairo_image_surface_get_stride(a), sb = cairo_image_surface_get_stride(b);
    const unsigned char *pa = cairo_image_surface_get_data(a),
                        *pb = cairo_image_surface_get_data(b);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (memcmp(pa + (size_t)y * (size_t)sa + 4 * (size_t)x,
                       pb + (size_t)y * (size_t)sb + 4 * (size_t)x, 4))
                diff++;
    cairo_surface_destroy(a);
    cairo_surface_destroy(b);
    cairo_surface_destroy(ref);
    if (diff) {
        cairo_surface_write_to_png(img, out);
        fprintf(stderr, "%s: %ld pixels differ; actual in %s (RC_BLESS=1 to accept)\n", gold, diff,
                out);
    }
    return diff;
}

/* A file of the test's scratch folder dir opened for writing (the test
 * stops when it cannot be). */
static inline FILE *rp_test_create(const char *dir, const char *rel)
{
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", dir, rel);
    FILE *fp = fopen(p, "w");
    if (!fp) {
        perror(p);
        abort();
    }
    return fp;
}

/* The file run/file of a run folder under dir opened for writing; the
 * folder is made when file is summary.json (the first one written). */
static inline FILE *rp_test_run_file(const char *dir, const char *run, const char *file)
{
    char rel[512];
    if (!strcmp(file, "summary.json")) {
        char d[2400];
        snprintf(d, sizeof d, "%.2100s/%.250s", dir, run);
        mkdir(d, 0777);
    }
    snprintf(rel, sizeof rel, "%.250s/%.250s", run, file);
    return rp_test_create(dir, rel);
}

/* A C5 results file: landing points on ellipses about (cx, 0), semi-axes
 * ax w and ay w at wind speed 0.5 w (w = 1..nw), every 30 deg of azimuth. */
static inline void rp_test_wind_points(FILE *fp, int nw, double cx, double ax, double ay)
{
    fprintf(fp, "case,wind.speed_mps,wind.azimuth_deg,status,error,range_m,cross_range_m\n");
    int k = 0;
    for (int w = 1; w <= nw; w++)
        for (int az = 0; az < 360; az += 30, k++) {
            double a = az * 3.14159265358979 / 180;
            fprintf(fp, "%d,%g,%d,ok,,%g,%g\n", k, 0.5 * w, az, cx + ax * w * cos(a),
                    ay * w * sin(a));
        }
}

/* The C5 ellipses file that goes with rp_test_wind_points(fp, nw, cx, ax,
 * ay): one fitted ellipse per wind speed, residual[w - 1] its residual. */
static inline void rp_test_wind_ellipses(FILE *fp, int nw, double cx, double ax, double ay,
                                         const double *residual)
{
    fprintf(fp, "wind_speed_mps,n_points,center_x_m,center_y_m,semi_major_m,semi_minor_m,"
                "angle_deg,residual_m\n");
    for (int w = 1; w <= nw; w++)
        fprintf(fp, "%g,12,%g,0,%g,%g,0,%g\n", 0.5 * w, cx, ax * w, ay * w, residual[w - 1]);
}

static inline cairo_surface_t *rp_test_canvas(int w, int h, cairo_t **cr)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    *cr = cairo_create(s);
    cairo_set_source_rgb(*cr, 1, 1, 1);
    cairo_paint(*cr);
    return s;
}

/* Writes a valid snapshot stream at path through the one writer: the
 * vehicle's header fields, the n_obs obstacles given, n_frames frames at rest
 * (240 Hz).  0, or -1 with msg. */
static inline int rp_test_snapshots(const char *path, const char *name, const rc_snap_obstacle *obs,
                                    uint32_t n_obs, int n_frames, char *msg, size_t n)
{
    rc_snap_header h;
    memset(&h, 0, sizeof h);
    snprintf(h.scene_name, sizeof h.scene_name, "%s", name);
    h.rate_hz = 240;
    h.dt_s = 0.002;
    h.vehicle_height_m = 0.254;
    h.cage_diameter_m = 0.248;
    h.rotor_radius_m = 0.106;
    h.gravity_mps2 = 9.80665;
    h.n_obstacles = n_obs;
    if (n_obs)
        memcpy(h.obstacles, obs, n_obs * sizeof *obs);
    rc_snap_writer *w = rc_snap_writer_open(path, &h, msg, n);
    if (!w)
        return -1;
    for (int i = 0; i < n_frames; i++) {
        rc_snap_frame f;
        memset(&f, 0, sizeof f);
        f.t_s = i / 240.0;
        f.quat[0] = 1;
        f.cg_m[2] = -0.05;
        if (rc_snap_writer_frame(w, &f)) {
            rc_snap_writer_close(w, 0, msg, n);
            snprintf(msg, n, "%.200s: cannot write frame %d", path, i);
            return -1;
        }
    }
    return rc_snap_writer_close(w, 1, msg, n) ? -1 : 0;
}

/* dir/run/snapshots.rcs: one frame at rest with the one obstacle obs (the
 * test stops when it cannot be written). */
static inline void rp_test_run_obstacle(const char *dir, const char *run,
                                        const rc_snap_obstacle *obs)
{
    char rcs[4200], msg[512];
    snprintf(rcs, sizeof rcs, "%s/%s/snapshots.rcs", dir, run);
    if (rp_test_snapshots(rcs, run, obs, 1, 1, msg, sizeof msg)) {
        fprintf(stderr, "%s\n", msg);
        abort();
    }
}

#endif
