"""blitFramebuffer (ES 3.0 4.3.3, WebGL 2.0 3.7.4): NEAREST 1:1, scaled up and down
with NEAREST and LINEAR, flipped by negative extents, color + depth + stencil, the
resolve of a 4-sample renderbuffer, scissored blits, and the error rules.

Sources are patterns with a distinct value per pixel (framebuffer_util), blitted to
the canvas (antialias: false: a multisampled canvas cannot be blitted into, ES 3.0).
NEAREST is exact.  No scaled case maps a destination pixel centre exactly onto a
texel boundary (odd source extents, or a 2x scale), where floor() of the mapped
coordinate would depend on the last bit of its arithmetic: llvmpipe computes it in
float and lands below a boundary that exact arithmetic hits.  LINEAR is within 1/255:
the reference filters through llvmpipe's 8-bit texture weights, pygl computes the
weights of ES 3.0 3.8.10 in its own fixed point, and a weighted sum may round to the
neighbouring level.
"""
import numpy as np

from .framebuffer_util import (color_target, errors, framebuffer, int_pattern, pattern,
                               read, renderbuffer, texture_2d)
from .util import draw_solid, quad, register, show_stencil

_CANVAS = {"antialias": False}
_LINEAR_WHY = ("LINEAR blit: 8-bit bilinear weights (llvmpipe's texture filter vs "
               "pygl's) may round a weighted sum to the neighbouring level")


def _source(gl, w=16, h=16, fmt=None):
    """A read framebuffer holding the pattern; the canvas bound for drawing."""
    fb, tex = color_target(gl, fmt or gl.RGBA8, w, h)
    pattern(gl)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight)
    gl.clearColor(0.25, 0.25, 0.25, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    return fb


def _blit(src, dst, filter="NEAREST"):
    def fn(gl, canvas):
        _source(gl)
        gl.blitFramebuffer(*src, *dst, gl.COLOR_BUFFER_BIT, getattr(gl, filter))
        return np.array([gl.getError()], np.int64)
    return fn


for _name, (_src, _dst, _filter) in {
        "nearest_1to1": ((0, 0, 16, 16), (8, 8, 24, 24), "NEAREST"),
        "nearest_subrect": ((3, 5, 11, 14), (1, 2, 9, 11), "NEAREST"),
        "nearest_scale_up_2x": ((0, 0, 16, 16), (0, 0, 32, 32), "NEAREST"),
        "nearest_scale_up_odd": ((2, 1, 9, 8), (3, 0, 30, 31), "NEAREST"),
        "nearest_scale_down": ((0, 0, 15, 15), (5, 5, 16, 12), "NEAREST"),
        "nearest_flip_x": ((16, 0, 0, 16), (0, 0, 32, 32), "NEAREST"),
        "nearest_flip_y_dst": ((0, 0, 16, 16), (4, 28, 20, 4), "NEAREST"),
        "nearest_flip_both": ((15, 15, 0, 0), (30, 2, 2, 30), "NEAREST"),
        "nearest_src_outside": ((-4, -4, 12, 12), (0, 0, 32, 32), "NEAREST"),
        "linear_1to1": ((0, 0, 16, 16), (8, 8, 24, 24), "LINEAR"),
        "linear_scale_up": ((0, 0, 16, 16), (0, 0, 32, 32), "LINEAR"),
        "linear_scale_up_odd": ((2, 1, 9, 8), (3, 0, 30, 31), "LINEAR"),
        "linear_scale_down": ((0, 0, 15, 15), (5, 5, 16, 12), "LINEAR"),
        "linear_flip": ((16, 0, 0, 16), (0, 32, 32, 0), "LINEAR")}.items():
    if _filter == "LINEAR" and _name != "linear_1to1":
        register(f"blit_{_name}", _blit(_src, _dst, _filter), attrs=_CANVAS, tol=1,
                 why=_LINEAR_WHY)
    else:
        register(f"blit_{_name}", _blit(_src, _dst, _filter), attrs=_CANVAS)


def _scissored(gl, canvas):
    # the scissor test applies to the blit's destination (ES 3.0 4.3.3)
    _source(gl)
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(5, 3, 17, 20)
    gl.blitFramebuffer(0, 0, 16, 16, 0, 0, 32, 32, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.disable(gl.SCISSOR_TEST)


register("blit_scissored", _scissored, attrs=_CANVAS)


def _to_texture_and_back(gl, canvas):
    # FBO to FBO (RGBA8 -> RGBA8 texture), then the copy to the canvas
    src = _source(gl)
    dst, tex = color_target(gl, gl.RGBA8, 16, 16)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.blitFramebuffer(0, 0, 16, 16, 16, 0, 0, 16, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 16, 16, 0, 0, 32, 32, gl.COLOR_BUFFER_BIT, gl.NEAREST)


register("blit_fbo_to_fbo_to_canvas", _to_texture_and_back, attrs=_CANVAS)


def _from_canvas(gl, canvas):
    # the (single-sample) canvas as the read framebuffer
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [1, 0.5, 0, 1])
    dst, tex = color_target(gl, gl.RGBA8, 16, 16)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 32, 32, 0, 0, 16, 16, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst)
    return read(gl, 16, 16)


register("blit_from_canvas", _from_canvas, attrs=_CANVAS)


def _mrt_destination(gl, canvas):
    # one read buffer into every draw buffer (ES 3.0 4.3.3)
    _source(gl)
    dst = framebuffer(gl, gl.DRAW_FRAMEBUFFER)
    for i in range(3):
        gl.framebufferTexture2D(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i,
                                gl.TEXTURE_2D, texture_2d(gl, gl.RGBA8, 16, 16), 0)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.NONE, gl.COLOR_ATTACHMENT2])
    gl.blitFramebuffer(0, 0, 16, 16, 16, 16, 0, 0, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst)
    out = []
    for i in range(3):
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
        out.append(read(gl, 16, 16))
    return out


register("blit_into_several_draw_buffers", _mrt_destination, attrs=_CANVAS)


def _depth_stencil(gl, canvas):
    # depth and stencil copied from an FBO into the canvas's DEPTH24_STENCIL8, then
    # made visible: a quad at z = 0 passes where the copied depth is farther, and the
    # copied stencil shown as red
    src = framebuffer(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                            texture_2d(gl, gl.RGBA8, 32, 32), 0)
    ds = renderbuffer(gl, gl.DEPTH24_STENCIL8, 32, 32)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0.5, 0.5, -0.5), [1, 1, 1, 1])
    draw_solid(gl, gl.TRIANGLES, [(-0.9, 0.9, 0.5), (0.9, 0.9, 0.5), (0.9, -0.9, 0.5)],
               [1, 1, 1, 1])
    gl.disable(gl.DEPTH_TEST)
    gl.disable(gl.STENCIL_TEST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 32, 32, 0, 0, 32, 32,
                       gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT, gl.NEAREST)
    err = gl.getError()
    show_stencil(gl, canvas)
    gl.enable(gl.DEPTH_TEST)
    gl.depthMask(False)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1, 0.0), [0, 0, 1, 1])
    gl.disable(gl.DEPTH_TEST)
    return np.array([err], np.int64)


register("blit_depth_and_stencil", _depth_stencil,
         attrs={**_CANVAS, "depth": True, "stencil": True})


def _resolve(gl, canvas):
    # a 4-sample RGBA8 renderbuffer, resolved by a 1:1 blit into the canvas
    ms = framebuffer(gl)
    rb = renderbuffer(gl, gl.RGBA8, 32, 32, samples=4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.clearColor(0, 0, 0.25, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    draw_solid(gl, gl.TRIANGLES, [(-0.93, -0.81), (0.87, -0.42), (-0.12, 0.91)], [1, 1, 1, 1])
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, ms)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 32, 32, 0, 0, 32, 32, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    return np.array([gl.getError()], np.int64)


register("blit_msaa_resolve_4x", _resolve, attrs=_CANVAS, tol=64, tol_pixels=40,
         why="MSAA edge pixels within one sample of four (a 1/4 step per channel); "
             "interiors exact")


def _errors(gl, canvas):
    gl.getExtension("EXT_color_buffer_float")
    src = _source(gl)
    ms = framebuffer(gl, gl.DRAW_FRAMEBUFFER)
    gl.framebufferRenderbuffer(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER,
                               renderbuffer(gl, gl.RGBA8, 16, 16, samples=4))
    ms_read = framebuffer(gl, gl.DRAW_FRAMEBUFFER)
    gl.framebufferRenderbuffer(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER,
                               renderbuffer(gl, gl.RGBA8, 16, 16, samples=4))
    ints, _ = color_target(gl, gl.RGBA8UI, 16, 16)
    floats, _ = color_target(gl, gl.RGBA16F, 16, 16)
    srgb, _ = color_target(gl, gl.SRGB8_ALPHA8, 16, 16)

    def bind(read, draw):
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read)
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, draw)

    def blit(mask=None, filter=None, dst=(0, 0, 16, 16)):
        gl.blitFramebuffer(0, 0, 16, 16, *dst, mask or gl.COLOR_BUFFER_BIT,
                           filter or gl.NEAREST)
    return errors(gl, [
        lambda: (bind(src, None), blit()),                           # fine
        lambda: (bind(src, ms), blit()),                             # into multisampled
        lambda: (bind(ms_read, None), blit()),                       # resolve: fine
        lambda: (bind(ms_read, None), blit(dst=(0, 0, 32, 32))),     # resolve + scale
        lambda: (bind(ms_read, srgb), blit()),                       # resolve, formats
        lambda: (bind(src, ints), blit()),                           # fixed -> integer
        lambda: (bind(ints, src), blit()),                           # integer -> fixed
        lambda: (bind(ints, ints), blit()),                          # the same image
        lambda: (bind(src, floats), blit()),                         # fixed -> float: fine
        lambda: (bind(src, None), blit(filter=gl.LINEAR)),           # fine
        lambda: (bind(src, None), blit(mask=gl.DEPTH_BUFFER_BIT, filter=gl.LINEAR)),
        lambda: (bind(src, None), blit(mask=0x1)),                   # bad mask bit
        lambda: (bind(src, None), blit(filter=gl.LINEAR_MIPMAP_LINEAR)),
        lambda: (bind(src, src), blit(dst=(16, 0, 32, 16))),         # same image
        lambda: (bind(None, None), blit()),                          # canvas onto itself
    ])


register("blit_errors", _errors, attrs=_CANVAS)


def _into_msaa_canvas(gl, canvas):
    # an antialiased canvas is multisampled: blitting into it is INVALID_OPERATION
    _source(gl)
    gl.blitFramebuffer(0, 0, 16, 16, 0, 0, 16, 16, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    return np.array([gl.getError()], np.int64)


register("blit_into_antialiased_canvas_fails", _into_msaa_canvas,
         attrs={"antialias": True},
         why="an MSAA canvas on purpose: the multisampled draw framebuffer refuses the "
             "blit (exact: nothing is drawn)")


def _integer_blit(gl, canvas):
    # integer to integer of the same signedness, NEAREST (ES 3.0 4.3.3)
    src, _ = color_target(gl, gl.RGBA16UI, 16, 16)
    int_pattern(gl, True, (4369, 4369, 2184, 291), (0, 0, 0, 0))
    dst, _ = color_target(gl, gl.RGBA16UI, 16, 16)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
    gl.blitFramebuffer(0, 0, 16, 16, 16, 16, 0, 0, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst)
    return [np.array([gl.getError()], np.int64),
            read(gl, 16, 16, gl.RGBA_INTEGER, gl.UNSIGNED_INT)]


register("blit_integer_flipped", _integer_blit)


def _srgb_blit(gl, canvas):
    # sRGB source decoded, linear destination written as is (ES 3.0 4.3.3)
    _source(gl, fmt=gl.SRGB8_ALPHA8)
    gl.blitFramebuffer(0, 0, 16, 16, 0, 0, 32, 32, gl.COLOR_BUFFER_BIT, gl.NEAREST)


register("blit_srgb_to_canvas", _srgb_blit, attrs=_CANVAS, tol=1,
         why="llvmpipe decodes sRGB approximately (768 of 1024 pixels 1/255 off ES 3.0 "
             "eq. 3.26 here); pygl decodes exactly: within 1/255")


def _from_antialiased_canvas(gl, canvas):
    # an antialiased canvas is a multisampled read framebuffer: a 1:1 blit resolves
    # it, a scaled one is INVALID_OPERATION (ES 3.0 4.3.3)
    draw_solid(gl, gl.TRIANGLES, [(-0.93, -0.81), (0.87, -0.42), (-0.12, 0.91)],
               [1, 0.5, 0, 1])
    dst, tex = color_target(gl, gl.RGBA8, 32, 32)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)
    errs = errors(gl, [
        lambda: gl.blitFramebuffer(0, 0, 32, 32, 0, 0, 32, 32, gl.COLOR_BUFFER_BIT,
                                   gl.NEAREST),
        lambda: gl.blitFramebuffer(0, 0, 32, 32, 0, 0, 16, 16, gl.COLOR_BUFFER_BIT,
                                   gl.NEAREST),
        lambda: gl.blitFramebuffer(0, 0, 32, 32, 32, 0, 0, 32, gl.COLOR_BUFFER_BIT,
                                   gl.NEAREST)])        # mirrored: not identical rects
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, dst)
    return [errs, read(gl, 32, 32)]


register("blit_resolve_antialiased_canvas", _from_antialiased_canvas,
         attrs={"antialias": True}, tol=64, tol_pixels=40,
         why="MSAA edge pixels within one sample of four (a 1/4 step per channel); "
             "interiors exact")


def _depth_only_blit(depth_format, mask_name):
    def fn(gl, canvas):
        # depth (or stencil) alone between two framebuffer objects of the same format,
        # flipped; then made visible through the depth / stencil test on the target
        src = framebuffer(gl)
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D,
                                texture_2d(gl, gl.RGBA8, 16, 16), 0)
        point = gl.DEPTH_STENCIL_ATTACHMENT if "STENCIL" in depth_format else \
            gl.DEPTH_ATTACHMENT
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER,
                                   renderbuffer(gl, getattr(gl, depth_format), 16, 16))
        gl.viewport(0, 0, 16, 16)
        gl.clearStencil(1)
        gl.clear(gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
        gl.enable(gl.DEPTH_TEST)
        gl.enable(gl.STENCIL_TEST)
        gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE)
        gl.stencilFunc(gl.ALWAYS, 0x42, 0xFF)
        draw_solid(gl, gl.TRIANGLES, [(-1, -1, -0.5), (1, -1, -0.5), (-1, 1, -0.5)],
                   [1, 1, 1, 1])
        gl.disable(gl.STENCIL_TEST)
        dst, tex = color_target(gl, gl.RGBA8, 16, 16)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, point, gl.RENDERBUFFER,
                                   renderbuffer(gl, getattr(gl, depth_format), 16, 16))
        gl.clearColor(0, 0, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, src)
        gl.blitFramebuffer(0, 0, 16, 16, 16, 0, 0, 16, getattr(gl, mask_name), gl.NEAREST)
        err = gl.getError()
        gl.bindFramebuffer(gl.FRAMEBUFFER, dst)
        if mask_name == "DEPTH_BUFFER_BIT":       # passes where the copy is farther
            draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1, 0.0), [0, 1, 0, 1])
        else:
            gl.enable(gl.STENCIL_TEST)
            gl.stencilFunc(gl.EQUAL, 0x42, 0xFF)
            gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP)
            gl.disable(gl.DEPTH_TEST)
            draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [1, 0, 1, 1])
        gl.disable(gl.DEPTH_TEST)
        gl.disable(gl.STENCIL_TEST)
        return [np.array([err], np.int64), read(gl, 16, 16)]
    return fn


register("blit_depth32f_only_flipped", _depth_only_blit("DEPTH_COMPONENT32F",
                                                        "DEPTH_BUFFER_BIT"))
register("blit_depth16_only_flipped", _depth_only_blit("DEPTH_COMPONENT16",
                                                       "DEPTH_BUFFER_BIT"))
register("blit_stencil_only_flipped", _depth_only_blit("DEPTH24_STENCIL8",
                                                       "STENCIL_BUFFER_BIT"))
