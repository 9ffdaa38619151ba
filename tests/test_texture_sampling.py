"""The texture sampler (csrc/pgl_texture.c) through the VM's TEX / TEXFETCH / TEXSIZE
instructions, driven through cffi with hand-made pgl_texture descriptors.

Nearest lookups are compared with exact texel values; UNORM8 linear lookups with the
8-bit fixed-point formula the C file documents (exact integers); FLOAT32 linear with
float32 arithmetic at weights that are exact.
"""
import numpy as np
import pytest

from pygl import constants as GL
from pygl._core import ffi, lib
from pygl.glsl.vmcode import encode

LANES = lib.PGL_LANES
T2D, CUBE, T3D, ARRAY = lib.PGL_TEX_2D, lib.PGL_TEX_CUBE, lib.PGL_TEX_3D, lib.PGL_TEX_2D_ARRAY
BIAS, EXPLICIT, GRAD = lib.PGL_TEX_LOD_BIAS, lib.PGL_TEX_LOD_EXPLICIT, lib.PGL_TEX_LOD_GRAD
SHADOW, OFFSET = lib.PGL_TEX_SHADOW, lib.PGL_TEX_OFFSET
NAN, INF = float("nan"), float("inf")


def texture(target, levels, **state):
    """A (cdata pgl_texture[4*2], keep-alive list) with unit 0's entry for `target`
    made from `levels`: arrays (depth, h, w, 4) of uint8, float32, int32 or uint32."""
    table = ffi.new("pgl_texture[8]")
    t = table[target]
    keep = []
    kind = levels[0].dtype
    t.texel = {np.dtype(np.uint8): lib.PGL_TEXEL_UNORM8,
               np.dtype(np.float32): lib.PGL_TEXEL_FLOAT32,
               np.dtype(np.int32): lib.PGL_TEXEL_INT32,
               np.dtype(np.uint32): lib.PGL_TEXEL_UINT32}[kind]
    t.nlevels = len(levels)
    for i, a in enumerate(levels):
        a = np.ascontiguousarray(a)
        p = ffi.from_buffer("uint8_t[]", a)
        keep += [a, p]
        L = t.levels[i]
        L.data, L.size = p, state.pop("size", a.nbytes) if i == 0 else a.nbytes
        L.depth, L.height, L.width = a.shape[:3]
    t.complete = state.pop("complete", 1)
    t.min_filter = state.pop("min_filter", GL.NEAREST)
    t.mag_filter = state.pop("mag_filter", GL.NEAREST)
    t.wrap_s = state.pop("wrap_s", GL.REPEAT)
    t.wrap_t = state.pop("wrap_t", GL.REPEAT)
    t.wrap_r = state.pop("wrap_r", GL.REPEAT)
    t.min_lod, t.max_lod = state.pop("min_lod", -1000.0), state.pop("max_lod", 1000.0)
    t.compare_mode = state.pop("compare_mode", GL.NONE)
    t.compare_func = state.pop("compare_func", GL.LEQUAL)
    t.depth_clamp = state.pop("depth_clamp", 0)
    t.max_anisotropy = state.pop("max_anisotropy", 1.0)
    assert not state, state
    return table, keep


def run(table, instrs, rows, nregs=16, unit=0, nlanes=4, ntextures=8, valid=True):
    """Runs the instructions over nlanes with register rows preset; returns regs."""
    code = encode(instrs + [("END",)])
    uni = np.array([unit], dtype=np.uint32)
    regs = np.zeros((nregs, LANES), dtype=np.uint32)
    for r, v in rows.items():
        v = np.asarray(v)
        regs[r, :len(v)] = v.view(np.uint32) if v.dtype != np.uint32 else v
    p = ffi.new("pgl_program *")
    p.code, p.ncode, p.nregs = ffi.from_buffer("uint32_t[]", code), len(code) // 8, nregs
    p.uniforms, p.nuniforms = ffi.from_buffer("uint32_t[]", uni), 1
    p.textures, p.ntextures = (table if table is not None else ffi.NULL), ntextures
    status = lib.pgl_vm_validate(p)
    assert (status == lib.PGL_OK) == valid
    if not valid:
        return None
    b = ffi.new("int64_t *", 1000)
    assert lib.pgl_vm_run(p, ffi.from_buffer("uint32_t[]", regs), nlanes, b) == lib.PGL_OK
    return regs


def f(*v):
    return np.array(v, dtype=np.float32)


def sample(table, target, coords, flags=0, lod=None, offsets=0, nlanes=None):
    """TEX over len(coords[0]) lanes: coords = per-axis lists; returns (n, 4) float32."""
    n = nlanes or len(coords[0])
    rows = {4 + k: f(*c) for k, c in enumerate(coords)}
    if lod is not None:
        for k, c in enumerate(lod):
            rows[10 + k] = f(*c)
    regs = run(table, [("TEX", 0, 0, target | flags, 4, 10, offsets)], rows, nlanes=n)
    return regs[0:4, :n].T.view(np.float32)


def grid(w, h, depth=1):
    """A UNORM8 level whose texel (x, y, z) is (x*16 + 1, y*16 + 2, z*16 + 3, 255)."""
    a = np.zeros((depth, h, w, 4), dtype=np.uint8)
    a[..., 0] = (np.arange(w) * 16 + 1)[None, None, :]
    a[..., 1] = (np.arange(h) * 16 + 2)[None, :, None]
    a[..., 2] = (np.arange(depth) * 16 + 3)[:, None, None]
    a[..., 3] = 255
    return a


def solid(w, h, value, dtype=np.uint8, depth=1):
    return np.full((depth, h, w, 4), value, dtype=dtype)


# ------------------------------------------------------------------ nearest -------

@pytest.mark.parametrize("wrap,s,expect_x", [
    (GL.REPEAT, [0.1, 0.3, 1.1, -0.1], [0, 1, 0, 3]),
    (GL.CLAMP_TO_EDGE, [-5.0, 0.99, 1.5, 0.5], [0, 3, 3, 2]),
    (GL.MIRRORED_REPEAT, [1.1, 1.9, -0.1, 2.1], [3, 0, 0, 0]),
])
def test_nearest_wrap_modes_exact(wrap, s, expect_x):
    table, keep = texture(T2D, [grid(4, 4)], wrap_s=wrap, wrap_t=wrap)
    out = sample(table, T2D, [s, [0.6] * 4], flags=EXPLICIT, lod=[[0] * 4])
    assert (np.round(out[:, 0] * 255).astype(int) == [x * 16 + 1 for x in expect_x]).all()
    assert (np.round(out[:, 1] * 255) == 2 * 16 + 2).all()
    assert (out[:, 3] == 1.0).all()


INV255 = np.float32(1) / np.float32(255)     # the float nearest 1/255


def test_nearest_value_is_the_texel_times_the_float_of_one_255th():
    # llvmpipe converts 8-bit unorm values as v * (1.0f / 255) (not always the
    # correctly rounded v / 255): texels 1, 17, 33, 49 include a value where they differ
    table, keep = texture(T2D, [grid(4, 4)])
    out = sample(table, T2D, [[0.125, 0.375, 0.625, 0.875], [0.125] * 4], EXPLICIT,
                 [[0] * 4])
    assert out[:, 0].tolist() == (f(1, 17, 33, 49) * INV255).tolist()
    assert out[:, 0].tolist() != (f(1, 17, 33, 49) / np.float32(255)).tolist()


# ------------------------------------------------------------------- linear -------

def lerp8(a, b, w):
    return a + ((b - a) * w + 128) // 256


def test_linear_unorm8_uses_8bit_weights():
    lvl = np.zeros((1, 1, 2, 4), dtype=np.uint8)
    lvl[0, 0, 0] = (0, 255, 10, 255)
    lvl[0, 0, 1] = (255, 0, 200, 255)
    table, keep = texture(T2D, [lvl], min_filter=GL.LINEAR, mag_filter=GL.LINEAR,
                          wrap_s=GL.CLAMP_TO_EDGE, wrap_t=GL.CLAMP_TO_EDGE)
    s = [0.5, 0.6, 0.7013, 0.3]      # u = 2s: weights round(2s * 256) - 128 & 255
    out = sample(table, T2D, [s, [0.5] * 4], EXPLICIT, [[0] * 4])
    for lane, sv in enumerate(s):
        fx = int(np.floor(np.float32(sv) * np.float32(2) * 256 + np.float32(0.5))) - 128
        i0, w = fx >> 8, fx & 255
        if i0 < 0:                    # clamp to edge: both texels are texel 0
            exp = lvl[0, 0, 0].astype(int)
        else:
            exp = [lerp8(int(lvl[0, 0, 0, c]), int(lvl[0, 0, 1, c]), w) for c in range(4)]
        assert np.round(out[lane] * 255).astype(int).tolist() == list(exp)
    assert round(out[0, 0] * 255) == 128        # the midpoint of 0 and 255, as llvmpipe


def test_linear_float_exact_weights_and_repeat_wraps_to_other_edge():
    lvl = np.zeros((1, 2, 2, 4), dtype=np.float32)
    lvl[0, :, :, 0] = [[0.0, 1.0], [2.0, 3.0]]
    table, keep = texture(T2D, [lvl], min_filter=GL.LINEAR, mag_filter=GL.LINEAR)
    # u = 2s - 0.5: s=0.5 -> centre of the 4 texels; s=0 -> between texel 1 and 0 (wrap)
    out = sample(table, T2D, [[0.5, 0.375, 0.0, 0.25], [0.25, 0.25, 0.25, 0.25]],
                 EXPLICIT, [[0] * 4])
    assert out[:, 0].tolist() == [0.5, 0.25, 0.5, 0.0]


# ------------------------------------------------------------------ mipmaps -------

def mip_chain(size, dtype=np.uint8):
    """Levels of size, size/2, ..., 1 with level i filled with 10*(i+1)."""
    levels, i = [], 0
    while size >= 1:
        levels.append(solid(size, size, 10 * (i + 1), dtype))
        size //= 2
        i += 1
    return levels


def quad(s0, t0, dsdx, dtdy):
    """Coordinates of one 2x2 quad: lanes (x,y), (x+1,y), (x,y+1), (x+1,y+1)."""
    return [[s0, s0 + dsdx, s0, s0 + dsdx], [t0, t0, t0 + dtdy, t0 + dtdy]]


@pytest.mark.parametrize("texels_per_pixel,level", [
    (1, 0), (2, 1), (4, 2), (8, 3), (1.414, 0), (1.42, 1), (2.82, 1), (2.9, 2), (0.5, 0)])
def test_implicit_lod_nearest_mipmap_nearest(texels_per_pixel, level):
    # the level changes at rho = 2^k * sqrt(2), as measured on llvmpipe
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.NEAREST_MIPMAP_NEAREST)
    d = texels_per_pixel / 16
    out = sample(table, T2D, quad(0.3, 0.3, d, d))
    assert (np.round(out[:, 0] * 255) == 10 * (level + 1)).all()


def test_lod_uses_the_max_of_x_and_y_derivatives():
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.NEAREST_MIPMAP_NEAREST)
    out = sample(table, T2D, quad(0.3, 0.3, 1 / 16, 4 / 16))
    assert (np.round(out[:, 0] * 255) == 30).all()


def test_trilinear_float_between_levels():
    table, keep = texture(T2D, mip_chain(16, np.float32), min_filter=GL.LINEAR_MIPMAP_LINEAR)
    out = sample(table, T2D, [[0.3] * 4, [0.3] * 4], EXPLICIT, [[1.25, 1.5, 0.0, 9.0]])
    assert out[:, 0].tolist() == [22.5, 25.0, 10.0, 50.0]


@pytest.mark.parametrize("rho,expect", [(1.05, 10), (1.25, 56), (1.5, 113), (1.6, 127),
                                        (1.95, 190)])
def test_implicit_trilinear_matches_llvmpipe(rho, expect):
    # levels alternate 0 / 200; the expected values were read back from Mesa llvmpipe
    # drawing the same lookups (LINEAR_MIPMAP_LINEAR, RGBA8, 64x64 texture)
    levels = [solid(64 >> i, 64 >> i, 200 if i % 2 else 0) for i in range(7)]
    table, keep = texture(T2D, levels, min_filter=GL.LINEAR_MIPMAP_LINEAR,
                          mag_filter=GL.LINEAR)
    d = np.float32(rho / 64)
    out = sample(table, T2D, quad(0.25, 0.25, d, d))
    assert (np.round(out[:, 0] * 255) == expect).all()


def test_trilinear_unorm8_lod_fraction_has_8_bits():
    # min and mag image filters alike: llvmpipe's 8-bit path even with a per-lane LOD
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.LINEAR_MIPMAP_LINEAR,
                          mag_filter=GL.LINEAR)
    out = sample(table, T2D, [[0.3] * 4, [0.3] * 4], EXPLICIT, [[1.25, 1.5, 1.999, 2.0]])
    # levels 1, 2 hold 20, 30: 20 + (10 * floor(frac * 256) + 128) >> 8
    assert np.round(out[:, 0] * 255).astype(int).tolist() == [23, 25, 30, 30]


def test_per_lane_lod_with_unlike_image_filters_blends_in_float():
    # LINEAR_MIPMAP_LINEAR + NEAREST with an explicit LOD: llvmpipe gives every lane its
    # own LOD, which its 8-bit path cannot take with min != mag image filters, so it
    # filters in float (lp_build_sample_soa_code's use_aos); so does pygl
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.LINEAR_MIPMAP_LINEAR)
    lods = np.float32([1.25, 1.5, 1.999, 2.0])
    out = sample(table, T2D, [[0.3] * 4, [0.3] * 4], EXPLICIT, [lods.tolist()])
    frac = lods - np.floor(lods)                         # levels 1, 2 hold 20, 30
    a, b = np.float32(20) * INV255, np.float32(30) * INV255
    # llvmpipe's float lerp is one fused multiply-add, a + frac (b - a) rounded once
    # (exact in float64 here, then rounded to float32)
    fused = (frac.astype(np.float64) * np.float64(b - a) + np.float64(a)).astype(np.float32)
    expect = np.where(lods < 2, fused, b)
    assert out[:, 0].tolist() == expect.tolist()


def test_bias_and_min_max_lod():
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.NEAREST_MIPMAP_NEAREST)
    q = quad(0.3, 0.3, 1 / 16, 1 / 16)               # lambda 0
    out = sample(table, T2D, q, BIAS, [[2.0, 2.0, 2.0, 2.0]])
    assert (np.round(out[:, 0] * 255) == 30).all()
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          min_lod=3.0, max_lod=3.0)
    out = sample(table, T2D, q)
    assert (np.round(out[:, 0] * 255) == 40).all()


def test_mag_filter_applies_at_lod_zero_and_below():
    lvl = np.zeros((1, 1, 2, 4), dtype=np.float32)
    lvl[0, 0, 1, 0] = 1.0
    table, keep = texture(T2D, [lvl], min_filter=GL.NEAREST, mag_filter=GL.LINEAR,
                          wrap_s=GL.CLAMP_TO_EDGE)
    out = sample(table, T2D, [[0.5] * 4, [0.5] * 4], EXPLICIT, [[0.0, -1.0, 0.01, 5.0]])
    assert out[:, 0].tolist() == [0.5, 0.5, 1.0, 1.0]


def test_grad_lod():
    table, keep = texture(T2D, mip_chain(16), min_filter=GL.NEAREST_MIPMAP_NEAREST)
    out = sample(table, T2D, [[0.3] * 4, [0.3] * 4], GRAD,
                 [[1 / 16, 4 / 16, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 8 / 16, 0]])
    assert np.round(out[:, 0] * 255).astype(int).tolist() == [10, 30, 40, 10]


# ------------------------------------------------------------------ targets -------

FACE_DIRS = [(1, 0.1, 0.2), (-1, 0.1, 0.2), (0.1, 1, 0.2), (0.1, -1, 0.2),
             (0.1, 0.2, 1), (0.1, 0.2, -1)]


def cube_faces(n=4):
    a = np.zeros((6, n, n, 4), dtype=np.float32)
    for face in range(6):
        a[face, ..., 0] = face
    return a


def test_cube_face_selection():
    table, keep = texture(CUBE, [cube_faces()])
    dirs = np.array(FACE_DIRS, dtype=np.float32).T
    regs = run(table, [("TEX", 0, 0, CUBE | EXPLICIT, 4, 10, 0)],
               {4: dirs[0], 5: dirs[1], 6: dirs[2], 10: f(*[0] * 6)}, nlanes=6)
    assert regs[0, :6].view(np.float32).tolist() == [0, 1, 2, 3, 4, 5]


def test_cube_texel_orientation_table_3_21():
    a = np.zeros((6, 2, 2, 4), dtype=np.float32)
    a[..., 0] = np.arange(4).reshape(2, 2)      # texel (x, y) holds y*2 + x
    table, keep = texture(CUBE, [a])
    # +X: sc = -rz, tc = -ry: direction (1, -0.5, -0.5) -> s, t = 0.75 -> texel (1, 1)
    # +Y: sc = rx, tc = rz: (-0.5, 1, 0.5) -> s = 0.25, t = 0.75 -> texel (0, 1)
    out = sample(table, CUBE, [[1, -0.5], [-0.5, 1], [-0.5, 0.5]], EXPLICIT, [[0, 0]])
    assert out[:, 0].tolist() == [3.0, 2.0]


def test_cube_seamless_linear_edge_mixes_faces():
    table, keep = texture(CUBE, [cube_faces()], min_filter=GL.LINEAR, mag_filter=GL.LINEAR)
    # on +X at its edge towards +Z (sc = -rz -> s = 0): half from -? face +Z (4)
    out = sample(table, CUBE, [[1.0], [0.0], [0.999999]], EXPLICIT, [[0]])
    assert out[0, 0] == pytest.approx(2.0, abs=0.01)      # (0 + 4) / 2
    assert out[0, 3] == 0.0


def test_3d_nearest_and_linear_between_slices():
    table, keep = texture(T3D, [grid(2, 2, depth=4)], min_filter=GL.NEAREST,
                          wrap_r=GL.CLAMP_TO_EDGE)
    out = sample(table, T3D, [[0.2] * 4, [0.2] * 4, [0.1, 0.3, 0.6, 0.9]], EXPLICIT,
                 [[0] * 4])
    assert np.round(out[:, 2] * 255).astype(int).tolist() == [3, 19, 35, 51]
    lvl = np.zeros((2, 1, 1, 4), dtype=np.float32)
    lvl[1, ..., 0] = 1.0
    table, keep = texture(T3D, [lvl], mag_filter=GL.LINEAR, wrap_r=GL.CLAMP_TO_EDGE)
    out = sample(table, T3D, [[0.5] * 3, [0.5] * 3, [0.5, 0.375, 0.0]], EXPLICIT,
                 [[0] * 3])
    assert out[:, 0].tolist() == [0.5, 0.25, 0.0]


def test_array_layer_is_rounded_and_clamped_never_filtered():
    table, keep = texture(ARRAY, [grid(2, 2, depth=4)], mag_filter=GL.LINEAR)
    out = sample(table, ARRAY, [[0.5] * 6, [0.5] * 6, [1.4, 1.6, -5, 99, 2.5, NAN]],
                 EXPLICIT, [[0] * 6])
    assert np.round(out[:, 2] * 255).astype(int).tolist() == [19, 35, 3, 51, 51, 3]


# ------------------------------------------------------------------- shadow -------

@pytest.mark.parametrize("func,expect", [
    (GL.LEQUAL, [1, 1, 0]), (GL.GEQUAL, [0, 1, 1]), (GL.LESS, [1, 0, 0]),
    (GL.GREATER, [0, 0, 1]), (GL.EQUAL, [0, 1, 0]), (GL.NOTEQUAL, [1, 0, 1]),
    (GL.ALWAYS, [1, 1, 1]), (GL.NEVER, [0, 0, 0])])
def test_shadow_compare_functions(func, expect):
    table, keep = texture(T2D, [solid(2, 2, 0.5, np.float32)],
                          compare_mode=GL.COMPARE_REF_TO_TEXTURE, compare_func=func)
    out = sample(table, T2D, [[0.5] * 3, [0.5] * 3, [0.25, 0.5, 0.75]], EXPLICIT | SHADOW,
                 [[0] * 3])
    assert out[:, 0].tolist() == expect


def test_shadow_linear_filters_the_comparisons_and_ref_clamp():
    lvl = np.zeros((1, 1, 2, 4), dtype=np.float32)
    lvl[0, 0, :, 0] = [0.2, 0.8]
    table, keep = texture(T2D, [lvl], mag_filter=GL.LINEAR, wrap_s=GL.CLAMP_TO_EDGE,
                          compare_mode=GL.COMPARE_REF_TO_TEXTURE, compare_func=GL.LEQUAL,
                          depth_clamp=1)
    out = sample(table, T2D, [[0.5, 0.5], [0.5, 0.5], [0.5, 7.0]], EXPLICIT | SHADOW,
                 [[0, 0]])
    assert out[:, 0].tolist() == [0.5, 0.0]    # (0 + 1)/2; ref clamped to 1 > both


def test_shadow_with_compare_mode_none_returns_depth():
    table, keep = texture(T2D, [solid(2, 2, 0.25, np.float32)])
    out = sample(table, T2D, [[0.5], [0.5], [0.9]], EXPLICIT | SHADOW, [[0]])
    assert out[0, 0] == 0.25


# ------------------------------------------------------------ integer, fetch -------

def test_integer_texture_returns_bits():
    lvl = np.zeros((1, 1, 2, 4), dtype=np.int32)
    lvl[0, 0, 1] = (-7, 2**31 - 1, -2**31, 1)
    table, keep = texture(T2D, [lvl])
    regs = run(table, [("TEX", 0, 0, T2D | EXPLICIT, 4, 10, 0)],
               {4: f(0.75), 5: f(0.5), 10: f(0)}, nlanes=1)
    assert regs[0:4, 0].view(np.int32).tolist() == [-7, 2**31 - 1, -2**31, 1]


def test_texel_fetch_in_and_out_of_range():
    table, keep = texture(T2D, [grid(4, 4), grid(2, 2)])
    xs = np.array([1, 3, 4, -1, 0, 1], dtype=np.int32)
    ys = np.array([2, 3, 0, 0, 0, 1], dtype=np.int32)
    lods = np.array([0, 0, 0, 0, 2, 1], dtype=np.int32)
    regs = run(table, [("TEXFETCH", 0, 0, T2D, 4, 10, 0)], {4: xs, 5: ys, 10: lods},
               nlanes=6)
    r = np.round(regs[0:4, :6].view(np.float32) * 255).astype(int).T
    assert r[0].tolist() == [17, 34, 3, 255]
    assert r[1].tolist() == [49, 50, 3, 255]
    assert r[2].tolist() == [0, 0, 0, 0] and r[3].tolist() == [0, 0, 0, 0]
    assert r[4].tolist() == [0, 0, 0, 0]                  # lod past the levels
    assert r[5].tolist() == [17, 18, 3, 255]              # level 1


def test_texel_fetch_offsets():
    table, keep = texture(T2D, [grid(4, 4)])
    offs = (1 & 0xFF) | ((-1 & 0xFF) << 8)
    regs = run(table, [("TEXFETCH", 0, 0, T2D | OFFSET, 4, 10, offs)],
               {4: np.array([1, 3], np.int32), 5: np.array([2, 2], np.int32)}, nlanes=2)
    r = np.round(regs[0:2, :2].view(np.float32) * 255).astype(int).T
    assert r[0].tolist() == [33, 18] and r[1].tolist() == [0, 0]


def test_texture_offsets_on_sampling():
    table, keep = texture(T2D, [grid(4, 4)], wrap_s=GL.CLAMP_TO_EDGE)
    offs = (2 & 0xFF) | ((-8 & 0xFF) << 8)
    out = sample(table, T2D, [[0.125, 0.875], [0.875, 0.875]], EXPLICIT | OFFSET,
                 [[0, 0]], offsets=offs)
    # x: 0 + 2 = 2, 3 + 2 clamps to 3; y: 3 - 8 = -5 repeats to 3
    assert np.round(out[:, 0] * 255).astype(int).tolist() == [33, 49]
    assert np.round(out[:, 1] * 255).astype(int).tolist() == [50, 50]


def test_texture_size():
    table, keep = texture(ARRAY, [grid(8, 4, depth=3), grid(4, 2, depth=3)])
    regs = run(table, [("TEXSIZE", 0, 0, ARRAY, 4)],
               {4: np.array([0, 1, 2, -1], np.int32)}, nlanes=4)
    assert regs[0:3, :4].view(np.int32).T.tolist() == [[8, 4, 3], [4, 2, 3], [0, 0, 0],
                                                       [0, 0, 0]]


# ------------------------------------------------------------ incomplete, safety ----

def test_incomplete_and_unbound_units_give_0001():
    table, keep = texture(T2D, [grid(4, 4)], complete=0)
    out = sample(table, T2D, [[0.5], [0.5]], EXPLICIT, [[0]])
    assert out[0].tolist() == [0, 0, 0, 1]
    regs = run(table, [("TEX", 0, 0, T2D | EXPLICIT, 4, 10, 0)], {}, unit=5, nlanes=1)
    assert regs[0:4, 0].view(np.float32).tolist() == [0, 0, 0, 1]
    regs = run(None, [("TEX", 0, 0, T2D, 4, 10, 0)], {}, nlanes=1, ntextures=0)
    assert regs[0:4, 0].view(np.float32).tolist() == [0, 0, 0, 1]
    regs = run(table, [("TEX", 0, 0, T2D, 4, 10, 0)], {}, unit=0xFFFFFFFF, nlanes=1)
    assert regs[0:4, 0].view(np.float32).tolist() == [0, 0, 0, 1]


@pytest.mark.parametrize("wrap", [GL.REPEAT, GL.CLAMP_TO_EDGE, GL.MIRRORED_REPEAT])
def test_hostile_coordinates_stay_inside(wrap):
    table, keep = texture(T2D, mip_chain(8), min_filter=GL.LINEAR_MIPMAP_LINEAR,
                          mag_filter=GL.LINEAR, wrap_s=wrap, wrap_t=wrap)
    bad = [NAN, INF, -INF, 3e38, -3e38, 1e-45, 123456.7, -0.0]
    out = sample(table, T2D, [bad, bad[::-1]], BIAS, [[NAN, INF, -INF, 1e30] * 2])
    assert np.isin(np.round(out[:, 0] * 255), [10, 20, 30, 40]).all()
    for target in (CUBE, T3D, ARRAY):
        table, keep = texture(target, [solid(2, 2, 9, depth=6)], mag_filter=GL.LINEAR,
                              min_filter=GL.LINEAR)
        out = sample(table, target, [bad, bad[::-1], bad[2:] + bad[:2]])
        assert (np.round(out[:, 0] * 255) == 9).all()


def test_level_smaller_than_its_dimensions_reads_zeros_not_past_it():
    table, keep = texture(T2D, [grid(4, 4)], size=16)   # only 4 texels readable
    out = sample(table, T2D, [[0.125, 0.125], [0.125, 0.875]], EXPLICIT, [[0, 0]])
    assert np.round(out[0] * 255).astype(int).tolist() == [1, 2, 3, 255]
    assert out[1].tolist() == [0, 0, 0, 0]


@pytest.mark.parametrize("instr,nregs", [
    (("TEX", 13, 0, T2D, 4, 10, 0), 16),               # results past nregs
    (("TEX", 0, 0, CUBE | SHADOW, 13, 10, 0), 16),      # 4 coordinates from 13
    (("TEX", 0, 0, T3D | GRAD, 4, 11, 0), 16),          # 6 gradients from 11
    (("TEX", 0, 0, CUBE | OFFSET, 4, 10, 0), 16),       # no offsets on cubes
    (("TEX", 0, 0, 128, 4, 10, 0), 16),                 # unknown flag
    (("TEX", 0, 1, T2D, 4, 10, 0), 16),                 # uniform index past nuniforms
    (("TEXFETCH", 0, 0, CUBE, 4, 10, 0), 16),           # no texelFetch on cubes
    (("TEXSIZE", 14, 0, T2D, 4), 16),                   # 3 results from 14
])
def test_validation_rejects_out_of_range_operands(instr, nregs):
    run(None, [instr], {}, nregs=nregs, valid=False)


def test_integer_sampler_incomplete_gives_integer_0001():
    INTEGER = lib.PGL_TEX_INTEGER
    for op in (("TEX", 0, 0, T2D | INTEGER, 4, 10, 0), ("TEXFETCH", 0, 0, T2D | INTEGER, 4,
                                                          10, 0)):
        regs = run(None, [op], {}, nlanes=1, ntextures=0)
        assert regs[0:4, 0].tolist() == [0, 0, 0, 1]


# Read back from Mesa llvmpipe: a 2x1 RGBA8 texture (0, 10, 255) | (255, 200, 3), LINEAR,
# CLAMP_TO_EDGE, sampled at s = ((x + 0.5) / 64) * 0.37 + 0.21 for x = 0..63 (float32).
LLVMPIPE_BILINEAR = [
    [0, 0, 0, 0, 0, 0, 0, 2, 5, 8, 11, 14, 17, 19, 22, 25, 28, 31, 34, 37, 40, 43, 46,
     49, 52, 55, 58, 61, 64, 67, 70, 73, 76, 79, 82, 85, 88, 91, 93, 96, 99, 102, 105,
     108, 111, 114, 117, 120, 123, 126, 128, 131, 134, 137, 140, 143, 146, 149, 152, 155,
     158, 161, 164, 166],
    [10, 10, 10, 10, 10, 10, 10, 11, 14, 16, 18, 20, 23, 24, 26, 29, 31, 33, 35, 37, 40,
     42, 44, 46, 49, 51, 53, 55, 58, 60, 62, 64, 66, 69, 71, 73, 75, 78, 79, 81, 83, 86,
     88, 90, 92, 95, 97, 99, 101, 104, 106, 108, 110, 112, 115, 117, 119, 121, 124, 126,
     128, 130, 132, 134],
    [255, 255, 255, 255, 255, 255, 255, 253, 250, 247, 244, 241, 238, 236, 233, 230, 227,
     224, 222, 219, 216, 213, 210, 207, 204, 201, 198, 195, 192, 189, 186, 183, 180, 177,
     174, 171, 168, 165, 163, 161, 158, 155, 152, 149, 146, 143, 140, 137, 134, 131, 128,
     125, 122, 119, 116, 113, 110, 107, 104, 101, 98, 96, 93, 91],
]


def test_bilinear_unorm8_matches_llvmpipe():
    lvl = np.array([[[[0, 10, 255, 255], [255, 200, 3, 255]]]], dtype=np.uint8)
    table, keep = texture(T2D, [lvl], min_filter=GL.LINEAR, mag_filter=GL.LINEAR,
                          wrap_s=GL.CLAMP_TO_EDGE, wrap_t=GL.CLAMP_TO_EDGE)
    x = np.arange(64, dtype=np.float32)
    s = ((x + np.float32(0.5)) / np.float32(64)) * np.float32(0.37) + np.float32(0.21)
    regs = run(table, [("TEX", 0, 0, T2D | EXPLICIT, 4, 10, 0)],
               {4: s, 5: np.full(64, 0.5, np.float32), 10: np.zeros(64, np.float32)},
               nlanes=64)
    got = np.round(regs[0:3, :64].view(np.float32) * 255).astype(int)
    assert got.tolist() == LLVMPIPE_BILINEAR


def test_anisotropic_footprint_samples_along_the_major_axis():
    levels = [grid(16, 16)] + [solid(16 >> i, 16 >> i, 200 + i) for i in range(1, 5)]
    q = quad(0.3, 0.3, 4 / 16, 1 / 16)          # 4 texels/pixel in x, 1 in y
    table, keep = texture(T2D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST)
    iso = sample(table, T2D, q)
    assert (np.round(iso[:, 0] * 255) == 202).all()             # lambda 2
    table, keep = texture(T2D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          max_anisotropy=16.0)
    out = sample(table, T2D, q)
    # N = 4 at lambda 0: lane 0 samples u = 4.8 + 4 * (-0.375, -0.125, 0.125, 0.375)
    # -> texels 3, 4, 5, 6 of level 0 -> (49 + 65 + 81 + 97) / 4
    assert round(float(out[0, 0]) * 255, 3) == 73.0
    table, keep = texture(T2D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          max_anisotropy=2.0)
    out = sample(table, T2D, q)                 # N = 2, lambda 1 -> level 1
    assert (np.round(out[:, 0] * 255) == 201).all()


def aniso_average(values):
    """What four NEAREST samples of these 8-bit values average to: each converted as
    llvmpipe converts (v * (1/255)), then v += s / 4 in float32, in order."""
    v = np.float32(0)
    for x in values:
        v = np.float32(v + np.float32(x) * INV255 / np.float32(4))
    return v


def test_anisotropic_footprint_of_a_3d_texture_spans_r():
    # 4 texels/pixel along r in x, 1 along t in y (exact binary fractions): N = 4 at
    # lambda 0, samples at r * 16 = 5 + 4 * (-0.375 .. 0.375): slices 3, 4, 5, 6
    levels = [grid(16, 16, 16)] + [solid(16 >> i, 16 >> i, 200 + i, depth=16 >> i)
                                   for i in range(1, 5)]
    coords = [[0.5] * 4, [0.3125, 0.3125, 0.375, 0.375], [0.3125, 0.5625, 0.3125, 0.5625]]
    table, keep = texture(T3D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST)
    assert (np.round(sample(table, T3D, coords)[:, 2] * 255) == 202).all()   # lambda 2
    table, keep = texture(T3D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          max_anisotropy=16.0)
    out = sample(table, T3D, coords)
    assert out[0, 2] == aniso_average([z * 16 + 3 for z in (3, 4, 5, 6)])
    assert out[0, 0] == np.float32(8 * 16 + 1) * INV255        # s, t not moved


def cube_mips():
    return [grid(16, 16, 6)] + [solid(16 >> i, 16 >> i, 200 + i, depth=6)
                                for i in range(1, 5)]


def test_anisotropic_footprint_of_a_cube_map_spans_its_face():
    # face +Z: s = (x + 1) / 2, t = (1 - y) / 2; 4 texels/pixel along s in x, 1 along t
    # in y: N = 4 at lambda 0, samples at u = 5 + 4 * (-0.375 .. 0.375): texels 3 .. 6
    dirs = [[-0.375, 0.125, -0.375, 0.125], [0.375, 0.375, 0.25, 0.25], [1.0] * 4]
    table, keep = texture(CUBE, cube_mips(), min_filter=GL.NEAREST_MIPMAP_NEAREST)
    assert (np.round(sample(table, CUBE, dirs)[:, 0] * 255) == 202).all()   # lambda 2
    table, keep = texture(CUBE, cube_mips(), min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          max_anisotropy=16.0)
    out = sample(table, CUBE, dirs)
    expect = aniso_average([x * 16 + 1 for x in (3, 4, 5, 6)])
    assert out[0, 0] == expect
    assert out[0, 2] == np.float32(4 * 16 + 3) * INV255        # still face +Z
    # textureGrad with the same footprint as direction gradients: dP/dx = 2 ds/dx,
    # dP/dy = -2 dt/dy (the major axis taken onto the face)
    grads = [[0.5], [0.0], [0.0], [0.0], [-0.125], [0.0]]
    out = sample(table, CUBE, [[-0.375], [0.375], [1.0]], GRAD, grads)
    assert out[0, 0] == expect
    table, keep = texture(CUBE, cube_mips(), min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          max_anisotropy=2.0)
    out = sample(table, CUBE, dirs)                    # N = 2, lambda 1 -> level 1
    assert (np.round(out[:, 0] * 255) == 201).all()


def test_bias_is_clamped_to_max_texture_lod_bias():
    # lambda 17 from the derivatives; a bias of -1e30 is clamped to -16: lambda 1
    levels = mip_chain(16)
    table, keep = texture(T2D, levels, min_filter=GL.NEAREST_MIPMAP_NEAREST,
                          mag_filter=GL.LINEAR)
    q = quad(0.3, 0.3, 2 ** 17 / 16, 2 ** 17 / 16)     # lambda 17
    out = sample(table, T2D, q, BIAS, [[-1e30] * 4])   # 17 - 16 = 1 -> level 1
    assert (np.round(out[:, 0] * 255) == 20).all()
    assert lib.PGL_MAX_TEXTURE_LOD_BIAS == 16


def test_cube_corner_texel_is_the_average_of_three():
    faces = cube_faces(2)
    faces[2, ..., 0], faces[4, ..., 0] = 3.0, 9.0     # +Y, +Z; +X is 0
    table, keep = texture(CUBE, [faces], min_filter=GL.LINEAR, mag_filter=GL.LINEAR)
    # the corner of +X, +Y, +Z: direction (1, 1, 1) nudged onto +X; the footprint's
    # 4th texel is (0 + 3 + 9) / 3 = 4 (taking it from +Y or +Z would give 3.75 / 5.25)
    out = sample(table, CUBE, [[1.0], [0.9999], [0.9999]], EXPLICIT, [[0]])
    assert out[0, 0] == pytest.approx(4.0, abs=0.01)


def test_clamp_to_edge_with_offsets_far_outside():
    # s = -1.5 on 4 texels with offset +7: u = -6 + 7 = 1 -> texel 1 (not texel 3)
    table, keep = texture(T2D, [grid(4, 4)], wrap_s=GL.CLAMP_TO_EDGE)
    out = sample(table, T2D, [[-1.5, 2.5], [0.1, 0.1]], EXPLICIT | OFFSET, [[0, 0]],
                 offsets=(7 & 0xFF) | ((0 & 0xFF) << 8))
    assert np.round(out[:, 0] * 255).astype(int).tolist() == [17, 49]
