/*
 * study.c - study-file parser and case expansion (docs/studies.md).
 *
 * Cases are the Cartesian product of the sweep axes in file order, the first
 * axis varying slowest; a `zip:` group is one axis whose keys step together.
 */
#include "study_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "rc_sb.h"
#include "yaml_doc.h"

#define NO_INDEX ((size_t)-1)

/* Out of memory while a study file is parsed: every allocation of the parser
 * goes through checked(), which jumps back to rc_study_load (the jump of the
 * calling thread), where the study built so far is freed and the error is
 * "out of memory". (Temporaries not yet hung on the study are lost then.) */
static _Thread_local jmp_buf *oom_jump;

static void *checked(void *p)
{
    if (!p)
        longjmp(*oom_jump, 1);
    return p;
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = checked(malloc(n));
    memcpy(d, s, n);
    return d;
}

static void *xcalloc(size_t n, size_t sz)
{
    return checked(calloc(n ? n : 1, sz));
}

/* realloc; on failure the old block stays where it was (still freed with the study) */
static void *xrealloc(void *p, size_t n)
{
    return checked(realloc(p, n));
}

/* ---- parse context ---------------------------------------------------- */

typedef struct pctx {
    yaml_document_t doc;
    const char *path;
    rc_error *err;
} pctx;

/* every message through the one helper: "FILE:LINE: KEY: what is wrong; expected ..." */
#define fail(p, n, key, ...) rc_yaml_fail((p)->err, (p)->path, n, key, __VA_ARGS__)

static yaml_node_t *node(pctx *p, int id)
{
    return yaml_document_get_node(&p->doc, id);
}

static const char *scalar(const yaml_node_t *n)
{
    return n && n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

/* Flow-syntax text of a node, as rc_scene_set expects. */
static void flow(pctx *p, const yaml_node_t *n, rc_sb *b)
{
    if (!n) {
        rc_sb_puts(b, "null");
        return;
    }
    switch (n->type) {
    case YAML_SCALAR_NODE: {
        const char *v = (const char *)n->data.scalar.value;
        int quoted = n->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
                     n->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
        if (!quoted) {
            rc_sb_puts(b, v);
        } else {
            rc_sb_puts(b, "\"");
            for (const char *c = v; *c; c++) {
                if (*c == '"' || *c == '\\')
                    rc_sb_append(b, "\\", 1);
                rc_sb_append(b, c, 1);
            }
            rc_sb_puts(b, "\"");
        }
        break;
    }
    case YAML_SEQUENCE_NODE: {
        rc_sb_puts(b, "[");
        for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
             it++) {
            if (it != n->data.sequence.items.start)
                rc_sb_puts(b, ", ");
            flow(p, node(p, *it), b);
        }
        rc_sb_puts(b, "]");
        break;
    }
    case YAML_MAPPING_NODE: {
        rc_sb_puts(b, "{");
        for (yaml_node_pair_t *pr = n->data.mapping.pairs.start; pr < n->data.mapping.pairs.top;
             pr++) {
            if (pr != n->data.mapping.pairs.start)
                rc_sb_puts(b, ", ");
            flow(p, node(p, pr->key), b);
            rc_sb_puts(b, ": ");
            flow(p, node(p, pr->value), b);
        }
        rc_sb_puts(b, "}");
        break;
    }
    default:
        rc_sb_puts(b, "null");
    }
}

static char *flow_text(pctx *p, const yaml_node_t *n)
{
    rc_sb b = {0};
    flow(p, n, &b);
    return checked(rc_sb_take(&b));
}

static int get_number(pctx *p, const yaml_node_t *n, const char *key, double *out)
{
    const char *s = scalar(n);
    if (!s || !*s)
        return fail(p, n, key, "not a number; expected a number");
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    while (*end && isspace((unsigned char)*end))
        end++;
    if (*end || errno || !isfinite(v))
        return fail(p, n, key, "'%s' is not a number; expected a finite number", s);
    *out = v;
    return 0;
}

static yaml_node_t *map_get(pctx *p, const yaml_node_t *m, const char *k)
{
    if (!m || m->type != YAML_MAPPING_NODE)
        return NULL;
    for (yaml_node_pair_t *pr = m->data.mapping.pairs.start; pr < m->data.mapping.pairs.top; pr++) {
        const char *ks = scalar(node(p, pr->key));
        if (ks && strcmp(ks, k) == 0)
            return node(p, pr->value);
    }
    return NULL;
}

/* Every key of mapping m must be in the NULL-terminated list allowed. */
static int check_keys(pctx *p, const yaml_node_t *m, const char *where, const char *const *allowed)
{
    for (yaml_node_pair_t *pr = m->data.mapping.pairs.start; pr < m->data.mapping.pairs.top; pr++) {
        yaml_node_t *kn = node(p, pr->key);
        const char *ks = scalar(kn);
        int ok = 0;
        for (const char *const *a = allowed; ks && *a; a++)
            ok |= strcmp(ks, *a) == 0;
        if (!ok) {
            rc_sb b = {0};
            for (const char *const *a = allowed; *a; a++) {
                if (a != allowed)
                    rc_sb_puts(&b, ", ");
                rc_sb_puts(&b, *a);
            }
            char *list = checked(rc_sb_take(&b));
            int r = fail(p, kn, where, "unknown key '%s'; expected one of %s", ks ? ks : "?", list);
            free(list);
            return r;
        }
    }
    return 0;
}

/* ---- results columns ---------------------------------------------------- */

static const char *const extra_columns[] = {"n_hops", "steps", "sim_time_s",
                                            "min_obstacle_clearance_m", "obstacle_contact"};
#define N_EXTRA (sizeof extra_columns / sizeof extra_columns[0])

size_t rc_result_n_columns(void)
{
    size_t n;
    rc_summary_fields(&n);
    return n + N_EXTRA;
}

const char *rc_result_column(size_t i)
{
    size_t n;
    const rc_summary_field *f = rc_summary_fields(&n);
    if (i < n)
        return f[i].name;
    if (i - n < N_EXTRA)
        return extra_columns[i - n];
    return NULL;
}

size_t rc_result_column_index(const char *name)
{
    size_t n = rc_result_n_columns();
    for (size_t i = 0; i < n; i++)
        if (strcmp(rc_result_column(i), name) == 0)
            return i;
    return NO_INDEX;
}

/* ---- the study ---------------------------------------------------------- */

static size_t key_index(const rc_study *st, const char *k)
{
    for (size_t i = 0; i < st->n_keys; i++)
        if (strcmp(st->keys[i], k) == 0)
            return i;
    return NO_INDEX;
}

static int add_key(pctx *p, rc_study *st, const yaml_node_t *kn, const char *key, size_t axis,
                   char **vals)
{
    if (key_index(st, key) != NO_INDEX)
        return fail(p, kn, key, "swept twice; expected each key once");
    st->keys = xrealloc(st->keys, (st->n_keys + 1) * sizeof *st->keys);
    st->key_axis = xrealloc(st->key_axis, (st->n_keys + 1) * sizeof *st->key_axis);
    st->values = xrealloc(st->values, (st->n_keys + 1) * sizeof *st->values);
    st->keys[st->n_keys] = xstrdup(key);
    st->key_axis[st->n_keys] = axis;
    st->values[st->n_keys] = vals;
    st->n_keys++;
    return 0;
}

static size_t new_axis(rc_study *st, size_t len)
{
    st->axis_len = xrealloc(st->axis_len, (st->n_axes + 1) * sizeof *st->axis_len);
    st->axis_len[st->n_axes] = len;
    return st->n_axes++;
}

/* Values of one swept key: a {from, to, step} range or a list. */
static int parse_values(pctx *p, const yaml_node_t *v, const char *key, char ***out, size_t *n_out)
{
    if (v->type == YAML_SEQUENCE_NODE) {
        size_t n = (size_t)(v->data.sequence.items.top - v->data.sequence.items.start);
        if (n == 0)
            return fail(p, v, key, "empty list; expected at least one value");
        char **vals = xcalloc(n, sizeof *vals);
        for (size_t i = 0; i < n; i++)
            vals[i] = flow_text(p, node(p, v->data.sequence.items.start[i]));
        *out = vals;
        *n_out = n;
        return 0;
    }
    if (v->type == YAML_MAPPING_NODE) {
        static const char *const allowed[] = {"from", "to", "step", NULL};
        if (check_keys(p, v, key, allowed))
            return -1;
        yaml_node_t *fn = map_get(p, v, "from"), *tn = map_get(p, v, "to"),
                    *sn = map_get(p, v, "step");
        if (!fn || !tn || !sn)
            return fail(p, v, key, "incomplete range; expected {from: A, to: B, step: S}");
        double from, to, step;
        if (get_number(p, fn, key, &from) || get_number(p, tn, key, &to) ||
            get_number(p, sn, key, &step))
            return -1;
        if (step == 0.0 || (to - from) / step < 0.0)
            return fail(
                p, sn, key,
                "step %g never reaches %g from %g; expected a step of the sign of to - from", step,
                to, from);
        double span = (to - from) / step;
        if (span > 1e6)
            return fail(p, sn, key, "%g values; expected at most 1e6", span);
        size_t n = (size_t)floor(span + 1e-9) + 1;
        char **vals = xcalloc(n, sizeof *vals);
        for (size_t i = 0; i < n; i++) {
            char buf[64];
            /* %.12g: 0.1 + 2 * 0.1 prints as 0.3, not 0.30000000000000004 */
            snprintf(buf, sizeof buf, "%.12g", from + (double)i * step);
            vals[i] = xstrdup(buf);
        }
        *out = vals;
        *n_out = n;
        return 0;
    }
    return fail(p, v, key,
                "'%s' is a single value; expected a list [..] or a range {from, to, step} (fixed "
                "values go under set:)",
                scalar(v) ? scalar(v) : "?");
}

static void free_values(char **vals, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(vals[i]);
    free(vals);
}

/* Relative values: "x0.98" stands for 0.98 times the base scene's value of
 * the key (after set:), so a study of the fitted parameters' spread does not
 * go stale when they are refitted; resolved here to the number. */
static int resolve_relative(pctx *p, rc_study *st, const yaml_node_t *kn, const char *key,
                            char **vals, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        const char *v = vals[i];
        if (v[0] != 'x')
            continue;
        char *end;
        double f = strtod(v + 1, &end);
        double b = rc_scene_get_number(st->base, key);
        if (end == v + 1 || *end || !isfinite(f))
            return fail(p, kn, key,
                        "'%s'; expected a number or xFACTOR (a factor of the base value)", v);
        if (!isfinite(b))
            return fail(p, kn, key,
                        "'%s': the base scene has no number for this key; expected plain values",
                        v);
        char buf[64]; /* the shortest of %.15g..%.17g that reads back exactly */
        for (int prec = 15; prec <= 17; prec++) {
            snprintf(buf, sizeof buf, "%.*g", prec, b * f);
            if (strtod(buf, NULL) == b * f)
                break;
        }
        free(vals[i]);
        vals[i] = xstrdup(buf);
    }
    return 0;
}

/* Check a swept key: it must be settable for at least one of its values.
 * Values that fail for some cases only become error rows. */
static int check_settable(pctx *p, rc_study *st, const yaml_node_t *kn, const char *key,
                          char **vals, size_t n)
{
    rc_error e = {0}, first = {0};
    for (size_t i = 0; i < n; i++) {
        rc_scene *c = checked(rc_scene_clone(st->base));
        int r = rc_scene_set(c, key, vals[i], &e);
        rc_scene_free(c);
        if (r == RC_OK)
            return 0;
        if (i == 0)
            first = e;
    }
    return fail(p, kn, key, "rejected by the scene: %s", first.msg);
}

static int parse_sweep(pctx *p, rc_study *st, const yaml_node_t *sw)
{
    if (sw->type != YAML_MAPPING_NODE)
        return fail(p, sw, "sweep",
                    "not a mapping; expected key: {from, to, step} | [list] | zip: {...}");
    for (yaml_node_pair_t *pr = sw->data.mapping.pairs.start; pr < sw->data.mapping.pairs.top;
         pr++) {
        yaml_node_t *kn = node(p, pr->key), *vn = node(p, pr->value);
        const char *key = scalar(kn);
        if (!key)
            return fail(p, kn, "sweep", "non-scalar key; expected a scene key");
        if (strncmp(key, "zip", 3) == 0) {
            if (vn->type != YAML_MAPPING_NODE)
                return fail(
                    p, vn, key,
                    "not a mapping; expected {key: [list], key: [list], ...} of equal lengths");
            size_t len = 0, axis = NO_INDEX;
            for (yaml_node_pair_t *zp = vn->data.mapping.pairs.start;
                 zp < vn->data.mapping.pairs.top; zp++) {
                yaml_node_t *zk = node(p, zp->key), *zv = node(p, zp->value);
                const char *zks = scalar(zk);
                if (!zks)
                    return fail(p, zk, key, "non-scalar key; expected a scene key");
                if (zv->type != YAML_SEQUENCE_NODE)
                    return fail(p, zv, zks, "zip member is not a list; expected [v1, v2, ...]");
                char **vals;
                size_t n;
                if (parse_values(p, zv, zks, &vals, &n))
                    return -1;
                if (axis == NO_INDEX) {
                    len = n;
                    axis = new_axis(st, n);
                } else if (n != len) {
                    for (size_t i = 0; i < n; i++)
                        free(vals[i]);
                    free(vals);
                    return fail(p, zv, zks, "%zu values in a zip of %zu; expected equal lengths", n,
                                len);
                }
                if (resolve_relative(p, st, zk, zks, vals, n)) {
                    free_values(vals, n);
                    return -1;
                }
                if (add_key(p, st, zk, zks, axis, vals))
                    return -1;
                if (check_settable(p, st, zk, zks, vals, n))
                    return -1;
            }
            if (axis == NO_INDEX)
                return fail(p, vn, key, "empty zip; expected at least one key");
            continue;
        }
        char **vals;
        size_t n;
        if (parse_values(p, vn, key, &vals, &n))
            return -1;
        if (resolve_relative(p, st, kn, key, vals, n)) {
            free_values(vals, n);
            return -1;
        }
        if (add_key(p, st, kn, key, new_axis(st, n), vals))
            return -1;
        if (check_settable(p, st, kn, key, vals, n))
            return -1;
    }
    return 0;
}

static int need_column(pctx *p, const yaml_node_t *n, const char *key, const char *col)
{
    if (!col || rc_result_column_index(col) == NO_INDEX)
        return fail(
            p, n, key,
            "'%s' is not a result quantity; expected a name of docs/formats.md (summary.json)",
            col ? col : "?");
    return 0;
}

static int need_swept(pctx *p, rc_study *st, const yaml_node_t *n, const char *key, size_t *out)
{
    const char *k = scalar(n);
    size_t i = k ? key_index(st, k) : NO_INDEX;
    if (i == NO_INDEX)
        return fail(p, n, key, "'%s' is not swept; expected one of the sweep: keys", k ? k : "?");
    *out = i;
    return 0;
}

static int parse_derived(pctx *p, rc_study *st, const yaml_node_t *dn)
{
    if (dn->type != YAML_SEQUENCE_NODE)
        return fail(p, dn, "derived", "not a list; expected - {name, argmax|argmin, over, per}");
    size_t n = (size_t)(dn->data.sequence.items.top - dn->data.sequence.items.start);
    st->derived = xcalloc(n, sizeof *st->derived);
    for (size_t i = 0; i < n; i++) {
        yaml_node_t *m = node(p, dn->data.sequence.items.start[i]);
        static const char *const allowed[] = {"name", "argmax", "argmin", "over", "per", NULL};
        if (m->type != YAML_MAPPING_NODE)
            return fail(p, m, "derived",
                        "item is not a mapping; expected {name, argmax|argmin, over, per}");
        if (check_keys(p, m, "derived", allowed))
            return -1;
        rc_derived_spec *d = &st->derived[st->n_derived++];
        yaml_node_t *nn = map_get(p, m, "name"), *amax = map_get(p, m, "argmax"),
                    *amin = map_get(p, m, "argmin");
        yaml_node_t *over = map_get(p, m, "over"), *per = map_get(p, m, "per");
        if (!nn || !scalar(nn))
            return fail(p, m, "derived", "no name; expected name: TEXT");
        d->name = xstrdup(scalar(nn));
        if (!!amax == !!amin)
            return fail(p, m, d->name,
                        "need exactly one of argmax / argmin; expected argmax: QUANTITY");
        d->maximise = amax != NULL;
        yaml_node_t *q = amax ? amax : amin;
        if (need_column(p, q, d->name, scalar(q)))
            return -1;
        d->quantity = xstrdup(scalar(q));
        if (!over)
            return fail(p, m, d->name, "no over; expected over: SWEPT_KEY");
        if (need_swept(p, st, over, d->name, &d->over))
            return -1;
        if (per) {
            if (per->type == YAML_SCALAR_NODE) {
                d->per = xcalloc(1, sizeof *d->per);
                d->n_per = 1;
                if (need_swept(p, st, per, d->name, &d->per[0]))
                    return -1;
            } else if (per->type == YAML_SEQUENCE_NODE) {
                size_t np = (size_t)(per->data.sequence.items.top - per->data.sequence.items.start);
                d->per = xcalloc(np, sizeof *d->per);
                for (size_t j = 0; j < np; j++) {
                    if (need_swept(p, st, node(p, per->data.sequence.items.start[j]), d->name,
                                   &d->per[j]))
                        return -1;
                    d->n_per++;
                }
            } else {
                return fail(p, per, d->name,
                            "per is a mapping; expected a swept key or a list of them");
            }
        }
    }
    return 0;
}

static int parse_one_ellipse(pctx *p, rc_study *st, const yaml_node_t *en)
{
    static const char *const allowed[] = {"name", "per", "x", "y", NULL};
    if (en->type != YAML_MAPPING_NODE)
        return fail(p, en, "ellipses",
                    "not a mapping; expected {per: SWEPT_KEY, x: range_m, y: cross_range_m}");
    if (check_keys(p, en, "ellipses", allowed))
        return -1;
    if (st->n_ellipses >= RC_MAX_ELLIPSES)
        return fail(p, en, "ellipses", "more than %d; expected at most %d", RC_MAX_ELLIPSES,
                    RC_MAX_ELLIPSES);
    rc_ellipse_spec *e = &st->ellipse[st->n_ellipses];
    yaml_node_t *nm = map_get(p, en, "name"), *per = map_get(p, en, "per"),
                *x = map_get(p, en, "x"), *y = map_get(p, en, "y");
    if (!per)
        return fail(p, en, "ellipses", "no per; expected per: SWEPT_KEY");
    if (need_swept(p, st, per, "ellipses.per", &e->per))
        return -1;
    const char *name = nm ? scalar(nm) : "ellipses";
    if (!name || !*name || strspn(name, "abcdefghijklmnopqrstuvwxyz0123456789_") != strlen(name))
        return fail(p, nm ? nm : en, "ellipses.name",
                    "'%s' is not a file stem; expected a-z, 0-9 and _", name ? name : "?");
    for (size_t i = 0; i < st->n_ellipses; i++)
        if (!strcmp(st->ellipse[i].name, name))
            return fail(p, nm ? nm : en, "ellipses.name",
                        "'%s' given twice; expected distinct names", name);
    const char *xs = x ? scalar(x) : "range_m", *ys = y ? scalar(y) : "cross_range_m";
    if (need_column(p, x ? x : en, "ellipses.x", xs) ||
        need_column(p, y ? y : en, "ellipses.y", ys))
        return -1;
    e->name = xstrdup(name);
    e->x = xstrdup(xs);
    e->y = xstrdup(ys);
    st->n_ellipses++;
    return 0;
}

/* one mapping, or a list of them (several point sets, one file each) */
static int parse_ellipses(pctx *p, rc_study *st, const yaml_node_t *en)
{
    if (en->type != YAML_SEQUENCE_NODE)
        return parse_one_ellipse(p, st, en);
    for (yaml_node_item_t *it = en->data.sequence.items.start; it < en->data.sequence.items.top;
         it++)
        if (parse_one_ellipse(p, st, node(p, *it)))
            return -1;
    return 0;
}

static const char *last_component(const char *k)
{
    const char *d = strrchr(k, '.');
    return d ? d + 1 : k;
}

static int parse_breakeven(pctx *p, rc_study *st, const yaml_node_t *bn)
{
    static const char *const allowed[] = {"per",      "values",  "search", "column",   "set",
                                          "quantity", "bracket", "tol",    "max_iter", NULL};
    rc_breakeven_spec *b = &st->breakeven;
    if (bn->type != YAML_MAPPING_NODE)
        return fail(p, bn, "breakeven",
                    "not a mapping; expected {per, values, search, set, quantity, bracket}");
    if (check_keys(p, bn, "breakeven", allowed))
        return -1;
    yaml_node_t *per = map_get(p, bn, "per"), *vals = map_get(p, bn, "values"),
                *search = map_get(p, bn, "search");
    yaml_node_t *col = map_get(p, bn, "column"), *set = map_get(p, bn, "set"),
                *q = map_get(p, bn, "quantity");
    yaml_node_t *br = map_get(p, bn, "bracket"), *tol = map_get(p, bn, "tol"),
                *mi = map_get(p, bn, "max_iter");
    if (!per || !scalar(per) || !vals || !search || !scalar(search))
        return fail(p, bn, "breakeven", "incomplete; expected per: KEY, values: [..], search: KEY");
    b->per_key = xstrdup(scalar(per));
    b->column = xstrdup(last_component(b->per_key));
    b->wind_key = xstrdup(scalar(search));
    b->wind_column = xstrdup(col && scalar(col) ? scalar(col) : last_component(b->wind_key));
    if (parse_values(p, vals, "breakeven.values", &b->values, &b->n_values))
        return -1;
    const char *qs = q ? scalar(q) : "range_m";
    if (need_column(p, q ? q : bn, "breakeven.quantity", qs))
        return -1;
    b->quantity = xstrdup(qs);
    b->lo = 0.0;
    b->hi = 3.0;
    b->tol = 1e-4;
    b->max_iter = 60;
    if (br) {
        if (br->type != YAML_SEQUENCE_NODE ||
            br->data.sequence.items.top - br->data.sequence.items.start != 2)
            return fail(p, br, "breakeven.bracket", "not a pair; expected [low, high]");
        if (get_number(p, node(p, br->data.sequence.items.start[0]), "breakeven.bracket", &b->lo) ||
            get_number(p, node(p, br->data.sequence.items.start[1]), "breakeven.bracket", &b->hi))
            return -1;
        if (!(b->hi > b->lo))
            return fail(p, br, "breakeven.bracket",
                        "high <= low; expected [low, high] with low < high");
    }
    if (tol && (get_number(p, tol, "breakeven.tol", &b->tol) || !(b->tol > 0)))
        return fail(p, tol, "breakeven.tol", "not positive; expected a tolerance > 0");
    if (mi) {
        double v;
        if (get_number(p, mi, "breakeven.max_iter", &v) || v < 1 || v > 1000)
            return fail(p, mi, "breakeven.max_iter", "out of range; expected 1..1000");
        b->max_iter = (int)v;
    }
    if (set) {
        if (set->type != YAML_MAPPING_NODE)
            return fail(p, set, "breakeven.set", "not a mapping; expected {key: value}");
        size_t n = (size_t)(set->data.mapping.pairs.top - set->data.mapping.pairs.start);
        b->set = xcalloc(n, sizeof *b->set);
        for (yaml_node_pair_t *pr = set->data.mapping.pairs.start; pr < set->data.mapping.pairs.top;
             pr++) {
            const char *k = scalar(node(p, pr->key));
            if (!k)
                return fail(p, node(p, pr->key), "breakeven.set",
                            "non-scalar key; expected a scene key");
            b->set[b->n_set].key = xstrdup(k);
            b->set[b->n_set].value = flow_text(p, node(p, pr->value));
            b->n_set++;
        }
    }
    /* all of it must be settable on the base */
    rc_scene *c = checked(rc_scene_clone(st->base));
    rc_error e = {0};
    int bad = rc_scene_set(c, b->per_key, b->values[0], &e) != RC_OK ? 1 : 0;
    if (!bad)
        bad = rc_scene_set(c, b->wind_key, "0", &e) != RC_OK ? 2 : 0;
    for (size_t i = 0; !bad && i < b->n_set; i++)
        if (rc_scene_set(c, b->set[i].key, b->set[i].value, &e) != RC_OK)
            bad = 3;
    rc_scene_free(c);
    if (bad)
        return fail(p,
                    bad == 1   ? per
                    : bad == 2 ? search
                               : set,
                    "breakeven", "rejected by the scene: %s", e.msg);
    b->enabled = 1;
    return 0;
}

static char *dir_of(const char *path)
{
    const char *s = strrchr(path, '/');
    if (!s)
        return xstrdup(".");
    size_t n = (size_t)(s - path);
    char *d = xcalloc(n + 2, 1);
    memcpy(d, path, n ? n : 1);
    return d;
}

static char *stem_of(const char *path)
{
    const char *s = strrchr(path, '/');
    s = s ? s + 1 : path;
    char *d = xstrdup(s);
    char *dot = strrchr(d, '.');
    if (dot && dot != d)
        *dot = '\0';
    return d;
}

static int parse_study(pctx *p, rc_study *st)
{
    yaml_node_t *root = yaml_document_get_root_node(&p->doc);
    if (!root || root->type != YAML_MAPPING_NODE)
        return fail(p, root, "study", "empty or not a mapping; expected base:, set:, sweep:");
    static const char *const allowed[] = {"name",      "description", "base",    "set",
                                          "sweep",     "collect",     "derived", "ellipses",
                                          "breakeven", NULL};
    if (check_keys(p, root, "study", allowed))
        return -1;
    yaml_node_t *nn = map_get(p, root, "name");
    st->name = nn && scalar(nn) ? xstrdup(scalar(nn)) : stem_of(p->path);

    yaml_node_t *bn = map_get(p, root, "base");
    if (!bn || !scalar(bn))
        return fail(p, bn ? bn : root, "base",
                    "missing; expected base: PATH (relative to the study file)");
    const char *bs = scalar(bn);
    char *bpath;
    if (bs[0] == '/') {
        bpath = xstrdup(bs);
    } else {
        char *d = dir_of(p->path);
        bpath = xcalloc(strlen(d) + strlen(bs) + 2, 1);
        sprintf(bpath, "%s/%s", d, bs);
        free(d);
    }
    rc_error e = {0};
    st->base = rc_scene_load(bpath, &e);
    free(bpath);
    if (!st->base)
        return fail(p, bn, "base", "cannot load the base scene: %s", e.msg);

    yaml_node_t *set = map_get(p, root, "set");
    if (set) {
        if (set->type != YAML_MAPPING_NODE)
            return fail(p, set, "set", "not a mapping; expected {key: value, ...}");
        for (yaml_node_pair_t *pr = set->data.mapping.pairs.start; pr < set->data.mapping.pairs.top;
             pr++) {
            yaml_node_t *kn = node(p, pr->key);
            const char *k = scalar(kn);
            if (!k)
                return fail(p, kn, "set", "non-scalar key; expected a scene key");
            char **v = xcalloc(1, sizeof *v);
            v[0] = flow_text(p, node(p, pr->value));
            if (resolve_relative(p, st, kn, k, v, 1)) {
                free_values(v, 1);
                return -1;
            }
            int r = rc_scene_set(st->base, k, v[0], &e);
            free_values(v, 1);
            if (r != RC_OK)
                return fail(p, kn, k, "rejected by the scene: %s", e.msg);
        }
    }

    yaml_node_t *sw = map_get(p, root, "sweep");
    if (sw && parse_sweep(p, st, sw))
        return -1;
    st->n_cases = 1;
    for (size_t a = 0; a < st->n_axes; a++) {
        if (st->axis_len[a] && st->n_cases > (size_t)1e8 / st->axis_len[a])
            return fail(p, sw, "sweep", "more than 1e8 cases; expected fewer");
        st->n_cases *= st->axis_len[a];
    }

    yaml_node_t *co = map_get(p, root, "collect");
    if (co) {
        if (co->type != YAML_SEQUENCE_NODE)
            return fail(p, co, "collect", "not a list; expected [range_m, max_altitude_m, ...]");
        size_t n = (size_t)(co->data.sequence.items.top - co->data.sequence.items.start);
        st->collect = xcalloc(n, sizeof *st->collect);
        for (size_t i = 0; i < n; i++) {
            yaml_node_t *c = node(p, co->data.sequence.items.start[i]);
            if (need_column(p, c, "collect", scalar(c)))
                return -1;
            st->collect[st->n_collect++] = xstrdup(scalar(c));
        }
    }
    yaml_node_t *dn = map_get(p, root, "derived");
    if (dn && parse_derived(p, st, dn))
        return -1;
    yaml_node_t *en = map_get(p, root, "ellipses");
    if (en && parse_ellipses(p, st, en))
        return -1;
    yaml_node_t *ben = map_get(p, root, "breakeven");
    if (ben && parse_breakeven(p, st, ben))
        return -1;
    return 0;
}

rc_study *rc_study_load(const char *path, rc_error *err)
{
    FILE *f = rc_yaml_open(path, "study", err);
    if (!f)
        return NULL;
    yaml_parser_t parser;
    pctx p = {.path = path, .err = err};
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    if (rc_yaml_load(&parser, &p.doc, path, "study", err)) {
        yaml_parser_delete(&parser);
        fclose(f);
        return NULL;
    }
    yaml_parser_delete(&parser);
    fclose(f);
    jmp_buf jb;
    jmp_buf *outer = oom_jump;
    rc_study *volatile st = NULL;
    oom_jump = &jb;
    if (setjmp(jb)) { /* out of memory (checked) */
        oom_jump = outer;
        yaml_document_delete(&p.doc);
        rc_study_free(st);
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "%.900s: out of memory for the study", path);
        return NULL;
    }
    st = xcalloc(1, sizeof *st);
    st->path = xstrdup(path);
    int r = parse_study(&p, st);
    oom_jump = outer;
    yaml_document_delete(&p.doc);
    if (r) {
        rc_study_free(st);
        return NULL;
    }
    return st;
}

void rc_study_free(rc_study *st)
{
    if (!st)
        return;
    for (size_t k = 0; k < st->n_keys; k++) {
        size_t n = st->axis_len[st->key_axis[k]];
        for (size_t i = 0; i < n; i++)
            free(st->values[k][i]);
        free(st->values[k]);
        free(st->keys[k]);
    }
    free(st->values);
    free(st->keys);
    free(st->key_axis);
    free(st->axis_len);
    for (size_t i = 0; i < st->n_collect; i++)
        free(st->collect[i]);
    free(st->collect);
    for (size_t i = 0; i < st->n_derived; i++) {
        free(st->derived[i].name);
        free(st->derived[i].quantity);
        free(st->derived[i].per);
    }
    free(st->derived);
    for (size_t i = 0; i < st->n_ellipses; i++) {
        free(st->ellipse[i].name);
        free(st->ellipse[i].x);
        free(st->ellipse[i].y);
    }
    rc_breakeven_spec *b = &st->breakeven;
    free(b->per_key);
    free(b->column);
    free(b->wind_key);
    free(b->wind_column);
    for (size_t i = 0; i < b->n_values; i++)
        free(b->values[i]);
    free(b->values);
    for (size_t i = 0; i < b->n_set; i++) {
        free(b->set[i].key);
        free(b->set[i].value);
    }
    free(b->set);
    free(b->quantity);
    if (st->base)
        rc_scene_free(st->base);
    free(st->name);
    free(st->path);
    free(st);
}

const char *rc_study_name(const rc_study *st)
{
    return st->name;
}
size_t rc_study_n_cases(const rc_study *st)
{
    return st->n_cases;
}
size_t rc_study_n_keys(const rc_study *st)
{
    return st->n_keys;
}
const char *rc_study_key(const rc_study *st, size_t k)
{
    return st->keys[k];
}

size_t rc_study_axis_index(const rc_study *st, size_t c, size_t axis)
{
    size_t stride = 1;
    for (size_t a = st->n_axes; a-- > axis + 1;)
        stride *= st->axis_len[a];
    return (c / stride) % st->axis_len[axis];
}

const char *rc_study_value(const rc_study *st, size_t c, size_t k)
{
    return st->values[k][rc_study_axis_index(st, c, st->key_axis[k])];
}

rc_scene *rc_study_case_scene(const rc_study *st, size_t c, rc_error *err)
{
    rc_scene *s = rc_scene_clone(st->base);
    if (!s) {
        err->code = RC_ERR_RUNTIME;
        snprintf(err->msg, sizeof err->msg, "out of memory for case %zu's scene", c);
        return NULL;
    }
    for (size_t k = 0; k < st->n_keys; k++) {
        if (rc_scene_set(s, st->keys[k], rc_study_value(st, c, k), err) != RC_OK) {
            rc_scene_free(s);
            return NULL;
        }
    }
    return s;
}
