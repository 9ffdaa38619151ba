/* pgl_backend.h -- what the back end's files share (setup, coverage, fragments,
 * per-fragment operations).  Not part of any other stage's interface.
 *
 * Flow of one primitive: pgl_setup.c snaps it and fills b->prim (interpolation planes,
 * facing, depth planes); a coverage walker (pgl_rasterize.c, pgl_line.c, pgl_point.c)
 * calls pgl_frag_quad() for every 2x2 quad with some covered sample; pgl_fragment.c
 * interpolates the quad into the fragment shader's registers, runs early depth/stencil
 * when allowed, batches quads, runs the shader and the late per-fragment operations
 * (pgl_depth_stencil.c, pgl_blend.c) in primitive order.
 */
#ifndef PGL_BACKEND_H
#define PGL_BACKEND_H

#include <math.h>
#include <string.h>
#include "pgl_internal.h"

enum {
    PGL_SUBPIXEL_BITS = 8,              /* window x, y snapped to 1/256 pixel */
    PGL_ONE = 1 << PGL_SUBPIXEL_BITS,
    PGL_HALF = PGL_ONE / 2,
    PGL_MAX_SAMPLES = 16,
    PGL_BATCH_QUADS = PGL_LANES / 4,
    /* Packed batches (pgl_fragment.c) hold up to a quad per lane. */
    PGL_PACK_QUADS = PGL_LANES,
    PGL_MAX_INPUT_ROWS = PGL_MAX_VARYING_WORDS + 7,      /* varyings, FragCoord, facing,
                                                            PointCoord */
    PGL_MAX_OUTPUT_ROWS = 4 * PGL_MAX_DRAW_BUFFERS + 2,  /* colors, discard, FragDepth */
    /* Guard range: snapped coordinates are clamped to [-2^16, 2^16] pixels, i.e.
     * |X| <= 2^24 in fixed point, and surfaces are at most 2^16 pixels wide (clip rect
     * clamped).  See pgl_setup.c for the overflow bound this gives. */
    PGL_GUARD_PIXELS = 1 << 16
};

/* Interpolation of the current primitive.  Barycentrics l1, l2 (weights of vertices 1
 * and 2; l0 = 1 - l1 - l2) are affine in window space: l = l(origin) + lx*dx + ly*dy.
 * Smooth varying k is (a0 + l1*d1 + l2*d2) / (w0 + l1*dw1 + l2*dw2) with a_i
 * premultiplied by inv_w_i (perspective-correct, ES 3.0 §3.6.1 eq. 3.10); depth is
 * z0 + l1*dz1 + l2*dz2 (linear in window space, eq. 3.11) plus the polygon offset. */
typedef struct {
    double ox, oy;                      /* origin of the planes: vertex 0, pixels */
    double l1x, l1y, l2x, l2y;          /* barycentric gradients per pixel */
    float w0, dw1, dw2;                 /* 1/w_clip */
    float z0, dz1, dz2, zoffset;
    float zsample[PGL_MAX_SAMPLES];     /* z at sample s minus z at the pixel centre */
    uint32_t facing;                    /* 0xFFFFFFFF front, 0 back */
    int32_t back;                       /* stencil face: 0 front, 1 back */
    int32_t is_point;
    float point_x, point_y, point_size; /* gl_PointCoord inputs (points only) */
    float point_w;                      /* gl_FragCoord.w of a point (planes use w = 1) */
    const uint32_t *flat;               /* flat varying words of the primitive */
    float a0[PGL_MAX_VARYING_WORDS], d1[PGL_MAX_VARYING_WORDS], d2[PGL_MAX_VARYING_WORDS];
} pgl_prim;

/* Per-fragment operations chosen once per draw.  mask[4] are per-lane sample masks of
 * one quad at (x, y); the functions clear the bits of samples that fail.  The color
 * stage writes a whole shaded batch: quads 0..nquads-1 of b->qx/qy/qmask, colors from
 * the shader's registers, each target (pgl_target) with its own variant. */
typedef void (*pgl_ds_fn)(pgl_backend *b, int32_t x, int32_t y, int32_t back,
                          const float *z, uint32_t mask[4]);
typedef void (*pgl_color_fn)(pgl_backend *b, int32_t nquads);

typedef struct pgl_bands pgl_bands;

/* What a color surface's channels hold (pgl_color_formats.c): the storage's class and
 * the per-channel parameters of its encoding. */
typedef enum {
    PGL_CL_UNORM8 = 0,    /* RGBA8, 8 bits per channel */
    PGL_CL_UNORM8_LOW,    /* RGBA8 with a channel of fewer bits (RGBA4, RGB5_A1, RGB565) */
    PGL_CL_F32,           /* RGBA32F: float32 */
    PGL_CL_F16,           /* RGBA32F: half floats */
    PGL_CL_UF,            /* RGBA32F: unsigned 11/10-bit floats (R11F_G11F_B10F) */
    PGL_CL_UNORM,         /* RGBA32F: unorm of bits[c] (RGB10_A2) */
    PGL_CL_SRGB,          /* RGBA32F: sRGB RGB as linear floats, unorm8 alpha */
    PGL_CL_INT,           /* RGBA32I, clamped to bits[c] */
    PGL_CL_UINT,          /* RGBA32UI, clamped to bits[c] */
    PGL_CL_NONE
} pgl_color_class;

typedef struct {
    int32_t cls;                        /* pgl_color_class */
    int32_t bits[4];                    /* UNORM8_LOW, UNORM, INT, UINT: bits; UF: mantissa
                                           bits (6 or 5); else 8 or 32 */
    uint32_t present;                   /* bit c: the format has channel c */
    uint8_t requant[4][256];            /* UNORM8(_LOW): unorm8 -> stored unorm8 */
    uint8_t blend_dst[4][256];          /* UNORM8_LOW: stored unorm8 -> the destination
                                           value blending reads (bit replication) */
} pgl_color_layout;

/* One draw buffer the color stage writes, with its own variant. */
typedef struct pgl_target pgl_target;
typedef void (*pgl_target_fn)(pgl_backend *b, const pgl_target *t, int32_t nquads);
struct pgl_target {
    pgl_target_fn write;
    uint8_t *data;
    int32_t reg;                        /* first of the 4 FS color registers */
    int32_t slot;                       /* its row of qrgba (8-bit targets) */
    uint32_t wmask[4];                  /* per channel: 0xFFFFFFFF written, 0 kept (the
                                           color mask and the absent channels folded) */
    float k[4];                         /* float targets: the constant color (clamped to
                                           [0, 1] for fixed-point ones) */
    pgl_color_layout layout;
};

struct pgl_backend {
    pgl_draw *d;
    int32_t status;
    int32_t samples;                    /* of the framebuffer: 1, 2, 4, 8, 16 */
    uint32_t all_samples;               /* (1 << samples) - 1 */
    int32_t width, height;
    int32_t clip[4];                    /* x0, y0, x1, y1 (half-open): scissor, viewport,
                                           surface intersected */
    int32_t sample_pos[PGL_MAX_SAMPLES][2]; /* 1/256 pixel from the pixel's corner */

    /* chosen stages */
    uint32_t raster_stages;             /* RASTER, plus SCISSOR when the box clips */
    int32_t early;                      /* depth/stencil before the shader */
    int32_t shade;                      /* the fragment shader's results are used */
    pgl_ds_fn ds;                       /* NULL: no stencil and no depth stage */
    uint32_t ds_stages;                 /* pgl_stage bits a call of ds runs */
    pgl_color_fn color;                 /* NULL: nothing to write */
    int32_t need_z;                     /* depth values needed (depth test or FragCoord) */
    int32_t need_bary;                  /* barycentrics needed (varyings, FragCoord, z) */
    int32_t has_inputs;                 /* the shader reads some input register */
    int32_t late;                       /* a per-quad stage runs after the shader
                                           (discard, alpha to coverage, late depth) */
    uint32_t coverage_mask;             /* SAMPLE_COVERAGE mask (all samples if off) */
    uint32_t quad_stages;               /* MULTISAMPLE, SAMPLE_COVERAGE: run per quad */
    int32_t alpha_to_coverage;

    /* depth / stencil */
    int32_t depth_format;               /* the depth surface's (D24 when there is none) */
    uint32_t depth_func_bits;           /* bit0 pass if <, bit1 if ==, bit2 if > */
    uint32_t stencil_func_bits[2];
    uint32_t stencil_ref[2], stencil_vmask[2];
    uint8_t stencil_op[2][3][256];      /* [face][sfail,dpfail,dppass][old] -> new,
                                           write mask already applied */

    /* color write (pgl_blend.c): one target per written draw buffer */
    int32_t ntargets;
    pgl_target targets[PGL_MAX_DRAW_BUFFERS];
    int32_t any_blend;                  /* some target blends */
    uint32_t color_stages;              /* pgl_stage bits a call of color runs */
    uint8_t blend_k[4];                 /* the constant color as unorm8 */

    /* fragment shader inputs */
    int32_t nsmooth, nflat;
    int32_t ncentroid;                  /* the last ncentroid smooth words are centroid
                                           (multisampled only; else they count as smooth) */
    int32_t smooth_k[PGL_MAX_VARYING_WORDS], smooth_reg[PGL_MAX_VARYING_WORDS];
    int32_t flat_k[PGL_MAX_VARYING_WORDS], flat_reg[PGL_MAX_VARYING_WORDS];
    int32_t frag_coord_reg, front_facing_reg, point_coord_reg, frag_depth_reg, discard_reg;
    int32_t color_reg[PGL_MAX_DRAW_BUFFERS];
    uint32_t *regs;                     /* nregs x PGL_LANES words */

    /* Packed batches (pgl_fragment.c), chosen when the shader takes no derivative:
     * only the live lanes of the quads are shaded, side by side; the late stages and
     * the color write then read the quad layout from qregs (nregs x PGL_LANES words),
     * where the output rows are scattered back. */
    int32_t pack;
    uint32_t *qregs;                    /* NULL unless pack */
    int32_t nin, in_rows[PGL_MAX_INPUT_ROWS];      /* the input rows, each once */
    int32_t nout, out_rows[PGL_MAX_OUTPUT_ROWS];   /* the rows the later stages read */

    /* the batch of quads waiting for the shader: at most PGL_BATCH_QUADS quads, or
     * when packed as many as fill its lanes (up to PGL_PACK_QUADS); the color write and
     * late stages see at most PGL_BATCH_QUADS at a time, moved to the front */
    int32_t nquads;
    int32_t qlive, qsamples;            /* its lanes with a covered sample, its samples */
    int32_t qx[PGL_PACK_QUADS], qy[PGL_PACK_QUADS], qback[PGL_PACK_QUADS];
    uint32_t qmask[4 * PGL_PACK_QUADS];

    /* Threads (pgl_bands.c).  The back end that receives primitives either rasterizes
     * them itself (bands == NULL) or records them for its workers: copies of it, each
     * walking one band of PGL_BAND_ROWS rows at a time (its clip rect's rows). */
    pgl_bands *bands;

    pgl_prim prim;

    /* Of the batch too, but large (18 KB): after prim, which the interpolation reads
     * per quad.  With these before it the fragment stage measured 3-9% slower. */
    uint8_t qrgba[PGL_MAX_DRAW_BUFFERS][PGL_LANES][4];  /* 8-bit targets: shader colors
                                                           as unorm8 RGBA bytes, per lane */
    float qz[4 * PGL_PACK_QUADS * PGL_MAX_SAMPLES];  /* late depth: per lane, per sample */
};

enum {
    /* Rows per band: even, so a 2x2 quad never straddles two bands. */
    PGL_BAND_SHIFT = 4,
    PGL_BAND_ROWS = 1 << PGL_BAND_SHIFT
};

/* pgl_setup.c */
int64_t pgl_snap(float v);   /* pixels -> fixed point, guard-clamped */
int64_t pgl_snap_pos(const pgl_backend *b, float v);   /* a vertex's window coordinate */
void pgl_setup_prim(pgl_backend *b, const pgl_vertex_out *const v[3], double ox, double oy,
                    double l1x, double l1y, double l2x, double l2y, const uint32_t *flat);

/* pgl_rasterize.c: covers the convex polygon of n = 3 or 4 fixed-point vertices in
 * counter-clockwise order (strictly convex, nonzero area) with the current b->prim:
 * rasterized now, or recorded for the workers when b->bands is set. */
void pgl_raster_polygon(pgl_backend *b, const int64_t *X, const int64_t *Y, int32_t n);
/* The pixel rows [y0, y1) of the polygon, clipped; 0 when it covers no pixel. */
int32_t pgl_raster_rows(const pgl_backend *b, const int64_t *X, const int64_t *Y, int32_t n,
                        int32_t *y0, int32_t *y1);
/* Rasterizes the polygon now, over the rows b owns. */
void pgl_raster_walk(pgl_backend *b, const int64_t *X, const int64_t *Y, int32_t n);

/* pgl_setup.c: the shader registers of a back end (b->regs, and b->qregs when packed);
 * 0 when out of memory (then nothing is allocated). */
int32_t pgl_backend_regs(pgl_backend *b);

/* pgl_fragment.c: quads with some covered sample, in rasterization order; a span is
 * nquads quads at x, x + 2, ... with the same masks. */
void pgl_frag_quad(pgl_backend *b, int32_t x, int32_t y, const uint32_t mask[4]);
void pgl_frag_span(pgl_backend *b, int32_t x, int32_t y, int32_t nquads,
                   const uint32_t mask[4]);
void pgl_frag_flush(pgl_backend *b);

/* pgl_bands.c: threads (see there). */
int32_t pgl_bands_begin(pgl_backend *b);   /* after the stages are chosen */
void pgl_bands_record(pgl_backend *b, const int64_t *X, const int64_t *Y, int32_t n,
                      int32_t y0, int32_t y1);
int32_t pgl_bands_end(pgl_backend *b);     /* runs what is recorded, merges, frees */

/* pgl_depth_stencil.c */
void pgl_ds_choose(pgl_backend *b);

/* pgl_blend.c */
void pgl_color_choose(pgl_backend *b);

/* pgl_color_formats.c (see there for the rules and where they come from) */
extern const float pgl_srgb_decode[256];
int32_t pgl_color_layout_of(const pgl_surface *s, pgl_color_layout *l);   /* its cls */
uint32_t pgl_unorm_bits(float v, int32_t n);     /* float -> n-bit unorm, llvmpipe's */
uint32_t pgl_scale_bits(uint32_t u, int32_t src, int32_t dst);   /* narrows unorm bits */
uint8_t pgl_expand8(uint32_t k, int32_t n);      /* n-bit k -> 8 bits, replicated */
uint32_t pgl_replicate(uint32_t k, int32_t n, int32_t to);   /* n -> to bits, replicated */
float pgl_unorm_float(float v, int32_t n);       /* RGBA32F unorm channel of n bits */
float pgl_half_trunc(float v);
float pgl_ufloat_trunc(float v, int32_t mbits);
uint32_t pgl_srgb_code(float linear);            /* linear -> 8-bit sRGB code */
float pgl_encode_float(const pgl_color_layout *l, int32_t c, float v);   /* RGBA32F */
uint32_t pgl_encode_int(const pgl_color_layout *l, int32_t c, uint32_t v);

/* Depth in [0, 1] as the depth format stores it (D16, D24, D32F). */
uint32_t pgl_depth_bits(int32_t format, float z);

/* For the few bodies that are specialised by constant arguments (one per variant),
 * which the compiler must inline for the constants to fold. */
#if defined(__GNUC__)
#define PGL_SPECIALISE static inline __attribute__((always_inline))
#else
#define PGL_SPECIALISE static inline
#endif

/* Clamp to [0, 1], NaN -> 0; two selects that compile to maxss/minss. */
static inline float pgl_clamp01(float v)
{
    v = v > 0.0f ? v : 0.0f;
    return v < 1.0f ? v : 1.0f;
}

/* float -> unorm8 (ES 3.0 §2.1.6.2 eq. 2.3): clamp to [0, 1] (NaN -> 0), then round to
 * nearest of v * 255 the way llvmpipe's lp_build_clamped_float_to_unsigned_norm does:
 * t = v * (255/256) + 2^15 in float32 (round to nearest even), whose low 8 mantissa
 * bits are the result, i.e. round-half-even of the float32 product v * 255/256, times
 * 256. */
static inline uint8_t pgl_unorm8(float v)
{
    float t = pgl_clamp01(v) * (255.0f / 256.0f) + 32768.0f;
    uint32_t bits;
    memcpy(&bits, &t, 4);
    return (uint8_t)(bits & 0xFFu);
}

/* Depth in [0, 1] (clamped by the caller, NaN -> 0) to D24: round-to-nearest-even of
 * z * (2^24 - 1) computed in float32, as llvmpipe's
 * lp_build_clamped_float_to_unsigned_norm does for a 24-bit destination (mantissa + 1
 * bits: fmul by 2^24 - 1, then lp_build_iround, SSE cvtps2dq). */
static inline uint32_t pgl_d24(float z)
{
    return (uint32_t)rintf(z * 16777215.0f);
}

/* Depth to D16: llvmpipe's unorm rule for 16 bits (pgl_unorm_bits, which fits the
 * float32 mantissa, unlike 24 bits); equal to llvmpipe for gl_FragDepth values at and
 * next to the rounding ties (tests/test_backend_formats.py). */
static inline uint32_t pgl_d16(float z)
{
    float t = z * (65535.0f / 65536.0f) + 128.0f;
    uint32_t bits;
    memcpy(&bits, &t, 4);
    return bits & 0xFFFFu;
}

/* Depth to D32F: the float bits (z in [0, 1], +0 for zero, so uint32 order is float
 * order). */
static inline uint32_t pgl_d32f(float z)
{
    uint32_t bits;
    memcpy(&bits, &z, 4);
    return bits;
}

/* Channel c of v as an RGBA32F target of class cls stores it. */
PGL_SPECIALISE float pgl_encode_channel(const pgl_color_layout *l, const int32_t cls,
                                        int32_t c, float v)
{
    switch (cls) {
    case PGL_CL_F16: return pgl_half_trunc(v);
    case PGL_CL_UF: return pgl_ufloat_trunc(v, l->bits[c]);
    case PGL_CL_UNORM: return pgl_unorm_float(v, l->bits[c]);
    case PGL_CL_SRGB:
        return c < 3 ? pgl_srgb_decode[pgl_srgb_code(v)] :
                       (float)((double)pgl_unorm8(v) / 255.0);
    default: return v;   /* F32 */
    }
}

/* An integer channel of n bits (1..32): the int32 (is_signed) or uint32 bits v
 * clamped to its range, as llvmpipe converts them. */
PGL_SPECIALISE uint32_t pgl_clamp_int(uint32_t v, int32_t n, const int32_t is_signed)
{
    if (n >= 32)
        return v;
    if (!is_signed) {
        uint32_t hi = (1u << n) - 1u;
        return v < hi ? v : hi;
    }
    uint32_t hi = (1u << (n - 1)) - 1u, lo = ~hi;       /* as int32: hi, -hi - 1 */
    uint32_t sv = v ^ 0x80000000u, shi = hi ^ 0x80000000u, slo = lo ^ 0x80000000u;
    return sv < slo ? lo : sv > shi ? hi : v;           /* signed order via the bias */
}

static inline int32_t pgl_popcount(uint32_t v)
{
    int32_t n = 0;
    for (; v; v &= v - 1u)
        n++;
    return n;
}

/* Floor division (b > 0). */
static inline int64_t pgl_floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

#endif
