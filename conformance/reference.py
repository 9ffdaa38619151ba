"""The reference side: the WebGL 2 API implemented over the system's real OpenGL.

A case is written once, in WebGL calls, and runs unchanged on pygl and on this adapter.
The adapter does what a browser does on top of desktop GL (Chromium's ANGLE GL backend
is the model), and nothing more: WebGL-level validation the driver does not do (e.g.
out-of-range draws) is pygl's business; invalid calls are forwarded to GL and GL's error
comes back through getError.

Decisions, each verified on Mesa 22.3 llvmpipe (GL 4.5 core) when this was written:

* The GL context is moderngl's standalone EGL context (`backend='egl'`, desktop core
  profile), created once per process; GL entry points are fetched with
  eglGetProcAddress and called through cffi in ABI mode.  Every WebGL context made
  here is a fresh state vector on that one GL context: creating it deletes the previous
  WebGL context's objects and resets every piece of ES 3.0 state to its initial value
  (ES 3.0 table 6.x), so cases cannot leak state into each other.
* GLSL ES runs on the desktop context, not in an ES context: Mesa's desktop profiles
  accept `#version 100` (ARB_ES2_compatibility) and `#version 300 es`
  (ARB_ES3_compatibility) and compile them with the very same ES front end (ES
  precision, ES built-ins, ES rules) as a GLES context would.  A shader without a
  `#version` line is GLSL ES 1.00 in WebGL, so `#version 100` is prepended (desktop GL
  would read it as GLSL 1.10).  This keeps moderngl's context and its `device_index`
  device selection (--driver) instead of a second, hand-made EGL context.
* Desktop state a browser sets to get ES 3.0 behaviour, always on here:
  PRIMITIVE_RESTART_FIXED_INDEX (ES 3.0 2.9.1: restart at the all-ones index),
  FRAMEBUFFER_SRGB (ES 3.0 4.1.8: writes to an sRGB attachment are always encoded,
  blending in linear space; the drawing buffer is RGBA8, which it leaves alone),
  PROGRAM_POINT_SIZE (ES takes the point size from gl_PointSize),
  TEXTURE_CUBE_MAP_SEAMLESS (ES 3.0 3.8.9: cube maps are always seamless), and a
  default vertex array object standing in for WebGL's `null` VAO (a core profile has
  no VAO 0).  GENERATE_MIPMAP_HINT, which core profiles dropped, is kept by the adapter.
* The default framebuffer is an offscreen framebuffer object allocated from the
  context attributes (WebGL 1.0 section 2.2): RGBA8 color (RGB8 with alpha:false, so
  alpha reads back as 1), DEPTH24_STENCIL8 / DEPTH_COMPONENT24 / STENCIL_INDEX8 only
  as asked, 4-sample renderbuffers when antialias is true (the WebGL default),
  resolved into a single-sample framebuffer by a blit (scissor and rasterizer discard
  suspended) before readPixels or to_numpy reads it.  It starts cleared to
  (0,0,0,0), depth 1, stencil 0.  `bindFramebuffer(t, None)` binds it.
* Texture uploads do what the browser does before GL sees the data (see
  reference_textures.py): srcOffset; UNPACK_FLIP_Y_WEBGL and
  UNPACK_PREMULTIPLY_ALPHA_WEBGL (WebGL 1.0 section 5.14.8) applied by the adapter to
  2D ArrayBufferView uploads (it unpacks the rows under the unpack parameters and hands
  GL tight rows; on 3D or PIXEL_UNPACK_BUFFER uploads they are INVALID_OPERATION,
  WebGL 2.0 section 5.35); image sources (PIL images, H x W x C arrays) converted to
  the upload's format and type; LUMINANCE / ALPHA / LUMINANCE_ALPHA, which a core
  profile lacks, stored as R8 / RG8 (R16F.. for float types) with a texture swizzle,
  as ANGLE does.  copyTex* from the default framebuffer read its resolved color.
  OES_texture_float_linear is exposed: a core profile filters float textures.
* Framebuffers, renderbuffers, blits and readPixels go through the WebGL validation
  a browser adds on top of GL (reference_framebuffers.py says what and why: ES 3.0's
  renderable formats and read pairs, WebGL's same-size and depth-equals-stencil
  rules, INVALID_FRAMEBUFFER_OPERATION on what it finds incomplete).
  EXT_color_buffer_float (and EXT_float_blend) are exposed: a core profile renders and
  blends into float formats; the float formats become renderable once
  getExtension("EXT_color_buffer_float") was called, as in a browser.

`python -m conformance --driver N` (or PYGL_CONFORMANCE_EGL_DEVICE=N) picks EGL device
N, e.g. a vendor's GPU; `--libegl PATH` (PYGL_CONFORMANCE_LIBEGL) picks the EGL
library.

The adapter's parts: reference_gl.py (the GL session, entry points through cffi),
reference_objects.py (the WebGL object wrappers and their create/delete/bind calls),
reference_pixels.py and reference_textures.py (pixel conversions; pixel store,
readPixels, texture uploads and copies), reference_programs.py (shaders, programs,
uniforms), reference_state.py (getParameter), reference_framebuffers.py (framebuffer
validation); this module holds the canvas, the drawing buffer and the context that
combines them.
"""
from __future__ import annotations

import numpy as np

from . import gles3
from .reference_framebuffers import FramebufferMixin
from .reference_gl import (ReferenceUnavailable, _buf, _ffi, _GLFunctions, _ptr,
                           _Retired, _view, session)
from .reference_objects import ObjectsMixin
from .reference_programs import ProgramMixin
from .reference_state import StateQueryMixin
from .reference_textures import TextureMixin

__all__ = ["Canvas", "ReferenceUnavailable", "session"]

E = gles3.ENUMS
# desktop-only switches the adapter turns on (they are not WebGL enums)
_DESKTOP = {"PROGRAM_POINT_SIZE": 0x8642, "TEXTURE_CUBE_MAP_SEAMLESS": 0x884F,
            "MULTISAMPLE": 0x809D, "FRAMEBUFFER_SRGB": 0x8DB9}


# WebGL calls whose arguments are all numbers: forwarded to the GL function of the same
# name unchanged (WebGL 2.0 IDL names; ES spells two of them with an f suffix).
_SCALAR_CALLS = {
    "activeTexture", "blendColor", "blendEquation", "blendEquationSeparate", "blendFunc",
    "blendFuncSeparate", "clearColor", "clearStencil", "colorMask", "cullFace",
    "depthFunc", "depthMask", "disable", "enable", "disableVertexAttribArray",
    "enableVertexAttribArray", "finish", "flush",
    "frontFace", "generateMipmap", "isEnabled", "lineWidth", "polygonOffset",
    "sampleCoverage", "scissor", "stencilFunc", "stencilFuncSeparate", "stencilMask",
    "stencilMaskSeparate", "stencilOp", "stencilOpSeparate", "texParameteri",
    "texParameterf", "vertexAttrib1f", "vertexAttrib2f", "vertexAttrib3f",
    "vertexAttrib4f", "vertexAttribI4i", "vertexAttribI4ui", "vertexAttribDivisor",
    "viewport", "copyBufferSubData", "texStorage2D", "texStorage3D", "clearDepth",
    "depthRange", "getError",
}
_RENAMED = {"clearDepth": "glClearDepthf", "depthRange": "glDepthRangef"}

_CAPS_OFF = ["BLEND", "CULL_FACE", "DEPTH_TEST", "POLYGON_OFFSET_FILL",
             "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_COVERAGE", "SCISSOR_TEST",
             "STENCIL_TEST", "RASTERIZER_DISCARD"]
# desktop switches that give ES 3.0 behaviour (see the module docstring)
_CAPS_ES = ["PRIMITIVE_RESTART_FIXED_INDEX", "PROGRAM_POINT_SIZE",
            "TEXTURE_CUBE_MAP_SEAMLESS", "MULTISAMPLE", "DITHER", "FRAMEBUFFER_SRGB"]
_PIXEL_STORE = ["PACK_ALIGNMENT", "UNPACK_ALIGNMENT", "PACK_ROW_LENGTH",
                "PACK_SKIP_PIXELS", "PACK_SKIP_ROWS", "UNPACK_ROW_LENGTH",
                "UNPACK_IMAGE_HEIGHT", "UNPACK_SKIP_PIXELS", "UNPACK_SKIP_ROWS",
                "UNPACK_SKIP_IMAGES"]

_EXTENSIONS = {name: type(name, (), {})() for name in (
    "OES_texture_float_linear", "EXT_color_buffer_float", "EXT_float_blend")}

_ATTR_DEFAULTS = {
    "alpha": True, "depth": True, "stencil": False, "antialias": True,
    "premultipliedAlpha": True, "preserveDrawingBuffer": False,
    "powerPreference": "default", "failIfMajorPerformanceCaveat": False,
    "desynchronized": False,
}



# ---------------------------------------------------------------------------
# The canvas and its drawing buffer

class Canvas:
    """An offscreen canvas: width/height, getContext(), to_numpy() (H x W x 4 uint8,
    top row first, the drawing buffer's pixels as readPixels would return them)."""

    def __init__(self, width=300, height=150):
        self._width, self._height = int(width), int(height)
        self._context = None

    @property
    def width(self):
        return self._width

    @width.setter
    def width(self, value):
        self._width = int(value)
        if self._context:
            self._context._reallocate()

    @property
    def height(self):
        return self._height

    @height.setter
    def height(self, value):
        self._height = int(value)
        if self._context:
            self._context._reallocate()

    # An offscreen canvas has no CSS layout: its client size is its size (as pygl's).
    clientWidth = width
    clientHeight = height

    def getContext(self, kind="webgl2", **attributes):
        if kind not in ("webgl2", "webgl", "experimental-webgl"):
            return None
        if self._context is None:
            self._context = WebGL2RenderingContext(self, kind, attributes)
        return self._context

    def to_numpy(self):
        if self._context is None:
            return np.zeros((self._height, self._width, 4), np.uint8)
        return self._context._snapshot()


class _DrawingBuffer:
    """The offscreen framebuffer that stands in for WebGL's default framebuffer."""

    def __init__(self, f, attrs, width, height):
        self.f = f
        self.samples = 4 if attrs["antialias"] else 0
        self.color_format = E["RGBA8"] if attrs["alpha"] else E["RGB8"]
        if attrs["depth"] and attrs["stencil"]:
            self.ds = (E["DEPTH24_STENCIL8"], E["DEPTH_STENCIL_ATTACHMENT"])
        elif attrs["depth"]:
            self.ds = (E["DEPTH_COMPONENT24"], E["DEPTH_ATTACHMENT"])
        elif attrs["stencil"]:
            self.ds = (E["STENCIL_INDEX8"], E["STENCIL_ATTACHMENT"])
        else:
            self.ds = None
        self.fbo = self._gen("glGenFramebuffers")
        self.resolve_fbo = self._gen("glGenFramebuffers") if self.samples else self.fbo
        self.rbs = []
        self.allocate(width, height)

    def _gen(self, fn):
        out = _ffi.new("GLuint[1]")
        getattr(self.f, fn)(1, out)
        return out[0]

    def _attach(self, fbo, fmt, attachment, samples, w, h):
        rb = self._gen("glGenRenderbuffers")
        self.rbs.append(rb)
        self.f.glBindRenderbuffer(E["RENDERBUFFER"], rb)
        self.f.glRenderbufferStorageMultisample(E["RENDERBUFFER"], samples, fmt, w, h)
        self.f.glBindFramebuffer(E["FRAMEBUFFER"], fbo)
        self.f.glFramebufferRenderbuffer(E["FRAMEBUFFER"], attachment, E["RENDERBUFFER"], rb)

    def allocate(self, w, h):
        """(Re)allocate at w x h; leaves the FRAMEBUFFER and RENDERBUFFER bindings dirty."""
        self.release_renderbuffers()
        self.width, self.height = max(w, 1), max(h, 1)
        self._attach(self.fbo, self.color_format, E["COLOR_ATTACHMENT0"], self.samples,
                     self.width, self.height)
        if self.ds:
            self._attach(self.fbo, self.ds[0], self.ds[1], self.samples,
                         self.width, self.height)
        if self.samples:
            self._attach(self.resolve_fbo, self.color_format, E["COLOR_ATTACHMENT0"], 0,
                         self.width, self.height)
        self.f.glBindFramebuffer(E["FRAMEBUFFER"], self.fbo)
        status = self.f.glCheckFramebufferStatus(E["FRAMEBUFFER"])
        if status != E["FRAMEBUFFER_COMPLETE"]:
            raise ReferenceUnavailable(f"the drawing buffer is incomplete (0x{status:x})")

    def release_renderbuffers(self):
        if self.rbs:
            arr = _ffi.new("GLuint[]", self.rbs)
            self.f.glDeleteRenderbuffers(len(self.rbs), arr)
            self.rbs = []

    def release(self):
        self.release_renderbuffers()
        names = {self.fbo, self.resolve_fbo}
        self.f.glDeleteFramebuffers(len(names), _ffi.new("GLuint[]", sorted(names)))

    def read_fbo(self):
        """The framebuffer to read from: the resolved color when multisampled."""
        if not self.samples:
            return self.fbo
        f = self.f
        scissor = f.glIsEnabled(E["SCISSOR_TEST"])
        discard = f.glIsEnabled(E["RASTERIZER_DISCARD"])
        f.glDisable(E["SCISSOR_TEST"])
        f.glDisable(E["RASTERIZER_DISCARD"])
        prev_draw = _ffi.new("GLint[1]")
        f.glGetIntegerv(E["DRAW_FRAMEBUFFER_BINDING"], prev_draw)
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], self.fbo)
        f.glBindFramebuffer(E["DRAW_FRAMEBUFFER"], self.resolve_fbo)
        w, h = self.width, self.height
        f.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, E["COLOR_BUFFER_BIT"], E["NEAREST"])
        f.glBindFramebuffer(E["DRAW_FRAMEBUFFER"], prev_draw[0])
        if scissor:
            f.glEnable(E["SCISSOR_TEST"])
        if discard:
            f.glEnable(E["RASTERIZER_DISCARD"])
        return self.resolve_fbo


# ---------------------------------------------------------------------------
# The context

class WebGL2RenderingContext(ObjectsMixin, TextureMixin, ProgramMixin, StateQueryMixin,
                             FramebufferMixin):
    """WebGL 2 (or 1: the same object, the caller keeps to the WebGL 1 subset)."""
    _ffi = _ffi

    def __init__(self, canvas, kind, attributes):
        unknown = set(attributes) - set(_ATTR_DEFAULTS)
        if unknown:
            raise TypeError(f"unknown context attributes: {sorted(unknown)}")
        self._sess = session()
        if self._sess.current is not None:
            self._sess.current._retire()
        self._sess.current = self
        self._f = _GLFunctions(self._sess)
        self.canvas = canvas
        self._kind = kind
        self._attrs = dict(_ATTR_DEFAULTS, **attributes)
        self._objects = {}          # (kind, GL name) -> WebGLObject, for this context only
        self._flip_y = False
        self._premultiply = False
        self._pending_error = 0
        self._colorspace = E["BROWSER_DEFAULT_WEBGL"]
        self._mipmap_hint = E["DONT_CARE"]
        self._drain_errors()
        self._fb = _DrawingBuffer(self._f, self._attrs, canvas.width, canvas.height)
        self._default_vao = self._gen_name("glGenVertexArrays")
        self._reset_state()
        self._f.glClear(E["COLOR_BUFFER_BIT"] | E["DEPTH_BUFFER_BIT"] | E["STENCIL_BUFFER_BIT"])
        self._drain_errors()

    # -- lifetime -----------------------------------------------------------

    def _gen_name(self, fn):
        out = _ffi.new("GLuint[1]")
        getattr(self._f, fn)(1, out)
        return out[0]

    def _drain_errors(self):
        for _ in range(32):
            if self._f.glGetError() == 0:
                break

    def _reset_state(self):
        """Every piece of ES 3.0 state back to its initial value (ES 3.0 tables 6.x)."""
        f = self._f
        for cap in _CAPS_OFF:
            f.glDisable(E[cap])
        for cap in _CAPS_ES:
            f.glEnable(_DESKTOP.get(cap) or E[cap])
        f.glBlendColor(0, 0, 0, 0)
        f.glBlendEquation(E["FUNC_ADD"])
        f.glBlendFunc(E["ONE"], E["ZERO"])
        f.glClearColor(0, 0, 0, 0)
        f.glClearDepthf(1)
        f.glClearStencil(0)
        f.glColorMask(1, 1, 1, 1)
        f.glCullFace(E["BACK"])
        f.glFrontFace(E["CCW"])
        f.glDepthFunc(E["LESS"])
        f.glDepthMask(1)
        f.glDepthRangef(0, 1)
        f.glLineWidth(1)
        f.glPolygonOffset(0, 0)
        f.glSampleCoverage(1, 0)
        for face in (E["FRONT"], E["BACK"]):
            f.glStencilFuncSeparate(face, E["ALWAYS"], 0, 0xFFFFFFFF)
            f.glStencilOpSeparate(face, E["KEEP"], E["KEEP"], E["KEEP"])
            f.glStencilMaskSeparate(face, 0xFFFFFFFF)
        f.glHint(E["FRAGMENT_SHADER_DERIVATIVE_HINT"], E["DONT_CARE"])
        for p in _PIXEL_STORE:
            f.glPixelStorei(E[p], 4 if p.endswith("ALIGNMENT") else 0)
        f.glUseProgram(0)
        n = _ffi.new("GLint[1]")
        f.glGetIntegerv(E["MAX_VERTEX_ATTRIBS"], n)
        f.glBindVertexArray(self._default_vao)
        for i in range(n[0]):
            f.glVertexAttrib4f(i, 0, 0, 0, 1)
        f.glGetIntegerv(E["MAX_COMBINED_TEXTURE_IMAGE_UNITS"], n)
        for unit in range(n[0]):
            f.glBindSampler(unit, 0)
        f.glActiveTexture(E["TEXTURE0"])
        for target in ("ARRAY_BUFFER", "COPY_READ_BUFFER", "COPY_WRITE_BUFFER",
                       "PIXEL_PACK_BUFFER", "PIXEL_UNPACK_BUFFER", "UNIFORM_BUFFER",
                       "TRANSFORM_FEEDBACK_BUFFER"):
            f.glBindBuffer(E[target], 0)
        f.glBindRenderbuffer(E["RENDERBUFFER"], 0)
        f.glBindFramebuffer(E["FRAMEBUFFER"], self._fb.fbo)
        w, h = self.canvas.width, self.canvas.height
        f.glViewport(0, 0, w, h)
        f.glScissor(0, 0, w, h)

    def _retire(self):
        f = self._f
        f.glBindFramebuffer(E["FRAMEBUFFER"], 0)
        f.glBindVertexArray(0)
        f.glUseProgram(0)
        for (kind, name), obj in list(self._objects.items()):
            if not obj._deleted:
                self._delete(kind, obj)
        self._fb.release()
        f.glDeleteVertexArrays(1, _ffi.new("GLuint[1]", [self._default_vao]))
        self._drain_errors()
        self._f = _Retired()

    def _reallocate(self):
        f = self._f
        rb = _ffi.new("GLint[2]")
        f.glGetIntegerv(E["RENDERBUFFER_BINDING"], rb)
        f.glGetIntegerv(E["DRAW_FRAMEBUFFER_BINDING"], rb + 1)
        read = _ffi.new("GLint[1]")
        f.glGetIntegerv(E["READ_FRAMEBUFFER_BINDING"], read)
        self._fb.allocate(self.canvas.width, self.canvas.height)
        # a resized drawing buffer starts cleared (WebGL 1.0 section 2.2)
        self._with_clean_clear_state(lambda: f.glClear(
            E["COLOR_BUFFER_BIT"] | E["DEPTH_BUFFER_BIT"] | E["STENCIL_BUFFER_BIT"]))
        f.glBindRenderbuffer(E["RENDERBUFFER"], rb[0])
        f.glBindFramebuffer(E["DRAW_FRAMEBUFFER"], rb[1])
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read[0])

    def _with_clean_clear_state(self, action):
        """Run action with clear values, masks and scissor at their defaults."""
        f = self._f
        saved_c = _ffi.new("GLfloat[4]")
        saved_d = _ffi.new("GLfloat[1]")
        saved_s = _ffi.new("GLint[3]")
        saved_m = _ffi.new("GLboolean[5]")
        f.glGetFloatv(E["COLOR_CLEAR_VALUE"], saved_c)
        f.glGetFloatv(E["DEPTH_CLEAR_VALUE"], saved_d)
        f.glGetIntegerv(E["STENCIL_CLEAR_VALUE"], saved_s)
        f.glGetIntegerv(E["STENCIL_WRITEMASK"], saved_s + 1)
        f.glGetIntegerv(E["STENCIL_BACK_WRITEMASK"], saved_s + 2)
        f.glGetBooleanv(E["COLOR_WRITEMASK"], saved_m)
        f.glGetBooleanv(E["DEPTH_WRITEMASK"], saved_m + 4)
        scissor = f.glIsEnabled(E["SCISSOR_TEST"])
        f.glDisable(E["SCISSOR_TEST"])
        f.glClearColor(0, 0, 0, 0)
        f.glClearDepthf(1)
        f.glClearStencil(0)
        f.glStencilMask(0xFFFFFFFF)
        f.glColorMask(1, 1, 1, 1)
        f.glDepthMask(1)
        action()
        f.glClearColor(*saved_c)
        f.glClearDepthf(saved_d[0])
        f.glClearStencil(saved_s[0])
        f.glStencilMaskSeparate(E["FRONT"], saved_s[1] & 0xFFFFFFFF)
        f.glStencilMaskSeparate(E["BACK"], saved_s[2] & 0xFFFFFFFF)
        f.glColorMask(*saved_m[0:4])
        f.glDepthMask(saved_m[4])
        if scissor:
            f.glEnable(E["SCISSOR_TEST"])

    # -- generic forwarding ----------------------------------------------------

    def __getattr__(self, name):
        if name in _SCALAR_CALLS:
            fn = getattr(self._f, _RENAMED.get(name) or "gl" + name[0].upper() + name[1:])
            if name == "isEnabled":
                return lambda cap: bool(fn(cap))
            return fn
        raise AttributeError(f"the reference WebGL context has no {name!r}")

    @property
    def drawingBufferWidth(self):
        return self._fb.width

    @property
    def drawingBufferHeight(self):
        return self._fb.height

    def getContextAttributes(self):
        return dict(self._attrs)

    def isContextLost(self):
        return False

    def getSupportedExtensions(self):
        return list(_EXTENSIONS)

    def getExtension(self, name):
        """Extensions desktop GL provides natively: OES_texture_float_linear (a core
        profile filters float textures), EXT_color_buffer_float and EXT_float_blend
        (it renders and blends into float formats); enabling them makes the float
        formats renderable and 32-bit float blending legal (reference_framebuffers.py)."""
        for ext in _EXTENSIONS:
            if ext.lower() == str(name).lower():
                if ext == "EXT_color_buffer_float":
                    self._color_buffer_float = True
                if ext == "EXT_float_blend":
                    self._float_blend = True
                return _EXTENSIONS[ext]
        return None
    def _default_bound(self, pname):
        cur = _ffi.new("GLint[1]")
        self._f.glGetIntegerv(E[pname], cur)
        return cur[0] == self._fb.fbo

    # -- buffers ---------------------------------------------------------------

    def bufferData(self, target, data, usage, srcOffset=0, length=0):
        if isinstance(data, (int, np.integer)):
            self._f.glBufferData(target, int(data), _ffi.NULL, usage)
            return
        arr = _view(data, srcOffset, length)
        self._f.glBufferData(target, arr.nbytes, _ptr(arr), usage)

    def bufferSubData(self, target, dstByteOffset, data, srcOffset=0, length=0):
        arr = _view(data, srcOffset, length)
        self._f.glBufferSubData(target, dstByteOffset, arr.nbytes, _ptr(arr))

    def getBufferSubData(self, target, srcByteOffset, dstBuffer, dstOffset=0, length=0):
        dst = dstBuffer.reshape(-1)
        n = length or dst.size - dstOffset
        tmp = np.empty(n, dst.dtype)
        self._f.glGetBufferSubData(target, srcByteOffset, tmp.nbytes, _ptr(tmp))
        dst[dstOffset:dstOffset + n] = tmp

    def getBufferParameter(self, target, pname):
        out = _ffi.new("GLint[1]")
        self._f.glGetBufferParameteriv(target, pname, out)
        return out[0]

    # -- vertex attributes and draws -------------------------------------------

    def vertexAttribPointer(self, index, size, type, normalized, stride, offset):
        self._f.glVertexAttribPointer(index, size, type, bool(normalized), stride,
                                      _ffi.cast("void *", offset))

    def vertexAttribIPointer(self, index, size, type, stride, offset):
        self._f.glVertexAttribIPointer(index, size, type, stride, _ffi.cast("void *", offset))

    def _attrib_v(self, fn, n, dtype, index, values):
        arr = np.ascontiguousarray(np.asarray(values, dtype).reshape(-1)[:n])
        if arr.size < n:
            raise TypeError(f"{fn} needs {n} values")
        getattr(self._f, fn)(index, _buf(arr))

    def vertexAttrib1fv(self, i, v): self._attrib_v("glVertexAttrib1fv", 1, "f4", i, v)
    def vertexAttrib2fv(self, i, v): self._attrib_v("glVertexAttrib2fv", 2, "f4", i, v)
    def vertexAttrib3fv(self, i, v): self._attrib_v("glVertexAttrib3fv", 3, "f4", i, v)
    def vertexAttrib4fv(self, i, v): self._attrib_v("glVertexAttrib4fv", 4, "f4", i, v)
    def vertexAttribI4iv(self, i, v): self._attrib_v("glVertexAttribI4iv", 4, "i4", i, v)
    def vertexAttribI4uiv(self, i, v): self._attrib_v("glVertexAttribI4uiv", 4, "u4", i, v)

    def getVertexAttrib(self, index, pname):
        f = self._f
        if pname == E["CURRENT_VERTEX_ATTRIB"]:
            out = np.zeros(4, np.float32)
            f.glGetVertexAttribfv(index, pname, _buf(out))
            return out
        out = _ffi.new("GLint[1]")
        f.glGetVertexAttribiv(index, pname, out)
        if pname == E["VERTEX_ATTRIB_ARRAY_BUFFER_BINDING"]:
            return self._objects.get(("buffer", out[0]))
        if pname in (E["VERTEX_ATTRIB_ARRAY_ENABLED"], E["VERTEX_ATTRIB_ARRAY_NORMALIZED"],
                     E["VERTEX_ATTRIB_ARRAY_INTEGER"]):
            return bool(out[0])
        return out[0]

    def getVertexAttribOffset(self, index, pname):
        out = _ffi.new("void *[1]")
        self._f.glGetVertexAttribPointerv(index, pname, out)
        return int(_ffi.cast("intptr_t", out[0]))

    # draws and clears on a framebuffer WebGL finds incomplete do nothing
    # (INVALID_FRAMEBUFFER_OPERATION), nor draws that form a feedback loop or write an
    # output of another type than its draw buffer's (INVALID_OPERATION):
    # reference_framebuffers.py

    def _drawable(self):
        return self._complete(E["DRAW_FRAMEBUFFER"])

    def _can_draw(self):
        return self._drawable() and not self._feedback_loop() and \
            self._outputs_match()

    def drawArrays(self, mode, first, count):
        if self._can_draw():
            self._f.glDrawArrays(mode, first, count)

    def drawArraysInstanced(self, mode, first, count, instances):
        if self._can_draw():
            self._f.glDrawArraysInstanced(mode, first, count, instances)

    def drawElements(self, mode, count, type, offset):
        if self._can_draw():
            self._f.glDrawElements(mode, count, type, _ffi.cast("void *", offset))

    def drawElementsInstanced(self, mode, count, type, offset, instances):
        if self._can_draw():
            self._f.glDrawElementsInstanced(mode, count, type,
                                            _ffi.cast("void *", offset), instances)

    def drawRangeElements(self, mode, start, end, count, type, offset):
        if self._can_draw():
            self._f.glDrawRangeElements(mode, start, end, count, type,
                                        _ffi.cast("void *", offset))

    def clear(self, mask):
        if self._drawable() and self._clear_allowed(mask):
            self._f.glClear(mask)

    def clearBufferfv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("glClearBufferfv", "f4", buffer, drawbuffer, values, srcOffset)

    def clearBufferiv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("glClearBufferiv", "i4", buffer, drawbuffer, values, srcOffset)

    def clearBufferuiv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("glClearBufferuiv", "u4", buffer, drawbuffer, values, srcOffset)

    def clearBufferfi(self, buffer, drawbuffer, depth, stencil):
        if self._drawable():
            self._f.glClearBufferfi(buffer, drawbuffer, depth, stencil)

    def _clear_buffer(self, fn, dtype, buffer, drawbuffer, values, offset):
        arr = np.ascontiguousarray(np.asarray(values, dtype).reshape(-1)[offset:])
        if self._drawable() and self._clear_buffer_allowed(buffer, drawbuffer, dtype):
            getattr(self._f, fn)(buffer, drawbuffer, _buf(arr))

    def hint(self, target, mode):
        """GENERATE_MIPMAP_HINT is ES/WebGL state a core profile dropped: kept here.
        A bad mode still gets GL's INVALID_ENUM (forwarded with a hint GL has)."""
        if target != E["GENERATE_MIPMAP_HINT"]:
            self._f.glHint(target, mode)
        elif mode in (E["FASTEST"], E["NICEST"], E["DONT_CARE"]):
            self._mipmap_hint = mode
        else:
            self._f.glHint(E["FRAGMENT_SHADER_DERIVATIVE_HINT"], mode)
    def _webgl_error(self, err):
        """An error WebGL generates before GL is called (getError returns it first)."""
        if not self._pending_error:
            self._pending_error = err
        return None

    def getError(self):
        err, self._pending_error = self._pending_error, 0
        return err or self._f.glGetError()


for _name, _value in E.items():
    setattr(WebGL2RenderingContext, _name, _value)
