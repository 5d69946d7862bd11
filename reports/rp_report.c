/* rp_report.c - shared report pages and `rotochute report SCENE...`. */
#include "rp_internal.h"
#include "rc_base.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

long long rpi_time(const rp_options *opt)
{
    return opt->fixed_time ? opt->time_s : -1;
}

const char *rpi_date(const rp_options *opt, char *buf, size_t cap)
{
    time_t t = opt->fixed_time ? (time_t)opt->time_s : time(NULL);
    struct tm tm;
    gmtime_r(&t, &tm);
    strftime(buf, cap, "%Y-%m-%d %H:%M UTC", &tm);
    return buf;
}

static int rpi_begin(rp_ctx *c, const rp_options *opt, const char *title, int dry, rp_error *err)
{
    memset(c, 0, sizeof *c);
    c->opt = opt;
    c->err = err;
    c->dry = dry;
    if (opt->figures_dir && !dry) {
        if (rc_mkdir_p(opt->figures_dir, err->msg, sizeof err->msg) != 0) {
            err->runtime = 1;
            return -1;
        }
    }
    c->doc = rp_doc_open(dry ? NULL : opt->out_pdf, title, "hopping rotochute design review", err);
    if (c->doc)
        rp_doc_set_time(c->doc, rpi_time(opt));
    return c->doc ? 0 : -1;
}

static int rpi_end(rp_ctx *c)
{
    if (c->failed) {
        rp_doc_abort(c->doc);
        return -1;
    }
    return rp_doc_close(c->doc, c->err);
}

int rpi_two_pass(const rp_options *opt, const char *title, rp_error *err, rpi_body_fn body,
                 void *arg, const rp_pub *pub)
{
    rp_ctx *lay = malloc(sizeof *lay), *out = malloc(sizeof *out);
    int rc = -1;
    if (!lay || !out) {
        rp_error_set(err, "%s: out of memory", opt->out_pdf);
        goto done;
    }
    if (rpi_begin(lay, opt, title, 1, err) < 0)
        goto done;
    lay->pub = pub;
    body(lay, arg);
    if (rpi_end(lay) < 0)
        goto done;
    if (rpi_begin(out, opt, title, 0, err) < 0)
        goto done;
    out->prev = lay->toc;
    out->nprev = lay->ntoc;
    out->prevf = lay->find;
    out->nprevf = lay->nfind;
    out->pub = pub;
    body(out, arg);
    int pages = rp_doc_page_number(out->doc);
    rc = rpi_end(out);
    if (rc == 0 && opt->pages_written)
        *opt->pages_written = pages;
done:
    free(lay);
    free(out);
    return rc;
}

static void toc_add(rp_ctx *c, int level, const char *title)
{
    if (c->ntoc >= RP_MAX_TOC)
        return;
    rp_toc *t = &c->toc[c->ntoc++];
    snprintf(t->title, sizeof t->title, "%.*s", (int)sizeof t->title - 1, title);
    t->level = level;
    t->page = rp_doc_page_number(c->doc);
}

void rpi_emit(rp_ctx *c, rp_fig *f, const char *name, double h, const char *caption)
{
    if (!f)
        return;
    double y0 = rp_doc_y(c->doc);
    rp_doc_figure(c->doc, f, h, caption);
    double used = h;
    if (h <= 0) { /* what rp_doc_figure took: the rest of the page */
        double caph = (caption ? rp_doc_text_height(c->doc, caption, 8.5) : 0) + 6;
        used = RP_PAGE_H - RP_MARGIN - y0 - caph;
        if (used < 300)
            used = RP_PAGE_H - 2 * RP_MARGIN - caph;
    }
    c->nfig++;
    if (c->opt->figures_dir && !c->failed && !c->dry) {
        const char *fmts = c->opt->formats ? c->opt->formats : "pdf,svg,png";
        char list[64];
        snprintf(list, sizeof list, "%s", fmts);
        char *save = NULL;
        for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
            char path[4096];
            snprintf(path, sizeof path, "%s/fig%02d_%s.%s", c->opt->figures_dir, c->nfig, name,
                     tok);
            double w = RP_PAGE_W - 2 * RP_MARGIN + 12;
            if (rp_fig_export(f, path, tok, w, used, 150, rpi_time(c->opt), c->err) < 0) {
                c->failed = 1;
                break;
            }
        }
    }
    rp_fig_free(f);
}

void rpi_note(rp_ctx *c, const char *text)
{
    cairo_t *cr = rp_doc_cr(c->doc);
    cairo_set_source_rgb(cr, 0.55, 0.1, 0.1);
    rp_doc_paragraph(c->doc, text, 9);
}

void rpi_section(rp_ctx *c, const char *title)
{
    if (rp_doc_y(c->doc) > RP_MARGIN + 1)
        rp_doc_new_page(c->doc);
    rp_doc_bookmark(c->doc, 0, title);
    toc_add(c, 0, title);
    rp_doc_heading(c->doc, title, 15);
}

void rpi_subsection(rp_ctx *c, const char *title)
{
    rp_doc_need(c->doc, 120);
    rp_doc_bookmark(c->doc, 1, title);
    toc_add(c, 1, title);
    rp_doc_heading(c->doc, title, 11.5);
}

/* ---- findings ----------------------------------------------------------- */
void rpi_flag(rp_ctx *c, const char *area, int level, const char *fmt, ...)
{
    char text[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    if (c->nfind < RP_MAX_FINDINGS) {
        rp_finding *f = &c->find[c->nfind++];
        snprintf(f->area, sizeof f->area, "%s", area);
        snprintf(f->text, sizeof f->text, "%s", text);
        f->level = level;
        f->page = rp_doc_page_number(c->doc);
    }
    if (level == RP_FIND_OK)
        return;
    /* on the page: a framed box, red for a flag, amber for a note */
    rp_doc *d = c->doc;
    char shown[400];
    snprintf(shown, sizeof shown, "%s (%s): %s", level == RP_FIND_FLAG ? "\u26A0 Flag" : "Note",
             area, text);
    double w = RP_PAGE_W - 2 * RP_MARGIN,
           h = rp_text_wrapped(rp_doc_cr(d), 0, 0, shown, 8.5, 0, w - 14, 0) + 8;
    rp_doc_need(d, h + 6);
    cairo_t *cr = rp_doc_cr(d);
    double y = rp_doc_y(d);
    rp_color edge = level == RP_FIND_FLAG ? rp_rgb(0.75, 0.1, 0.1) : rp_rgb(0.8, 0.55, 0.0);
    cairo_set_source_rgb(cr, level == RP_FIND_FLAG ? 1.0 : 1.0, level == RP_FIND_FLAG ? 0.93 : 0.97,
                         level == RP_FIND_FLAG ? 0.92 : 0.88);
    cairo_rectangle(cr, RP_MARGIN, y, w, h);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, edge.r, edge.g, edge.b);
    cairo_rectangle(cr, RP_MARGIN, y, 3, h);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.25, 0.05, 0.05);
    rp_text_wrapped(cr, RP_MARGIN + 9, y + 4, shown, 8.5, 0, w - 14, 1);
    rp_doc_set_y(d, y + h + 6);
}

typedef struct find_ctx {
    const rp_finding *f;
} find_ctx;

static int find_color(const void *ctx, size_t row, size_t col, rp_color *c)
{
    const find_ctx *fc = ctx;
    if (col != 2)
        return 0;
    int lv = fc->f[row].level;
    *c = lv == RP_FIND_FLAG   ? rp_rgb(0.98, 0.80, 0.78)
         : lv == RP_FIND_NOTE ? rp_rgb(0.99, 0.92, 0.75)
                              : rp_rgb(0.82, 0.93, 0.82);
    return 1;
}

void rpi_findings_page(rp_ctx *c, const char *intro)
{
    rp_doc *d = c->doc;
    rp_doc_new_page(d);
    rp_doc_bookmark(d, 0, "Findings");
    rp_doc_heading(d, "Findings", 15);
    cairo_set_source_rgb(rp_doc_cr(d), 0.15, 0.15, 0.15);
    rp_doc_paragraph(d, intro, 9);
    /* one page always (the layout pass counted on it): rows that do not fit go */
    int n = c->nprevf;
    const char *hdr[] = {"area", "finding", "verdict", "page"};
    double wid[] = {1.3, 5.2, 0.9, 0.45};
    char **cells = calloc((size_t)(n > 0 ? n : 1) * 4, sizeof *cells);
    int shown = 0;
    double room = RP_PAGE_H - RP_MARGIN - rp_doc_y(d) - 30, used = 0;
    for (int i = 0; cells && i < n; i++) {
        const rp_finding *f = &c->prevf[i];
        double h = rp_text_wrapped(rp_doc_cr(d), 0, 0, f->text, 8, 0,
                                   (RP_PAGE_W - 2 * RP_MARGIN) * 5.2 / 7.85 - 5, 0) +
                   6;
        if (used + h > room)
            break;
        used += h;
        char pg[16];
        snprintf(pg, sizeof pg, "%d", f->page);
        cells[shown * 4] = strdup(f->area);
        cells[shown * 4 + 1] = strdup(f->text);
        cells[shown * 4 + 2] = strdup(f->level == RP_FIND_FLAG   ? "check"
                                      : f->level == RP_FIND_NOTE ? "note"
                                                                 : "agrees");
        cells[shown * 4 + 3] = strdup(pg);
        shown++;
    }
    find_ctx fc = {c->prevf};
    if (cells && shown)
        rp_doc_table(d, 4, wid, hdr, (const char *const *)cells, (size_t)shown, 8, find_color, &fc);
    else if (!c->nprevf && c->prevf)
        rp_doc_paragraph(d, "Nothing to report.", 9);
    if (shown < n) {
        char buf[128];
        snprintf(buf, sizeof buf, "%d more findings on their pages.", n - shown);
        rp_doc_paragraph(d, buf, 8.5);
    }
    for (int k = 0; cells && k < shown * 4; k++)
        free(cells[k]);
    free(cells);
}

/* Flags of one run: not a hop, lands on its side, touches an obstacle. */
void rpi_run_findings(rp_ctx *c, const rp_run *r)
{
    const char *cls = rp_json_str(r->summary, "class", NULL);
    int flagged = 0;
    if (cls && strcmp(cls, "hop")) {
        rpi_flag(c, r->name, RP_FIND_FLAG, "%s is classed '%s', not a hop.", r->name, cls);
        flagged = 1;
    }
    double up = rp_json_num(r->summary, "landed_upright", NAN);
    size_t nt;
    double *th = rp_run_col(r, "theta_deg", &nt), *ph = rp_run_col(r, "phi_deg", &nt);
    double last_th = th && nt ? th[nt - 1] : NAN, last_ph = ph && nt ? ph[nt - 1] : 0;
    free(th);
    free(ph);
    if (up == 0 || fabs(last_th) > 80 || fabs(last_ph) > 80) {
        rpi_flag(c, r->name, RP_FIND_FLAG,
                 "%s comes to rest on its side (pitch %.0f deg, roll %.0f deg at rest%s).", r->name,
                 last_th, last_ph, up == 0 ? "; summary: not landed upright" : "");
        flagged = 1;
    }
    if (rp_json_num(r->summary, "obstacle_contact", 0) > 0) {
        rpi_flag(c, r->name, RP_FIND_FLAG, "%s touches an obstacle (hull clearance %.3g m).",
                 r->name, rp_json_num(r->summary, "min_obstacle_clearance_m", NAN));
        flagged = 1;
    }
    if (!flagged)
        rpi_flag(c, r->name, RP_FIND_OK, "%s hops and lands upright.", r->name);
}

/* ---- title, parameters, summary ----------------------------------------- */
void rpi_title_page(rp_ctx *c, const char *title, const char *subtitle, rp_run *runs, size_t n,
                    const char *findings_intro)
{
    rp_doc *d = c->doc;
    rp_doc_bookmark(d, 0, "Title");
    rp_doc_set_y(d, 150);
    cairo_t *cr = rp_doc_cr(d);
    cairo_set_source_rgb(cr, 0, 0, 0);
    rp_text(cr, RP_PAGE_W / 2, 150, title, 22, RP_CENTER, RP_BASELINE, 0, 1);
    rp_text(cr, RP_PAGE_W / 2, 180, subtitle, 12, RP_CENTER, RP_BASELINE, 0, 0);
    char buf[512], date[64];
    snprintf(buf, sizeof buf, "rotochute %s  -  %s", c->opt->version ? c->opt->version : "?",
             rpi_date(c->opt, date, sizeof date));
    rp_text(cr, RP_PAGE_W / 2, 204, buf, 10, RP_CENTER, RP_BASELINE, 0, 0);
    if (c->opt->build || c->opt->machine) {
        snprintf(buf, sizeof buf, "%s%s%s", c->opt->build ? c->opt->build : "",
                 c->opt->build && c->opt->machine ? "  -  " : "",
                 c->opt->machine ? c->opt->machine : "");
        rp_text(cr, RP_PAGE_W / 2, 219, buf, 8.5, RP_CENTER, RP_BASELINE, 0, 0);
    }
    rp_doc_set_y(d, 240);
    if (c->opt->command) {
        snprintf(buf, sizeof buf, "Command: %s", c->opt->command);
        rp_doc_paragraph(d, buf, 9);
    }
    if (n) {
        rp_doc_heading(d, "Scenes", 11.5);
        const char *hdr[] = {"scene",        "file",      "hops",
                             "max alt. (m)", "range (m)", "total range (m)"};
        double wid[] = {1.6, 2.6, 0.6, 1.1, 1.0, 1.3};
        char **cells = calloc(n * 6, sizeof *cells);
        for (size_t i = 0; i < n && cells; i++) {
            const rp_json *hops = rp_json_get(runs[i].summary, "hops");
            char v[64];
            cells[i * 6] = strdup(runs[i].name);
            cells[i * 6 + 1] = strdup(runs[i].scene_file);
            snprintf(v, sizeof v, "%zu", hops && hops->type == RP_JARR ? hops->n : (size_t)1);
            cells[i * 6 + 2] = strdup(v);
            snprintf(v, sizeof v, "%.3g", rp_json_num(runs[i].summary, "max_altitude_m", NAN));
            cells[i * 6 + 3] = strdup(v);
            snprintf(v, sizeof v, "%.3g", rp_json_num(runs[i].summary, "range_m", NAN));
            cells[i * 6 + 4] = strdup(v);
            snprintf(v, sizeof v, "%.4g", rp_json_num(runs[i].summary, "total_range_m", NAN));
            cells[i * 6 + 5] = strdup(v);
        }
        if (cells)
            rp_doc_table(d, 6, wid, hdr, (const char *const *)cells, n, 8.5, NULL, NULL);
        for (size_t k = 0; cells && k < n * 6; k++)
            free(cells[k]);
        free(cells);
    }
    if (n) {
        static const char *const keys[] = {"rotor.speed_rpm",     "rotor.pulse_s",
                                           "vehicle.im_mass_g",   "vehicle.im_offset_cm",
                                           "vehicle.battery_mAh", "wind.speed_mps"};
        /* the rotor columns say what runs: a speed table or a pulse list
         * replaces rotor.speed_rpm and rotor.pulse_s */
        const char *hdr[] = {"scene",          "speed (r/min)", "pulse (s)", "IM mass (g)",
                             "IM offset (cm)", "battery (mAh)", "wind (m/s)"};
        char **cells = calloc(n * 7, sizeof *cells);
        for (size_t i = 0; i < n && cells; i++) {
            const rp_json *p = rp_json_get(runs[i].summary, "parameters");
            cells[i * 7] = strdup(runs[i].name);
            char spd[64], pls[64];
            rpi_effective_rotor(p, spd, sizeof spd, pls, sizeof pls);
            for (int k = 0; k < 6; k++) {
                char v[128];
                rp_json_format(rp_json_get(p, keys[k]), v, sizeof v);
                const char *shown = k == 0 ? spd : k == 1 ? pls : v[0] ? v : "-";
                cells[i * 7 + 1 + (size_t)k] = strdup(shown);
            }
        }
        rp_doc_heading(d, "Key parameters (the rest: the parameters table)", 11.5);
        if (cells)
            rp_doc_table(d, 7, NULL, hdr, (const char *const *)cells, n, 8, NULL, NULL);
        for (size_t k = 0; cells && k < n * 7; k++)
            free(cells[k]);
        free(cells);
    }
    if (c->opt->notes && *c->opt->notes) {
        rp_doc_heading(d, "Notes", 11.5);
        rp_doc_paragraph(d, c->opt->notes, 9);
    }
    /* the findings and the contents, each on a page of its own, filled from
     * the layout pass */
    rpi_findings_page(c, findings_intro);
    rp_doc_new_page(d);
    rp_doc_bookmark(d, 0, "Contents");
    rp_doc_heading(d, "Contents", 15);
    /* one page, always (the layout pass counted on it): subsections go when
     * there are too many lines */
    int lines_fit = (int)((RP_PAGE_H - 2 * RP_MARGIN - 40) / 16.0), top_only = c->nprev > lines_fit;
    for (int i = 0, shown = 0; i < c->nprev && shown < lines_fit; i++) {
        if (top_only && c->prev[i].level > 0)
            continue;
        rp_doc_contents_line(d, c->prev[i].level, c->prev[i].title, c->prev[i].page);
        shown++;
    }
}

/* "lo-hi" or "v" of a list of values */
static void range_text(const double *v, size_t n, int sig, char *buf, size_t cap)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < n; k++) {
        lo = fmin(lo, v[k]);
        hi = fmax(hi, v[k]);
    }
    char a[32], b[32];
    snprintf(a, sizeof a, "%.*g", sig, lo);
    snprintf(b, sizeof b, "%.*g", sig, hi);
    if (!n)
        snprintf(buf, cap, "-");
    else if (!strcmp(a, b))
        snprintf(buf, cap, "%s", a);
    else
        snprintf(buf, cap, "%s-%s", a, b);
}

void rpi_effective_rotor(const rp_json *p, char *speed, size_t scap, char *pulse, size_t pcap)
{
    const rp_json *tab = rp_json_get(p, "rotor.speed_table"), *pl = rp_json_get(p, "rotor.pulses");
    double v[64], w[64];
    size_t n = 0;
    if (tab && tab->type == RP_JARR && tab->n) { /* [[t, rpm], ...] */
        double tend = 0;
        for (size_t k = 0; k < tab->n && n < 64; k++) {
            const rp_json *e = &tab->items[k];
            if (e->type != RP_JARR || e->n < 2)
                continue;
            tend = fmax(tend, e->items[0].num);
            if (e->items[1].num > 0)
                v[n++] = e->items[1].num;
        }
        range_text(v, n, 4, speed, scap);
        snprintf(pulse, pcap, "%.3g (table)", tend);
        return;
    }
    if (pl && pl->type == RP_JARR && pl->n) { /* [[rpm, s], ...] */
        for (size_t k = 0; k < pl->n && n < 64; k++) {
            const rp_json *e = &pl->items[k];
            if (e->type != RP_JARR || e->n < 2)
                continue;
            v[n] = e->items[0].num;
            w[n++] = e->items[1].num;
        }
        char sp[48], pu[48];
        range_text(v, n, 4, sp, sizeof sp);
        range_text(w, n, 3, pu, sizeof pu);
        snprintf(speed, scap, "%s (%zu pulses)", sp, n);
        snprintf(pulse, pcap, "%s", pu);
        return;
    }
    rp_json_format(rp_json_get(p, "rotor.speed_rpm"), speed, scap);
    rp_json_format(rp_json_get(p, "rotor.pulse_s"), pulse, pcap);
    if (!speed[0])
        snprintf(speed, scap, "-");
    if (!pulse[0])
        snprintf(pulse, pcap, "-");
}

static int cmp_cstr(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

typedef struct param_ctx {
    const char *const *cells;
    size_t nc;
} param_ctx;

static int param_color(const void *ctx, size_t row, size_t col, rp_color *c)
{
    const param_ctx *pc = ctx;
    (void)col;
    if (pc->cells[row * pc->nc + 1][0] == '\0') { /* a section row */
        *c = rp_rgb(0.92, 0.94, 0.97);
        return 1;
    }
    return 0;
}

void rpi_param_compare(rp_ctx *c, rp_run *const *runs, size_t n)
{
    if (n == 0 || n > 8)
        return;
    /* the union of the keys, sorted (sections follow from the prefixes) */
    size_t cap = 0, nk = 0;
    for (size_t i = 0; i < n; i++) {
        const rp_json *p = rp_json_get(runs[i]->summary, "parameters");
        cap += p && p->type == RP_JOBJ ? p->n : 0;
    }
    const char **keys = calloc(cap + 1, sizeof *keys);
    for (size_t i = 0; keys && i < n; i++) {
        const rp_json *p = rp_json_get(runs[i]->summary, "parameters");
        for (size_t k = 0; p && p->type == RP_JOBJ && k < p->n; k++) {
            size_t q = 0;
            while (q < nk && strcmp(keys[q], p->keys[k]))
                q++;
            if (q == nk)
                keys[nk++] = p->keys[k];
        }
    }
    if (!keys || nk == 0) {
        rpi_note(c, "summary.json has no \"parameters\" object.");
        free(keys);
        return;
    }
    qsort(keys, nk, sizeof *keys, cmp_cstr);
    size_t nc = n + 1, rows = 0, same = 0;
    char **cells = calloc((2 * nk + 1) * nc, sizeof *cells);
    char same_sec[512] = "", prev_sec[64] = "\001"; /* no section yet: top-level keys get one */
    size_t sused = 0;
    for (size_t k = 0; cells && k < nk; k++) {
        char vals[8][160];
        int differ = 0;
        for (size_t i = 0; i < n; i++) {
            const rp_json *v = rp_json_get(rp_json_get(runs[i]->summary, "parameters"), keys[k]);
            if (v)
                rp_json_format(v, vals[i], sizeof vals[i]);
            else
                snprintf(vals[i], sizeof vals[i], "(absent)");
            if (!vals[i][0])
                snprintf(vals[i], sizeof vals[i], "\"\"");
            differ |= i > 0 && strcmp(vals[i], vals[0]);
        }
        if (!strcmp(keys[k], "name"))
            continue; /* the column headers */
        const char *dot = strchr(keys[k], '.');
        char sec[64];
        snprintf(sec, sizeof sec, "%.*s", dot ? (int)(dot - keys[k]) : 0, keys[k]);
        if (n > 1 && !differ) {
            same++;
            if (!strstr(same_sec, sec) && sused + 40 < sizeof same_sec)
                sused += (size_t)snprintf(same_sec + sused, sizeof same_sec - sused, "%s%s.*",
                                          sused ? ", " : "", sec[0] ? sec : "(top)");
            continue;
        }
        if (strcmp(sec, prev_sec)) { /* a section row */
            snprintf(prev_sec, sizeof prev_sec, "%s", sec);
            cells[rows * nc] = strdup(sec[0] ? sec : "(top level)");
            for (size_t i = 0; i < n; i++)
                cells[rows * nc + 1 + i] = strdup("");
            rows++;
        }
        cells[rows * nc] = strdup(dot ? dot + 1 : keys[k]);
        for (size_t i = 0; i < n; i++)
            cells[rows * nc + 1 + i] = strdup(vals[i]);
        rows++;
    }
    const char *hdr[9] = {"key"};
    double wid[9] = {1.6};
    for (size_t i = 0; i < n; i++) {
        hdr[1 + i] = runs[i]->name;
        wid[1 + i] = n > 3 ? 1.0 : 1.3;
    }
    char line[768];
    if (n > 1) {
        snprintf(line, sizeof line,
                 "The keys that differ between the scenes, by section; %zu further keys have the "
                 "same value in every scene (in %s).",
                 same, same_sec[0] ? same_sec : "none");
        cairo_set_source_rgb(rp_doc_cr(c->doc), 0.15, 0.15, 0.15);
        rp_doc_paragraph(c->doc, line, 8.5);
    }
    param_ctx pc = {(const char *const *)cells, nc};
    if (cells && rows)
        rp_doc_table(c->doc, nc, wid, hdr, (const char *const *)cells, rows, 6.5, param_color, &pc);
    for (size_t k = 0; cells && k < rows * nc; k++)
        free(cells[k]);
    free(cells);
    free(keys);
}

void rpi_param_tables(rp_ctx *c, rp_run *runs, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char title[256];
        snprintf(title, sizeof title, "Parameters: %s", runs[i].name);
        rpi_subsection(c, title);
        const rp_json *p = rp_json_get(runs[i].summary, "parameters");
        if (!p || p->type != RP_JOBJ || p->n == 0) {
            rpi_note(c, "summary.json has no \"parameters\" object.");
            continue;
        }
        /* three key/value pairs per row, in reading order: the table of a
         * hundred keys fits one page */
        enum { PAIRS = 3 };
        size_t rows = (p->n + PAIRS - 1) / PAIRS;
        char **cells = calloc(rows * 2 * PAIRS, sizeof *cells);
        if (!cells)
            continue;
        for (size_t k = 0; k < rows * PAIRS; k++) {
            char v[256] = "";
            if (k < p->n)
                rp_json_format(&p->items[k], v, sizeof v);
            if (k < p->n && !v[0])
                snprintf(v, sizeof v, "\"\""); /* an empty string, not a missing value */
            cells[2 * k] = strdup(k < p->n ? p->keys[k] : "");
            cells[2 * k + 1] = strdup(v);
        }
        const char *hdr[2 * PAIRS] = {"key", "value", "key", "value", "key", "value"};
        double wid[2 * PAIRS] = {1.6, 0.75, 1.6, 0.75, 1.6, 0.75};
        rp_doc_table(c->doc, 2 * PAIRS, wid, hdr, (const char *const *)cells, rows, 6.5, NULL,
                     NULL);
        for (size_t k = 0; k < rows * 2 * PAIRS; k++)
            free(cells[k]);
        free(cells);
    }
}

/* ---- figures of merit ---------------------------------------------------- */
/* History column over [t0, t1] and where cond holds (COND_POWERED: the
 * rotor powered; COND_CLIMBING: the climb rate -vz positive, as validate
 * reads "while climbing"): extreme (sign +1 max, -1 min), its time in *at;
 * NaN when the column is absent. */
enum { COND_NONE = 0, COND_POWERED, COND_CLIMBING };
static double hist_extreme(const rp_run *r, const char *col, double t0, double t1, int cond,
                           int sign, double *at)
{
    int ct = rc_csv_col(&r->hist, "t_s"), cv = rc_csv_col(&r->hist, col),
        cp = rc_csv_col(&r->hist, cond == COND_CLIMBING ? "vz_mps" : "powered");
    double best = NAN;
    if (at)
        *at = NAN;
    if (ct < 0 || cv < 0)
        return NAN;
    for (size_t i = 0; i < r->hist.nrows; i++) {
        double t = rc_csv_num(&r->hist, i, ct), v = rc_csv_num(&r->hist, i, cv);
        if (!(t >= t0 && t <= t1) || isnan(v))
            continue;
        if (cond == COND_POWERED && cp >= 0 && rc_csv_num(&r->hist, i, cp) < 0.5)
            continue;
        if (cond == COND_CLIMBING && !(rc_csv_num(&r->hist, i, cp) < 0))
            continue;
        if (isnan(best) || sign * v > sign * best) {
            best = v;
            if (at)
                *at = t;
        }
    }
    return best;
}

/* History column interpolated at time t. */
static double hist_at(const rp_run *r, const char *col, double t)
{
    int ct = rc_csv_col(&r->hist, "t_s"), cv = rc_csv_col(&r->hist, col);
    if (ct < 0 || cv < 0 || isnan(t))
        return NAN;
    for (size_t i = 1; i < r->hist.nrows; i++) {
        double ta = rc_csv_num(&r->hist, i - 1, ct), tb = rc_csv_num(&r->hist, i, ct);
        if (t >= ta && t <= tb && tb > ta) {
            double f = (t - ta) / (tb - ta);
            return rc_csv_num(&r->hist, i - 1, cv) * (1 - f) + rc_csv_num(&r->hist, i, cv) * f;
        }
    }
    return NAN;
}

/* The hop's flight window: power-on to touchdown (NaN when unknown). */
static void hop_window(const rp_run *r, const rp_json *hop, double *ton, double *ttd)
{
    *ton = rp_json_num(hop, "t_on_s", rp_json_num(r->summary, "t_on_s", 0));
    *ttd = rp_json_num(hop, "touchdown_t_s", NAN);
}

/* A figure of merit of one hop (hop: the summary or an item of "hops"),
 * from summary.json, or from the history where an older engine did not
 * write it.  Names are the physics helper's; see docs/reports.md. */
double rpi_fom(const rp_run *r, const rp_json *hop, const char *key)
{
    double ton, ttd;
    hop_window(r, hop, &ton, &ttd);
    double v = rp_json_num(hop, key, NAN);
    if (!isnan(v) || rp_json_get(hop, key))
        return v;
    double t1 = isnan(ttd) ? INFINITY : ttd;
    if (!strcmp(key, "t_max_altitude_after_on_s"))
        return rp_json_num(hop, "t_max_altitude_s", NAN) - ton;
    if (!strcmp(key, "t_peak_thrust_after_on_s"))
        return rp_json_num(hop, "t_peak_thrust_s", NAN) - ton;
    if (!strcmp(key, "max_body_u_mps"))
        return hist_extreme(r, "u_mps", ton, t1, COND_NONE, 1, NULL);
    if (!strcmp(key, "min_body_u_mps"))
        return hist_extreme(r, "u_mps", ton, t1, COND_NONE, -1, NULL);
    if (!strcmp(key, "max_body_u_climbing_mps")) /* in flight, while climbing */
        return hist_extreme(r, "u_mps", ttd - rp_json_num(hop, "flight_time_s", NAN), t1,
                            COND_CLIMBING, 1, NULL);
    if (!strcmp(key, "body_u_touchdown_mps"))
        return rp_json_get(hop, "touchdown_body_u_mps")
                   ? rp_json_num(hop, "touchdown_body_u_mps", NAN)
                   : hist_at(r, "u_mps", ttd);
    if (!strcmp(key, "max_heading_speed_mps"))
        return rp_json_num(hop, "max_forward_velocity_mps", NAN);
    return NAN;
}

typedef struct fom_row {
    const char *key, *label;
    const char *pub, *pub2; /* the validation quantities' first words (pub2 may be NULL) */
} fom_row;

#include "rp_fom.inc" /* fom_rows[], per_hop_rows[], pub_marks[] (data) */

void rpi_summary_table(rp_ctx *c, rp_run *const *runs, size_t n)
{
    if (n == 0 || n > 4)
        return;
    int pub = 0;
    for (size_t i = 0; c->pub && i < n; i++)
        pub |= rpi_pub_case(c->pub, runs[i]) != NULL;
    size_t per = pub ? 2 : 1, nr = sizeof fom_rows / sizeof fom_rows[0], nc = 1 + n * per;
    char **cells = calloc(nr * nc, sizeof *cells);
    char hdr_buf[8][96];
    const char *hdr[9] = {"hop 1 figure of merit"};
    double wid[9] = {2.6};
    if (!cells)
        return;
    for (size_t i = 0; i < n; i++) {
        snprintf(hdr_buf[i * per], sizeof hdr_buf[0], "%s%s", runs[i]->name, pub ? ": model" : "");
        hdr[1 + i * per] = hdr_buf[i * per];
        wid[1 + i * per] = 1.0;
        if (pub) {
            /* a run of another name that is a published case: which one */
            int k = rpi_pub_counterpart(c->pub, runs[i], NULL, 0);
            if (k >= 0 && strcmp(c->pub->scenes[k], runs[i]->name))
                snprintf(hdr_buf[i * per + 1], sizeof hdr_buf[0], "paper (%s)", c->pub->cases[k]);
            else
                snprintf(hdr_buf[i * per + 1], sizeof hdr_buf[0], "%s: paper", runs[i]->name);
            hdr[2 + i * per] = hdr_buf[i * per + 1];
            wid[2 + i * per] = 1.15;
        }
    }
    size_t shown = 0;
    for (size_t r = 0; r < nr; r++) {
        char *row[9] = {0};
        int any = 0;
        row[0] = strdup(fom_rows[r].label);
        for (size_t i = 0; i < n; i++) {
            char v[160];
            double x = rpi_fom(runs[i], runs[i]->summary, fom_rows[r].key);
            snprintf(v, sizeof v, isnan(x) ? "-" : "%.4g", x);
            any |= !isnan(x);
            row[1 + i * per] = strdup(v);
            if (pub) {
                snprintf(v, sizeof v, "-");
                /* a sequence's paper numbers are per hop: hop 1's here */
                for (int q = 0; q < 4 && !strcmp(v, "-"); q++) {
                    const char *pq = q % 2 ? fom_rows[r].pub2 : fom_rows[r].pub;
                    if (pq)
                        rpi_pub_cell(c->pub, runs[i], q / 2, pq, v, sizeof v);
                }
                any |= strcmp(v, "-") != 0;
                row[2 + i * per] = strdup(v);
            }
        }
        if (!any) { /* a row no run has: left out */
            for (size_t k = 0; k < nc; k++)
                free(row[k]);
            continue;
        }
        for (size_t k = 0; k < nc; k++)
            cells[shown * nc + k] = row[k];
        shown++;
    }
    rp_doc_table(c->doc, nc, wid, hdr, (const char *const *)cells, shown, 7.5, NULL, NULL);
    for (size_t k = 0; k < nr * nc; k++)
        free(cells[k]);
    free(cells);
    /* scenes of several hops: one row per hop, the papers' numbers beside */
    for (size_t i = 0; i < n; i++) {
        const rp_json *hops = rp_json_get(runs[i]->summary, "hops");
        if (!hops || hops->type != RP_JARR || hops->n < 2)
            continue;
        const fom_row *hk = per_hop_rows;
        size_t nk = sizeof per_hop_rows / sizeof per_hop_rows[0], hc = 1;
        const char *h2[16] = {"hop"};
        char hb[16][64];
        for (size_t k = 0; k < nk; k++) {
            h2[hc++] = hk[k].label;
            if (pub && hk[k].pub) {
                snprintf(hb[k], sizeof hb[k], "paper");
                h2[hc++] = hb[k];
            }
        }
        char **cl = calloc(hops->n * hc, sizeof *cl);
        if (!cl)
            continue;
        for (size_t h = 0; h < hops->n; h++) {
            char v[96];
            size_t col = 0;
            snprintf(v, sizeof v, "%zu", h + 1);
            cl[h * hc + col++] = strdup(v);
            for (size_t k = 0; k < nk; k++) {
                double x = rpi_fom(runs[i], &hops->items[h], hk[k].key);
                snprintf(v, sizeof v, isnan(x) ? "-" : "%.4g", x);
                cl[h * hc + col++] = strdup(v);
                if (pub && hk[k].pub) {
                    rpi_pub_cell(c->pub, runs[i], (int)h + 1, hk[k].pub, v, sizeof v);
                    cl[h * hc + col++] = strdup(v);
                }
            }
        }
        char title[200];
        snprintf(title, sizeof title, "Per hop: %s%s", runs[i]->name,
                 pub ? " (model, and the paper's number where it gives one)" : "");
        rp_doc_heading(c->doc, title, 10);
        double hw[16];
        for (size_t k = 0; k < hc; k++)
            hw[k] = k == 0 ? 0.5 : k + 1 == hc ? 1.3 : 1.0;
        rp_doc_table(c->doc, hc, hw, h2, (const char *const *)cl, hops->n, 7.5, NULL, NULL);
        for (size_t k = 0; k < hops->n * hc; k++)
            free(cl[k]);
        free(cl);
    }
}

/* ---- trajectories ------------------------------------------------------- */
static int run_dash(size_t i)
{
    static const int d[] = {RP_SOLID, RP_DASHED, RP_DOTTED, RP_DASHDOT};
    return d[i % 4];
}

static void add_obstacles_3d(rp_axes3d *a3, const rp_run *r, int *labelled)
{
    for (int k = 0; k < r->n_obs; k++) {
        const rp_obstacle *o = &r->obs[k];
        const char *lab = *labelled ? NULL : "obstacle";
        if (o->kind == 3) {
            rp_axes3d_cylinder(a3, o->p[0], o->p[1], o->p[2], -o->p[4], o->p[3],
                               rp_rgb(0.45, 0.45, 0.5), lab);
            *labelled = 1;
        } else if (o->kind == 2) {
            double lo[3] = {o->p[0] - o->p[3], o->p[1] - o->p[4], -(o->p[2] + o->p[5])};
            double hi[3] = {o->p[0] + o->p[3], o->p[1] + o->p[4], -(o->p[2] - o->p[5])};
            rp_axes3d_box(a3, lo, hi, rp_rgb(0.45, 0.45, 0.5), lab);
            *labelled = 1;
        }
    }
}

static void add_obstacles_2d(rp_axes *ax, const rp_run *r, int side)
{
    rp_style st;
    memset(&st, 0, sizeof st);
    st.color = rp_rgb(0.45, 0.45, 0.5);
    st.width = 0.8;
    st.fill = 1;
    for (int k = 0; k < r->n_obs; k++) {
        const rp_obstacle *o = &r->obs[k];
        double x0, x1, z0, z1;
        if (o->kind == 3) {
            if (!side) {
                rp_axes_ellipse(ax, o->p[0], o->p[1], o->p[2], o->p[2], 0, st, NULL);
                continue;
            }
            x0 = o->p[0] - o->p[2];
            x1 = o->p[0] + o->p[2];
            z0 = -o->p[4];
            z1 = -o->p[4] + o->p[3];
        } else if (o->kind == 2) {
            x0 = o->p[0] - o->p[3];
            x1 = o->p[0] + o->p[3];
            if (side) {
                z0 = -(o->p[2] + o->p[5]);
                z1 = -(o->p[2] - o->p[5]);
            } else {
                z0 = o->p[1] - o->p[4];
                z1 = o->p[1] + o->p[4];
            }
        } else {
            continue;
        }
        double px[5] = {x0, x1, x1, x0, x0}, py[5] = {z0, z0, z1, z1, z0};
        rp_axes_line(ax, px, py, 5, st, NULL);
    }
}

static void path_figure(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag, int equal)
{
    rp_fig *f = rp_fig_new(2, 2);
    rp_axes3d *a3 = rp_fig_axes3d(f, 0);
    rp_fig_span(f, 0, 2);
    rp_axes3d_title(a3, "3-D path");
    rp_axes3d_labels(a3, "range x (m)", "cross range y (m)", "altitude (m)");
    rp_axes3d_equal_xy(a3, equal);
    rp_axes *side = rp_fig_axes(f, 2), *top = rp_fig_axes(f, 3);
    rp_axes_title(side, "side view, true scale");
    rp_axes_xlabel(side, "range x (m)");
    rp_axes_ylabel(side, "altitude (m)");
    rp_axes_equal(side, 1);
    rp_axes_title(top, "ground track");
    rp_axes_xlabel(top, "range x (m)");
    rp_axes_ylabel(top, "cross range y (m)");
    rp_axes_equal(top, 1);
    int labelled = 0;
    for (size_t i = 0; i < n; i++) {
        size_t nx;
        double *x = rp_run_col(runs[i], "x_m", &nx), *y = rp_run_col(runs[i], "y_m", &nx),
               *z = rp_run_col(runs[i], "altitude_m", &nx);
        rp_style st = rp_line_style((int)i, run_dash(i));
        size_t nh;
        double *hop = n == 1 ? rp_run_col(runs[i], "hop", &nh) : NULL;
        double maxhop = 0;
        for (size_t k = 0; hop && k < nh; k++)
            maxhop = fmax(maxhop, hop[k]);
        if (hop && maxhop >= 1 && maxhop < 16) {
            /* one scene of several hops: a colour per hop, joined at the boundaries */
            size_t a = 0;
            while (a < nx) {
                size_t b = a;
                while (b + 1 < nx && hop[b + 1] == hop[a])
                    b++;
                size_t len = b + 2 <= nx ? b - a + 2 : b - a + 1;
                char lab[64];
                snprintf(lab, sizeof lab, "%s, hop %d", runs[i]->name, (int)hop[a] + 1);
                rp_style hs = rp_line_style((int)hop[a], RP_SOLID);
                rp_axes3d_line(a3, x + a, y + a, z + a, len, hs, lab);
                rp_axes_line(side, x + a, z + a, len, hs, lab);
                rp_axes_line(top, x + a, y + a, len, hs, NULL);
                a = b + 1;
            }
        } else {
            rp_axes3d_line(a3, x, y, z, nx, st, runs[i]->name);
            rp_axes_line(side, x, z, nx, st, runs[i]->name);
            rp_axes_line(top, x, y, nx, st, NULL);
        }
        free(hop);
        /* drop lines to the ground: the 3-D view's depth is not guessed */
        rp_style dl;
        memset(&dl, 0, sizeof dl);
        dl.color = rp_rgb(0.55, 0.55, 0.55);
        dl.width = 0.6;
        dl.dash = RP_DOTTED;
        double zmax = 0;
        for (size_t k = 0; z && k < nx; k++)
            zmax = fmax(zmax, z[k]);
        size_t step = nx > 24 ? nx / 24 : 1;
        for (size_t k = 0; x && y && z && k < nx; k += step) {
            if (!(z[k] > 0.05 * zmax))
                continue;
            double lx[2] = {x[k], x[k]}, ly[2] = {y[k], y[k]}, lz[2] = {z[k], 0};
            rp_axes3d_line(a3, lx, ly, lz, 2, dl, NULL);
        }
        add_obstacles_3d(a3, runs[i], &labelled);
        add_obstacles_2d(side, runs[i], 1);
        add_obstacles_2d(top, runs[i], 0);
        free(x);
        free(y);
        free(z);
    }
    char name[128];
    snprintf(name, sizeof name, "%s_path", tag);
    rpi_emit(c, f, name, 0,
             "CG path: oblique 3-D view (altitude vs cross range vs range) with its ground track "
             "(grey) and dotted drop lines to the ground, side view and top view at true scale "
             "(one metre the same length on both axes). Line styles: first scene solid, second "
             "dashed, third dotted; a single scene of several hops gets a colour per hop.");
}

void rpi_time_window(const rp_run *r, double *ton, double *tend)
{
    size_t nt;
    double *t = rp_run_col(r, "t_s", &nt);
    double tlast = t && nt ? t[nt - 1] : 0;
    free(t);
    *ton = rp_json_num(r->summary, "t_on_s", 0);
    double td = rp_json_num(r->summary, "touchdown_t_s", NAN);
    const rp_json *hops = rp_json_get(r->summary, "hops");
    for (size_t h = 0; hops && hops->type == RP_JARR && h < hops->n; h++) {
        double x = rp_json_num(&hops->items[h], "touchdown_t_s", NAN);
        if (!isnan(x) && (isnan(td) || x > td))
            td = x;
    }
    /* no touchdown (a skid, a run cut short): what the history holds */
    *tend = isnan(td) ? tlast : fmin(tlast, td + 1.0);
    if (isnan(*ton) || *ton > *tend)
        *ton = 0;
}

typedef struct hist_panel {
    const char *col, *label;
    double scale;    /* multiply (1, or -1 for climb rate) */
    int from_launch; /* minus the value at t = 0 (range: from the launch point) */
} hist_panel;

static void history_figure(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag)
{
    static const hist_panel panels[8] = {
        {"x_m", "range from launch (m)", 1, 1},
        {"altitude_m", "altitude above launch (m)", 1, 1},
        {"theta_deg", "pitch (deg)", 1, 0},
        {"u_mps", "forward velocity, body u (m/s)", 1, 0},
        {"vz_mps", "climb rate, -vz (m/s)", -1, 0},
        {"rotor_speed_rpm", "rotor speed (r/min)", 1, 0},
        {"thrust_N", "thrust (N)", 1, 0},
        {"power_W", "power (W)", 1, 0},
    };
    rp_fig *f = rp_fig_new(4, 2);
    double span = 0;
    char rest[512] = "";
    size_t rused = 0;
    for (size_t i = 0; i < n; i++) {
        double ton, tend;
        rpi_time_window(runs[i], &ton, &tend);
        span = fmax(span, tend - ton);
        double trest = rp_json_num(runs[i]->summary, "t_rest_s", NAN);
        if (!isnan(trest) && trest > tend + 0.05 && rused + 120 < sizeof rest)
            rused += (size_t)snprintf(rest + rused, sizeof rest - rused, "%s%s at rest at %.1f s",
                                      rused ? ", " : "", runs[i]->name, trest - ton);
    }
    int marked = 0;
    for (int p = 0; p < 8; p++) {
        rp_axes *ax = rp_fig_axes(f, p);
        rp_axes_xlabel(ax, "time from power-on (s)");
        rp_axes_ylabel(ax, panels[p].label);
        rp_axes_xlim(ax, -0.25, span > 0 ? span * 1.02 : 1);
        rp_axes_margin(ax, 0, 0.06);
        for (size_t i = 0; i < n; i++) {
            double ton, tend;
            rpi_time_window(runs[i], &ton, &tend);
            size_t nt, nv;
            double *t = rp_run_col(runs[i], "t_s", &nt);
            double *v = rp_run_col(runs[i], panels[p].col, &nv);
            if (t && v) {
                double v0 = panels[p].from_launch ? v[0] : 0;
                size_t a = 0, m = 0;
                while (a < nt && t[a] < ton - 0.25)
                    a++;
                for (size_t k = a; k < nt && t[k] <= tend; k++, m++) {
                    t[m] = t[k] - ton;
                    v[m] = (v[k] - v0) * panels[p].scale;
                }
                rp_axes_line(ax, t, v, m, rp_line_style((int)i, run_dash(i)),
                             p == 0 ? runs[i]->name : NULL);
            } else if (!v && i == 0) {
                rp_axes_text(ax, 0, 0, "column not in history.csv", 8, RP_LEFT, RP_BOTTOM);
            }
            free(t);
            free(v);
        }
    }
    /* the papers' numbers as black diamonds: at the paper's time when it
     * gives one, else where the model has that extreme */
    for (size_t i = 0; c->pub && i < n; i++) {
        double ton, tend, td = rp_json_num(runs[i]->summary, "touchdown_t_s", NAN);
        rpi_time_window(runs[i], &ton, &tend);
        for (size_t k = 0; k < sizeof pub_marks / sizeof pub_marks[0]; k++) {
            const pub_mark *pm = &pub_marks[k];
            size_t rows[4], nrow = rpi_pub_find(c->pub, runs[i], 0, pm->quantity, rows, 4);
            if (!nrow)
                continue;
            const hist_panel *hp = &panels[pm->panel];
            double at = NAN, ptime = NAN;
            int cond = pm->cond;
            if (pm->at == AT_MAX || pm->at == AT_MIN) {
                /* the model's extreme of what the panel shows */
                double sgn = (pm->at == AT_MAX ? 1 : -1) * hp->scale;
                hist_extreme(runs[i], hp->col, ton, isnan(td) ? tend : td, cond, sgn > 0 ? 1 : -1,
                             &at);
            } else if (pm->at == AT_END) { /* at rest, inside the frame */
                at = isnan(td) ? tend : fmin(tend, td + 0.5);
            } else if (pm->at == AT_TOUCHDOWN) {
                at = td;
            } else {
                at = ton;
            }
            size_t trow[2];
            if (pm->time_quantity && rpi_pub_find(c->pub, runs[i], 0, pm->time_quantity, trow, 2))
                ptime = rc_csv_num(c->pub->t, trow[0], c->pub->cp);
            double x = !isnan(ptime) ? ptime : at - ton;
            if (isnan(x))
                continue;
            for (size_t q = 0; q < nrow; q++) {
                double y = rc_csv_num(c->pub->t, rows[q], c->pub->cp) * pm->sign;
                if (isnan(y))
                    continue;
                rp_axes *ax = rp_fig_axes(f, pm->panel);
                rp_axes_scatter(ax, &x, &y, 1, q ? RP_MARK_SQUARE : RP_MARK_DIAMOND,
                                rp_rgb(0, 0, 0), 6.5, NULL);
                marked = 1;
            }
        }
    }
    char name[128], cap[900];
    snprintf(name, sizeof name, "%s_histories", tag);
    snprintf(
        cap, sizeof cap,
        "Time histories from power-on (t = 0, as the papers count), cropped to the hop and 1 s "
        "of rest after the last touchdown%s%s%s: range and altitude from the launch point, "
        "pitch, forward velocity as body u (the papers' definition), climb rate (positive "
        "up), rotor speed, thrust and power.%s",
        rest[0] ? " (" : "", rest, rest[0] ? ")" : "",
        marked ? " Black diamonds: the papers' numbers (a square for a second one, such as "
                 "the measured value beside the paper's simulation), at the paper's time "
                 "where it states one, else at the model's time of that extreme."
               : "");
    rpi_emit(c, f, name, 0, cap);
}

void rpi_trajectories(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag, const char *what)
{
    if (n == 0)
        return;
    int obstacles = 0;
    for (size_t i = 0; i < n; i++)
        obstacles |= runs[i]->n_obs > 0;
    char title[256];
    snprintf(title, sizeof title, "%s: path", what);
    /* the path figure below what precedes it when the page has room for
     * it (rp_doc_figure's 300 pt), else on the next page with its heading */
    if (RP_PAGE_H - RP_MARGIN - rp_doc_y(c->doc) < 300 + 90)
        rp_doc_new_page(c->doc);
    rpi_subsection(c, title);
    path_figure(c, runs, n, tag, obstacles);
    rp_doc_new_page(c->doc);
    snprintf(title, sizeof title, "%s: time histories", what);
    rpi_subsection(c, title);
    history_figure(c, runs, n, tag);
}

void rpi_shaping(rp_ctx *c, rp_run *r, const char *tag)
{
    char title[256];
    snprintf(title, sizeof title, "%s: path and cylinder", r->name);
    rpi_subsection(c, title);
    if (r->n_obs == 0)
        rpi_note(c, "No obstacle in snapshots.rcs (missing file or scene without a cylinder).");
    /* a shaped trajectory that climbs far above what it should clear */
    double top = 0;
    for (int k = 0; k < r->n_obs; k++) {
        const rp_obstacle *o = &r->obs[k];
        if (o->kind == 3)
            top = fmax(top, -o->p[4] + o->p[3]);
        else if (o->kind == 2)
            top = fmax(top, -(o->p[2] - o->p[5]));
    }
    size_t na;
    double *alt = rp_run_col(r, "altitude_m", &na), amax = 0;
    for (size_t k = 0; alt && k < na; k++)
        amax = fmax(amax, alt[k]);
    free(alt);
    if (top > 0 && amax > 2 * top + 1)
        rpi_flag(c, r->name, RP_FIND_FLAG,
                 "%s climbs to %.3g m over an obstacle %.3g m high (%.1f times its height): a "
                 "shaped trajectory should clear it, not tower over it.",
                 r->name, amax, top, amax / top);
    rpi_run_findings(c, r);
    rp_run *one[1] = {r};
    path_figure(c, one, 1, tag, 1);
}

void rpi_shaping_controls(rp_ctx *c, rp_run *const *runs, size_t n, const char *tag)
{
    if (n == 0)
        return;
    rpi_subsection(c, n > 1 ? "Shaped trajectories: rotor speed and IM angles"
                            : "Shaped trajectory: rotor speed and IM angles");
    rp_fig *f = rp_fig_new(2, 1);
    rp_axes *a = rp_fig_axes(f, 0), *b = rp_fig_axes(f, 1);
    double span = 0;
    for (size_t i = 0; i < n; i++) {
        double ton, tend;
        rpi_time_window(runs[i], &ton, &tend);
        span = fmax(span, tend - ton);
    }
    static const char *const cols[3] = {"rotor_speed_rpm", "im_azimuth_deg", "im_pitch_deg"};
    static const char *const what[3] = {NULL, "IM azimuth", "IM pitch"};
    char cap[1024];
    size_t used = (size_t)snprintf(cap, sizeof cap,
                                   "Control histories from power-on (t = 0), cropped to the hop "
                                   "and 1 s of rest: rotor speed, and the IM's azimuth about the "
                                   "body z axis (solid) and pitch about the body y axis (dashed). "
                                   "Minimum hull clearance to the obstacle:");
    for (size_t i = 0; i < n; i++) {
        double ton, tend;
        rpi_time_window(runs[i], &ton, &tend);
        for (int k = 0; k < 3; k++) {
            size_t nt, nv;
            double *t = rp_run_col(runs[i], "t_s", &nt), *v = rp_run_col(runs[i], cols[k], &nv);
            size_t m = 0;
            for (size_t q = 0; t && v && q < nt; q++)
                if (t[q] >= ton - 0.25 && t[q] <= tend) {
                    t[m] = t[q] - ton;
                    v[m++] = v[q];
                }
            char lab[160];
            snprintf(lab, sizeof lab, "%s%s%s", runs[i]->name, what[k] ? ", " : "",
                     what[k] ? what[k] : "");
            if (t && v)
                rp_axes_line(k ? b : a, t, v, m,
                             rp_line_style((int)i, k == 2 ? RP_DASHED : RP_SOLID), lab);
            free(t);
            free(v);
        }
        double clr = rp_json_num(runs[i]->summary, "min_obstacle_clearance_m", NAN);
        int hit = (int)rp_json_num(runs[i]->summary, "obstacle_contact", 0);
        if (used + 160 < sizeof cap)
            used += (size_t)snprintf(cap + used, sizeof cap - used, "%s %s %.3g m%s", i ? ";" : "",
                                     runs[i]->name, clr,
                                     hit ? " (the hull CONTACTED the obstacle)" : "");
    }
    snprintf(cap + used, sizeof cap - used, ".");
    for (int k = 0; k < 2; k++) {
        rp_axes *ax = k ? b : a;
        rp_axes_xlabel(ax, "time from power-on (s)");
        rp_axes_ylabel(ax, k ? "IM angle (deg)" : "rotor speed (r/min)");
        rp_axes_xlim(ax, -0.25, span > 0 ? span * 1.02 : 1);
        rp_axes_margin(ax, 0, 0.08);
        rp_axes_legend(ax, RP_LEGEND_BEST);
    }
    char name[128];
    snprintf(name, sizeof name, "%s_controls", tag);
    rpi_emit(c, f, name, 0, cap);
}

void rpi_keyframes(rp_ctx *c, rp_run *const *runs, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char title[256];
        snprintf(title, sizeof title, "Key frames: %s", runs[i]->name);
        rpi_subsection(c, title);
        if (c->opt->no_keyframes) {
            rpi_note(c, "Key frames left out (--no-keyframes).");
            continue;
        }
        if (runs[i]->n_keyframes == 0) {
            char note[512];
            snprintf(note, sizeof note,
                     "No rendered key frames in %s/keyframes/ (the renderer was not available or "
                     "failed; rotochute render writes them).",
                     runs[i]->dir);
            rpi_note(c, note);
            continue;
        }
        for (size_t k = 0; k < runs[i]->n_keyframes; k++) {
            const char *p = runs[i]->keyframes[k], *base = strrchr(p, '/');
            base = base ? base + 1 : p;
            char cap[512];
            if (!strcmp(base, "contact_sheet.png")) {
                snprintf(cap, sizeof cap,
                         "%s: launch, apex, touchdown and rest, rendered from "
                         "the snapshots%s.",
                         runs[i]->name,
                         runs[i]->n_obs ? " by the side camera, which keeps the obstacle in view"
                                        : "");
            } else { /* a file name as words: "apex_side.png" -> "apex side" */
                snprintf(cap, sizeof cap, "%s: %s", runs[i]->name, base);
                char *dot = strrchr(cap, '.');
                if (dot && !strcmp(dot, ".png"))
                    *dot = '\0';
                for (char *q = cap; *q; q++)
                    if (*q == '_')
                        *q = ' ';
            }
            if (rp_doc_image(c->doc, p, 330, cap) < 0) {
                char note[512];
                snprintf(note, sizeof note, "%s: not a readable PNG; skipped.", p);
                rpi_note(c, note);
            }
        }
    }
}

/* ---- `rotochute report SCENE...` ----------------------------------------- */
typedef struct scenes_arg {
    rp_run *runs;
    rp_run **ptr;
    size_t n;
    const char *sub;
} scenes_arg;

/* A run against the papers: its validation case's worst deviation, or why
 * it has none (only when the report has the validation table). */
static void pub_finding(rp_ctx *c, const rp_run *r)
{
    if (!c->pub)
        return;
    char why[400], area[96];
    int k = rpi_pub_counterpart(c->pub, r, why, sizeof why);
    snprintf(area, sizeof area, "%s vs the papers", r->name);
    char lead[160];
    /* a run of another name with the case's parameters: say which it is */
    const char *cs = k >= 0 ? c->pub->cases[k] : "", *sc = k >= 0 ? c->pub->scenes[k] : "";
    if (strcmp(cs, sc))
        snprintf(lead, sizeof lead, "matches %s (published, case %s): ", sc, cs);
    else
        snprintf(lead, sizeof lead, "matches %s (published): ", sc);
    if (k >= 0)
        rpi_pub_case_flag(c, k, area, strcmp(c->pub->scenes[k], r->name) ? lead : NULL);
    else
        rpi_flag(c, area, RP_FIND_NOTE, "%s.", why);
    /* a run folder of an older engine beside a table of this one */
    double ve = rp_json_num(r->summary, "engine_version", NAN),
           vc = k >= 0 && c->pub->sums[k] ? rp_json_num(c->pub->sums[k], "engine_version", NAN)
                                          : NAN;
    if (k >= 0 && !isnan(vc) && !isnan(ve) && ve != vc)
        rpi_flag(c, area, RP_FIND_NOTE,
                 "run made by engine version %.0f, the validation table by version %.0f: the "
                 "model column is the run's, the deviation in the row above the table's; run the "
                 "scene again.",
                 ve, vc);
}

static void scenes_body(rp_ctx *c, void *argp)
{
    const scenes_arg *a = argp;
    rp_run *runs = a->runs;
    size_t n = a->n;
    rpi_title_page(c, "Hopping rotochute: design review", a->sub, runs, n,
                   "What a reviewer must not miss in the scenes of this report: runs that do not "
                   "hop (skid, tumble, no lift-off) or land on their side, and obstacles touched. "
                   "The page column gives where each is shown.");
    rpi_section(c, "Parameters");
    if (n == 1)
        rpi_param_tables(c, runs, n);
    else
        rpi_param_compare(c, a->ptr, n);
    rpi_section(c, "Figures of merit");
    for (size_t g = 0; g < n; g += 4)
        rpi_summary_table(c, a->ptr + g, n - g < 4 ? n - g : 4);
    for (size_t i = 0; i < n; i++) {
        rpi_run_findings(c, &runs[i]);
        pub_finding(c, &runs[i]);
    }
    rpi_section(c, "Trajectories");
    /* scenes with obstacles get the shaping pages; the others share figures */
    rp_run **plain = calloc(n, sizeof *plain);
    size_t np = 0;
    for (size_t i = 0; plain && i < n; i++)
        if (runs[i].n_obs == 0)
            plain[np++] = &runs[i];
    for (size_t g = 0; g < np; g += 4) {
        char tag[64];
        snprintf(tag, sizeof tag, "scenes%zu", g / 4 + 1);
        rpi_trajectories(c, plain + g, np - g < 4 ? np - g : 4, tag, np > 4 ? "Group" : "Scenes");
        if (g + 4 < np)
            rp_doc_new_page(c->doc);
    }
    free(plain);
    rp_run *shaped[4];
    size_t nsh = 0;
    for (size_t i = 0; i < n; i++) {
        if (runs[i].n_obs == 0)
            continue;
        rp_doc_new_page(c->doc);
        char tag[128];
        snprintf(tag, sizeof tag, "%s", runs[i].name);
        rpi_shaping(c, &runs[i], tag);
        if (nsh < 4)
            shaped[nsh++] = &runs[i];
    }
    if (nsh) {
        rp_doc_new_page(c->doc);
        rpi_shaping_controls(c, shaped, nsh, "shaped");
    }
    rpi_section(c, "Key frames");
    rpi_keyframes(c, a->ptr, n);
}

int rp_report_scenes(const rp_options *opt, const char *const *run_dirs, size_t n, rp_error *err)
{
    if (n == 0) {
        rp_error_set(err, "report: no run directories");
        return -1;
    }
    rp_run *runs = calloc(n, sizeof *runs);
    rp_run **ptr = calloc(n, sizeof *ptr);
    int rc = -1, hval = 0; /* hval: 1 the table loaded, 2 and its cases */
    size_t loaded = 0;
    rc_csv val;
    rp_pub pub;
    if (!runs || !ptr) {
        rp_error_set(err, "report: out of memory");
        goto done;
    }
    for (; loaded < n; loaded++) {
        if (rp_run_load(&runs[loaded], run_dirs[loaded], err) < 0)
            goto done;
        if (opt->keyframe_dirs && opt->keyframe_dirs[loaded])
            rp_run_keyframes_from(&runs[loaded], opt->keyframe_dirs[loaded]);
        ptr[loaded] = &runs[loaded];
    }
    char sub[512] = "";
    size_t used = 0;
    for (size_t i = 0; i < n && used + 80 < sizeof sub; i++)
        used +=
            (size_t)snprintf(sub + used, sizeof sub - used, "%s%s", i ? ", " : "", runs[i].name);
    scenes_arg a = {runs, ptr, n, sub};
    if (opt->validation_csv) {
        static const char *const need[] = {"case", "quantity", "published", "simulated", "pass"};
        if (rc_csv_load(&val, opt->validation_csv, 0, err->msg, sizeof err->msg) < 0)
            goto done;
        hval = 1;
        if (rc_csv_require(&val, need, 5, err->msg, sizeof err->msg) < 0)
            goto done;
        rpi_pub_init(&pub, &val, opt->validation_csv);
        hval = 2;
    }
    rc = rpi_two_pass(opt, "Hopping rotochute: design review", err, scenes_body, &a,
                      hval ? &pub : NULL);
done:
    if (hval == 2)
        rpi_pub_free(&pub);
    if (hval)
        rc_csv_free(&val);
    for (size_t i = 0; i < loaded; i++)
        rp_run_free(&runs[i]);
    free(runs);
    free(ptr);
    return rc;
}
