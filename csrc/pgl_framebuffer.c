/* pgl_framebuffer.c -- clear (ES 3.0 §4.2.3) and readback with the multisample
 * resolve.  Every access is clipped to the surface's own bounds.
 *
 * A clear stores what a draw of the clear color stores (the conversions of
 * pgl_color_formats.c; never dithered): unorm8 for 8-bit targets, narrowed for the
 * low-precision ones; per encoding for float ones; the integer bits clamped to the
 * channels for integer ones.  The color mask and the format's absent channels keep
 * their values.  A resolved pixel of several samples is converted back to the format
 * the same way, so it is a value the format can hold.
 */
#include <string.h>
#include "pgl_backend.h"

typedef struct {
    int32_t x0, y0, x1, y1;
} pgl_rect;

/* The surface, intersected with the scissor box when the scissor test is on. */
static pgl_rect clear_rect(const pgl_clear_args *c, const pgl_surface *s)
{
    pgl_rect r = {0, 0, s->width > 0 ? s->width : 0, s->height > 0 ? s->height : 0};
    if (c->scissor_enable) {
        int64_t x0 = c->scissor[0], y0 = c->scissor[1];
        int64_t x1 = x0 + (c->scissor[2] > 0 ? c->scissor[2] : 0);
        int64_t y1 = y0 + (c->scissor[3] > 0 ? c->scissor[3] : 0);
        r.x0 = x0 > r.x0 ? (int32_t)(x0 < r.x1 ? x0 : r.x1) : r.x0;
        r.y0 = y0 > r.y0 ? (int32_t)(y0 < r.y1 ? y0 : r.y1) : r.y0;
        r.x1 = x1 < r.x1 ? (int32_t)(x1 > r.x0 ? x1 : r.x0) : r.x1;
        r.y1 = y1 < r.y1 ? (int32_t)(y1 > r.y0 ? y1 : r.y0) : r.y1;
    }
    return r;
}

/* Writes value (elem bytes) to every sample of every pixel of r; with keep_mask, the
 * bits set in keep_mask keep their old value. */
static void fill_rect(const pgl_surface *s, pgl_rect r, size_t elem, const uint8_t *value,
                      const uint8_t *keep_mask)
{
    size_t S = (size_t)(s->samples > 0 ? s->samples : 1);
    size_t n = (size_t)(r.x1 - r.x0) * S;
    if (n == 0)
        return;
    const uint8_t *first = NULL;   /* a filled row, copied to the next ones */
    for (int32_t y = r.y0; y < r.y1; y++) {
        uint8_t *row = s->data + ((size_t)y * (size_t)s->width + (size_t)r.x0) * S * elem;
        if (!keep_mask && first) {
            memcpy(row, first, n * elem);
        } else if (!keep_mask) {   /* the value, then doubling copies of what is done */
            memcpy(row, value, elem);
            for (size_t done = 1; done < n; done *= 2)
                memcpy(row + done * elem, row, (done < n - done ? done : n - done) * elem);
            first = row;
        } else {
            for (size_t i = 0; i < n; i++)
                for (size_t c = 0; c < elem; c++)
                    row[i * elem + c] = (uint8_t)((row[i * elem + c] & keep_mask[c]) |
                                                  (value[c] & ~keep_mask[c]));
        }
    }
}

/* One element of surface s holding the clear color, and the bytes of it to keep
 * (keep[b] = 0xFF); returns the element's size, 0 when nothing is written. */
static size_t clear_element(const pgl_clear_args *c, const pgl_surface *s, uint8_t v[16],
                            uint8_t keep[16])
{
    pgl_color_layout l;
    int32_t cls = pgl_color_layout_of(s, &l);
    size_t size = cls == PGL_CL_NONE ? 0 : s->format == PGL_FMT_RGBA8 ? 1 : 4;
    int32_t any = 0;
    for (int32_t k = 0; k < 4 && size; k++) {
        int32_t written = c->color_mask[k] && ((l.present >> k) & 1u);
        uint32_t w;
        float f;
        any |= written;
        memset(keep + (size_t)k * size, written ? 0x00 : 0xFF, size);
        switch (cls) {
        case PGL_CL_UNORM8: case PGL_CL_UNORM8_LOW:
            v[k] = l.requant[k][pgl_unorm8(c->color_value[k])];
            break;
        case PGL_CL_INT: case PGL_CL_UINT:
            w = pgl_encode_int(&l, k, c->color_bits[k]);
            memcpy(v + 4 * k, &w, 4);
            break;
        default:
            f = pgl_encode_float(&l, k, c->color_value[k]);
            memcpy(v + 4 * k, &f, 4);
            break;
        }
    }
    return any ? 4 * size : 0;
}

void pgl_clear(const pgl_clear_args *c)
{
    for (int32_t i = 0; i < PGL_MAX_DRAW_BUFFERS; i++) {
        const pgl_surface *s = &c->color[i];
        uint8_t v[16], keep[16];
        size_t elem = s->data ? clear_element(c, s, v, keep) : 0;
        int32_t all = 1;
        for (size_t k = 0; k < elem; k++)
            all &= keep[k] == 0;
        if (elem)
            fill_rect(s, clear_rect(c, s), elem, v, all ? NULL : keep);
    }
    int32_t zf = c->depth.format;
    if ((zf == PGL_FMT_D16 || zf == PGL_FMT_D24 || zf == PGL_FMT_D32F) && c->depth.data) {
        uint32_t zi = pgl_depth_bits(zf, pgl_clamp01(c->depth_value));
        uint8_t v[4];
        memcpy(v, &zi, 4);
        fill_rect(&c->depth, clear_rect(c, &c->depth), 4, v, NULL);
    }
    if (c->stencil.format == PGL_FMT_S8 && c->stencil.data) {
        /* ES 3.0 §4.2.3: the clear value is masked to the stencil bits, the write mask
         * applies */
        uint8_t v = (uint8_t)(c->stencil_value & 0xFF);
        uint8_t keep = (uint8_t)~(c->stencil_write_mask & 0xFFu);
        if (keep != 0xFFu)
            fill_rect(&c->stencil, clear_rect(c, &c->stencil), 1, &v, keep ? &keep : NULL);
    }
}

/* Bytes per sample of a storage, 0 for PGL_FMT_NONE or an unknown value. */
static size_t element_bytes(int32_t format)
{
    switch (format) {
    case PGL_FMT_RGBA8: case PGL_FMT_D24: case PGL_FMT_D16: case PGL_FMT_D32F: return 4;
    case PGL_FMT_S8: return 1;
    case PGL_FMT_RGBA32F: case PGL_FMT_RGBA32I: case PGL_FMT_RGBA32UI: return 16;
    default: return 0;
    }
}

/* One resolved pixel from its S samples p (pgl_api.h says which resolve), converted
 * back to the format l (low-precision unorm, half, RGB10_A2, sRGB...). */
static void resolve_pixel(int32_t format, const pgl_color_layout *l, const uint8_t *p,
                          uint32_t S, uint8_t *out)
{
    if (format == PGL_FMT_RGBA8) {
        /* llvmpipe's resolve (measured exact on all 65536 sample pairs x 6 coverage
         * masks at 4x): a float sum of k * float(1/255) in sample order, times 1/S,
         * back to unorm8 by the write conversion -- not the exact rounded mean (51, 51,
         * 102, 102 gives 76, not 77) */
        for (int32_t c = 0; c < 4; c++) {
            float sum = 0.0f;
            for (uint32_t k = 0; k < S; k++)
                sum += (float)p[4 * k + (uint32_t)c] * (1.0f / 255.0f);
            out[c] = l->requant[c][pgl_unorm8(sum * (1.0f / (float)S))];
        }
    } else if (format == PGL_FMT_RGBA32F) {   /* float mean, summed in sample order */
        float v[4] = {0.0f, 0.0f, 0.0f, 0.0f}, t;
        for (uint32_t k = 0; k < S; k++)
            for (int32_t c = 0; c < 4; c++) {
                memcpy(&t, p + 16 * k + 4 * (uint32_t)c, 4);
                v[c] += t;
            }
        for (int32_t c = 0; c < 4; c++)
            v[c] = pgl_encode_float(l, c, v[c] / (float)S);
        memcpy(out, v, 16);
    } else {
        memcpy(out, p, element_bytes(format));
    }
}

void pgl_resolve(const pgl_surface *s, int32_t x, int32_t y, int32_t w, int32_t h,
                 uint8_t *out, int64_t out_row_bytes)
{
    size_t E = element_bytes(s->format);
    if (E == 0 || !s->data || w <= 0 || h <= 0)
        return;
    uint32_t S = (uint32_t)(s->samples > 0 ? s->samples : 1);
    pgl_color_layout l;
    pgl_color_layout_of(s, &l);
    for (int32_t j = 0; j < h; j++) {
        int64_t sy = (int64_t)y + j;
        if (sy < 0 || sy >= s->height)
            continue;
        uint8_t *dst = out + (int64_t)j * out_row_bytes;
        for (int32_t i = 0; i < w; i++) {
            int64_t sx = (int64_t)x + i;
            if (sx < 0 || sx >= s->width)
                continue;
            const uint8_t *p = s->data + ((size_t)sy * (size_t)s->width + (size_t)sx) * S * E;
            if (S == 1)
                memcpy(dst + E * (size_t)i, p, E);
            else
                resolve_pixel(s->format, &l, p, S, dst + E * (size_t)i);
        }
    }
}
