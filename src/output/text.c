/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "text.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fontconfig/fontconfig.h>

/* Fontconfig's configuration and font list (about 24M instructions, every
 * process's first text), loaded on a thread of its own while the caller
 * does other work; Pango's font maps then find it loaded. */
static pthread_t prepare_thread;
static bool preparing;

static void *prepare(void *arg)
{
    (void)arg;
    FcInit();
    return NULL;
}

void rc_text_prepare_start(void)
{
    if (!preparing) preparing = pthread_create(&prepare_thread, NULL, prepare, NULL) == 0;
}

void rc_text_prepare_wait(void)
{
    if (preparing) pthread_join(prepare_thread, NULL);
    preparing = false;
}

void rc_text_setup(cairo_t *cr, bool raster)
{
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, raster ? CAIRO_ANTIALIAS_GRAY : CAIRO_ANTIALIAS_DEFAULT);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
    pango_cairo_font_map_set_resolution(PANGO_CAIRO_FONT_MAP(pango_cairo_font_map_get_default()), 72);
}

/* <sub> and <sup> as spans sized from the base size: Pango's own scale
 * them from the context's default font, not the layout's. */
_Thread_local bool rc_text_nomem;

static char *sized_scripts(const char *m, double size)
{
    char sub[96], sup[96];
    snprintf(sub, sizeof sub, "<span size=\"%d\" rise=\"%d\">", (int)(0.7 * size * 1024), (int)(-0.2 * size * 1024));
    snprintf(sup, sizeof sup, "<span size=\"%d\" rise=\"%d\">", (int)(0.7 * size * 1024), (int)(0.4 * size * 1024));
    size_t cap = strlen(m) * 2 + 1, k = 0;
    for (const char *p = m; *p; p++) if (*p == '<') cap += 64;
    char *out = malloc(cap);
    if (!out) return NULL;
    for (const char *p = m; *p;) {
        const char *rep = NULL;
        size_t skip = 0;
        if (!strncmp(p, "<sub>", 5)) { rep = sub; skip = 5; }
        else if (!strncmp(p, "<sup>", 5)) { rep = sup; skip = 5; }
        else if (!strncmp(p, "</sub>", 6) || !strncmp(p, "</sup>", 6)) { rep = "</span>"; skip = 6; }
        if (rep) {
            memcpy(out + k, rep, strlen(rep));
            k += strlen(rep);
            p += skip;
        } else {
            out[k++] = *p++;
        }
    }
    out[k] = 0;
    return out;
}

PangoLayout *rc_text_layout(cairo_t *cr, const char *markup, double size, bool bold, double width)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoFontDescription *fd = pango_font_description_from_string(RC_TEXT_FONT);
    pango_font_description_set_size(fd, (int)(size * PANGO_SCALE)); /* points; the font map is at 72 dpi */
    if (bold) pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
    if (width > 0) {
        pango_layout_set_width(l, (int)(width * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD);
    }
    char *m = sized_scripts(markup, size);
    if (!m) rc_text_nomem = true; /* the text would be drawn without its script sizes */
    pango_layout_set_markup(l, m ? m : markup, -1);
    free(m);
    return l;
}

void rc_text_size(cairo_t *cr, const char *markup, double size, bool bold, double width, double *w, double *h)
{
    PangoLayout *l = rc_text_layout(cr, markup, size, bold, width);
    int iw, ih;
    pango_layout_get_size(l, &iw, &ih);
    *w = (double)iw / PANGO_SCALE;
    *h = (double)ih / PANGO_SCALE;
    g_object_unref(l);
}

void rc_text_draw(cairo_t *cr, const char *markup, double size, double x, double y, double ax, double ay,
                  double angle, bool bold)
{
    PangoLayout *l = rc_text_layout(cr, markup, size, bold, 0);
    int iw, ih;
    pango_layout_get_size(l, &iw, &ih);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    cairo_move_to(cr, -ax * iw / PANGO_SCALE, -ay * ih / PANGO_SCALE);
    pango_cairo_show_layout(cr, l);
    cairo_restore(cr);
    g_object_unref(l);
}

double rc_text_paragraph(cairo_t *cr, const char *markup, double size, double x, double y, double w, bool bold)
{
    PangoLayout *l = rc_text_layout(cr, markup, size, bold, w);
    int iw, ih;
    pango_layout_get_size(l, &iw, &ih);
    cairo_move_to(cr, x, y);
    pango_cairo_show_layout(cr, l);
    g_object_unref(l);
    return (double)ih / PANGO_SCALE;
}

void rc_text_escape(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = in; *p && k + 6 < n; p++) {
        const char *rep = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : NULL;
        if (rep) { memcpy(out + k, rep, strlen(rep)); k += strlen(rep); }
        else out[k++] = *p;
    }
    out[k] = 0;
}
