/*
 * yaml_doc.h - the one way YAML enters the program (scene files, study files,
 * --set values): load exactly one document through libyaml, check its shape
 * against fixed limits before any caller walks it, and word every error the
 * same way ("FILE:LINE: KEY: what is wrong; expected ...").
 *
 * After rc_yaml_load() succeeds a caller may walk the document recursively
 * without further checks: every mapping key is a scalar of at most
 * RC_YAML_MAX_KEY bytes and no two keys of one mapping are equal, there is
 * no alias cycle, nesting (through aliases) is at most RC_YAML_MAX_DEPTH
 * levels, and the document expanded through its aliases holds at most
 * RC_YAML_MAX_NODES nodes and RC_YAML_MAX_TEXT bytes of scalar text.
 */
#ifndef RC_YAML_DOC_H
#define RC_YAML_DOC_H

#include <stddef.h>
#include <stdio.h>
#include <yaml.h>

#include "rotochute.h"

#define RC_YAML_MAX_DEPTH 32         /* mapping/sequence levels, the root is 1 */
#define RC_YAML_MAX_KEY 128          /* bytes of a mapping key */
#define RC_YAML_MAX_NODES 1000000    /* nodes after alias expansion */
#define RC_YAML_MAX_TEXT (16u << 20) /* scalar bytes after alias expansion */
#define RC_YAML_MAX_FILE (16L << 20) /* bytes of a YAML file */

/* Opens a YAML input file: a regular file (not a folder, FIFO or device such
 * as /dev/zero, which would never end) of at most RC_YAML_MAX_FILE bytes.
 * NULL with *err filled ("FILE: WHAT: cannot open ...") otherwise. */
FILE *rc_yaml_open(const char *path, const char *what, rc_error *err);
/* The same for any input file of at most max_bytes (the hull vertex CSV). */
FILE *rc_input_open(const char *path, const char *what, long max_bytes, rc_error *err);

/* Fills *err (code RC_ERR_INPUT) with "FILE:LINE: KEY: WHAT" and returns -1.
 * file NULL: no "FILE:LINE: " prefix (a --set value); n NULL: no line;
 * key NULL: no "KEY: ". */
int rc_yaml_fail(rc_error *err, const char *file, const yaml_node_t *n, const char *key,
                 const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* Loads the one document of the parser's input into *doc and checks it (see
 * above). An empty input gives a document without a root node (the caller
 * decides whether that is an error); a second document is an error. what
 * names the input in messages without a key ("scene", "study"). Returns 0,
 * or -1 with *err filled and nothing left to free. */
int rc_yaml_load(yaml_parser_t *parser, yaml_document_t *doc, const char *file, const char *what,
                 rc_error *err);

#endif
