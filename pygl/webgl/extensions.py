"""The WebGL extensions pygl exposes, per WebGL version (WebGL 1.0 §5.14.14, the
Khronos WebGL extension registry), and the enabled set that gates their behaviour.

getSupportedExtensions() lists the table of the context's version; getExtension(name)
compares names case-insensitively, returns one object per extension and context (the
same object every time, an instance of a class named after the extension with the
extension's constants as attributes, as browsers give it) and enables the extension:
from then on, and only then, the functionality it adds is accepted.  Every other module
asks ``ctx._extension_enabled(name)``.

An extension is listed only where pygl implements and gates what it adds: texture
formats and filtering (textures.py, texture_formats.py), GLSL derivatives
(pygl.glsl, the hint in state.py), 32-bit indices (draw.py), vertex array objects
(the functions of OES_vertex_array_object below, on vertex.py's VAO state), instanced
draws (ANGLE_instanced_arrays: draw.py's WebGL 2 instancing), draw buffers
(WEBGL_draw_buffers: framebuffer_objects.py, pygl.glsl's gl_FragData /
gl_MaxDrawBuffers), MIN/MAX blending (EXT_blend_minmax: state.py), gl_FragDepthEXT and
the explicit-LOD lookups of 1.00 fragment shaders (EXT_frag_depth,
EXT_shader_texture_lod: pygl.glsl), rendering to mipmap levels
(OES_fbo_render_mipmap: framebuffer_objects.py), blending into 32-bit float buffers
(EXT_float_blend: draw.py), context loss and restore (WEBGL_lose_context below).
The GLSL extensions an enabled extension allows are captured by each compileShader
(Extension.glsl).

In WebGL 2 some WebGL 1 extensions are core (CORE_2): getExtension does not offer them
(browsers return null), yet ``_extension_enabled`` says yes, so the gating code needs
no version test.  GLSL: a WebGL 2 context accepts ``#extension
GL_OES_standard_derivatives`` in ESSL 1.00 shaders, as Chrome does
(pygl.glsl.WEBGL2_EXTENSIONS), so 1.00 shaders may use derivatives there.
"""
from dataclasses import dataclass, field

from .. import constants as GL
from .._core import lib
from . import args
from . import texture_formats as F
from .objects import WebGLVertexArrayObject
from .vertex import Vertex2Mixin, VertexArrayState

TEXTURE_MAX_ANISOTROPY_EXT = 0x84FE
MAX_TEXTURE_MAX_ANISOTROPY_EXT = 0x84FF
MAX_ANISOTROPY = 16.0                       # getParameter(MAX_TEXTURE_MAX_ANISOTROPY_EXT)
FRAGMENT_SHADER_DERIVATIVE_HINT_OES = 0x8B8B  # = ES 3.0 FRAGMENT_SHADER_DERIVATIVE_HINT
VERTEX_ARRAY_BINDING_OES = 0x85B5             # = ES 3.0 VERTEX_ARRAY_BINDING
VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE = 0x88FE    # = ES 3.0 VERTEX_ATTRIB_ARRAY_DIVISOR
# WEBGL_draw_buffers: the ES 3.0 values (MAX_DRAW_BUFFERS, COLOR_ATTACHMENTi, ...); as
# many color attachments as draw buffers, as in WebGL 2 (framebuffer_objects.py)
MAX_DRAW_BUFFERS = MAX_COLOR_ATTACHMENTS = lib.PGL_MAX_DRAW_BUFFERS
MAX_DRAW_BUFFERS_WEBGL, MAX_COLOR_ATTACHMENTS_WEBGL = 0x8824, 0x8CDF
DRAW_BUFFER0_WEBGL, COLOR_ATTACHMENT0_WEBGL = 0x8825, 0x8CE0
_DRAW_BUFFERS = {"MAX_DRAW_BUFFERS_WEBGL": MAX_DRAW_BUFFERS_WEBGL,
                 "MAX_COLOR_ATTACHMENTS_WEBGL": MAX_COLOR_ATTACHMENTS_WEBGL,
                 **{f"DRAW_BUFFER{i}_WEBGL": DRAW_BUFFER0_WEBGL + i for i in range(16)},
                 **{f"COLOR_ATTACHMENT{i}_WEBGL": COLOR_ATTACHMENT0_WEBGL + i
                    for i in range(16)}}


class ExtensionObject:
    """What getExtension returns: the extension's constants are class attributes; an
    extension with functions reaches its context through _ctx, in the context's epoch
    it was made in (context.py _owns).  On a lost context the functions do nothing and
    return null/false, as the context's own do; so do an object's from before a
    restoreContext, which belongs to the lost context (WEBGL_lose_context's excepted)."""
    __slots__ = ("_ctx", "_epoch")

    def __init__(self, ctx):
        self._ctx = ctx
        self._epoch = ctx._epoch

    def _live_ctx(self):
        """The context the functions act on, or None where they do nothing: it is
        lost, or it has been restored since this object was made."""
        ctx = self._ctx
        return ctx if ctx._owns(self) and not ctx.isContextLost() else None

    def __repr__(self):
        return f"<{type(self).__name__}>"


class WebGLVertexArrayObjectOES(WebGLVertexArrayObject):
    """OES_vertex_array_object's vertex array object (WebGL 2's under another name)."""
    __slots__ = ()


class _VertexArrayObjectFunctions(ExtensionObject):
    """OES_vertex_array_object: the vertex array objects of WebGL 2 (ES 3.0 §2.10),
    which a WebGL 1 context keeps the same way (ctx._vao), under the extension's names."""
    __slots__ = ()

    def createVertexArrayOES(self):
        ctx = self._live_ctx()
        return None if ctx is None else WebGLVertexArrayObjectOES(ctx, VertexArrayState())

    def isVertexArrayOES(self, arrayObject):
        ctx = self._live_ctx()
        return ctx is not None and Vertex2Mixin.isVertexArray(ctx, arrayObject)

    def bindVertexArrayOES(self, arrayObject):
        ctx = self._live_ctx()
        if ctx is not None:
            Vertex2Mixin.bindVertexArray(ctx, arrayObject)

    def deleteVertexArrayOES(self, arrayObject):
        ctx = self._live_ctx()
        if ctx is not None:
            Vertex2Mixin.deleteVertexArray(ctx, arrayObject)


class _InstancedArraysFunctions(ExtensionObject):
    """ANGLE_instanced_arrays: WebGL 2's instanced draws and divisors (ES 3.0 §2.9.3)
    under the extension's names, plus ANGLE's rule that some attribute the program
    consumes keeps divisor 0 (draw.py _zero_divisor_ok).  The divisor is VAO state, as
    the extension's interaction with OES_vertex_array_object says."""
    __slots__ = ()

    def drawArraysInstancedANGLE(self, mode, first, count, primcount):
        ctx = self._live_ctx()
        if ctx is not None:
            ctx._draw_arrays(mode, first, count, primcount, angle=True)

    def drawElementsInstancedANGLE(self, mode, count, type, offset, primcount):
        ctx = self._live_ctx()
        if ctx is not None:
            ctx._draw_elements(mode, count, type, offset, primcount, angle=True)

    def vertexAttribDivisorANGLE(self, index, divisor):
        ctx = self._live_ctx()
        if ctx is not None:
            Vertex2Mixin.vertexAttribDivisor(ctx, index, divisor)


class _DrawBuffersFunctions(ExtensionObject):
    """WEBGL_draw_buffers: WebGL 2's draw buffers (ES 3.0 §4.2.1) in WebGL 1
    (framebuffer_objects.py _draw_buffers_webgl; the attachment points 1..7 there too)."""
    __slots__ = ()

    def drawBuffersWEBGL(self, buffers):
        ctx = self._live_ctx()
        if ctx is not None:
            ctx._draw_buffers_webgl(buffers)


class _LoseContextFunctions(ExtensionObject):
    """WEBGL_lose_context: loseContext() loses the context as a GPU reset does (draw.py
    loses it on a runaway shader loop the same way: isContextLost() true, getError()
    CONTEXT_LOST_WEBGL once, every call inert).  restoreContext() then gives the same
    context object a fresh state, the default one of a new context; returning from it
    is pygl's webglcontextrestored (pygl has no events: the code a page runs in its
    webglcontextrestored handler -- recreating its resources -- runs after the call).

    Objects made before the restore (buffers, textures, programs, ..., the other
    extension objects) stay with the lost context: the restore starts a new epoch of
    the context (context.py _owns), so the restored context refuses them as another
    context's (INVALID_OPERATION; is* false), the old extension objects' functions do
    nothing, and extensions must be enabled again.  This object alone survives, still
    enabled (as in browsers, where WEBGL_lose_context outlives the loss).
    DEVIATION: pygl has no webglcontextlost event whose default a page must prevent
    before a restore is allowed: every lost context may be restored.  And a second
    loseContext() on a lost context records no INVALID_OPERATION (a lost context's
    getError reports CONTEXT_LOST_WEBGL only)."""
    __slots__ = ()

    def loseContext(self):
        if not self._ctx.isContextLost():
            self._ctx._lose_context()

    def restoreContext(self):
        ctx = self._ctx
        if not ctx.isContextLost():
            return ctx._error(GL.INVALID_OPERATION)
        _restore(ctx, self)


def _restore(ctx, keep):
    """Gives the lost ctx the state of a new context in a new epoch: every object made
    before (keep excepted, which moves to the new epoch) is the lost context's now.
    The epoch is bumped before __init__ so the objects __init__ makes are of the new
    one; __init__ leaves it alone (a new context has the class's 0)."""
    # context.py's lost class is a subclass of the live one made for the loss
    ctx.__class__ = type(ctx).__mro__[1]
    ctx._epoch += 1
    ctx.__init__(ctx._canvas, ctx._attrs)
    keep._epoch = ctx._epoch
    name = type(keep).__name__
    ctx._extension_objects[name] = keep
    ctx._extensions_on = ctx._extensions_on | {name}


@dataclass(frozen=True)
class Extension:
    name: str
    constants: dict = field(default_factory=dict)   # attribute name -> GLenum
    glsl: frozenset = frozenset()    # GLSL extensions a shader may #extension once enabled
    functions: type = ExtensionObject               # the class that holds its functions
    # the context method its functionality lives in, where that is code that lands
    # separately: the extension is offered once the context class has the method
    implemented_by: str = ""


_ANISOTROPIC = Extension("EXT_texture_filter_anisotropic", {
    "TEXTURE_MAX_ANISOTROPY_EXT": TEXTURE_MAX_ANISOTROPY_EXT,
    "MAX_TEXTURE_MAX_ANISOTROPY_EXT": MAX_TEXTURE_MAX_ANISOTROPY_EXT})
_FLOAT_LINEAR = Extension("OES_texture_float_linear")
# blending into 32-bit float color buffers (draw.py _float_blend_ok), which exist with
# the color-buffer extensions below
_FLOAT_BLEND = Extension("EXT_float_blend", implemented_by="_renderbuffer_formats")
_LOSE_CONTEXT = Extension("WEBGL_lose_context", functions=_LoseContextFunctions)
# The color-buffer extensions: renderbuffers.py / framebuffer_objects.py gate the float
# color-renderable formats on them (ES 3.0 table 3.13 and the extension specifications).
_COMPONENT_TYPE = {"FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE_EXT": 0x8211,
                   "UNSIGNED_NORMALIZED_EXT": 0x8C17}
_HALF_FLOAT_COLOR = Extension("EXT_color_buffer_half_float", {
    "RGBA16F_EXT": 0x881A, "RGB16F_EXT": 0x881B, **_COMPONENT_TYPE},
    implemented_by="_renderbuffer_formats")


def _table(*extensions):
    return {e.name: e for e in extensions}


EXTENSIONS_1 = _table(
    _ANISOTROPIC, _FLOAT_LINEAR, _HALF_FLOAT_COLOR, _FLOAT_BLEND, _LOSE_CONTEXT,
    Extension("ANGLE_instanced_arrays",
              {"VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE": VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE},
              functions=_InstancedArraysFunctions),
    Extension("EXT_blend_minmax", {"MIN_EXT": GL.MIN, "MAX_EXT": GL.MAX}),
    Extension("EXT_frag_depth", glsl=frozenset(["GL_EXT_frag_depth"])),
    Extension("EXT_shader_texture_lod", glsl=frozenset(["GL_EXT_shader_texture_lod"])),
    Extension("OES_element_index_uint"),
    Extension("OES_fbo_render_mipmap"),
    Extension("OES_standard_derivatives",
              {"FRAGMENT_SHADER_DERIVATIVE_HINT_OES": FRAGMENT_SHADER_DERIVATIVE_HINT_OES},
              frozenset(["GL_OES_standard_derivatives"])),
    Extension("OES_texture_float"),
    Extension("OES_texture_half_float", {"HALF_FLOAT_OES": F.HALF_FLOAT_OES}),
    Extension("OES_texture_half_float_linear"),
    Extension("OES_vertex_array_object", {"VERTEX_ARRAY_BINDING_OES": VERTEX_ARRAY_BINDING_OES},
              functions=_VertexArrayObjectFunctions),
    Extension("WEBGL_color_buffer_float", {"RGBA32F_EXT": 0x8814, **_COMPONENT_TYPE},
              implemented_by="_renderbuffer_formats"),
    Extension("WEBGL_depth_texture", {"UNSIGNED_INT_24_8_WEBGL": F.UNSIGNED_INT_24_8_WEBGL}),
    Extension("WEBGL_draw_buffers", _DRAW_BUFFERS, frozenset(["GL_EXT_draw_buffers"]),
              functions=_DrawBuffersFunctions))
EXTENSIONS_2 = _table(_ANISOTROPIC, _FLOAT_LINEAR, _HALF_FLOAT_COLOR, _FLOAT_BLEND,
                      _LOSE_CONTEXT,
                      Extension("EXT_color_buffer_float",
                                implemented_by="_renderbuffer_formats"))
# WebGL 1 extensions whose functionality ES 3.0 has built in (WebGL 2.0 §5.1 / the
# registry's "promoted to core" notes): enabled in every WebGL 2 context.
CORE_2 = frozenset(["ANGLE_instanced_arrays", "EXT_blend_minmax", "EXT_frag_depth",
                    "EXT_shader_texture_lod", "OES_element_index_uint",
                    "OES_fbo_render_mipmap", "OES_standard_derivatives",
                    "OES_vertex_array_object", "WEBGL_depth_texture",
                    "WEBGL_draw_buffers"])

# One class per extension, shared by every context: type(obj).__name__ is its name.
_CLASSES = {e.name: type(e.name, (e.functions,), dict(e.constants, __slots__=()))
            for e in (*EXTENSIONS_1.values(), *EXTENSIONS_2.values())}


class ExtensionMixin:
    """getSupportedExtensions / getExtension and the enabled set."""

    def _init_extensions(self):
        self._extension_objects = {}    # name -> the object getExtension returned
        self._extensions_on = CORE_2 if self._webgl2 else frozenset()

    def _extension_table(self):
        """name -> Extension of those this context offers."""
        table = EXTENSIONS_2 if self._webgl2 else EXTENSIONS_1
        return {name: e for name, e in table.items()
                if not e.implemented_by or hasattr(self, e.implemented_by)}

    def getSupportedExtensions(self):
        return sorted(self._extension_table())

    def getExtension(self, name):
        wanted = args.string(name, "getExtension").lower()
        for ext_name in self._extension_table():
            if ext_name.lower() == wanted:
                obj = self._extension_objects.get(ext_name)
                if obj is None:
                    obj = self._extension_objects[ext_name] = _CLASSES[ext_name](self)
                    self._extensions_on = self._extensions_on | {ext_name}
                return obj
        return None

    def _extension_enabled(self, name) -> bool:
        """Whether the functionality of extension `name` is available: enabled by
        getExtension, or core in this version (CORE_2)."""
        return name in self._extensions_on

    def _enabled_extensions(self):
        """The enabled extension names (frozenset), core ones included."""
        return self._extensions_on

    def _glsl_extensions(self):
        """The GLSL extension names that the enabled extensions let a shader compiled
        now #extension (the compile captures them, as a browser's compileShader does;
        pygl.glsl adds what every WebGL 2 context allows)."""
        table = self._extension_table()
        return frozenset(g for name in self._extensions_on if name in table
                         for g in table[name].glsl)

    def _gated_parameter(self, extension, getter):
        """getParameter of a pname that an extension adds: INVALID_ENUM until enabled."""
        if not self._extension_enabled(extension):
            return self._error(GL.INVALID_ENUM)
        return getter(self)


# getParameter pnames that exist only with an extension: pname -> getter (context.py
# adds them to the WebGL 1 table; WebGL 2's table overrides the ones that are core).
GATED_PARAMETERS = {
    MAX_TEXTURE_MAX_ANISOTROPY_EXT: lambda c: c._gated_parameter(
        "EXT_texture_filter_anisotropic", lambda c: MAX_ANISOTROPY),
    FRAGMENT_SHADER_DERIVATIVE_HINT_OES: lambda c: c._gated_parameter(
        "OES_standard_derivatives",
        lambda c: c._state.hints[FRAGMENT_SHADER_DERIVATIVE_HINT_OES]),
    VERTEX_ARRAY_BINDING_OES: lambda c: c._gated_parameter(
        "OES_vertex_array_object", lambda c: c._vao_object),
    MAX_DRAW_BUFFERS_WEBGL: lambda c: c._gated_parameter(
        "WEBGL_draw_buffers", lambda c: MAX_DRAW_BUFFERS),
    MAX_COLOR_ATTACHMENTS_WEBGL: lambda c: c._gated_parameter(
        "WEBGL_draw_buffers", lambda c: MAX_COLOR_ATTACHMENTS),
    **{DRAW_BUFFER0_WEBGL + i: (lambda i: lambda c: c._gated_parameter(
        "WEBGL_draw_buffers",
        lambda c: c._framebuffer(GL.DRAW_FRAMEBUFFER)._draw_buffers[i]))(i)
       for i in range(MAX_DRAW_BUFFERS)},
}
