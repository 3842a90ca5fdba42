/* SPDX-License-Identifier: GPL-3.0-or-later */
/* PNG files of the figures' image surfaces by libpng with settings chosen
 * for speed (png_out.c); cairo_surface_write_to_png tries every row filter
 * at zlib level 6, which was three quarters of a sweep's figure time. */
#ifndef RC_PNG_OUT_H
#define RC_PNG_OUT_H

#include <stdio.h>
#include <cairo.h>

/// Write the CAIRO_FORMAT_RGB24 image surface s to f as an 8-bit RGB PNG
/// with a white bKGD chunk (what Cairo writes), the "up" row filter and zlib
/// level 3: the same pixels, smaller files, about a quarter of Cairo's time.
/// CAIRO_STATUS_NO_MEMORY when an allocation failed, CAIRO_STATUS_WRITE_ERROR
/// when writing failed, CAIRO_STATUS_INVALID_FORMAT for another format.
cairo_status_t rc_png_write(cairo_surface_t *s, FILE *f);

#endif
