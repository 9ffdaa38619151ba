"""The reference context's shaders, programs, uniform blocks and uniforms: GLSL ES
sources get their `#version 100` line (see reference.py's docstring), uniform types are
recorded at link time for getUniform, and the uniform* methods are generated from the
WebGL 2 IDL."""
from __future__ import annotations

import re

import numpy as np

from . import gles3
from .reference_gl import _buf, _ffi
from .reference_objects import (WebGLActiveInfo, WebGLProgram, WebGLShader,
                                WebGLShaderPrecisionFormat, WebGLUniformLocation)

E = gles3.ENUMS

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

_VERSION_RE = re.compile(r"\A(?:\s|//[^\n]*\n|/\*.*?\*/)*#\s*version\b", re.S)


def _es_source(src):
    """WebGL's GLSL ES source as desktop Mesa must see it: a missing #version is 1.00.
    The "#line 1" after the added line gives the source its own line numbers back
    (__LINE__, info logs; Mesa numbers the line after "#line N" as N)."""
    return src if _VERSION_RE.match(src) else "#version 100\n#line 1\n" + src


class ProgramMixin:
    """Shaders, programs and uniforms: the context provides _f, _objects, _n and
    _webgl_error."""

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


def _add_uniform_methods():
    """uniform[1234][f|i|ui][v] and uniformMatrix[234](x[234])fv, as the WebGL 2 IDL."""
    cls = ProgramMixin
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
