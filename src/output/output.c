/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#endif


/* errno of the last failed rc_out_* call in this thread (0: none) */
static _Thread_local int last_errno;

static int fail(int err)
{
    last_errno = err;
    return -1;
}

const char *rc_out_last_error(void)
{
    if (last_errno == ENOMEM) return "out of memory";
    return last_errno ? strerror(last_errno) : "";
}

int rc_out_nomem(void)
{
    return fail(ENOMEM);
}

rc_status rc_out_last_status(void)
{
    return last_errno == ENOMEM ? RC_ERR_NOMEM : RC_ERR_IO;
}

int rc_out_mkdirs(const char *dir)
{
    char p[4096];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            if (mkdir(p, 0777) != 0 && errno != EEXIST) return fail(errno);
            *s = '/';
        }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return fail(errno);
    return 0;
}

int rc_out_open(rc_outfile *o, const char *dir, const char *name)
{
    memset(o, 0, sizeof o[0]);
    snprintf(o->path, sizeof o->path, "%s/%s", dir, name);
    snprintf(o->tmp, sizeof o->tmp, "%s/.%s.XXXXXX", dir, name);
    int fd = mkstemp(o->tmp);
    if (fd < 0) return fail(errno);
    fchmod(fd, 0644);
    o->f = fdopen(fd, "w");
    if (!o->f) {
        int e = errno;
        close(fd);
        unlink(o->tmp);
        return fail(e);
    }
    return 0;
}

/* The staging trees of the output directories being written: a file
 * committed below one is synced with the whole tree by rc_outdir_commit
 * (sync_tree, before the tree is swapped in), not on its own; an fsync per
 * file made ext4 commit its journal once per file. */
enum { MAX_STAGING = 8 };
static pthread_mutex_t staging_lock = PTHREAD_MUTEX_INITIALIZER;
static const char *staging_dirs[MAX_STAGING];

static void staging_set(const char *dir, bool on)
{
    pthread_mutex_lock(&staging_lock);
    for (int i = 0; i < MAX_STAGING; i++)
        if (on ? !staging_dirs[i] : staging_dirs[i] == dir) {
            staging_dirs[i] = on ? dir : NULL;
            break;
        }
    pthread_mutex_unlock(&staging_lock);
}

static bool below_staging(const char *path)
{
    bool below = false;
    pthread_mutex_lock(&staging_lock);
    for (int i = 0; i < MAX_STAGING && !below; i++)
        if (staging_dirs[i]) {
            size_t n = strlen(staging_dirs[i]);
            below = n > 0 && !strncmp(path, staging_dirs[i], n) && path[n] == '/';
        }
    pthread_mutex_unlock(&staging_lock);
    return below;
}

int rc_out_commit(rc_outfile *o)
{
    int err = 0;
    if (fflush(o->f) != 0 || ferror(o->f)) err = errno ? errno : EIO;
    if (!err && !below_staging(o->path) && fsync(fileno(o->f)) != 0) err = errno;
    if (fclose(o->f) != 0 && !err) err = errno;
    o->f = NULL;
    if (!err && rename(o->tmp, o->path) != 0) err = errno;
    if (err) {
        unlink(o->tmp);
        return fail(err);
    }
    return 0;
}

void rc_out_abort(rc_outfile *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    unlink(o->tmp);
}

/* ---- all-or-nothing output directories (see output.h) ---- */

struct rc_outdir {
    int lock_fd;
    char dir[4096];        /* as given, without trailing slashes */
    char parent[4096];
    char name[256];
    char staging[4096];
    bool synced;           /* rc_outdir_sync done, nothing written since */
};

struct dirent64_ {
    uint64_t d_ino;
    int64_t d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[];
};

static bool dot_or_dotdot(const char *s) { return s[0] == '.' && (!s[1] || (s[1] == '.' && !s[2])); }

/* Remove name (a file or a tree) under directory fd parent_fd, with system
 * calls only: async-signal-safe. */
static void remove_tree_at(int parent_fd, const char *name, int depth)
{
    if (unlinkat(parent_fd, name, 0) == 0 || errno == ENOENT || depth > 16) return;
    int fd = openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    char buf[4096] __attribute__((aligned(8)));
    for (int pass = 0; pass < 8; pass++) {   /* again until empty: deleting while reading may skip */
        int removed = 0;
        lseek(fd, 0, SEEK_SET);
        long nread;
        while ((nread = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0)
            for (long off = 0; off < nread;) {
                struct dirent64_ *d = (struct dirent64_ *)(buf + off);
                if (!dot_or_dotdot(d->d_name)) { remove_tree_at(fd, d->d_name, depth + 1); removed++; }
                off += d->d_reclen;
            }
        if (!removed) break;
    }
    close(fd);
    unlinkat(parent_fd, name, AT_REMOVEDIR);
}

/* The descriptors of a tree's files and directories, fsynced together: each
 * fsync of a file whose journal transaction is already committed still
 * waits for a flush of the disk's cache (about 3-4 ms each here, 22 in a
 * row 60-80 ms for a sweep's directory), and flushes asked for at the same
 * time are served together (22 on as many threads: 2-6 ms). */
enum { SYNC_BATCH = 64 };

typedef struct {
    int fd[SYNC_BATCH];
    int n;
    bool quiet0;       /* fd[0]'s failure not reported (the lock file's, as before) */
    atomic_int next;
    atomic_int err;
} sync_batch;

static void *sync_worker(void *arg)
{
    sync_batch *b = arg;
    for (int i; (i = atomic_fetch_add(&b->next, 1)) < b->n;)
        if (fsync(b->fd[i]) != 0 && !(i == 0 && b->quiet0)) {
            int zero = 0;
            atomic_compare_exchange_strong(&b->err, &zero, errno);
        }
    return NULL;
}

/* fsync the batch's descriptors at once (on a thread each, on this thread
 * alone if none can be started), close them; 0 or the first errno. */
static int sync_flush(sync_batch *b)
{
    atomic_init(&b->next, 0);
    pthread_t th[SYNC_BATCH];
    pthread_attr_t at;
    bool have_at = pthread_attr_init(&at) == 0;
    /* a system call each: little stack (the static TLS, OpenBLAS's 60 KiB, is on it too) */
    bool small = have_at && pthread_attr_setstacksize(&at, 1 << 18) == 0;
    int nt = 0;
    while (nt + 1 < b->n && (pthread_create(&th[nt], small ? &at : NULL, sync_worker, b) == 0 ||
                             (small && pthread_create(&th[nt], NULL, sync_worker, b) == 0)))
        nt++;
    if (have_at) pthread_attr_destroy(&at);
    sync_worker(b);
    for (int i = 0; i < nt; i++) pthread_join(th[i], NULL);
    for (int i = 0; i < b->n; i++) close(b->fd[i]);
    b->n = 0;
    b->quiet0 = false;
    return atomic_load(&b->err);
}

static int sync_add(sync_batch *b, int fd)
{
    b->fd[b->n++] = fd;
    return b->n == SYNC_BATCH ? sync_flush(b) : 0;
}

/* Every file and directory under fd (then fd itself) into the batch; fd
 * is the batch's from then on. 0 or an errno. */
static int sync_collect(sync_batch *b, int fd, int depth)
{
    char buf[4096] __attribute__((aligned(8)));
    long nread;
    int err = 0;
    while (!err && (nread = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0)
        for (long off = 0; off < nread && !err;) {
            struct dirent64_ *d = (struct dirent64_ *)(buf + off);
            off += d->d_reclen;
            if (dot_or_dotdot(d->d_name)) continue;
            int c = openat(fd, d->d_name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
            if (c < 0) { err = errno; break; }
            struct stat st;
            if (fstat(c, &st) == 0 && S_ISDIR(st.st_mode) && depth < 16) err = sync_collect(b, c, depth + 1);
            else err = sync_add(b, c);
        }
    if (nread < 0 && !err) err = errno;
    int e = sync_add(b, fd);
    return err ? err : e;
}

/* fsync every file and directory under fd (then fd itself) and, when it is
 * open, the file `also`, whose failure is not reported: all at once (both
 * stay open); 0 or an errno. */
static int sync_tree(int fd, int also)
{
    sync_batch b = { .n = 0 };
    atomic_init(&b.err, 0);
    int top = dup(fd);
    if (top < 0) return errno;
    int other = also >= 0 ? dup(also) : -1;
    if (other >= 0) {
        b.fd[b.n++] = other;
        b.quiet0 = true;
    }
    int err = sync_collect(&b, top, 0);
    int e = sync_flush(&b);
    return err ? err : e;
}

static int io_error(char *why, size_t n, const char *what, const char *path, int err)
{
    snprintf(why, n, "%s %s: %s", what, path, strerror(err));
    last_errno = err;
    return RC_ERR_IO;
}

/* DIR split into parent and name; false for names that cannot be replaced. */
static bool split_dir(rc_outdir *o, const char *dir)
{
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    size_t l = strlen(o->dir);
    while (l > 1 && o->dir[l - 1] == '/') o->dir[--l] = 0;
    const char *slash = strrchr(o->dir, '/');
    const char *name = slash ? slash + 1 : o->dir;
    if (!name[0] || dot_or_dotdot(name) || strlen(name) + 32 > sizeof o->name) return false;
    snprintf(o->name, sizeof o->name, "%s", name);
    if (!slash) snprintf(o->parent, sizeof o->parent, ".");
    else if (slash == o->dir) snprintf(o->parent, sizeof o->parent, "/");
    else snprintf(o->parent, sizeof o->parent, "%.*s", (int)(slash - o->dir), o->dir);
    return true;
}

/* Remove what a killed run left beside DIR: staging trees, and put back a
 * previous result that the fallback swap had moved away. */
static void clear_leftovers(const rc_outdir *o)
{
    int pfd = open(o->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0) return;
    char staging[300], old[300];
    snprintf(staging, sizeof staging, ".%s.staging-", o->name);
    snprintf(old, sizeof old, ".%s.old-", o->name);
    char buf[4096] __attribute__((aligned(8)));
    long nread;
    struct stat st;
    bool have_dir = stat(o->dir, &st) == 0;
    while ((nread = syscall(SYS_getdents64, pfd, buf, sizeof buf)) > 0)
        for (long off = 0; off < nread;) {
            struct dirent64_ *d = (struct dirent64_ *)(buf + off);
            off += d->d_reclen;
            if (!strncmp(d->d_name, staging, strlen(staging))) remove_tree_at(pfd, d->d_name, 0);
            else if (!strncmp(d->d_name, old, strlen(old))) {
                if (!have_dir && renameat(pfd, d->d_name, AT_FDCWD, o->dir) == 0) have_dir = true;
                else remove_tree_at(pfd, d->d_name, 0);
            }
        }
    close(pfd);
}

/* The lock file records the device and inode of the DIR the last commit
 * swapped in: an existing DIR is replaced only when it is that one (a
 * previous result) or empty, never a directory of someone else's files. */
static void record_owner(const rc_outdir *o)
{
    /* before the swap: both the current DIR and the staging tree (which keeps
     * its inode when renamed to DIR), so that a kill at any point of the swap
     * leaves a DIR the next run recognises */
    struct stat cur, next;
    char text[128];
    int len = 0;
    if (stat(o->staging, &next) == 0)
        len += snprintf(text + len, sizeof text - (size_t)len, "%llu %llu\n", (unsigned long long)next.st_dev,
                        (unsigned long long)next.st_ino);
    if (lstat(o->dir, &cur) == 0)
        len += snprintf(text + len, sizeof text - (size_t)len, "%llu %llu\n", (unsigned long long)cur.st_dev,
                        (unsigned long long)cur.st_ino);
    /* the new lines first, then cut what is left of the old ones: a kill in
     * between leaves both DIRs named (truncating first left an empty lock
     * file for the next run, which then refused DIR; outdir-fit, loaded) */
    if (pwrite(o->lock_fd, text, (size_t)len, 0) == len) ftruncate(o->lock_fd, len); /* synced with the tree */
}

static bool owned(const rc_outdir *o, const struct stat *st)
{
    char text[128] = "";
    ssize_t len = pread(o->lock_fd, text, sizeof text - 1, 0);
    if (len <= 0) return false;
    text[len] = 0;
    unsigned long long dev, ino;
    int used;
    for (const char *p = text; sscanf(p, "%llu %llu%n", &dev, &ino, &used) == 2; p += used)
        if (dev == (unsigned long long)st->st_dev && ino == (unsigned long long)st->st_ino) return true;
    return false;
}

static rc_status check_replaceable(const rc_outdir *o, char *why, size_t n)
{
    struct stat st;
    if (lstat(o->dir, &st) != 0) return errno == ENOENT ? RC_OK : io_error(why, n, "cannot read", o->dir, errno);
    if (!S_ISDIR(st.st_mode)) {
        snprintf(why, n, "%s exists and is not a directory", o->dir);
        return RC_ERR_IO;
    }
    if (owned(o, &st)) return RC_OK;
    int fd = open(o->dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return io_error(why, n, "cannot read", o->dir, errno);
    char buf[4096] __attribute__((aligned(8)));
    long nread = syscall(SYS_getdents64, fd, buf, sizeof buf);
    bool empty = true;
    for (long off = 0; off < nread;) {
        struct dirent64_ *d = (struct dirent64_ *)(buf + off);
        off += d->d_reclen;
        if (!dot_or_dotdot(d->d_name)) empty = false;
    }
    close(fd);
    if (empty) return RC_OK;
    snprintf(why, n, "%s exists and is not the output of an earlier run (its lock file %s/.%s.lock does not name "
             "it): it would be replaced as a whole; choose a new directory or remove it", o->dir, o->parent, o->name);
    return RC_ERR_IO;
}

rc_status rc_outdir_begin(const char *dir, rc_outdir **out, char *why, size_t n)
{
    *out = NULL;
    rc_outdir *o = calloc(1, sizeof *o);
    if (!o) return RC_ERR_NOMEM;
    o->lock_fd = -1;
    rc_status st = RC_OK;
    char lock[4400];
    if (!split_dir(o, dir)) {
        snprintf(why, n, "%s: expected a directory name to write (not '.', '..' or '/')", dir);
        st = RC_ERR_IO;
    } else if (rc_out_mkdirs(o->parent) != 0) {
        st = io_error(why, n, "cannot create", o->parent, last_errno);
    } else {
        snprintf(lock, sizeof lock, "%s/.%s.lock", o->parent, o->name);
        o->lock_fd = open(lock, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (o->lock_fd < 0) st = io_error(why, n, "cannot create", lock, errno);
        else if (flock(o->lock_fd, LOCK_EX | LOCK_NB) != 0) {
            if (errno == EWOULDBLOCK)
                snprintf(why, n, "%s is being written by another ridecomfort run (it holds the lock %s): "
                         "wait for it to finish or choose another directory", o->dir, lock);
            else io_error(why, n, "cannot lock", lock, errno);
            st = RC_ERR_IO;
        }
    }
    if (st == RC_OK) {
        clear_leftovers(o);
        st = check_replaceable(o, why, n);
    }
    if (st == RC_OK) {
        snprintf(o->staging, sizeof o->staging, "%s/.%s.staging-XXXXXX", o->parent, o->name);
        if (!mkdtemp(o->staging)) { st = io_error(why, n, "cannot create a staging directory in", o->parent, errno); o->staging[0] = 0; }
        else {
            chmod(o->staging, 0755);
            staging_set(o->staging, true);
        }
    }
    if (st != RC_OK) {
        rc_outdir_abort(o);
        return st;
    }
    *out = o;
    return RC_OK;
}

const char *rc_outdir_path(const rc_outdir *o) { return o->staging; }

/* Swap the staging tree in for DIR; afterwards o->staging names the previous
 * result (or nothing). 0 or an errno. */
static int swap_in(rc_outdir *o)
{
    struct stat st;
    if (lstat(o->dir, &st) != 0) return rename(o->staging, o->dir) == 0 ? 0 : errno;
    if (syscall(SYS_renameat2, AT_FDCWD, o->staging, AT_FDCWD, o->dir, RENAME_EXCHANGE) == 0) return 0;
    if (errno != EINVAL && errno != ENOSYS) return errno;
    /* no exchange on this file system: move DIR away, move staging in */
    char old[4400];
    snprintf(old, sizeof old, "%s/.%s.old-XXXXXX", o->parent, o->name);
    if (!mkdtemp(old)) return errno;
    if (rename(o->dir, old) != 0) { int e = errno; rmdir(old); return e; }
    if (rename(o->staging, o->dir) != 0) { int e = errno; rename(old, o->dir); return e; }
    snprintf(o->staging, sizeof o->staging, "%s", old);
    return 0;
}

/* The owner lines written (record_owner), then the staging tree and the
 * lock file synced together. */
static int sync_staging(rc_outdir *o)
{
    record_owner(o);
    int fd = open(o->staging, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int err = fd < 0 ? errno : sync_tree(fd, o->lock_fd);
    if (fd >= 0) close(fd);
    o->synced = !err;
    return err;
}

rc_status rc_outdir_sync(rc_outdir *o, char *why, size_t n)
{
    int err = sync_staging(o);
    return err ? io_error(why, n, "cannot write", o->dir, err) : RC_OK;
}

rc_status rc_outdir_commit(rc_outdir *o, char *why, size_t n)
{
    staging_set(o->staging, false); /* complete: synced as a whole */
    int err = o->synced ? 0 : sync_staging(o);
    if (!err) err = swap_in(o);
    if (err) {
        rc_status st = io_error(why, n, "cannot write", o->dir, err);
        rc_outdir_abort(o);
        return st;
    }
    int pfd = open(o->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd >= 0) {
        if (fsync(pfd) != 0) err = errno;
        close(pfd);
    }
    rc_status st = err ? io_error(why, n, "cannot sync", o->parent, err) : RC_OK;
    rc_outdir_abort(o); /* removes the previous result, unlocks */
    return st;
}

void rc_outdir_abort_signal_safe(rc_outdir *o)
{
    if (o && o->staging[0]) remove_tree_at(AT_FDCWD, o->staging, 0);
}

void rc_outdir_abort(rc_outdir *o)
{
    if (!o) return;
    staging_set(o->staging, false);
    rc_outdir_abort_signal_safe(o);
    if (o->lock_fd >= 0) close(o->lock_fd);
    free(o);
}
