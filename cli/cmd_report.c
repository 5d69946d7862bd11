/* cmd_report.c - `rotochute report SCENE|RUNDIR... --out report.pdf` and
 * `rotochute report paper --out report.pdf`: runs what is not cached (engine
 * API, sweep, validate, render), then hands the files to rc_reports. */
#include <dirent.h>
#include <errno.h>
#include <getopt.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <unistd.h>

#if defined(__has_include)
#if __has_include("rc_buildinfo.h")
#include "rc_buildinfo.h"
#endif
#endif
#include "calib.h"
#include "cli.h"
#include "opt.h"
#include "rc_base.h"
#include "rc_render.h"
#include "rotochute.h"
#include "rp_json.h"
#include "rp_report.h"
#include "rp_util.h"
#include "studies.h"

#define PATHMAX 4096

/* snprintf through vsnprintf: paths are checked by length where it matters,
 * and the compiler's truncation guesses about PATHMAX buffers are noise. */
static int pfmt(char *dst, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int pfmt(char *dst, size_t cap, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(dst, cap, fmt, ap);
    va_end(ap);
    return n;
}

typedef struct report_args {
    const char *out, *figures, *formats, *work, *data;
    const char *sets[64];
    int nsets;
    int rerun, render, jobs, partial, no_keyframes;
    const char *inputs[64];
    int ninputs;
    int paper;
    const char *assets; /* rc_run_options.assets_dir: $ROTOCHUTE_ASSETS, or an installed copy's */
} report_args;

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: rotochute report SCENE.yaml|RUNDIR... --out report.pdf [options]\n"
            "       rotochute report paper --out report.pdf [options]\n"
            "Builds the design-review PDF. A SCENE is run into WORK/NAME/ unless a run of the\n"
            "same resolved parameters and engine version is there; a RUNDIR (holding\n"
            "summary.json and history.csv) is used as is. `paper` gathers systems 1 and 2,\n"
            "the 2009 validation hop and hop sequence, the shaped trajectories, every study\n"
            "of scenes/studies/ (WORK/studies/NAME/results.csv) and the validation table\n"
            "(WORK/validation/validation.csv), each made again when its key (study.key,\n"
            "validation.key) does not match the engine and the inputs now.\n"
            "options:\n"
            "  --out FILE          the PDF (written to a temporary, renamed when complete)\n"
            "  --figures DIR       also export every figure on its own\n"
            "  --formats LIST      figure formats, comma-separated: pdf,svg,png (default all)\n"
            "  --work DIR          where runs and studies are cached (default report-work)\n"
            "  --data DIR          the folder holding scenes/, for paper mode and the papers'\n"
            "                      numbers of a scene report (default: ./, then\n"
            "                      the installed or built program's data folder)\n"
            "  --set KEY=VALUE     override a scene key for every scene run\n"
            "  --rerun             run the scenes, studies and validation even when cached\n"
            "  --no-render         do not call the renderer for key frames\n"
            "  --no-keyframes      leave key-frame images out of the report\n"
            "  --jobs N            passed to `rotochute sweep` in paper mode\n"
            "  --partial           paper mode: a study or table that cannot be produced\n"
            "                      becomes a note in the report instead of an error\n"
            "With SOURCE_DATE_EPOCH set, the same inputs give a byte-identical PDF.\n"
            "Exit status: 0 ok, 1 runtime failure, 2 bad input (missing or malformed files).\n");
}

/* "A/B" into dst; -1 when it does not fit (cap is not known to the
 * compiler here, so no truncation warnings at the call sites). */
static int pjoin(char *dst, size_t cap, const char *a, const char *b)
{
    int n = pfmt(dst, cap, "%s/%s", a, b);
    return n < 0 || (size_t)n >= cap ? -1 : 0;
}

static int pcopy(char *dst, size_t cap, const char *a)
{
    int n = pfmt(dst, cap, "%s", a);
    return n < 0 || (size_t)n >= cap ? -1 : 0;
}

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static int is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

/* A cached run is usable when both files are there and the scene has the
 * same run identity as when it ran (WORK/NAME/scene.canonical holds
 * rc_run_identity: the engine version and the resolved parameters, so
 * includes and --set count, the key of the sweep's cache too; then a line
 * "hull HASH-LENGTH" of the hull file it flew, as the validation key's:
 * run_marker). */
static int cached(const char *dir, const char *identity, const char **why)
{
    char sj[PATHMAX], hc[PATHMAX], cf[PATHMAX];
    pfmt(sj, sizeof sj, "%s/summary.json", dir);
    pfmt(hc, sizeof hc, "%s/history.csv", dir);
    pfmt(cf, sizeof cf, "%s/scene.canonical", dir);
    *why = "no complete run there";
    if (!is_file(sj) || !is_file(hc) || !is_file(cf))
        return 0;
    rp_error e;
    size_t n;
    char *old = rp_read_file(cf, &n, &e);
    int same = old && identity && !strcmp(old, identity);
    free(old);
    *why = "its scene.canonical differs: the parameters, the engine version or the hull changed";
    return same;
}

/* The key frames of an earlier run of the scene are stale once it runs
 * again: the one file this command writes there goes (nothing else does). */
static void clear_keyframes(const char *dir)
{
    char f[PATHMAX];
    pfmt(f, sizeof f, "%s/keyframes/contact_sheet.png", dir);
    remove(f);
}

static int has_suffix(const char *s, const char *suf)
{
    size_t n = strlen(s), k = strlen(suf);
    return n > k && !strcmp(s + n - k, suf);
}

/* scene.canonical's text: the run identity, then the hull line (malloc'd;
 * NULL when memory is short). */
static char *run_marker(const rc_scene *s, const char *assets)
{
    char *id = rc_run_identity(s), hull[PATHMAX], val[48];
    rc_scene_hull_path(s, assets, hull, sizeof hull);
    rc_hash_file(hull, val, sizeof val);
    size_t n = id ? strlen(id) + sizeof val + 8 : 0;
    char *m = id ? malloc(n) : NULL;
    if (m)
        pfmt(m, n, "%shull %s\n", id, val);
    free(id);
    return m;
}

/* Run SCENE into WORK/NAME (or reuse it); dir receives the directory. */
static int run_scene(const report_args *a, const char *scene_path, char *dir, size_t cap)
{
    rc_error err;
    rc_scene *s = rc_scene_load(scene_path, &err);
    if (!s) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        return 2;
    }
    for (int k = 0; k < a->nsets; k++) {
        if (rc_scene_set_arg(s, a->sets[k], &err) != RC_OK) {
            fprintf(stderr, "rotochute report: --set %s: %s\n", a->sets[k], err.msg);
            rc_scene_free(s);
            return 2;
        }
    }
    char name[256];
    pfmt(dir, cap, "%s/%s", a->work, rc_folder_name(rc_scene_name(s), name, sizeof name));
    char *canonical = run_marker(s, a->assets);
    const char *why = "--rerun";
    if (!a->rerun && cached(dir, canonical, &why)) {
        fprintf(stderr, "rotochute report: %s: using the cached run in %s\n", scene_path, dir);
        free(canonical);
        rc_scene_free(s);
        return 0;
    }
    /* a stale marker must not survive a failed re-run */
    char cf[PATHMAX];
    pfmt(cf, sizeof cf, "%s/scene.canonical", dir);
    remove(cf);
    if (rc_mkdir_p(dir, err.msg, sizeof err.msg) != 0) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        free(canonical);
        rc_scene_free(s);
        return 1;
    }
    fprintf(stderr, "rotochute report: running %s into %s (%s)\n", scene_path, dir, why);
    rc_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.write_history = 1;
    opt.write_snapshots = 1;
    opt.quiet = 1;
    opt.assets_dir = a->assets;
    rc_summary sum;
    int rc = rc_run(s, &opt, &sum, &err);
    rc_scene_free(s);
    if (rc != RC_OK) {
        fprintf(stderr, "rotochute report: %s: %s\n", scene_path, err.msg);
        free(canonical);
        return rc;
    }
    clear_keyframes(dir);
    /* the cache's marker, last: without it the run is redone */
    if (canonical &&
        rc_out_write_file(cf, canonical, strlen(canonical), 0, err.msg, sizeof err.msg) != 0) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        free(canonical);
        return 1;
    }
    free(canonical);
    return 0;
}

static int has_png(const char *kd)
{
    DIR *dp = opendir(kd);
    int any = 0;
    if (dp) {
        struct dirent *de;
        while ((de = readdir(dp)))
            if (has_suffix(de->d_name, ".png")) /* not a temporary's .part */
                any = 1;
        closedir(dp);
    }
    return any;
}

/* A run whose scene has obstacles: its key frames come from the side camera,
 * which keeps the obstacle in view (the follow camera loses it; the top
 * camera's framing fills the picture with a large cylinder). */
static int run_has_obstacles(const char *dir)
{
    char sj[PATHMAX];
    pfmt(sj, sizeof sj, "%s/summary.json", dir);
    rp_error e;
    rp_json *j = rp_json_load(sj, &e);
    const rp_json *o = j ? rp_json_get(rp_json_get(j, "parameters"), "obstacles") : NULL;
    int yes = o && o->type == RP_JARR && o->n > 0;
    rp_json_free(j);
    return yes;
}

/* Key frames: DIR/keyframes/\*.png (kd) when there; otherwise ask the
 * renderer for a contact sheet once, into kd (failure only leaves a note on
 * the page). */
static void ensure_keyframes(const report_args *a, const char *dir, const char *kd)
{
    char snaps[PATHMAX], sheet[PATHMAX];
    pfmt(snaps, sizeof snaps, "%s/snapshots.rcs", dir);
    if (!a->render || !is_file(snaps) || has_png(kd))
        return;
    if (rc_mkdir_p(kd, NULL, 0) != 0)
        return;
    pjoin(sheet, sizeof sheet, kd, "contact_sheet.png");
    int obstacles = run_has_obstacles(dir);
    fprintf(stderr,
            "rotochute report: rendering key frames: rotochute render %s --contact-sheet %s%s\n",
            snaps, sheet, obstacles ? " --camera side" : "");
    /* what `rotochute render SNAPS --contact-sheet SHEET [--camera side]` does */
    rc_render_opts o;
    rc_render_opts_init(&o);
    o.verbose = 1;
    o.time_auto = 1;
    o.contact_sheet = sheet;
    o.assets_dir = a->assets;
    char err[1024] = "";
    if ((obstacles && rc_render_parse_cameras("side", &o) != 0) ||
        rc_render(snaps, &o, err, sizeof err) != 0)
        fprintf(stderr, "rotochute report: key frames not rendered (%s); the report notes it\n",
                err[0] ? err : "failed");
}

/* "wrote FILE (N pages, 2.9 MB)" */
static void report_written(const char *path, int pages)
{
    struct stat st;
    double sz = stat(path, &st) == 0 ? (double)st.st_size : 0;
    char size[32];
    if (sz >= 1e6)
        pfmt(size, sizeof size, "%.1f MB", sz / 1e6);
    else
        pfmt(size, sizeof size, "%.0f kB", sz / 1e3);
    fprintf(stderr, "rotochute report: wrote %s (%d pages, %s)\n", path, pages, size);
}

/* "commit 1a2b3c4d5e6f, built 2026-12-16 19:30 UTC" and "Linux 6.1.0 x86_64, 2 CPUs" */
static void build_and_machine(char *build, size_t bcap, char *machine, size_t mcap)
{
#ifdef RC_GIT_COMMIT
    const char *commit = RC_GIT_COMMIT;
#else
    const char *commit = "";
#endif
#ifdef RC_BUILD_TIME
    const char *built = RC_BUILD_TIME;
#else
    const char *built = "";
#endif
    pfmt(build, bcap, "%s%s%s%s", *commit ? "commit " : "commit unknown", commit,
         *built ? ", built " : "", built);
    struct utsname u;
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    if (uname(&u) == 0)
        pfmt(machine, mcap, "%s %s %s, %ld CPU%s", u.sysname, u.release, u.machine, ncpu,
             ncpu == 1 ? "" : "s");
    else
        pfmt(machine, mcap, "unknown machine");
}

enum {
    O_OUT = 256,
    O_FIGURES,
    O_FORMATS,
    O_WORK,
    O_DATA,
    O_SET,
    O_JOBS,
    O_RERUN,
    O_NOKEY,
    O_PARTIAL,
    O_NORENDER
};

static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                         {"out", required_argument, NULL, O_OUT},
                                         {"figures", required_argument, NULL, O_FIGURES},
                                         {"formats", required_argument, NULL, O_FORMATS},
                                         {"work", required_argument, NULL, O_WORK},
                                         {"data", required_argument, NULL, O_DATA},
                                         {"set", required_argument, NULL, O_SET},
                                         {"rerun", no_argument, NULL, O_RERUN},
                                         {"no-render", no_argument, NULL, O_NORENDER},
                                         {"no-keyframes", no_argument, NULL, O_NOKEY},
                                         {"jobs", required_argument, NULL, O_JOBS},
                                         {"partial", no_argument, NULL, O_PARTIAL},
                                         {NULL, 0, NULL, 0}};

/* One option into a: 0, -1 after --help, or 2 (bad, one line printed). */
static int report_option(int c, const char *v, report_args *a)
{
    switch (c) {
    case 'h':
        usage(stdout);
        return -1;
    case O_OUT:
        a->out = v;
        return 0;
    case O_FIGURES:
        a->figures = v;
        return 0;
    case O_FORMATS:
        a->formats = v;
        return 0;
    case O_WORK:
        a->work = v;
        return 0;
    case O_DATA:
        a->data = v;
        return 0;
    case O_SET:
        if (a->nsets >= 64) {
            fprintf(stderr, "rotochute report: --set: more than 64 options; expected at most 64\n");
            return 2;
        }
        a->sets[a->nsets++] = v;
        return 0;
    case O_JOBS:
        return opt_int("report", "--jobs", v, 1, 1024, &a->jobs) != 0 ? 2 : 0;
    case O_RERUN:
        a->rerun = 1;
        return 0;
    case O_NOKEY:
        a->no_keyframes = 1;
        a->render = 0;
        return 0;
    case O_PARTIAL:
        a->partial = 1;
        return 0;
    case O_NORENDER:
        a->render = 0;
        return 0;
    default:
        return 2;
    }
}

static int parse_args(int argc, char **argv, report_args *a)
{
    memset(a, 0, sizeof *a);
    a->work = "report-work";
    a->render = 1;
    a->assets = getenv("ROTOCHUTE_ASSETS"); /* read here only: the libraries read no environment */
    const char *v;
    int c, state = 0;
    while ((c = opt_next("report", argc, argv, "h", longopts, &state, &v)) != -1) {
        int r = report_option(c, v, a);
        if (r)
            return r;
    }
    for (int i = state; i < argc; i++) {
        if (a->ninputs >= 64) {
            fprintf(stderr, "rotochute report: '%s': more than 64 inputs; expected at most 64\n",
                    argv[i]);
            return 2;
        }
        a->inputs[a->ninputs++] = argv[i];
    }
    if (!a->out) {
        fprintf(stderr, "rotochute report: --out FILE.pdf is required\n");
        return 2;
    }
    if (a->ninputs == 0) {
        fprintf(stderr, "rotochute report: expected SCENE files, run directories or `paper`\n");
        return 2;
    }
    if (a->ninputs == 1 && !strcmp(a->inputs[0], "paper"))
        a->paper = 1;
    if (a->formats) {
        char tmp[128];
        pfmt(tmp, sizeof tmp, "%s", a->formats);
        char *save = NULL;
        for (char *t = strtok_r(tmp, ",", &save); t; t = strtok_r(NULL, ",", &save))
            if (strcmp(t, "pdf") && strcmp(t, "svg") && strcmp(t, "png")) {
                fprintf(stderr, "rotochute report: --formats: '%s' is not pdf, svg or png\n", t);
                return 2;
            }
    }
    return 0;
}

static void command_line(int argc, char **argv, char *buf, size_t cap)
{
    size_t used = (size_t)pfmt(buf, cap, "rotochute");
    for (int i = 0; i < argc && used + 2 < cap; i++) {
        int w = pfmt(buf + used, cap - used, " %s", argv[i]);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

/* ---- the keys of the validation table and the studies ---------------------- */
/* WORK/validation/validation.key and WORK/studies/NAME/study.key: what the
 * table or the study's results were made from, one "WHAT VALUE" line each
 * after the format line (the engine version, hashes of the inputs), then the
 * hashes of the files the report reads, so that a file written over by hand
 * is not taken for the one the key describes. Reused when every line is the
 * same, made again otherwise (ensure_validation, ensure_study). */
#define VKEY_MAX 24

enum { VK_HASH, VK_SHOWN, VK_OUTPUT, VK_OPTIONAL /* an output some inputs do not give */ };
typedef struct vkey_line {
    char what[64], val[48];
    char desc[640]; /* for the message: "the resolved parameters of PATH" */
    int kind;       /* VK_HASH, VK_SHOWN (values a reader knows), VK_OUTPUT (a file read), ... */
} vkey_line;

typedef struct vkey {
    const char *format; /* the first line: "rotochute-validation-key 1" */
    vkey_line l[VKEY_MAX];
    int n;
} vkey;

static vkey_line *vkey_add(vkey *k, int kind, const char *what, const char *desc)
{
    static vkey_line spare; /* past VKEY_MAX (not reached: 15 lines at most) */
    vkey_line *l = k->n < VKEY_MAX ? &k->l[k->n++] : &spare;
    pcopy(l->what, sizeof l->what, what);
    pcopy(l->desc, sizeof l->desc, desc);
    pcopy(l->val, sizeof l->val, "unknown");
    l->kind = kind;
    return l;
}

static void vkey_engine(vkey *k)
{
    pfmt(vkey_add(k, VK_SHOWN, "engine_version", "the engine version (RC_ENGINE_VERSION)")->val,
         sizeof k->l[0].val, "%d", RC_ENGINE_VERSION);
}

/* The key file's text (malloc'd). */
static char *vkey_text(const vkey *k)
{
    size_t cap = strlen(k->format) + 2 + (size_t)k->n * (64 + 48 + 2), used = 0;
    char *t = malloc(cap);
    if (t) {
        used = (size_t)pfmt(t, cap, "%s\n", k->format);
        for (int i = 0; i < k->n; i++)
            used += (size_t)pfmt(t + used, cap - used, "%s %s\n", k->l[i].what, k->l[i].val);
    }
    return t;
}

/* Why the file is to be made again (into why), or 0 when the key file old
 * (NULL: none) is the one these inputs and files give. */
static int vkey_stale(const vkey *k, const char *old, char *why, size_t cap)
{
    size_t nf = strlen(k->format);
    if (!old || strncmp(old, k->format, nf) || old[nf] != '\n') {
        pfmt(why, cap, "%s",
             old ? "its key file is of another format, an older rotochute's"
                 : "it has no key file: made by an older rotochute, or by hand");
        return 1;
    }
    for (int i = 0; i < k->n; i++) {
        const vkey_line *l = &k->l[i];
        char pat[80], was[48] = "";
        pfmt(pat, sizeof pat, "\n%s ", l->what);
        const char *o = strstr(old, pat);
        if (o)
            pfmt(was, sizeof was, "%.*s", (int)strcspn(o + strlen(pat), "\n"), o + strlen(pat));
        if (l->kind == VK_OPTIONAL && !strcmp(was, l->val))
            continue;
        if (!strcmp(l->val, "unknown"))
            pfmt(why, cap, "%s cannot be read", l->desc);
        else if (!strcmp(l->val, "missing"))
            pfmt(why, cap, "%s is missing", l->desc);
        else if (!o)
            pfmt(why, cap, "its key file does not give %s", l->desc);
        else if (strcmp(was, l->val) && l->kind == VK_SHOWN)
            pfmt(why, cap, "%s changed: %s in its key file, %s now", l->desc, was, l->val);
        else if (strcmp(was, l->val))
            pfmt(why, cap, "%s changed%s", l->desc,
                 l->kind == VK_OUTPUT ? " since its key was written" : "");
        else
            continue;
        return 1;
    }
    char *now = vkey_text(k);
    int same = now && !strcmp(now, old);
    free(now);
    if (!same)
        pfmt(why, cap, "its key file has lines of no input of this rotochute");
    return !same;
}

/* Whether the file main (its folder's key file kf) is to be made again: 1
 * and why, or 0. */
static int vkey_check(const vkey *k, const char *kf, const char *main, int rerun, char *why,
                      size_t cap)
{
    if (!is_file(main)) {
        pfmt(why, cap, "there is no %s", main);
        return 1;
    }
    if (rerun) {
        pfmt(why, cap, "--rerun");
        return 1;
    }
    rp_error re;
    char *old = is_file(kf) ? rp_read_file(kf, NULL, &re) : NULL;
    int stale = vkey_stale(k, old, why, cap);
    free(old);
    return stale;
}

/* The key file, last (rc_out: complete or absent); a failure is only
 * said: the file is then made again next time. */
static void vkey_write(const vkey *k, const char *kf)
{
    char e[1024];
    char *text = vkey_text(k);
    if (!text || rc_out_write_file(kf, text, strlen(text), 0, e, sizeof e) != 0)
        fprintf(stderr, "rotochute report: %s: %s (made again next time)\n", kf,
                text ? e : "out of memory");
    free(text);
}

/* ---- paper mode ------------------------------------------------------------ */
/* The study file of a docs/data.md section C study: scenes/studies/<prefix>*.yaml */
static int find_study(const char *data, const char *prefix, char *name, size_t cap)
{
    char sd[PATHMAX];
    pfmt(sd, sizeof sd, "%s/scenes/studies", data);
    DIR *dp = opendir(sd);
    if (!dp)
        return 0;
    struct dirent *de;
    char best[256] = "";
    while ((de = readdir(dp))) {
        size_t n = strlen(de->d_name);
        if (n > 5 && !strcmp(de->d_name + n - 5, ".yaml") &&
            !strncmp(de->d_name, prefix, strlen(prefix)) && (n - 5) < sizeof best) {
            if (!best[0] || strcmp(de->d_name, best) < 0) {
                memcpy(best, de->d_name, n - 5);
                best[n - 5] = '\0';
            }
        }
    }
    closedir(dp);
    if (!best[0])
        return 0;
    pfmt(name, cap, "%s", best);
    return 1;
}

/* `rotochute sweep STUDY --out OUTDIR --jobs JOBS` through the studies
 * library (the same cache under OUTDIR/cache): 0, or the sweep's exit
 * status (2 bad study, 1 runtime failure) after one message. */
static int sweep_study(const char *study, const char *outdir, int jobs, const char *assets)
{
    rc_error err = {0};
    rc_study *st = rc_study_load(study, &err);
    if (!st) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        return 2;
    }
    rc_sweep_options o = {.jobs = jobs, .out_dir = outdir, .use_cache = 1, .assets_dir = assets};
    int rc = rc_sweep_run(st, &o, &err);
    if (rc != RC_OK)
        fprintf(stderr, "rotochute report: sweep: %s\n", err.msg);
    rc_study_free(st);
    return rc == RC_OK ? 0 : rc == RC_ERR_INPUT ? 2 : 1;
}

/* `rotochute validate --out VDIR --scenes SDIR` through the calibration
 * library: 0 with VDIR/validation.csv written, else non-zero after one
 * message (a quantity outside its tolerance still writes the table). */
static int validate_into(const char *sdir, const char *assets, const char *vdir, const char *vcsv)
{
    rc_calib_table t = {0};
    rc_error err = {0};
    int rc = rc_calib_validate(sdir, assets, vdir, &t, &err);
    if (rc == 0)
        rc = rc_calib_table_write_csv(&t, vcsv, &err);
    if (rc)
        fprintf(stderr, "rotochute report: validate: %s\n", err.msg);
    rc_calib_table_free(&t);
    return rc;
}

/* A study's key (WORK/studies/NAME/study.key): the engine version, the
 * hash of the study file's bytes and of its first case's run identity and
 * hull (run_marker: the base scene with the study's settings, includes and
 * all: every other case and break-even evaluation differs from it only by
 * values the study file gives); then the files the report reads. */
#define STUDY_KEY "rotochute-study-key 1"

static void study_key_inputs(vkey *k, const char *study, const char *assets)
{
    char desc[PATHMAX + 64], h[33];
    vkey_engine(k);
    pfmt(desc, sizeof desc, "the study file %s", study);
    rc_hash_file(study, vkey_add(k, VK_HASH, "study", desc)->val, sizeof k->l[0].val);
    pfmt(desc, sizeof desc, "the resolved parameters and hull of its base scene (%s, first case)",
         study);
    vkey_line *lb = vkey_add(k, VK_HASH, "base", desc);
    rc_error err = {0};
    rc_study *st = rc_study_load(study, &err);
    rc_scene *sc = st && rc_study_n_cases(st) ? rc_study_case_scene(st, 0, &err) : NULL;
    char *id = sc ? run_marker(sc, assets) : NULL; /* the hull's bytes too */
    if (id) {
        rc_hash_text(id, "", h);
        pcopy(lb->val, sizeof lb->val, h);
    }
    free(id);
    rc_scene_free(sc);
    rc_study_free(st);
}

static void study_key_outputs(vkey *k, const char *outdir)
{
    static const char *const files[4] = {"results.csv", "derived.csv", "ellipses.csv",
                                         "breakeven.csv"};
    for (int i = 0; i < 4; i++) {
        char path[PATHMAX], what[64];
        pjoin(path, sizeof path, outdir, files[i]);
        pfmt(what, sizeof what, "output %s", files[i]);
        rc_hash_file(path, vkey_add(k, i ? VK_OPTIONAL : VK_OUTPUT, what, path)->val,
                     sizeof k->l[0].val);
    }
}

static int ensure_study(const report_args *a, const char *data, const char *prefix, char *results,
                        size_t cap, char *outdir, size_t ocap, char *notes, size_t ncap)
{
    char name[256];
    results[0] = '\0';
    if (!find_study(data, prefix, name, sizeof name)) {
        size_t used = strlen(notes);
        pfmt(notes + used, ncap - used,
             "No study file scenes/studies/%s*.yaml: its figures are skipped.\n", prefix);
        return 0;
    }
    pfmt(outdir, ocap, "%s/studies/%s", a->work, name);
    pjoin(results, cap, outdir, "results.csv");
    char study[PATHMAX];
    pfmt(study, sizeof study, "%s/scenes/studies/%s.yaml", data, name);
    int jobs = a->jobs > 0 ? a->jobs : 2;
    vkey k = {.format = STUDY_KEY};
    study_key_inputs(&k, study, a->assets);
    int ninputs = k.n;
    study_key_outputs(&k, outdir);
    char kf[PATHMAX], why[PATHMAX + 128];
    pjoin(kf, sizeof kf, outdir, "study.key");
    if (!vkey_check(&k, kf, results, a->rerun, why, sizeof why)) {
        fprintf(stderr,
                "rotochute report: using the results of %s in %s: its key study.key matches "
                "(engine %d, the same study file and base scene)\n",
                name, outdir, RC_ENGINE_VERSION);
        return 0;
    }
    fprintf(stderr,
            "rotochute report: sweeping %s (%s): rotochute sweep %s --out %s --jobs %d (the "
            "cases in its cache are not run again)\n",
            name, why, study, outdir, jobs);
    remove(kf);
    int rc = sweep_study(study, outdir, jobs, a->assets);
    if (rc == 0 && is_file(results)) {
        k.n = ninputs;
        study_key_outputs(&k, outdir);
        vkey_write(&k, kf);
    }
    if (rc != 0 || !is_file(results)) {
        fprintf(stderr,
                "rotochute report: %s: the sweep failed (status %d); run "
                "`rotochute sweep %s --out %s` and retry\n",
                results, rc, study, outdir);
        if (a->partial) {
            size_t used = strlen(notes);
            pfmt(notes + used, ncap - used, "%s: the sweep failed: skipped.\n", results);
            results[0] = '\0';
            return 0;
        }
        return 2;
    }
    return 0;
}

/* The folder holding the bundled scenes/: --data, ROTOCHUTE_DATA, the
 * working folder, then next to the program (installed: BIN/../share/rotochute;
 * built: the build folder's source tree), then the configured install and
 * source folders. */
static int has_scenes(const char *dir)
{
    char p[PATHMAX];
    return pjoin(p, sizeof p, dir, "scenes/system1.yaml") == 0 && is_file(p);
}

static int find_data(const report_args *a, char *out, size_t cap, int quiet)
{
    char tried[2048] = "";
    size_t used = 0;
    const char *cand[8];
    int nc = 0;
    char exe_share[PATHMAX] = "", exe_up[PATHMAX] = "";
    if (a->data) {
        if (has_scenes(a->data))
            return pcopy(out, cap, a->data);
        fprintf(stderr,
                "rotochute report: --data %s: no scenes/system1.yaml there; expected the "
                "folder holding the bundled scenes/\n",
                a->data);
        return -1;
    }
    const char *env = getenv("ROTOCHUTE_DATA");
    if (env && *env)
        cand[nc++] = env;
    cand[nc++] = ".";
    char exe[PATHMAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            pfmt(exe_share, sizeof exe_share, "%s/../share/rotochute", exe);
            pfmt(exe_up, sizeof exe_up, "%s/..", exe);
            cand[nc++] = exe_share;
            cand[nc++] = exe_up;
        }
    }
#ifdef RC_DATA_DIR
    cand[nc++] = RC_DATA_DIR;
#endif
#ifdef RC_SOURCE_DIR
    cand[nc++] = RC_SOURCE_DIR;
#endif
    for (int k = 0; k < nc; k++) {
        if (has_scenes(cand[k])) {
            char real[PATHMAX];
            /* "BIN/../share/rotochute" read as the folder it is */
            if (!strcmp(cand[k], ".") || !realpath(cand[k], real))
                return pcopy(out, cap, cand[k]);
            return pcopy(out, cap, real);
        }
        if (used + strlen(cand[k]) + 4 < sizeof tried)
            used +=
                (size_t)pfmt(tried + used, sizeof tried - used, "%s%s", used ? ", " : "", cand[k]);
    }
    if (!quiet)
        fprintf(stderr,
                "rotochute report: paper: cannot find the bundled scenes "
                "(scenes/system1.yaml) in %s; pass --data DIR, the folder holding scenes/\n",
                tried);
    return -1;
}

/* The hull assets of an installed copy live beside its scenes: DATA/assets
 * when the caller gave none (the built-in folder otherwise). */
static void data_assets(report_args *pa, const char *data, char *assets, size_t cap)
{
    if (!pa->assets && pjoin(assets, cap, data, "assets") == 0 && strcmp(data, ".") &&
        is_dir(assets)) {
        char probe[PATHMAX];
        if (pjoin(probe, sizeof probe, assets, "hull_contact.csv") == 0 && is_file(probe))
            pa->assets = assets;
    }
}

/* The validation table's key (WORK/validation/validation.key): the engine's
 * and the table's versions; per case, the hash of its scene's run identity
 * (the resolved parameters, includes and all, as WORK/NAME/scene.canonical)
 * and of the hull file it flies (the assets); then validation.csv and each
 * case's summary.json. */
#define VALIDATION_KEY "rotochute-validation-key 1"

/* The versions and, per case, its scene and its hull. */
static void validation_key_inputs(vkey *k, const char *sdir, const char *assets)
{
    char what[64], desc[PATHMAX + 64];
    vkey_engine(k);
    pfmt(
        vkey_add(k, VK_SHOWN, "table_version", "the table's version (RC_CALIB_TABLE_VERSION)")->val,
        sizeof k->l[0].val, "%d", RC_CALIB_TABLE_VERSION);
    const char *label, *file;
    for (int i = 0; (file = rc_calib_case(i, &label)); i++) {
        char scene[PATHMAX], hull[PATHMAX];
        pfmt(scene, sizeof scene, "%s/%s", sdir, file);
        pfmt(what, sizeof what, "scene %s", label);
        pfmt(desc, sizeof desc, "the resolved parameters of %s", scene);
        vkey_line *ls = vkey_add(k, VK_HASH, what, desc);
        pfmt(what, sizeof what, "hull %s", label);
        pfmt(desc, sizeof desc, "the hull file of %s", scene);
        vkey_line *lh = vkey_add(k, VK_HASH, what, desc);
        rc_error err;
        rc_scene *s = rc_scene_load(scene, &err);
        char *id = s ? rc_run_identity(s) : NULL, h[33];
        if (id) {
            rc_hash_text(id, "", h);
            pcopy(ls->val, sizeof ls->val, h);
        }
        if (s) {
            rc_scene_hull_path(s, assets, hull, sizeof hull);
            rc_hash_file(hull, lh->val, sizeof lh->val);
            pfmt(lh->desc, sizeof lh->desc, "the hull file %s (of %s)", hull, scene);
        }
        free(id);
        rc_scene_free(s);
    }
}

/* What the report reads of the table: validation.csv and each case's summary.json. */
static void validation_key_outputs(vkey *k, const char *vdir)
{
    char what[64], path[PATHMAX];
    pjoin(path, sizeof path, vdir, "validation.csv");
    rc_hash_file(path, vkey_add(k, VK_OUTPUT, "table validation.csv", path)->val,
                 sizeof k->l[0].val);
    const char *label;
    for (int i = 0; rc_calib_case(i, &label); i++) {
        pfmt(what, sizeof what, "case %s/summary.json", label);
        pfmt(path, sizeof path, "%s/%s/summary.json", vdir, label);
        rc_hash_file(path, vkey_add(k, VK_OUTPUT, what, path)->val, sizeof k->l[0].val);
    }
}

/* WORK/validation/validation.csv, made through the calibration library
 * (`rotochute validate`) unless its key (above) says the one there is
 * current: 0 when the file exists. A table that is made again is removed
 * first, with its key: a failed run leaves none rather than a stale one. */
static int ensure_validation(const report_args *a, const char *data, char *vcsv, size_t cap,
                             int *rc)
{
    char vdir[PATHMAX], kf[PATHMAX], sdir[PATHMAX], why[PATHMAX + 128];
    pfmt(vdir, sizeof vdir, "%s/validation", a->work);
    pjoin(vcsv, cap, vdir, "validation.csv");
    pjoin(kf, sizeof kf, vdir, "validation.key");
    pfmt(sdir, sizeof sdir, "%s/scenes", data);
    *rc = 0;
    vkey k = {.format = VALIDATION_KEY};
    validation_key_inputs(&k, sdir, a->assets);
    int ninputs = k.n;
    validation_key_outputs(&k, vdir);
    if (!vkey_check(&k, kf, vcsv, a->rerun, why, sizeof why)) {
        fprintf(stderr,
                "rotochute report: using the validation table in %s: its key validation.key "
                "matches (engine %d, table version %d, the same resolved scenes, hulls and "
                "files)\n",
                vdir, RC_ENGINE_VERSION, RC_CALIB_TABLE_VERSION);
        return 0;
    }
    fprintf(stderr,
            "rotochute report: making the validation table (%s): rotochute validate --out %s "
            "--scenes %s\n",
            why, vdir, sdir);
    remove(kf);
    remove(vcsv);
    *rc = validate_into(sdir, a->assets, vdir, vcsv);
    if (*rc == 0 && is_file(vcsv)) {
        k.n = ninputs;
        validation_key_outputs(&k, vdir);
        vkey_write(&k, kf);
        return 0;
    }
    fprintf(stderr,
            "rotochute report: %s: missing and `rotochute validate --out %s` failed (status "
            "%d); run it and retry\n",
            vcsv, vdir, *rc);
    return -1;
}

static int scenes_mode(const report_args *a, rp_options *opt);

static int paper_mode(const report_args *args, const rp_options *base)
{
    report_args pa = *args; /* with the assets folder found below */
    const report_args *a = &pa;
    char data[PATHMAX];
    if (find_data(a, data, sizeof data, 0) < 0)
        return 2;
    char e[1024];
    if (rc_mkdir_p(a->work, e, sizeof e) != 0) {
        fprintf(stderr, "rotochute report: %s\n", e);
        return 1;
    }
    char assets[PATHMAX];
    data_assets(&pa, data, assets, sizeof assets);
    static const char *const scene_names[6] = {"system1",      "system2",        "jgcd_validation",
                                               "hop_sequence", "shaping_around", "shaping_over"};
    char dirs[6][PATHMAX];
    const char *dirp[6] = {0};
    char notes[4096] = "";
    for (int k = 0; k < 6; k++) {
        char scene[PATHMAX];
        pfmt(scene, sizeof scene, "%s/scenes/%s.yaml", data, scene_names[k]);
        if (!is_file(scene)) {
            size_t used = strlen(notes);
            pfmt(notes + used, sizeof notes - used, "No scene file %s: skipped.\n", scene);
            continue;
        }
        int rc = run_scene(a, scene, dirs[k], sizeof dirs[k]);
        if (rc)
            return rc;
        char kd[PATHMAX];
        pfmt(kd, sizeof kd, "%s/keyframes", dirs[k]);
        ensure_keyframes(a, dirs[k], kd);
        dirp[k] = dirs[k];
    }
    char res[6][PATHMAX], outd[6][PATHMAX];
    /* the papers' studies by name: scenes/studies also holds variants of them
     * (c2_uncertainty, c5_breakeven_kt98, ...) that sort before some */
    static const char *const prefixes[6] = {"c2_battery_im", "c3_mass",     "c4_pulse",
                                            "c5_wind",       "c7_altitude", "c2_uncertainty"};
    for (int k = 0; k < 6; k++) {
        int rc = ensure_study(a, data, prefixes[k], res[k], sizeof res[k], outd[k], sizeof outd[k],
                              notes, sizeof notes);
        if (rc)
            return rc;
    }
    char ell[PATHMAX] = "", be[PATHMAX] = "";
    if (res[3][0]) {
        pjoin(ell, sizeof ell, outd[3], "ellipses.csv");
        pjoin(be, sizeof be, outd[3], "breakeven.csv");
        if (!is_file(ell)) {
            fprintf(stderr,
                    "rotochute report: %s: missing (the C5 sweep writes it); run "
                    "`rotochute sweep` on the C5 study again\n",
                    ell);
            if (!a->partial)
                return 2;
            ell[0] = '\0';
        }
    }
    char vcsv[PATHMAX];
    int vrc;
    if (ensure_validation(a, data, vcsv, sizeof vcsv, &vrc) < 0) {
        if (!a->partial)
            return 2;
        size_t used = strlen(notes);
        pfmt(notes + used, sizeof notes - used,
             "%s: missing (rotochute validate failed): the validation table is skipped.\n", vcsv);
    }
    rp_paper_inputs in;
    memset(&in, 0, sizeof in);
    in.system1 = dirp[0];
    in.system2 = dirp[1];
    in.jgcd_validation = dirp[2];
    in.hop_sequence = dirp[3];
    in.shaping_around = dirp[4];
    in.shaping_over = dirp[5];
    in.c2_results = res[0][0] ? res[0] : NULL;
    in.c3_results = res[1][0] ? res[1] : NULL;
    in.c4_results = res[2][0] ? res[2] : NULL;
    in.c5_results = res[3][0] ? res[3] : NULL;
    in.c7_results = res[4][0] ? res[4] : NULL;
    in.c5_ellipses = ell[0] ? ell : NULL;
    in.c5_breakeven = be[0] && is_file(be) ? be : NULL;
    in.validation_csv = is_file(vcsv) ? vcsv : NULL;
    char unc[PATHMAX] = ""; /* the C2 uncertainty band */
    if (res[5][0])
        pjoin(unc, sizeof unc, outd[5], "derived.csv");
    in.c2_uncertainty = unc[0] && is_file(unc) ? unc : NULL;
    rp_options opt = *base;
    opt.notes = notes;
    rp_error err;
    memset(&err, 0, sizeof err);
    int pages = 0;
    opt.pages_written = &pages;
    if (rp_report_paper(&opt, &in, &err) < 0) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        return err.runtime ? 1 : 2;
    }
    report_written(a->out, pages);
    return 0;
}

static int check_inputs(const report_args *a);

int cmd_report(int argc, char **argv)
{
    char cmdline[1024]; /* as typed: the parse below reorders argv */
    command_line(argc, argv, cmdline, sizeof cmdline);
    report_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc)
        return rc < 0 ? 0 : rc;
    rp_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_pdf = a.out;
    opt.figures_dir = a.figures;
    opt.formats = a.formats;
    opt.version = RC_VERSION_STRING;
    opt.command = cmdline;
    opt.no_keyframes = a.no_keyframes;
    char build[256], machine[256];
    build_and_machine(build, sizeof build, machine, sizeof machine);
    opt.build = build;
    opt.machine = machine;
    /* reproducible builds: the PDF's dates and the title page from
     * SOURCE_DATE_EPOCH (the reports library reads no environment) */
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    char *sde_end = NULL;
    long long sde_v = sde && *sde ? strtoll(sde, &sde_end, 10) : -1;
    if (sde_end && !*sde_end && sde_v >= 0) {
        opt.fixed_time = 1;
        opt.time_s = sde_v;
    }
    if (!a.paper && (rc = check_inputs(&a)) != 0)
        return rc; /* before anything is written, the work folder too */
    char e[1024];
    /* one report at a time in a work folder: a second one waits, then
     * finds the runs cached, and both write the same bytes */
    int lock = rc_mkdir_p(a.work, e, sizeof e) == 0
                   ? rc_lock_dir(a.work, "rotochute report", e, sizeof e)
                   : -1;
    if (lock < 0) {
        fprintf(stderr, "rotochute report: %s\n", e);
        return 1;
    }
    rc = a.paper ? paper_mode(&a, &opt) : scenes_mode(&a, &opt);
    rc_studies_finalize(); /* after the last sweep (MPI, when one ran under mpirun) */
    close(lock);
    return rc;
}

/* No output may replace an input: the PDF against the scene files and the
 * run folders' files. */
static int clobbers(const report_args *a, const char *input, int is_dir)
{
    static const char *const names[] = {"summary.json", "history.csv", "snapshots.rcs",
                                        "scene.canonical", "keyframes/contact_sheet.png"};
    for (int k = 0; k < (is_dir ? 5 : 1); k++) {
        char f[PATHMAX];
        if (is_dir)
            pfmt(f, sizeof f, "%s/%s", input, names[k]);
        else
            pfmt(f, sizeof f, "%s", input);
        if (rc_same_file(a->out, f)) {
            fprintf(stderr,
                    "rotochute report: --out %s would overwrite the input %s; expected "
                    "another name\n",
                    a->out, f);
            return 1;
        }
    }
    return 0;
}

/* Every input of a scene report before any work (a run, a render, validate,
 * the work folder): a scene file, or a run folder the report can read (its
 * summary.json and history.csv, loaded as the report loads them); 0, or 2
 * after one message. */
static int check_inputs(const report_args *a)
{
    for (int i = 0; i < a->ninputs; i++) {
        const char *in = a->inputs[i];
        char sj[PATHMAX], hc[PATHMAX];
        pfmt(sj, sizeof sj, "%s/summary.json", in);
        pfmt(hc, sizeof hc, "%s/history.csv", in);
        if (clobbers(a, in, is_dir(in)))
            return 2;
        if (is_file(in))
            continue;
        if (!is_dir(in)) {
            fprintf(stderr,
                    "rotochute report: %s: neither a scene file nor a run directory "
                    "with summary.json\n",
                    in);
            return 2;
        }
        if (!is_file(sj)) {
            /* docs/formats.md: summary.json, written last, marks a complete run folder */
            fprintf(stderr,
                    "rotochute report: %s: no summary.json, so not a complete run folder "
                    "(its run failed or was stopped); run the scene again\n",
                    in);
            return 2;
        }
        if (!is_file(hc)) {
            fprintf(stderr,
                    "rotochute report: %s: missing: a run made with --no-history writes none, "
                    "and the report draws its time histories from it; run the scene again "
                    "without --no-history\n",
                    hc);
            return 2;
        }
        rp_error err;
        memset(&err, 0, sizeof err);
        if (rp_run_check(in, &err) < 0) {
            fprintf(stderr, "rotochute report: %s\n", err.msg);
            return err.runtime ? 1 : 2;
        }
    }
    return 0;
}

static int scenes_mode(const report_args *a, rp_options *opt)
{
    int rc;
    static char dirs[64][PATHMAX], kdirs[64][PATHMAX];
    const char *dirp[64], *kdp[64];
    for (int i = 0; i < a->ninputs; i++) {
        char sj[PATHMAX];
        pfmt(sj, sizeof sj, "%s/summary.json", a->inputs[i]);
        if (is_dir(a->inputs[i]) && is_file(sj)) {
            pcopy(dirs[i], sizeof dirs[i], a->inputs[i]);
            /* an input folder is read, never written: key frames it lacks
             * are rendered into the work folder */
            pfmt(kdirs[i], sizeof kdirs[i], "%s/keyframes", dirs[i]);
            if (!has_png(kdirs[i])) {
                const char *base = strrchr(dirs[i], '/');
                base = base && base[1] ? base + 1 : dirs[i];
                pfmt(kdirs[i], sizeof kdirs[i], "%s/inputs/%d_%s/keyframes", a->work, i + 1, base);
            }
        } else { /* a scene file (check_inputs) */
            rc = run_scene(a, a->inputs[i], dirs[i], sizeof dirs[i]);
            if (rc)
                return rc;
            if (clobbers(a, dirs[i], 1))
                return 2;
            pfmt(kdirs[i], sizeof kdirs[i], "%s/keyframes", dirs[i]);
        }
        ensure_keyframes(a, dirs[i], kdirs[i]);
        dirp[i] = dirs[i];
        kdp[i] = kdirs[i];
    }
    /* the papers' numbers for the runs that are validated configurations:
     * the validation table of the work folder (made when missing) */
    report_args va = *a;
    char data[PATHMAX], assets[PATHMAX], vcsv[PATHMAX];
    int vrc;
    if (find_data(&va, data, sizeof data, 1) < 0)
        fprintf(stderr, "rotochute report: no bundled scenes found (pass --data DIR): the papers' "
                        "numbers are left out\n");
    else {
        data_assets(&va, data, assets, sizeof assets);
        if (ensure_validation(&va, data, vcsv, sizeof vcsv, &vrc) == 0)
            opt->validation_csv = vcsv;
    }
    rp_error err;
    memset(&err, 0, sizeof err);
    int pages = 0;
    opt->keyframe_dirs = kdp;
    opt->pages_written = &pages;
    if (rp_report_scenes(opt, dirp, (size_t)a->ninputs, &err) < 0) {
        fprintf(stderr, "rotochute report: %s\n", err.msg);
        return err.runtime ? 1 : 2;
    }
    report_written(a->out, pages);
    return 0;
}
