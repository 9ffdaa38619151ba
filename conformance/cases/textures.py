"""Texture sampling (ES 3.0 3.8.10-3.8.16, GLSL ES 3.00 8.8): filters, wraps, mipmap
LOD selection and clamping, cube maps, 3D and 2D array textures, shadow compare,
texelFetch / textureSize / textureOffset / Grad / Proj / Lod, sampler objects, GLSL
1.00 lookups, several texture units, incomplete textures.

Exact wherever a pixel is one texel (NEAREST at texel interiors, texelFetch, compare
results).  LINEAR filtering and mipmap blending: tolerance 1/255 where the result
depends on the last bits of an interpolated coordinate: llvmpipe filters 8-bit unorm
textures with 8-bit sub-texel weights and an 8-bit LOD fraction, cube maps and
MIRRORED_REPEAT with float weights (pygl reproduces both, csrc/pgl_texture.c), so a
coordinate one ulp apart can round a weight the other way.  Fed llvmpipe's own
interpolated coordinates (each pixel's v_uv read back from Mesa and fetched from a
float texture), pygl's sampler gives Mesa's image on every case below; what is left is
the varying interpolation (_INTERP) and one cube corner rule (_CUBE_SIMD).
"""
import numpy as np

from .util import (program, register, texture, tex_params, draw_uv, uniforms, attribute,
                   f32, VS_TEX, rng)

_LINEAR = ("LINEAR filtering / mip blending: llvmpipe's 8-bit weights and float "
           "weights rounding in the last bits, within 1/255 (module doc)")
_INTERP = ("the sampler equals llvmpipe's given llvmpipe's coordinates (module doc); the "
           "interpolated v_uv differ from Mesa's in the last bits (varying "
           "interpolation, not the sampler), which moves an 8-bit weight or LOD fraction "
           "by one step at a few pixels, within 1/255")
_CUBE_SIMD = ("llvmpipe filters a whole 8-lane vector with its corner formula (weights, "
              "separate multiply-adds) as soon as one lane's footprint has a cube corner "
              "(lp_build_sample_image_linear: `if (have_corners ...)` over the vector); "
              "pygl decides per lane (it cannot know llvmpipe's lane groups), so a pixel "
              "next to a corner footprint may round the other way, within 1/255 (1 pixel "
              "at 3 of 5 seeds)")
_GEN_MIP = ("generateMipmap's filter is implementation-defined (ES 3.0 3.8.11, a box "
            "filter recommended): a 2x2 average rounded either way, within 1/255")

_FS_2D = """#version 300 es
precision highp float;
uniform highp sampler2D u_tex;
in vec2 v_uv;
out vec4 o;
void main() { o = texture(u_tex, v_uv); }
"""


def _fs(body, sampler="sampler2D", extra=""):
    """A fragment shader with `uniform <sampler> u_tex`, v_uv and `o`, running body."""
    return f"""#version 300 es
precision highp float;
precision highp int;
uniform highp {sampler} u_tex;
{extra}
in vec2 v_uv;
out vec4 o;
void main() {{ {body} }}
"""


def _rgba8(r, w, h, d=1):
    """Seeded random opaque-ish RGBA8 texels, flat."""
    return r.integers(0, 256, w * h * d * 4).astype(np.uint8)


def _tex_rgba8(gl, w=4, h=4, filters=None, wraps=None, unit=0):
    return texture(gl, gl.TEXTURE_2D, gl.RGBA8, w, h, gl.RGBA, gl.UNSIGNED_BYTE,
                   _rgba8(rng(), w, h), filters=filters, wraps=wraps, unit=unit)


def _draw(gl, fs, uv=(1, 1, 0, 0), viewport=None, **values):
    prog = program(gl, VS_TEX, fs)
    uniforms(gl, prog, **values)
    draw_uv(gl, prog, uv, viewport)
    return prog


# -- filters ---------------------------------------------------------------------------

def _filter_case(min_f, mag_f, scale):
    """A 4x4 (magnified: 32 px show 4 texels) or 32x32 (minified 2x, 4x) texture."""
    def fn(gl, canvas):
        size = 4 if scale < 1 else 32
        _tex_rgba8(gl, size, size, (getattr(gl, min_f), getattr(gl, mag_f)))
        _draw(gl, _FS_2D, (scale * 32 / size, scale * 32 / size, 0.01, 0.02), u_tex=0)
    return fn


for _min, _mag, _scale, _tol in [("NEAREST", "NEAREST", 0.5, 0), ("NEAREST", "LINEAR", 0.5, 1),
                                 ("LINEAR", "NEAREST", 0.5, 0), ("NEAREST", "LINEAR", 2, 0),
                                 ("LINEAR", "NEAREST", 2, 1), ("LINEAR", "LINEAR", 4, 1),
                                 ("NEAREST", "NEAREST", 3, 0)]:
    register(f"texture_filter_min_{_min.lower()}_mag_{_mag.lower()}_x{_scale:g}",
             _filter_case(_min, _mag, _scale), seeded=True, tol=_tol,
             why=_LINEAR if _tol else "")

# a mip chain of distinct colours, each level a checker of the colour and half of it
_LEVEL_COLORS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255),
                 (0, 255, 255), (255, 255, 255)]


def mip_chain(gl, target=None, size=64, levels=7, unit=0):
    """TEXTURE_2D (or each face of a cube) of size x size with `levels` levels."""
    target = target or gl.TEXTURE_2D
    gl.activeTexture(gl.TEXTURE0 + unit)
    tex = gl.createTexture()
    gl.bindTexture(target, tex)
    faces = [gl.TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)] \
        if target == gl.TEXTURE_CUBE_MAP else [target]
    for level in range(levels):
        n = max(size >> level, 1)
        c = np.array(_LEVEL_COLORS[level % 7] + (255,), np.uint8)
        img = np.empty((n, n, 4), np.uint8)
        img[...] = c
        checker = (np.add.outer(np.arange(n), np.arange(n)) & 1).astype(bool)
        img[checker, :3] //= 2
        for face in faces:
            gl.texImage2D(face, level, gl.RGBA8, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                          img.reshape(-1))
    return tex


# eight strips of 8 x 16 pixels at these texels per pixel (isotropic) over a 64^2 texture
_SCALES = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 12.0)


def _strips(gl, prog, scales=_SCALES, size=64, offset=0.003):
    for i, k in enumerate(scales):
        draw_uv(gl, prog, (k * 8 / size, k * 16 / size, offset + i * 0.1, offset),
                viewport=(8 * i, 0, 8, 16))


def _mip_filter_case(min_f, mag_f="NEAREST"):
    def fn(gl, canvas):
        mip_chain(gl)
        tex_params(gl, gl.TEXTURE_2D, (getattr(gl, min_f), getattr(gl, mag_f)))
        prog = program(gl, VS_TEX, _FS_2D)
        uniforms(gl, prog, u_tex=0)
        _strips(gl, prog)
    return fn


_VS_PLANE = """#version 300 es
in vec4 a_pos;
in vec2 a_uv;
out vec2 v_uv;
void main() { v_uv = a_uv; gl_Position = a_pos; }
"""


def _plane_case(min_f, wrap="REPEAT"):
    """A plane receding in perspective (w 1 at the bottom, 6 at the top), the texture
    repeated: every LOD from magnification to the last level."""
    def fn(gl, canvas):
        mip_chain(gl)
        tex_params(gl, gl.TEXTURE_2D, (getattr(gl, min_f), gl.LINEAR),
                   (getattr(gl, wrap), getattr(gl, wrap)))
        prog = program(gl, _VS_PLANE, _FS_2D)
        uniforms(gl, prog, u_tex=0)
        w = 6.0
        attribute(gl, prog, "a_pos", f32([-1, -1, 0, 1, 1, -1, 0, 1, -1, w, 0, w,
                                          1, w, 0, w]), 4)
        attribute(gl, prog, "a_uv", f32([0, 0, 0.75, 0, 0, 3, 0.75, 3]), 2)
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    return fn


for _f in ("NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR",
           "LINEAR_MIPMAP_LINEAR"):
    _t = 0 if _f == "NEAREST_MIPMAP_NEAREST" else 1
    register(f"texture_mip_{_f.lower()}_scales", _mip_filter_case(_f), size=(64, 16),
             tol=_t, why=_INTERP if _t else "")
    register(f"texture_mip_{_f.lower()}_perspective_plane", _plane_case(_f),
             size=(64, 64), tol=1, why=_INTERP)
register("texture_mip_linear_mipmap_linear_plane_mirrored", _plane_case(
    "LINEAR_MIPMAP_LINEAR", "MIRRORED_REPEAT"), size=(64, 64), tol=1, why=_INTERP)
register("texture_mip_min_linear_ignores_levels", _mip_filter_case("LINEAR", "LINEAR"),
         size=(64, 16), tol=1, why=_LINEAR)

# -- wraps ---------------------------------------------------------------------------

_WRAPS = ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT")


def _wrap_case(ws, wt, filt):
    def fn(gl, canvas):
        f = getattr(gl, filt)
        _tex_rgba8(gl, 4, 4, (f, f), (getattr(gl, ws), getattr(gl, wt)))
        _draw(gl, _FS_2D, (4, 4, -1.5, -1.5), u_tex=0)   # uv -1.5 .. 2.5
    return fn


for _s in _WRAPS:
    for _t in _WRAPS:
        register(f"texture_wrap_s_{_s.lower()}_t_{_t.lower()}", _wrap_case(_s, _t, "NEAREST"),
                 seeded=True)
    # MIRRORED_REPEAT: llvmpipe's mirror math and fused lerps, exact (csrc/pgl_texture.c)
    _exact = _s == "MIRRORED_REPEAT"
    register(f"texture_wrap_{_s.lower()}_linear", _wrap_case(_s, _s, "LINEAR"),
             seeded=True, tol=0 if _exact else 1, why="" if _exact else _LINEAR)

_FS_3D_SLICES = _fs("o = texture(u_tex, vec3(v_uv, u_r));", "sampler3D", "uniform float u_r;")


def _wrap_r_case(wrap, filt="NEAREST"):
    """A 4x4x4 texture, r from -1.4 to 2.4 in eight strips."""
    def fn(gl, canvas):
        f = getattr(gl, filt)
        texture(gl, gl.TEXTURE_3D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
                _rgba8(rng(), 4, 4, 4), depth=4, filters=(f, f),
                wraps=(gl.REPEAT, gl.REPEAT, getattr(gl, wrap)))
        prog = program(gl, VS_TEX, _FS_3D_SLICES)
        uniforms(gl, prog, u_tex=0)
        for i in range(8):
            uniforms(gl, prog, u_r=-1.4 + 0.51 * i)
            draw_uv(gl, prog, viewport=(4 * i, 0, 4, 32))
    return fn


for _w in _WRAPS:
    register(f"texture_wrap_r_{_w.lower()}_3d", _wrap_r_case(_w), seeded=True)
register("texture_3d_linear_between_slices", _wrap_r_case("CLAMP_TO_EDGE", "LINEAR"),
         seeded=True, tol=1, why=_LINEAR)

# -- LOD -------------------------------------------------------------------------------

_FS_LOD = _fs("o = textureLod(u_tex, v_uv, u_lod);", extra="uniform float u_lod;")
_FS_BIAS = _fs("o = texture(u_tex, v_uv, u_bias);", extra="uniform float u_bias;")


def _lod_values_case(fs, name, values, min_f):
    """Eight strips at 1 texel per pixel, each with its own u_<name> value."""
    def fn(gl, canvas):
        mip_chain(gl)
        tex_params(gl, gl.TEXTURE_2D, (getattr(gl, min_f), gl.NEAREST))
        prog = program(gl, VS_TEX, fs)
        uniforms(gl, prog, u_tex=0)
        for i, v in enumerate(values):
            uniforms(gl, prog, **{name: float(v)})
            draw_uv(gl, prog, (8 / 64, 16 / 64, 0.003 + i * 0.1, 0.003), (8 * i, 0, 8, 16))
    return fn


register("texture_lod_texturelod_levels", _lod_values_case(
    _FS_LOD, "u_lod", [0, 1, 2, 3, 4, 5, 6, 9], "NEAREST_MIPMAP_NEAREST"), size=(64, 16))
register("texture_lod_texturelod_fractions", _lod_values_case(
    _FS_LOD, "u_lod", [-1, 0.25, 0.5, 1.75, 2.5, 3.125, 4.9, 5.5], "LINEAR_MIPMAP_LINEAR"),
    size=(64, 16))
register("texture_lod_bias", _lod_values_case(
    _FS_BIAS, "u_bias", [-2, 0, 1, 2, 3, 4, 5, 8], "NEAREST_MIPMAP_NEAREST"), size=(64, 16))
register("texture_lod_bias_fractional", _lod_values_case(
    _FS_BIAS, "u_bias", [0.3, 0.7, 1.2, 1.6, 2.4, 2.8, 3.5, 4.1], "LINEAR_MIPMAP_LINEAR"),
    size=(64, 16))


def _lod_params_case(min_f, **params):
    def fn(gl, canvas):
        mip_chain(gl)
        tex_params(gl, gl.TEXTURE_2D, (getattr(gl, min_f), gl.NEAREST), **params)
        prog = program(gl, VS_TEX, _FS_2D)
        uniforms(gl, prog, u_tex=0)
        _strips(gl, prog, size=64 >> params.get("base_level", 0))
    return fn


register("texture_lod_base_level_2", _lod_params_case("NEAREST_MIPMAP_NEAREST", base_level=2),
         size=(64, 16))
register("texture_lod_base_1_max_level_3", _lod_params_case(
    "NEAREST_MIPMAP_NEAREST", base_level=1, max_level=3), size=(64, 16))
register("texture_lod_max_level_0_complete", _lod_params_case(
    "LINEAR_MIPMAP_LINEAR", max_level=0), size=(64, 16), tol=1, why=_LINEAR)
register("texture_lod_min_max_lod", _lod_params_case(
    "NEAREST_MIPMAP_NEAREST", min_lod=1.0, max_lod=3.0), size=(64, 16))
register("texture_lod_fractional_min_lod", _lod_params_case(
    "LINEAR_MIPMAP_LINEAR", min_lod=1.5, max_lod=2.25), size=(64, 16), tol=1, why=_LINEAR)


def _generate_mipmap_case(w, h, min_f="NEAREST_MIPMAP_NEAREST", levels=8):
    """Levels 0 .. levels-1 of a generated chain in 8-pixel strips.  A level halving an
    odd size filters 3 texels into 1 by an implementation's own choice (llvmpipe and
    pygl differ by up to 30/255), so the NPOT case stops before such a level."""
    def fn(gl, canvas):
        _tex_rgba8(gl, w, h, (getattr(gl, min_f), gl.NEAREST))
        gl.generateMipmap(gl.TEXTURE_2D)
        prog = program(gl, VS_TEX, _FS_LOD)
        uniforms(gl, prog, u_tex=0)
        for i in range(levels):
            uniforms(gl, prog, u_lod=float(i))
            draw_uv(gl, prog, (1, 1, 0.001, 0.001), (8 * i, 0, 8, 16))
    return fn


register("texture_generate_mipmap_pot", _generate_mipmap_case(16, 16), size=(64, 16),
         seeded=True, tol=1, why=_GEN_MIP)
register("texture_generate_mipmap_npot", _generate_mipmap_case(12, 10, levels=2),
         size=(16, 16),
         seeded=True, tol=1, why=_GEN_MIP)
register("texture_generate_mipmap_trilinear", _generate_mipmap_case(
    32, 8, "LINEAR_MIPMAP_LINEAR"), size=(64, 16), seeded=True)

# -- cube maps -------------------------------------------------------------------------

# per face: the major axis and the directions of s and t across it (ES 3.0 table 3.21)
_FACES = [((1, 0, 0), (0, 0, -1), (0, -1, 0)), ((-1, 0, 0), (0, 0, 1), (0, -1, 0)),
          ((0, 1, 0), (1, 0, 0), (0, 0, 1)), ((0, -1, 0), (1, 0, 0), (0, 0, -1)),
          ((0, 0, 1), (1, 0, 0), (0, -1, 0)), ((0, 0, -1), (-1, 0, 0), (0, -1, 0))]
_FS_CUBE = _fs("o = texture(u_tex, u_major + (v_uv.x * 2.0 - 1.0) * u_s + "
               "(v_uv.y * 2.0 - 1.0) * u_t);", "samplerCube",
               "uniform vec3 u_major, u_s, u_t;")


def _cube_faces(gl, prog, span=1.0):
    """Each face in a 16x16 cell of a 3x2 grid; span > 1 looks past its edges (t spans
    0.9 of s's span: where |s| = |t| > |major| the face is not defined by ES 3.0 table
    3.21, implementations break the tie differently)."""
    t_span = span if span <= 1 else 0.9 * span
    for i, (major, s, t) in enumerate(_FACES):
        uniforms(gl, prog, u_major=tuple(map(float, major)),
                 u_s=tuple(span * float(v) for v in s), u_t=tuple(t_span * float(v) for v in t))
        draw_uv(gl, prog, viewport=(16 * (i % 3), 16 * (i // 3), 16, 16))


def _cube_case(filt, span, size=4):
    def fn(gl, canvas):
        r = rng()
        f = getattr(gl, filt)
        texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA8, size, size, gl.RGBA, gl.UNSIGNED_BYTE,
                [_rgba8(r, size, size) for _ in range(6)], filters=(f, f))
        prog = program(gl, VS_TEX, _FS_CUBE)
        uniforms(gl, prog, u_tex=0)
        _cube_faces(gl, prog, span)
    return fn


register("texture_cube_each_face_nearest", _cube_case("NEAREST", 1.0), size=(48, 32),
         seeded=True)
register("texture_cube_each_face_nearest_past_edges", _cube_case("NEAREST", 1.37),
         size=(48, 32), seeded=True)
register("texture_cube_seamless_linear_edges", _cube_case("LINEAR", 1.0), size=(48, 32),
         seeded=True, tol=1, why=_CUBE_SIMD)
register("texture_cube_seamless_linear_past_edges", _cube_case("LINEAR", 1.5),
         size=(48, 32), seeded=True, tol=1, why=_CUBE_SIMD)


def _cube_mip_case(gl, canvas):
    mip_chain(gl, gl.TEXTURE_CUBE_MAP, size=32, levels=6)
    tex_params(gl, gl.TEXTURE_CUBE_MAP, (gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST))
    prog = program(gl, VS_TEX, _fs("o = textureLod(u_tex, u_major + (v_uv.x * 2.0 - 1.0) "
                                   "* u_s + (v_uv.y * 2.0 - 1.0) * u_t, float(u_face));",
                                   "samplerCube", "uniform vec3 u_major, u_s, u_t; "
                                   "uniform int u_face;"))
    uniforms(gl, prog, u_tex=0)
    for i in range(6):
        uniforms(gl, prog, u_face=i)
        major, s, t = _FACES[i]
        uniforms(gl, prog, u_major=tuple(map(float, major)), u_s=tuple(map(float, s)),
                 u_t=tuple(map(float, t)))
        draw_uv(gl, prog, viewport=(16 * (i % 3), 16 * (i // 3), 16, 16))


register("texture_cube_texturelod_per_face", _cube_mip_case, size=(48, 32))

# -- 3D and 2D array -------------------------------------------------------------------


def _volume_case(target, sampler, coord, values, filt="NEAREST", size=(32, 32)):
    """A 4x4x4 RGBA8 volume or 4-layer array; strips at each third coordinate value."""
    def fn(gl, canvas):
        f = getattr(gl, filt)
        texture(gl, getattr(gl, target), gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
                _rgba8(rng(), 4, 4, 4), depth=4, filters=(f, f))
        prog = program(gl, VS_TEX, _fs(f"o = {coord};", sampler, "uniform float u_r;"))
        uniforms(gl, prog, u_tex=0)
        n = len(values)
        for i, v in enumerate(values):
            uniforms(gl, prog, u_r=float(v))
            draw_uv(gl, prog, viewport=(i * canvas.width // n, 0, canvas.width // n, 32))
    return fn


register("texture_3d_slices_nearest", _volume_case(
    "TEXTURE_3D", "sampler3D", "texture(u_tex, vec3(v_uv, u_r))",
    [0.125, 0.375, 0.625, 0.875]), seeded=True)
register("texture_3d_texelfetch", _volume_case(
    "TEXTURE_3D", "sampler3D", "texelFetch(u_tex, ivec3(ivec2(v_uv * 4.0), int(u_r)), 0)",
    [0, 1, 2, 3]), seeded=True)
register("texture_2d_array_layer_rounding", _volume_case(
    "TEXTURE_2D_ARRAY", "sampler2DArray", "texture(u_tex, vec3(v_uv, u_r))",
    [-0.7, 0.49, 0.51, 1.4, 2.4999, 2.6, 3.2, 7.0]), seeded=True)


def _layer_halves(gl, canvas):
    """ES 3.0 3.8.10 (eq. 3.x): layer = floor(r + 0.5), so x.5 rounds up; layers are
    solid colours so the image says which layer each r chose."""
    data = np.repeat(np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                               [255, 255, 0, 255]], np.uint8), 16, axis=0)
    texture(gl, gl.TEXTURE_2D_ARRAY, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            data.reshape(-1), depth=4)
    prog = program(gl, VS_TEX, _fs("o = texture(u_tex, vec3(v_uv, u_r));", "sampler2DArray",
                                   "uniform float u_r;"))
    uniforms(gl, prog, u_tex=0)
    for i, r in enumerate((0.5, 1.5, 2.5, -0.5)):
        uniforms(gl, prog, u_r=r)
        draw_uv(gl, prog, viewport=(8 * i, 0, 8, 32))


register("texture_2d_array_layer_half_rounds_up", _layer_halves)
register("texture_2d_array_linear_within_layer", _volume_case(
    "TEXTURE_2D_ARRAY", "sampler2DArray", "texture(u_tex, vec3(v_uv, u_r))",
    [0.3, 1.0, 1.7, 3.0], "LINEAR"), seeded=True, tol=1, why=_LINEAR)
register("texture_2d_array_texelfetch", _volume_case(
    "TEXTURE_2D_ARRAY", "sampler2DArray",
    "texelFetch(u_tex, ivec3(ivec2(v_uv * 4.0), int(u_r)), 0)", [3, 2, 1, 0]), seeded=True)

# -- shadow samplers -------------------------------------------------------------------

_COMPARE = ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")
# DEPTH_COMPONENT32F texels k/8 (exactly representable, so EQUAL is well defined)
_DEPTHS = (np.arange(16) % 9 / 8.0).astype(np.float32)


def _depth_texture(gl, target="TEXTURE_2D", layers=None, filt="NEAREST", func="LEQUAL",
                   compare=True):
    t = getattr(gl, target)
    data = np.tile(_DEPTHS, 6 if target == "TEXTURE_CUBE_MAP" else (layers or 1))
    f = getattr(gl, filt)
    if target == "TEXTURE_CUBE_MAP":
        data = [data[16 * i:16 * i + 16] for i in range(6)]
    texture(gl, t, gl.DEPTH_COMPONENT32F, 4, 4, gl.DEPTH_COMPONENT, gl.FLOAT, data,
            depth=layers, filters=(f, f))
    tex_params(gl, t, compare_mode=gl.COMPARE_REF_TO_TEXTURE if compare else gl.NONE,
               compare_func=getattr(gl, func))


def _shadow_case(func, filt="NEAREST"):
    """Eight strips, references 0, 1/8 .. 7/8 (equal to texels) and 0.3 .. shifted."""
    def fn(gl, canvas):
        _depth_texture(gl, filt=filt, func=func)
        prog = program(gl, VS_TEX, _fs("o = vec4(texture(u_tex, vec3(v_uv, u_ref)));",
                                       "sampler2DShadow", "uniform float u_ref;"))
        uniforms(gl, prog, u_tex=0)
        for i, ref in enumerate((0.0, 0.125, 0.3, 0.5, 0.625, 0.8, 1.0, 1.5)):
            uniforms(gl, prog, u_ref=ref)
            draw_uv(gl, prog, viewport=(4 * i, 0, 4, 32))
    return fn


for _c in _COMPARE:
    register(f"texture_shadow_compare_{_c.lower()}", _shadow_case(_c))
register("texture_shadow_linear_lequal", _shadow_case("LEQUAL", "LINEAR"), tol=1,
         why="LINEAR shadow lookups filter the compare results (percentage-closer, "
             "ES 3.0 3.8.16): weights as for LINEAR colour, within 1/255")


def _shadow_compare_off(gl, canvas):
    # compare mode NONE: a sampler2D reads the depth itself as (d, 0, 0, 1)
    _depth_texture(gl, compare=False)
    _draw(gl, _FS_2D, u_tex=0)


register("texture_shadow_compare_mode_none_reads_depth", _shadow_compare_off)


def _shadow_array(gl, canvas):
    _depth_texture(gl, "TEXTURE_2D_ARRAY", layers=3, func="LESS")
    prog = program(gl, VS_TEX, _fs("o = vec4(texture(u_tex, vec4(v_uv, u_layer, 0.4)));",
                                   "sampler2DArrayShadow", "uniform float u_layer;"))
    uniforms(gl, prog, u_tex=0)
    for i in range(3):
        uniforms(gl, prog, u_layer=float(i))
        draw_uv(gl, prog, (1, 1, 0.05 * i, 0), viewport=(8 * i, 0, 8, 32))


register("texture_shadow_2d_array", _shadow_array)


def _shadow_cube(gl, canvas):
    _depth_texture(gl, "TEXTURE_CUBE_MAP", func="GEQUAL")
    prog = program(gl, VS_TEX, _fs("o = vec4(texture(u_tex, vec4(u_major + (v_uv.x * 2.0 - "
                                   "1.0) * u_s + (v_uv.y * 2.0 - 1.0) * u_t, 0.45)));",
                                   "samplerCubeShadow", "uniform vec3 u_major, u_s, u_t;"))
    uniforms(gl, prog, u_tex=0)
    _cube_faces(gl, prog)


register("texture_shadow_cube", _shadow_cube, size=(48, 32))

# -- lookup functions ------------------------------------------------------------------


def _lookup_case(body, mips=False, extra="", uv=(1, 1, 0, 0), size=8,
                 filters=("NEAREST", "NEAREST")):
    def fn(gl, canvas):
        if mips:
            mip_chain(gl, size=64)
        else:
            _tex_rgba8(gl, size, size)
        tex_params(gl, gl.TEXTURE_2D, tuple(getattr(gl, f) for f in filters))
        _draw(gl, _fs(body, extra=extra), uv, u_tex=0)
    return fn


register("texture_texelfetch_2d", _lookup_case(
    "o = texelFetch(u_tex, ivec2(gl_FragCoord.xy) / 4, 0);"), seeded=True)
register("texture_texelfetch_levels", _lookup_case(
    "ivec2 p = ivec2(gl_FragCoord.xy); int l = p.x / 8;"
    " o = texelFetch(u_tex, (p % 8) >> l, l);", mips=True))
register("texture_texelfetch_ignores_filters", _lookup_case(
    "o = texelFetch(u_tex, ivec2(gl_FragCoord.xy) / 4, 0);",
    filters=("LINEAR", "LINEAR")), seeded=True)
register("texture_texturesize", _lookup_case(
    "ivec2 s = textureSize(u_tex, int(gl_FragCoord.x) / 4);"
    " o = vec4(vec2(s), 0.0, 255.0) / 255.0;", mips=True))


def _texture_size_targets(gl, canvas):
    texture(gl, gl.TEXTURE_3D, gl.RGBA8, 5, 6, gl.RGBA, gl.UNSIGNED_BYTE, None, depth=7,
            unit=1)
    texture(gl, gl.TEXTURE_2D_ARRAY, gl.R8, 9, 3, gl.RED, gl.UNSIGNED_BYTE, None, depth=11,
            unit=2)
    texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA8, 13, 13, gl.RGBA, gl.UNSIGNED_BYTE,
            [None] * 6, unit=3)
    gl.activeTexture(gl.TEXTURE1)
    gl.texImage3D(gl.TEXTURE_3D, 1, gl.RGBA8, 2, 3, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    fs = """#version 300 es
precision highp float;
uniform highp sampler3D u_3d;
uniform highp sampler2DArray u_arr;
uniform highp samplerCube u_cube;
out vec4 o;
void main() {
    int x = int(gl_FragCoord.x) / 8;
    ivec3 s = x == 0 ? textureSize(u_3d, 0) : x == 1 ? textureSize(u_3d, 1)
            : x == 2 ? textureSize(u_arr, 0) : ivec3(textureSize(u_cube, 0), 0);
    o = vec4(vec3(s) / 255.0, 1.0);
}
"""
    prog = program(gl, VS_TEX, fs)
    uniforms(gl, prog, u_3d=1, u_arr=2, u_cube=3)
    draw_uv(gl, prog)


register("texture_texturesize_3d_array_cube", _texture_size_targets)

_OFFSET_BODY = """
    int x = int(gl_FragCoord.x) / 8;
    if (x == 0) o = textureOffset(u_tex, v_uv, ivec2(1, 0));
    else if (x == 1) o = textureOffset(u_tex, v_uv, ivec2(-2, 3));
    else if (x == 2) o = textureOffset(u_tex, v_uv, ivec2(7, -8));
    else o = texelFetchOffset(u_tex, ivec2(v_uv * 8.0), 0, ivec2(-1, -1));
"""
register("texture_offset_and_texelfetchoffset", _lookup_case(_OFFSET_BODY), seeded=True)
register("texture_lod_offset", _lookup_case(
    "o = textureLodOffset(u_tex, v_uv, 2.0, ivec2(1, -1));", mips=True,
    filters=("NEAREST_MIPMAP_NEAREST", "NEAREST")))
register("texture_grad", _lookup_case(
    "int x = int(gl_FragCoord.x) / 4; float k = x == 7 ? 3.0 : exp2(float(x));"
    " o = textureGrad(u_tex, v_uv, vec2(k / 64.0, 0.0), vec2(0.0, k / 128.0));",
    mips=True, filters=("NEAREST_MIPMAP_NEAREST", "NEAREST")))
register("texture_grad_offset", _lookup_case(
    "o = textureGradOffset(u_tex, v_uv, vec2(4.0 / 64.0, 0), vec2(0, 4.0 / 64.0),"
    " ivec2(3, 2));", mips=True, filters=("NEAREST_MIPMAP_NEAREST", "NEAREST")))
register("texture_proj_vec3_and_vec4", _lookup_case(
    "float q = 1.0 + v_uv.x; o = v_uv.y < 0.5 ? textureProj(u_tex, vec3(v_uv * q, q))"
    " : textureProj(u_tex, vec4(v_uv * q, 7.0, q));"), seeded=True)
register("texture_proj_lod_and_offset", _lookup_case(
    "float q = 2.0 - v_uv.y; o = v_uv.x < 0.5 ? textureProjLod(u_tex, vec3(v_uv * q, q), 1.0)"
    " : textureProjOffset(u_tex, vec3(v_uv * q, q), ivec2(-3, 1));", mips=True,
    filters=("NEAREST_MIPMAP_NEAREST", "NEAREST"), uv=(0.5, 0.5, 0.1, 0.2)))

# -- integer textures through texture() with mipmaps and wrap ---------------------------


def _int_wrap(gl, canvas):
    data = rng().integers(0, 1 << 16, 4 * 4 * 4).astype(np.uint16)
    texture(gl, gl.TEXTURE_2D, gl.RGBA16UI, 4, 4, gl.RGBA_INTEGER, gl.UNSIGNED_SHORT, data,
            wraps=(gl.MIRRORED_REPEAT, gl.REPEAT))
    _draw(gl, _fs("o = vec4(texture(u_tex, v_uv) & 255u) / 255.0;", "usampler2D"),
          (4, 4, -1.5, -1.5), u_tex=0)


register("texture_integer_wrap_mirrored_repeat", _int_wrap, seeded=True)


def _int_incomplete_linear(gl, canvas):
    # ES 3.0 3.8.13: an integer texture with a LINEAR filter is incomplete -> (0, 0, 0, 1).
    # Only r, g, b are drawn: llvmpipe's integer alpha is the bits of 1.0f (desktop GL
    # leaves the integer result open; a browser binds an integer (0, 0, 0, 1) texture)
    data = rng().integers(0, 256, 16 * 4).astype(np.uint8)
    texture(gl, gl.TEXTURE_2D, gl.RGBA8UI, 4, 4, gl.RGBA_INTEGER, gl.UNSIGNED_BYTE, data,
            filters=(gl.LINEAR, gl.NEAREST))
    _draw(gl, _fs("uvec4 v = texture(u_tex, v_uv); o = vec4(vec3(v.rgb) / 255.0, 1.0);"
                  " o.g += 0.5;", "usampler2D"), u_tex=0)


register("texture_incomplete_integer_linear", _int_incomplete_linear, seeded=True)


def _incomplete_default_filter(gl, canvas):
    # the default MIN_FILTER NEAREST_MIPMAP_LINEAR needs mipmaps: incomplete (0, 0, 0, 1)
    texture(gl, gl.TEXTURE_2D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            _rgba8(rng(), 4, 4), filters=None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_LINEAR)
    _draw(gl, _fs("o = texture(u_tex, v_uv) + vec4(0.25, 0.0, 0.0, -0.5);"), u_tex=0)


register("texture_incomplete_missing_mipmaps", _incomplete_default_filter, seeded=True)


def _incomplete_cube(gl, canvas):
    # a cube map with one face missing is incomplete
    r = rng()
    texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            [_rgba8(r, 4, 4) for _ in range(5)])
    prog = program(gl, VS_TEX, _FS_CUBE)
    uniforms(gl, prog, u_tex=0)
    _cube_faces(gl, prog)


register("texture_incomplete_cube_missing_face", _incomplete_cube, size=(48, 32),
         seeded=True)

# -- sampler objects -------------------------------------------------------------------


def _sampler(gl, unit, **params):
    s = gl.createSampler()
    for name, value in params.items():
        pname = getattr(gl, "TEXTURE_" + name.upper())
        if isinstance(value, float):
            gl.samplerParameterf(s, pname, value)
        else:
            gl.samplerParameteri(s, pname, value)
    gl.bindSampler(unit, s)
    return s


def _sampler_filter(gl, canvas):
    _tex_rgba8(gl, 4, 4, (gl.LINEAR, gl.LINEAR))
    _sampler(gl, 0, min_filter=gl.NEAREST, mag_filter=gl.NEAREST)
    _draw(gl, _FS_2D, u_tex=0)


def _sampler_wrap(gl, canvas):
    _tex_rgba8(gl, 4, 4, wraps=(gl.CLAMP_TO_EDGE, gl.CLAMP_TO_EDGE))
    _sampler(gl, 0, wrap_s=gl.MIRRORED_REPEAT, wrap_t=gl.REPEAT, min_filter=gl.NEAREST,
             mag_filter=gl.NEAREST)
    _draw(gl, _FS_2D, (4, 4, -1.5, -1.5), u_tex=0)


def _sampler_two_units(gl, canvas):
    # one texture on two units, each unit with its own sampler
    tex = _tex_rgba8(gl, 4, 4)
    gl.activeTexture(gl.TEXTURE3)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    _sampler(gl, 0, wrap_s=gl.REPEAT, wrap_t=gl.REPEAT, min_filter=gl.NEAREST,
             mag_filter=gl.NEAREST)
    _sampler(gl, 3, wrap_s=gl.CLAMP_TO_EDGE, wrap_t=gl.MIRRORED_REPEAT,
             min_filter=gl.NEAREST, mag_filter=gl.NEAREST)
    fs = """#version 300 es
precision highp float;
uniform highp sampler2D u_a, u_b;
in vec2 v_uv;
out vec4 o;
void main() { o = v_uv.x < 0.5 ? texture(u_a, v_uv) : texture(u_b, v_uv); }
"""
    _draw(gl, fs, (4, 4, -1.5, -1.5), u_a=0, u_b=3)


def _sampler_unbound(gl, canvas):
    # bindSampler(unit, None) gives the texture's own state back
    _tex_rgba8(gl, 4, 4, (gl.NEAREST, gl.NEAREST), (gl.MIRRORED_REPEAT, gl.REPEAT))
    s = _sampler(gl, 0, wrap_s=gl.CLAMP_TO_EDGE)
    gl.bindSampler(0, None)
    gl.deleteSampler(s)
    _draw(gl, _FS_2D, (4, 4, -1.5, -1.5), u_tex=0)


def _sampler_lod(gl, canvas):
    mip_chain(gl)
    tex_params(gl, gl.TEXTURE_2D, (gl.NEAREST, gl.NEAREST))
    _sampler(gl, 0, min_filter=gl.NEAREST_MIPMAP_NEAREST, mag_filter=gl.NEAREST,
             min_lod=1.0, max_lod=4.0)
    prog = program(gl, VS_TEX, _FS_2D)
    uniforms(gl, prog, u_tex=0)
    _strips(gl, prog)


def _sampler_compare(gl, canvas):
    _depth_texture(gl, compare=False)
    _sampler(gl, 0, compare_mode=gl.COMPARE_REF_TO_TEXTURE, compare_func=gl.GREATER,
             min_filter=gl.NEAREST, mag_filter=gl.NEAREST)
    _draw(gl, _fs("o = vec4(texture(u_tex, vec3(v_uv, 0.5)));", "sampler2DShadow"), u_tex=0)


register("texture_sampler_overrides_filter", _sampler_filter, seeded=True)
register("texture_sampler_overrides_wrap", _sampler_wrap, seeded=True)
register("texture_sampler_per_unit", _sampler_two_units, seeded=True)
register("texture_sampler_unbound_restores_texture_state", _sampler_unbound, seeded=True)
register("texture_sampler_min_max_lod", _sampler_lod, size=(64, 16))
register("texture_sampler_compare", _sampler_compare)

# -- GLSL ES 1.00 ----------------------------------------------------------------------

_VS_100 = """attribute vec2 a_pos;
uniform vec4 u_uv;
varying vec2 v_uv;
void main() {
    v_uv = (a_pos * 0.5 + 0.5) * u_uv.xy + u_uv.zw;
    gl_Position = vec4(a_pos, 0.0, 1.0);
}
"""


def _glsl100_case(body, mips=False):
    fs = ("precision mediump float;\nuniform sampler2D u_tex;\nuniform samplerCube u_cube;\n"
          "varying vec2 v_uv;\nvoid main() { " + body + " }\n")

    def fn(gl, canvas):
        r = rng()
        if mips:
            mip_chain(gl)
            tex_params(gl, gl.TEXTURE_2D, (gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST))
        else:
            texture(gl, gl.TEXTURE_2D, gl.RGBA, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
                    _rgba8(r, 4, 4))
        texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
                [_rgba8(r, 4, 4) for _ in range(6)], unit=1)
        prog = program(gl, _VS_100, fs)
        uniforms(gl, prog, u_tex=0, u_cube=1)
        draw_uv(gl, prog, (8 / 64, 8 / 64, 0.003, 0.003) if mips else (1, 1, 0, 0))
    return fn


register("texture_glsl100_texture2d", _glsl100_case(
    "gl_FragColor = texture2D(u_tex, v_uv);"), seeded=True)
register("texture_glsl100_texture2d_webgl1", _glsl100_case(
    "gl_FragColor = texture2D(u_tex, v_uv).bgra;"), seeded=True,
    context="webgl")
register("texture_glsl100_texture2d_bias", _glsl100_case(
    "gl_FragColor = texture2D(u_tex, v_uv, floor(v_uv.x * 40.0));", mips=True),
    size=(32, 8))
register("texture_glsl100_texture2dproj", _glsl100_case(
    "float q = 1.0 + v_uv.y; gl_FragColor = v_uv.x < 0.5 ? texture2DProj(u_tex, "
    "vec3(v_uv * q, q)) : texture2DProj(u_tex, vec4(v_uv * q, -3.0, q));"), seeded=True)
register("texture_glsl100_texturecube", _glsl100_case(
    "gl_FragColor = textureCube(u_cube, vec3(v_uv.x * 2.0 - 1.0, v_uv.y * 1.8 - 0.9,"
    " 0.6));"), seeded=True)

# -- texture units ---------------------------------------------------------------------


def _units(gl, canvas):
    units = (0, 1, 5, 15)
    r = rng()
    for u in units:
        texture(gl, gl.TEXTURE_2D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
                _rgba8(r, 4, 4), unit=u)
    fs = """#version 300 es
precision highp float;
uniform highp sampler2D u_t[4];
in vec2 v_uv;
out vec4 o;
void main() {
    int q = int(v_uv.x * 2.0) + 2 * int(v_uv.y * 2.0);
    vec2 uv = fract(v_uv * 2.0);
    o = q == 0 ? texture(u_t[0], uv) : q == 1 ? texture(u_t[1], uv)
      : q == 2 ? texture(u_t[2], uv) : texture(u_t[3], uv);
}
"""
    prog = program(gl, VS_TEX, fs)
    gl.uniform1iv(gl.getUniformLocation(prog, "u_t"), np.array(units, np.int32))
    draw_uv(gl, prog)


def _unit_31(gl, canvas):
    # MAX_COMBINED_TEXTURE_IMAGE_UNITS is at least 32: the last unit works like any
    texture(gl, gl.TEXTURE_2D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, _rgba8(rng(), 4, 4),
            unit=31)
    texture(gl, gl.TEXTURE_3D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            _rgba8(rng(), 4, 4, 2), depth=2, unit=30)
    fs = _fs("o = v_uv.x < 0.5 ? texture(u_tex, v_uv) : texture(u_vol, vec3(v_uv, 0.75));",
             extra="uniform highp sampler3D u_vol;")
    _draw(gl, fs, u_tex=31, u_vol=30)


def _units_mixed_targets(gl, canvas):
    # a 2D and a cube texture on one unit are distinct bindings, sampled together
    r = rng()
    texture(gl, gl.TEXTURE_2D, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, _rgba8(r, 4, 4),
            unit=2)
    texture(gl, gl.TEXTURE_2D_ARRAY, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            _rgba8(r, 4, 4, 3), depth=3, unit=4)
    fs = _fs("o = 0.5 * texture(u_tex, v_uv) + 0.5 * texture(u_arr, vec3(v_uv.yx, 2.0));",
             extra="uniform highp sampler2DArray u_arr;")
    _draw(gl, fs, u_tex=2, u_arr=4)


register("texture_units_four", _units, seeded=True)
register("texture_units_last_unit_31", _unit_31, seeded=True)
register("texture_units_two_targets", _units_mixed_targets, seeded=True)

# -- parameter queries (returned as arrays, compared exactly) ------------------------------


def _tex_queries(gl, canvas):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texStorage2D(gl.TEXTURE_2D, 3, gl.RGBA8, 8, 8)
    tex_params(gl, gl.TEXTURE_2D, (gl.LINEAR_MIPMAP_NEAREST, gl.NEAREST),
               (gl.MIRRORED_REPEAT, gl.CLAMP_TO_EDGE, gl.REPEAT), base_level=1,
               max_level=2, min_lod=-2.5, max_lod=7.25, compare_mode=gl.COMPARE_REF_TO_TEXTURE,
               compare_func=gl.GEQUAL)
    names = ("MIN_FILTER", "MAG_FILTER", "WRAP_S", "WRAP_T", "WRAP_R", "BASE_LEVEL",
             "MAX_LEVEL", "MIN_LOD", "MAX_LOD", "COMPARE_MODE", "COMPARE_FUNC",
             "IMMUTABLE_FORMAT", "IMMUTABLE_LEVELS")
    values = [gl.getTexParameter(gl.TEXTURE_2D, getattr(gl, "TEXTURE_" + n)) for n in names]
    s = _sampler(gl, 0, min_filter=gl.NEAREST_MIPMAP_LINEAR, wrap_t=gl.MIRRORED_REPEAT,
                 min_lod=0.5, compare_func=gl.NEVER)
    values += [gl.getSamplerParameter(s, getattr(gl, "TEXTURE_" + n)) for n in
               ("MIN_FILTER", "MAG_FILTER", "WRAP_S", "WRAP_T", "WRAP_R", "MIN_LOD",
                "MAX_LOD", "COMPARE_MODE", "COMPARE_FUNC")]
    return np.array([float(v) for v in values])


register("texture_parameter_queries", _tex_queries)
