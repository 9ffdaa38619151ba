/* pgl_texture.c -- texture sampling for the shader VM (ES 3.0 §3.8.10-3.8.16, GLSL ES
 * 3.00 §8.8): the TEX, TEXFETCH and TEXSIZE instructions of pgl_api.h.
 *
 * Storage (decided in pygl/webgl/textures.py, which decodes every upload with numpy):
 *   - 8-bit unorm formats (R8, RG8, RGB8, RGBA8, LUMINANCE, ALPHA, LUMINANCE_ALPHA)
 *     and the 16-bit packed ones (RGB565, RGBA4, RGB5_A1, widened to 8 bits by bit
 *     replication, as Mesa unpacks them) keep 4 x uint8 per texel (PGL_TEXEL_UNORM8):
 *     a quarter of the memory of float, and what llvmpipe filters in its fast path
 *     (8-bit weights, below);
 *   - every other normalized or float format (SNORM, sRGB decoded to linear,
 *     RGB10_A2, half, float, R11F_G11F_B10F, RGB9_E5, depth) is 4 x float32 per texel,
 *     already converted to the value the ES 3.0 §3.8.15 conversion defines, so a
 *     lookup is a load (no per-texel decode) and the quantization of the format is
 *     exact;
 *   - integer formats are 4 x int32 / uint32 bits, never filtered.
 * Missing components hold what ES 3.0 table 3.24 returns (0, 0, 1 for G, B, A), so the
 * sampler never needs the format.
 *
 * Filtering precision:
 *   - UNORM8: sub-texel weights and the LINEAR_MIPMAP LOD fraction have 8 bits and the
 *     lerps are integer, a + ((b - a) * w + 128 >> 8) with the intermediate results kept
 *     at 8 bits, which is what llvmpipe computes for 8-bit unorm textures (its AoS
 *     path).  The coordinate is taken to fixed point rounded, round(u * 256) - 128 (half
 *     a texel), integer part >> 8, weight & 255; the LOD fraction is truncated to 8
 *     bits.  The rounding is to nearest, ties to even: lp_build_sample_image_linear
 *     (lp_bld_sample_aos.c) scales by size * 256 and converts with lp_build_iround,
 *     which on SSE2 / AVX is cvtps2dq; with the conformance suite's perspective plane
 *     fed llvmpipe's own coordinates, the one pixel left at a tie (u * 256 = 10416.5)
 *     became equal.  Measured on Mesa llvmpipe: a 2-texel RGBA8 ramp sampled at 57
 *     points gave exactly these values (truncated weights or truncating lerps miss 30
 *     to 57 of them), and the trilinear blends of the LOD comment below need the
 *     truncated LOD weight with the rounding lerp.  The 8-bit result becomes a float
 *     as llvmpipe converts it (unorm8_to_float: v times the float of 1/255).
 *     This is llvmpipe's AoS path, which it takes for REPEAT and CLAMP_TO_EDGE on
 *     non-cube targets (see unorm8_path); MIRRORED_REPEAT and the seamless cube
 *     filter in float, as llvmpipe's SoA path does: texels as unorm8_to_float, the
 *     fused lerps of the FLOAT32 case, llvmpipe's mirror math (axis_mirrored).  A
 *     perspective plane drawn with each of the six min filters and each wrap mode
 *     matched Mesa's image bit for bit (except at most 0.1% of pixels off by 1); the
 *     conformance suite's texture cases, fed llvmpipe's own interpolated coordinates,
 *     all equal Mesa's images (conformance/cases/textures.py).
 *     A per-lane LOD (bias, explicit LOD, gradients) with unlike min and mag image
 *     filters (e.g. LINEAR_MIPMAP_LINEAR + NEAREST) also filters in float, with the
 *     LOD fraction unquantized: llvmpipe gives such lookups one LOD per element, and
 *     its AoS sampler takes per-element LODs only when min and mag image filters are
 *     the same (lp_build_sample_soa_code, Mesa 22.3-23.0: `use_aos &= num_lods <=
 *     num_quads || min_img_filter == mag_img_filter`; see aos_lod_ok).  Measured with
 *     the conformance suite: textureLod and texture(bias) over LINEAR_MIPMAP_LINEAR +
 *     NEAREST went from 1/255 (and 2/255) off on 394 and 682 of 1024 pixels to equal
 *     Mesa's images; so did generateMipmap's trilinear case.
 *   - FLOAT32: float32 weights, lerp a + w * (b - a) rounded once (lerp_fused:
 *     llvmpipe's float lerp is an llvm.fmuladd, one FMA on the hosts that have it).
 *     The same 57-point ramp in RGBA16F (measured with separate multiply and add):
 *     55 results equal llvmpipe's, 2 differ by 1/255.
 *
 * LOD (ES 3.0 §3.8.10.4-5): implicit LOD is computed once per 2x2 quad from the
 * coordinate registers of its lanes, as llvmpipe does (lp_build_rho): coarse
 * derivatives d/dx = lane1 - lane0, d/dy = lane2 - lane0, scaled by the base level's
 * size, rho^2 = the larger squared length of the two derivative vectors, lambda = half
 * the piecewise-linear log2 of rho^2 (lp_build_fast_log2: exponent + mantissa - 1, exact
 * at powers of two).  Checked against Mesa llvmpipe on a quad drawn at scales 1.05 ..
 * 1.95 texels per pixel with LINEAR_MIPMAP_LINEAR: every level blend matched (e.g. 1.5
 * texels/pixel: lambda = fast_log2(2.25) / 2 = 0.5625, 8-bit weight 144).  A missing
 * lane of a partial quad gives a derivative of 0.  textureGrad computes the same per
 * lane from its gradients.
 * NEAREST_MIPMAP_* changes level at rho = 2^k * sqrt(2) (measured: 1.414 texels per
 * pixel samples level 0, 1.42 level 1), which is ES's rounding of this lambda.  The
 * blends above also show that this llvmpipe filters true trilinear (no "brilinear"
 * sharpening of the LOD fraction).  The mag/min switch is at lambda <= 0 (c = 0).
 *
 * Cube maps: face selection of ES 3.0 table 3.21 (ties go to z, then x); seamless
 * filtering (ES 3.0 §3.8.10.1): a bilinear texel off the face is taken from the
 * adjacent face by re-projecting the texel centre's direction; a corner texel (off the
 * face in both directions) is the average of the three others, as ES recommends, done
 * on the weights as llvmpipe does (cube_corner_filter).  Measured: bilinear lookups all
 * around a cube and over its poles equal Mesa's image, and so do the conformance
 * suite's seamless cases fed llvmpipe's coordinates, except where llvmpipe applies its
 * corner formula to a whole 8-lane vector because one lane has a corner (1/255 on a
 * neighbouring pixel, 1 pixel at some seeds; pygl cannot know llvmpipe's lane groups).
 * Face ties and the face (s, t) round as llvmpipe's (cube_face, cube_st).  The
 * implicit LOD of a quad comes from the finite differences of the lanes' (s, t)
 * projected onto the face of its first lane.  DEVIATION: llvmpipe derives a cube's LOD
 * analytically (lp_build_cube_lookup with need_derivs: the direction's quad
 * differences through the quotient rule, d(s) = (d(sc) - sc d(ma) / ma) / (2 ma), at
 * each pixel's own face, the quad taking its first pixel's rho); on the same
 * all-around view the LODs differ by 0.05 on average and by half a level at most, at
 * oblique angles near face edges.  That rule was tried here: on an oblique view fed
 * llvmpipe's own directions, pixels on another mip level went from 108 to 79 of 2752,
 * not to 0, and tests/test_texture_draw.py's all-around view (red 40 per level) went
 * from at most 20 (mean 2.02) off to 22 (2.03), so some part of llvmpipe's rule is
 * still unknown and the projected differences stay.
 *
 * Speed: the common lookups take fast paths (pgl_tex_fast_path) that compute the
 * general path's results bit for bit, with the work per instruction done once and a
 * whole batch per pass: 2D, UNORM8, REPEAT / CLAMP_TO_EDGE, no offset, comparison or
 * anisotropy, any filter and LOD mode, 4 lanes per SSE2 vector; and cube maps, UNORM8,
 * no comparison or anisotropy, any filter and LOD mode (pgl_texture_fast.c).  The
 * helpers both paths compute with are pgl_sampler.h's.
 *
 * Safety: every coordinate goes through clamped float -> int conversions (NaN, inf and
 * huge values give an in-range index), every texel index is wrapped or clamped into its
 * level, and every load is checked against the level's byte size (the fast path checks
 * each level's size once, for all its texels, and clamps every index into the level
 * again after the wrap); a lookup can read nothing outside the levels it was given.
 */
#include <math.h>
#include <string.h>
#include "pgl_sampler.h"

static inline int32_t i32(uint32_t u) { int32_t i; memcpy(&i, &u, sizeof i); return i; }

/* fmaxf (a NaN operand loses) without the libm call GCC emits for it. */
static inline float fmax_nan(float a, float b)
{
    return a > b || b != b ? a : b;
}

/* lp_build_fast_log2: exponent + mantissa - 1, exact at powers of two; 0 -> -127. */
static float fast_log2(float x)
{
    uint32_t b = u32(fabsf(x));
    float e = (float)(int32_t)((b >> 23) & 0xFF) - 127.0f;
    float m = f32((b & 0x7FFFFFu) | 0x3F800000u);
    return e + (m - 1.0f);
}

/* ------------------------------------------------------------ instruction layout -- */

static int filter_dims(int target)       /* dimensions filtered (a cube: its face) */
{
    return target == PGL_TEX_3D ? 3 : 2;
}

static int grad_dims(int target)         /* components of a gradient (and offset) */
{
    return target == PGL_TEX_2D || target == PGL_TEX_2D_ARRAY ? 2 : 3;
}

static int tex_coords(int target)        /* coordinate registers before D_ref */
{
    return target == PGL_TEX_2D ? 2 : 3;
}

/* Registers read at e: 1 for a bias or an explicit LOD, 2*dims for gradients. */
static int lod_regs(uint32_t flags, int target)
{
    switch (flags & PGL_TEX_LOD_MASK) {
    case PGL_TEX_LOD_IMPLICIT: return 0;
    case PGL_TEX_LOD_GRAD: return 2 * grad_dims(target);
    default: return 1;
    }
}

static int block_ok(uint32_t first, int count, int32_t nregs)
{
    return count == 0 || (uint64_t)first + (uint64_t)count <= (uint64_t)nregs;
}

int pgl_tex_operands_valid(const pgl_program *p, const uint32_t *w)
{
    uint32_t b = w[3], target = b & 3u;
    switch (w[0]) {
    case PGL_OP_TEX:
        if (b >= (PGL_TEX_INTEGER << 1) || (target == PGL_TEX_CUBE && (b & PGL_TEX_OFFSET)))
            return 0;
        return block_ok(w[1], 4, p->nregs)
            && block_ok(w[4], tex_coords((int)target) + ((b & PGL_TEX_SHADOW) ? 1 : 0),
                        p->nregs)
            && block_ok(w[5], lod_regs(b, (int)target), p->nregs);
    case PGL_OP_TEXFETCH:
        if ((b & ~(3u | PGL_TEX_OFFSET | PGL_TEX_INTEGER)) || target == PGL_TEX_CUBE)
            return 0;
        return block_ok(w[1], 4, p->nregs) && block_ok(w[4], tex_coords((int)target),
                                                        p->nregs);
    case PGL_OP_TEXSIZE:
        return b <= 3 && block_ok(w[1], 3, p->nregs);
    default:
        return 0;
    }
}

/* ------------------------------------------------------------------ texel loads -- */

static int texel_bytes(const pgl_texture *t) { return t->texel == PGL_TEXEL_UNORM8 ? 4 : 16; }

/* Texel (x, y, z) of a level (indices already in range) as 4 floats: UNORM8 as the
 * integers 0..255, FLOAT32 as is.  A load past the level's bytes gives 0. */
static inline void load_float(const pgl_texture *t, const pgl_tex_level *L, int32_t x, int32_t y,
                       int32_t z, float out[4])
{
    int bytes = texel_bytes(t);
    uint64_t i = ((uint64_t)(uint32_t)z * (uint32_t)L->height + (uint32_t)y)
                 * (uint32_t)L->width + (uint32_t)x;
    uint64_t at = i * (uint64_t)bytes;
    if (at + (uint64_t)bytes > (uint64_t)L->size) {
        out[0] = out[1] = out[2] = out[3] = 0.0f;
        return;
    }
    const uint8_t *p = L->data + at;
    if (bytes == 4) {
        for (int c = 0; c < 4; c++)
            out[c] = (float)p[c];
    } else {
        memcpy(out, p, 16);
    }
}

/* The raw 32-bit words of a texel (integer textures, texelFetch). */
static void load_bits(const pgl_texture *t, const pgl_tex_level *L, int32_t x, int32_t y,
                      int32_t z, uint32_t out[4])
{
    float v[4];
    load_float(t, L, x, y, z, v);
    for (int c = 0; c < 4; c++)
        out[c] = t->texel == PGL_TEXEL_UNORM8 ? u32(unorm8_to_float(v[c])) : u32(v[c]);
}

/* ---------------------------------------------------------------------- wrapping -- */

/* The texel-space coordinate u = s * n + offset, with s first reduced by REPEAT's
 * period (exact in float), or for CLAMP_TO_EDGE clamped to [-16, 16], which changes no
 * result (with |offset| <= 8 any s beyond lands past the same edge), so u stays within
 * +-(16n + 128) for any s and offset: the integer wrap (wrap_index) then gives the ES
 * result and the fixed-point math cannot overflow.  (MIRRORED_REPEAT: axis_mirrored.) */
static inline float texel_coord(float s, int32_t n, int32_t mode, int32_t offset)
{
    if (mode == PGL_GL_REPEAT)
        s = fract_f(s);
    s = clampf(s, -16.0f, 16.0f);      /* also NaN -> -16 */
    return s * (float)n + (float)offset;
}

/* One axis of a NEAREST footprint (the axis type and axis_linear: pgl_sampler.h). */
static axis axis_nearest(float u)
{
    axis a = { { ifloor(u), 0 }, 0.0f, 0 };
    return a;
}

/* x rounded to an integer, ties to even (rintf in the default rounding mode, SSE4.1's
 * roundps nearest), without a libm call: see iround_even.  NaN stays NaN. */
static inline float round_even_f(float x)
{
    float m = x < 0.0f ? -0x1p23f : 0x1p23f;
    return fabsf(x) < 0x1p23f ? (x + m) - m : x;
}

/* MIRRORED_REPEAT (ES 3.0 §3.8.10.2) as llvmpipe computes it (lp_build_coord_mirror and
 * the MIRROR_REPEAT cases of lp_build_sample_wrap_linear / _nearest, lp_bld_sample_soa.c):
 * the offset added as offset / n, m = |2 (s/2 - round(s/2))| in [0, 1] (round: ties to
 * even; NaN -> 0), u = m n; nearest: min(trunc(u), n - 1); linear: x = u - 1/2, i0 =
 * floor(x), weight x - i0, then i0 = max(i0, 0) and i1 = min(i0 + 1, n - 1) (mirroring
 * the coordinate, not each texel index, reads the same texels; the float weights
 * round as llvmpipe's do: the conformance suite's MIRRORED_REPEAT cases equal its
 * images).  Every index lies in [0, n). */
static axis axis_mirrored(float s, int32_t n, int32_t offset, int linear)
{
    if (offset)
        s = s + (float)offset / (float)n;
    float h = s * 0.5f, m = fabsf(2.0f * (h - round_even_f(h)));
    float u = (m > 0.0f ? m : 0.0f) * (float)n;           /* NaN -> 0 */
    axis a = { { 0, 0 }, 0.0f, 0 };
    if (!linear) {
        int32_t i = ifloor(u);                  /* u >= 0: trunc; clamped to 2^30 */
        a.i[0] = i < n - 1 ? i : n - 1;
        return a;
    }
    float x = u - 0.5f;
    int32_t i0 = ifloor(x);
    a.w = x - (float)i0;
    a.i[0] = i0 > 0 ? i0 : 0;
    a.i[1] = i0 + 1 < n - 1 ? i0 + 1 : n - 1;
    return a;
}

/* ----------------------------------------------------------------- cube faces ---- */

/* (Face selection, seamless texels and corners, shared with the cube fast path:
 * pgl_sampler.h.) */

/* Table 3.21's sc, tc of a vector v on a given face (the linear part of cube_face:
 * what a direction's derivative becomes on the face, |ma| held constant). */
static void cube_face_vector(int face, const float v[3], float *sc, float *tc)
{
    switch (face) {
    case 0: *sc = -v[2]; *tc = -v[1]; break;
    case 1: *sc = v[2]; *tc = -v[1]; break;
    case 2: *sc = v[0]; *tc = v[2]; break;
    case 3: *sc = v[0]; *tc = -v[2]; break;
    case 4: *sc = v[0]; *tc = -v[1]; break;
    default: *sc = -v[0]; *tc = -v[1]; break;
    }
}

/* --------------------------------------------------------------- one level ------ */

/* What a lookup needs besides the texture: the target, the coordinates at this point
 * (cube: s, t on face `face`), the offsets and the depth reference. */
typedef struct {
    int target;
    float c[3];                /* s, t, r / layer */
    int face;
    int32_t off[3];
    int shadow;
    float ref;
    int lane_lod;              /* the LOD is per lane: bias, explicit or gradients */
} lookup;

/* ES 3.0 §3.8.16: the comparison result of one texel. */
static float compare(int32_t func, float ref, float d)
{
    switch (func) {
    case PGL_GL_LEQUAL: return ref <= d ? 1.0f : 0.0f;
    case PGL_GL_GEQUAL: return ref >= d ? 1.0f : 0.0f;
    case PGL_GL_LESS: return ref < d ? 1.0f : 0.0f;
    case PGL_GL_GREATER: return ref > d ? 1.0f : 0.0f;
    case PGL_GL_EQUAL: return ref == d ? 1.0f : 0.0f;
    case PGL_GL_NOTEQUAL: return ref != d ? 1.0f : 0.0f;
    case PGL_GL_ALWAYS: return 1.0f;
    default: return 0.0f;      /* NEVER */
    }
}

/* The 8-bit filtering path, where llvmpipe takes its AoS sampler: UNORM8 texels not
 * replaced by 0/1 comparison results, a non-cube target, REPEAT or CLAMP_TO_EDGE on
 * every filtered axis (lp_is_simple_wrap_mode), a LOD aos_lod_ok accepts.  Everything
 * else (seamless cubes, MIRRORED_REPEAT) filters the 0..255 values in float, as
 * llvmpipe's SoA path does. */
static inline int unorm8_path(const pgl_texture *t, const lookup *q)
{
    return t->texel == PGL_TEXEL_UNORM8
           && !(q->shadow && t->compare_mode == PGL_GL_COMPARE_REF_TO_TEXTURE)
           && q->target != PGL_TEX_CUBE && simple_wrap(t->wrap_s) && simple_wrap(t->wrap_t)
           && (q->target != PGL_TEX_3D || simple_wrap(t->wrap_r))
           && aos_lod_ok(t, q->lane_lod);
}

static inline float lerp(int unorm8, float a, float b, const axis *ax)
{
    if (unorm8) {
        int32_t ia = (int32_t)a, ib = (int32_t)b;
        return (float)(ia + div256((ib - ia) * ax->w8 + 128));
    }
    return lerp_fused(a, b, ax->w);
}

/* One texel of the footprint: wrapped (or, on a cube, moved to its face), loaded,
 * compared for a shadow lookup. */
static inline void footprint_texel(const pgl_texture *t, const pgl_tex_level *L, const lookup *q,
                            int32_t x, int32_t y, int32_t z, float out[4])
{
    if (q->target == PGL_TEX_CUBE) {
        cube_texel(L->width, &x, &y, &z);
    } else {
        x = wrap_index(x, L->width, t->wrap_s);
        y = wrap_index(y, L->height, t->wrap_t);
        z = q->target == PGL_TEX_3D ? wrap_index(z, L->depth, t->wrap_r)
                                    : wrap_index(z, L->depth, PGL_GL_CLAMP_TO_EDGE);
    }
    load_float(t, L, x, y, z, out);
    if (t->texel == PGL_TEXEL_UNORM8 && !unorm8_path(t, q))
        for (int c = 0; c < 4; c++)
            out[c] = unorm8_to_float(out[c]);
    if (q->shadow && t->compare_mode == PGL_GL_COMPARE_REF_TO_TEXTURE) {
        out[0] = compare(t->compare_func, q->ref, out[0]);
        out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
    }
}

/* Filters level L: NEAREST or LINEAR (ES 3.0 §3.8.10.2-3) over 2 or 3 dimensions. */
static void sample_level(const pgl_texture *t, const pgl_tex_level *L, const lookup *q,
                         int linear, float out[4])
{
    if (!level_ok(L)) {
        out[0] = out[1] = out[2] = out[3] = 0.0f;
        return;
    }
    int unorm8 = unorm8_path(t, q);
    int cube = q->target == PGL_TEX_CUBE, dims = filter_dims(q->target);
    const int32_t size[3] = { L->width, L->height, L->depth };
    const int32_t wrap[3] = { cube ? PGL_GL_CLAMP_TO_EDGE : t->wrap_s,
                              cube ? PGL_GL_CLAMP_TO_EDGE : t->wrap_t, t->wrap_r };
    axis a[3];
    for (int k = 0; k < dims; k++) {
        if (wrap[k] == PGL_GL_MIRRORED_REPEAT) {
            a[k] = axis_mirrored(q->c[k], size[k], q->off[k], linear);
            continue;
        }
        float u = texel_coord(q->c[k], size[k], wrap[k], q->off[k]);
        a[k] = linear ? axis_linear(u, unorm8) : axis_nearest(u);
    }
    if (dims == 2) {
        /* array layer: ES 3.0 §3.8.10: clamp(floor(r + 0.5), 0, d - 1), never filtered;
           a cube's "layer" is its face */
        a[2].i[0] = cube ? q->face : ifloor(q->c[2] + 0.5f);
        a[2].w = 0.0f;
        a[2].w8 = 0;
    }
    if (!linear) {
        footprint_texel(t, L, q, a[0].i[0], a[1].i[0], a[2].i[0], out);
        return;
    }
    int nz = dims == 3 ? 2 : 1;
    float tex[2][2][2][4];
    for (int z = 0; z < nz; z++)
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 2; x++)
                footprint_texel(t, L, q, a[0].i[x], a[1].i[y], a[2].i[z], tex[z][y][x]);
    if (cube && cube_corner_filter(L->width, a, tex[0], out))
        return;
    for (int c = 0; c < 4; c++) {
        float zv[2];
        for (int z = 0; z < nz; z++)
            zv[z] = lerp(unorm8, lerp(unorm8, tex[z][0][0][c], tex[z][0][1][c], &a[0]),
                         lerp(unorm8, tex[z][1][0][c], tex[z][1][1][c], &a[0]), &a[1]);
        out[c] = nz == 2 ? lerp(unorm8, zv[0], zv[1], &a[2]) : zv[0];
    }
}

/* ---------------------------------------------------------------- mipmapping ---- */

/* ES 3.0 §3.8.10.4: the filtered value at LOD lambda (already biased and clamped). */
static void sample_lod(const pgl_texture *t, const lookup *q, float lambda, float out[4])
{
    mip_pick m = pick_levels(t, lambda);
    sample_level(t, &t->levels[m.d[0]], q, m.linear, out);
    if (m.n == 1)
        return;
    float v2[4];
    sample_level(t, &t->levels[m.d[1]], q, m.linear, v2);
    int unorm8 = unorm8_path(t, q);
    axis w;
    w.w = m.w;
    w.w8 = m.w8;
    for (int c = 0; c < 4; c++)
        out[c] = lerp(unorm8, out[c], v2[c], &w);
}

/* lambda of ES 3.0 §3.8.10.4 from texel-space derivatives, as llvmpipe computes it
 * (lp_build_rho / lp_build_lod_selector, measured against Mesa: see the file comment):
 * rho^2 = max(|d/dx|^2, |d/dy|^2) (ES's sqrt form, squared), lambda = fast_log2(rho^2)
 * / 2.  Since fast_log2 is exact at powers of two, the NEAREST_MIPMAP thresholds
 * (lambda = k + 1/2) fall exactly at rho = 2^k * sqrt(2), where llvmpipe's lp_build_ilog2
 * puts them. */
TEX_INLINE float lod_from_derivs(const float dx[3], const float dy[3], int dims)
{
    float xx = 0.0f, yy = 0.0f;
    for (int k = 0; k < dims; k++) {
        xx += dx[k] * dx[k];
        yy += dy[k] * dy[k];
    }
    return 0.5f * fast_log2(fmax_nan(xx, yy));
}

/* Base-level size per filtered axis. */
static void base_size(const pgl_texture *t, float size[3])
{
    const pgl_tex_level *L = &t->levels[0];
    size[0] = (float)L->width;
    size[1] = (float)L->height;
    size[2] = (float)L->depth;
}

/* A cube lookup's direction c becomes (s, t) of the face it selects (face < 0), or of
 * `face`, the quad's (for its derivatives: table 3.21's sc, tc, ma of that face
 * whatever the major axis); returns the face. */
static int cube_project(float c[3], int face)
{
    float r[3] = { c[0], c[1], c[2] };
    if (face < 0)
        return cube_st(r, &c[0], &c[1]);
    float sgn = (face & 1) ? -1.0f : 1.0f, sc, tc;
    float ma = fabsf(r[face >> 1]);
    switch (face >> 1) {
    case 0: sc = -sgn * r[2]; tc = -r[1]; break;
    case 1: sc = r[0]; tc = sgn * r[2]; break;
    default: sc = sgn * r[0]; tc = -r[1]; break;
    }
    c[0] = 0.5f * (sc / ma + 1.0f);
    c[1] = 0.5f * (tc / ma + 1.0f);
    return face;
}

/* The coordinate registers of lane l for target (the 3rd is 0 for 2D). */
TEX_INLINE void lane_coords(const uint32_t *regs, const uint32_t *w, int l, int target,
                            float out[3])
{
    int nc = tex_coords(target);
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES + (size_t)l;
    out[2] = 0.0f;
    for (int k = 0; k < nc; k++)
        out[k] = f32(c[(size_t)k * PGL_LANES]);
}

/* The lookup point of lane l: coordinates (cube: projected on the face the lane's own
 * direction selects), offsets, reference. */
static inline void lane_lookup(const uint32_t *regs, const uint32_t *w, int l, lookup *q)
{
    uint32_t b = w[3];
    memset(q, 0, sizeof *q);     /* filled in place: a copy would reload fresh stores */
    q->target = (int)(b & 3u);
    int nc = tex_coords(q->target);
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES + (size_t)l;
    lane_coords(regs, w, l, q->target, q->c);
    q->shadow = (b & PGL_TEX_SHADOW) != 0;
    q->lane_lod = (b & PGL_TEX_LOD_MASK) != PGL_TEX_LOD_IMPLICIT;
    if (q->shadow)
        q->ref = f32(c[(size_t)nc * PGL_LANES]);
    if (b & PGL_TEX_OFFSET)
        for (int k = 0; k < 3; k++)
            q->off[k] = (int32_t)(int8_t)(uint8_t)(w[6] >> (8 * k));
    if (q->target == PGL_TEX_CUBE)
        q->face = cube_project(q->c, -1);
}

/* EXT_texture_filter_anisotropic, with the footprint approximation its specification
 * suggests: N = min(ceil(Pmax / Pmin), max anisotropy) samples evenly spaced along the
 * major axis of the pixel's footprint, each at lambda = log2(Pmax / N), averaged.
 * Pmax and Pmin are the lengths of the two texel-space derivative vectors over the
 * dims axes the LOD uses (2D and 2D array: s, t; 3D: s, t, r; a cube: the face's s, t,
 * or for textureGrad the direction's 3 components, see grad_footprint).  Every target
 * takes it; DEVIATION: llvmpipe's own anisotropic filter (lp_build_sample_aniso,
 * lp_bld_sample_soa.c) weights its samples differently and handles only 2D-like
 * targets, so results differ within the filter's blur.  Without anisotropy this is
 * lod_from_derivs. */
TEX_INLINE footprint make_footprint(const pgl_texture *t, const float dx[3],
                                   const float dy[3], int dims, const float size[3])
{
    footprint f = { lod_from_derivs(dx, dy, dims), 1, { 0.0f, 0.0f, 0.0f } };
    if (!(t->max_anisotropy > 1.0f))
        return f;
    float xx = 0.0f, yy = 0.0f;
    for (int k = 0; k < dims; k++) {
        xx += dx[k] * dx[k];
        yy += dy[k] * dy[k];
    }
    float pmax2 = fmax_nan(xx, yy), pmin2 = fminf(xx, yy);
    float limit = clampf(floorf(t->max_anisotropy), 1.0f, 16.0f);
    float ratio = pmin2 > 0.0f ? sqrtf(pmax2 / pmin2) : limit;   /* NaN -> limit below */
    int32_t n = (int32_t)clampf(ceilf(ratio), 1.0f, limit);
    if (n <= 1)
        return f;
    const float *d = xx >= yy ? dx : dy;
    f.n = n;
    f.lambda = 0.5f * fast_log2(pmax2 / (float)(n * n));
    for (int k = 0; k < dims; k++)
        f.major[k] = d[k] / size[k];
    return f;
}

/* Implicit LOD of the quad starting at lane l0 (ES 3.0 §3.8.10.4, llvmpipe's
 * per-quad rho). */
TEX_INLINE footprint quad_footprint_of(const pgl_texture *t, const uint32_t *regs,
                                      const uint32_t *w, int l0, int n, int target)
{
    int dims = filter_dims(target);
    float c0[3], c1[3], c2[3];
    lane_coords(regs, w, l0, target, c0);
    lane_coords(regs, w, l0 + 1 < n ? l0 + 1 : l0, target, c1);
    lane_coords(regs, w, l0 + 2 < n ? l0 + 2 : l0, target, c2);
    if (target == PGL_TEX_CUBE) {      /* every lane projected on the face of the first */
        float own[3] = { c0[0], c0[1], c0[2] };
        int face = cube_project(own, -1);
        cube_project(c0, face);
        cube_project(c1, face);
        cube_project(c2, face);
    }
    float size[3], dx[3] = { 0, 0, 0 }, dy[3] = { 0, 0, 0 };
    base_size(t, size);
    for (int k = 0; k < dims; k++) {
        dx[k] = (c1[k] - c0[k]) * size[k];
        dy[k] = (c2[k] - c0[k]) * size[k];
    }
    return make_footprint(t, dx, dy, dims, size);
}

/* quad_footprint_of, specialised per target (the loops then have constant counts). */
footprint pgl_tex_quad_footprint(const pgl_texture *t, const uint32_t *regs,
                                 const uint32_t *w, int l0, int n)
{
    switch (w[3] & 3u) {
    case PGL_TEX_2D: return quad_footprint_of(t, regs, w, l0, n, PGL_TEX_2D);
    case PGL_TEX_CUBE: return quad_footprint_of(t, regs, w, l0, n, PGL_TEX_CUBE);
    case PGL_TEX_3D: return quad_footprint_of(t, regs, w, l0, n, PGL_TEX_3D);
    default: return quad_footprint_of(t, regs, w, l0, n, PGL_TEX_2D_ARRAY);
    }
}

/* textureGrad: the footprint of lane l from its gradient registers.  A cube's gradients
 * are of the direction: d(s)/d(x) ~ d(sc)/(2|ma|), the derivative of |ma| neglected,
 * each of the 3 components scaled by the face size; an anisotropic footprint's major
 * axis (then a direction gradient) becomes face s, t the same way: table 3.21's sc, tc
 * of the lane's face taken of the vector, over 2|ma|. */
static footprint grad_footprint(const pgl_texture *t, const uint32_t *regs,
                                const uint32_t *w, int l)
{
    int target = (int)(w[3] & 3u), dims = grad_dims(target), face = 0;
    const uint32_t *g = regs + (size_t)w[5] * PGL_LANES + (size_t)l;
    float size[3], dx[3], dy[3], ma = 1.0f;
    base_size(t, size);
    if (target == PGL_TEX_CUBE) {
        float r[3], sc, tc;
        const uint32_t *c = regs + (size_t)w[4] * PGL_LANES + (size_t)l;
        for (int k = 0; k < 3; k++)
            r[k] = f32(c[(size_t)k * PGL_LANES]);
        face = cube_face(r, &sc, &tc, &ma);
        size[0] = size[1] = size[2] = size[0] * 0.5f / ma;
    }
    for (int k = 0; k < dims; k++) {
        dx[k] = f32(g[(size_t)k * PGL_LANES]) * size[k];
        dy[k] = f32(g[(size_t)(dims + k) * PGL_LANES]) * size[k];
    }
    footprint f = make_footprint(t, dx, dy, dims, size);
    if (target == PGL_TEX_CUBE && f.n > 1) {
        /* major is the direction gradient (make_footprint divided the scale out):
           its sc, tc on the lane's face, over 2|ma| */
        float v[3], sc, tc;
        for (int k = 0; k < 3; k++)
            v[k] = f.major[k];
        cube_face_vector(face, v, &sc, &tc);
        f.major[0] = sc * 0.5f / ma;
        f.major[1] = tc * 0.5f / ma;
        f.major[2] = 0.0f;
    }
    return f;
}

/* --------------------------------------------------------------- instructions --- */

/* The descriptor an instruction names, or NULL (unit outside the table). */
static const pgl_texture *tex_of(const pgl_program *p, const uint32_t *w)
{
    uint64_t unit = p->uniforms[w[2]];
    uint64_t i = unit * PGL_TEX_TARGETS + (w[3] & 3u);
    if (!p->textures || i >= (uint64_t)(p->ntextures > 0 ? p->ntextures : 0))
        return NULL;
    return &p->textures[i];
}

static void store4(uint32_t *regs, uint32_t d, int l, const uint32_t v[4])
{
    for (int c = 0; c < 4; c++)
        regs[(size_t)(d + (uint32_t)c) * PGL_LANES + (size_t)l] = v[c];
}

/* ES 3.0 §3.8.13: (0, 0, 0, 1), as floats or, for an integer sampler, integers. */
static void incomplete_result(const uint32_t *w, uint32_t v[4])
{
    v[0] = v[1] = v[2] = 0;
    v[3] = (w[3] & PGL_TEX_INTEGER) ? 1u : 0x3F800000u;
}

static void store_incomplete(uint32_t *regs, const uint32_t *w, int l)
{
    uint32_t v[4];
    incomplete_result(w, v);
    store4(regs, w[1], l, v);
}

/* One lane of TEX over its footprint (LOD already biased). */
static void tex_lane(const pgl_texture *t, uint32_t *regs, const uint32_t *w, int l,
                     const footprint *fp)
{
    lookup q;
    lane_lookup(regs, w, l, &q);
    if (q.shadow && t->depth_clamp)
        q.ref = clampf(q.ref, 0.0f, 1.0f);
    /* ES 3.0 §3.8.13: integer textures are complete only with NEAREST filters, so
       their texels pass through the float path unchanged (loads and copies only) */
    if (t->texel == PGL_TEXEL_INT32 || t->texel == PGL_TEXEL_UINT32)
        q.shadow = 0;
    float v[4] = { 0, 0, 0, 0 }, lambda = clampf(fp->lambda, t->min_lod, t->max_lod);
    if (fp->n <= 1) {
        sample_lod(t, &q, lambda, v);
    } else {
        for (int32_t i = 0; i < fp->n; i++) {
            float k = ((float)i + 0.5f) / (float)fp->n - 0.5f, s[4];
            lookup qi = q;
            for (int a = 0; a < 3; a++)     /* major[2] is 0 but for 3D */
                qi.c[a] = q.c[a] + k * fp->major[a];
            sample_lod(t, &qi, lambda, s);
            for (int c = 0; c < 4; c++)
                v[c] += s[c] / (float)fp->n;
        }
    }
    int unorm8 = unorm8_path(t, &q);
    uint32_t bits[4];
    for (int c = 0; c < 4; c++)
        bits[c] = u32(unorm8 ? unorm8_to_float(v[c]) : v[c]);   /* 0..255 -> [0, 1] */
    store4(regs, w[1], l, bits);
}

/* The footprints of the quad at lanes q0..end-1, all computed before any result is
 * stored: the result rows may be the coordinate rows the quad's footprint reads. */
static void quad_footprints(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                            int q0, int end, int n, footprint fp[4])
{
    uint32_t mode = w[3] & PGL_TEX_LOD_MASK;
    const uint32_t *e = regs + (size_t)w[5] * PGL_LANES;
    footprint quad = { 0.0f, 1, { 0.0f, 0.0f, 0.0f } };
    switch (mode) {
    case PGL_TEX_LOD_IMPLICIT:
        quad = pgl_tex_quad_footprint(t, regs, w, q0, n);
        for (int l = q0; l < end; l++)
            fp[l - q0] = quad;
        break;
    case PGL_TEX_LOD_BIAS:       /* ES 3.0 §3.8.10.4: the bias clamped */
        quad = pgl_tex_quad_footprint(t, regs, w, q0, n);
        for (int l = q0; l < end; l++) {
            fp[l - q0] = quad;
            fp[l - q0].lambda += clampf(f32(e[l]), -(float)PGL_MAX_TEXTURE_LOD_BIAS,
                                        (float)PGL_MAX_TEXTURE_LOD_BIAS);
        }
        break;
    case PGL_TEX_LOD_EXPLICIT:
        for (int l = q0; l < end; l++) {
            fp[l - q0] = quad;
            fp[l - q0].lambda = f32(e[l]);
        }
        break;
    default:
        for (int l = q0; l < end; l++)
            fp[l - q0] = grad_footprint(t, regs, w, l);
        break;
    }
}

/* The footprints of lanes 0..n-1 (1 <= n <= PGL_LANES), quad by quad. */
void pgl_tex_footprints(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                        int n, footprint *fp)
{
    for (int q0 = 0; q0 < n; q0 += 4)
        quad_footprints(t, regs, w, q0, q0 + 4 < n ? q0 + 4 : n, n, &fp[q0]);
}

static void run_tex(const pgl_program *p, uint32_t *regs, const uint32_t *w, int n)
{
    const pgl_texture *t = tex_of(p, w);
    if (n <= 0 || n > PGL_LANES)       /* pgl_vm_run's bounds: the arrays below */
        return;
    if (!usable(t)) {
        for (int l = 0; l < n; l++)
            store_incomplete(regs, w, l);
        return;
    }
    if (pgl_tex_fast_run(t, regs, w, n))
        return;
    /* every footprint first: the result rows may be the coordinate rows the quads'
       footprints read */
    footprint fp[PGL_LANES];
    pgl_tex_footprints(t, regs, w, n, fp);
    for (int l = 0; l < n; l++)
        tex_lane(t, regs, w, l, &fp[l]);
}

/* texelFetch (GLSL ES 3.00 §8.8): integer coordinates of level `lod` (relative to the
 * base level); outside the level, a LOD outside base..q, or a layer outside the array,
 * the result is 0 in every component (ES leaves it undefined; WebGL asks for a safe
 * defined value). */
static void run_fetch(const pgl_program *p, uint32_t *regs, const uint32_t *w, int n)
{
    const pgl_texture *t = tex_of(p, w);
    int target = (int)(w[3] & 3u), nc = tex_coords(target);
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES;
    const uint32_t *e = regs + (size_t)w[5] * PGL_LANES;
    int32_t off[3] = { 0, 0, 0 };
    if (w[3] & PGL_TEX_OFFSET)
        for (int k = 0; k < 3; k++)
            off[k] = (int32_t)(int8_t)(uint8_t)(w[6] >> (8 * k));
    uint32_t out[PGL_LANES][4];
    for (int l = 0; l < n; l++) {
        if (!usable(t)) {
            incomplete_result(w, out[l]);
            continue;
        }
        memset(out[l], 0, sizeof out[l]);
        int32_t lod = i32(e[l]);
        if (lod < 0 || lod >= t->nlevels)
            continue;
        const pgl_tex_level *L = &t->levels[lod];
        int32_t xyz[3] = { 0, 0, 0 };
        const int32_t size[3] = { L->width, L->height, L->depth };
        int inside = level_ok(L);
        for (int k = 0; k < 3 && inside; k++) {
            int64_t v = k < nc ? (int64_t)i32(c[(size_t)k * PGL_LANES + (size_t)l]) : 0;
            if (k < filter_dims(target))
                v += off[k];
            inside = v >= 0 && v < size[k];
            xyz[k] = (int32_t)v;
        }
        if (inside)
            load_bits(t, L, xyz[0], xyz[1], xyz[2], out[l]);
    }
    for (int l = 0; l < n; l++)
        store4(regs, w[1], l, out[l]);
}

/* textureSize (GLSL ES 3.00 §8.8): (width, height, depth or layers) of level `lod`;
 * 0s for a LOD outside the levels or an empty unit. */
static void run_size(const pgl_program *p, uint32_t *regs, const uint32_t *w, int n)
{
    const pgl_texture *t = tex_of(p, w);
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES;
    uint32_t out[PGL_LANES][3];
    for (int l = 0; l < n; l++) {
        int32_t lod = i32(c[l]);
        memset(out[l], 0, sizeof out[l]);
        if (!t || lod < 0 || lod >= t->nlevels || lod >= PGL_MAX_TEXTURE_LEVELS)
            continue;
        const pgl_tex_level *L = &t->levels[lod];
        int target = (int)(w[3] & 3u);
        out[l][0] = (uint32_t)L->width;
        out[l][1] = (uint32_t)L->height;
        out[l][2] = target == PGL_TEX_3D || target == PGL_TEX_2D_ARRAY
                    ? (uint32_t)L->depth : 0u;
    }
    for (int l = 0; l < n; l++)
        for (int k = 0; k < 3; k++)
            regs[(size_t)(w[1] + (uint32_t)k) * PGL_LANES + (size_t)l] = out[l][k];
}

void pgl_tex_run(const pgl_program *p, uint32_t *regs, const uint32_t *w, int n)
{
    switch (w[0]) {
    case PGL_OP_TEX: run_tex(p, regs, w, n); break;
    case PGL_OP_TEXFETCH: run_fetch(p, regs, w, n); break;
    default: run_size(p, regs, w, n); break;
    }
}
