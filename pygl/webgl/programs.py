"""Shaders, programs, attribute and uniform locations, active info (ES 3.0 §2.11-2.12,
WebGL 1.0 §5.14.9 and §6.2-6.3, WebGL 2.0 §5.x).

compileShader runs pygl.glsl.compile_shader; linkProgram runs pygl.glsl.link_program
with the bindAttribLocation map and, on success, builds an Executable: the
LinkedProgram plus its uniform words (a numpy uint32 array the C core reads in place).
Lifetime follows ES: a deleted shader lives while attached, a deleted program while in
use; once gone, passing it is INVALID_VALUE (ES 3.0 §2.11.1: not a name of a shader or
program object).  A failed relink of the program in use keeps the old executable
running until useProgram changes it (ES 3.0 §2.11.3).
"""
import re

import numpy as np

from .. import constants as GL
from . import args
from .objects import (WebGLActiveInfo, WebGLProgram, WebGLShader,
                      WebGLShaderPrecisionFormat, WebGLUniformLocation)

_STAGES = {GL.VERTEX_SHADER: "vertex", GL.FRAGMENT_SHADER: "fragment"}
# WebGL 1.0 §6.21 / WebGL 2.0 §5.? : identifier length limits for the location calls.
MAX_NAME_LENGTH_1 = 256
MAX_NAME_LENGTH_2 = 1024
# The GLSL ES source character set (GLSL ES 3.00 §3.1) without the control characters:
# other characters in a name passed to the location calls are INVALID_VALUE.
_GLSL_CHARS = re.compile(r"^[A-Za-z0-9_.+\-/*%<>\[\](){}^|&~=!:;,? \t\n\v\f\r#]*$")
_ELEMENT = re.compile(r"^(.*)\[(0|[1-9][0-9]*)\]$")
_RESERVED_PREFIXES = ("gl_", "webgl_", "_webgl_")

# getShaderPrecisionFormat (rangeMin, rangeMax, precision): highp is IEEE float32 and
# int32, which the VM computes every precision in.  lowp and mediump report what Mesa
# llvmpipe reports for them (fp16 and int16, queried through conformance/reference.py),
# above the minimums of GLSL ES 3.00 §4.5.1.
_PRECISION = {GL.LOW_FLOAT: (15, 15, 10), GL.MEDIUM_FLOAT: (15, 15, 10),
              GL.HIGH_FLOAT: (127, 127, 23), GL.LOW_INT: (15, 14, 0),
              GL.MEDIUM_INT: (15, 14, 0), GL.HIGH_INT: (31, 30, 0)}


class Executable:
    """One successful link: what a draw runs and what uniforms write into."""

    def __init__(self, linked):
        self.linked = linked
        self.uniform_words = np.zeros(max(linked.uniform_words, 1), dtype=np.uint32)
        # block members have no location (ES 3.0 §2.12.6): only the default block's
        self.uniforms = {u.name: u for u in linked.uniforms if u.block_index < 0}
        self.attributes = {a.name: a for a in linked.attributes}
        self.draw_cache = None        # draw.py's per-executable C pieces
        self.setups = {}              # draw.py's DrawSetups: framebuffer -> the last
        self.sampler_slots = None     # textures.py _sampler_bindings' per-link table
        self.texture_table = None     # textures.py _fill_textures' last table
        # uniformBlockBinding state: every link resets the bindings to 0 (ES 3.0
        # §2.12.6.3: the initial binding of every block)
        self.block_bindings = [0] * len(linked.uniform_blocks)

    def find_uniform(self, name):
        """(Uniform, element index) for a getUniformLocation name, or None.
        "arr" and "arr[0]" name element 0 of an array, "arr[i]" element i."""
        u = self.uniforms.get(name)
        if u is not None:
            return u, 0
        m = _ELEMENT.match(name)
        if m is None:
            u = self.uniforms.get(name + "[0]")
            return (u, 0) if u is not None else None
        u = self.uniforms.get(m.group(1) + "[0]")
        index = int(m.group(2))
        if u is None or index >= u.size:
            return None
        return u, index


def _failed_link(log):
    from ..glsl.program import LinkedProgram
    return LinkedProgram(ok=False, info_log=log)


class ProgramMixin:
    """Shader and program objects, locations and reflection."""

    # --------------------------------------------------------------- checking --
    def _check_shader(self, shader, what):
        shader = args.obj(shader, WebGLShader, what, nullable=False)
        return shader if self._check_program_or_shader(shader) else None

    def _check_program(self, program, what):
        program = args.obj(program, WebGLProgram, what, nullable=False)
        return program if self._check_program_or_shader(program) else None

    def _check_name(self, name, what):
        """Validates a name for the location calls: True when it may be looked up."""
        name = args.string(name, what)
        limit = MAX_NAME_LENGTH_2 if self._webgl2 else MAX_NAME_LENGTH_1
        if len(name) > limit or not _GLSL_CHARS.match(name):
            self._error(GL.INVALID_VALUE)
            return False
        return True

    # ---------------------------------------------------------------- shaders --
    def createShader(self, type):
        type = args.uint32(type)
        if type not in _STAGES:
            return self._error(GL.INVALID_ENUM)
        return WebGLShader(self, type)

    def isShader(self, shader):
        shader = args.obj(shader, WebGLShader, "isShader")
        return shader is not None and self._owns(shader) and not shader._gone

    def deleteShader(self, shader):
        shader = args.obj(shader, WebGLShader, "deleteShader")
        if shader is None or shader._deleted or not self._check_owned(shader):
            return
        shader._deleted = True
        shader._gone = shader._attached == 0

    def shaderSource(self, shader, source):
        shader = self._check_shader(shader, "shaderSource")
        source = args.string(source, "shaderSource")
        if shader is not None:
            shader._source = source

    def getShaderSource(self, shader):
        shader = self._check_shader(shader, "getShaderSource")
        return None if shader is None else shader._source

    def compileShader(self, shader):
        shader = self._check_shader(shader, "compileShader")
        if shader is None:
            return
        from ..glsl import compile_shader
        from ..glsl.program import CompiledShader
        stage = _STAGES[shader._type]
        result = compile_shader(shader._source, stage, 2 if self._webgl2 else 1,
                                self._glsl_extensions())
        if result.ok and not self._webgl2 and result.version != 100:
            # A WebGL 1 context takes GLSL ES 1.00 only (WebGL 1.0 §6.1); the message
            # is the one ANGLE gives.
            result = CompiledShader(
                stage=stage, version=result.version, ok=False,
                info_log=f"ERROR: 0:1: '{result.version}' : "
                         "client/version number not supported\n")
        shader._compiled = result

    def getShaderParameter(self, shader, pname):
        shader = self._check_shader(shader, "getShaderParameter")
        pname = args.uint32(pname)
        if shader is None:
            return None
        if pname == GL.SHADER_TYPE:
            return shader._type
        if pname == GL.DELETE_STATUS:
            return shader._deleted
        if pname == GL.COMPILE_STATUS:
            return shader._compiled is not None and shader._compiled.ok
        return self._error(GL.INVALID_ENUM)

    def getShaderInfoLog(self, shader):
        shader = self._check_shader(shader, "getShaderInfoLog")
        if shader is None:
            return None
        return shader._compiled.info_log if shader._compiled is not None else ""

    def getShaderPrecisionFormat(self, shadertype, precisiontype):
        st, pt = args.uint32(shadertype), args.uint32(precisiontype)
        if st not in _STAGES:
            return self._error(GL.INVALID_ENUM)
        if pt not in _PRECISION:
            return self._error(GL.INVALID_ENUM)
        return WebGLShaderPrecisionFormat(*_PRECISION[pt])

    # --------------------------------------------------------------- programs --
    def createProgram(self):
        return WebGLProgram(self)

    def isProgram(self, program):
        program = args.obj(program, WebGLProgram, "isProgram")
        return program is not None and self._owns(program) and not program._gone

    def deleteProgram(self, program):
        program = args.obj(program, WebGLProgram, "deleteProgram")
        if program is None or program._deleted or not self._check_owned(program):
            return
        program._deleted = True
        if not program._in_use:
            self._free_program(program)

    def _free_program(self, program):
        """The program's name goes away: it detaches its shaders (ES 3.0 §2.11.3)."""
        program._gone = True
        for shader in program._shaders:
            self._release_shader(shader)
        program._shaders = []

    def _release_shader(self, shader):
        shader._attached -= 1
        if shader._deleted and shader._attached == 0:
            shader._gone = True

    def attachShader(self, program, shader):
        program = self._check_program(program, "attachShader")
        shader = self._check_shader(shader, "attachShader") if program is not None \
            else None
        if shader is None:
            return
        if any(s is shader or s._type == shader._type for s in program._shaders):
            return self._error(GL.INVALID_OPERATION)
        program._shaders.append(shader)
        shader._attached += 1

    def detachShader(self, program, shader):
        program = self._check_program(program, "detachShader")
        shader = self._check_shader(shader, "detachShader") if program is not None \
            else None
        if shader is None:
            return
        if shader not in program._shaders:
            return self._error(GL.INVALID_OPERATION)
        program._shaders.remove(shader)
        self._release_shader(shader)

    def getAttachedShaders(self, program):
        program = self._check_program(program, "getAttachedShaders")
        return None if program is None else list(program._shaders)

    def bindAttribLocation(self, program, index, name):
        program = self._check_program(program, "bindAttribLocation")
        index = args.uint32(index)
        if program is None or not self._check_name(name, "bindAttribLocation"):
            return
        if index >= self._limits[GL.MAX_VERTEX_ATTRIBS]:
            return self._error(GL.INVALID_VALUE)
        if name.startswith(_RESERVED_PREFIXES):    # ES 3.0 §2.12.5, WebGL 1.0 §6.20
            return self._error(GL.INVALID_OPERATION)
        program._bindings[name] = index

    def linkProgram(self, program):
        program = self._check_program(program, "linkProgram")
        if program is None:
            return
        program._link_count += 1
        linked = self._link(program)
        program._link_status = linked.ok
        program._link_log = linked.info_log
        program._validate_status = False
        program._exec = Executable(linked) if linked.ok else None
        if program._in_use and linked.ok:
            self._current_exec = program._exec

    def _link(self, program):
        shaders = {s._type: s for s in program._shaders}
        for stage, name in ((GL.VERTEX_SHADER, "vertex"), (GL.FRAGMENT_SHADER, "fragment")):
            shader = shaders.get(stage)
            if shader is None:
                return _failed_link(f"ERROR: no {name} shader attached\n")
            if shader._compiled is None or not shader._compiled.ok:
                return _failed_link(f"ERROR: the {name} shader is not compiled\n")
        from ..glsl import link_program
        return link_program(shaders[GL.VERTEX_SHADER]._compiled,
                            shaders[GL.FRAGMENT_SHADER]._compiled,
                            dict(program._bindings))

    def useProgram(self, program):
        program = args.obj(program, WebGLProgram, "useProgram")
        if program is not None:
            if not self._check_program_or_shader(program):
                return
            if not program._link_status:
                return self._error(GL.INVALID_OPERATION)
        old = self._current_program
        if old is not None and old is not program:
            old._in_use = False
            if old._deleted:
                self._free_program(old)
        self._current_program = program
        self._current_exec = program._exec if program is not None else None
        if program is not None:
            program._in_use = True

    def validateProgram(self, program):
        program = self._check_program(program, "validateProgram")
        if program is not None:
            program._validate_status = program._link_status

    def getProgramParameter(self, program, pname):
        program = self._check_program(program, "getProgramParameter")
        pname = args.uint32(pname)
        if program is None:
            return None
        linked = program._exec.linked if program._exec is not None else None
        table = {
            GL.DELETE_STATUS: lambda: program._deleted,
            GL.LINK_STATUS: lambda: program._link_status,
            GL.VALIDATE_STATUS: lambda: program._validate_status,
            GL.ATTACHED_SHADERS: lambda: len(program._shaders),
            GL.ACTIVE_ATTRIBUTES: lambda: len(linked.attributes) if linked else 0,
            GL.ACTIVE_UNIFORMS: lambda: len(linked.uniforms) if linked else 0,
        }
        if self._webgl2:
            table.update({
                GL.TRANSFORM_FEEDBACK_BUFFER_MODE: lambda: GL.SEPARATE_ATTRIBS,
                GL.TRANSFORM_FEEDBACK_VARYINGS: lambda: 0,
                GL.ACTIVE_UNIFORM_BLOCKS:
                    lambda: len(linked.uniform_blocks) if linked else 0,
            })
        if pname not in table:
            return self._error(GL.INVALID_ENUM)
        return table[pname]()

    def getProgramInfoLog(self, program):
        program = self._check_program(program, "getProgramInfoLog")
        return None if program is None else program._link_log

    # ------------------------------------------------------ locations, reflection --
    def _linked_exec(self, program):
        """The executable of a linked program, or None after INVALID_OPERATION."""
        if not program._link_status:
            self._error(GL.INVALID_OPERATION)
            return None
        return program._exec

    def getAttribLocation(self, program, name):
        program = self._check_program(program, "getAttribLocation")
        if program is None or not self._check_name(name, "getAttribLocation"):
            return -1
        ex = self._linked_exec(program)
        if ex is None or name.startswith(_RESERVED_PREFIXES):
            return -1
        a = ex.attributes.get(name)
        return a.location if a is not None else -1

    def getUniformLocation(self, program, name):
        program = self._check_program(program, "getUniformLocation")
        if program is None or not self._check_name(name, "getUniformLocation"):
            return None
        ex = self._linked_exec(program)
        if ex is None or name.startswith(_RESERVED_PREFIXES):
            return None
        found = ex.find_uniform(name)
        if found is None:
            return None
        return WebGLUniformLocation(program, program._link_count, found[0], found[1])

    def _active_info(self, program, index, what, kind):
        program = self._check_program(program, what)
        index = args.uint32(index)
        if program is None:
            return None
        items = getattr(program._exec.linked, kind) if program._exec else []
        if index >= len(items):
            return self._error(GL.INVALID_VALUE)
        v = items[index]
        return WebGLActiveInfo(v.name, v.size, v.type)

    def getActiveAttrib(self, program, index):
        return self._active_info(program, index, "getActiveAttrib", "attributes")

    def getActiveUniform(self, program, index):
        return self._active_info(program, index, "getActiveUniform", "uniforms")


# getActiveUniforms: pname -> what each entry reports (ES 3.0 §2.12.6, with the WebGL 2
# return types: GLenum, GLuint, GLint or GLboolean); UNIFORM_NAME_LENGTH is not in WebGL.
_UNIFORM_PARAMS = {
    GL.UNIFORM_TYPE: lambda u: u.type,
    GL.UNIFORM_SIZE: lambda u: u.size,
    GL.UNIFORM_BLOCK_INDEX: lambda u: u.block_index,
    GL.UNIFORM_OFFSET: lambda u: u.block_offset,
    GL.UNIFORM_ARRAY_STRIDE: lambda u: u.array_stride,
    GL.UNIFORM_MATRIX_STRIDE: lambda u: u.matrix_stride,
    GL.UNIFORM_IS_ROW_MAJOR: lambda u: bool(u.row_major),
}
_BLOCK_PARAMS = {
    GL.UNIFORM_BLOCK_DATA_SIZE: lambda ex, i, b: b.data_size,
    GL.UNIFORM_BLOCK_BINDING: lambda ex, i, b: ex.block_bindings[i],
    GL.UNIFORM_BLOCK_ACTIVE_UNIFORMS: lambda ex, i, b: len(b.uniform_indices),
    GL.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES:
        lambda ex, i, b: np.array(b.uniform_indices, dtype=np.uint32),
    GL.UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER: lambda ex, i, b: b.vertex,
    GL.UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER: lambda ex, i, b: b.fragment,
}


class Program2Mixin:
    """WebGL 2 only: uniform blocks, getUniformIndices / getActiveUniforms,
    getFragDataLocation (WebGL 2.0 §3.7.7, ES 3.0 §2.12.6, §3.9.2)."""

    def getFragDataLocation(self, program, name):
        program = self._check_program(program, "getFragDataLocation")
        if program is None or not self._check_name(name, "getFragDataLocation"):
            return -1
        ex = self._linked_exec(program)
        if ex is None or name.startswith(_RESERVED_PREFIXES):
            return -1
        for o in ex.linked.outputs:
            if o.name and o.name in (name, name + "[0]"):
                return o.location
        return -1

    def getUniformIndices(self, program, uniformNames):
        program = self._check_program(program, "getUniformIndices")
        names = [args.string(n, "getUniformIndices") for n in uniformNames]
        if program is None:
            return None
        items = program._exec.linked.uniforms if program._exec else []
        index = {}
        for i, u in enumerate(items):
            index.setdefault(u.name, i)
            if u.name.endswith("[0]"):       # "arr" names "arr[0]" (ES 3.0 §2.12.6)
                index.setdefault(u.name[:-3], i)
        return [index.get(n, GL.INVALID_INDEX) for n in names]

    def getActiveUniforms(self, program, uniformIndices, pname):
        program = self._check_program(program, "getActiveUniforms")
        indices = [args.uint32(i) for i in uniformIndices]
        pname = args.uint32(pname)
        if program is None:
            return None
        items = program._exec.linked.uniforms if program._exec else []
        if pname not in _UNIFORM_PARAMS:
            return self._error(GL.INVALID_ENUM)
        if any(i >= len(items) for i in indices):
            return self._error(GL.INVALID_VALUE)
        get = _UNIFORM_PARAMS[pname]
        return [get(items[i]) for i in indices]

    def _block(self, program, index, what):
        """(executable, index, UniformBlock) or None after the error."""
        program = self._check_program(program, what)
        index = args.uint32(index)
        if program is None:
            return None
        blocks = program._exec.linked.uniform_blocks if program._exec else []
        if index >= len(blocks):
            return self._error(GL.INVALID_VALUE)
        return program._exec, index, blocks[index]

    def getUniformBlockIndex(self, program, uniformBlockName):
        program = self._check_program(program, "getUniformBlockIndex")
        name = args.string(uniformBlockName, "getUniformBlockIndex")
        if program is None or program._exec is None:
            return GL.INVALID_INDEX
        for i, b in enumerate(program._exec.linked.uniform_blocks):
            if name in (b.name, b.name[:-3] if b.name.endswith("[0]") else None):
                return i
        return GL.INVALID_INDEX

    def getActiveUniformBlockName(self, program, uniformBlockIndex):
        found = self._block(program, uniformBlockIndex, "getActiveUniformBlockName")
        return None if found is None else found[2].name

    def getActiveUniformBlockParameter(self, program, uniformBlockIndex, pname):
        pname = args.uint32(pname)
        found = self._block(program, uniformBlockIndex, "getActiveUniformBlockParameter")
        if found is None:
            return None
        if pname not in _BLOCK_PARAMS:
            return self._error(GL.INVALID_ENUM)
        return _BLOCK_PARAMS[pname](*found)

    def uniformBlockBinding(self, program, uniformBlockIndex, uniformBlockBinding):
        binding = args.uint32(uniformBlockBinding)
        found = self._block(program, uniformBlockIndex, "uniformBlockBinding")
        if found is None:
            return
        if binding >= self._limits[GL.MAX_UNIFORM_BUFFER_BINDINGS]:
            return self._error(GL.INVALID_VALUE)
        found[0].block_bindings[found[1]] = binding
