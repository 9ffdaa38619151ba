/* pgl_front.h -- what the geometry front end's files share (pgl_draw.c, pgl_fetch.c,
 * pgl_assemble.c, pgl_clip.c).  Not part of the cffi boundary.
 *
 * A shaded vertex is one record of `rec_words` 32-bit words:
 *   [0..3] clip position x, y, z, w (float bits)   [4] point size (float bits)
 *   [5..]  the nvarying varying words, as the VS wrote them.
 * Clipping makes new records of the same layout in a per-draw scratch area.
 */
#ifndef PGL_FRONT_H
#define PGL_FRONT_H

#include "pgl_internal.h"

enum {
    PGL_REC_POS = 0,
    PGL_REC_PSIZE = 4,
    PGL_REC_VARY = 5,
    /* Outcode bits, one per clip plane (pgl_clip.c), plus the non-finite marker. */
    PGL_OUT_W = 1 << 0,      /* w < 2^-40 (the guard plane, pgl_clip.c) */
    PGL_OUT_LEFT = 1 << 1,   /* x < -w */
    PGL_OUT_RIGHT = 1 << 2,  /* x > w */
    PGL_OUT_BOTTOM = 1 << 3, /* y < -w */
    PGL_OUT_TOP = 1 << 4,    /* y > w */
    PGL_OUT_NEAR = 1 << 5,   /* z < -w */
    PGL_OUT_FAR = 1 << 6,    /* z > w */
    PGL_OUT_PLANES = 7,
    PGL_OUT_BAD = 1 << 7     /* a NaN or infinite coordinate: the primitive is dropped */
};

/* One draw's front-end state, for one instance at a time. */
typedef struct {
    pgl_draw *d;
    pgl_backend *be;          /* NULL under rasterizer_discard: primitives stop here */
    int32_t nvary;
    size_t rec_words;         /* PGL_REC_VARY + nvary */
    uint32_t *rec;            /* nrec shaded records */
    uint8_t *code;            /* nrec outcodes */
    pgl_vertex_out *win;      /* nrec window vertices, valid where code == 0 */
    uint32_t *scratch;        /* PGL_CLIP_SCRATCH records made by the clipper */
    float scale[3], trans[3]; /* viewport transform (ES 3.0 §2.13.1) */
} pgl_front;

/* pgl_fetch.c: 1 when some attribute is read from a buffer (the fetch stage runs). */
int pgl_fetch_active(const pgl_draw *d);
/* Writes every attribute the VS reads into lanes lane0 .. lane0+n-1 of regs (nregs
 * rows of PGL_LANES words; lane0 + n <= PGL_LANES): lane lane0+l gets vertex index
 * vertex[l] of `instance`. */
void pgl_fetch_lanes(const pgl_draw *d, uint32_t *regs, int32_t lane0, const uint32_t *vertex,
                     int32_t n, uint32_t instance);

/* pgl_assemble.c: assembles `mode` primitives from seq[0..n-1] (record numbers; -1 is a
 * primitive restart) and hands each to pgl_clip_point/line/triangle in order. */
void pgl_assemble(pgl_front *f, const int32_t *seq, int64_t n, int32_t mode);

/* pgl_clip.c */
enum { PGL_CLIP_SCRATCH = 32 };   /* scratch records one clipped primitive may make */
void pgl_clip_setup(pgl_front *f);
/* Outcodes and (for vertices inside) window vertices of records [0, n). */
void pgl_clip_prepare(pgl_front *f, int64_t n);
void pgl_clip_point(pgl_front *f, int32_t a);
void pgl_clip_line(pgl_front *f, int32_t a, int32_t b);
void pgl_clip_triangle(pgl_front *f, int32_t a, int32_t b, int32_t c);

#endif
