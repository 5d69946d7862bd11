/* Placeholder until the render subcommand lands; replaced by its owner. */
#include <stdio.h>
#include "cli.h"
int cmd_render(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "rotochute render: not built yet\n");
    return 1;
}
int cli_render_video(const char *snapshots, const char *video, int argc, char **argv)
{
    (void)snapshots; (void)video; (void)argc; (void)argv;
    fprintf(stderr, "rotochute: --video: renderer not built yet\n");
    return 1;
}
