"""Every sized internal format of the WebGL 2 tables (ES 3.0 table 3.2) uploaded with
each of its legal format/type pairs, the unsized WebGL 1 formats (table 3.3), sampled
and drawn (ES 3.0 3.8.15 conversions, table 3.24's missing components).

A 4 x 4 texture of seeded random texels is sampled with NEAREST at pixel centres (each
texel covers whole pixels, so every pixel is one texel: exact).  What is drawn:
  normalized / sRGB: the texel (SNORM as t * 0.5 + 0.5), the whole canvas;
  float / depth: four quadrants, t * scale + bias for scale 1, 1/16, 1/1024, 1/65536
    (the range of each format comes out somewhere at 8 bits);
  integer: four quadrants showing bits 0-7, 8-15, 16-23, 24-31 of uvec4(t) through
    isampler2D / usampler2D (texture() in one case, texelFetch() in its twin).
The `_linear` twins of the filterable formats draw the same 4 x 4 texture magnified
with LINEAR: tolerance 1/255, because llvmpipe filters 8-bit unorm textures with 8-bit
weights and others with float weights whose last bits round its own way; pygl
(csrc/pgl_texture.c) reproduces the 8-bit path exactly and the float one to within one
unit of the 8-bit output.
"""
import numpy as np

from .util import program, register, texture, draw_uv, uniforms, VS_TEX, rng

_LINEAR_WHY = ("LINEAR filtering: llvmpipe's 8-bit filter weights / float weights "
               "rounding in the last bits; within 1/255 (module doc)")

# (internalformat, format, type, kind); kind: unorm, snorm, float, ufloat, int, uint,
# depth; ES 3.0 table 3.2 order
FORMATS = [
    ("R8", "RED", "UNSIGNED_BYTE", "unorm"),
    ("R8_SNORM", "RED", "BYTE", "snorm"),
    ("R16F", "RED", "HALF_FLOAT", "float"), ("R16F", "RED", "FLOAT", "float"),
    ("R32F", "RED", "FLOAT", "float"),
    ("R8UI", "RED_INTEGER", "UNSIGNED_BYTE", "uint"),
    ("R8I", "RED_INTEGER", "BYTE", "int"),
    ("R16UI", "RED_INTEGER", "UNSIGNED_SHORT", "uint"),
    ("R16I", "RED_INTEGER", "SHORT", "int"),
    ("R32UI", "RED_INTEGER", "UNSIGNED_INT", "uint"),
    ("R32I", "RED_INTEGER", "INT", "int"),
    ("RG8", "RG", "UNSIGNED_BYTE", "unorm"),
    ("RG8_SNORM", "RG", "BYTE", "snorm"),
    ("RG16F", "RG", "HALF_FLOAT", "float"), ("RG16F", "RG", "FLOAT", "float"),
    ("RG32F", "RG", "FLOAT", "float"),
    ("RG8UI", "RG_INTEGER", "UNSIGNED_BYTE", "uint"),
    ("RG8I", "RG_INTEGER", "BYTE", "int"),
    ("RG16UI", "RG_INTEGER", "UNSIGNED_SHORT", "uint"),
    ("RG16I", "RG_INTEGER", "SHORT", "int"),
    ("RG32UI", "RG_INTEGER", "UNSIGNED_INT", "uint"),
    ("RG32I", "RG_INTEGER", "INT", "int"),
    ("RGB8", "RGB", "UNSIGNED_BYTE", "unorm"),
    ("SRGB8", "RGB", "UNSIGNED_BYTE", "unorm"),
    ("RGB565", "RGB", "UNSIGNED_BYTE", "unorm"),
    ("RGB565", "RGB", "UNSIGNED_SHORT_5_6_5", "unorm"),
    ("RGB8_SNORM", "RGB", "BYTE", "snorm"),
    ("R11F_G11F_B10F", "RGB", "UNSIGNED_INT_10F_11F_11F_REV", "ufloat"),
    ("R11F_G11F_B10F", "RGB", "HALF_FLOAT", "ufloat"),
    ("R11F_G11F_B10F", "RGB", "FLOAT", "ufloat"),
    ("RGB9_E5", "RGB", "UNSIGNED_INT_5_9_9_9_REV", "ufloat"),
    ("RGB9_E5", "RGB", "HALF_FLOAT", "ufloat"),
    ("RGB9_E5", "RGB", "FLOAT", "ufloat"),
    ("RGB16F", "RGB", "HALF_FLOAT", "float"), ("RGB16F", "RGB", "FLOAT", "float"),
    ("RGB32F", "RGB", "FLOAT", "float"),
    ("RGB8UI", "RGB_INTEGER", "UNSIGNED_BYTE", "uint"),
    ("RGB8I", "RGB_INTEGER", "BYTE", "int"),
    ("RGB16UI", "RGB_INTEGER", "UNSIGNED_SHORT", "uint"),
    ("RGB16I", "RGB_INTEGER", "SHORT", "int"),
    ("RGB32UI", "RGB_INTEGER", "UNSIGNED_INT", "uint"),
    ("RGB32I", "RGB_INTEGER", "INT", "int"),
    ("RGBA8", "RGBA", "UNSIGNED_BYTE", "unorm"),
    ("SRGB8_ALPHA8", "RGBA", "UNSIGNED_BYTE", "unorm"),
    ("RGBA8_SNORM", "RGBA", "BYTE", "snorm"),
    ("RGB5_A1", "RGBA", "UNSIGNED_BYTE", "unorm"),
    ("RGB5_A1", "RGBA", "UNSIGNED_SHORT_5_5_5_1", "unorm"),
    ("RGB5_A1", "RGBA", "UNSIGNED_INT_2_10_10_10_REV", "unorm"),
    ("RGBA4", "RGBA", "UNSIGNED_BYTE", "unorm"),
    ("RGBA4", "RGBA", "UNSIGNED_SHORT_4_4_4_4", "unorm"),
    ("RGB10_A2", "RGBA", "UNSIGNED_INT_2_10_10_10_REV", "unorm"),
    ("RGBA16F", "RGBA", "HALF_FLOAT", "float"), ("RGBA16F", "RGBA", "FLOAT", "float"),
    ("RGBA32F", "RGBA", "FLOAT", "float"),
    ("RGBA8UI", "RGBA_INTEGER", "UNSIGNED_BYTE", "uint"),
    ("RGBA8I", "RGBA_INTEGER", "BYTE", "int"),
    ("RGB10_A2UI", "RGBA_INTEGER", "UNSIGNED_INT_2_10_10_10_REV", "uint"),
    ("RGBA16UI", "RGBA_INTEGER", "UNSIGNED_SHORT", "uint"),
    ("RGBA16I", "RGBA_INTEGER", "SHORT", "int"),
    ("RGBA32I", "RGBA_INTEGER", "INT", "int"),
    ("RGBA32UI", "RGBA_INTEGER", "UNSIGNED_INT", "uint"),
    ("DEPTH_COMPONENT16", "DEPTH_COMPONENT", "UNSIGNED_SHORT", "depth"),
    ("DEPTH_COMPONENT16", "DEPTH_COMPONENT", "UNSIGNED_INT", "depth"),
    ("DEPTH_COMPONENT24", "DEPTH_COMPONENT", "UNSIGNED_INT", "depth"),
    ("DEPTH_COMPONENT32F", "DEPTH_COMPONENT", "FLOAT", "depth"),
    ("DEPTH24_STENCIL8", "DEPTH_STENCIL", "UNSIGNED_INT_24_8", "depth"),
    ("DEPTH32F_STENCIL8", "DEPTH_STENCIL", "FLOAT_32_UNSIGNED_INT_24_8_REV", "depth"),
]
# ES 3.0 table 3.3 (WebGL 1's formats, in WebGL 2 too)
UNSIZED = [("RGBA", "RGBA", "UNSIGNED_BYTE"), ("RGBA", "RGBA", "UNSIGNED_SHORT_4_4_4_4"),
           ("RGBA", "RGBA", "UNSIGNED_SHORT_5_5_5_1"), ("RGB", "RGB", "UNSIGNED_BYTE"),
           ("RGB", "RGB", "UNSIGNED_SHORT_5_6_5"),
           ("LUMINANCE_ALPHA", "LUMINANCE_ALPHA", "UNSIGNED_BYTE"),
           ("LUMINANCE", "LUMINANCE", "UNSIGNED_BYTE"), ("ALPHA", "ALPHA", "UNSIGNED_BYTE")]
# filterable formats drawn magnified with LINEAR too
LINEAR = ["R8", "RG8_SNORM", "RGB8", "SRGB8", "RGB565", "R11F_G11F_B10F", "RGB9_E5",
          "RGBA8", "SRGB8_ALPHA8", "RGBA8_SNORM", "RGB5_A1", "RGBA4", "RGB10_A2",
          "RGBA16F", "RGBA32F", "R16F"]

_N_COMPONENTS = {"RED": 1, "RG": 2, "RGB": 3, "RGBA": 4, "LUMINANCE": 1, "ALPHA": 1,
                 "LUMINANCE_ALPHA": 2, "DEPTH_COMPONENT": 1}
_INT_DTYPES = {"UNSIGNED_BYTE": np.uint8, "BYTE": np.int8, "UNSIGNED_SHORT": np.uint16,
               "SHORT": np.int16, "UNSIGNED_INT": np.uint32, "INT": np.int32}


def _ufloat_bits(r, n):
    """n random packed R11F_G11F_B10F words, every field finite (exponent < 31)."""
    def field(man_bits):    # a 5-bit exponent below 31, then the mantissa
        return (r.integers(0, 31, n) << man_bits) | r.integers(0, 1 << man_bits, n)
    return (field(6) | (field(6) << 11) | (field(5) << 22)).astype(np.uint32)


def texel_data(r, format, type, kind, n=16):
    """n pixels of seeded random data for (format, type) as one flat typed array."""
    base = format.replace("_INTEGER", "")
    comps = _N_COMPONENTS.get(base, 1) * n
    if type == "UNSIGNED_INT_10F_11F_11F_REV":
        return _ufloat_bits(r, n)
    if type in ("UNSIGNED_INT_5_9_9_9_REV", "UNSIGNED_INT_2_10_10_10_REV"):
        return r.integers(0, 1 << 32, n, dtype=np.uint64).astype(np.uint32)
    if type.startswith("UNSIGNED_SHORT_"):
        return r.integers(0, 1 << 16, n).astype(np.uint16)
    if type == "UNSIGNED_INT_24_8":
        return r.integers(0, 1 << 32, n, dtype=np.uint64).astype(np.uint32)
    if type == "FLOAT_32_UNSIGNED_INT_24_8_REV":
        # WebGL 2.0 5.14: this type takes no client data; the texture reads as 0
        return None
    if type in ("FLOAT", "HALF_FLOAT"):
        if kind == "depth":
            v = r.random(comps)
        else:
            # magnitudes from 2^-8 to 2^14 (half's range), signed unless unsigned float
            v = np.exp2(r.uniform(-8, 14, comps)) * r.choice([0.25, 1, 3.5], comps)
            if kind == "float":
                v *= r.choice([-1, 1], comps)
            v[:4] = [0, 1, 0.5, 2] if kind == "ufloat" else [0, -1, 0.5, -2]
        if type == "FLOAT":
            return v.astype(np.float32)
        return v.astype(np.float16).view(np.uint16)   # HALF_FLOAT takes a Uint16Array
    dt = np.dtype(_INT_DTYPES[type])
    info = np.iinfo(dt)
    v = r.integers(info.min, int(info.max) + 1, comps, dtype=np.int64)
    v[:3] = [info.min, info.max, 0]
    return v.astype(dt)


_FS_FLOAT = """#version 300 es
precision highp float;
uniform highp sampler2D u_tex;
uniform vec4 u_scale, u_bias;
in vec2 v_uv;
out vec4 o;
void main() { o = texture(u_tex, v_uv) * u_scale + u_bias; }
"""

_FS_INT = """#version 300 es
precision highp float;
precision highp int;
uniform highp {p}sampler2D u_tex;
uniform int u_shift;
in vec2 v_uv;
out vec4 o;
void main() {{
    uvec4 v = uvec4({lookup});
    o = vec4((v >> uint(u_shift)) & 255u) / 255.0;
}}
"""
_QUADRANTS = [(0, 0, 16, 16), (16, 0, 16, 16), (0, 16, 16, 16), (16, 16, 16, 16)]


def draw_format(gl, kind, fetch=False):
    """Draw the bound TEXTURE_2D (unit 0) as the module doc says."""
    if kind in ("int", "uint"):
        lookup = "texelFetch(u_tex, ivec2(v_uv * 4.0), 0)" if fetch else \
            "texture(u_tex, v_uv)"
        prog = program(gl, VS_TEX, _FS_INT.format(p=kind[0], lookup=lookup))
        uniforms(gl, prog, u_tex=0)
        for shift, vp in zip((0, 8, 16, 24), _QUADRANTS):
            uniforms(gl, prog, u_shift=shift)
            draw_uv(gl, prog, viewport=vp)
        return
    prog = program(gl, VS_TEX, _FS_FLOAT)
    uniforms(gl, prog, u_tex=0)
    if kind in ("unorm", "snorm"):
        s, b = (0.5, 0.5) if kind == "snorm" else (1.0, 0.0)
        uniforms(gl, prog, u_scale=(s, s, s, s), u_bias=(b, b, b, b))
        draw_uv(gl, prog)
        return
    for scale, vp in zip((1.0, 1 / 16, 1 / 1024, 1 / 65536), _QUADRANTS):
        s, b = (scale * 0.5, 0.5) if kind == "float" else (scale, 0.0)
        uniforms(gl, prog, u_scale=(s, s, s, 1.0), u_bias=(b, b, b, 0.0))
        draw_uv(gl, prog, viewport=vp)


def _format_case(ifmt, format, type, kind, filt="NEAREST", fetch=False):
    def fn(gl, canvas):
        data = texel_data(rng(), format, type, kind)
        if filt == "LINEAR":    # float32 formats filter only with it (WebGL 2.0 5.37)
            gl.getExtension("OES_texture_float_linear")
        f = getattr(gl, filt)
        texture(gl, gl.TEXTURE_2D, getattr(gl, ifmt), 4, 4, getattr(gl, format),
                getattr(gl, type), data, filters=(f, f))
        draw_format(gl, kind, fetch)
    return fn


def _name(ifmt, type):
    return f"texture_format_{ifmt.lower()}_{type.lower()}"


_SRGB_WHY = ("llvmpipe decodes sRGB with a cubic, not ES 3.0 eq. 3.26 (lp_bld_format_srgb.c: "
             "k <= 15: k * float(1 / (12.6 * 255)), else 0.0023 + 0.0030 x + 0.6935 x^2 + "
             "0.3012 x^3, x = k / 255, with FMAs; bit-exact on all 256 codes, measured): "
             "117 -> 45.58 / 255 vs 45.36 / 255; pygl keeps eq. 3.26 because csrc's "
             "pgl_srgb_decode (rendered sRGB texels) is generated from it: within 1/255")
# (internalformat, type) -> (tolerance, reason) of the NEAREST cases (FLOAT -> half
# rounds as llvmpipe does: no tolerance; pygl/webgl/texture_formats.py quantize)
_TOLERANCE = {("SRGB8", "UNSIGNED_BYTE"): (1, _SRGB_WHY),
              ("SRGB8_ALPHA8", "UNSIGNED_BYTE"): (1, _SRGB_WHY)}

for _ifmt, _format, _type, _kind in FORMATS:
    _tol, _why = _TOLERANCE.get((_ifmt, _type), (0, ""))
    register(_name(_ifmt, _type), _format_case(_ifmt, _format, _type, _kind), seeded=True,
             tol=_tol, why=_why)
    if _kind in ("int", "uint") and _type in ("UNSIGNED_BYTE", "INT", "UNSIGNED_INT",
                                              "UNSIGNED_INT_2_10_10_10_REV") \
            and _format.startswith("RGBA"):
        register(_name(_ifmt, _type) + "_texelfetch",
                 _format_case(_ifmt, _format, _type, _kind, fetch=True), seeded=True)

_done = set()
for _ifmt, _format, _type, _kind in FORMATS:
    if _ifmt in LINEAR and _ifmt not in _done:
        _done.add(_ifmt)
        _tol, _why = _TOLERANCE.get((_ifmt, _type), (0, ""))
        register(_name(_ifmt, _type) + "_linear",
                 _format_case(_ifmt, _format, _type, _kind, "LINEAR"), seeded=True,
                 tol=1 + _tol, why=_LINEAR_WHY + (f"; and {_why}" if _tol else ""))

for _ifmt, _format, _type in UNSIZED:
    _tol, _why = _TOLERANCE.get((_ifmt, _type), (0, ""))
    register(f"texture_unsized_{_ifmt.lower()}_{_type.lower()}",
             _format_case(_ifmt, _format, _type, "unorm"), seeded=True, tol=_tol, why=_why)
register("texture_unsized_luminance_alpha_linear",
         _format_case("LUMINANCE_ALPHA", "LUMINANCE_ALPHA", "UNSIGNED_BYTE", "unorm",
                      "LINEAR"), seeded=True, tol=1, why=_LINEAR_WHY)
