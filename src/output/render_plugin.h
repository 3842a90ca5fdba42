/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The renderer (render.c, the only OpenGL/OSMesa code) is a plugin,
 * LIBDIR/ridecomfort/ridecomfort-render.so, loaded with dlopen on the first
 * rc_renderer_create: commands that draw no 3D never load OSMesa and LLVM.
 * The library's rc_renderer_* functions (render_loader.c) forward to the
 * plugin's table. */
#ifndef RC_RENDER_PLUGIN_H
#define RC_RENDER_PLUGIN_H

#include <stddef.h>
#include "ridecomfort/anim.h"

/// Raised when the table changes; the loader refuses another plugin.
#define RC_RENDER_PLUGIN_ABI 1
#define RC_RENDER_PLUGIN_FILE "ridecomfort-render.so"
#define RC_RENDER_PLUGIN_ENTRY "rc_render_plugin_entry"

typedef struct {
    int abi;
    rc_status (*create)(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n);
    void (*destroy)(rc_renderer *r);
    const unsigned char *(*draw)(rc_renderer *r, const double *q, double (*road)(double x, void *user),
                                 void *user, int *stride);
    void (*project)(const rc_renderer *r, double x, double y, double z, double *px, double *py);
    int (*width)(const rc_renderer *r);
    int (*height)(const rc_renderer *r);
    rc_renderer *(*helper)(rc_renderer *r);
} rc_render_plugin;

/// The plugin's only exported symbol.
const rc_render_plugin *rc_render_plugin_entry(void);

#endif
