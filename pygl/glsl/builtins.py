"""Built-in variables, constants and function signatures of GLSL ES 1.00 (§7, §8) and
3.00 (§7, §8), per stage.  Lowering of the functions lives in lower_builtins.py.

LIMITS are the implementation limits the shading language exposes as gl_Max*
constants; the WebGL layer reports the same numbers through getParameter.
"""
from .types import Type, TYPE_NAMES, FLOAT, INT, BOOL

# Implementation limits (ES 3.0 table 6.33 minimums or more; PGL_MAX_* in pgl_api.h).
LIMITS = {
    "gl_MaxVertexAttribs": 16,
    "gl_MaxVertexUniformVectors": 256,
    "gl_MaxFragmentUniformVectors": 224,
    "gl_MaxVaryingVectors": 15,
    "gl_MaxVertexOutputVectors": 16,
    "gl_MaxFragmentInputVectors": 15,
    "gl_MaxVertexTextureImageUnits": 16,
    "gl_MaxCombinedTextureImageUnits": 32,
    "gl_MaxTextureImageUnits": 16,
    "gl_MaxDrawBuffers": 8,           # 3.00, 1.00 where GL_EXT_draw_buffers is; else 1
    "gl_MinProgramTexelOffset": -8,
    "gl_MaxProgramTexelOffset": 7,
}
_CONSTS_100 = ("gl_MaxVertexAttribs", "gl_MaxVertexUniformVectors",
               "gl_MaxFragmentUniformVectors", "gl_MaxVaryingVectors",
               "gl_MaxVertexTextureImageUnits", "gl_MaxCombinedTextureImageUnits",
               "gl_MaxTextureImageUnits", "gl_MaxDrawBuffers")
_CONSTS_300 = ("gl_MaxVertexAttribs", "gl_MaxVertexUniformVectors",
               "gl_MaxFragmentUniformVectors", "gl_MaxVertexOutputVectors",
               "gl_MaxFragmentInputVectors", "gl_MaxVertexTextureImageUnits",
               "gl_MaxCombinedTextureImageUnits", "gl_MaxTextureImageUnits",
               "gl_MaxDrawBuffers", "gl_MinProgramTexelOffset", "gl_MaxProgramTexelOffset")

VEC4 = Type("float", 4)
VEC2 = Type("float", 2)


# The GLSL ES 1.00 extensions of the WebGL 1 extensions (their ES 2.0 specifications),
# all fragment-shader only: WEBGL_draw_buffers, EXT_frag_depth, EXT_shader_texture_lod.
DRAW_BUFFERS = "GL_EXT_draw_buffers"
FRAG_DEPTH = "GL_EXT_frag_depth"
TEXTURE_LOD = "GL_EXT_shader_texture_lod"


def builtin_variables(version, stage, enabled=frozenset(), available=frozenset()):
    """name -> (Type, access) with access "in" (read-only), "out" (writable output,
    readable too) or "const" (with value in the third slot).  enabled: the GLSL
    extensions the (1.00) shader enabled; available: those it could enable."""
    out = {}
    consts = _CONSTS_100 if version == 100 else _CONSTS_300
    # WEBGL_draw_buffers: gl_MaxDrawBuffers is MAX_DRAW_BUFFERS_WEBGL wherever the
    # extension is on in the context, directive or not; gl_FragData has that many
    # elements where the shader enables GL_EXT_draw_buffers
    max_draw = LIMITS["gl_MaxDrawBuffers"]
    for name in consts:
        value = LIMITS[name]
        if name == "gl_MaxDrawBuffers" and version == 100 and DRAW_BUFFERS not in available:
            value = 1
        out[name] = (INT, "const", value)
    if stage == "vertex":
        out["gl_Position"] = (VEC4, "out", None)
        out["gl_PointSize"] = (FLOAT, "out", None)
        if version == 300:
            out["gl_VertexID"] = (INT, "in", None)
            out["gl_InstanceID"] = (INT, "in", None)
    else:
        out["gl_FragCoord"] = (VEC4, "in", None)
        out["gl_FrontFacing"] = (BOOL, "in", None)
        out["gl_PointCoord"] = (VEC2, "in", None)
        if version == 100:
            out["gl_FragColor"] = (VEC4, "out", None)
            out["gl_FragData"] = (VEC4.with_array(max_draw if DRAW_BUFFERS in enabled
                                                  else 1), "out", None)
            if FRAG_DEPTH in enabled:    # EXT_frag_depth: the linker's gl_FragDepth
                out["gl_FragDepthEXT"] = (FLOAT, "out", None)
        else:
            out["gl_FragDepth"] = (FLOAT, "out", None)
    return out


# ---- function signatures ------------------------------------------------------------
# Each entry: (min version, stage or None, "ret name(params)").  Placeholders:
#   T genType (float, vec2..4)   I genIType   U genUType   B genBType (same size n)
#   V/IV/UV/BV the vector-only forms (n = 2..4)
# Concrete type names stand for themselves; `out T` marks an out parameter.
_SIGS = """
100 - T radians(T)|T degrees(T)|T sin(T)|T cos(T)|T tan(T)|T asin(T)|T acos(T)
100 - T atan(T,T)|T atan(T)
100 - T pow(T,T)|T exp(T)|T log(T)|T exp2(T)|T log2(T)|T sqrt(T)|T inversesqrt(T)
100 - T abs(T)|T sign(T)|T floor(T)|T ceil(T)|T fract(T)
100 - T mod(T,float)|T mod(T,T)|T min(T,T)|T min(T,float)|T max(T,T)|T max(T,float)
100 - T clamp(T,T,T)|T clamp(T,float,float)|T mix(T,T,T)|T mix(T,T,float)
100 - T step(T,T)|T step(float,T)|T smoothstep(T,T,T)|T smoothstep(float,float,T)
100 - float length(T)|float distance(T,T)|float dot(T,T)|vec3 cross(vec3,vec3)
100 - T normalize(T)|T faceforward(T,T,T)|T reflect(T,T)|T refract(T,T,float)
100 - BV lessThan(V,V)|BV lessThan(IV,IV)|BV lessThanEqual(V,V)|BV lessThanEqual(IV,IV)
100 - BV greaterThan(V,V)|BV greaterThan(IV,IV)|BV greaterThanEqual(V,V)
100 - BV greaterThanEqual(IV,IV)|BV equal(V,V)|BV equal(IV,IV)|BV equal(BV,BV)
100 - BV notEqual(V,V)|BV notEqual(IV,IV)|BV notEqual(BV,BV)
100 - bool any(BV)|bool all(BV)|BV not(BV)
300 - T sinh(T)|T cosh(T)|T tanh(T)|T asinh(T)|T acosh(T)|T atanh(T)
300 - I abs(I)|I sign(I)|T trunc(T)|T round(T)|T roundEven(T)|T modf(T,out T)
300 - I min(I,I)|I min(I,int)|U min(U,U)|U min(U,uint)|I max(I,I)|I max(I,int)
300 - U max(U,U)|U max(U,uint)|I clamp(I,I,I)|I clamp(I,int,int)|U clamp(U,U,U)
300 - U clamp(U,uint,uint)|T mix(T,T,B)|B isnan(T)|B isinf(T)
300 - I floatBitsToInt(T)|U floatBitsToUint(T)|T intBitsToFloat(I)|T uintBitsToFloat(U)
300 - uint packSnorm2x16(vec2)|vec2 unpackSnorm2x16(uint)|uint packUnorm2x16(vec2)
300 - vec2 unpackUnorm2x16(uint)|uint packHalf2x16(vec2)|vec2 unpackHalf2x16(uint)
300 - BV lessThan(UV,UV)|BV lessThanEqual(UV,UV)|BV greaterThan(UV,UV)
300 - BV greaterThanEqual(UV,UV)|BV equal(UV,UV)|BV notEqual(UV,UV)
300 fragment T dFdx(T)|T dFdy(T)|T fwidth(T)
"""

_PLACEHOLDERS = {"T": ("float", 1), "I": ("int", 1), "U": ("uint", 1), "B": ("bool", 1),
                 "V": ("float", 2), "IV": ("int", 2), "UV": ("uint", 2), "BV": ("bool", 2)}


class BuiltinFunction:
    __slots__ = ("name", "ret", "params", "out_params", "version", "stage", "last_version",
                 "extension")

    def __init__(self, name, ret, params, out_params, version, stage, last_version=300,
                 extension=None):
        self.name, self.ret, self.params = name, ret, params
        self.out_params = out_params      # indices of `out` parameters
        self.version, self.stage = version, stage
        self.last_version = last_version  # 1.00's texture2D & co. are gone in 3.00
        self.extension = extension        # the GLSL extension that adds it, if any

    builtin = True


def _resolve(word, n):
    if word in _PLACEHOLDERS:
        return Type(_PLACEHOLDERS[word][0], n)
    return TYPE_NAMES[word]


def _expand(version, stage, sig):
    ret, rest = sig.split(" ", 1)
    name, params = rest.rstrip(")").split("(")
    plist = [p.strip() for p in params.split(",")] if params else []
    words = [ret] + [p.split()[-1] for p in plist]
    generic = [w for w in words if w in _PLACEHOLDERS]
    sizes = [1]
    if generic:
        sizes = range(min(_PLACEHOLDERS[w][1] for w in generic), 5)
    outs = tuple(i for i, p in enumerate(plist) if p.startswith("out "))
    for n in sizes:
        yield BuiltinFunction(name, _resolve(ret, n), [_resolve(p.split()[-1], n) for p in plist],
                              outs, version, stage)


def _matrix_functions():
    out = []
    for c in (2, 3, 4):
        for r in (2, 3, 4):
            m = Type("float", r, c)
            v = 100 if c == r else 300
            out.append(BuiltinFunction("matrixCompMult", m, [m, m], (), v, None))
            out.append(BuiltinFunction("outerProduct", m, [Type("float", r), Type("float", c)],
                                       (), 300, None))
            out.append(BuiltinFunction("transpose", Type("float", c, r), [m], (), 300, None))
        sq = Type("float", c, c)
        out.append(BuiltinFunction("determinant", FLOAT, [sq], (), 300, None))
        out.append(BuiltinFunction("inverse", sq, [sq], (), 300, None))
    return out


def _tex(out, name, ret, params, version, stage=None, bias=False, last=300, ext=None):
    """One lookup signature, plus its `[, float bias]` form (fragment shaders only:
    GLSL ES 1.00 §8.7, 3.00 §8.8)."""
    types = [TYPE_NAMES[p] for p in params]
    out.append(BuiltinFunction(name, TYPE_NAMES[ret], types, (), version, stage, last, ext))
    if bias:
        out.append(BuiltinFunction(name, TYPE_NAMES[ret], types + [FLOAT], (), version,
                                   "fragment", last))


def _texture_functions_100():
    out = []
    _tex(out, "texture2D", "vec4", ["sampler2D", "vec2"], 100, bias=True, last=100)
    for p in ("vec3", "vec4"):
        _tex(out, "texture2DProj", "vec4", ["sampler2D", p], 100, bias=True, last=100)
        _tex(out, "texture2DProjLod", "vec4", ["sampler2D", p, "float"], 100, "vertex",
             last=100)
    _tex(out, "texture2DLod", "vec4", ["sampler2D", "vec2", "float"], 100, "vertex", last=100)
    _tex(out, "textureCube", "vec4", ["samplerCube", "vec3"], 100, bias=True, last=100)
    _tex(out, "textureCubeLod", "vec4", ["samplerCube", "vec3", "float"], 100, "vertex",
         last=100)
    # EXT_shader_texture_lod: explicit LOD and gradients in fragment shaders
    for name, params in (("texture2DLodEXT", ["sampler2D", "vec2", "float"]),
                         ("texture2DProjLodEXT", ["sampler2D", "vec3", "float"]),
                         ("texture2DProjLodEXT", ["sampler2D", "vec4", "float"]),
                         ("textureCubeLodEXT", ["samplerCube", "vec3", "float"]),
                         ("texture2DGradEXT", ["sampler2D", "vec2", "vec2", "vec2"]),
                         ("texture2DProjGradEXT", ["sampler2D", "vec3", "vec2", "vec2"]),
                         ("texture2DProjGradEXT", ["sampler2D", "vec4", "vec2", "vec2"]),
                         ("textureCubeGradEXT", ["samplerCube", "vec3", "vec3", "vec3"])):
        _tex(out, name, "vec4", params, 100, "fragment", last=100, ext=TEXTURE_LOD)
    return out


# sampler kind -> (coordinate, offset, gradient, size, projective coordinates, texel
# coordinate for texelFetch or None)
_KINDS = {"2D": ("vec2", "ivec2", "vec2", "ivec2", ("vec3", "vec4"), "ivec2"),
          "3D": ("vec3", "ivec3", "vec3", "ivec3", ("vec4",), "ivec3"),
          "Cube": ("vec3", None, "vec3", "ivec2", (), None),
          "2DArray": ("vec3", "ivec2", "vec2", "ivec3", (), "ivec3")}


def _lookups(out, s, ret, P, offs, grad, projs):
    """The sampling functions of GLSL ES 3.00 §8.8 for one sampler type."""
    _tex(out, "texture", ret, [s, P], 300, bias=True)
    _tex(out, "textureLod", ret, [s, P, "float"], 300)
    _tex(out, "textureGrad", ret, [s, P, grad, grad], 300)
    for q in projs:
        _tex(out, "textureProj", ret, [s, q], 300, bias=True)
        _tex(out, "textureProjLod", ret, [s, q, "float"], 300)
        _tex(out, "textureProjGrad", ret, [s, q, grad, grad], 300)
    if offs is None:
        return
    _tex(out, "textureOffset", ret, [s, P, offs], 300, bias=True)
    _tex(out, "textureLodOffset", ret, [s, P, "float", offs], 300)
    _tex(out, "textureGradOffset", ret, [s, P, grad, grad, offs], 300)
    for q in projs:
        _tex(out, "textureProjOffset", ret, [s, q, offs], 300, bias=True)
        _tex(out, "textureProjLodOffset", ret, [s, q, "float", offs], 300)
        _tex(out, "textureProjGradOffset", ret, [s, q, grad, grad, offs], 300)


def _texture_functions_300():
    out = []
    for g, ret in (("", "vec4"), ("i", "ivec4"), ("u", "uvec4")):
        for kind, (P, offs, grad, size, projs, fetch) in _KINDS.items():
            s = f"{g}sampler{kind}"
            _lookups(out, s, ret, P, offs, grad, projs)
            _tex(out, "textureSize", size, [s, "int"], 300)
            if fetch is not None:
                _tex(out, "texelFetch", ret, [s, fetch, "int"], 300)
                _tex(out, "texelFetchOffset", ret, [s, fetch, "int", offs], 300)
    _lookups(out, "sampler2DShadow", "float", "vec3", "ivec2", "vec2", ("vec4",))
    _tex(out, "textureSize", "ivec2", ["sampler2DShadow", "int"], 300)
    _tex(out, "texture", "float", ["samplerCubeShadow", "vec4"], 300, bias=True)
    _tex(out, "textureGrad", "float", ["samplerCubeShadow", "vec4", "vec3", "vec3"], 300)
    _tex(out, "textureSize", "ivec2", ["samplerCubeShadow", "int"], 300)
    _tex(out, "texture", "float", ["sampler2DArrayShadow", "vec4"], 300)
    _tex(out, "textureGrad", "float", ["sampler2DArrayShadow", "vec4", "vec2", "vec2"], 300)
    _tex(out, "textureGradOffset", "float",
         ["sampler2DArrayShadow", "vec4", "vec2", "vec2", "ivec2"], 300)
    _tex(out, "textureSize", "ivec3", ["sampler2DArrayShadow", "int"], 300)
    return out


def _all_functions():
    funcs = _texture_functions_100() + _texture_functions_300()
    for line in _SIGS.strip().splitlines():
        version, stage, sigs = line.split(" ", 2)
        for sig in sigs.split("|"):
            funcs.extend(_expand(int(version), None if stage == "-" else stage, sig.strip()))
    funcs.extend(_matrix_functions())
    return funcs


_FUNCTIONS = _all_functions()
# The texture lookup functions: type-checked like every built-in, lowering pending.
TEXTURE_FUNCTIONS = frozenset(f.name for f in _FUNCTIONS if f.params and f.params[0].is_sampler)


# GL_OES_standard_derivatives gives GLSL ES 1.00 fragment shaders the 3.00 derivatives.
DERIVATIVES = "GL_OES_standard_derivatives"
DERIVATIVE_FUNCTIONS = frozenset(("dFdx", "dFdy", "fwidth"))


def function_extension(f):
    """The GLSL extension that gives a 1.00 shader built-in function f, or None."""
    return DERIVATIVES if f.name in DERIVATIVE_FUNCTIONS else f.extension


def builtin_functions(version, stage, extensions=frozenset()):
    """name -> [BuiltinFunction] visible to a shader of this version and stage, with
    the GLSL extensions it enabled."""
    derivatives = DERIVATIVES in extensions
    table = {}
    for f in _FUNCTIONS:
        if f.extension is not None and f.extension not in extensions:
            continue
        if f.version > version:
            if not (derivatives and f.name in DERIVATIVE_FUNCTIONS):
                continue
        if f.last_version < version:
            continue
        if f.stage is not None and f.stage != stage:
            continue
        table.setdefault(f.name, []).append(f)
    return table
