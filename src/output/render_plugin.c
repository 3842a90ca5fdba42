/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Entry point of the renderer plugin. render.c is compiled into the plugin
 * with its rc_renderer_* functions renamed rcp_renderer_* (meson c_args), so
 * they cannot be confused with the library's forwarding functions. */
#include "render_plugin.h"
#include "render.h"

__attribute__((visibility("default"))) const rc_render_plugin *rc_render_plugin_entry(void)
{
    static const rc_render_plugin table = {
        .abi = RC_RENDER_PLUGIN_ABI,
        .create = rc_renderer_create,
        .destroy = rc_renderer_destroy,
        .draw = rc_renderer_draw,
        .project = rc_renderer_project,
        .width = rc_renderer_width,
        .height = rc_renderer_height,
        .helper = rc_renderer_helper,
    };
    return &table;
}
