"""WebGLRenderingContext and WebGL2RenderingContext: the classes a canvas hands out.

Each class is assembled from the per-area mixins (state.py, buffers.py, vertex.py,
programs.py, uniforms.py, draw.py, framebuffer.py, framebuffer_objects.py,
renderbuffers.py, readback.py, blit.py).  ReadbackMixin comes before FramebufferMixin:
its readPixels replaces framebuffer.py's older one.  A "webgl" context has only the
WebGL 1.0 API: the WebGL 2 methods and constants are not attributes of it, and WebGL 2
parameters are INVALID_ENUM in getParameter.  Every WebGL 2 enum is a class attribute
of WebGL2RenderingContext (the WebGL 1 enums of WebGLRenderingContext).

Errors follow WebGL 1.0 §5.14.3: an invalid call records its error flag and has no
other effect; each code is recorded once until getError returns (and clears) it;
getError returns the oldest flag first.

A lost context (see draw.py) swaps its class for a subclass whose methods do nothing
and return the WebGL defaults (null; false for is*; -1 for getAttribLocation; ...).
"""
import inspect

import numpy as np

from .. import __version__, constants as GL
from .._core import lib
from . import args
from .buffers import Buffer2Mixin, BufferMixin, indexed_bindings
from .draw import Draw2Mixin, DrawMixin
from .extensions import GATED_PARAMETERS, ExtensionMixin
from .blit import BlitMixin
from .framebuffer import DefaultFramebuffer, Framebuffer2Mixin, FramebufferMixin
from .framebuffer_objects import FramebufferObject2Mixin, FramebufferObjectMixin, \
    framebuffer_params
from .programs import Program2Mixin, ProgramMixin
from .readback import ReadbackMixin
from .renderbuffers import Renderbuffer2Mixin, RenderbufferMixin
from .state import MAX_VIEWPORT_DIM, GLState, StateMixin
from .textures import Texture2Mixin, TextureMixin
from .uniforms import Uniform2Mixin, UniformMixin
from .vertex import MAX_VERTEX_ATTRIBS, CurrentAttrib, Vertex2Mixin, VertexArrayState, \
    VertexMixin

# Implementation limits: what Mesa llvmpipe reports (through Chromium/ANGLE where WebGL
# caps it), except the line width range, which is [1, 1] as in browsers.
LIMITS_1 = {
    GL.MAX_VERTEX_ATTRIBS: MAX_VERTEX_ATTRIBS,
    GL.MAX_VERTEX_UNIFORM_VECTORS: 4096,
    GL.MAX_FRAGMENT_UNIFORM_VECTORS: 4096,
    GL.MAX_VARYING_VECTORS: 32,                  # PGL_MAX_VARYING_WORDS / 4
    GL.MAX_TEXTURE_IMAGE_UNITS: 16,
    GL.MAX_VERTEX_TEXTURE_IMAGE_UNITS: 16,
    GL.MAX_COMBINED_TEXTURE_IMAGE_UNITS: 32,
    GL.MAX_TEXTURE_SIZE: 16384,
    GL.MAX_CUBE_MAP_TEXTURE_SIZE: 16384,
    GL.MAX_RENDERBUFFER_SIZE: 16384,
    GL.SUBPIXEL_BITS: 8,
}
LIMITS_2 = dict(LIMITS_1)
LIMITS_2.update({
    GL.MAX_3D_TEXTURE_SIZE: 2048,
    GL.MAX_ARRAY_TEXTURE_LAYERS: 2048,
    GL.MAX_DRAW_BUFFERS: 8,
    GL.MAX_COLOR_ATTACHMENTS: 8,
    GL.MAX_SAMPLES: 16,
    GL.MAX_ELEMENT_INDEX: 0xFFFFFFFF,
    GL.MAX_ELEMENTS_VERTICES: 3000,
    GL.MAX_ELEMENTS_INDICES: 3000,
    GL.MAX_VARYING_COMPONENTS: 128,
    GL.MAX_VERTEX_OUTPUT_COMPONENTS: 128,
    GL.MAX_FRAGMENT_INPUT_COMPONENTS: 128,
    GL.MAX_VERTEX_UNIFORM_COMPONENTS: 16384,
    GL.MAX_FRAGMENT_UNIFORM_COMPONENTS: 16384,
    GL.MAX_VERTEX_UNIFORM_BLOCKS: 12,
    GL.MAX_FRAGMENT_UNIFORM_BLOCKS: 12,
    GL.MAX_COMBINED_UNIFORM_BLOCKS: 24,
    GL.MAX_UNIFORM_BUFFER_BINDINGS: 24,
    GL.MAX_UNIFORM_BLOCK_SIZE: 65536,
    GL.MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS: 16384 + 12 * 65536 // 4,
    GL.MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS: 16384 + 12 * 65536 // 4,
    GL.UNIFORM_BUFFER_OFFSET_ALIGNMENT: 16,
    GL.MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS: 64,
    GL.MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS: 4,
    GL.MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS: 4,
    GL.MIN_PROGRAM_TEXEL_OFFSET: -8,
    GL.MAX_PROGRAM_TEXEL_OFFSET: 7,
    GL.MAX_SERVER_WAIT_TIMEOUT: 0,
    GL.MAX_CLIENT_WAIT_TIMEOUT_WEBGL: 0,
})
# The ranges the back end draws (csrc/pgl_point.c, pgl_line.c clamp to them), which are
# llvmpipe's.  DEVIATION: browsers on ANGLE report lines as [1, 1]; pygl draws wide
# lines as Mesa does, so it says so.
ALIASED_POINT_SIZE_RANGE = (1.0, 255.0)
ALIASED_LINE_WIDTH_RANGE = (1.0, 255.0)
MAX_TEXTURE_LOD_BIAS = float(lib.PGL_MAX_TEXTURE_LOD_BIAS)   # the C sampler clamps to it

DEFAULT_ATTRIBUTES = {
    "alpha": True, "depth": True, "stencil": False, "antialias": True,
    "premultipliedAlpha": True, "preserveDrawingBuffer": False,
    "powerPreference": "default", "failIfMajorPerformanceCaveat": False,
    "desynchronized": False, "xrCompatible": False,
}
POWER_PREFERENCES = ("default", "low-power", "high-performance")


class WebGLContextAttributes(dict):
    """The context attributes: a dict that also reads as attributes (attrs.antialias),
    as the JavaScript dictionary object does."""
    __slots__ = ()

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def context_attributes(requested):
    """The WebGLContextAttributes dictionary: defaults filled in, booleans converted;
    an unknown name or a bad powerPreference is a TypeError."""
    attrs = dict(DEFAULT_ATTRIBUTES)
    for name, value in requested.items():
        if name not in attrs:
            raise TypeError(f"getContext: unknown context attribute {name!r}")
        if name == "powerPreference":
            if value not in POWER_PREFERENCES:
                raise TypeError(f"getContext: powerPreference must be one of "
                                f"{POWER_PREFERENCES}")
            attrs[name] = value
        else:
            attrs[name] = bool(value)
    # Not available here, so reported false as a browser reports what it could not give.
    attrs["desynchronized"] = attrs["xrCompatible"] = False
    return WebGLContextAttributes(attrs)


def _f32(*v):
    return np.array(v, dtype=np.float32)


def _i32(*v):
    return np.array(v, dtype=np.int32)


def _params_1():
    """pname -> getter(ctx) for WebGL 1 getParameter, with the WebGL return types."""
    s = lambda c: c._state  # noqa: E731
    p = {
        GL.ACTIVE_TEXTURE: lambda c: s(c).active_texture,
        GL.ALIASED_LINE_WIDTH_RANGE: lambda c: _f32(*ALIASED_LINE_WIDTH_RANGE),
        GL.ALIASED_POINT_SIZE_RANGE: lambda c: _f32(*ALIASED_POINT_SIZE_RANGE),
        GL.ARRAY_BUFFER_BINDING: lambda c: c._buffer_bindings.get(GL.ARRAY_BUFFER),
        GL.ELEMENT_ARRAY_BUFFER_BINDING: lambda c: c._vao.element_buffer,
        GL.BLEND_COLOR: lambda c: _f32(*s(c).blend_color),
        GL.BLEND_EQUATION_RGB: lambda c: s(c).blend_eq[0],
        GL.BLEND_EQUATION_ALPHA: lambda c: s(c).blend_eq[1],
        GL.BLEND_SRC_RGB: lambda c: s(c).blend_func[0],
        GL.BLEND_DST_RGB: lambda c: s(c).blend_func[1],
        GL.BLEND_SRC_ALPHA: lambda c: s(c).blend_func[2],
        GL.BLEND_DST_ALPHA: lambda c: s(c).blend_func[3],
        GL.COLOR_CLEAR_VALUE: lambda c: _f32(*s(c).clear_color),
        GL.COLOR_WRITEMASK: lambda c: list(s(c).color_mask),
        GL.COMPRESSED_TEXTURE_FORMATS: lambda c: np.zeros(0, dtype=np.uint32),
        GL.CULL_FACE_MODE: lambda c: s(c).cull_face,
        GL.CURRENT_PROGRAM: lambda c: c._current_program,
        GL.DEPTH_CLEAR_VALUE: lambda c: s(c).clear_depth,
        GL.DEPTH_FUNC: lambda c: s(c).depth_func,
        GL.DEPTH_RANGE: lambda c: _f32(*s(c).depth_range),
        GL.DEPTH_WRITEMASK: lambda c: s(c).depth_mask,
        GL.FRONT_FACE: lambda c: s(c).front_face,
        GL.GENERATE_MIPMAP_HINT: lambda c: s(c).hints[GL.GENERATE_MIPMAP_HINT],
        GL.IMPLEMENTATION_COLOR_READ_FORMAT: lambda c: c._implementation_read_format(),
        GL.IMPLEMENTATION_COLOR_READ_TYPE: lambda c: c._implementation_read_type(),
        GL.LINE_WIDTH: lambda c: s(c).line_width,
        GL.MAX_VIEWPORT_DIMS: lambda c: _i32(MAX_VIEWPORT_DIM, MAX_VIEWPORT_DIM),
        GL.POLYGON_OFFSET_FACTOR: lambda c: s(c).polygon_offset[0],
        GL.POLYGON_OFFSET_UNITS: lambda c: s(c).polygon_offset[1],
        GL.SAMPLE_COVERAGE_VALUE: lambda c: s(c).sample_coverage[0],
        GL.SAMPLE_COVERAGE_INVERT: lambda c: s(c).sample_coverage[1],
        GL.SCISSOR_BOX: lambda c: _i32(*s(c).scissor),
        GL.VIEWPORT: lambda c: _i32(*s(c).viewport),
        GL.STENCIL_CLEAR_VALUE: lambda c: s(c).clear_stencil,
        GL.TEXTURE_BINDING_2D: lambda c: c._texture_binding(GL.TEXTURE_BINDING_2D),
        GL.TEXTURE_BINDING_CUBE_MAP:
            lambda c: c._texture_binding(GL.TEXTURE_BINDING_CUBE_MAP),
        **GATED_PARAMETERS,
        GL.VENDOR: lambda c: "pygl",
        GL.RENDERER: lambda c: "pygl software renderer",
        GL.VERSION: lambda c: f"WebGL {'2.0' if c._webgl2 else '1.0'} (pygl {__version__})",
        GL.SHADING_LANGUAGE_VERSION: lambda c: (
            f"WebGL GLSL ES {'3.00' if c._webgl2 else '1.0'} (pygl {__version__})"),
    }
    for i, prefix in enumerate(("STENCIL_", "STENCIL_BACK_")):
        for suffix, field in (("FUNC", "func"), ("REF", "ref"),
                              ("VALUE_MASK", "value_mask"), ("WRITEMASK", "write_mask"),
                              ("FAIL", "sfail"), ("PASS_DEPTH_FAIL", "dpfail"),
                              ("PASS_DEPTH_PASS", "dppass")):
            p[getattr(GL, prefix + suffix)] = \
                (lambda i, f: lambda c: getattr(s(c).stencil[i], f))(i, field)
    for cap in (GL.BLEND, GL.CULL_FACE, GL.DEPTH_TEST, GL.DITHER, GL.POLYGON_OFFSET_FILL,
                GL.SAMPLE_ALPHA_TO_COVERAGE, GL.SAMPLE_COVERAGE, GL.SCISSOR_TEST,
                GL.STENCIL_TEST):
        p[cap] = (lambda cap: lambda c: s(c).caps[cap])(cap)
    for pname in (GL.PACK_ALIGNMENT, GL.UNPACK_ALIGNMENT, GL.UNPACK_FLIP_Y_WEBGL,
                  GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL, GL.UNPACK_COLORSPACE_CONVERSION_WEBGL):
        p[pname] = (lambda n: lambda c: s(c).pixel_store[n])(pname)
    for pname, value in LIMITS_1.items():
        p[pname] = (lambda v: lambda c: v)(value)
    p.update(framebuffer_params(False))
    return p


def _params_2():
    s = lambda c: c._state  # noqa: E731
    p = _params_1()
    binding = lambda t: lambda c: c._buffer_bindings.get(t)  # noqa: E731
    p.update({
        GL.COPY_READ_BUFFER_BINDING: binding(GL.COPY_READ_BUFFER),
        GL.COPY_WRITE_BUFFER_BINDING: binding(GL.COPY_WRITE_BUFFER),
        GL.PIXEL_PACK_BUFFER_BINDING: binding(GL.PIXEL_PACK_BUFFER),
        GL.PIXEL_UNPACK_BUFFER_BINDING: binding(GL.PIXEL_UNPACK_BUFFER),
        GL.TRANSFORM_FEEDBACK_BUFFER_BINDING: binding(GL.TRANSFORM_FEEDBACK_BUFFER),
        GL.UNIFORM_BUFFER_BINDING: binding(GL.UNIFORM_BUFFER),
        GL.VERTEX_ARRAY_BINDING: lambda c: c._vao_object,
        GL.FRAGMENT_SHADER_DERIVATIVE_HINT:
            lambda c: s(c).hints[GL.FRAGMENT_SHADER_DERIVATIVE_HINT],
        GL.RASTERIZER_DISCARD: lambda c: s(c).caps[GL.RASTERIZER_DISCARD],
        GL.SAMPLER_BINDING: lambda c: c._sampler_binding(),
        GL.TEXTURE_BINDING_3D: lambda c: c._texture_binding(GL.TEXTURE_BINDING_3D),
        GL.TEXTURE_BINDING_2D_ARRAY:
            lambda c: c._texture_binding(GL.TEXTURE_BINDING_2D_ARRAY),
        GL.TRANSFORM_FEEDBACK_BINDING: lambda c: None,
        GL.TRANSFORM_FEEDBACK_ACTIVE: lambda c: False,
        GL.TRANSFORM_FEEDBACK_PAUSED: lambda c: False,
        GL.MAX_TEXTURE_LOD_BIAS: lambda c: MAX_TEXTURE_LOD_BIAS,
    })
    for pname in (GL.PACK_ROW_LENGTH, GL.PACK_SKIP_PIXELS, GL.PACK_SKIP_ROWS,
                  GL.UNPACK_ROW_LENGTH, GL.UNPACK_IMAGE_HEIGHT, GL.UNPACK_SKIP_PIXELS,
                  GL.UNPACK_SKIP_ROWS, GL.UNPACK_SKIP_IMAGES):
        p[pname] = (lambda n: lambda c: s(c).pixel_store[n])(pname)
    for pname, value in LIMITS_2.items():
        p[pname] = (lambda v: lambda c: v)(value)
    p.update(framebuffer_params(True))
    return p


class _ContextBase(StateMixin, BufferMixin, VertexMixin, ProgramMixin, UniformMixin,
                   DrawMixin, ReadbackMixin, FramebufferMixin, FramebufferObjectMixin,
                   RenderbufferMixin, TextureMixin, ExtensionMixin):
    _webgl2 = False
    _limits = LIMITS_1
    _params = None

    def __init__(self, canvas, attributes):
        self._canvas = canvas
        self._attrs = attributes
        self._errors = []
        self._lost_error_pending = False
        self._fb = DefaultFramebuffer(canvas.width, canvas.height, attributes)
        self._state = GLState(self._fb.width, self._fb.height, self._webgl2)
        targets = self._buffer_targets() - {GL.ELEMENT_ARRAY_BUFFER}
        self._buffer_bindings = dict.fromkeys(targets)
        self._indexed_buffers = indexed_bindings(self._webgl2)
        self._default_vao = VertexArrayState()
        self._vao = self._default_vao
        self._vao_object = None
        self._current_attribs = [CurrentAttrib() for _ in range(MAX_VERTEX_ATTRIBS)]
        self._current_program = None
        self._current_exec = None
        self._last_stats = None
        self._init_textures()
        self._init_framebuffers()
        self._init_renderbuffers()
        self._init_extensions()

    def __repr__(self):
        return f"<{type(self).__name__} {self._fb.width}x{self._fb.height}>"

    # --------------------------------------------------------- the context itself --
    @property
    def canvas(self):
        return self._canvas

    @property
    def drawingBufferWidth(self):
        return self._fb.width

    @property
    def drawingBufferHeight(self):
        return self._fb.height

    def getContextAttributes(self):
        return WebGLContextAttributes(self._attrs)

    def isContextLost(self):
        return False

    def finish(self):
        """Draws complete before their call returns: nothing is pending."""

    def flush(self):
        """Draws complete before their call returns: nothing is pending."""

    def _resize(self, width, height):
        """The canvas changed size: a new, cleared drawing buffer; the viewport and
        scissor are left alone, as in browsers."""
        self._fb.resize(width, height)

    # ------------------------------------------------------------------ errors --
    def getError(self):
        return self._errors.pop(0) if self._errors else GL.NO_ERROR

    def _error(self, code):
        """Records an error flag (once until read).  Returns None so a failing call
        can `return self._error(...)`."""
        if code not in self._errors:
            self._errors.append(code)
        return None

    # The context's epoch: 0 from creation, bumped by each restoreContext
    # (extensions.py _restore).  Every WebGLObject and ExtensionObject records the epoch
    # it was made in: one of an older epoch belongs to the lost context, not to this one.
    _epoch = 0

    def _owns(self, obj):
        """Whether obj (a WebGLObject or ExtensionObject) is this context's: made by
        it and since its last restore.  The one ownership test of every module."""
        return obj._ctx is self and obj._epoch == self._epoch

    def _check_owned(self, obj):
        """WebGL 1.0 §5.14: an object of another context (or of this one before a
        restore) is INVALID_OPERATION."""
        if not self._owns(obj):
            self._error(GL.INVALID_OPERATION)
            return False
        return True

    def _check_bindable(self, obj):
        """An object about to be bound or used: ours and not deleted."""
        if not self._check_owned(obj):
            return False
        if obj._deleted:
            self._error(GL.INVALID_OPERATION)
            return False
        return True

    def _check_program_or_shader(self, obj):
        """ES 3.0 §2.11.1: a program/shader whose name is gone is INVALID_VALUE."""
        if not self._check_owned(obj):
            return False
        if obj._gone:
            self._error(GL.INVALID_VALUE)
            return False
        return True

    # ------------------------------------------------------------ getParameter --
    def getParameter(self, pname):
        pname = args.uint32(pname)
        getter = self._params.get(pname)
        if getter is None:
            return self._error(GL.INVALID_ENUM)
        return getter(self)

    # ------------------------------------------------------------ context loss --
    def _lose_context(self):
        """The context is lost for good (there is no restore): see draw.py."""
        self._lost_error_pending = True
        self.__class__ = _lost_class(type(self))


class WebGLRenderingContext(_ContextBase):
    """The WebGL 1.0 API (canvas.getContext("webgl"))."""
    _params = _params_1()


class WebGL2RenderingContext(Buffer2Mixin, Vertex2Mixin, Uniform2Mixin, Draw2Mixin,
                             Texture2Mixin, Program2Mixin, Framebuffer2Mixin, BlitMixin,
                             FramebufferObject2Mixin, Renderbuffer2Mixin, _ContextBase):
    """The WebGL 2.0 API (canvas.getContext("webgl2"))."""
    _webgl2 = True
    _limits = LIMITS_2
    _params = _params_2()


for _name in GL.WEBGL1_NAMES:
    setattr(WebGLRenderingContext, _name, getattr(GL, _name))
for _name in GL.WEBGL2_NAMES:
    setattr(WebGL2RenderingContext, _name, getattr(GL, _name))


# ---------------------------------------------------------------- lost contexts --
# Results of the WebGLHandlesContextLoss calls on a lost context (WebGL 1.0 §5.14);
# is* return False; every other call returns None.
_LOST_RESULTS = {"getAttribLocation": -1, "getFragDataLocation": -1,
                 "getVertexAttribOffset": 0,
                 "checkFramebufferStatus": GL.FRAMEBUFFER_UNSUPPORTED,
                 "clientWaitSync": GL.WAIT_FAILED, "getUniformBlockIndex": GL.INVALID_INDEX}
_STILL_WORKING = frozenset(("pyglLastDrawStats",))
_lost_classes = {}


def _lost_getError(self):
    if self._lost_error_pending:
        self._lost_error_pending = False
        return GL.CONTEXT_LOST_WEBGL
    return GL.NO_ERROR


def _does_nothing(name, result):
    def method(self, *a, **k):
        return result
    method.__name__ = name
    return method


def _lost_class(cls):
    if cls not in _lost_classes:
        ns = {"isContextLost": lambda self: True, "getError": _lost_getError,
              "getContextAttributes": lambda self: None}
        for name, attr in inspect.getmembers(cls):
            if (name.startswith("_") or name in ns or name in _STILL_WORKING
                    or not inspect.isfunction(attr)):
                continue
            result = False if name.startswith("is") else _LOST_RESULTS.get(name)
            ns[name] = _does_nothing(name, result)
        _lost_classes[cls] = type(cls.__name__, (cls,), ns)
    return _lost_classes[cls]
