/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mode-shape and forced-response animations from the renderer's frames:
 * overlay, GIF89a (per-frame palettes) or animated WebP, keyframe strips. */
#include "ridecomfort/anim.h"

#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gif_lib.h>
#include <cairo.h>

#include "output.h"
#include "rc_version.h"
#include "render.h"
#include "text.h"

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
        bad = !cmap[k] || !index[k] ? 2 : 0; /* 2: out of memory */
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
        q->failed = 2; /* out of memory */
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
        int e = quantize_one(q->f, k, q->index, q->cmap, R, G, B);
        if (e || gif_put_frame(q, k)) {
            pthread_mutex_lock(&q->lock);
            if (q->failed != 2) q->failed = e == 2 ? 2 : 1;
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

/* A looping GIF89a on an open file: screen, NETSCAPE2.0 loop extension and
 * a comment extension with the provenance; the frames follow (gif_put_frame), each with its own palette and delay. */
static GifFileType *gif_open(FILE *f, int w, int h, const char *comment)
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
    bad |= EGifPutComment(g, comment) != GIF_OK;
    if (bad) { EGifCloseFile(g, &err); return NULL; }
    return g;
}

#ifdef RC_HAVE_WEBP
#include <webp/encode.h>
#include <webp/mux.h>

/* Text for XML character data. */
static void xml_escape(const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = in; *p && k + 7 < n; p++) {
        const char *e = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : NULL;
        if (e) { memcpy(out + k, e, strlen(e)); k += strlen(e); }
        else out[k++] = *p;
    }
    out[k] = 0;
}

/* The assembled animation with an XMP chunk (dc:description = the
 * provenance, xmp:CreatorTool = the tool). */
static int webp_add_xmp(WebPData *data, const char *comment)
{
    char desc[2400], xmp[3200];
    xml_escape(comment, desc, sizeof desc);
    int len = snprintf(xmp, sizeof xmp,
        "<?xpacket begin=\"\xef\xbb\xbf\" id=\"W5M0MpCehiHzreSzNTczkc9d\"?>"
        "<x:xmpmeta xmlns:x=\"adobe:ns:meta/\"><rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">"
        "<rdf:Description rdf:about=\"\" xmlns:dc=\"http://purl.org/dc/elements/1.1/\" "
        "xmlns:xmp=\"http://ns.adobe.com/xap/1.0/\"><xmp:CreatorTool>ridecomfort %s</xmp:CreatorTool>"
        "<dc:description><rdf:Alt><rdf:li xml:lang=\"x-default\">%s</rdf:li></rdf:Alt></dc:description>"
        "</rdf:Description></rdf:RDF></x:xmpmeta><?xpacket end=\"r\"?>", RC_VERSION, desc);
    WebPMux *mux = WebPMuxCreate(data, 1);
    if (!mux) return -1;
    WebPData chunk = { (const uint8_t *)xmp, (size_t)len }, out;
    WebPDataInit(&out);
    int bad = WebPMuxSetChunk(mux, "XMP ", &chunk, 1) != WEBP_MUX_OK || WebPMuxAssemble(mux, &out) != WEBP_MUX_OK;
    WebPMuxDelete(mux);
    if (bad) { WebPDataClear(&out); return -1; }
    WebPDataClear(data);
    *data = out;
    return 0;
}

static int write_webp(const frames *f, const char *dir, const char *name, double period_s, const char *comment)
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
    if (!bad) bad |= webp_add_xmp(&data, comment);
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
/* A copy of the pixels of an image surface (flushed). */
static int image_copy(cairo_surface_t *s, rc_image *out)
{
    cairo_surface_flush(s);
    int h = cairo_image_surface_get_height(s), stride = cairo_image_surface_get_stride(s);
    out->data = malloc((size_t)stride * h);
    if (!out->data) return -1;
    memcpy(out->data, cairo_image_surface_get_data(s), (size_t)stride * h);
    out->width = cairo_image_surface_get_width(s);
    out->height = h;
    out->stride = stride;
    return 0;
}

void rc_image_clear(rc_image *im)
{
    if (!im) return;
    free(im->data);
    *im = (rc_image){ 0 };
}

static int write_keyframes(const frames *f, int n, const char **labels, const int *which, const char *dir,
                           const char *name, rc_image *out)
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
    if (out && image_copy(s, out)) { cairo_surface_destroy(s); return -1; }
    rc_outfile o;
    if (rc_out_open(&o, dir, name)) { cairo_surface_destroy(s); return -1; }
    cairo_status_t st = cairo_surface_write_to_png_stream(s, png_write, o.f);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) { rc_out_abort(&o); return -1; }
    return rc_out_commit(&o);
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
    const rc_anim_options *o;
    bool nomem;               /* a frame's overlay text could not be laid out (rc_text_nomem of this thread) */
} render_job;

static void render_frames(render_job *j)
{
    rc_text_nomem = false;
    for (int k = j->first; k < j->fr->n; k += j->step) {
        j->render(j->r, k, j->fr->rgb[k], j->user);
        if (j->q) quantizer_frame_done(j->q, k);
        if (j->first == 0 && j->o->progress) j->o->progress(j->o->progress_user, j->what, k + 1, j->fr->n);
    }
    j->nomem = rc_text_nomem;
    rc_text_nomem = false;
}

static void *render_worker(void *arg)
{
    render_frames(arg);
    return NULL;
}

/* What an animation is and how it is written. */
typedef struct {
    const char *dir, *base;   /* DIR/<base>.gif and DIR/<base>-keyframes.png */
    const char *what;         /* progress label */
    const char *comment;      /* provenance: GIF comment, WebP XMP */
    double period_s;          /* > 0: keyframes labelled by time in a loop of that length, else by phase */
    rc_image *keyframes;      /* receives the keyframe strip, or NULL */
} anim_target;

/* The quantiser's per-frame arrays, lock and frame delay; false when out of memory. */
static bool quantizer_init(quantizer *q, const frames *fr, const rc_anim_options *o)
{
    *q = (quantizer){ .f = fr };
    q->index = calloc((size_t)fr->n, sizeof *q->index);
    q->cmap = calloc((size_t)fr->n, sizeof *q->cmap);
    q->ready = calloc((size_t)fr->n, sizeof *q->ready);
    if (!q->index || !q->cmap || !q->ready) {
        free(q->index); free(q->cmap); free(q->ready);
        return false;
    }
    pthread_mutex_init(&q->lock, NULL);
    pthread_cond_init(&q->more, NULL);
    q->delay = (int)lround(100 * o->period_s / fr->n);
    if (q->delay < 2) q->delay = 2;
    return true;
}

/* The frames' palettes and indices left by a failed GIF, and the arrays. */
static void quantizer_free(quantizer *q)
{
    for (int k = 0; k < q->f->n; k++) { free(q->index[k]); GifFreeMapObject(q->cmap[k]); }
    free(q->index);
    free(q->cmap);
}

/* DIR/<file> opened and the GIF's header written into it; false (nothing
 * left open) when either fails. */
static bool gif_begin(quantizer *q, rc_outfile *out, const anim_target *tg, const char *file)
{
    if (rc_out_open(out, tg->dir, file) != 0) return false;
    q->gif = gif_open(out->f, q->f->w, q->f->h, tg->comment);
    if (!q->gif) rc_out_abort(out);
    return q->gif != NULL;
}

/* The GIF closed: committed when every frame went in, else removed; -1 when
 * it was never opened (out NULL). */
static int gif_end(quantizer *q, rc_outfile *out)
{
    if (!out) return -1;
    int err;
    int bad = q->failed | (EGifCloseFile(q->gif, &err) != GIF_OK);
    if (bad) {
        rc_out_abort(out);
        return bad;
    }
    return rc_out_commit(out);
}

/* The animated WebP; -2 (and the reason) when this build has no WebP support. */
static int webp_out(const frames *fr, const anim_target *tg, const char *file, const rc_anim_options *o,
                    char *why, size_t n)
{
#ifdef RC_HAVE_WEBP
    (void)why;
    (void)n;
    return write_webp(fr, tg->dir, file, o->period_s, tg->comment);
#else
    (void)fr;
    (void)tg;
    (void)file;
    (void)o;
    snprintf(why, n, "this build has no WebP support (libwebp-dev was not found)");
    return -2;
#endif
}

/* Every frame rendered, by the renderer and its helper context (when it has
 * one) on a second thread, the GIF's quantiser (q; NULL for WebP) on a third,
 * appending frames as they are ready; true when a frame's text or the
 * quantising ran out of memory. */
static bool render_all(rc_renderer *r, frames *fr, const rc_anim_options *o, quantizer *q, render_fn render,
                       void *user, const char *what)
{
    pthread_t th, th2;
    int threaded = q && pthread_create(&th, NULL, quantize_worker, q) == 0;
    render_job main_job = { r, fr, q, render, user, what, 0, rc_renderer_helper(r) ? 2 : 1, o, false };
    render_job helper_job = { rc_renderer_helper(r), fr, q, render, user, what, 1, 2, o, false };
    int helper = rc_renderer_helper(r) && pthread_create(&th2, NULL, render_worker, &helper_job) == 0;
    if (!helper) main_job.step = 1;
    render_frames(&main_job);
    if (helper) pthread_join(th2, NULL);
    if (threaded) pthread_join(th, NULL);
    else if (q) quantize_loop(q, false);
    return main_job.nomem || (helper && helper_job.nomem) || (q && q->failed == 2);
}

/* DIR/<base>-keyframes.png: o->keyframes frames (6 by default, at most 32)
 * evenly spaced, labelled by time in the loop or by phase. */
static rc_status keyframe_strip(const frames *fr, const rc_anim_options *o, const anim_target *tg, char *why,
                                size_t n)
{
    int nk = o->keyframes > 0 ? o->keyframes : 6, which[32];
    char lab[32][32], file[160];
    const char *labels[32];
    if (nk > 32) nk = 32;
    for (int i = 0; i < nk; i++) {
        which[i] = i * fr->n / nk;
        if (tg->period_s > 0) snprintf(lab[i], sizeof lab[i], "t = %.2f s", tg->period_s * which[i] / fr->n);
        else snprintf(lab[i], sizeof lab[i], "%.0f\u00b0", 360.0 * which[i] / fr->n);
        labels[i] = lab[i];
    }
    snprintf(file, sizeof file, "%s-keyframes.png", tg->base);
    rc_text_nomem = false;
    int kbad = write_keyframes(fr, nk, labels, which, tg->dir, file, tg->keyframes);
    if (rc_text_nomem) { /* a label could not be laid out */
        rc_text_nomem = false;
        snprintf(why, n, "while drawing %s/%s", tg->dir, file);
        return RC_ERR_NOMEM;
    }
    if (kbad) {
        snprintf(why, n, "cannot write %s/%s", tg->dir, file);
        return RC_ERR_IO;
    }
    return RC_OK;
}

/* One animation: its frames rendered and written as GIF or WebP, then its
 * keyframe strip. */
static rc_status animate(rc_renderer *r, frames *fr, const rc_anim_options *o, const anim_target *tg,
                         render_fn render, void *user, char *why, size_t n)
{
    quantizer q;
    if (!quantizer_init(&q, fr, o)) {
        snprintf(why, n, "while drawing %s", tg->base);
        return RC_ERR_NOMEM;
    }
    char file[160];
    snprintf(file, sizeof file, "%s.%s", tg->base, o->webp ? "webp" : "gif");
    rc_outfile gif_file;
    bool gif_ok = !o->webp && gif_begin(&q, &gif_file, tg, file);
    if (!o->webp && !gif_ok) q.failed = 1;
    bool nomem = render_all(r, fr, o, o->webp ? NULL : &q, render, user, tg->what);
    free(q.ready);
    pthread_mutex_destroy(&q.lock);
    pthread_cond_destroy(&q.more);
    /* out of memory drawing a frame's text or quantising: nothing of this animation is written */
    if (nomem) q.failed = 1;
    int bad = o->webp ? (nomem ? 0 : webp_out(fr, tg, file, o, why, n)) : gif_end(&q, gif_ok ? &gif_file : NULL);
    quantizer_free(&q);
    if (nomem) { snprintf(why, n, "while drawing %s/%s", tg->dir, file); return RC_ERR_NOMEM; }
    if (bad == -2) return RC_ERR_IO;
    if (bad) { snprintf(why, n, "cannot write %s/%s", tg->dir, file); return RC_ERR_IO; }
    return keyframe_strip(fr, o, tg, why, n);
}

rc_anim_options rc_anim_defaults(void)
{
    rc_anim_options o = { 640, 360, 48, 2.0, 0.06, false, 6, NULL, NULL, false };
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
    if (!f->rgb) f->n = 0; /* no frame list, no frames: the callers see n below the frames asked for */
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

/* Loop timing: the options' frames over period_s, or with real_time the
 * motion's own period life_s in as many frames of at least 20 ms as fit
 * (at least 8, at most o->frames). */
static rc_anim_options loop_timing(const rc_anim_options *o, double life_s)
{
    rc_anim_options t = *o;
    if (o->real_time) {
        long n = lround(life_s / 0.02);
        t.frames = n < 8 ? 8 : n > o->frames ? o->frames : (int)n;
        t.period_s = life_s;
    }
    return t;
}

/* Playback length of one loop as written: GIF delays are whole centiseconds
 * (at least 2), WebP timestamps whole milliseconds. */
static double playback_s(const rc_anim_options *o)
{
    if (o->webp) return o->frames * lround(1000 * o->period_s / o->frames) / 1000.0;
    long cs = lround(100 * o->period_s / o->frames);
    return o->frames * (cs < 2 ? 2 : cs) / 100.0;
}

/* "played 5.1x slower than life" from the loop's playback and life lengths. */
static void time_scale(double play_s, double life_s, bool ascii, char *out, size_t n)
{
    double k = play_s / life_s;
    const char *x = ascii ? "x" : "\u00d7";
    if (fabs(k - 1) < 0.05) snprintf(out, n, "played in real time");
    else if (k > 1) snprintf(out, n, "played %.2g%s slower than life", k, x);
    else snprintf(out, n, "played %.2g%s faster than life", 1 / k, x);
}

rc_status rc_anim_mode(rc_renderer *r, const rc_model *m, const rc_trim *t, const rc_mode *mode,
                       const rc_anim_options *opt, const char *dir, rc_image *keyframes, char *why, size_t n)
{
    if (mode->overdamped || !(mode->frequency_hz > 0)) {
        snprintf(why, n, "mode '%s' is overdamped (eigenvalue %.4g 1/s): it does not oscillate", mode->name,
                 mode->eigen_re);
        return RC_ERR_INPUT;
    }
    rc_anim_options oo = loop_timing(opt, 1 / mode->frequency_hz);
    const rc_anim_options *o = &oo;
    if (rc_renderer_width(r) != o->width || rc_renderer_height(r) != o->height) { snprintf(why, n, "renderer size differs from the options"); return RC_ERR_IO; }
    double complex a[RC_NQ];
    for (int c = 0; c < RC_NQ; c++) a[c] = mode->shape_re[c] + I * mode->shape_im[c];
    double peak = peak_motion(m, t->state.q, a);
    double scale = peak > 0 ? o->peak_m / peak : 0;
    frames *fr = frames_alloc(o->width, o->height, o->frames);
    if (!fr || fr->n != o->frames) { frames_free(fr); return RC_ERR_NOMEM; }
    char l1[160], l2[300], base[96], ts[64], ts_ascii[64], comment[1200];
    double play = playback_s(o);
    time_scale(play, 1 / mode->frequency_hz, false, ts, sizeof ts);
    time_scale(play, 1 / mode->frequency_hz, true, ts_ascii, sizeof ts_ascii);
    safe_name(mode->name, base, sizeof base);
    snprintf(l1, sizeof l1, "%c%s mode", toupper_ascii(mode->name[0]), mode->name + 1);
    snprintf(l2, sizeof l2, "%.2f Hz, damping %.0f %%  (at %.4g m/s); %s", mode->frequency_hz,
             100 * mode->damping_ratio, t->speed, ts);
    snprintf(comment, sizeof comment,
             "ridecomfort %s; vehicle: %s; mode: %s; frequency %.4g Hz; damping ratio %.4g; trim speed %.4g m/s; "
             "magnification x%.4g (largest point motion %.0f mm); %d frames in %.3g s per %.4g s cycle, %s",
             RC_VERSION, rc_model_vehicle(m)->name, mode->name, mode->frequency_hz, mode->damping_ratio, t->speed,
             scale, 1e3 * o->peak_m, o->frames, play, 1 / mode->frequency_hz, ts_ascii);
    mode_job job = { r, t, o, a, scale, l1, l2, mode };
    anim_target tg = { dir, base, mode->name, comment, 0, keyframes };
    rc_status st = animate(r, fr, o, &tg, render_mode_frame, &job, why, n);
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
                         const rc_road_input *road, const rc_anim_options *opt, const char *dir, const char *name,
                         char *why, size_t n)
{
    const rc_vehicle *v = rc_model_vehicle(m);
    rc_forced *fo;
    rc_status st = rc_forced_create(lin, road, v->wheelbase, &fo);
    if (st != RC_OK) { snprintf(why, n, "forced response: %s", rc_status_str(st)); return st; }
    double T = rc_forced_period(fo);
    rc_anim_options oo = loop_timing(opt, T);
    const rc_anim_options *o = &oo;
    frames *fr = frames_alloc(o->width, o->height, o->frames);
    if (!fr || fr->n != o->frames) { frames_free(fr); rc_forced_destroy(fo); return RC_ERR_NOMEM; }
    double V = t->speed, play = playback_s(o);
    char l1[160], l2[300], what[160], ts[64], ts_ascii[64], comment[1200];
    time_scale(play, T, false, ts, sizeof ts);
    time_scale(play, T, true, ts_ascii, sizeof ts_ascii);
    snprintf(l1, sizeof l1, "%s", road->bump ? "Riding over a bump" : "Riding on a sine road");
    if (road->bump) snprintf(what, sizeof what, "bump %.0f mm high, %.2f m long", 1e3 * road->height_m, road->length_m);
    else snprintf(what, sizeof what, "amplitude %.0f mm at %.2f Hz (wavelength %.2f m)", 1e3 * road->height_m,
                  road->frequency_hz, V / road->frequency_hz);
    snprintf(l2, sizeof l2, "%s, at %.4g m/s; %s", what, V, ts);
    snprintf(comment, sizeof comment,
             "ridecomfort %s; vehicle: %s; forced response: %s; trim speed %.4g m/s; magnification x1 (true scale); "
             "%d frames in %.3g s per %.4g s of motion, %s", RC_VERSION, v->name, what, V, o->frames, play, T, ts_ascii);
    forced_job job = { t, o, fo, l1, l2 };
    anim_target tg = { dir, name, name, comment, T, NULL };
    st = animate(r, fr, o, &tg, render_forced_frame, &job, why, n);
    frames_free(fr);
    rc_forced_destroy(fo);
    return st;
}
