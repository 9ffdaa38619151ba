/* pgl_fetch.c -- vertex fetch (ES 3.0 §2.8, vertex arrays): one vertex's attributes,
 * converted to the 32-bit words the VS reads, written SoA into one lane of the registers.
 *
 * Python validates every pointer/offset/stride before the draw (WebGL's range checking
 * turns an out-of-range read into INVALID_OPERATION), but C never reads outside data_size
 * anyway: a read that would pass the end sees zero bytes (what a robust-buffer-access
 * implementation may return).
 */
#include <string.h>

#include "pgl_front.h"

static uint32_t f2u(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }

static float u2f(uint32_t u) { float f; memcpy(&f, &u, 4); return f; }

/* IEEE binary16 -> binary32, exact for every input (ES 3.0 §2.1, 16-bit floats). */
static float half_to_float(uint16_t h)
{
    uint32_t sign = (uint32_t)(h & 0x8000u) << 16;
    uint32_t exp = (h >> 10) & 0x1Fu;
    uint32_t man = h & 0x3FFu;
    if (exp == 0x1Fu)                       /* inf / nan, payload kept */
        return u2f(sign | 0x7F800000u | (man << 13));
    if (exp != 0)                           /* normal: rebias 15 -> 127 */
        return u2f(sign | ((exp + 112u) << 23) | (man << 13));
    /* zero or denormal: man * 2^-24, exact in float32 */
    float v = (float)man * 0x1p-24f;
    return sign ? -v : v;
}

static int type_bytes(int32_t type)
{
    switch (type) {
    case PGL_GL_BYTE: case PGL_GL_UNSIGNED_BYTE: return 1;
    case PGL_GL_SHORT: case PGL_GL_UNSIGNED_SHORT: case PGL_GL_HALF_FLOAT: return 2;
    default: return 4;
    }
}

/* Bytes one element occupies: packed types are one 4-byte word for all components. */
static int64_t element_bytes(const pgl_attrib *a, int32_t size)
{
    if (a->type == PGL_GL_INT_2_10_10_10_REV ||
        a->type == PGL_GL_UNSIGNED_INT_2_10_10_10_REV)
        return 4;
    return (int64_t)type_bytes(a->type) * size;
}

/* Copies the element's bytes into buf (zeros where the read would leave the buffer). */
static void read_element(const pgl_attrib *a, uint64_t element, int64_t need, uint8_t *buf)
{
    memset(buf, 0, 16);
    if (!a->data || a->offset < 0 || a->stride <= 0 || a->data_size < need)
        return;
    uint64_t limit = (uint64_t)(a->data_size - need);   /* last readable start */
    uint64_t off = (uint64_t)a->offset;
    if (off > limit || element > (limit - off) / (uint64_t)a->stride)
        return;
    memcpy(buf, a->data + off + element * (uint64_t)a->stride, (size_t)need);
}

/* Normalized fixed point -> float (ES 3.0 §2.1.6): computed in double
 * and rounded once, so 32-bit components convert as exactly as float32 allows. */
static float norm_unsigned(uint32_t c, int bits)
{
    double max = (double)((bits >= 32) ? 0xFFFFFFFFu : ((1u << bits) - 1u));
    return (float)((double)c / max);
}

static float norm_signed(int32_t c, int bits)
{
    double max = (double)((1u << ((bits - 1) & 31)) - 1u);
    double v = (double)c / max;
    return (float)(v < -1.0 ? -1.0 : v);
}

/* One component's value as the VS sees it: integer bits for integer attributes,
 * else float bits (normalized or plain integer-to-float conversion). */
static uint32_t convert(const pgl_attrib *a, int is_signed, int bits, uint32_t raw)
{
    /* sign- or zero-extend the `bits`-bit field to 32 bits, in unsigned arithmetic */
    uint32_t mask = bits >= 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
    raw &= mask;
    uint32_t ext = raw;
    if (is_signed && bits < 32 && (raw >> (bits - 1)) & 1u)
        ext = raw | ~mask;
    int32_t s;
    memcpy(&s, &ext, 4);
    if (a->integer)
        return ext;
    if (a->normalized)
        return f2u(is_signed ? norm_signed(s, bits) : norm_unsigned(raw, bits));
    return f2u(is_signed ? (float)s : (float)raw);
}

static void decode(const pgl_attrib *a, const uint8_t *buf, int32_t size, uint32_t *out)
{
    uint32_t w32[4];
    uint16_t w16[4];
    memcpy(w32, buf, 16);
    memcpy(w16, buf, 8);
    for (int32_t c = 0; c < size; c++) {
        switch (a->type) {
        case PGL_GL_BYTE: out[c] = convert(a, 1, 8, buf[c]); break;
        case PGL_GL_UNSIGNED_BYTE: out[c] = convert(a, 0, 8, buf[c]); break;
        case PGL_GL_SHORT: out[c] = convert(a, 1, 16, w16[c]); break;
        case PGL_GL_UNSIGNED_SHORT: out[c] = convert(a, 0, 16, w16[c]); break;
        case PGL_GL_INT: out[c] = convert(a, 1, 32, w32[c]); break;
        case PGL_GL_UNSIGNED_INT: out[c] = convert(a, 0, 32, w32[c]); break;
        case PGL_GL_HALF_FLOAT:
            out[c] = a->integer ? w16[c] : f2u(half_to_float(w16[c]));
            break;
        case PGL_GL_INT_2_10_10_10_REV: case PGL_GL_UNSIGNED_INT_2_10_10_10_REV: {
            /* x in bits 0-9, y 10-19, z 20-29, w 30-31 (ES 3.0 §2.8.2) */
            int bits = c == 3 ? 2 : 10;
            uint32_t field = w32[0] >> (10 * c);
            out[c] = convert(a, a->type == PGL_GL_INT_2_10_10_10_REV, bits, field);
            break;
        }
        default: out[c] = w32[c]; break;   /* GL_FLOAT: the bits as stored */
        }
    }
}

int pgl_fetch_active(const pgl_draw *d)
{
    for (int i = 0; i < PGL_MAX_ATTRIBS; i++)
        if (d->attribs[i].reg >= 0 && d->attribs[i].enabled)
            return 1;
    return 0;
}

/* One enabled attribute's value for `element` (missing components default to
 * (0, 0, 0, 1), ES 3.0 §2.8). */
static void fetch_element(const pgl_attrib *a, int32_t size, uint64_t element, uint32_t v[4])
{
    v[0] = v[1] = v[2] = 0u;
    v[3] = a->integer ? 1u : f2u(1.0f);
    uint8_t buf[16];
    read_element(a, element, element_bytes(a, size), buf);
    decode(a, buf, size, v);
}

/* Attribute a for lanes lane0 .. lane0+n-1 (vertex indices vertex[0..n)) into its rows,
 * one row at a time.  GL_FLOAT (the bits as stored) skips the generic decode: a read
 * inside the buffer copies the components, one that would leave it makes every
 * component zero, as read_element and decode do. */
static void fetch_attrib(const pgl_attrib *a, int32_t rows, uint32_t *row0, int32_t lane0,
                         const uint32_t *vertex, int32_t n, uint32_t instance)
{
    uint32_t v[PGL_LANES][4];
    int32_t size = a->size < 1 ? 1 : (a->size > 4 ? 4 : a->size);
    if (!a->enabled || a->divisor > 0) {   /* one value for every lane */
        if (!a->enabled)
            memcpy(v[0], a->constant, sizeof v[0]);
        else
            fetch_element(a, size, instance / (uint32_t)a->divisor, v[0]);
        for (int32_t l = 1; l < n; l++)
            memcpy(v[l], v[0], sizeof v[0]);
    } else if (a->type == PGL_GL_FLOAT && a->data && a->offset >= 0 && a->stride > 0 &&
               a->data_size >= 4 * (int64_t)size) {
        uint64_t limit = (uint64_t)(a->data_size - 4 * (int64_t)size);
        uint64_t off = (uint64_t)a->offset, stride = (uint64_t)a->stride;
        uint64_t last = off <= limit ? (limit - off) / stride : 0;
        for (int32_t l = 0; l < n; l++) {
            v[l][0] = v[l][1] = v[l][2] = 0u;
            v[l][3] = a->integer ? 1u : f2u(1.0f);
            if (off <= limit && vertex[l] <= last)
                memcpy(v[l], a->data + off + vertex[l] * stride, 4 * (size_t)size);
            else   /* the components read as zero bytes */
                memset(v[l], 0, 4 * (size_t)size);
        }
    } else {
        for (int32_t l = 0; l < n; l++)
            fetch_element(a, size, vertex[l], v[l]);
    }
    for (int32_t c = 0; c < rows; c++) {
        uint32_t *row = row0 + (size_t)c * PGL_LANES + (size_t)lane0;
        for (int32_t l = 0; l < n; l++)
            row[l] = v[l][c];
    }
}

void pgl_fetch_lanes(const pgl_draw *d, uint32_t *regs, int32_t lane0, const uint32_t *vertex,
                     int32_t n, uint32_t instance)
{
    for (int i = 0; i < PGL_MAX_ATTRIBS; i++) {
        const pgl_attrib *a = &d->attribs[i];
        if (a->reg < 0 || a->reg >= d->vs.nregs)
            continue;
        int32_t rows = d->vs.nregs - a->reg < 4 ? d->vs.nregs - a->reg : 4;
        fetch_attrib(a, rows, regs + (size_t)a->reg * PGL_LANES, lane0, vertex, n, instance);
    }
}
