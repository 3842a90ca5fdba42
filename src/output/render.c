/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Off-screen 3D rendering of the vehicle: geometry from the vehicle file,
 * OSMesa (OpenGL 3.3 core), GLSL shading, 4x multisampled FBO. The only
 * code with GL. */
#define GL_GLEXT_PROTOTYPES 1
#include "render.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#define MAX_MESHES 64

/* OSMesa shares one window-system buffer (textures, pixel pointer) between
 * contexts of the same format and size, without locking: the main context
 * and its helper must never be current at the same time. Every draw holds
 * this lock from OSMesaMakeCurrent until the context is released again;
 * the cairo overlay and the GIF quantiser still run in parallel. */
static pthread_mutex_t gl_lock = PTHREAD_MUTEX_INITIALIZER;

#define ROAD_SEGMENTS 240

/* ---- meshes ---- */

typedef struct {
    float *v;          /* interleaved position, normal: 6 floats per vertex */
    int nv, cap;
} mesh_data;

typedef enum { ATTACH_BODY, ATTACH_LINE, ATTACH_ROAD } attach_kind;

typedef struct {
    GLuint vao, vbo;
    int nv;
    float color[3];
    attach_kind attach;
    rc_body_id body;           /* ATTACH_BODY */
    rc_body_id b0, b1;         /* ATTACH_LINE: unit cylinder along x from p0 (on b0) to p1 (on b1) */
    rc_vec2 p0, p1;
    double y;                  /* lateral offset of a line */
} mesh;

static void push(mesh_data *m, const float p[3], const float nrm[3])
{
    if (m->nv == m->cap) {
        m->cap = m->cap ? 2 * m->cap : 256;
        float *v = realloc(m->v, (size_t)m->cap * 6 * sizeof *v);
        if (!v) return;
        m->v = v;
    }
    memcpy(&m->v[m->nv * 6], p, 3 * sizeof *p);
    memcpy(&m->v[m->nv * 6 + 3], nrm, 3 * sizeof *nrm);
    m->nv++;
}

static void tri(mesh_data *m, const float a[3], const float b[3], const float c[3])
{
    float u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    float n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-20f;
    for (int i = 0; i < 3; i++) n[i] /= l;
    push(m, a, n);
    push(m, b, n);
    push(m, c, n);
}

/* Box from its centre, half sizes, rotated by angle about y (design frame). */
static void box(mesh_data *m, double cx, double cy, double cz, double hx, double hy, double hz, double angle)
{
    double c = cos(angle), s = sin(angle);
    float v[8][3];
    for (int i = 0; i < 8; i++) {
        double x = (i & 1 ? hx : -hx), y = (i & 2 ? hy : -hy), z = (i & 4 ? hz : -hz);
        v[i][0] = (float)(cx + c * x - s * z);
        v[i][1] = (float)(cy + y);
        v[i][2] = (float)(cz + s * x + c * z);
    }
    static const int f[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (int k = 0; k < 6; k++) {
        tri(m, v[f[k][0]], v[f[k][1]], v[f[k][2]]);
        tri(m, v[f[k][0]], v[f[k][2]], v[f[k][3]]);
    }
}

/* Box spanning two points in the x-z plane with half thickness hz and half width hy. */
static void bar(mesh_data *m, double x0, double z0, double x1, double z1, double y, double hy, double hz)
{
    box(m, 0.5 * (x0 + x1), y, 0.5 * (z0 + z1), 0.5 * hypot(x1 - x0, z1 - z0), hy, hz, atan2(z1 - z0, x1 - x0));
}

/* Cylinder of radius r from a to b (any direction), smooth normals. */
static void cylinder(mesh_data *m, const double a[3], const double b[3], double r, int seg)
{
    double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++) d[i] /= L;
    double t[3] = { fabs(d[2]) < 0.9 ? 0 : 1, 0, fabs(d[2]) < 0.9 ? 1 : 0 };
    double u[3] = { d[1] * t[2] - d[2] * t[1], d[2] * t[0] - d[0] * t[2], d[0] * t[1] - d[1] * t[0] };
    double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int i = 0; i < 3; i++) u[i] /= lu;
    double w[3] = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0] };
    for (int k = 0; k < seg; k++) {
        double a0 = 2 * M_PI * k / seg, a1 = 2 * M_PI * (k + 1) / seg;
        float n0[3], n1[3], p[4][3];
        for (int i = 0; i < 3; i++) {
            n0[i] = (float)(cos(a0) * u[i] + sin(a0) * w[i]);
            n1[i] = (float)(cos(a1) * u[i] + sin(a1) * w[i]);
            p[0][i] = (float)(a[i] + r * n0[i]);
            p[1][i] = (float)(b[i] + r * n0[i]);
            p[2][i] = (float)(b[i] + r * n1[i]);
            p[3][i] = (float)(a[i] + r * n1[i]);
        }
        push(m, p[0], n0); push(m, p[1], n0); push(m, p[2], n1);
        push(m, p[0], n0); push(m, p[2], n1); push(m, p[3], n1);
        float ca[3] = { (float)a[0], (float)a[1], (float)a[2] }, cb[3] = { (float)b[0], (float)b[1], (float)b[2] };
        tri(m, ca, p[3], p[0]);
        tri(m, cb, p[1], p[2]);
    }
}

/* Torus about the y axis at (cx, cz): major radius R, minor radius rt. */
static void torus(mesh_data *m, double cx, double cz, double R, double rt, int nu, int nv)
{
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            float p[4][3], n[4][3];
            for (int k = 0; k < 4; k++) {
                double u = 2 * M_PI * (i + (k == 1 || k == 2)) / nu, v = 2 * M_PI * (j + (k >= 2)) / nv;
                double nx = cos(v) * cos(u), nz = cos(v) * sin(u), ny = sin(v);
                n[k][0] = (float)nx; n[k][1] = (float)ny; n[k][2] = (float)nz;
                p[k][0] = (float)(cx + (R + rt * cos(v)) * cos(u));
                p[k][1] = (float)(rt * sin(v));
                p[k][2] = (float)(cz + (R + rt * cos(v)) * sin(u));
            }
            push(m, p[0], n[0]); push(m, p[1], n[1]); push(m, p[2], n[2]);
            push(m, p[0], n[0]); push(m, p[2], n[2]); push(m, p[3], n[3]);
        }
}

static void sphere(mesh_data *m, double cx, double cy, double cz, double r, int nu, int nv)
{
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            float p[4][3], n[4][3];
            for (int k = 0; k < 4; k++) {
                double u = 2 * M_PI * (i + (k == 1 || k == 2)) / nu, v = M_PI * (j + (k >= 2)) / nv - M_PI / 2;
                n[k][0] = (float)(cos(v) * cos(u)); n[k][1] = (float)(cos(v) * sin(u)); n[k][2] = (float)sin(v);
                for (int c = 0; c < 3; c++) p[k][c] = (float)((c == 0 ? cx : c == 1 ? cy : cz) + r * n[k][c]);
            }
            push(m, p[0], n[0]); push(m, p[1], n[1]); push(m, p[2], n[2]);
            push(m, p[0], n[0]); push(m, p[2], n[2]); push(m, p[3], n[3]);
        }
}

/* ---- renderer ---- */

struct rc_renderer {
    const rc_model *model;
    int w, h;
    OSMesaContext ctx;
    unsigned char *osbuf;
    GLuint prog, fbo_ms, rb_color, rb_depth, fbo, rb_resolve;
    GLint u_model, u_viewproj, u_color, u_light;
    mesh meshes[MAX_MESHES];
    int n_meshes;
    float viewproj[16];
    unsigned char *pixels;       /* w*h*4, cairo ARGB32, top row first */
    float *road_v;               /* road ribbon vertices */
    struct rc_renderer *helper;  /* a second context: every other frame is drawn by a second thread */
};

static const char *const vs_src =
    "#version 330 core\n"
    "layout(location = 0) in vec3 pos;\n"
    "layout(location = 1) in vec3 nrm;\n"
    "uniform mat4 model, viewproj;\n"
    "out vec3 n_world;\n"
    "void main() {\n"
    "  n_world = mat3(model) * nrm;\n"
    "  gl_Position = viewproj * model * vec4(pos, 1.0);\n"
    "}\n";

static const char *const fs_src =
    "#version 330 core\n"
    "in vec3 n_world;\n"
    "uniform vec3 color, light;\n"
    "out vec4 frag;\n"
    "void main() {\n"
    "  vec3 n = normalize(n_world);\n"
    "  float d = abs(dot(n, light));\n"
    "  vec3 h = normalize(light + vec3(0.0, -1.0, 0.0));\n"
    "  float s = pow(max(dot(n, h), 0.0), 24.0);\n"
    "  frag = vec4(color * (0.32 + 0.68 * d) + vec3(0.25 * s), 1.0);\n"
    "}\n";

static GLuint shader(GLenum type, const char *src, char *why, size_t n)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        snprintf(why, n, "shader compilation failed: %s", log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

static void upload(mesh *me, const mesh_data *d)
{
    glGenVertexArrays(1, &me->vao);
    glBindVertexArray(me->vao);
    glGenBuffers(1, &me->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, me->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)d->nv * 6 * (GLsizeiptr)sizeof(float), d->v, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)(3 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    me->nv = d->nv;
}

static mesh *add_mesh(rc_renderer *r, mesh_data *d, attach_kind a, rc_body_id body, float cr, float cg, float cb)
{
    if (r->n_meshes >= MAX_MESHES || d->nv == 0) { free(d->v); memset(d, 0, sizeof *d); return NULL; }
    mesh *me = &r->meshes[r->n_meshes++];
    memset(me, 0, sizeof *me);
    upload(me, d);
    me->attach = a;
    me->body = body;
    me->color[0] = cr; me->color[1] = cg; me->color[2] = cb;
    free(d->v);
    memset(d, 0, sizeof *d);
    return me;
}

/* A unit cylinder along +x (radius 1, length 1), scaled per frame between two points. */
static void add_line(rc_renderer *r, rc_body_id b0, rc_vec2 p0, rc_body_id b1, rc_vec2 p1, double y, double radius,
                     float cr, float cg, float cb)
{
    mesh_data d = { 0 };
    double a[3] = { 0, 0, 0 }, b[3] = { 1, 0, 0 };
    cylinder(&d, a, b, 1, 14);
    for (int i = 0; i < d.nv; i++) { d.v[i * 6 + 1] *= (float)radius; d.v[i * 6 + 2] *= (float)radius; }
    mesh *me = add_mesh(r, &d, ATTACH_LINE, b0, cr, cg, cb);
    if (!me) return;
    me->b0 = b0; me->b1 = b1; me->p0 = p0; me->p1 = p1; me->y = y;
}

/* The points the vehicle's geometry is built from, in design coordinates (m). */
typedef struct {
    const rc_vehicle *v;
    double up[2], nrm[2];     /* along the steering axis and normal to it */
    rc_vec2 fa, piv;          /* front axle, swingarm pivot */
    double foot[2], head[2];  /* fork foot (axle less the offset), steering head */
    rc_vec2 saddle, bar_p, foot_p;
} vehicle_points;

static vehicle_points vehicle_points_of(const rc_vehicle *v)
{
    vehicle_points g = { .v = v, .up = { -sin(v->caster), cos(v->caster) }, .nrm = { cos(v->caster), sin(v->caster) } };
    g.fa = rc_vehicle_front_axle(v);
    g.foot[0] = g.fa.x - v->fork_offset * g.nrm[0];
    g.foot[1] = g.fa.z - v->fork_offset * g.nrm[1];
    g.head[0] = g.foot[0] + 0.62 * g.up[0];
    g.head[1] = g.foot[1] + 0.62 * g.up[1];
    g.piv = v->swingarm_pivot;
    int si = rc_vehicle_find_point(v, "saddle"), hi = rc_vehicle_find_point(v, "handlebar"), fi = rc_vehicle_find_point(v, "footpeg");
    g.saddle = v->points[si].position;
    g.bar_p = hi >= 0 ? v->points[hi].position : (rc_vec2){ g.head[0] - 0.1, g.head[1] + 0.1 };
    g.foot_p = fi >= 0 ? v->points[fi].position : (rc_vec2){ g.saddle.x + 0.3, 0.3 };
    return g;
}

/* frame: body shell under the saddle, floorboard, leg shield along the steering axis, handlebar */
static void build_frame(rc_renderer *r, mesh_data *d, const vehicle_points *g)
{
    const rc_vec2 piv = g->piv, saddle = g->saddle, bar_p = g->bar_p;
    double floor_z = fmax(piv.z - 0.05, 0.22);
    box(d, 0.5 * (saddle.x - 0.25 + piv.x + 0.05), 0, 0.5 * (floor_z + saddle.z - 0.05),
        0.5 * (piv.x + 0.05 - (saddle.x - 0.25)) + 0.15, 0.14, 0.5 * (saddle.z - 0.05 - floor_z), 0);
    bar(d, piv.x - 0.05, floor_z, g->head[0] - 0.08, floor_z, 0, 0.18, 0.035);
    bar(d, g->head[0] - 0.1 * g->up[0] + 0.02, floor_z, g->head[0], g->head[1], 0, 0.2, 0.05);
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FRAME, 0.78f, 0.12f, 0.10f);
    box(d, saddle.x, 0, saddle.z + 0.02, 0.24, 0.14, 0.04, 0);
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FRAME, 0.15f, 0.15f, 0.16f);
    double hb0[3] = { bar_p.x, -0.33, bar_p.z }, hb1[3] = { bar_p.x, 0.33, bar_p.z };
    cylinder(d, hb0, hb1, 0.014, 10);
    double st0[3] = { g->head[0], 0, g->head[1] }, st1[3] = { bar_p.x, 0, bar_p.z };
    cylinder(d, st0, st1, 0.02, 10);
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FRAME, 0.2f, 0.2f, 0.22f);
}

/* rider: torso, head, thighs, shins, arms */
static void build_rider(rc_renderer *r, mesh_data *d, const vehicle_points *g)
{
    const rc_vec2 saddle = g->saddle, bar_p = g->bar_p, foot_p = g->foot_p;
    double hip[3] = { saddle.x - 0.04, 0, saddle.z + 0.08 };
    double sh[3] = { hip[0] + 0.06, 0, hip[2] + 0.48 };
    double knee[2] = { foot_p.x - 0.02, saddle.z + 0.02 };
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.11 * side;
        double a[3] = { hip[0], y, hip[2] }, k[3] = { knee[0], y, knee[1] }, f[3] = { foot_p.x + 0.04, y, foot_p.z + 0.05 };
        cylinder(d, a, k, 0.065, 12);
        cylinder(d, k, f, 0.05, 12);
        double s0[3] = { sh[0], 0.2 * side, sh[2] - 0.03 }, el[3] = { 0.5 * (sh[0] + bar_p.x), 0.25 * side, 0.5 * (sh[2] + bar_p.z) - 0.06 };
        double hnd[3] = { bar_p.x, 0.28 * side, bar_p.z };
        cylinder(d, s0, el, 0.04, 10);
        cylinder(d, el, hnd, 0.035, 10);
    }
    cylinder(d, hip, sh, 0.15, 16);
    sphere(d, sh[0] + 0.03, 0, sh[2] + 0.13, 0.11, 16, 10);
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FRAME, 0.22f, 0.36f, 0.62f);
}

/* fork stanchions (frame) and sliders (fork), both sides */
static void build_fork(rc_renderer *r, mesh_data *d, const vehicle_points *g)
{
    const double *up = g->up, *foot = g->foot, *head = g->head;
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.085 * side;
        double a[3] = { head[0], y, head[1] }, b[3] = { foot[0] + 0.24 * up[0], y, foot[1] + 0.24 * up[1] };
        cylinder(d, a, b, 0.02, 12);
    }
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FRAME, 0.8f, 0.8f, 0.82f);
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.085 * side;
        double a[3] = { foot[0] - 0.02 * up[0], y, foot[1] - 0.02 * up[1] }, b[3] = { foot[0] + 0.3 * up[0], y, foot[1] + 0.3 * up[1] };
        cylinder(d, a, b, 0.028, 12);
        double ax[3] = { g->fa.x, y, g->fa.z };
        double ft[3] = { foot[0], y, foot[1] };
        cylinder(d, ft, ax, 0.02, 8);
    }
    add_mesh(r, d, ATTACH_BODY, RC_BODY_FORK, 0.25f, 0.25f, 0.27f);
}

/* swingarm or engine unit, and the shock: body (from the upper mount) and rod
 * (to the lower), stretching; the separate damper likewise */
static void build_rear(rc_renderer *r, mesh_data *d, const vehicle_points *g)
{
    const rc_vehicle *v = g->v;
    const rc_vec2 piv = g->piv;
    double Rr = v->rear_wheel.radius;
    bool engine = v->swingarm.mass > 12;
    if (engine) {
        double len = piv.x;
        box(d, 0.5 * piv.x, 0.12, 0.5 * (piv.z + Rr), 0.5 * len + 0.06, 0.07, 0.06 + 0.5 * fabs(piv.z - Rr), atan2(piv.z - Rr, piv.x));
        box(d, 0.65 * piv.x, -0.05, piv.z - 0.04, 0.2 * len + 0.05, 0.12, 0.09, 0);
    } else {
        for (int side = -1; side <= 1; side += 2) bar(d, 0, Rr, piv.x, piv.z, 0.1 * side, 0.02, 0.035);
    }
    add_mesh(r, d, ATTACH_BODY, RC_BODY_SWINGARM, 0.45f, 0.46f, 0.48f);
    double ysh = engine ? -0.14 : 0;
    add_line(r, RC_BODY_FRAME, v->rear.upper_mount, RC_BODY_SWINGARM, v->rear.lower_mount, ysh, 0.022, 0.85f, 0.65f, 0.05f);
    add_line(r, RC_BODY_SWINGARM, v->rear.lower_mount, RC_BODY_FRAME, v->rear.upper_mount, ysh, 0.011, 0.8f, 0.8f, 0.82f);
    if (v->rear.separate_damper)
        add_line(r, RC_BODY_FRAME, v->rear.damper_upper_mount, RC_BODY_SWINGARM, v->rear.damper_lower_mount, -ysh,
                 0.016, 0.3f, 0.3f, 0.32f);
}

/* wheels: tyre, rim, hub, spokes */
static void build_wheels(rc_renderer *r, mesh_data *d, const rc_vehicle *v)
{
    const rc_wheel *wh[2] = { &v->rear_wheel, &v->front_wheel };
    rc_body_id wb[2] = { RC_BODY_REAR_WHEEL, RC_BODY_FRONT_WHEEL };
    double cx[2] = { 0, v->wheelbase }, cz[2] = { v->rear_wheel.radius, v->front_wheel.radius };
    for (int k = 0; k < 2; k++) {
        double R = wh[k]->radius, tr = 0.055;
        torus(d, cx[k], cz[k], R - tr, tr, 40, 10);
        add_mesh(r, d, ATTACH_BODY, wb[k], 0.08f, 0.08f, 0.09f);
        double a[3] = { cx[k], -0.045, cz[k] }, b[3] = { cx[k], 0.045, cz[k] };
        torus(d, cx[k], cz[k], R - 2 * tr, 0.012, 32, 4);
        for (int s = 0; s < 5; s++) {
            double ang = 2 * M_PI * s / 5;
            bar(d, cx[k], cz[k], cx[k] + (R - 2 * tr) * cos(ang), cz[k] + (R - 2 * tr) * sin(ang), 0, 0.012, 0.012);
        }
        add_mesh(r, d, ATTACH_BODY, wb[k], 0.72f, 0.72f, 0.74f);
        cylinder(d, a, b, 0.045, 16);
        add_mesh(r, d, ATTACH_BODY, wb[k], 0.85f, 0.12f, 0.85f); /* magenta hubs: the tests find them */
    }
}

/* The vehicle's geometry, in design coordinates, from the vehicle file. */
static void build_vehicle(rc_renderer *r)
{
    const rc_vehicle *v = rc_model_vehicle(r->model);
    const vehicle_points g = vehicle_points_of(v);
    mesh_data d = { 0 };
    build_frame(r, &d, &g);
    build_rider(r, &d, &g);
    build_fork(r, &d, &g);
    build_rear(r, &d, &g);
    build_wheels(r, &d, v);
}

static void mat_mul(const float a[16], const float b[16], float out[16])
{
    for (int c = 0; c < 4; c++)
        for (int rr = 0; rr < 4; rr++) {
            float s = 0;
            for (int k = 0; k < 4; k++) s += a[k * 4 + rr] * b[c * 4 + k];
            out[c * 4 + rr] = s;
        }
}

/* Column-major view-projection: eye at an angle from the right side,
 * looking at the vehicle's middle, vertical field of view 22 deg. */
static void camera(rc_renderer *r)
{
    const rc_vehicle *v = rc_model_vehicle(r->model);
    double cx = 0.5 * v->wheelbase, cz = 0.78, dist = 6.2;
    double az = 7 * M_PI / 180, el = 4 * M_PI / 180;
    double eye[3] = { cx + dist * sin(az) * cos(el), -dist * cos(az) * cos(el), cz + dist * sin(el) };
    double f[3] = { cx - eye[0], -eye[1], cz - eye[2] }, lf = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; i++) f[i] /= lf;
    double upv[3] = { 0, 0, 1 };
    double s[3] = { f[1] * upv[2] - f[2] * upv[1], f[2] * upv[0] - f[0] * upv[2], f[0] * upv[1] - f[1] * upv[0] };
    double ls = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; i++) s[i] /= ls;
    double u[3] = { s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0] };
    float view[16] = { 0 };
    for (int i = 0; i < 3; i++) {
        view[i * 4 + 0] = (float)s[i];
        view[i * 4 + 1] = (float)u[i];
        view[i * 4 + 2] = (float)-f[i];
    }
    view[12] = (float)-(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    view[13] = (float)-(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    view[14] = (float)(f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
    view[15] = 1;
    double fovy = 21 * M_PI / 180, aspect = (double)r->w / r->h, zn = 0.5, zf = 20;
    double t = 1 / tan(fovy / 2);
    float proj[16] = { 0 };
    proj[0] = (float)(t / aspect);
    proj[5] = (float)-t; /* rows come out top first from glReadPixels: no flip needed */
    proj[10] = (float)((zf + zn) / (zn - zf));
    proj[11] = -1;
    proj[14] = (float)(2 * zf * zn / (zn - zf));
    mat_mul(proj, view, r->viewproj);
}

void rc_renderer_project(const rc_renderer *r, double x, double y, double z, double *px, double *py)
{
    const float *m = r->viewproj;
    double c[4];
    for (int i = 0; i < 4; i++) c[i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i];
    *px = (c[0] / c[3] * 0.5 + 0.5) * r->w;
    *py = (0.5 + c[1] / c[3] * 0.5) * r->h; /* the projection is flipped vertically */
}

static rc_status renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n);
static void renderer_free(rc_renderer *r);

rc_status rc_renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n)
{
    /* two contexts drawing alternate frames in two threads keep both cores
     * busier than one (measured by tests/bench); their GL calls take turns
     * (gl_lock), their overlays and quantising overlap */
    pthread_mutex_lock(&gl_lock);
    rc_status st = renderer_create(m, width, height, out, why, n);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (st == RC_OK && cores > 1 && renderer_create(m, width, height, &(*out)->helper, why, n) != RC_OK)
        (*out)->helper = NULL;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0); /* not left current in the creating thread */
    pthread_mutex_unlock(&gl_lock);
    return st;
}

/* The shader program and its uniforms; false with why set on failure. */
static bool link_program(rc_renderer *r, char *why, size_t n)
{
    GLuint vs = shader(GL_VERTEX_SHADER, vs_src, why, n), fs = vs ? shader(GL_FRAGMENT_SHADER, fs_src, why, n) : 0;
    if (!vs || !fs) return false;
    r->prog = glCreateProgram();
    glAttachShader(r->prog, vs);
    glAttachShader(r->prog, fs);
    glLinkProgram(r->prog);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(r->prog, GL_LINK_STATUS, &ok);
    if (!ok) { snprintf(why, n, "shader program link failed"); return false; }
    r->u_model = glGetUniformLocation(r->prog, "model");
    r->u_viewproj = glGetUniformLocation(r->prog, "viewproj");
    r->u_color = glGetUniformLocation(r->prog, "color");
    r->u_light = glGetUniformLocation(r->prog, "light");
    return true;
}

/* 4x multisampled FBO, resolved into a single-sample one for reading; false
 * with why set when either is incomplete. */
static bool make_framebuffers(rc_renderer *r, int width, int height, char *why, size_t n)
{
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    int samples = max_samples >= 4 ? 4 : max_samples;
    glGenFramebuffers(1, &r->fbo_ms);
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    glGenRenderbuffers(1, &r->rb_color);
    glBindRenderbuffer(GL_RENDERBUFFER, r->rb_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color);
    glGenRenderbuffers(1, &r->rb_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, r->rb_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r->rb_depth);
    GLenum fst = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glGenFramebuffers(1, &r->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    glGenRenderbuffers(1, &r->rb_resolve);
    glBindRenderbuffer(GL_RENDERBUFFER, r->rb_resolve);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_resolve);
    if (fst != GL_FRAMEBUFFER_COMPLETE || glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(why, n, "multisampled framebuffer incomplete (%d samples)", samples);
        return false;
    }
    return true;
}

static rc_status renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n)
{
    *out = NULL;
    rc_renderer *r = calloc(1, sizeof *r);
    if (!r) return RC_ERR_NOMEM;
    r->model = m;
    r->w = width;
    r->h = height;
    static const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                                   OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                   OSMESA_CONTEXT_MINOR_VERSION, 3, 0 };
    r->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    r->osbuf = malloc((size_t)width * height * 4);
    r->pixels = malloc((size_t)width * height * 4);
    r->road_v = malloc((size_t)ROAD_SEGMENTS * 6 * 6 * sizeof(float));
    if (!r->ctx) {
        snprintf(why, n, "OSMesaCreateContextAttribs failed (OpenGL 3.3 core profile, 24-bit depth)");
        renderer_free(r);
        return RC_ERR_GL;
    }
    if (!r->osbuf || !r->pixels || !r->road_v) { renderer_free(r); return RC_ERR_NOMEM; }
    if (!OSMesaMakeCurrent(r->ctx, r->osbuf, GL_UNSIGNED_BYTE, width, height)) {
        snprintf(why, n, "OSMesaMakeCurrent failed for a %dx%d buffer", width, height);
        renderer_free(r);
        return RC_ERR_GL;
    }
    if (!link_program(r, why, n) || !make_framebuffers(r, width, height, why, n)) {
        renderer_free(r);
        return RC_ERR_GL;
    }
    build_vehicle(r);
    /* the road: a ribbon rebuilt each frame */
    mesh_data dd = { 0 };
    float z3[3] = { 0, 0, 0 };
    for (int i = 0; i < ROAD_SEGMENTS * 6; i++) push(&dd, z3, z3);
    mesh *road = add_mesh(r, &dd, ATTACH_ROAD, RC_BODY_FRAME, 0.55f, 0.56f, 0.55f);
    if (road) {
        glBindBuffer(GL_ARRAY_BUFFER, road->vbo);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)ROAD_SEGMENTS * 6 * 6 * (GLsizeiptr)sizeof(float), NULL, GL_DYNAMIC_DRAW);
    }
    camera(r);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_MULTISAMPLE);
    *out = r;
    return RC_OK;
}

/* Frees r and its helper; the caller holds gl_lock. */
static void renderer_free(rc_renderer *r)
{
    if (!r) return;
    renderer_free(r->helper);
    if (r->ctx) OSMesaDestroyContext(r->ctx);
    free(r->osbuf);
    free(r->pixels);
    free(r->road_v);
    free(r);
}

void rc_renderer_destroy(rc_renderer *r)
{
    pthread_mutex_lock(&gl_lock);
    renderer_free(r);
    pthread_mutex_unlock(&gl_lock);
}

/* Model matrix of a rigid body pose (planar: rotation about y). */
static void pose_matrix(double tx, double tz, double ang, float m[16])
{
    memset(m, 0, 16 * sizeof *m);
    double c = cos(ang), s = sin(ang);
    m[0] = (float)c; m[2] = (float)s;
    m[5] = 1;
    m[8] = (float)-s; m[10] = (float)c;
    m[12] = (float)tx; m[14] = (float)tz;
    m[15] = 1;
}

static void world_point(const rc_model *mo, rc_body_id b, rc_vec2 p, const double *q, double out[2])
{
    rc_model_point(mo, b, p, q, out, NULL);
}

const unsigned char *rc_renderer_draw(rc_renderer *r, const double *q, double (*road)(double x, void *user),
                                      void *user, int *stride)
{
    pthread_mutex_lock(&gl_lock);
    OSMesaMakeCurrent(r->ctx, r->osbuf, GL_UNSIGNED_BYTE, r->w, r->h);
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    glViewport(0, 0, r->w, r->h);
    glClearColor(0.93f, 0.95f, 0.98f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(r->prog);
    glUniformMatrix4fv(r->u_viewproj, 1, GL_FALSE, r->viewproj);
    float light[3] = { 0.35f, -0.75f, 0.56f };
    glUniform3fv(r->u_light, 1, light);
    /* frame motion about its surge: the camera follows the vehicle */
    double qv[RC_NQ];
    memcpy(qv, q, sizeof qv);
    qv[RC_Q_X] = 0;
    for (int i = 0; i < r->n_meshes; i++) {
        mesh *me = &r->meshes[i];
        float m[16];
        if (me->attach == ATTACH_BODY) {
            double tx, tz, ang;
            rc_model_pose(r->model, me->body, qv, &tx, &tz, &ang);
            pose_matrix(tx, tz, ang, m);
        } else if (me->attach == ATTACH_LINE) {
            double a[2], b[2];
            world_point(r->model, me->b0, me->p0, qv, a);
            world_point(r->model, me->b1, me->p1, qv, b);
            double L = hypot(b[0] - a[0], b[1] - a[1]), ang = atan2(b[1] - a[1], b[0] - a[0]);
            pose_matrix(a[0], a[1], ang, m);
            /* stretch along the line: body 60 %, rod the full length */
            double k = me->color[0] > 0.84f ? 0.6 * L : L;
            for (int j = 0; j < 3; j++) m[j] *= (float)k;
            m[13] = (float)me->y;
        } else {
            /* road ribbon y in [-0.6, 0.6] along x in [-2, 3.5], elevation from the profile */
            float *rv = r->road_v;
            int nv = 0;
            for (int s = 0; s < ROAD_SEGMENTS; s++) {
                double x0 = -2 + 5.5 * s / ROAD_SEGMENTS, x1 = -2 + 5.5 * (s + 1) / ROAD_SEGMENTS;
                double z0 = road ? road(x0, user) : 0, z1 = road ? road(x1, user) : 0;
                double nx = -(z1 - z0), nz = x1 - x0, ln = hypot(nx, nz);
                nx /= ln;
                nz /= ln;
                float p[6][3] = { { (float)x0, -0.6f, (float)z0 }, { (float)x1, -0.6f, (float)z1 }, { (float)x1, 0.6f, (float)z1 },
                                  { (float)x0, -0.6f, (float)z0 }, { (float)x1, 0.6f, (float)z1 }, { (float)x0, 0.6f, (float)z0 } };
                for (int k = 0; k < 6; k++) {
                    memcpy(&rv[nv * 6], p[k], 3 * sizeof(float));
                    rv[nv * 6 + 3] = (float)nx;
                    rv[nv * 6 + 4] = 0;
                    rv[nv * 6 + 5] = (float)nz;
                    nv++;
                }
            }
            glBindBuffer(GL_ARRAY_BUFFER, me->vbo);
            glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)nv * 6 * (GLsizeiptr)sizeof(float), rv);
            pose_matrix(0, 0, 0, m);
        }
        glUniformMatrix4fv(r->u_model, 1, GL_FALSE, m);
        glUniform3fv(r->u_color, 1, me->color);
        glBindVertexArray(me->vao);
        glDrawArrays(GL_TRIANGLES, 0, me->nv);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo);
    glBlitFramebuffer(0, 0, r->w, r->h, 0, 0, r->w, r->h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, r->w, r->h, GL_BGRA, GL_UNSIGNED_BYTE, r->pixels);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    pthread_mutex_unlock(&gl_lock);
    *stride = r->w * 4;
    return r->pixels;
}


int rc_renderer_width(const rc_renderer *r) { return r->w; }
int rc_renderer_height(const rc_renderer *r) { return r->h; }
rc_renderer *rc_renderer_helper(rc_renderer *r) { return r->helper; }
