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
 * no comparison or anisotropy, any filter and LOD mode (see their sections).
 *
 * Safety: every coordinate goes through clamped float -> int conversions (NaN, inf and
 * huge values give an in-range index), every texel index is wrapped or clamped into its
 * level, and every load is checked against the level's byte size (the fast path checks
 * each level's size once, for all its texels, and clamps every index into the level
 * again after the wrap); a lookup can read nothing outside the levels it was given.
 */
#include <math.h>
#include <string.h>
#include "pgl_texture.h"
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)
#include <emmintrin.h>
#endif
/* GCC and Clang on x86-64 also build the cube filter for FMA3, chosen at run time
 * (cube_fast_filter): llvmpipe's lerp is fused (lerp_fused). */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__SSE2__) \
    && !defined(PGL_TEX_NO_SSE2) && !defined(PGL_TEX_NO_FMA)
#define PGL_TEX_FMA_DISPATCH 1
#include <immintrin.h>
#endif

/* Bodies inlined where they are called: the per-target footprints (constant loop
 * counts) and the fast path's 4-lane steps (constants set up once per loop). */
#if defined(__GNUC__)
#define TEX_INLINE static inline __attribute__((always_inline))
#else
#define TEX_INLINE static inline
#endif

static inline float f32(uint32_t u) { float f; memcpy(&f, &u, sizeof f); return f; }
static inline uint32_t u32(float f) { uint32_t u; memcpy(&u, &f, sizeof u); return u; }
static inline int32_t i32(uint32_t u) { int32_t i; memcpy(&i, &u, sizeof i); return i; }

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

/* fmaxf (a NaN operand loses) without the libm call GCC emits for it. */
static inline float fmax_nan(float a, float b)
{
    return a > b || b != b ? a : b;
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

/* lp_build_fast_log2: exponent + mantissa - 1, exact at powers of two; 0 -> -127. */
static float fast_log2(float x)
{
    uint32_t b = u32(fabsf(x));
    float e = (float)(int32_t)((b >> 23) & 0xFF) - 127.0f;
    float m = f32((b & 0x7FFFFFu) | 0x3F800000u);
    return e + (m - 1.0f);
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

static int level_ok(const pgl_tex_level *L)
{
    return L->data && L->width >= 1 && L->height >= 1 && L->depth >= 1;
}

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

/* The texel-space coordinate u = s * n + offset, with s first reduced by REPEAT's
 * period (exact in float), or for CLAMP_TO_EDGE clamped to [-16, 16], which changes no
 * result (with |offset| <= 8 any s beyond lands past the same edge), so u stays within
 * +-(16n + 128) for any s and offset: the integer wrap above then gives the ES result
 * and the fixed-point math cannot overflow.  (MIRRORED_REPEAT: axis_mirrored.) */
static inline float texel_coord(float s, int32_t n, int32_t mode, int32_t offset)
{
    if (mode == PGL_GL_REPEAT)
        s = fract_f(s);
    s = clampf(s, -16.0f, 16.0f);      /* also NaN -> -16 */
    return s * (float)n + (float)offset;
}

/* One axis of a lookup's footprint: the two texel indices (i[1] unused for nearest)
 * and the weight of i[1], as a float and in 8 bits. */
typedef struct {
    int32_t i[2];
    float w;
    int32_t w8;
} axis;

static axis axis_nearest(float u)
{
    axis a = { { ifloor(u), 0 }, 0.0f, 0 };
    return a;
}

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

/* ES 3.0 table 3.21: face, sc, tc, |ma| of a direction.  Ties (ES leaves them open) go
 * to z, then y, as llvmpipe breaks them (lp_build_cube_lookup: z if |z| >= max(|x|,
 * |y|), else x only if |x| > |y|). */
static int cube_face(const float r[3], float *sc, float *tc, float *ma)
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

/* The direction of face coordinates (sc, tc) at |ma| = 1: the inverse of the table. */
static void cube_dir(int face, float sc, float tc, float r[3])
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
static int cube_st(const float r[3], float *s, float *t)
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
static void cube_texel(int32_t n, int32_t *x, int32_t *y, int32_t *z)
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

static int simple_wrap(int32_t mode)
{
    return mode == PGL_GL_REPEAT || mode == PGL_GL_CLAMP_TO_EDGE;
}

/* The image filter (NEAREST or LINEAR) of a min or mag filter. */
static int image_filter(int32_t filter)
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
static int aos_lod_ok(const pgl_texture *t, int lane_lod)
{
    return !lane_lod || image_filter(t->min_filter) == image_filter(t->mag_filter);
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

/* The float lerp of llvmpipe's SoA sampler: lp_build_lerp is lp_build_mad(w, b - a, a),
 * an llvm.fmuladd, which LLVM fuses into one FMA on a CPU that has it (the reference
 * machine does: x86-64 with FMA3), so a + w (b - a) rounded once.  Measured: the
 * conformance suite's MIRRORED_REPEAT linear case, fed llvmpipe's own coordinates,
 * went from 24 pixels 1/255 off (separate multiply and add) to equal. */
static inline float lerp_fused(float a, float b, float w)
{
    return fmaf(w, b - a, a);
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
static int cube_corner_filter(int32_t n, const axis a[2], const float tex[2][2][4],
                              float out[4])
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

/* Where a lookup samples: its LOD and, for anisotropic filtering, n > 1 samples spread
 * along `major` (the longer derivative vector, in the coordinates the lookup filters:
 * normalized s, t (, r); a cube's face s, t). */
typedef struct {
    float lambda;
    int32_t n;
    float major[3];
} footprint;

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
static footprint quad_footprint(const pgl_texture *t, const uint32_t *regs,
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

static int usable(const pgl_texture *t)
{
    return t && t->complete && t->nlevels >= 1 && t->nlevels <= PGL_MAX_TEXTURE_LEVELS
           && level_ok(&t->levels[0]);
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
        quad = quad_footprint(t, regs, w, q0, n);
        for (int l = q0; l < end; l++)
            fp[l - q0] = quad;
        break;
    case PGL_TEX_LOD_BIAS:       /* ES 3.0 §3.8.10.4: the bias clamped */
        quad = quad_footprint(t, regs, w, q0, n);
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

/* ------------------------------------------------------------ UNORM8 2D fast path -- */

/* The common lookup (a 2D UNORM8 texture, REPEAT or CLAMP_TO_EDGE, no offset, shadow or
 * anisotropy, on llvmpipe's 8-bit path: pgl_tex_fast_path) computes what the general
 * path computes, bit for bit (tests/test_texture_speed_paths.py compares them over
 * random and hostile coordinates and LODs), with the work per instruction done once:
 * the levels' bounds are checked when the instruction starts (a level holding every
 * texel of its width x height), so a texel is one unchecked 4-byte load at an index
 * the wrap keeps inside the level; the four channels are filtered together in one
 * 64-bit word (16 bits per channel); the coordinate math and the conversion to float
 * run on 4 lanes at once with SSE2. */

typedef struct {
    const uint8_t *data;
    int32_t width, height;
} fast_level;

typedef struct {
    fast_level levels[PGL_MAX_TEXTURE_LEVELS];
    int32_t wrap_s, wrap_t;
} fast2d;

/* The texture of a TEX instruction with flags b takes the fast path (the caller has
 * checked usable()); fills f.  The image-filter condition is aos_lod_ok's. */
static int fast2d_init(const pgl_texture *t, uint32_t b, fast2d *f)
{
    if ((b & 3u) != PGL_TEX_2D || (b & (PGL_TEX_SHADOW | PGL_TEX_OFFSET))
        || t->texel != PGL_TEXEL_UNORM8 || t->max_anisotropy > 1.0f
        || !simple_wrap(t->wrap_s) || !simple_wrap(t->wrap_t)
        || !aos_lod_ok(t, (b & PGL_TEX_LOD_MASK) != PGL_TEX_LOD_IMPLICIT))
        return 0;
    for (int32_t k = 0; k < t->nlevels; k++) {
        const pgl_tex_level *L = &t->levels[k];
        if (!level_ok(L) || L->width > 1 << 14 || L->height > 1 << 14
            || (uint64_t)L->width * (uint64_t)L->height * 4u > (uint64_t)L->size)
            return 0;
        f->levels[k].data = L->data;
        f->levels[k].width = L->width;
        f->levels[k].height = L->height;
    }
    f->wrap_s = t->wrap_s;
    f->wrap_t = t->wrap_t;
    return 1;
}



/* The texel at byte offset x + y of a level (x = 4 * column, y = 4 * width * row, both
 * in range) as R, B, G, A in the 16-bit fields 0, 1, 2, 3 of a word (the bytes
 * assembled as one little-endian word, which compilers make one load). */
static inline uint64_t fast_texel(const fast_level *L, int32_t x, int32_t y)
{
    const uint8_t *p = L->data + (uint32_t)x + (uint32_t)y;
    uint32_t v = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16
                 | (uint32_t)p[3] << 24;
    return (uint64_t)(v & 0x00FF00FFu) | (uint64_t)(v & 0xFF00FF00u) << 24;
}

/* lerp's UNORM8 case on four fields at once: a + floor(((b - a) * w + 128) / 256)
 * = floor((a * (256 - w) + b * w + 128) / 256) (256 a is a multiple of 256), which
 * stays below 2^16 in every field (at most 255 * 256 + 128), so no carry crosses. */
static inline uint64_t lerp4(uint64_t a, uint64_t b, int32_t w8)
{
    uint64_t w = (uint32_t)w8;
    return ((a * (256u - w) + b * w + 0x0080008000800080ull) >> 8) & 0x00FF00FF00FF00FFull;
}

/* The fast path runs over the whole batch in passes, lane arrays in, lane arrays out
 * (the SoA layout of the registers), so that every loop has independent iterations:
 * the LOD and levels of every lane; the texel indices and weights of 4 lanes at a
 * time; the texel loads and the integer filter lane by lane; the second level of the
 * lanes that blend two; the stores. */
typedef struct {
    const uint32_t *s, *t;      /* coordinate bits: the registers, or st when padded */
    uint32_t st[2][PGL_LANES];
    mip_pick m[PGL_LANES];
    int32_t w[PGL_LANES], h[PGL_LANES], linear[PGL_LANES];  /* the level of this pass */
    int32_t x0[PGL_LANES], x1[PGL_LANES], wx[PGL_LANES];
    int32_t y0[PGL_LANES], y1[PGL_LANES], wy[PGL_LANES];
    uint64_t v[PGL_LANES], v2[PGL_LANES];
} fast_batch;

/* One axis of sample_level's UNORM8 2D case for lanes k..k+3, each at its own level
 * size n[k] and filter (texel_coord, axis_linear or axis_nearest, wrap_index): i0, and
 * for linear i1 and the weight w8 of i1, the indices as byte offsets 4 * i * row[k]
 * (row: the level's width for t, NULL for 1 for s; below 2^30, fast2d_init bounds the
 * sizes by 2^14).  REPEAT reduces s to [0, 1] first, so u is in
 * [0, n] and every index in [-1, n]: one period either way is the whole wrap.
 * CLAMP_TO_EDGE clamps.  A final unsigned compare keeps every index inside the level
 * even if that reasoning were wrong.  With SSE2 the 4 lanes are one vector (the same
 * operations: maxps/minps are clampf's selects, cvttps2dq its truncation);
 * PGL_TEX_NO_SSE2 builds the scalar loop, which tests/test_texture_speed_paths.py
 * checks too.  |u| <= 16 * 2^14 (fast2d_init bounds the sizes): no overflow. */
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)

static inline __m128i ifloor4(__m128 x)
{
    __m128 c = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-0x1p30f)), _mm_set1_ps(0x1p30f));
    __m128i i = _mm_cvttps_epi32(c);
    return _mm_add_epi32(i, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(i), c)));
}

static inline __m128i wrap4(__m128i i, __m128i n, int repeat)
{
    __m128i last = _mm_sub_epi32(n, _mm_set1_epi32(1));
    __m128i lt0 = _mm_cmplt_epi32(i, _mm_setzero_si128()), ge = _mm_cmpgt_epi32(i, last);
    __m128i v;
    if (repeat) {
        v = _mm_sub_epi32(_mm_add_epi32(i, _mm_and_si128(lt0, n)), _mm_and_si128(ge, n));
    } else {
        v = _mm_andnot_si128(lt0, i);
        v = _mm_or_si128(_mm_and_si128(ge, last), _mm_andnot_si128(ge, v));
    }
    __m128i bias = _mm_set1_epi32((int32_t)0x80000000u);
    __m128i inside = _mm_cmplt_epi32(_mm_xor_si128(v, bias), _mm_xor_si128(n, bias));
    return _mm_and_si128(v, inside);
}

/* 4 * i * row: madd of 16-bit halves (i, row < 2^15, their high halves 0) */
static inline __m128i offset4(__m128i i, const int32_t *row)
{
    if (row)
        i = _mm_madd_epi16(i, _mm_loadu_si128((const __m128i *)row));
    return _mm_slli_epi32(i, 2);
}

TEX_INLINE void fast_axis(const uint32_t *s, const int32_t *size, const int32_t *linear,
                          int repeat, const int32_t *row, int32_t *i0, int32_t *i1,
                          int32_t *w8)
{
    __m128 x = _mm_castsi128_ps(_mm_loadu_si128((const __m128i *)s));
    __m128i n = _mm_loadu_si128((const __m128i *)size);
    if (repeat) {                                               /* fract_f */
        __m128 small = _mm_cmplt_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), x),
                                    _mm_set1_ps(0x1p23f));
        __m128 f = _mm_sub_ps(x, _mm_cvtepi32_ps(_mm_cvttps_epi32(_mm_and_ps(x, small))));
        f = _mm_add_ps(f, _mm_and_ps(_mm_cmplt_ps(f, _mm_setzero_ps()), _mm_set1_ps(1.0f)));
        x = _mm_and_ps(f, small);
    }
    x = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-16.0f)), _mm_set1_ps(16.0f));
    __m128 u = _mm_add_ps(_mm_mul_ps(x, _mm_cvtepi32_ps(n)), _mm_setzero_ps());
    __m128i fx = _mm_sub_epi32(_mm_cvtps_epi32(_mm_mul_ps(u, _mm_set1_ps(256.0f))),
                               _mm_set1_epi32(128));             /* iround_even */
    __m128i lin = _mm_loadu_si128((const __m128i *)linear);
    __m128i il = _mm_sub_epi32(                                  /* div256 */
        _mm_srli_epi32(_mm_add_epi32(fx, _mm_set1_epi32((int32_t)0x80000000u)), 8),
        _mm_set1_epi32(0x800000));
    __m128i i = _mm_or_si128(_mm_and_si128(lin, il), _mm_andnot_si128(lin, ifloor4(u)));
    _mm_storeu_si128((__m128i *)i0, offset4(wrap4(i, n, repeat), row));
    _mm_storeu_si128((__m128i *)i1,
                     offset4(wrap4(_mm_add_epi32(i, _mm_set1_epi32(1)), n, repeat), row));
    _mm_storeu_si128((__m128i *)w8, _mm_and_si128(fx, _mm_set1_epi32(255)));
}

#else

static inline int32_t fast_wrap(int32_t i, int32_t n, int repeat)
{
    int32_t r = i < 0 ? i + n : (i >= n ? i - n : i);
    int32_t c = i < 0 ? 0 : (i >= n ? n - 1 : i);
    int32_t v = repeat ? r : c;
    return (uint32_t)v < (uint32_t)n ? v : 0;
}

TEX_INLINE void fast_axis(const uint32_t *s, const int32_t *size, const int32_t *linear,
                          int repeat, const int32_t *row, int32_t *i0, int32_t *i1,
                          int32_t *w8)
{
    for (int k = 0; k < 4; k++) {
        int32_t bytes = 4 * (row ? row[k] : 1);
        float x = repeat ? fract_f(f32(s[k])) : f32(s[k]);
        float u = clampf(x, -16.0f, 16.0f) * (float)size[k] + 0.0f;
        int32_t fx = iround_even(u * 256.0f) - 128;
        int32_t i = linear[k] ? div256(fx) : ifloor(u);
        i0[k] = fast_wrap(i, size[k], repeat) * bytes;
        i1[k] = fast_wrap(i + 1, size[k], repeat) * bytes;
        w8[k] = (int32_t)((uint32_t)fx & 255u);
    }
}

#endif

/* Filters level d[pass] of the lanes' picks (the first, or the second of the lanes
 * that blend two) into out, for lanes < n; lanes that do not blend skip pass 1.  With
 * one pick for every lane (uniform: lane l uses entry l & 3 of the per-lane arrays,
 * all alike) the per-lane set-up is 4 lanes long. */
static void fast_pass(const fast2d *f, fast_batch *b, int n, int uniform, int pass,
                      uint64_t *out)
{
    int n4 = (n + 3) & ~3, mask = uniform ? 3 : ~0;
    const fast_level *lv[PGL_LANES];
    for (int l = 0; l < (uniform ? 4 : n4); l++) {
        const mip_pick *m = &b->m[l < n && !uniform ? l : 0];  /* padding: lane 0 */
        lv[l] = &f->levels[m->d[pass && m->n == 2 ? 1 : 0]];
        b->w[l] = lv[l]->width;
        b->h[l] = lv[l]->height;
        b->linear[l] = m->linear ? -1 : 0;
    }
    int rs = f->wrap_s == PGL_GL_REPEAT, rt = f->wrap_t == PGL_GL_REPEAT;
    for (int l = 0; l < n4; l += 4) {
        int k = l & mask;
        fast_axis(&b->s[l], &b->w[k], &b->linear[k], rs, NULL, &b->x0[l], &b->x1[l],
                  &b->wx[l]);
        fast_axis(&b->t[l], &b->h[k], &b->linear[k], rt, &b->w[k], &b->y0[l], &b->y1[l],
                  &b->wy[l]);
    }
    for (int l = 0; l < n; l++) {
        int k = l & mask;
        if (pass && b->m[k].n != 2)
            continue;
        const fast_level *L = lv[k];
        if (!b->linear[k]) {
            out[l] = fast_texel(L, b->x0[l], b->y0[l]);
            continue;
        }
        uint64_t top = lerp4(fast_texel(L, b->x0[l], b->y0[l]),
                             fast_texel(L, b->x1[l], b->y0[l]), b->wx[l]);
        uint64_t bottom = lerp4(fast_texel(L, b->x0[l], b->y1[l]),
                                fast_texel(L, b->x1[l], b->y1[l]), b->wx[l]);
        out[l] = lerp4(top, bottom, b->wy[l]);
    }
}

/* The filtered values of lanes 0..n-1 (R, B, G, A in 16-bit fields) as the floats
 * unorm8_to_float(v) (tex_lane's conversion) in rows d .. d + 3; with SSE2, 4 lanes at
 * a time (a 16-bit transpose, then mulps: the same IEEE product). */
static inline void fast_store_lane(uint32_t *d, uint64_t v, int l)
{
    d[l] = u32(unorm8_to_float((float)(v & 0xFF)));
    d[PGL_LANES + l] = u32(unorm8_to_float((float)((v >> 32) & 0xFF)));
    d[2 * PGL_LANES + l] = u32(unorm8_to_float((float)((v >> 16) & 0xFF)));
    d[3 * PGL_LANES + l] = u32(unorm8_to_float((float)((v >> 48) & 0xFF)));
}

static void fast_store(uint32_t *d, const uint64_t *v, int n)
{
    int l = 0;
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)
    const __m128 k = _mm_set1_ps(1.0f / 255.0f);
    const __m128i zero = _mm_setzero_si128();
    for (; l + 4 <= n; l += 4) {
        __m128i x = _mm_loadu_si128((const __m128i *)&v[l]);        /* lanes l, l+1 */
        __m128i y = _mm_loadu_si128((const __m128i *)&v[l + 2]);    /* lanes l+2, l+3 */
        __m128i lo = _mm_unpacklo_epi16(x, y), hi = _mm_unpackhi_epi16(x, y);
        __m128i rb = _mm_unpacklo_epi16(lo, hi), ga = _mm_unpackhi_epi16(lo, hi);
        __m128i ch[4] = { _mm_unpacklo_epi16(rb, zero), _mm_unpacklo_epi16(ga, zero),
                          _mm_unpackhi_epi16(rb, zero), _mm_unpackhi_epi16(ga, zero) };
        for (int c = 0; c < 4; c++)
            _mm_storeu_ps((float *)&d[c * PGL_LANES + l],
                          _mm_mul_ps(_mm_cvtepi32_ps(ch[c]), k));
    }
#endif
    for (; l < n; l++)
        fast_store_lane(d, v[l], l);
}

/* The implicit LOD of each quad of lanes 0..n-1 (quad_footprint's lambda for a 2D
 * texture without anisotropy): with SSE2 four quads at a time when the quads are whole
 * (the same operations: lod_from_derivs' sums, fmax_nan's select, fast_log2's bits). */
static void fast_quad_lambdas(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                              int n, float *lambda)
{
    int nq = (n + 3) / 4, q = 0;
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES;
    const __m128 width = _mm_set1_ps((float)t->levels[0].width);
    const __m128 height = _mm_set1_ps((float)t->levels[0].height);
    for (; n % 4 == 0 && q + 4 <= nq; q += 4) {
        __m128 s[4], r[4];           /* after the transpose: lane k of quads q..q+3 */
        for (int j = 0; j < 4; j++) {
            s[j] = _mm_castsi128_ps(_mm_loadu_si128((const __m128i *)&c[4 * (q + j)]));
            r[j] = _mm_castsi128_ps(
                _mm_loadu_si128((const __m128i *)&c[PGL_LANES + 4 * (q + j)]));
        }
        _MM_TRANSPOSE4_PS(s[0], s[1], s[2], s[3]);
        _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
        __m128 dx0 = _mm_mul_ps(_mm_sub_ps(s[1], s[0]), width);
        __m128 dx1 = _mm_mul_ps(_mm_sub_ps(r[1], r[0]), height);
        __m128 dy0 = _mm_mul_ps(_mm_sub_ps(s[2], s[0]), width);
        __m128 dy1 = _mm_mul_ps(_mm_sub_ps(r[2], r[0]), height);
        __m128 zero = _mm_setzero_ps();
        __m128 xx = _mm_add_ps(_mm_add_ps(zero, _mm_mul_ps(dx0, dx0)), _mm_mul_ps(dx1, dx1));
        __m128 yy = _mm_add_ps(_mm_add_ps(zero, _mm_mul_ps(dy0, dy0)), _mm_mul_ps(dy1, dy1));
        __m128 pick = _mm_or_ps(_mm_cmpgt_ps(xx, yy), _mm_cmpunord_ps(yy, yy));
        __m128i b = _mm_and_si128(_mm_castps_si128(_mm_or_ps(_mm_and_ps(pick, xx),
                                                             _mm_andnot_ps(pick, yy))),
                                  _mm_set1_epi32(0x7FFFFFFF));
        __m128 e = _mm_sub_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(b, 23),
                                                            _mm_set1_epi32(0xFF))),
                              _mm_set1_ps(127.0f));
        __m128 m = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(b, _mm_set1_epi32(0x7FFFFF)),
                                                 _mm_set1_epi32(0x3F800000)));
        _mm_storeu_ps(&lambda[q], _mm_mul_ps(_mm_set1_ps(0.5f),
                                             _mm_add_ps(e, _mm_sub_ps(m, _mm_set1_ps(1.0f)))));
    }
#endif
    for (; q < nq; q++)
        lambda[q] = quad_footprint(t, regs, w, 4 * q, n).lambda;
}

/* The levels of lanes 0..n-1 (tex_lane's clamp and pick_levels) from the unclamped
 * lambdas of their footprints fp or, for an implicit LOD (fp NULL), of their quads
 * (quad: computed here by quad_lambdas).  *uniform stays 1 when every lane has the
 * pick of lane 0; *blend becomes 1 when a lane blends two. */
typedef void quad_lambdas_fn(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                             int n, float *lambda);

static void batch_picks(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                        int n, const footprint *fp, quad_lambdas_fn *quad_lambdas,
                        mip_pick *picks, int *uniform, int *blend)
{
    float lambdas[PGL_LANES];
    int shift = fp ? 0 : 2;            /* a lambda per lane, or per quad */
    if (fp)
        for (int l = 0; l < n; l++)
            lambdas[l] = fp[l].lambda;
    else
        quad_lambdas(t, regs, w, n, lambdas);
    float lambda = clampf(lambdas[0], t->min_lod, t->max_lod);
    mip_pick m = pick_levels(t, lambda);
    const mip_pick m0 = m;
    for (int l = 0; l < n; l++) {     /* a quad's lanes share a LOD: one pick per quad */
        if (l > 0 && (l & ((1 << shift) - 1)) == 0) {
            float next = clampf(lambdas[l >> shift], t->min_lod, t->max_lod);
            if (u32(next) != u32(lambda)) {
                lambda = next;
                m = pick_levels(t, lambda);
                *uniform &= m.d[0] == m0.d[0] && m.d[1] == m0.d[1] && m.n == m0.n
                            && m.linear == m0.linear && m.w8 == m0.w8;
            }
        }
        *blend |= m.n == 2;
        picks[l] = m;                 /* stores only: no copy through memory */
    }
}

/* tex_lane's UNORM8 2D case for lanes 0..n-1, given their footprints (NULL: an
 * implicit LOD, computed here per quad). */
static void fast_run(const pgl_texture *t, const fast2d *f, uint32_t *regs,
                     const uint32_t *w, int n, const footprint *fp, fast_batch *b)
{
    const uint32_t *c = regs + (size_t)w[4] * PGL_LANES;
    int n4 = (n + 3) & ~3, uniform = 1, blend = 0;
    b->s = c;                         /* whole quads (fragments): the rows themselves */
    b->t = c + PGL_LANES;
    if (n4 != n) {                    /* a partial quad repeats lane 0 */
        for (int l = 0; l < n4; l++) {
            b->st[0][l] = c[l < n ? l : 0];
            b->st[1][l] = c[PGL_LANES + (l < n ? l : 0)];
        }
        b->s = b->st[0];
        b->t = b->st[1];
    }
    batch_picks(t, regs, w, n, fp, fast_quad_lambdas, b->m, &uniform, &blend);
    fast_pass(f, b, n, uniform, 0, b->v);
    if (blend) {
        fast_pass(f, b, n, uniform, 1, b->v2);
        for (int l = 0; l < n; l++) {
            const mip_pick *m = &b->m[uniform ? 0 : l];
            if (m->n == 2)
                b->v[l] = lerp4(b->v[l], b->v2[l], m->w8);
        }
    }
    fast_store(regs + (size_t)w[1] * PGL_LANES, b->v, n);
}

/* ---------------------------------------------------------- UNORM8 cube fast path -- */

/* The common cube lookup (UNORM8, no shadow or anisotropy, any filter, any LOD mode:
 * pgl_tex_fast_path) computes what the general path computes, bit for bit
 * (tests/test_texture_speed_paths.py compares them): the face and (s, t) of 4 lanes at
 * once (cube_st's operations as vector selects), the LOD and levels as the general
 * path picks them (quad_footprint, quad_footprints, pick_levels), then per lane the
 * footprint of sample_level: a texel on the lane's face (every texel but those of the
 * lanes within half a texel of an edge) is one unchecked load of a level whose bounds
 * were checked when the instruction started; a texel off the face goes through
 * cube_texel and cube_corner_filter as in the general path.  The fused lerps run on the
 * four channels of a texel at once (SSE2, FMA3 where the CPU has it: the same
 * correctly rounded operation per channel as lerp_fused). */

typedef struct {
    fast_level levels[PGL_MAX_TEXTURE_LEVELS];    /* width = height = n, 6 faces */
} fastcube;

/* The texture of a TEX instruction with flags b takes the cube fast path (the caller
 * has checked usable()); fills f.  Each level holds 6 faces of n x n texels. */
static int fastcube_init(const pgl_texture *t, uint32_t b, fastcube *f)
{
    if ((b & 3u) != PGL_TEX_CUBE || (b & (PGL_TEX_SHADOW | PGL_TEX_OFFSET))
        || t->texel != PGL_TEXEL_UNORM8 || t->max_anisotropy > 1.0f)
        return 0;
    for (int32_t k = 0; k < t->nlevels; k++) {
        const pgl_tex_level *L = &t->levels[k];
        if (!level_ok(L) || L->width != L->height || L->width > 1 << 14 || L->depth < 6
            || (uint64_t)L->width * (uint64_t)L->width * 24u > (uint64_t)L->size)
            return 0;
        f->levels[k].data = L->data;
        f->levels[k].width = f->levels[k].height = L->width;
    }
    return 1;
}

/* Four float channels: one SSE2 vector, or an array filtered channel by channel. */
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)
typedef __m128 vec4f;

static inline vec4f v4_byte_texel(const uint8_t *p)           /* unorm8_to_float */
{
    uint32_t v;
    memcpy(&v, p, sizeof v);
    const __m128i zero = _mm_setzero_si128();
    __m128i x = _mm_unpacklo_epi8(_mm_cvtsi32_si128((int32_t)v), zero);
    return _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(x, zero)),
                      _mm_set1_ps(1.0f / 255.0f));
}

static inline vec4f v4_load(const float *p) { return _mm_loadu_ps(p); }

static inline vec4f v4_lerp(vec4f a, vec4f b, float w)       /* lerp_fused */
{
    float x[4], y[4];
    _mm_storeu_ps(x, a);
    _mm_storeu_ps(y, b);
    for (int c = 0; c < 4; c++)
        x[c] = lerp_fused(x[c], y[c], w);
    return _mm_loadu_ps(x);
}

static inline void v4_store(uint32_t *d, int l, vec4f v)
{
    float q[4];
    _mm_storeu_ps(q, v);
    for (int c = 0; c < 4; c++)
        d[(size_t)c * PGL_LANES + (size_t)l] = u32(q[c]);
}
#else
typedef struct { float c[4]; } vec4f;

static inline vec4f v4_byte_texel(const uint8_t *p)
{
    vec4f v;
    for (int c = 0; c < 4; c++)
        v.c[c] = unorm8_to_float((float)p[c]);
    return v;
}

static inline vec4f v4_load(const float *p)
{
    vec4f v;
    memcpy(v.c, p, sizeof v.c);
    return v;
}

static inline vec4f v4_lerp(vec4f a, vec4f b, float w)
{
    for (int c = 0; c < 4; c++)
        a.c[c] = lerp_fused(a.c[c], b.c[c], w);
    return a;
}

static inline void v4_store(uint32_t *d, int l, vec4f v)
{
    for (int c = 0; c < 4; c++)
        d[(size_t)c * PGL_LANES + (size_t)l] = u32(v.c[c]);
}
#endif

/* Texel (x, y) of face z of a checked cube level (all three in range). */
static inline vec4f cube_fast_texel(const fast_level *L, int32_t x, int32_t y, int32_t z)
{
    size_t n = (size_t)(uint32_t)L->width;
    return v4_byte_texel(L->data + (((size_t)(uint32_t)z * n + (size_t)(uint32_t)y) * n
                                    + (size_t)(uint32_t)x) * 4u);
}

/* sample_level's cube case on level L at face coordinates (s, t) of face z: its
 * texel_coord (CLAMP_TO_EDGE, no offset), axis_nearest / axis_linear in float,
 * cube_texel for a texel off the face, cube_corner_filter, the float lerps. */
typedef vec4f v4_lerp_fn(vec4f a, vec4f b, float w);

TEX_INLINE vec4f cube_fast_level(const fast_level *L, float s, float t, int32_t z,
                                 int linear, v4_lerp_fn *v4_lerp)
{
    int32_t n = L->width;
    float u = clampf(s, -16.0f, 16.0f) * (float)n + 0.0f;
    float v = clampf(t, -16.0f, 16.0f) * (float)n + 0.0f;
    if (!linear) {
        int32_t x = ifloor(u), y = ifloor(v);
        cube_texel(n, &x, &y, &z);
        return cube_fast_texel(L, x, y, z);
    }
    axis a[3] = { axis_linear(u, 0), axis_linear(v, 0), { { z, 0 }, 0.0f, 0 } };
    vec4f tex[2][2];
    if (a[0].i[0] >= 0 && a[0].i[1] < n && a[1].i[0] >= 0 && a[1].i[1] < n) {
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 2; x++)
                tex[y][x] = cube_fast_texel(L, a[0].i[x], a[1].i[y], z);
    } else {
        float f[2][2][4];
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 2; x++) {
                int32_t xi = a[0].i[x], yi = a[1].i[y], zi = z;
                cube_texel(n, &xi, &yi, &zi);
                vec4f texel = cube_fast_texel(L, xi, yi, zi);
                memcpy(f[y][x], &texel, sizeof f[y][x]);
            }
        float corner[4];
        if (cube_corner_filter(n, a, f, corner))
            return v4_load(corner);
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 2; x++)
                tex[y][x] = v4_load(f[y][x]);
    }
    return v4_lerp(v4_lerp(tex[0][0], tex[0][1], a[0].w),
                   v4_lerp(tex[1][0], tex[1][1], a[0].w), a[1].w);
}

/* cube_st of lanes 0..n-1 (coordinate rows c): with SSE2 4 lanes at a time, table
 * 3.21's choices as selects (the same compares, negations and divisions). */
static void cube_fast_faces(const uint32_t *c, int n, float *s, float *t, int32_t *face)
{
    int l = 0;
#if defined(__SSE2__) && !defined(PGL_TEX_NO_SSE2)
    const __m128 sign = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps();
    for (; l + 4 <= n; l += 4) {
        __m128 r[3], a[3], neg[3], pos[3];
        for (int k = 0; k < 3; k++) {
            r[k] = _mm_castsi128_ps(
                _mm_loadu_si128((const __m128i *)&c[(size_t)k * PGL_LANES + (size_t)l]));
            a[k] = _mm_andnot_ps(sign, r[k]);
            neg[k] = _mm_xor_ps(r[k], sign);
            pos[k] = _mm_cmpge_ps(r[k], zero);
        }
        __m128 zm = _mm_and_ps(_mm_cmpge_ps(a[2], a[0]), _mm_cmpge_ps(a[2], a[1]));
        __m128 xm = _mm_andnot_ps(zm, _mm_cmpgt_ps(a[0], a[1]));
        __m128 ym = _mm_andnot_ps(_mm_or_ps(zm, xm), _mm_castsi128_ps(_mm_set1_epi32(-1)));
#define SEL(m, x, y) _mm_or_ps(_mm_and_ps(m, x), _mm_andnot_ps(m, y))
        __m128 ma = SEL(zm, a[2], SEL(xm, a[0], a[1]));
        __m128 sc = SEL(zm, SEL(pos[2], r[0], neg[0]),
                        SEL(xm, SEL(pos[0], neg[2], r[2]), r[0]));
        __m128 tc = SEL(ym, SEL(pos[1], r[2], neg[2]), neg[1]);
        __m128 p = SEL(zm, pos[2], SEL(xm, pos[0], pos[1]));
#undef SEL
        __m128i f = _mm_or_si128(_mm_and_si128(_mm_castps_si128(zm), _mm_set1_epi32(4)),
                                 _mm_and_si128(_mm_castps_si128(ym), _mm_set1_epi32(2)));
        f = _mm_add_epi32(f, _mm_andnot_si128(_mm_castps_si128(p), _mm_set1_epi32(1)));
        _mm_storeu_si128((__m128i *)&face[l], f);
        const __m128 half = _mm_set1_ps(0.5f);
        __m128 h = _mm_and_ps(_mm_cmpgt_ps(ma, zero), _mm_div_ps(half, ma));
        _mm_storeu_ps(&s[l], _mm_add_ps(_mm_mul_ps(sc, h), half));
        _mm_storeu_ps(&t[l], _mm_add_ps(_mm_mul_ps(tc, h), half));
    }
#endif
    for (; l < n; l++) {
        float r[3];
        for (int k = 0; k < 3; k++)
            r[k] = f32(c[(size_t)k * PGL_LANES + (size_t)l]);
        face[l] = cube_st(r, &s[l], &t[l]);
    }
}

/* The filtered values of lanes 0..n-1 (picks m, face coordinates s, t) into rows
 * d .. d + 3, with the fused lerp v4_lerp. */
TEX_INLINE void cube_fast_filter_with(const fastcube *f, const mip_pick *m, const float *s,
                                      const float *t, const int32_t *face, int n,
                                      uint32_t *d, v4_lerp_fn *v4_lerp)
{
    for (int l = 0; l < n; l++) {
        const fast_level *L0 = &f->levels[m[l].d[0]], *L1 = &f->levels[m[l].d[1]];
        vec4f v = cube_fast_level(L0, s[l], t[l], face[l], m[l].linear, v4_lerp);
        if (m[l].n == 2)
            v = v4_lerp(v, cube_fast_level(L1, s[l], t[l], face[l], m[l].linear, v4_lerp),
                        m[l].w);
        v4_store(d, l, v);
    }
}

/* lerp_fused's fmaf is a libm call where the compiler may not use the FMA instruction:
 * with PGL_TEX_FMA_DISPATCH the filter is also built for FMA3 (one vfmadd per lerp of
 * 4 channels, the same correctly rounded fused result) and chosen at run time. */
#ifdef PGL_TEX_FMA_DISPATCH
__attribute__((target("fma"), always_inline)) static inline vec4f
v4_lerp_fma(vec4f a, vec4f b, float w)
{
    return _mm_fmadd_ps(_mm_set1_ps(w), _mm_sub_ps(b, a), a);
}

__attribute__((target("fma"))) static void
cube_fast_filter_fma(const fastcube *f, const mip_pick *m, const float *s, const float *t,
                     const int32_t *face, int n, uint32_t *d)
{
    cube_fast_filter_with(f, m, s, t, face, n, d, v4_lerp_fma);
}
#endif

static void cube_fast_filter(const fastcube *f, const mip_pick *m, const float *s,
                             const float *t, const int32_t *face, int n, uint32_t *d)
{
#ifdef PGL_TEX_FMA_DISPATCH
    if (__builtin_cpu_supports("fma")) {
        cube_fast_filter_fma(f, m, s, t, face, n, d);
        return;
    }
#endif
    cube_fast_filter_with(f, m, s, t, face, n, d, v4_lerp);
}

/* The implicit LOD of each quad of lanes 0..n-1: quad_footprint's lambda. */
static void quad_lambdas(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                         int n, float *lambda)
{
    for (int q = 0; q < (n + 3) / 4; q++)
        lambda[q] = quad_footprint(t, regs, w, 4 * q, n).lambda;
}

/* tex_lane's UNORM8 cube case for lanes 0..n-1, given their footprints (NULL: an
 * implicit LOD, computed here per quad by quad_footprint). */
static void cube_fast_run(const pgl_texture *t, const fastcube *f, uint32_t *regs,
                          const uint32_t *w, int n, const footprint *fp)
{
    float s[PGL_LANES], tt[PGL_LANES];
    int32_t face[PGL_LANES];
    mip_pick m[PGL_LANES];
    int uniform = 1, blend = 0;
    cube_fast_faces(regs + (size_t)w[4] * PGL_LANES, n, s, tt, face);
    batch_picks(t, regs, w, n, fp, quad_lambdas, m, &uniform, &blend);
    /* every lane read above: now the stores */
    cube_fast_filter(f, m, s, tt, face, n, regs + (size_t)w[1] * PGL_LANES);
}

int pgl_tex_fast_path(const pgl_texture *t, uint32_t b)
{
    fast2d f;
    fastcube c;
    return usable(t) && (fast2d_init(t, b, &f) || fastcube_init(t, b, &c));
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
    /* every footprint first: the result rows may be the coordinate rows the quads'
       footprints read (the fast path reads every lane before it stores one) */
    fast2d f;
    fastcube fc;
    int fast = fast2d_init(t, w[3], &f), cube = !fast && fastcube_init(t, w[3], &fc);
    int implicit = (w[3] & PGL_TEX_LOD_MASK) == PGL_TEX_LOD_IMPLICIT;
    footprint fp[PGL_LANES];
    if (!(fast || cube) || !implicit)
        for (int q0 = 0; q0 < n; q0 += 4)
            quad_footprints(t, regs, w, q0, q0 + 4 < n ? q0 + 4 : n, n, &fp[q0]);
    if (fast) {
        fast_batch b;
        fast_run(t, &f, regs, w, n, implicit ? NULL : fp, &b);
        return;
    }
    if (cube) {
        cube_fast_run(t, &fc, regs, w, n, implicit ? NULL : fp);
        return;
    }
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
