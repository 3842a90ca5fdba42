/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Text with Pango on Cairo, shared by the plotting and report modules. */
#ifndef RC_TEXT_H
#define RC_TEXT_H

#include <stdbool.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#define RC_TEXT_FONT "DejaVu Sans"

/// Fontconfig's set-up started on a thread of its own (rc_text_prepare_wait
/// joins it; both from one thread, the wait before that thread's first text
/// and before the process ends). Nothing drawn depends on it.
void rc_text_prepare_start(void);
void rc_text_prepare_wait(void);
/// Font options for reproducible output (no hinting), and Pango's default
/// font map at 72 dpi so that sizes are points on every surface.
void rc_text_setup(cairo_t *cr, bool raster);
/// A layout of markup at `size` points; width > 0 wraps at that width.
/* Sticky: set when an allocation failed in this thread's text layout (the
 * text was drawn incomplete) or in other drawing that cannot report it (a
 * contour map's lines); a writer checks and clears it before it commits a
 * file, and fails with "out of memory" instead. */
extern _Thread_local bool rc_text_nomem;
PangoLayout *rc_text_layout(cairo_t *cr, const char *markup, double size, bool bold, double width);
/// Extent of markup (points).
void rc_text_size(cairo_t *cr, const char *markup, double size, bool bold, double width, double *w, double *h);
/// Draw markup with anchor (ax, ay) in 0..1 of its box at (x, y), rotated.
void rc_text_draw(cairo_t *cr, const char *markup, double size, double x, double y, double ax, double ay,
                  double angle, bool bold);
/// Draw wrapped markup at (x, y) with width w; returns its height.
double rc_text_paragraph(cairo_t *cr, const char *markup, double size, double x, double y, double w, bool bold);
/// Escape &, <, > for markup (into out, size n).
void rc_text_escape(const char *in, char *out, size_t n);

#endif
