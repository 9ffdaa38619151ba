"""The WebGL object types: plain holders of their state; the calls that act on them
live with their area (buffers.py, vertex.py, programs.py ...).

Lifetime (WebGL 1.0 §5.14, ES 3.0 §D.1): delete* marks an object deleted at once
(is* turns False, binding it again is INVALID_OPERATION); an object still referenced by a
container it is attached to (a buffer in a VAO that is not bound, a shader attached to a
program, a program in use) keeps its contents until the last reference goes.  Every
object remembers its context and the context's epoch (context.py _owns): using it with
another context, or after a restoreContext, is INVALID_OPERATION.
Textures (textures.py), framebuffers (framebuffer_objects.py) and renderbuffers
(renderbuffers.py) derive from WebGLObject too; they live with their calls.
"""
import numpy as np


class WebGLObject:
    __slots__ = ("_ctx", "_epoch", "_deleted", "__weakref__")

    def __init__(self, ctx):
        self._ctx = ctx
        self._epoch = ctx._epoch
        self._deleted = False

    def __repr__(self):
        state = " deleted" if self._deleted else ""
        return f"<{type(self).__name__} {id(self):#x}{state}>"


class WebGLBuffer(WebGLObject):
    __slots__ = ("_data", "_usage", "_kind", "_bound_once", "_max_index_cache")

    def __init__(self, ctx):
        super().__init__(ctx)
        self._data = np.zeros(0, dtype=np.uint8)   # the store: uint8, C pointer source
        self._usage = 0x88E4                         # STATIC_DRAW
        self._kind = None          # WebGL 2 §5.1 buffer type: None, "element", "other"
        self._bound_once = False   # isBuffer is False until the first bind
        self._max_index_cache = {}  # (type, offset, count, restart) -> max index, or -1

    def _set_data(self, data):
        self._data = data
        self._max_index_cache.clear()


class WebGLVertexArrayObject(WebGLObject):
    __slots__ = ("_state", "_bound_once")

    def __init__(self, ctx, state):
        super().__init__(ctx)
        self._state = state        # vertex.VertexArrayState
        self._bound_once = False


class WebGLShader(WebGLObject):
    __slots__ = ("_type", "_source", "_compiled", "_attached", "_gone")

    def __init__(self, ctx, shader_type):
        super().__init__(ctx)
        self._type = shader_type   # VERTEX_SHADER | FRAGMENT_SHADER
        self._source = ""
        self._compiled = None      # pygl.glsl.program.CompiledShader of the last compile
        self._attached = 0         # programs it is attached to
        self._gone = False         # deleted and no longer attached: the name is free


class WebGLProgram(WebGLObject):
    __slots__ = ("_shaders", "_bindings", "_link_status", "_link_log", "_exec",
                 "_link_count", "_validate_status", "_in_use", "_gone")

    def __init__(self, ctx):
        super().__init__(ctx)
        self._shaders = []         # attached WebGLShader, at most one per type
        self._bindings = {}        # bindAttribLocation: name -> index, for the next link
        self._link_status = False
        self._link_log = ""
        self._exec = None          # programs.Executable of the last successful link
        self._link_count = 0       # links attempted: stale uniform locations detect it
        self._validate_status = False
        self._in_use = False       # the context's current program
        self._gone = False         # deleted and no longer in use: the name is free


class WebGLUniformLocation:
    """A uniform (element) of one link of one program (WebGL 1.0 §5.8)."""
    __slots__ = ("_program", "_link_count", "_uniform", "_index")

    def __init__(self, program, link_count, uniform, index):
        self._program = program
        self._link_count = link_count
        self._uniform = uniform    # pygl.glsl.program.Uniform
        self._index = index        # array element the location names

    def __repr__(self):
        return f"<WebGLUniformLocation {self._uniform.name}[{self._index}]>"


class WebGLActiveInfo:
    """getActiveAttrib / getActiveUniform result."""
    __slots__ = ("name", "size", "type")

    def __init__(self, name, size, type):
        self.name = name
        self.size = size
        self.type = type

    def __repr__(self):
        return f"WebGLActiveInfo(name={self.name!r}, size={self.size}, type={self.type:#x})"


class WebGLShaderPrecisionFormat:
    __slots__ = ("rangeMin", "rangeMax", "precision")

    def __init__(self, rangeMin, rangeMax, precision):
        self.rangeMin = rangeMin
        self.rangeMax = rangeMax
        self.precision = precision

    def __repr__(self):
        return (f"WebGLShaderPrecisionFormat(rangeMin={self.rangeMin}, "
                f"rangeMax={self.rangeMax}, precision={self.precision})")
