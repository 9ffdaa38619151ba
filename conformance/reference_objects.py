"""The reference's WebGL object wrappers, their kind -> glGen* / glDelete* table, and the
context's create / delete / is / bind calls on them (one table per context: a
WebGL object names a GL object of this context only)."""
from __future__ import annotations

from .reference_gl import _ffi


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


class ObjectsMixin:
    """createX / deleteX / isX / bindX: the context provides _f, _objects, _gen_name
    and _default_vao."""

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
