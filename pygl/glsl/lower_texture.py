"""Lowering of the texture built-ins (GLSL ES 1.00 §8.7, 3.00 §8.8) to the VM's TEX,
TEXFETCH and TEXSIZE instructions (csrc/pgl_api.h, csrc/pgl_texture.c).

A lookup names its sampler by the uniform word holding the texture unit (the VM reads
the unit at run time, so uniform1i needs no recompile); its coordinates, LOD or
gradients and its 4 results are contiguous register groups.  Projective forms divide
by the last coordinate first (what Mesa's lowering does), so the implicit LOD comes
from the divided coordinates.  In a vertex shader there are no derivatives: an implicit
LOD is 0 (GLSL ES 3.00 §8.8).
"""
from .._core import lib
from .lower_builtins import Unsupported

_TARGETS = {"2D": lib.PGL_TEX_2D, "Cube": lib.PGL_TEX_CUBE, "3D": lib.PGL_TEX_3D,
            "2DArray": lib.PGL_TEX_2D_ARRAY}
# GLSL ES 1.00 names (EXT_shader_texture_lod's included) -> the 3.00 function they are
_NAMES_100 = {"texture2D": "texture", "texture2DProj": "textureProj",
              "texture2DLod": "textureLod", "texture2DProjLod": "textureProjLod",
              "textureCube": "texture", "textureCubeLod": "textureLod",
              "texture2DLodEXT": "textureLod", "texture2DProjLodEXT": "textureProjLod",
              "textureCubeLodEXT": "textureLod", "texture2DGradEXT": "textureGrad",
              "texture2DProjGradEXT": "textureProjGrad", "textureCubeGradEXT": "textureGrad"}


def sampler_kind(t):
    """(target, shadow, integer) of a sampler type."""
    name = t.base
    integer = name[0] in "iu"
    kind = name[name.index("sampler") + len("sampler"):]
    shadow = kind.endswith("Shadow")
    if shadow:
        kind = kind[:-len("Shadow")]
    return _TARGETS[kind], shadow, integer


def _group(L, vals):
    """A contiguous register group holding vals (the VM reads blocks)."""
    g = L.ir.new_group(len(vals))
    for r, v in zip(g, vals):
        L.emit("MOV", r, v)
    return g


def _offsets(arg):
    """The packed offset immediate of a constant ivec offset argument."""
    word = 0
    for k, v in enumerate(arg.const):
        word |= (int(v) & 0xFF) << (8 * k)
    return word


def _project(L, coords, target, shadow):
    """textureProj: (P.xy / P.q, ...) where q is the last component; a shadow lookup's
    reference P.z is divided too, a 2D lookup ignores P.z of a vec4."""
    q = coords[-1]
    n = 3 if target == lib.PGL_TEX_3D or shadow else 2
    return [L.op("FDIV", c, q) for c in coords[:n]]


def lower_texture(L, e, name, args):
    """Result registers of the texture call e (a built-in whose first argument is a
    sampler); `args` are its lowered arguments (the sampler's is unused)."""
    ref = L.ref(e.args[0])
    if getattr(ref, "dyn", None) or not hasattr(ref, "offs"):
        raise Unsupported(L.line, name, "a sampler must be a uniform indexed by a constant")
    uniform = ("u", ref.name, ref.offs[0])
    target, shadow, integer = sampler_kind(e.args[0].type)
    flags = target | (lib.PGL_TEX_INTEGER if integer else 0)
    name = _NAMES_100.get(name, name)
    res = L.ir.new_group(4)
    if name == "textureSize":
        L.emit("TEXSIZE", res[0], uniform, flags, args[1][0])
        return res[:e.type.components]
    if name.startswith("texelFetch"):
        offs = 0
        if name.endswith("Offset"):
            flags |= lib.PGL_TEX_OFFSET
            offs = _offsets(e.args[3])
        coords = _group(L, args[1])
        lod = _group(L, args[2])
        L.emit("TEXFETCH", res[0], uniform, flags, coords[0], lod[0], offs)
        return res
    coords = list(args[1])
    if "Proj" in name:
        coords = _project(L, coords, target, shadow)
    if shadow:
        flags |= lib.PGL_TEX_SHADOW
    rest = list(range(2, len(args)))
    offs = 0
    if name.endswith("Offset"):
        flags |= lib.PGL_TEX_OFFSET
    lod_vals = None
    if "Lod" in name:
        flags |= lib.PGL_TEX_LOD_EXPLICIT
        lod_vals = args[rest.pop(0)]
    elif "Grad" in name:
        flags |= lib.PGL_TEX_LOD_GRAD
        lod_vals = list(args[rest.pop(0)]) + list(args[rest.pop(0)])
    if name.endswith("Offset"):
        offs = _offsets(e.args[rest.pop(0)])
    if lod_vals is None:
        if L.unit.stage != "fragment":
            flags |= lib.PGL_TEX_LOD_EXPLICIT
            lod_vals = [L.fconst(0.0)]
        elif rest:                      # the optional bias
            flags |= lib.PGL_TEX_LOD_BIAS
            lod_vals = args[rest.pop(0)]
    cg = _group(L, coords)
    eg = _group(L, lod_vals) if lod_vals is not None else cg
    L.emit("TEX", res[0], uniform, flags, cg[0], eg[0], offs)
    return res[:1] if shadow else res
