/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int rc_out_mkdirs(const char *dir)
{
    char p[4096];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
            *s = '/';
        }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
    return 0;
}

int rc_out_open(rc_outfile *o, const char *dir, const char *name)
{
    memset(o, 0, sizeof o[0]);
    snprintf(o->path, sizeof o->path, "%s/%s", dir, name);
    snprintf(o->tmp, sizeof o->tmp, "%s/.%s.XXXXXX", dir, name);
    int fd = mkstemp(o->tmp);
    if (fd < 0) return -1;
    fchmod(fd, 0644);
    o->f = fdopen(fd, "w");
    if (!o->f) { close(fd); unlink(o->tmp); return -1; }
    return 0;
}

int rc_out_commit(rc_outfile *o)
{
    int bad = ferror(o->f);
    bad |= fclose(o->f) != 0;
    o->f = NULL;
    if (bad || rename(o->tmp, o->path) != 0) {
        unlink(o->tmp);
        return -1;
    }
    return 0;
}

void rc_out_abort(rc_outfile *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    unlink(o->tmp);
}
