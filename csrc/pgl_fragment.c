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
 *
 * Packed batches (b->pack, chosen per draw by pgl_setup.c when the shader takes no
 * derivative: no DDX/DDY and no implicit-LOD lookup): then nothing a lane computes
 * depends on the other lanes, so the helper lanes are not shaded at all.  Each quad's
 * inputs are written to the four lanes after the batch's last live lane and its live
 * lanes moved together (in lane order), so the batch holds only live lanes, quad after
 * quad; it is shaded when fewer than four lanes are left (pad_lanes gives those lane
 * 0's inputs; their results are never read).  After the shader the output
 * rows (colors, discard, gl_FragDepth) are scattered back to the quad layout in
 * b->qregs, and the late stages and the color write run over groups of at most
 * PGL_BATCH_QUADS quads, in batch order, exactly as they run over an unpacked batch:
 * the same quads in the same order with the same per-lane values give the same pixels
 * and statistics, helper_lanes aside (0).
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
    int32_t samples, need_bary, need_z, early_ds, shade, has_inputs, keep_z, pack;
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
    pl.pack = b->pack;
    return pl;
}

/* A batch is shaded when its quads fill PGL_BATCH_QUADS, or when packed once the next
 * quad's four input lanes might not fit (so at least 61 of the 64 lanes are used). */
static inline int32_t batch_full(const pgl_backend *b)
{
    return b->pack ? b->qlive > PGL_LANES - 4 : b->nquads == PGL_BATCH_QUADS;
}

/* Moves the live lanes (masks m) of the quad written at lanes at..at+3 to at, at+1, ...
 * in every input row (lane order kept: the row's later lanes only move down). */
static void pack_lanes(pgl_backend *b, int32_t at, const uint32_t m[4])
{
    int32_t from[5], n = 0;
    for (int32_t l = 0; l < 4; l++) {   /* branch-free: the masks are irregular */
        from[n] = l;
        n += m[l] != 0;
    }
    for (int32_t i = 0; i < b->nin; i++) {
        uint32_t *row = &b->regs[(size_t)b->in_rows[i] * PGL_LANES + (size_t)at];
        for (int32_t j = 0; j < n; j++)
            row[j] = row[from[j]];
    }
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
    int32_t live = pl.live, nsamples = pl.nsamples;
    if (pl.early_ds)
        count_lanes(m, S, &live, &nsamples);
    int32_t q = b->nquads, lane0 = 4 * q;
    if (pl.has_inputs) {
        int32_t at = pl.pack ? b->qlive : lane0;
        write_inputs(b, x, y, at, l1, l2, zc, cover);
        if (pl.pack && live < 4)
            pack_lanes(b, at, m);
    }
    b->qx[q] = x;
    b->qy[q] = y;
    b->qback[q] = p->back;
    memcpy(&b->qmask[lane0], m, sizeof m);
    b->qlive += live;
    b->qsamples += nsamples;
    if (pl.keep_z)
        memcpy(&b->qz[lane0 * S], zs, sizeof(float) * 4 * (size_t)S);
    b->nquads++;
    if (batch_full(b))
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
        int32_t q0 = b->nquads;
        int32_t k = pl.pack ? (PGL_LANES - b->qlive) / pl.live : PGL_BATCH_QUADS - q0;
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
        if (batch_full(b))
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

/* The stages after the shader for quads 0..n-1 (n <= PGL_BATCH_QUADS) of the batch,
 * their shader results in b->regs in the quad layout. */
static void finish_quads(pgl_backend *b, int32_t n)
{
    for (int32_t q = 0; b->late && q < n; q++)
        late_quad(b, q);
    if (b->color)
        b->color(b, n);
}

/* Moves quads q0..q0+k-1 of the batch to 0..k-1 (what finish_quads reads). */
static void move_quads(pgl_backend *b, int32_t q0, int32_t k)
{
    const size_t S = (size_t)b->samples;
    memmove(b->qx, b->qx + q0, (size_t)k * sizeof *b->qx);
    memmove(b->qy, b->qy + q0, (size_t)k * sizeof *b->qy);
    memmove(b->qback, b->qback + q0, (size_t)k * sizeof *b->qback);
    memmove(b->qmask, b->qmask + 4 * q0, 4 * (size_t)k * sizeof *b->qmask);
    memmove(b->qz, b->qz + 4 * (size_t)q0 * S, 4 * (size_t)k * S * sizeof *b->qz);
}

/* Output rows of the packed lanes from, from + 1, ... to the quad-layout lanes to[]. */
static void scatter(const pgl_backend *b, const uint32_t *packed, uint32_t *quad,
                    int32_t from, const int32_t *to, int32_t n)
{
    for (int32_t i = 0; i < b->nout; i++) {
        size_t row = (size_t)b->out_rows[i] * PGL_LANES;
        const uint32_t *src = packed + row + (size_t)from;
        uint32_t *dst = quad + row;
        for (int32_t j = 0; j < n; j++)
            dst[to[j]] = src[j];
    }
}

/* A shaded packed batch of n quads: group by group of PGL_BATCH_QUADS quads, the
 * output rows of their live lanes (packed in quad and lane order) back to the quad
 * layout in b->qregs, then finish_quads over the group with b->regs = b->qregs and
 * the group's own lane and sample counts (what the color write reads).  A batch of
 * at most PGL_BATCH_QUADS whole quads is already in the quad layout. */
static void finish_packed(pgl_backend *b, int32_t n)
{
    if (n <= PGL_BATCH_QUADS && b->qlive == 4 * n) {
        finish_quads(b, n);
        return;
    }
    uint32_t *packed = b->regs;
    int32_t next = 0;   /* the next packed lane */
    for (int32_t q0 = 0; q0 < n; q0 += PGL_BATCH_QUADS) {
        int32_t k = n - q0 < PGL_BATCH_QUADS ? n - q0 : PGL_BATCH_QUADS;
        if (q0 > 0)
            move_quads(b, q0, k);
        int32_t to[PGL_LANES + 1], live = 0, nsamples = 0;
        for (int32_t l = 0; l < 4 * k; l++) {   /* branch-free: the masks are irregular */
            to[live] = l;
            live += b->qmask[l] != 0;
        }
        for (int32_t l = 0; b->samples > 1 && l < 4 * k; l++)
            nsamples += pgl_popcount(b->qmask[l]);
        nsamples = b->samples > 1 ? nsamples : live;
        scatter(b, packed, b->qregs, next, to, live);
        next += live;
        b->qlive = live;
        b->qsamples = nsamples;
        b->regs = b->qregs;
        finish_quads(b, k);
        b->regs = packed;
    }
}

/* The lanes a packed batch is shaded with.  The VM's loops are fastest over exactly
 * PGL_LANES lanes (pgl_vm.c: a constant trip count vectorizes), and a packed batch
 * usually holds 61 to 63: the free lanes then get lane 0's inputs, so they compute what
 * lane 0 computes (a loop's any-lane condition, hence the loop budget, is unchanged),
 * and their results are never read.  Like helper lanes they are not fragments.  A
 * batch of at most half the lanes (the end of a draw or of a band) is shaded as it
 * is: there the copies would cost more than the slower loops save. */
static int32_t pad_lanes(pgl_backend *b)
{
    const int32_t live = b->qlive;
    if (live <= PGL_LANES / 2 || live == PGL_LANES)
        return live;
    for (int32_t i = 0; i < b->nin; i++) {
        uint32_t *row = &b->regs[(size_t)b->in_rows[i] * PGL_LANES];
        for (int32_t l = live; l < PGL_LANES; l++)
            row[l] = row[0];
    }
    return PGL_LANES;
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
    int32_t lanes = b->pack ? pad_lanes(b) : 4 * n;
    d->stats.fragments_shaded += b->qlive;
    d->stats.helper_lanes += b->pack ? 0 : lanes - b->qlive;
    if (b->nsmooth + b->nflat > 0)
        d->stats.stages |= PGL_STAGE_INTERPOLATE;
    int64_t budget = d->loop_budget;
    int32_t st = pgl_vm_run(&d->fs, b->regs, lanes, &budget);
    d->stats.stages |= PGL_STAGE_FRAGMENT_SHADER;
    if (st != PGL_OK) {
        b->status = st;
        b->qlive = b->qsamples = 0;
        return;
    }
    if (b->pack)
        finish_packed(b, n);
    else
        finish_quads(b, n);
    b->qlive = b->qsamples = 0;
}
