/* main.c - `rotochute COMMAND ...`: dispatches to the subcommands; those of the
 * graphics module (gfx.h) through cli_gfx_run, which opens it on first use. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "gfx.h"
#include "rc_base.h"
#include "rotochute.h"

static const struct {
    const char *name;
    int (*fn)(int, char **); /* NULL: a command of the graphics module (gfx.h) */
    const char *help;
} commands[] = {
    {"run", cmd_run, "simulate a scene: summary.json, history.csv, snapshots (and --video)"},
#define GFX_ENTRY(name, help) {#name, NULL, help},
    RC_GFX_COMMANDS(GFX_ENTRY)
#undef GFX_ENTRY
        {"sweep", cmd_sweep, "run a study file over its swept parameters"},
    {"validate", cmd_validate, "compare the model with the published numbers"},
    {"calibrate", cmd_calibrate, "fit the rotor, power and current curves"},
};

static void usage(FILE *fp)
{
    fprintf(fp, "usage: rotochute COMMAND [ARGS...]\n\ncommands:\n");
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(fp, "  %-10s %s\n", commands[i].name, commands[i].help);
    fprintf(fp, "\n`rotochute COMMAND --help` describes each. Version %s.\n", RC_VERSION_STRING);
}

int main(int argc, char **argv)
{
    rc_cleanup_on_signals(); /* SIGINT/SIGTERM/SIGHUP: no temporary survives */
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("rotochute %s (engine %d)\n", RC_VERSION_STRING, RC_ENGINE_VERSION);
        return 0;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name))
            return commands[i].fn ? commands[i].fn(argc - 1, argv + 1)
                                  : cli_gfx_run(commands[i].name, argc - 1, argv + 1);
    fprintf(stderr, "rotochute: unknown command '%s'; expected one of", argv[1]);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(stderr, "%s %s", i ? "," : "", commands[i].name);
    fprintf(stderr, "\n");
    return 2;
}
