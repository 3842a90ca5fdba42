/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_DIAG_H
#define RIDECOMFORT_DIAG_H

#include <stddef.h>
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/// One input diagnostic; line and column are 1-based (0: unknown).
typedef struct {
    char *file;               ///< file the problem is in
    /// 1-based position in file, 0: none
    ///@{
    int line, column;
    ///@}
    char *message;   ///< "key.path: expected ..., found ..."
    char *source;    ///< the offending source line, or NULL
} rc_diag;

/// Diagnostics collected while reading input; the library never prints them.
typedef struct {
    rc_diag *items;  ///< n entries
    /// entries used and allocated
    ///@{
    size_t n, cap;
    ///@}
} rc_diag_list;

/// Append a diagnostic (printf-style message). Copies all strings; 0, or -1 when
/// out of memory (the list is then unchanged).
RC_API int rc_diag_add(rc_diag_list *l, const char *file, int line, int column,
                        const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/// Format diagnostic i as "file:line:col: error: message" (malloc'd; caller frees).
RC_API char *rc_diag_format(const rc_diag_list *l, size_t i);

/// Free all diagnostics; accepts NULL.
RC_API void rc_diag_list_clear(rc_diag_list *l);

RC_END_DECLS

#endif
