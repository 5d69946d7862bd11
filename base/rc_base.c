/* rc_base.c - atomic output files, mkdir -p, same-file check, folder locks
 * and the signal handler that removes live temporaries (rc_base.h). */
#define _GNU_SOURCE /* fopencookie */
#include "rc_base.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define RC_PATH_MAX 4096

/* ---- registry of live temporaries -------------------------------------
 * Fixed slots so that the signal handler touches no lock and no heap: a
 * slot is claimed (1) by compare-and-swap, its name copied, then published
 * (2); the handler unlinks the published ones. When all slots are taken a
 * temporary is still written, only not removed on a signal. */
enum { NSLOT = 256 };
static int slot_state[NSLOT];
static char slot_path[NSLOT][RC_PATH_MAX];

static int registry_add(const char *path)
{
    size_t n = strlen(path);
    if (n >= RC_PATH_MAX)
        return -1;
    for (int i = 0; i < NSLOT; i++) {
        int free_ = 0;
        if (__atomic_compare_exchange_n(&slot_state[i], &free_, 1, 0, __ATOMIC_ACQ_REL,
                                        __ATOMIC_RELAXED)) {
            memcpy(slot_path[i], path, n + 1);
            __atomic_store_n(&slot_state[i], 2, __ATOMIC_RELEASE);
            return i;
        }
    }
    return -1;
}

static void registry_drop(int i)
{
    if (i >= 0)
        __atomic_store_n(&slot_state[i], 0, __ATOMIC_RELEASE);
}

/* The program may hold two copies of this file (the front end's and the
 * graphics module's, rotochute-gfx.so, each with its own registry): the
 * copy that installs its handler after another one's chains to it, so a
 * signal removes the temporaries of both. */
static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
static struct sigaction prev_sa[3];
static int installed;

static void on_signal(int sig)
{
    for (int i = 0; i < NSLOT; i++)
        if (__atomic_load_n(&slot_state[i], __ATOMIC_ACQUIRE) == 2)
            unlink(slot_path[i]);
    for (int k = 0; k < 3; k++)
        if (sigs[k] == sig && prev_sa[k].sa_handler != SIG_DFL &&
            prev_sa[k].sa_handler != SIG_IGN && prev_sa[k].sa_handler != on_signal)
            prev_sa[k].sa_handler(sig); /* the other copy's: it exits */
    _exit(128 + sig);
}

static void install(void)
{
    int no = 0;
    if (!__atomic_compare_exchange_n(&installed, &no, 1, 0, __ATOMIC_ACQ_REL, __ATOMIC_RELAXED))
        return;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigfillset(&sa.sa_mask);
    for (int k = 0; k < 3; k++)
        sigaction(sigs[k], &sa, &prev_sa[k]);
}

void rc_cleanup_on_signals(void)
{
    install();
}

/* At the first output of this copy: when another copy's handler is in place
 * (the program asked for the clean-up), chain to it. */
static void join_cleanup(void)
{
    if (__atomic_load_n(&installed, __ATOMIC_ACQUIRE))
        return;
    struct sigaction cur;
    if (sigaction(SIGINT, NULL, &cur) == 0 && cur.sa_handler != SIG_DFL &&
        cur.sa_handler != SIG_IGN && cur.sa_handler != on_signal)
        install();
}

/* ---- output files -------------------------------------------------------- */

struct rc_out {
    char *path, *tmp;
    int fd, flags, slot;
    int err_no;   /* first write error (errno), kept for the message */
    int synced;   /* rc_out_sync done: fp and fd closed, only the rename left
                    * (1), or failed (-1) */
    int recycled; /* the old file, moved to tmp, is written over */
    off_t old_size;
    FILE *fp;
};

void rc_set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || !errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

static ssize_t cookie_write(void *c, const char *buf, size_t n)
{
    rc_out *o = c;
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(o->fd, buf + done, n - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            if (!o->err_no)
                o->err_no = w < 0 ? errno : EIO;
            return done ? (ssize_t)done : -1;
        }
        done += (size_t)w;
    }
    return (ssize_t)done;
}

static int cookie_close(void *c)
{
    (void)c; /* the descriptor is closed by rc_out_commit / rc_out_abort */
    return 0;
}

/* PATH's folder ("." for a bare name) into buf. */
static void dir_of(const char *path, char *buf, size_t cap)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(buf, cap, ".");
    else if (slash == path)
        snprintf(buf, cap, "/");
    else
        snprintf(buf, cap, "%.*s", (int)(slash - path), path);
}

static void out_free(rc_out *o)
{
    registry_drop(o->slot);
    free(o->path);
    free(o->tmp);
    free(o);
}

/* The next temporary name for o->path: PATH.<pid>-<n>.part. */
static void tmp_name(rc_out *o, size_t cap, unsigned *counter)
{
    unsigned k = __atomic_fetch_add(counter, 1, __ATOMIC_RELAXED);
    snprintf(o->tmp, cap, "%s.%ld-%u.part", o->path, (long)getpid(), k);
}

/* RC_OUT_RECYCLE: the old file under o->path moved to o->tmp and opened for
 * writing over, when that is safe (rc_base.h); else o->fd stays -1. The
 * write lease, granted only when no other descriptor or mapping of the file
 * exists, is held across the rename, so no reader can open the old file in
 * between; once it has left the final name only our temporary's name reaches
 * it. */
static void recycle_old(rc_out *o)
{
    int fd = open(o->path, O_WRONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    struct stat st, moved;
    if (fd < 0) {
        if (errno != ENOENT) /* a symlink, a file we cannot write... */
            (void)unlink(o->path);
        return;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1 || st.st_uid != geteuid() ||
        !(st.st_mode & S_IWUSR) || fcntl(fd, F_SETLEASE, F_WRLCK) != 0) {
        close(fd);
        (void)unlink(o->path); /* withdrawn all the same; its readers keep it */
        return;
    }
    o->slot = registry_add(o->tmp); /* before the name exists, as below */
    int ok = renameat2(AT_FDCWD, o->path, AT_FDCWD, o->tmp, RENAME_NOREPLACE) == 0;
    if (ok &&
        (lstat(o->tmp, &moved) != 0 || moved.st_dev != st.st_dev || moved.st_ino != st.st_ino)) {
        /* not the file we hold (another process renamed one into its
         * place meanwhile: the lease stops openers, not renames): put it back */
        (void)renameat2(AT_FDCWD, o->tmp, AT_FDCWD, o->path, RENAME_NOREPLACE);
        ok = 0;
    }
    (void)fcntl(fd, F_SETLEASE, F_UNLCK);
    if (!ok) {
        registry_drop(o->slot);
        o->slot = -1;
        close(fd);
        (void)unlink(o->path);
        return;
    }
    o->fd = fd;
    o->recycled = 1;
    o->old_size = st.st_size;
}

int rc_out_recycled(const rc_out *o)
{
    return o && o->recycled;
}

rc_out *rc_out_open(const char *path, int flags, char *err, size_t errlen)
{
    static unsigned counter;
    struct stat st;
    if (!path || !*path) {
        rc_set_err(err, errlen, "empty output path");
        return NULL;
    }
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        rc_set_err(err, errlen, "%s: cannot write: %s", path, strerror(EISDIR));
        errno = EISDIR;
        return NULL;
    }
    join_cleanup();
    size_t n = strlen(path);
    rc_out *o = calloc(1, sizeof *o);
    if (!o || n + 40 > RC_PATH_MAX) {
        free(o);
        rc_set_err(err, errlen, "%.200s: cannot write: %s", path,
                   strerror(o ? ENAMETOOLONG : ENOMEM));
        return NULL;
    }
    o->fd = -1;
    o->slot = -1;
    o->flags = flags;
    o->path = strdup(path);
    o->tmp = malloc(n + 40);
    if (!o->path || !o->tmp) {
        out_free(o);
        rc_set_err(err, errlen, "%s: out of memory", path);
        return NULL;
    }
    if (flags & RC_OUT_RECYCLE) {
        tmp_name(o, n + 40, &counter);
        recycle_old(o);
    }
    for (int tries = 0; tries < 100 && o->fd < 0; tries++) {
        tmp_name(o, n + 40, &counter);
        /* claim the slot before the file exists: a signal in between then
         * finds at worst a name that is not there yet */
        o->slot = registry_add(o->tmp);
        o->fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (o->fd < 0) {
            int e = errno;
            registry_drop(o->slot);
            o->slot = -1;
            if (e != EEXIST) {
                rc_set_err(err, errlen, "%s: cannot create: %s", o->tmp, strerror(e));
                out_free(o);
                errno = e;
                return NULL;
            }
        }
    }
    if (o->fd < 0) {
        rc_set_err(err, errlen, "%s: cannot create a temporary beside it: %s", path,
                   strerror(EEXIST));
        out_free(o);
        return NULL;
    }
    cookie_io_functions_t io = {NULL, cookie_write, NULL, cookie_close};
    o->fp = fopencookie(o, "w", io);
    if (!o->fp) {
        rc_set_err(err, errlen, "%s: out of memory", path);
        rc_out_abort(o);
        return NULL;
    }
    return o;
}

FILE *rc_out_fp(rc_out *o)
{
    return o->fp;
}
const char *rc_out_tmp(const rc_out *o)
{
    return o->tmp;
}
const char *rc_out_path(const rc_out *o)
{
    return o->path;
}
int rc_out_errno(const rc_out *o)
{
    return o ? o->err_no : 0;
}

void rc_out_fail(rc_out *o, int errnum)
{
    if (o && !o->err_no)
        o->err_no = errnum ? errnum : EIO;
}

void rc_out_abort(rc_out *o)
{
    if (!o)
        return;
    if (o->fp)
        fclose(o->fp);
    if (o->fd >= 0)
        close(o->fd);
    unlink(o->tmp);
    out_free(o);
}

int rc_out_sync(rc_out *o, char *err, size_t errlen)
{
    if (o->synced > 0)
        return 0;
    if (o->synced < 0) { /* failed before: closed already */
        rc_set_err(err, errlen, "%s: cannot write: %s", o->path, strerror(EIO));
        errno = EIO;
        return -1;
    }
    const char *what = "cannot write";
    int e = 0;
    if (fflush(o->fp) != 0 || ferror(o->fp))
        e = o->err_no ? o->err_no : EIO;
    else if (o->err_no)
        e = o->err_no;
    fclose(o->fp); /* the cookie: nothing left to write */
    o->fp = NULL;
    if (!e && o->recycled) { /* the old file's bytes past the new end */
        off_t end = lseek(o->fd, 0, SEEK_CUR);
        if (end < 0 || (end < o->old_size && ftruncate(o->fd, end) != 0)) {
            e = errno;
            what = "cannot cut to its length";
        }
    }
    if (!e && !(o->flags & RC_OUT_NOSYNC) && fsync(o->fd) != 0) {
        e = errno;
        what = "cannot sync";
    }
    if (close(o->fd) != 0 && !e) {
        e = errno;
        what = "cannot close";
    }
    o->fd = -1;
    if (e) {
        rc_set_err(err, errlen, "%s: %s: %s", o->path, what, strerror(e));
        o->synced = -1;
        errno = e;
        return -1;
    }
    o->synced = 1;
    return 0;
}

/* The folder of PATH synced, so that its renames are durable (not every
 * file system can, which is not an error of ours). */
static void sync_dir_of(const char *path)
{
    char dir[RC_PATH_MAX];
    dir_of(path, dir, sizeof dir);
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
}

void rc_out_writeback(rc_out *o)
{
    if (!o || o->synced || (o->flags & RC_OUT_NOSYNC))
        return;
    if (fflush(o->fp) == 0) /* a failure: kept for rc_out_sync */
        (void)sync_file_range(o->fd, 0, 0, SYNC_FILE_RANGE_WRITE);
}

/* The file under PATH's final name, held open (or -1) so that the rename
 * over it does not free its blocks: closed once the set is committed, it
 * is freed then, outside the set's syncs (on a file system mounted with
 * discard, the journal commit that frees 5 MB waits for the discard). */
static int hold_old(const char *path)
{
    int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    struct stat st;
    if (fd >= 0 && (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))) {
        close(fd);
        fd = -1;
    }
    return fd;
}

static int rename_into_place(rc_out *o, char *err, size_t errlen)
{
    if (rename(o->tmp, o->path) == 0)
        return 0;
    int e = errno;
    rc_set_err(err, errlen, "%s: cannot rename into place: %s", o->path, strerror(e));
    errno = e;
    return -1;
}

enum { SET_MAX = 16 };

int rc_out_commit_set(rc_out *const *o, int n, rc_out *marker, char *err, size_t errlen)
{
    rc_out *all[SET_MAX + 1];
    int old[SET_MAX + 1], m = 0, bad = -1, sync = 0, e = 0;
    for (int i = 0; i < n; i++)
        all[m < SET_MAX ? m++ : m - 1] = o[i];
    if (marker)
        all[m++] = marker;
    if (n > SET_MAX) { /* a caller's bug: refused whole */
        for (int i = 0; i < n; i++)
            rc_out_abort(o[i]);
        rc_out_abort(marker);
        rc_set_err(err, errlen, "%d files in one set, at most %d", n, SET_MAX);
        errno = EINVAL;
        return -1;
    }
    for (int i = 0; i < m; i++)
        rc_out_writeback(all[i]);
    for (int i = 0; i < m && bad < 0; i++)
        if (rc_out_sync(all[i], err, errlen) != 0)
            bad = 0, e = errno; /* nothing renamed */
    for (int i = 0; i < m; i++) {
        old[i] = bad < 0 ? hold_old(all[i]->path) : -1;
        sync |= !(all[i]->flags & RC_OUT_NOSYNC);
    }
    /* the files, then (once their renames are durable) the marker */
    for (int i = 0; i < m && bad < 0; i++) {
        if (marker && i == m - 1 && i > 0 && sync)
            sync_dir_of(all[0]->path);
        if (rename_into_place(all[i], err, errlen) != 0)
            bad = i, e = errno;
    }
    if (sync && bad != 0 && m > 0)
        sync_dir_of(all[0]->path); /* the renames that were done, even on a failure */
    for (int i = 0; i < m; i++) {
        if (bad >= 0 && i >= bad)
            rc_out_abort(all[i]);
        else
            out_free(all[i]);
        if (old[i] >= 0)
            close(old[i]);
    }
    errno = e;
    return bad < 0 ? 0 : -1;
}

int rc_out_commit(rc_out *o, char *err, size_t errlen)
{
    return rc_out_commit_set(&o, 1, NULL, err, errlen);
}

int rc_out_write_file(const char *path, const void *data, size_t n, int flags, char *err,
                      size_t errlen)
{
    rc_out *o = rc_out_open(path, flags, err, errlen);
    if (!o)
        return -1;
    if (n)
        fwrite(data, 1, n, o->fp);
    return rc_out_commit(o, err, errlen);
}

int rc_out_has_temporary(const char *path)
{
    char dir[RC_PATH_MAX];
    dir_of(path, dir, sizeof dir);
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    size_t nb = strlen(base);
    DIR *dp = opendir(dir);
    if (!dp)
        return 0;
    int found = 0;
    struct dirent *de;
    while (!found && (de = readdir(dp))) {
        size_t n = strlen(de->d_name);
        found = n > nb + 6 && !strncmp(de->d_name, base, nb) && de->d_name[nb] == '.' &&
                !strcmp(de->d_name + n - 5, ".part");
    }
    closedir(dp);
    return found;
}

/* ---- folders ------------------------------------------------------------- */

int rc_mkdir_p(const char *path, char *err, size_t errlen)
{
    char buf[RC_PATH_MAX];
    size_t n = path ? strlen(path) : 0;
    if (n == 0 || n >= sizeof buf) {
        rc_set_err(err, errlen, "%.200s: cannot create the folder: %s", path ? path : "",
                   strerror(n ? ENAMETOOLONG : ENOENT));
        return -1;
    }
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
            rc_set_err(err, errlen, "%s: cannot create the folder: %s", buf, strerror(errno));
            return -1;
        }
        buf[i] = c;
    }
    struct stat st;
    int e = stat(path, &st) != 0 ? errno : !S_ISDIR(st.st_mode) ? ENOTDIR : 0;
    if (e) {
        rc_set_err(err, errlen, "%s: cannot create the folder: %s", path, strerror(e));
        errno = e;
        return -1;
    }
    return 0;
}

static int same_inode(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

int rc_same_file(const char *a, const char *b)
{
    if (!a || !b)
        return 0;
    if (same_inode(a, b))
        return 1;
    /* not both there yet: the same last component in the same folder */
    const char *na = strrchr(a, '/'), *nb = strrchr(b, '/');
    na = na ? na + 1 : a;
    nb = nb ? nb + 1 : b;
    if (!*na || strcmp(na, nb) != 0)
        return 0;
    char da[RC_PATH_MAX], db[RC_PATH_MAX];
    dir_of(a, da, sizeof da);
    dir_of(b, db, sizeof db);
    return same_inode(da, db);
}

const char *rc_folder_name(const char *name, char *buf, size_t cap)
{
    size_t n = 0;
    for (const char *c = name ? name : ""; *c && n + 1 < cap && n < 200; c++) {
        int ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
                 *c == '-' || *c == '_' || (*c == '.' && n > 0);
        buf[n++] = ok ? *c : '_';
    }
    if (n == 0 && cap > 1)
        buf[n++] = '_';
    if (cap)
        buf[n] = '\0';
    return buf;
}

int rc_lock_dir(const char *dir, const char *who, char *err, size_t errlen)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        rc_set_err(err, errlen, "%s: cannot open the folder to lock it: %s", dir, strerror(errno));
        return -1;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) == 0)
        return fd;
    if (errno == EWOULDBLOCK) {
        fprintf(stderr, "%s: waiting for another process using %s\n", who, dir);
        int r;
        while ((r = flock(fd, LOCK_EX)) != 0 && errno == EINTR)
            ;
        if (r == 0)
            return fd;
    }
    rc_set_err(err, errlen, "%s: cannot lock the folder: %s", dir, strerror(errno));
    close(fd);
    return -1;
}
