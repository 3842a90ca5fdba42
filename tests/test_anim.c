/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Animations: wheel centres in a rendered frame where the kinematics put
 * them, GIF89a structure (frame count, loop extension), a loop that closes,
 * frames that are not blank and move, and byte-identical runs; renderers
 * drawing in two threads at once give the frames of one thread. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gif_lib.h>

#include "check.h"
#include "ridecomfort/ridecomfort.h"
#include "ridecomfort/anim.h"

static rc_model *model;
static rc_vehicle veh;
static rc_trim trim;

/* Centroid of the magenta hub pixels (red and blue high and alike, green
 * low) in columns [x0, x1). */
static bool hub_centroid(const unsigned char *px, int w, int h, int stride, int x0, int x1, double *cx, double *cy)
{
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < h; y++)
        for (int x = x0; x < x1; x++) {
            const unsigned char *p = px + (size_t)y * stride + 4 * x; /* B, G, R, A */
            if (p[2] > 110 && p[0] > 110 && p[1] < 70 && abs(p[2] - p[0]) < 50) { sx += x + 0.5; sy += y + 0.5; n++; }
        }
    if (n < 10) return false;
    *cx = sx / n;
    *cy = sy / n;
    return true;
}

static void test_projection(void)
{
    rc_renderer *r;
    char why[300];
    rc_status st = rc_renderer_create(model, 640, 360, &r, why, sizeof why);
    CHECK(st == RC_OK, "renderer: %s", why);
    if (st != RC_OK) return;
    /* a displaced state: heave, pitch, both suspensions */
    double q[RC_NQ];
    memcpy(q, trim.state.q, sizeof q);
    q[RC_Q_Z] += 0.04;
    q[RC_Q_PITCH] += 0.06;
    q[RC_Q_FORK] += 0.02;
    q[RC_Q_SWINGARM] -= 0.05;
    int stride;
    const unsigned char *px = rc_renderer_draw(r, q, NULL, NULL, &stride);
    rc_vec2 axle[2] = { { 0, veh.rear_wheel.radius }, rc_vehicle_front_axle(&veh) };
    rc_body_id body[2] = { RC_BODY_REAR_WHEEL, RC_BODY_FRONT_WHEEL };
    double ppx[2], ppy[2];
    for (int k = 0; k < 2; k++) {
        double w[2];
        q[RC_Q_X] = 0;
        rc_model_point(model, body[k], axle[k], q, w, NULL);
        /* the visible face of the hub is its near end, 45 mm towards the camera */
        rc_renderer_project(r, w[0], -0.045, w[1], &ppx[k], &ppy[k]);
    }
    int mid = (int)(0.5 * (ppx[0] + ppx[1]));
    for (int k = 0; k < 2; k++) {
        double cx, cy;
        bool ok = hub_centroid(px, 640, 360, stride, k ? mid : 0, k ? 640 : mid, &cx, &cy);
        CHECK(ok, "hub %d not found", k);
        /* the hub is a disc 90 mm across (~10 px): its centroid within 2 px */
        if (ok) {
            CHECK_NEAR(cx, ppx[k], 0, 2.0);
            CHECK_NEAR(cy, ppy[k], 0, 2.0);
        }
    }
    rc_renderer_destroy(r);
}

static unsigned char *slurp(const char *path, long *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *b = malloc((size_t)*n);
    if (b && fread(b, 1, (size_t)*n, f) != (size_t)*n) { free(b); b = NULL; }
    fclose(f);
    return b;
}

/* Mean absolute difference of two decoded GIF frames (palette colours). */
static double frame_diff(const GifFileType *g, int a, int b)
{
    const SavedImage *A = &g->SavedImages[a], *B = &g->SavedImages[b];
    int n = g->SWidth * g->SHeight;
    double s = 0;
    for (int i = 0; i < n; i++) {
        GifColorType ca = A->ImageDesc.ColorMap->Colors[A->RasterBits[i]], cb = B->ImageDesc.ColorMap->Colors[B->RasterBits[i]];
        s += abs(ca.Red - cb.Red) + abs(ca.Green - cb.Green) + abs(ca.Blue - cb.Blue);
    }
    return s / (3.0 * n);
}

static void test_gif(void)
{
    rc_linear lin;
    rc_linearize(model, &trim, RC_LINEARIZE_STEP, &lin);
    rc_modes md;
    CHECK(rc_modes_compute(model, &trim, &lin, &md) == RC_OK, "modes");
    const rc_mode *pitch = NULL;
    for (int i = 0; i < md.n; i++)
        if (!strcmp(md.mode[i].name, "pitch")) pitch = &md.mode[i];
    CHECK(pitch != NULL, "pitch mode");
    if (!pitch) return;
    rc_anim_options o = rc_anim_defaults();
    o.width = 320;
    o.height = 180;
    o.frames = 24;
    rc_renderer *r;
    char why[300];
    if (rc_renderer_create(model, o.width, o.height, &r, why, sizeof why) != RC_OK) { CHECK(0, "%s", why); return; }
    char d1[] = "/tmp/rc-anim-a-XXXXXX", d2[] = "/tmp/rc-anim-b-XXXXXX";
    CHECK(mkdtemp(d1) && mkdtemp(d2), "mkdtemp");
    CHECK(rc_anim_mode(r, model, &trim, pitch, &o, d1, NULL, why, sizeof why) == RC_OK, "%s", why);
    CHECK(rc_anim_mode(r, model, &trim, pitch, &o, d2, NULL, why, sizeof why) == RC_OK, "%s", why);
    rc_renderer_destroy(r);
    char p1[300], p2[300], k1[300];
    snprintf(p1, sizeof p1, "%s/pitch.gif", d1);
    snprintf(p2, sizeof p2, "%s/pitch.gif", d2);
    snprintf(k1, sizeof k1, "%s/pitch-keyframes.png", d1);
    long n1 = 0, n2 = 0;
    unsigned char *b1 = slurp(p1, &n1), *b2 = slurp(p2, &n2);
    CHECK(b1 && b2 && n1 == n2 && !memcmp(b1, b2, (size_t)n1), "two runs differ");
    CHECK(b1 && n1 > 6 && !memcmp(b1, "GIF89a", 6), "not GIF89a");
    free(b1);
    free(b2);
    CHECK(access(k1, R_OK) == 0, "keyframes missing");
    int err;
    GifFileType *g = DGifOpenFileName(p1, &err);
    CHECK(g && DGifSlurp(g) == GIF_OK, "decode");
    if (!g) return;
    CHECK(g->ImageCount == 24, "frames %d", g->ImageCount);
    CHECK(g->SWidth == 320 && g->SHeight == 180, "size %dx%d", g->SWidth, g->SHeight);
    /* the NETSCAPE2.0 application extension: loop forever */
    /* (giflib attaches the extensions before an image to that image) */
    bool loop = false;
    const SavedImage *s0 = &g->SavedImages[0];
    for (int i = 0; i < s0->ExtensionBlockCount; i++)
        if (s0->ExtensionBlocks[i].Function == APPLICATION_EXT_FUNC_CODE && s0->ExtensionBlocks[i].ByteCount == 11 &&
            !memcmp(s0->ExtensionBlocks[i].Bytes, "NETSCAPE2.0", 11)) loop = true;
    CHECK(loop, "no loop extension");
    /* every frame has its own palette, is not blank, and moves */
    double dmax = 0, dmin = INFINITY;
    for (int k = 0; k < g->ImageCount; k++) {
        CHECK(g->SavedImages[k].ImageDesc.ColorMap != NULL, "frame %d without a local palette", k);
        int n = g->SWidth * g->SHeight, dark = 0;
        for (int i = 0; i < n; i++) {
            GifColorType c = g->SavedImages[k].ImageDesc.ColorMap->Colors[g->SavedImages[k].RasterBits[i]];
            dark += c.Red + c.Green + c.Blue < 300;
        }
        CHECK(dark > n / 20, "frame %d nearly blank (%d dark pixels)", k, dark);
        if (k + 1 < g->ImageCount) {
            double dd = frame_diff(g, k, k + 1);
            dmax = fmax(dmax, dd);
            dmin = fmin(dmin, dd);
        }
    }
    CHECK(dmin > 0, "consecutive frames identical");
    /* the loop closes: last to first is a step like the others (phases
     * 2 pi k / N: the wrap is one step), within the spread of the steps */
    double wrap = frame_diff(g, g->ImageCount - 1, 0);
    CHECK(wrap > 0.5 * dmin && wrap < 1.5 * dmax, "wrap step %g outside [%g, %g]", wrap, dmin, dmax);
    DGifCloseFile(g, &err);
    char cmd[200];
    snprintf(cmd, sizeof cmd, "rm -rf %s %s", d1, d2);
    CHECK(system(cmd) == 0, "cleanup");
}

/* Two renderers of the same size drawing in two threads at once (as the
 * animations' main and helper contexts do): OSMesa gives both one shared
 * window-system buffer, so without the renderer's lock their draws
 * corrupt each other (seen as a segmentation fault under load). Each
 * thread's frames must equal the same poses drawn alone, byte for byte. */
enum { NPOSE = 6, NROUND = 10, TW = 160, TH = 90 };

typedef struct {
    rc_renderer *r;
    const unsigned char *ref;   /* NPOSE reference frames of TW*TH*4 */
    int first, mismatches;
} draw_job;

static void pose(int k, double *q)
{
    for (int c = 0; c < RC_NQ; c++) q[c] = trim.state.q[c];
    q[RC_Q_Z] += 0.03 * sin(2 * M_PI * k / NPOSE);
}

static void *draw_thread(void *arg)
{
    draw_job *j = arg;
    for (int i = 0; i < NROUND * NPOSE; i++) {
        int k = (j->first + i) % NPOSE, stride;
        double q[RC_NQ];
        pose(k, q);
        const unsigned char *px = rc_renderer_draw(j->r, q, NULL, NULL, &stride);
        if (stride != TW * 4 || memcmp(px, j->ref + (size_t)k * TW * TH * 4, (size_t)TW * TH * 4)) j->mismatches++;
    }
    return NULL;
}

static void test_two_threads(void)
{
    rc_renderer *a, *b;
    char why[256];
    if (rc_renderer_create(model, TW, TH, &a, why, sizeof why) != RC_OK) { CHECK(0, "%s", why); return; }
    if (rc_renderer_create(model, TW, TH, &b, why, sizeof why) != RC_OK) { CHECK(0, "%s", why); rc_renderer_destroy(a); return; }
    unsigned char *ref = malloc((size_t)NPOSE * TW * TH * 4);
    CHECK(ref != NULL, "out of memory");
    for (int k = 0; ref && k < NPOSE; k++) {
        double q[RC_NQ];
        int stride;
        pose(k, q);
        memcpy(ref + (size_t)k * TW * TH * 4, rc_renderer_draw(a, q, NULL, NULL, &stride), (size_t)TW * TH * 4);
    }
    draw_job ja = { a, ref, 0, 0 }, jb = { b, ref, NPOSE / 2, 0 };
    pthread_t th;
    if (ref && pthread_create(&th, NULL, draw_thread, &jb) == 0) {
        draw_thread(&ja);
        pthread_join(th, NULL);
        /* exact: the same poses through the same GL state */
        CHECK(ja.mismatches == 0 && jb.mismatches == 0, "frames differ from the single-thread ones: %d and %d of %d",
              ja.mismatches, jb.mismatches, NROUND * NPOSE);
    }
    free(ref);
    rc_renderer_destroy(b);
    rc_renderer_destroy(a);
}

int main(void)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/vehicles/scooter150.yaml", RC_SOURCE_DIR);
    rc_diag_list d = { 0 };
    if (rc_config_load_vehicle(path, &veh, &d) != RC_OK) return 1;
    rc_model_create(&veh, &model);
    if (rc_trim_solve(model, 20, &trim) != RC_OK) return 1;
    test_projection();
    test_gif();
    test_two_threads();
    rc_model_destroy(model);
    return CHECK_DONE();
}
