"""Helpers of the framebuffer, blit, readback and multisample cases: attachments,
readback and the shaders that write exact, per-pixel-distinct values.

Values are computed from floor(gl_FragCoord) (no interpolation), so every pixel holds a
known value and the only rounding left is the conversion into the attachment's format,
which is what these cases test.  Plain WebGL calls only: it runs on both sides.
"""
import numpy as np

from .util import attribute, f32, program

VS_NDC = """#version 300 es
in vec2 a_pos;
void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }
"""

# normalized / float targets: a value per channel from the pixel position; u_scale and
# u_bias stretch it beyond [0, 1] for float targets
FS_PATTERN = """#version 300 es
precision highp float;
uniform vec4 u_scale;
uniform vec4 u_bias;
out vec4 o;
void main() {
    vec2 p = floor(gl_FragCoord.xy);
    o = vec4(p.x / 15.0, p.y / 15.0, mod(p.x + 2.0 * p.y, 16.0) / 15.0,
             1.0 - p.x * p.y / 225.0) * u_scale + u_bias;
}
"""

# float targets: values outside [0, 1] that every float format holds exactly (at most
# 6 significant bits, the 10-bit float's), so no conversion rounding is involved --
# llvmpipe rounds to half toward zero, ES 3.0 2.1.2 leaves the rounding open.
# u_unsigned selects non-negative values (R11F_G11F_B10F); u_mul scales them (1..3)
FS_FLOAT_PATTERN = """#version 300 es
precision highp float;
uniform bool u_unsigned;
uniform float u_mul;
out vec4 o;
void main() {
    vec2 p = floor(gl_FragCoord.xy);
    float m = mod(p.x + 2.0 * p.y, 16.0);
    vec4 s = vec4((p.x - 7.0) * 64.0, (p.y - 8.0) / 8.0, m * 96.0 - 704.0,
                  (p.x * p.y - 128.0) / 256.0);
    vec4 u = vec4(p.x * 64.0, p.y / 8.0, m * 96.0, p.x * p.y / 256.0);
    o = (u_unsigned ? u : s) * u_mul;
}
"""

# integer targets: ivec4 / uvec4 from the pixel position times u_mul plus u_add
FS_INT_PATTERN = """#version 300 es
precision highp float;
precision highp int;
uniform {t}vec4 u_mul;
uniform {t}vec4 u_add;
out {t}vec4 o;
void main() {{
    {t}vec2 p = {t}vec2(floor(gl_FragCoord.xy));
    o = {t}vec4(p.x, p.y, p.x + p.y, p.x * p.y) * u_mul + u_add;
}}
"""


def quad_program(gl, fs):
    return program(gl, VS_NDC, fs, attribs={"a_pos": 0})


def full_quad(gl, prog):
    """Draw a quad over the whole viewport through prog (attribute a_pos at 0)."""
    gl.useProgram(prog)
    attribute(gl, prog, "a_pos", f32([-1, -1, 1, -1, -1, 1, 1, 1]), 2)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


def pattern(gl, scale=(1, 1, 1, 1), bias=(0, 0, 0, 0)):
    prog = quad_program(gl, FS_PATTERN)
    gl.uniform4f(gl.getUniformLocation(prog, "u_scale"), *scale)
    gl.uniform4f(gl.getUniformLocation(prog, "u_bias"), *bias)
    full_quad(gl, prog)


def float_pattern(gl, unsigned=False, mul=1.0):
    prog = quad_program(gl, FS_FLOAT_PATTERN)
    gl.uniform1i(gl.getUniformLocation(prog, "u_unsigned"), int(unsigned))
    gl.uniform1f(gl.getUniformLocation(prog, "u_mul"), mul)
    full_quad(gl, prog)


def int_pattern(gl, unsigned, mul, add):
    t = "u" if unsigned else "i"
    prog = quad_program(gl, FS_INT_PATTERN.format(t=t))
    setter = "uniform4ui" if unsigned else "uniform4i"
    getattr(gl, setter)(gl.getUniformLocation(prog, "u_mul"), *mul)
    getattr(gl, setter)(gl.getUniformLocation(prog, "u_add"), *add)
    full_quad(gl, prog)


def framebuffer(gl, target=None):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(target or gl.FRAMEBUFFER, fb)
    return fb


def renderbuffer(gl, internalformat, width, height, samples=0):
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    if samples:
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, internalformat,
                                          width, height)
    else:
        gl.renderbufferStorage(gl.RENDERBUFFER, internalformat, width, height)
    return rb


def texture_2d(gl, internalformat, width, height, levels=1, filter=None):
    """An immutable 2D texture (texStorage2D), NEAREST filtered, clamped."""
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texStorage2D(gl.TEXTURE_2D, levels, internalformat, width, height)
    f = filter or gl.NEAREST
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, f)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, f)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    return tex


def color_target(gl, internalformat, width, height, attachment=None):
    """A new framebuffer (bound) with a texStorage2D texture of internalformat at
    attachment (COLOR_ATTACHMENT0); returns (framebuffer, texture)."""
    fb = framebuffer(gl)
    tex = texture_2d(gl, internalformat, width, height)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, attachment or gl.COLOR_ATTACHMENT0,
                            gl.TEXTURE_2D, tex, 0)
    gl.viewport(0, 0, width, height)
    return fb, tex


_DTYPES = {"UNSIGNED_BYTE": np.uint8, "BYTE": np.int8, "UNSIGNED_SHORT": np.uint16,
           "SHORT": np.int16, "UNSIGNED_INT": np.uint32, "INT": np.int32,
           "HALF_FLOAT": np.uint16, "FLOAT": np.float32}


def view_dtype(gl, type):
    """The ArrayBufferView element type WebGL requires for readPixels `type`."""
    for name, dtype in _DTYPES.items():
        if getattr(gl, name) == type:
            return dtype
    return np.uint32 if type in (gl.UNSIGNED_INT_2_10_10_10_REV,
                                 gl.UNSIGNED_INT_10F_11F_11F_REV,
                                 gl.UNSIGNED_INT_5_9_9_9_REV) else np.uint16


_COMPONENTS = {"RGBA": 4, "RGB": 3, "RG": 2, "RED": 1, "RGBA_INTEGER": 4,
               "RGB_INTEGER": 3, "RG_INTEGER": 2, "RED_INTEGER": 1}
_PACKED = ("UNSIGNED_SHORT_5_6_5", "UNSIGNED_SHORT_4_4_4_4", "UNSIGNED_SHORT_5_5_5_1",
           "UNSIGNED_INT_2_10_10_10_REV", "UNSIGNED_INT_10F_11F_11F_REV",
           "UNSIGNED_INT_5_9_9_9_REV")


def read(gl, width, height, format=None, type=None, x=0, y=0):
    """readPixels of a tight rectangle (PACK_ALIGNMENT 1) into a fresh array of the
    view type `type` needs; untouched elements keep a marker value."""
    format = gl.RGBA if format is None else format
    type = gl.UNSIGNED_BYTE if type is None else type
    packed = any(getattr(gl, n) == type for n in _PACKED)
    n = 1 if packed else next(v for k, v in _COMPONENTS.items() if getattr(gl, k) == format)
    out = np.full(width * height * n, 0x5A, view_dtype(gl, type))
    gl.pixelStorei(gl.PACK_ALIGNMENT, 1)
    gl.readPixels(x, y, width, height, format, type, out)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4)
    return out


def implementation_read(gl, width, height):
    """[format, type] of IMPLEMENTATION_COLOR_READ_* and the pixels read with them."""
    fmt = gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT)
    typ = gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE)
    return [np.array([fmt, typ], np.int64), read(gl, width, height, fmt, typ)]


def show_texture(gl, canvas, tex, target=None, lookup="texture(u_tex, v_uv)",
                 sampler="sampler2D", coord=None):
    """Draw tex over the whole canvas (default framebuffer) with NEAREST lookups:
    v_uv runs 0..1 over the canvas; `lookup` is the GLSL expression of the color."""
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.viewport(0, 0, canvas.width, canvas.height)
    prog = program(gl, """#version 300 es
in vec2 a_pos;
out vec2 v_uv;
void main() { v_uv = a_pos * 0.5 + 0.5; gl_Position = vec4(a_pos, 0.0, 1.0); }
""", f"""#version 300 es
precision highp float;
precision highp {sampler};
uniform {sampler} u_tex;
in vec2 v_uv;
out vec4 o;
void main() {{ o = {lookup}; }}
""", attribs={"a_pos": 0})
    gl.activeTexture(gl.TEXTURE0)
    gl.bindTexture(target or gl.TEXTURE_2D, tex)
    gl.uniform1i(gl.getUniformLocation(prog, "u_tex"), 0)
    full_quad(gl, prog)


def errors(gl, steps):
    """Run each callable of steps and collect getError() after it (an int64 array)."""
    out = []
    for step in steps:
        step()
        out.append(gl.getError())
    return np.array(out, np.int64)
