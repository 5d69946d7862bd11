/* Placeholder until the sweep subcommand lands; replaced by its owner. */
#include <stdio.h>
#include "cli.h"
int cmd_sweep(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "rotochute sweep: not built yet\n");
    return 1;
}
