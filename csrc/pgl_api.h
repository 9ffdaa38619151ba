/* pgl_api.h -- the whole cffi boundary between pygl (Python) and the C pipeline.
 *
 * Rules (DESIGN.md): no macros, no includes, every symbol prefixed pgl_.  cffi's cdef
 * reads this file verbatim; C files include it through pgl_internal.h, which includes
 * <stdint.h> first.  C keeps nothing between calls: every pointer here is owned by the
 * caller (Python) and valid for the duration of one call only.
 *
 * GL enum values (GL_LESS, GL_FUNC_ADD, GL_TRIANGLES, ...) travel as their real numbers;
 * csrc/pgl_gl.h names the ones C needs.
 */

/* ---------------------------------------------------------------- shader VM ISA --
 * Register file: nregs scalar rows x PGL_LANES lanes of 32-bit words (float, int32 or
 * uint32 bits; booleans are 0 or 0xFFFFFFFF so they double as lane masks).  Vectors are
 * scalarized by the compiler: a vec4 is four registers.
 *
 * Instruction: 8 uint32 words  [op, d, a, b, c, e, f, g]; fields not used are 0.
 * "r" = register index (< nregs, checked by pgl_vm_validate), "u" = uniform word index
 * (< nuniforms), "k" = immediate.  ALU ops run on every lane unconditionally (they are
 * total functions: no traps, no UB); only MOVM and STOREX honour a lane mask, so the
 * compiler writes variables through them inside divergent control flow.
 * Lanes are grouped in 2x2 quads for fragments: lane 4q+0 = (x,y), 4q+1 = (x+1,y),
 * 4q+2 = (x,y+1), 4q+3 = (x+1,y+1) -- DDX/DDY read within a quad.
 */
enum {
    PGL_LANES = 64,
    PGL_INSTR_WORDS = 8,
    PGL_MAX_ATTRIBS = 16,
    PGL_MAX_DRAW_BUFFERS = 8,
    PGL_MAX_VARYING_WORDS = 128
};

typedef enum {
    PGL_OP_END = 0,       /* stop */
    PGL_OP_MOV,           /* d=r  a=r                 d = a */
    PGL_OP_MOVM,          /* d=r  a=r  b=r(mask)      d = b ? a : d   (per lane) */
    PGL_OP_SEL,           /* d=r  a=r(cond) b=r c=r   d = a ? b : c */
    PGL_OP_CONST,         /* d=r  a=k                 d = k (bits) */
    PGL_OP_ULOAD,         /* d=r  a=u                 d = uniforms[a] */
    PGL_OP_ULOADX,        /* d=r  a=u(base) b=r(index, int32) c=k(count) e=k(stride)
                             d = uniforms[a + clamp(index,0,count-1)*stride] */
    PGL_OP_LOADX,         /* d=r  a=r(base) b=r(index) c=k(count) e=k(stride)
                             d = reg[a + clamp(index,0,count-1)*stride] */
    PGL_OP_STOREX,        /* d=r(base) a=r(index) b=k(count) c=k(stride) e=r(src) f=r(mask)
                             reg[d + clamp(index,0,count-1)*stride] = e where f */
    /* float32 arithmetic, IEEE, round to nearest, no contraction */
    PGL_OP_FADD, PGL_OP_FSUB, PGL_OP_FMUL, PGL_OP_FDIV,      /* d a b */
    PGL_OP_FMIN, PGL_OP_FMAX,                                 /* d a b */
    PGL_OP_FMOD,          /* d a b: a - b*floor(a/b), each step rounded to float32 */
    PGL_OP_FPOW,          /* d a b */
    PGL_OP_FATAN2,        /* d a=y b=x */
    PGL_OP_FSTEP,         /* d a=edge b=x: x < edge ? 0 : 1 */
    PGL_OP_FNEG, PGL_OP_FABS, PGL_OP_FSIGN,                   /* d a */
    PGL_OP_FFLOOR, PGL_OP_FCEIL, PGL_OP_FTRUNC, PGL_OP_FFRACT,
    PGL_OP_FROUND,        /* d a: round half to even (what Mesa lowers round() to) */
    PGL_OP_FSQRT, PGL_OP_FRSQ,
    PGL_OP_FEXP, PGL_OP_FEXP2, PGL_OP_FLOG, PGL_OP_FLOG2,
    PGL_OP_FSIN, PGL_OP_FCOS, PGL_OP_FTAN, PGL_OP_FASIN, PGL_OP_FACOS, PGL_OP_FATAN,
    PGL_OP_FSINH, PGL_OP_FCOSH, PGL_OP_FTANH, PGL_OP_FASINH, PGL_OP_FACOSH, PGL_OP_FATANH,
    PGL_OP_FISNAN, PGL_OP_FISINF,                             /* d a -> bool */
    PGL_OP_FEQ, PGL_OP_FNE, PGL_OP_FLT, PGL_OP_FLE,           /* d a b -> bool */
    /* int32 / uint32, two's complement wrap-around */
    PGL_OP_IADD, PGL_OP_ISUB, PGL_OP_IMUL,                    /* d a b */
    PGL_OP_IDIV, PGL_OP_IMOD,   /* d a b: b==0 -> -1 / a ; INT_MIN/-1 -> INT_MIN, 0 */
    PGL_OP_UDIV, PGL_OP_UMOD,   /* d a b: b==0 -> 0xFFFFFFFF / a */
    PGL_OP_IMIN, PGL_OP_IMAX, PGL_OP_UMIN, PGL_OP_UMAX,       /* d a b */
    PGL_OP_INEG, PGL_OP_IABS, PGL_OP_ISIGN,                   /* d a */
    PGL_OP_IEQ, PGL_OP_INE, PGL_OP_ILT, PGL_OP_ILE, PGL_OP_ULT, PGL_OP_ULE, /* -> bool */
    PGL_OP_AND, PGL_OP_OR, PGL_OP_XOR, PGL_OP_NOT,            /* bitwise; NOT: d a */
    PGL_OP_SHL, PGL_OP_ISHR, PGL_OP_USHR,                     /* d a b: shift by b & 31 */
    /* conversions (bit reinterpretation is MOV) */
    PGL_OP_I2F, PGL_OP_U2F,   /* d a */
    PGL_OP_F2I, PGL_OP_F2U,   /* d a: truncate toward zero, saturating; NaN -> 0 */
    /* fragment derivatives, fine (per row / per column of the 2x2 quad) */
    PGL_OP_DDX, PGL_OP_DDY,   /* d a */
    /* control flow: targets are instruction indices */
    PGL_OP_JMP,           /* a=k(target) */
    PGL_OP_JNONE,         /* a=r b=k(target): jump if no lane of a is nonzero */
    PGL_OP_JANY,          /* a=r b=k(target): jump if any lane of a is nonzero; a loop's
                             back edge: each taken jump spends one unit of the budget */
    /* texture lookups (csrc/pgl_texture.c).  a=u: the sampler uniform word, whose value
       is a texture unit; b=k: pgl_tex_target | PGL_TEX_* flags.  The texture is
       pgl_program.textures[unit * PGL_TEX_TARGETS + target]; a unit outside the table
       samples as incomplete.  Results go to d..d+3 (float bits; int/uint bits for
       integer textures; textureSize: d..d+2 as int32). */
    PGL_OP_TEX,           /* d=r a=u b=k c=r(first coordinate) e=r(bias / lod / first of
                             the dPdx then dPdy registers, per the LOD mode of b)
                             f=k(offsets: 3 signed bytes, s in bits 0-7, t 8-15, r 16-23)
                             Coordinates: s,t (2D), s,t,r (cube, 3D), s,t,layer (array),
                             then the depth reference for PGL_TEX_SHADOW. */
    PGL_OP_TEXFETCH,      /* d=r a=u b=k c=r(first int coordinate: x,y[,z|layer])
                             e=r(int lod) f=k(offsets as TEX) -- texelFetch */
    PGL_OP_TEXSIZE,       /* d=r a=u b=k c=r(int lod) -- textureSize */
    PGL_OP_COUNT
} pgl_opcode;

/* ---------------------------------------------------------------- textures -------- */
typedef enum {
    PGL_TEX_2D = 0, PGL_TEX_CUBE = 1, PGL_TEX_3D = 2, PGL_TEX_2D_ARRAY = 3,
    PGL_TEX_TARGETS = 4,
    /* flags of a TEX instruction's b field, above the target */
    PGL_TEX_LOD_IMPLICIT = 0 << 2,  /* LOD from the quad's derivatives */
    PGL_TEX_LOD_BIAS = 1 << 2,      /* implicit LOD + e */
    PGL_TEX_LOD_EXPLICIT = 2 << 2,  /* LOD = e */
    PGL_TEX_LOD_GRAD = 3 << 2,      /* LOD from dPdx = e.., dPdy = e+n.. (n: 2, or 3 for
                                       cube and 3D) */
    PGL_TEX_LOD_MASK = 3 << 2,
    PGL_TEX_SHADOW = 1 << 4,        /* the coordinate after the last is D_ref */
    PGL_TEX_OFFSET = 1 << 5,        /* f holds texel offsets */
    PGL_TEX_INTEGER = 1 << 6        /* an integer sampler: an incomplete texture gives
                                       the integers (0, 0, 0, 1) */
} pgl_tex_target;

/* Storage class of a texture's texels after upload (Python decodes every format into
 * one of these; see csrc/pgl_texture.c for why). */
typedef enum {
    PGL_TEXEL_UNORM8 = 0,   /* 4 x uint8 RGBA per texel (8-bit unorm formats only) */
    PGL_TEXEL_FLOAT32 = 1,  /* 4 x float32 RGBA per texel (all other float formats) */
    PGL_TEXEL_INT32 = 2,    /* 4 x int32 */
    PGL_TEXEL_UINT32 = 3    /* 4 x uint32 */
} pgl_texel_class;

enum {
    PGL_MAX_TEXTURE_LEVELS = 15,      /* 16384 = 2^14: levels 0..14 */
    PGL_MAX_TEXTURE_LOD_BIAS = 16     /* a shader's bias is clamped to +-this (ES 3.0
                                         §3.8.10.4); getParameter reports it */
};

/* One mip level: depth images (cube: the 6 faces +X,-X,+Y,-Y,+Z,-Z; array: the layers)
 * of height rows of width texels; texel (x,y,z) at ((z*height + y)*width + x) texels. */
typedef struct {
    const uint8_t *data;
    int64_t size;              /* bytes readable at data; reads past it yield 0 */
    int32_t width, height, depth;
} pgl_tex_level;

/* A texture as one sampler unit sees it: the levels base..q (levels[0] is the base
 * level, ES 3.0 §3.8.10.4) and the sampling state of the texture or of the sampler
 * object bound to the unit.  An unused entry is all zeros (incomplete, no levels). */
typedef struct {
    int32_t complete;          /* 0: lookups give (0,0,0,1) (ES 3.0 §3.8.13) */
    int32_t texel;             /* pgl_texel_class */
    int32_t nlevels;           /* 0..PGL_MAX_TEXTURE_LEVELS */
    pgl_tex_level levels[15];  /* PGL_MAX_TEXTURE_LEVELS */
    int32_t min_filter, mag_filter;      /* GL enums */
    int32_t wrap_s, wrap_t, wrap_r;      /* GL enums */
    float min_lod, max_lod;
    int32_t compare_mode, compare_func;  /* GL enums */
    int32_t depth_clamp;       /* fixed-point depth format: D_ref clamped to [0, 1] */
    float max_anisotropy;      /* EXT_texture_filter_anisotropic; <= 1: isotropic */
} pgl_texture;

typedef struct {
    const uint32_t *code;     /* ncode * PGL_INSTR_WORDS words */
    int32_t ncode;            /* instructions */
    int32_t nregs;            /* scalar registers */
    const uint32_t *uniforms; /* the program's uniform words (shared by both stages) */
    int32_t nuniforms;
    const pgl_texture *textures;  /* ntextures entries, unit * PGL_TEX_TARGETS + target */
    int32_t ntextures;
} pgl_program;

typedef enum {
    PGL_OK = 0,
    PGL_ERR_INVALID_PROGRAM = 1,  /* pgl_vm_validate found an out-of-range operand */
    PGL_ERR_LOOP_BUDGET = 2,      /* a shader loop ran past the budget: context lost */
    PGL_ERR_OUT_OF_MEMORY = 3
} pgl_status;

/* Checks every operand of every instruction against nregs/nuniforms/ncode.
 * Returns PGL_OK or PGL_ERR_INVALID_PROGRAM; the pipeline runs only validated code. */
int32_t pgl_vm_validate(const pgl_program *p);

/* Runs p over nlanes (1..PGL_LANES) lanes of regs (nregs rows of PGL_LANES words).
 * *budget is decremented per taken JANY; at 0 it returns PGL_ERR_LOOP_BUDGET. */
int32_t pgl_vm_run(const pgl_program *p, uint32_t *regs, int32_t nlanes, int64_t *budget);

/* ---------------------------------------------------------------- surfaces -------- */
/* Storage of one sample (a render target's elements, what the pipeline reads and
 * writes).  The color storages are the texture texel classes (pgl_texel_class), so a
 * single-sampled texture image is rendered into in place. */
typedef enum {
    PGL_FMT_NONE = 0,
    PGL_FMT_RGBA8 = 1,    /* 4 x uint8: unorm formats of at most 8 bits per channel */
    PGL_FMT_D24 = 2,      /* uint32, depth in [0, 2^24-1] */
    PGL_FMT_S8 = 3,       /* uint8 */
    PGL_FMT_RGBA32F = 4,  /* 4 x float32: float formats, sRGB (linear values), RGB10_A2 */
    PGL_FMT_RGBA32I = 5,  /* 4 x int32: signed integer formats */
    PGL_FMT_RGBA32UI = 6, /* 4 x uint32: unsigned integer formats */
    PGL_FMT_D16 = 7,      /* uint32, depth in [0, 2^16-1] */
    PGL_FMT_D32F = 8      /* uint32 holding the float32 bits of a depth in [0, 1] (so it
                             orders like the float) */
} pgl_format;

/* How a color surface's channels encode the internal format (what a write must
 * round to, what blending reads).  bits[c] is per channel; absent channels (bit c of
 * `absent`) belong to no channel of the format: never written, they keep the value
 * the owner stored (G, B = 0 and A = 1 of ES 3.0 table 3.24). */
typedef enum {
    PGL_ENC_DEFAULT = 0,  /* the storage's own type: unorm8, float32, int32, uint32 */
    PGL_ENC_UNORM = 1,    /* RGBA8: k / (2^bits - 1) with bits <= 8 stored as the 8-bit
                             widening of k by bit replication (k << 3 | k >> 2 for 5
                             bits: how Mesa's sampler and readPixels read it)
                             (RGBA4, RGB5_A1, RGB565); RGBA32F: the float32 of
                             k / (2^bits - 1) (RGB10_A2) */
    PGL_ENC_SRGB = 2,     /* RGBA32F: RGB are the linear values of 8-bit sRGB codes
                             (ES 3.0 eq. 3.24), A unorm8 (SRGB8_ALPHA8) */
    PGL_ENC_FLOAT = 3,    /* RGBA32F: each channel rounded to bits = 32, 16 (half), 11 or
                             10 (the unsigned floats of R11F_G11F_B10F) */
    PGL_ENC_INT = 4       /* RGBA32I / RGBA32UI: each channel kept to bits = 8, 16, 32 (or
                             10, 2 for RGB10_A2UI); out-of-range values are converted as
                             llvmpipe converts them (pgl_blend.c says how) */
} pgl_encoding;

/* Origin bottom-left (GL window coordinates).  Multisampled surfaces keep the samples
 * of one pixel together: sample s of pixel (x,y) is element (y*width + x)*samples + s.
 * A zeroed encoding/bits/absent is the storage's own type with every channel. */
typedef struct {
    uint8_t *data;
    int32_t width, height;
    int32_t samples;          /* 1, 2, 4, 8 or 16 */
    int32_t format;           /* pgl_format */
    int32_t encoding;         /* pgl_encoding (color formats) */
    int32_t bits[4];          /* per channel, as the encoding says; 0: the storage's */
    int32_t absent;           /* bit c set: the format has no channel c */
} pgl_surface;

/* ---------------------------------------------------------------- draw state ------ */
typedef enum {
    PGL_INTERP_SMOOTH = 0,    /* perspective-correct at the pixel centre */
    PGL_INTERP_FLAT = 1,      /* the provoking vertex's bits, copied */
    PGL_INTERP_CENTROID = 2   /* perspective-correct at a point covered by the primitive
                                 (ES 3.0 §3.6.1), the centre when every sample is */
} pgl_interp;

typedef struct {
    int32_t enabled;          /* from the bound buffer; else `constant` is used */
    int32_t type;             /* GL enum: GL_FLOAT, GL_BYTE, ..., GL_INT_2_10_10_10_REV */
    int32_t size;             /* components 1..4 */
    int32_t normalized;
    int32_t integer;          /* vertexAttribIPointer: integers stay integer bits */
    int32_t stride;           /* effective stride in bytes (never 0 here) */
    int64_t offset;
    int32_t divisor;
    const uint8_t *data;      /* the buffer's bytes; reads past data_size yield 0 */
    int64_t data_size;
    uint32_t constant[4];     /* current generic value, bits (float or int) */
    int32_t reg;              /* first of 4 VS registers, -1 when the VS does not read it */
} pgl_attrib;

typedef struct {
    int32_t func;             /* GL enum */
    int32_t ref;
    uint32_t value_mask, write_mask;
    int32_t sfail, dpfail, dppass;   /* GL enums */
} pgl_stencil_face;

typedef enum {
    PGL_STAGE_VERTEX_FETCH = 1 << 0,
    PGL_STAGE_VERTEX_SHADER = 1 << 1,
    PGL_STAGE_PRIMITIVE_RESTART = 1 << 2,
    PGL_STAGE_CLIP = 1 << 3,         /* some primitive needed clipping */
    PGL_STAGE_CULL = 1 << 4,
    PGL_STAGE_RASTER = 1 << 5,
    PGL_STAGE_INTERPOLATE = 1 << 6,  /* at least one varying interpolated */
    PGL_STAGE_SCISSOR = 1 << 7,
    PGL_STAGE_STENCIL = 1 << 8,
    PGL_STAGE_EARLY_DEPTH = 1 << 9,
    PGL_STAGE_FRAGMENT_SHADER = 1 << 10,
    PGL_STAGE_LATE_DEPTH = 1 << 11,
    PGL_STAGE_BLEND = 1 << 12,
    PGL_STAGE_COLOR_MASK = 1 << 13,
    PGL_STAGE_WRITE = 1 << 14,
    PGL_STAGE_MULTISAMPLE = 1 << 15,
    PGL_STAGE_POLYGON_OFFSET = 1 << 16,
    PGL_STAGE_SAMPLE_COVERAGE = 1 << 17,
    PGL_STAGE_ALPHA_TO_COVERAGE = 1 << 18,
    PGL_STAGE_DITHER = 1 << 19
} pgl_stage;

/* What one draw did.  Counters count work actually done, so a skipped stage shows 0. */
typedef struct {
    uint32_t stages;                 /* pgl_stage bits of the stages that ran */
    int64_t vertices_fetched;
    int64_t vertices_shaded;
    int64_t primitives_assembled;
    int64_t primitives_clipped;      /* primitives that crossed a clip plane */
    int64_t primitives_after_clip;   /* primitives (triangles after fan-out) sent on */
    int64_t primitives_culled;       /* back/front culled or zero area */
    int64_t primitives_rasterized;
    int64_t fragments_rasterized;    /* pixels with at least one covered sample */
    int64_t fragments_scissored;     /* killed by scissor: 0 while the back end scissors by
                                        clipping the rasterized area (it does today) */
    int64_t fragments_stencil_failed;
    int64_t fragments_depth_failed;
    int64_t fragments_shaded;        /* lanes the FS ran for, helpers excluded */
    int64_t helper_lanes;
    int64_t fragments_discarded;
    int64_t fragments_blended;
    int64_t samples_written;
} pgl_stats;

typedef struct {
    /* vertex stage */
    pgl_program vs;
    pgl_attrib attribs[16];          /* PGL_MAX_ATTRIBS */
    int32_t vertex_id_reg, instance_id_reg;   /* -1 when unused */
    int32_t position_reg;            /* first of 4 */
    int32_t point_size_reg;          /* -1: size 1 */
    int32_t nvarying;                /* scalar varying words passed VS -> FS */
    const int32_t *vs_varying_regs;  /* nvarying: VS register of each word */
    const int32_t *fs_varying_regs;  /* nvarying: FS register it lands in */
    const int32_t *varying_interp;   /* nvarying: pgl_interp of each word */

    /* fragment stage */
    pgl_program fs;
    int32_t frag_coord_reg;          /* first of 4, -1 unused */
    int32_t front_facing_reg, point_coord_reg;   /* -1 unused; point coord first of 2 */
    int32_t frag_depth_reg;          /* -1: depth not written by the shader */
    int32_t discard_reg;             /* -1: the shader never discards; else kill mask */
    int32_t color_regs[8];           /* per draw buffer: first of 4 FS registers, -1 none */

    /* primitives */
    int32_t mode;                    /* GL_POINTS ... GL_TRIANGLE_FAN */
    int32_t first, count, instance_count;
    int32_t index_size;              /* 0 (drawArrays), 1, 2 or 4 */
    const uint8_t *indices;          /* already offset to the first index */
    int64_t indices_size;            /* bytes readable at indices */

    /* rasterization */
    int32_t viewport[4];             /* x, y, width, height */
    float depth_range[2];            /* near, far, clamped to [0,1] */
    int32_t cull_enable, cull_face, front_face;   /* GL enums */
    int32_t polygon_offset_enable;
    float polygon_offset_factor, polygon_offset_units;
    float line_width;
    int32_t scissor_enable;
    int32_t scissor[4];

    /* per-fragment operations */
    int32_t depth_test, depth_func, depth_mask;
    int32_t stencil_test;
    pgl_stencil_face stencil_face[2];  /* [0] front, [1] back */
    int32_t blend_enable;
    int32_t blend_eq_rgb, blend_eq_alpha;
    int32_t blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha;
    float blend_color[4];
    int32_t color_mask[4];
    int32_t sample_coverage_enable, sample_coverage_invert;
    float sample_coverage_value;
    int32_t alpha_to_coverage;
    int32_t dither;
    int32_t rasterizer_discard;

    /* framebuffer: all surfaces share width, height and samples */
    pgl_surface color[8];            /* per draw buffer; format NONE = not written */
    pgl_surface depth;               /* format NONE = no depth buffer */
    pgl_surface stencil;             /* format NONE = no stencil buffer */

    int64_t loop_budget;             /* back edges allowed per shader batch */
    int32_t threads;                 /* threads the draw may use (1 .. 32; more are
                                        clamped); 0: PYGL_THREADS, else the online CPU
                                        count capped at 8, looked up by C */
    pgl_stats stats;                 /* out */
} pgl_draw;

/* Runs one draw.  Returns a pgl_status; the stats are filled in either way. */
int32_t pgl_draw_run(pgl_draw *d);

typedef struct {
    pgl_surface color[8];
    int32_t color_mask[4];
    float color_value[4];            /* unorm and float surfaces: converted per format */
    uint32_t color_bits[4];          /* integer surfaces: the int32 / uint32 bits */
    pgl_surface depth;               /* format NONE = not cleared */
    float depth_value;               /* clamped to [0,1] */
    pgl_surface stencil;             /* format NONE = not cleared */
    int32_t stencil_value;
    uint32_t stencil_write_mask;
    int32_t scissor_enable;
    int32_t scissor[4];
} pgl_clear_args;

void pgl_clear(const pgl_clear_args *c);

/* Reads the rectangle [x, x+w) x [y, y+h) of s into out, bottom row first, one
 * element of the surface's storage per pixel (4 x uint8, 4 x float32, 4 x int32,
 * 4 x uint32, uint32 depth or uint8 stencil; rows out_row_bytes apart).  Multisampled
 * surfaces are resolved: RGBA8 by the box filter as llvmpipe computes it (the float
 * mean of k/255, converted back like a write), RGBA32F by the float mean, each then converted back to the surface's encoding
 * (a resolved RGB565 or half value is one the format holds); every other storage by
 * taking sample 0 (ES 3.0 §4.3.3
 * leaves integer, depth and stencil resolves to one sample).  Pixels outside the
 * surface are left untouched in out. */
void pgl_resolve(const pgl_surface *s, int32_t x, int32_t y, int32_t w, int32_t h,
                 uint8_t *out, int64_t out_row_bytes);

const char *pgl_version(void);
