/* pgl_blend.c -- blending, color mask and the color write (ES 3.0 §4.1.7, §4.1.9,
 * §4.2.2), every covered sample that passed, into each draw buffer in its own format.
 *
 * Each written draw buffer is a target (pgl_backend.h) with a variant chosen once per
 * draw (pgl_color_choose) by its storage class, blending, color mask and dithering;
 * the color mask and the format's absent channels are folded into one write mask, so
 * a target with every channel written runs no mask code.  Conversions of values to a
 * format's channels: pgl_color_formats.c (llvmpipe's rules, measured there).
 *
 * 8-bit targets (RGBA8 storage).  Conversion float -> unorm8: pgl_unorm8() in
 * pgl_backend.h.  Blending runs in 8-bit fixed point, as llvmpipe does (it blends
 * unorm8 render targets in their own type, lp_bld_blend.c): the source color
 * converted to unorm8 by pgl_unorm8, the constant color likewise (so clamped), each
 * product a*b/255 rounded exactly by Blinn's formula t = a*b, (t + (t >> 8) + 0x80) >> 8
 * (lp_build_mul_norm), ONE_MINUS_X = 255 - x, sums and differences saturated to
 * [0, 255].  Checked equal to llvmpipe on 1500 random factor/equation/color cases
 * (a float32 blend differed on a fifth of them, by up to 2/255).
 * Low-precision formats (RGBA4, RGB5_A1, RGB565: channels of n < 8 bits) store each
 * channel as k widened to 8 bits by bit replication (pgl_expand8); like llvmpipe, the color
 * is converted to unorm8 first, blended there against the destination widened to 8
 * bits by bit replication (llvmpipe's, pgl_color_formats.c), then narrowed to n bits
 * (pgl_scale_bits; 256-entry tables per channel).
 * Dithering (ES 3.0 §4.1.10), only for those formats and only with DITHER enabled
 * (llvmpipe ignores DITHER, so with it disabled the results are llvmpipe's; on 8-bit
 * and float targets it changes nothing, as on GPUs and Mesa): an ordered dither with
 * the 4x4 Bayer matrix M below, indexed by window (x & 3, y & 3), replaces the
 * narrowing of the unorm8 value u by
 *     k = floor(u * (2^n - 1) / 255 + (2 * M[y & 3][x & 3] + 1) / 32)
 * computed exactly in integers; averaged over the 16 positions it is u's fraction,
 * and it never leaves [0, 2^n - 1].  PGL_STAGE_DITHER says it ran.
 *
 * Float targets (RGBA32F storage: float32, half, 11/10-bit floats, RGB10_A2, sRGB).
 * Blending runs in float32 (ES 3.0 §4.1.7): for float formats nothing is clamped, not
 * even the constant color; for the fixed-point ones (RGB10_A2, sRGB) the source, the
 * constant color and the result are clamped to [0, 1].  The destination is the stored
 * value (sRGB: already linear, so blending happens in linear space), the result is
 * converted to the format as a write is.  MIN and MAX ignore the factors.  Measured
 * on llvmpipe: half-float blending equal on every channel of 256 random pixels; sRGB
 * within 2 codes (DEVIATION: llvmpipe decodes the destination and encodes the result
 * with approximations, pgl_color_formats.c).  RGB10_A2 is the exception: llvmpipe
 * blends it in unorm16 fixed point like an 8-bit target (its blend type for 10-bit
 * channels), and so does blend_unorm16 here, equal to llvmpipe.
 *
 * Integer targets (RGBA32I/UI): never blended, even with BLEND enabled (ES 3.0
 * §4.1.7); the shader's integer bits are clamped to the channel's range.
 */
#include <string.h>
#include "pgl_backend.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Blending in n-bit fixed point (n = 8 for unorm8 targets, 16 for RGB10_A2, as
 * llvmpipe blends them), values in [0, one], one = 2^n - 1. */

/* a * b / one for a, b in [0, one], rounded by Blinn's formula t = a*b,
 * (t + (t >> n) + 2^(n-1)) >> n (lp_build_mul_norm; exact rounding for n = 8); no
 * overflow for n <= 16. */
PGL_SPECIALISE uint32_t mul_norm(uint32_t a, uint32_t b, const int32_t n)
{
    uint32_t t = a * b;
    return (t + (t >> n) + (1u << (n - 1))) >> n;
}

/* The factor for channel c (0..2 color, 3 alpha), ES 3.0 table 4.2, in 1/one. */
PGL_SPECIALISE uint32_t factor(int32_t f, int32_t c, const uint32_t s[4], const uint32_t d[4],
                               const uint32_t k[4], const uint32_t one)
{
    switch (f) {
    case PGL_GL_ZERO: return 0;
    case PGL_GL_SRC_COLOR: return s[c];
    case PGL_GL_ONE_MINUS_SRC_COLOR: return one - s[c];
    case PGL_GL_DST_COLOR: return d[c];
    case PGL_GL_ONE_MINUS_DST_COLOR: return one - d[c];
    case PGL_GL_SRC_ALPHA: return s[3];
    case PGL_GL_ONE_MINUS_SRC_ALPHA: return one - s[3];
    case PGL_GL_DST_ALPHA: return d[3];
    case PGL_GL_ONE_MINUS_DST_ALPHA: return one - d[3];
    case PGL_GL_CONSTANT_COLOR: return k[c];
    case PGL_GL_ONE_MINUS_CONSTANT_COLOR: return one - k[c];
    case PGL_GL_CONSTANT_ALPHA: return k[3];
    case PGL_GL_ONE_MINUS_CONSTANT_ALPHA: return one - k[3];
    case PGL_GL_SRC_ALPHA_SATURATE: {
        uint32_t t = one - d[3];
        return c == 3 ? one : (s[3] < t ? s[3] : t);
    }
    default: return one;   /* ONE */
    }
}

PGL_SPECIALISE uint32_t equation(int32_t eq, uint32_t s, uint32_t sf, uint32_t d, uint32_t df,
                                 const int32_t n)
{
    const uint32_t one = (1u << n) - 1u;
    uint32_t a = mul_norm(s, sf, n), b = mul_norm(d, df, n);
    switch (eq) {
    case PGL_GL_FUNC_SUBTRACT: return a > b ? a - b : 0;
    case PGL_GL_FUNC_REVERSE_SUBTRACT: return b > a ? b - a : 0;
    case PGL_GL_MIN: return s < d ? s : d;      /* MIN/MAX ignore the factors */
    case PGL_GL_MAX: return s > d ? s : d;
    default: return a + b < one ? a + b : one;  /* FUNC_ADD */
    }
}

/* Blends the source s over the destination dst, n-bit values. */
PGL_SPECIALISE void blend_fixed(const pgl_draw *d, const uint32_t s[4], const uint32_t k[4],
                                uint32_t out[4], const uint32_t dst[4], const int32_t n)
{
    const uint32_t one = (1u << n) - 1u;
    for (int32_t c = 0; c < 4; c++) {
        int32_t eq = c < 3 ? d->blend_eq_rgb : d->blend_eq_alpha;
        int32_t sf = c < 3 ? d->blend_src_rgb : d->blend_src_alpha;
        int32_t df = c < 3 ? d->blend_dst_rgb : d->blend_dst_alpha;
        out[c] = equation(eq, s[c], factor(sf, c, s, dst, k, one), dst[c],
                          factor(df, c, s, dst, k, one), n);
    }
}

/* Blends the source bytes s over the 4 destination bytes dst (unorm8). */
static void blend_pixel(const pgl_draw *d, const uint8_t s[4], const uint8_t k[4],
                        uint8_t out[4], const uint8_t dst[4])
{
    uint32_t s32[4], k32[4], d32[4], o32[4];
    for (int32_t c = 0; c < 4; c++) {
        s32[c] = s[c];
        k32[c] = k[c];
        d32[c] = dst[c];
    }
    blend_fixed(d, s32, k32, o32, d32, 8);
    for (int32_t c = 0; c < 4; c++)
        out[c] = (uint8_t)o32[c];
}

/* Converts the shader's colors of the batch's nquads quads to unorm8 RGBA bytes for
 * every written buffer, one pass over the contiguous register rows.  With SSE2, a
 * quad's four lanes at a time: maxps(v, 0) and minps(v, 1) are exactly pgl_clamp01's
 * two selects (NaN -> 0), then the same float32 multiply and add, so the bytes are
 * pgl_unorm8's.  The sum t = 32768 + k/256 has the bits 0x47000000 | k (k <= 255), so
 * a left shift by 8, 16 or 24 leaves k alone in its byte and only red needs a mask. */
#if defined(__SSE2__)
/* Four lanes of one channel: the bits 0x47000000 | unorm8. */
static inline __m128i unorm8_bits(const uint32_t *p)
{
    __m128 v = _mm_castsi128_ps(_mm_loadu_si128((const __m128i *)(const void *)p));
    v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    v = _mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0f / 256.0f)), _mm_set1_ps(32768.0f));
    return _mm_castps_si128(v);
}

static void convert_lanes(const uint32_t *reg, uint8_t (*out)[4], int32_t nquads)
{
    const __m128i low = _mm_set1_epi32(0xFF);
    for (int32_t l = 0; l < 4 * nquads; l += 4) {
        __m128i r = _mm_and_si128(unorm8_bits(reg + l), low);
        __m128i g = _mm_slli_epi32(unorm8_bits(reg + PGL_LANES + l), 8);
        __m128i b = _mm_slli_epi32(unorm8_bits(reg + 2 * PGL_LANES + l), 16);
        __m128i a = _mm_slli_epi32(unorm8_bits(reg + 3 * PGL_LANES + l), 24);
        __m128i px = _mm_or_si128(_mm_or_si128(r, g), _mm_or_si128(b, a));
        _mm_storeu_si128((__m128i *)(void *)out[l], px);   /* x86: little endian */
    }
}
#else
static void convert_lanes(const uint32_t *reg, uint8_t (*out)[4], int32_t nquads)
{
    for (int32_t c = 0; c < 4; c++)
        for (int32_t l = 0; l < 4 * nquads; l++) {
            float v;
            memcpy(&v, &reg[c * PGL_LANES + l], 4);
            out[l][c] = pgl_unorm8(v);
        }
}
#endif

/* The ordered-dither matrix (a 4x4 Bayer matrix), [y & 3][x & 3]. */
static const uint8_t bayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9},
                                     {15, 7, 13, 5}};

/* Narrows the unorm8 channels px of a low-precision target at window (x, y) to its
 * bits and stores their 8-bit values back into px. */
PGL_SPECIALISE void requantize(const pgl_target *t, uint8_t px[4], size_t x, size_t y,
                               const int32_t dither)
{
    const pgl_color_layout *l = &t->layout;
    if (!dither) {
        for (int32_t c = 0; c < 4; c++)
            px[c] = l->requant[c][px[c]];
        return;
    }
    uint32_t thr = 2u * bayer4[y & 3u][x & 3u] + 1u;
    for (int32_t c = 0; c < 4; c++) {
        int32_t n = l->bits[c];
        if (n >= 8)
            continue;
        uint32_t m = (1u << n) - 1u;
        px[c] = pgl_expand8((32u * px[c] * m + 255u * thr) / (32u * 255u), n);
    }
}

/* Writes one covered pixel's samples (mask m) at p, window (x, y). */
PGL_SPECIALISE void write_samples(const pgl_backend *b, const pgl_target *t, uint8_t *p,
                                  uint32_t m, const uint8_t src[4], const uint8_t wm[4],
                                  size_t x, size_t y, const int32_t blend,
                                  const int32_t masked, const int32_t quant,
                                  const int32_t dither)
{
    for (int32_t s = 0; s < b->samples; s++, p += 4) {
        if (!((m >> s) & 1u))
            continue;
        uint8_t out[4];
        if (blend && quant) {   /* the destination as llvmpipe widens it */
            uint8_t dst[4];
            for (int32_t c = 0; c < 4; c++)
                dst[c] = t->layout.blend_dst[c][p[c]];
            blend_pixel(b->d, src, b->blend_k, out, dst);
            requantize(t, out, x, y, dither);
        } else if (blend) {
            blend_pixel(b->d, src, b->blend_k, out, p);
        } else {
            memcpy(out, src, 4);
        }
        if (masked)
            for (int32_t c = 0; c < 4; c++)
                out[c] = (uint8_t)((out[c] & wm[c]) | (p[c] & ~wm[c]));
        memcpy(p, out, 4);
    }
}

/* An 8-bit target for a batch of nquads shaded quads, in batch (= primitive) order.
 * Single-sampled, unblended, unmasked quads whose four pixels are all covered are two
 * 8-byte row copies (a batch of only such quads: a loop of nothing else).  Unblended
 * low-precision colors are narrowed once per lane, before the writes. */
PGL_SPECIALISE void color8_generic(pgl_backend *b, const pgl_target *t, int32_t nquads,
                                   const int32_t blend, const int32_t masked,
                                   const int32_t quant, const int32_t dither)
{
    const size_t S = (size_t)b->samples, W = (size_t)b->width;
    const int32_t fast = !blend && !masked && S == 1;
    uint8_t wm[4];
    for (int32_t c = 0; c < 4; c++)
        wm[c] = (uint8_t)t->wmask[c];
    uint8_t (*src)[4] = b->qrgba[t->slot];
    convert_lanes(&b->regs[(size_t)t->reg * PGL_LANES], src, nquads);
    for (int32_t l = 0; quant && !blend && l < 4 * nquads; l++)
        requantize(t, src[l], (size_t)(b->qx[l >> 2] + (l & 1)),
                   (size_t)(b->qy[l >> 2] + ((l >> 1) & 1)), dither);
    const int32_t all = fast && !b->late && b->qlive == 4 * nquads;   /* every lane */
    uint8_t *data = t->data;
    for (int32_t q = 0; all && q < nquads; q++) {
        size_t x = (size_t)b->qx[q], y = (size_t)b->qy[q];
        memcpy(data + 4 * (y * W + x), src[4 * q], 8);
        memcpy(data + 4 * ((y + 1) * W + x), src[4 * q + 2], 8);
    }
    for (int32_t q = 0; !all && q < nquads; q++) {
        const uint32_t *m = &b->qmask[4 * q];
        size_t x = (size_t)b->qx[q], y = (size_t)b->qy[q];
        if (fast && m[0] && m[1] && m[2] && m[3]) {
            memcpy(data + 4 * (y * W + x), src[4 * q], 8);
            memcpy(data + 4 * ((y + 1) * W + x), src[4 * q + 2], 8);
            continue;
        }
        for (int32_t l = 0; l < 4; l++) {
            if (!m[l])
                continue;
            size_t px = x + (size_t)(l & 1), py = y + (size_t)(l >> 1);
            uint8_t *p = data + 4 * (py * W + px) * S;
            if (fast)
                memcpy(p, src[4 * q + l], 4);
            else
                write_samples(b, t, p, m[l], src[4 * q + l], wm, px, py, blend, masked,
                              quant, dither);
        }
    }
}

#define PGL_COLOR8_VARIANT(name, bl, mk, qu, di)                                           \
    static void name(pgl_backend *b, const pgl_target *t, int32_t nquads)                 \
    {                                                                                      \
        color8_generic(b, t, nquads, bl, mk, qu, di);                                      \
    }
PGL_COLOR8_VARIANT(color8_plain, 0, 0, 0, 0)
PGL_COLOR8_VARIANT(color8_masked, 0, 1, 0, 0)
PGL_COLOR8_VARIANT(color8_blend, 1, 0, 0, 0)
PGL_COLOR8_VARIANT(color8_blend_masked, 1, 1, 0, 0)
PGL_COLOR8_VARIANT(color8q_plain, 0, 0, 1, 0)
PGL_COLOR8_VARIANT(color8q_masked, 0, 1, 1, 0)
PGL_COLOR8_VARIANT(color8q_blend, 1, 0, 1, 0)
PGL_COLOR8_VARIANT(color8q_blend_masked, 1, 1, 1, 0)
PGL_COLOR8_VARIANT(color8d_plain, 0, 0, 1, 1)
PGL_COLOR8_VARIANT(color8d_masked, 0, 1, 1, 1)
PGL_COLOR8_VARIANT(color8d_blend, 1, 0, 1, 1)
PGL_COLOR8_VARIANT(color8d_blend_masked, 1, 1, 1, 1)
#undef PGL_COLOR8_VARIANT

/* [no quantization, table, dither][blend][masked] */
static const pgl_target_fn color8_variants[3][2][2] = {
    {{color8_plain, color8_masked}, {color8_blend, color8_blend_masked}},
    {{color8q_plain, color8q_masked}, {color8q_blend, color8q_blend_masked}},
    {{color8d_plain, color8d_masked}, {color8d_blend, color8d_blend_masked}}};

/* ------------------------------------------------------------ float targets ---- */

/* The factor for channel c (ES 3.0 table 4.2) in float. */
static inline float factorf(int32_t f, int32_t c, const float s[4], const float d[4],
                            const float k[4])
{
    switch (f) {
    case PGL_GL_ZERO: return 0.0f;
    case PGL_GL_SRC_COLOR: return s[c];
    case PGL_GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[c];
    case PGL_GL_DST_COLOR: return d[c];
    case PGL_GL_ONE_MINUS_DST_COLOR: return 1.0f - d[c];
    case PGL_GL_SRC_ALPHA: return s[3];
    case PGL_GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case PGL_GL_DST_ALPHA: return d[3];
    case PGL_GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case PGL_GL_CONSTANT_COLOR: return k[c];
    case PGL_GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - k[c];
    case PGL_GL_CONSTANT_ALPHA: return k[3];
    case PGL_GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - k[3];
    case PGL_GL_SRC_ALPHA_SATURATE: {
        float t = 1.0f - d[3];
        return c == 3 ? 1.0f : (s[3] < t ? s[3] : t);
    }
    default: return 1.0f;   /* ONE */
    }
}

static inline float equationf(int32_t eq, float s, float sf, float d, float df)
{
    switch (eq) {
    case PGL_GL_FUNC_SUBTRACT: return s * sf - d * df;
    case PGL_GL_FUNC_REVERSE_SUBTRACT: return d * df - s * sf;
    case PGL_GL_MIN: return s < d ? s : d;
    case PGL_GL_MAX: return s > d ? s : d;
    default: return s * sf + d * df;   /* FUNC_ADD */
    }
}

/* Blends src over the stored dst of a float target; fixed: the target is fixed-point
 * (src already clamped, the result clamped). */
static inline void blendf(const pgl_draw *d, const pgl_target *t, const float src[4],
                          const float dst[4], float out[4], const int32_t fixed)
{
    for (int32_t c = 0; c < 4; c++) {
        int32_t eq = c < 3 ? d->blend_eq_rgb : d->blend_eq_alpha;
        int32_t sf = c < 3 ? d->blend_src_rgb : d->blend_src_alpha;
        int32_t df = c < 3 ? d->blend_dst_rgb : d->blend_dst_alpha;
        float v = equationf(eq, src[c], factorf(sf, c, src, dst, t->k), dst[c],
                            factorf(df, c, src, dst, t->k));
        out[c] = fixed ? pgl_clamp01(v) : v;
    }
}

/* Stores the 4 words v at p, the channels of the write mask only. */
static inline void store_words(uint8_t *p, const uint32_t v[4], const uint32_t wm[4],
                               const int32_t masked)
{
    uint32_t w[4];
    if (masked) {
        memcpy(w, p, 16);
        for (int32_t c = 0; c < 4; c++)
            w[c] = (v[c] & wm[c]) | (w[c] & ~wm[c]);
        memcpy(p, w, 16);
    } else {
        memcpy(p, v, 16);
    }
}

/* The batch's colors of lane `lane` as 4 words from the target's registers. */
static inline void lane_words(const pgl_backend *b, const pgl_target *t, int32_t lane,
                              uint32_t v[4])
{
    for (int32_t c = 0; c < 4; c++)
        v[c] = b->regs[(size_t)(t->reg + c) * PGL_LANES + (size_t)lane];
}

/* The first sample's 16-byte element of batch lane `lane`. */
static inline uint8_t *lane_element(const pgl_backend *b, const pgl_target *t, int32_t lane)
{
    size_t x = (size_t)b->qx[lane >> 2] + (size_t)(lane & 1);
    size_t y = (size_t)b->qy[lane >> 2] + (size_t)((lane >> 1) & 1);
    return t->data + 16 * (y * (size_t)b->width + x) * (size_t)b->samples;
}

/* RGB10_A2 blending, llvmpipe's (verified equal on 256 random SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA pixels): in unorm16, the source and constant color by the unorm
 * rule, the stored k / (2^n - 1) widened to 16 bits by bit replication, the result
 * narrowed as a write narrows it. */
static void blend_unorm16(const pgl_backend *b, const pgl_target *t, const float src[4],
                          const float dst[4], float out[4])
{
    const pgl_color_layout *l = &t->layout;
    uint32_t s16[4], k16[4], d16[4], o16[4];
    for (int32_t c = 0; c < 4; c++) {
        int32_t n = l->bits[c];
        uint32_t m = (1u << n) - 1u;
        s16[c] = pgl_unorm_bits(src[c], 16);
        k16[c] = pgl_unorm_bits(t->k[c], 16);
        d16[c] = pgl_replicate((uint32_t)(pgl_clamp01(dst[c]) * (float)m + 0.5f), n, 16);
    }
    blend_fixed(b->d, s16, k16, o16, d16, 16);
    for (int32_t c = 0; c < 4; c++) {
        int32_t n = l->bits[c];
        out[c] = (float)((double)pgl_scale_bits(o16[c], 16, n) / (double)((1u << n) - 1u));
    }
}

/* A float target of class cls (RGBA32F storage): unblended, the lane's color is
 * converted once and stored into each covered sample. */
PGL_SPECIALISE void colorf_generic(pgl_backend *b, const pgl_target *t, int32_t nquads,
                                   const int32_t cls, const int32_t blend,
                                   const int32_t masked)
{
    const int32_t fixed = cls == PGL_CL_UNORM || cls == PGL_CL_SRGB;
    const pgl_color_layout *l = &t->layout;
    for (int32_t lane = 0; lane < 4 * nquads; lane++) {
        uint32_t m = b->qmask[lane], w[4];
        if (!m)
            continue;
        uint8_t *p = lane_element(b, t, lane);
        float src[4], out[4];
        lane_words(b, t, lane, w);
        memcpy(src, w, 16);
        for (int32_t c = 0; c < 4; c++) {
            if (blend && fixed)
                src[c] = pgl_clamp01(src[c]);
            out[c] = blend ? 0.0f : pgl_encode_channel(l, cls, c, src[c]);
        }
        for (int32_t s = 0; s < b->samples; s++, p += 16) {
            if (!((m >> s) & 1u))
                continue;
            if (blend && cls == PGL_CL_UNORM) {
                float dst[4];
                memcpy(dst, p, 16);
                blend_unorm16(b, t, src, dst, out);
            } else if (blend) {
                float dst[4];
                memcpy(dst, p, 16);
                blendf(b->d, t, src, dst, out, fixed);
                for (int32_t c = 0; c < 4; c++)
                    out[c] = pgl_encode_channel(l, cls, c, out[c]);
            }
            memcpy(w, out, 16);
            store_words(p, w, t->wmask, masked);
        }
    }
}

#define PGL_COLORF_VARIANT(name, cls, bl, mk)                                              \
    static void name(pgl_backend *b, const pgl_target *t, int32_t nquads)                 \
    {                                                                                      \
        colorf_generic(b, t, nquads, cls, bl, mk);                                         \
    }
#define PGL_COLORF_CLASS(suffix, cls)                                                      \
    PGL_COLORF_VARIANT(colorf_##suffix, cls, 0, 0)                                         \
    PGL_COLORF_VARIANT(colorf_##suffix##_masked, cls, 0, 1)                                \
    PGL_COLORF_VARIANT(colorf_##suffix##_blend, cls, 1, 0)                                 \
    PGL_COLORF_VARIANT(colorf_##suffix##_blend_masked, cls, 1, 1)
PGL_COLORF_CLASS(f32, PGL_CL_F32)
PGL_COLORF_CLASS(f16, PGL_CL_F16)
PGL_COLORF_CLASS(uf, PGL_CL_UF)
PGL_COLORF_CLASS(unorm, PGL_CL_UNORM)
PGL_COLORF_CLASS(srgb, PGL_CL_SRGB)
#undef PGL_COLORF_CLASS
#undef PGL_COLORF_VARIANT

#define PGL_COLORF_ROW(suffix)                                                             \
    {{colorf_##suffix, colorf_##suffix##_masked},                                          \
     {colorf_##suffix##_blend, colorf_##suffix##_blend_masked}}
/* [cls - PGL_CL_F32][blend][masked] */
static const pgl_target_fn colorf_variants[5][2][2] = {
    PGL_COLORF_ROW(f32), PGL_COLORF_ROW(f16), PGL_COLORF_ROW(uf), PGL_COLORF_ROW(unorm),
    PGL_COLORF_ROW(srgb)};
#undef PGL_COLORF_ROW

/* ---------------------------------------------------------- integer targets ---- */

PGL_SPECIALISE void colori_generic(pgl_backend *b, const pgl_target *t, int32_t nquads,
                                   const int32_t is_signed, const int32_t masked)
{
    const pgl_color_layout *l = &t->layout;
    for (int32_t lane = 0; lane < 4 * nquads; lane++) {
        uint32_t m = b->qmask[lane], v[4];
        if (!m)
            continue;
        uint8_t *p = lane_element(b, t, lane);
        lane_words(b, t, lane, v);
        for (int32_t c = 0; c < 4; c++)
            v[c] = pgl_clamp_int(v[c], l->bits[c], is_signed);
        for (int32_t s = 0; s < b->samples; s++, p += 16)
            if ((m >> s) & 1u)
                store_words(p, v, t->wmask, masked);
    }
}

#define PGL_COLORI_VARIANT(name, sg, mk)                                                   \
    static void name(pgl_backend *b, const pgl_target *t, int32_t nquads)                 \
    {                                                                                      \
        colori_generic(b, t, nquads, sg, mk);                                              \
    }
PGL_COLORI_VARIANT(colori_uint, 0, 0)
PGL_COLORI_VARIANT(colori_uint_masked, 0, 1)
PGL_COLORI_VARIANT(colori_int, 1, 0)
PGL_COLORI_VARIANT(colori_int_masked, 1, 1)
#undef PGL_COLORI_VARIANT

/* [signed][masked] */
static const pgl_target_fn colori_variants[2][2] = {{colori_uint, colori_uint_masked},
                                                    {colori_int, colori_int_masked}};

/* ------------------------------------------------------------- the stage ------- */

/* Every target, then the statistics of the batch. */
static void color_stage(pgl_backend *b, int32_t nquads)
{
    pgl_draw *d = b->d;
    for (int32_t i = 0; i < b->ntargets; i++)
        b->targets[i].write(b, &b->targets[i], nquads);
    int64_t written = b->qsamples, blended = b->qlive;   /* the masks as batched */
    if (b->late) {   /* ... or as the late stages left them */
        written = blended = 0;
        for (int32_t i = 0; i < 4 * nquads; i++) {
            blended += b->qmask[i] != 0;
            written += pgl_popcount(b->qmask[i]);
        }
    }
    d->stats.fragments_blended += b->any_blend ? blended : 0;
    d->stats.samples_written += written;
    if (blended)
        d->stats.stages |= b->color_stages;
}

/* A surface usable with the draw's framebuffer geometry (else treated as absent, so a
 * mismatched surface can never be indexed out of bounds). */
static int32_t surface_fits(const pgl_backend *b, const pgl_surface *s)
{
    return s->data && s->width == b->width && s->height == b->height &&
           s->samples == b->samples;
}

/* Target t for surface s; 0 when nothing of it would be written. */
static int32_t target_setup(pgl_backend *b, pgl_target *t, const pgl_surface *s)
{
    const pgl_draw *d = b->d;
    int32_t cls = pgl_color_layout_of(s, &t->layout);
    uint32_t present = t->layout.present, written = 0;
    for (int32_t c = 0; c < 4; c++)
        written |= (d->color_mask[c] ? 1u : 0u) << c;
    written &= present;
    if (cls == PGL_CL_NONE || written == 0)
        return 0;
    int32_t masked = written != 0xFu;
    int32_t integer = cls == PGL_CL_INT || cls == PGL_CL_UINT;
    int32_t blend = d->blend_enable && !integer;
    int32_t fixed = cls == PGL_CL_UNORM || cls == PGL_CL_SRGB;
    for (int32_t c = 0; c < 4; c++) {
        t->wmask[c] = ((written >> c) & 1u) ? 0xFFFFFFFFu : 0u;
        t->k[c] = fixed ? pgl_clamp01(d->blend_color[c]) : d->blend_color[c];
    }
    t->data = s->data;
    uint32_t stages = PGL_STAGE_WRITE | (blend ? PGL_STAGE_BLEND : 0) |
                      ((present & ~written) ? PGL_STAGE_COLOR_MASK : 0);
    if (cls == PGL_CL_UNORM8 || cls == PGL_CL_UNORM8_LOW) {
        int32_t quant = cls == PGL_CL_UNORM8 ? 0 : d->dither ? 2 : 1;
        stages |= quant == 2 ? PGL_STAGE_DITHER : 0;
        t->write = color8_variants[quant][blend][masked];
    } else if (integer) {
        t->write = colori_variants[cls == PGL_CL_INT][masked];
    } else {
        t->write = colorf_variants[cls - PGL_CL_F32][blend][masked];
    }
    b->any_blend |= blend;
    b->color_stages |= stages;
    return 1;
}

void pgl_color_choose(pgl_backend *b)
{
    pgl_draw *d = b->d;
    b->ntargets = 0;
    b->any_blend = 0;
    b->color_stages = 0;
    for (int32_t c = 0; c < 4; c++)
        b->blend_k[c] = pgl_unorm8(d->blend_color[c]);
    for (int32_t i = 0; i < PGL_MAX_DRAW_BUFFERS; i++) {
        pgl_target *t = &b->targets[b->ntargets];
        if (b->color_reg[i] < 0 || !surface_fits(b, &d->color[i]))
            continue;
        t->reg = b->color_reg[i];
        t->slot = b->ntargets;
        b->ntargets += target_setup(b, t, &d->color[i]);
    }
    b->color = b->ntargets ? color_stage : NULL;   /* nothing written, nothing runs */
}
