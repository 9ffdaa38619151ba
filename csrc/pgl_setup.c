/* pgl_setup.c -- the back end's entry points: per-draw stage choice, then per triangle
 * snapping, culling, interpolation planes and polygon offset.
 *
 * Numerical policy (DESIGN.md "exact where the specification is exact"):
 *  - Window x, y are snapped to PGL_SUBPIXEL_BITS = 8 fractional bits, round to nearest,
 *    with llvmpipe's tie rules (snap() below: ties to even for triangles, away from
 *    zero for lines and points), so rounding ties match it too.
 *  - Snapped coordinates are clamped to the guard range |X| <= 2^24 (2^16 pixels).
 *    Clipping keeps visible vertices inside the viewport (at most 16384 wide, so every
 *    triangle that can touch a surface of at most 2^16 pixels lies well inside); the
 *    clamp only guarantees the bound below for hostile input.
 *  - Edge functions E = dX*(Py - Ya) - dY*(Px - Xa) are int64: |dX|, |dY| <= 2^25 and
 *    every evaluated point is inside the clip rect (<= 2^16 pixels = 2^24 fixed), so
 *    |Py - Ya| <= 2^25 and |E| <= 2 * 2^25 * 2^25 = 2^51, far from 2^63; incremental
 *    steps only ever produce values of points inside that rect.
 *  - Pixel centres (and the single sample of a single-sampled pixel) are at +0.5.
 *  - Culling and zero-area rejection use the exact fixed-point doubled area (int64, same
 *    bound).  Front = counter-clockwise in GL window coordinates (y up) with
 *    frontFace(CCW), ES 3.0 §3.6.1.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "pgl_backend.h"

/* Standard sample positions, offsets from the pixel centre in 1/16 pixel: the D3D10.1
 * standard multisample patterns, which Mesa (llvmpipe lp_sample_pos_4x, radeonsi
 * si_state_msaa.c) and GPUs use; y is taken as given (Mesa reports the same numbers for
 * GL_SAMPLE_POSITION).  4x = (0.375,0.125) (0.875,0.375) (0.125,0.625) (0.625,0.875). */
static const int8_t sample_pattern_1[1][2] = {{0, 0}};
static const int8_t sample_pattern_2[2][2] = {{4, 4}, {-4, -4}};
static const int8_t sample_pattern_4[4][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
static const int8_t sample_pattern_8[8][2] = {
    {1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
static const int8_t sample_pattern_16[16][2] = {
    {1, 1}, {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5}, {5, 3}, {3, -5},
    {-2, 6}, {0, -7}, {-4, -6}, {-6, 4}, {-8, 0}, {7, -4}, {6, 7}, {-7, -8}};

static void set_sample_positions(pgl_backend *b)
{
    const int8_t (*pat)[2] = sample_pattern_1;
    switch (b->samples) {
    case 2: pat = sample_pattern_2; break;
    case 4: pat = sample_pattern_4; break;
    case 8: pat = sample_pattern_8; break;
    case 16: pat = sample_pattern_16; break;
    default: b->samples = 1; break;
    }
    for (int32_t s = 0; s < b->samples; s++) {
        b->sample_pos[s][0] = PGL_HALF + pat[s][0] * (PGL_ONE / 16);
        b->sample_pos[s][1] = PGL_HALF + pat[s][1] * (PGL_ONE / 16);
    }
    b->all_samples = (uint32_t)((1u << b->samples) - 1u);
}

/* The framebuffer's size and sample count: all surfaces share them. */
static const pgl_surface *any_surface(const pgl_draw *d)
{
    for (int32_t i = 0; i < PGL_MAX_DRAW_BUFFERS; i++)
        if (d->color[i].format != PGL_FMT_NONE && d->color[i].data)
            return &d->color[i];
    if (d->depth.format != PGL_FMT_NONE && d->depth.data)
        return &d->depth;
    if (d->stencil.format != PGL_FMT_NONE && d->stencil.data)
        return &d->stencil;
    return NULL;
}

static int32_t clamp_i32(int64_t v, int32_t lo, int32_t hi)
{
    return v < lo ? lo : v > hi ? hi : (int32_t)v;
}

/* Pixel ownership (surface bounds), the viewport and the scissor box intersected: no
 * coverage walker visits a pixel outside it, so every framebuffer access is in bounds
 * by construction and the scissor test costs nothing per fragment.  So scissored
 * pixels are never rasterized: fragments_scissored stays 0 and fragments_rasterized
 * counts only pixels inside the box (the SCISSOR stage bit says the box applied).
 * Like llvmpipe (lp_setup.c draw_regions), fragments outside the viewport are
 * dropped too: clipping already removed them for triangles; wide points and lines are
 * trimmed at the viewport edge. */
static void set_clip_rect(pgl_backend *b, const pgl_draw *d)
{
    int64_t x0 = 0, y0 = 0, x1 = b->width, y1 = b->height;
    int64_t vx0 = d->viewport[0], vy0 = d->viewport[1];
    int64_t vx1 = vx0 + (d->viewport[2] > 0 ? d->viewport[2] : 0);
    int64_t vy1 = vy0 + (d->viewport[3] > 0 ? d->viewport[3] : 0);
    x0 = vx0 > x0 ? vx0 : x0; y0 = vy0 > y0 ? vy0 : y0;
    x1 = vx1 < x1 ? vx1 : x1; y1 = vy1 < y1 ? vy1 : y1;
    if (d->scissor_enable) {
        int64_t sx0 = d->scissor[0], sy0 = d->scissor[1];
        int64_t sx1 = sx0 + (d->scissor[2] > 0 ? d->scissor[2] : 0);
        int64_t sy1 = sy0 + (d->scissor[3] > 0 ? d->scissor[3] : 0);
        x0 = sx0 > x0 ? sx0 : x0; y0 = sy0 > y0 ? sy0 : y0;
        x1 = sx1 < x1 ? sx1 : x1; y1 = sy1 < y1 ? sy1 : y1;
    }
    b->clip[0] = clamp_i32(x0, 0, PGL_GUARD_PIXELS);
    b->clip[1] = clamp_i32(y0, 0, PGL_GUARD_PIXELS);
    b->clip[2] = clamp_i32(x1, b->clip[0], PGL_GUARD_PIXELS);
    b->clip[3] = clamp_i32(y1, b->clip[1], PGL_GUARD_PIXELS);
}

/* A register span [r, r+n) of the fragment shader, or -1 when absent or out of range. */
static int32_t fs_reg(const pgl_draw *d, int32_t r, int32_t n)
{
    return (r >= 0 && (int64_t)r + n <= d->fs.nregs) ? r : -1;
}

/* Which varying words are interpolated: only those the FS reads, each smooth or flat;
 * multisampled, the centroid words go last among the smooth ones (b->ncentroid). */
static void choose_inputs(pgl_backend *b, const pgl_draw *d)
{
    int32_t n = d->nvarying < 0 ? 0 : d->nvarying;
    if (n > PGL_MAX_VARYING_WORDS)
        n = PGL_MAX_VARYING_WORDS;
    for (int32_t pass = 0; pass < 2; pass++)
        for (int32_t k = 0; k < n && d->fs_varying_regs; k++) {
            int32_t r = fs_reg(d, d->fs_varying_regs[k], 1);
            int32_t interp = d->varying_interp ? d->varying_interp[k] : PGL_INTERP_SMOOTH;
            int32_t centroid = interp == PGL_INTERP_CENTROID && b->samples > 1;
            if (r < 0 || centroid != (pass == 1))   /* centroid words on the second pass */
                continue;
            if (interp == PGL_INTERP_FLAT) {
                b->flat_k[b->nflat] = k;
                b->flat_reg[b->nflat++] = r;
            } else {
                b->smooth_k[b->nsmooth] = k;
                b->smooth_reg[b->nsmooth++] = r;
                b->ncentroid += centroid;
            }
        }
    b->frag_coord_reg = fs_reg(d, d->frag_coord_reg, 4);
    b->front_facing_reg = fs_reg(d, d->front_facing_reg, 1);
    b->point_coord_reg = fs_reg(d, d->point_coord_reg, 2);
    b->frag_depth_reg = fs_reg(d, d->frag_depth_reg, 1);
    b->discard_reg = fs_reg(d, d->discard_reg, 1);
    for (int32_t i = 0; i < PGL_MAX_DRAW_BUFFERS; i++)
        b->color_reg[i] = fs_reg(d, d->color_regs[i], 4);
}

/* SAMPLE_COVERAGE (ES 3.0 §4.1.3): the first round(value * samples) samples, inverted
 * on request.  Like the multisample alpha-to-coverage, only with sample buffers. */
static void choose_coverage(pgl_backend *b, const pgl_draw *d)
{
    b->coverage_mask = b->all_samples;
    b->quad_stages = b->samples > 1 ? PGL_STAGE_MULTISAMPLE : 0;
    if (b->samples > 1 && d->sample_coverage_enable) {
        float v = d->sample_coverage_value;
        v = pgl_clamp01(v);
        int32_t n = (int32_t)rintf(v * (float)b->samples);
        uint32_t m = (uint32_t)((1u << n) - 1u);
        b->coverage_mask = (d->sample_coverage_invert ? ~m : m) & b->all_samples;
        b->quad_stages |= PGL_STAGE_SAMPLE_COVERAGE;
    }
    b->alpha_to_coverage = b->samples > 1 && d->alpha_to_coverage &&
                           b->color_reg[0] >= 0;
}

/* 1 when the fragment shader takes a derivative: DDX, DDY, or a TEX whose LOD comes
 * from the quad's derivatives (implicit, or implicit plus a bias; pgl_api.h).  Only
 * then does a lane's result depend on the other lanes of its 2x2 quad. */
static int32_t takes_derivatives(const pgl_program *fs)
{
    for (int32_t i = 0; fs->code && i < fs->ncode; i++) {
        const uint32_t *w = fs->code + (size_t)i * PGL_INSTR_WORDS;
        uint32_t lod = w[3] & PGL_TEX_LOD_MASK;   /* b: the target and flags */
        if (w[0] == PGL_OP_DDX || w[0] == PGL_OP_DDY ||
            (w[0] == PGL_OP_TEX && (lod == PGL_TEX_LOD_IMPLICIT || lod == PGL_TEX_LOD_BIAS)))
            return 1;
    }
    return 0;
}

/* Adds rows [r, r + n) to the list (each row once; r < 0: none). */
static void add_rows(int32_t *list, int32_t *count, int32_t max, int32_t r, int32_t n)
{
    for (int32_t k = 0; r >= 0 && k < n; k++) {
        int32_t i = 0;
        while (i < *count && list[i] != r + k)
            i++;
        if (i == *count && *count < max)
            list[(*count)++] = r + k;
    }
}

/* Packed batches when no lane needs its quad's neighbours (pgl_fragment.c): the rows
 * the quads' inputs are written to, and the rows the stages after the shader read. */
static void choose_packing(pgl_backend *b, const pgl_draw *d)
{
    b->pack = !takes_derivatives(&d->fs);
    for (int32_t i = 0; i < b->nsmooth; i++)
        add_rows(b->in_rows, &b->nin, PGL_MAX_INPUT_ROWS, b->smooth_reg[i], 1);
    for (int32_t i = 0; i < b->nflat; i++)
        add_rows(b->in_rows, &b->nin, PGL_MAX_INPUT_ROWS, b->flat_reg[i], 1);
    add_rows(b->in_rows, &b->nin, PGL_MAX_INPUT_ROWS, b->frag_coord_reg, 4);
    add_rows(b->in_rows, &b->nin, PGL_MAX_INPUT_ROWS, b->front_facing_reg, 1);
    add_rows(b->in_rows, &b->nin, PGL_MAX_INPUT_ROWS, b->point_coord_reg, 2);
    for (int32_t i = 0; i < PGL_MAX_DRAW_BUFFERS; i++)
        add_rows(b->out_rows, &b->nout, PGL_MAX_OUTPUT_ROWS, b->color_reg[i], 4);
    add_rows(b->out_rows, &b->nout, PGL_MAX_OUTPUT_ROWS, b->discard_reg, 1);
    add_rows(b->out_rows, &b->nout, PGL_MAX_OUTPUT_ROWS, b->frag_depth_reg, 1);
}

int32_t pgl_backend_regs(pgl_backend *b)
{
    int32_t nregs = b->d->fs.nregs > 0 ? b->d->fs.nregs : 1;
    b->regs = calloc((size_t)nregs * PGL_LANES, sizeof(uint32_t));
    b->qregs = b->pack ? calloc((size_t)nregs * PGL_LANES, sizeof(uint32_t)) : NULL;
    if (b->regs && (b->qregs || !b->pack))
        return 1;
    free(b->regs);
    free(b->qregs);
    b->regs = b->qregs = NULL;
    return 0;
}

pgl_backend *pgl_backend_begin(pgl_draw *d)
{
    pgl_backend *b = calloc(1, sizeof *b);
    if (!b)
        return NULL;
    b->d = d;
    b->raster_stages = PGL_STAGE_RASTER;
    const pgl_surface *s = any_surface(d);
    b->samples = s ? s->samples : 1;
    b->width = s ? s->width : 0;
    b->height = s ? s->height : 0;
    set_sample_positions(b);
    set_clip_rect(b, d);
    choose_inputs(b, d);
    choose_packing(b, d);
    choose_coverage(b, d);
    /* Early depth/stencil gives the same result as late whenever nothing the shader
     * computes can change which samples reach the tests or their depth. */
    b->early = b->discard_reg < 0 && b->frag_depth_reg < 0 && !b->alpha_to_coverage;
    pgl_ds_choose(b);
    pgl_color_choose(b);
    b->has_inputs = b->nsmooth + b->nflat > 0 || b->frag_coord_reg >= 0 ||
                    b->front_facing_reg >= 0 || b->point_coord_reg >= 0;
    b->need_bary = b->nsmooth > 0 || b->frag_coord_reg >= 0 || b->need_z;
    /* The shader runs only if its results are used: a color is written, or it decides
     * (discard, gl_FragDepth, alpha to coverage) what the late tests see.  A depth-only
     * pass with early depth shades nothing. */
    b->shade = b->color != NULL || (!b->early && b->ds != NULL);
    b->late = b->discard_reg >= 0 || b->alpha_to_coverage || (!b->early && b->ds != NULL);
    if (d->scissor_enable)
        b->raster_stages |= PGL_STAGE_SCISSOR;
    if (!pgl_backend_regs(b)) {
        free(b);
        return NULL;
    }
    if (pgl_bands_begin(b) != PGL_OK) {
        free(b->regs);
        free(b->qregs);
        free(b);
        return NULL;
    }
    return b;
}

int32_t pgl_backend_end(pgl_backend *b)
{
    if (!b)
        return PGL_ERR_OUT_OF_MEMORY;
    pgl_frag_flush(b);
    int32_t status = pgl_bands_end(b);
    free(b->regs);
    free(b->qregs);
    free(b);
    return status;
}

/* Pixels to fixed point, clamped to the guard range (NaN -> the low end), rounded to
 * nearest: ties away from zero like llvmpipe's subpixel_snap (util_iround(256 * v) in
 * float32 on x86-64), which its line and point setup use, or ties to even like the
 * SSE2 conversion (cvtps2dq) its triangle setup uses (calc_fixed_position). */
static int64_t snap(float v, int32_t ties_even)
{
    const float g = (float)PGL_GUARD_PIXELS * (float)PGL_ONE;
    float f = v * (float)PGL_ONE;
    if (!(f > -g))
        f = -g;
    if (f > g)
        f = g;
    if (ties_even)
        return (int64_t)rintf(f);
    return f >= 0.0f ? (int64_t)(f + 0.5f) : (int64_t)(f - 0.5f);
}

int64_t pgl_snap(float v)
{
    return snap(v, 0);
}

/* A vertex coordinate in fixed point.  Single-sampled, llvmpipe snaps it relative to
 * the pixel centre (v - pixel_offset, pixel_offset = 1/2), which matters for the
 * rounding ties; multisampled, it snaps v itself. */
int64_t pgl_snap_pos(const pgl_backend *b, float v)
{
    return b->samples > 1 ? snap(v, 0) : snap(v - 0.5f, 0) + PGL_HALF;
}

static int64_t snap_triangle(const pgl_backend *b, float v)
{
    return b->samples > 1 ? snap(v, 1) : snap(v - 0.5f, 1) + PGL_HALF;
}

/* Fills b->prim for a primitive with barycentric gradients l1x..l2y (per pixel) and
 * origin v[0] at (ox, oy).  Lines pass l2 = 0, points all zero. */
void pgl_setup_prim(pgl_backend *b, const pgl_vertex_out *const v[3], double ox, double oy,
                    double l1x, double l1y, double l2x, double l2y, const uint32_t *flat)
{
    pgl_prim *p = &b->prim;
    p->ox = ox; p->oy = oy;
    p->l1x = l1x; p->l1y = l1y; p->l2x = l2x; p->l2y = l2y;
    p->w0 = v[0]->inv_w;
    p->dw1 = v[1]->inv_w - v[0]->inv_w;
    p->dw2 = v[2]->inv_w - v[0]->inv_w;
    p->z0 = v[0]->z;
    p->dz1 = v[1]->z - v[0]->z;
    p->dz2 = v[2]->z - v[0]->z;
    p->zoffset = 0.0f;
    p->flat = flat;
    p->is_point = 0;
    for (int32_t i = 0; i < b->nsmooth; i++) {
        int32_t k = b->smooth_k[i];
        float a0, a1, a2;
        memcpy(&a0, &v[0]->vary[k], 4);
        memcpy(&a1, &v[1]->vary[k], 4);
        memcpy(&a2, &v[2]->vary[k], 4);
        a0 *= v[0]->inv_w; a1 *= v[1]->inv_w; a2 *= v[2]->inv_w;
        p->a0[i] = a0;
        p->d1[i] = a1 - a0;
        p->d2[i] = a2 - a0;
    }
    /* z at each sample relative to the pixel centre (the plane's gradient). */
    double dzdx = l1x * p->dz1 + l2x * p->dz2, dzdy = l1y * p->dz1 + l2y * p->dz2;
    for (int32_t s = 0; s < b->samples; s++)
        p->zsample[s] = (float)(dzdx * (b->sample_pos[s][0] - PGL_HALF) / PGL_ONE +
                                dzdy * (b->sample_pos[s][1] - PGL_HALF) / PGL_ONE);
}

/* The minimum resolvable difference r of the depth format (ES 3.0 §3.6.2), as llvmpipe
 * takes it (lp_state_setup.c): for fixed-point formats 2 / (2^n - 1), twice one step
 * (util_get_depth_format_mrd times its offset_units * mrd * 2: one step could vanish in
 * the n-bit rounding, and §3.6.2 requires r to be resolvable); for D32F
 * 2^(e - 23) with e the exponent of the largest |z| of the triangle's vertices (the
 * spec's rule, llvmpipe's lp_do_offset_tri: exponent field minus 23, clamped at 0, so
 * r = 0 when that |z| is below 2^-103). */
static double offset_r(const pgl_backend *b, const pgl_vertex_out *const v[3])
{
    if (b->depth_format == PGL_FMT_D16)
        return 2.0 / 65535.0;
    if (b->depth_format != PGL_FMT_D32F)
        return 2.0 / 16777215.0;
    float m = 0.0f;
    for (int32_t i = 0; i < 3; i++) {
        float a = fabsf(v[i]->z);
        m = a > m ? a : m;   /* NaN never wins */
    }
    uint32_t bits;
    memcpy(&bits, &m, 4);
    int32_t e = (int32_t)(bits & 0x7F800000u) - (23 << 23);
    uint32_t rbits = e > 0 ? (uint32_t)e : 0u;
    float r;
    memcpy(&r, &rbits, 4);
    return (double)r;
}

/* Polygon offset, ES 3.0 §3.6.2: o = factor * DZ + r * units, DZ = max(|dz/dx|,
 * |dz/dy|) from the plane, r per depth format (offset_r).  Triangles only (ES has no
 * polygon modes). */
static void polygon_offset(pgl_backend *b, const pgl_vertex_out *const v[3])
{
    pgl_draw *d = b->d;
    if (!d->polygon_offset_enable)
        return;
    pgl_prim *p = &b->prim;
    double dzdx = fabs(p->l1x * p->dz1 + p->l2x * p->dz2);
    double dzdy = fabs(p->l1y * p->dz1 + p->l2y * p->dz2);
    double dz = dzdx > dzdy ? dzdx : dzdy;
    p->zoffset = (float)((double)d->polygon_offset_factor * dz +
                         (double)d->polygon_offset_units * offset_r(b, v));
    if (p->zoffset != p->zoffset)
        p->zoffset = 0.0f;
    d->stats.stages |= PGL_STAGE_POLYGON_OFFSET;
}

static int32_t culled(const pgl_draw *d, int32_t front)
{
    if (!d->cull_enable)
        return 0;
    return d->cull_face == PGL_GL_FRONT_AND_BACK ||
           (d->cull_face == PGL_GL_FRONT && front) || (d->cull_face == PGL_GL_BACK && !front);
}

void pgl_backend_triangle(pgl_backend *b, const pgl_vertex_out *v0, const pgl_vertex_out *v1,
                          const pgl_vertex_out *v2, const uint32_t *flat)
{
    pgl_draw *d = b->d;
    if (b->status != PGL_OK)
        return;
    const pgl_vertex_out *v[3] = {v0, v1, v2};
    int64_t X[3], Y[3];
    for (int32_t i = 0; i < 3; i++) {
        X[i] = snap_triangle(b, v[i]->x);
        Y[i] = snap_triangle(b, v[i]->y);
    }
    int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
    if (d->cull_enable)
        d->stats.stages |= PGL_STAGE_CULL;
    int32_t front = (area > 0) == (d->front_face != PGL_GL_CW);
    if (area == 0 || culled(d, front)) {
        d->stats.primitives_culled++;
        return;
    }
    if (area < 0) {   /* walk counter-clockwise: swap v1 and v2 */
        const pgl_vertex_out *t = v[1]; v[1] = v[2]; v[2] = t;
        int64_t tx = X[1]; X[1] = X[2]; X[2] = tx;
        int64_t ty = Y[1]; Y[1] = Y[2]; Y[2] = ty;
        area = -area;
    }
    /* l1 = cross(p - v0, e2) / area, l2 = cross(e1, p - v0) / area, per pixel. */
    double a = (double)area / PGL_ONE;   /* area in fixed units per pixel step */
    pgl_setup_prim(b, v, (double)X[0] / PGL_ONE, (double)Y[0] / PGL_ONE,
                   (double)(Y[2] - Y[0]) / a, -(double)(X[2] - X[0]) / a,
                   -(double)(Y[1] - Y[0]) / a, (double)(X[1] - X[0]) / a, flat);
    b->prim.facing = front ? 0xFFFFFFFFu : 0u;
    b->prim.back = !front;
    polygon_offset(b, v);
    d->stats.primitives_rasterized++;
    d->stats.stages |= b->raster_stages;
    pgl_raster_polygon(b, X, Y, 3);
}
