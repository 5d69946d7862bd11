/* rp_fig.c - figures (grids of panels) and their export as PDF, SVG or PNG. */
#include "rp_plot_priv.h"
#include "rc_base.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- figures ------------------------------------------------------------ */
typedef struct panel {
    rp_axes *a2;
    rp_axes3d *a3;
    int span;
} panel;

struct rp_fig {
    int rows, cols;
    char *title;
    panel p[RP_MAX_PANELS];
};

rp_fig *rp_fig_new(int rows, int cols)
{
    if (rows < 1 || cols < 1 || rows * cols > RP_MAX_PANELS)
        return NULL;
    rp_fig *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->rows = rows;
    f->cols = cols;
    return f;
}

void rp_fig_free(rp_fig *f)
{
    if (!f)
        return;
    for (int i = 0; i < RP_MAX_PANELS; i++) {
        rpp_axes_free(f->p[i].a2);
        rpp_axes3d_free(f->p[i].a3);
    }
    free(f->title);
    free(f);
}

void rp_fig_title(rp_fig *f, const char *t)
{
    rpp_set_str(&f->title, t);
}

rp_axes *rp_fig_axes(rp_fig *f, int i)
{
    if (i < 0 || i >= f->rows * f->cols || f->p[i].a3)
        return NULL;
    if (!f->p[i].a2)
        f->p[i].a2 = rpp_axes_new();
    return f->p[i].a2;
}

rp_axes3d *rp_fig_axes3d(rp_fig *f, int i)
{
    if (i < 0 || i >= f->rows * f->cols || f->p[i].a2)
        return NULL;
    if (!f->p[i].a3)
        f->p[i].a3 = rpp_axes3d_new();
    return f->p[i].a3;
}

void rp_fig_span(rp_fig *f, int i, int cols)
{
    if (i >= 0 && i < f->rows * f->cols)
        f->p[i].span = cols;
}

void rp_fig_draw(rp_fig *f, cairo_t *cr, double x, double y, double w, double h)
{
    cairo_save(cr);
    double top = 0;
    if (f->title) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        rp_text(cr, x + w / 2, y + 4, f->title, 12, RP_CENTER, RP_TOP, 0, 1);
        top = 22;
    }
    double cw = w / f->cols, ch = (h - top) / f->rows;
    for (int i = 0; i < f->rows * f->cols; i++) {
        int span = f->p[i].span > 1 ? f->p[i].span : 1;
        double px = x + (i % f->cols) * cw, py = y + top + (i / f->cols) * ch;
        cairo_set_source_rgb(cr, 0, 0, 0);
        if (f->p[i].a2)
            rpp_axes_draw(f->p[i].a2, cr, px, py, cw * span, ch);
        else if (f->p[i].a3)
            rpp_axes3d_draw(f->p[i].a3, cr, px, py, cw * span, ch);
    }
    cairo_restore(cr);
}

int rp_fig_export(rp_fig *f, const char *path, const char *format, double w_pt, double h_pt,
                  double dpi, long long time_s, rp_error *err)
{
    cairo_surface_t *surf = NULL;
    rp_pdf_sink *sink = NULL;
    rc_out *out = NULL; /* SVG and PNG: through a temporary (rc_base.h) */
    int png = 0;
    if (!strcmp(format, "svg") || !strcmp(format, "png")) {
        out = rc_out_open(path, 0, err->msg, sizeof err->msg);
        if (!out) {
            err->runtime = 1;
            return -1;
        }
    }
    if (!strcmp(format, "pdf")) {
        surf = rp_pdf_surface_create(w_pt, h_pt, time_s, &sink);
        if (!surf) {
            rp_error_set(err, "%s: out of memory", path);
            return -1;
        }
    } else if (!strcmp(format, "svg")) {
        surf = cairo_svg_surface_create_for_stream(rp_out_write, rc_out_fp(out), w_pt, h_pt);
    } else if (!strcmp(format, "png")) {
        double s = (dpi > 0 ? dpi : 150) / 72.0;
        surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(w_pt * s),
                                          (int)ceil(h_pt * s));
        png = 1;
    } else {
        rp_error_set(err, "%s: unknown figure format '%s' (pdf, svg or png)", path, format);
        return -1;
    }
    cairo_t *cr = cairo_create(surf);
    if (png) {
        double s = (dpi > 0 ? dpi : 150) / 72.0;
        cairo_scale(cr, s, s);
    }
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    rp_fig_draw(f, cr, 0, 0, w_pt, h_pt);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (png && st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_write_to_png_stream(surf, rp_out_write, rc_out_fp(out));
    cairo_surface_finish(surf);
    if (st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_status(surf);
    cairo_surface_destroy(surf);
    if (st != CAIRO_STATUS_SUCCESS) {
        rp_error_set(err, "%s: cannot write %s: %s", path, format, cairo_status_to_string(st));
        rp_pdf_sink_free(sink);
        rc_out_abort(out);
        return -1;
    }
    if (out && rc_out_commit(out, err->msg, sizeof err->msg) != 0) {
        err->runtime = 1;
        return -1;
    }
    return sink ? rp_pdf_sink_write(sink, path, err) : 0; /* atomic (rc_base.h) */
}
