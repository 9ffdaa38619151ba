"""Buffer objects (ES 3.0 §2.9, WebGL 1.0 §5.14.5, WebGL 2.0 §3.7.3 and §5.1).

A buffer's store is a numpy uint8 array: the C core reads it in place.  WebGL adds the
buffer type rule: a buffer first bound to ELEMENT_ARRAY_BUFFER can never be bound to a
target for other data, and the reverse (COPY_READ/COPY_WRITE_BUFFER accept both), so
index data can be validated once on the CPU side.
"""
import numpy as np

from .. import constants as GL
from . import args
from .objects import WebGLBuffer

TARGETS_1 = frozenset((GL.ARRAY_BUFFER, GL.ELEMENT_ARRAY_BUFFER))
TARGETS_2 = TARGETS_1 | {GL.COPY_READ_BUFFER, GL.COPY_WRITE_BUFFER, GL.PIXEL_PACK_BUFFER,
                         GL.PIXEL_UNPACK_BUFFER, GL.TRANSFORM_FEEDBACK_BUFFER,
                         GL.UNIFORM_BUFFER}
USAGES_1 = frozenset((GL.STREAM_DRAW, GL.STATIC_DRAW, GL.DYNAMIC_DRAW))
USAGES_2 = USAGES_1 | {GL.STREAM_READ, GL.STREAM_COPY, GL.STATIC_READ, GL.STATIC_COPY,
                       GL.DYNAMIC_READ, GL.DYNAMIC_COPY}
_COPY_TARGETS = frozenset((GL.COPY_READ_BUFFER, GL.COPY_WRITE_BUFFER))

# Indexed binding points (ES 3.0 §2.9.1): target -> (how many: MAX_UNIFORM_BUFFER_BINDINGS
# or MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS, the offset alignment bindBufferRange
# requires).  16 bytes is what Mesa llvmpipe reports for UNIFORM_BUFFER_OFFSET_ALIGNMENT;
# webgl/context.py reports these numbers.
INDEXED_TARGETS = {GL.UNIFORM_BUFFER: (24, 16), GL.TRANSFORM_FEEDBACK_BUFFER: (4, 4)}
_INDEXED_PARAMS = {
    GL.UNIFORM_BUFFER_BINDING: (GL.UNIFORM_BUFFER, 0),
    GL.UNIFORM_BUFFER_START: (GL.UNIFORM_BUFFER, 1),
    GL.UNIFORM_BUFFER_SIZE: (GL.UNIFORM_BUFFER, 2),
    GL.TRANSFORM_FEEDBACK_BUFFER_BINDING: (GL.TRANSFORM_FEEDBACK_BUFFER, 0),
    GL.TRANSFORM_FEEDBACK_BUFFER_START: (GL.TRANSFORM_FEEDBACK_BUFFER, 1),
    GL.TRANSFORM_FEEDBACK_BUFFER_SIZE: (GL.TRANSFORM_FEEDBACK_BUFFER, 2),
}
_UNBOUND = (None, 0, 0)


def indexed_bindings(webgl2):
    """The initial indexed binding state: target -> [(buffer, offset, size)], size 0
    for a bindBufferBase binding (the whole buffer, whatever its size at use)."""
    return {t: [_UNBOUND] * n for t, (n, _) in INDEXED_TARGETS.items()} if webgl2 else {}


def bound_range(binding):
    """(buffer, start, bytes available) of an indexed binding, as a draw uses it: a
    range past the end of the buffer's store is cut to the store (ES 3.0 §2.9.1)."""
    buffer, offset, size = binding
    if buffer is None:
        return None, 0, 0
    total = buffer._data.size
    avail = total - offset if size == 0 else min(size, total - offset)
    return buffer, offset, max(avail, 0)


# The documented memory budget of one buffer: a larger store is OUT_OF_MEMORY (as
# browsers refuse stores past ~2 GiB) rather than a Python MemoryError.
MAX_BUFFER_BYTES = 1 << 31


def source_range(view, elem, src_offset, length):
    """The byte slice [start, stop) of a WebGL 2 (srcOffset, length) pair counted in
    elements of the view (length 0 = to the end), or None when out of range."""
    n = view.size // elem
    if src_offset < 0 or length < 0 or src_offset > n:
        return None
    if length == 0:
        length = n - src_offset
    if src_offset + length > n:
        return None
    return src_offset * elem, (src_offset + length) * elem


class BufferMixin:
    """createBuffer ... getBufferParameter, plus the WebGL 2 copy and readback."""

    def _buffer_targets(self):
        return TARGETS_2 if self._webgl2 else TARGETS_1

    def _bound_buffer(self, target):
        if target == GL.ELEMENT_ARRAY_BUFFER:
            return self._vao.element_buffer
        return self._buffer_bindings.get(target)

    def createBuffer(self):
        return WebGLBuffer(self)

    def isBuffer(self, buffer):
        buffer = args.obj(buffer, WebGLBuffer, "isBuffer")
        return (buffer is not None and self._owns(buffer) and not buffer._deleted
                and buffer._bound_once)

    def bindBuffer(self, target, buffer):
        target = args.uint32(target)
        buffer = args.obj(buffer, WebGLBuffer, "bindBuffer")
        if target not in self._buffer_targets():
            return self._error(GL.INVALID_ENUM)
        if buffer is not None:
            if not self._check_bindable(buffer):
                return
            kind = "element" if target == GL.ELEMENT_ARRAY_BUFFER else "other"
            if buffer._kind is not None and buffer._kind != kind and \
                    target not in _COPY_TARGETS:
                return self._error(GL.INVALID_OPERATION)
            if buffer._kind is None:
                buffer._kind = kind
            buffer._bound_once = True
        if target == GL.ELEMENT_ARRAY_BUFFER:
            self._vao.element_buffer = buffer
        else:
            self._buffer_bindings[target] = buffer

    def deleteBuffer(self, buffer):
        buffer = args.obj(buffer, WebGLBuffer, "deleteBuffer")
        if buffer is None or not self._check_owned(buffer) or buffer._deleted:
            return
        buffer._deleted = True
        # ES 3.0 §2.9.1: deleting unbinds it from the context's binding points and the
        # currently bound VAO; other VAOs keep their reference (and the data).
        for target, b in list(self._buffer_bindings.items()):
            if b is buffer:
                self._buffer_bindings[target] = None
        for points in self._indexed_buffers.values():
            for i, b in enumerate(points):
                if b[0] is buffer:
                    points[i] = _UNBOUND
        self._vao.detach_buffer(buffer)

    def _target_buffer(self, target):
        """The buffer bound to a validated-enum target, or None after the error."""
        if target not in self._buffer_targets():
            self._error(GL.INVALID_ENUM)
            return None
        buffer = self._bound_buffer(target)
        if buffer is None:
            self._error(GL.INVALID_OPERATION)
        return buffer

    def bufferData(self, target, data, usage, srcOffset=0, length=0):
        target, usage = args.uint32(target), args.uint32(usage)
        if data is None:
            return self._error(GL.INVALID_VALUE)
        if isinstance(data, (int, float, np.integer, np.floating)) and \
                not isinstance(data, bool):
            size = args.int64(data, "bufferData size")
            view = None
        else:
            view, elem = args.view_bytes(data, "bufferData")
            if self._webgl2:
                rng = source_range(view, elem, args.uint32(srcOffset),
                                   args.uint32(length))
                if rng is None:
                    return self._error(GL.INVALID_VALUE)
                view = view[rng[0]:rng[1]]
            size = view.size
        buffer = self._target_buffer(target)
        if buffer is None:
            return
        if usage not in (USAGES_2 if self._webgl2 else USAGES_1):
            return self._error(GL.INVALID_ENUM)
        if size < 0:
            return self._error(GL.INVALID_VALUE)
        if size > MAX_BUFFER_BYTES:
            return self._error(GL.OUT_OF_MEMORY)
        try:
            store = np.zeros(size, dtype=np.uint8) if view is None else view.copy()
        except MemoryError:
            return self._error(GL.OUT_OF_MEMORY)
        buffer._set_data(store)
        buffer._usage = usage

    def bufferSubData(self, target, dstByteOffset, srcData, srcOffset=0, length=0):
        target = args.uint32(target)
        offset = args.int64(dstByteOffset)
        if srcData is None:
            raise TypeError("bufferSubData: srcData must be a buffer source, not None")
        view, elem = args.view_bytes(srcData, "bufferSubData")
        if self._webgl2:
            rng = source_range(view, elem, args.uint32(srcOffset), args.uint32(length))
            if rng is None:
                return self._error(GL.INVALID_VALUE)
            view = view[rng[0]:rng[1]]
        buffer = self._target_buffer(target)
        if buffer is None:
            return
        if offset < 0 or offset + view.size > buffer._data.size:
            return self._error(GL.INVALID_VALUE)
        if view.size:
            buffer._data[offset:offset + view.size] = view
            buffer._max_index_cache.clear()

    def getBufferParameter(self, target, pname):
        target, pname = args.uint32(target), args.uint32(pname)
        if target not in self._buffer_targets():
            return self._error(GL.INVALID_ENUM)
        if pname not in (GL.BUFFER_SIZE, GL.BUFFER_USAGE):
            return self._error(GL.INVALID_ENUM)
        buffer = self._bound_buffer(target)
        if buffer is None:
            return self._error(GL.INVALID_OPERATION)
        return int(buffer._data.size) if pname == GL.BUFFER_SIZE else buffer._usage


class Buffer2Mixin:
    """WebGL 2 only: indexed bindings, copyBufferSubData, getBufferSubData."""

    def _bind_indexed(self, target, index, buffer, offset, size, what):
        """bindBufferBase / bindBufferRange (ES 3.0 §2.9.1, WebGL 2.0 §5.1): binds the
        indexed point and the generic target."""
        target, index = args.uint32(target), args.uint32(index)
        buffer = args.obj(buffer, WebGLBuffer, what)
        if target not in INDEXED_TARGETS:
            return self._error(GL.INVALID_ENUM)
        count, align = INDEXED_TARGETS[target]
        if index >= count:
            return self._error(GL.INVALID_VALUE)
        if buffer is not None:
            if not self._check_bindable(buffer):
                return
            if buffer._kind == "element":    # WebGL 2.0 §5.1: index data stays apart
                return self._error(GL.INVALID_OPERATION)
            if size is not None and (size <= 0 or offset < 0 or offset % align or
                                     (target == GL.TRANSFORM_FEEDBACK_BUFFER and size % 4)):
                return self._error(GL.INVALID_VALUE)
            buffer._kind, buffer._bound_once = "other", True
        binding = _UNBOUND if buffer is None else (buffer, offset or 0, size or 0)
        self._indexed_buffers[target][index] = binding
        self._buffer_bindings[target] = buffer

    def bindBufferBase(self, target, index, buffer):
        self._bind_indexed(target, index, buffer, None, None, "bindBufferBase")

    def bindBufferRange(self, target, index, buffer, offset, size):
        self._bind_indexed(target, index, buffer, args.int64(offset), args.int64(size),
                           "bindBufferRange")

    def getIndexedParameter(self, target, index):
        target, index = args.uint32(target), args.uint32(index)
        if target not in _INDEXED_PARAMS:
            return self._error(GL.INVALID_ENUM)
        points, field = _INDEXED_PARAMS[target]
        if index >= len(self._indexed_buffers[points]):
            return self._error(GL.INVALID_VALUE)
        return self._indexed_buffers[points][index][field]

    def copyBufferSubData(self, readTarget, writeTarget, readOffset, writeOffset, size):
        rt, wt = args.uint32(readTarget), args.uint32(writeTarget)
        ro, wo, n = args.int64(readOffset), args.int64(writeOffset), args.int64(size)
        if rt not in TARGETS_2 or wt not in TARGETS_2:
            return self._error(GL.INVALID_ENUM)
        src, dst = self._bound_buffer(rt), self._bound_buffer(wt)
        if src is None or dst is None:
            return self._error(GL.INVALID_OPERATION)
        if ro < 0 or wo < 0 or n < 0 or ro + n > src._data.size or wo + n > dst._data.size:
            return self._error(GL.INVALID_VALUE)
        if src is dst and ro < wo + n and wo < ro + n:   # ES 3.0 §2.9.5: overlap
            return self._error(GL.INVALID_VALUE)
        # WebGL 2.0 §5.1: element data may not be copied into other data or back.
        if src._kind != dst._kind and None not in (src._kind, dst._kind):
            return self._error(GL.INVALID_OPERATION)
        if n:
            dst._data[wo:wo + n] = src._data[ro:ro + n]
            dst._max_index_cache.clear()

    def getBufferSubData(self, target, srcByteOffset, dstBuffer, dstOffset=0, length=0):
        target = args.uint32(target)
        offset = args.int64(srcByteOffset)
        if dstBuffer is None:
            raise TypeError("getBufferSubData: dstBuffer must be an ArrayBufferView")
        view, elem = args.view_bytes(dstBuffer, "getBufferSubData", writable=True)
        rng = source_range(view, elem, args.uint32(dstOffset), args.uint32(length))
        buffer = self._target_buffer(target)
        if buffer is None:
            return
        if rng is None or offset < 0:
            return self._error(GL.INVALID_VALUE)
        start, stop = rng
        if offset + (stop - start) > buffer._data.size:
            return self._error(GL.INVALID_VALUE)
        view[start:stop] = buffer._data[offset:offset + stop - start]
