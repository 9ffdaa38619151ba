"""WebGL extensions (pygl/webgl/extensions.py): the table per version, getExtension's
objects and enabling, and what the enabled set gates: the derivative hint, 32-bit
indices, anisotropy's getParameter, and GLSL `#extension` / derivatives."""
import numpy as np
import pytest

import pygl
from pygl import constants as GL
from pygl.glsl import compile_shader

from webgl_scene import QUAD, context, pixels

DERIV_HINT = 0x8B8B
EXT_1 = ["ANGLE_instanced_arrays", "EXT_blend_minmax", "EXT_frag_depth",
         "EXT_shader_texture_lod", "EXT_texture_filter_anisotropic",
         "OES_element_index_uint", "OES_fbo_render_mipmap", "OES_standard_derivatives",
         "OES_texture_float", "OES_texture_float_linear", "OES_texture_half_float",
         "OES_texture_half_float_linear", "OES_vertex_array_object", "WEBGL_depth_texture",
         "WEBGL_draw_buffers", "WEBGL_lose_context"]
EXT_2 = ["EXT_texture_filter_anisotropic", "OES_texture_float_linear", "WEBGL_lose_context"]
# offered once the context has the renderbuffer code that gates them (float color
# buffers, and blending into them)
COLOR_1 = ["EXT_color_buffer_half_float", "EXT_float_blend", "WEBGL_color_buffer_float"]
COLOR_2 = ["EXT_color_buffer_float", "EXT_color_buffer_half_float", "EXT_float_blend"]
DERIV = "GL_OES_standard_derivatives"


def offered(gl):
    """What getSupportedExtensions must list on gl."""
    webgl2 = isinstance(gl, pygl.WebGL2RenderingContext)
    names = EXT_2 if webgl2 else EXT_1
    if hasattr(gl, "_renderbuffer_formats"):
        names = names + (COLOR_2 if webgl2 else COLOR_1)
    return sorted(names)


def err(gl):
    return gl.getError()


# ------------------------------------------------------------------- the API --

def test_supported_extensions_per_version():
    for kind in ("webgl", "webgl2"):
        gl = context(kind=kind)
        assert gl.getSupportedExtensions() == offered(gl)


@pytest.mark.parametrize("cls, kind, color", [
    (pygl.WebGLRenderingContext, "webgl", COLOR_1),
    (pygl.WebGL2RenderingContext, "webgl2", COLOR_2)])
def test_color_buffer_extensions_follow_the_renderbuffer_code(monkeypatch, cls, kind, color):
    monkeypatch.setattr(cls, "_renderbuffer_formats", lambda self: {}, raising=False)
    gl = context(kind=kind)
    assert gl.getSupportedExtensions() == sorted((EXT_2 if kind == "webgl2" else EXT_1)
                                                 + color)
    half = gl.getExtension("ext_color_buffer_half_float")
    assert gl._extension_enabled("EXT_color_buffer_half_float")
    assert (half.RGBA16F_EXT, half.RGB16F_EXT, half.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT,
            half.UNSIGNED_NORMALIZED_EXT) == (0x881A, 0x881B, 0x8211, 0x8C17)
    if kind == "webgl":
        assert gl.getExtension("WEBGL_color_buffer_float").RGBA32F_EXT == 0x8814
        assert gl.getExtension("EXT_color_buffer_float") is None
    else:
        assert type(gl.getExtension("EXT_color_buffer_float")).__name__ == \
            "EXT_color_buffer_float"
        assert gl.getExtension("WEBGL_color_buffer_float") is None


@pytest.mark.parametrize("kind, ext, fmt", [
    ("webgl", "EXT_color_buffer_half_float", 0x881A),     # RGBA16F_EXT
    ("webgl", "WEBGL_color_buffer_float", 0x8814),        # RGBA32F_EXT
    ("webgl2", "EXT_color_buffer_float", 0x8814),         # RGBA32F
    ("webgl2", "EXT_color_buffer_half_float", 0x881A)])   # RGBA16F
def test_color_buffer_extensions_enable_float_renderbuffers(kind, ext, fmt):
    gl = context(kind=kind)
    if not hasattr(gl, "_renderbuffer_formats"):
        pytest.skip("renderbuffers (renderbuffers.py) are not part of this context yet")
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, 4, 4)
    assert err(gl) == GL.INVALID_ENUM
    gl.getExtension(ext)
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, 4, 4)
    assert err(gl) == GL.NO_ERROR


@pytest.mark.parametrize("kind", ["webgl", "webgl2"])
def test_get_extension_identity_case_and_enabling(kind):
    gl, other = context(kind=kind), context(kind=kind)
    for name in offered(gl):
        assert not gl._extension_enabled(name)
        ext = gl.getExtension(name.lower())
        assert type(ext).__name__ == name
        assert gl._extension_enabled(name)
        assert gl.getExtension(name) is ext and gl.getExtension(name.upper()) is ext
        assert other.getExtension(name) is not ext      # one object per context
    assert gl.getExtension("WEBGL_no_such_extension") is None
    assert gl.getExtension("") is None
    assert err(gl) == GL.NO_ERROR
    with pytest.raises(TypeError):
        gl.getExtension(7)


def test_webgl2_core_extensions_are_not_offered_but_enabled():
    gl = context()
    for name in ("OES_standard_derivatives", "OES_element_index_uint",
                 "OES_vertex_array_object", "WEBGL_depth_texture", "OES_texture_float"):
        assert gl.getExtension(name) is None
    for name in ("OES_standard_derivatives", "OES_element_index_uint",
                 "OES_vertex_array_object", "WEBGL_depth_texture", "ANGLE_instanced_arrays",
                 "EXT_blend_minmax", "EXT_frag_depth", "EXT_shader_texture_lod",
                 "OES_fbo_render_mipmap", "WEBGL_draw_buffers"):
        assert gl.getExtension(name) is None
        assert gl._extension_enabled(name)
    assert not gl._extension_enabled("OES_texture_float")


def test_extension_constants():
    gl = context(kind="webgl")
    assert gl.getExtension("OES_standard_derivatives").FRAGMENT_SHADER_DERIVATIVE_HINT_OES \
        == 0x8B8B
    aniso = gl.getExtension("EXT_texture_filter_anisotropic")
    assert (aniso.TEXTURE_MAX_ANISOTROPY_EXT, aniso.MAX_TEXTURE_MAX_ANISOTROPY_EXT) == \
        (0x84FE, 0x84FF)
    assert gl.getExtension("WEBGL_depth_texture").UNSIGNED_INT_24_8_WEBGL == 0x84FA
    assert gl.getExtension("OES_texture_half_float").HALF_FLOAT_OES == 0x8D61
    assert gl.getExtension("OES_vertex_array_object").VERTEX_ARRAY_BINDING_OES == 0x85B5
    with pytest.raises(AttributeError):          # read-only, as the IDL constants are
        aniso.TEXTURE_MAX_ANISOTROPY_EXT = 1


def test_lost_context_offers_no_extensions():
    gl = context(kind="webgl")
    vao_ext = gl.getExtension("OES_vertex_array_object")
    vao = vao_ext.createVertexArrayOES()
    vao_ext.bindVertexArrayOES(vao)
    gl._lose_context()
    assert gl.getSupportedExtensions() is None
    assert gl.getExtension("OES_standard_derivatives") is None
    assert vao_ext.createVertexArrayOES() is None and vao_ext.isVertexArrayOES(vao) is False
    vao_ext.deleteVertexArrayOES(vao)
    assert not vao._deleted


# ----------------------------------------------------------- gated parameters --

def test_derivative_hint_webgl1_needs_the_extension():
    gl = context(kind="webgl")
    assert gl.getParameter(DERIV_HINT) is None and err(gl) == GL.INVALID_ENUM
    gl.hint(DERIV_HINT, GL.NICEST)
    assert err(gl) == GL.INVALID_ENUM
    gl.getExtension("OES_standard_derivatives")
    assert gl.getParameter(DERIV_HINT) == GL.DONT_CARE
    gl.hint(DERIV_HINT, GL.NICEST)
    assert err(gl) == GL.NO_ERROR and gl.getParameter(DERIV_HINT) == GL.NICEST
    gl.hint(DERIV_HINT, GL.LINEAR)                  # still a mode check
    assert err(gl) == GL.INVALID_ENUM and gl.getParameter(DERIV_HINT) == GL.NICEST


def test_derivative_hint_is_core_in_webgl2():
    gl = context()
    assert gl.getParameter(gl.FRAGMENT_SHADER_DERIVATIVE_HINT) == GL.DONT_CARE
    gl.hint(gl.FRAGMENT_SHADER_DERIVATIVE_HINT, GL.FASTEST)
    assert err(gl) == GL.NO_ERROR
    assert gl.getParameter(gl.FRAGMENT_SHADER_DERIVATIVE_HINT) == GL.FASTEST


@pytest.mark.parametrize("kind", ["webgl", "webgl2"])
def test_max_anisotropy_needs_the_extension(kind):
    gl = context(kind=kind)
    assert gl.getParameter(0x84FF) is None and err(gl) == GL.INVALID_ENUM
    gl.getExtension("EXT_texture_filter_anisotropic")
    assert gl.getParameter(0x84FF) == 16.0 and err(gl) == GL.NO_ERROR


# ------------------------------------------------------------ 32-bit indices --

VS1 = "attribute vec2 pos;\nvoid main() { gl_Position = vec4(pos, 0.0, 1.0); }\n"
FS1_RED = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n"


def _shader(gl, kind, src):
    s = gl.createShader(kind)
    gl.shaderSource(s, src)
    gl.compileShader(s)
    return s


def _program(gl, vs, fs):
    p = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, vs), (gl.FRAGMENT_SHADER, fs)):
        s = _shader(gl, kind, src)
        assert gl.getShaderParameter(s, gl.COMPILE_STATUS), gl.getShaderInfoLog(s)
        gl.attachShader(p, s)
    gl.linkProgram(p)
    assert gl.getProgramParameter(p, gl.LINK_STATUS), gl.getProgramInfoLog(p)
    gl.useProgram(p)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array(QUAD, np.float32), gl.STATIC_DRAW)
    loc = gl.getAttribLocation(p, "pos")
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 0)
    gl.enableVertexAttribArray(loc)
    return p


def test_uint_indices_in_webgl1_need_oes_element_index_uint():
    gl = context(4, 4, kind="webgl")
    _program(gl, VS1, FS1_RED)
    ibuf = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibuf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, np.arange(6, dtype=np.uint32), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_INT, 0)
    assert err(gl) == GL.INVALID_ENUM
    assert pixels(gl)[..., 0].max() == 0                 # nothing drawn
    gl.getExtension("OES_element_index_uint")
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_INT, 0)
    assert err(gl) == GL.NO_ERROR
    assert (pixels(gl) == [255, 0, 0, 255]).all()


def test_webgl1_vertex_array_objects():
    gl = context(4, 4, kind="webgl")
    assert gl.getParameter(0x85B5) is None and err(gl) == GL.INVALID_ENUM
    ext = gl.getExtension("OES_vertex_array_object")
    assert gl.getParameter(ext.VERTEX_ARRAY_BINDING_OES) is None and err(gl) == GL.NO_ERROR
    vao = ext.createVertexArrayOES()
    assert type(vao).__name__ == "WebGLVertexArrayObjectOES"
    assert ext.isVertexArrayOES(vao) is False          # not bound yet (ES 3.0 §6.1.10)
    ext.bindVertexArrayOES(vao)
    assert ext.isVertexArrayOES(vao) and gl.getParameter(0x85B5) is vao
    _program(gl, VS1, FS1_RED)                        # its attribute setup goes into vao
    ext.bindVertexArrayOES(None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)                 # default VAO: pos disabled, (0,0,0,1)
    assert err(gl) == GL.NO_ERROR and pixels(gl)[..., 0].max() == 0
    ext.bindVertexArrayOES(vao)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR and (pixels(gl) == [255, 0, 0, 255]).all()
    ext.deleteVertexArrayOES(vao)                     # deleting the bound one binds null
    assert gl.getParameter(0x85B5) is None and not ext.isVertexArrayOES(vao)
    ext.bindVertexArrayOES(vao)
    assert err(gl) == GL.INVALID_OPERATION
    other = context(kind="webgl").getExtension("OES_vertex_array_object")
    other.bindVertexArrayOES(ext.createVertexArrayOES())   # another context's object
    assert other._ctx.getError() == GL.INVALID_OPERATION


# ------------------------------------------------------------- GLSL #extension --

BODY = ("precision mediump float;\n"
        "void main() { gl_FragColor = vec4(dFdx(gl_FragCoord.x)); }\n")


def fs(directive, ext=frozenset(), version=1):
    return compile_shader(f"#extension {directive}\n" + BODY, "fragment", version, ext)


@pytest.mark.parametrize("directive, allowed, ok, log", [
    (f"{DERIV} : require", {DERIV}, True, ""),
    (f"{DERIV} : enable", {DERIV}, True, ""),
    (f"{DERIV} : warn", {DERIV}, True,       # GLSL ES 1.00 §3.4: warn on each use
     f"WARNING: 0:3: '{DERIV}' : extension is being used\n"),
    (f"{DERIV} : require", set(), False,
     f"ERROR: 0:1: '{DERIV}' : extension is not supported\n"),
    (f"{DERIV} : enable", set(), False,
     f"WARNING: 0:1: '{DERIV}' : extension is not supported\n"
     "ERROR: 0:3: 'dFdx' : undeclared identifier\n"),
    (f"{DERIV} : disable", {DERIV}, False, "ERROR: 0:3: 'dFdx' : undeclared identifier\n"),
    ("all : warn", {DERIV}, True, f"WARNING: 0:3: '{DERIV}' : extension is being used\n"),
    ("all : disable", {DERIV}, False, "ERROR: 0:3: 'dFdx' : undeclared identifier\n"),
    ("all : require", {DERIV}, False,
     "ERROR: 0:1: 'require' : extension 'all' cannot have 'require' behavior\n"),
    ("all : enable", {DERIV}, False,
     "ERROR: 0:1: 'enable' : extension 'all' cannot have 'enable' behavior\n"),
])
def test_extension_directive_with_derivatives(directive, allowed, ok, log):
    r = fs(directive, frozenset(allowed))
    assert (r.ok, r.info_log) == (ok, log)


@pytest.mark.parametrize("behaviour", ["enable", "warn", "disable"])
def test_unknown_extension_warns_unless_required(behaviour):
    src = f"#extension GL_EXT_nothing : {behaviour}\nvoid main() {{}}\n"
    r = compile_shader(src, "vertex", 1, {DERIV})
    assert r.ok and r.info_log == "WARNING: 0:1: 'GL_EXT_nothing' : extension is not supported\n"
    r = compile_shader(src.replace(behaviour, "require"), "vertex", 1, {DERIV})
    assert not r.ok
    assert r.info_log == "ERROR: 0:1: 'GL_EXT_nothing' : extension is not supported\n"


@pytest.mark.parametrize("behaviour", ["warn", "disable"])
def test_all_with_warn_or_disable_is_fine(behaviour):
    r = compile_shader(f"#extension all : {behaviour}\nvoid main() {{}}\n", "vertex", 1)
    assert (r.ok, r.info_log) == (True, "")


def test_extension_macro_only_when_allowed():
    src = f"#ifdef {DERIV}\n#if {DERIV} == 1\n#error one\n#endif\n#endif\nvoid main() {{}}\n"
    assert compile_shader(src, "vertex", 1).ok
    r = compile_shader(src, "vertex", 1, {DERIV})
    assert not r.ok and r.info_log == "ERROR: 0:3: '#error' : one\n"
    assert not compile_shader(src, "vertex", 2).ok      # WebGL 2 always allows it


def test_derivatives_in_100_need_the_directive():
    r = compile_shader(BODY, "fragment", 1, {DERIV})
    assert (r.ok, r.info_log) == (False, "ERROR: 0:2: 'dFdx' : undeclared identifier\n")
    assert not compile_shader(BODY, "fragment", 2).ok
    # no derivatives in the vertex language, extension or not
    vs = f"#extension {DERIV} : enable\nvoid main() {{ gl_Position = vec4(dFdx(1.0)); }}\n"
    r = compile_shader(vs, "vertex", 1, {DERIV})
    assert (r.ok, r.info_log) == (False, "ERROR: 0:2: 'dFdx' : undeclared identifier\n")


def test_late_extension_directive_warns_in_webgl1_only():
    src = f"precision mediump float;\n#extension {DERIV} : enable\n" \
          "void main() { gl_FragColor = vec4(fwidth(1.0)); }\n"
    r = compile_shader(src, "fragment", 1, {DERIV})
    assert (r.ok, r.info_log) == (True, "WARNING: 0:2: 'extension' : extension directive "
                                  "should occur before any non-preprocessor tokens\n")
    r = compile_shader(src, "fragment", 2)
    assert (r.ok, r.info_log) == (False, "ERROR: 0:2: 'extension' : extension directive "
                                  "must occur before any non-preprocessor tokens in ESSL\n")


def test_webgl2_allows_the_extension_in_100_shaders():
    r = fs(f"{DERIV} : require", version=2)
    assert (r.ok, r.info_log) == (True, "")


FS300 = ("#version 300 es\n#extension {} : {}\nprecision mediump float;\nout vec4 c;\n"
         "void main() {{ c = vec4(dFdx(gl_FragCoord.x)); }}\n")


# ANGLE's ExtensionBehavior.cpp lists OES_standard_derivatives for ESSL 100 only, so in a
# 300 es shader the directive names no supported extension: require fails, the rest
# warn, and dFdx (core in 3.00) compiles either way, with no "being used" warning.
@pytest.mark.parametrize("behaviour, ok, log", [
    ("require", False, f"ERROR: 0:2: '{DERIV}' : extension is not supported\n"),
    ("enable", True, f"WARNING: 0:2: '{DERIV}' : extension is not supported\n"),
    ("warn", True, f"WARNING: 0:2: '{DERIV}' : extension is not supported\n"),
    ("disable", True, f"WARNING: 0:2: '{DERIV}' : extension is not supported\n"),
])
def test_derivatives_directive_in_300_es_is_not_supported(behaviour, ok, log):
    r = compile_shader(FS300.format(DERIV, behaviour), "fragment", 2)
    assert (r.ok, r.info_log) == (ok, log)


def test_all_disable_in_300_es_is_silent():
    r = compile_shader(FS300.format("all", "disable"), "fragment", 2)
    assert (r.ok, r.info_log) == (True, "")


def test_cache_distinguishes_extension_sets():
    src = f"#extension {DERIV} : require\n" + BODY
    without, with_ = compile_shader(src, "fragment", 1), compile_shader(src, "fragment", 1,
                                                                        {DERIV})
    assert not without.ok and with_.ok
    assert compile_shader(src, "fragment", 1, frozenset([DERIV])) is with_
    assert compile_shader(src, "fragment", 1, frozenset()) is without


# ------------------------------------------------- derivatives in a WebGL 1 context --

FS1_DERIV = (f"#extension {DERIV} : enable\nprecision highp float;\n"
             "void main() { gl_FragColor = vec4(dFdx(gl_FragCoord.x) * 0.2, "
             "dFdy(gl_FragCoord.y * 3.0) * 0.2, fwidth(gl_FragCoord.x) * 0.4, 1.0); }\n")


def test_webgl1_derivatives_need_get_extension():
    gl = context(4, 4, kind="webgl")
    before = _shader(gl, gl.FRAGMENT_SHADER, FS1_DERIV)
    assert not gl.getShaderParameter(before, gl.COMPILE_STATUS)
    assert gl.getShaderInfoLog(before) == (
        f"WARNING: 0:1: '{DERIV}' : extension is not supported\n"
        "ERROR: 0:3: 'dFdx' : undeclared identifier\n"
        "ERROR: 0:3: 'dFdy' : undeclared identifier\n"
        "ERROR: 0:3: 'fwidth' : undeclared identifier\n")
    gl.getExtension("OES_standard_derivatives")
    _program(gl, VS1, FS1_DERIV)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    # dFdx(x) = 1, dFdy(3y) = 3, fwidth(x) = 1: 0.2, 0.6, 0.4 of 255
    assert (pixels(gl) == [51, 153, 102, 255]).all()
    # the shader compiled before the extension was enabled stays failed
    assert not gl.getShaderParameter(before, gl.COMPILE_STATUS)


def test_webgl2_context_runs_100_derivatives_without_get_extension():
    gl = pygl.Canvas(4, 4).getContext("webgl2", antialias=False)
    _program(gl, VS1, FS1_DERIV)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == GL.NO_ERROR
    assert (pixels(gl) == [51, 153, 102, 255]).all()


# ------------------------------------------------- info logs in ANGLE's form --

def test_info_log_forms():
    from pygl.glsl.diagnostics import Diagnostics
    d = Diagnostics()
    d.error(0, "x", "no line")                 # ANGLE's TInfoSinkBase::location
    d.global_error("Missing main()")
    d.warning(3, "y", "at a line", file=2)
    assert d.log() == ("ERROR: 0:? : 'x' : no line\nWARNING: 2:3: 'y' : at a line\n"
                       "ERROR: Missing main()\n")
    assert compile_shader("#pragma foo\nvoid f() {}\n", "vertex").info_log == \
        "WARNING: 0:1: 'foo' : unrecognized pragma\nERROR: Missing main()\n"
    fs = ("precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(1.0);\n"
          "  gl_FragData[0] = vec4(0.0);\n  gl_FragColor = vec4(0.5);\n}\n")
    assert compile_shader(fs, "fragment").info_log == (
        "ERROR: 0:4: 'gl_FragData' : cannot use both gl_FragData and gl_FragColor\n"
        "ERROR: 0:5: 'gl_FragColor' : cannot use both gl_FragData and gl_FragColor\n")
