/* pgl_sampler.h -- what the texture sampler's two files share: pgl_texture.c (the
 * general path, ES 3.0 §3.8.10-3.8.16, and the TEX / TEXFETCH / TEXSIZE instructions)
 * and pgl_texture_fast.c (the UNORM8 2D and cube fast paths).  A fast path must give
 * the general path's result bit for bit, so both compute with the very same helpers:
 * the float <-> bits and clamped conversions, the wraps, one axis of a bilinear
 * footprint, the cube face math (ES 3.0 table 3.21, seamless texels and corners), the
 * mip level choice, as static inline functions here, and the footprint (LOD) of a
 * quad, defined in pgl_texture.c.  Internal to the sampler: the shader VM sees only
 * pgl_texture.h.  The why of each rule (llvmpipe's rounding, measured) is
 * pgl_texture.c's file comment.
 */
#ifndef PGL_SAMPLER_H
#define PGL_SAMPLER_H

#include <math.h>
#include <string.h>
#include "pgl_texture.h"

/* Bodies inlined where they are called: the per-target footprints (constant loop
 * counts) and the fast path's 4-lane steps (constants set up once per loop). */
#if defined(__GNUC__)
#define TEX_INLINE static inline __attribute__((always_inline))
#else
#define TEX_INLINE static inline
#endif

/* ----------------------------------------------------------------------- numbers -- */

static inline float f32(uint32_t u) { float f; memcpy(&f, &u, sizeof f); return f; }
static inline uint32_t u32(float f) { uint32_t u; memcpy(&u, &f, sizeof u); return u; }

/* NaN goes to lo. */
static inline float clampf(float x, float lo, float hi)
{
    x = x > lo ? x : lo;
    return x < hi ? x : hi;
}

/* floor(x) as an int for any float: clamped to +-2^30 first, NaN -> -2^30. */
static inline int32_t ifloor(float x)
{
    float c = clampf(x, -0x1p30f, 0x1p30f);
    int32_t i = (int32_t)c;            /* |c| <= 2^30: defined */
    return (float)i > c ? i - 1 : i;
}

/* x rounded to the nearest integer, ties to even (what SSE2's cvtps2dq does in the
 * default rounding mode, and so llvmpipe's lp_build_iround), for |x| < 2^30: below 2^23
 * adding and removing 2^23 leaves the rounded value (one IEEE rounding), above it every
 * float is an integer already.  NaN -> 0. */
static inline int32_t iround_even(float x)
{
    float c = clampf(x, -0x1p30f, 0x1p30f), m = c < 0.0f ? -0x1p23f : 0x1p23f;
    float r = fabsf(c) < 0x1p23f ? (c + m) - m : c;
    return c == c ? (int32_t)r : 0;
}

/* floor(x / 256) for any int32 x, without a branch or a shift of a negative value:
 * x + 2^31 (in unsigned) is in [0, 2^32), its floor division by 256 is floor(x / 256)
 * + 2^23. */
static inline int32_t div256(int32_t x)
{
    return (int32_t)(((uint32_t)x + 0x80000000u) >> 8) - 0x800000;
}

/* a mod n in [0, n) for n >= 1.  Indices are almost always within one period of the
 * range (coordinates are reduced first, see texel_coord): that case costs two compares,
 * not a division. */
static inline int32_t imod(int32_t a, int32_t n)
{
    if (a >= 0 && a < n)
        return a;
    if (a < 0 && a >= -n)
        return a + n;
    if (a >= n && a - n < n)
        return a - n;
    int32_t r = a % n;
    return r < 0 ? r + n : r;
}

/* s - floor(s) in [0, 1] without a libm call (x86-64's baseline has no SSE4.1
 * roundss) or a branch (the fast path runs it over 4 lanes as one vector): exact for
 * |s| < 2^23; larger floats are integers (fraction 0); NaN and infinities give 0. */
static inline float fract_f(float s)
{
    int big = !(fabsf(s) < 0x1p23f);
    float t = (float)(int32_t)(big ? 0.0f : s);   /* truncation, |s| < 2^23 */
    float f = s - t;
    f = f < 0.0f ? f + 1.0f : f;
    return big ? 0.0f : f;
}

/* An 8-bit unorm value 0..255 as a float the way llvmpipe converts it, in its SoA
 * sampler (the texels it filters in float) and for the results of its 8-bit AoS
 * sampler alike (lp_build_unsigned_norm_to_float: the integer times the float nearest
 * 1/255, which is not always the correctly rounded v / 255; ES 3.0 §2.1.6.1's c / 255
 * within its precision).  Measured: 0.5 * a + 0.5 * b of two RGBA8 texels written to
 * an RGBA8 framebuffer differed from Mesa by 1/255 on 256 of 1024 pixels with the
 * division, on none with this. */
static inline float unorm8_to_float(float v)
{
    return v * (1.0f / 255.0f);
}

/* ----------------------------------------------------------- levels and wrapping -- */

/* A level with texels (its byte size is checked per load, or by a fast path once). */
static inline int level_ok(const pgl_tex_level *L)
{
    return L->data && L->width >= 1 && L->height >= 1 && L->depth >= 1;
}

/* A texture a lookup can sample (else ES 3.0 §3.8.13's incomplete result). */
static inline int usable(const pgl_texture *t)
{
    return t && t->complete && t->nlevels >= 1 && t->nlevels <= PGL_MAX_TEXTURE_LEVELS
           && level_ok(&t->levels[0]);
}

/* ES 3.0 §3.8.10.2 on an integer texel index. */
static inline int32_t wrap_index(int32_t i, int32_t n, int32_t mode)
{
    switch (mode) {
    case PGL_GL_REPEAT: return imod(i, n);
    case PGL_GL_MIRRORED_REPEAT: {
        int32_t m = imod(i, 2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    default: return i < 0 ? 0 : (i >= n ? n - 1 : i);   /* CLAMP_TO_EDGE */
    }
}

/* One axis of a lookup's footprint: the two texel indices (i[1] unused for nearest)
 * and the weight of i[1], as a float and in 8 bits. */
typedef struct {
    int32_t i[2];
    float w;
    int32_t w8;
} axis;

static inline axis axis_linear(float u, int unorm8)
{
    axis a;
    if (unorm8) {
        int32_t fx = iround_even(u * 256.0f) - 128;   /* clamped to 2^30: no overflow */
        a.i[0] = div256(fx);
        a.w8 = (int32_t)((uint32_t)fx & 255u);       /* fx - 256 * floor(fx / 256) */
        a.w = (float)a.w8 / 256.0f;
    } else {
        float x = u - 0.5f;
        a.i[0] = ifloor(x);
        a.w = x - (float)a.i[0];
        a.w8 = 0;
    }
    a.i[1] = a.i[0] + 1;
    return a;
}

/* -------------------------------------------------------------------- cube faces -- */

/* ES 3.0 table 3.21: face, sc, tc, |ma| of a direction.  Ties (ES leaves them open) go
 * to z, then y, as llvmpipe breaks them (lp_build_cube_lookup: z if |z| >= max(|x|,
 * |y|), else x only if |x| > |y|). */
static inline int cube_face(const float r[3], float *sc, float *tc, float *ma)
{
    float ax = fabsf(r[0]), ay = fabsf(r[1]), az = fabsf(r[2]);
    if (az >= ax && az >= ay) {
        *ma = az;
        *sc = r[2] >= 0 ? r[0] : -r[0];
        *tc = -r[1];
        return r[2] >= 0 ? 4 : 5;
    }
    if (ax > ay) {
        *ma = ax;
        *sc = r[0] >= 0 ? -r[2] : r[2];
        *tc = -r[1];
        return r[0] >= 0 ? 0 : 1;
    }
    *ma = ay;
    *sc = r[0];
    *tc = r[1] >= 0 ? r[2] : -r[2];
    return r[1] >= 0 ? 2 : 3;
}

/* The direction of face coordinates (sc, tc) at |ma| = 1: the inverse of the table. */
static inline void cube_dir(int face, float sc, float tc, float r[3])
{
    switch (face) {
    case 0: r[0] = 1.0f; r[1] = -tc; r[2] = -sc; break;
    case 1: r[0] = -1.0f; r[1] = -tc; r[2] = sc; break;
    case 2: r[0] = sc; r[1] = 1.0f; r[2] = tc; break;
    case 3: r[0] = sc; r[1] = -1.0f; r[2] = -tc; break;
    case 4: r[0] = sc; r[1] = -tc; r[2] = 1.0f; break;
    default: r[0] = -sc; r[1] = -tc; r[2] = -1.0f; break;
    }
}

/* (s, t) in [0, 1] of the face the direction selects, rounded as llvmpipe computes
 * them (lp_build_cube_lookup: sc * (0.5 / |ma|) + 0.5, a separate multiply and add;
 * 0.5 for a zero direction). */
static inline int cube_st(const float r[3], float *s, float *t)
{
    float sc, tc, ma;
    int face = cube_face(r, &sc, &tc, &ma);
    float h = ma > 0.0f ? 0.5f / ma : 0.0f;
    *s = sc * h + 0.5f;
    *t = tc * h + 0.5f;
    return face;
}

/* Seamless: texel (x, y) of face z, possibly one texel off the face, mapped to the
 * texel of the face that its centre's direction selects. */
static inline void cube_texel(int32_t n, int32_t *x, int32_t *y, int32_t *z)
{
    if (*x >= 0 && *x < n && *y >= 0 && *y < n)
        return;
    float r[3], s, t;
    cube_dir(*z, 2.0f * ((float)*x + 0.5f) / (float)n - 1.0f,
             2.0f * ((float)*y + 0.5f) / (float)n - 1.0f, r);
    *z = cube_st(r, &s, &t);
    *x = wrap_index(ifloor(s * (float)n), n, PGL_GL_CLAMP_TO_EDGE);
    *y = wrap_index(ifloor(t * (float)n), n, PGL_GL_CLAMP_TO_EDGE);
}

/* --------------------------------------------------------------------- filtering -- */

static inline int simple_wrap(int32_t mode)
{
    return mode == PGL_GL_REPEAT || mode == PGL_GL_CLAMP_TO_EDGE;
}

/* The image filter (NEAREST or LINEAR) of a min or mag filter. */
static inline int image_filter(int32_t filter)
{
    return filter == PGL_GL_LINEAR || filter == PGL_GL_LINEAR_MIPMAP_NEAREST
           || filter == PGL_GL_LINEAR_MIPMAP_LINEAR ? PGL_GL_LINEAR : PGL_GL_NEAREST;
}

/* Which sampler llvmpipe builds for a lookup (lp_build_sample_soa_code): its 8-bit AoS
 * path needs a format that fits 8-bit unorm, no comparison, simple wraps, and one LOD
 * per quad unless min and mag image filters are the same (`use_aos &= num_lods <=
 * num_quads || min_img_filter == mag_img_filter`): a bias, an explicit LOD or
 * gradients make its LOD per element, so with min != mag those lookups filter in
 * float.  Measured against Mesa on textureLod / texture(bias) with
 * LINEAR_MIPMAP_LINEAR + NEAREST: see the file comment. */
static inline int aos_lod_ok(const pgl_texture *t, int lane_lod)
{
    return !lane_lod || image_filter(t->min_filter) == image_filter(t->mag_filter);
}

/* The float lerp of llvmpipe's SoA sampler: lp_build_lerp is lp_build_mad(w, b - a, a),
 * an llvm.fmuladd, which LLVM fuses into one FMA on a CPU that has it (the reference
 * machine does: x86-64 with FMA3), so a + w (b - a) rounded once.  Measured: the
 * conformance suite's MIRRORED_REPEAT linear case, fed llvmpipe's own coordinates,
 * went from 24 pixels 1/255 off (separate multiply and add) to equal. */
static inline float lerp_fused(float a, float b, float w)
{
    return fmaf(w, b - a, a);
}

/* ES 3.0 §3.8.10.1's recommendation for a bilinear footprint at a cube corner: the
 * texel off the face in both directions (no face has it) is the average of the three
 * others.  llvmpipe does it on the weights (lp_build_sample_image_linear's
 * accurate_cube_corners, lp_bld_sample_soa.c): the bilinear weights w00 = (1 - s)(1 - t),
 * w01 = s (1 - t), w10 = (1 - s) t, w11 = s t, a third of the corner's added to each of
 * the three others, the corner's 0, and the value w00 t00 + w01 t01 + w10 t10 + w11 t11
 * (separate multiplies and adds); so does this.  Measured: the conformance suite's
 * past-the-edges bilinear cube case, fed llvmpipe's coordinates, had its one corner
 * pixel 1/255 off with the averaged texel, none with this.  Returns 0 (out untouched)
 * when the footprint has no corner: the lerps filter it then. */
static inline int cube_corner_filter(int32_t n, const axis a[2],
                                     const float tex[2][2][4], float out[4])
{
    int x_off = a[0].i[0] < 0 || a[0].i[1] > n - 1;
    int y_off = a[1].i[0] < 0 || a[1].i[1] > n - 1;
    if (!x_off || !y_off)
        return 0;
    int cx = a[0].i[0] < 0 ? 0 : 1, cy = a[1].i[0] < 0 ? 0 : 1;
    float s = a[0].w, t = a[1].w, wx0 = 1.0f - s, wy0 = 1.0f - t;
    float w[2][2] = { { wx0 * wy0, s * wy0 }, { wx0 * t, s * t } };
    float third = w[cy][cx] * (1.0f / 3.0f);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 2; x++)
            w[y][x] = y == cy && x == cx ? 0.0f : w[y][x] + third;
    for (int c = 0; c < 4; c++) {
        float v = w[0][0] * tex[0][0][c];
        v = w[0][1] * tex[0][1][c] + v;
        v = w[1][0] * tex[1][0][c] + v;
        out[c] = w[1][1] * tex[1][1][c] + v;
    }
    return 1;
}

/* -------------------------------------------------------------------- mipmapping -- */

/* The levels a lookup at LOD lambda (already biased and clamped) filters, ES 3.0
 * §3.8.10.4: level d[0] alone (n = 1) or d[0] and d[1] blended by w (n = 2; w8 its
 * 8-bit fraction, truncated, for the UNORM8 path), with the image filter `linear`.
 * l is in [0, 64] (NaN -> 0), so truncation is floor and the integer ceil is exact. */
typedef struct {
    int32_t d[2];
    int n, linear;
    float w;
    int32_t w8;
} mip_pick;

static inline mip_pick pick_levels(const pgl_texture *t, float lambda)
{
    int32_t filter = lambda <= 0.0f ? t->mag_filter : t->min_filter;
    int32_t q_last = t->nlevels - 1;
    mip_pick m = { { 0, 0 }, 1, image_filter(filter) == PGL_GL_LINEAR, 0.0f, 0 };
    if (filter == PGL_GL_NEAREST || filter == PGL_GL_LINEAR)
        return m;
    float l = clampf(lambda, 0.0f, 64.0f);
    if (filter == PGL_GL_NEAREST_MIPMAP_NEAREST || filter == PGL_GL_LINEAR_MIPMAP_NEAREST) {
        float x = l + 0.5f;                          /* d = ceil(l + 1/2) - 1 */
        int32_t d = l <= 0.5f ? 0 : (int32_t)x - ((float)(int32_t)x < x ? 0 : 1);
        m.d[0] = d < q_last ? d : q_last;
        return m;
    }
    int32_t d1 = (int32_t)l;
    if (d1 >= q_last) {
        m.d[0] = q_last;
        return m;
    }
    m.d[0] = d1;
    m.d[1] = d1 + 1;
    m.n = 2;
    m.w = l - (float)d1;
    m.w8 = (int32_t)(m.w * 256.0f);
    return m;
}

/* Where a lookup samples: its LOD and, for anisotropic filtering, n > 1 samples spread
 * along `major` (the longer derivative vector, in the coordinates the lookup filters:
 * normalized s, t (, r); a cube's face s, t). */
typedef struct {
    float lambda;
    int32_t n;
    float major[3];
} footprint;

/* ------------------------------------------------------ defined in pgl_texture.c -- */

/* The implicit footprint (ES 3.0 §3.8.10.4: LOD, and for anisotropic filtering the
 * samples) of the 2x2 quad starting at lane l0 of lanes 0..n-1: llvmpipe's per-quad
 * rho from the coordinate registers of its lanes (a missing lane: a derivative of 0). */
footprint pgl_tex_quad_footprint(const pgl_texture *t, const uint32_t *regs,
                                 const uint32_t *w, int l0, int n);

/* The footprint of each of lanes 0..n-1 (1 <= n <= PGL_LANES) in the LOD mode of TEX
 * instruction w (implicit, bias, explicit or gradients), into fp[0..n-1]. */
void pgl_tex_footprints(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                        int n, footprint *fp);

/* ------------------------------------------------- defined in pgl_texture_fast.c -- */

/* Runs TEX instruction w over lanes 0..n-1 (1 <= n <= PGL_LANES) on a fast path when
 * one takes it (t already usable()); returns 1 then, 0 (nothing stored) otherwise. */
int pgl_tex_fast_run(const pgl_texture *t, uint32_t *regs, const uint32_t *w, int n);

#endif
