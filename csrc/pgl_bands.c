/* pgl_bands.c -- the back end on several threads, with results identical for any
 * thread count (DESIGN.md).
 *
 * The framebuffer is cut into horizontal bands of PGL_BAND_ROWS rows (even, so a 2x2
 * quad never straddles two).  The back end that receives the draw's primitives sets
 * each one up (snap, cull, planes: pgl_setup.c, pgl_line.c, pgl_point.c, once, in
 * primitive order), records the polygon it would rasterize with its planes, and bins
 * the record into every band its rows meet (llvmpipe's bins, in rows).  Every
 * PGL_CHUNK_BYTES of records, and at the end, the workers -- copies of that back end,
 * each with its own shader registers, batch and statistics -- take bands one at a
 * time from a shared counter (so a thread that the machine runs slower, or that did
 * the setup, simply takes fewer) and walk the band's records in order, through a clip
 * rect narrowed to the band's rows.  So each pixel still sees the primitives in API
 * order, through exactly the quads (and the same per-quad arithmetic) a single thread
 * gives it; only the grouping of quads into shader batches differs, which no lane's
 * result depends on.  Statistics are sums over workers (every counter counts pixels,
 * lanes or samples, never batches); the status is the first error in worker order.
 *
 * Threads: pgl_thread_count() (pgl_threads.h: PYGL_THREADS, else the online CPU count
 * capped at 8).  C keeps nothing between calls (DESIGN.md), so threads are created and
 * joined within each chunk of a draw (pgl_run_parallel): measured here at about 40 us
 * per thread, i.e. 4 ms for 100 full-screen draws that take about 200 ms -- 2%, not
 * worth a pool that would outlive the call.  A chunk of fewer than PGL_MIN_THREADED_PIXELS bounding-box pixels
 * (about the work that pays for one thread) creates none: the calling thread walks it
 * alone, as it does when one thread is asked for (then nothing is recorded at all).
 * Without pthreads (a compile-time check) the calling thread takes every band, which
 * gives the same pixels.
 *
 * Errors: a worker that fails (the fragment shader's loop budget) stops; the draw's
 * status is the first failure in worker order, and no chunk after it runs.  Which
 * pixels the other bands drew before the draw failed can depend on the thread count
 * (the context is lost then anyway).
 */
#if !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L
#endif
#include <stdlib.h>
#include <string.h>
#include "pgl_backend.h"
#include "pgl_threads.h"

enum {
    PGL_CHUNK_BYTES = 4 << 20,           /* recorded polygons between two runs */
    PGL_MIN_THREADED_PIXELS = 1 << 16    /* bounding-box pixels of a chunk */
};

/* One recorded polygon: its vertices, its rows, then (in the same record) the head of
 * pgl_prim up to a0, the nsmooth planes a0, d1, d2 and the nflat flat words. */
typedef struct {
    int64_t X[4], Y[4];
    int32_t n, y0, y1, pad;
} pgl_record;

typedef struct pgl_worker {
    pgl_backend be;                      /* be.d == &draw */
    pgl_draw draw;                       /* the draw, with this worker's statistics */
    uint32_t flat[PGL_MAX_VARYING_WORDS];
    pgl_bands *bands;
} pgl_worker;

/* A growable array of n elements of `size` bytes. */
typedef struct {
    uint8_t *data;
    size_t n, cap;
} pgl_array;

struct pgl_bands {
    pgl_backend *front;                  /* the back end that records */
    int32_t nthreads;
    pgl_worker *workers[PGL_MAX_THREADS];
    size_t rec_bytes;                    /* one record, rounded to 8 */
    pgl_array recs;                      /* records of this chunk */
    pgl_array bins;                      /* (band, record) pairs, in record order */
    uint32_t *order;                     /* records by band, then record order */
    uint32_t *start;                     /* nbands + 1: band k's slice of order */
    size_t order_cap;
    int32_t band0, nbands;               /* the bands of the clip rect's rows */
    int64_t pixels;                      /* bounding-box pixels recorded */
    int32_t next;                        /* the next band to take */
#if defined(PGL_HAVE_PTHREADS)
    pthread_mutex_t lock;                /* guards next */
#endif
};

static const size_t PRIM_HEAD = offsetof(pgl_prim, a0);

int32_t pgl_bands_begin(pgl_backend *b)
{
    b->bands = NULL;
    int32_t n = pgl_thread_count(b->d);
    if (n <= 1 || b->clip[3] - b->clip[1] <= PGL_BAND_ROWS)
        return PGL_OK;   /* one thread: b rasterizes as it goes */
    pgl_bands *bs = calloc(1, sizeof *bs);
    if (!bs)
        return PGL_ERR_OUT_OF_MEMORY;
    bs->front = b;
    bs->nthreads = n;
    size_t words = 3 * (size_t)b->nsmooth + (size_t)b->nflat;
    bs->rec_bytes = (sizeof(pgl_record) + PRIM_HEAD + 4 * words + 7) & ~(size_t)7;
    bs->band0 = b->clip[1] >> PGL_BAND_SHIFT;
    bs->nbands = ((b->clip[3] - 1) >> PGL_BAND_SHIFT) - bs->band0 + 1;
    bs->start = calloc((size_t)bs->nbands + 1, sizeof *bs->start);
#if defined(PGL_HAVE_PTHREADS)
    if (bs->start && pthread_mutex_init(&bs->lock, NULL) != 0) {
        free(bs->start);
        bs->start = NULL;
    }
#endif
    if (!bs->start) {
        free(bs);
        return PGL_ERR_OUT_OF_MEMORY;
    }
    b->bands = bs;
    return PGL_OK;
}

/* Room for one more element (doubling, at most max elements); 0 when out of memory
 * or full. */
static int32_t array_grow(pgl_array *a, size_t size, size_t max)
{
    if (a->n < a->cap)
        return 1;
    size_t cap = a->cap ? 2 * a->cap : 64;
    cap = cap < max ? cap : max;
    if (cap <= a->n || cap > SIZE_MAX / size)
        return 0;
    uint8_t *p = realloc(a->data, cap * size);
    if (!p)
        return 0;
    a->data = p;
    a->cap = cap;
    return 1;
}

/* Worker t, made on first use: a copy of the recording back end with its own
 * registers, batch and statistics. */
static pgl_worker *worker(pgl_bands *bs, int32_t t)
{
    if (bs->workers[t])
        return bs->workers[t];
    const pgl_backend *f = bs->front;
    pgl_worker *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->be = *f;   /* the stages chosen for the draw */
    w->draw = *f->d;
    memset(&w->draw.stats, 0, sizeof w->draw.stats);
    w->be.d = &w->draw;
    if (!pgl_backend_regs(&w->be)) {
        free(w);
        return NULL;
    }
    w->be.bands = NULL;
    w->be.nquads = 0;
    w->be.status = PGL_OK;
    w->bands = bs;
    bs->workers[t] = w;
    return w;
}

/* The next band to walk, or -1 when every band is taken. */
static int32_t take_band(pgl_bands *bs)
{
#if defined(PGL_HAVE_PTHREADS)
    pthread_mutex_lock(&bs->lock);
#endif
    int32_t k = bs->next < bs->nbands ? bs->next++ : -1;
#if defined(PGL_HAVE_PTHREADS)
    pthread_mutex_unlock(&bs->lock);
#endif
    return k;
}

/* Loads record r into the worker's b->prim (flat words into w->flat). */
static void load_record(pgl_worker *w, const uint8_t *r, pgl_record *rec)
{
    pgl_backend *b = &w->be;
    memcpy(rec, r, sizeof *rec);
    const uint8_t *p = r + sizeof *rec;
    memcpy(&b->prim, p, PRIM_HEAD);
    p += PRIM_HEAD;
    size_t ns = (size_t)b->nsmooth * sizeof(float);
    memcpy(b->prim.a0, p, ns);
    memcpy(b->prim.d1, p + ns, ns);
    memcpy(b->prim.d2, p + 2 * ns, ns);
    p += 3 * ns;
    for (int32_t k = 0; k < b->nflat; k++)
        memcpy(&w->flat[b->flat_k[k]], p + 4 * (size_t)k, 4);
    b->prim.flat = w->flat;
}

/* Takes bands until none is left and walks each band's records over its rows, then
 * shades what is left: worker k of the array arg. */
static void work_task(void *arg, int32_t k)
{
    pgl_worker *w = ((pgl_worker **)arg)[k];
    pgl_bands *bs = w->bands;
    pgl_backend *b = &w->be;
    const int32_t y0 = bs->front->clip[1], y1 = bs->front->clip[3];
    for (int32_t k; b->status == PGL_OK && (k = take_band(bs)) >= 0;) {
        int32_t band = (bs->band0 + k) << PGL_BAND_SHIFT;
        b->clip[1] = band > y0 ? band : y0;
        b->clip[3] = band + PGL_BAND_ROWS < y1 ? band + PGL_BAND_ROWS : y1;
        for (uint32_t j = bs->start[k]; j < bs->start[k + 1] && b->status == PGL_OK; j++) {
            pgl_record rec;
            load_record(w, bs->recs.data + (size_t)bs->order[j] * bs->rec_bytes, &rec);
            pgl_raster_walk(b, rec.X, rec.Y, rec.n);
        }
    }
    b->clip[1] = y0;
    b->clip[3] = y1;
    pgl_frag_flush(b);
}

/* Sorts the (band, record) pairs by band, keeping record order within a band (a
 * counting sort): bs->order, sliced by bs->start. */
static int32_t sort_bins(pgl_bands *bs)
{
    size_t npairs = bs->bins.n;
    if (npairs > bs->order_cap) {
        uint32_t *o = realloc(bs->order, npairs * sizeof *o);
        if (!o)
            return PGL_ERR_OUT_OF_MEMORY;
        bs->order = o;
        bs->order_cap = npairs;
    }
    const uint32_t (*pairs)[2] = (const uint32_t (*)[2])(const void *)bs->bins.data;
    memset(bs->start, 0, ((size_t)bs->nbands + 1) * sizeof *bs->start);
    for (size_t i = 0; i < npairs; i++)
        bs->start[pairs[i][0] + 1]++;
    for (int32_t k = 0; k < bs->nbands; k++)
        bs->start[k + 1] += bs->start[k];
    for (size_t i = 0; i < npairs; i++)   /* start[k] moves to the end of band k ... */
        bs->order[bs->start[pairs[i][0]]++] = pairs[i][1];
    for (int32_t k = bs->nbands; k > 0; k--)   /* ... and back */
        bs->start[k] = bs->start[k - 1];
    bs->start[0] = 0;
    return PGL_OK;
}

/* Runs the recorded chunk on the workers (or, when small, on worker 0 alone). */
static void run_chunk(pgl_bands *bs)
{
    int32_t n = bs->pixels < PGL_MIN_THREADED_PIXELS ? 1 : bs->nthreads;
    pgl_worker *w[PGL_MAX_THREADS] = {0};
    int32_t st = sort_bins(bs);
    for (int32_t t = 0; t < n && st == PGL_OK; t++) {
        w[t] = worker(bs, t);
        st = w[t] ? PGL_OK : PGL_ERR_OUT_OF_MEMORY;
    }
    if (st != PGL_OK) {
        bs->front->status = st;
        return;
    }
    bs->next = 0;
    pgl_run_parallel(n, work_task, w);   /* a worker that runs late finds fewer bands */
    bs->recs.n = bs->bins.n = 0;
    bs->pixels = 0;
    for (int32_t t = 0; t < n; t++)   /* an error stops the draw at this chunk */
        if (w[t]->be.status != PGL_OK && bs->front->status == PGL_OK)
            bs->front->status = w[t]->be.status;
}

void pgl_bands_record(pgl_backend *b, const int64_t *X, const int64_t *Y, int32_t n,
                      int32_t y0, int32_t y1)
{
    pgl_bands *bs = b->bands;
    int32_t k0 = (y0 >> PGL_BAND_SHIFT) - bs->band0;   /* the bands of rows [y0, y1) */
    int32_t k1 = ((y1 - 1) >> PGL_BAND_SHIFT) - bs->band0;
    size_t max_recs = PGL_CHUNK_BYTES / bs->rec_bytes + 1;
    size_t max_bins = PGL_CHUNK_BYTES / (2 * sizeof(uint32_t));
    max_bins = max_bins > (size_t)bs->nbands ? max_bins : (size_t)bs->nbands;
    if (b->status != PGL_OK)
        return;
    if (bs->recs.n == max_recs || bs->bins.n + (size_t)(k1 - k0 + 1) > max_bins)
        run_chunk(bs);
    if (b->status != PGL_OK)
        return;
    if (!array_grow(&bs->recs, bs->rec_bytes, max_recs)) {
        b->status = PGL_ERR_OUT_OF_MEMORY;
        return;
    }
    for (int32_t k = k0; k <= k1; k++) {
        if (!array_grow(&bs->bins, 2 * sizeof(uint32_t), max_bins)) {
            b->status = PGL_ERR_OUT_OF_MEMORY;
            return;
        }
        uint32_t pair[2] = {(uint32_t)k, (uint32_t)bs->recs.n};
        memcpy(bs->bins.data + bs->bins.n++ * sizeof pair, pair, sizeof pair);
    }
    uint8_t *r = bs->recs.data + bs->recs.n++ * bs->rec_bytes;
    pgl_record rec;
    memset(&rec, 0, sizeof rec);
    int64_t minx = X[0], maxx = X[0];
    for (int32_t i = 0; i < n; i++) {
        rec.X[i] = X[i];
        rec.Y[i] = Y[i];
        minx = X[i] < minx ? X[i] : minx;
        maxx = X[i] > maxx ? X[i] : maxx;
    }
    rec.n = n;
    rec.y0 = y0;
    rec.y1 = y1;
    int64_t cols = (maxx - minx) / PGL_ONE + 2, width = b->clip[2] - b->clip[0];
    bs->pixels += (int64_t)(y1 - y0) * (cols < width ? cols : width);
    memcpy(r, &rec, sizeof rec);
    uint8_t *p = r + sizeof rec;
    const pgl_prim *pr = &b->prim;
    memcpy(p, pr, PRIM_HEAD);
    p += PRIM_HEAD;
    size_t ns = (size_t)b->nsmooth * sizeof(float);
    memcpy(p, pr->a0, ns);
    memcpy(p + ns, pr->d1, ns);
    memcpy(p + 2 * ns, pr->d2, ns);
    p += 3 * ns;
    for (int32_t k = 0; k < b->nflat; k++) {
        uint32_t v = pr->flat ? pr->flat[b->flat_k[k]] : 0u;
        memcpy(p + 4 * (size_t)k, &v, 4);
    }
}

/* Adds a worker's statistics to the draw's. */
static void merge_stats(pgl_stats *to, const pgl_stats *from)
{
    to->stages |= from->stages;
    to->vertices_fetched += from->vertices_fetched;
    to->vertices_shaded += from->vertices_shaded;
    to->primitives_assembled += from->primitives_assembled;
    to->primitives_clipped += from->primitives_clipped;
    to->primitives_after_clip += from->primitives_after_clip;
    to->primitives_culled += from->primitives_culled;
    to->primitives_rasterized += from->primitives_rasterized;
    to->fragments_rasterized += from->fragments_rasterized;
    to->fragments_scissored += from->fragments_scissored;
    to->fragments_stencil_failed += from->fragments_stencil_failed;
    to->fragments_depth_failed += from->fragments_depth_failed;
    to->fragments_shaded += from->fragments_shaded;
    to->helper_lanes += from->helper_lanes;
    to->fragments_discarded += from->fragments_discarded;
    to->fragments_blended += from->fragments_blended;
    to->samples_written += from->samples_written;
}

int32_t pgl_bands_end(pgl_backend *b)
{
    pgl_bands *bs = b->bands;
    if (!bs)
        return b->status;
    if (bs->recs.n && b->status == PGL_OK)
        run_chunk(bs);
    for (int32_t t = 0; t < PGL_MAX_THREADS; t++) {
        pgl_worker *w = bs->workers[t];
        if (!w)
            continue;
        merge_stats(&b->d->stats, &w->draw.stats);
        free(w->be.regs);
        free(w->be.qregs);
        free(w);
    }
#if defined(PGL_HAVE_PTHREADS)
    pthread_mutex_destroy(&bs->lock);
#endif
    free(bs->recs.data);
    free(bs->bins.data);
    free(bs->order);
    free(bs->start);
    free(bs);
    b->bands = NULL;
    return b->status;
}
