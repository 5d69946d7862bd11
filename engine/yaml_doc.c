/* yaml_doc.c - one checked YAML document for every reader (yaml_doc.h). */
#include "yaml_doc.h"
#include "snapshot.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <sys/stat.h>

int rc_yaml_fail(rc_error *err, const char *file, const yaml_node_t *n, const char *key,
                 const char *fmt, ...)
{
    char what[800];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    char where[300] = "";
    if (file && n)
        snprintf(where, sizeof where, "%.250s:%zu: ", file, (size_t)n->start_mark.line + 1);
    else if (file)
        snprintf(where, sizeof where, "%.250s: ", file);
    /* a key may be anything the file holds: show at most 80 bytes of it */
    int k; /* a message longer than err->msg is cut, which is fine */
    if (key && strlen(key) > 80)
        k = snprintf(err->msg, sizeof err->msg, "%s%.80s...: %s", where, key, what);
    else
        k = snprintf(err->msg, sizeof err->msg, "%s%.100s%s%s", where, key ? key : "",
                     key ? ": " : "", what);
    (void)k;
    rc_text_one_line(err->msg);
    err->code = RC_ERR_INPUT;
    return -1;
}

FILE *rc_yaml_open(const char *path, const char *what, rc_error *err)
{
    return rc_input_open(path, what, RC_YAML_MAX_FILE, err);
}

FILE *rc_input_open(const char *path, const char *what, long max_bytes, rc_error *err)
{
    FILE *fp = fopen(path, "rb");
    struct stat st;
    const char *why = NULL;
    char buf[120];
    if (!fp)
        why = strerror(errno);
    else if (fstat(fileno(fp), &st) != 0)
        why = strerror(errno);
    else if (!S_ISREG(st.st_mode))
        why = S_ISDIR(st.st_mode) ? "a folder" : "not a regular file";
    else if (st.st_size > max_bytes) {
        snprintf(buf, sizeof buf, "%lld bytes, more than %ld", (long long)st.st_size, max_bytes);
        why = buf;
    }
    if (!why)
        return fp;
    if (fp)
        fclose(fp);
    snprintf(err->msg, sizeof err->msg, "%.400s: %s: cannot open (%s); expected a readable %s file",
             path, what, why, what);
    rc_text_one_line(err->msg);
    err->code = RC_ERR_INPUT;
    return NULL;
}

/* ---- the shape check ---------------------------------------------------- */
typedef struct chk {
    yaml_document_t *doc;
    unsigned char *state; /* per node: 0 not seen, 1 on the current path, 2 done */
    size_t *nodes;        /* per node: nodes below and including it, expanded */
    size_t *text;         /* per node: scalar bytes below and including it, expanded */
    int *height;          /* per node: collection levels below and including it */
    const char *file, *what;
    rc_error *err;
} chk;

static size_t sat_add(size_t a, size_t b)
{
    return a > (size_t)-1 - b ? (size_t)-1 : a + b;
}

typedef struct keyref {
    const yaml_node_t *n;
} keyref;

static int key_cmp(const void *a, const void *b)
{
    const yaml_node_t *x = ((const keyref *)a)->n, *y = ((const keyref *)b)->n;
    size_t lx = x->data.scalar.length, ly = y->data.scalar.length;
    int c = memcmp(x->data.scalar.value, y->data.scalar.value, lx < ly ? lx : ly);
    if (c)
        return c;
    if (lx != ly)
        return lx < ly ? -1 : 1;
    /* equal keys: the earlier one first, so that the later is reported */
    return x->start_mark.index < y->start_mark.index ? -1
                                                     : x->start_mark.index > y->start_mark.index;
}

/* Keys of one mapping: scalars, short, each once (sorted: n log n, not n^2). */
static int check_keys(chk *c, const yaml_node_t *m, const char *key)
{
    size_t n = (size_t)(m->data.mapping.pairs.top - m->data.mapping.pairs.start);
    if (n == 0)
        return 0;
    keyref *k = malloc(n * sizeof *k);
    if (!k)
        return rc_yaml_fail(c->err, c->file, m, key, "out of memory");
    for (size_t i = 0; i < n; i++) {
        const yaml_node_t *kn = yaml_document_get_node(c->doc, m->data.mapping.pairs.start[i].key);
        if (kn->type != YAML_SCALAR_NODE) {
            free(k);
            return rc_yaml_fail(c->err, c->file, kn, key,
                                "a %s used as a key; expected a plain name",
                                kn->type == YAML_SEQUENCE_NODE ? "list" : "mapping");
        }
        if (strlen((const char *)kn->data.scalar.value) != kn->data.scalar.length) {
            free(k);
            return rc_yaml_fail(c->err, c->file, kn, key,
                                "a key holds a NUL byte; expected a plain name");
        }
        if (kn->data.scalar.length > RC_YAML_MAX_KEY) {
            free(k);
            return rc_yaml_fail(c->err, c->file, kn, (const char *)kn->data.scalar.value,
                                "key of %zu bytes; expected a name of at most %d characters",
                                kn->data.scalar.length, RC_YAML_MAX_KEY);
        }
        k[i].n = kn;
    }
    qsort(k, n, sizeof *k, key_cmp);
    for (size_t i = 1; i < n; i++)
        if (k[i - 1].n->data.scalar.length == k[i].n->data.scalar.length &&
            !memcmp(k[i - 1].n->data.scalar.value, k[i].n->data.scalar.value,
                    k[i].n->data.scalar.length)) {
            const yaml_node_t *dup = k[i].n;
            size_t first = (size_t)k[i - 1].n->start_mark.line + 1;
            free(k);
            return rc_yaml_fail(c->err, c->file, dup, (const char *)dup->data.scalar.value,
                                "given twice (first on line %zu); expected each key once", first);
        }
    free(k);
    return 0;
}

static int visit(chk *c, int id, int level, const char *key);

static int visit_child(chk *c, int parent, int child, int level, const char *key)
{
    if (visit(c, child, level, key))
        return -1;
    size_t p = (size_t)parent - 1, q = (size_t)child - 1;
    c->nodes[p] = sat_add(c->nodes[p], c->nodes[q]);
    c->text[p] = sat_add(c->text[p], c->text[q]);
    if (c->height[q] + 1 > c->height[p])
        c->height[p] = c->height[q] + 1;
    return 0;
}

/* level: collections above this node. Recursion stops at RC_YAML_MAX_DEPTH. */
static int visit(chk *c, int id, int level, const char *key)
{
    yaml_node_t *n = yaml_document_get_node(c->doc, id);
    if (!n)
        return rc_yaml_fail(c->err, c->file, NULL, key, "broken YAML document");
    size_t i = (size_t)id - 1;
    const char *k = key ? key : c->what;
    if (c->state[i] == 1)
        return rc_yaml_fail(c->err, c->file, n, k,
                            "an alias inside this node refers back to it (a cycle); expected "
                            "aliases only to complete nodes");
    if (c->state[i] == 2) { /* reached again through an alias */
        if (level + c->height[i] > RC_YAML_MAX_DEPTH)
            return rc_yaml_fail(
                c->err, c->file, n, k,
                "nested deeper than %d levels through an alias; expected at most %d",
                RC_YAML_MAX_DEPTH, RC_YAML_MAX_DEPTH);
        return 0;
    }
    c->nodes[i] = 1;
    c->text[i] = 0;
    c->height[i] = 0;
    if (n->type == YAML_SCALAR_NODE) {
        c->text[i] = n->data.scalar.length;
        c->state[i] = 2;
        return 0;
    }
    if (level + 1 > RC_YAML_MAX_DEPTH)
        return rc_yaml_fail(c->err, c->file, n, k,
                            "nested deeper than %d levels; expected at most %d", RC_YAML_MAX_DEPTH,
                            RC_YAML_MAX_DEPTH);
    c->state[i] = 1;
    if (n->type == YAML_SEQUENCE_NODE) {
        for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
             it++)
            if (visit_child(c, id, *it, level + 1, key))
                return -1;
    } else if (n->type == YAML_MAPPING_NODE) {
        if (check_keys(c, n, k))
            return -1;
        for (yaml_node_pair_t *pr = n->data.mapping.pairs.start; pr < n->data.mapping.pairs.top;
             pr++) {
            const yaml_node_t *kn = yaml_document_get_node(c->doc, pr->key);
            if (visit_child(c, id, pr->key, level + 1, key) ||
                visit_child(c, id, pr->value, level + 1, (const char *)kn->data.scalar.value))
                return -1;
        }
    }
    c->height[i] = c->height[i] > 0 ? c->height[i] : 1;
    c->state[i] = 2;
    if (c->nodes[i] > RC_YAML_MAX_NODES || c->text[i] > RC_YAML_MAX_TEXT)
        return rc_yaml_fail(c->err, c->file, n, k,
                            "%s%zu nodes and %zu bytes of text once its aliases are expanded; "
                            "expected at most %d nodes and %u bytes",
                            c->nodes[i] == (size_t)-1 || c->text[i] == (size_t)-1 ? "more than "
                                                                                  : "",
                            c->nodes[i], c->text[i], RC_YAML_MAX_NODES, RC_YAML_MAX_TEXT);
    return 0;
}

static int check_doc(yaml_document_t *doc, const char *file, const char *what, rc_error *err)
{
    size_t n = (size_t)(doc->nodes.top - doc->nodes.start);
    if (n == 0)
        return 0;
    chk c = {doc,
             calloc(n, 1),
             calloc(n, sizeof(size_t)),
             calloc(n, sizeof(size_t)),
             calloc(n, sizeof(int)),
             file,
             what,
             err};
    int rc;
    if (!c.state || !c.nodes || !c.text || !c.height)
        rc = rc_yaml_fail(err, file, NULL, what, "out of memory");
    else
        rc = visit(&c, 1, 0, NULL);
    free(c.state);
    free(c.nodes);
    free(c.text);
    free(c.height);
    return rc;
}

static int syntax_error(yaml_parser_t *parser, const char *file, const char *what, rc_error *err)
{
    char where[300] = "";
    if (file)
        snprintf(where, sizeof where, "%.250s:%zu: ", file, (size_t)parser->problem_mark.line + 1);
    snprintf(err->msg, sizeof err->msg, "%s%s: YAML syntax error: %s%s%s; expected valid YAML",
             where, what, parser->problem ? parser->problem : "?", parser->context ? " " : "",
             parser->context ? parser->context : "");
    rc_text_one_line(err->msg);
    err->code = RC_ERR_INPUT;
    return -1;
}

int rc_yaml_load(yaml_parser_t *parser, yaml_document_t *doc, const char *file, const char *what,
                 rc_error *err)
{
    if (!yaml_parser_load(parser, doc))
        return syntax_error(parser, file, what, err);
    if (check_doc(doc, file, what, err)) {
        yaml_document_delete(doc);
        return -1;
    }
    /* One document per input: a second one (after ---) would be ignored. */
    yaml_document_t next;
    if (!yaml_parser_load(parser, &next)) {
        yaml_document_delete(doc);
        return syntax_error(parser, file, what, err);
    }
    yaml_node_t *root = yaml_document_get_root_node(&next);
    if (root) {
        rc_yaml_fail(err, file, root, what,
                     "a second YAML document; expected one document per file");
        yaml_document_delete(&next);
        yaml_document_delete(doc);
        return -1;
    }
    yaml_document_delete(&next);
    return 0;
}
