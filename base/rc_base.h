/* rc_base.h - output files, folders, locks and signals, shared by the engine,
 * render, reports and the CLI (library rc_base: the C library only).
 *
 * Every file the program writes goes through rc_out: a temporary is created
 * beside the final name with O_CREAT | O_EXCL | O_NOFOLLOW (so a planted
 * symlink or file is never written through), every write, the flush, the
 * fsync and the close are checked, and only then is it renamed into place;
 * on any failure, and on SIGINT / SIGTERM / SIGHUP once rc_cleanup_on_signals
 * has run, the temporary is removed. Nothing incomplete ever carries a final
 * name. Messages are "PATH: what failed: strerror(errno)". */
#ifndef RC_BASE_H
#define RC_BASE_H

#include <stddef.h>
#include <stdio.h>

typedef struct rc_out rc_out;

enum {
    /* A cache entry that its reader validates (a lost entry is only
     * recomputed): skip the fsyncs, which cost a disk flush per entry. */
    RC_OUT_NOSYNC = 1,
    /* A large output rewritten run after run (snapshots.rcs, history.csv),
     * whose old copy leaves its final name at once: when the old file under
     * PATH is a regular file of ours with one link that no process has open
     * (a write lease is granted), it is moved to the temporary's name and
     * written over, its blocks and cached pages reused, then cut to the new
     * length before its sync (freeing 5 MB and allocating 5 MB anew cost
     * more than the simulation that fills it); otherwise (a symlink,
     * hard-linked, someone else's, open elsewhere, a file system without
     * RENAME_NOREPLACE or leases) the old name is removed (its readers keep
     * their copy) and a new temporary made as usual. Either way the final
     * name is never a mixture, and a failed write leaves neither the old
     * file nor the new one. */
    RC_OUT_RECYCLE = 2,
};

/* Creates the temporary PATH.<pid>-<n>.part in PATH's folder. NULL with err
 * set when it cannot (missing or read-only folder, PATH is a folder...). */
rc_out *rc_out_open(const char *path, int flags, char *err, size_t errlen);
/* The buffered stream on the temporary; its writes' errors are kept and
 * reported, with their errno, by rc_out_commit. */
FILE *rc_out_fp(rc_out *o);
/* The temporary's name, for a library that writes by name (libavformat):
 * the file exists already, so that library must not create it. */
const char *rc_out_tmp(const rc_out *o);
/* Records an error that a library reported while writing the temporary;
 * rc_out_commit then fails with it. */
void rc_out_fail(rc_out *o, int errnum);
/* The final name; the first write error's errno, or 0 (NULL: 0). */
const char *rc_out_path(const rc_out *o);
int rc_out_errno(const rc_out *o);
/* 1 when O writes over the old file's blocks (RC_OUT_RECYCLE took it). */
int rc_out_recycled(const rc_out *o);
/* Flush, fsync, close and rename into place (then fsync the folder). Frees
 * O. Returns 0, or -1 with err set and the temporary removed. */
int rc_out_commit(rc_out *o, char *err, size_t errlen);
/* The first half of rc_out_commit, on any one thread: flush, check every
 * write, fsync and close the temporary, which keeps its temporary name.
 * Done once (again: 0). Returns 0, or -1 with err set; either way O is then
 * for rc_out_commit(_group) or rc_out_abort. */
int rc_out_sync(rc_out *o, char *err, size_t errlen);
/* Starts writing the temporary's bytes to the disk without waiting (Linux's
 * sync_file_range; a hint with no error of its own: rc_out_sync checks), so
 * that syncs which follow find the blocks allocated and in flight and share
 * one journal commit. Any one thread; not after rc_out_sync (then nothing). */
void rc_out_writeback(rc_out *o);
/* Commits the N outputs O[0..n) of one folder as a set, then MARKER (NULL:
 * none), the file whose name says the set is complete: every temporary is
 * synced (rc_out_sync, unless done already, perhaps by another thread side
 * by side), then the N renamed into place and the folder synced, and only
 * then MARKER renamed and the folder synced again (rc_out_writeback of all
 * first, so that their syncs share the journal's commits). So N + 1 files cost
 * their file syncs, which share the journal commits, and two folder syncs,
 * and the marker never names a file before the set is durable. At most 16
 * files. Frees them all. Returns 0, or -1 with err set: when a sync fails
 * nothing is renamed; when a rename fails, the files from that one on (and
 * the marker) are not renamed. The temporaries not renamed are removed. */
int rc_out_commit_set(rc_out *const *o, int n, rc_out *marker, char *err, size_t errlen);
/* Removes the temporary and frees O (NULL is fine). */
void rc_out_abort(rc_out *o);
/* 1 when a temporary of PATH (PATH.*.part) is there: for the tests. */
int rc_out_has_temporary(const char *path);
/* The whole of DATA as PATH, through rc_out. */
int rc_out_write_file(const char *path, const void *data, size_t n, int flags, char *err,
                      size_t errlen);

/* The message of the base functions: FMT into ERR (ERRLEN bytes, always
 * terminated); a NULL ERR or a zero ERRLEN is fine (no message). */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
void rc_set_err(char *err, size_t errlen, const char *fmt, ...);

/* mkdir -p: 0 when PATH is (now) a folder, else -1 with err set. */
int rc_mkdir_p(const char *path, char *err, size_t errlen);
/* 1 when A and B name the same file: the same device and inode, or, when
 * one is not there yet, the same last component in the same folder (device
 * and inode of the folders). Used to refuse an output that is an input. */
int rc_same_file(const char *a, const char *b);
/* NAME (a scene's or study's) made a single path component to use as a
 * folder name: every byte but letters, digits, '-', '_' and a '.' that is
 * not the first becomes '_' ("../../x" -> "_._.._x"), at most 200 bytes, never
 * empty. Returns buf. */
const char *rc_folder_name(const char *name, char *buf, size_t cap);

/* Takes an exclusive flock on the folder DIR (which must exist); when another
 * process holds it, prints "WHO: waiting for another process using DIR" and
 * waits. Returns the descriptor to close to release it, or -1 with err. */
int rc_lock_dir(const char *dir, const char *who, char *err, size_t errlen);

/* Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every live
 * temporary and exit with status 128 + the signal number (130 for SIGINT). */
void rc_cleanup_on_signals(void);

#endif
