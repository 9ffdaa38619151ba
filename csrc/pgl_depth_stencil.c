/* pgl_depth_stencil.c -- the stencil test and the depth test (ES 3.0 §4.1.4, §4.1.5),
 * per sample, in integers.
 *
 * Depth formats (pgl_depth_bits): D16 is llvmpipe's 16-bit unorm conversion (pgl_d16),
 * D24 its 24-bit one (pgl_d24), D32F the float bits of the clamped depth; every one is
 * compared as a uint32, which for D32F (nonnegative floats, +0 for zero) is the
 * order of the floats.
 *
 * Chosen once per draw (pgl_ds_choose): the stencil stage exists only with
 * stencil_test and a stencil surface, the depth stage only with depth_test and a depth
 * surface (otherwise the depth buffer is never touched), depth writes only with
 * depth_mask.  One generic body is specialised by constant flags into the few variants
 * a draw can need, so no disabled state is tested per fragment.
 *
 * Comparison functions: GL_NEVER..GL_ALWAYS are 0x200 + a 3-bit set {less, equal,
 * greater} (NEVER = 0, LESS = 1, EQUAL = 2, LEQUAL = 3, GREATER = 4, NOTEQUAL = 5,
 * GEQUAL = 6, ALWAYS = 7), so a test passes when bit cmp(a, b) of that set is 1.
 * Stencil ops are 256-entry tables per face and outcome with the write mask folded in:
 * new = (old & ~writemask) | (op(old) & writemask).
 */
#include <math.h>
#include <string.h>
#include "pgl_backend.h"

static uint32_t func_bits(int32_t f)
{
    return (f >= PGL_GL_NEVER && f <= PGL_GL_ALWAYS) ? (uint32_t)(f - PGL_GL_NEVER) : 7u;
}

/* 0 if a < b, 1 if a == b, 2 if a > b */
static inline uint32_t cmp3(uint32_t a, uint32_t b)
{
    return (uint32_t)(a >= b) + (uint32_t)(a > b);
}

static uint32_t stencil_op(int32_t op, uint32_t old, uint32_t ref)
{
    switch (op) {
    case PGL_GL_ZERO: return 0;
    case PGL_GL_REPLACE: return ref;
    case PGL_GL_INCR: return old < 255 ? old + 1 : 255;
    case PGL_GL_DECR: return old > 0 ? old - 1 : 0;
    case PGL_GL_INVERT: return ~old & 0xFFu;
    case PGL_GL_INCR_WRAP: return (old + 1) & 0xFFu;
    case PGL_GL_DECR_WRAP: return (old - 1) & 0xFFu;
    default: return old;   /* KEEP */
    }
}

static void stencil_setup(pgl_backend *b, int32_t face)
{
    const pgl_stencil_face *f = &b->d->stencil_face[face];
    /* ES 3.0 §4.1.4: ref is clamped to [0, 2^s - 1] */
    uint32_t ref = f->ref < 0 ? 0u : f->ref > 255 ? 255u : (uint32_t)f->ref;
    uint32_t wm = f->write_mask & 0xFFu;
    const int32_t ops[3] = {f->sfail, f->dpfail, f->dppass};
    b->stencil_func_bits[face] = func_bits(f->func);
    b->stencil_ref[face] = ref & f->value_mask & 0xFFu;
    b->stencil_vmask[face] = f->value_mask & 0xFFu;
    for (int32_t o = 0; o < 3; o++)
        for (uint32_t old = 0; old < 256; old++)
            b->stencil_op[face][o][old] =
                (uint8_t)((old & ~wm) | (stencil_op(ops[o], old, ref) & wm));
}

/* The depth stored for z (in [0, 1]) by the format zf, inlined per variant. */
PGL_SPECIALISE uint32_t depth_bits(const int32_t zf, float z)
{
    return zf == PGL_FMT_D16 ? pgl_d16(z) : zf == PGL_FMT_D32F ? pgl_d32f(z) : pgl_d24(z);
}

uint32_t pgl_depth_bits(int32_t format, float z)
{
    return depth_bits(format, z);
}

PGL_SPECIALISE void ds_generic(pgl_backend *b, int32_t x, int32_t y, int32_t back,
                              const float *z, uint32_t mask[4], const int32_t do_stencil,
                              const int32_t do_depth, const int32_t depth_write,
                              const int32_t single, const int32_t zf)
{
    pgl_draw *d = b->d;
    const int32_t S = single ? 1 : b->samples;
    uint8_t *sbuf = d->stencil.data, *dbuf = d->depth.data;
    const uint32_t sbits = b->stencil_func_bits[back], sref = b->stencil_ref[back];
    const uint32_t svmask = b->stencil_vmask[back], zbits = b->depth_func_bits;
    uint8_t (*sop)[256] = b->stencil_op[back];   /* read only */
    for (int32_t l = 0; l < 4; l++) {
        uint32_t m = mask[l];
        if (!m)
            continue;
        size_t base = ((size_t)(y + (l >> 1)) * (size_t)b->width + (size_t)(x + (l & 1))) *
                      (size_t)S;
        int32_t sfailed = 0;
        for (int32_t s = 0; s < S; s++) {
            if (!((m >> s) & 1u))
                continue;
            size_t i = base + (size_t)s;
            uint32_t sv = 0;
            if (do_stencil) {
                sv = sbuf[i];
                if (!((sbits >> cmp3(sref, sv & svmask)) & 1u)) {
                    sbuf[i] = sop[0][sv];
                    m &= ~(1u << s);
                    sfailed = 1;
                    continue;
                }
            }
            if (do_depth) {
                uint32_t zi = depth_bits(zf, z[l * S + s]), zb;
                memcpy(&zb, dbuf + 4 * i, 4);
                if (!((zbits >> cmp3(zi, zb)) & 1u)) {
                    if (do_stencil)
                        sbuf[i] = sop[1][sv];
                    m &= ~(1u << s);
                    continue;
                }
                if (depth_write)
                    memcpy(dbuf + 4 * i, &zi, 4);
            }
            if (do_stencil)
                sbuf[i] = sop[2][sv];
        }
        if (!m) {
            if (sfailed)
                d->stats.fragments_stencil_failed++;
            else
                d->stats.fragments_depth_failed++;
        }
        mask[l] = m;
    }
}

#define PGL_DS_VARIANT(name, st, dt, dw, ss, zf)                                          \
    static void name(pgl_backend *b, int32_t x, int32_t y, int32_t back, const float *z,  \
                     uint32_t mask[4])                                                    \
    {                                                                                     \
        ds_generic(b, x, y, back, z, mask, st, dt, dw, ss, zf);                           \
    }
/* The variants of one depth format: stencil only (the format is unused), depth test,
 * depth test and write, each with stencil, each multisampled and single-sampled. */
#define PGL_DS_FORMAT(fmt, zf)                                                             \
    PGL_DS_VARIANT(ds_stencil_##fmt, 1, 0, 0, 0, zf)                                       \
    PGL_DS_VARIANT(ds_depth_##fmt, 0, 1, 0, 0, zf)                                         \
    PGL_DS_VARIANT(ds_depth_write_##fmt, 0, 1, 1, 0, zf)                                   \
    PGL_DS_VARIANT(ds_stencil_depth_##fmt, 1, 1, 0, 0, zf)                                 \
    PGL_DS_VARIANT(ds_stencil_depth_write_##fmt, 1, 1, 1, 0, zf)                           \
    PGL_DS_VARIANT(ds1_stencil_##fmt, 1, 0, 0, 1, zf)                                      \
    PGL_DS_VARIANT(ds1_depth_##fmt, 0, 1, 0, 1, zf)                                        \
    PGL_DS_VARIANT(ds1_depth_write_##fmt, 0, 1, 1, 1, zf)                                  \
    PGL_DS_VARIANT(ds1_stencil_depth_##fmt, 1, 1, 0, 1, zf)                                \
    PGL_DS_VARIANT(ds1_stencil_depth_write_##fmt, 1, 1, 1, 1, zf)
PGL_DS_FORMAT(d16, PGL_FMT_D16)
PGL_DS_FORMAT(d24, PGL_FMT_D24)
PGL_DS_FORMAT(d32f, PGL_FMT_D32F)
#undef PGL_DS_FORMAT
#undef PGL_DS_VARIANT

/* [depth format: D16, D24, D32F][single-sampled][stencil][depth + write]: depth 0 none,
 * 1 test, 2 test and write. */
#define PGL_DS_ROW(fmt)                                                                    \
    {{{NULL, ds_depth_##fmt, ds_depth_write_##fmt},                                        \
      {ds_stencil_##fmt, ds_stencil_depth_##fmt, ds_stencil_depth_write_##fmt}},           \
     {{NULL, ds1_depth_##fmt, ds1_depth_write_##fmt},                                      \
      {ds1_stencil_##fmt, ds1_stencil_depth_##fmt, ds1_stencil_depth_write_##fmt}}}
static const pgl_ds_fn ds_variants[3][2][2][3] = {PGL_DS_ROW(d16), PGL_DS_ROW(d24),
                                                  PGL_DS_ROW(d32f)};
#undef PGL_DS_ROW

/* A surface usable with the draw's framebuffer geometry (else treated as absent, so a
 * mismatched surface can never be indexed out of bounds). */
static int32_t surface_ok(const pgl_backend *b, const pgl_surface *s, int32_t format)
{
    return s->format == format && s->data && s->width == b->width &&
           s->height == b->height && s->samples == b->samples;
}

void pgl_ds_choose(pgl_backend *b)
{
    pgl_draw *d = b->d;
    int32_t stencil = d->stencil_test && surface_ok(b, &d->stencil, PGL_FMT_S8);
    int32_t zf = d->depth.format;
    int32_t zrow = zf == PGL_FMT_D16 ? 0 : zf == PGL_FMT_D32F ? 2 : 1;
    int32_t zok = (zf == PGL_FMT_D16 || zf == PGL_FMT_D24 || zf == PGL_FMT_D32F) &&
                  surface_ok(b, &d->depth, zf);
    int32_t depth = d->depth_test && zok;
    b->depth_format = zok ? zf : PGL_FMT_D24;
    int32_t write = depth && d->depth_mask;
    b->ds = NULL;
    b->ds_stages = 0;
    if (stencil) {
        stencil_setup(b, 0);
        stencil_setup(b, 1);
        b->ds_stages |= PGL_STAGE_STENCIL;
    }
    if (depth) {
        b->depth_func_bits = func_bits(d->depth_func);
        b->ds_stages |= b->early ? PGL_STAGE_EARLY_DEPTH : PGL_STAGE_LATE_DEPTH;
    }
    b->ds = ds_variants[zrow][b->samples == 1][stencil != 0][depth ? 1 + (write != 0) : 0];
    b->need_z = depth || b->frag_coord_reg >= 0;
}
