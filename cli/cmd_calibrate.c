/* Placeholder until the calibrate subcommand lands; replaced by its owner. */
#include <stdio.h>
#include "cli.h"
int cmd_calibrate(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "rotochute calibrate: not built yet\n");
    return 1;
}
