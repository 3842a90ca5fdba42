/* SPDX-License-Identifier: GPL-3.0-or-later */
/* PNG files written with zlib directly: the bytes libpng wrote with the
 * same settings (IHDR, a white bKGD, the rows with the "up" filter deflated
 * at level 3 with a 32 KiB window, memLevel 8 and the default strategy, in
 * IDAT chunks of 8192 bytes as libpng's buffer cut them, IEND), without
 * libpng's per-row work: each row converted and filtered in one pass. */
#include "png_out.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define IDAT_SIZE 8192 /* libpng's PNG_ZBUF_SIZE: where it cut the IDAT chunks */

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

/* One chunk: length, type, data, CRC of type and data. 0 or -1. */
static int put_chunk(FILE *f, const char *type, const unsigned char *data, uint32_t n)
{
    unsigned char head[8], tail[4];
    put_u32(head, n);
    memcpy(head + 4, type, 4);
    uLong crc = crc32(0, head + 4, 4);
    if (n) crc = crc32(crc, data, n); /* crc32 of a NULL buffer is the initial value */
    put_u32(tail, (uint32_t)crc);
    bool ok = fwrite(head, 1, 8, f) == 8 && (n == 0 || fwrite(data, 1, n, f) == n) && fwrite(tail, 1, 4, f) == 4;
    return ok ? 0 : -1;
}

/* Where red, green and blue are in the bytes of Cairo's native-endian xRGB word. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
enum { AT_R = 1, AT_G = 2, AT_B = 3 };
#else
enum { AT_R = 2, AT_G = 1, AT_B = 0 };
#endif

/* Row src of w xRGB words "up"-filtered against prev (the row above; zeros
 * above the first) into out: the filter type, then RGB bytes. The bytes'
 * differences first, all of them (vectorised), then the colours picked. */
static void up_row(const unsigned char *restrict src, const unsigned char *restrict prev, int w,
                   unsigned char *restrict diff, unsigned char *restrict out)
{
    size_t n = 4 * (size_t)w;
    for (size_t i = 0; i < n; i++) diff[i] = (unsigned char)(src[i] - prev[i]);
    out[0] = 2; /* up */
    for (size_t x = 0; x < (size_t)w; x++) {
        out[1 + 3 * x] = diff[4 * x + AT_R];
        out[2 + 3 * x] = diff[4 * x + AT_G];
        out[3 + 3 * x] = diff[4 * x + AT_B];
    }
}

/* Deflate z's input with `flush` as libpng's png_compress_IDAT did: a
 * full buffer is an IDAT, and Z_FINISH's end (possibly empty) is the last. */
static cairo_status_t deflate_out(z_stream *z, unsigned char *buf, int flush, FILE *f)
{
    for (;;) {
        int e = deflate(z, flush);
        if (z->avail_out == 0) {
            if (put_chunk(f, "IDAT", buf, IDAT_SIZE) != 0) return CAIRO_STATUS_WRITE_ERROR;
            z->next_out = buf;
            z->avail_out = IDAT_SIZE;
            if (e == Z_OK && flush != Z_NO_FLUSH) continue;
        }
        if (e == Z_OK && flush == Z_NO_FLUSH) {
            if (z->avail_in == 0) return CAIRO_STATUS_SUCCESS;
        } else if (e == Z_STREAM_END && flush == Z_FINISH) {
            bool ok = put_chunk(f, "IDAT", buf, IDAT_SIZE - z->avail_out) == 0;
            return ok ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
        } else {
            return CAIRO_STATUS_NO_MEMORY; /* zlib fails only for memory here */
        }
    }
}

/* The header chunks, the rows and IEND; zero (a row of zeros), diff, row
 * and zbuf are the work buffers. */
static cairo_status_t write_png(cairo_surface_t *s, FILE *f, z_stream *z, const unsigned char *zero,
                                unsigned char *diff, unsigned char *row, unsigned char *zbuf)
{
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char *data = cairo_image_surface_get_data(s);
    static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    unsigned char ihdr[13] = { 0 }, bkgd[6] = { 0, 0xff, 0, 0xff, 0, 0xff }; /* white, 16 bits per channel */
    put_u32(ihdr, (uint32_t)w);
    put_u32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8; /* bits per channel */
    ihdr[9] = 2; /* RGB; deflate, adaptive filtering, no interlace: 0 */
    if (fwrite(sig, 1, 8, f) != 8 || put_chunk(f, "IHDR", ihdr, 13) || put_chunk(f, "bKGD", bkgd, 6))
        return CAIRO_STATUS_WRITE_ERROR;
    z->next_out = zbuf;
    z->avail_out = IDAT_SIZE;
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    for (int y = 0; y < h && st == CAIRO_STATUS_SUCCESS; y++) {
        const unsigned char *src = data + (size_t)y * (size_t)stride;
        up_row(src, y ? src - stride : zero, w, diff, row);
        z->next_in = row;
        z->avail_in = (uInt)(3 * (size_t)w + 1);
        st = deflate_out(z, zbuf, Z_NO_FLUSH, f);
    }
    if (st == CAIRO_STATUS_SUCCESS) st = deflate_out(z, zbuf, Z_FINISH, f);
    if (st == CAIRO_STATUS_SUCCESS && put_chunk(f, "IEND", NULL, 0) != 0) st = CAIRO_STATUS_WRITE_ERROR;
    return st;
}

cairo_status_t rc_png_write(cairo_surface_t *s, FILE *f)
{
    if (cairo_image_surface_get_format(s) != CAIRO_FORMAT_RGB24) return CAIRO_STATUS_INVALID_FORMAT;
    if (cairo_image_surface_get_width(s) < 1 || cairo_image_surface_get_height(s) < 1) return CAIRO_STATUS_INVALID_SIZE;
    size_t w = (size_t)cairo_image_surface_get_width(s);
    unsigned char *zero = calloc(4 * w, 1), *diff = malloc(4 * w), *row = malloc(3 * w + 1), *zbuf = malloc(IDAT_SIZE);
    z_stream z = { 0 };
    bool ready = zero && diff && row && zbuf && deflateInit2(&z, 3, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) == Z_OK;
    cairo_status_t st = ready ? write_png(s, f, &z, zero, diff, row, zbuf) : CAIRO_STATUS_NO_MEMORY;
    if (ready) deflateEnd(&z);
    free(zero);
    free(diff);
    free(row);
    free(zbuf);
    return st;
}
