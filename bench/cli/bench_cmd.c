/*
 * bench_cmd - wall time of whole processes, as a user or a script pays it:
 * each COMMAND (one argument, words split on blanks, no shell) is started
 * with posix_spawn, its output sent to /dev/null, and waited for; the
 * commands take turns round by round (interleaved, so a drift in the shared
 * machine's speed falls on all of them alike), and each prints its median,
 * minimum and maximum over the rounds.
 *
 *   bench_cmd [--runs N] [--warmup N] COMMAND...
 *   bench_cmd --runs 21 "build/rotochute --help" "/base/rotochute --help"
 *
 * A command that exits non-zero is reported and the benchmark fails (exit 1).
 */
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"

extern char **environ;

#define MAX_CMDS 16
#define MAX_WORDS 64

static int split(char *s, char **w)
{
    int n = 0;
    for (char *save = NULL, *tok = strtok_r(s, " \t", &save); tok && n < MAX_WORDS - 1;
         tok = strtok_r(NULL, " \t", &save))
        w[n++] = tok;
    w[n] = NULL;
    return n;
}

/* Seconds the command took, or -1 if it failed. */
static double run_once(char **w)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    double t0 = bench_now();
    pid_t pid;
    int rc = posix_spawn(&pid, w[0], &fa, NULL, w, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1;
    int st;
    if (waitpid(pid, &st, 0) != pid)
        return -1;
    double t = bench_now() - t0;
    return WIFEXITED(st) && WEXITSTATUS(st) == 0 ? t : -1;
}

int main(int argc, char **argv)
{
    int runs = 11, warmup = 1, nc = 0;
    static char *words[MAX_CMDS][MAX_WORDS];
    const char *label[MAX_CMDS];
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--warmup") && i + 1 < argc)
            warmup = atoi(argv[++i]);
        else if (nc < MAX_CMDS) {
            label[nc] = argv[i];
            char *copy = strdup(argv[i]);
            if (split(copy, words[nc]) == 0) {
                fprintf(stderr, "bench_cmd: empty command\n");
                return 2;
            }
            nc++;
        }
    }
    if (nc == 0 || runs < 1 || runs > 10000 || warmup < 0) {
        fprintf(stderr, "usage: bench_cmd [--runs N] [--warmup N] COMMAND...\n");
        return 2;
    }
    double *t = malloc((size_t)nc * (size_t)runs * sizeof *t);
    for (int r = -warmup; r < runs; r++)
        for (int c = 0; c < nc; c++) {
            double s = run_once(words[c]);
            if (s < 0) {
                fprintf(stderr, "bench_cmd: '%s' failed\n", label[c]);
                return 1;
            }
            if (r >= 0)
                t[c * runs + r] = s;
        }
    printf("%9s %9s %9s %5s  command (interleaved rounds)\n", "median_ms", "min_ms", "max_ms",
           "runs");
    for (int c = 0; c < nc; c++) {
        double *v = t + c * runs;
        double med = bench_median(v, runs); /* sorts v */
        printf("%9.2f %9.2f %9.2f %5d  %s\n", med * 1e3, v[0] * 1e3, v[runs - 1] * 1e3, runs,
               label[c]);
    }
    free(t);
    return 0;
}
