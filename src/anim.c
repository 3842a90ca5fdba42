/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Off-screen 3D rendering of the vehicle (OSMesa, OpenGL 3.3 core, 4x MSAA
 * FBO), mode-shape and forced-response animations, GIF and WebP writers. */
#define GL_GLEXT_PROTOTYPES 1
#include "ridecomfort/anim.h"

#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <gif_lib.h>
#include <cairo.h>

#include "output.h"
#include "ridecomfort/frf.h"
#include "text.h"

#define MAX_MESHES 64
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

/* The vehicle's geometry, in design coordinates, from the vehicle file. */
static void build_vehicle(rc_renderer *r)
{
    const rc_vehicle *v = rc_model_vehicle(r->model);
    mesh_data d = { 0 };
    double Rf = v->front_wheel.radius, Rr = v->rear_wheel.radius, p = v->wheelbase;
    double up[2] = { -sin(v->caster), cos(v->caster) }, nrm[2] = { cos(v->caster), sin(v->caster) };
    rc_vec2 fa = rc_vehicle_front_axle(v);
    double foot[2] = { fa.x - v->fork_offset * nrm[0], fa.z - v->fork_offset * nrm[1] };
    double head[2] = { foot[0] + 0.62 * up[0], foot[1] + 0.62 * up[1] };
    rc_vec2 piv = v->swingarm_pivot;
    int si = rc_vehicle_find_point(v, "saddle"), hi = rc_vehicle_find_point(v, "handlebar"), fi = rc_vehicle_find_point(v, "footpeg");
    rc_vec2 saddle = v->points[si].position;
    rc_vec2 bar_p = hi >= 0 ? v->points[hi].position : (rc_vec2){ head[0] - 0.1, head[1] + 0.1 };
    rc_vec2 foot_p = fi >= 0 ? v->points[fi].position : (rc_vec2){ saddle.x + 0.3, 0.3 };

    /* frame: body shell under the saddle, floorboard, leg shield along the steering axis, handlebar */
    double floor_z = fmax(piv.z - 0.05, 0.22);
    box(&d, 0.5 * (saddle.x - 0.25 + piv.x + 0.05), 0, 0.5 * (floor_z + saddle.z - 0.05),
        0.5 * (piv.x + 0.05 - (saddle.x - 0.25)) + 0.15, 0.14, 0.5 * (saddle.z - 0.05 - floor_z), 0);
    bar(&d, piv.x - 0.05, floor_z, head[0] - 0.08, floor_z, 0, 0.18, 0.035);
    bar(&d, head[0] - 0.1 * up[0] + 0.02, floor_z, head[0], head[1], 0, 0.2, 0.05);
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FRAME, 0.78f, 0.12f, 0.10f);
    box(&d, saddle.x, 0, saddle.z + 0.02, 0.24, 0.14, 0.04, 0);
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FRAME, 0.15f, 0.15f, 0.16f);
    double hb0[3] = { bar_p.x, -0.33, bar_p.z }, hb1[3] = { bar_p.x, 0.33, bar_p.z };
    cylinder(&d, hb0, hb1, 0.014, 10);
    double st0[3] = { head[0], 0, head[1] }, st1[3] = { bar_p.x, 0, bar_p.z };
    cylinder(&d, st0, st1, 0.02, 10);
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FRAME, 0.2f, 0.2f, 0.22f);

    /* rider: torso, head, thighs, shins, arms */
    double hip[3] = { saddle.x - 0.04, 0, saddle.z + 0.08 };
    double sh[3] = { hip[0] + 0.06, 0, hip[2] + 0.48 };
    double knee[2] = { foot_p.x - 0.02, saddle.z + 0.02 };
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.11 * side;
        double a[3] = { hip[0], y, hip[2] }, k[3] = { knee[0], y, knee[1] }, f[3] = { foot_p.x + 0.04, y, foot_p.z + 0.05 };
        cylinder(&d, a, k, 0.065, 12);
        cylinder(&d, k, f, 0.05, 12);
        double s0[3] = { sh[0], 0.2 * side, sh[2] - 0.03 }, el[3] = { 0.5 * (sh[0] + bar_p.x), 0.25 * side, 0.5 * (sh[2] + bar_p.z) - 0.06 };
        double hnd[3] = { bar_p.x, 0.28 * side, bar_p.z };
        cylinder(&d, s0, el, 0.04, 10);
        cylinder(&d, el, hnd, 0.035, 10);
    }
    cylinder(&d, hip, sh, 0.15, 16);
    sphere(&d, sh[0] + 0.03, 0, sh[2] + 0.13, 0.11, 16, 10);
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FRAME, 0.22f, 0.36f, 0.62f);

    /* fork stanchions (frame) and sliders (fork), both sides */
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.085 * side;
        double a[3] = { head[0], y, head[1] }, b[3] = { foot[0] + 0.24 * up[0], y, foot[1] + 0.24 * up[1] };
        cylinder(&d, a, b, 0.02, 12);
    }
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FRAME, 0.8f, 0.8f, 0.82f);
    for (int side = -1; side <= 1; side += 2) {
        double y = 0.085 * side;
        double a[3] = { foot[0] - 0.02 * up[0], y, foot[1] - 0.02 * up[1] }, b[3] = { foot[0] + 0.3 * up[0], y, foot[1] + 0.3 * up[1] };
        cylinder(&d, a, b, 0.028, 12);
        double ax[3] = { fa.x, y, fa.z };
        double ft[3] = { foot[0], y, foot[1] };
        cylinder(&d, ft, ax, 0.02, 8);
    }
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_FORK, 0.25f, 0.25f, 0.27f);

    /* swingarm or engine unit */
    bool engine = v->swingarm.mass > 12;
    if (engine) {
        double len = piv.x;
        box(&d, 0.5 * piv.x, 0.12, 0.5 * (piv.z + Rr), 0.5 * len + 0.06, 0.07, 0.06 + 0.5 * fabs(piv.z - Rr), atan2(piv.z - Rr, piv.x));
        box(&d, 0.65 * piv.x, -0.05, piv.z - 0.04, 0.2 * len + 0.05, 0.12, 0.09, 0);
    } else {
        for (int side = -1; side <= 1; side += 2) bar(&d, 0, Rr, piv.x, piv.z, 0.1 * side, 0.02, 0.035);
    }
    add_mesh(r, &d, ATTACH_BODY, RC_BODY_SWINGARM, 0.45f, 0.46f, 0.48f);

    /* shock: body (from the upper mount) and rod (to the lower), stretching; spring coil on the body */
    double ysh = engine ? -0.14 : 0;
    add_line(r, RC_BODY_FRAME, v->rear.upper_mount, RC_BODY_SWINGARM, v->rear.lower_mount, ysh, 0.022, 0.85f, 0.65f, 0.05f);
    add_line(r, RC_BODY_SWINGARM, v->rear.lower_mount, RC_BODY_FRAME, v->rear.upper_mount, ysh, 0.011, 0.8f, 0.8f, 0.82f);
    if (v->rear.separate_damper)
        add_line(r, RC_BODY_FRAME, v->rear.damper_upper_mount, RC_BODY_SWINGARM, v->rear.damper_lower_mount, -ysh,
                 0.016, 0.3f, 0.3f, 0.32f);

    /* wheels: tyre, rim, hub, spokes */
    const rc_wheel *wh[2] = { &v->rear_wheel, &v->front_wheel };
    rc_body_id wb[2] = { RC_BODY_REAR_WHEEL, RC_BODY_FRONT_WHEEL };
    double cx[2] = { 0, p }, cz[2] = { Rr, Rf };
    for (int k = 0; k < 2; k++) {
        double R = wh[k]->radius, tr = 0.055;
        torus(&d, cx[k], cz[k], R - tr, tr, 40, 10);
        add_mesh(r, &d, ATTACH_BODY, wb[k], 0.08f, 0.08f, 0.09f);
        double a[3] = { cx[k], -0.045, cz[k] }, b[3] = { cx[k], 0.045, cz[k] };
        torus(&d, cx[k], cz[k], R - 2 * tr, 0.012, 32, 4);
        for (int s = 0; s < 5; s++) {
            double ang = 2 * M_PI * s / 5;
            bar(&d, cx[k], cz[k], cx[k] + (R - 2 * tr) * cos(ang), cz[k] + (R - 2 * tr) * sin(ang), 0, 0.012, 0.012);
        }
        add_mesh(r, &d, ATTACH_BODY, wb[k], 0.72f, 0.72f, 0.74f);
        cylinder(&d, a, b, 0.045, 16);
        add_mesh(r, &d, ATTACH_BODY, wb[k], 0.85f, 0.12f, 0.85f); /* magenta hubs: the tests find them */
    }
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

rc_status rc_renderer_create(const rc_model *m, int width, int height, rc_renderer **out, char *why, size_t n)
{
    /* two contexts drawing alternate frames in two threads keep both cores
     * busier than one (measured by tests/bench) */
    rc_status st = renderer_create(m, width, height, out, why, n);
    if (st != RC_OK) return st;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (cores > 1 && renderer_create(m, width, height, &(*out)->helper, why, n) != RC_OK) (*out)->helper = NULL;
    return RC_OK;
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
        rc_renderer_destroy(r);
        return RC_ERR_GL;
    }
    if (!r->osbuf || !r->pixels || !r->road_v) { rc_renderer_destroy(r); return RC_ERR_NOMEM; }
    if (!OSMesaMakeCurrent(r->ctx, r->osbuf, GL_UNSIGNED_BYTE, width, height)) {
        snprintf(why, n, "OSMesaMakeCurrent failed for a %dx%d buffer", width, height);
        rc_renderer_destroy(r);
        return RC_ERR_GL;
    }
    GLuint vs = shader(GL_VERTEX_SHADER, vs_src, why, n), fs = vs ? shader(GL_FRAGMENT_SHADER, fs_src, why, n) : 0;
    if (!vs || !fs) { rc_renderer_destroy(r); return RC_ERR_GL; }
    r->prog = glCreateProgram();
    glAttachShader(r->prog, vs);
    glAttachShader(r->prog, fs);
    glLinkProgram(r->prog);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(r->prog, GL_LINK_STATUS, &ok);
    if (!ok) { snprintf(why, n, "shader program link failed"); rc_renderer_destroy(r); return RC_ERR_GL; }
    r->u_model = glGetUniformLocation(r->prog, "model");
    r->u_viewproj = glGetUniformLocation(r->prog, "viewproj");
    r->u_color = glGetUniformLocation(r->prog, "color");
    r->u_light = glGetUniformLocation(r->prog, "light");
    /* 4x multisampled FBO, resolved into a single-sample one for reading */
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
        rc_renderer_destroy(r);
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

void rc_renderer_destroy(rc_renderer *r)
{
    if (!r) return;
    rc_renderer_destroy(r->helper);
    if (r->ctx) OSMesaDestroyContext(r->ctx);
    free(r->osbuf);
    free(r->pixels);
    free(r->road_v);
    free(r);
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
    *stride = r->w * 4;
    return r->pixels;
}

/* ---- frames, overlay and writers ---- */

typedef struct {
    int w, h, n;
    unsigned char **rgb;       /* n frames of w*h*4 ARGB32 */
} frames;

static void overlay(unsigned char *px, int w, int h, const char *l1, const char *l2, const char *l3)
{
    cairo_surface_t *s = cairo_image_surface_create_for_data(px, CAIRO_FORMAT_ARGB32, w, h, w * 4);
    cairo_t *cr = cairo_create(s);
    rc_text_setup(cr, true);
    double size = h / 30.0;
    cairo_set_source_rgb(cr, 0.05, 0.05, 0.1);
    rc_text_draw(cr, l1, size * 1.15, size * 0.6, size * 0.3, 0, 0, 0, true);
    rc_text_draw(cr, l2, size * 0.85, size * 0.6, size * 1.75, 0, 0, 0, false);
    rc_text_draw(cr, l3, size * 0.85, size * 0.6, size * 2.85, 0, 0, 0, false);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    cairo_surface_destroy(s);
}

/* Per-frame palettes by median cut (GifQuantizeBuffer), computed and
 * appended to the GIF by a worker thread, in order, while later frames are
 * still being rendered. */
typedef struct {
    const frames *f;
    GifByteType **index;
    ColorMapObject **cmap;
    bool *ready;               /* frame k rendered */
    int rendered, next, failed;
    GifFileType *gif;          /* frames are appended as they are quantised, in order */
    int delay;                 /* centiseconds per frame */
    pthread_mutex_t lock;
    pthread_cond_t more;
} quantizer;

/* giflib's GifQuantizeBuffer is not reentrant (its sort axis is a file
 * static): calls are serialised process-wide. */
static pthread_mutex_t quantize_lock = PTHREAD_MUTEX_INITIALIZER;

static int quantize_one(const frames *f, int k, GifByteType **index, ColorMapObject **cmap, GifByteType *R,
                        GifByteType *G, GifByteType *B)
{
    size_t np = (size_t)f->w * f->h;
    int bad = 0;
    {
        const unsigned char *p = f->rgb[k];
        for (size_t i = 0; i < np; i++) { B[i] = p[4 * i]; G[i] = p[4 * i + 1]; R[i] = p[4 * i + 2]; }
        int size = 256;
        cmap[k] = GifMakeMapObject(256, NULL);
        index[k] = malloc(np);
        bad = !cmap[k] || !index[k];
        if (!bad) {
            pthread_mutex_lock(&quantize_lock);
            bad = GifQuantizeBuffer((unsigned)f->w, (unsigned)f->h, &size, R, G, B, index[k], cmap[k]->Colors) != GIF_OK;
            pthread_mutex_unlock(&quantize_lock);
        }
    }
    return bad;
}

/* Append frame k (quantised) to the GIF and release its buffers. */
static int gif_put_frame(quantizer *q, int k)
{
    const frames *f = q->f;
    GraphicsControlBlock gcb = { .DisposalMode = DISPOSE_DO_NOT, .UserInputFlag = false, .DelayTime = q->delay,
                                 .TransparentColor = NO_TRANSPARENT_COLOR };
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    int bad = EGifPutExtension(q->gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) != GIF_OK;
    bad |= EGifPutImageDesc(q->gif, 0, 0, f->w, f->h, false, q->cmap[k]) != GIF_OK;
    for (int y = 0; y < f->h && !bad; y++) bad |= EGifPutLine(q->gif, q->index[k] + (size_t)y * f->w, f->w) != GIF_OK;
    free(q->index[k]);
    GifFreeMapObject(q->cmap[k]);
    q->index[k] = NULL;
    q->cmap[k] = NULL;
    return bad;
}

/* Claim and quantise frames until none are left; `wait` blocks for frames
 * not yet rendered (the worker), otherwise returns when caught up. */
static void quantize_loop(quantizer *q, bool wait)
{
    size_t np = (size_t)q->f->w * q->f->h;
    GifByteType *R = malloc(np), *G = malloc(np), *B = malloc(np);
    if (!R || !G || !B) {
        free(R); free(G); free(B);
        pthread_mutex_lock(&q->lock);
        q->failed = 1;
        pthread_mutex_unlock(&q->lock);
        return;
    }
    for (;;) {
        pthread_mutex_lock(&q->lock);
        /* frames are claimed in order; the next one may still be rendering */
        while (wait && q->next < q->f->n && !q->ready[q->next]) pthread_cond_wait(&q->more, &q->lock);
        if (q->next >= q->f->n || !q->ready[q->next]) { pthread_mutex_unlock(&q->lock); break; }
        int k = q->next++;
        pthread_mutex_unlock(&q->lock);
        if (quantize_one(q->f, k, q->index, q->cmap, R, G, B) || gif_put_frame(q, k)) {
            pthread_mutex_lock(&q->lock);
            q->failed = 1;
            pthread_mutex_unlock(&q->lock);
        }
    }
    free(R); free(G); free(B);
}

static void *quantize_worker(void *arg)
{
    quantize_loop(arg, true);
    return NULL;
}

static void quantizer_frame_done(quantizer *q, int k)
{
    pthread_mutex_lock(&q->lock);
    q->ready[k] = true;
    q->rendered++;
    pthread_cond_signal(&q->more);
    pthread_mutex_unlock(&q->lock);
}

/* A looping GIF89a on an open file: screen and NETSCAPE2.0 loop extension;
 * the frames follow (gif_put_frame), each with its own palette and delay. */
static GifFileType *gif_open(FILE *f, int w, int h)
{
    fflush(f);
    int err = 0;
    GifFileType *g = EGifOpenFileHandle(dup(fileno(f)), &err);
    if (!g) return NULL;
    EGifSetGifVersion(g, true);
    static unsigned char nab[] = "NETSCAPE2.0", loop[3] = { 1, 0, 0 };
    int bad = EGifPutScreenDesc(g, w, h, 8, 0, NULL) != GIF_OK;
    bad |= EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE) != GIF_OK;
    bad |= EGifPutExtensionBlock(g, 11, nab) != GIF_OK;
    bad |= EGifPutExtensionBlock(g, 3, loop) != GIF_OK;
    bad |= EGifPutExtensionTrailer(g) != GIF_OK;
    if (bad) { EGifCloseFile(g, &err); return NULL; }
    return g;
}

#ifdef RC_HAVE_WEBP
#include <webp/encode.h>
#include <webp/mux.h>

static int write_webp(const frames *f, const char *dir, const char *name, double period_s)
{
    WebPAnimEncoderOptions eo;
    if (!WebPAnimEncoderOptionsInit(&eo)) return -1;
    eo.anim_params.loop_count = 0;
    WebPAnimEncoder *enc = WebPAnimEncoderNew(f->w, f->h, &eo);
    WebPConfig cfg;
    WebPConfigInit(&cfg);
    cfg.quality = 80;
    cfg.method = 2;
    WebPPicture pic;
    WebPPictureInit(&pic);
    pic.width = f->w;
    pic.height = f->h;
    pic.use_argb = 1;
    int bad = !enc || !WebPPictureAlloc(&pic);
    int ms = (int)lround(1000 * period_s / f->n);
    for (int k = 0; k < f->n && !bad; k++) {
        for (int y = 0; y < f->h; y++)
            memcpy(pic.argb + (size_t)y * pic.argb_stride, f->rgb[k] + (size_t)y * f->w * 4, (size_t)f->w * 4);
        bad |= !WebPAnimEncoderAdd(enc, &pic, k * ms, &cfg);
    }
    WebPData data;
    WebPDataInit(&data);
    if (!bad) bad |= !WebPAnimEncoderAdd(enc, NULL, f->n * ms, NULL) || !WebPAnimEncoderAssemble(enc, &data);
    WebPPictureFree(&pic);
    if (enc) WebPAnimEncoderDelete(enc);
    rc_outfile o;
    if (bad || rc_out_open(&o, dir, name)) { WebPDataClear(&data); return -1; }
    bad = fwrite(data.bytes, 1, data.size, o.f) != data.size;
    WebPDataClear(&data);
    if (bad) { rc_out_abort(&o); return -1; }
    return rc_out_commit(&o);
}
#endif

static cairo_status_t png_write(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* A strip of n keyframes, each scaled to half size, with its phase. */
static int write_keyframes(const frames *f, int n, const char **labels, const int *which, const char *dir,
                           const char *name)
{
    int cols = n <= 4 ? n : (n + 1) / 2, rows = (n + cols - 1) / cols;
    double k = 0.5;
    int tw = (int)(f->w * k), th = (int)(f->h * k);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, cols * tw, rows * th);
    cairo_t *cr = cairo_create(s);
    rc_text_setup(cr, true);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (int i = 0; i < n; i++) {
        cairo_surface_t *fr = cairo_image_surface_create_for_data(f->rgb[which[i]], CAIRO_FORMAT_ARGB32, f->w, f->h, f->w * 4);
        cairo_save(cr);
        cairo_translate(cr, (i % cols) * tw, (i / cols) * th);
        cairo_scale(cr, k, k);
        cairo_set_source_surface(cr, fr, 0, 0);
        cairo_paint(cr);
        cairo_restore(cr);
        cairo_surface_destroy(fr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        rc_text_draw(cr, labels[i], th / 14.0, (i % cols) * tw + tw - 6, (i / cols) * th + th - 4, 1, 1, 0, true);
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_set_line_width(cr, 1);
        cairo_rectangle(cr, (i % cols) * tw + 0.5, (i / cols) * th + 0.5, tw - 1, th - 1);
        cairo_stroke(cr);
    }
    cairo_destroy(cr);
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) { cairo_surface_destroy(s); return -1; }
    cairo_status_t st = cairo_surface_write_to_png_stream(s, png_write, o.f);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) { rc_out_abort(&o); return -1; }
    return rc_out_commit(&o);
}

static void progress(const char *what, int k, int n)
{
    if (!isatty(2)) return;
    fprintf(stderr, "\r%s: frame %d/%d", what, k, n);
    if (k == n) fputs("\n", stderr);
}

static char toupper_ascii(char c) { return c >= 'a' && c <= 'z' ? (char)(c - 32) : c; }

static void safe_name(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = in; *p && k + 1 < n; p++) out[k++] = (*p == ' ' || *p == '/') ? '-' : *p;
    out[k] = 0;
}

/* Rendering loop shared by both animations: render(k) fills frame k. */
typedef void (*render_fn)(rc_renderer *r, int k, unsigned char *out, void *user);

typedef struct {
    rc_renderer *r;
    frames *fr;
    quantizer *q;
    render_fn render;
    void *user;
    const char *what;
    int first, step;
} render_job;

static void render_frames(render_job *j)
{
    for (int k = j->first; k < j->fr->n; k += j->step) {
        j->render(j->r, k, j->fr->rgb[k], j->user);
        if (j->q) quantizer_frame_done(j->q, k);
        if (j->first == 0) progress(j->what, k + 1, j->fr->n);
    }
}

static void *render_worker(void *arg)
{
    render_frames(arg);
    return NULL;
}

/* period_s > 0: keyframes labelled by time in a loop of that length, else by phase. */
static rc_status animate(rc_renderer *r, frames *fr, const rc_anim_options *o, const char *dir, const char *base,
                         const char *what, render_fn render, void *user, double period_s, char *why, size_t n)
{
    quantizer q = { .f = fr };
    q.index = calloc((size_t)fr->n, sizeof *q.index);
    q.cmap = calloc((size_t)fr->n, sizeof *q.cmap);
    if (!q.index || !q.cmap) { free(q.index); free(q.cmap); return RC_ERR_NOMEM; }
    pthread_mutex_init(&q.lock, NULL);
    pthread_cond_init(&q.more, NULL);
    q.ready = calloc((size_t)fr->n, sizeof *q.ready);
    char file[160];
    snprintf(file, sizeof file, "%s.%s", base, o->webp ? "webp" : "gif");
    rc_outfile gif_file;
    bool gif_ok = false;
    if (!o->webp && rc_out_open(&gif_file, dir, file) == 0) {
        q.gif = gif_open(gif_file.f, fr->w, fr->h);
        if (!q.gif) rc_out_abort(&gif_file);
        gif_ok = q.gif != NULL;
    }
    q.delay = (int)lround(100 * o->period_s / fr->n);
    if (q.delay < 2) q.delay = 2;
    if (!o->webp && !gif_ok) q.failed = 1;
    pthread_t th, th2;
    int threaded = !o->webp && q.ready && pthread_create(&th, NULL, quantize_worker, &q) == 0;
    render_job main_job = { r, fr, o->webp ? NULL : &q, render, user, what, 0, r->helper ? 2 : 1 };
    render_job helper_job = { r->helper, fr, o->webp ? NULL : &q, render, user, what, 1, 2 };
    int helper = r->helper && pthread_create(&th2, NULL, render_worker, &helper_job) == 0;
    if (!helper) main_job.step = 1;
    render_frames(&main_job);
    if (helper) pthread_join(th2, NULL);
    if (threaded) pthread_join(th, NULL);
    else if (!o->webp) quantize_loop(&q, false);
    free(q.ready);
    pthread_mutex_destroy(&q.lock);
    pthread_cond_destroy(&q.more);
    int bad = 0;
    if (gif_ok) {
        int err;
        bad = q.failed | (EGifCloseFile(q.gif, &err) != GIF_OK);
        if (bad) rc_out_abort(&gif_file);
        else bad = rc_out_commit(&gif_file);
    } else if (!o->webp) {
        bad = -1;
    }
#ifdef RC_HAVE_WEBP
    if (o->webp) bad = write_webp(fr, dir, file, o->period_s);
#else
    if (o->webp) {
        snprintf(why, n, "this build has no WebP support (libwebp-dev was not found)");
        bad = -2;
    }
#endif
    for (int k = 0; k < fr->n; k++) { free(q.index[k]); GifFreeMapObject(q.cmap[k]); }
    free(q.index);
    free(q.cmap);
    if (bad == -2) return RC_ERR_IO;
    if (bad) { snprintf(why, n, "cannot write %s/%s", dir, file); return RC_ERR_IO; }
    int nk = o->keyframes > 0 ? o->keyframes : 6, which[32];
    char lab[32][32];
    const char *labels[32];
    if (nk > 32) nk = 32;
    for (int i = 0; i < nk; i++) {
        which[i] = i * fr->n / nk;
        if (period_s > 0) snprintf(lab[i], sizeof lab[i], "t = %.2f s", period_s * which[i] / fr->n);
        else snprintf(lab[i], sizeof lab[i], "%.0f\u00b0", 360.0 * which[i] / fr->n);
        labels[i] = lab[i];
    }
    snprintf(file, sizeof file, "%s-keyframes.png", base);
    if (write_keyframes(fr, nk, labels, which, dir, file)) { snprintf(why, n, "cannot write %s/%s", dir, file); return RC_ERR_IO; }
    return RC_OK;
}

rc_anim_options rc_anim_defaults(void)
{
    rc_anim_options o = { 640, 360, 48, 2.0, 0.06, false, 6 };
    return o;
}

static frames *frames_alloc(int w, int h, int n)
{
    frames *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->w = w;
    f->h = h;
    f->n = n;
    f->rgb = calloc((size_t)n, sizeof *f->rgb);
    for (int k = 0; f->rgb && k < n; k++) {
        f->rgb[k] = malloc((size_t)w * h * 4);
        if (!f->rgb[k]) { f->n = k; break; }
    }
    return f;
}

static void frames_free(frames *f)
{
    if (!f) return;
    for (int k = 0; f->rgb && k < f->n; k++) free(f->rgb[k]);
    free(f->rgb);
    free(f);
}

/* Largest displacement amplitude (m) of the wheel centres and comfort points
 * for the complex coordinate amplitudes a. */
static double peak_motion(const rc_model *m, const double *q0, const double complex *a)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    double J[2 * RC_NQ], pos[2], worst = 0;
    typedef struct { rc_body_id b; rc_vec2 p; } marked;
    marked pts[RC_MAX_POINTS + 2];
    int np = 0;
    pts[np++] = (marked){ RC_BODY_REAR_WHEEL, { 0, v->rear_wheel.radius } };
    pts[np++] = (marked){ RC_BODY_FRONT_WHEEL, rc_vehicle_front_axle(v) };
    for (int i = 0; i < v->n_points; i++) pts[np++] = (marked){ v->points[i].body, v->points[i].position };
    for (int i = 0; i < np; i++) {
        rc_model_point(m, pts[i].b, pts[i].p, q0, pos, J);
        for (int ax = 0; ax < 2; ax++) {
            double complex d = 0;
            for (int c = 0; c < RC_NQ; c++)
                if (c != RC_Q_X) d += J[ax * RC_NQ + c] * a[c];
            worst = fmax(worst, cabs(d));
        }
    }
    return worst;
}

typedef struct {
    rc_renderer *r;
    const rc_trim *t;
    const rc_anim_options *o;
    const double complex *a;
    double scale;
    const char *l1, *l2;
    const rc_mode *mode;
} mode_job;

static void render_mode_frame(rc_renderer *r, int k, unsigned char *out, void *user)
{
    const mode_job *j = user;
    double ph = 2 * M_PI * k / j->o->frames;
    double q[RC_NQ];
    for (int c = 0; c < RC_NQ; c++) q[c] = j->t->state.q[c] + j->scale * creal(j->a[c] * cexp(I * ph));
    int stride;
    const unsigned char *px = rc_renderer_draw(r, q, NULL, NULL, &stride);
    memcpy(out, px, (size_t)stride * j->o->height);
    char l3[200];
    snprintf(l3, sizeof l3, "phase %3.0f\u00b0   amplitude: largest point motion %.0f mm (model motion \u00d7%.3g)",
             360.0 * k / j->o->frames, 1e3 * j->o->peak_m, j->scale);
    overlay(out, j->o->width, j->o->height, j->l1, j->l2, l3);
}

rc_status rc_anim_mode(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_mode *mode,
                       const rc_anim_options *o, const char *dir, char *why, size_t n)
{
    if (r->w != o->width || r->h != o->height) { snprintf(why, n, "renderer size differs from the options"); return RC_ERR_IO; }
    double complex a[RC_NQ];
    for (int c = 0; c < RC_NQ; c++) a[c] = mode->shape_re[c] + I * mode->shape_im[c];
    double peak = peak_motion(m, t->state.q, a);
    double scale = peak > 0 ? o->peak_m / peak : 0;
    frames *fr = frames_alloc(o->width, o->height, o->frames);
    if (!fr || fr->n != o->frames) { frames_free(fr); return RC_ERR_NOMEM; }
    char l1[160], l2[200], base[96];
    safe_name(mode->name, base, sizeof base);
    snprintf(l1, sizeof l1, "%c%s mode", toupper_ascii(mode->name[0]), mode->name + 1);
    if (mode->overdamped)
        snprintf(l2, sizeof l2, "overdamped: eigenvalue %.4g 1/s", mode->eigen_re);
    else
        snprintf(l2, sizeof l2, "%.2f Hz, damping %.0f %%  (at %.4g m/s)", mode->frequency_hz, 100 * mode->damping_ratio, t->speed);
    mode_job job = { r, t, o, a, scale, l1, l2, mode };
    rc_status st = animate(r, fr, o, dir, base, mode->name, render_mode_frame, &job, 0, why, n);
    frames_free(fr);
    return st;
}

typedef struct {
    const rc_forced *f;
    double t;
} road_ctx;

static double road_at(double x, void *user)
{
    const road_ctx *c = user;
    return rc_forced_road(c->f, x, c->t);
}

typedef struct {
    const rc_trim *t;
    const rc_anim_options *o;
    const rc_forced *forced;
    const char *l1, *l2;
} forced_job;

static void render_forced_frame(rc_renderer *r, int k, unsigned char *out, void *user)
{
    const forced_job *j = user;
    double T = rc_forced_period(j->forced), tt = T * k / j->o->frames;
    double dq[RC_NQ], q[RC_NQ];
    rc_forced_motion(j->forced, tt, dq);
    for (int c = 0; c < RC_NQ; c++) q[c] = j->t->state.q[c] + dq[c];
    road_ctx rc = { j->forced, tt };
    int stride;
    const unsigned char *px = rc_renderer_draw(r, q, road_at, &rc, &stride);
    memcpy(out, px, (size_t)stride * j->o->height);
    char l3[200];
    snprintf(l3, sizeof l3, "t = %.3f s of %.3f s; motion from the linear FRFs, true scale", tt, T);
    overlay(out, j->o->width, j->o->height, j->l1, j->l2, l3);
}

rc_status rc_anim_forced(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_linear *lin,
                         const rc_road_input *road, const rc_anim_options *o, const char *dir, const char *name,
                         char *why, size_t n)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    rc_forced *fo;
    rc_status st = rc_forced_create(lin, road, v->wheelbase, &fo);
    if (st != RC_OK) { snprintf(why, n, "forced response: %s", rc_status_str(st)); return st; }
    frames *fr = frames_alloc(o->width, o->height, o->frames);
    if (!fr || fr->n != o->frames) { frames_free(fr); rc_forced_destroy(fo); return RC_ERR_NOMEM; }
    double V = t->speed;
    char l1[160], l2[200];
    snprintf(l1, sizeof l1, "%s", road->bump ? "Riding over a bump" : "Riding on a sine road");
    if (road->bump) snprintf(l2, sizeof l2, "bump %.0f mm high, %.2f m long, at %.4g m/s", 1e3 * road->height_m, road->length_m, V);
    else snprintf(l2, sizeof l2, "amplitude %.0f mm at %.2f Hz (wavelength %.2f m), %.4g m/s", 1e3 * road->height_m,
                  road->frequency_hz, V / road->frequency_hz, V);
    forced_job job = { t, o, fo, l1, l2 };
    st = animate(r, fr, o, dir, name, name, render_forced_frame, &job, rc_forced_period(fo), why, n);
    frames_free(fr);
    rc_forced_destroy(fo);
    return st;
}
