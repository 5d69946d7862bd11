/* gfx.h - the commands that need graphics (OSMesa, FFmpeg, libpng, cairo,
 * pango) live in a shared module, rotochute-gfx.so, that the front end opens
 * only when one of them runs (docs/cli.md): `rotochute run` without --video,
 * sweep, validate, calibrate and --help never load those libraries.
 *
 * One line per command: X(name, help). The module is built from
 * cli/cmd_NAME.c of each line (cli/CMakeLists.txt reads this list) and
 * exports `int cmd_NAME(int argc, char **argv)` (cli.h); main.c lists it in
 * the help. Adding a command to the module is adding its line here. */
#ifndef RC_CLI_GFX_H
#define RC_CLI_GFX_H

#define RC_GFX_COMMANDS(X)                                    \
    X(render, "render a snapshot stream to MP4 / PNG frames") \
    X(report, "build the design-review PDF")                  \
    X(regress, "compare the contact scenes with their goldens (numbers and images)")

/* The module's file name, looked for next to the executable (/proc/self/exe)
 * and then in RC_GFX_INSTALL_DIR (the install folder, set by CMake). */
#define RC_GFX_MODULE "rotochute-gfx.so"

/* Runs `cmd_NAME` of the module: its exit status, or 1 (with one message on
 * stderr) if the module or the command cannot be loaded. */
int cli_gfx_run(const char *name, int argc, char **argv);

/* The module's handle (opened on first use; NULL and a message on stderr if
 * it cannot be), and where it was found (for the message of a missing
 * symbol). */
void *cli_gfx_open(const char *who);

#endif
