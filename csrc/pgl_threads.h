/* pgl_threads.h -- how many threads a draw uses, and a fork/join for the vertex stage.
 * Header-only on purpose: the front end (pgl_draw.c) and the back end (pgl_bands.c)
 * are each compiled and tested without the other (tests/test_front.py,
 * tests/test_backend.py), so what both use cannot live in either's file.  A file that
 * includes this must define _POSIX_C_SOURCE first (before any system header).
 *
 * Threads are created and joined within the call (C keeps nothing between calls,
 * DESIGN.md): about 40 us per thread (measured for pgl_bands.c), which the callers
 * only spend on work much larger than that.
 */
#ifndef PGL_THREADS_H
#define PGL_THREADS_H

#include <stdlib.h>
#include "pgl_internal.h"

#if defined(__has_include)
#if __has_include(<pthread.h>) && __has_include(<unistd.h>)
#define PGL_HAVE_PTHREADS 1
#include <pthread.h>
#include <unistd.h>
#endif
#endif

enum {
    PGL_MAX_THREADS = 32,
    PGL_DEFAULT_MAX_THREADS = 8
};

/* d->threads when the caller chose (pygl does, per draw: the lookup below reads a
 * file under /sys, about 5 us, which would be half of a small draw's cost), else the
 * environment variable PYGL_THREADS (an integer 1 .. PGL_MAX_THREADS, larger ones are
 * clamped, anything else is ignored), else the online CPU count capped at
 * PGL_DEFAULT_MAX_THREADS. */
static inline int32_t pgl_thread_count(const pgl_draw *d)
{
    if (d->threads >= 1)
        return d->threads < PGL_MAX_THREADS ? d->threads : PGL_MAX_THREADS;
    const char *env = getenv("PYGL_THREADS");
    if (env && *env) {
        char *end;
        long v = strtol(env, &end, 10);
        if (*end == '\0' && v >= 1)
            return v < PGL_MAX_THREADS ? (int32_t)v : PGL_MAX_THREADS;
    }
#if defined(PGL_HAVE_PTHREADS) && defined(_SC_NPROCESSORS_ONLN)
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n >= 1)
        return n < PGL_DEFAULT_MAX_THREADS ? (int32_t)n : PGL_DEFAULT_MAX_THREADS;
#endif
    return 1;
}

typedef void (*pgl_task_fn)(void *arg, int32_t k);

#if defined(PGL_HAVE_PTHREADS)
typedef struct {
    pgl_task_fn fn;
    void *arg;
    int32_t k;
} pgl_task;

static inline void *pgl_task_run(void *p)
{
    const pgl_task *t = p;
    t->fn(t->arg, t->k);
    return NULL;
}
#endif

/* Runs fn(arg, k) exactly once for every k in [0, n), n <= PGL_MAX_THREADS: k = 0 on
 * the calling thread, every other k on a thread of its own -- or on the calling thread
 * after k = 0 where a thread cannot be created (or there are no pthreads).  Returns
 * when every call has returned.  When fn(arg, k) writes only what task k owns, the
 * results cannot depend on which thread ran what. */
static inline void pgl_run_parallel(int32_t n, pgl_task_fn fn, void *arg)
{
    n = n < PGL_MAX_THREADS ? n : PGL_MAX_THREADS;
#if defined(PGL_HAVE_PTHREADS)
    pgl_task tasks[PGL_MAX_THREADS];
    pthread_t tid[PGL_MAX_THREADS];
    int32_t started[PGL_MAX_THREADS] = {0};
    for (int32_t k = 1; k < n; k++) {
        tasks[k] = (pgl_task){fn, arg, k};
        started[k] = pthread_create(&tid[k], NULL, pgl_task_run, &tasks[k]) == 0;
    }
    if (n > 0)
        fn(arg, 0);
    for (int32_t k = 1; k < n; k++) {
        if (started[k])
            pthread_join(tid[k], NULL);
        else
            fn(arg, k);
    }
#else
    for (int32_t k = 0; k < n; k++)
        fn(arg, k);
#endif
}

#endif
