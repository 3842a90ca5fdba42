/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where the installed pieces are: resolved from the location of the code
 * that asks (the shared library, or the executable it is linked into), so an
 * installed tree can be moved (relocatable). */
#ifndef RC_PATHS_H
#define RC_PATHS_H

#include <stddef.h>

/// The directory `env` names when set and not empty; else `build_dir` when
/// this code runs from the build tree; else the directory of the loaded
/// library (or executable) joined with `rel`. Writes at most n bytes to out;
/// returns out, or NULL when the location cannot be found or does not fit.
char *rc_install_path(const char *env, const char *build_dir, const char *rel, char *out, size_t n);

#endif
