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

/// Options of an animation of one mode.
typedef struct {
    /// pixels (640 x 360)
    ///@{
    int width, height;
    ///@}
    int frames;              ///< per loop (48)
    double period_s;         ///< playback time of one loop (2 s)
    double peak_m;           ///< largest displacement of a marked point in the picture (0.06 m)
    bool webp;               ///< animated WebP instead of GIF
    int keyframes;           ///< phases in the keyframe strip (6)
    rc_progress_fn progress; ///< frames rendered, or NULL (NULL)
    void *progress_user;      ///< passed to progress
    bool real_time;          ///< loop at the motion's own period, as near as frame timing allows
                             ///< (at least 8 frames of at least 20 ms; fewer frames than `frames`)
                             ///< instead of period_s (false)
} rc_anim_options;

/// An image in memory: cairo RGB24 pixels (32 bits each, native-endian
/// xRGB), `stride` bytes per row, top row first.
typedef struct {
    /// pixels, pixels, bytes per row
    ///@{
    int width, height, stride;
    ///@}
    unsigned char *data;      ///< height × stride bytes of pixels
} rc_image;
/// Free the pixels (a NULL image or data is fine); the struct is zeroed.
RC_API void rc_image_clear(rc_image *im);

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
/// and DIR/<name>-keyframes.png, <name> the mode name with '-' for spaces;
/// with `keyframes`, the strip also in memory (rc_image_clear frees it). Each
/// frame states the time scale ("played 5.1x slower than life"); the GIF
/// comment extension and the WebP XMP packet carry the provenance (tool,
/// vehicle, mode, frequency, damping, speed, magnification, timing). An
/// overdamped mode does not oscillate: RC_ERR_INPUT.
/// Progress through o->progress. Errors: RC_ERR_IO, RC_ERR_NOMEM.
RC_API rc_status rc_anim_mode(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_mode *mode,
                              const rc_anim_options *o, const char *dir, rc_image *keyframes, char *why, size_t n);

/// The vehicle riding over a bump or a sine road at the trim speed, the rear
/// wheel following the front with the wheelbase delay, motion from the FRFs
/// of the linearisation: DIR/<name>.gif (or .webp) and keyframes.
RC_API rc_status rc_anim_forced(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_linear *lin,
                                const rc_road_input *road, const rc_anim_options *o, const char *dir, const char *name,
                                char *why, size_t n);

RC_END_DECLS

#endif
