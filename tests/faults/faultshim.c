/* faultshim.c - LD_PRELOAD fault injection for the output tests
 * (tests/faults/faults.sh): makes the disk fill up or fail.
 *
 *   RC_FAULT_WRITE_AFTER=N  writes to regular files succeed for N bytes in
 *                           all, then fail with RC_FAULT_ERRNO (default
 *                           ENOSPC; "EIO" for an I/O error)
 *   RC_FAULT_FSYNC=1        every fsync/fdatasync of a regular file fails (EIO)
 *
 * Only regular files are touched, so stderr and pipes keep working. The
 * program's own writes (rc_base's stream, libavformat, cairo through our
 * stream) all end in write(2), which this interposes. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long long budget = -1; /* bytes left; -1: no limit */
static int fault_errno = ENOSPC;
static int fail_fsync;
static int ready;

static void setup(void)
{
    if (ready)
        return;
    const char *a = getenv("RC_FAULT_WRITE_AFTER");
    if (a && *a)
        budget = atoll(a);
    const char *e = getenv("RC_FAULT_ERRNO");
    if (e && !strcmp(e, "EIO"))
        fault_errno = EIO;
    const char *f = getenv("RC_FAULT_FSYNC");
    fail_fsync = f && *f == '1';
    ready = 1;
}

static int regular(int fd)
{
    struct stat st;
    return fd > 2 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
}

/* How much of n may be written now: n, a short count, or -1 (errno set). */
static ssize_t allow(int fd, size_t n)
{
    setup();
    if (budget < 0 || !regular(fd))
        return (ssize_t)n;
    if (budget == 0) {
        errno = fault_errno;
        return -1;
    }
    size_t k = (unsigned long long)budget < n ? (size_t)budget : n;
    budget -= (long long)k;
    return (ssize_t)k;
}

ssize_t write(int fd, const void *buf, size_t n)
{
    static ssize_t (*real)(int, const void *, size_t);
    if (!real)
        real = (ssize_t(*)(int, const void *, size_t))dlsym(RTLD_NEXT, "write");
    ssize_t k = allow(fd, n);
    return k < 0 ? -1 : real(fd, buf, (size_t)k);
}

ssize_t pwrite(int fd, const void *buf, size_t n, off_t off)
{
    static ssize_t (*real)(int, const void *, size_t, off_t);
    if (!real)
        real = (ssize_t(*)(int, const void *, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
    ssize_t k = allow(fd, n);
    return k < 0 ? -1 : real(fd, buf, (size_t)k, off);
}

ssize_t writev(int fd, const struct iovec *iov, int cnt)
{
    static ssize_t (*real)(int, const struct iovec *, int);
    if (!real)
        real = (ssize_t(*)(int, const struct iovec *, int))dlsym(RTLD_NEXT, "writev");
    size_t n = 0;
    for (int i = 0; i < cnt; i++)
        n += iov[i].iov_len;
    ssize_t k = allow(fd, n);
    if (k < 0)
        return -1;
    if ((size_t)k == n)
        return real(fd, iov, cnt);
    /* a short write: the first k bytes only */
    struct iovec part[64];
    int m = 0;
    size_t left = (size_t)k;
    for (int i = 0; i < cnt && m < 64 && left; i++, m++) {
        part[m] = iov[i];
        if (part[m].iov_len > left)
            part[m].iov_len = left;
        left -= part[m].iov_len;
    }
    return m ? real(fd, part, m) : 0;
}

static int fsync_common(int fd, const char *name)
{
    setup();
    if (fail_fsync && regular(fd)) {
        errno = EIO;
        return -1;
    }
    int (*real)(int) = (int (*)(int))dlsym(RTLD_NEXT, name);
    return real(fd);
}

int fsync(int fd)
{
    return fsync_common(fd, "fsync");
}
int fdatasync(int fd)
{
    return fsync_common(fd, "fdatasync");
}
