"""Fixed-function state: capabilities, viewport/scissor, depth, stencil, blending,
masks, rasterization parameters, hints and pixel storage (ES 3.0 §2.12, §3.6-3.8,
§4.1-4.2; WebGL 1.0 §6; WebGL 2.0 §5).

Every setter validates first and changes nothing when it records an error.  Values
are stored as the specification's state tables keep them, so getParameter returns
them unchanged (e.g. lineWidth keeps the width asked for; WebGL 2 keeps an unclamped
clear color, WebGL 1 clamps it as GLclampf).
"""
from .. import constants as GL
from . import args

MAX_VIEWPORT_DIM = 16384

COMPARE_FUNCS = frozenset((GL.NEVER, GL.LESS, GL.EQUAL, GL.LEQUAL, GL.GREATER,
                           GL.NOTEQUAL, GL.GEQUAL, GL.ALWAYS))
STENCIL_OPS = frozenset((GL.KEEP, GL.ZERO, GL.REPLACE, GL.INCR, GL.INCR_WRAP, GL.DECR,
                         GL.DECR_WRAP, GL.INVERT))
FACES = frozenset((GL.FRONT, GL.BACK, GL.FRONT_AND_BACK))
BLEND_EQUATIONS_1 = frozenset((GL.FUNC_ADD, GL.FUNC_SUBTRACT, GL.FUNC_REVERSE_SUBTRACT))
BLEND_EQUATIONS_2 = BLEND_EQUATIONS_1 | {GL.MIN, GL.MAX}
BLEND_FACTORS = frozenset((
    GL.ZERO, GL.ONE, GL.SRC_COLOR, GL.ONE_MINUS_SRC_COLOR, GL.DST_COLOR,
    GL.ONE_MINUS_DST_COLOR, GL.SRC_ALPHA, GL.ONE_MINUS_SRC_ALPHA, GL.DST_ALPHA,
    GL.ONE_MINUS_DST_ALPHA, GL.CONSTANT_COLOR, GL.ONE_MINUS_CONSTANT_COLOR,
    GL.CONSTANT_ALPHA, GL.ONE_MINUS_CONSTANT_ALPHA, GL.SRC_ALPHA_SATURATE))
_CONST_COLOR = frozenset((GL.CONSTANT_COLOR, GL.ONE_MINUS_CONSTANT_COLOR))
_CONST_ALPHA = frozenset((GL.CONSTANT_ALPHA, GL.ONE_MINUS_CONSTANT_ALPHA))
HINT_MODES = frozenset((GL.DONT_CARE, GL.FASTEST, GL.NICEST))

CAPS_1 = (GL.BLEND, GL.CULL_FACE, GL.DEPTH_TEST, GL.DITHER, GL.POLYGON_OFFSET_FILL,
          GL.SAMPLE_ALPHA_TO_COVERAGE, GL.SAMPLE_COVERAGE, GL.SCISSOR_TEST,
          GL.STENCIL_TEST)
# PRIMITIVE_RESTART_FIXED_INDEX is always on in WebGL 2 and not a capability (§5.18).
CAPS_2 = CAPS_1 + (GL.RASTERIZER_DISCARD,)

# The groups of the state a draw reads, each with its own change counter
# (GLState.groups): draw.py redoes only the checks, and refills only the pgl_draw
# fields, of the groups that changed since a DrawSetup last saw them.
VIEW, BLEND_STATE, BLEND_COLOR, DEPTH_STENCIL, RASTER, OUTPUT = range(6)
NGROUPS = 6
# capability -> its group
CAP_GROUPS = {GL.BLEND: BLEND_STATE, GL.CULL_FACE: RASTER, GL.DEPTH_TEST: DEPTH_STENCIL,
              GL.DITHER: OUTPUT, GL.POLYGON_OFFSET_FILL: RASTER,
              GL.SAMPLE_ALPHA_TO_COVERAGE: OUTPUT, GL.SAMPLE_COVERAGE: OUTPUT,
              GL.SCISSOR_TEST: VIEW, GL.STENCIL_TEST: DEPTH_STENCIL,
              GL.RASTERIZER_DISCARD: RASTER}

_PACK_1 = (GL.PACK_ALIGNMENT, GL.UNPACK_ALIGNMENT, GL.UNPACK_FLIP_Y_WEBGL,
           GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL, GL.UNPACK_COLORSPACE_CONVERSION_WEBGL)
_PACK_2_COUNTS = (GL.PACK_ROW_LENGTH, GL.PACK_SKIP_PIXELS, GL.PACK_SKIP_ROWS,
                  GL.UNPACK_ROW_LENGTH, GL.UNPACK_IMAGE_HEIGHT, GL.UNPACK_SKIP_PIXELS,
                  GL.UNPACK_SKIP_ROWS, GL.UNPACK_SKIP_IMAGES)


def plain_ints(values):
    """Every value is an int in [0, 2^31): what args.uint32, int32 and int64 return
    unchanged, so the common call needs no conversion."""
    for v in values:
        if type(v) is not int or not 0 <= v <= 0x7FFFFFFF:
            return False
    return True


def _int32s(values):
    """args.int32 of each value (GLint, GLsizei)."""
    return values if plain_ints(values) else [args.int32(v) for v in values]


class StencilFace:
    __slots__ = ("func", "ref", "value_mask", "write_mask", "sfail", "dpfail", "dppass")

    def __init__(self):
        self.func = GL.ALWAYS
        self.ref = 0
        self.value_mask = 0xFFFFFFFF
        self.write_mask = 0xFFFFFFFF
        self.sfail = self.dpfail = self.dppass = GL.KEEP


class GLState:
    """The context's fixed-function state, initial values of ES 3.0 §6.2 tables."""

    def __init__(self, width, height, webgl2):
        self.caps = {cap: cap == GL.DITHER for cap in (CAPS_2 if webgl2 else CAPS_1)}
        self.viewport = [0, 0, width, height]
        self.scissor = [0, 0, width, height]
        self.depth_range = [0.0, 1.0]
        self.depth_func = GL.LESS
        self.depth_mask = True
        self.clear_depth = 1.0
        self.clear_color = [0.0, 0.0, 0.0, 0.0]
        self.clear_stencil = 0
        self.color_mask = [True, True, True, True]
        self.blend_eq = [GL.FUNC_ADD, GL.FUNC_ADD]              # rgb, alpha
        self.blend_func = [GL.ONE, GL.ZERO, GL.ONE, GL.ZERO]    # src/dst rgb, src/dst alpha
        self.blend_color = [0.0, 0.0, 0.0, 0.0]
        self.cull_face = GL.BACK
        self.front_face = GL.CCW
        self.line_width = 1.0
        self.polygon_offset = [0.0, 0.0]                        # factor, units
        self.sample_coverage = [1.0, False]                     # value, invert
        self.stencil = [StencilFace(), StencilFace()]           # front, back
        # FRAGMENT_SHADER_DERIVATIVE_HINT: core in WebGL 2, OES_standard_derivatives'
        # FRAGMENT_SHADER_DERIVATIVE_HINT_OES (same value) in WebGL 1 (hint() gates it)
        self.hints = {GL.GENERATE_MIPMAP_HINT: GL.DONT_CARE,
                      GL.FRAGMENT_SHADER_DERIVATIVE_HINT: GL.DONT_CARE}
        self.pixel_store = {GL.PACK_ALIGNMENT: 4, GL.UNPACK_ALIGNMENT: 4,
                            GL.UNPACK_FLIP_Y_WEBGL: False,
                            GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL: False,
                            GL.UNPACK_COLORSPACE_CONVERSION_WEBGL: GL.BROWSER_DEFAULT_WEBGL}
        if webgl2:
            self.pixel_store.update({p: 0 for p in _PACK_2_COUNTS})
        self.active_texture = GL.TEXTURE0
        # Bumped (through changed) by every setter of state a draw reads: groups per
        # group (VIEW: viewport, scissor, depth range; BLEND_STATE: blending but for
        # BLEND_COLOR, the constant color, whose clamping costs; DEPTH_STENCIL: depth
        # and stencil tests; RASTER: culling, polygon offset, line width, rasterizer
        # discard; OUTPUT: color mask, coverage, dither), version for all of them, so
        # that draw.py's unchanged DrawSetup costs one comparison.
        # Only this file's setters write those fields.
        self.groups = [0] * NGROUPS
        self.version = 0

    def changed(self, group):
        self.groups[group] += 1
        self.version += 1


class StateMixin:
    """enable/disable, depth, stencil, blend, masks, viewport/scissor, rasterization."""

    # ------------------------------------------------------------ capabilities --
    def enable(self, cap):
        self._set_cap(args.uint32(cap), True)

    def disable(self, cap):
        self._set_cap(args.uint32(cap), False)

    def _set_cap(self, cap, on):
        if cap not in self._state.caps:
            return self._error(GL.INVALID_ENUM)
        self._state.caps[cap] = on
        self._state.changed(CAP_GROUPS[cap])

    def isEnabled(self, cap):
        cap = args.uint32(cap)
        if cap not in self._state.caps:
            self._error(GL.INVALID_ENUM)
            return False
        return self._state.caps[cap]

    # ------------------------------------------------------- viewport, scissor --
    def viewport(self, x, y, width, height):
        x, y, w, h = _int32s((x, y, width, height))
        if w < 0 or h < 0:
            return self._error(GL.INVALID_VALUE)
        # ES 3.0 §2.13.1: width and height are clamped to MAX_VIEWPORT_DIMS.
        self._state.viewport = [x, y, min(w, MAX_VIEWPORT_DIM), min(h, MAX_VIEWPORT_DIM)]
        self._state.changed(VIEW)

    def scissor(self, x, y, width, height):
        x, y, w, h = _int32s((x, y, width, height))
        if w < 0 or h < 0:
            return self._error(GL.INVALID_VALUE)
        self._state.scissor = [x, y, w, h]
        self._state.changed(VIEW)

    def depthRange(self, zNear, zFar):
        n, f = args.float32(zNear), args.float32(zFar)
        if n > f:   # WebGL 1.0 §6.12: near > far is INVALID_OPERATION
            return self._error(GL.INVALID_OPERATION)
        self._state.depth_range = [args.clamp01(n), args.clamp01(f)]
        self._state.changed(VIEW)

    # ------------------------------------------------------------------ depth --
    def depthFunc(self, func):
        func = args.uint32(func)
        if func not in COMPARE_FUNCS:
            return self._error(GL.INVALID_ENUM)
        self._state.depth_func = func
        self._state.changed(DEPTH_STENCIL)

    def depthMask(self, flag):
        self._state.depth_mask = args.boolean(flag)
        self._state.changed(DEPTH_STENCIL)

    def clearDepth(self, depth):
        self._state.clear_depth = args.clamp01(args.float32(depth))

    # ---------------------------------------------------------------- stencil --
    def _faces(self, face):
        """The stencil faces a face enum names, or None after recording the error."""
        if face not in FACES:
            self._error(GL.INVALID_ENUM)
            return None
        st = self._state.stencil
        return {GL.FRONT: st[:1], GL.BACK: st[1:], GL.FRONT_AND_BACK: st}[face]

    def stencilFunc(self, func, ref, mask):
        self.stencilFuncSeparate(GL.FRONT_AND_BACK, func, ref, mask)

    def stencilFuncSeparate(self, face, func, ref, mask):
        face, func = args.uint32(face), args.uint32(func)
        ref, mask = args.int32(ref), args.uint32(mask)
        faces = self._faces(face)
        if faces is None:
            return
        if func not in COMPARE_FUNCS:
            return self._error(GL.INVALID_ENUM)
        for f in faces:
            f.func, f.ref, f.value_mask = func, ref, mask
        self._state.changed(DEPTH_STENCIL)

    def stencilOp(self, fail, zfail, zpass):
        self.stencilOpSeparate(GL.FRONT_AND_BACK, fail, zfail, zpass)

    def stencilOpSeparate(self, face, fail, zfail, zpass):
        face = args.uint32(face)
        ops = [args.uint32(v) for v in (fail, zfail, zpass)]
        faces = self._faces(face)
        if faces is None:
            return
        if any(op not in STENCIL_OPS for op in ops):
            return self._error(GL.INVALID_ENUM)
        for f in faces:
            f.sfail, f.dpfail, f.dppass = ops
        self._state.changed(DEPTH_STENCIL)

    def stencilMask(self, mask):
        self.stencilMaskSeparate(GL.FRONT_AND_BACK, mask)

    def stencilMaskSeparate(self, face, mask):
        face, mask = args.uint32(face), args.uint32(mask)
        faces = self._faces(face)
        if faces is None:
            return
        for f in faces:
            f.write_mask = mask
        self._state.changed(DEPTH_STENCIL)

    def clearStencil(self, s):
        self._state.clear_stencil = args.int32(s)

    # --------------------------------------------------------------- blending --
    def blendEquation(self, mode):
        self.blendEquationSeparate(mode, mode)

    def blendEquationSeparate(self, modeRGB, modeAlpha):
        rgb, alpha = args.uint32(modeRGB), args.uint32(modeAlpha)
        # MIN/MAX are core in WebGL 2 (CORE_2); WebGL 1 has them through
        # EXT_blend_minmax (MIN_EXT, MAX_EXT: the same values).
        allowed = BLEND_EQUATIONS_2 if self._extension_enabled("EXT_blend_minmax") \
            else BLEND_EQUATIONS_1
        if rgb not in allowed or alpha not in allowed:
            return self._error(GL.INVALID_ENUM)
        self._state.blend_eq = [rgb, alpha]
        self._state.changed(BLEND_STATE)

    def blendFunc(self, sfactor, dfactor):
        self.blendFuncSeparate(sfactor, dfactor, sfactor, dfactor)

    def blendFuncSeparate(self, srcRGB, dstRGB, srcAlpha, dstAlpha):
        f = [srcRGB, dstRGB, srcAlpha, dstAlpha]
        if not plain_ints(f):
            f = [args.uint32(v) for v in f]
        if any(v not in BLEND_FACTORS for v in f):
            return self._error(GL.INVALID_ENUM)
        # ES 2.0 §4.1.6: SRC_ALPHA_SATURATE is a source factor only; ES 3.0 lifts that.
        if not self._webgl2 and GL.SRC_ALPHA_SATURATE in (f[1], f[3]):
            return self._error(GL.INVALID_ENUM)
        # WebGL 1.0 §6.13: constant color and constant alpha cannot be mixed (RGB pair).
        if ((f[0] in _CONST_COLOR and f[1] in _CONST_ALPHA)
                or (f[0] in _CONST_ALPHA and f[1] in _CONST_COLOR)):
            return self._error(GL.INVALID_OPERATION)
        self._state.blend_func = f
        self._state.changed(BLEND_STATE)

    def blendColor(self, red, green, blue, alpha):
        c = [args.float32(v) for v in (red, green, blue, alpha)]
        # GLclampf in WebGL 1 (ES 2.0 clamps on entry); ES 3.0 stores it unclamped.
        self._state.blend_color = c if self._webgl2 else list(map(args.clamp01, c))
        self._state.changed(BLEND_COLOR)

    def colorMask(self, red, green, blue, alpha):
        self._state.color_mask = [args.boolean(v) for v in (red, green, blue, alpha)]
        self._state.changed(OUTPUT)

    def clearColor(self, red, green, blue, alpha):
        c = [args.float32(v) for v in (red, green, blue, alpha)]
        self._state.clear_color = c if self._webgl2 else list(map(args.clamp01, c))

    # ---------------------------------------------------------- rasterization --
    def cullFace(self, mode):
        mode = args.uint32(mode)
        if mode not in FACES:
            return self._error(GL.INVALID_ENUM)
        self._state.cull_face = mode
        self._state.changed(RASTER)

    def frontFace(self, mode):
        mode = args.uint32(mode)
        if mode not in (GL.CW, GL.CCW):
            return self._error(GL.INVALID_ENUM)
        self._state.front_face = mode
        self._state.changed(RASTER)

    def lineWidth(self, width):
        w = args.float32(width)
        if not w > 0.0:       # also NaN
            return self._error(GL.INVALID_VALUE)
        self._state.line_width = w
        self._state.changed(RASTER)

    def polygonOffset(self, factor, units):
        self._state.polygon_offset = [args.float32(factor), args.float32(units)]
        self._state.changed(RASTER)

    def sampleCoverage(self, value, invert):
        self._state.sample_coverage = [args.clamp01(args.float32(value)),
                                       args.boolean(invert)]
        self._state.changed(OUTPUT)

    def hint(self, target, mode):
        target, mode = args.uint32(target), args.uint32(mode)
        if target not in self._state.hints or mode not in HINT_MODES or (
                target == GL.FRAGMENT_SHADER_DERIVATIVE_HINT and
                not self._extension_enabled("OES_standard_derivatives")):
            return self._error(GL.INVALID_ENUM)
        self._state.hints[target] = mode

    def pixelStorei(self, pname, param):
        pname, param = args.uint32(pname), args.int32(param)
        store = self._state.pixel_store
        if pname not in store:
            return self._error(GL.INVALID_ENUM)
        if pname in (GL.PACK_ALIGNMENT, GL.UNPACK_ALIGNMENT):
            if param not in (1, 2, 4, 8):
                return self._error(GL.INVALID_VALUE)
        elif pname in (GL.UNPACK_FLIP_Y_WEBGL, GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL):
            param = param != 0
        elif pname == GL.UNPACK_COLORSPACE_CONVERSION_WEBGL:
            if param not in (GL.NONE, GL.BROWSER_DEFAULT_WEBGL):
                return self._error(GL.INVALID_VALUE)
        elif param < 0:
            return self._error(GL.INVALID_VALUE)
        store[pname] = param

    def activeTexture(self, texture):
        texture = args.uint32(texture)
        units = self._limits[GL.MAX_COMBINED_TEXTURE_IMAGE_UNITS]
        if not 0 <= texture - GL.TEXTURE0 < units:
            return self._error(GL.INVALID_ENUM)
        self._state.active_texture = texture

    def _stencil_faces_consistent(self):
        """WebGL 1.0 §6.10: front and back ref and masks must agree (masked to the
        stencil bits of the draw framebuffer, ref clamped to its range) to draw."""
        bits = self._draw_stencil_bits()
        m = (1 << bits) - 1
        f, b = self._state.stencil

        def ref(r):
            return min(max(r, 0), m)
        return (ref(f.ref) == ref(b.ref) and (f.value_mask & m) == (b.value_mask & m)
                and (f.write_mask & m) == (b.write_mask & m))
