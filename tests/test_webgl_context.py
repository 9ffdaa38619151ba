"""The context object: creation, attributes, constants, getParameter, getError,
WebGL 1 versus WebGL 2 surface, extensions, context loss."""
import numpy as np
import pytest

import pygl
from pygl import constants as GL

import webgl_fakes as fk


def ctx(kind="webgl2", **attrs):
    return pygl.Canvas(16, 8).getContext(kind, **attrs)


def test_get_context_same_object_and_other_type_none():
    c = pygl.Canvas()
    assert (c.width, c.height) == (300, 150)
    gl = c.getContext("webgl2")
    assert isinstance(gl, pygl.WebGL2RenderingContext)
    assert c.getContext("webgl2") is gl
    assert c.getContext("webgl") is None
    assert c.getContext("2d") is None
    assert gl.canvas is c
    assert (gl.drawingBufferWidth, gl.drawingBufferHeight) == (300, 150)
    c1 = pygl.Canvas()
    gl1 = c1.getContext("experimental-webgl")
    assert isinstance(gl1, pygl.WebGLRenderingContext)
    assert c1.getContext("webgl") is gl1 and c1.getContext("webgl2") is None


def test_context_attributes_defaults_and_actual():
    a = ctx().getContextAttributes()
    assert a == {"alpha": True, "depth": True, "stencil": False, "antialias": True,
                 "premultipliedAlpha": True, "preserveDrawingBuffer": False,
                 "powerPreference": "default", "failIfMajorPerformanceCaveat": False,
                 "desynchronized": False, "xrCompatible": False}
    b = pygl.Canvas().getContext("webgl", {"antialias": False}, stencil=1,
                                 desynchronized=True)
    attrs = b.getContextAttributes()
    assert attrs["antialias"] is False and attrs["stencil"] is True
    assert attrs.antialias is False and attrs.alpha is True     # JS-style access
    with pytest.raises(AttributeError):
        attrs.nope
    assert attrs["desynchronized"] is False
    with pytest.raises(TypeError):
        ctx(antialais=False)
    with pytest.raises(TypeError):
        ctx(powerPreference="fast")
    with pytest.raises(TypeError):
        pygl.Canvas().getContext(2)


def test_constants_on_context_and_module():
    gl, gl1 = ctx(), ctx("webgl")
    assert gl.TRIANGLES == 4 and gl.FLOAT == 0x1406 and gl.RGBA8 == 0x8058
    assert gl.UNPACK_FLIP_Y_WEBGL == 0x9240 and gl.CONTEXT_LOST_WEBGL == 0x9242
    assert gl.BROWSER_DEFAULT_WEBGL == 0x9244 and gl.MAX_CLIENT_WAIT_TIMEOUT_WEBGL == 0x9247
    assert GL.TIMEOUT_IGNORED == -1 and GL.INVALID_INDEX == 0xFFFFFFFF
    assert GL.DRAW_FRAMEBUFFER_BINDING == GL.FRAMEBUFFER_BINDING == 0x8CA6
    assert GL.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC == 0x9279 and GL.SAMPLER_2D_ARRAY_SHADOW == 0x8DC4
    assert len(GL.WEBGL1_NAMES) == 296 and len(GL.WEBGL2_NAMES) == 569
    assert gl1.TRIANGLES == 4 and not hasattr(gl1, "RGBA8")
    assert all(getattr(gl, n) == getattr(GL, n) for n in GL.WEBGL2_NAMES)


WEBGL2_ONLY_METHODS = ("createVertexArray", "bindVertexArray", "drawArraysInstanced",
                       "drawElementsInstanced", "drawRangeElements", "vertexAttribIPointer",
                       "vertexAttribDivisor", "vertexAttribI4i", "uniform1ui",
                       "uniformMatrix2x3fv", "copyBufferSubData", "getBufferSubData")


def test_webgl1_has_no_webgl2_api():
    gl1, gl2 = ctx("webgl"), ctx()
    for name in WEBGL2_ONLY_METHODS:
        assert not hasattr(gl1, name), name
        assert callable(getattr(gl2, name)), name


def test_get_parameter_defaults():
    gl = ctx(antialias=False)
    P = gl.getParameter
    assert P(gl.VIEWPORT).dtype == np.int32 and P(gl.VIEWPORT).tolist() == [0, 0, 16, 8]
    assert P(gl.SCISSOR_BOX).tolist() == [0, 0, 16, 8]
    assert P(gl.MAX_VIEWPORT_DIMS).tolist() == [16384, 16384]
    assert P(gl.COLOR_CLEAR_VALUE).dtype == np.float32
    assert P(gl.COLOR_CLEAR_VALUE).tolist() == [0, 0, 0, 0]
    assert P(gl.DEPTH_RANGE).tolist() == [0.0, 1.0]
    assert P(gl.BLEND_COLOR).tolist() == [0, 0, 0, 0]
    assert P(gl.ALIASED_POINT_SIZE_RANGE).tolist() == [1.0, 255.0]
    assert P(gl.ALIASED_LINE_WIDTH_RANGE).tolist() == [1.0, 255.0]
    assert P(gl.COLOR_WRITEMASK) == [True, True, True, True]
    assert P(gl.DITHER) is True and P(gl.BLEND) is False and P(gl.DEPTH_TEST) is False
    assert P(gl.RASTERIZER_DISCARD) is False
    assert P(gl.DEPTH_WRITEMASK) is True and P(gl.DEPTH_FUNC) == gl.LESS
    assert P(gl.DEPTH_CLEAR_VALUE) == 1.0 and P(gl.LINE_WIDTH) == 1.0
    assert P(gl.CULL_FACE_MODE) == gl.BACK and P(gl.FRONT_FACE) == gl.CCW
    assert P(gl.BLEND_EQUATION) == P(gl.BLEND_EQUATION_ALPHA) == gl.FUNC_ADD
    assert (P(gl.BLEND_SRC_RGB), P(gl.BLEND_DST_RGB)) == (gl.ONE, gl.ZERO)
    assert (P(gl.BLEND_SRC_ALPHA), P(gl.BLEND_DST_ALPHA)) == (gl.ONE, gl.ZERO)
    assert P(gl.STENCIL_FUNC) == P(gl.STENCIL_BACK_FUNC) == gl.ALWAYS
    assert P(gl.STENCIL_VALUE_MASK) == P(gl.STENCIL_BACK_WRITEMASK) == 0xFFFFFFFF
    assert P(gl.STENCIL_REF) == 0 and P(gl.STENCIL_FAIL) == gl.KEEP
    assert P(gl.STENCIL_PASS_DEPTH_PASS) == P(gl.STENCIL_BACK_PASS_DEPTH_FAIL) == gl.KEEP
    assert P(gl.SAMPLE_COVERAGE_VALUE) == 1.0 and P(gl.SAMPLE_COVERAGE_INVERT) is False
    assert P(gl.POLYGON_OFFSET_FACTOR) == 0.0 and P(gl.POLYGON_OFFSET_UNITS) == 0.0
    assert P(gl.PACK_ALIGNMENT) == 4 and P(gl.UNPACK_ALIGNMENT) == 4
    assert P(gl.UNPACK_FLIP_Y_WEBGL) is False
    assert P(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL) == gl.BROWSER_DEFAULT_WEBGL
    assert P(gl.ACTIVE_TEXTURE) == gl.TEXTURE0
    assert P(gl.GENERATE_MIPMAP_HINT) == gl.DONT_CARE
    assert P(gl.FRAGMENT_SHADER_DERIVATIVE_HINT) == gl.DONT_CARE
    for pname in (gl.ARRAY_BUFFER_BINDING, gl.ELEMENT_ARRAY_BUFFER_BINDING,
                  gl.CURRENT_PROGRAM, gl.FRAMEBUFFER_BINDING, gl.RENDERBUFFER_BINDING,
                  gl.TEXTURE_BINDING_2D, gl.VERTEX_ARRAY_BINDING, gl.COPY_READ_BUFFER_BINDING,
                  gl.UNIFORM_BUFFER_BINDING, gl.SAMPLER_BINDING, gl.READ_FRAMEBUFFER_BINDING):
        assert P(pname) is None
    assert P(gl.READ_BUFFER) == gl.BACK and P(gl.DRAW_BUFFER0) == gl.BACK
    assert P(gl.DRAW_BUFFER1) == gl.NONE
    assert P(gl.IMPLEMENTATION_COLOR_READ_FORMAT) == gl.RGBA
    assert P(gl.IMPLEMENTATION_COLOR_READ_TYPE) == gl.UNSIGNED_BYTE
    assert P(gl.COMPRESSED_TEXTURE_FORMATS).tolist() == []
    assert gl.getError() == gl.NO_ERROR


def test_limits():
    gl = ctx()
    P = gl.getParameter
    expected = {gl.MAX_VERTEX_ATTRIBS: 16, gl.MAX_RENDERBUFFER_SIZE: 16384,
                gl.MAX_TEXTURE_SIZE: 16384, gl.MAX_DRAW_BUFFERS: 8,
                gl.MAX_COLOR_ATTACHMENTS: 8, gl.MAX_SAMPLES: 16,
                gl.MAX_COMBINED_TEXTURE_IMAGE_UNITS: 32, gl.MAX_VARYING_VECTORS: 32,
                gl.MAX_ELEMENT_INDEX: 0xFFFFFFFF, gl.SUBPIXEL_BITS: 8,
                gl.MAX_VERTEX_UNIFORM_VECTORS: 4096, gl.MIN_PROGRAM_TEXEL_OFFSET: -8,
                gl.MAX_CLIENT_WAIT_TIMEOUT_WEBGL: 0, gl.MAX_SERVER_WAIT_TIMEOUT: 0}
    for pname, value in expected.items():
        assert P(pname) == value, hex(pname)
    assert P(gl.MAX_TEXTURE_LOD_BIAS) == 16.0
    assert gl.getError() == gl.NO_ERROR


def test_framebuffer_bits_follow_attributes():
    gl = ctx()
    assert [gl.getParameter(p) for p in (gl.RED_BITS, gl.ALPHA_BITS, gl.DEPTH_BITS,
                                         gl.STENCIL_BITS, gl.SAMPLES, gl.SAMPLE_BUFFERS)] \
        == [8, 8, 24, 0, 4, 1]
    gl = ctx(alpha=False, depth=False, stencil=True, antialias=False)
    assert [gl.getParameter(p) for p in (gl.ALPHA_BITS, gl.DEPTH_BITS, gl.STENCIL_BITS,
                                         gl.SAMPLES, gl.SAMPLE_BUFFERS)] == [0, 0, 8, 0, 0]


def test_strings():
    gl, gl1 = ctx(), ctx("webgl")
    assert gl.getParameter(gl.VERSION).startswith("WebGL 2.0")
    assert gl1.getParameter(gl.VERSION).startswith("WebGL 1.0")
    assert gl.getParameter(gl.SHADING_LANGUAGE_VERSION).startswith("WebGL GLSL ES 3.00")
    assert gl1.getParameter(gl.SHADING_LANGUAGE_VERSION).startswith("WebGL GLSL ES 1.0")
    assert isinstance(gl.getParameter(gl.VENDOR), str)
    assert isinstance(gl.getParameter(gl.RENDERER), str)


def test_webgl2_parameters_are_invalid_enum_in_webgl1():
    gl1 = ctx("webgl")
    for pname in (GL.MAX_3D_TEXTURE_SIZE, GL.VERTEX_ARRAY_BINDING, GL.RASTERIZER_DISCARD,
                  GL.PACK_ROW_LENGTH, GL.MAX_SAMPLES, GL.READ_BUFFER):
        assert gl1.getParameter(pname) is None
        assert gl1.getError() == GL.INVALID_ENUM
    assert gl1.getParameter(GL.MAX_VERTEX_ATTRIBS) == 16


def test_get_parameter_bad_enum_and_type():
    gl = ctx()
    assert gl.getParameter(0x1234) is None
    assert gl.getError() == gl.INVALID_ENUM
    with pytest.raises(TypeError):
        gl.getParameter("VIEWPORT")


def test_error_flags_once_each_oldest_first():
    gl = ctx()
    gl.enable(0x1234)               # INVALID_ENUM
    gl.lineWidth(-1)                # INVALID_VALUE
    gl.enable(0x4321)               # INVALID_ENUM again: already recorded
    gl.depthRange(1, 0)             # INVALID_OPERATION
    assert [gl.getError() for _ in range(4)] == [gl.INVALID_ENUM, gl.INVALID_VALUE,
                                                 gl.INVALID_OPERATION, gl.NO_ERROR]


def test_extensions():
    gl = ctx()
    # WebGL 2: the texture extensions that apply to it (the others are core in WebGL 2;
    # tests/test_extensions.py checks the whole list)
    names = gl.getSupportedExtensions()
    assert {"EXT_texture_filter_anisotropic", "OES_texture_float_linear"} <= set(names)
    assert "OES_texture_float" not in names and names == sorted(names)
    assert gl.getExtension("OES_texture_float") is None
    with pytest.raises(TypeError):
        gl.getExtension(None)
    gl.finish()
    gl.flush()
    assert gl.getError() == gl.NO_ERROR


def test_lost_context_is_inert():
    gl = ctx()
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.enable(0x1234)                   # a pending error is dropped by the loss
    gl._lose_context()
    assert type(gl).__name__ == "WebGL2RenderingContext"
    assert isinstance(gl, pygl.WebGL2RenderingContext)
    assert gl.isContextLost() is True
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    assert gl.getError() == gl.NO_ERROR
    assert gl.isBuffer(buf) is False and gl.isEnabled(gl.DITHER) is False
    assert gl.getParameter(gl.VIEWPORT) is None
    assert gl.getContextAttributes() is None and gl.getSupportedExtensions() is None
    assert gl.createBuffer() is None
    assert gl.getAttribLocation(None, "x") == -1
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)        # nothing happens
    assert gl.canvas.to_numpy()[0, 0].tolist() == [0, 0, 0, 0]
    assert gl.getError() == gl.NO_ERROR


def test_loop_budget_status_loses_the_context(monkeypatch):
    fk.install(monkeypatch)
    rec = fk.record_draws(monkeypatch, status=2)     # PGL_ERR_LOOP_BUDGET
    gl = ctx()
    gl.useProgram(fk.make_program(gl))
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert len(rec.draws) == 1 and rec.draws[0]["loop_budget"] == 1 << 22
    assert gl.isContextLost()
    assert gl.getError() == gl.CONTEXT_LOST_WEBGL
    assert gl.pyglLastDrawStats()["vertices_shaded"] == 3
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert len(rec.draws) == 1


def test_out_of_memory_status(monkeypatch):
    fk.install(monkeypatch)
    fk.record_draws(monkeypatch, status=3)          # PGL_ERR_OUT_OF_MEMORY
    gl = ctx()
    gl.useProgram(fk.make_program(gl))
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.OUT_OF_MEMORY and not gl.isContextLost()
