"""Vertex attributes and vertex array objects (ES 3.0 §2.8-2.10, WebGL 1.0 §6.4-6.6).

Array state (pointer, enable, divisor, element buffer) lives in a VertexArrayState: the
default one, or the bound WebGLVertexArrayObject's.  Current (constant) attribute values
are context state; each remembers whether it was last set as float, int or uint, which
WebGL 2 checks against the shader's attribute type at draw time.
"""
import numpy as np

from .. import constants as GL
from . import args
from .objects import WebGLVertexArrayObject

MAX_VERTEX_ATTRIBS = 16
MAX_STRIDE = 255          # WebGL 1.0 §6.6

TYPE_SIZES = {GL.BYTE: 1, GL.UNSIGNED_BYTE: 1, GL.SHORT: 2, GL.UNSIGNED_SHORT: 2,
              GL.INT: 4, GL.UNSIGNED_INT: 4, GL.FLOAT: 4, GL.HALF_FLOAT: 2,
              GL.INT_2_10_10_10_REV: 4, GL.UNSIGNED_INT_2_10_10_10_REV: 4}
POINTER_TYPES_1 = frozenset((GL.BYTE, GL.UNSIGNED_BYTE, GL.SHORT, GL.UNSIGNED_SHORT,
                             GL.FLOAT))
POINTER_TYPES_2 = frozenset(TYPE_SIZES)
INTEGER_TYPES = frozenset((GL.BYTE, GL.UNSIGNED_BYTE, GL.SHORT, GL.UNSIGNED_SHORT, GL.INT,
                           GL.UNSIGNED_INT))
PACKED_TYPES = frozenset((GL.INT_2_10_10_10_REV, GL.UNSIGNED_INT_2_10_10_10_REV))
_SIGNED = frozenset((GL.BYTE, GL.SHORT, GL.INT))


class AttribState:
    """One generic attribute's array state (ES 3.0 table 6.4)."""
    __slots__ = ("enabled", "size", "type", "normalized", "integer", "stride", "offset",
                 "divisor", "buffer")

    def __init__(self):
        self.enabled = False
        self.size = 4
        self.type = GL.FLOAT
        self.normalized = False
        self.integer = False
        self.stride = 0           # as specified (getVertexAttrib reports it)
        self.offset = 0
        self.divisor = 0
        self.buffer = None

    def element_bytes(self):
        return 4 if self.type in PACKED_TYPES else self.size * TYPE_SIZES[self.type]

    def effective_stride(self):
        return self.stride or self.element_bytes()

    def base_type(self):
        """"float" | "int" | "uint": what the fetched words are."""
        if not self.integer:
            return "float"
        return "int" if self.type in _SIGNED else "uint"


class VertexArrayState:
    def __init__(self):
        self.attribs = [AttribState() for _ in range(MAX_VERTEX_ATTRIBS)]
        self.element_buffer = None
        # Bumped by every change to self.attribs (only this file writes them): draw.py's
        # DrawSetup is reused while it is unchanged.  The element buffer is read per draw.
        self.version = 0

    def detach_buffer(self, buffer):
        if self.element_buffer is buffer:
            self.element_buffer = None
        for a in self.attribs:
            if a.buffer is buffer:
                a.buffer = None
        self.version += 1


class CurrentAttrib:
    """A current generic attribute value: 4 words of bits and their base type."""
    __slots__ = ("words", "base")

    def __init__(self):
        self.words = np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32).view(np.uint32)
        self.base = "float"


class VertexMixin:
    """The WebGL 1 vertex attribute calls."""

    # bumped by every current-value change (draw.py's DrawSetup holds while unchanged)
    _current_attribs_version = 0

    def _attrib_index(self, index):
        index = args.uint32(index)
        if index >= MAX_VERTEX_ATTRIBS:
            self._error(GL.INVALID_VALUE)
            return None
        return index

    def enableVertexAttribArray(self, index):
        index = self._attrib_index(index)
        if index is not None:
            self._vao.attribs[index].enabled = True
            self._vao.version += 1

    def disableVertexAttribArray(self, index):
        index = self._attrib_index(index)
        if index is not None:
            self._vao.attribs[index].enabled = False
            self._vao.version += 1

    def vertexAttribPointer(self, index, size, type, normalized, stride, offset):
        self._attrib_pointer(index, size, type, args.boolean(normalized), stride, offset,
                             integer=False)

    def _attrib_pointer(self, index, size, type, normalized, stride, offset, integer):
        index, size, type = args.uint32(index), args.int32(size), args.uint32(type)
        stride, offset = args.int32(stride), args.int64(offset)
        if integer:
            allowed = INTEGER_TYPES
        else:
            allowed = POINTER_TYPES_2 if self._webgl2 else POINTER_TYPES_1
        if type not in allowed:
            return self._error(GL.INVALID_ENUM)
        if index >= MAX_VERTEX_ATTRIBS or not 1 <= size <= 4:
            return self._error(GL.INVALID_VALUE)
        if stride < 0 or stride > MAX_STRIDE or offset < 0:
            return self._error(GL.INVALID_VALUE)
        if type in PACKED_TYPES and size != 4:     # ES 3.0 §2.9
            return self._error(GL.INVALID_OPERATION)
        tsize = TYPE_SIZES[type]
        # WebGL 1.0 §6.4: offset and stride must be multiples of the type's size.
        if offset % tsize or stride % tsize:
            return self._error(GL.INVALID_OPERATION)
        buffer = self._buffer_bindings.get(GL.ARRAY_BUFFER)
        if buffer is None and offset != 0:       # WebGL 1.0 §6.5
            return self._error(GL.INVALID_OPERATION)
        a = self._vao.attribs[index]
        a.size, a.type, a.normalized, a.integer = size, type, normalized, integer
        a.stride, a.offset, a.buffer = stride, offset, buffer
        self._vao.version += 1

    def _set_current(self, index, values, dtype, base):
        index = self._attrib_index(index)
        if index is None:
            return
        cur = self._current_attribs[index]
        cur.words = np.array(values, dtype=dtype).view(np.uint32)
        cur.base = base
        self._current_attribs_version += 1

    def _float_values(self, n, values):
        return [args.float32(v) for v in values] + [0.0, 0.0, 1.0][n - 1:]

    def vertexAttrib1f(self, index, x):
        self._set_current(index, self._float_values(1, (x,)), np.float32, "float")

    def vertexAttrib2f(self, index, x, y):
        self._set_current(index, self._float_values(2, (x, y)), np.float32, "float")

    def vertexAttrib3f(self, index, x, y, z):
        self._set_current(index, self._float_values(3, (x, y, z)), np.float32, "float")

    def vertexAttrib4f(self, index, x, y, z, w):
        self._set_current(index, self._float_values(4, (x, y, z, w)), np.float32, "float")

    def _attrib_fv(self, n, index, values):
        v = args.number_list(values, f"vertexAttrib{n}fv")
        if v.size < n:          # WebGL 1.0 §5.14.10: too short is INVALID_VALUE
            return self._error(GL.INVALID_VALUE)
        vals = list(v[:n].astype(np.float32).astype(np.float64))
        self._set_current(index, vals + [0.0, 0.0, 1.0][n - 1:], np.float32, "float")

    def vertexAttrib1fv(self, index, values):
        self._attrib_fv(1, index, values)

    def vertexAttrib2fv(self, index, values):
        self._attrib_fv(2, index, values)

    def vertexAttrib3fv(self, index, values):
        self._attrib_fv(3, index, values)

    def vertexAttrib4fv(self, index, values):
        self._attrib_fv(4, index, values)

    def getVertexAttrib(self, index, pname):
        index, pname = args.uint32(index), args.uint32(pname)
        if index >= MAX_VERTEX_ATTRIBS:
            return self._error(GL.INVALID_VALUE)
        a = self._vao.attribs[index]
        if pname == GL.CURRENT_VERTEX_ATTRIB:
            cur = self._current_attribs[index]
            dt = {"float": np.float32, "int": np.int32, "uint": np.uint32}[cur.base]
            return cur.words.view(dt).copy()
        table = {
            GL.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: lambda: a.buffer,
            GL.VERTEX_ATTRIB_ARRAY_ENABLED: lambda: a.enabled,
            GL.VERTEX_ATTRIB_ARRAY_SIZE: lambda: a.size,
            GL.VERTEX_ATTRIB_ARRAY_STRIDE: lambda: a.stride,
            GL.VERTEX_ATTRIB_ARRAY_TYPE: lambda: a.type,
            GL.VERTEX_ATTRIB_ARRAY_NORMALIZED: lambda: a.normalized,
        }
        if self._webgl2:
            table[GL.VERTEX_ATTRIB_ARRAY_INTEGER] = lambda: a.integer
        # = VERTEX_ATTRIB_ARRAY_DIVISOR_ANGLE; ANGLE_instanced_arrays is core in WebGL 2
        if self._extension_enabled("ANGLE_instanced_arrays"):
            table[GL.VERTEX_ATTRIB_ARRAY_DIVISOR] = lambda: a.divisor
        if pname not in table:
            return self._error(GL.INVALID_ENUM)
        return table[pname]()

    def getVertexAttribOffset(self, index, pname):
        index, pname = args.uint32(index), args.uint32(pname)
        if index >= MAX_VERTEX_ATTRIBS:
            self._error(GL.INVALID_VALUE)
            return 0
        if pname != GL.VERTEX_ATTRIB_ARRAY_POINTER:
            self._error(GL.INVALID_ENUM)
            return 0
        return self._vao.attribs[index].offset


class Vertex2Mixin:
    """WebGL 2 only: integer attributes, divisors, vertex array objects."""

    def vertexAttribIPointer(self, index, size, type, stride, offset):
        self._attrib_pointer(index, size, type, False, stride, offset, integer=True)

    def vertexAttribI4i(self, index, x, y, z, w):
        self._set_current(index, [args.int32(v) for v in (x, y, z, w)], np.int32, "int")

    def vertexAttribI4ui(self, index, x, y, z, w):
        self._set_current(index, [args.uint32(v) for v in (x, y, z, w)], np.uint32,
                          "uint")

    def _attrib_i4v(self, index, values, base):
        v = args.number_list(values, "vertexAttribI4" + ("iv" if base == "int" else "uiv"))
        if v.size < 4:
            return self._error(GL.INVALID_VALUE)
        words = args.js_to_int32(v[:4])
        dtype = np.int32 if base == "int" else np.uint32
        self._set_current(index, words.view(dtype), dtype, base)

    def vertexAttribI4iv(self, index, values):
        self._attrib_i4v(index, values, "int")

    def vertexAttribI4uiv(self, index, values):
        self._attrib_i4v(index, values, "uint")

    def vertexAttribDivisor(self, index, divisor):
        index = self._attrib_index(index)
        divisor = args.uint32(divisor)
        if index is not None:
            self._vao.attribs[index].divisor = divisor
            self._vao.version += 1

    def createVertexArray(self):
        return WebGLVertexArrayObject(self, VertexArrayState())

    def isVertexArray(self, vertexArray):
        v = args.obj(vertexArray, WebGLVertexArrayObject, "isVertexArray")
        return v is not None and self._owns(v) and not v._deleted and v._bound_once

    def bindVertexArray(self, array):
        v = args.obj(array, WebGLVertexArrayObject, "bindVertexArray")
        if v is not None and not self._check_bindable(v):
            return
        if v is not None:
            v._bound_once = True
        self._vao_object = v
        self._vao = v._state if v is not None else self._default_vao

    def deleteVertexArray(self, vertexArray):
        v = args.obj(vertexArray, WebGLVertexArrayObject, "deleteVertexArray")
        if v is None or not self._check_owned(v) or v._deleted:
            return
        v._deleted = True
        if self._vao_object is v:     # ES 3.0 §2.10: deleting the bound VAO binds 0
            self._vao_object = None
            self._vao = self._default_vao
