"""Framebuffer objects (ES 3.0 4.4, WebGL 2.0 3.7.4 and 5): render to texture, MRT, every
color-renderable format written and read back, blending into RGB10_A2 / sRGB / float
targets, clearBuffer*, depth and stencil attachments, layers, faces and levels,
copyTexImage2D from an FBO, completeness and the attachment queries.

Every case is exact.  Values written come from floor(gl_FragCoord) (framebuffer_util),
so only the format conversions are under test.  DITHER is disabled where the target
has fewer than 8 bits per channel: pygl dithers RGBA4 / RGB5_A1 / RGB565 as GPUs do
(issue 6) while llvmpipe ignores DITHER; with it off both must quantize exactly.
Statuses and errors are returned as arrays and compared as values: the reference
gives Mesa's, plus the WebGL rules its adapter adds (reference_framebuffers.py).
"""
import re

import numpy as np

from .framebuffer_util import (color_target, errors, float_pattern, framebuffer,
                               full_quad, implementation_read, int_pattern, pattern,
                               quad_program, read, renderbuffer, show_texture, texture_2d)
from .util import draw_solid, f32, program, quad, register, show_stencil

S = 16          # the size of the framebuffer objects


# -- render to texture -------------------------------------------------------------

def _render_to_texture(gl, canvas):
    fb, tex = color_target(gl, gl.RGBA8, S, S)
    gl.clearColor(0.2, 0.4, 0.6, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    draw_solid(gl, gl.TRIANGLES, [(-0.9, -0.9), (0.8, -0.6), (-0.2, 0.9)], [1, 0.5, 0, 1])
    show_texture(gl, canvas, tex)


register("fbo_render_to_texture_rgba8", _render_to_texture)


def _render_to_texture_pattern(gl, canvas):
    fb, tex = color_target(gl, gl.RGBA8, S, S)
    pattern(gl)
    out = read(gl, S, S)
    show_texture(gl, canvas, tex)
    return out


register("fbo_render_to_texture_pattern_read_and_sampled", _render_to_texture_pattern)


def _rtt_webgl1(gl, canvas):
    # WebGL 1: unsized RGBA / UNSIGNED_BYTE texture and a DEPTH_COMPONENT16 renderbuffer
    framebuffer(gl)
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, S, S, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    depth = renderbuffer(gl, gl.DEPTH_COMPONENT16, S, S)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth)
    status = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.viewport(0, 0, S, S)
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    prog = program(gl, "attribute vec4 a_pos; void main() { gl_Position = a_pos; }",
                   "precision mediump float; uniform vec4 u_color;"
                   "void main() { gl_FragColor = u_color; }")
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0.5, 0.5, 0.5), [0, 1, 0, 1], prog=prog)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-0.5, -0.5, 1, 1, 0.7), [1, 0, 0, 1], prog=prog)
    out = np.zeros(S * S * 4, np.uint8)
    gl.readPixels(0, 0, S, S, gl.RGBA, gl.UNSIGNED_BYTE, out)
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.viewport(0, 0, canvas.width, canvas.height)
    gl.disable(gl.DEPTH_TEST)
    prog = program(gl, "attribute vec2 a_pos; varying vec2 v_uv;"
                   "void main() { v_uv = a_pos * 0.5 + 0.5; gl_Position = vec4(a_pos, 0, 1); }",
                   "precision mediump float; uniform sampler2D u_tex; varying vec2 v_uv;"
                   "void main() { gl_FragColor = texture2D(u_tex, v_uv); }",
                   attribs={"a_pos": 0})
    full_quad(gl, prog)
    return [np.array([status], np.int64), out]


register("fbo_render_to_texture_webgl1_with_depth", _rtt_webgl1, context="webgl")


# -- MRT -------------------------------------------------------------------------------

def _mrt_shader(n):
    outs = "\n".join(f"layout(location = {i}) out vec4 o{i};" for i in range(n))
    writes = "\n".join(
        f"    o{i} = vec4(p.x / 15.0, p.y / 15.0, {i}.0 / {max(n - 1, 1)}.0, "
        f"mod(p.x + p.y + {i}.0 * 3.0, 16.0) / 15.0);" for i in range(n))
    return f"""#version 300 es
precision highp float;
{outs}
void main() {{
    vec2 p = floor(gl_FragCoord.xy);
{writes}
}}
"""


def _mrt(n, buffers=None):
    def fn(gl, canvas):
        framebuffer(gl)
        texs = []
        for i in range(n):
            tex = texture_2d(gl, gl.RGBA8, S, S)
            gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i,
                                    gl.TEXTURE_2D, tex, 0)
            texs.append(tex)
        bufs = [gl.COLOR_ATTACHMENT0 + i for i in range(n)] if buffers is None else \
            [gl.NONE if b is None else gl.COLOR_ATTACHMENT0 + b for b in buffers]
        gl.drawBuffers(bufs)
        gl.viewport(0, 0, S, S)
        gl.clearColor(0.1, 0.2, 0.3, 0.4)
        gl.clear(gl.COLOR_BUFFER_BIT)
        full_quad(gl, quad_program(gl, _mrt_shader(n)))
        out = [np.array([gl.getParameter(gl.MAX_DRAW_BUFFERS) >= 8,
                         gl.getParameter(gl.DRAW_BUFFER0 + n - 1)], np.int64)]
        for i in range(n):
            gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
            out.append(read(gl, S, S))
        show_texture(gl, canvas, texs[-1])
        return out
    return fn


for _n in (2, 4, 8):
    register(f"fbo_mrt_{_n}_attachments", _mrt(_n))
# draw buffer 0 off, 1 on, 2 writes attachment 2: o0 goes nowhere
register("fbo_mrt_draw_buffers_with_none", _mrt(3, buffers=[None, 1, 2]))


# -- every color-renderable format -----------------------------------------------------

_NORMALIZED = ["R8", "RG8", "RGB8", "RGBA8", "SRGB8_ALPHA8", "RGB565", "RGBA4", "RGB5_A1",
               "RGB10_A2"]
# (mul, add) keeping every channel inside the format's range (ES 3.0 leaves values
# out of range undefined)
_INT_RANGES = {
    ("8", False): ((8, 8, 4, 1), (-64, -64, -60, -112)),
    ("8", True): ((17, 17, 8, 1), (0, 0, 0, 30)),
    ("16", False): ((2000, -2000, 1000, 140), (-15000, 15000, 0, -15000)),
    ("16", True): ((4369, 4369, 2184, 291), (0, 0, 0, 0)),
    ("32", False): ((100000007, -99999989, 50000017, 9000011),
                    (-800000000, 800000000, -500000000, -1000000000)),
    ("32", True): ((286331153, 286331153, 143165576, 19088743), (0, 0, 0, 0)),
}
_FLOATS = {"R16F": 1, "RG16F": 2, "RGBA16F": 4, "R32F": 1, "RG32F": 2, "RGBA32F": 4,
           "R11F_G11F_B10F": 3}


def _normalized_format(name):
    def fn(gl, canvas):
        gl.disable(gl.DITHER)
        fmt = getattr(gl, name)
        fb, tex = color_target(gl, fmt, S, S)
        pattern(gl)
        out = [read(gl, S, S)] + implementation_read(gl, S, S)
        if name == "RGB10_A2":
            out.append(read(gl, S, S, gl.RGBA, gl.UNSIGNED_INT_2_10_10_10_REV))
        if name != "SRGB8_ALPHA8":      # sampling decodes: texture_formats' business
            show_texture(gl, canvas, tex)
        return out
    return fn


def _integer_format(name):
    bits = re.search(r"(\d+)U?I$", name).group(1)
    unsigned = name.endswith("UI")

    def fn(gl, canvas):
        fb, tex = color_target(gl, getattr(gl, name), S, S)
        if name == "RGB10_A2UI":
            int_pattern(gl, True, (68, 68, 34, 0), (0, 0, 0, 3))
        else:
            int_pattern(gl, unsigned, *_INT_RANGES[(bits, unsigned)])
        type = gl.UNSIGNED_INT if unsigned else gl.INT
        return [read(gl, S, S, gl.RGBA_INTEGER, type)] + implementation_read(gl, S, S)
    return fn


def _float_format(name):
    def fn(gl, canvas):
        ext = gl.getExtension("EXT_color_buffer_float")
        fb, tex = color_target(gl, getattr(gl, name), S, S)
        status = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
        float_pattern(gl, unsigned=name == "R11F_G11F_B10F")   # unsigned floats
        out = [np.array([ext is not None, status], np.int64),
               read(gl, S, S, gl.RGBA, gl.FLOAT)]
        return out + implementation_read(gl, S, S)
    return fn


for _name in _NORMALIZED:
    register(f"fbo_format_{_name.lower()}", _normalized_format(_name))
for _name in ["R8I", "R8UI", "R16I", "R16UI", "R32I", "R32UI", "RG8I", "RG8UI", "RG16I",
              "RG16UI", "RG32I", "RG32UI", "RGBA8I", "RGBA8UI", "RGBA16I", "RGBA16UI",
              "RGBA32I", "RGBA32UI", "RGB10_A2UI"]:
    register(f"fbo_format_{_name.lower()}", _integer_format(_name))
for _name in _FLOATS:
    register(f"fbo_format_{_name.lower()}", _float_format(_name))


def _float_needs_extension(gl, canvas):
    # without EXT_color_buffer_float a float attachment is not color-renderable
    fb, tex = color_target(gl, gl.RGBA16F, S, S)
    before = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, S, S)
    err = gl.getError()
    gl.clear(gl.COLOR_BUFFER_BIT)
    err_clear = gl.getError()
    gl.getExtension("EXT_color_buffer_float")
    after = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    return np.array([before, err, err_clear, after], np.int64)


register("fbo_float_formats_need_ext_color_buffer_float", _float_needs_extension)


# -- blending into RGB10_A2, sRGB and float targets ------------------------------------

def _blend_target(name, ext=None, reads=()):
    def fn(gl, canvas):
        for e in ext or ():
            gl.getExtension(e)
        fb, tex = color_target(gl, getattr(gl, name), S, S)
        pattern(gl)
        gl.enable(gl.BLEND)
        gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE)
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 0), [0.7, 0.2, 0.9, 0.35])
        gl.blendEquation(gl.FUNC_REVERSE_SUBTRACT)
        gl.blendFunc(gl.ONE, gl.DST_COLOR)
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, 0, 1, 1), [0.1, 0.3, 0.05, 0.2])
        gl.disable(gl.BLEND)
        return [read(gl, S, S, *(getattr(gl, n) for n in r)) for r in reads] \
            if reads else [read(gl, S, S)]
    return fn


register("fbo_blend_rgba8", _blend_target("RGBA8"))
register("fbo_blend_srgb8_alpha8", _blend_target("SRGB8_ALPHA8"), tol=1,
         why="sRGB encode after blending: llvmpipe approximates linear -> sRGB (rsqrt "
             "based, lp_bld_format_srgb.c), pygl rounds ES 3.0 eq. 3.26 exactly "
             "(DEVIATION in pgl_color_formats.c): within 1/255")
register("fbo_blend_rgb10_a2", _blend_target(
    "RGB10_A2", reads=[("RGBA", "UNSIGNED_BYTE"), ("RGBA", "UNSIGNED_INT_2_10_10_10_REV")]))
register("fbo_blend_rgba16f", _blend_target("RGBA16F", ["EXT_color_buffer_float"],
                                            [("RGBA", "FLOAT")]),
         tol=2 ** -11, why="blended values rounded to half floats: llvmpipe rounds toward "
                           "zero, pygl to nearest (ES 3.0 2.1.2 leaves the rounding "
                           "open): within one half-float step of values below 1")
register("fbo_blend_rgba32f", _blend_target("RGBA32F", ["EXT_color_buffer_float",
                                                        "EXT_float_blend"], [("RGBA", "FLOAT")]))


def _float_unclamped_add(gl, canvas):
    # float targets are not clamped: ONE + ONE accumulates past 1 (ES 3.0 4.1.7); the
    # sums stay exactly representable in half floats
    gl.getExtension("EXT_color_buffer_float")
    color_target(gl, gl.RGBA16F, S, S)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    for k in range(3):
        float_pattern(gl, mul=k + 1.0)
    return read(gl, S, S, gl.RGBA, gl.FLOAT)


register("fbo_blend_float_unclamped", _float_unclamped_add)


def _float32_blend_needs_extension(gl, canvas):
    # blending into a 32-bit float buffer needs EXT_float_blend: INVALID_OPERATION and
    # nothing drawn before it is enabled; 16-bit floats blend without it
    gl.getExtension("EXT_color_buffer_float")
    color_target(gl, gl.RGBA32F, S, S)
    gl.clearColor(0.5, 0.25, 2.0, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)

    def draw():
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0.5, 0.5), [1.5, -0.5, 0.25, 1])
    steps = [draw, lambda: gl.disable(gl.BLEND), draw, lambda: gl.enable(gl.BLEND),
             lambda: color_target(gl, gl.RGBA16F, S, S), draw,
             lambda: color_target(gl, gl.RGBA32F, S, S),
             lambda: gl.getExtension("EXT_float_blend"), draw]
    errs = errors(gl, steps)
    return [errs, read(gl, S, S, gl.RGBA, gl.FLOAT)]


register("fbo_blend_float32_needs_ext_float_blend", _float32_blend_needs_extension)


# -- clearBuffer* per type -------------------------------------------------------------

def _clear_buffers(gl, canvas):
    gl.getExtension("EXT_color_buffer_float")
    framebuffer(gl)
    fmts = [gl.RGBA8, gl.RGBA32F, gl.RGBA16I, gl.RGBA32UI]
    for i, fmt in enumerate(fmts):
        tex = texture_2d(gl, fmt, S, S)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D,
                                tex, 0)
    ds = renderbuffer(gl, gl.DEPTH24_STENCIL8, S, S)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0 + i for i in range(4)])
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(2, 3, 9, 7)
    errs = errors(gl, [
        lambda: gl.clearBufferfv(gl.COLOR, 0, f32([0.25, 0.5, 0.75, 1.0])),
        lambda: gl.clearBufferfv(gl.COLOR, 1, f32([-2.5, 1e6, 0.125, -0.0])),
        lambda: gl.clearBufferiv(gl.COLOR, 2, np.array([-32768, 32767, -1, 7], np.int32)),
        lambda: gl.clearBufferuiv(gl.COLOR, 3, np.array([0xFFFFFFFF, 0, 12345678, 9],
                                                        np.uint32)),
        lambda: gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 0.25, 0x5C),
        # type mismatches (WebGL 2.0 section 5, "Invalid Clears"): INVALID_OPERATION
        lambda: gl.clearBufferiv(gl.COLOR, 0, np.array([1, 2, 3, 4], np.int32)),
        lambda: gl.clearBufferfv(gl.COLOR, 2, f32([1, 2, 3, 4])),
        lambda: gl.clearBufferuiv(gl.COLOR, 2, np.array([1, 2, 3, 4], np.uint32)),
        # clear() with integer buffers attached: INVALID_OPERATION
        lambda: gl.clear(gl.COLOR_BUFFER_BIT),
        lambda: gl.clearBufferfv(gl.DEPTH, 0, f32([0.75])),
        lambda: gl.scissor(6, 1, 8, 6),
        lambda: gl.clearBufferiv(gl.STENCIL, 0, np.array([0x33], np.int32)),
    ])
    gl.disable(gl.SCISSOR_TEST)
    out = [errs]
    for i, (fmt, type) in enumerate([(gl.RGBA, gl.UNSIGNED_BYTE), (gl.RGBA, gl.FLOAT),
                                     (gl.RGBA_INTEGER, gl.INT),
                                     (gl.RGBA_INTEGER, gl.UNSIGNED_INT)]):
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
        out.append(read(gl, S, S, fmt, type))
    # make depth and stencil visible in attachment 0: depth EQUAL 0.75 / stencil EQUAL
    gl.drawBuffers([gl.COLOR_ATTACHMENT0])
    gl.readBuffer(gl.COLOR_ATTACHMENT0)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.EQUAL, 0x33, 0xFF)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [0, 0, 1, 1])
    gl.stencilFunc(gl.EQUAL, 0x5C, 0xFF)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [0, 1, 0, 1])
    gl.disable(gl.STENCIL_TEST)
    gl.enable(gl.DEPTH_TEST)            # then red added where depth is 0.75
    gl.depthFunc(gl.EQUAL)
    gl.depthMask(False)
    gl.colorMask(True, False, False, False)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1, 0.5), [1, 0, 0, 1])
    gl.colorMask(True, True, True, True)
    gl.disable(gl.DEPTH_TEST)
    out.append(read(gl, S, S))
    return out


register("fbo_clear_buffer_per_type", _clear_buffers)


# -- depth and stencil attachments -----------------------------------------------------

_DEPTH_FORMATS = {"DEPTH_COMPONENT16": False, "DEPTH_COMPONENT24": False,
                  "DEPTH_COMPONENT32F": False, "DEPTH24_STENCIL8": True,
                  "DEPTH32F_STENCIL8": True}


def _depth_stencil(name, as_texture):
    def fn(gl, canvas):
        fmt = getattr(gl, name)
        stencil = _DEPTH_FORMATS[name]
        fb, tex = color_target(gl, gl.RGBA8, S, S)
        point = gl.DEPTH_STENCIL_ATTACHMENT if stencil else gl.DEPTH_ATTACHMENT
        if as_texture:
            dtex = texture_2d(gl, fmt, S, S)
            gl.framebufferTexture2D(gl.FRAMEBUFFER, point, gl.TEXTURE_2D, dtex, 0)
        else:
            rb = renderbuffer(gl, fmt, S, S)
            gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER, rb)
        status = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
        gl.clearColor(0, 0, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
        gl.enable(gl.DEPTH_TEST)
        if stencil:
            gl.enable(gl.STENCIL_TEST)
            gl.stencilFunc(gl.ALWAYS, 0, 0xFF)
            gl.stencilOp(gl.KEEP, gl.INCR, gl.INCR)     # counts depth-passing draws
        # constant depths, drawn out of order: exact whatever the depth precision
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0.5, 0.5, 0.25), [1, 0, 0, 1])
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-0.5, -0.5, 1, 1, -0.5), [0, 1, 0, 1])
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-0.75, -0.25, 0.75, 0.25, 0.6), [0, 0, 1, 1])
        gl.depthFunc(gl.GREATER)
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, 0.5, 1, 1, 0.9), [1, 1, 0, 1])
        gl.disable(gl.DEPTH_TEST)
        out = [np.array([status], np.int64), read(gl, S, S)]
        if stencil:
            gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP)
            gl.disable(gl.STENCIL_TEST)
            show_stencil(gl, canvas)
            out.append(read(gl, S, S))
        gl.disable(gl.STENCIL_TEST)
        show_texture(gl, canvas, tex)
        return out
    return fn


for _name in _DEPTH_FORMATS:
    register(f"fbo_depth_{_name.lower()}_renderbuffer", _depth_stencil(_name, False))
    register(f"fbo_depth_{_name.lower()}_texture", _depth_stencil(_name, True))


def _stencil_index8(gl, canvas):
    fb, tex = color_target(gl, gl.RGBA8, S, S)
    rb = renderbuffer(gl, gl.STENCIL_INDEX8, S, S)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.STENCIL_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.clearStencil(3)
    gl.clear(gl.STENCIL_BUFFER_BIT)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 0, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INVERT)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [1, 1, 1, 1])
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR_WRAP)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0, 1), [1, 1, 1, 1])
    gl.disable(gl.STENCIL_TEST)
    show_stencil(gl, canvas)
    out = [np.array([gl.checkFramebufferStatus(gl.FRAMEBUFFER)], np.int64), read(gl, S, S)]
    show_texture(gl, canvas, tex)
    return out


register("fbo_stencil_index8_renderbuffer", _stencil_index8)


def _depth_texture_sampled(gl, canvas):
    # a DEPTH_COMPONENT24 texture written by a sloped triangle, then sampled as a
    # color (the red channel is the stored depth, ES 3.0 3.8.14)
    framebuffer(gl)
    dtex = texture_2d(gl, gl.DEPTH_COMPONENT24, S, S)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dtex, 0)
    gl.drawBuffers([gl.NONE])
    gl.readBuffer(gl.NONE)
    status = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
    gl.viewport(0, 0, S, S)
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    draw_solid(gl, gl.TRIANGLE_STRIP, [(-1, -1, -0.5, 1), (1, -1, 0.5, 1), (-1, 1, -0.5, 1),
                                       (1, 1, 0.5, 1)], [1, 1, 1, 1])
    gl.disable(gl.DEPTH_TEST)
    show_texture(gl, canvas, dtex, lookup="vec4(texture(u_tex, v_uv).r, 0.0, 0.0, 1.0)")
    return np.array([status], np.int64)


register("fbo_depth_texture_sampled", _depth_texture_sampled)


def _shadow_lookup(gl, canvas):
    # depth rendered from a "light", then compared with sampler2DShadow (NEAREST: one
    # texel compared, no PCF): lit where the reference is <= the stored depth
    framebuffer(gl)
    dtex = texture_2d(gl, gl.DEPTH_COMPONENT32F, S, S)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dtex, 0)
    gl.drawBuffers([gl.NONE])
    gl.viewport(0, 0, S, S)
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    draw_solid(gl, gl.TRIANGLES, [(-0.8, -0.8, -0.25, 1), (0.8, -0.5, -0.25, 1),
                                  (0.0, 0.8, -0.25, 1)], [1, 1, 1, 1])
    gl.disable(gl.DEPTH_TEST)
    # the receiver plane at depth 0.5 (window z 0.75 > 0.375 where the occluder is)
    show_texture(gl, canvas, dtex, sampler="sampler2DShadow",
                 lookup="vec4(vec3(0.25 + 0.75 * texture(u_tex, vec3(v_uv, 0.75))), 1.0)")


register("fbo_shadow_sampler_lookup", _shadow_lookup)


# -- faces, layers and levels ----------------------------------------------------------

def _attach_layers(gl, canvas):
    framebuffer(gl)
    arr = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, arr)
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA8, S, S, 3)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.texStorage2D(gl.TEXTURE_CUBE_MAP, 1, gl.RGBA8, S, S)
    vol = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_3D, vol)
    gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RGBA8, S, S, 4)
    gl.viewport(0, 0, S, S)
    out = []
    targets = [lambda: gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                                  arr, 0, 2),
               lambda: gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                               gl.TEXTURE_CUBE_MAP_NEGATIVE_Y, cube, 0),
               lambda: gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                                  vol, 0, 3)]
    for k, attach in enumerate(targets):
        attach()
        out.append(np.array([gl.checkFramebufferStatus(gl.FRAMEBUFFER)], np.int64))
        gl.clearColor(0.1 * k, 0.5, 0.2, 1)
        gl.clear(gl.COLOR_BUFFER_BIT)
        draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1 + k * 0.5), (0, 1)], [1, 0.25 * k, 0, 1])
        out.append(read(gl, S, S))
    # sample them: array layer 2 in the left third, cube -Y in the middle, 3D slice 3
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    for k, (tex, target, sampler, coord) in enumerate([
            (arr, gl.TEXTURE_2D_ARRAY, "sampler2DArray", "vec3(v_uv, 2.0)"),
            (cube, gl.TEXTURE_CUBE_MAP, "samplerCube",
             "vec3(v_uv.x * 2.0 - 1.0, -1.0, 1.0 - v_uv.y * 2.0)"),
            (vol, gl.TEXTURE_3D, "sampler3D", "vec3(v_uv, 3.5 / 4.0)")]):
        gl.bindTexture(target, tex)
        gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
        gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
        gl.enable(gl.SCISSOR_TEST)
        gl.scissor(k * 11, 0, 11, canvas.height)
        show_texture(gl, canvas, tex, target=target, sampler=sampler,
                     lookup=f"texture(u_tex, {coord})")
        gl.disable(gl.SCISSOR_TEST)
    return out


register("fbo_attach_array_layer_cube_face_3d_slice", _attach_layers)


def _render_to_level(gl, canvas):
    framebuffer(gl)
    tex = texture_2d(gl, gl.RGBA8, S, S, levels=3)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST)
    out = []
    for level in range(3):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex,
                                level)
        size = S >> level
        gl.viewport(0, 0, size, size)
        gl.clearColor(level / 2.0, 1 - level / 2.0, 0.5, 1)
        gl.clear(gl.COLOR_BUFFER_BIT)
        draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (-1, 1)], [1, 1, 1, 1])
        out.append(read(gl, size, size))
        out.append(np.array([gl.getFramebufferAttachmentParameter(
            gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL)],
            np.int64))
    show_texture(gl, canvas, tex, lookup="textureLod(u_tex, v_uv, v_uv.x * 3.0)")
    return out


register("fbo_render_to_mip_levels", _render_to_level)


# -- copyTexImage2D from a framebuffer object ------------------------------------------

def _copy_from_fbo(gl, canvas):
    fb, src = color_target(gl, gl.RGBA8, S, S)
    pattern(gl)
    dst = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, dst)
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 3, 12, 10, 0)
    err1 = gl.getError()
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 6, 5, 0, 0, 5, 4)
    err2 = gl.getError()
    rgb = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, rgb)
    gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGB, 0, 0, S, S, 0)   # drops alpha
    err3 = gl.getError()
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.bindTexture(gl.TEXTURE_2D, dst)
    show_texture(gl, canvas, dst)
    return np.array([err1, err2, err3], np.int64)


register("fbo_copy_tex_image_from_fbo", _copy_from_fbo)


def _copy_from_fbo_to_r8(gl, canvas):
    # copies into formats with fewer components (ES 3.0 table 3.15): R8 takes red
    fb, src = color_target(gl, gl.RGBA8, S, S)
    pattern(gl)
    dst = texture_2d(gl, gl.R8, S, S)
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 0, 0, S, S)
    err = gl.getError()
    show_texture(gl, canvas, dst)
    return np.array([err], np.int64)


register("fbo_copy_tex_sub_image_to_r8", _copy_from_fbo_to_r8)


# -- completeness ----------------------------------------------------------------------

def _status_steps(gl):
    """(label, set-up) pairs; each runs on a fresh framebuffer."""
    def tex(fmt, w=S, h=S):
        return texture_2d(gl, fmt, w, h)

    def attach(point, t, level=0):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, point, gl.TEXTURE_2D, t, level)

    def rb_attach(point, fmt, w=S, h=S, samples=0):
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER,
                                   renderbuffer(gl, fmt, w, h, samples))

    c0, depth, stencil = gl.COLOR_ATTACHMENT0, gl.DEPTH_ATTACHMENT, gl.STENCIL_ATTACHMENT

    def no_image():
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        attach(c0, t)

    def deleted_renderbuffer():
        rb = renderbuffer(gl, gl.RGBA8, S, S)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, c0, gl.RENDERBUFFER, rb)
        gl.deleteRenderbuffer(rb)        # detached from the bound framebuffer

    def snorm():
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8_SNORM, S, S, 0, gl.RGBA, gl.BYTE, None)
        attach(c0, t)

    def luminance():
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.LUMINANCE, S, S, 0, gl.LUMINANCE,
                      gl.UNSIGNED_BYTE, None)
        attach(c0, t)

    def same_image_twice():
        t = tex(gl.RGBA8)
        attach(c0, t)
        attach(c0 + 1, t)

    return [
        ("complete", lambda: attach(c0, tex(gl.RGBA8))),
        ("missing", lambda: None),
        ("level_without_image", no_image),
        ("deleted_renderbuffer", deleted_renderbuffer),
        ("depth_format_at_color", lambda: attach(c0, tex(gl.DEPTH_COMPONENT16))),
        ("color_format_at_depth", lambda: (attach(c0, tex(gl.RGBA8)),
                                           attach(depth, tex(gl.RGBA8)))),
        ("stencil_only_at_depth", lambda: (attach(c0, tex(gl.RGBA8)),
                                           rb_attach(depth, gl.STENCIL_INDEX8))),
        ("snorm_color", snorm),
        ("luminance_color", luminance),
        ("rgb9_e5_color", lambda: attach(c0, tex(gl.RGB9_E5))),
        ("srgb8_color", lambda: attach(c0, tex(gl.SRGB8))),
        ("rgb32f_color", lambda: attach(c0, tex(gl.RGB32F))),
        ("rgba32f_without_extension", lambda: attach(c0, tex(gl.RGBA32F))),
        ("rgb16i_color", lambda: attach(c0, tex(gl.RGB16I))),
        ("mixed_sizes", lambda: (attach(c0, tex(gl.RGBA8)), attach(c0 + 1, tex(gl.RGBA8, 8, S)))),
        ("mixed_sizes_depth", lambda: (attach(c0, tex(gl.RGBA8)),
                                       rb_attach(depth, gl.DEPTH_COMPONENT16, S, 8))),
        ("mixed_samples", lambda: (rb_attach(c0, gl.RGBA8, samples=4),
                                   rb_attach(depth, gl.DEPTH_COMPONENT16))),
        ("samples_with_texture", lambda: (rb_attach(c0, gl.RGBA8, samples=4),
                                          attach(c0 + 1, tex(gl.RGBA8)))),
        ("multisample_all_4", lambda: (rb_attach(c0, gl.RGBA8, samples=4),
                                       rb_attach(gl.DEPTH_STENCIL_ATTACHMENT,
                                                 gl.DEPTH24_STENCIL8, samples=4))),
        ("separate_depth_and_stencil", lambda: (attach(c0, tex(gl.RGBA8)),
                                                rb_attach(depth, gl.DEPTH_COMPONENT16),
                                                rb_attach(stencil, gl.STENCIL_INDEX8))),
        ("depth_stencil_same_image", lambda: (attach(c0, tex(gl.RGBA8)),
                                              attach(gl.DEPTH_STENCIL_ATTACHMENT,
                                                     tex(gl.DEPTH24_STENCIL8)))),
        ("webgl_depth_stencil_renderbuffer", lambda: (
            attach(c0, tex(gl.RGBA8)), rb_attach(gl.DEPTH_STENCIL_ATTACHMENT,
                                                 gl.DEPTH_STENCIL))),
        ("same_image_twice", same_image_twice),
        ("depth_only", lambda: attach(depth, tex(gl.DEPTH_COMPONENT24))),
        ("integer_and_float_mixed", lambda: (attach(c0, tex(gl.RGBA8UI)),
                                             attach(c0 + 1, tex(gl.RGBA8)))),
    ]


def _statuses(gl, canvas):
    out = []
    for label, setup in _status_steps(gl):
        fb = framebuffer(gl)
        setup()
        err = gl.getError()
        status = gl.checkFramebufferStatus(gl.FRAMEBUFFER)
        read_status = gl.checkFramebufferStatus(gl.READ_FRAMEBUFFER)
        out += [err, status, read_status]
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.deleteFramebuffer(fb)
    return np.array(out, np.int64)


register("fbo_status_each_rule", _statuses)


def _webgl1_statuses(gl, canvas):
    # WebGL 1.0 6.6: DEPTH_STENCIL renderbuffers go to DEPTH_STENCIL_ATTACHMENT, and
    # WebGL 1 has only its own renderbuffer formats (5.14.7)
    def color():
        t = gl.createTexture()
        gl.bindTexture(gl.TEXTURE_2D, t)
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, S, S, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)

    def rb(point, fmt):
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER,
                                   renderbuffer(gl, fmt, S, S))
    steps = [
        lambda: (color(), rb(gl.DEPTH_STENCIL_ATTACHMENT, gl.DEPTH_STENCIL)),
        lambda: (color(), rb(gl.DEPTH_ATTACHMENT, gl.DEPTH_STENCIL)),
        lambda: (color(), rb(gl.STENCIL_ATTACHMENT, gl.DEPTH_STENCIL)),
        lambda: (color(), rb(gl.DEPTH_ATTACHMENT, gl.DEPTH_COMPONENT16)),
        lambda: (color(), rb(gl.STENCIL_ATTACHMENT, gl.DEPTH_COMPONENT16)),
        lambda: (color(), rb(gl.DEPTH_ATTACHMENT, gl.DEPTH_COMPONENT16),
                 rb(gl.STENCIL_ATTACHMENT, gl.STENCIL_INDEX8)),
        lambda: rb(gl.COLOR_ATTACHMENT0, gl.RGB565),
        lambda: rb(gl.COLOR_ATTACHMENT0, gl.RGBA4),
        lambda: rb(gl.COLOR_ATTACHMENT0, 0x8058),        # RGBA8: not WebGL 1's
    ]
    out = []
    for setup in steps:
        fb = framebuffer(gl)
        setup()
        out += [gl.getError(), gl.checkFramebufferStatus(gl.FRAMEBUFFER)]
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.deleteFramebuffer(fb)
    return np.array(out, np.int64)


register("fbo_status_webgl1_depth_stencil_rules", _webgl1_statuses, context="webgl")


def _incomplete_operations(gl, canvas):
    # every drawing and reading call on an incomplete framebuffer:
    # INVALID_FRAMEBUFFER_OPERATION, nothing done (ES 3.0 4.4.4.4)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [0, 1, 0, 1])   # canvas
    framebuffer(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                            texture_2d(gl, gl.RGBA8, S, S), 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D,
                            texture_2d(gl, gl.RGBA8, 8, 8), 0)      # WebGL: dimensions
    pixels = np.full(16, 7, np.uint8)
    dst = gl.createTexture()
    prog = gl.getParameter(gl.CURRENT_PROGRAM)
    errs = errors(gl, [
        lambda: gl.checkFramebufferStatus(gl.FRAMEBUFFER),
        lambda: gl.clear(gl.COLOR_BUFFER_BIT),
        lambda: gl.clearBufferfv(gl.COLOR, 0, f32([1, 0, 0, 1])),
        lambda: gl.drawArrays(gl.TRIANGLES, 0, 3),
        lambda: gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, pixels),
        lambda: (gl.bindTexture(gl.TEXTURE_2D, dst),
                 gl.copyTexImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 0, 0, 4, 4, 0)),
        lambda: (gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None),
                 gl.blitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, gl.COLOR_BUFFER_BIT, gl.NEAREST)),
    ])
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.useProgram(prog)
    return [errs, pixels]


register("fbo_incomplete_operations_fail", _incomplete_operations)


def _attachment_errors(gl, canvas):
    tex = texture_2d(gl, gl.RGBA8, S, S, levels=2)
    arr = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, arr)
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA8, S, S, 2)
    fb = gl.createFramebuffer()
    return errors(gl, [
        # the default framebuffer takes no attachments
        lambda: gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                        gl.TEXTURE_2D, tex, 0),
        lambda: gl.bindFramebuffer(gl.FRAMEBUFFER, fb),
        lambda: gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                        gl.TEXTURE_2D, tex, 1),
        lambda: gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                        gl.TEXTURE_2D, tex, 20),               # level
        lambda: gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                        gl.TEXTURE_CUBE_MAP_POSITIVE_X, tex, 0),   # target
        lambda: gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, arr, 0, 1),
        lambda: gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, arr, 0, -1),
        lambda: gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, tex, 0, 0),
        lambda: gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                           gl.RENDERBUFFER, gl.createRenderbuffer()),
        lambda: gl.framebufferTexture2D(gl.TEXTURE_2D, gl.COLOR_ATTACHMENT0,
                                        gl.TEXTURE_2D, tex, 0),                # target
        lambda: gl.checkFramebufferStatus(gl.RENDERBUFFER),
        lambda: gl.drawBuffers([gl.COLOR_ATTACHMENT1]),                        # not i-th
        lambda: gl.drawBuffers([gl.BACK]),
        lambda: gl.readBuffer(gl.BACK),
        lambda: gl.readBuffer(gl.COLOR_ATTACHMENT3),
        lambda: gl.bindFramebuffer(gl.FRAMEBUFFER, None),
        lambda: gl.drawBuffers([gl.COLOR_ATTACHMENT0]),
        lambda: gl.drawBuffers([gl.BACK]),
        lambda: gl.drawBuffers([gl.NONE]),
        lambda: gl.readBuffer(gl.COLOR_ATTACHMENT0),
        lambda: gl.readBuffer(gl.NONE),
    ])


register("fbo_attachment_and_buffer_errors", _attachment_errors)


# -- queries -----------------------------------------------------------------------------

_PNAMES = ["OBJECT_TYPE", "TEXTURE_LEVEL", "TEXTURE_CUBE_MAP_FACE", "TEXTURE_LAYER",
           "RED_SIZE", "GREEN_SIZE", "BLUE_SIZE", "ALPHA_SIZE", "DEPTH_SIZE",
           "STENCIL_SIZE", "COMPONENT_TYPE", "COLOR_ENCODING"]


def _attachment_queries(gl, canvas):
    gl.getExtension("EXT_color_buffer_float")
    framebuffer(gl)
    color = [texture_2d(gl, f, S, S, levels=2) for f in
             (gl.RGBA8, gl.SRGB8_ALPHA8, gl.R16F, gl.RGBA32UI, gl.RG8I)]
    for i, t in enumerate(color):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D,
                                t, i % 2)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.texStorage2D(gl.TEXTURE_CUBE_MAP, 1, gl.RGB10_A2, S, S)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT5,
                            gl.TEXTURE_CUBE_MAP_POSITIVE_Z, cube, 0)
    arr = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, arr)
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGB565, S, S, 3)
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT6, arr, 0, 2)
    ds = renderbuffer(gl, gl.DEPTH32F_STENCIL8, S, S)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    out = []
    points = [gl.COLOR_ATTACHMENT0 + i for i in range(8)] + [gl.DEPTH_ATTACHMENT,
                                                             gl.STENCIL_ATTACHMENT]
    for point in points:
        kind = gl.getFramebufferAttachmentParameter(
            gl.FRAMEBUFFER, point, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
        gl.getError()
        for p in (_PNAMES if kind != gl.NONE else _PNAMES[:1]):
            if kind == gl.RENDERBUFFER and "TEXTURE" in p:
                continue
            # ES 3.0 6.1.13 gives stencil no component type ("only color buffers may
            # have integer components"): Mesa answers desktop GL's INDEX, ANGLE
            # UNSIGNED_NORMALIZED (its format table), pygl UNSIGNED_INT; not compared
            if point == gl.STENCIL_ATTACHMENT and p == "COMPONENT_TYPE":
                continue
            v = gl.getFramebufferAttachmentParameter(
                gl.FRAMEBUFFER, point, getattr(gl, "FRAMEBUFFER_ATTACHMENT_" + p))
            out += [-1 if v is None else int(v), gl.getError()]
    # the attached objects themselves
    names = [gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, p,
                                                  gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
             for p in points]
    expected = color + [cube, arr, None, ds, ds]
    out += [int(a is b) for a, b in zip(names, expected)]
    # DEPTH_STENCIL_ATTACHMENT of one image is queryable; COMPONENT_TYPE of it is not
    for pname in ("FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE", "FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE"):
        v = gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                                                 getattr(gl, pname))
        out += [-1 if v is None else int(v), gl.getError()]
    return np.array(out, np.int64)


register("fbo_get_attachment_parameter_every_pname", _attachment_queries)


def _default_attachment_queries(gl, canvas):
    # the default framebuffer: BACK / DEPTH / STENCIL, object type FRAMEBUFFER_DEFAULT
    out = []
    for point in (gl.BACK, gl.DEPTH, gl.STENCIL):
        for p in ("OBJECT_TYPE", "RED_SIZE", "ALPHA_SIZE", "DEPTH_SIZE", "STENCIL_SIZE"):
            v = gl.getFramebufferAttachmentParameter(
                gl.FRAMEBUFFER, point, getattr(gl, "FRAMEBUFFER_ATTACHMENT_" + p))
            out += [-1 if v is None else int(v), gl.getError()]
    v = gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                             gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    out += [-1 if v is None else int(v), gl.getError()]
    return np.array(out, np.int64)


register("fbo_default_framebuffer_attachment_queries", _default_attachment_queries,
         attrs={"depth": True, "stencil": True})


def _renderbuffer_queries(gl, canvas):
    out = []
    for fmt, samples in (("RGBA8", 0), ("RGB565", 0), ("RGBA4", 4), ("SRGB8_ALPHA8", 4),
                         ("R16UI", 0), ("DEPTH24_STENCIL8", 4), ("DEPTH_COMPONENT32F", 0),
                         ("STENCIL_INDEX8", 0)):
        renderbuffer(gl, getattr(gl, fmt), 13, 7, samples)
        for p in ("WIDTH", "HEIGHT", "INTERNAL_FORMAT", "SAMPLES", "RED_SIZE", "GREEN_SIZE",
                  "BLUE_SIZE", "ALPHA_SIZE", "DEPTH_SIZE", "STENCIL_SIZE"):
            v = gl.getRenderbufferParameter(gl.RENDERBUFFER, getattr(gl, "RENDERBUFFER_" + p))
            out += [-1 if v is None else int(v), gl.getError()]
    return np.array(out, np.int64)


register("fbo_renderbuffer_parameters", _renderbuffer_queries)


def _renderbuffer_errors(gl, canvas):
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    max_samples = gl.getParameter(gl.MAX_SAMPLES)
    rgba8 = gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA8, gl.SAMPLES)
    r8ui = gl.getInternalformatParameter(gl.RENDERBUFFER, gl.R8UI, gl.SAMPLES)
    errs = errors(gl, [
        lambda: gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA, 4, 4),        # unsized
        lambda: gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8_SNORM, 4, 4),
        lambda: gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA16F, 4, 4),     # no ext
        lambda: gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, -1, 4),
        lambda: gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 1 << 20, 4),
        lambda: gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 4, gl.RGBA8UI, 4, 4),
        lambda: gl.renderbufferStorageMultisample(gl.RENDERBUFFER, max_samples + 1,
                                                  gl.RGBA8, 4, 4),
        lambda: gl.renderbufferStorageMultisample(gl.RENDERBUFFER, -1, gl.RGBA8, 4, 4),
        lambda: gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 4, gl.RGBA8, 4, 4),
        lambda: gl.renderbufferStorage(gl.TEXTURE_2D, gl.RGBA8, 4, 4),
    ])
    return [errs, np.array([max_samples >= 4, 4 in list(rgba8), len(r8ui),
                            list(rgba8) == sorted(rgba8, reverse=True)], np.int64)]


register("fbo_renderbuffer_storage_errors_and_sample_counts", _renderbuffer_errors)


def _invalidate(gl, canvas):
    fb, tex = color_target(gl, gl.RGBA8, S, S)
    ds = renderbuffer(gl, gl.DEPTH24_STENCIL8, S, S)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    errs = errors(gl, [
        lambda: gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT0,
                                                          gl.DEPTH_STENCIL_ATTACHMENT]),
        lambda: gl.invalidateSubFramebuffer(gl.FRAMEBUFFER, [gl.DEPTH_ATTACHMENT],
                                            2, 2, 4, 4),
        lambda: gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.BACK]),
        lambda: gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT7]),
        lambda: gl.invalidateSubFramebuffer(gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT0],
                                            0, 0, -1, 4),
        lambda: gl.bindFramebuffer(gl.FRAMEBUFFER, None),
        lambda: gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR, gl.DEPTH]),
        lambda: gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR_ATTACHMENT0]),
    ])
    # an invalidated framebuffer is drawn again from a clear: defined again
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [1, 1, 0, 1])
    return [errs, read(gl, S, S)]


register("fbo_invalidate_framebuffer", _invalidate)


# -- feedback loops ------------------------------------------------------------------------

def _feedback_loops(gl, canvas):
    # WebGL 2.0 section 5: sampling a texture image that the draw renders into is
    # INVALID_OPERATION, and nothing is drawn; another level of it is fine
    framebuffer(gl)
    tex = texture_2d(gl, gl.RGBA8, S, S, levels=2)
    prog = program(gl, """#version 300 es
in vec2 a_pos;
void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }""", """#version 300 es
precision highp float;
uniform sampler2D u_tex;
out vec4 o;
void main() { o = texture(u_tex, vec2(0.5)) + vec4(0.25, 0.5, 0.0, 1.0); }""",
                   attribs={"a_pos": 0})
    gl.uniform1i(gl.getUniformLocation(prog, "u_tex"), 3)
    gl.activeTexture(gl.TEXTURE3)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.activeTexture(gl.TEXTURE0)

    def attach(level):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex,
                                level)
        gl.viewport(0, 0, S >> level, S >> level)

    def draw():
        full_quad(gl, prog)

    out = errors(gl, [
        lambda: attach(0), draw,                                     # loop: level 0
        lambda: attach(1), draw,                                     # level 1: fine
        lambda: gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER,
                                 gl.NEAREST_MIPMAP_NEAREST), draw,   # now sampled: loop
        lambda: gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 0), draw,   # fine
        lambda: gl.bindTexture(gl.TEXTURE_2D, None), draw,   # unit 0 is not the sampler's
    ])
    level1 = read(gl, S >> 1, S >> 1)
    attach(0)
    return [out, level1, read(gl, S, S)]


register("fbo_feedback_loop_errors", _feedback_loops)


# -- framebuffer state queries and the default framebuffer's attributes ------------------

_BITS = ("RED_BITS", "GREEN_BITS", "BLUE_BITS", "ALPHA_BITS", "DEPTH_BITS", "STENCIL_BITS",
         "SAMPLES", "SAMPLE_BUFFERS")


def _bits(gl, canvas):
    # getParameter(*_BITS, SAMPLES, SAMPLE_BUFFERS) describe the draw framebuffer
    # (ES 3.0 6.1.3, table 6.x "implementation dependent pixel depths")
    out = [gl.getParameter(getattr(gl, p)) for p in _BITS]
    for color, depth, samples in (("RGB565", "DEPTH_COMPONENT16", 0),
                                  ("RGBA4", "DEPTH24_STENCIL8", 0),
                                  ("RGB10_A2", "DEPTH32F_STENCIL8", 0),
                                  ("RGBA8", "DEPTH24_STENCIL8", 4),
                                  ("R8", None, 0), ("RG16UI", "DEPTH_COMPONENT32F", 0)):
        fb = framebuffer(gl)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER,
                                   renderbuffer(gl, getattr(gl, color), 8, 8, samples))
        if depth:
            point = gl.DEPTH_STENCIL_ATTACHMENT if "STENCIL" in depth else gl.DEPTH_ATTACHMENT
            gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER,
                                       renderbuffer(gl, getattr(gl, depth), 8, 8, samples))
        out += [gl.getParameter(getattr(gl, p)) for p in _BITS]
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.deleteFramebuffer(fb)
    out.append(gl.getError())
    return np.array(out, np.int64)


register("fbo_get_parameter_bits_and_samples", _bits, attrs={"stencil": True})


def _alpha_false_dst_alpha(gl, canvas):
    # alpha: false: the drawing buffer has no alpha, so blending sees DST_ALPHA = 1
    # (WebGL 1.0 2.2) and alpha reads back as 1 whatever is written
    gl.clearColor(0.5, 0.25, 0.0, 0.0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFuncSeparate(gl.ONE_MINUS_DST_ALPHA, gl.DST_ALPHA, gl.ONE, gl.ZERO)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0, 1), [1, 1, 1, 0.25])
    gl.blendFunc(gl.DST_ALPHA, gl.ZERO)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(0, -1, 1, 1), [0.0, 0.75, 1, 0.5])
    return read(gl, 32, 32)


register("default_framebuffer_alpha_false_dst_alpha_is_one", _alpha_false_dst_alpha,
         attrs={"alpha": False})


def _no_depth_no_stencil(gl, canvas):
    # depth: false, stencil: false: the tests pass as if the buffers were absent
    # (ES 3.0 4.1.5 / 4.1.6: no depth buffer -> the depth test always passes)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.NEVER)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.NEVER, 0, 0xFF)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [0.2, 0.8, 0.4, 1])
    return np.array([gl.getParameter(gl.DEPTH_BITS), gl.getParameter(gl.STENCIL_BITS)],
                    np.int64)


register("default_framebuffer_without_depth_and_stencil", _no_depth_no_stencil,
         attrs={"depth": False, "stencil": False})


# -- mixed-format MRT, every cube face, copies into layers --------------------------------

def _mrt_mixed_formats(gl, canvas):
    # one draw into RGBA8 + RGBA16F + RGBA32UI + R8 at once, blending on: the fixed-
    # point buffers clamp and blend, the float one blends unclamped, the integer one is
    # written as is (ES 3.0 4.1.7: blending does not apply to integer buffers)
    gl.getExtension("EXT_color_buffer_float")
    framebuffer(gl)
    texs = []
    for i, fmt in enumerate((gl.RGBA8, gl.RGBA16F, gl.RGBA32UI, gl.R8)):
        texs.append(texture_2d(gl, fmt, S, S))
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D,
                                texs[-1], 0)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0 + i for i in range(4)])
    gl.viewport(0, 0, S, S)
    gl.clearBufferfv(gl.COLOR, 0, f32([0.25, 0.5, 0.75, 1.0]))
    gl.clearBufferfv(gl.COLOR, 1, f32([2.0, -1.0, 0.5, 1.0]))
    gl.clearBufferuiv(gl.COLOR, 2, np.array([7, 8, 9, 10], np.uint32))
    gl.clearBufferfv(gl.COLOR, 3, f32([0.5, 0, 0, 0]))
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    prog = quad_program(gl, """#version 300 es
precision highp float;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out uvec4 o2;
layout(location = 3) out vec4 o3;
void main() {
    vec2 p = floor(gl_FragCoord.xy);
    o0 = vec4(p.x / 8.0, p.y / 16.0, 0.5, 0.25);
    o1 = vec4(p.x * 0.5, -p.y, 0.25, 2.0);
    o2 = uvec4(p.x, p.y, p.x * p.y, 4000000000u);
    o3 = vec4(p.y / 32.0, 1.0, 1.0, 1.0);
}""")
    full_quad(gl, prog)
    gl.disable(gl.BLEND)
    out = []
    for i, (fmt, type) in enumerate([(gl.RGBA, gl.UNSIGNED_BYTE), (gl.RGBA, gl.FLOAT),
                                     (gl.RGBA_INTEGER, gl.UNSIGNED_INT),
                                     (gl.RGBA, gl.UNSIGNED_BYTE)]):
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
        out.append(read(gl, S, S, fmt, type))
    show_texture(gl, canvas, texs[0])
    return out


register("fbo_mrt_mixed_formats_with_blending", _mrt_mixed_formats)


def _cube_faces(gl, canvas):
    # each face of a cube map rendered with its own color, then the cube sampled along
    # the six axis directions (one band of the canvas each)
    framebuffer(gl)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    gl.texStorage2D(gl.TEXTURE_CUBE_MAP, 1, gl.RGBA8, S, S)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.viewport(0, 0, S, S)
    statuses = []
    for face in range(6):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, cube, 0)
        statuses.append(gl.checkFramebufferStatus(gl.FRAMEBUFFER))
        gl.clearColor((face & 1) * 0.75, ((face >> 1) & 1) * 0.75, (face >> 2) * 0.75 + 0.2, 1)
        gl.clear(gl.COLOR_BUFFER_BIT)
        draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (-1, 1)], [1, face / 5.0, 0.5, 1])
    show_texture(gl, canvas, cube, target=gl.TEXTURE_CUBE_MAP, sampler="samplerCube",
                 lookup="texture(u_tex, vec3[6](vec3(1, v_uv.y * 2.0 - 1.0, v_uv.x * 2.0 - 1.0),"
                        " vec3(-1, v_uv.y * 2.0 - 1.0, v_uv.x * 2.0 - 1.0),"
                        " vec3(v_uv.x * 2.0 - 1.0, 1, v_uv.y * 2.0 - 1.0),"
                        " vec3(v_uv.x * 2.0 - 1.0, -1, v_uv.y * 2.0 - 1.0),"
                        " vec3(v_uv.x * 2.0 - 1.0, v_uv.y * 2.0 - 1.0, 1),"
                        " vec3(v_uv.x * 2.0 - 1.0, v_uv.y * 2.0 - 1.0, -1))"
                        "[min(int(v_uv.x * 6.0), 5)] * vec3(1.0, 0.999, 0.999))")
    return np.array(statuses, np.int64)


register("fbo_render_every_cube_face", _cube_faces, size=(48, 16))


def _copy_into_layer(gl, canvas):
    # copyTexSubImage3D from a framebuffer object into layer 1 of a 2D array texture,
    # then the layer sampled
    fb, src = color_target(gl, gl.RGBA8, S, S)
    pattern(gl)
    arr = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, arr)
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA8, S, S, 3)
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.copyTexSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 2, 3, 1, 0, 0, 12, 10)
    err = gl.getError()
    show_texture(gl, canvas, arr, target=gl.TEXTURE_2D_ARRAY, sampler="sampler2DArray",
                 lookup="texture(u_tex, vec3(v_uv, 1.0))")
    return np.array([err], np.int64)


register("fbo_copy_tex_sub_image_3d_into_layer", _copy_into_layer)
