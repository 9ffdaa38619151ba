/* pgl_clip.c -- clipping in clip space (ES 3.0 §2.17), the divide by w and the viewport
 * transform (§2.13.1), then the hand-off to the back end.
 *
 * Clip volume: -w <= x, y, z <= w, plus a guard plane w >= W_MIN = 2^-40.  Inside the
 * six frustum planes w >= 0 already holds (|x| <= w); the guard plane removes the two
 * cases the frustum leaves: w == 0 (x = y = z = w = 0 is "inside") and w so small that
 * 1/w overflows float32 (below 2^-128) or makes the back end's perspective sums
 * (attribute * 1/w) overflow.  With w >= 2^-40, 1/w <= 2^40 leaves 2^88 of headroom for
 * attribute magnitudes.
 * A primitive with a vertex at 0 < w < W_MIN is first scaled as a whole by a power of
 * two 2^m (every coordinate of every vertex; rescale() below): the same projective
 * points and the same perspective-correct interpolation (eq. 3.10 is a ratio of the
 * 1/w_i, unchanged by one common factor), but the small w now lies on or above the
 * guard plane.  Without it the plane would cut away all but a sliver of a triangle such
 * as (-1,-1,0,1) (1,-1,0,1) (0,1e-30,0,1e-30), whose apex is NDC (0, 1): almost all of
 * its visible part has w < 2^-40.  m is bounded so that no coordinate overflows.
 * DEVIATION: gl_FragCoord.w of a primitive so scaled is 2^-m / w_clip.
 * DEVIATION: Mesa's draw clipper (draw_pipe_clip.c) has no such plane and divides by
 * the interpolated w as it is; what the scale cannot lift above 2^-40 (w spread over
 * more than 2^160 within one primitive) renders nothing here.
 * DEVIATION: x and y are clipped to the frustum, not to a guard band as llvmpipe does,
 * and intersections are computed in double (Mesa: float, from the outside vertex); new
 * vertices therefore differ from llvmpipe's by rounding only.
 *
 * Shared edges: an intersection is always computed for the (inside, outside) pair, in
 * double, from the plane distances of those two vertices only (starting from the one
 * nearer the plane, lerp()), then snapped onto the plane -- so two triangles that
 * share an edge make bit-identical new vertices on it whichever direction each walks
 * it.  Planes are tested against the current polygon's vertices (not the original
 * outcodes), so both triangles take the same decision for the same edge even when a
 * new vertex lands a rounding error outside a plane its parents were inside.
 *
 * Non-finite positions: a vertex with a NaN or infinite clip coordinate has no defined
 * place; its primitive is discarded (counted in primitives_clipped).  Nothing non-finite
 * reaches the back end.
 *
 * Every pgl_vertex_out, vary and flat pointer handed to the back end is valid for that
 * call only (clipped vertices live in reused scratch and stack storage).
 *
 * primitives_clipped counts primitives that were not trivially accepted (crossing a
 * plane, wholly outside, or non-finite); PGL_STAGE_CLIP is set when there is one.
 */
#include <math.h>
#include <string.h>

#include "pgl_front.h"

static const float W_MIN = 0x1p-40f;

static float rf(const uint32_t *rec, int k) { float v; memcpy(&v, rec + k, 4); return v; }

static void wf(uint32_t *rec, int k, float v) { memcpy(rec + k, &v, 4); }

static uint8_t outcode(const uint32_t *rec)
{
    float x = rf(rec, 0), y = rf(rec, 1), z = rf(rec, 2), w = rf(rec, 3);
    if (!isfinite(x) || !isfinite(y) || !isfinite(z) || !isfinite(w))
        return PGL_OUT_BAD;
    uint8_t c = 0;
    c |= (uint8_t)((w < W_MIN) ? PGL_OUT_W : 0);
    c |= (uint8_t)((x < -w) ? PGL_OUT_LEFT : 0);
    c |= (uint8_t)((x > w) ? PGL_OUT_RIGHT : 0);
    c |= (uint8_t)((y < -w) ? PGL_OUT_BOTTOM : 0);
    c |= (uint8_t)((y > w) ? PGL_OUT_TOP : 0);
    c |= (uint8_t)((z < -w) ? PGL_OUT_NEAR : 0);
    c |= (uint8_t)((z > w) ? PGL_OUT_FAR : 0);
    return c;
}

/* Signed distance to plane p (>= 0 inside), in double: exact sign, no overflow. */
static double plane_dist(const uint32_t *rec, int p)
{
    double w = rf(rec, 3);
    switch (p) {
    case 0: return w - (double)W_MIN;
    case 1: return w + rf(rec, 0);
    case 2: return w - rf(rec, 0);
    case 3: return w + rf(rec, 1);
    case 4: return w - rf(rec, 1);
    case 5: return w + rf(rec, 2);
    default: return w - rf(rec, 2);
    }
}

/* dst = the point of segment va-vb where plane p's distance (da at va, db at vb,
 * opposite signs) is zero, then exactly onto plane p; point size and flat words from
 * va.  It is interpolated from the endpoint nearer the plane, so the fraction keeps its
 * relative precision: from the far one, a fraction such as 1 - 1e-30 rounds to 1 in
 * double and the new vertex lands on the far endpoint, off the segment.  The choice
 * depends on the pair alone, so a shared edge still gives identical bits. */
static void lerp(const pgl_front *f, const uint32_t *va, const uint32_t *vb, double da,
                 double db, int p, uint32_t *dst)
{
    int near_b = fabs(db) < fabs(da);
    const uint32_t *from = near_b ? vb : va, *to = near_b ? va : vb;
    double t = near_b ? db / (db - da) : da / (da - db);
    for (int k = 0; k < 4; k++) {
        double a = rf(from, k), b = rf(to, k);
        wf(dst, k, (float)(a + t * (b - a)));
    }
    float w = rf(dst, 3);
    switch (p) {
    case 0: wf(dst, 3, W_MIN); break;
    case 1: wf(dst, 0, -w); break;
    case 2: wf(dst, 0, w); break;
    case 3: wf(dst, 1, -w); break;
    case 4: wf(dst, 1, w); break;
    case 5: wf(dst, 2, -w); break;
    default: wf(dst, 2, w); break;
    }
    dst[PGL_REC_PSIZE] = va[PGL_REC_PSIZE];
    const int32_t *interp = f->d->varying_interp;
    for (int32_t k = PGL_REC_VARY; k < PGL_REC_VARY + f->nvary; k++) {
        if (interp && interp[k - PGL_REC_VARY] == PGL_INTERP_FLAT) {
            dst[k] = va[k];   /* bits are never blended; the back end reads `flat` */
        } else {
            double a = rf(from, k), b = rf(to, k);
            wf(dst, k, (float)(a + t * (b - a)));
        }
    }
}

void pgl_clip_setup(pgl_front *f)
{
    const pgl_draw *d = f->d;
    /* ES 3.0 §2.13.1: xw = (px/2) xd + ox, ox = x + px/2; zw = ((f-n)/2) zd + (n+f)/2 */
    f->scale[0] = (float)d->viewport[2] * 0.5f;
    f->scale[1] = (float)d->viewport[3] * 0.5f;
    f->trans[0] = (float)d->viewport[0] + f->scale[0];
    f->trans[1] = (float)d->viewport[1] + f->scale[1];
    f->scale[2] = (d->depth_range[1] - d->depth_range[0]) * 0.5f;
    f->trans[2] = (d->depth_range[0] + d->depth_range[1]) * 0.5f;
}

/* NaN-safe clamp to [-1, 1]: a no-op for a vertex inside the volume but for the last
 * ulp that x * (1/w) may add. */
static float clamp1(float v)
{
    if (!(v >= -1.0f))
        return -1.0f;
    return v > 1.0f ? 1.0f : v;
}

/* Divide by w and viewport transform, in Mesa's order (draw_cliptest_tmp.h):
 * x * (1/w) * scale + translate, each step rounded to float32. */
static void to_window(const pgl_front *f, const uint32_t *rec, pgl_vertex_out *o)
{
    float w = rf(rec, 3);
    float oow = 1.0f / (w < W_MIN ? W_MIN : w);
    float ndc[3];
    for (int k = 0; k < 3; k++)
        ndc[k] = clamp1(rf(rec, k) * oow);
    o->x = ndc[0] * f->scale[0] + f->trans[0];
    o->y = ndc[1] * f->scale[1] + f->trans[1];
    o->z = ndc[2] * f->scale[2] + f->trans[2];
    o->inv_w = oow;
    float ps = rf(rec, PGL_REC_PSIZE);
    o->point_size = isnan(ps) ? 1.0f : ps;
    o->vary = rec + PGL_REC_VARY;
}

static const uint32_t *record(const pgl_front *f, int32_t i)
{
    return f->rec + (size_t)i * f->rec_words;
}

void pgl_clip_prepare(pgl_front *f, int64_t n)
{
    for (int64_t i = 0; i < n; i++) {
        const uint32_t *r = record(f, (int32_t)i);
        f->code[i] = outcode(r);
        if (f->code[i] == 0)
            to_window(f, r, &f->win[i]);
    }
}

/* Copies the n vertices v[] scaled by 2^m into store (records) and points v[] at the
 * copies, when a vertex has 0 < w < W_MIN (see the top of the file); m lifts the
 * smallest such w to [W_MIN, 2 W_MIN) unless the largest magnitude would pass 2^126.
 * Exact: a power of two scales every float32 exactly short of overflow. */
static void rescale(const pgl_front *f, const uint32_t **v, int n, uint32_t *store)
{
    float wmin = W_MIN, big = 0.0f;
    for (int i = 0; i < n; i++) {
        float w = rf(v[i], 3);
        wmin = w > 0.0f && w < wmin ? w : wmin;
        for (int k = 0; k < 4; k++)
            big = fabsf(rf(v[i], k)) > big ? fabsf(rf(v[i], k)) : big;
    }
    if (wmin == W_MIN)
        return;
    int ew, eb;
    frexpf(wmin, &ew);   /* wmin in [2^(ew-1), 2^ew) */
    frexpf(big, &eb);    /* every |coordinate| < 2^eb */
    int m = -39 - ew;    /* wmin * 2^m in [2^-40, 2^-39) */
    m = m < 126 - eb ? m : 126 - eb;
    if (m <= 0)
        return;
    for (int i = 0; i < n; i++) {
        uint32_t *r = store + (size_t)i * f->rec_words;
        memcpy(r, v[i], f->rec_words * sizeof *r);
        for (int k = 0; k < 4; k++)
            wf(r, k, ldexpf(rf(v[i], k), m));
        v[i] = r;
    }
}

/* Counts a primitive that was not trivially accepted; 1 when it may still be visible.
 * All vertices below the guard plane is no trivial reject: rescale() may lift them. */
static int needs_clip(pgl_front *f, uint8_t or_code, uint8_t and_code)
{
    f->d->stats.primitives_clipped++;
    f->d->stats.stages |= PGL_STAGE_CLIP;
    return !(or_code & PGL_OUT_BAD) && (and_code & ~PGL_OUT_W) == 0;
}

void pgl_clip_point(pgl_front *f, int32_t a)
{
    if (!f->be)
        return;
    pgl_vertex_out w;
    if (f->code[a] != 0) {   /* §2.17: a point outside the volume is discarded */
        const uint32_t *v[1] = {record(f, a)};
        if (!needs_clip(f, f->code[a], f->code[a]))
            return;
        rescale(f, v, 1, f->scratch);   /* inside but for the guard plane: lift it */
        if (outcode(v[0]) != 0)
            return;
        to_window(f, v[0], &w);
    } else {
        w = f->win[a];   /* read only now: a rejected point never touches its window */
    }
    f->d->stats.primitives_after_clip++;
    pgl_backend_point(f->be, &w);
}

void pgl_clip_line(pgl_front *f, int32_t a, int32_t b)
{
    if (!f->be)
        return;
    const uint32_t *ra = record(f, a), *rb = record(f, b);
    uint8_t ca = f->code[a], cb = f->code[b];
    if ((ca | cb) == 0) {
        f->d->stats.primitives_after_clip++;
        pgl_backend_line(f->be, &f->win[a], &f->win[b], rb + PGL_REC_VARY);
        return;
    }
    if (!needs_clip(f, (uint8_t)(ca | cb), (uint8_t)(ca & cb)))
        return;
    const uint32_t *ends[2] = {ra, rb};
    rescale(f, ends, 2, f->scratch + 2 * f->rec_words);   /* [0, 2) hold new ends */
    ra = ends[0];
    rb = ends[1];
    /* Liang-Barsky: each endpoint moves toward the other by the largest fraction any
     * plane it is outside of asks for.  Each endpoint's fraction depends on the pair
     * alone, not on the direction the segment is walked. */
    double t[2] = {0.0, 0.0};
    int plane[2] = {-1, -1};
    for (int p = 0; p < PGL_OUT_PLANES; p++) {
        double da = plane_dist(ra, p), db = plane_dist(rb, p);
        if (da < 0.0 && db < 0.0)
            return;
        if (da < 0.0 && da / (da - db) > t[0]) { t[0] = da / (da - db); plane[0] = p; }
        if (db < 0.0 && db / (db - da) > t[1]) { t[1] = db / (db - da); plane[1] = p; }
    }
    if (t[0] + t[1] > 1.0)
        return;   /* the segment misses the volume */
    pgl_vertex_out w[2];
    const uint32_t *end[2] = {ra, rb};
    for (int e = 0; e < 2; e++) {
        const uint32_t *r = end[e];
        if (plane[e] >= 0) {
            uint32_t *s = f->scratch + (size_t)e * f->rec_words;
            lerp(f, end[e], end[1 - e], plane_dist(end[e], plane[e]),
                 plane_dist(end[1 - e], plane[e]), plane[e], s);
            r = s;
        }
        to_window(f, r, &w[e]);
    }
    f->d->stats.primitives_after_clip++;
    pgl_backend_line(f->be, &w[0], &w[1], rb + PGL_REC_VARY);
}

enum { MAX_POLY = 16 };

typedef struct {
    const uint32_t *v[MAX_POLY];
    int n;
} poly;

/* One Sutherland-Hodgman pass against plane p.  Returns 0 when nothing remains (or in
 * the unreachable case that rounding made the polygon too complex for the buffers). */
static int clip_pass(pgl_front *f, poly *pg, int p, int *used)
{
    double dist[MAX_POLY];
    int inside = 0;
    for (int i = 0; i < pg->n; i++) {
        dist[i] = plane_dist(pg->v[i], p);
        inside += dist[i] >= 0.0;
    }
    if (inside == pg->n)
        return 1;
    if (inside == 0)
        return 0;
    poly out;
    out.n = 0;
    for (int i = 0; i < pg->n; i++) {
        int j = (i + 1) % pg->n;
        int in_i = dist[i] >= 0.0, in_j = dist[j] >= 0.0;
        if (in_i) {
            if (out.n == MAX_POLY)
                return 0;
            out.v[out.n++] = pg->v[i];
        }
        if (in_i != in_j) {
            if (out.n == MAX_POLY || *used == PGL_CLIP_SCRATCH)
                return 0;
            const uint32_t *vin = in_i ? pg->v[i] : pg->v[j];
            const uint32_t *vout = in_i ? pg->v[j] : pg->v[i];
            double din = in_i ? dist[i] : dist[j], dout = in_i ? dist[j] : dist[i];
            uint32_t *s = f->scratch + (size_t)(*used)++ * f->rec_words;
            lerp(f, vin, vout, din, dout, p, s);
            out.v[out.n++] = s;
        }
    }
    *pg = out;
    return pg->n >= 3;
}

void pgl_clip_triangle(pgl_front *f, int32_t a, int32_t b, int32_t c)
{
    if (!f->be)
        return;
    const uint32_t *flat = record(f, c) + PGL_REC_VARY;   /* provoking = last vertex */
    uint8_t ca = f->code[a], cb = f->code[b], cc = f->code[c];
    if ((ca | cb | cc) == 0) {
        f->d->stats.primitives_after_clip++;
        pgl_backend_triangle(f->be, &f->win[a], &f->win[b], &f->win[c], flat);
        return;
    }
    if (!needs_clip(f, (uint8_t)(ca | cb | cc), (uint8_t)(ca & cb & cc)))
        return;
    poly pg = {{record(f, a), record(f, b), record(f, c)}, 3};
    rescale(f, pg.v, 3, f->scratch);
    int used = 3;   /* 3 + 2 new vertices per plane <= PGL_CLIP_SCRATCH */
    for (int p = 0; p < PGL_OUT_PLANES; p++)
        if (!clip_pass(f, &pg, p, &used))
            return;
    pgl_vertex_out w[MAX_POLY];
    for (int i = 0; i < pg.n; i++)
        to_window(f, pg.v[i], &w[i]);
    /* Fan in polygon order, each triangle a rotation of (0, i, i+1) so it keeps the
     * original winding; written (i, i+1, 0) as Mesa's emit_poly does for last-vertex
     * provoking (draw_pipe_clip.c), so setup sees the vertices in llvmpipe's order. */
    for (int i = 1; i + 1 < pg.n; i++) {
        f->d->stats.primitives_after_clip++;
        pgl_backend_triangle(f->be, &w[i], &w[i + 1], &w[0], flat);
    }
}
