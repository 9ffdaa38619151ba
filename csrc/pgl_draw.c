/* pgl_draw.c -- one draw call through the geometry front end (DESIGN.md stages 1-5):
 * vertex list -> per instance: fetch + vertex shading in batches of PGL_LANES ->
 * outcodes/window vertices (these two on several threads for large draws, see
 * shade_instance) -> primitive assembly -> clipping -> back end.
 *
 * Which vertices get shaded (each distinct vertex once per instance where cheap):
 *   drawArrays: the range [first, first + count), one record per vertex.
 *   drawElements: the restart-free index range [min, max] is shaded once when it holds
 *   at most 2 * count vertices (indices that are compact -- the usual case -- shade each
 *   distinct vertex once, and the waste is bounded by 2x); otherwise (sparse indices into
 *   a large buffer) every index occurrence is shaded, so the cost is bounded by count.
 *   gl_VertexID is the index value (GLSL ES 3.00 §7.1).
 * Primitive restart (ES 3.0 §2.8.1, PRIMITIVE_RESTART_FIXED_INDEX; always on in WebGL 2)
 * uses the fixed index 0xFF, 0xFFFF or 0xFFFFFFFF for 1-, 2- or 4-byte indices.
 *
 * All per-draw storage is calloc'ed here and freed before returning: C keeps nothing
 * between calls and reads no uninitialized memory.
 */
#if !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L
#endif
#include <stdlib.h>
#include <string.h>

#include "pgl_front.h"
#include "pgl_threads.h"

typedef struct {
    int32_t *seq;       /* nseq record numbers in draw order, -1 = restart */
    int64_t nseq;
    uint32_t *elem;     /* nrec vertex indices: what record r is fetched from */
    int64_t nrec;
} vertex_list;

static void *alloc_array(uint64_t n, size_t size)
{
    if (n == 0)
        n = 1;
    if (n > SIZE_MAX / size)
        return NULL;
    return calloc((size_t)n, size);
}

static int reg_ok(const pgl_draw *d, int32_t reg, int32_t rows, int optional)
{
    if (reg < 0)
        return optional && reg == -1;
    return reg <= d->vs.nregs - rows;
}

/* The register numbers come from the compiler; a bad one is an invalid program. */
static int32_t check_program(const pgl_draw *d)
{
    if (d->vs.nregs <= 0 || pgl_vm_validate(&d->vs) != PGL_OK)
        return PGL_ERR_INVALID_PROGRAM;
    if (!reg_ok(d, d->position_reg, 4, 0) || !reg_ok(d, d->point_size_reg, 1, 1) ||
        !reg_ok(d, d->vertex_id_reg, 1, 1) || !reg_ok(d, d->instance_id_reg, 1, 1))
        return PGL_ERR_INVALID_PROGRAM;
    if (d->nvarying < 0 || d->nvarying > PGL_MAX_VARYING_WORDS ||
        (d->nvarying > 0 && !d->vs_varying_regs))
        return PGL_ERR_INVALID_PROGRAM;
    for (int32_t k = 0; k < d->nvarying; k++)
        if (!reg_ok(d, d->vs_varying_regs[k], 1, 0))
            return PGL_ERR_INVALID_PROGRAM;
    return PGL_OK;
}

static uint32_t read_index(const pgl_draw *d, int64_t i)
{
    const uint8_t *p = d->indices + (size_t)i * (size_t)d->index_size;
    if (d->index_size == 1)
        return p[0];
    if (d->index_size == 2) {
        uint16_t v;
        memcpy(&v, p, 2);
        return v;
    }
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
}

/* drawArrays' list is only allocated here and filled by fill_arrays once every other
 * per-draw array exists: a count near 2^31 (valid with no enabled attribute) then fails
 * with PGL_ERR_OUT_OF_MEMORY at once instead of first writing 16 GB of list. */
static int32_t list_arrays(const pgl_draw *d, vertex_list *vl)
{
    vl->nseq = vl->nrec = d->count;
    vl->seq = alloc_array((uint64_t)d->count, sizeof *vl->seq);
    vl->elem = alloc_array((uint64_t)d->count, sizeof *vl->elem);
    if (!vl->seq || !vl->elem)
        return PGL_ERR_OUT_OF_MEMORY;
    return PGL_OK;
}

static void fill_arrays(const pgl_draw *d, vertex_list *vl)
{
    for (int32_t i = 0; i < d->count; i++) {
        vl->seq[i] = i;
        vl->elem[i] = (uint32_t)d->first + (uint32_t)i;   /* wraps, never UB */
    }
}

static int32_t list_elements(pgl_draw *d, vertex_list *vl)
{
    int64_t n = d->count;
    int64_t avail = 0;
    if (d->indices && d->indices_size > 0)
        avail = d->indices_size / d->index_size;
    if (n > avail)
        n = avail;   /* index reads never pass indices_size (Python checked already) */
    uint32_t restart = 0xFFFFFFFFu >> (8 * (4 - d->index_size));
    uint32_t lo = 0xFFFFFFFFu, hi = 0;
    int64_t restarts = 0;
    for (int64_t i = 0; i < n; i++) {
        uint32_t v = read_index(d, i);
        if (v == restart) {
            restarts++;
            continue;
        }
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    if (restarts)
        d->stats.stages |= PGL_STAGE_PRIMITIVE_RESTART;
    uint64_t span = restarts == n ? 0 : (uint64_t)(hi - lo) + 1u;
    int ranged = span <= 2u * (uint64_t)n && span <= (uint64_t)INT32_MAX;
    vl->nseq = n;
    vl->nrec = ranged ? (int64_t)span : n - restarts;
    vl->seq = alloc_array((uint64_t)n, sizeof *vl->seq);
    vl->elem = alloc_array((uint64_t)vl->nrec, sizeof *vl->elem);
    if (!vl->seq || !vl->elem)
        return PGL_ERR_OUT_OF_MEMORY;
    int32_t next = 0;
    for (int64_t i = 0; i < n; i++) {
        uint32_t v = read_index(d, i);
        if (v == restart) {
            vl->seq[i] = -1;
        } else if (ranged) {
            vl->seq[i] = (int32_t)(v - lo);
        } else {
            vl->elem[next] = v;
            vl->seq[i] = next++;
        }
    }
    for (int64_t r = 0; ranged && r < vl->nrec; r++)
        vl->elem[r] = lo + (uint32_t)r;
    return PGL_OK;
}

static uint32_t *lane_word(uint32_t *regs, int32_t reg, int32_t lane)
{
    return regs + (size_t)reg * PGL_LANES + (size_t)lane;
}

/* The results of lanes 0..n-1 into records base..base+n-1 (PGL_REC_* layout).  The
 * source rows are looked up once per batch into locals (through d they would be read
 * again after every store, which may alias them). */
static void store_records(const pgl_draw *d, pgl_front *f, uint32_t *regs, int64_t base,
                          int32_t n)
{
    const uint32_t *pos = lane_word(regs, d->position_reg, 0);
    const uint32_t *psize = d->point_size_reg >= 0 ? lane_word(regs, d->point_size_reg, 0)
                                                   : NULL;
    const uint32_t *vary[PGL_MAX_VARYING_WORDS];
    const int32_t nvary = f->nvary;
    const size_t words = f->rec_words;
    for (int32_t k = 0; k < nvary; k++)
        vary[k] = lane_word(regs, d->vs_varying_regs[k], 0);
    uint32_t *r = f->rec + (size_t)base * words;
    for (int32_t l = 0; l < n; l++, r += words) {
        for (int32_t k = 0; k < 4; k++)
            r[PGL_REC_POS + k] = pos[(size_t)k * PGL_LANES + (size_t)l];
        r[PGL_REC_PSIZE] = psize ? psize[l] : 0x3F800000u;   /* 1.0f */
        for (int32_t k = 0; k < nvary; k++)
            r[PGL_REC_VARY + k] = vary[k][l];
    }
}

/* Shades the batches [b0, b1) of one instance (batch i: records [64 i, 64 i + 64)) into
 * their records, with the registers regs; stops at the first batch that fails and
 * returns its status, *done = the batches shaded before it. */
static int32_t shade_batches(pgl_draw *d, pgl_front *f, const vertex_list *vl, uint32_t *regs,
                             uint32_t instance, int64_t b0, int64_t b1, int64_t *done)
{
    size_t rows = (size_t)d->vs.nregs * PGL_LANES;
    *done = 0;
    for (int64_t i = b0; i < b1; i++) {
        int64_t base = i * PGL_LANES;
        int32_t n = vl->nrec - base < PGL_LANES ? (int32_t)(vl->nrec - base) : PGL_LANES;
        /* cleared per batch: a result never depends on which batch a vertex fell in */
        memset(regs, 0, rows * sizeof *regs);
        const uint32_t *vertex = vl->elem + base;
        pgl_fetch_lanes(d, regs, 0, vertex, n, instance);   /* constants too */
        for (int32_t l = 0; l < n && d->vertex_id_reg >= 0; l++)
            *lane_word(regs, d->vertex_id_reg, l) = vertex[l];
        for (int32_t l = 0; l < n && d->instance_id_reg >= 0; l++)
            *lane_word(regs, d->instance_id_reg, l) = instance;
        int64_t budget = d->loop_budget;
        int32_t st = pgl_vm_run(&d->vs, regs, n, &budget);
        if (st != PGL_OK)
            return st;
        store_records(d, f, regs, base, n);
        ++*done;
    }
    return PGL_OK;
}

/* Vertex shading on several threads.  The batches of an instance are cut into
 * nthreads contiguous chunks, one per thread, each with its own registers and writing
 * only its own records.  A batch holds the same vertices whatever the thread count
 * (chunks are whole batches), and nothing a batch computes depends on another batch
 * (its registers are cleared, its loop budget is its own), so every record is the one
 * a single thread writes.  The status is the first failing batch's in vertex order (the
 * lowest failing chunk's first failure) and the statistics count the batches before
 * it, as on one thread, where shading stops there; what later chunks shaded is never
 * used.  Each chunk also computes its records' outcodes and window vertices (per
 * record, pgl_clip.c); primitives are assembled afterwards, in order, on the calling
 * thread.  Fewer than PGL_MIN_THREAD_VERTICES records per thread would not pay for a
 * thread (about 40 us to start, pgl_threads.h, against 2048 x 15..300 ns of fetch,
 * shading and outcodes): the thread count is chosen once per draw from its record
 * count, and a draw of fewer than 2 x 2048 records runs on the calling thread alone. */
enum { PGL_MIN_THREAD_VERTICES = 2048 };

typedef struct {
    vertex_list vl;
    int32_t nthreads;   /* chosen once per draw */
    uint32_t *regs;     /* nthreads register files */
} draw_storage;

typedef struct {
    pgl_draw *d;
    pgl_front *f;
    const draw_storage *s;
    uint32_t instance;
    int64_t nbatch;
    int32_t st[PGL_MAX_THREADS];
    int64_t done[PGL_MAX_THREADS];
} vs_chunks;

static int64_t chunk_start(const vs_chunks *c, int32_t k)
{
    return (int64_t)((uint64_t)c->nbatch * (uint64_t)k / (uint64_t)c->s->nthreads);
}

static void shade_chunk(void *arg, int32_t k)
{
    vs_chunks *c = arg;
    uint32_t *regs = c->s->regs + (size_t)k * (size_t)c->d->vs.nregs * PGL_LANES;
    int64_t b0 = chunk_start(c, k), b1 = chunk_start(c, k + 1);
    c->st[k] = shade_batches(c->d, c->f, &c->s->vl, regs, c->instance, b0, b1, &c->done[k]);
    if (c->st[k] != PGL_OK)
        return;
    /* the chunk's outcodes and window vertices: pgl_clip_prepare numbers records from
       f->rec, so a front whose arrays start at the chunk's first record does them */
    int64_t r0 = b0 * PGL_LANES, r1 = b1 * PGL_LANES < c->s->vl.nrec ? b1 * PGL_LANES
                                                                       : c->s->vl.nrec;
    pgl_front part = *c->f;
    part.rec += (size_t)r0 * part.rec_words;
    part.code += r0;
    part.win += r0;
    pgl_clip_prepare(&part, r1 - r0);
}

/* Shades records [0, nrec) for one instance. */
static int32_t shade_instance(pgl_draw *d, pgl_front *f, const draw_storage *s,
                              uint32_t instance, int fetch)
{
    vs_chunks c;
    c.d = d;
    c.f = f;
    c.s = s;
    c.instance = instance;
    c.nbatch = (s->vl.nrec + PGL_LANES - 1) / PGL_LANES;
    pgl_run_parallel(s->nthreads, shade_chunk, &c);
    int64_t batches = 0;
    int32_t st = PGL_OK;
    for (int32_t k = 0; k < s->nthreads && st == PGL_OK; k++) {
        batches += c.done[k];
        st = c.st[k];
    }
    int64_t shaded = batches * PGL_LANES < s->vl.nrec ? batches * PGL_LANES : s->vl.nrec;
    d->stats.vertices_fetched += fetch ? shaded : 0;
    d->stats.vertices_shaded += shaded;
    return st;
}

static int32_t allocate(pgl_draw *d, pgl_front *f, draw_storage *s)
{
    f->d = d;
    f->nvary = d->nvarying;
    f->rec_words = (size_t)PGL_REC_VARY + (size_t)d->nvarying;
    uint64_t nrec = (uint64_t)s->vl.nrec;
    int64_t most = s->vl.nrec / PGL_MIN_THREAD_VERTICES;
    int32_t n = pgl_thread_count(d);
    s->nthreads = most < n ? (most > 1 ? (int32_t)most : 1) : n;
    s->regs = alloc_array((uint64_t)s->nthreads * (uint64_t)d->vs.nregs * PGL_LANES,
                          sizeof *s->regs);
    f->rec = alloc_array(nrec * f->rec_words, sizeof *f->rec);
    f->code = alloc_array(nrec, sizeof *f->code);
    f->win = alloc_array(nrec, sizeof *f->win);
    f->scratch = alloc_array((uint64_t)PGL_CLIP_SCRATCH * f->rec_words, sizeof *f->scratch);
    if (!s->regs || !f->rec || !f->code || !f->win || !f->scratch)
        return PGL_ERR_OUT_OF_MEMORY;
    pgl_clip_setup(f);
    return PGL_OK;
}

static void release(pgl_front *f, draw_storage *s)
{
    free(s->vl.seq);
    free(s->vl.elem);
    free(s->regs);
    free(f->rec);
    free(f->code);
    free(f->win);
    free(f->scratch);
}

static int32_t run_instances(pgl_draw *d, pgl_front *f, draw_storage *s)
{
    int fetch = pgl_fetch_active(d);
    for (int32_t inst = 0; inst < d->instance_count; inst++) {
        int32_t st = shade_instance(d, f, s, (uint32_t)inst, fetch);
        if (st != PGL_OK)
            return st;
        pgl_assemble(f, s->vl.seq, s->vl.nseq, d->mode);
    }
    return PGL_OK;
}

int32_t pgl_draw_run(pgl_draw *d)
{
    memset(&d->stats, 0, sizeof d->stats);
    if (d->count <= 0 || d->instance_count <= 0)
        return PGL_OK;   /* draws nothing (ES 3.0 §2.8.3) */
    int32_t st = check_program(d);
    if (st != PGL_OK)
        return st;
    int32_t is = d->index_size;
    if (is != 0 && is != 1 && is != 2 && is != 4)
        return PGL_ERR_INVALID_PROGRAM;   /* Python only sends 0, 1, 2, 4 */
    pgl_front f;
    draw_storage s;
    memset(&f, 0, sizeof f);
    memset(&s, 0, sizeof s);
    st = d->index_size ? list_elements(d, &s.vl) : list_arrays(d, &s.vl);
    if (st == PGL_OK && s.vl.nrec > 0)
        st = allocate(d, &f, &s);
    if (st == PGL_OK && s.vl.nrec > 0) {
        if (!d->index_size)
            fill_arrays(d, &s.vl);
        if (pgl_fetch_active(d))
            d->stats.stages |= PGL_STAGE_VERTEX_FETCH;
        d->stats.stages |= PGL_STAGE_VERTEX_SHADER;
        if (!d->rasterizer_discard) {
            f.be = pgl_backend_begin(d);
            if (!f.be)
                st = PGL_ERR_OUT_OF_MEMORY;
        }
        if (st == PGL_OK)
            st = run_instances(d, &f, &s);
        if (f.be) {
            int32_t end = pgl_backend_end(f.be);
            st = st != PGL_OK ? st : end;
        }
    }
    release(&f, &s);
    return st;
}
