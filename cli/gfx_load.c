/* gfx_load.c - opens rotochute-gfx.so (cli/gfx.h) on first use and forwards
 * the graphics commands to it. */
#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "../render/rc_render_process.h" /* header-only: the front end links no renderer */
#include "cli.h"
#include "gfx.h"

#ifndef RC_GFX_INSTALL_DIR
#define RC_GFX_INSTALL_DIR "/usr/local/lib/rotochute"
#endif

static void *handle;

/* PATH_MAX-sized dir of the running executable into dir, "" if unknown. */
static void exe_dir(char *dir, size_t cap)
{
    ssize_t n = readlink("/proc/self/exe", dir, cap - 1);
    if (n <= 0) {
        dir[0] = 0;
        return;
    }
    dir[n] = 0;
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = 0;
    else
        dir[0] = 0;
}

/* FFmpeg's log level, also the process's: x264 and the muxers print info
 * lines at its default; errors only, unless ROTOCHUTE_AV_VERBOSE is set.
 * The front end does not link FFmpeg (only its header's constant): the
 * module's copy of the function is looked up. */
static void gfx_quiet_ffmpeg(void *h)
{
    if (getenv("ROTOCHUTE_AV_VERBOSE"))
        return;
    void *p = dlsym(h, "av_log_set_level");
    if (!p)
        return;
    void (*set_level)(int);
    memcpy(&set_level, &p, sizeof set_level);
    set_level(AV_LOG_ERROR);
}

void *cli_gfx_open(const char *who)
{
    if (handle)
        return handle;
    /* the process-wide settings of a graphics command, which the
     * libraries leave to the program that owns the process */
    rc_render_malloc_setup();
    char dir[PATH_MAX], tried[2][PATH_MAX + 64], why[2][512];
    exe_dir(dir, sizeof dir);
    snprintf(tried[0], sizeof tried[0], "%s/%s", dir, RC_GFX_MODULE);
    snprintf(tried[1], sizeof tried[1], "%s/%s", RC_GFX_INSTALL_DIR, RC_GFX_MODULE);
    for (int i = 0; i < 2; i++) {
        why[i][0] = 0;
        if (i == 0 && !dir[0])
            continue;
        if (access(tried[i], F_OK) != 0) {
            snprintf(why[i], sizeof why[i], "not found");
            continue;
        }
        handle = dlopen(tried[i], RTLD_NOW | RTLD_LOCAL);
        if (handle) {
            gfx_quiet_ffmpeg(handle);
            return handle;
        }
        const char *e = dlerror();
        snprintf(why[i], sizeof why[i], "%s", e ? e : "cannot be loaded");
    }
    fprintf(stderr,
            "rotochute %s: needs the graphics module %s, which could not be loaded: %s (%s); "
            "%s (%s). Build it (cmake --build BUILD --target rotochute-gfx) next to the "
            "rotochute executable, or install both\n",
            who, RC_GFX_MODULE, tried[0], dir[0] ? why[0] : "executable's folder unknown", tried[1],
            why[1]);
    return NULL;
}

static void *gfx_symbol(const char *who, const char *sym)
{
    void *h = cli_gfx_open(who);
    if (!h)
        return NULL;
    void *f = dlsym(h, sym);
    if (!f)
        fprintf(stderr,
                "rotochute %s: the graphics module %s has no %s (a module from another "
                "build?): %s\n",
                who, RC_GFX_MODULE, sym, dlerror());
    return f;
}

int cli_gfx_run(const char *name, int argc, char **argv)
{
    char sym[128];
    snprintf(sym, sizeof sym, "cmd_%s", name);
    int (*fn)(int, char **);
    void *p = gfx_symbol(name, sym);
    if (!p)
        return 1;
    memcpy(&fn, &p, sizeof fn); /* ISO C has no object-to-function pointer cast */
    return fn(argc, argv);
}

/* `rotochute run --video`: cmd_run.c calls this; the module's own
 * cli_render_video (cli/cmd_render.c) does the work. */
int cli_render_video(const char *snapshots, const char *video, int argc, char **argv)
{
    int (*fn)(const char *, const char *, int, char **);
    void *p = gfx_symbol("run --video", "cli_render_video");
    if (!p)
        return 1;
    memcpy(&fn, &p, sizeof fn);
    return fn(snapshots, video, argc, argv);
}

/* `rotochute run --video`: the render options checked before the run
 * (cli_render_check in cli/cmd_render.c). */
int cli_render_check(int argc, char **argv)
{
    int (*fn)(int, char **);
    void *p = gfx_symbol("run --video", "cli_render_check");
    if (!p)
        return 1;
    memcpy(&fn, &p, sizeof fn);
    return fn(argc, argv);
}
