/* SPDX-License-Identifier: GPL-3.0-or-later */
/* PNG files by libpng: rows converted from Cairo's native-endian xRGB words
 * to RGB bytes one at a time; libpng's errors come back through longjmp to
 * rc_png_write and never print. */
#include "png_out.h"

#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <png.h>

typedef struct {
    FILE *f;
    volatile cairo_status_t status; /* what failed: set by the handlers, read after longjmp */
} png_sink;

static void on_error(png_structp p, png_const_charp msg)
{
    png_sink *k = png_get_error_ptr(p);
    if (k->status == CAIRO_STATUS_SUCCESS)
        k->status = msg && strstr(msg, "memory") ? CAIRO_STATUS_NO_MEMORY : CAIRO_STATUS_WRITE_ERROR;
    png_longjmp(p, 1);
}

static void on_warning(png_structp p, png_const_charp msg) { (void)p; (void)msg; }

static void on_write(png_structp p, png_bytep data, png_size_t n)
{
    png_sink *k = png_get_io_ptr(p);
    if (fwrite(data, 1, n, k->f) != n) {
        k->status = CAIRO_STATUS_WRITE_ERROR;
        png_error(p, "write error");
    }
}

static void on_flush(png_structp p) { (void)p; }

static void rgb_row(const unsigned char *src, int w, unsigned char *dst)
{
    for (int x = 0; x < w; x++) {
        uint32_t px;
        memcpy(&px, src + 4 * (size_t)x, sizeof px);
        dst[3 * x] = (unsigned char)(px >> 16);
        dst[3 * x + 1] = (unsigned char)(px >> 8);
        dst[3 * x + 2] = (unsigned char)px;
    }
}

/* The header chunks and rows (an error longjmps out, its status in the sink). */
static void write_png(png_structp p, png_infop info, cairo_surface_t *s, unsigned char *row)
{
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char *data = cairo_image_surface_get_data(s);
    png_set_IHDR(p, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_color_16 white = { 0, 0xff, 0xff, 0xff, 0 };
    png_set_bKGD(p, info, &white);
    png_set_filter(p, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(p, 3);
    png_set_compression_strategy(p, 0); /* Z_DEFAULT_STRATEGY */
    png_write_info(p, info);
    for (int y = 0; y < h; y++) {
        rgb_row(data + (size_t)y * (size_t)stride, w, row);
        png_write_row(p, row);
    }
    png_write_end(p, info);
}

cairo_status_t rc_png_write(cairo_surface_t *s, FILE *f)
{
    if (cairo_image_surface_get_format(s) != CAIRO_FORMAT_RGB24) return CAIRO_STATUS_INVALID_FORMAT;
    int w = cairo_image_surface_get_width(s);
    unsigned char *row = malloc(3 * (size_t)(w > 0 ? w : 1));
    png_sink k = { f, CAIRO_STATUS_SUCCESS };
    png_structp p = row ? png_create_write_struct(PNG_LIBPNG_VER_STRING, &k, on_error, on_warning) : NULL;
    png_infop info = p ? png_create_info_struct(p) : NULL;
    if (!info) {
        png_destroy_write_struct(p ? &p : NULL, NULL);
        free(row);
        return CAIRO_STATUS_NO_MEMORY;
    }
    png_set_write_fn(p, &k, on_write, on_flush);
    if (setjmp(png_jmpbuf(p)) == 0) write_png(p, info, s, row);
    png_destroy_write_struct(&p, &info);
    free(row);
    return k.status;
}
