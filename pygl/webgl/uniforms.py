"""uniform* setters and getUniform (ES 3.0 §2.12.6, WebGL 1.0 §5.14.10, WebGL 2.0
§3.7.8).

Type rules of ES 3.0 §2.12.6: the setter's component count and base type must match the
uniform's declared type (INVALID_OPERATION otherwise), except that a bool may be set by
the f, i and ui variants (0 is false, anything else true) and a sampler only by 1i/1iv
(with a unit below MAX_COMBINED_TEXTURE_IMAGE_UNITS, else INVALID_VALUE).  An array
upload starts at the location's element and stops at the end of the array; a count above
1 on a non-array is INVALID_OPERATION.  Values land as 32-bit words in the executable's
uniform array in the layout pygl/glsl/program.py's Uniform describes.
"""
import numpy as np

from .. import constants as GL
from . import args
from .buffers import source_range
from .objects import WebGLProgram, WebGLUniformLocation
from .state import plain_ints

# matrix type -> (columns, rows)
MATRIX_SHAPES = {GL.FLOAT_MAT2: (2, 2), GL.FLOAT_MAT3: (3, 3), GL.FLOAT_MAT4: (4, 4),
                 GL.FLOAT_MAT2x3: (2, 3), GL.FLOAT_MAT2x4: (2, 4), GL.FLOAT_MAT3x2: (3, 2),
                 GL.FLOAT_MAT3x4: (3, 4), GL.FLOAT_MAT4x2: (4, 2), GL.FLOAT_MAT4x3: (4, 3)}
_MATRIX_TYPES_1 = (GL.FLOAT_MAT2, GL.FLOAT_MAT3, GL.FLOAT_MAT4)
_KIND_BASE = {"f": "float", "i": "int", "ui": "uint"}


def _is_array(u):
    return u.name.endswith("]")


def _compatible(u, kind, n):
    """ES 3.0 §2.12.6: may uniform{n}{kind} set this uniform?"""
    if u.type in MATRIX_SHAPES:
        return False
    if u.base_type == "bool":
        return u.components == n
    if u.base_type == "sampler":
        return kind == "i" and n == 1
    return u.base_type == _KIND_BASE[kind] and u.components == n


def _words(kind, values, u):
    """float64 values -> the uint32 words the uniform stores."""
    if u.base_type == "bool":
        return (values != 0).astype(np.uint32)
    if kind == "f":
        return values.astype(np.float32).view(np.uint32)
    return args.js_to_uint32(values)


def _plain_floats(values):
    """Every value is a float or an int in [0, 2^31) (which float64 holds exactly):
    numpy's float32 array of them then holds args.float32 of each (one rounding
    either way), so the common call needs no conversion per value."""
    for v in values:
        t = type(v)
        if t is not float and (t is not int or not 0 <= v <= 0x7FFFFFFF):
            return False
    return True


def _src_values(values, what, src_offset, src_length, webgl2):
    v = args.number_list(values, what)
    if not webgl2:
        return v
    rng = source_range(v, 1, args.uint32(src_offset), args.uint32(src_length))
    return None if rng is None else v[rng[0]:rng[1]]


class UniformMixin:

    def _uniform_target(self, location):
        """(executable, uniform, element) for a setter's location, or None (a None
        location is silently ignored, WebGL 1.0 §5.14.10)."""
        if location is None:
            return None
        loc = args.obj(location, WebGLUniformLocation, "uniform location")
        program = self._current_program
        if (not self._owns(loc._program) or program is None or loc._program is not program
                or loc._link_count != program._link_count):
            self._error(GL.INVALID_OPERATION)
            return None
        return program._exec, loc._uniform, loc._index

    def _store(self, ex, u, index, words, comps):
        count = words.size // comps
        if count > 1 and not _is_array(u):
            return self._error(GL.INVALID_OPERATION)
        count = min(count, u.size - index)
        if count == 1:
            start = u.offset + index * u.stride
            ex.uniform_words[start:start + comps] = words[:comps]
            return
        rows = u.offset + (index + np.arange(count)) * u.stride
        ex.uniform_words[rows[:, None] + np.arange(comps)] = words[:count * comps].reshape(
            count, comps)

    def _uniform_set(self, location, kind, n, values):
        """Shared by uniform{n}{kind} and uniform{n}{kind}v; values: float64 array, or
        None for a (srcOffset, srcLength) outside the data."""
        target = self._uniform_target(location)
        if target is None:
            return
        ex, u, index = target
        if values is None or values.size == 0 or values.size % n:
            return self._error(GL.INVALID_VALUE)
        if not _compatible(u, kind, n):
            return self._error(GL.INVALID_OPERATION)
        if u.base_type == "sampler":
            units = self._limits[GL.MAX_COMBINED_TEXTURE_IMAGE_UNITS]
            if np.any((values < 0) | (values >= units)):
                return self._error(GL.INVALID_VALUE)
        self._store(ex, u, index, _words(kind, values, u), n)

    def _uniform_matrix(self, location, cols, rows, transpose, values, src_offset,
                        src_length):
        what = f"uniformMatrix{cols}x{rows}fv"
        v = _src_values(values, what, src_offset, src_length, self._webgl2)
        transpose = args.boolean(transpose)
        target = self._uniform_target(location)
        if target is None:
            return
        if v is None:
            return self._error(GL.INVALID_VALUE)
        if transpose and not self._webgl2:       # WebGL 1.0 §5.14.10: must be false
            return self._error(GL.INVALID_VALUE)
        ex, u, index = target
        size = cols * rows
        if v.size == 0 or v.size % size:
            return self._error(GL.INVALID_VALUE)
        if MATRIX_SHAPES.get(u.type) != (cols, rows):
            return self._error(GL.INVALID_OPERATION)
        m = v.astype(np.float32)
        if transpose:     # given row by row: store column-major
            m = m.reshape(-1, rows, cols).transpose(0, 2, 1).reshape(-1)
        self._store(ex, u, index, np.ascontiguousarray(m).view(np.uint32), size)

    def getUniform(self, program, location):
        program = args.obj(program, WebGLProgram, "getUniform", nullable=False)
        loc = args.obj(location, WebGLUniformLocation, "getUniform", nullable=False)
        if not self._check_program_or_shader(program):
            return None
        if not program._link_status or loc._program is not program or \
                loc._link_count != program._link_count:
            return self._error(GL.INVALID_OPERATION)
        u = loc._uniform
        start = u.offset + loc._index * u.stride
        words = program._exec.uniform_words[start:start + u.components].copy()
        return _uniform_value(u, words)


def _uniform_value(u, words):
    """The WebGL type getUniform returns for this uniform's words."""
    scalar = u.components == 1 and u.type not in MATRIX_SHAPES
    if u.base_type == "bool":
        vals = [bool(w) for w in words]
        return vals[0] if scalar else vals
    if u.base_type in ("int", "sampler"):
        a = words.view(np.int32)
    elif u.base_type == "uint":
        a = words
    else:
        a = words.view(np.float32)
    if scalar:
        return float(a[0]) if a.dtype == np.float32 else int(a[0])
    return a


def _make_scalar(kind, n):
    conv = args.float32 if kind == "f" else (args.int32 if kind == "i" else args.uint32)
    plain = _plain_floats if kind == "f" else plain_ints
    # the values' type before they become float64: float32 rounds a float as
    # args.float32 does
    rounding = np.float32 if kind == "f" else np.float64

    def setter(self, location, *values):
        if len(values) != n:
            raise TypeError(f"uniform{n}{kind}: expected {n} values, got {len(values)}")
        if not plain(values):      # the common call needs no conversion per value
            values = [conv(v) for v in values]
        self._uniform_set(location, kind, n,
                          np.array(values, dtype=rounding).astype(np.float64))
    setter.__name__ = setter.__qualname__ = f"uniform{n}{kind}"
    setter.__doc__ = f"uniform{n}{kind}(location, {', '.join('xyzw'[:n])})"
    return setter


def _make_vector(kind, n):
    def setter(self, location, data, srcOffset=0, srcLength=0):
        v = _src_values(data, f"uniform{n}{kind}v", srcOffset, srcLength, self._webgl2)
        self._uniform_set(location, kind, n, v)
    setter.__name__ = setter.__qualname__ = f"uniform{n}{kind}v"
    setter.__doc__ = f"uniform{n}{kind}v(location, data[, srcOffset[, srcLength]])"
    return setter


def _make_matrix(cols, rows):
    name = f"uniformMatrix{cols}fv" if cols == rows else f"uniformMatrix{cols}x{rows}fv"

    def setter(self, location, transpose, data, srcOffset=0, srcLength=0):
        self._uniform_matrix(location, cols, rows, transpose, data, srcOffset, srcLength)
    setter.__name__ = setter.__qualname__ = name
    setter.__doc__ = f"{name}(location, transpose, data[, srcOffset[, srcLength]])"
    return setter


def _install(cls, kinds, matrices):
    for kind in kinds:
        for n in range(1, 5):
            setattr(cls, f"uniform{n}{kind}", _make_scalar(kind, n))
            setattr(cls, f"uniform{n}{kind}v", _make_vector(kind, n))
    for t in matrices:
        cols, rows = MATRIX_SHAPES[t]
        setter = _make_matrix(cols, rows)
        setattr(cls, setter.__name__, setter)


class Uniform2Mixin:
    """WebGL 2 only: the ui setters and the non-square matrices."""


_install(UniformMixin, ("f", "i"), _MATRIX_TYPES_1)
_install(Uniform2Mixin, ("ui",), [t for t in MATRIX_SHAPES if t not in _MATRIX_TYPES_1])
