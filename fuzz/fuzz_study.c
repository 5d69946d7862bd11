/* fuzz_study.c - the study loader (studies/study.c): the input is a
 * study file in a folder laid out like scenes/ (the bundled scenes linked
 * beside it, so that base: ../system2.yaml resolves); its cases are expanded
 * but not run. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fuzz_util.h"
#include "studies.h"

static void link_all(const char *from, const char *to)
{
    DIR *d = opendir(from);
    if (!d)
        abort();
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 6 || strcmp(e->d_name + n - 5, ".yaml"))
            continue;
        char a[1024], b[1024];
        snprintf(a, sizeof a, "%s/%s", from, e->d_name);
        snprintf(b, sizeof b, "%s/%s", to, e->d_name);
        if (symlink(a, b) != 0)
            abort();
    }
    closedir(d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready;
    if (!ready) {
        char studies[512];
        snprintf(studies, sizeof studies, "%s/studies", fuzz_dir());
        if (mkdir(studies, 0700) != 0)
            abort();
        link_all(RC_FUZZ_SCENES, fuzz_dir());
        link_all(RC_FUZZ_SCENES "/studies", studies);
        ready = 1;
    }
    const char *path = fuzz_write("studies/fuzz_input.study", data, size);
    rc_error err = {0};
    rc_study *st = rc_study_load(path, &err);
    if (!st) {
        fuzz_expect_input_error(err.code, err.msg);
        return 0;
    }
    size_t n = rc_study_n_cases(st);
    size_t pick[2] = {0, n ? n - 1 : 0};
    for (int k = 0; k < 2 && n; k++) {
        rc_scene *s = rc_study_case_scene(st, pick[k], &err);
        if (s)
            rc_scene_free(s);
    }
    rc_study_free(st);
    return 0;
}
