"""Every surface storage and encoding of csrc/pgl_api.h, through the C back end directly
(the harness of tests/test_backend.py: the back end's C files with a fake VM whose
"shaders" copy varyings or constants into the outputs).

Expectations are exact, from independent numpy models of the rules that
csrc/pgl_color_formats.c documents (llvmpipe's, measured with moderngl); the last tests
compare with llvmpipe itself where a renderbuffer of the format can be drawn into.
"""

import numpy as np
import pytest

from test_backend import GL, OP_CONST, S, Target, build_harness

from pygl.webgl.texture_formats import _srgb_to_linear

FMT = dict(NONE=0, RGBA8=1, D24=2, S8=3, RGBA32F=4, RGBA32I=5, RGBA32UI=6, D16=7, D32F=8)
ENC = dict(DEFAULT=0, UNORM=1, SRGB=2, FLOAT=3, INT=4)
INTERP_SMOOTH, INTERP_FLAT, INTERP_CENTROID = 0, 1, 2
DITHER = 1 << 19
HELPERS = """
extern const float pgl_srgb_decode[256];
uint32_t pgl_unorm_bits(float v, int32_t n);
uint32_t pgl_scale_bits(uint32_t u, int32_t src, int32_t dst);
uint8_t pgl_expand8(uint32_t k, int32_t n);
float pgl_unorm_float(float v, int32_t n);
float pgl_half_trunc(float v);
float pgl_ufloat_trunc(float v, int32_t mbits);
uint32_t pgl_srgb_code(float linear);
"""


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return build_harness(tmp_path_factory.mktemp("formats"), "formats", HELPERS)


# ------------------------------------------------------------------ numpy models ----
f32 = np.float32


def unorm_bits(v, n):
    """llvmpipe's float -> n-bit unorm: t = clamp(v) * ((2^n-1)/2^n) + 2^(23-n) in
    float32, the low n mantissa bits."""
    v = np.clip(np.nan_to_num(np.asarray(v, f32)), 0, 1).astype(f32)
    t = (v * f32(((1 << n) - 1) / (1 << n))).astype(f32) + f32(2.0 ** (23 - n))
    return t.astype(f32).view(np.uint32) & ((1 << n) - 1)


def scale_bits(u, src, dst):
    """llvmpipe's scale_bits: shift when the dropped bits are no more than the kept ones
    (and dst != 4), else the float path."""
    u = np.asarray(u, np.uint32)
    if src - dst <= dst and dst != 4:
        return u >> (src - dst)
    return unorm_bits(u.astype(f32) / f32((1 << src) - 1), dst)


def expand8(k, n):
    """k of n bits widened to 8 by bit replication (how the channel is stored)."""
    k = np.asarray(k, np.uint32)
    out = k << (8 - n)
    for shift in range(8 - 2 * n, -n, -n):
        out |= k << shift if shift >= 0 else k >> -shift
    return (out & 0xFF).astype(np.uint8)


def low8(v, n):
    """A channel of n < 8 bits stored in RGBA8, dither off."""
    return expand8(scale_bits(unorm_bits(v, 8), 8, n), n)


def half_trunc(v):
    """float32 -> half truncated toward zero, finite overflow to +-65504, inf/NaN kept."""
    v = np.asarray(v, np.float64)
    a = np.abs(v)
    e = np.floor(np.log2(np.where(a > 0, a, 1.0)))
    step = 2.0 ** (np.maximum(e, -14) - 10)
    with np.errstate(invalid="ignore"):
        q = np.floor(a / step) * step
    q = np.where(a >= 65504, 65504.0, q)
    q = np.where(np.isinf(a) | np.isnan(a), a, q)
    return np.copysign(q, v).astype(f32)


def ufloat_trunc(v, mbits):
    v = np.asarray(v, np.float64)
    largest = (2 - 2.0 ** -mbits) * 2 ** 15
    a = np.where(v > 0, v, 0.0)
    e = np.floor(np.log2(np.where(a > 0, a, 1.0)))
    step = 2.0 ** (np.maximum(e, -14) - mbits)
    with np.errstate(invalid="ignore"):
        q = np.minimum(np.floor(a / step) * step, largest)
    q = np.where(np.isposinf(v), np.inf, q)
    return np.where(np.isnan(v), np.nan, q).astype(f32)


SRGB_DECODE = _srgb_to_linear(np.arange(256) / 255.0).astype(f32)
SRGB_MID = _srgb_to_linear((np.arange(255) + 0.5) / 255.0)


def srgb_code(v):
    v = np.clip(np.nan_to_num(np.asarray(v, f32)), 0, 1).astype(np.float64)
    return np.searchsorted(SRGB_MID, v, side="right")


def rgb10a2(v, n):
    k = scale_bits(unorm_bits(v, 16), 16, n)
    return (k.astype(np.float64) / ((1 << n) - 1)).astype(f32)


# ------------------------------------------------------------------ harness ---------
DTYPE = {FMT["RGBA8"]: np.uint8, FMT["RGBA32F"]: np.float32, FMT["RGBA32I"]: np.int32,
         FMT["RGBA32UI"]: np.uint32}


class Fb(Target):
    """A Target whose color buffers are surfaces of any storage/encoding."""

    def __init__(self, lib, w=4, h=4, samples=1, depth=None, stencil=False):
        super().__init__(lib, w, h, samples, depth=depth is not None, stencil=stencil)
        self.colors = {}
        if depth is not None:
            self.depth = np.zeros((h, w, samples), np.uint32)
            self._surface(self.d.depth, self.depth, FMT[depth])
        self.d.color_regs = [-1] * 8
        self.d.color[0].format = 0

    def color_surface(self, i, fmt, enc="DEFAULT", bits=(0, 0, 0, 0), absent=0, fill=0,
                      reg=None):
        arr = np.full((self.h, self.w, self.samples, 4), fill, DTYPE[FMT[fmt]])
        s = self.d.color[i]
        s.data = self.ffi.cast("uint8_t *", self.ffi.from_buffer(arr))
        s.width, s.height, s.samples, s.format = self.w, self.h, self.samples, FMT[fmt]
        s.encoding, s.bits, s.absent = ENC[enc], list(bits), absent
        regs = list(self.d.color_regs)
        regs[i] = 8 + 4 * i if reg is None else reg
        self.d.color_regs = regs
        self.colors[i] = arr
        return arr

    def const_words(self, words_per_buffer):
        """The fragment shader writes constant bits: {buffer: 4 uint32 words}."""
        self.shader_varyings(0)
        prog = []
        for i, words in words_per_buffer.items():
            prog += [(OP_CONST, 8 + 4 * i + c, int(words[c]) & 0xFFFFFFFF) for c in range(4)]
        self._program(prog, nregs=40)

    def const_color(self, rgba, i=0):
        self.const_words({i: np.array(rgba, f32).view(np.uint32)})

    def fill(self, z=0.5):
        """One triangle over the whole surface."""
        w, h = self.w, self.h
        return self.tri((-1, -1), (3 * w, -1), (-1, 3 * h), z=z)

    def at_pixel(self, x, y, words_per_buffer, z=0.5):
        """Draws constant words into the one pixel (x, y) (a scissored full draw)."""
        self.const_words(words_per_buffer)
        self.d.scissor_enable, self.d.scissor = 1, [x, y, 1, 1]
        r = self.fill(z)
        self.d.scissor_enable = 0
        return r


def fbits(v):
    return np.array(v, f32).view(np.uint32)


def pixels_of(fb, values, i=0):
    """Writes value k of `values` (4 floats each) into pixel (k % w, k // w)."""
    for k, v in enumerate(values):
        assert fb.at_pixel(k % fb.w, k // fb.w, {i: fbits(v)}) == 0
    return fb.colors[i][:, :, 0].reshape(-1, 4)[:len(values)]


EDGE = np.array([0.0, 1.0, -0.5, 2.0, np.nan, 0.5, 1 / 3, 0.03125, 0.0625 - 1e-7, 0.96875,
                 0.515, 0.98, 7 / 15 + 1e-6, 0.0196, 0.2, 0.8], f32)


# ------------------------------------------------------------------ conversions -----
def test_conversion_helpers_match_models(lib):
    ffi, L = lib
    rng = np.random.default_rng(5)
    v = np.concatenate([EDGE, rng.random(300).astype(f32),
                        ((np.arange(256) + 0.5) / 255).astype(f32)])
    for n in (1, 2, 4, 5, 6, 8, 10, 16):
        assert [L.pgl_unorm_bits(float(x), n) for x in v] == list(unorm_bits(v, n))
    for src, dst in ((8, 1), (8, 4), (8, 5), (8, 6), (16, 10), (16, 2)):
        u = np.arange(1 << src, dtype=np.uint32)[::(1 << src) // 256 or 1]
        assert [L.pgl_scale_bits(int(x), src, dst) for x in u] == list(scale_bits(u, src, dst))
    for n in (1, 4, 5, 6):
        k = np.arange(1 << n)
        assert [L.pgl_expand8(int(x), n) for x in k] == list(expand8(k, n))
        # the stored 8-bit value narrows back to k (a blend of ONE, ZERO keeps it)
        assert list(scale_bits(expand8(k, n), 8, n)) == list(k)
    h = np.concatenate([rng.standard_normal(300).astype(f32) * 3000,
                        np.array([65504, 65519.99, 65520, 1e6, -1e6, np.inf, -np.inf, 2051,
                                  3e-8, 2 ** -24, 2 ** -25, 8.9e-8, -8.9e-8, 6.1e-5,
                                  2 ** -14, 0.0, -0.0], f32)])
    got = np.array([L.pgl_half_trunc(float(x)) for x in h], f32)
    assert np.array_equal(got, half_trunc(h))
    assert np.isnan(L.pgl_half_trunc(float("nan")))
    assert np.signbit(L.pgl_half_trunc(-0.0))
    u = np.concatenate([np.abs(h), -np.abs(h[:20]), [2 ** -20, 2 ** -19, 1.5 * 2 ** -20]]).astype(f32)
    for mb in (6, 5):
        got = np.array([L.pgl_ufloat_trunc(float(x), mb) for x in u], f32)
        assert np.array_equal(got, ufloat_trunc(u, mb))
        assert np.isnan(L.pgl_ufloat_trunc(float("nan"), mb))
    assert L.pgl_ufloat_trunc(1.015625, 6) == 1.015625 and L.pgl_ufloat_trunc(1.015625, 5) == 1.0
    assert L.pgl_ufloat_trunc(65504.0, 6) == 65024.0 and L.pgl_ufloat_trunc(65504.0, 5) == 64512.0
    for x in (0.1, 0.5, 0.7345772, 0.0856):
        assert L.pgl_unorm_float(x, 10) == rgb10a2(x, 10)


def test_srgb_tables_round_trip(lib):
    ffi, L = lib
    dec = np.array([L.pgl_srgb_decode[k] for k in range(256)], f32)
    assert np.array_equal(dec, SRGB_DECODE)   # what texture uploads store
    assert [L.pgl_srgb_code(float(x)) for x in dec] == list(range(256))
    mids = SRGB_MID.astype(f32)
    below = np.nextafter(mids, f32(0))
    assert [L.pgl_srgb_code(float(x)) for x in below] == list(srgb_code(below))
    assert list(srgb_code(below)) == list(range(255))   # a midpoint rounds up, just below down
    assert L.pgl_srgb_code(-1.0) == 0 and L.pgl_srgb_code(2.0) == 255
    assert L.pgl_srgb_code(float("nan")) == 0


# ------------------------------------------------------------------ writes ----------
@pytest.mark.parametrize("name,bits", [("RGBA4", (4, 4, 4, 4)), ("RGB5_A1", (5, 5, 5, 1)),
                                       ("RGB565", (5, 6, 5, 0))])
def test_low_precision_write_exact(lib, name, bits):
    fb = Fb(lib, 4, 4)
    absent = 8 if bits[3] == 0 else 0
    fb.color_surface(0, "RGBA8", "UNORM", bits, absent, fill=7)
    vals = np.stack([EDGE, EDGE[::-1], np.roll(EDGE, 3), np.roll(EDGE, 7)], -1)
    fb.d.dither = 0
    got = pixels_of(fb, vals)
    for c, n in enumerate(bits):
        expect = low8(vals[:, c], n) if n else np.full(16, 7)
        assert list(got[:, c]) == list(expect), (name, c)
    assert fb.stats().stages & DITHER == 0


def test_dither_rgba4_exact_and_stage(lib):
    bayer = np.array([[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]])
    v = np.array([0.3, 0.52, 0.77, 0.1], f32)
    u8 = unorm_bits(v, 8).astype(np.int64)
    fb = Fb(lib, 4, 4)
    arr = fb.color_surface(0, "RGBA8", "UNORM", (4, 4, 4, 4))
    fb.const_color(v)
    fb.d.dither = 1
    assert fb.fill() == 0
    assert fb.stats().stages & DITHER
    for y in range(4):
        for x in range(4):
            k = (32 * u8 * 15 + 255 * (2 * bayer[y, x] + 1)) // (32 * 255)
            assert list(arr[y, x, 0]) == list(expand8(k, 4)), (x, y)
    assert len({tuple(arr[y, x, 0]) for y in range(4) for x in range(4)}) > 1
    # the mean over the 16 positions is close to the color (what dithering is for)
    assert np.all(np.abs(arr[:, :, 0].reshape(-1, 4).mean(0) / 255 - v) < 1 / 30)
    fb.d.dither = 0
    assert fb.fill() == 0
    assert np.all(arr[:, :, 0] == low8(v, 4))
    assert fb.stats().stages & DITHER == 0
    # an 8-bit target: DITHER changes nothing and runs no stage
    fb8 = Fb(lib, 4, 4)
    a8 = fb8.color_surface(0, "RGBA8")
    fb8.const_color(v)
    fb8.d.dither = 1
    assert fb8.fill() == 0
    assert np.all(a8[:, :, 0] == unorm_bits(v, 8)) and fb8.stats().stages & DITHER == 0


def test_float_writes_exact(lib):
    fb = Fb(lib, 4, 4)
    vals = np.array([[2.5, -1.0, np.inf, 1e30], [65520, 2051, 3e-8, -70000],
                     [0.1, 1 / 3, -0.5, 65504], [np.nan, -np.inf, 1.0009765625, 2 ** -20]], f32)
    fb.color_surface(0, "RGBA32F")
    got = pixels_of(fb, vals)
    assert np.array_equal(got, vals, equal_nan=True)      # float32: unclamped, as is
    fb = Fb(lib, 4, 4)
    fb.color_surface(0, "RGBA32F", "FLOAT", (16, 16, 16, 16))
    assert np.array_equal(pixels_of(fb, vals), half_trunc(vals), equal_nan=True)
    fb = Fb(lib, 4, 4)
    fb.color_surface(0, "RGBA32F", "FLOAT", (11, 11, 10, 0), absent=8, fill=1.0)
    got = pixels_of(fb, vals)
    for c, mb in enumerate((6, 6, 5)):
        assert np.array_equal(got[:, c], ufloat_trunc(vals[:, c], mb), equal_nan=True)
    assert np.all(got[:, 3] == 1.0)                        # absent alpha kept


def test_rgb10a2_and_srgb_writes_exact(lib):
    vals = np.stack([EDGE, EDGE[::-1], np.roll(EDGE, 5), np.roll(EDGE, 9)], -1)
    fb = Fb(lib, 4, 4)
    fb.color_surface(0, "RGBA32F", "UNORM", (10, 10, 10, 2))
    got = pixels_of(fb, vals)
    for c, n in enumerate((10, 10, 10, 2)):
        assert np.array_equal(got[:, c], rgb10a2(vals[:, c], n)), c
    fb = Fb(lib, 4, 4)
    fb.color_surface(0, "RGBA32F", "SRGB", (8, 8, 8, 8))
    lin = np.stack([SRGB_MID[::16].astype(f32)[:16], np.nextafter(SRGB_MID[::16].astype(f32)[:16], 0),
                    EDGE, EDGE[::-1]], -1)
    got = pixels_of(fb, lin)
    for c in range(3):
        assert np.array_equal(got[:, c], SRGB_DECODE[srgb_code(lin[:, c])]), c
    assert np.array_equal(got[:, 3], (unorm_bits(lin[:, 3], 8) / 255.0).astype(f32))


def test_absent_channels_and_color_mask_fold(lib):
    fb = Fb(lib, 2, 2)
    arr = fb.color_surface(0, "RGBA8", absent=0b1110, fill=9)     # R8
    fb.const_color((0.5, 0.5, 0.5, 0.5))
    assert fb.fill() == 0
    assert list(arr[0, 0, 0]) == [128, 9, 9, 9]
    assert fb.stats().stages & S["COLOR_MASK"] == 0                # no user mask
    fb.d.color_mask = [0, 1, 1, 1]                                 # nothing of R8 left
    arr[:] = 3
    assert fb.fill() == 0
    assert np.all(arr == 3) and fb.stats().samples_written == 0


def test_float_blending_unclamped(lib):
    fb = Fb(lib, 2, 2)
    arr = fb.color_surface(0, "RGBA32F", fill=1.5)
    fb.const_color((2.25, -3.0, 0.5, 4.0))
    d = fb.d
    d.blend_enable = 1
    d.blend_src_rgb, d.blend_dst_rgb = GL["CONSTANT_COLOR"], GL["ONE"]
    d.blend_src_alpha, d.blend_dst_alpha = GL["ONE"], GL["ONE_MINUS_SRC_ALPHA"]
    d.blend_color = [2.0, -1.0, 10.0, 0.5]
    assert fb.fill() == 0
    s, k, dst = np.array([2.25, -3.0, 0.5], f32), np.array([2.0, -1.0, 10.0], f32), f32(1.5)
    assert list(arr[0, 0, 0, :3]) == list(s * k + dst)
    assert arr[0, 0, 0, 3] == f32(4.0) + f32(1.5) * (f32(1) - f32(4.0))
    assert fb.stats().stages & S["BLEND"] and fb.stats().fragments_blended == 4
    d.blend_eq_rgb = GL["MAX"]                                     # factors ignored
    arr[:] = 1.5
    assert fb.fill() == 0
    assert list(arr[1, 1, 0, :3]) == [2.25, 1.5, 1.5]
    # half target: the float result truncated to half
    fb = Fb(lib, 2, 2)
    arr = fb.color_surface(0, "RGBA32F", "FLOAT", (16, 16, 16, 16), fill=0.1)
    fb.const_color((1 / 3, 60000, 0.2, 1))
    fb.d.blend_enable = 1
    fb.d.blend_dst_rgb = fb.d.blend_dst_alpha = GL["ONE"]
    assert fb.fill() == 0
    assert list(arr[0, 0, 0]) == list(half_trunc(np.array([1 / 3, 60000, 0.2, 1], f32) + f32(0.1)))


def replicate(k, n, to):
    k = np.asarray(k, np.int64)
    r, sh = np.zeros_like(k), to - n
    while sh > -n:
        r |= (k << sh) if sh >= 0 else (k >> -sh)
        sh -= n
    return r & ((1 << to) - 1)


def mul_norm(a, b, n):
    t = np.asarray(a, np.int64) * b
    return (t + (t >> n) + (1 << (n - 1))) >> n


def test_fixed_point_float_targets_blend_clamped(lib):
    # RGB10_A2 blends in unorm16 like llvmpipe: the source by the unorm rule, the stored
    # k widened by replication, Blinn products, the sum saturated, narrowed as a write
    fb = Fb(lib, 2, 2)
    arr = fb.color_surface(0, "RGBA32F", "UNORM", (10, 10, 10, 2))
    bits = (10, 10, 10, 2)
    k = [scale_bits(unorm_bits(v, 16), 16, n) for v, n in zip((0.3, 0.9, 0.5, 0.7), bits)]
    arr[:] = [f32(int(kk) / ((1 << n) - 1)) for kk, n in zip(k, bits)]
    fb.const_color((0.6, 1.5, -2.0, 0.4))
    d = fb.d
    d.blend_enable = 1
    d.blend_src_rgb = d.blend_src_alpha = GL["SRC_ALPHA"]
    d.blend_dst_rgb = d.blend_dst_alpha = GL["ONE_MINUS_SRC_ALPHA"]
    assert fb.fill() == 0
    s16 = unorm_bits(np.array([0.6, 1.5, -2.0, 0.4], f32), 16).astype(np.int64)
    d16 = np.array([replicate(kk, n, 16) for kk, n in zip(k, bits)])
    res = np.minimum(mul_norm(s16, s16[3], 16) + mul_norm(d16, 65535 - s16[3], 16), 65535)
    for c, n in enumerate(bits):
        kk = scale_bits(res[c], 16, n)
        assert arr[1, 0, 0, c] == f32(int(kk) / ((1 << n) - 1)), c
    # sRGB: blending in linear space on the stored (decoded) values
    fb = Fb(lib, 2, 2)
    arr = fb.color_surface(0, "RGBA32F", "SRGB", (8, 8, 8, 8))
    arr[:] = SRGB_DECODE[[200, 40, 128, 255]]
    arr[..., 3] = 0.5
    dst = arr[0, 0, 0].copy()
    fb.const_color((0.25, 0.9, 0.01, 0.5))
    d = fb.d
    d.blend_enable = 1
    d.blend_src_rgb = d.blend_src_alpha = GL["SRC_ALPHA"]
    d.blend_dst_rgb = d.blend_dst_alpha = GL["ONE_MINUS_SRC_ALPHA"]
    assert fb.fill() == 0
    s = np.array([0.25, 0.9, 0.01, 0.5], f32)
    res = np.clip(s * f32(0.5) + dst * f32(0.5), 0, 1).astype(f32)
    assert list(arr[0, 1, 0, :3]) == list(SRGB_DECODE[srgb_code(res[:3])])
    assert arr[0, 1, 0, 3] == f32(unorm_bits(res[3], 8) / 255.0)


def test_integer_writes_clamped_never_blended(lib):
    fb = Fb(lib, 2, 2)
    i8 = fb.color_surface(0, "RGBA32I", "INT", (8, 8, 8, 8))
    u10 = fb.color_surface(1, "RGBA32UI", "INT", (10, 10, 10, 2))
    i32 = fb.color_surface(2, "RGBA32I", "INT", (32, 32, 32, 32))
    w = np.array([300, -300, -128, 127], np.int32).view(np.uint32)
    wu = np.array([0xFFFFFFFF, 1023, 1024, 5], np.uint32)
    fb.const_words({0: w, 1: wu, 2: np.array([2 ** 31 - 1, -2 ** 31, 70000, -1], np.int32).view(np.uint32)})
    d = fb.d
    d.blend_enable = 1                                             # ignored: integer
    d.blend_src_rgb = d.blend_src_alpha = GL["ZERO"]
    d.blend_dst_rgb = d.blend_dst_alpha = GL["ONE"]
    assert fb.fill() == 0
    assert list(i8[0, 0, 0]) == [127, -128, -128, 127]
    assert list(u10[1, 1, 0]) == [1023, 1023, 1023, 3]
    assert list(i32[0, 1, 0]) == [2 ** 31 - 1, -2 ** 31, 70000, -1]
    st = fb.stats()
    assert st.stages & S["BLEND"] == 0 and st.fragments_blended == 0 and st.samples_written == 4
    d.color_mask = [1, 0, 1, 0]
    i8[:] = 5
    assert fb.fill() == 0
    assert list(i8[0, 0, 0]) == [127, 5, -128, 5] and fb.stats().stages & S["COLOR_MASK"]


def test_mrt_three_formats_one_draw(lib):
    fb = Fb(lib, 4, 2)
    a8 = fb.color_surface(0, "RGBA8")
    ah = fb.color_surface(3, "RGBA32F", "FLOAT", (16, 16, 16, 16))
    ai = fb.color_surface(5, "RGBA32UI", "INT", (16, 16, 16, 16))
    fb.const_words({0: fbits((0.2, 0.4, 0.6, 0.8)), 3: fbits((2051, -0.1, 7, 70000)),
                    5: np.array([1, 65536, 65535, 0xFFFFFFFF], np.uint32)})
    fb.d.blend_enable = 1                      # 8-bit and half blended (ONE, ZERO), int not
    assert fb.fill() == 0
    assert np.all(a8[:, :, 0] == unorm_bits([0.2, 0.4, 0.6, 0.8], 8))
    assert np.array_equal(ah[:, :, 0], np.broadcast_to(half_trunc(np.array([2051, -0.1, 7, 70000], f32)), (2, 4, 4)))
    assert np.all(ai[:, :, 0] == [1, 65535, 65535, 65535])
    st = fb.stats()
    assert st.samples_written == 8 and st.fragments_blended == 8
    assert st.stages & (S["BLEND"] | S["WRITE"]) == S["BLEND"] | S["WRITE"]


# ------------------------------------------------------------------ depth -----------
def d16(z):
    return int(unorm_bits(np.float32(z), 16))


def test_depth_d16_and_d32f_equal_depth_edges(lib):
    z = np.float32(0.4)
    z2 = np.nextafter(z, np.float32(1))        # same D16 value, a different float
    assert d16(z) == d16(z2)
    for fmt, stored in (("D16", d16(z)), ("D32F", int(np.float32(z).view(np.uint32)))):
        fb = Fb(lib, 2, 2, depth=fmt)
        a = fb.color_surface(0, "RGBA8")
        fb.depth[:] = 0xFFFFFFFF if fmt == "D32F" else 0xFFFF
        fb.d.depth_test, fb.d.depth_func = 1, GL["LESS"]
        if fmt == "D32F":
            fb.depth[:] = np.float32(1.0).view(np.uint32)
        fb.const_color((1, 0, 0, 1))
        assert fb.fill(z=float(z)) == 0
        assert np.all(fb.depth == stored), fmt
        fb.const_color((0, 1, 0, 1))
        assert fb.fill(z=float(z)) == 0                          # equal: LESS fails
        assert np.all(a[..., 1] == 0) and fb.stats().fragments_depth_failed == 4
        fb.d.depth_func = GL["LEQUAL"]
        assert fb.fill(z=float(z)) == 0
        assert np.all(a[..., 1] == 255)
        fb.d.depth_func = GL["LESS"]
        fb.const_color((0, 0, 1, 1))
        assert fb.fill(z=float(z2)) == 0                         # nextafter: never less
        assert np.all(a[..., 2] == 0)
        fb.d.depth_func = GL["GREATER"]
        assert fb.fill(z=float(z2)) == 0                         # greater only as a float
        assert np.all(a[..., 2] == (255 if fmt == "D32F" else 0)), fmt


def test_depth_formats_late_and_multisampled(lib):
    fb = Fb(lib, 2, 2, samples=4, depth="D16")
    fb.color_surface(0, "RGBA8")
    fb.depth[:] = 0xFFFF
    fb.d.depth_test, fb.d.depth_func = 1, GL["LESS"]
    fb.d.discard_reg = 30                                        # forces late depth
    fb.const_color((1, 1, 1, 1))
    assert fb.fill(z=0.75) == 0
    assert np.all(fb.depth == d16(0.75)) and fb.stats().stages & S["LATE_DEPTH"]


def test_polygon_offset_units_per_format(lib):
    z = np.float32(0.5)
    for fmt, expect in (("D16", d16(np.float32(z + np.float32(2 / 65535)))),
                        ("D24", int(np.rint(np.float32(z + np.float32(2 / 16777215)) * np.float32(16777215)))),
                        ("D32F", int((z + np.float32(2.0 ** -24)).view(np.uint32)))):
        fb = Fb(lib, 2, 2, depth=fmt)
        fb.color_surface(0, "RGBA8")
        fb.d.depth_test, fb.d.depth_func = 1, GL["ALWAYS"]
        fb.d.polygon_offset_enable, fb.d.polygon_offset_units = 1, 1.0
        fb.const_color((1, 1, 1, 1))
        assert fb.fill(z=float(z)) == 0
        assert np.all(fb.depth == expect), (fmt, fb.depth[0, 0], expect)


# ------------------------------------------------------------------ clears ----------
def clear(lib, colors=(), depth=None, mask=(1, 1, 1, 1), value=(0, 0, 0, 0), bits=(0, 0, 0, 0),
          zvalue=0.0, scissor=None):
    ffi, L = lib
    c = ffi.new("pgl_clear_args *")
    keep = []
    for i, (arr, fmt, enc, b, absent) in enumerate(colors):
        s = c.color[i]
        buf = ffi.from_buffer(arr)
        keep.append(buf)
        s.data = ffi.cast("uint8_t *", buf)
        s.height, s.width, s.samples = arr.shape[0], arr.shape[1], arr.shape[2]
        s.format, s.encoding, s.bits, s.absent = FMT[fmt], ENC[enc], list(b), absent
    if depth is not None:
        arr, fmt = depth
        buf = ffi.from_buffer(arr)
        keep.append(buf)
        c.depth.data = ffi.cast("uint8_t *", buf)
        c.depth.height, c.depth.width, c.depth.samples = arr.shape
        c.depth.format = FMT[fmt]
    c.color_mask, c.color_value, c.color_bits, c.depth_value = list(mask), list(value), \
        list(bits), zvalue
    if scissor:
        c.scissor_enable, c.scissor = 1, list(scissor)
    L.pgl_clear(c)


def test_clear_every_color_storage_with_mask_and_scissor(lib):
    v = (0.3, 0.7, 2.0, 0.45)
    mask = (1, 0, 1, 1)
    rgba8 = np.full((3, 4, 2, 4), 9, np.uint8)
    r565 = np.full((3, 4, 2, 4), 9, np.uint8)
    half = np.full((3, 4, 2, 4), 9, np.float32)
    srgb = np.full((3, 4, 2, 4), 9, np.float32)
    r10 = np.full((3, 4, 2, 4), 9, np.float32)
    f11 = np.full((3, 4, 2, 4), 9, np.float32)
    clear(lib, [(rgba8, "RGBA8", "DEFAULT", (0,) * 4, 0),
                (r565, "RGBA8", "UNORM", (5, 6, 5, 0), 8),
                (half, "RGBA32F", "FLOAT", (16,) * 4, 0),
                (srgb, "RGBA32F", "SRGB", (8,) * 4, 0),
                (r10, "RGBA32F", "UNORM", (10, 10, 10, 2), 0),
                (f11, "RGBA32F", "FLOAT", (11, 11, 10, 0), 8)],
          mask=mask, value=v, scissor=(1, 1, 2, 5))
    va = np.array(v, f32)
    inside = np.zeros((3, 4), bool)
    inside[1:3, 1:3] = True
    expect = {
        "rgba8": (rgba8, unorm_bits(va, 8)),
        "r565": (r565, [low8(va[0], 5), 9, low8(va[2], 5), 9]),
        "half": (half, half_trunc(va)),
        "srgb": (srgb, list(SRGB_DECODE[srgb_code(va[:3])]) + [unorm_bits(va[3], 8) / 255.0]),
        "r10": (r10, [rgb10a2(va[c], n) for c, n in enumerate((10, 10, 10, 2))]),
        "f11": (f11, [ufloat_trunc(va[0], 6), 9, ufloat_trunc(va[2], 5), 9]),
    }
    for name, (arr, e) in expect.items():
        e = np.array(e, arr.dtype)
        for c in range(4):
            want = np.where(inside[..., None], e[c] if mask[c] else 9, 9)
            assert np.array_equal(arr[..., c], np.broadcast_to(want, arr.shape[:3])), (name, c)


def test_clear_integer_and_depth_storages(lib):
    i8 = np.full((2, 2, 1, 4), 7, np.int32)
    u16 = np.full((2, 2, 1, 4), 7, np.uint32)
    bits = np.array([300, -300, 5, 0xFFFFFFFF], np.int64).astype(np.uint32)
    clear(lib, [(i8, "RGBA32I", "INT", (8,) * 4, 0), (u16, "RGBA32UI", "INT", (16,) * 4, 0)],
          mask=(1, 1, 0, 1), bits=bits)
    assert list(i8[0, 0, 0]) == [127, -128, 7, -1]
    assert list(u16[1, 1, 0]) == [300, 65535, 7, 65535]
    for fmt, z, expect in (("D16", 0.3, d16(0.3)), ("D24", 0.3, int(np.rint(f32(0.3) * f32(16777215)))),
                           ("D32F", 0.3, int(f32(0.3).view(np.uint32))), ("D32F", -2.0, 0),
                           ("D16", 5.0, 0xFFFF)):
        dz = np.zeros((2, 3, 2), np.uint32)
        clear(lib, depth=(dz, fmt), zvalue=z, scissor=(0, 1, 3, 1))
        assert np.all(dz[1] == expect) and np.all(dz[0] == 0), fmt


# ------------------------------------------------------------------ resolve ---------
def test_resolve_converts_back_to_the_format(lib):
    ffi, L = lib

    def resolve(arr, fmt, enc, bits, absent=0):
        s = ffi.new("pgl_surface *")
        buf = ffi.from_buffer(arr)
        s.data = ffi.cast("uint8_t *", buf)
        s.height, s.width, s.samples = arr.shape[:3]
        s.format, s.encoding, s.bits, s.absent = FMT[fmt], ENC[enc], list(bits), absent
        out = np.zeros((arr.shape[0], arr.shape[1], 4), arr.dtype)
        L.pgl_resolve(s, 0, 0, arr.shape[1], arr.shape[0], ffi.cast("uint8_t *", ffi.from_buffer(out)),
                      out.strides[0])
        return out

    a = np.zeros((1, 1, 4, 4), np.uint8)
    a[0, 0, :2] = expand8(31, 5)                   # half the samples at 1.0, half at 0
    a[..., 3] = 255
    out = resolve(a, "RGBA8", "UNORM", (5, 6, 5, 0), 8)
    assert list(out[0, 0]) == [low8(128 / 255, 5), low8(128 / 255, 6), low8(128 / 255, 5), 255]
    h = np.zeros((1, 1, 4, 4), np.float32)
    h[0, 0, 0] = 1.0
    h[0, 0, 1] = 0.1
    out = resolve(h, "RGBA32F", "FLOAT", (16,) * 4)
    assert out[0, 0, 0] == half_trunc(f32(1.1) / f32(4))
    f = resolve(h, "RGBA32F", "DEFAULT", (0,) * 4)
    assert f[0, 0, 0] == (f32(1.0) + f32(0.1)) / f32(4)
    i = np.arange(16, dtype=np.int32).reshape(1, 1, 4, 4)
    assert list(resolve(i, "RGBA32I", "INT", (8,) * 4)[0, 0]) == [0, 1, 2, 3]   # sample 0


# ------------------------------------------------------------------ centroid --------
def centroid_fb(lib, samples, interp):
    fb = Fb(lib, 16, 16, samples=samples)
    arr = fb.color_surface(0, "RGBA32F", fill=-1.0)
    fb.shader_varyings(4)
    fb.d.color_regs = [8] + [-1] * 7
    il = fb.ffi.new("int32_t[]", [interp] * 4)
    fb.keep.append(il)
    fb.d.varying_interp = il
    # u = x / 16: exact barycentrics (l1 = x / 16 with these vertices), w = 1
    assert fb.draw("tri", [(0, 0, 0.5, 1, 1, 0, 0, 0, 1), (16, 0, 0.5, 1, 1, 1, 0, 0, 1),
                           (0, 16, 0.5, 1, 1, 0, 0, 0, 1)]) == 0
    return arr


def test_centroid_msaa_edge_pixel(lib):
    # pixel (7, 8) on the edge x + y = 16: 4x samples (0.375,0.125) (0.875,0.375)
    # (0.125,0.625) (0.625,0.875): samples 0 and 2 covered; centroid = sample 0
    arr = centroid_fb(lib, 4, INTERP_CENTROID)
    px = arr[8, 7, :, 0]
    assert list(px) == [7.375 / 16, -1.0, 7.375 / 16, -1.0]
    assert list(arr[2, 2, :, 0]) == [2.5 / 16] * 4             # fully covered: the centre
    smooth = centroid_fb(lib, 4, INTERP_SMOOTH)
    assert list(smooth[8, 7, :, 0]) == [7.5 / 16, -1.0, 7.5 / 16, -1.0]
    interior = np.all(arr != -1.0, axis=(2, 3))
    assert np.array_equal(arr[interior], smooth[interior])   # interior pixels unchanged
    # single-sampled: centroid is the centre
    one = centroid_fb(lib, 1, INTERP_CENTROID)
    assert np.array_equal(one, centroid_fb(lib, 1, INTERP_SMOOTH))


# ------------------------------------------------------------------ llvmpipe --------
# The same writes through llvmpipe (moderngl's standalone EGL context), into
# renderbuffers of each internal format made with raw GL calls (moderngl has no
# RGB565 or sRGB renderbuffers), the values drawn from a float or integer texture.
GL_IFMT = dict(RGBA4=0x8056, RGB5_A1=0x8057, RGB565=0x8D62, RGB10_A2=0x8059, SRGB8_ALPHA8=0x8C43,
               RGBA16F=0x881A, R11F_G11F_B10F=0x8C3A, RGBA32F=0x8814, RGBA8=0x8058,
               RGBA8I=0x8D8E, RGBA16UI=0x8D76, RGB10_A2UI=0x906F, R16I=0x8233)
LAYOUT = {  # ours: storage, encoding, bits, absent, how llvmpipe's values are read back
    "RGBA4": ("RGBA8", "UNORM", (4, 4, 4, 4), 0, "unorm"),
    "RGB5_A1": ("RGBA8", "UNORM", (5, 5, 5, 1), 0, "unorm"),
    "RGB565": ("RGBA8", "UNORM", (5, 6, 5, 0), 8, "unorm"),
    "RGBA8": ("RGBA8", "DEFAULT", (0,) * 4, 0, "unorm"),
    "RGB10_A2": ("RGBA32F", "UNORM", (10, 10, 10, 2), 0, "float"),
    "RGBA16F": ("RGBA32F", "FLOAT", (16,) * 4, 0, "float"),
    "R11F_G11F_B10F": ("RGBA32F", "FLOAT", (11, 11, 10, 0), 8, "float"),
    "RGBA32F": ("RGBA32F", "DEFAULT", (0,) * 4, 0, "float"),
    "SRGB8_ALPHA8": ("RGBA32F", "SRGB", (8,) * 4, 0, "srgb"),
    "RGBA8I": ("RGBA32I", "INT", (8,) * 4, 0, "int"),
    "R16I": ("RGBA32I", "INT", (16,) * 4, 0b1110, "int"),
    "RGBA16UI": ("RGBA32UI", "INT", (16,) * 4, 0, "uint"),
    "RGB10_A2UI": ("RGBA32UI", "INT", (10, 10, 10, 2), 0, "uint"),
}


@pytest.fixture(scope="module")
def llvmpipe():
    try:
        import ctypes
        import moderngl
        ctx = moderngl.create_context(standalone=True, backend="egl")
        egl = ctypes.CDLL("libEGL.so.1")
    except Exception:
        pytest.skip("no llvmpipe (moderngl EGL) here")
    if "llvmpipe" not in ctx.info["GL_RENDERER"]:
        pytest.skip("the EGL context is not llvmpipe")
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    U, I, P = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p

    def fn(name, *args, restype=None):
        return ctypes.CFUNCTYPE(restype, *args)(egl.eglGetProcAddress(name.encode()))
    gl = dict(gen_rb=fn("glGenRenderbuffers", I, P), bind_rb=fn("glBindRenderbuffer", U, U),
              storage=fn("glRenderbufferStorage", U, U, I, I),
              gen_fb=fn("glGenFramebuffers", I, P), bind_fb=fn("glBindFramebuffer", U, U),
              attach=fn("glFramebufferRenderbuffer", U, U, U, U),
              status=fn("glCheckFramebufferStatus", U, restype=U),
              read=fn("glReadPixels", I, I, I, I, U, U, P), enable=fn("glEnable", U),
              disable=fn("glDisable", U))
    return ctx, gl


def llvmpipe_draw(llvmpipe, ifmt, V, kind):
    """Draws V[y, x] (float32, or int32 bits for integer formats) into a renderbuffer of
    ifmt with DITHER off; returns what glReadPixels gives (float, code or int)."""
    import ctypes
    import moderngl
    ctx, gl = llvmpipe
    H, W = V.shape[:2]
    rb, fbo = (ctypes.c_uint * 1)(), (ctypes.c_uint * 1)()
    gl["gen_rb"](1, rb)
    gl["bind_rb"](0x8D41, rb[0])
    gl["storage"](0x8D41, GL_IFMT[ifmt], W, H)
    gl["gen_fb"](1, fbo)
    gl["bind_fb"](0x8D40, fbo[0])
    gl["attach"](0x8D40, 0x8CE0, 0x8D41, rb[0])
    assert gl["status"](0x8D40) == 0x8CD5
    fb = ctx.detect_framebuffer(fbo[0])
    fb.use()
    integer = kind in ("int", "uint")
    tex = ctx.texture((W, H), 4, V.tobytes(), dtype="i4" if integer else "f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    out = {"int": "ivec4", "uint": "uvec4"}.get(kind, "vec4")
    prog = ctx.program(
        vertex_shader="#version 330\nin vec2 p; void main(){ gl_Position = vec4(p, 0, 1); }",
        fragment_shader="#version 330\nuniform %s t; out %s o; void main(){ o = %s("
                        "texelFetch(t, ivec2(gl_FragCoord.xy), 0)); }"
                        % ("isampler2D" if integer else "sampler2D", out, out))
    vbo = ctx.buffer(np.array([-1, -1, 3, -1, -1, 3], "f4").tobytes())
    tex.use(0)
    gl["disable"](0x0BD0)                       # DITHER (llvmpipe ignores it anyway)
    (gl["enable"] if kind == "srgb" else gl["disable"])(0x8DB9)   # FRAMEBUFFER_SRGB
    ctx.disable(moderngl.BLEND)
    ctx.vertex_array(prog, [(vbo, "2f", "p")]).render(moderngl.TRIANGLES)
    fmt, typ, dt = {"int": (0x8D99, 0x1404, np.int32), "uint": (0x8D99, 0x1405, np.uint32),
                    "srgb": (0x1908, 0x1401, np.uint8)}.get(kind, (0x1908, 0x1406, np.float32))
    res = np.zeros((H, W, 4), dt)
    gl["read"](0, 0, W, H, fmt, typ, res.ctypes.data)
    return res


@pytest.mark.parametrize("ifmt", sorted(LAYOUT))
def test_writes_match_llvmpipe(lib, llvmpipe, ifmt):
    """Every channel equal, except sRGB: llvmpipe's encoding is an approximation
    (pgl_color_formats.c), so codes may differ by one, on few values."""
    storage, enc, bits, absent, kind = LAYOUT[ifmt]
    rng = np.random.default_rng(11)
    W, H = 16, 8
    if kind in ("int", "uint"):
        pool = np.array([0, 1, -1, 127, 128, -128, -129, 255, 256, 1023, 1024, 32767, 32768,
                         -32769, 65535, 65536, 2 ** 31 - 1, -2 ** 31, 3, 2], np.int64)
        V = rng.choice(pool, (H, W, 4)).astype(np.int32)
        words = V.view(np.uint32)
    else:
        V = np.concatenate([EDGE, rng.random(W * H * 4 - len(EDGE)) * 1.2 - 0.1])
        if kind == "float":
            V = np.concatenate([V[:256], rng.standard_normal(W * H * 4 - 256) * 30000])
        V = V.astype(f32).reshape(H, W, 4)
        V[0, :4] = [[65520, 2051, 3e-8, -70000], [np.inf, -np.inf, 1e6, 0.1],
                    [1 / 3, 65504, -0.5, 2 ** -20], [0.0856, 0.7345772, 0.43, 0.0015]]
        words = V.view(np.uint32)
    ref = llvmpipe_draw(llvmpipe, ifmt, V, kind)
    fb = Fb(lib, W, H)
    arr = fb.color_surface(0, storage, enc, bits, absent)
    for y in range(H):
        for x in range(W):
            assert fb.at_pixel(x, y, {0: words[y, x]}) == 0
    got = arr[:, :, 0]
    for c in range(4):
        if (absent >> c) & 1:
            continue
        n = bits[c] or 8
        if kind == "unorm":
            want = expand8(np.rint(ref[..., c].astype(np.float64) * ((1 << n) - 1)), n)
            assert np.array_equal(got[..., c], want), c
        elif kind == "float" and enc == "UNORM":
            k = np.rint(got[..., c].astype(np.float64) * ((1 << n) - 1))
            assert np.array_equal(k, np.rint(ref[..., c].astype(np.float64) * ((1 << n) - 1))), c
        elif kind == "srgb":
            code = srgb_code(got[..., c]) if c < 3 else np.rint(got[..., c] * 255.0)
            diff = np.abs(code.astype(int) - ref[..., c].astype(int))
            assert diff.max() <= (1 if c < 3 else 0) and (diff > 0).mean() < 0.15, c
        else:
            assert np.array_equal(got[..., c], ref[..., c], equal_nan=True), c


def test_centroid_matches_llvmpipe(lib, llvmpipe):
    """llvmpipe's value on the 4x edge pixel (7, 8) and a fully covered one: the MSAA
    float buffer resolved by a blit (2 of 4 samples covered, the rest cleared to 0)."""
    import moderngl
    ctx, _ = llvmpipe
    vs = ("#version 330\nin vec2 p; in float u; centroid out float v;"
          " void main(){ v = u; gl_Position = vec4(p / 8.0 - 1.0, 0, 1); }")
    fs = "#version 330\ncentroid in float v; out vec4 o; void main(){ o = vec4(v, 0, 0, 1); }"
    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    vbo = ctx.buffer(np.array([0, 0, 0, 16, 0, 1, 0, 16, 0], "f4").tobytes())
    ms = ctx.framebuffer([ctx.renderbuffer((16, 16), 4, samples=4, dtype="f4")])
    ss = ctx.framebuffer([ctx.renderbuffer((16, 16), 4, dtype="f4")])
    ms.use()
    ctx.clear(0, 0, 0, 0)
    ctx.vertex_array(prog, [(vbo, "2f 1f", "p", "u")]).render(moderngl.TRIANGLES)
    ctx.copy_framebuffer(ss, ms)
    ref = np.frombuffer(ss.read(components=4, dtype="f4"), "f4").reshape(16, 16, 4)
    ours = centroid_fb(lib, 4, INTERP_CENTROID)
    assert ref[8, 7, 3] == 0.5 and ref[8, 7, 0] * 2 == ours[8, 7, 0, 0] == 7.375 / 16
    assert ref[2, 2, 0] == ours[2, 2, 0, 0] == 2.5 / 16


def test_d16_matches_llvmpipe(lib, llvmpipe):
    """gl_FragDepth values at and next to the D16 rounding ties, into a DEPTH_COMPONENT16
    renderbuffer, read back as unsigned shorts."""
    import ctypes
    import moderngl
    ctx, gl = llvmpipe
    W, H = 16, 8
    rng = np.random.default_rng(12)
    k = rng.integers(0, 65535, W * H // 2)
    z = np.concatenate([(k + 0.5) / 65535, rng.random(W * H // 2)]).astype(f32)
    z[::3] = np.nextafter(z[::3], f32(0))
    rb, fbo = (ctypes.c_uint * 2)(), (ctypes.c_uint * 1)()
    gl["gen_rb"](2, rb)
    for r, ifmt in ((rb[0], GL_IFMT["RGBA8"]), (rb[1], 0x81A5)):   # DEPTH_COMPONENT16
        gl["bind_rb"](0x8D41, r)
        gl["storage"](0x8D41, ifmt, W, H)
    gl["gen_fb"](1, fbo)
    gl["bind_fb"](0x8D40, fbo[0])
    gl["attach"](0x8D40, 0x8CE0, 0x8D41, rb[0])
    gl["attach"](0x8D40, 0x8D00, 0x8D41, rb[1])                  # DEPTH_ATTACHMENT
    assert gl["status"](0x8D40) == 0x8CD5
    ctx.detect_framebuffer(fbo[0]).use()
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.depth_func = "1"
    tex = ctx.texture((W, H), 1, z.tobytes(), dtype="f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    tex.use(0)
    prog = ctx.program(
        vertex_shader="#version 330\nin vec2 p; void main(){ gl_Position = vec4(p, 0, 1); }",
        fragment_shader="#version 330\nuniform sampler2D t; out vec4 o; void main(){ o = vec4(1);"
                        " gl_FragDepth = texelFetch(t, ivec2(gl_FragCoord.xy), 0).r; }")
    vbo = ctx.buffer(np.array([-1, -1, 3, -1, -1, 3], "f4").tobytes())
    ctx.vertex_array(prog, [(vbo, "2f", "p")]).render(moderngl.TRIANGLES)
    ref = np.zeros((H, W), np.uint16)
    gl["read"](0, 0, W, H, 0x1902, 0x1403, ref.ctypes.data)      # DEPTH_COMPONENT, USHORT
    ctx.disable(moderngl.DEPTH_TEST)
    fb = Fb(lib, W, H, depth="D16")
    fb.color_surface(0, "RGBA8")
    fb.d.depth_test, fb.d.depth_func, fb.d.frag_depth_reg = 1, GL["ALWAYS"], 36
    zb = z.reshape(H, W).view(np.uint32)
    for y in range(H):
        for x in range(W):
            fb.shader_varyings(0)
            fb._program([(OP_CONST, 8 + c, 0x3F800000) for c in range(4)] +
                        [(OP_CONST, 36, int(zb[y, x]))], nregs=40)
            fb.d.scissor_enable, fb.d.scissor = 1, [x, y, 1, 1]
            assert fb.fill() == 0
    assert np.array_equal(fb.depth[..., 0], ref.astype(np.uint32))
    assert np.array_equal(ref.ravel(), unorm_bits(z, 16))          # the model, too


@pytest.mark.parametrize("ifmt", ["RGB565", "RGB5_A1", "RGBA4", "RGBA8", "RGB10_A2", "RGBA16F",
                                  "RGBA32F", "SRGB8_ALPHA8"])
def test_blending_matches_llvmpipe(lib, llvmpipe, ifmt):
    """A random destination, then a SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend of random
    colors: equal to llvmpipe on every channel, except sRGB (llvmpipe's approximate
    decode and encode: within 2 codes, on less than a quarter of the channels)."""
    import ctypes
    import moderngl
    ctx, gl = llvmpipe
    storage, enc, bits, absent, kind = LAYOUT[ifmt]
    W, H = 16, 8
    rng = np.random.default_rng(13)
    V1, V2 = rng.random((2, H, W, 4)).astype(f32)
    rb, fbo = (ctypes.c_uint * 1)(), (ctypes.c_uint * 1)()
    gl["gen_rb"](1, rb)
    gl["bind_rb"](0x8D41, rb[0])
    gl["storage"](0x8D41, GL_IFMT[ifmt], W, H)
    gl["gen_fb"](1, fbo)
    gl["bind_fb"](0x8D40, fbo[0])
    gl["attach"](0x8D40, 0x8CE0, 0x8D41, rb[0])
    ctx.detect_framebuffer(fbo[0]).use()
    (gl["enable"] if kind == "srgb" else gl["disable"])(0x8DB9)
    prog = ctx.program(
        vertex_shader="#version 330\nin vec2 p; void main(){ gl_Position = vec4(p, 0, 1); }",
        fragment_shader="#version 330\nuniform sampler2D t; out vec4 o;"
                        " void main(){ o = texelFetch(t, ivec2(gl_FragCoord.xy), 0); }")
    vbo = ctx.buffer(np.array([-1, -1, 3, -1, -1, 3], "f4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "2f", "p")])
    for k, V in enumerate((V1, V2)):
        tex = ctx.texture((W, H), 4, V.tobytes(), dtype="f4")
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        tex.use(0)
        if k:
            ctx.enable(moderngl.BLEND)
            ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA)
        else:
            ctx.disable(moderngl.BLEND)
        vao.render(moderngl.TRIANGLES)
    ctx.disable(moderngl.BLEND)
    fmt, typ, dt = (0x1908, 0x1401, np.uint8) if kind == "srgb" else (0x1908, 0x1406, np.float32)
    ref = np.zeros((H, W, 4), dt)
    gl["read"](0, 0, W, H, fmt, typ, ref.ctypes.data)
    fb = Fb(lib, W, H)
    arr = fb.color_surface(0, storage, enc, bits, absent)
    for k, V in enumerate((V1, V2)):
        fb.d.blend_enable = k
        fb.d.blend_src_rgb = fb.d.blend_src_alpha = GL["SRC_ALPHA"]
        fb.d.blend_dst_rgb = fb.d.blend_dst_alpha = GL["ONE_MINUS_SRC_ALPHA"]
        for y in range(H):
            for x in range(W):
                assert fb.at_pixel(x, y, {0: V[y, x].view(np.uint32)}) == 0
    got = arr[:, :, 0]
    for c in range(4):
        if (absent >> c) & 1:
            continue
        m = (1 << (bits[c] or 8)) - 1
        if kind == "unorm":
            assert np.array_equal(np.rint(got[..., c] / 255.0 * m), np.rint(ref[..., c] * m)), c
        elif kind == "srgb":
            code = srgb_code(got[..., c]) if c < 3 else np.rint(got[..., c] * 255.0)
            diff = np.abs(code.astype(int) - ref[..., c].astype(int))
            assert diff.max() <= (2 if c < 3 else 0) and (diff > 0).mean() < 0.25, c
        elif enc == "UNORM":
            assert np.array_equal(np.rint(got[..., c] * m), np.rint(ref[..., c] * m)), c
        else:
            assert np.array_equal(got[..., c], ref[..., c]), c
