/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report's figures made by the design engine of `ridecomfort sweep`
 * (study.h: designs as the vehicle file plus parameter-path overrides):
 * the sensitivity maps (the paper's Fig. 12) and a template's sweep figure
 * (`figure: sweep` with `set:`), drawn by the sweep's own figure code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figures.h"
#include "study_figures.h"
#include "sweep_io.h"
#include "text.h"
#include "ridecomfort/study.h"

/* The design engine over the section's missions (only the first with
 * `first_only`): the vehicle file read again as a source. */
typedef struct {
    rc_vehicle_source *src;
    rc_study *study;
    int n_missions;
    const rc_mission_result *ms[RC_TPL_MAX_LIST];
} engine;

static void engine_close(engine *e)
{
    rc_study_destroy(e->study);
    rc_vehicle_source_destroy(e->src);
}

/* The first diagnostic as "file:line:col: message" into why. */
static void first_diag(const rc_diag_list *d, const char *what, char *why, size_t n)
{
    char *t = d->n ? rc_diag_format(d, 0) : NULL;
    snprintf(why, n, "%s: %s", what, t ? t : "invalid input");
    free(t);
}

static rc_status engine_open(const rc_report_ctx *c, const rc_section *s, bool first_only, const char *what,
                             engine *e, char *why, size_t n)
{
    memset(e, 0, sizeof *e);
    const rc_results *r = c->r;
    e->n_missions = rc_section_missions(r, s, e->ms);
    if (e->n_missions <= 0) { snprintf(why, n, "%s: no mission", what); return RC_ERR_INPUT; }
    if (first_only) e->n_missions = 1;
    if (!c->in->vehicle_file) { snprintf(why, n, "%s: needs the vehicle file (rc_report_input.vehicle_file)", what); return RC_ERR_INPUT; }
    rc_diag_list d = { 0 };
    rc_status st = rc_vehicle_source_load(c->in->vehicle_file, &e->src, &d);
    if (st == RC_ERR_NOMEM) snprintf(why, n, "%s", what);
    else if (st != RC_OK) first_diag(&d, what, why, n);
    rc_diag_list_clear(&d);
    if (st != RC_OK) return st;
    rc_mission ms[RC_TPL_MAX_LIST];
    for (int k = 0; k < e->n_missions; k++) ms[k] = e->ms[k]->mission;
    rc_study_options so = rc_study_defaults();
    so.grid = (rc_grid){ r->n_f, r->df };
    so.frf_speed = r->trim.speed;
    char w2[300];
    st = rc_study_create(e->src, ms, e->n_missions, &so, &e->study, w2, sizeof w2);
    if (st != RC_OK) { snprintf(why, n, "%s: the reference design: %s", what, w2); engine_close(e); }
    return st;
}

/* ---- sensitivity maps ---- */

/* Every design's I0 of the first mission into z (design order), or its failure. */
typedef struct {
    double *z;
    const rc_study_grid *g;
    const char *xp, *yp;
    rc_status failed;
    char *why;
    size_t nwhy;
} map_rows;

static int map_row(void *user, long i, const rc_study_result *res)
{
    map_rows *m = user;
    if (res->status != RC_OK) {
        m->failed = res->status;
        snprintf(m->why, m->nwhy, "sensitivity map: %s = %g, %s = %g: %s", m->xp, rc_study_grid_value(m->g, i, 1), m->yp,
                 rc_study_grid_value(m->g, i, 0), rc_status_str(res->status));
        return -1;
    }
    m->z[i] = res->mission[0].index_I0;
    return 0;
}

/* I0 over the n x n grid xv x yv of the keys xp, yp: z[j n + i] at (xv[i], yv[j]). */
static rc_status map_values(const engine *e, const char *xp, const char *yp, const double *xv, const double *yv, int n,
                            double *z, char *why, size_t nwhy)
{
    rc_study_axis ax[2] = { { yp, n, yv, "sensitivity map", 0, 0 }, { xp, n, xv, "sensitivity map", 0, 0 } };
    rc_diag_list d = { 0 };
    rc_study_grid *g = NULL;
    rc_status st = rc_study_grid_create(e->study, e->src, ax, 2, false, &g, &d);
    if (st == RC_ERR_INPUT) first_diag(&d, "sensitivity map", why, nwhy);
    else if (st == RC_ERR_NOMEM) snprintf(why, nwhy, "sensitivity map");
    rc_diag_list_clear(&d);
    if (st != RC_OK) return st;
    /* the grid's first axis varies slowest: design j n + i is (xv[i], yv[j]) */
    map_rows m = { z, g, xp, yp, RC_OK, why, nwhy };
    st = rc_study_grid_run(g, 0, rc_study_grid_size(g), 1, map_row, NULL, &m);
    rc_study_grid_destroy(g);
    return m.failed != RC_OK ? m.failed : st;
}

/* The reference design's I0 into *z; the failure's status otherwise. */
static rc_status reference_I0(const engine *e, double *z)
{
    rc_study_workspace *ws = NULL;
    rc_study_result res;
    rc_diag_list d = { 0 };
    rc_status st = rc_study_workspace_create(e->study, &ws);
    if (st == RC_OK) st = rc_study_eval(e->study, ws, NULL, 0, &res, &d);
    if (st == RC_OK) st = res.status;
    if (st == RC_OK) *z = res.mission[0].index_I0;
    rc_diag_list_clear(&d);
    rc_study_workspace_destroy(ws);
    return st;
}

static const struct { const char *xp, *yp, *xl, *yl; double xs, ys; } maps[2] = {
    { "suspension.front.damping", "suspension.rear.damping", "Front suspension damping [N s/m]",
      "Rear suspension damping [N s/m]", 1, 1 },
    { "suspension.front.stiffness", "suspension.rear.stiffness", "Front suspension stiffness [kN/m]",
      "Rear suspension stiffness [kN/m]", 1e-3, 1e-3 },
};

/* Panel mi: the map z over xv x yv with labelled iso-lines and the reference marked. */
static void map_panel(rc_figure *f, int mi, const engine *e, int n, const double *xv, const double *yv, const double *z,
                      double x0, double y0, double zref)
{
    double zmin = INFINITY, zmax = -INFINITY;
    for (int i = 0; i < n * n; i++) { zmin = fmin(zmin, z[i]); zmax = fmax(zmax, z[i]); }
    rc_ticks lt;
    rc_ticks_linear(zmin, zmax, 7, false, &lt);
    double levels[32];
    int nl = 0;
    for (int k = 0; k < lt.n_major && nl < 32; k++)
        if (lt.major[k] > zmin && lt.major[k] < zmax) levels[nl++] = lt.major[k];
    double xs[41], ys[41];
    for (int i = 0; i < n; i++) { xs[i] = xv[i] * maps[mi].xs; ys[i] = yv[i] * maps[mi].ys; }
    rc_panel *p = rc_figure_panel(f, 0, mi);
    char lab[200], mn[96];
    rc_text_escape(e->ms[0]->mission.name, mn, sizeof mn);
    snprintf(lab, sizeof lab, "%s I<sub>0</sub>, %s mission", mi ? "b)" : "a)", mn);
    rc_panel_title(p, lab);
    rc_panel_x_axis(p, maps[mi].xl, maps[mi].xl, RC_SCALE_LINEAR, xs[0], xs[n - 1]);
    rc_panel_y_axis(p, maps[mi].yl, maps[mi].yl, RC_SCALE_LINEAR, ys[0], ys[n - 1]);
    rc_panel_contour(p, n, n, xs, ys, z, nl, levels, "I0");
    snprintf(lab, sizeof lab, "reference, I<sub>0</sub> = %.1f", zref);
    rc_panel_point(p, x0 * maps[mi].xs, y0 * maps[mi].ys, lab);
}

/* I0 of the first mission of the section on a grid of two suspension
 * parameters (Fig. 12 of the paper), with the reference setting marked. */
rc_figure *rc_fig_sensitivity(const rc_report_ctx *c, const rc_section *s, const char *name, double w, char *why,
                              size_t nwhy, rc_status *st)
{
    engine e;
    *st = engine_open(c, s, true, "sensitivity map", &e, why, nwhy);
    if (*st != RC_OK) return NULL;
    rc_figure *f = rc_figure_create(name, w, 260, 1, 2);
    int n = s->grid;
    double *xv = malloc((size_t)n * sizeof *xv), *yv = malloc((size_t)n * sizeof *yv), *z = malloc((size_t)n * n * sizeof *z);
    if (!f || !xv || !yv || !z) *st = RC_ERR_NOMEM;
    const rc_vehicle *v0 = c->in->vehicle;
    double zref = NAN;
    if (*st == RC_OK && (*st = reference_I0(&e, &zref)) != RC_OK)
        snprintf(why, nwhy, "sensitivity map: the reference design%s%s", *st == RC_ERR_NOMEM ? "" : ": ",
                 *st == RC_ERR_NOMEM ? "" : rc_status_str(*st));
    for (int mi = 0; mi < 2 && *st == RC_OK; mi++) {
        double x0 = mi ? v0->front.stiffness : v0->front.damping, y0 = mi ? v0->rear.stiffness : v0->rear.damping;
        /* the paper's ranges around the reference: damping 2/3 to 4/3, stiffness 0.55 to 1.25 */
        double xlo = mi ? 0.55 * x0 : 0.65 * x0, xhi = mi ? 1.15 * x0 : 1.35 * x0;
        double ylo = mi ? 0.6 * y0 : 0.7 * y0, yhi = mi ? 1.25 * y0 : 1.35 * y0;
        for (int i = 0; i < n; i++) {
            xv[i] = xlo + (xhi - xlo) * i / (n - 1.0);
            yv[i] = ylo + (yhi - ylo) * i / (n - 1.0);
        }
        *st = map_values(&e, maps[mi].xp, maps[mi].yp, xv, yv, n, z, why, nwhy);
        if (*st == RC_OK) map_panel(f, mi, &e, n, xv, yv, z, x0, y0, zref);
    }
    free(xv); free(yv); free(z);
    engine_close(&e);
    if (*st != RC_OK) { rc_figure_destroy(f); return NULL; }
    return f;
}

/* ---- a template's sweep figure ---- */

typedef struct {
    rc_sweep_plot *plot;
    const rc_study_grid *g;
    int n_axes;
} sweep_rows;

static int sweep_row(void *user, long i, const rc_study_result *res)
{
    sweep_rows *r = user;
    double x[RC_TPL_MAX_SET];
    for (int a = 0; a < r->n_axes; a++) x[a] = rc_study_grid_value(r->g, i, a);
    rc_sweep_plot_add(r->plot, i, x, res);
    return 0;
}

/* The sweep's parameters as sweep_io describes them: paths, units, values, the file's own value. */
static rc_status sweep_meta(const engine *e, const rc_section *s, const rc_template *t, rc_study_axis *ax,
                            char (*paths)[RC_MAX_PATH_LEN], rc_sweep_meta *m, char *why, size_t n)
{
    memset(m, 0, sizeof *m);
    m->n_missions = e->n_missions;
    for (int k = 0; k < e->n_missions; k++) snprintf(m->mission[k], sizeof m->mission[k], "%s", e->ms[k]->mission.name);
    for (int a = 0; a < s->n_set; a++) {
        char w2[400];
        int nv = 0;
        rc_status st = rc_study_axis_parse(s->set[a], paths[a], RC_MAX_PATH_LEN, &m->values[a], &nv, w2, sizeof w2);
        if (st != RC_OK) { snprintf(why, n, "%s:%d:%d: %s", t->file, s->set_line[a], s->set_col[a], w2); return st; }
        m->n_axes = a + 1;
        m->n[a] = nv;
        snprintf(m->path[a], sizeof m->path[a], "%s", paths[a]);
        if (!rc_vehicle_source_unit(e->src, paths[a], m->unit[a], sizeof m->unit[a])) snprintf(m->unit[a], sizeof m->unit[a], "?");
        m->has_ref[a] = rc_vehicle_source_value(e->src, paths[a], &m->ref[a]);
        ax[a] = (rc_study_axis){ paths[a], nv, m->values[a], t->file, s->set_line[a], s->set_col[a] };
    }
    return RC_OK;
}

/* I0 over the section's `set:` grid: against one parameter for every mission
 * of the section, or the first mission's map (small multiples over a third
 * parameter), the reference design marked; as `ridecomfort sweep` draws it. */
rc_figure *rc_fig_sweep(const rc_report_ctx *c, const rc_section *s, const char *name, double w, char *why, size_t nwhy,
                        rc_status *st)
{
    engine e;
    *st = engine_open(c, s, false, "sweep figure", &e, why, nwhy);
    if (*st != RC_OK) return NULL;
    rc_study_axis ax[RC_TPL_MAX_SET];
    char paths[RC_TPL_MAX_SET][RC_MAX_PATH_LEN];
    rc_sweep_meta m;
    rc_study_grid *g = NULL;
    rc_sweep_plot *plot = NULL;
    rc_figure *f = NULL;
    *st = sweep_meta(&e, s, c->in->tpl, ax, paths, &m, why, nwhy);
    rc_diag_list d = { 0 };
    if (*st == RC_OK) *st = rc_study_grid_create(e.study, e.src, ax, s->n_set, false, &g, &d);
    if (*st == RC_ERR_INPUT && d.n) first_diag(&d, "sweep figure", why, nwhy);
    rc_diag_list_clear(&d);
    if (*st == RC_OK && !(plot = rc_sweep_plot_create(&m))) *st = RC_ERR_NOMEM;
    if (*st == RC_OK) {
        sweep_rows r = { plot, g, s->n_set };
        *st = rc_study_grid_run(g, 0, rc_study_grid_size(g), 1, sweep_row, NULL, &r);
    }
    if (*st == RC_OK && !(f = rc_sweep_plot_figure(plot, 0, name, w))) {
        snprintf(why, nwhy, "sweep figure: expected a parameter with more than one value, or no memory");
        *st = RC_ERR_INPUT;
    }
    rc_sweep_plot_destroy(plot);
    rc_study_grid_destroy(g);
    rc_sweep_meta_clear(&m);
    engine_close(&e);
    return f;
}

/* ---- before the report: every sweep figure's parameters ---- */

/* The axes of section s parsed (values malloc'd into vals[]). */
static rc_status section_axes(const rc_template *t, const rc_section *s, rc_study_axis *ax,
                              char (*paths)[RC_MAX_PATH_LEN], double **vals, rc_diag_list *diags)
{
    for (int a = 0; a < s->n_set; a++) {
        char why[400];
        int nv = 0;
        rc_status st = rc_study_axis_parse(s->set[a], paths[a], RC_MAX_PATH_LEN, &vals[a], &nv, why, sizeof why);
        if (st == RC_ERR_INPUT) rc_diag_add(diags, t->file, s->set_line[a], s->set_col[a], "%s", why);
        if (st != RC_OK) return st;
        ax[a] = (rc_study_axis){ paths[a], nv, vals[a], t->file, s->set_line[a], s->set_col[a] };
    }
    return RC_OK;
}

rc_status rc_report_check_sweeps(const rc_template *t, const char *vehicle_file, const rc_mission *ms, int n_ms,
                                 double *designs, rc_diag_list *diags)
{
    *designs = 0;
    rc_vehicle_source *src = NULL;
    rc_study *study = NULL;
    rc_status st = RC_OK;
    for (int i = 0; i < t->n_sections && st == RC_OK; i++) {
        const rc_section *s = &t->sections[i];
        if (s->type != RC_SEC_FIGURE || s->figure != RC_FIG_SWEEP) continue;
        if (!src && (st = rc_vehicle_source_load(vehicle_file, &src, diags)) != RC_OK) break;
        char why[300];
        rc_study_options so = rc_study_defaults();
        if (!study && (st = rc_study_create(src, ms, n_ms, &so, &study, why, sizeof why)) != RC_OK) {
            st = RC_OK; /* a base design that fails is the report's numerical failure, not bad input */
            break;
        }
        rc_study_axis ax[RC_TPL_MAX_SET];
        char paths[RC_TPL_MAX_SET][RC_MAX_PATH_LEN];
        double *vals[RC_TPL_MAX_SET] = { 0 };
        rc_study_grid *g = NULL;
        st = section_axes(t, s, ax, paths, vals, diags);
        if (st == RC_OK) st = rc_study_grid_create(study, src, ax, s->n_set, false, &g, diags);
        if (st == RC_OK) *designs += (double)rc_study_grid_size(g);
        rc_study_grid_destroy(g);
        for (int a = 0; a < RC_TPL_MAX_SET; a++) free(vals[a]);
    }
    rc_study_destroy(study);
    rc_vehicle_source_destroy(src);
    return st;
}
