/* Placeholder until the validate subcommand lands; replaced by its owner. */
#include <stdio.h>
#include "cli.h"
int cmd_validate(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "rotochute validate: not built yet\n");
    return 1;
}
