/* SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef RIDECOMFORT_ANIM_H
#define RIDECOMFORT_ANIM_H

#include <stdbool.h>
#include <stddef.h>
#include "ridecomfort/linearize.h"
#include "ridecomfort/forced.h"
#include "ridecomfort/modes.h"
#include "ridecomfort/api.h"

RC_BEGIN_DECLS

/* Mode-shape and forced-response animations, rendered off-screen with OSMesa
 * (OpenGL 3.3 core, multisampled FBO) and written as looping GIF89a (per-frame
 * palettes) or animated WebP, with a PNG strip of keyframes. */

/// Progress of a long computation: `done` of `total` steps of `what`. The
/// library never prints: the caller decides what to show (the CLI: a line on
/// a terminal, nothing otherwise).
typedef void (*rc_progress_fn)(void *user, const char *what, int done, int total);
/// A note for the user (a fallback the library chose), one line without newline.
typedef void (*rc_note_fn)(void *user, const char *message);

typedef struct {
    int width, height;       /* pixels (640 x 360) */
    int frames;              /* per loop (48) */
    double period_s;         /* playback time of one loop (2 s) */
    double peak_m;           /* largest displacement of a marked point in the picture (0.06 m) */
    bool webp;               /* animated WebP instead of GIF */
    int keyframes;           /* phases in the keyframe strip (6) */
    rc_progress_fn progress; /* frames rendered, or NULL (NULL) */
    void *progress_user;
} rc_anim_options;

RC_API rc_anim_options rc_anim_defaults(void);

typedef struct rc_renderer rc_renderer;

/// Off-screen renderer of the vehicle's geometry. Errors: RC_ERR_GL (why
/// says what failed), RC_ERR_NOMEM.
RC_API rc_status rc_renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n);
RC_API void rc_renderer_destroy(rc_renderer *r);
/// Render the vehicle at coordinates q over a road whose elevation at x (m,
/// vehicle frame) is road(x, user) (NULL: flat). Returns the pixels as
/// cairo ARGB32 (premultiplied, top row first), owned by the renderer.
RC_API const unsigned char *rc_renderer_draw(rc_renderer *r, const double *q, double (*road)(double x, void *user),
                                             void *user, int *stride);
/// Pixel position (x right, y down) of the world point (x, y, z) in metres.
RC_API void rc_renderer_project(const rc_renderer *r, double x, double y, double z, double *px, double *py);

/// One looping animation of a mode about the trim: DIR/<name>.gif (or .webp)
/// and DIR/<name>-keyframes.png, <name> the mode name with '-' for spaces.
/// Progress through o->progress. Errors: RC_ERR_IO, RC_ERR_NOMEM.
RC_API rc_status rc_anim_mode(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_mode *mode,
                              const rc_anim_options *o, const char *dir, char *why, size_t n);

/// The vehicle riding over a bump or a sine road at the trim speed, the rear
/// wheel following the front with the wheelbase delay, motion from the FRFs
/// of the linearisation: DIR/<name>.gif (or .webp) and keyframes.
RC_API rc_status rc_anim_forced(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_linear *lin,
                                const rc_road_input *road, const rc_anim_options *o, const char *dir, const char *name,
                                char *why, size_t n);

RC_END_DECLS

#endif
