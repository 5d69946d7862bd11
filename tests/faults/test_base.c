/* test_base.c - rc_base: atomic output files, mkdir -p, same-file check,
 * folder names, the folder lock and the signal handler. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "rc_base.h"

static char dir[512];

static void fresh(const char *name)
{
    char cmd[1200];
    snprintf(dir, sizeof dir, "%s/base_%s", RC_WORK_DIR, name);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
    assert_int_equal(system(cmd), 0);
}

/* the number of entries of dir (but . and ..) */
static int entries(const char *d)
{
    DIR *dp = opendir(d);
    assert_non_null(dp);
    int n = 0;
    struct dirent *de;
    while ((de = readdir(dp)))
        n += strcmp(de->d_name, ".") && strcmp(de->d_name, "..");
    closedir(dp);
    return n;
}

static char *slurp(const char *path)
{
    static char buf[4096];
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    buf[n] = 0;
    return buf;
}

static void test_commit_and_abort(void **state)
{
    (void)state;
    fresh("commit");
    char path[600], err[1024];
    snprintf(path, sizeof path, "%s/a.txt", dir);
    rc_out *o = rc_out_open(path, 0, err, sizeof err);
    assert_non_null(o);
    fprintf(rc_out_fp(o), "hello %d\n", 42);
    /* before the commit only the temporary exists, beside the final name */
    struct stat st;
    assert_int_equal(stat(path, &st), -1);
    assert_int_equal(stat(rc_out_tmp(o), &st), 0);
    assert_int_equal(strncmp(rc_out_tmp(o), path, strlen(path)), 0);
    assert_int_equal(rc_out_commit(o, err, sizeof err), 0);
    assert_string_equal(slurp(path), "hello 42\n");
    assert_int_equal(entries(dir), 1);
    /* replacing: the old content stays until the new one is complete */
    o = rc_out_open(path, RC_OUT_NOSYNC, err, sizeof err);
    fputs("new", rc_out_fp(o));
    fflush(rc_out_fp(o));
    assert_string_equal(slurp(path), "hello 42\n");
    rc_out_abort(o);
    assert_string_equal(slurp(path), "hello 42\n");
    assert_int_equal(entries(dir), 1);
    /* a library-reported failure fails the commit and leaves the old file */
    o = rc_out_open(path, 0, err, sizeof err);
    fputs("partial", rc_out_fp(o));
    rc_out_fail(o, ENOSPC);
    assert_int_equal(rc_out_commit(o, err, sizeof err), -1);
    assert_non_null(strstr(err, "No space left on device"));
    assert_non_null(strstr(err, path));
    assert_string_equal(slurp(path), "hello 42\n");
    assert_int_equal(entries(dir), 1);
    assert_int_equal(rc_out_write_file(path, "x", 1, 0, err, sizeof err), 0);
    assert_string_equal(slurp(path), "x");
}

/* Three outputs a, b and the marker m committed as a set over old copies. */
static int set_of_three(const char *word, int fail_b, int folder_b, char *err, size_t errlen)
{
    char path[3][600];
    rc_out *o[3];
    const char *names[3] = {"a", "b", "m"};
    for (int i = 0; i < 3; i++) {
        snprintf(path[i], sizeof path[i], "%s/%s", dir, names[i]);
        o[i] = rc_out_open(path[i], 0, err, errlen);
        assert_non_null(o[i]);
        fprintf(rc_out_fp(o[i]), "%s %s", word, names[i]);
        rc_out_writeback(o[i]);
    }
    if (fail_b)
        rc_out_fail(o[1], ENOSPC);
    if (folder_b) { /* made after the open: the rename of b fails */
        unlink(path[1]);
        assert_int_equal(mkdir(path[1], 0777), 0);
        char inner[700];
        snprintf(inner, sizeof inner, "%s/x", path[1]);
        assert_int_equal(rc_out_write_file(inner, "x", 1, RC_OUT_NOSYNC, err, errlen), 0);
    }
    return rc_out_commit_set(o, 2, o[2], err, errlen);
}

static void test_commit_set(void **state)
{
    (void)state;
    fresh("set");
    char path[600], err[1024];
    assert_int_equal(set_of_three("old", 0, 0, err, sizeof err), 0);
    assert_int_equal(set_of_three("new", 0, 0, err, sizeof err), 0);
    snprintf(path, sizeof path, "%s/a", dir);
    assert_string_equal(slurp(path), "new a");
    snprintf(path, sizeof path, "%s/b", dir);
    assert_string_equal(slurp(path), "new b");
    snprintf(path, sizeof path, "%s/m", dir);
    assert_string_equal(slurp(path), "new m");
    assert_int_equal(entries(dir), 3);
    /* one member's write failed: nothing renamed, no temporary left */
    assert_int_equal(set_of_three("bad", 1, 0, err, sizeof err), -1);
    assert_non_null(strstr(err, "No space left on device"));
    snprintf(path, sizeof path, "%s/b", dir);
    assert_non_null(strstr(err, path));
    snprintf(path, sizeof path, "%s/a", dir);
    assert_string_equal(slurp(path), "new a");
    snprintf(path, sizeof path, "%s/m", dir);
    assert_string_equal(slurp(path), "new m");
    assert_int_equal(entries(dir), 3);
    /* a rename that fails: the files before it are in place, the marker is
     * not (it never names a set that lacks a file) */
    snprintf(path, sizeof path, "%s/m", dir);
    unlink(path); /* withdrawn, as rc_run withdraws summary.json */
    assert_int_equal(set_of_three("ren", 0, 1, err, sizeof err), -1);
    assert_non_null(strstr(err, "cannot rename into place"));
    snprintf(path, sizeof path, "%s/a", dir);
    assert_string_equal(slurp(path), "ren a");
    snprintf(path, sizeof path, "%s/m", dir);
    struct stat st;
    assert_int_equal(stat(path, &st), -1);
    assert_int_equal(entries(dir), 2); /* a and the folder b */
    /* more than 16 files: refused, all removed */
    rc_out *many[17];
    for (int i = 0; i < 17; i++) {
        snprintf(path, sizeof path, "%s/f%d", dir, i);
        many[i] = rc_out_open(path, 0, err, sizeof err);
        assert_non_null(many[i]);
    }
    assert_int_equal(rc_out_commit_set(many, 17, NULL, err, sizeof err), -1);
    assert_int_equal(entries(dir), 2);
}

static void test_open_errors(void **state)
{
    (void)state;
    fresh("errors");
    char path[600], err[1024];
    /* a folder as the output */
    assert_null(rc_out_open(dir, 0, err, sizeof err));
    assert_non_null(strstr(err, "Is a directory"));
    /* a missing folder */
    snprintf(path, sizeof path, "%s/missing/a.txt", dir);
    assert_null(rc_out_open(path, 0, err, sizeof err));
    assert_non_null(strstr(err, "No such file or directory"));
    assert_int_equal(entries(dir), 0);
}

/* A planted symlink at the temporary's name is neither followed nor
 * replaced: the next name is taken, the victim keeps its bytes. */
static void test_planted_symlink(void **state)
{
    (void)state;
    fresh("symlink");
    char path[600], victim[600], err[1024];
    snprintf(path, sizeof path, "%s/h.csv", dir);
    snprintf(victim, sizeof victim, "%s/victim", dir);
    assert_int_equal(rc_out_write_file(victim, "precious", 8, 0, err, sizeof err), 0);
    /* learn the naming, then plant the next few names */
    rc_out *o = rc_out_open(path, 0, err, sizeof err);
    char first[700];
    snprintf(first, sizeof first, "%s", rc_out_tmp(o));
    rc_out_abort(o);
    char *dash = strrchr(first, '-');
    assert_non_null(dash);
    unsigned k = (unsigned)atoi(dash + 1);
    for (unsigned i = 1; i <= 3; i++) {
        char link[720];
        snprintf(link, sizeof link, "%.*s-%u.part", (int)(dash - first), first, k + i);
        assert_int_equal(symlink(victim, link), 0);
    }
    o = rc_out_open(path, 0, err, sizeof err);
    assert_non_null(o);
    fputs("csv", rc_out_fp(o));
    assert_int_equal(rc_out_commit(o, err, sizeof err), 0);
    assert_string_equal(slurp(victim), "precious");
    assert_string_equal(slurp(path), "csv");
    assert_int_equal(entries(dir), 5); /* victim, h.csv, the 3 links */
}

/* NAME in dir, holding N bytes of pattern C; returns its inode */
static ino_t put(const char *name, size_t n, int c)
{
    char path[700];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    for (size_t i = 0; i < n; i++)
        fputc(c, fp);
    assert_int_equal(fclose(fp), 0);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    return st.st_ino;
}

/* opens PATH with RC_OUT_RECYCLE, writes N bytes of C, commits; returns
 * whether the old file was taken */
static int rewrite(const char *path, size_t n, int c)
{
    char err[1024];
    rc_out *o = rc_out_open(path, RC_OUT_RECYCLE, err, sizeof err);
    assert_non_null(o);
    int took = rc_out_recycled(o);
    assert_int_equal(access(path, F_OK), -1); /* the old one left its name at once */
    for (size_t i = 0; i < n; i++)
        fputc(c, rc_out_fp(o));
    assert_int_equal(rc_out_commit(o, err, sizeof err), 0);
    return took;
}

/* PATH holds exactly N bytes, all C */
static void holds(const char *path, size_t n, int c)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    size_t k = 0;
    int ch;
    while ((ch = fgetc(fp)) != EOF) {
        assert_int_equal(ch, c);
        k++;
    }
    fclose(fp);
    assert_int_equal(k, n);
}

static void test_recycle(void **state)
{
    (void)state;
    fresh("recycle");
    char path[700], err[1024];
    snprintf(path, sizeof path, "%s/big.bin", dir);
    ino_t ino = put("big.bin", 100000, 'a');
    /* shorter than the old file: written over and cut to its length */
    assert_int_equal(rewrite(path, 30000, 'b'), 1);
    holds(path, 30000, 'b');
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_true(st.st_ino == ino); /* the same file, its blocks reused */
    /* longer */
    assert_int_equal(rewrite(path, 70001, 'c'), 1);
    holds(path, 70001, 'c');
    assert_int_equal(entries(dir), 1);
    /* none there: a new file */
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rewrite(path, 10, 'd'), 0);
    holds(path, 10, 'd');
    /* a failed write after the old file was taken: neither is left */
    rc_out *o = rc_out_open(path, RC_OUT_RECYCLE, err, sizeof err);
    assert_non_null(o);
    assert_int_equal(rc_out_recycled(o), 1);
    rc_out_abort(o);
    assert_int_equal(entries(dir), 0);
}

static void test_recycle_refused(void **state)
{
    (void)state;
    fresh("recycle_refused");
    char path[700], other[700];
    snprintf(path, sizeof path, "%s/out.bin", dir);
    /* hard-linked: the other name keeps the old bytes */
    put("out.bin", 5000, 'a');
    snprintf(other, sizeof other, "%s/archive.bin", dir);
    assert_int_equal(link(path, other), 0);
    assert_int_equal(rewrite(path, 100, 'b'), 0);
    holds(path, 100, 'b');
    holds(other, 5000, 'a');
    /* open elsewhere (a reader, a mapping): the reader keeps reading the old bytes */
    int fd = open(path, O_RDONLY);
    assert_true(fd >= 0);
    assert_int_equal(rewrite(path, 300, 'c'), 0);
    holds(path, 300, 'c');
    char buf[200];
    assert_int_equal(read(fd, buf, sizeof buf), 100);
    assert_int_equal(buf[0], 'b');
    assert_int_equal(buf[99], 'b');
    close(fd);
    /* a symlink: never written through; the target keeps its bytes */
    assert_int_equal(unlink(path), 0);
    assert_int_equal(symlink("archive.bin", path), 0);
    assert_int_equal(rewrite(path, 7, 'd'), 0);
    struct stat st;
    assert_int_equal(lstat(path, &st), 0);
    assert_true(S_ISREG(st.st_mode));
    holds(path, 7, 'd');
    holds(other, 5000, 'a');
    assert_int_equal(entries(dir), 2);
}

static void test_mkdir_p(void **state)
{
    (void)state;
    fresh("mkdir");
    char path[700], err[1024];
    snprintf(path, sizeof path, "%s/a/b/c", dir);
    assert_int_equal(rc_mkdir_p(path, err, sizeof err), 0);
    assert_int_equal(rc_mkdir_p(path, err, sizeof err), 0); /* exists: fine */
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    snprintf(path, sizeof path, "%s/f", dir);
    assert_int_equal(rc_out_write_file(path, "", 0, 0, err, sizeof err), 0);
    assert_int_equal(rc_mkdir_p(path, err, sizeof err), -1);
    assert_non_null(strstr(err, "Not a directory"));
    snprintf(path, sizeof path, "%s/f/g", dir);
    assert_int_equal(rc_mkdir_p(path, err, sizeof err), -1);
    assert_non_null(strstr(err, "Not a directory"));
}

static void test_same_file(void **state)
{
    (void)state;
    fresh("same");
    char a[700], b[700], c[700], err[1024];
    snprintf(a, sizeof a, "%s/a", dir);
    snprintf(b, sizeof b, "%s/../base_same/a", dir);
    snprintf(c, sizeof c, "%s/c", dir);
    assert_int_equal(rc_out_write_file(a, "1", 1, 0, err, sizeof err), 0);
    assert_true(rc_same_file(a, b));
    assert_false(rc_same_file(a, c));
    assert_int_equal(link(a, c), 0); /* a hard link is the same file */
    assert_true(rc_same_file(a, c));
    /* names not there yet: the same folder and last component */
    snprintf(a, sizeof a, "%s/new", dir);
    snprintf(b, sizeof b, "%s/./new", dir);
    assert_true(rc_same_file(a, b));
    snprintf(b, sizeof b, "%s/new2", dir);
    assert_false(rc_same_file(a, b));
    assert_false(rc_same_file(a, NULL));
}

static void test_folder_name(void **state)
{
    (void)state;
    char buf[256];
    assert_string_equal(rc_folder_name("system1", buf, sizeof buf), "system1");
    assert_string_equal(rc_folder_name("../../../x", buf, sizeof buf), "_._.._.._x");
    assert_string_equal(rc_folder_name("..", buf, sizeof buf), "_.");
    assert_string_equal(rc_folder_name(".", buf, sizeof buf), "_");
    assert_string_equal(rc_folder_name("", buf, sizeof buf), "_");
    assert_string_equal(rc_folder_name("a/b c\n", buf, sizeof buf), "a_b_c_");
    char longname[1000];
    memset(longname, 'a', sizeof longname - 1);
    longname[sizeof longname - 1] = 0;
    assert_int_equal(strlen(rc_folder_name(longname, buf, sizeof buf)), 200);
}

/* SIGINT while a file is being written: the temporary goes, exit 130. */
static void test_signal_removes_temporaries(void **state)
{
    (void)state;
    fresh("signal");
    char path[600];
    snprintf(path, sizeof path, "%s/big.bin", dir);
    int sigs[] = {SIGINT, SIGTERM};
    for (int k = 0; k < 2; k++) {
        pid_t pid = fork();
        assert_true(pid >= 0);
        if (pid == 0) {
            rc_cleanup_on_signals();
            rc_out *o = rc_out_open(path, 0, NULL, 0);
            rc_out *o2 = rc_out_open(path, 0, NULL, 0);
            if (!o || !o2)
                _exit(3);
            fputs("data", rc_out_fp(o));
            fflush(rc_out_fp(o));
            raise(sigs[k]);
            _exit(4);
        }
        int ws;
        assert_int_equal(waitpid(pid, &ws, 0), pid);
        assert_true(WIFEXITED(ws));
        assert_int_equal(WEXITSTATUS(ws), 128 + sigs[k]);
        assert_int_equal(entries(dir), 0);
    }
}

/* A second locker waits for the first and says so. */
static void test_lock_waits(void **state)
{
    (void)state;
    fresh("lock");
    int p[2];
    assert_int_equal(pipe(p), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int fd = rc_lock_dir(dir, "child", NULL, 0);
        if (write(p[1], "x", 1) != 1 || fd < 0)
            _exit(1);
        struct timespec ts = {0, 300 * 1000 * 1000};
        nanosleep(&ts, NULL);
        _exit(0); /* releases the lock */
    }
    char c;
    assert_int_equal(read(p[0], &c, 1), 1);
    /* held by the child now */
    int probe = open(dir, O_RDONLY | O_DIRECTORY);
    assert_int_equal(flock(probe, LOCK_EX | LOCK_NB), -1);
    close(probe);
    char err[1024];
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int fd = rc_lock_dir(dir, "parent", err, sizeof err);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    assert_true(fd >= 0);
    /* it waited for the child's 0.3 s hold (a lower bound: load only adds) */
    double waited = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    assert_true(waited > 0.2);
    int ws;
    assert_int_equal(waitpid(pid, &ws, 0), pid);
    close(fd);
    close(p[0]);
    close(p[1]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_commit_and_abort), cmocka_unit_test(test_commit_set),
        cmocka_unit_test(test_open_errors),      cmocka_unit_test(test_planted_symlink),
        cmocka_unit_test(test_mkdir_p),          cmocka_unit_test(test_same_file),
        cmocka_unit_test(test_folder_name),      cmocka_unit_test(test_signal_removes_temporaries),
        cmocka_unit_test(test_lock_waits),       cmocka_unit_test(test_recycle),
        cmocka_unit_test(test_recycle_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
