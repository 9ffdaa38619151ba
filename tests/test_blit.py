"""blitFramebuffer (pygl/webgl/blit.py): every variant against a numpy reference computed
here (the u_blitter mapping of destination pixel centres), every ES 3.0 §4.3.3 / WebGL 2
error, and what is left untouched."""
import math

import numpy as np
import pytest

from pygl import constants as GL
from pygl.webgl.readback import SRGB_DECODED
from readback_fakes import FakeFramebuffer, bind, make

COLOR, DEPTH, STENCIL = GL.COLOR_BUFFER_BIT, GL.DEPTH_BUFFER_BIT, GL.STENCIL_BUFFER_BIT
I32_MIN, I32_MAX = -2 ** 31, 2 ** 31 - 1


def reference(src, s, d, dst_shape, linear=False):
    """The blit of image src ((h, w, c) float64, bottom row first) by rectangles s and
    d into a destination of dst_shape: (values, written mask), from the formulas of
    blit.py's docstring in plain float arithmetic."""
    H, W = src.shape[:2]
    out = np.zeros(dst_shape[:2] + src.shape[2:])
    mask = np.zeros(dst_shape[:2], bool)
    for y in range(dst_shape[0]):
        for x in range(dst_shape[1]):
            if not (min(d[0], d[2]) <= x < max(d[0], d[2]) and
                    min(d[1], d[3]) <= y < max(d[1], d[3])):
                continue
            sx = s[0] + (x + 0.5 - d[0]) * (s[2] - s[0]) / (d[2] - d[0])
            sy = s[1] + (y + 0.5 - d[1]) * (s[3] - s[1]) / (d[3] - d[1])
            if not (0 <= sx < W and 0 <= sy < H):
                continue
            mask[y, x] = True
            if not linear:
                out[y, x] = src[math.floor(sy), math.floor(sx)]
                continue
            u, v = sx - 0.5, sy - 0.5
            i, j = math.floor(u), math.floor(v)
            fu, fv = u - i, v - j
            ci = [min(max(k, 0), W - 1) for k in (i, i + 1)]
            cj = [min(max(k, 0), H - 1) for k in (j, j + 1)]
            out[y, x] = ((1 - fv) * ((1 - fu) * src[cj[0], ci[0]] + fu * src[cj[0], ci[1]]) +
                         fv * ((1 - fu) * src[cj[1], ci[0]] + fu * src[cj[1], ci[1]]))
    return out, mask


def rgba8_fbo(w, h, seed=1, **kw):
    fb = FakeFramebuffer(w, h, [GL.RGBA8], **kw)
    rng = np.random.default_rng(seed)
    fb.color()[...] = rng.integers(0, 256, fb.color().shape)
    return fb


def blit(gl, src, dst, s, d, mask=COLOR, filter=GL.NEAREST):
    bind(gl, read=src, draw=dst)
    gl.blitFramebuffer(*s, *d, mask, filter)
    return gl.getError()


def check_color(src, dst, before, s, d, linear=False):
    ref, written = reference(src.color()[:, :, 0].astype(np.float64), s, d,
                             dst.color().shape[:2], linear)
    got = dst.color()[:, :, 0]
    expect = np.where(written[..., None], np.round(ref), before)
    assert got.tolist() == expect.astype(np.uint8).tolist()
    return written


@pytest.mark.parametrize("s, d", [
    ((0, 0, 2, 2), (0, 0, 4, 4)),            # nearest 2x
    ((0, 0, 3, 2), (1, 0, 5, 3)),            # non-integer scale, offset
    ((0, 0, 4, 4), (4, 4, 0, 0)),            # flipped destination
    ((4, 0, 0, 4), (0, 0, 4, 4)),            # flipped source (x only)
    ((1, 1, 3, 3), (0, 0, 2, 2)),            # sub-rectangle 1:1
    ((-2, -1, 3, 3), (0, 0, 5, 4)),          # source partly outside: untouched
], ids=["2x", "scale", "flip_dst", "flip_src_x", "sub", "outside"])
def test_nearest_matches_reference(s, d):
    gl = make()
    src, dst = rgba8_fbo(4, 4), rgba8_fbo(5, 4, seed=2)
    before = dst.color()[:, :, 0].copy()
    assert blit(gl, src, dst, s, d) == gl.NO_ERROR
    written = check_color(src, dst, before, s, d)
    assert written.any() and dst.writes == [(True, False, False)]


def test_nearest_2x_is_pixel_doubling():
    gl = make()
    src, dst = rgba8_fbo(2, 2), rgba8_fbo(4, 4)
    blit(gl, src, dst, (0, 0, 2, 2), (0, 0, 4, 4))
    assert (dst.color()[:, :, 0] == src.color()[:, :, 0].repeat(2, 0).repeat(2, 1)).all()


def test_linear_downscale_is_the_box_mean():
    gl = make()
    src = FakeFramebuffer(4, 2, [GL.RGBA8])
    src.color()[..., 0, :] = np.array([[10, 12, 100, 104], [14, 16, 108, 112]])[..., None]
    dst = FakeFramebuffer(2, 1, [GL.RGBA8])
    assert blit(gl, src, dst, (0, 0, 4, 2), (0, 0, 2, 1), filter=GL.LINEAR) == gl.NO_ERROR
    assert dst.color()[0, :, 0].tolist() == [[13] * 4, [106] * 4]


@pytest.mark.parametrize("s, d", [((0, 0, 4, 4), (0, 0, 3, 3)), ((0, 0, 2, 3), (0, 0, 5, 4)),
                                  ((3, 0, 0, 4), (0, 4, 5, 0))], ids=["down", "up", "flip"])
def test_linear_matches_reference(s, d):
    gl = make()
    src, dst = rgba8_fbo(4, 4), rgba8_fbo(5, 4, seed=3)
    before = dst.color()[:, :, 0].copy()
    assert blit(gl, src, dst, s, d, filter=GL.LINEAR) == gl.NO_ERROR
    ref, written = reference(src.color()[:, :, 0].astype(np.float64), s, d, (4, 5), True)
    got = dst.color()[:, :, 0].astype(np.int64)
    assert (np.abs(got - np.where(written[..., None], ref, before)) <= 0.5 + 1e-9).all()
    assert (got[~written] == before[~written]).all()


def llvmpipe_resolve(samples):
    """llvmpipe's RGBA8 resolve (csrc/pgl_framebuffer.c): a float32 sum of k * (1/255)
    in sample order, times 1/S, then unorm8 as t = v * (255/256) + 32768 in float32."""
    f32 = np.float32
    total = np.zeros(samples.shape[:-1], f32)
    for k in range(samples.shape[-1]):
        total = (total + samples[..., k].astype(f32) * f32(1 / 255)).astype(f32)
    mean = (total * f32(1 / samples.shape[-1])).astype(f32)
    t = (mean * f32(255 / 256) + f32(32768)).astype(f32)
    return (t.view(np.uint32) & 0xFF).astype(np.int64)


def test_msaa_resolve_is_llvmpipes_box_filter():
    gl = make()
    src = rgba8_fbo(3, 2, samples=4)
    dst = rgba8_fbo(3, 2, seed=9)
    assert blit(gl, src, dst, (0, 0, 3, 2), (0, 0, 3, 2)) == gl.NO_ERROR
    samples = np.moveaxis(src.color(), 2, -1)       # (h, w, 4 channels, 4 samples)
    assert dst.color()[:, :, 0].tolist() == llvmpipe_resolve(samples).tolist()


def test_depth_and_stencil_blits_copy_elements():
    gl = make()
    src = FakeFramebuffer(2, 2, [GL.RGBA8], depth=24, stencil=True)
    dst = FakeFramebuffer(4, 4, [GL.RGBA8], depth=24, stencil=True)
    src.depth.data[:] = [1, 2, 3, 0xFFFFFF]
    src.stencil.data[:] = [5, 6, 7, 8]
    color_before = dst.color().copy()
    gl.enable(gl.STENCIL_TEST)                  # no fragment operation but the scissor
    gl.stencilMask(0)
    gl.depthMask(False)
    assert blit(gl, src, dst, (0, 0, 2, 2), (0, 0, 4, 4), DEPTH | STENCIL) == gl.NO_ERROR
    ref = lambda a: a.reshape(2, 2).repeat(2, 0).repeat(2, 1).reshape(-1).tolist()  # noqa
    assert dst.depth.data.tolist() == ref(src.depth.data)
    assert dst.stencil.data.tolist() == ref(src.stencil.data)
    assert (dst.color() == color_before).all()   # COLOR not in the mask
    assert dst.writes == [(False, True, True)]
    dst.depth.data[:] = 0
    assert blit(gl, src, dst, (0, 0, 2, 2), (0, 0, 4, 4), DEPTH) == gl.NO_ERROR
    assert dst.depth.data.tolist() == ref(src.depth.data)
    assert dst.stencil.data.tolist() == ref(src.stencil.data)     # untouched


def test_scissor_applies_and_color_mask_does_not():
    gl = make()
    src, dst = rgba8_fbo(4, 4), rgba8_fbo(4, 4, seed=4)
    before = dst.color()[:, :, 0].copy()
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(1, 2, 2, 5)
    gl.colorMask(False, False, False, False)
    assert blit(gl, src, dst, (0, 0, 4, 4), (0, 0, 4, 4)) == gl.NO_ERROR
    expect = before.copy()
    expect[2:4, 1:3] = src.color()[2:4, 1:3, 0]
    assert (dst.color()[:, :, 0] == expect).all()


def test_every_draw_buffer_gets_the_color_through_its_encoding():
    gl = make()
    src = FakeFramebuffer(1, 1, [GL.RGBA8])
    src.color()[0, 0, 0] = [100, 200, 50, 255]
    dst = FakeFramebuffer(1, 1, [GL.RGB565, None, GL.RGBA16F, GL.SRGB8_ALPHA8, GL.RGB10_A2])
    assert blit(gl, src, dst, (0, 0, 1, 1), (0, 0, 1, 1)) == gl.NO_ERROR
    assert dst.color(0)[0, 0, 0].tolist() == [99, 198, 49, 255]      # 5/6/5 bits
    v = np.float64([100, 200, 50, 255]) / 255
    assert dst.color(2)[0, 0, 0].tolist() == v.astype(np.float16).astype(np.float32).tolist()
    # sRGB destination: the linear value encoded to its 8-bit code
    codes = [round(255 * (1.055 * c ** (1 / 2.4) - 0.055)) for c in v[:3]]
    assert dst.color(3)[0, 0, 0].tolist() == np.float32(
        [*SRGB_DECODED[codes], 1.0]).tolist()
    ten = np.round(v * [1023, 1023, 1023, 3]) / [1023, 1023, 1023, 3]
    assert dst.color(4)[0, 0, 0].tolist() == ten.astype(np.float32).tolist()


def test_srgb_source_is_linearized():
    gl = make()
    src = FakeFramebuffer(1, 1, [GL.SRGB8_ALPHA8])
    src.color()[0, 0, 0] = [SRGB_DECODED[188], SRGB_DECODED[60], 0, 128 / 255]
    dst = FakeFramebuffer(1, 1, [GL.RGBA8, GL.SRGB8_ALPHA8])
    assert blit(gl, src, dst, (0, 0, 1, 1), (0, 0, 1, 1)) == gl.NO_ERROR
    assert dst.color(0)[0, 0, 0].tolist() == [round(SRGB_DECODED[188] * 255),
                                              round(SRGB_DECODED[60] * 255), 0, 128]
    assert (dst.color(1) == src.color()).all()                 # sRGB -> sRGB exact


def test_integer_blits_clamp_to_the_destination_bits():
    gl = make()
    src = FakeFramebuffer(2, 1, [GL.RGBA32I])
    src.color()[0, :, 0] = [[-1000, 5, 127, 1 << 20], [1, 2, 3, 4]]
    dst = FakeFramebuffer(2, 1, [GL.RGBA8I, GL.RGBA32I])
    assert blit(gl, src, dst, (0, 0, 2, 1), (2, 0, 0, 1)) == gl.NO_ERROR     # flipped
    assert dst.color(0)[0, :, 0].tolist() == [[1, 2, 3, 4], [-128, 5, 127, 127]]
    assert dst.color(1)[0, :, 0].tolist() == [[1, 2, 3, 4], [-1000, 5, 127, 1 << 20]]


def test_float_source_into_unorm_clamps():
    gl = make()
    src = FakeFramebuffer(1, 1, [GL.RGBA32F])
    src.color()[0, 0, 0] = [-1.0, 2.0, 0.5, np.nan]
    dst = FakeFramebuffer(1, 1, [GL.RGBA8])
    assert blit(gl, src, dst, (0, 0, 1, 1), (0, 0, 1, 1)) == gl.NO_ERROR
    assert dst.color()[0, 0, 0].tolist() == [0, 255, 128, 0]


def test_coordinates_overflowing_32_bits():
    gl = make()
    src, dst = rgba8_fbo(4, 4), rgba8_fbo(4, 4, seed=5)
    before = dst.color().copy()
    assert blit(gl, src, dst, (I32_MIN, I32_MIN, I32_MAX, I32_MAX), (0, 0, 4, 4)) == \
        gl.NO_ERROR
    assert (dst.color() == before).all()          # every source position is outside
    assert blit(gl, src, dst, (0, 0, 4, 4), (I32_MIN, I32_MIN, I32_MAX, I32_MAX)) == \
        gl.NO_ERROR
    # pixel centre x + 0.5 - 2^-31 ... maps to 4 (x + 0.5 + 2^31) / (2^32 - 1): just above 2
    assert (dst.color() == src.color()[2, 2]).all()
    assert blit(gl, src, dst, (I32_MAX, 0, I32_MIN, 4), (0, 0, 4, 4)) == gl.NO_ERROR


def test_missing_buffers_are_ignored():
    gl = make()
    src = rgba8_fbo(2, 2, read_index=None)
    dst = rgba8_fbo(2, 2, seed=6)
    before = dst.color().copy()
    assert blit(gl, src, dst, (0, 0, 2, 2), (0, 0, 2, 2), COLOR | DEPTH | STENCIL) == \
        gl.NO_ERROR
    assert (dst.color() == before).all() and dst.writes == []


def test_real_framebuffer_object_into_the_drawing_buffer():
    gl = make(w=4, h=2)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 2, 1)
    fbo = gl.createFramebuffer()
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fbo)
    gl.framebufferRenderbuffer(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, fbo)
    gl.clearColor(1, 0, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 2, 1, 0, 0, 4, 2, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.NO_ERROR
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)
    out = np.zeros(4 * 2 * 4, np.uint8)
    gl.readPixels(0, 0, 4, 2, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert out.tolist() == [255, 0, 0, 255] * 8
    gl.blitFramebuffer(0, 0, 1, 1, 1, 1, 2, 2, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.INVALID_OPERATION     # default -> default: the same image


# ------------------------------------------------------------------ errors --

def _err(gl, src, dst, s=(0, 0, 2, 2), d=(0, 0, 2, 2), mask=COLOR, filter=GL.NEAREST):
    """The error of a blit; an erring blit writes nothing."""
    surfaces = [c for c in dst.colors if c is not None]
    before = [c.data.copy() for c in surfaces]
    code = blit(gl, src, dst, s, d, mask, filter)
    if code != GL.NO_ERROR:
        assert all((c.data == b).all() for c, b in zip(surfaces, before))
        assert dst.writes == []
    return code


def test_errors():
    gl = make()
    a, b = rgba8_fbo(2, 2), rgba8_fbo(2, 2, seed=7)
    I, U = GL.INVALID_OPERATION, GL.INVALID_VALUE
    ds = dict(depth=24, stencil=True)
    cases = [
        (a, b, dict(mask=0x8000 | COLOR), U),
        (a, b, dict(filter=GL.LINEAR_MIPMAP_LINEAR), GL.INVALID_ENUM),
        (FakeFramebuffer(2, 2, [GL.RGBA8], **ds), FakeFramebuffer(2, 2, [GL.RGBA8], **ds),
         dict(mask=DEPTH, filter=GL.LINEAR), I),
        (FakeFramebuffer(2, 2, [GL.RGBA8], **ds), FakeFramebuffer(2, 2, [GL.RGBA8], **ds),
         dict(mask=STENCIL, filter=GL.LINEAR), I),
        (rgba8_fbo(2, 2, status=GL.FRAMEBUFFER_INCOMPLETE_ATTACHMENT), b, {},
         GL.INVALID_FRAMEBUFFER_OPERATION),
        (a, rgba8_fbo(2, 2, status=GL.FRAMEBUFFER_INCOMPLETE_DIMENSIONS), {},
         GL.INVALID_FRAMEBUFFER_OPERATION),
        (a, rgba8_fbo(2, 2, samples=4), {}, I),                      # MSAA destination
        (rgba8_fbo(2, 2, samples=4), b, dict(d=(0, 0, 1, 1)), I),    # scaled resolve
        (rgba8_fbo(2, 2, samples=4), b, dict(d=(1, 0, 3, 2)), I),    # shifted resolve
        (rgba8_fbo(2, 2, samples=4), b, dict(d=(2, 0, 0, 2)), I),    # flipped resolve
        (rgba8_fbo(2, 2, samples=4), FakeFramebuffer(2, 2, [GL.RGBA16F]), {}, I),  # formats
        (FakeFramebuffer(2, 2, [GL.RGBA8I]), FakeFramebuffer(2, 2, [GL.RGBA8I]),
         dict(filter=GL.LINEAR), I),                                  # integer LINEAR
        (a, FakeFramebuffer(2, 2, [GL.RGBA8, GL.RGBA8UI]), {}, I),    # fixed -> uint
        (FakeFramebuffer(2, 2, [GL.RGBA32F]), FakeFramebuffer(2, 2, [GL.RGBA32I]), {}, I),
        (FakeFramebuffer(2, 2, [GL.RGBA8I]), FakeFramebuffer(2, 2, [GL.RGBA8UI]), {}, I),
        (FakeFramebuffer(2, 2, [GL.RGBA8UI]), FakeFramebuffer(2, 2, [GL.RGBA32F]), {}, I),
        (FakeFramebuffer(2, 2, [GL.RGBA8], depth=16), FakeFramebuffer(2, 2, [GL.RGBA8],
                                                                      depth=24),
         dict(mask=DEPTH), I),                                       # depth formats
        (FakeFramebuffer(2, 2, [GL.RGBA8], depth=24),
         FakeFramebuffer(2, 2, [GL.RGBA8], depth=24, stencil=True), dict(mask=DEPTH), I),
        (a, a, {}, I),                                                # the same image
    ]
    for src, dst, kw, code in cases:
        assert _err(gl, src, dst, **kw) == code, (kw, code)
    shared = FakeFramebuffer(2, 2, [GL.RGBA8], depth=24)
    other = FakeFramebuffer(2, 2, [GL.RGBA8], depth=24)
    other.depth = shared.depth                                    # one depth image
    assert _err(gl, shared, other, mask=DEPTH) == I
    assert _err(gl, shared, other, mask=COLOR) == gl.NO_ERROR
    # the same formats resolve; a mismatched depth buffer only matters with DEPTH
    assert _err(gl, rgba8_fbo(2, 2, samples=4), b) == gl.NO_ERROR
    assert _err(gl, FakeFramebuffer(2, 2, [GL.RGBA8], depth=16), b, mask=COLOR | DEPTH) == \
        gl.NO_ERROR


def test_antialiased_drawing_buffer_is_a_multisampled_destination():
    gl = make(antialias=True)
    bind(gl, read=rgba8_fbo(2, 2))
    gl.blitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, COLOR, GL.NEAREST)
    assert gl.getError() == gl.INVALID_OPERATION


def test_real_multisampled_renderbuffer_resolves_and_is_not_readable():
    gl = make(w=2, h=2)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 4, gl.RGBA8, 2, 2)
    fbo = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.clearColor(0, 0.5, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    samples = fbo.read_surface().data.reshape(2, 2, 4, 4)
    samples[1, 1, :2] = [255, 0, 0, 255]                 # 2 of 4 samples of (1, 1) red
    out = np.zeros(16, np.uint8)
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_OPERATION and not out.any()   # SAMPLE_BUFFERS 1
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, 2, 2, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.INVALID_OPERATION                     # scaled resolve
    gl.blitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, gl.COLOR_BUFFER_BIT, gl.NEAREST)
    assert gl.getError() == gl.NO_ERROR
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert out.reshape(4, 4).tolist() == [[0, 128, 255, 255]] * 3 + [[128, 64, 128, 255]]
