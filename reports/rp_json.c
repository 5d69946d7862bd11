/* rp_json.c - recursive-descent JSON reader. */
#include "rp_json.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct parser {
    const char *s, *name;
    size_t line;
    rp_error *err;
    int failed;
    int depth;
} parser;

static void ws(parser *p)
{
    for (;;) {
        char c = *p->s;
        if (c == '\n')
            p->line++;
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n')
            p->s++;
        else
            return;
    }
}

static int fail(parser *p, const char *what)
{
    if (!p->failed)
        rp_error_set(p->err, "%s:%zu: malformed JSON: %s", p->name, p->line, what);
    p->failed = 1;
    return -1;
}

static void put_utf8(char **o, unsigned cp)
{
    char *d = *o;
    if (cp < 0x80) {
        *d++ = (char)cp;
    } else if (cp < 0x800) {
        *d++ = (char)(0xC0 | (cp >> 6));
        *d++ = (char)(0x80 | (cp & 0x3F));
    } else {
        *d++ = (char)(0xE0 | (cp >> 12));
        *d++ = (char)(0x80 | ((cp >> 6) & 0x3F));
        *d++ = (char)(0x80 | (cp & 0x3F));
    }
    *o = d;
}

static char *parse_string(parser *p)
{
    if (*p->s != '"') {
        fail(p, "expected a string");
        return NULL;
    }
    p->s++;
    const char *start = p->s;
    size_t n = 0;
    while (start[n] && start[n] != '"') {
        if (start[n] == '\\' && start[n + 1])
            n++;
        n++;
    }
    if (!start[n]) {
        fail(p, "unterminated string");
        return NULL;
    }
    char *out = malloc(n * 3 + 1), *o = out;
    if (!out) {
        fail(p, "out of memory");
        return NULL;
    }
    while (*p->s != '"') {
        char c = *p->s++;
        if (c != '\\') {
            *o++ = c;
            continue;
        }
        c = *p->s++;
        switch (c) {
        case 'n':
            *o++ = '\n';
            break;
        case 't':
            *o++ = '\t';
            break;
        case 'r':
            *o++ = '\r';
            break;
        case 'b':
            *o++ = '\b';
            break;
        case 'f':
            *o++ = '\f';
            break;
        case 'u': {
            /* exactly four hex digits: anything else would let this loop
             * and the length scan above disagree on where the string ends */
            unsigned cp = 0;
            for (int k = 0; k < 4; k++) {
                char h = *p->s;
                if (!isxdigit((unsigned char)h)) {
                    free(out);
                    fail(p, "bad \\u escape; expected four hex digits");
                    return NULL;
                }
                p->s++;
                cp = cp * 16u + (unsigned)(h >= 'a'   ? h - 'a' + 10
                                           : h >= 'A' ? h - 'A' + 10
                                                      : h - '0');
            }
            put_utf8(&o, cp & 0xFFFF);
            break;
        }
        default:
            *o++ = c;
            break;
        }
    }
    p->s++;
    *o = '\0';
    return out;
}

static int parse_value(parser *p, rp_json *v);

static int push(parser *p, rp_json *v, size_t *cap, char *key)
{
    if (v->n == *cap) {
        size_t nc = *cap ? *cap * 2 : 8;
        rp_json *ni = realloc(v->items, nc * sizeof *ni);
        if (!ni)
            return fail(p, "out of memory");
        v->items = ni;
        if (v->type == RP_JOBJ) {
            char **nk = realloc(v->keys, nc * sizeof *nk);
            if (!nk)
                return fail(p, "out of memory");
            v->keys = nk;
        }
        *cap = nc;
    }
    memset(&v->items[v->n], 0, sizeof v->items[0]);
    if (v->type == RP_JOBJ)
        v->keys[v->n] = key;
    v->n++;
    return 0;
}

/* After a member or an element: 1 for another (','), 0 at the end
 * (close), -1 (and the message) for anything else. */
static int list_next(parser *p, char close, const char *what)
{
    ws(p);
    if (*p->s == ',') {
        p->s++;
        return 1;
    }
    if (*p->s == close) {
        p->s++;
        return 0;
    }
    return fail(p, what);
}

static int parse_object(parser *p, rp_json *v)
{
    size_t cap = 0;
    v->type = RP_JOBJ;
    p->s++;
    ws(p);
    if (*p->s == '}') {
        p->s++;
        return 0;
    }
    int more;
    do {
        ws(p);
        char *key = parse_string(p);
        if (!key)
            return -1;
        if (push(p, v, &cap, key) < 0) {
            free(key);
            return -1;
        }
        ws(p);
        if (*p->s != ':')
            return fail(p, "expected ':' after a key");
        p->s++;
        if (parse_value(p, &v->items[v->n - 1]) < 0)
            return -1;
        more = list_next(p, '}', "expected ',' or '}' in an object");
    } while (more > 0);
    return more;
}

static int parse_array(parser *p, rp_json *v)
{
    size_t cap = 0;
    v->type = RP_JARR;
    p->s++;
    ws(p);
    if (*p->s == ']') {
        p->s++;
        return 0;
    }
    int more;
    do {
        if (push(p, v, &cap, NULL) < 0)
            return -1;
        if (parse_value(p, &v->items[v->n - 1]) < 0)
            return -1;
        more = list_next(p, ']', "expected ',' or ']' in an array");
    } while (more > 0);
    return more;
}

/* A number, or the Infinity / -Infinity / NaN that Python's json writes. */
static int parse_number(parser *p, rp_json *v)
{
    static const struct {
        const char *word;
        double v;
    } words[] = {{"Infinity", INFINITY}, {"-Infinity", -INFINITY}, {"NaN", NAN}};
    v->type = RP_JNUM;
    for (size_t k = 0; k < sizeof words / sizeof words[0]; k++) {
        size_t n = strlen(words[k].word);
        if (!strncmp(p->s, words[k].word, n)) {
            v->num = words[k].v;
            p->s += n;
            return 0;
        }
    }
    char *end;
    v->num = strtod(p->s, &end);
    if (end == p->s)
        return fail(p, "unexpected character");
    p->s = end;
    return 0;
}

static int parse_value(parser *p, rp_json *v)
{
    memset(v, 0, sizeof *v);
    ws(p);
    if (++p->depth > 64)
        return fail(p, "nested too deep");
    char c = *p->s;
    int rc = 0;
    if (c == '{') {
        rc = parse_object(p, v);
    } else if (c == '[') {
        rc = parse_array(p, v);
    } else if (c == '"') {
        v->type = RP_JSTR;
        v->str = parse_string(p);
        rc = v->str ? 0 : -1;
    } else if (!strncmp(p->s, "true", 4)) {
        v->type = RP_JBOOL;
        v->num = 1;
        p->s += 4;
    } else if (!strncmp(p->s, "false", 5)) {
        v->type = RP_JBOOL;
        p->s += 5;
    } else if (!strncmp(p->s, "null", 4)) {
        v->type = RP_JNULL;
        v->num = NAN;
        p->s += 4;
    } else {
        rc = parse_number(p, v);
    }
    if (rc < 0)
        return -1;
    p->depth--;
    return 0;
}

rp_json *rp_json_parse(const char *text, const char *name, rp_error *err)
{
    parser p = {text, name, 1, err, 0, 0};
    rp_json *v = calloc(1, sizeof *v);
    if (!v) {
        rp_error_set(err, "%s: out of memory", name);
        return NULL;
    }
    if (parse_value(&p, v) == 0) {
        ws(&p);
        if (*p.s)
            fail(&p, "trailing characters after the value");
    }
    if (p.failed) {
        rp_json_free(v);
        return NULL;
    }
    return v;
}

rp_json *rp_json_load(const char *path, rp_error *err)
{
    char *text = rp_read_file(path, NULL, err);
    if (!text)
        return NULL;
    rp_json *v = rp_json_parse(text, path, err);
    free(text);
    return v;
}

static void free_inner(rp_json *j)
{
    for (size_t k = 0; k < j->n; k++) {
        free_inner(&j->items[k]);
        if (j->keys)
            free(j->keys[k]);
    }
    free(j->items);
    free(j->keys);
    free(j->str);
}

void rp_json_free(rp_json *j)
{
    if (!j)
        return;
    free_inner(j);
    free(j);
}

const rp_json *rp_json_get(const rp_json *obj, const char *key)
{
    if (!obj || obj->type != RP_JOBJ)
        return NULL;
    for (size_t k = 0; k < obj->n; k++)
        if (!strcmp(obj->keys[k], key))
            return &obj->items[k];
    return NULL;
}

double rp_json_num(const rp_json *obj, const char *key, double dflt)
{
    const rp_json *v = rp_json_get(obj, key);
    if (!v || (v->type != RP_JNUM && v->type != RP_JBOOL))
        return dflt;
    return v->num;
}

const char *rp_json_str(const rp_json *obj, const char *key, const char *dflt)
{
    const rp_json *v = rp_json_get(obj, key);
    return v && v->type == RP_JSTR ? v->str : dflt;
}

void rp_json_format(const rp_json *v, char *buf, size_t cap)
{
    if (!cap)
        return;
    buf[0] = '\0';
    if (!v)
        return;
    switch (v->type) {
    case RP_JNULL:
        snprintf(buf, cap, "null");
        break;
    case RP_JBOOL:
        snprintf(buf, cap, "%s", v->num != 0 ? "true" : "false");
        break;
    case RP_JNUM:
        snprintf(buf, cap, "%.6g", v->num);
        break;
    case RP_JSTR:
        snprintf(buf, cap, "%s", v->str);
        break;
    case RP_JARR:
    case RP_JOBJ: {
        size_t used = 0;
        used += (size_t)snprintf(buf, cap, "%c", v->type == RP_JARR ? '[' : '{');
        for (size_t k = 0; k < v->n && used + 8 < cap; k++) {
            char item[128];
            rp_json_format(&v->items[k], item, sizeof item);
            int w = snprintf(buf + used, cap - used, "%s%s%s%s", k ? ", " : "",
                             v->keys ? v->keys[k] : "", v->keys ? ": " : "", item);
            if (w < 0 || (size_t)w >= cap - used) {
                used = cap - 1;
                break;
            }
            used += (size_t)w;
        }
        if (used + 2 < cap)
            snprintf(buf + used, cap - used, "%c", v->type == RP_JARR ? ']' : '}');
        break;
    }
    }
}
