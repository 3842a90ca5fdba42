/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Page layout shared by the report and the comparison sheet (layout.h). */
#include "layout.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cairo-pdf.h>

#include "output.h"
#include "rc_version.h"
#include "text.h"

#define BODY RC_LAYOUT_BODY
#define SMALL RC_LAYOUT_SMALL

double rc_layout_bottom(const rc_layout *L) { return L->ph - L->margin - 14; }
double rc_layout_width(const rc_layout *L) { return L->pw - 2 * L->margin; }

static void footer_header(rc_layout *L)
{
    cairo_t *cr = L->cr;
    char b[64];
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    if (L->page > 1) {
        rc_text_draw(cr, L->header, SMALL, L->margin, L->margin - 24, 0, 0, 0, false);
        rc_text_draw(cr, L->date, SMALL, L->pw - L->margin, L->margin - 24, 1, 0, 0, false);
        cairo_set_line_width(cr, 0.4);
        cairo_move_to(cr, L->margin, L->margin - 10);
        cairo_line_to(cr, L->pw - L->margin, L->margin - 10);
        cairo_stroke(cr);
    }
    snprintf(b, sizeof b, "Page %d of %d", L->page, L->total_pages > 0 ? L->total_pages : L->page);
    rc_text_draw(cr, b, SMALL, L->pw / 2, L->ph - L->margin + 10, 0.5, 0, 0, false);
    cairo_set_source_rgb(cr, 0, 0, 0);
}

void rc_layout_new_page(rc_layout *L)
{
    if (L->page > 0) cairo_show_page(L->cr);
    L->page++;
    footer_header(L);
    L->y = L->margin;
}

void rc_layout_need(rc_layout *L, double h)
{
    if (L->y + h > rc_layout_bottom(L)) rc_layout_new_page(L);
}

void rc_layout_paragraph(rc_layout *L, const char *markup, double size)
{
    double w, h;
    rc_text_size(L->cr, markup, size, false, rc_layout_width(L), &w, &h);
    rc_layout_need(L, h);
    rc_text_paragraph(L->cr, markup, size, L->margin, L->y, rc_layout_width(L), false);
    L->y += h + 6;
}

void rc_layout_heading(rc_layout *L, int si, const char *title, bool numbered, double keep)
{
    char b[300];
    if (numbered) {
        L->sec_no++;
        snprintf(b, sizeof b, "%d\u2002%s", L->sec_no, title);
        if (si >= 0 && si < RC_LAYOUT_MAX_SECTIONS) snprintf(L->sec_label[si], sizeof L->sec_label[si], "%s", b);
    } else {
        snprintf(b, sizeof b, "%s", title);
    }
    double w, h;
    rc_text_size(L->cr, b, 14, true, 0, &w, &h);
    rc_layout_need(L, h + keep);
    L->y += 4;
    if (si >= 0 && si < RC_LAYOUT_MAX_SECTIONS) L->sec_page[si] = L->page;
    rc_text_draw(L->cr, b, 14, L->margin, L->y, 0, 0, 0, true);
    char link[64];
    snprintf(link, sizeof link, "page=%d pos=[0 %.0f]", L->page, L->y);
    cairo_pdf_surface_add_outline(L->surf, CAIRO_PDF_OUTLINE_ROOT, b, link, 0);
    L->y += h + 6;
}

static void rule(rc_layout *L, double width)
{
    cairo_set_line_width(L->cr, width);
    cairo_move_to(L->cr, L->margin, L->y);
    cairo_line_to(L->cr, L->margin + rc_layout_width(L), L->y);
    cairo_stroke(L->cr);
}

/* Header cells wrap within their column and sit on the header's baseline. */
static void header_row(rc_layout *L, int ncol, const char *const *head, const double *frac, const char *align,
                       double rh)
{
    double x = L->margin, W = rc_layout_width(L);
    for (int c = 0; c < ncol; c++) {
        double cw = frac[c] * W;
        PangoLayout *l = rc_text_layout(L->cr, head[c], BODY - 0.5, true, cw - 8);
        pango_layout_set_alignment(l, align[c] == 'r' ? PANGO_ALIGN_RIGHT : PANGO_ALIGN_LEFT);
        int iw, ih;
        pango_layout_get_size(l, &iw, &ih);
        cairo_move_to(L->cr, x + 4, L->y + rh - 3 - (double)ih / PANGO_SCALE);
        pango_cairo_show_layout(L->cr, l);
        g_object_unref(l);
        x += cw;
    }
}

/* A cell wider than its column wraps within it (word wrap, the column's
 * alignment); one that fits is drawn on one line as it always was. */
static void body_cell(rc_layout *L, const char *cell, double x, double cw, char align, double rh)
{
    double w, h;
    rc_text_size(L->cr, cell, BODY - 0.5, false, 0, &w, &h);
    if (w <= cw - 8) {
        double tx = align == 'r' ? x + cw - 4 : x + 4;
        rc_text_draw(L->cr, cell, BODY - 0.5, tx, L->y + (rh - h) / 2, align == 'r' ? 1 : 0, 0, 0, false);
        return;
    }
    PangoLayout *l = rc_text_layout(L->cr, cell, BODY - 0.5, false, cw - 8);
    pango_layout_set_alignment(l, align == 'r' ? PANGO_ALIGN_RIGHT : PANGO_ALIGN_LEFT);
    int iw, ih;
    pango_layout_get_size(l, &iw, &ih);
    cairo_move_to(L->cr, x + 4, L->y + (rh - (double)ih / PANGO_SCALE) / 2);
    pango_cairo_show_layout(L->cr, l);
    g_object_unref(l);
}

/* The height of a body row: one line, or the tallest wrapped cell. */
static double body_row_height(rc_layout *L, int ncol, char (*cells)[RC_LAYOUT_CELL], const double *frac, double rowh)
{
    double W = rc_layout_width(L), w, h, rh = rowh;
    for (int c = 0; c < ncol; c++) {
        rc_text_size(L->cr, cells[c], BODY - 0.5, false, 0, &w, &h);
        if (w <= frac[c] * W - 8) continue;
        rc_text_size(L->cr, cells[c], BODY - 0.5, false, frac[c] * W - 8, &w, &h);
        rh = fmax(rh, h + 0.55 * BODY);
    }
    return rh;
}

static void body_row(rc_layout *L, int ncol, char (*cells)[RC_LAYOUT_CELL], const double *frac,
                     const char *align, double rh)
{
    double x = L->margin, W = rc_layout_width(L);
    for (int c = 0; c < ncol; c++) {
        body_cell(L, cells[c], x, frac[c] * W, align[c], rh);
        x += frac[c] * W;
    }
}

void rc_layout_table(rc_layout *L, int ncol, const char *const *head, int nrow, rc_layout_row *cells,
                     const double *frac, const char *align, const char *caption)
{
    cairo_t *cr = L->cr;
    double W = rc_layout_width(L), rowh = BODY * 1.55, w, h;
    double cap_h = 0;
    char cap[2400] = "";
    if (caption && caption[0]) {
        L->tab_no++;
        snprintf(cap, sizeof cap, "<b>Table %d:</b> %s", L->tab_no, caption);
        rc_text_size(cr, cap, BODY - 0.5, false, W, &w, &cap_h);
    }
    double head_h = rowh;
    for (int c = 0; c < ncol; c++) {
        rc_text_size(cr, head[c], BODY - 0.5, true, frac[c] * W - 8, &w, &h);
        head_h = fmax(head_h, h + 6);
    }
    /* the caption, the header and the rows start on one page */
    double rows_h = 0;
    for (int r = 0; r < nrow; r++) rows_h += body_row_height(L, ncol, cells[r], frac, rowh);
    rc_layout_need(L, cap_h + head_h + rows_h + 8);
    if (cap[0]) {
        rc_text_paragraph(cr, cap, BODY - 0.5, L->margin, L->y, W, false);
        L->y += cap_h + 4;
    }
    rule(L, 0.8);
    header_row(L, ncol, head, frac, align, head_h);
    L->y += head_h;
    rule(L, 0.5);
    for (int r = 0; r < nrow; r++) {
        double rh = body_row_height(L, ncol, cells[r], frac, rowh);
        if (L->y + rh > rc_layout_bottom(L)) {
            rc_layout_new_page(L);
            rule(L, 0.8);
            header_row(L, ncol, head, frac, align, head_h);
            L->y += head_h;
            rule(L, 0.5);
        }
        body_row(L, ncol, cells[r], frac, align, rh);
        L->y += rh;
    }
    rule(L, 0.8);
    L->y += 12;
}

void rc_layout_figure(rc_layout *L, rc_figure *f, double fig_h, const char *caption)
{
    char cap[2400];
    L->fig_no++;
    snprintf(cap, sizeof cap, "<b>Figure %d:</b> %s", L->fig_no, caption);
    double w, h;
    rc_text_size(L->cr, cap, BODY - 0.5, false, rc_layout_width(L), &w, &h);
    rc_layout_need(L, fig_h + h + 10);
    rc_figure_draw(f, L->cr, L->margin, L->y, rc_layout_width(L), fig_h);
    L->y += fig_h + 4;
    rc_text_paragraph(L->cr, cap, BODY - 0.5, L->margin, L->y, rc_layout_width(L), false);
    L->y += h + 14;
}

void rc_layout_contents(rc_layout *L, int n)
{
    double W = rc_layout_width(L);
    for (int i = 0; i < n && i < RC_LAYOUT_MAX_SECTIONS; i++) {
        if (!L->sec_label[i][0]) continue;
        char pg[16];
        snprintf(pg, sizeof pg, "%d", L->sec_page[i]);
        rc_layout_need(L, BODY * 1.7);
        rc_text_draw(L->cr, L->sec_label[i], BODY + 0.5, L->margin, L->y, 0, 0, 0, false);
        rc_text_draw(L->cr, pg, BODY + 0.5, L->margin + W, L->y, 1, 0, 0, false);
        cairo_set_source_rgb(L->cr, 0.7, 0.7, 0.7);
        static const double dots[] = { 0.6, 3 };
        cairo_set_dash(L->cr, dots, 2, 0);
        cairo_set_line_width(L->cr, 0.8);
        double tw, th;
        rc_text_size(L->cr, L->sec_label[i], BODY + 0.5, false, 0, &tw, &th);
        cairo_move_to(L->cr, L->margin + tw + 6, L->y + th * 0.75);
        cairo_line_to(L->cr, L->margin + W - 20, L->y + th * 0.75);
        cairo_stroke(L->cr);
        cairo_set_dash(L->cr, NULL, 0, 0);
        cairo_set_source_rgb(L->cr, 0, 0, 0);
        L->y += BODY * 1.7;
    }
    L->y += 8;
}

/* ---- the two passes ---- */

static cairo_status_t discard(void *closure, const unsigned char *data, unsigned int len)
{
    (void)closure; (void)data; (void)len;
    return CAIRO_STATUS_SUCCESS;
}

static cairo_status_t to_file(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* One pass: a fresh surface (to `out`, or discarded), the body, the status. */
static cairo_status_t pass(rc_layout *L, FILE *out, rc_layout_body body, void *user)
{
    L->pw = L->letter ? 612 : 595.276;
    L->ph = L->letter ? 792 : 841.89;
    L->margin = 60;
    L->surf = cairo_pdf_surface_create_for_stream(out ? to_file : discard, out, L->pw, L->ph);
    char date[40];
    snprintf(date, sizeof date, "%sT00:00:00Z", L->date);
    cairo_pdf_surface_set_metadata(L->surf, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(L->surf, CAIRO_PDF_METADATA_MOD_DATE, date);
    cairo_pdf_surface_set_metadata(L->surf, CAIRO_PDF_METADATA_TITLE, L->title);
    cairo_pdf_surface_set_metadata(L->surf, CAIRO_PDF_METADATA_CREATOR, "ridecomfort " RC_VERSION);
    L->cr = cairo_create(L->surf);
    rc_text_setup(L->cr, false);
    L->page = 0;
    L->fig_no = L->tab_no = L->sec_no = 0;
    body(L, user);
    cairo_show_page(L->cr);
    cairo_status_t st = cairo_status(L->cr);
    cairo_destroy(L->cr);
    cairo_surface_finish(L->surf);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(L->surf);
    cairo_surface_destroy(L->surf);
    L->cr = NULL;
    L->surf = NULL;
    return st;
}

rc_status rc_layout_write_pdf(rc_layout *L, const char *dir, const char *name, rc_layout_body body, void *user,
                              char *why, size_t n)
{
    memset(L->sec_page, 0, sizeof L->sec_page);
    memset(L->sec_label, 0, sizeof L->sec_label);
    L->total_pages = 0;
    if (pass(L, NULL, body, user) != CAIRO_STATUS_SUCCESS) {
        snprintf(why, n, "rendering %s", name);
        return RC_ERR_IO;
    }
    L->total_pages = L->page;
    rc_outfile o;
    if (rc_out_open(&o, dir, name) != 0) {
        snprintf(why, n, "cannot create %s/%s", dir, name);
        return RC_ERR_IO;
    }
    cairo_status_t cs = pass(L, o.f, body, user);
    if (cs == CAIRO_STATUS_NO_MEMORY || rc_text_nomem) {
        rc_text_nomem = false;
        rc_out_abort(&o);
        rc_out_nomem();
        snprintf(why, n, "while writing %s/%s", dir, name);
        return RC_ERR_NOMEM;
    }
    if (cs != CAIRO_STATUS_SUCCESS) {
        rc_out_abort(&o);
        snprintf(why, n, "cannot write %s/%s", dir, name);
        return RC_ERR_IO;
    }
    if (rc_out_commit(&o) != 0) {
        snprintf(why, n, "cannot write %s/%s: %s", dir, name, rc_out_last_error());
        return RC_ERR_IO;
    }
    return RC_OK;
}
