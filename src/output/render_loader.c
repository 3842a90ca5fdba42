/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The library's renderer functions: load the renderer plugin once (dlopen,
 * from $RIDECOMFORT_PLUGIN_DIR, the build tree, or LIBDIR/ridecomfort beside
 * the installed library) and forward to it. */
#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>

#include "paths.h"
#include "render.h"
#include "render_plugin.h"

static const rc_render_plugin *plugin;
static char plugin_error[PATH_MAX + 512];
static pthread_once_t plugin_once = PTHREAD_ONCE_INIT;

static void load_plugin(void)
{
    char dir[PATH_MAX], path[PATH_MAX + 64];
    if (!rc_install_path("RIDECOMFORT_PLUGIN_DIR", RC_BUILD_PLUGIN_DIR, RC_PLUGIN_REL, dir, sizeof dir)) {
        snprintf(plugin_error, sizeof plugin_error, "renderer plugin not found (no library directory)");
        return;
    }
    snprintf(path, sizeof path, "%s/%s", dir, RC_RENDER_PLUGIN_FILE);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        snprintf(plugin_error, sizeof plugin_error, "renderer plugin not found: %s", e ? e : path);
        return;
    }
    const rc_render_plugin *(*entry)(void);
    *(void **)&entry = dlsym(h, RC_RENDER_PLUGIN_ENTRY);
    const rc_render_plugin *p = entry ? entry() : NULL;
    if (!p || p->abi != RC_RENDER_PLUGIN_ABI) {
        snprintf(plugin_error, sizeof plugin_error, "renderer plugin %s is not this library's (ABI %d)", path,
                 RC_RENDER_PLUGIN_ABI);
        dlclose(h);
        return;
    }
    plugin = p;  /* kept loaded: renderers may live until exit */
}

rc_status rc_renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n)
{
    *out = NULL;
    pthread_once(&plugin_once, load_plugin);
    if (!plugin) {
        snprintf(why, n, "%s", plugin_error);
        return RC_ERR_GL;
    }
    return plugin->create(m, width, height, out, why, n);
}

/* A renderer exists only when the plugin is loaded. */
void rc_renderer_destroy(rc_renderer *r)
{
    if (r) plugin->destroy(r);
}

const unsigned char *rc_renderer_draw(rc_renderer *r, const double *q, double (*road)(double x, void *user),
                                      void *user, int *stride)
{
    return plugin->draw(r, q, road, user, stride);
}

void rc_renderer_project(const rc_renderer *r, double x, double y, double z, double *px, double *py)
{
    plugin->project(r, x, y, z, px, py);
}

int rc_renderer_width(const rc_renderer *r) { return plugin->width(r); }
int rc_renderer_height(const rc_renderer *r) { return plugin->height(r); }
rc_renderer *rc_renderer_helper(rc_renderer *r) { return plugin->helper(r); }
