"""What the GLSL compiler hands to the WebGL layer: the contract between pygl/glsl and
pygl/webgl.  Plain data; the compiler fills it, the context marshals it into pgl_draw.

Register numbers index the stage's VM register file (see csrc/pgl_api.h for the ISA);
uniform offsets index the program's uniform word array, shared by both stages.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np


@dataclass
class CompiledShader:
    """Result of compile_shader(source, stage)."""
    stage: str                  # "vertex" | "fragment"
    version: int                # 100 or 300
    ok: bool
    info_log: str               # "" when there is nothing to say; browser format:
                                # "ERROR: 0:LINE: 'token' : message\n" per diagnostic
    # Opaque compiler state the linker needs (checked AST / IR); None when not ok.
    unit: object = None


@dataclass
class ActiveVariable:
    """One entry of getActiveAttrib / getActiveUniform."""
    name: str                   # "pos", "u_light", "arr[0]", "s.field"
    type: int                   # GL enum: FLOAT, FLOAT_VEC3, FLOAT_MAT4, INT, BOOL_VEC2, UNSIGNED_INT ...
    size: int                   # array length, 1 for non-arrays


@dataclass
class Attribute(ActiveVariable):
    location: int = -1          # the linked location (explicit, bound or assigned)
    # First of 4 VS registers that receive this attribute's fetched value (the VM
    # reads the components the type needs; a mat4 attribute takes 4 locations and
    # `regs` lists the first register for each).  For integer types the fetched words
    # are int/uint bits, else float bits.
    regs: List[int] = field(default_factory=list)
    base_type: str = "float"    # "float" | "int" | "uint" (for the WebGL 2 type check)


@dataclass
class Uniform(ActiveVariable):
    """A uniform in the default block.  Element i of an array starts at
    offset + i * stride words; components in GLSL order, matrices column-major
    (a mat3 element is 9 words), bools stored as 0/1 words, ints/uints as bits."""
    offset: int = 0
    stride: int = 0             # words per array element
    components: int = 1         # words per element (16 for mat4)
    base_type: str = "float"    # "float" | "int" | "uint" | "bool" | "sampler"
    # A member of a uniform block (getActiveUniforms, ES 3.0 §2.12.6): the index of its
    # block in LinkedProgram.uniform_blocks (the first element's for an array of
    # blocks), and its std140 byte offset and strides there; -1 in the default block.
    # Block members have no location: offset/stride above are unused for them.
    block_index: int = -1
    block_offset: int = -1
    array_stride: int = -1
    matrix_stride: int = -1
    row_major: bool = False


@dataclass
class StageCode:
    """One stage's VM program."""
    code: np.ndarray            # uint32, shape (ninstr * 8,)
    nregs: int


@dataclass
class FragmentOutput:
    location: int
    regs_first: int             # first of 4 FS registers
    base_type: str              # "float" | "int" | "uint"
    components: int             # 1..4 (missing ones read as 0,0,0,1? -> undefined in GL)
    name: str = ""              # getFragDataLocation: "o", "o[1]"; "" for gl_FragColor/Data


@dataclass
class UniformBlock:
    """One active uniform block (an array of blocks gives one per element)."""
    name: str                   # "B", or "B[1]" for element 1 of an array of blocks
    data_size: int              # UNIFORM_BLOCK_DATA_SIZE in bytes (a multiple of 16)
    # First word of the block's region in the uniform array, data_size / 4 words, that
    # each draw fills from the buffer bound at the block's binding; -1 when no stage
    # reads the block (it is still active: std140 blocks always are).
    offset: int = -1
    uniform_indices: List[int] = field(default_factory=list)   # into uniforms
    vertex: bool = False        # UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER
    fragment: bool = False


@dataclass
class LinkedProgram:
    ok: bool
    info_log: str
    attributes: List[Attribute] = field(default_factory=list)    # active only
    uniforms: List[Uniform] = field(default_factory=list)        # active only
    uniform_words: int = 0
    vs: Optional[StageCode] = None
    fs: Optional[StageCode] = None
    # vertex stage special registers (-1 = not used)
    vertex_id_reg: int = -1
    instance_id_reg: int = -1
    position_reg: int = -1       # first of 4; the VS always has one after linking
    point_size_reg: int = -1
    # varyings, one entry per scalar word actually read by the fragment shader
    vs_varying_regs: List[int] = field(default_factory=list)
    fs_varying_regs: List[int] = field(default_factory=list)
    varying_interp: List[int] = field(default_factory=list)   # PGL_INTERP_*
    # fragment stage special registers (-1 = not used)
    frag_coord_reg: int = -1     # first of 4
    front_facing_reg: int = -1
    point_coord_reg: int = -1    # first of 2
    frag_depth_reg: int = -1
    discard_reg: int = -1        # the kill mask register: nonzero lane = discarded
    # fragment outputs by location; gl_FragColor is location 0 with broadcast=True
    # (its value goes to every draw buffer), gl_FragData[i] is location i
    outputs: List[FragmentOutput] = field(default_factory=list)
    frag_color_broadcast: bool = False
    uniform_blocks: List[UniformBlock] = field(default_factory=list)
    # first of 3 float words (near, far, diff) of gl_DepthRange that each draw fills
    # from depthRange; -1 when no stage reads it
    depth_range_offset: int = -1
