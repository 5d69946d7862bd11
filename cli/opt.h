/*
 * opt.h - the one typed, bounded parser of command-line values, used by
 * every command.  A value is accepted only if the whole text converts (no
 * trailing junk, no leading blanks), is finite, and lies in [lo, hi]; an
 * option that needs a value and has none is an error too.  Every refusal
 * prints one line
 *     rotochute CMD: --OPT 'TEXT': what is wrong; expected ...
 * on stderr and returns -1, and the command exits with status 2.
 */
#ifndef RC_CLI_OPT_H
#define RC_CLI_OPT_H

/* Prints "rotochute CMD: OPT 'TEXT': WHAT" (TEXT NULL: "rotochute CMD: OPT:
 * WHAT") and returns -1. */
int opt_refuse(const char *cmd, const char *opt, const char *text, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* The option scanner of every command: getopt_long over argv[1..argc-1]
 * (argv[0] is the command's name) with LONGOPTS (flag NULL, val what is
 * returned; the table ends with a zero entry) and SHORTOPTS (getopt syntax,
 * without the leading ':'). *state must be 0 on the first call (getopt is
 * reset then). Returns the next option's val with *val its value (NULL
 * without one); -1 at the end, when argv[*state .. argc-1] are the
 * positional arguments (getopt_long moves them behind the options); or '?'
 * after one line on stderr for an unknown option ("rotochute CMD: unknown
 * option '--x'; expected one of --a, --b, ...") or a missing value
 * ("rotochute CMD: --out: no value; expected --out VALUE"). */
struct option;
int opt_next(const char *cmd, int argc, char **argv, const char *shortopts,
             const struct option *longopts, int *state, const char **val);

/* Number conversions; what describes the expected value ("a rate in Hz"). */
int opt_double(const char *cmd, const char *opt, const char *text, double lo, double hi,
               const char *what, double *out);
int opt_long(const char *cmd, const char *opt, const char *text, long lo, long hi, long *out);
int opt_int(const char *cmd, const char *opt, const char *text, int lo, int hi, int *out);
/* A scene key's own range and unit (rotochute run --schema): an option that
 * stands for a scene key is bounded exactly as the key is. */
int opt_scene_number(const char *cmd, const char *opt, const char *text, const char *scene_key,
                     double *out);
/* "WxH" with both in [lo, hi]. */
int opt_size(const char *cmd, const char *opt, const char *text, int lo, int hi, int *w, int *h);
/* Comma-separated numbers, each in [lo, hi], at most max of them; *n is set. */
int opt_doubles(const char *cmd, const char *opt, const char *text, double lo, double hi,
                double *out, int max, int *n);
/* One of a NULL-terminated list; *idx is its index. */
int opt_choice(const char *cmd, const char *opt, const char *text, const char *const *choices,
               int *idx);

#endif
