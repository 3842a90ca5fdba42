/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Page layout of the PDF documents (report.c, comparison.c): pages with a
 * running header and page numbers, headings listed in the contents and the
 * PDF outline, wrapped paragraphs, tables that continue across pages,
 * numbered figures and tables with captions; two passes so that the
 * contents and "Page N of M" know their numbers. */
#ifndef RC_LAYOUT_H
#define RC_LAYOUT_H

#include <stdbool.h>
#include <stddef.h>
#include <cairo.h>

#include "plot.h"
#include "ridecomfort/status.h"

#define RC_LAYOUT_BODY 9.5      /* body text, points */
#define RC_LAYOUT_SMALL 8.0     /* header, footer */
#define RC_LAYOUT_MAX_SECTIONS 64
#define RC_LAYOUT_MAX_COLS 8
#define RC_LAYOUT_CELL 160

/// Table cells: rows of up to RC_LAYOUT_MAX_COLS markup strings.
typedef char rc_layout_row[RC_LAYOUT_MAX_COLS][RC_LAYOUT_CELL];

/// A document being laid out; one pass of rc_layout_write_pdf.
typedef struct {
    cairo_surface_t *surf;
    cairo_t *cr;
    double pw, ph, margin, y;   /* page size, margin and the current position, points */
    int page, total_pages;      /* total_pages: 0 in the first pass */
    int fig_no, tab_no, sec_no;
    bool letter;                /* US Letter instead of A4 */
    char title[200];            /* PDF metadata title */
    char header[400];           /* running header (markup) on pages after the first */
    char date[16];              /* YYYY-MM-DD: header, PDF dates */
    int sec_page[RC_LAYOUT_MAX_SECTIONS];        /* page of each heading */
    char sec_label[RC_LAYOUT_MAX_SECTIONS][200]; /* numbered headings ("" for others) */
} rc_layout;

/// Bottom of the text area (points).
double rc_layout_bottom(const rc_layout *L);
/// Width of the text area (points).
double rc_layout_width(const rc_layout *L);
/// End the current page (if any) and start the next with its header and footer.
void rc_layout_new_page(rc_layout *L);
/// Start a new page unless h points fit below the current position.
void rc_layout_need(rc_layout *L, double h);
/// A wrapped paragraph of markup at `size` points.
void rc_layout_paragraph(rc_layout *L, const char *markup, double size);
/// Heading number si (numbered: "N  title", listed in the contents), kept on
/// the page of the `keep` points that follow it; added to the PDF outline.
void rc_layout_heading(rc_layout *L, int si, const char *title, bool numbered, double keep);
/// A table: header cells, nrow rows of ncol markup cells, column widths as
/// fractions of the text width, alignment per column ('l' or 'r'); a
/// numbered caption when caption is not empty. Continues on the next page.
void rc_layout_table(rc_layout *L, int ncol, const char *const *head, int nrow, rc_layout_row *cells,
                     const double *frac, const char *align, const char *caption);
/// A numbered figure drawn at the text width and height fig_h, with a caption.
void rc_layout_figure(rc_layout *L, rc_figure *f, double fig_h, const char *caption);
/// The contents: every numbered heading of sections 0..n-1 with its page.
void rc_layout_contents(rc_layout *L, int n);

/// Lays out the whole document into L (pages are started by the callee).
typedef void (*rc_layout_body)(rc_layout *L, void *user);

/// Lay out `body` twice (the first pass finds the pages, headings and
/// totals) and write DIR/NAME atomically. L carries letter, title, header
/// and date in. Errors: RC_ERR_IO with the file in why.
rc_status rc_layout_write_pdf(rc_layout *L, const char *dir, const char *name, rc_layout_body body, void *user,
                              char *why, size_t n);

#endif
