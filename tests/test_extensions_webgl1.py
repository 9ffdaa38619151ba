"""The WebGL 1 extensions that ported WebGL 1 programs ask for most
(pygl/webgl/extensions.py): each one's API, its errors with and without enabling, and
a drawn result with exact pixels, compared with the WebGL 2 core equivalent drawn by
pygl where that is the same computation."""
import numpy as np
import pytest

from pygl import Float32Array, Uint16Array
from pygl import constants as GL

from webgl_scene import QUAD, context, pixels, program


def err(gl):
    return gl.getError()


# ------------------------------------------------------- ANGLE_instanced_arrays --
# Four instances of a quarter-size quad, each moved to its own quadrant by a
# per-instance offset (divisor 1) and colored by a per-instance color (divisor 2:
# instances 0, 1 share a color, 2, 3 the next).
VS_INST = """attribute vec2 pos;
attribute vec2 offset;
attribute vec4 color;
varying vec4 v;
void main() { v = color; gl_Position = vec4(pos * 0.5 + offset, 0.0, 1.0); }
"""
FS_VARY = """precision mediump float;
varying vec4 v;
void main() { gl_FragColor = v; }
"""
OFFSETS = [-0.5, -0.5, 0.5, -0.5, -0.5, 0.5, 0.5, 0.5]
COLORS = [1, 0, 0, 1, 0, 0, 1, 1]
INST_LOCS = {"pos": 0, "offset": 1, "color": 2}


def _array(gl, loc, values, size):
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(values), gl.STATIC_DRAW)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)
    gl.enableVertexAttribArray(loc)


def _instanced_scene(gl, divisor):
    """Sets up the instanced arrays; divisor(loc, n) is the context's or extension's."""
    program(gl, VS_INST, FS_VARY, INST_LOCS)
    _array(gl, 0, QUAD, 2)
    _array(gl, 1, OFFSETS, 2)
    _array(gl, 2, COLORS, 4)
    divisor(1, 1)
    divisor(2, 2)


def _expected_instances():
    want = np.zeros((8, 8, 4), np.uint8)
    want[:, :, 3] = 255
    want[:4, :, 0] = 255             # instances 0, 1: the bottom half, red
    want[4:, :, 2] = 255             # instances 2, 3: the top half, blue
    want[:4, :, 1] = want[4:, :, 1] = 0
    return want


def test_instanced_arrays_draws_as_webgl2_does():
    gl = context(kind="webgl")
    ext = gl.getExtension("ANGLE_instanced_arrays")
    _instanced_scene(gl, ext.vertexAttribDivisorANGLE)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert err(gl) == GL.NO_ERROR
    got = pixels(gl)
    assert np.array_equal(got, _expected_instances())
    gl2 = context()
    _instanced_scene(gl2, gl2.vertexAttribDivisor)
    gl2.drawArraysInstanced(gl2.TRIANGLES, 0, 6, 4)
    assert np.array_equal(pixels(gl2), got)


def test_instanced_elements_draw_as_webgl2_does():
    results = []
    for kind in ("webgl", "webgl2"):
        gl = context(kind=kind)
        ext = gl.getExtension("ANGLE_instanced_arrays") if kind == "webgl" else None
        _instanced_scene(gl, ext.vertexAttribDivisorANGLE if ext else gl.vertexAttribDivisor)
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer())
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array([0, 1, 2, 3, 4, 5]),
                      gl.STATIC_DRAW)
        draw = ext.drawElementsInstancedANGLE if ext else gl.drawElementsInstanced
        draw(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 6, 3)     # second triangle, 3 instances
        assert err(gl) == GL.NO_ERROR
        results.append(pixels(gl))
    want = np.zeros((8, 8, 4), np.uint8)
    for qy, qx, rgba in ((0, 0, (255, 0, 0, 255)), (0, 1, (255, 0, 0, 255)),
                         (1, 0, (0, 0, 255, 255))):
        for y in range(4):
            for x in range(4):
                if y > x:     # the upper-left triangle (the diagonal belongs to the other)
                    want[qy * 4 + y, qx * 4 + x] = rgba
    assert np.array_equal(results[0], results[1])
    assert np.array_equal(results[0][..., 3] > 0, want[..., 3] > 0)
    assert np.array_equal(results[0][want[..., 3] > 0], want[want[..., 3] > 0])


def test_instanced_arrays_divisor_state_and_query():
    gl = context(kind="webgl")
    assert gl.getVertexAttrib(1, 0x88FE) is None and err(gl) == GL.INVALID_ENUM
    ext = gl.getExtension("ANGLE_instanced_arrays")
    assert ext.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE == 0x88FE
    assert gl.getVertexAttrib(1, 0x88FE) == 0
    ext.vertexAttribDivisorANGLE(1, 3)
    assert gl.getVertexAttrib(1, ext.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE) == 3
    ext.vertexAttribDivisorANGLE(16, 1)
    assert err(gl) == GL.INVALID_VALUE
    # the divisor is vertex array object state (the extension's VAO interaction)
    vao_ext = gl.getExtension("OES_vertex_array_object")
    vao = vao_ext.createVertexArrayOES()
    vao_ext.bindVertexArrayOES(vao)
    assert gl.getVertexAttrib(1, 0x88FE) == 0
    vao_ext.bindVertexArrayOES(None)
    assert gl.getVertexAttrib(1, 0x88FE) == 3
    assert err(gl) == GL.NO_ERROR


def test_instanced_arrays_errors():
    gl = context(kind="webgl")
    ext = gl.getExtension("ANGLE_instanced_arrays")
    _instanced_scene(gl, ext.vertexAttribDivisorANGLE)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, -1)
    assert err(gl) == GL.INVALID_VALUE
    ext.drawArraysInstancedANGLE(0x10, 0, 6, 1)
    assert err(gl) == GL.INVALID_ENUM
    # the instanced arrays are 4 (offset) and 2 (color, divisor 2) long: 9 instances
    # need a fifth color
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 9)
    assert err(gl) == GL.INVALID_OPERATION
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0, 1)
    assert err(gl) == GL.INVALID_OPERATION          # no element buffer
    # ANGLE's rule: no consumed attribute with divisor 0
    ext.vertexAttribDivisorANGLE(0, 1)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 1, 1)
    assert err(gl) == GL.INVALID_OPERATION
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array([0]), gl.STATIC_DRAW)
    ext.drawElementsInstancedANGLE(gl.TRIANGLES, 1, gl.UNSIGNED_SHORT, 0, 1)
    assert err(gl) == GL.INVALID_OPERATION
    # ... an attribute the program does not read does not count
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(QUAD), gl.STATIC_DRAW)
    gl.vertexAttribPointer(5, 2, gl.FLOAT, False, 0, 0)
    gl.enableVertexAttribArray(5)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 1, 1)
    assert err(gl) == GL.INVALID_OPERATION
    gl.drawArrays(gl.TRIANGLES, 0, 1)     # the plain draws keep ES 2.0's rules
    assert err(gl) == GL.NO_ERROR
    # a consumed attribute with divisor 0 counts enabled or not (ANGLE's test)
    ext.vertexAttribDivisorANGLE(2, 0)
    gl.disableVertexAttribArray(2)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 1, 1)
    assert err(gl) == GL.NO_ERROR
    ext.vertexAttribDivisorANGLE(0, 0)
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 0)   # nothing to draw: no error
    assert err(gl) == GL.NO_ERROR


def test_instanced_arrays_is_webgl1_only_and_core_in_webgl2():
    gl2 = context()
    assert gl2.getExtension("ANGLE_instanced_arrays") is None
    assert gl2._extension_enabled("ANGLE_instanced_arrays")
    gl = context(kind="webgl")
    assert not hasattr(gl, "drawArraysInstanced")
    ext = gl.getExtension("ANGLE_instanced_arrays")
    gl._lose_context()
    ext.vertexAttribDivisorANGLE(0, 1)                  # does nothing once lost
    ext.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 3, 1)
    assert gl._vao.attribs[0].divisor == 0


# ----------------------------------------------------------- WEBGL_draw_buffers --
VS_QUAD = """attribute vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
"""
FS_DATA = """#extension GL_EXT_draw_buffers : require
precision mediump float;
void main() {
    for (int i = 0; i < gl_MaxDrawBuffers; i++)
        gl_FragData[i] = vec4(float(i) / 8.0, 1.0 - float(i) / 8.0, 0.25, 1.0);
}
"""
FS_DATA_300 = """#version 300 es
precision mediump float;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out vec4 o2;
layout(location = 3) out vec4 o3;
void main() {
    vec4 c[4];
    for (int i = 0; i < 4; i++) c[i] = vec4(float(i) / 8.0, 1.0 - float(i) / 8.0, 0.25, 1.0);
    o0 = c[0]; o1 = c[1]; o2 = c[2]; o3 = c[3];
}
"""
VS_QUAD_300 = """#version 300 es
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
"""
FS_BROADCAST = """{directive}
precision mediump float;
void main() {{ gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }}
"""


def _texture(gl, w=4, h=4):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    return tex


def _read_texture(gl, tex, level=0, size=4):
    """The texels of tex at level, read through a framebuffer of their own."""
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, level)
    out = np.zeros(size * size * 4, np.uint8)
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, out)
    return out.reshape(size, size, 4)


def _mrt(gl, n, attach=None):
    """A framebuffer with n RGBA8 textures at COLOR_ATTACHMENT0..n-1; returns them."""
    texs = [_texture(gl) for _ in range(n)]
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    for i, t in enumerate(texs):
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.viewport(0, 0, 4, 4)
    return texs


def _quad(gl):
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(QUAD), gl.STATIC_DRAW)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.enableVertexAttribArray(0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)


def test_draw_buffers_need_the_extension():
    gl = context(kind="webgl")
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, 0x8CE1, gl.TEXTURE_2D, _texture(gl), 0)
    assert err(gl) == GL.INVALID_ENUM
    for pname in (0x8824, 0x8CDF, 0x8825):
        assert gl.getParameter(pname) is None and err(gl) == GL.INVALID_ENUM
    s = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(s, FS_DATA)
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)
    assert "'GL_EXT_draw_buffers' : extension is not supported" in gl.getShaderInfoLog(s)
    # gl_FragData has one element without the extension
    gl.shaderSource(s, "precision mediump float;\nvoid main() { gl_FragData[1] = vec4(1.0); }")
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)


def test_draw_buffers_constants_and_parameters():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    assert (ext.COLOR_ATTACHMENT0_WEBGL, ext.COLOR_ATTACHMENT15_WEBGL) == (0x8CE0, 0x8CEF)
    assert (ext.DRAW_BUFFER0_WEBGL, ext.DRAW_BUFFER15_WEBGL) == (0x8825, 0x8834)
    assert gl.getParameter(ext.MAX_DRAW_BUFFERS_WEBGL) == 8
    assert gl.getParameter(ext.MAX_COLOR_ATTACHMENTS_WEBGL) == 8
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.BACK
    assert gl.getParameter(ext.DRAW_BUFFER7_WEBGL) == gl.NONE
    assert gl.getParameter(ext.DRAW_BUFFER8_WEBGL) is None and err(gl) == GL.INVALID_ENUM
    _mrt(gl, 2)
    assert gl.getParameter(ext.DRAW_BUFFER0_WEBGL) == gl.COLOR_ATTACHMENT0
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, ext.COLOR_ATTACHMENT1_WEBGL])
    assert gl.getParameter(ext.DRAW_BUFFER1_WEBGL) == ext.COLOR_ATTACHMENT1_WEBGL
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT1_WEBGL,
        gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.TEXTURE
    assert err(gl) == GL.NO_ERROR


def test_draw_buffers_errors():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    ext.drawBuffersWEBGL([gl.BACK, gl.NONE])     # the default framebuffer: one entry
    assert err(gl) == GL.INVALID_VALUE
    ext.drawBuffersWEBGL([])
    assert err(gl) == GL.INVALID_VALUE
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0])
    assert err(gl) == GL.INVALID_OPERATION
    ext.drawBuffersWEBGL([gl.NONE])
    assert err(gl) == GL.NO_ERROR and gl.getParameter(0x8825) == gl.NONE
    _mrt(gl, 1)
    ext.drawBuffersWEBGL([0x8CE1])               # COLOR_ATTACHMENT1 at position 0
    assert err(gl) == GL.INVALID_OPERATION
    ext.drawBuffersWEBGL([gl.BACK])
    assert err(gl) == GL.INVALID_OPERATION
    ext.drawBuffersWEBGL([gl.NONE] * 9)
    assert err(gl) == GL.INVALID_VALUE
    ext.drawBuffersWEBGL([0x1234])
    assert err(gl) == GL.INVALID_ENUM
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, 0x8CE8, gl.RENDERBUFFER, None)
    assert err(gl) == GL.INVALID_ENUM           # COLOR_ATTACHMENT8: past the maximum
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA4, 4, 4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, 0x8CE7, gl.RENDERBUFFER, rb)
    assert err(gl) == GL.NO_ERROR


def _data_colors(n):
    return [np.array([round(i / 8 * 255), round((1 - i / 8) * 255), 64, 255], np.uint8)
            for i in range(n)]


def test_draw_buffers_draw_as_webgl2_does():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 4)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0 + i for i in range(4)])
    program(gl, VS_QUAD, FS_DATA, {"pos": 0})
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    got = [_read_texture(gl, t) for t in texs]
    for img, rgba in zip(got, _data_colors(4)):
        assert np.array_equal(img, np.broadcast_to(rgba, (4, 4, 4)))
    gl2 = context()
    texs2 = _mrt(gl2, 4)
    gl2.drawBuffers([gl2.COLOR_ATTACHMENT0 + i for i in range(4)])
    program(gl2, VS_QUAD_300, FS_DATA_300, {"pos": 0})
    _quad(gl2)
    assert err(gl2) == GL.NO_ERROR
    for img, t in zip(got, texs2):
        assert np.array_equal(_read_texture(gl2, t), img)


def test_draw_buffers_none_and_clear():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 3)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, gl.NONE, 0x8CE2])
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)                # clears the draw buffers only
    program(gl, VS_QUAD, FS_DATA, {"pos": 0})
    gl.viewport(0, 0, 2, 4)
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    c = _data_colors(3)
    left_right = [(c[0], (255, 0, 0, 255)), (None, None), (c[2], (255, 0, 0, 255))]
    for t, (left, right) in zip(texs, left_right):
        img = _read_texture(gl, t)
        if left is None:
            assert not img.any()
        else:
            assert np.array_equal(img[:, :2], np.broadcast_to(left, (4, 2, 4)))
            assert np.array_equal(img[:, 2:], np.broadcast_to(right, (4, 2, 4)))


def test_frag_color_broadcasts_with_the_directive():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 2)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, ext.COLOR_ATTACHMENT1_WEBGL])
    program(gl, VS_QUAD, FS_BROADCAST.format(
        directive="#extension GL_EXT_draw_buffers : enable"), {"pos": 0})
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    for t in texs:
        assert np.all(_read_texture(gl, t) == [0, 255, 0, 255])


def test_frag_color_without_the_directive_has_draw_buffer_0_only():
    """WEBGL_draw_buffers: gl_FragColor goes to draw buffer 0 only; another draw buffer
    with an image makes the draw INVALID_OPERATION unless the color mask is all
    false."""
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 2)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, ext.COLOR_ATTACHMENT1_WEBGL])
    program(gl, VS_QUAD, FS_BROADCAST.format(directive=""), {"pos": 0})
    _quad(gl)
    assert err(gl) == GL.INVALID_OPERATION
    gl.colorMask(False, False, False, False)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    gl.colorMask(True, True, True, True)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, gl.NONE])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    assert np.all(_read_texture(gl, texs[0]) == [0, 255, 0, 255])
    assert not _read_texture(gl, texs[1]).any()


def test_shader_writing_no_color_leaves_the_buffers_untouched():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 2)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, ext.COLOR_ATTACHMENT1_WEBGL])
    program(gl, VS_QUAD, "precision mediump float;\nvoid main() {}", {"pos": 0})
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    assert not any(_read_texture(gl, t).any() for t in texs)


def test_unwritten_frag_data_defaults_to_zero():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    texs = _mrt(gl, 2)
    ext.drawBuffersWEBGL([gl.COLOR_ATTACHMENT0, ext.COLOR_ATTACHMENT1_WEBGL])
    gl.clearColor(1, 1, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    program(gl, VS_QUAD, "#extension GL_EXT_draw_buffers : require\n"
            "precision mediump float;\n"
            "void main() { gl_FragData[0] = vec4(0.0, 0.0, 1.0, 1.0); }", {"pos": 0})
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    assert np.all(_read_texture(gl, texs[0]) == [0, 0, 255, 255])
    assert np.all(_read_texture(gl, texs[1]) == 0)


def _max_draw_buffers_seen(gl, directive):
    """gl_MaxDrawBuffers of a shader compiled now, drawn as red = value / 8."""
    program(gl, VS_QUAD, directive + "\nprecision mediump float;\nvoid main() {"
            " gl_FragColor = vec4(float(gl_MaxDrawBuffers) / 8.0, 0.0, 0.0, 1.0); }",
            {"pos": 0})
    _quad(gl)
    return int(pixels(gl)[0, 0, 0])


def test_max_draw_buffers_follows_the_context_not_the_directive():
    gl = context(kind="webgl")
    assert _max_draw_buffers_seen(gl, "") == 32             # 1
    gl.getExtension("WEBGL_draw_buffers")
    assert _max_draw_buffers_seen(gl, "") == 255            # 8, without the directive
    assert _max_draw_buffers_seen(gl, "#extension GL_EXT_draw_buffers : enable") == 255


def test_one_image_at_two_color_points_is_unsupported():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    tex = _mrt(gl, 1)[0]
    gl.framebufferTexture2D(gl.FRAMEBUFFER, ext.COLOR_ATTACHMENT1_WEBGL, gl.TEXTURE_2D, tex, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_UNSUPPORTED


def test_draw_buffers_default_framebuffer_none_draws_nothing():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_draw_buffers")
    program(gl, VS_QUAD, FS_BROADCAST.format(directive=""), {"pos": 0})
    ext.drawBuffersWEBGL([gl.NONE])
    _quad(gl)
    assert not pixels(gl).any()
    ext.drawBuffersWEBGL([gl.BACK])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert np.all(pixels(gl) == [0, 255, 0, 255])
    assert err(gl) == GL.NO_ERROR


def test_draw_buffers_is_core_in_webgl2():
    gl2 = context()
    assert gl2.getExtension("WEBGL_draw_buffers") is None
    assert gl2._extension_enabled("WEBGL_draw_buffers")
    s = gl2.createShader(gl2.FRAGMENT_SHADER)
    gl2.shaderSource(s, FS_DATA)                # no GL_EXT_draw_buffers in WebGL 2
    gl2.compileShader(s)
    assert not gl2.getShaderParameter(s, gl2.COMPILE_STATUS)


# ------------------------------------------------------------- EXT_blend_minmax --
FS_UNIFORM = """precision mediump float;
uniform vec4 color;
void main() { gl_FragColor = color; }
"""


def _blend(gl, eq_rgb, eq_alpha):
    program(gl, VS_QUAD, FS_UNIFORM, {"pos": 0})
    gl.uniform4f(gl.getUniformLocation(gl.getParameter(gl.CURRENT_PROGRAM), "color"),
                 0.25, 0.5, 1.0, 0.25)
    gl.clearColor(0.5, 0.25, 0.75, 0.5)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendEquationSeparate(eq_rgb, eq_alpha)
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    return pixels(gl)


def test_blend_minmax_needs_the_extension():
    gl = context(kind="webgl")
    for eq in (GL.MIN, GL.MAX):
        gl.blendEquation(eq)
        assert err(gl) == GL.INVALID_ENUM
        gl.blendEquationSeparate(gl.FUNC_ADD, eq)
        assert err(gl) == GL.INVALID_ENUM
    assert gl.getParameter(gl.BLEND_EQUATION_RGB) == gl.FUNC_ADD
    ext = gl.getExtension("EXT_blend_minmax")
    assert (ext.MIN_EXT, ext.MAX_EXT) == (0x8007, 0x8008)
    gl.blendEquation(ext.MAX_EXT)
    assert gl.getParameter(gl.BLEND_EQUATION_ALPHA) == ext.MAX_EXT
    assert err(gl) == GL.NO_ERROR


def test_blend_minmax_draws_as_webgl2_does():
    gl = context(kind="webgl")
    gl.getExtension("EXT_blend_minmax")
    got = _blend(gl, GL.MIN, GL.MAX)
    # min(src, dst) per color channel, max for alpha; the factors do not apply
    assert np.all(got == [64, 64, 191, 128])
    gl2 = context()
    assert np.array_equal(_blend(gl2, GL.MIN, GL.MAX), got)
    assert np.all(_blend(context(kind="webgl"), GL.FUNC_ADD, GL.FUNC_ADD) ==
                  [64, 128, 255, 64])            # ONE, ZERO: the source (not min/max)


# --------------------------------------------------------------- EXT_frag_depth --
FS_DEPTH = """#extension GL_EXT_frag_depth : enable
precision mediump float;
uniform float depth;
void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); gl_FragDepthEXT = depth; }
"""
FS_DEPTH_300 = """#version 300 es
precision mediump float;
uniform float depth;
out vec4 o;
void main() { o = vec4(1.0, 0.0, 0.0, 1.0); gl_FragDepth = depth; }
"""
FS_GREEN = """precision mediump float;
void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }
"""
FS_GREEN_300 = """#version 300 es
precision mediump float;
out vec4 o;
void main() { o = vec4(0.0, 1.0, 0.0, 1.0); }
"""


def _depth_scene(gl, vs, fs_depth, fs_green, depth):
    """A red quad at gl_FragDepth(EXT) = depth, then a green one at z = 0 (depth 0.5)
    with LESS: green where depth > 0.5."""
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    p = program(gl, vs, fs_depth, {"pos": 0})
    gl.uniform1f(gl.getUniformLocation(p, "depth"), depth)
    _quad(gl)
    program(gl, vs, fs_green, {"pos": 0})
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    return pixels(gl)


@pytest.mark.parametrize("depth, rgba", [(0.75, [0, 255, 0, 255]), (0.25, [255, 0, 0, 255])])
def test_frag_depth_draws_as_webgl2_does(depth, rgba):
    gl = context(kind="webgl")
    gl.getExtension("EXT_frag_depth")
    got = _depth_scene(gl, VS_QUAD, FS_DEPTH, FS_GREEN, depth)
    assert np.all(got == rgba)
    gl2 = context()
    assert np.array_equal(_depth_scene(gl2, VS_QUAD_300, FS_DEPTH_300, FS_GREEN_300, depth),
                          got)


def test_frag_depth_needs_the_extension():
    gl = context(kind="webgl")
    s = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(s, FS_DEPTH)
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)
    assert "'gl_FragDepthEXT' : undeclared identifier" in gl.getShaderInfoLog(s)
    gl.getExtension("EXT_frag_depth")
    gl.compileShader(s)                         # the enabled set at compile time counts
    assert gl.getShaderParameter(s, gl.COMPILE_STATUS)
    # without the directive the variable does not exist, extension or not
    gl.shaderSource(s, FS_DEPTH.split("\n", 1)[1])
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)
    vs = gl.createShader(gl.VERTEX_SHADER)      # a fragment shader variable only
    gl.shaderSource(vs, "#extension GL_EXT_frag_depth : enable\n"
                        "void main() { gl_FragDepthEXT = 0.5; gl_Position = vec4(0.0); }")
    gl.compileShader(vs)
    assert not gl.getShaderParameter(vs, gl.COMPILE_STATUS)


# ------------------------------------------------------- EXT_shader_texture_lod --
FS_LOD = """#extension GL_EXT_shader_texture_lod : require
precision mediump float;
uniform sampler2D tex;
uniform samplerCube cube;
uniform int which;
void main() {
    vec2 uv = gl_FragCoord.xy / 4.0;
    if (which == 0) gl_FragColor = texture2DLodEXT(tex, uv, 1.0);
    else if (which == 1) gl_FragColor = texture2DProjLodEXT(tex, vec3(uv * 2.0, 2.0), 2.0);
    else if (which == 2) gl_FragColor = texture2DProjLodEXT(tex, vec4(uv, 7.0, 1.0), 1.0);
    else if (which == 3) gl_FragColor = texture2DGradEXT(tex, uv, vec2(0.5, 0.0), vec2(0.0));
    else if (which == 4)
        gl_FragColor = texture2DProjGradEXT(tex, vec3(uv, 1.0), vec2(1.0), vec2(0.0));
    else if (which == 5)
        gl_FragColor = texture2DProjGradEXT(tex, vec4(uv, 0.0, 1.0), vec2(0.0), vec2(0.2));
    else if (which == 6) gl_FragColor = textureCubeLodEXT(cube, vec3(1.0, uv - 0.5), 1.0);
    else gl_FragColor = textureCubeGradEXT(cube, vec3(1.0, uv - 0.5), vec3(0.0, 0.9, 0.0),
                                           vec3(0.0));
}
"""
FS_LOD_300 = """#version 300 es
precision mediump float;
uniform sampler2D tex;
uniform samplerCube cube;
uniform int which;
out vec4 o;
void main() {
    vec2 uv = gl_FragCoord.xy / 4.0;
    if (which == 0) o = textureLod(tex, uv, 1.0);
    else if (which == 1) o = textureProjLod(tex, vec3(uv * 2.0, 2.0), 2.0);
    else if (which == 2) o = textureProjLod(tex, vec4(uv, 7.0, 1.0), 1.0);
    else if (which == 3) o = textureGrad(tex, uv, vec2(0.5, 0.0), vec2(0.0));
    else if (which == 4) o = textureProjGrad(tex, vec3(uv, 1.0), vec2(1.0), vec2(0.0));
    else if (which == 5) o = textureProjGrad(tex, vec4(uv, 0.0, 1.0), vec2(0.0), vec2(0.2));
    else if (which == 6) o = textureLod(cube, vec3(1.0, uv - 0.5), 1.0);
    else o = textureGrad(cube, vec3(1.0, uv - 0.5), vec3(0.0, 0.9, 0.0), vec3(0.0));
}
"""
LEVEL_COLORS = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255)]   # 4x4, 2x2, 1x1


def _mipmapped(gl, target, faces):
    tex = gl.createTexture()
    gl.bindTexture(target, tex)
    for face in faces:
        for level, rgba in enumerate(LEVEL_COLORS):
            n = 4 >> level
            data = np.tile(np.array(rgba, np.uint8), n * n)
            gl.texImage2D(face, level, gl.RGBA, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE, data)
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST)
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    return tex


def _lod_scene(gl, vs, fs):
    p = program(gl, vs, fs, {"pos": 0})
    gl.viewport(0, 0, 4, 4)
    gl.activeTexture(gl.TEXTURE0)
    _mipmapped(gl, gl.TEXTURE_2D, [gl.TEXTURE_2D])
    gl.activeTexture(gl.TEXTURE1)
    _mipmapped(gl, gl.TEXTURE_CUBE_MAP, [gl.TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)])
    gl.uniform1i(gl.getUniformLocation(p, "tex"), 0)
    gl.uniform1i(gl.getUniformLocation(p, "cube"), 1)
    out = []
    for which in range(8):
        gl.uniform1i(gl.getUniformLocation(p, "which"), which)
        _quad(gl)
        assert err(gl) == GL.NO_ERROR
        out.append(pixels(gl)[:4, :4].copy())
    return out


def test_shader_texture_lod_draws_as_webgl2_does():
    gl = context(kind="webgl")
    gl.getExtension("EXT_shader_texture_lod")
    got = _lod_scene(gl, VS_QUAD, FS_LOD)
    # the level each lookup picks: an explicit LOD, or log2 of the largest gradient
    # in texels (4 * 0.5 -> 1; 4 * |(1, 1)| -> 2.5, level 2; 4 * 0.2: magnified; the
    # cube face's 4 texels over 2 units: 0.9 * 2 -> 0.85, level 1)
    levels = [1, 2, 1, 1, 2, 0, 1, 1]
    for img, level in zip(got, levels):
        assert np.all(img == LEVEL_COLORS[level]), level
    gl2 = context()
    for a, b in zip(_lod_scene(gl2, VS_QUAD_300, FS_LOD_300), got):
        assert np.array_equal(a, b)


def test_shader_texture_lod_needs_the_extension_and_a_fragment_shader():
    gl = context(kind="webgl")
    s = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(s, FS_LOD)
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)
    gl.getExtension("EXT_shader_texture_lod")
    gl.shaderSource(s, FS_LOD.replace("#extension GL_EXT_shader_texture_lod : require",
                                      ""))
    gl.compileShader(s)
    assert not gl.getShaderParameter(s, gl.COMPILE_STATUS)
    assert "'texture2DLodEXT' : undeclared identifier" in gl.getShaderInfoLog(s)
    gl.shaderSource(s, FS_LOD.replace("require", "warn"))
    gl.compileShader(s)
    assert gl.getShaderParameter(s, gl.COMPILE_STATUS)
    assert "WARNING: 0:8: 'GL_EXT_shader_texture_lod' : extension is being used" in \
        gl.getShaderInfoLog(s)
    vs = gl.createShader(gl.VERTEX_SHADER)
    gl.shaderSource(vs, "#extension GL_EXT_shader_texture_lod : enable\n"
                        "uniform sampler2D t;\nvoid main() {"
                        " gl_Position = texture2DLodEXT(t, vec2(0.0), 0.0); }")
    gl.compileShader(vs)
    assert not gl.getShaderParameter(vs, gl.COMPILE_STATUS)


# --------------------------------------------------------- OES_fbo_render_mipmap --
def _render_to_level(gl, level):
    tex = _mipmapped(gl, gl.TEXTURE_2D, [gl.TEXTURE_2D])
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, level)
    return tex


def test_fbo_render_mipmap_needs_the_extension():
    gl = context(kind="webgl")
    _render_to_level(gl, 1)
    assert err(gl) == GL.INVALID_VALUE
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    gl.getExtension("OES_fbo_render_mipmap")
    _render_to_level(gl, 14)                    # log2(MAX_TEXTURE_SIZE = 16384)
    assert err(gl) == GL.NO_ERROR
    _render_to_level(gl, 15)
    assert err(gl) == GL.INVALID_VALUE
    assert context()._extension_enabled("OES_fbo_render_mipmap")


@pytest.mark.parametrize("kind", ["webgl", "webgl2"])
def test_fbo_render_mipmap_draws_into_the_level(kind):
    gl = context(kind=kind)
    if kind == "webgl":
        gl.getExtension("OES_fbo_render_mipmap")
    tex = _render_to_level(gl, 1)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) == 1
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.viewport(0, 0, 2, 2)
    program(gl, VS_QUAD, FS_UNIFORM, {"pos": 0})
    gl.uniform4f(gl.getUniformLocation(gl.getParameter(gl.CURRENT_PROGRAM), "color"),
                 1.0, 1.0, 0.0, 1.0)
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    assert np.all(_read_texture(gl, tex, 1, 2) == [255, 255, 0, 255])
    assert np.all(_read_texture(gl, tex, 0, 4) == LEVEL_COLORS[0])       # untouched


# -------------------------------------------------------------- EXT_float_blend --
def _float_target(gl, kind):
    """A 4x4 32-bit float color buffer (the color-buffer extension enabled)."""
    if kind == "webgl":
        gl.getExtension("WEBGL_color_buffer_float")
    else:
        gl.getExtension("EXT_color_buffer_float")
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x8814, 4, 4)     # RGBA32F(_EXT)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.viewport(0, 0, 4, 4)
    p = program(gl, VS_QUAD, FS_UNIFORM, {"pos": 0})
    gl.uniform4f(gl.getUniformLocation(p, "color"), 0.5, 2.0, -1.0, 0.25)
    gl.clearColor(0.75, 0.5, 0.25, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT)


def _float_pixels(gl):
    out = np.zeros(4 * 4 * 4, np.float32)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.FLOAT, out)
    return out.reshape(4, 4, 4)


@pytest.mark.parametrize("kind", ["webgl", "webgl2"])
def test_float_blend_gates_blending_into_32_bit_float(kind):
    gl = context(kind=kind)
    _float_target(gl, kind)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    _quad(gl)
    assert err(gl) == GL.INVALID_OPERATION
    assert np.all(_float_pixels(gl) == [0.75, 0.5, 0.25, 1.0])    # nothing drawn
    gl.disable(gl.BLEND)                     # without blending: no extension needed
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    assert np.all(_float_pixels(gl) == [0.5, 2.0, -1.0, 0.25])    # unclamped
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    assert type(gl.getExtension("EXT_float_blend")).__name__ == "EXT_float_blend"
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    assert np.all(_float_pixels(gl) == [1.25, 2.5, -0.75, 1.25])  # ONE, ONE: the sum


def test_float_blend_leaves_16_bit_float_and_unorm_alone():
    gl = context()
    gl.getExtension("EXT_color_buffer_float")
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA16F, 4, 4)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    program(gl, VS_QUAD, FS_UNIFORM, {"pos": 0})
    gl.enable(gl.BLEND)
    _quad(gl)
    assert err(gl) == GL.NO_ERROR
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR


# ----------------------------------------------------------- WEBGL_lose_context --
@pytest.mark.parametrize("kind", ["webgl", "webgl2"])
def test_lose_and_restore_context(kind):
    gl = context(kind=kind)
    ext = gl.getExtension("WEBGL_lose_context")
    vao_ext = gl.getExtension("OES_vertex_array_object") if kind == "webgl" else None
    ext.restoreContext()                         # not lost
    assert err(gl) == GL.INVALID_OPERATION
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    prog = program(gl, VS_QUAD, FS_UNIFORM, {"pos": 0})
    loc = gl.getUniformLocation(prog, "color")
    gl.clearColor(1, 0, 0, 1)
    gl.enable(gl.DEPTH_TEST)
    ext.loseContext()
    assert gl.isContextLost()
    assert err(gl) == GL.CONTEXT_LOST_WEBGL and err(gl) == GL.NO_ERROR
    assert gl.createTexture() is None and gl.getExtension("WEBGL_lose_context") is None
    ext.loseContext()                            # already lost: nothing more
    assert gl.isContextLost()
    ext.restoreContext()
    assert not gl.isContextLost() and err(gl) == GL.NO_ERROR
    # the state of a new context ...
    assert gl.getParameter(gl.TEXTURE_BINDING_2D) is None
    assert gl.getParameter(gl.ARRAY_BUFFER_BINDING) is None
    assert gl.getParameter(gl.CURRENT_PROGRAM) is None
    assert list(gl.getParameter(gl.COLOR_CLEAR_VALUE)) == [0, 0, 0, 0]
    assert gl.getParameter(gl.DEPTH_TEST) is False
    # ... where the objects from before are another (lost) context's
    assert not gl.isTexture(tex) and not gl.isBuffer(buf) and not gl.isProgram(prog)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    assert err(gl) == GL.INVALID_OPERATION
    gl.useProgram(prog)
    assert err(gl) == GL.INVALID_OPERATION
    gl.uniform4f(loc, 1, 1, 1, 1)
    assert err(gl) == GL.INVALID_OPERATION
    assert gl.getParameter(gl.TEXTURE_BINDING_2D) is None
    # extensions: enabled again through new objects; this one survives
    assert gl.getExtension("WEBGL_lose_context") is ext
    if vao_ext is not None:
        assert not gl._extension_enabled("OES_vertex_array_object")
        assert vao_ext.createVertexArrayOES() is None           # the old, lost one's
        assert gl.getExtension("OES_vertex_array_object") is not vao_ext
    # and it draws
    program(gl, VS_QUAD, FS_GREEN, {"pos": 0})
    _quad(gl)
    assert np.all(pixels(gl) == [0, 255, 0, 255]) and err(gl) == GL.NO_ERROR
    # lost and restored again, by the same object
    ext.loseContext()
    ext.restoreContext()
    assert not gl.isContextLost() and not pixels(gl).any()


def test_a_context_lost_to_a_runaway_loop_may_be_restored():
    gl = context(kind="webgl")
    ext = gl.getExtension("WEBGL_lose_context")
    gl._lose_context()                           # what draw.py does
    ext.restoreContext()
    assert not gl.isContextLost()
    assert gl.getSupportedExtensions() is not None


def _restore(gl):
    ext = gl.getExtension("WEBGL_lose_context")
    ext.loseContext()
    ext.restoreContext()
    assert not gl.isContextLost() and err(gl) == GL.NO_ERROR


def test_restore_leaves_other_contexts_objects_alone():
    gl, other = context(kind="webgl"), context(kind="webgl")
    tex, buf = other.createTexture(), other.createBuffer()
    other.bindTexture(other.TEXTURE_2D, tex)
    other.bindBuffer(other.ARRAY_BUFFER, buf)
    prog = program(other, VS_QUAD, FS_GREEN, {"pos": 0})
    vao_ext = other.getExtension("OES_vertex_array_object")
    vao = vao_ext.createVertexArrayOES()
    _restore(gl)
    # the other context's objects, extension and state are as they were ...
    assert other.isTexture(tex) and other.isBuffer(buf) and other.isProgram(prog)
    assert other.getParameter(other.TEXTURE_BINDING_2D) is tex
    assert other.getParameter(other.CURRENT_PROGRAM) is prog
    vao_ext.bindVertexArrayOES(vao)
    assert vao_ext.isVertexArrayOES(vao)
    assert other.getParameter(vao_ext.VERTEX_ARRAY_BINDING_OES) is vao
    vao_ext.bindVertexArrayOES(None)
    _quad(other)
    assert np.all(pixels(other) == [0, 255, 0, 255]) and err(other) == GL.NO_ERROR
    # ... and still not the restored context's, though both are of a first epoch now
    _restore(other)
    assert not gl.isTexture(tex) and err(gl) == GL.NO_ERROR
    new_tex = gl.createTexture()
    other.bindTexture(other.TEXTURE_2D, new_tex)
    assert err(other) == GL.INVALID_OPERATION and not other.isTexture(new_tex)
    gl.bindTexture(gl.TEXTURE_2D, new_tex)
    assert gl.isTexture(new_tex) and err(gl) == GL.NO_ERROR


def test_old_extension_objects_do_nothing_after_a_restore():
    gl = context(kind="webgl")
    old_vao_ext = gl.getExtension("OES_vertex_array_object")
    old_inst = gl.getExtension("ANGLE_instanced_arrays")
    old_db = gl.getExtension("WEBGL_draw_buffers")
    _restore(gl)
    vao_ext = gl.getExtension("OES_vertex_array_object")
    inst = gl.getExtension("ANGLE_instanced_arrays")
    db = gl.getExtension("WEBGL_draw_buffers")
    assert vao_ext is not old_vao_ext and inst is not old_inst and db is not old_db
    # OES_vertex_array_object: no object, no binding, no deletion through the old one
    assert old_vao_ext.createVertexArrayOES() is None
    vao = vao_ext.createVertexArrayOES()
    old_vao_ext.bindVertexArrayOES(vao)
    assert gl.getParameter(vao_ext.VERTEX_ARRAY_BINDING_OES) is None
    vao_ext.bindVertexArrayOES(vao)
    assert not old_vao_ext.isVertexArrayOES(vao) and vao_ext.isVertexArrayOES(vao)
    old_vao_ext.deleteVertexArrayOES(vao)
    assert vao_ext.isVertexArrayOES(vao)
    assert gl.getParameter(vao_ext.VERTEX_ARRAY_BINDING_OES) is vao
    # ANGLE_instanced_arrays: neither divisors nor draws
    _instanced_scene(gl, old_inst.vertexAttribDivisorANGLE)
    assert gl.getVertexAttrib(1, inst.VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE) == 0
    old_inst.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert not pixels(gl).any()
    _instanced_scene(gl, inst.vertexAttribDivisorANGLE)
    inst.drawArraysInstancedANGLE(gl.TRIANGLES, 0, 6, 4)
    assert np.array_equal(pixels(gl), _expected_instances())
    # WEBGL_draw_buffers: the draw buffer stays BACK
    old_db.drawBuffersWEBGL([gl.NONE])
    assert gl.getParameter(db.DRAW_BUFFER0_WEBGL) == gl.BACK
    db.drawBuffersWEBGL([gl.NONE])
    assert gl.getParameter(db.DRAW_BUFFER0_WEBGL) == gl.NONE
    assert err(gl) == GL.NO_ERROR
