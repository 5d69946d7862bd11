/* opt.c - typed, bounded command-line values (opt.h). Depends on the C
 * library only (the render tests build it with cmd_render.c); the one
 * converter that needs the scene schema is in opt_scene.c. */
#include "opt.h"

#include <ctype.h>
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "snapshot.h"

int opt_refuse(const char *cmd, const char *opt, const char *text, const char *fmt, ...)
{
    char what[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    char line[900];
    if (text)
        snprintf(line, sizeof line, "rotochute %s: %s '%.100s%s': %s", cmd, opt, text,
                 strlen(text) > 100 ? "..." : "", what);
    else
        snprintf(line, sizeof line, "rotochute %s: %s: %s", cmd, opt, what);
    rc_text_one_line(line); /* a value may hold a newline */
    fprintf(stderr, "%s\n", line);
    return -1;
}

/* The option's name, "--name" (or "-c" for a short one only), by its val. */
static void opt_name(const struct option *lo, int v, char *out, size_t n)
{
    for (; lo->name; lo++)
        if (lo->val == v) {
            snprintf(out, n, "--%s", lo->name);
            return;
        }
    snprintf(out, n, "-%c", v > 32 && v < 127 ? v : '?');
}

int opt_next(const char *cmd, int argc, char **argv, const char *shortopts,
             const struct option *longopts, int *state, const char **val)
{
    char sh[128];
    snprintf(sh, sizeof sh, ":%s",
             shortopts); /* ':' for a missing value, no messages of getopt's own */
    if (*state == 0) {
        optind = 0; /* glibc: start afresh (another command may have scanned) */
        opterr = 0;
        *state = 1;
    }
    *val = NULL;
    int c = getopt_long(argc, argv, sh, longopts, NULL);
    if (c == -1) {
        *state = optind;
        return -1;
    }
    if (c == ':') {
        char nm[160];
        opt_name(longopts, optopt, nm, sizeof nm);
        opt_refuse(cmd, nm, NULL, "no value; expected %s VALUE", nm);
        return '?';
    }
    if (c == '?') {
        char list[600] = "", bad[8];
        size_t used = 0;
        for (const struct option *lo = longopts; lo->name && used < sizeof list; lo++)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s--%s", used ? ", " : "",
                                     lo->name);
        snprintf(bad, sizeof bad, "-%c", optopt > 32 && optopt < 127 ? optopt : '?');
        const char *text = optopt ? bad : argv[optind - 1];
        char line[900];
        snprintf(line, sizeof line, "rotochute %s: unknown option '%.100s'; expected one of %s",
                 cmd, text, list);
        rc_text_one_line(line);
        fprintf(stderr, "%s\n", line);
        return '?';
    }
    *val = optarg;
    return c;
}

/* strtod of the whole text: no blanks, no junk, finite. */
static int to_double(const char *text, double *out)
{
    if (!*text || isspace((unsigned char)text[0]))
        return -1;
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (*end || errno == ERANGE || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

int opt_double(const char *cmd, const char *opt, const char *text, double lo, double hi,
               const char *what, double *out)
{
    double v;
    if (to_double(text, &v))
        return opt_refuse(cmd, opt, text, "not a finite number; expected %s in [%g, %g]", what, lo,
                          hi);
    if (v < lo || v > hi)
        return opt_refuse(cmd, opt, text, "out of range; expected %s in [%g, %g]", what, lo, hi);
    *out = v;
    return 0;
}

int opt_long(const char *cmd, const char *opt, const char *text, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = 0;
    int ok = *text && !isspace((unsigned char)text[0]);
    if (ok) {
        v = strtol(text, &end, 10);
        ok = !*end && errno != ERANGE;
    }
    if (!ok)
        return opt_refuse(cmd, opt, text, "not a whole number; expected an integer in [%ld, %ld]",
                          lo, hi);
    if (v < lo || v > hi)
        return opt_refuse(cmd, opt, text, "out of range; expected an integer in [%ld, %ld]", lo,
                          hi);
    *out = v;
    return 0;
}

int opt_int(const char *cmd, const char *opt, const char *text, int lo, int hi, int *out)
{
    long v = 0;
    if (opt_long(cmd, opt, text, lo, hi, &v))
        return -1;
    *out = (int)v;
    return 0;
}

int opt_size(const char *cmd, const char *opt, const char *text, int lo, int hi, int *w, int *h)
{
    const char *x = strpbrk(text, "xX");
    long v[2];
    int ok = x != NULL && x > text;
    for (int k = 0; ok && k < 2; k++) {
        const char *s = k ? x + 1 : text;
        char *end;
        errno = 0;
        ok = isdigit((unsigned char)s[0]);
        if (ok) {
            v[k] = strtol(s, &end, 10);
            ok = errno != ERANGE && (k ? *end == 0 : end == x);
        }
    }
    if (!ok)
        return opt_refuse(cmd, opt, text,
                          "not WxH; expected two integers in [%d, %d] such as 1280x720", lo, hi);
    if (v[0] < lo || v[0] > hi || v[1] < lo || v[1] > hi)
        return opt_refuse(cmd, opt, text, "out of range; expected width and height in [%d, %d]", lo,
                          hi);
    *w = (int)v[0];
    *h = (int)v[1];
    return 0;
}

int opt_doubles(const char *cmd, const char *opt, const char *text, double lo, double hi,
                double *out, int max, int *n)
{
    int k = 0;
    const char *s = text;
    for (;;) {
        const char *c = strchr(s, ',');
        size_t len = c ? (size_t)(c - s) : strlen(s);
        char item[64];
        double v;
        if (len == 0 || len >= sizeof item)
            return opt_refuse(cmd, opt, text,
                              "item %d is %s; expected comma-separated numbers in [%g, %g]", k + 1,
                              len ? "too long" : "empty", lo, hi);
        memcpy(item, s, len);
        item[len] = 0;
        if (to_double(item, &v) || v < lo || v > hi)
            return opt_refuse(cmd, opt, text,
                              "item %d '%s' is not a number in [%g, %g]; expected "
                              "comma-separated numbers in that range",
                              k + 1, item, lo, hi);
        if (k >= max)
            return opt_refuse(cmd, opt, text, "more than %d items; expected at most %d", max, max);
        out[k++] = v;
        if (!c)
            break;
        s = c + 1;
    }
    *n = k;
    return 0;
}

int opt_choice(const char *cmd, const char *opt, const char *text, const char *const *choices,
               int *idx)
{
    char list[400] = "";
    size_t used = 0;
    for (int i = 0; choices[i]; i++) {
        if (!strcmp(text, choices[i])) {
            *idx = i;
            return 0;
        }
        if (used < sizeof list)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "",
                                     choices[i]);
    }
    return opt_refuse(cmd, opt, text, "unknown value; expected one of %s", list);
}
