/* pgl_texture.h -- what the shader VM (pgl_vm.c) calls in the texture sampler
 * (pgl_texture.c, its fast paths in pgl_texture_fast.c; what those two share is
 * pgl_sampler.h).  Internal to C; the texture descriptors themselves are the
 * pgl_texture structs of pgl_api.h. */
#ifndef PGL_TEXTURE_H
#define PGL_TEXTURE_H

#include "pgl_internal.h"

/* The texture GL enums the sampler needs (real values, ES 3.0 gl3.h); pgl_gl.h has the
 * comparison functions. */
enum {
    PGL_GL_NEAREST = 0x2600, PGL_GL_LINEAR = 0x2601,
    PGL_GL_NEAREST_MIPMAP_NEAREST = 0x2700, PGL_GL_LINEAR_MIPMAP_NEAREST = 0x2701,
    PGL_GL_NEAREST_MIPMAP_LINEAR = 0x2702, PGL_GL_LINEAR_MIPMAP_LINEAR = 0x2703,
    PGL_GL_REPEAT = 0x2901, PGL_GL_CLAMP_TO_EDGE = 0x812F, PGL_GL_MIRRORED_REPEAT = 0x8370,
    PGL_GL_COMPARE_REF_TO_TEXTURE = 0x884E
};

/* Checks the operands of a TEX / TEXFETCH / TEXSIZE instruction w that the generic
 * operand table cannot: the target and flags of b, and that every register block the
 * instruction reads or writes (results, coordinates, LOD or gradients) lies below
 * nregs.  Returns 1 when valid. */
int pgl_tex_operands_valid(const pgl_program *p, const uint32_t *w);

/* Runs one validated texture instruction over lanes 0..n-1 of regs (rows of
 * PGL_LANES words): lanes in 2x2 quads, as the fragment stage lays them out. */
void pgl_tex_run(const pgl_program *p, uint32_t *regs, const uint32_t *w, int n);

/* 1 when a TEX instruction with flags b on texture t takes a UNORM8 fast path, 2D or
 * cube (results bit-identical to the general path; tests use this to know which ran). */
int pgl_tex_fast_path(const pgl_texture *t, uint32_t b);

#endif
