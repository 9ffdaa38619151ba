/* test_texture_speed_paths.c -- the UNORM8 2D and cube fast paths of
 * csrc/pgl_texture_fast.c against the general path of csrc/pgl_texture.c, built (both
 * files) with AddressSanitizer + UBSan by tests/test_texture_speed_paths.py (with
 * SSE2, with -DPGL_TEX_NO_FMA, with -DPGL_TEX_NO_SSE2).
 *
 * Each case is a random texture a fast path takes (2D or, every other case, a cube
 * map; UNORM8, a mip chain of random non-power-of-two sizes, any filter pair, REPEAT /
 * CLAMP_TO_EDGE, random LOD clamps) and its twin with max_anisotropy 1.5, which samples
 * once, exactly as
 * isotropic filtering does (make_footprint: N = min(ceil(ratio), floor(1.5)) = 1), but
 * through the general path.  One TEX instruction in every LOD mode over random lanes
 * (smooth quads, texel-boundary coordinates, NaN, infinities, huge values, random
 * bits, random LODs and biases; for a cube, directions on face edges and corners
 * too) runs on both; every result word must be equal.  The
 * same lanes run again one quad per batch, which must not change a word either.  Each
 * level is its own malloc of exactly width * height * depth * 4 bytes, so a read
 * outside a level is an ASan error.
 *
 * (A 2D per-lane LOD with different min and mag image filters takes the general path
 * on both: aos_lod_ok.)  Prints "ok CASES LANES FAST CUBES" (cases run, lanes
 * compared, cases that took a fast path, cube cases) or the first difference. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pgl_texture.h"

static uint64_t state = 0x9E3779B97F4A7C15ull;

static uint32_t rnd(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (uint32_t)state;
}

static float bits_float(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static float hostile(void)
{
    static const float special[] = { NAN, INFINITY, -INFINITY, 3e38f, -3e38f, 1e-45f,
                                     -1e-45f, 0.0f, -0.0f, 1.0f, 0.5f, 16777216.0f,
                                     8388607.5f, -8388609.0f, 2147483648.0f, 1e10f };
    return rnd() % 3 ? special[rnd() % 16] : bits_float(rnd());
}

/* A coordinate of lane k of a quad: smooth around a base (so the quad has a sensible
 * LOD), on a texel boundary of some level, or hostile. */
static float coord(int k, float base, float step, int n)
{
    switch (rnd() % 8) {
    case 0: return hostile();
    case 1: return (float)((int32_t)(rnd() % 200) - 100) / (float)(2 * n);
    case 2: return (float)((int32_t)(rnd() % 200) - 100) / (float)n;
    default: return base + step * (float)k;
    }
}

static const int32_t min_filters[] = { 0x2600, 0x2601, 0x2700, 0x2701, 0x2702, 0x2703 };
static const int32_t mag_filters[] = { 0x2600, 0x2601 };
static const int32_t wraps[] = { 0x2901, 0x812F };

/* A random texture of the fast path (a cube map: 6 square faces per level); its
 * levels go to blocks. */
static void make_texture(pgl_texture *t, int cube, void **blocks, int *nb)
{
    memset(t, 0, sizeof *t);
    t->complete = 1;
    t->texel = PGL_TEXEL_UNORM8;
    int32_t w = 1 + (int32_t)(rnd() % 40), h = 1 + (int32_t)(rnd() % 40);
    if (rnd() % 4 == 0)
        w = 1 + (int32_t)(rnd() % 300);
    if (cube)
        h = w = rnd() % 2 ? 1 + (int32_t)(rnd() % 8) : w;
    int levels = 1;
    while (levels < PGL_MAX_TEXTURE_LEVELS && ((w >> levels) | (h >> levels)))
        levels++;
    t->nlevels = 1 + (int32_t)(rnd() % (uint32_t)levels);
    for (int k = 0; k < t->nlevels; k++) {
        pgl_tex_level *L = &t->levels[k];
        L->width = w >> k ? w >> k : 1;
        L->height = h >> k ? h >> k : 1;
        L->depth = cube ? 6 : 1;
        L->size = (int64_t)L->width * L->height * L->depth * 4;
        uint8_t *p = malloc((size_t)L->size);
        for (int64_t i = 0; i < L->size; i++)
            p[i] = (uint8_t)rnd();
        L->data = p;
        blocks[(*nb)++] = p;
    }
    t->min_filter = min_filters[rnd() % 6];
    t->mag_filter = mag_filters[rnd() % 2];
    t->wrap_s = wraps[rnd() % 2];
    t->wrap_t = wraps[rnd() % 2];
    t->wrap_r = wraps[rnd() % 2];
    t->min_lod = rnd() % 2 ? -1000.0f : (float)(rnd() % 40) / 8.0f - 1.0f;
    t->max_lod = rnd() % 2 ? 1000.0f : t->min_lod + (float)(rnd() % 40) / 8.0f;
    if (rnd() % 16 == 0)
        t->max_lod = hostile();
    t->max_anisotropy = rnd() % 2 ? 1.0f : 0.0f;
}

enum { NREGS = 16, RES = 10 };

/* One TEX over lanes 0..n-1 of regs with texture *t; returns 0 on a VM error. */
static int run(const pgl_texture *t, uint32_t *regs, uint32_t flags, int n)
{
    int cube = (flags & 3u) == PGL_TEX_CUBE;
    uint32_t code[2 * PGL_INSTR_WORDS] = { 0 };
    code[0] = PGL_OP_TEX;
    code[1] = RES;          /* results 10..13 */
    code[2] = 0;            /* the sampler uniform: unit 0 */
    code[3] = flags;
    code[4] = 0;            /* s, t (, r) in rows 0, 1 (, 2) */
    code[5] = cube ? 3 : 2; /* bias / LOD in row 2 (3), or dPdx 2..3, dPdy 4..5 (3..8) */
    uint32_t uniforms[1] = { 0 };
    /* the texture table: unit 0's entry for every target */
    pgl_texture table[PGL_TEX_TARGETS];
    memset(table, 0, sizeof table);
    table[flags & 3u] = *t;
    pgl_program p = { code, 2, NREGS, uniforms, 1, table, PGL_TEX_TARGETS };
    if (pgl_vm_validate(&p) != PGL_OK)
        return 0;
    int64_t budget = 10;
    return pgl_vm_run(&p, regs, n, &budget) == PGL_OK;
}

static void random_lanes(uint32_t *regs, const pgl_texture *t)
{
    int n = t->levels[0].width;
    for (int i = 0; i < NREGS * PGL_LANES; i++)
        regs[i] = float_bits((float)((int32_t)(rnd() % 4000) - 2000) / 500.0f);
    for (int q = 0; q < PGL_LANES; q += 4) {
        float s = (float)((int32_t)(rnd() % 4000) - 2000) / 1000.0f;
        float tt = (float)((int32_t)(rnd() % 4000) - 2000) / 1000.0f;
        float step = bits_float(0x3A800000u + (rnd() % 0x4000000u));  /* ~1e-3 .. 1e1 */
        for (int k = 0; k < 4; k++) {
            regs[q + k] = float_bits(coord(k & 1, s, step, n));
            regs[PGL_LANES + q + k] = float_bits(coord(k >> 1, tt, step, n));
            if (rnd() % 8 == 0)
                regs[2 * PGL_LANES + q + k] = float_bits(hostile());
        }
    }
}

/* A direction component of lane (i, j) of a quad: smooth around a base along two
 * steps, on a face edge or texel boundary (n: the face size), or hostile. */
static float cube_coord(int i, int j, float base, float si, float sj, int n)
{
    switch (rnd() % 10) {
    case 0: return hostile();
    case 1: return rnd() % 2 ? 1.0f : -1.0f;
    case 2: return (float)((int32_t)(rnd() % (uint32_t)(2 * n + 1)) - n) / (float)n;
    default: return base + si * (float)i + sj * (float)j;
    }
}

static void random_cube_lanes(uint32_t *regs, const pgl_texture *t)
{
    int n = t->levels[0].width;
    for (int i = 0; i < NREGS * PGL_LANES; i++)
        regs[i] = float_bits((float)((int32_t)(rnd() % 4000) - 2000) / 500.0f);
    for (int q = 0; q < PGL_LANES; q += 4) {
        float step = bits_float(0x3A800000u + (rnd() % 0x4000000u));  /* ~1e-3 .. 1e1 */
        for (int c = 0; c < 3; c++) {
            float base = (float)((int32_t)(rnd() % 4000) - 2000) / 1000.0f;
            float si = step * (float)((int32_t)(rnd() % 200) - 100) / 100.0f;
            float sj = step * (float)((int32_t)(rnd() % 200) - 100) / 100.0f;
            for (int k = 0; k < 4; k++)
                regs[(size_t)c * PGL_LANES + (size_t)(q + k)]
                    = float_bits(cube_coord(k & 1, k >> 1, base, si, sj, n));
        }
        for (int k = 0; k < 4; k++)
            if (rnd() % 8 == 0)
                regs[3 * PGL_LANES + q + k] = float_bits(hostile());
    }
}

/* Every byte value through the fast path's table: a 256 x 1 texture whose texel i is
 * (i, 255 - i, i ^ 0x5A, 255), NEAREST at each texel centre, must give exactly the
 * product i * (1.0f / 255.0f) (ES 3.0 §2.1.6.1's i / 255 as llvmpipe rounds it, and
 * as the general path computes it). */
static int check_bytes(void)
{
    uint8_t texels[256 * 4];
    for (int i = 0; i < 256; i++) {
        texels[4 * i] = (uint8_t)i;
        texels[4 * i + 1] = (uint8_t)(255 - i);
        texels[4 * i + 2] = (uint8_t)(i ^ 0x5A);
        texels[4 * i + 3] = 255;
    }
    pgl_texture t;
    memset(&t, 0, sizeof t);
    t.complete = 1;
    t.texel = PGL_TEXEL_UNORM8;
    t.nlevels = 1;
    t.levels[0] = (pgl_tex_level){ texels, sizeof texels, 256, 1, 1 };
    t.min_filter = t.mag_filter = 0x2600;
    t.wrap_s = t.wrap_t = 0x812F;
    t.max_lod = 1000.0f;
    static uint32_t regs[NREGS * PGL_LANES];
    for (int i0 = 0; i0 < 256; i0 += PGL_LANES) {
        for (int l = 0; l < PGL_LANES; l++) {
            regs[l] = float_bits(((float)(i0 + l) + 0.5f) / 256.0f);
            regs[PGL_LANES + l] = float_bits(0.5f);
        }
        if (!pgl_tex_fast_path(&t, PGL_TEX_2D) || !run(&t, regs, PGL_TEX_2D, PGL_LANES))
            return 0;
        for (int l = 0; l < PGL_LANES; l++)
            for (int k = 0; k < 4; k++) {
                volatile float byte = texels[4 * (i0 + l) + k], q = byte * (1.0f / 255.0f);
                if (regs[(size_t)(RES + k) * PGL_LANES + (size_t)l] != float_bits(q)) {
                    printf("byte %d of texel %d: %08x, not %08x\n", k, i0 + l,
                           regs[(size_t)(RES + k) * PGL_LANES + (size_t)l], float_bits(q));
                    return 0;
                }
            }
    }
    return 1;
}

int main(int argc, char **argv)
{
    if (!check_bytes())
        return 1;
    int cases = argc > 1 ? atoi(argv[1]) : 2000, fast_cases = 0, cube_cases = 0;
    long lanes = 0;
    static const uint32_t modes[] = { PGL_TEX_LOD_IMPLICIT, PGL_TEX_LOD_BIAS,
                                      PGL_TEX_LOD_EXPLICIT, PGL_TEX_LOD_GRAD };
    for (int c = 0; c < cases; c++) {
        void *blocks[PGL_MAX_TEXTURE_LEVELS];
        int nb = 0;
        pgl_texture fast, general;
        int cube = c % 2;
        make_texture(&fast, cube, blocks, &nb);
        general = fast;
        general.max_anisotropy = 1.5f;
        uint32_t flags = (cube ? PGL_TEX_CUBE : PGL_TEX_2D) | modes[rnd() % 4];
        /* a per-lane LOD with different min and mag image filters is llvmpipe's float
           path (aos_lod_ok): the general path then, for 2D (a cube filters in float
           anyway) */
        int linear_min = fast.min_filter == 0x2601 || fast.min_filter == 0x2701
                         || fast.min_filter == 0x2703;
        int expected = cube || (flags & PGL_TEX_LOD_MASK) == PGL_TEX_LOD_IMPLICIT
                       || linear_min == (fast.mag_filter == 0x2601);
        if (pgl_tex_fast_path(&fast, flags) != expected || pgl_tex_fast_path(&general, flags)) {
            printf("case %d: the fast path is not chosen as expected\n", c);
            return 1;
        }
        fast_cases += expected;
        cube_cases += cube;
        static uint32_t in[NREGS * PGL_LANES], a[NREGS * PGL_LANES], b[NREGS * PGL_LANES];
        if (cube)
            random_cube_lanes(in, &fast);
        else
            random_lanes(in, &fast);
        int n = rnd() % 2 ? PGL_LANES : 1 + (int)(rnd() % PGL_LANES);
        memcpy(a, in, sizeof in);
        memcpy(b, in, sizeof in);
        if (!run(&fast, a, flags, n) || !run(&general, b, flags, n)) {
            printf("case %d: the VM refused the program\n", c);
            return 1;
        }
        for (int l = 0; l < n; l++)
            for (int k = 0; k < 4; k++) {
                size_t i = (size_t)(RES + k) * PGL_LANES + (size_t)l;
                if (a[i] != b[i]) {
                    printf("case %d lane %d comp %d: fast %08x general %08x (s %08x t %08x "
                           "e %08x, min %x mag %x wrap %x %x, %d levels of %dx%d, mode %u)\n",
                           c, l, k, a[i], b[i], in[l], in[PGL_LANES + l],
                           in[2 * PGL_LANES + l], fast.min_filter, fast.mag_filter,
                           fast.wrap_s, fast.wrap_t, fast.nlevels, fast.levels[0].width,
                           fast.levels[0].height, flags);
                    return 1;
                }
            }
        /* the same lanes one quad per batch (lane 0..3 of a fresh register file) */
        for (int q = 0; q < n; q += 4) {
            int m = n - q < 4 ? n - q : 4;
            static uint32_t one[NREGS * PGL_LANES];
            memset(one, 0, sizeof one);
            for (int r = 0; r < NREGS; r++)
                memcpy(&one[(size_t)r * PGL_LANES], &in[(size_t)r * PGL_LANES + (size_t)q],
                       (size_t)m * sizeof(uint32_t));
            run(&fast, one, flags, m);
            for (int l = 0; l < m; l++)
                for (int k = 0; k < 4; k++)
                    if (one[(size_t)(RES + k) * PGL_LANES + (size_t)l]
                        != a[(size_t)(RES + k) * PGL_LANES + (size_t)(q + l)]) {
                        printf("case %d lane %d: a batch of %d lanes differs from one of %d\n",
                               c, q + l, m, n);
                        return 1;
                    }
        }
        lanes += n;
        for (int k = 0; k < nb; k++)
            free(blocks[k]);
    }
    printf("ok %d %ld %d %d\n", cases, lanes, fast_cases, cube_cases);
    return 0;
}
