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
* Texture uploads do what the browser does before GL sees the data (see the textures
  section of the context): srcOffset; UNPACK_FLIP_Y_WEBGL and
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
"""
from __future__ import annotations

import ctypes.util
import os
import re

import cffi
import numpy as np

from . import gles3
from .reference_framebuffers import FramebufferMixin

__all__ = ["Canvas", "ReferenceUnavailable", "session"]

E = gles3.ENUMS
# desktop-only switches the adapter turns on (they are not WebGL enums)
_DESKTOP = {"PROGRAM_POINT_SIZE": 0x8642, "TEXTURE_CUBE_MAP_SEAMLESS": 0x884F,
            "MULTISAMPLE": 0x809D, "FRAMEBUFFER_SRGB": 0x8DB9}


class ReferenceUnavailable(RuntimeError):
    """No usable GL driver: the reference side is skipped, and says so."""


# ---------------------------------------------------------------------------
# The GL session: one moderngl EGL context, its entry points through cffi

_ffi = cffi.FFI()
_ffi.cdef(gles3.TYPEDEFS)
_ffi.cdef("void *eglGetProcAddress(const char *procname);")
_PROTO = re.compile(r"^(.*?)\s*\b(gl\w+)\((.*)\);$")
# name -> "typedef RET (*PFN_name)(ARGS);", declared to cffi on first use (parsing all
# 245 up front costs a second of start-up)
_PFN_DECLS = {}
for _line in gles3.PROTOTYPES.strip().splitlines():
    _ret, _fname, _args = _PROTO.match(_line).groups()
    _PFN_DECLS[_fname] = f"typedef {_ret} (*PFN_{_fname})({_args});"


class _Session:
    """The process-wide GL context and its function table."""

    def __init__(self, device_index, libegl):
        try:
            import moderngl
        except ImportError as exc:
            raise ReferenceUnavailable(f"moderngl is not installed ({exc})") from exc
        libegl = libegl or ctypes.util.find_library("EGL") or "libEGL.so.1"
        kwargs = {"backend": "egl", "libegl": libegl}
        if device_index is not None:
            kwargs["device_index"] = int(device_index)
        try:
            self.mgl = moderngl.create_standalone_context(**kwargs)
            self._egl = _ffi.dlopen(libegl)
        except Exception as exc:  # any failure means: no driver to compare against
            raise ReferenceUnavailable(
                f"no OpenGL driver: EGL context creation failed ({exc})") from exc
        self.device_index = device_index
        self._fns = {}
        self.current = None  # the live WebGL context on this GL context
        self.renderer = self.mgl.info["GL_RENDERER"]
        self.gl_version = self.mgl.info["GL_VERSION"]
        where = "default EGL display" if device_index is None else f"EGL device {device_index}"
        self.describe = f"{self.renderer} / {self.gl_version} ({where})"

    def fn(self, name):
        f = self._fns.get(name)
        if f is None:
            ptr = self._egl.eglGetProcAddress(name.encode())
            if ptr == _ffi.NULL:
                raise ReferenceUnavailable(f"the GL driver lacks {name}")
            _ffi.cdef(_PFN_DECLS[name])
            f = self._fns[name] = _ffi.cast(f"PFN_{name}", ptr)
        return f


_SESSION = None
_SESSION_ERROR = None


def session(device_index=None, libegl=None):
    """The process-wide reference GL session (created on first use)."""
    global _SESSION, _SESSION_ERROR
    if _SESSION is None and _SESSION_ERROR is None:
        if device_index is None:
            device_index = os.environ.get("PYGL_CONFORMANCE_EGL_DEVICE") or None
        libegl = libegl or os.environ.get("PYGL_CONFORMANCE_LIBEGL") or None
        try:
            _SESSION = _Session(device_index, libegl)
        except ReferenceUnavailable as exc:
            _SESSION_ERROR = exc
    if _SESSION is None:
        raise _SESSION_ERROR
    return _SESSION


class _GLFunctions:
    """`gl.glFoo(...)`: the raw entry point; retired contexts refuse every call."""

    def __init__(self, sess):
        self._sess = sess

    def __getattr__(self, name):
        f = self._sess.fn(name)
        setattr(self, name, f)
        return f


class _Retired:
    def __getattr__(self, name):
        raise RuntimeError("this reference WebGL context was retired: a newer context "
                           "took over the process's one GL context")


# ---------------------------------------------------------------------------
# WebGL objects

class WebGLObject:
    __slots__ = ("_name", "_deleted")

    def __init__(self, name):
        self._name = name
        self._deleted = False

    def __repr__(self):
        return f"<{type(self).__name__} {self._name}>"


class WebGLBuffer(WebGLObject): pass
class WebGLFramebuffer(WebGLObject): pass
class WebGLRenderbuffer(WebGLObject): pass
class WebGLTexture(WebGLObject): pass
class WebGLVertexArrayObject(WebGLObject): pass
class WebGLQuery(WebGLObject): pass
class WebGLSampler(WebGLObject): pass
class WebGLTransformFeedback(WebGLObject): pass


class WebGLShader(WebGLObject):
    __slots__ = ("source",)


class WebGLProgram(WebGLObject):
    __slots__ = ("uniform_types", "output_kinds")


class WebGLUniformLocation:
    __slots__ = ("program", "location")

    def __init__(self, program, location):
        self.program, self.location = program, location


class WebGLActiveInfo:
    __slots__ = ("name", "size", "type")

    def __init__(self, name, size, type):
        self.name, self.size, self.type = name, size, type

    def __repr__(self):
        return f"WebGLActiveInfo(name={self.name!r}, size={self.size}, type=0x{self.type:04x})"


class WebGLShaderPrecisionFormat:
    __slots__ = ("rangeMin", "rangeMax", "precision")

    def __init__(self, lo, hi, precision):
        self.rangeMin, self.rangeMax, self.precision = lo, hi, precision


# kind -> (class, glGen*, glDelete*)
_GEN = {
    "buffer": (WebGLBuffer, "glGenBuffers", "glDeleteBuffers"),
    "framebuffer": (WebGLFramebuffer, "glGenFramebuffers", "glDeleteFramebuffers"),
    "renderbuffer": (WebGLRenderbuffer, "glGenRenderbuffers", "glDeleteRenderbuffers"),
    "texture": (WebGLTexture, "glGenTextures", "glDeleteTextures"),
    "vertexarray": (WebGLVertexArrayObject, "glGenVertexArrays", "glDeleteVertexArrays"),
    "query": (WebGLQuery, "glGenQueries", "glDeleteQueries"),
    "sampler": (WebGLSampler, "glGenSamplers", "glDeleteSamplers"),
    "transformfeedback": (WebGLTransformFeedback, "glGenTransformFeedbacks",
                          "glDeleteTransformFeedbacks"),
}

# getParameter: pname -> (kind of object the binding names)
_BINDING_PNAMES = {
    "ARRAY_BUFFER_BINDING": "buffer", "ELEMENT_ARRAY_BUFFER_BINDING": "buffer",
    "COPY_READ_BUFFER_BINDING": "buffer", "COPY_WRITE_BUFFER_BINDING": "buffer",
    "PIXEL_PACK_BUFFER_BINDING": "buffer", "PIXEL_UNPACK_BUFFER_BINDING": "buffer",
    "UNIFORM_BUFFER_BINDING": "buffer", "TRANSFORM_FEEDBACK_BUFFER_BINDING": "buffer",
    "CURRENT_PROGRAM": "program", "DRAW_FRAMEBUFFER_BINDING": "framebuffer",
    "READ_FRAMEBUFFER_BINDING": "framebuffer", "RENDERBUFFER_BINDING": "renderbuffer",
    "TEXTURE_BINDING_2D": "texture", "TEXTURE_BINDING_CUBE_MAP": "texture",
    "TEXTURE_BINDING_3D": "texture", "TEXTURE_BINDING_2D_ARRAY": "texture",
    "VERTEX_ARRAY_BINDING": "vertexarray", "SAMPLER_BINDING": "sampler",
    "TRANSFORM_FEEDBACK_BINDING": "transformfeedback",
}
_BOOL_PNAMES = {
    "BLEND", "CULL_FACE", "DEPTH_TEST", "DITHER", "POLYGON_OFFSET_FILL",
    "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_COVERAGE", "SCISSOR_TEST", "STENCIL_TEST",
    "RASTERIZER_DISCARD", "DEPTH_WRITEMASK", "SAMPLE_COVERAGE_INVERT",
    "TRANSFORM_FEEDBACK_ACTIVE", "TRANSFORM_FEEDBACK_PAUSED",
}
_FLOAT_PNAMES = {
    "DEPTH_CLEAR_VALUE": 1, "LINE_WIDTH": 1, "POLYGON_OFFSET_FACTOR": 1,
    "POLYGON_OFFSET_UNITS": 1, "SAMPLE_COVERAGE_VALUE": 1, "MAX_TEXTURE_LOD_BIAS": 1,
    "ALIASED_LINE_WIDTH_RANGE": 2, "ALIASED_POINT_SIZE_RANGE": 2, "DEPTH_RANGE": 2,
    "BLEND_COLOR": 4, "COLOR_CLEAR_VALUE": 4,
}
_INT_ARRAY_PNAMES = {"SCISSOR_BOX": 4, "VIEWPORT": 4, "MAX_VIEWPORT_DIMS": 2}
# GLuint state: read as int64, GetIntegerv would clamp 0xFFFFFFFF to INT_MAX
_UNSIGNED_PNAMES = {"STENCIL_WRITEMASK", "STENCIL_BACK_WRITEMASK", "STENCIL_VALUE_MASK",
                    "STENCIL_BACK_VALUE_MASK"}
_INT64_PNAMES = {"MAX_ELEMENT_INDEX", "MAX_SERVER_WAIT_TIMEOUT",
                 "MAX_UNIFORM_BLOCK_SIZE", "MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS",
                 "MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS"}

# uniform type -> (numpy dtype read back, component count); bools read as int
_UNIFORM_TYPES = {}
for _t, _dt, _n in [
        ("FLOAT", "f4", 1), ("FLOAT_VEC2", "f4", 2), ("FLOAT_VEC3", "f4", 3),
        ("FLOAT_VEC4", "f4", 4), ("INT", "i4", 1), ("INT_VEC2", "i4", 2),
        ("INT_VEC3", "i4", 3), ("INT_VEC4", "i4", 4), ("UNSIGNED_INT", "u4", 1),
        ("UNSIGNED_INT_VEC2", "u4", 2), ("UNSIGNED_INT_VEC3", "u4", 3),
        ("UNSIGNED_INT_VEC4", "u4", 4), ("BOOL", "?", 1), ("BOOL_VEC2", "?", 2),
        ("BOOL_VEC3", "?", 3), ("BOOL_VEC4", "?", 4), ("FLOAT_MAT2", "f4", 4),
        ("FLOAT_MAT3", "f4", 9), ("FLOAT_MAT4", "f4", 16), ("FLOAT_MAT2x3", "f4", 6),
        ("FLOAT_MAT2x4", "f4", 8), ("FLOAT_MAT3x2", "f4", 6), ("FLOAT_MAT3x4", "f4", 12),
        ("FLOAT_MAT4x2", "f4", 8), ("FLOAT_MAT4x3", "f4", 12)]:
    _UNIFORM_TYPES[E[_t]] = (_dt, _n)
for _t in ["SAMPLER_2D", "SAMPLER_3D", "SAMPLER_CUBE", "SAMPLER_2D_SHADOW",
           "SAMPLER_2D_ARRAY", "SAMPLER_2D_ARRAY_SHADOW", "SAMPLER_CUBE_SHADOW",
           "INT_SAMPLER_2D", "INT_SAMPLER_3D", "INT_SAMPLER_CUBE", "INT_SAMPLER_2D_ARRAY",
           "UNSIGNED_INT_SAMPLER_2D", "UNSIGNED_INT_SAMPLER_3D",
           "UNSIGNED_INT_SAMPLER_CUBE", "UNSIGNED_INT_SAMPLER_2D_ARRAY"]:
    _UNIFORM_TYPES[E[_t]] = ("i4", 1)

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

_VERSION_RE = re.compile(r"\A(?:\s|//[^\n]*\n|/\*.*?\*/)*#\s*version\b", re.S)

_ATTR_DEFAULTS = {
    "alpha": True, "depth": True, "stencil": False, "antialias": True,
    "premultipliedAlpha": True, "preserveDrawingBuffer": False,
    "powerPreference": "default", "failIfMajorPerformanceCaveat": False,
    "desynchronized": False,
}


def _es_source(src):
    """WebGL's GLSL ES source as desktop Mesa must see it: a missing #version is 1.00.
    The "#line 1" after the added line gives the source its own line numbers back
    (__LINE__, info logs; Mesa numbers the line after "#line N" as N)."""
    return src if _VERSION_RE.match(src) else "#version 100\n#line 1\n" + src


def _as_array(data):
    """Any ArrayBufferView / BufferSource as a flat contiguous numpy array."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1)
    try:
        return np.frombuffer(memoryview(data), dtype=np.uint8)
    except TypeError:
        raise TypeError(f"expected an ArrayBufferView, got {type(data).__name__}") from None


def _view(data, offset, length):
    arr = _as_array(data)
    end = offset + length if length else arr.size
    return arr[offset:end]


_CTYPES = {"f4": "GLfloat[]", "i4": "GLint[]", "u4": "GLuint[]"}


def _buf(arr):
    """A typed C pointer into a numpy array (cffi checks pointer types)."""
    return _ffi.from_buffer(_CTYPES.get(arr.dtype.str[1:], "char[]"), arr)


def _ptr(arr):
    return _buf(arr) if arr.size else _ffi.NULL


# -- texture uploads: what a browser converts before GL sees the data --------------

_COMPONENTS = {"RED": 1, "RG": 2, "RGB": 3, "RGBA": 4, "LUMINANCE": 1, "ALPHA": 1,
               "LUMINANCE_ALPHA": 2, "RED_INTEGER": 1, "RG_INTEGER": 2, "RGB_INTEGER": 3,
               "RGBA_INTEGER": 4, "DEPTH_COMPONENT": 1, "DEPTH_STENCIL": 1}
_COMPONENTS = {E[k]: v for k, v in _COMPONENTS.items()}
_HALF_FLOAT_OES = 0x8D61
_TYPE_BYTES = {"UNSIGNED_BYTE": 1, "BYTE": 1, "UNSIGNED_SHORT": 2, "SHORT": 2,
               "UNSIGNED_INT": 4, "INT": 4, "HALF_FLOAT": 2, "FLOAT": 4}
_TYPE_BYTES = {E[k]: v for k, v in _TYPE_BYTES.items()}
_TYPE_BYTES[_HALF_FLOAT_OES] = 2
_PACKED_BYTES = {"UNSIGNED_SHORT_5_6_5": 2, "UNSIGNED_SHORT_4_4_4_4": 2,
                 "UNSIGNED_SHORT_5_5_5_1": 2, "UNSIGNED_INT_2_10_10_10_REV": 4,
                 "UNSIGNED_INT_10F_11F_11F_REV": 4, "UNSIGNED_INT_5_9_9_9_REV": 4,
                 "UNSIGNED_INT_24_8": 4, "FLOAT_32_UNSIGNED_INT_24_8_REV": 8}
_PACKED_BYTES = {E[k]: v for k, v in _PACKED_BYTES.items()}
# the unsized WebGL 1 luminance formats: (format GL reads, swizzle)
_LUMINANCE_FORMATS = {E["LUMINANCE"]: ("RED", ("RED", "RED", "RED", "ONE")),
                      E["ALPHA"]: ("RED", ("ZERO", "ZERO", "ZERO", "RED")),
                      E["LUMINANCE_ALPHA"]: ("RG", ("RED", "RED", "RED", "GREEN"))}
_IDENTITY = ("RED", "GREEN", "BLUE", "ALPHA")
# the sized format standing in for an unsized luminance format, by upload type
_LUMINANCE_SIZED = {("RED", "b"): "R8", ("RG", "b"): "RG8", ("RED", "h"): "R16F",
                    ("RG", "h"): "RG16F", ("RED", "f"): "R32F", ("RG", "f"): "RG32F"}
_PICK = {"RGBA": [0, 1, 2, 3], "RGB": [0, 1, 2], "RG": [0, 1], "RED": [0],
         "LUMINANCE": [0], "ALPHA": [3], "LUMINANCE_ALPHA": [0, 3],
         "RGBA_INTEGER": [0, 1, 2, 3], "RGB_INTEGER": [0, 1, 2], "RG_INTEGER": [0, 1],
         "RED_INTEGER": [0]}
_PICK = {E[k]: v for k, v in _PICK.items()}
# 16-bit packed types: the bits of each component, first component in the high bits
_PACKED_SHORTS = {E["UNSIGNED_SHORT_5_6_5"]: (5, 6, 5), E["UNSIGNED_SHORT_4_4_4_4"]:
                  (4, 4, 4, 4), E["UNSIGNED_SHORT_5_5_5_1"]: (5, 5, 5, 1)}


def _gl_format(format):
    return E[_LUMINANCE_FORMATS[format][0]] if format in _LUMINANCE_FORMATS else format


def _gl_type(type):
    return E["HALF_FLOAT"] if type == _HALF_FLOAT_OES else type


def _luminance_storage(internalformat, type):
    """(internalformat GL gets, swizzle) of an upload's internalformat."""
    if internalformat not in _LUMINANCE_FORMATS:
        return internalformat, _IDENTITY
    base, swizzle = _LUMINANCE_FORMATS[internalformat]
    kind = {E["FLOAT"]: "f", E["HALF_FLOAT"]: "h", _HALF_FLOAT_OES: "h"}.get(type, "b")
    return E[_LUMINANCE_SIZED[(base, kind)]], swizzle


def _pixel_bytes(format, type):
    """(bytes per pixel, bytes per element) of ES 3.0 3.7.4."""
    if type in _PACKED_BYTES:
        return _PACKED_BYTES[type], _PACKED_BYTES[type]
    return _COMPONENTS[format] * _TYPE_BYTES[type], _TYPE_BYTES[type]


def _premultiply_rows(rows, format, type):
    """PREMULTIPLY_ALPHA_WEBGL on h x bytes rows (formats with alpha; others as they
    are).  8-bit: round(c * a / 255), exactly ((c * a + 127) // 255)."""
    n = {E["RGBA"]: 4, E["LUMINANCE_ALPHA"]: 2}.get(format)
    if n is None:
        return rows
    dtype = {E["UNSIGNED_BYTE"]: np.uint8, E["FLOAT"]: np.float32,
             E["HALF_FLOAT"]: np.float16, _HALF_FLOAT_OES: np.float16}.get(type)
    if dtype is None:
        raise NotImplementedError("the reference premultiplies 8-bit and float data only")
    px = rows.copy().view(dtype).reshape(rows.shape[0], -1, n)
    if dtype == np.uint8:
        a = px[..., -1:].astype(np.uint32)
        px[..., :-1] = (px[..., :-1] * a + 127) // 255
    else:
        px[..., :-1] *= px[..., -1:]
    return px.reshape(rows.shape[0], -1).view(np.uint8)


def _is_image_source(x):
    """A PIL image or an H x W x C array (1-D/2-D arrays are ArrayBufferViews)."""
    if hasattr(x, "getbands") and hasattr(x, "convert"):
        return True
    return isinstance(x, np.ndarray) and x.ndim == 3


def _image_rgba(x):
    """An image source as H x W x 4, top row first: uint8, or float32 for float
    arrays (C = 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA)."""
    if hasattr(x, "getbands") and hasattr(x, "convert"):
        x = np.asarray(x.convert("RGBA"))
    a = np.asarray(x)
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4) or \
            not (a.dtype == np.uint8 or a.dtype.kind == "f"):
        raise TypeError(f"an image source must be H x W x C uint8 or float, got "
                        f"{a.shape} {a.dtype}")
    a = a if a.dtype == np.uint8 else a.astype(np.float32)
    one = 255 if a.dtype == np.uint8 else 1.0
    out = np.full(a.shape[:2] + (4,), one, a.dtype)
    c = a.shape[2]
    out[..., :3] = a[..., :3] if c >= 3 else a[..., :1]
    if c in (2, 4):
        out[..., 3] = a[..., c - 1]
    return out


def _convert_image(imgs, format, type, premultiply):
    """d x h x w x 4 image pixels as tight (format, type) data.  Conversions as
    Chromium and Firefox do them (WebGL leaves them open): 8-bit values to the packed
    16-bit types by truncation (c >> (8 - bits)), float to 8 bits rounded."""
    if premultiply:
        if imgs.dtype == np.uint8:
            a = imgs[..., 3:].astype(np.uint32)
            imgs = np.concatenate([((imgs[..., :3] * a + 127) // 255).astype(np.uint8),
                                   imgs[..., 3:]], axis=-1)
        else:
            imgs = np.concatenate([imgs[..., :3] * imgs[..., 3:], imgs[..., 3:]], axis=-1)
    comp = imgs[..., _PICK[format]]
    as8 = comp if comp.dtype == np.uint8 else \
        np.round(np.clip(comp, 0, 1) * 255).astype(np.uint8)
    if type == E["UNSIGNED_BYTE"]:
        return np.ascontiguousarray(as8).reshape(-1)
    if type in (E["FLOAT"], E["HALF_FLOAT"], _HALF_FLOAT_OES):
        f = comp.astype(np.float32) / 255 if comp.dtype == np.uint8 else comp
        dt = np.float32 if type == E["FLOAT"] else np.float16
        return np.ascontiguousarray(f.astype(dt)).reshape(-1)
    if type in _PACKED_SHORTS:
        out = np.zeros(as8.shape[:-1], np.uint32)
        for i, bits in enumerate(_PACKED_SHORTS[type]):
            out = (out << bits) | (as8[..., i].astype(np.uint32) >> (8 - bits))
        return out.astype(np.uint16).reshape(-1)
    raise NotImplementedError(f"the reference converts no image source to type 0x{type:x}")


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

class WebGL2RenderingContext(FramebufferMixin):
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

    # -- objects ---------------------------------------------------------------

    def _create(self, kind):
        cls, gen, _ = _GEN[kind]
        obj = cls(self._gen_name(gen))
        self._objects[(kind, obj._name)] = obj
        return obj

    def _delete(self, kind, obj):
        if obj is None or obj._deleted:
            return
        obj._deleted = True
        if kind == "shader":
            self._f.glDeleteShader(obj._name)
        elif kind == "program":
            self._f.glDeleteProgram(obj._name)
        else:
            getattr(self._f, _GEN[kind][2])(1, _ffi.new("GLuint[1]", [obj._name]))

    @staticmethod
    def _n(obj):
        return 0 if obj is None else obj._name

    def createBuffer(self): return self._create("buffer")
    def createFramebuffer(self): return self._create("framebuffer")
    def createRenderbuffer(self): return self._create("renderbuffer")
    def createTexture(self): return self._create("texture")
    def createVertexArray(self): return self._create("vertexarray")
    def createQuery(self): return self._create("query")
    def createSampler(self): return self._create("sampler")
    def createTransformFeedback(self): return self._create("transformfeedback")
    def deleteBuffer(self, o): self._delete("buffer", o)
    def deleteTexture(self, o): self._delete("texture", o)
    def deleteRenderbuffer(self, o): self._delete("renderbuffer", o)
    def deleteVertexArray(self, o): self._delete("vertexarray", o)
    def deleteQuery(self, o): self._delete("query", o)
    def deleteSampler(self, o): self._delete("sampler", o)
    def deleteTransformFeedback(self, o): self._delete("transformfeedback", o)
    def deleteShader(self, o): self._delete("shader", o)
    def deleteProgram(self, o): self._delete("program", o)

    def _is(self, fn, obj):
        return obj is not None and not obj._deleted and bool(getattr(self._f, fn)(obj._name))

    def isBuffer(self, o): return self._is("glIsBuffer", o)
    def isFramebuffer(self, o): return self._is("glIsFramebuffer", o)
    def isRenderbuffer(self, o): return self._is("glIsRenderbuffer", o)
    def isTexture(self, o): return self._is("glIsTexture", o)
    def isVertexArray(self, o): return self._is("glIsVertexArray", o)
    def isShader(self, o): return self._is("glIsShader", o)
    def isProgram(self, o): return self._is("glIsProgram", o)
    def isQuery(self, o): return self._is("glIsQuery", o)
    def isSampler(self, o): return self._is("glIsSampler", o)

    def bindBuffer(self, target, buf): self._f.glBindBuffer(target, self._n(buf))
    def bindRenderbuffer(self, target, rb): self._f.glBindRenderbuffer(target, self._n(rb))
    def bindTexture(self, target, tex): self._f.glBindTexture(target, self._n(tex))
    def bindSampler(self, unit, s): self._f.glBindSampler(unit, self._n(s))

    def bindBufferBase(self, target, index, buf):
        self._f.glBindBufferBase(target, index, self._n(buf))

    def bindBufferRange(self, target, index, buf, offset, size):
        self._f.glBindBufferRange(target, index, self._n(buf), offset, size)

    def bindVertexArray(self, vao):
        self._f.glBindVertexArray(self._default_vao if vao is None else vao._name)

    def bindTransformFeedback(self, target, tf):
        self._f.glBindTransformFeedback(target, self._n(tf))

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

    # -- pixels ------------------------------------------------------------------

    def pixelStorei(self, pname, param):
        if pname == E["UNPACK_FLIP_Y_WEBGL"]:
            self._flip_y = bool(param)
        elif pname == E["UNPACK_PREMULTIPLY_ALPHA_WEBGL"]:
            self._premultiply = bool(param)
        elif pname == E["UNPACK_COLORSPACE_CONVERSION_WEBGL"]:
            self._colorspace = param
        else:
            self._f.glPixelStorei(pname, int(param))

    def readPixels(self, x, y, width, height, format, type, pixels, dstOffset=0):
        if not self._complete(E["READ_FRAMEBUFFER"]) or \
                not self._read_allowed(width, height, format, type, pixels, dstOffset):
            return
        read = _ffi.new("GLint[1]")
        self._f.glGetIntegerv(E["READ_FRAMEBUFFER_BINDING"], read)
        if read[0] == self._fb.fbo:
            self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], self._fb.read_fbo())
        if isinstance(pixels, (int, np.integer)):  # WebGL 2: into PIXEL_PACK_BUFFER
            dst = _ffi.cast("void *", int(pixels))
        else:
            arr = pixels.reshape(-1)
            if not arr.flags.c_contiguous or not np.shares_memory(arr, pixels):
                raise TypeError("readPixels needs a contiguous ArrayBufferView")
            dst = _buf(arr[dstOffset:]) if arr.size > dstOffset else _ffi.NULL
        self._f.glReadPixels(x, y, width, height, format, type, dst)
        self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read[0])

    def _snapshot(self):
        """The drawing buffer as H x W x 4 uint8, top row first; GL state untouched."""
        f = self._f
        saved = {}
        pack = ["PACK_ALIGNMENT", "PACK_ROW_LENGTH", "PACK_SKIP_PIXELS", "PACK_SKIP_ROWS",
                "PIXEL_PACK_BUFFER_BINDING", "READ_FRAMEBUFFER_BINDING"]
        for p in pack:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(E[p], out)
            saved[p] = out[0]
        for p in pack[:4]:
            f.glPixelStorei(E[p], 4 if p == "PACK_ALIGNMENT" else 0)
        f.glBindBuffer(E["PIXEL_PACK_BUFFER"], 0)
        read_fbo = self._fb.read_fbo()
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read_fbo)
        rb = _ffi.new("GLint[1]")
        f.glGetIntegerv(E["READ_BUFFER"], rb)
        f.glReadBuffer(E["COLOR_ATTACHMENT0"])
        w, h = self._fb.width, self._fb.height
        img = np.zeros((h, w, 4), np.uint8)
        f.glReadPixels(0, 0, w, h, E["RGBA"], E["UNSIGNED_BYTE"], _buf(img))
        f.glReadBuffer(rb[0])
        for p in pack[:4]:
            f.glPixelStorei(E[p], saved[p])
        f.glBindBuffer(E["PIXEL_PACK_BUFFER"], saved["PIXEL_PACK_BUFFER_BINDING"])
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], saved["READ_FRAMEBUFFER_BINDING"])
        return img[::-1].copy()

    # -- textures ------------------------------------------------------------------
    # What a browser does between the WebGL texture calls and GL (WebGL 1.0 5.14.8,
    # WebGL 2.0 5.35-5.38): the srcOffset of an ArrayBufferView; FLIP_Y and
    # PREMULTIPLY_ALPHA applied by the adapter to 2D uploads (it unpacks the rows under
    # the unpack parameters itself and hands GL tight rows); image sources (PIL images,
    # H x W x C arrays) converted to the upload's format and type; the WebGL 1 unsized
    # LUMINANCE / ALPHA / LUMINANCE_ALPHA formats, which a core profile lacks, stored
    # as R8 / RG8 with a texture swizzle (what ANGLE does); copies from the default
    # framebuffer reading its resolved color.

    def _upload_source(self, dims, rest, n_sized):
        """(width, height, depth, format, type, pixels, srcOffset, image) of the
        arguments after the offsets/internalformat; image: an RGBA array when the
        pixels are an image source (then width/height may come from it)."""
        if len(rest) == 3:      # the 6-argument image-source form (2D only)
            format, type, source = rest
            img = _image_rgba(source)
            return img.shape[1], img.shape[0], 1, format, type, None, 0, (img, True)
        sized, extra = rest[:n_sized], rest[n_sized:]
        pixels = extra[0] if extra else None
        offset = extra[1] if len(extra) > 1 else 0
        w, h = sized[0], sized[1]
        d = sized[2] if dims == 3 else 1
        format, type = sized[-2], sized[-1]
        if _is_image_source(pixels):
            return w, h, d, format, type, None, 0, (_image_rgba(pixels), False)
        return w, h, d, format, type, pixels, offset, None

    def _pixels(self, dims, w, h, d, format, type, pixels, offset, image):
        """(pointer, keep-alive, tight): the data GL reads; tight means the adapter
        already applied the unpack parameters (GL must read tight rows)."""
        if image is not None:
            return self._image_pixels(dims, w, h, d, format, type, *image)
        if pixels is None:
            return _ffi.NULL, None, False
        if isinstance(pixels, (int, np.integer)):      # PIXEL_UNPACK_BUFFER offset
            if self._flip_y or self._premultiply:
                return self._webgl_error(E["INVALID_OPERATION"])
            return _ffi.cast("void *", int(pixels)), None, False
        arr = _as_array(pixels)[offset:]
        if not (self._flip_y or self._premultiply):
            return _ptr(arr), arr, False
        if dims == 3:   # WebGL 2.0 5.35: no flip / premultiply of 3D buffer uploads
            return self._webgl_error(E["INVALID_OPERATION"])
        rows = self._gather_rows(arr.view(np.uint8), w, h, format, type)
        if rows is None:    # shorter than the parameters need: GL's own error
            return _ptr(arr), arr, False
        if self._flip_y:
            rows = rows[::-1]
        if self._premultiply:
            rows = _premultiply_rows(rows, format, type)
        rows = np.ascontiguousarray(rows).reshape(-1)
        return _ptr(rows), rows, True

    def _store(self, name):
        out = _ffi.new("GLint[1]")
        self._f.glGetIntegerv(E[name], out)
        return out[0]

    def _gather_rows(self, data, w, h, format, type):
        """The h x (w * bytes per pixel) rows of data under ES 3.0 3.7.4's unpack
        parameters, or None when data is too short."""
        bpp, elem = _pixel_bytes(format, type)
        align = self._store("UNPACK_ALIGNMENT")
        row_len = self._store("UNPACK_ROW_LENGTH") or w
        stride = row_len * bpp if elem >= align else -(-row_len * bpp // align) * align
        first = self._store("UNPACK_SKIP_ROWS") * stride + \
            self._store("UNPACK_SKIP_PIXELS") * bpp
        if w <= 0 or h <= 0 or first + (h - 1) * stride + w * bpp > data.size:
            return None
        return np.stack([data[first + r * stride:first + r * stride + w * bpp]
                         for r in range(h)])

    def _image_pixels(self, dims, w, h, d, format, type, rgba, whole):
        """An image source as tight (format, type) data: flipped, the sized form's
        sub-rectangle at SKIP_PIXELS/ROWS (3D: d images of IMAGE_HEIGHT rows stacked),
        premultiplied, converted as a browser converts it."""
        if self._flip_y:
            rgba = rgba[::-1]
        if whole:
            imgs = rgba[None]
        else:
            sx, sy = self._store("UNPACK_SKIP_PIXELS"), self._store("UNPACK_SKIP_ROWS")
            img_h = (self._store("UNPACK_IMAGE_HEIGHT") or h) if dims == 3 else h
            y0 = sy + (self._store("UNPACK_SKIP_IMAGES") * img_h if dims == 3 else 0)
            if sx + w > rgba.shape[1] or y0 + (d - 1) * img_h + h > rgba.shape[0]:
                return self._webgl_error(E["INVALID_OPERATION"])
            imgs = np.stack([rgba[y0 + k * img_h:y0 + k * img_h + h, sx:sx + w]
                             for k in range(d)])
        data = _convert_image(imgs, format, type, self._premultiply)
        return _ptr(data), data, True

    def _webgl_error(self, err):
        """An error WebGL generates before GL is called (getError returns it first)."""
        if not self._pending_error:
            self._pending_error = err
        return None

    def getError(self):
        err, self._pending_error = self._pending_error, 0
        return err or self._f.glGetError()

    def _tight_call(self, tight, call):
        """call() with GL reading tight rows when the adapter unpacked the data."""
        if not tight:
            return call()
        names = ["UNPACK_ALIGNMENT", "UNPACK_ROW_LENGTH", "UNPACK_SKIP_PIXELS",
                 "UNPACK_SKIP_ROWS", "UNPACK_IMAGE_HEIGHT", "UNPACK_SKIP_IMAGES"]
        saved = [self._store(n) for n in names]
        for n in names:
            self._f.glPixelStorei(E[n], 1 if n == "UNPACK_ALIGNMENT" else 0)
        call()
        for n, v in zip(names, saved):
            self._f.glPixelStorei(E[n], v)

    def _swizzle(self, target, level, internalformat, type):
        """The internalformat GL gets; a level-0 upload sets the texture's swizzle
        (identity, or the luminance formats' as R8 / RG8)."""
        ifmt, swizzle = _luminance_storage(internalformat, type)
        if level == 0:
            faces = range(E["TEXTURE_CUBE_MAP_POSITIVE_X"], E["TEXTURE_CUBE_MAP_NEGATIVE_Z"] + 1)
            bind = E["TEXTURE_CUBE_MAP"] if target in faces else target
            for pname, value in zip("RGBA", swizzle):
                self._f.glTexParameteri(bind, E["TEXTURE_SWIZZLE_" + pname], E[value])
        return ifmt

    def _tex_image(self, dims, target, level, internalformat, rest):
        n_sized = 5 if dims == 2 else 6
        w, h, d, format, type, pixels, offset, image = self._upload_source(dims, rest,
                                                                           n_sized)
        border = rest[2 if dims == 2 else 3] if len(rest) > 3 else 0
        got = self._pixels(dims, w, h, d, format, type, pixels, offset, image)
        if got is None:
            return
        ptr, keep, tight = got
        ifmt = self._swizzle(target, level, internalformat, type)
        format, type = _gl_format(format), _gl_type(type)
        if dims == 2:
            self._tight_call(tight, lambda: self._f.glTexImage2D(
                target, level, ifmt, w, h, border, format, type, ptr))
        else:
            self._tight_call(tight, lambda: self._f.glTexImage3D(
                target, level, ifmt, w, h, d, border, format, type, ptr))
        del keep

    def _tex_sub_image(self, dims, target, level, offsets, rest):
        n_sized = 4 if dims == 2 else 5
        w, h, d, format, type, pixels, offset, image = self._upload_source(dims, rest,
                                                                           n_sized)
        got = self._pixels(dims, w, h, d, format, type, pixels, offset, image)
        if got is None:
            return
        ptr, keep, tight = got
        format, type = _gl_format(format), _gl_type(type)
        if dims == 2:
            self._tight_call(tight, lambda: self._f.glTexSubImage2D(
                target, level, *offsets, w, h, format, type, ptr))
        else:
            self._tight_call(tight, lambda: self._f.glTexSubImage3D(
                target, level, *offsets, w, h, d, format, type, ptr))
        del keep

    def texImage2D(self, target, level, internalformat, *rest):
        self._tex_image(2, target, level, internalformat, rest)

    def texImage3D(self, target, level, internalformat, *rest):
        self._tex_image(3, target, level, internalformat, rest)

    def texSubImage2D(self, target, level, x, y, *rest):
        self._tex_sub_image(2, target, level, (x, y), rest)

    def texSubImage3D(self, target, level, x, y, z, *rest):
        self._tex_sub_image(3, target, level, (x, y, z), rest)

    def _from_default_read(self, call):
        """call() with the default framebuffer's resolved color as the read source
        (nothing, and INVALID_FRAMEBUFFER_OPERATION, from an incomplete one)."""
        if not self._complete(E["READ_FRAMEBUFFER"]):
            return
        read = self._store("READ_FRAMEBUFFER_BINDING")
        if read == self._fb.fbo:
            self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], self._fb.read_fbo())
        call()
        self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read)

    def copyTexImage2D(self, target, level, internalformat, x, y, width, height, border):
        if internalformat in _LUMINANCE_FORMATS:
            return self._copy_luminance(target, level, internalformat, x, y, width,
                                        height, border)
        ifmt = self._swizzle(target, level, internalformat, E["UNSIGNED_BYTE"])
        self._from_default_read(lambda: self._f.glCopyTexImage2D(
            target, level, ifmt, x, y, width, height, border))

    def _copy_luminance(self, target, level, internalformat, x, y, w, h, border):
        """A copy into LUMINANCE / ALPHA / LUMINANCE_ALPHA takes L from red and A from
        alpha (ES 3.0 table 3.15), which a copy into the R8 / RG8 stand-in cannot do
        (its G would come from green): the pixels are read and uploaded instead."""
        if self._store("READ_FRAMEBUFFER_BINDING") != self._fb.fbo:
            raise NotImplementedError("the reference copies luminance formats from the "
                                      "default framebuffer only")
        fb = self._snapshot()[::-1]     # bottom row first, as GL addresses it
        if x < 0 or y < 0 or x + w > fb.shape[1] or y + h > fb.shape[0]:
            raise NotImplementedError("the reference copies luminance formats from "
                                      "inside the framebuffer only")
        rgba = fb[None, y:y + h, x:x + w]
        data = _convert_image(rgba, internalformat, E["UNSIGNED_BYTE"], False)
        ifmt = self._swizzle(target, level, internalformat, E["UNSIGNED_BYTE"])
        self._tight_call(True, lambda: self._f.glTexImage2D(
            target, level, ifmt, w, h, border, _gl_format(internalformat),
            E["UNSIGNED_BYTE"], _ptr(data)))

    def copyTexSubImage2D(self, target, level, xoffset, yoffset, x, y, width, height):
        self._from_default_read(lambda: self._f.glCopyTexSubImage2D(
            target, level, xoffset, yoffset, x, y, width, height))

    def copyTexSubImage3D(self, target, level, xoffset, yoffset, zoffset, x, y, width,
                          height):
        self._from_default_read(lambda: self._f.glCopyTexSubImage3D(
            target, level, xoffset, yoffset, zoffset, x, y, width, height))

    def samplerParameteri(self, s, pname, param):
        self._f.glSamplerParameteri(s._name, pname, int(param))

    def samplerParameterf(self, s, pname, param):
        self._f.glSamplerParameterf(s._name, pname, float(param))

    def getSamplerParameter(self, s, pname):
        return self._get_tex_param(lambda out: self._f.glGetSamplerParameterfv(
            s._name, pname, out), lambda out: self._f.glGetSamplerParameteriv(
            s._name, pname, out), pname)

    def getTexParameter(self, target, pname):
        return self._get_tex_param(lambda out: self._f.glGetTexParameterfv(
            target, pname, out), lambda out: self._f.glGetTexParameteriv(
            target, pname, out), pname)

    @staticmethod
    def _get_tex_param(getf, geti, pname):
        if pname in (E["TEXTURE_MIN_LOD"], E["TEXTURE_MAX_LOD"]):
            out = _ffi.new("GLfloat[1]")
            getf(out)
            return out[0]
        out = _ffi.new("GLint[1]")
        geti(out)
        return bool(out[0]) if pname == E["TEXTURE_IMMUTABLE_FORMAT"] else out[0]

    # -- shaders and programs ----------------------------------------------------

    def createShader(self, type):
        name = self._f.glCreateShader(type)
        if not name:
            return None
        obj = WebGLShader(name)
        obj.source = ""
        self._objects[("shader", name)] = obj
        return obj

    def createProgram(self):
        obj = WebGLProgram(self._f.glCreateProgram())
        obj.uniform_types = {}
        obj.output_kinds = None
        self._objects[("program", obj._name)] = obj
        return obj

    def shaderSource(self, shader, source):
        shader.source = source
        src = _ffi.new("char[]", _es_source(source).encode())
        self._f.glShaderSource(shader._name, 1, _ffi.new("char *[1]", [src]), _ffi.NULL)

    def getShaderSource(self, shader):
        return shader.source

    def compileShader(self, shader): self._f.glCompileShader(shader._name)
    def attachShader(self, p, s): self._f.glAttachShader(p._name, s._name)
    def detachShader(self, p, s): self._f.glDetachShader(p._name, s._name)
    def validateProgram(self, p): self._f.glValidateProgram(p._name)
    def useProgram(self, p): self._f.glUseProgram(self._n(p))

    def linkProgram(self, program):
        self._f.glLinkProgram(program._name)
        program.uniform_types = {}
        program.output_kinds = None     # read on the first draw (reference_framebuffers)
        count = self.getProgramParameter(program, E["ACTIVE_UNIFORMS"])
        for i in range(count or 0):
            info = self.getActiveUniform(program, i)
            base = info.name[:-3] if info.name.endswith("[0]") else info.name
            for k in range(info.size):
                name = f"{base}[{k}]" if info.size > 1 else base
                loc = self._f.glGetUniformLocation(program._name, name.encode())
                if loc >= 0:
                    program.uniform_types[loc] = info.type

    def _info_log(self, fn_len, fn_log, name):
        n = _ffi.new("GLint[1]")
        fn_len(name, E["INFO_LOG_LENGTH"], n)
        buf = _ffi.new("char[]", max(n[0], 1))
        fn_log(name, len(buf), _ffi.NULL, buf)
        return _ffi.string(buf).decode(errors="replace")

    def getShaderInfoLog(self, s):
        return self._info_log(self._f.glGetShaderiv, self._f.glGetShaderInfoLog, s._name)

    def getProgramInfoLog(self, p):
        return self._info_log(self._f.glGetProgramiv, self._f.glGetProgramInfoLog, p._name)

    def getShaderParameter(self, shader, pname):
        out = _ffi.new("GLint[1]")
        self._f.glGetShaderiv(shader._name, pname, out)
        return out[0] if pname == E["SHADER_TYPE"] else bool(out[0])

    def getProgramParameter(self, program, pname):
        out = _ffi.new("GLint[1]")
        self._f.glGetProgramiv(program._name, pname, out)
        if pname in (E["LINK_STATUS"], E["DELETE_STATUS"], E["VALIDATE_STATUS"]):
            return bool(out[0])
        return out[0]

    def getAttribLocation(self, program, name):
        return self._f.glGetAttribLocation(program._name, name.encode())

    def bindAttribLocation(self, program, index, name):
        self._f.glBindAttribLocation(program._name, index, name.encode())

    def getUniformLocation(self, program, name):
        loc = self._f.glGetUniformLocation(program._name, name.encode())
        return None if loc < 0 else WebGLUniformLocation(program, loc)

    def _active(self, fn, program, index):
        size, type = _ffi.new("GLint[1]"), _ffi.new("GLenum[1]")
        buf = _ffi.new("char[256]")
        fn(program._name, index, 256, _ffi.NULL, size, type, buf)
        if not buf[0]:
            return None
        return WebGLActiveInfo(_ffi.string(buf).decode(), size[0], type[0])

    def getActiveUniform(self, p, i): return self._active(self._f.glGetActiveUniform, p, i)
    def getActiveAttrib(self, p, i): return self._active(self._f.glGetActiveAttrib, p, i)

    # -- uniform blocks and uniform reflection (WebGL 2.0 section 3.7.7) ------------

    def _failed(self):
        """Whether the last GL call failed; its error stays for getError (a failing
        WebGL query returns null)."""
        err = self._f.glGetError()
        if err:
            self._webgl_error(err)
        return bool(err)

    def getIndexedParameter(self, target, index):
        """The buffer object of a *_BINDING, the GLint64 START / SIZE otherwise."""
        if target in (E["UNIFORM_BUFFER_BINDING"], E["TRANSFORM_FEEDBACK_BUFFER_BINDING"]):
            out = _ffi.new("GLint[1]")
            self._f.glGetIntegeri_v(target, index, out)
            return None if self._failed() else self._objects.get(("buffer", out[0]))
        out = _ffi.new("GLint64[1]")
        self._f.glGetInteger64i_v(target, index, out)
        return None if self._failed() else out[0]

    def getFragDataLocation(self, program, name):
        return self._f.glGetFragDataLocation(program._name, name.encode())

    def getUniformIndices(self, program, uniformNames):
        names = [_ffi.new("char[]", n.encode()) for n in uniformNames]
        out = _ffi.new("GLuint[]", max(len(names), 1))
        self._f.glGetUniformIndices(program._name, len(names),
                                    _ffi.new("const GLchar *[]", names), out)
        return [out[i] for i in range(len(names))]

    def getActiveUniforms(self, program, uniformIndices, pname):
        """WebGL returns GLenum / GLint / GLboolean per pname as a sequence."""
        n = len(uniformIndices)
        out = _ffi.new("GLint[]", max(n, 1))
        self._f.glGetActiveUniformsiv(program._name, n,
                                      _ffi.new("GLuint[]", list(uniformIndices) or [0]),
                                      pname, out)
        if self._failed():
            return None
        if pname == E["UNIFORM_IS_ROW_MAJOR"]:
            return [bool(out[i]) for i in range(n)]
        if pname == E["UNIFORM_TYPE"]:
            return [out[i] & 0xFFFFFFFF for i in range(n)]
        return [out[i] for i in range(n)]

    def getUniformBlockIndex(self, program, uniformBlockName):
        return self._f.glGetUniformBlockIndex(program._name, uniformBlockName.encode())

    def getActiveUniformBlockName(self, program, uniformBlockIndex):
        buf = _ffi.new("char[256]")
        self._f.glGetActiveUniformBlockName(program._name, uniformBlockIndex, 256,
                                            _ffi.NULL, buf)
        return None if self._failed() else _ffi.string(buf).decode()

    def getActiveUniformBlockParameter(self, program, uniformBlockIndex, pname):
        """Per WebGL 2.0 section 3.7.7: the index list as a Uint32Array, the two
        REFERENCED_BY flags as booleans, the rest as GLuint."""
        f, p = self._f, program._name
        if pname == E["UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES"]:
            count = _ffi.new("GLint[1]")
            f.glGetActiveUniformBlockiv(p, uniformBlockIndex,
                                        E["UNIFORM_BLOCK_ACTIVE_UNIFORMS"], count)
            if self._failed():
                return None
            out = np.zeros(max(count[0], 1), np.int32)
            f.glGetActiveUniformBlockiv(p, uniformBlockIndex, pname, _buf(out))
            return out[:count[0]].astype(np.uint32)
        out = _ffi.new("GLint[1]")
        f.glGetActiveUniformBlockiv(p, uniformBlockIndex, pname, out)
        if self._failed():
            return None
        if pname in (E["UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER"],
                     E["UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER"]):
            return bool(out[0])
        return out[0]

    def uniformBlockBinding(self, program, uniformBlockIndex, uniformBlockBinding):
        self._f.glUniformBlockBinding(program._name, uniformBlockIndex, uniformBlockBinding)

    def getShaderPrecisionFormat(self, shadertype, precisiontype):
        rng, prec = _ffi.new("GLint[2]"), _ffi.new("GLint[1]")
        self._f.glGetShaderPrecisionFormat(shadertype, precisiontype, rng, prec)
        return WebGLShaderPrecisionFormat(rng[0], rng[1], prec[0])

    def getUniform(self, program, location):
        type = program.uniform_types.get(location.location)
        if type is None:
            return None
        dtype, n = _UNIFORM_TYPES[type]
        if dtype == "f4":
            out = np.zeros(n, np.float32)
            self._f.glGetUniformfv(program._name, location.location, _buf(out))
        elif dtype == "u4":
            out = np.zeros(n, np.uint32)
            self._f.glGetUniformuiv(program._name, location.location, _buf(out))
        else:
            out = np.zeros(n, np.int32)
            self._f.glGetUniformiv(program._name, location.location, _buf(out))
        if dtype == "?":
            vals = [bool(v) for v in out]
            return vals[0] if n == 1 else vals
        return out[0].item() if n == 1 else out

    # -- uniforms (generated below) ------------------------------------------------

    def _uniform_v(self, fn, n, dtype, loc, data, src_offset, src_length):
        arr = np.asarray(data, dtype).reshape(-1)
        arr = np.ascontiguousarray(arr[src_offset:src_offset + src_length if src_length
                                       else None])
        getattr(self._f, fn)(-1 if loc is None else loc.location, arr.size // n,
                             _buf(arr))

    def _uniform_matrix(self, fn, n, loc, transpose, data, src_offset, src_length):
        arr = np.asarray(data, "f4").reshape(-1)
        arr = np.ascontiguousarray(arr[src_offset:src_offset + src_length if src_length
                                       else None])
        getattr(self._f, fn)(-1 if loc is None else loc.location, arr.size // n,
                             bool(transpose), _buf(arr))

    # -- state queries ---------------------------------------------------------------

    def getParameter(self, pname):
        f = self._f
        names = _PNAME_NAMES.get(pname)
        if names is None:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(pname, out)  # unknown to WebGL: GL records INVALID_ENUM
            return None
        if names in ("VENDOR", "RENDERER"):
            return _ffi.string(_ffi.cast("char *", f.glGetString(pname))).decode()
        if names == "VERSION":
            return f"WebGL 2.0 (reference: {self._sess.gl_version})"
        if names == "SHADING_LANGUAGE_VERSION":
            return "WebGL GLSL ES 3.00 (reference)"
        if names in ("UNPACK_FLIP_Y_WEBGL", "UNPACK_PREMULTIPLY_ALPHA_WEBGL"):
            return self._flip_y if names == "UNPACK_FLIP_Y_WEBGL" else self._premultiply
        if names == "UNPACK_COLORSPACE_CONVERSION_WEBGL":
            return self._colorspace
        if names == "GENERATE_MIPMAP_HINT":
            return self._mipmap_hint
        if names in _BINDING_PNAMES:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(pname, out)
            name = out[0]
            if names.endswith("FRAMEBUFFER_BINDING") and name == self._fb.fbo:
                return None
            if names == "VERTEX_ARRAY_BINDING" and name == self._default_vao:
                return None
            return self._objects.get((_BINDING_PNAMES[names], name))
        if names in _BOOL_PNAMES:
            return bool(f.glIsEnabled(pname)) if names not in (
                "DEPTH_WRITEMASK", "SAMPLE_COVERAGE_INVERT", "TRANSFORM_FEEDBACK_ACTIVE",
                "TRANSFORM_FEEDBACK_PAUSED") else self._get_bools(pname, 1)[0]
        if names == "COLOR_WRITEMASK":
            return self._get_bools(pname, 4)
        if names in _FLOAT_PNAMES:
            n = _FLOAT_PNAMES[names]
            out = np.zeros(n, np.float32)
            f.glGetFloatv(pname, _buf(out))
            return out[0].item() if n == 1 else out
        if names in _INT_ARRAY_PNAMES:
            out = np.zeros(_INT_ARRAY_PNAMES[names], np.int32)
            f.glGetIntegerv(pname, _buf(out))
            return out
        if names in _INT64_PNAMES or names in _UNSIGNED_PNAMES:
            out = _ffi.new("GLint64[1]")
            f.glGetInteger64v(pname, out)
            return out[0]
        out = _ffi.new("GLint[1]")
        f.glGetIntegerv(pname, out)
        if names.startswith("DRAW_BUFFER") and out[0] == E["COLOR_ATTACHMENT0"] \
                and self._default_bound("DRAW_FRAMEBUFFER_BINDING"):
            return E["BACK"]
        if names == "READ_BUFFER" and out[0] == E["COLOR_ATTACHMENT0"] \
                and self._default_bound("READ_FRAMEBUFFER_BINDING"):
            return E["BACK"]
        if names == "IMPLEMENTATION_COLOR_READ_TYPE":
            return self._implementation_read_pair()[1]
        return out[0]

    def _get_bools(self, pname, n):
        out = _ffi.new(f"GLboolean[{n}]")
        self._f.glGetBooleanv(pname, out)
        return [bool(v) for v in out]


def _add_uniform_methods():
    """uniform[1234][f|i|ui][v] and uniformMatrix[234](x[234])fv, as the WebGL 2 IDL."""
    cls = WebGL2RenderingContext
    for n in (1, 2, 3, 4):
        for suffix, dtype in (("f", "f4"), ("i", "i4"), ("ui", "u4")):
            fn = f"glUniform{n}{suffix}"

            def scalar(self, loc, *values, _fn=fn):
                getattr(self._f, _fn)(-1 if loc is None else loc.location, *values)

            def vector(self, loc, data, srcOffset=0, srcLength=0, _fn=fn + "v", _n=n,
                       _dt=dtype):
                self._uniform_v(_fn, _n, _dt, loc, data, srcOffset, srcLength)
            setattr(cls, f"uniform{n}{suffix}", scalar)
            setattr(cls, f"uniform{n}{suffix}v", vector)
    for cols in (2, 3, 4):
        for rows in (2, 3, 4):
            shape = f"{cols}" if cols == rows else f"{cols}x{rows}"

            def matrix(self, loc, transpose, data, srcOffset=0, srcLength=0,
                       _fn=f"glUniformMatrix{shape}fv", _n=cols * rows):
                self._uniform_matrix(_fn, _n, loc, transpose, data, srcOffset, srcLength)
            setattr(cls, f"uniformMatrix{shape}fv", matrix)


_add_uniform_methods()
_PNAME_NAMES = {}
for _name, _value in E.items():
    _PNAME_NAMES.setdefault(_value, _name)
# several enums share a value; the getParameter names win
for _name in list(_BINDING_PNAMES) + list(_BOOL_PNAMES) + list(_FLOAT_PNAMES) + \
        list(_INT_ARRAY_PNAMES) + list(_UNSIGNED_PNAMES) + list(_INT64_PNAMES) + \
        ["COLOR_WRITEMASK", "VENDOR", "RENDERER", "VERSION", "SHADING_LANGUAGE_VERSION",
         "UNPACK_FLIP_Y_WEBGL", "UNPACK_PREMULTIPLY_ALPHA_WEBGL",
         "UNPACK_COLORSPACE_CONVERSION_WEBGL", "GENERATE_MIPMAP_HINT"]:
    _PNAME_NAMES[E[_name]] = _name
for _name, _value in E.items():
    setattr(WebGL2RenderingContext, _name, _value)
