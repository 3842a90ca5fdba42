/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The renderer's internals shared with the animation module (the public
 * rc_renderer_* functions are in ridecomfort/anim.h). */
#ifndef RC_RENDER_H
#define RC_RENDER_H

#include "ridecomfort/anim.h"

int rc_renderer_width(const rc_renderer *r);
int rc_renderer_height(const rc_renderer *r);
/// A second renderer of the same scene for a second drawing thread, or NULL.
rc_renderer *rc_renderer_helper(rc_renderer *r);

#endif
