/* pgl_texture_fast.c -- the texture sampler's fast paths (pgl_tex_fast_path): the TEX
 * lookups a shader makes most, UNORM8 2D textures with REPEAT or CLAMP_TO_EDGE and
 * UNORM8 cube maps, for a whole batch of lanes at once.  Each computes what the
 * general path of pgl_texture.c computes, bit for bit, with its very helpers
 * (pgl_sampler.h); only the order of the work differs: what depends on the
 * instruction alone (the levels' bounds, the wraps, the filters) is done once, the
 * lanes go through each step together, 4 at a time with SSE2 (and FMA3 for the cube
 * filter, chosen at run time).  Kept apart from the general path, which stays the
 * reference for every rule (why each value rounds as it does: pgl_texture.c's file
 * comment): tests/test_texture_speed_paths.py runs both, with SSE2, with
 * -DPGL_TEX_NO_FMA and with the scalar fallback -DPGL_TEX_NO_SSE2, under ASan and
 * UBSan and compares every result word.
 */
#include "pgl_sampler.h"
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

/* The implicit LOD of each quad of lanes 0..n-1 (pgl_tex_quad_footprint's lambda for a
 * 2D texture without anisotropy): with SSE2 four quads at a time when the quads are
 * whole (the same operations: lod_from_derivs' sums, fmax_nan's select, fast_log2's
 * bits). */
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
        lambda[q] = pgl_tex_quad_footprint(t, regs, w, 4 * q, n).lambda;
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
 * path picks them (pgl_tex_quad_footprint, pgl_tex_footprints, pick_levels), then per
 * lane the footprint of sample_level: a texel on the lane's face (every texel but
 * those of the lanes within half a texel of an edge) is one unchecked load of a level
 * whose bounds were checked when the instruction started; a texel off the face goes
 * through cube_texel and cube_corner_filter as in the general path.  The fused lerps
 * run on the four channels of a texel at once (SSE2, FMA3 where the CPU has it: the
 * same correctly rounded operation per channel as lerp_fused). */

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

/* The implicit LOD of each quad of lanes 0..n-1: pgl_tex_quad_footprint's lambda. */
static void quad_lambdas(const pgl_texture *t, const uint32_t *regs, const uint32_t *w,
                         int n, float *lambda)
{
    for (int q = 0; q < (n + 3) / 4; q++)
        lambda[q] = pgl_tex_quad_footprint(t, regs, w, 4 * q, n).lambda;
}

/* tex_lane's UNORM8 cube case for lanes 0..n-1, given their footprints (NULL: an
 * implicit LOD, computed here per quad by pgl_tex_quad_footprint). */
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

/* ------------------------------------------------------------------ entry points -- */

int pgl_tex_fast_path(const pgl_texture *t, uint32_t b)
{
    fast2d f;
    fastcube c;
    return usable(t) && (fast2d_init(t, b, &f) || fastcube_init(t, b, &c));
}

int pgl_tex_fast_run(const pgl_texture *t, uint32_t *regs, const uint32_t *w, int n)
{
    fast2d f;
    fastcube fc;
    int fast = fast2d_init(t, w[3], &f), cube = !fast && fastcube_init(t, w[3], &fc);
    if (!fast && !cube)
        return 0;
    /* every footprint first: the result rows may be the coordinate rows the quads'
       footprints read (the fast path reads every lane before it stores one); an
       implicit LOD is computed by the fast path itself */
    int implicit = (w[3] & PGL_TEX_LOD_MASK) == PGL_TEX_LOD_IMPLICIT;
    footprint fp[PGL_LANES];
    if (!implicit)
        pgl_tex_footprints(t, regs, w, n, fp);
    if (fast) {
        fast_batch b;
        fast_run(t, &f, regs, w, n, implicit ? NULL : fp, &b);
    } else {
        cube_fast_run(t, &fc, regs, w, n, implicit ? NULL : fp);
    }
    return 1;
}
