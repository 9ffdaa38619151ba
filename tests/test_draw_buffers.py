"""Draw buffers, read buffer, clearBuffer*, MRT drawing, the fragment output type rule,
feedback loops and invalidateFramebuffer (ES 3.0 §4.2.1, §4.2.3, §4.3.1, §4.5;
WebGL 2.0 §5.4, §5.10, §5.21)."""
import numpy as np
import pytest

from test_framebuffer_objects import err, fbo, rbuf, tex2d, texels
from webgl_scene import QUAD, VS_POS, attrib, context, program

C0 = 0x8CE0            # COLOR_ATTACHMENT0


def color_fbo(gl, n=1, fmt=None, w=4, h=4):
    """A framebuffer with n color renderbuffers of fmt (RGBA8) at attachments 0..n-1."""
    rbs = [rbuf(gl, fmt or gl.RGBA8, w, h) for _ in range(n)]
    f = fbo(gl)
    for i, r in enumerate(rbs):
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, C0 + i, gl.RENDERBUFFER, r)
    return f, rbs


# -------------------------------------------------------------- drawBuffers --
def test_draw_buffers_on_the_default_framebuffer():
    gl = context()
    assert gl.getParameter(gl.DRAW_BUFFER0) == gl.BACK
    assert gl.getParameter(gl.DRAW_BUFFER1) == gl.NONE
    gl.drawBuffers([gl.NONE])
    assert gl.getParameter(gl.DRAW_BUFFER0) == gl.NONE
    for bad in ([gl.BACK, gl.NONE], [C0]):
        gl.drawBuffers(bad)
        assert err(gl) == gl.INVALID_OPERATION, bad
    gl.drawBuffers([gl.FRONT])                  # not a drawBuffers value in ES 3.0
    assert err(gl) == gl.INVALID_ENUM
    gl.drawBuffers([gl.BACK])
    assert gl.getParameter(gl.DRAW_BUFFER0) == gl.BACK
    assert err(gl) == gl.NO_ERROR


def test_draw_buffers_on_a_framebuffer_object():
    gl = context()
    f, _ = color_fbo(gl)
    assert gl.getParameter(gl.DRAW_BUFFER0) == C0
    gl.drawBuffers([gl.NONE, C0 + 1, gl.NONE, C0 + 3])
    assert [gl.getParameter(gl.DRAW_BUFFER0 + i) for i in range(5)] == \
        [gl.NONE, C0 + 1, gl.NONE, C0 + 3, gl.NONE]
    cases = [([C0 + 1], gl.INVALID_OPERATION),             # not at its position
             ([gl.BACK], gl.INVALID_OPERATION),
             ([C0 + 8], gl.INVALID_OPERATION),             # past MAX_COLOR_ATTACHMENTS
             ([gl.DEPTH_ATTACHMENT], gl.INVALID_ENUM),
             ([gl.NONE] * 9, gl.INVALID_VALUE)]
    for bufs, e in cases:
        gl.drawBuffers(bufs)
        assert err(gl) == e, bufs
    assert f._draw_buffers[3] == C0 + 3                    # unchanged by the errors
    gl.getParameter(gl.DRAW_BUFFER0 + 8)
    assert err(gl) == gl.INVALID_ENUM
    # the state is per framebuffer
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert gl.getParameter(gl.DRAW_BUFFER0) == gl.BACK


def test_read_buffer():
    gl = context()
    assert gl.getParameter(gl.READ_BUFFER) == gl.BACK
    gl.readBuffer(C0)
    assert err(gl) == gl.INVALID_OPERATION
    gl.readBuffer(gl.NONE)
    assert gl.getParameter(gl.READ_BUFFER) == gl.NONE
    f, _ = color_fbo(gl, 2)
    assert gl.getParameter(gl.READ_BUFFER) == C0
    gl.readBuffer(C0 + 1)
    assert gl.getParameter(gl.READ_BUFFER) == C0 + 1
    assert f.read_surface() is f._attachments[C0 + 1].obj._color
    gl.readBuffer(gl.BACK)
    assert err(gl) == gl.INVALID_OPERATION
    gl.readBuffer(C0 + 8)
    assert err(gl) == gl.INVALID_OPERATION
    gl.readBuffer(gl.DEPTH_ATTACHMENT)
    assert err(gl) == gl.INVALID_ENUM
    gl.readBuffer(C0 + 5)                  # nothing there: allowed, reads nothing
    assert err(gl) == gl.NO_ERROR
    assert f.read_surface() is None and f.read_format() is None


# ---------------------------------------------------------------- MRT draws --
FS_MRT = """#version 300 es
precision highp float;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out vec4 o2;
layout(location = 3) out vec4 o3;
void main() {
    o0 = vec4(1.0, 0.0, 0.0, 1.0);
    o1 = vec4(0.0, 1.0, 0.0, 1.0);
    o2 = vec4(0.0, 0.0, 1.0, 1.0);
    o3 = vec4(0.2, 0.4, 0.6, 0.8);
}
"""
MRT_COLORS = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [51, 102, 153, 204]]


def test_mrt_four_textures():
    gl = context(4, 4)
    ts = [tex2d(gl) for _ in range(4)]
    fbo(gl)
    for i, t in enumerate(ts):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, C0 + i, gl.TEXTURE_2D, t, 0)
    gl.drawBuffers([C0, C0 + 1, C0 + 2, C0 + 3])
    p = program(gl, VS_POS, FS_MRT)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    for t, want in zip(ts, MRT_COLORS):
        assert (texels(t) == want).all()


FS_OUTPUTS_0_2 = """#version 300 es
precision highp float;
layout(location = 0) out vec4 o0;
layout(location = 2) out vec4 o2;
void main() { o0 = vec4(1.0); o2 = vec4(0.0, 0.0, 1.0, 1.0); }
"""


def test_mrt_draw_buffer_none_left_untouched():
    gl = context(4, 4)
    _, rbs = color_fbo(gl, 4)
    gl.drawBuffers([C0, gl.NONE, C0 + 2, gl.NONE])
    gl.clearColor(0.5, 0.5, 0.5, 0.5)
    gl.clear(gl.COLOR_BUFFER_BIT)               # clears 0 and 2 only
    p = program(gl, VS_POS, FS_OUTPUTS_0_2)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    px = [r._color.resolve(0, 0, 4, 4) for r in rbs]
    assert (px[0] == 255).all()
    assert (px[1] == 0).all() and (px[3] == 0).all()    # NONE: not cleared, not drawn
    assert (px[2] == [0, 0, 255, 255]).all()


def test_draw_buffer_with_image_but_no_output():
    """WebGL 2.0 §5.4: INVALID_OPERATION unless the color mask is all false."""
    gl = context(4, 4)
    _, rbs = color_fbo(gl, 4)
    gl.drawBuffers([C0, C0 + 1, C0 + 2])
    p = program(gl, VS_POS, FS_OUTPUTS_0_2)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION      # draw buffer 1 has no output
    assert all((r._color.data == 0).all() for r in rbs)
    gl.colorMask(False, False, False, False)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    gl.colorMask(True, True, True, True)
    gl.enable(gl.RASTERIZER_DISCARD)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    gl.disable(gl.RASTERIZER_DISCARD)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, C0 + 1, gl.RENDERBUFFER, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)           # no image at draw buffer 1: fine
    assert err(gl) == gl.NO_ERROR
    assert (rbs[0]._color.resolve(0, 0, 4, 4) == 255).all()


def test_default_framebuffer_draw_without_outputs_is_allowed():
    gl = context(2, 2)
    fs = """#version 300 es
    precision highp float;
    void main() {}
    """
    p = program(gl, VS_POS, fs)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    assert (gl._fb.to_numpy() == 0).all()


def test_eight_draw_buffers():
    gl = context(2, 2)
    _, rbs = color_fbo(gl, 8, w=2, h=2)
    gl.drawBuffers([C0 + i for i in range(8)])
    outs = "\n".join(f"layout(location = {i}) out vec4 o{i};" for i in range(8))
    body = "\n".join(f"o{i} = vec4({i}.0 / 255.0, {i * 30}.0 / 255.0, 0.0, 1.0);"
                     for i in range(8))
    fs = f"""#version 300 es
    precision highp float;
    {outs}
    void main() {{ {body} }}
    """
    p = program(gl, VS_POS, fs)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    for i, r in enumerate(rbs):
        assert (r._color.resolve(0, 0, 2, 2) == [i, i * 30, 0, 255]).all(), i


# ------------------------------------------------------------ type rules --
FS_UINT = """#version 300 es
precision highp float;
out uvec4 o;
void main() { o = uvec4(1u, 2u, 3u, 4u); }
"""


def test_output_type_must_match_draw_buffer():
    gl = context()
    p = program(gl)                                # vec4 output
    attrib(gl, p, "pos", QUAD, 2)
    color_fbo(gl, 1, gl.RGBA8UI)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION
    q = program(gl, VS_POS, FS_UINT)
    attrib(gl, q, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    gl.drawBuffers([gl.NONE])                      # no buffer: no type to match
    gl.useProgram(p)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR


def test_uint_output_into_rgba8_is_invalid():
    gl = context()
    q = program(gl, VS_POS, FS_UINT)
    attrib(gl, q, "pos", QUAD, 2)
    color_fbo(gl, 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION


def test_uint_output_renders_into_rgba8ui():
    gl = context(2, 2)
    q = program(gl, VS_POS, FS_UINT)
    attrib(gl, q, "pos", QUAD, 2)
    _, (r,) = color_fbo(gl, 1, gl.RGBA8UI, 2, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert (r._color.resolve(0, 0, 2, 2) == [1, 2, 3, 4]).all()


def test_clear_with_integer_draw_buffer_is_invalid():
    gl = context()
    color_fbo(gl, 1, gl.RGBA16I)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert err(gl) == gl.INVALID_OPERATION
    gl.clear(gl.DEPTH_BUFFER_BIT)                  # color not asked: fine
    assert err(gl) == gl.NO_ERROR


def test_clear_buffer_errors():
    gl = context()
    color_fbo(gl, 1)
    cases = [
        (gl.clearBufferfv, (gl.STENCIL, 0, [0]), gl.INVALID_ENUM),
        (gl.clearBufferiv, (gl.DEPTH, 0, [0]), gl.INVALID_ENUM),
        (gl.clearBufferuiv, (gl.DEPTH, 0, [0]), gl.INVALID_ENUM),
        (gl.clearBufferfv, (gl.DEPTH_STENCIL, 0, [0]), gl.INVALID_ENUM),
        (gl.clearBufferfv, (gl.COLOR, 8, [0] * 4), gl.INVALID_VALUE),
        (gl.clearBufferfv, (gl.COLOR, -1, [0] * 4), gl.INVALID_VALUE),
        (gl.clearBufferfv, (gl.DEPTH, 1, [0]), gl.INVALID_VALUE),
        (gl.clearBufferfv, (gl.COLOR, 0, [0] * 3), gl.INVALID_VALUE),
        (gl.clearBufferfv, (gl.COLOR, 0, [0] * 4, 1), gl.INVALID_VALUE),
        (gl.clearBufferfv, (gl.DEPTH, 0, []), gl.INVALID_VALUE),
        (gl.clearBufferiv, (gl.COLOR, 0, [0] * 4), gl.INVALID_OPERATION),   # RGBA8: float
        (gl.clearBufferuiv, (gl.COLOR, 0, [0] * 4), gl.INVALID_OPERATION),
        (gl.clearBufferfi, (gl.DEPTH, 0, 1.0, 0), gl.INVALID_ENUM),
        (gl.clearBufferfi, (gl.DEPTH_STENCIL, 1, 1.0, 0), gl.INVALID_VALUE),
    ]
    for fn, a, e in cases:
        fn(*a)
        assert err(gl) == e, (fn.__name__, a)
    gl.clearBufferfv(gl.COLOR, 3, [0] * 4)         # draw buffer 3 is NONE: nothing
    gl.clearBufferfv(gl.COLOR, 0, [9, 9, 0, 0, 0, 0], 2)
    assert err(gl) == gl.NO_ERROR


@pytest.mark.parametrize("fmt, fn, good", [
    ("RGBA8I", "clearBufferiv", True), ("RGBA8I", "clearBufferuiv", False),
    ("RGBA8I", "clearBufferfv", False), ("R32UI", "clearBufferuiv", True),
    ("R32UI", "clearBufferiv", False), ("RGB10_A2UI", "clearBufferuiv", True),
    ("RGB10_A2", "clearBufferfv", True), ("RGB10_A2", "clearBufferuiv", False),
])
def test_clear_buffer_type_rules(fmt, fn, good):
    gl = context()
    color_fbo(gl, 1, getattr(gl, fmt))
    getattr(gl, fn)(gl.COLOR, 0, [1, 2, 3, 4])
    assert err(gl) == (gl.NO_ERROR if good else gl.INVALID_OPERATION)


def test_clear_buffer_rgba8_and_masks():
    gl = context(4, 4)
    _, (a, b) = color_fbo(gl, 2)
    gl.drawBuffers([C0, C0 + 1])
    gl.colorMask(True, False, True, True)
    gl.clearBufferfv(gl.COLOR, 1, [1.5, 1, 0.2, -1])      # clamped for a unorm buffer
    gl.colorMask(True, True, True, True)
    assert (a._color.resolve(0, 0, 4, 4) == 0).all()
    assert (b._color.resolve(0, 0, 4, 4) == [255, 0, 51, 0]).all()
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(0, 0, 1, 1)
    gl.clearBufferfv(gl.COLOR, 0, [1, 1, 1, 1])
    px = a._color.resolve(0, 0, 4, 4)
    assert px[0, 0].tolist() == [255] * 4 and px[1, 1].tolist() == [0] * 4


def test_clear_buffer_depth_stencil():
    gl = context(2, 2)
    c = rbuf(gl, gl.RGBA8, 2, 2)
    ds = rbuf(gl, gl.DEPTH24_STENCIL8, 2, 2)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, C0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 0.5, 7)
    assert ds._depth.data.tolist() == [round(0.5 * 0xFFFFFF)] * 4
    assert ds._stencil.data.tolist() == [7] * 4
    gl.clearBufferfv(gl.DEPTH, 0, [2.0])                  # clamped to 1
    assert ds._depth.data.tolist() == [0xFFFFFF] * 4
    gl.stencilMask(0x0F)
    gl.clearBufferiv(gl.STENCIL, 0, [0xF0 | 2])
    assert ds._stencil.data.tolist() == [2] * 4
    gl.depthMask(False)
    gl.clearBufferfv(gl.DEPTH, 0, [0.0])
    assert ds._depth.data.tolist() == [0xFFFFFF] * 4
    assert err(gl) == gl.NO_ERROR


def test_clear_buffer_on_the_default_framebuffer():
    gl = context(2, 2)
    gl.clearBufferfv(gl.COLOR, 0, [0, 1, 0, 1])
    assert (gl._fb.to_numpy() == [0, 255, 0, 255]).all()
    gl.clearBufferfv(gl.COLOR, 1, [1, 1, 1, 1])           # DRAW_BUFFER1 is NONE
    assert (gl._fb.to_numpy() == [0, 255, 0, 255]).all()
    gl.drawBuffers([gl.NONE])
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (gl._fb.to_numpy() == [0, 255, 0, 255]).all()
    assert err(gl) == gl.NO_ERROR


@pytest.mark.parametrize("fmt, fn, value, want", [
    ("RGBA8I", "clearBufferiv", [-1, 2, -3, 4], [-1, 2, -3, 4]),
    ("RGBA32UI", "clearBufferuiv", [1, 2, 3, 0xFFFFFFFF], [1, 2, 3, 0xFFFFFFFF]),
    ("RGBA16F", "clearBufferfv", [2.5, -1, 0, 1], [2.5, -1, 0, 1]),
])
def test_clear_buffer_values_in_other_formats(fmt, fn, value, want):
    gl = context(2, 2)
    gl.getExtension("EXT_color_buffer_float")
    _, (r,) = color_fbo(gl, 1, getattr(gl, fmt), 2, 2)
    getattr(gl, fn)(gl.COLOR, 0, value)
    assert err(gl) == gl.NO_ERROR
    assert (r._color.resolve(0, 0, 2, 2) == np.array(want, r._color.data.dtype)).all()


def test_draw_into_rgb565_and_d16():
    gl = context(2, 2)
    c = rbuf(gl, gl.RGB565, 2, 2)
    d = rbuf(gl, gl.DEPTH_COMPONENT16, 2, 2)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, C0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, d)
    gl.disable(gl.DITHER)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    gl.enable(gl.DEPTH_TEST)
    p = program(gl)
    gl.uniform4f(gl.getUniformLocation(p, "color"), 1, 0, 1, 1)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert (c._color.resolve(0, 0, 2, 2) == [255, 0, 255, 255]).all()
    assert (d._depth.resolve(0, 0, 2, 2) == 0x8000).all()       # z 0 -> 0.5


# ------------------------------------------------------------ feedback loops --
FS_SAMPLE = """#version 300 es
precision highp float;
uniform sampler2D s;
out vec4 o;
void main() { o = texture(s, vec2(0.5)); }
"""


def test_feedback_loop_is_invalid_operation():
    gl = context()
    t = tex2d(gl, 4, 4, levels=3)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, C0, gl.TEXTURE_2D, t, 0)
    p = program(gl, VS_POS, FS_SAMPLE)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION
    # a level outside base..max is not sampled: no loop
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION
    # a filter without mipmaps samples the base level only
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, 1000)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR               # samples levels 1, 2: attached is 0
    gl.framebufferTexture2D(gl.FRAMEBUFFER, C0, gl.TEXTURE_2D, t, 2)
    gl.viewport(0, 0, 1, 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION      # level 2 is sampled (mipmapped)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR               # LINEAR: base level 1 only
    s = gl.createSampler()
    gl.samplerParameteri(s, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    gl.bindSampler(0, s)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION      # the sampler object's filter counts
    gl.bindSampler(0, None)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, C0, gl.TEXTURE_2D, t, 0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_LINEAR)
    # the sampler points at another unit: no loop
    gl.uniform1i(gl.getUniformLocation(p, "s"), 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR


def test_feedback_loop_through_a_depth_attachment():
    gl = context()
    c = tex2d(gl)
    d = tex2d(gl, fmt=gl.DEPTH_COMPONENT16, fmt_args=(gl.DEPTH_COMPONENT, gl.UNSIGNED_SHORT))
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, C0, gl.TEXTURE_2D, c, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, d, 0)
    gl.bindTexture(gl.TEXTURE_2D, d)
    p = program(gl, VS_POS, FS_SAMPLE)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_OPERATION


# ---------------------------------------------------------------- invalidate --
def test_invalidate_framebuffer_enums():
    gl = context()
    gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR, gl.DEPTH, gl.STENCIL])
    assert err(gl) == gl.NO_ERROR
    gl.invalidateFramebuffer(gl.FRAMEBUFFER, [C0])
    assert err(gl) == gl.INVALID_ENUM
    color_fbo(gl, 1)
    gl.invalidateFramebuffer(gl.FRAMEBUFFER, [C0, C0 + 7, gl.DEPTH_ATTACHMENT,
                                              gl.STENCIL_ATTACHMENT,
                                              gl.DEPTH_STENCIL_ATTACHMENT])
    assert err(gl) == gl.NO_ERROR
    gl.invalidateFramebuffer(gl.FRAMEBUFFER, [gl.COLOR])
    assert err(gl) == gl.INVALID_ENUM
    gl.invalidateFramebuffer(gl.FRAMEBUFFER, [C0 + 8])
    assert err(gl) == gl.INVALID_OPERATION
    gl.invalidateFramebuffer(gl.RENDERBUFFER, [C0])
    assert err(gl) == gl.INVALID_ENUM
    gl.invalidateSubFramebuffer(gl.FRAMEBUFFER, [C0], 0, 0, -1, 1)
    assert err(gl) == gl.INVALID_VALUE
    gl.invalidateSubFramebuffer(gl.FRAMEBUFFER, [C0], 0, 0, 2, 2)
    assert err(gl) == gl.NO_ERROR
