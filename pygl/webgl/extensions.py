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
(the functions of OES_vertex_array_object below, on vertex.py's VAO state).

In WebGL 2 some WebGL 1 extensions are core (CORE_2): getExtension does not offer them
(browsers return null), yet ``_extension_enabled`` says yes, so the gating code needs
no version test.  GLSL: a WebGL 2 context accepts ``#extension
GL_OES_standard_derivatives`` in ESSL 1.00 shaders, as Chrome does
(pygl.glsl.WEBGL2_EXTENSIONS), so 1.00 shaders may use derivatives there.
"""
from dataclasses import dataclass, field

from .. import constants as GL
from . import args
from . import texture_formats as F
from .objects import WebGLVertexArrayObject
from .vertex import Vertex2Mixin, VertexArrayState

TEXTURE_MAX_ANISOTROPY_EXT = 0x84FE
MAX_TEXTURE_MAX_ANISOTROPY_EXT = 0x84FF
MAX_ANISOTROPY = 16.0                       # getParameter(MAX_TEXTURE_MAX_ANISOTROPY_EXT)
FRAGMENT_SHADER_DERIVATIVE_HINT_OES = 0x8B8B  # = ES 3.0 FRAGMENT_SHADER_DERIVATIVE_HINT
VERTEX_ARRAY_BINDING_OES = 0x85B5             # = ES 3.0 VERTEX_ARRAY_BINDING


class ExtensionObject:
    """What getExtension returns: the extension's constants are class attributes; an
    extension with functions reaches its context through _ctx.  On a lost context the
    functions do nothing and return null/false, as the context's own do."""
    __slots__ = ("_ctx",)

    def __init__(self, ctx):
        self._ctx = ctx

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
        ctx = self._ctx
        return None if ctx.isContextLost() else WebGLVertexArrayObjectOES(ctx, VertexArrayState())

    def isVertexArrayOES(self, arrayObject):
        ctx = self._ctx
        return not ctx.isContextLost() and Vertex2Mixin.isVertexArray(ctx, arrayObject)

    def bindVertexArrayOES(self, arrayObject):
        if not self._ctx.isContextLost():
            Vertex2Mixin.bindVertexArray(self._ctx, arrayObject)

    def deleteVertexArrayOES(self, arrayObject):
        if not self._ctx.isContextLost():
            Vertex2Mixin.deleteVertexArray(self._ctx, arrayObject)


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
    _ANISOTROPIC, _FLOAT_LINEAR, _HALF_FLOAT_COLOR,
    Extension("OES_element_index_uint"),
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
    Extension("WEBGL_depth_texture", {"UNSIGNED_INT_24_8_WEBGL": F.UNSIGNED_INT_24_8_WEBGL}))
EXTENSIONS_2 = _table(_ANISOTROPIC, _FLOAT_LINEAR, _HALF_FLOAT_COLOR,
                      Extension("EXT_color_buffer_float",
                                implemented_by="_renderbuffer_formats"))
# WebGL 1 extensions whose functionality ES 3.0 has built in (WebGL 2.0 §5.1 / the
# registry's "promoted to core" notes): enabled in every WebGL 2 context.
CORE_2 = frozenset(["OES_element_index_uint", "OES_standard_derivatives",
                    "OES_vertex_array_object", "WEBGL_depth_texture"])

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
}
