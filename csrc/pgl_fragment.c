/* pgl_fragment.c -- from covered quads to shaded fragments: interpolation into the
 * fragment shader's registers, early depth/stencil, batches of up to PGL_BATCH_QUADS
 * quads (PGL_LANES lanes) per shader run, then the late per-fragment operations in
 * primitive order.
 *
 * Lane layout (pgl_api.h): lane 4q+0 = (x,y), +1 = (x+1,y), +2 = (x,y+1), +3 =
 * (x+1,y+1), y up.  A lane of a batched quad whose sample mask is 0 is a helper lane:
 * it runs the shader (derivatives need all four) and never writes anything.
 * One shader invocation per pixel, inputs at the pixel centre (ES 3.0 §3.6.1: any
 * location inside the pixel is allowed); depth is per sample, at each sample position.
 * Centroid varyings (multisampled only: single-sampled they are smooth, the centre
 * being the sample) are taken at the centre when every sample of the pixel is covered
 * and otherwise at the lowest-numbered covered sample, as llvmpipe does
 * (lp_bld_interp.c calc_centroid_offsets); "covered" is the rasterized coverage after
 * SAMPLE_COVERAGE, before the depth and stencil tests.  Helper lanes (no coverage)
 * use the centre.  Only draws with a centroid varying run that code.
 */
#include <string.h>
#include "pgl_backend.h"

/* The four lanes lane0..lane0+3 (one quad, contiguous in a register row) of reg. */
static inline void put4(uint32_t *regs, int32_t reg, int32_t lane0, const float v[4])
{
    memcpy(&regs[(size_t)reg * PGL_LANES + (size_t)lane0], v, 4 * sizeof(float));
}

static inline void put4_bits(uint32_t *regs, int32_t reg, int32_t lane0, uint32_t v)
{
    const uint32_t t[4] = {v, v, v, v};
    memcpy(&regs[(size_t)reg * PGL_LANES + (size_t)lane0], t, sizeof t);
}

/* Barycentrics at the four pixel centres of the quad at (x, y). */
static void quad_barycentrics(const pgl_prim *p, int32_t x, int32_t y, float l1[4], float l2[4])
{
    static const double DX[4] = {0.0, 1.0, 0.0, 1.0}, DY[4] = {0.0, 0.0, 1.0, 1.0};
    double fx = (double)x + 0.5 - p->ox, fy = (double)y + 0.5 - p->oy;
    double b1 = p->l1x * fx + p->l1y * fy, b2 = p->l2x * fx + p->l2y * fy;
    for (int32_t l = 0; l < 4; l++) {
        l1[l] = (float)(b1 + p->l1x * DX[l] + p->l1y * DY[l]);
        l2[l] = (float)(b2 + p->l2x * DX[l] + p->l2y * DY[l]);
    }
}

/* Smooth varying words [i0, i1) at barycentrics l1, l2 into lanes lane0..lane0+3. */
PGL_SPECIALISE void write_smooth(pgl_backend *b, int32_t lane0, int32_t i0, int32_t i1,
                                const float l1[4], const float l2[4], float w[4])
{
    const pgl_prim *p = &b->prim;
    float inv[4], v[4];
    for (int32_t l = 0; l < 4; l++) {
        w[l] = p->w0 + l1[l] * p->dw1 + l2[l] * p->dw2;
        inv[l] = 1.0f / w[l];
    }
    for (int32_t i = i0; i < i1; i++) {
        float a0 = p->a0[i], d1 = p->d1[i], d2 = p->d2[i];
        for (int32_t l = 0; l < 4; l++)
            v[l] = (a0 + l1[l] * d1 + l2[l] * d2) * inv[l];
        put4(b->regs, b->smooth_reg[i], lane0, v);
    }
}

/* The centroid varyings of the quad at (x, y) with coverage cover (see the top). */
static void write_centroid(pgl_backend *b, int32_t x, int32_t y, int32_t lane0,
                           const uint32_t cover[4], const float l1[4], const float l2[4])
{
    const pgl_prim *p = &b->prim;
    float c1[4], c2[4], w[4];
    for (int32_t l = 0; l < 4; l++) {
        uint32_t m = cover[l];
        c1[l] = l1[l];
        c2[l] = l2[l];
        if (m == 0 || m == b->all_samples)
            continue;
        int32_t s = 0;
        while (!((m >> s) & 1u))
            s++;
        double fx = (double)(x + (l & 1)) + (double)b->sample_pos[s][0] / PGL_ONE - p->ox;
        double fy = (double)(y + (l >> 1)) + (double)b->sample_pos[s][1] / PGL_ONE - p->oy;
        c1[l] = (float)(p->l1x * fx + p->l1y * fy);
        c2[l] = (float)(p->l2x * fx + p->l2y * fy);
    }
    write_smooth(b, lane0, b->nsmooth - b->ncentroid, b->nsmooth, c1, c2, w);
}

/* Writes the shader inputs of the quad into lanes lane0..lane0+3: each input row's
 * four lanes computed in a local vector, then stored at once. */
static void write_inputs(pgl_backend *b, int32_t x, int32_t y, int32_t lane0,
                         const float l1[4], const float l2[4], const float zc[4],
                         const uint32_t cover[4])
{
    const pgl_prim *p = &b->prim;
    uint32_t *regs = b->regs;
    float w[4], v[4];
    write_smooth(b, lane0, 0, b->nsmooth - b->ncentroid, l1, l2, w);
    if (b->ncentroid)
        write_centroid(b, x, y, lane0, cover, l1, l2);
    for (int32_t i = 0; i < b->nflat; i++)
        put4_bits(regs, b->flat_reg[i], lane0, p->flat ? p->flat[b->flat_k[i]] : 0u);
    if (b->frag_coord_reg >= 0) {
        int32_t r = b->frag_coord_reg;
        for (int32_t l = 0; l < 4; l++)
            v[l] = (float)(x + (l & 1)) + 0.5f;
        put4(regs, r, lane0, v);
        for (int32_t l = 0; l < 4; l++)
            v[l] = (float)(y + (l >> 1)) + 0.5f;
        put4(regs, r + 1, lane0, v);
        put4(regs, r + 2, lane0, zc);
        for (int32_t l = 0; l < 4; l++)
            v[l] = p->is_point ? p->point_w : w[l];
        put4(regs, r + 3, lane0, v);
    }
    if (b->front_facing_reg >= 0)
        put4_bits(regs, b->front_facing_reg, lane0, p->facing);
    if (b->point_coord_reg >= 0) {
        /* ES 3.0 §3.4: s = 1/2 + (xf - xw)/size, t = 1/2 - (yf - yw)/size (origin
         * upper left); 0 for lines and triangles. */
        float t[4];
        for (int32_t l = 0; l < 4; l++) {
            v[l] = t[l] = 0.0f;
            if (p->is_point) {
                v[l] = 0.5f + ((float)(x + (l & 1)) + 0.5f - p->point_x) / p->point_size;
                t[l] = 0.5f - ((float)(y + (l >> 1)) + 0.5f - p->point_y) / p->point_size;
            }
        }
        put4(regs, b->point_coord_reg, lane0, v);
        put4(regs, b->point_coord_reg + 1, lane0, t);
    }
}

/* The statistics of nquads rasterized quads of coverage `cover`, and the masks that
 * SAMPLE_COVERAGE leaves (0: none is left). */
static inline uint32_t quad_masks(pgl_backend *b, const uint32_t cover[4], int32_t nquads,
                                  uint32_t m[4])
{
    int64_t covered = 0;
    for (int32_t l = 0; l < 4; l++) {
        covered += cover[l] != 0;
        m[l] = cover[l] & b->coverage_mask;
    }
    b->d->stats.fragments_rasterized += covered * nquads;
    b->d->stats.stages |= b->quad_stages;
    return m[0] | m[1] | m[2] | m[3];
}

/* What quad_in does, read from the back end once per call: locals the compiler can
 * keep in registers across the stores into the batch. */
typedef struct {
    int32_t samples, need_bary, need_z, early_ds, shade, has_inputs, keep_z;
    int32_t live, nsamples;   /* of the quads' masks, unless early tests change them */
} pgl_quad_plan;

/* Lanes with a covered sample, and samples, of the masks m[4]. */
static inline void count_lanes(const uint32_t m[4], int32_t S, int32_t *live, int32_t *nsamples)
{
    *live = (m[0] != 0) + (m[1] != 0) + (m[2] != 0) + (m[3] != 0);
    *nsamples = S == 1 ? *live : pgl_popcount(m[0]) + pgl_popcount(m[1]) +
                                     pgl_popcount(m[2]) + pgl_popcount(m[3]);
}

static inline pgl_quad_plan quad_plan(const pgl_backend *b, const uint32_t m[4])
{
    pgl_quad_plan pl;
    count_lanes(m, b->samples, &pl.live, &pl.nsamples);
    pl.samples = b->samples;
    pl.need_bary = b->need_bary;
    pl.need_z = b->need_z;
    pl.early_ds = b->early && b->ds;
    pl.shade = b->shade;
    pl.has_inputs = b->has_inputs;
    pl.keep_z = !b->early && b->ds && b->need_z && b->frag_depth_reg < 0;
    return pl;
}

/* One covered quad with sample masks cover: early tests, then into the batch. */
PGL_SPECIALISE void quad_in(pgl_backend *b, const pgl_quad_plan pl, int32_t x, int32_t y,
                            const uint32_t cover[4])
{
    const pgl_prim *p = &b->prim;
    const int32_t S = pl.samples;
    uint32_t m[4] = {cover[0], cover[1], cover[2], cover[3]};
    float l1[4] = {0.0f, 0.0f, 0.0f, 0.0f}, l2[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    float zc[4] = {0.0f, 0.0f, 0.0f, 0.0f}, zs[4 * PGL_MAX_SAMPLES];
    if (pl.need_bary)
        quad_barycentrics(p, x, y, l1, l2);
    if (pl.need_z) {
        for (int32_t l = 0; l < 4; l++) {
            float z = p->z0 + l1[l] * p->dz1 + l2[l] * p->dz2 + p->zoffset;
            zc[l] = pgl_clamp01(z);
            for (int32_t s = 0; s < S; s++)
                zs[l * S + s] = pgl_clamp01(z + p->zsample[s]);
        }
    }
    if (pl.early_ds) {
        b->d->stats.stages |= b->ds_stages;
        b->ds(b, x, y, p->back, zs, m);
        if (!(m[0] | m[1] | m[2] | m[3]))
            return;
    }
    if (!pl.shade)   /* nothing the shader computes would be used */
        return;
    int32_t q = b->nquads, lane0 = 4 * q;
    if (pl.has_inputs)
        write_inputs(b, x, y, lane0, l1, l2, zc, cover);
    b->qx[q] = x;
    b->qy[q] = y;
    b->qback[q] = p->back;
    memcpy(&b->qmask[lane0], m, sizeof m);
    int32_t live = pl.live, nsamples = pl.nsamples;
    if (pl.early_ds)
        count_lanes(m, S, &live, &nsamples);
    b->qlive += live;
    b->qsamples += nsamples;
    if (pl.keep_z)
        memcpy(&b->qz[lane0 * S], zs, sizeof(float) * 4 * (size_t)S);
    if (++b->nquads == PGL_BATCH_QUADS)
        pgl_frag_flush(b);
}

void pgl_frag_quad(pgl_backend *b, int32_t x, int32_t y, const uint32_t cover[4])
{
    uint32_t m[4];
    if (quad_masks(b, cover, 1, m))
        quad_in(b, quad_plan(b, m), x, y, m);
}

/* A span of quads with nothing to compute per quad (no shader input, no depth or
 * stencil stage): what quad_in would store, batch by batch. */
static void append_quads(pgl_backend *b, const pgl_quad_plan pl, int32_t x, int32_t y,
                         int32_t nquads, const uint32_t m[4])
{
    while (nquads > 0) {
        int32_t q0 = b->nquads, k = PGL_BATCH_QUADS - q0;
        k = k < nquads ? k : nquads;
        for (int32_t i = 0; i < k; i++) {
            b->qx[q0 + i] = x + 2 * i;
            b->qy[q0 + i] = y;
            b->qback[q0 + i] = b->prim.back;
            memcpy(&b->qmask[4 * (q0 + i)], m, 4 * sizeof *m);
        }
        b->qlive += k * pl.live;
        b->qsamples += k * pl.nsamples;
        b->nquads += k;
        x += 2 * k;
        nquads -= k;
        if (b->nquads == PGL_BATCH_QUADS)
            pgl_frag_flush(b);
    }
}

void pgl_frag_span(pgl_backend *b, int32_t x, int32_t y, int32_t nquads,
                   const uint32_t cover[4])
{
    uint32_t m[4];
    if (!quad_masks(b, cover, nquads, m))   /* SAMPLE_COVERAGE removed every sample */
        return;
    const pgl_quad_plan pl = quad_plan(b, m);
    if (pl.shade && !pl.has_inputs && !b->ds) {
        append_quads(b, pl, x, y, nquads, m);
        return;
    }
    for (int32_t i = 0; i < nquads; i++)
        quad_in(b, pl, x + 2 * i, y, m);
}

/* Alpha to coverage (ES 3.0 §4.1.3), llvmpipe's pattern (lp_bld_alpha_to_coverage):
 * sample s survives when alpha > s / samples, i.e. the first ceil(alpha * samples)
 * samples, the same for every pixel (no dither); checked against llvmpipe's resolved
 * values for alpha in steps of 1/8. */
static uint32_t alpha_mask(const pgl_backend *b, int32_t lane)
{
    float a;
    memcpy(&a, &b->regs[(size_t)(b->color_reg[0] + 3) * PGL_LANES + (size_t)lane], 4);
    uint32_t m = 0;
    for (int32_t s = 0; s < b->samples; s++)
        m |= (uint32_t)(a > (float)s / (float)b->samples) << s;
    return m;
}

/* After the shader: discard, alpha to coverage, late depth/stencil (b->qmask updated;
 * the color of the whole batch is written afterwards: no stage after these reads
 * what the color stage writes, so the order of the two passes cannot matter). */
static void late_quad(pgl_backend *b, int32_t q)
{
    pgl_draw *d = b->d;
    const int32_t S = b->samples, lane0 = 4 * q;
    uint32_t m[4];
    for (int32_t l = 0; l < 4; l++) {
        m[l] = b->qmask[lane0 + l];
        if (b->discard_reg >= 0 && m[l] &&
            b->regs[(size_t)b->discard_reg * PGL_LANES + (size_t)(lane0 + l)] != 0) {
            m[l] = 0;
            d->stats.fragments_discarded++;
        }
        if (b->alpha_to_coverage && m[l]) {
            m[l] &= alpha_mask(b, lane0 + l);
            d->stats.stages |= PGL_STAGE_ALPHA_TO_COVERAGE;
        }
    }
    if (!b->early && b->ds) {
        float fz[4 * PGL_MAX_SAMPLES];
        const float *z = &b->qz[lane0 * S];
        if (b->frag_depth_reg >= 0) {   /* gl_FragDepth, clamped (ES 3.0 §4.1.5) */
            for (int32_t l = 0; l < 4; l++) {
                float v;
                size_t at = (size_t)b->frag_depth_reg * PGL_LANES + (size_t)(lane0 + l);
                memcpy(&v, &b->regs[at], 4);
                v = pgl_clamp01(v);
                for (int32_t s = 0; s < S; s++)
                    fz[l * S + s] = v;
            }
            z = fz;
        }
        d->stats.stages |= b->ds_stages;
        b->ds(b, b->qx[q], b->qy[q], b->qback[q], z, m);
    }
    for (int32_t l = 0; l < 4; l++)
        b->qmask[lane0 + l] = m[l];
}

void pgl_frag_flush(pgl_backend *b)
{
    pgl_draw *d = b->d;
    int32_t n = b->nquads;
    b->nquads = 0;
    if (n == 0 || b->status != PGL_OK) {
        b->qlive = b->qsamples = 0;
        return;
    }
    d->stats.fragments_shaded += b->qlive;
    d->stats.helper_lanes += 4 * n - b->qlive;
    if (b->nsmooth + b->nflat > 0)
        d->stats.stages |= PGL_STAGE_INTERPOLATE;
    int64_t budget = d->loop_budget;
    int32_t st = pgl_vm_run(&d->fs, b->regs, 4 * n, &budget);
    d->stats.stages |= PGL_STAGE_FRAGMENT_SHADER;
    if (st != PGL_OK) {
        b->status = st;
        return;
    }
    for (int32_t q = 0; b->late && q < n; q++)
        late_quad(b, q);
    if (b->color)
        b->color(b, n);
    b->qlive = b->qsamples = 0;
}
