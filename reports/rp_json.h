/* rp_json.h - a minimal JSON reader for summary.json (objects, arrays,
 * numbers, strings, true/false/null; Infinity/NaN tolerated). */
#ifndef RP_JSON_H
#define RP_JSON_H

#include <stddef.h>
#include "rp_util.h"

typedef enum { RP_JNULL, RP_JBOOL, RP_JNUM, RP_JSTR, RP_JARR, RP_JOBJ } rp_jtype;

typedef struct rp_json {
    rp_jtype type;
    double num;            /* JNUM, JBOOL (0/1) */
    char *str;             /* JSTR */
    size_t n;              /* JARR / JOBJ item count */
    char **keys;           /* JOBJ: n keys, in file order */
    struct rp_json *items; /* JARR / JOBJ: n values */
} rp_json;

rp_json *rp_json_load(const char *path, rp_error *err);
rp_json *rp_json_parse(const char *text, const char *name, rp_error *err);
void rp_json_free(rp_json *j);
const rp_json *rp_json_get(const rp_json *obj, const char *key); /* NULL if absent */
double rp_json_num(const rp_json *obj, const char *key, double dflt);
const char *rp_json_str(const rp_json *obj, const char *key, const char *dflt);
/* Value printed for a table: numbers %.6g, strings as is, others as JSON-ish. */
void rp_json_format(const rp_json *v, char *buf, size_t cap);

#endif
