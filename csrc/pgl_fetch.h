/* pgl_fetch.h -- vertex fetch for a whole shader batch (pgl_fetch.c), what pgl_draw.c
 * calls; pgl_front.h declares the per-vertex form. */
#ifndef PGL_FETCH_H
#define PGL_FETCH_H

#include "pgl_internal.h"

/* pgl_fetch_vertex for lanes lane0 .. lane0+n-1 (lane0 + n <= PGL_LANES): lane lane0+l
 * gets vertex index vertex[l] of `instance`. */
void pgl_fetch_lanes(const pgl_draw *d, uint32_t *regs, int32_t lane0, const uint32_t *vertex,
                     int32_t n, uint32_t instance);

#endif
