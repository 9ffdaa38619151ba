"""readPixels (pygl/webgl/readback.py): every format/type pair per read buffer kind with
exact values, IMPLEMENTATION_COLOR_READ_*, the pack parameters with exact byte layouts,
untouched bytes outside the framebuffer, typed-array and PBO destinations, every error,
and the copyTex* source read."""
import numpy as np
import pytest

from pygl import Float32Array, Uint8Array, Uint16Array
from pygl import constants as GL
from pygl.webgl.readback import SRGB_DECODED, implementation_read_pair
from readback_fakes import FakeFramebuffer, bind, fmt, make, read


def u16(*v):
    return np.array(v, np.uint16).view(np.uint8).tolist()


def u32(*v):
    return np.array(v, np.uint32).view(np.uint8).tolist()


def i32(*v):
    return np.array(v, np.int32).view(np.uint8).tolist()


def f32(*v):
    return np.array(v, np.float32).view(np.uint8).tolist()


def f16(*v):
    return np.array(v, np.float16).view(np.uint8).tolist()


# internalformat: (stored element of pixel (0, 0), implementation pair,
#                  [(format, type, expected bytes)] for each accepted pair,
#                  a refused pair)
UB = (GL.RGBA, GL.UNSIGNED_BYTE)
CASES = {
    GL.RGBA8: ([255, 128, 1, 0], UB, [(*UB, [255, 128, 1, 0])], (GL.RGBA, GL.FLOAT)),
    GL.RGB8: ([10, 20, 30, 255], UB, [(*UB, [10, 20, 30, 255])], (GL.RGB, GL.UNSIGNED_BYTE)),
    GL.RG8: ([10, 20, 0, 255], (GL.RG, GL.UNSIGNED_BYTE),
             [(*UB, [10, 20, 0, 255]), (GL.RG, GL.UNSIGNED_BYTE, [10, 20])],
             (GL.RED, GL.UNSIGNED_BYTE)),
    GL.R8: ([7, 0, 0, 255], (GL.RED, GL.UNSIGNED_BYTE),
            [(*UB, [7, 0, 0, 255]), (GL.RED, GL.UNSIGNED_BYTE, [7])],
            (GL.RGBA_INTEGER, GL.UNSIGNED_INT)),
    # packed formats keep round(k * 255 / (2^bits - 1)) in 8 bits (pgl_api.h)
    GL.RGB565: ([255, 130, 8, 255], (GL.RGB, GL.UNSIGNED_SHORT_5_6_5),
                [(*UB, [255, 130, 8, 255]),
                 (GL.RGB, GL.UNSIGNED_SHORT_5_6_5, u16(31 << 11 | 32 << 5 | 1))],
                (GL.RGBA, GL.UNSIGNED_SHORT_4_4_4_4)),
    GL.RGBA4: ([255, 136, 17, 0], (GL.RGBA, GL.UNSIGNED_SHORT_4_4_4_4),
               [(*UB, [255, 136, 17, 0]),
                (GL.RGBA, GL.UNSIGNED_SHORT_4_4_4_4, u16(15 << 12 | 8 << 8 | 1 << 4))],
               (GL.RGB, GL.UNSIGNED_SHORT_5_6_5)),
    GL.RGB5_A1: ([255, 132, 0, 255], (GL.RGBA, GL.UNSIGNED_SHORT_5_5_5_1),
                 [(*UB, [255, 132, 0, 255]),
                  (GL.RGBA, GL.UNSIGNED_SHORT_5_5_5_1, u16(31 << 11 | 16 << 6 | 1))],
                 (GL.RGBA, GL.UNSIGNED_SHORT_4_4_4_4)),
    GL.RGB10_A2: (np.float32([1.0, 512 / 1023, 1 / 1023, 2 / 3]),
                  (GL.RGBA, GL.UNSIGNED_INT_2_10_10_10_REV),
                  [(*UB, [255, 128, 0, 170]),
                   (GL.RGBA, GL.UNSIGNED_INT_2_10_10_10_REV,
                    u32(1023 | 512 << 10 | 1 << 20 | 2 << 30))],
                  (GL.RGBA, GL.FLOAT)),
    # sRGB: the stored (encoded) codes come back, not the linear values
    GL.SRGB8_ALPHA8: (np.float32([SRGB_DECODED[200], SRGB_DECODED[100], SRGB_DECODED[3],
                                  128 / 255]), UB, [(*UB, [200, 100, 3, 128])],
                      (GL.RGBA, GL.FLOAT)),
    GL.RGBA8I: ([-128, 127, -1, 5], (GL.RGBA_INTEGER, GL.BYTE),
                [(GL.RGBA_INTEGER, GL.INT, i32(-128, 127, -1, 5)),
                 (GL.RGBA_INTEGER, GL.BYTE, np.int8([-128, 127, -1, 5]).view(np.uint8)
                  .tolist())], UB),
    GL.RGBA8UI: ([255, 0, 1, 2], (GL.RGBA_INTEGER, GL.UNSIGNED_BYTE),
                 [(GL.RGBA_INTEGER, GL.UNSIGNED_INT, u32(255, 0, 1, 2)),
                  (GL.RGBA_INTEGER, GL.UNSIGNED_BYTE, [255, 0, 1, 2])],
                 (GL.RGBA_INTEGER, GL.INT)),
    GL.R16UI: ([65535, 0, 0, 1], (GL.RED_INTEGER, GL.UNSIGNED_SHORT),
               [(GL.RGBA_INTEGER, GL.UNSIGNED_INT, u32(65535, 0, 0, 1)),
                (GL.RED_INTEGER, GL.UNSIGNED_SHORT, u16(65535))], (GL.RGBA_INTEGER, GL.INT)),
    GL.RG32I: ([-2 ** 31, 2 ** 31 - 1, 0, 1], (GL.RG_INTEGER, GL.INT),
               [(GL.RGBA_INTEGER, GL.INT, i32(-2 ** 31, 2 ** 31 - 1, 0, 1)),
                (GL.RG_INTEGER, GL.INT, i32(-2 ** 31, 2 ** 31 - 1))],
               (GL.RGBA_INTEGER, GL.UNSIGNED_INT)),
    GL.RGBA16I: ([-32768, 32767, 0, -1], (GL.RGBA_INTEGER, GL.SHORT),
                 [(GL.RGBA_INTEGER, GL.INT, i32(-32768, 32767, 0, -1)),
                  (GL.RGBA_INTEGER, GL.SHORT, np.int16([-32768, 32767, 0, -1])
                   .view(np.uint8).tolist())], UB),
    GL.RGB10_A2UI: ([1023, 0, 5, 3], (GL.RGBA_INTEGER, GL.UNSIGNED_INT_2_10_10_10_REV),
                    [(GL.RGBA_INTEGER, GL.UNSIGNED_INT, u32(1023, 0, 5, 3)),
                     (GL.RGBA_INTEGER, GL.UNSIGNED_INT_2_10_10_10_REV,
                      u32(1023 | 5 << 20 | 3 << 30))], UB),
    GL.RGBA16F: (np.float32([1.5, -2.0, 65504.0, np.float16(0.1)]),
                 (GL.RGBA, GL.HALF_FLOAT),
                 [(GL.RGBA, GL.FLOAT, f32(1.5, -2.0, 65504.0, np.float16(0.1))),
                  (GL.RGBA, GL.HALF_FLOAT, f16(1.5, -2.0, 65504.0, 0.1))], UB),
    GL.RG16F: (np.float32([0.25, -0.5, 0, 1]), (GL.RG, GL.HALF_FLOAT),
               [(GL.RGBA, GL.FLOAT, f32(0.25, -0.5, 0, 1)),
                (GL.RG, GL.HALF_FLOAT, f16(0.25, -0.5))], (GL.RGBA, GL.HALF_FLOAT)),
    GL.R32F: (np.float32([3.25, 0, 0, 1]), (GL.RED, GL.FLOAT),
              [(GL.RGBA, GL.FLOAT, f32(3.25, 0, 0, 1)), (GL.RED, GL.FLOAT, f32(3.25))],
              (GL.RGBA_INTEGER, GL.INT)),
    GL.RGBA32F: (np.float32([1e30, -7.5, 0.1, 2]), (GL.RGBA, GL.FLOAT),
                 [(GL.RGBA, GL.FLOAT, f32(1e30, -7.5, 0.1, 2))], UB),
    GL.R11F_G11F_B10F: (np.float32([1.0, 0.5, 2.0, 1]),
                        (GL.RGB, GL.UNSIGNED_INT_10F_11F_11F_REV),
                        [(GL.RGBA, GL.FLOAT, f32(1.0, 0.5, 2.0, 1)),
                         (GL.RGB, GL.UNSIGNED_INT_10F_11F_11F_REV,
                          u32(15 << 6 | (14 << 6) << 11 | (16 << 5) << 22))], UB),
}


def _view_for(type, nbytes):
    dtype = {GL.FLOAT: np.float32, GL.HALF_FLOAT: np.uint16, GL.INT: np.int32,
             GL.UNSIGNED_INT: np.uint32, GL.BYTE: np.int8, GL.SHORT: np.int16,
             GL.UNSIGNED_SHORT: np.uint16, GL.UNSIGNED_SHORT_5_6_5: np.uint16,
             GL.UNSIGNED_SHORT_4_4_4_4: np.uint16, GL.UNSIGNED_SHORT_5_5_5_1: np.uint16,
             GL.UNSIGNED_INT_2_10_10_10_REV: np.uint32,
             GL.UNSIGNED_INT_10F_11F_11F_REV: np.uint32}.get(type, np.uint8)
    out = np.zeros(nbytes // np.dtype(dtype).itemsize, dtype)
    out.view(np.uint8)[:] = 0xEE
    return out


def _fbo_with(internalformat, stored, w=2, h=1):
    fb = FakeFramebuffer(w, h, [internalformat])
    fb.color()[0, 0, 0] = stored
    return fb


@pytest.mark.parametrize("internalformat", list(CASES), ids=lambda f: fmt(f).name)
def test_every_accepted_pair_reads_exact_values(internalformat):
    stored, impl, pairs, refused = CASES[internalformat]
    gl = make(w=2, h=1)
    bind(gl, read=_fbo_with(internalformat, stored))
    gl.pixelStorei(gl.PACK_ALIGNMENT, 1)
    assert implementation_read_pair(fmt(internalformat), True) == impl
    assert gl._implementation_read_pair() == impl
    assert {(f, t) for f, t, _ in pairs} == {impl, pairs[0][:2]}
    for format, type, expected in pairs:
        out = _view_for(type, 2 * len(expected))              # room for 2 pixels
        gl.readPixels(0, 0, 1, 1, format, type, out)
        assert gl.getError() == gl.NO_ERROR, (format, type)
        raw = out.view(np.uint8)
        assert raw[:len(expected)].tolist() == expected, (format, type)
        assert raw[len(expected):].tolist() == [0xEE] * len(expected)   # one pixel only
    format, type = refused
    out = _view_for(type, 16)
    gl.readPixels(0, 0, 1, 1, format, type, out)
    assert gl.getError() == gl.INVALID_OPERATION
    assert out.view(np.uint8).tolist() == [0xEE] * 16


# the clear value (clearBuffer kind, values) that stores CASES' element
CLEAR = {
    GL.RGBA8: ("f", [1, 128 / 255, 1 / 255, 0]),
    GL.RGB8: ("f", [10 / 255, 20 / 255, 30 / 255, 1]),
    GL.RG8: ("f", [10 / 255, 20 / 255, 0, 1]), GL.R8: ("f", [7 / 255, 0, 0, 1]),
    GL.RGB565: ("f", [1, 32 / 63, 1 / 31, 1]), GL.RGBA4: ("f", [1, 8 / 15, 1 / 15, 0]),
    GL.RGB5_A1: ("f", [1, 16 / 31, 0, 1]), GL.RGB10_A2: ("f", CASES[GL.RGB10_A2][0]),
    GL.SRGB8_ALPHA8: ("f", CASES[GL.SRGB8_ALPHA8][0]),
    GL.RGBA8I: ("i", [-128, 127, -1, 5]), GL.RGBA8UI: ("u", [255, 0, 1, 2]),
    GL.R16UI: ("u", [65535, 0, 0, 1]), GL.RG32I: ("i", [-2 ** 31, 2 ** 31 - 1, 0, 1]),
    GL.RGBA16I: ("i", [-32768, 32767, 0, -1]), GL.RGB10_A2UI: ("u", [1023, 0, 5, 3]),
    GL.RGBA16F: ("f", CASES[GL.RGBA16F][0]), GL.RG16F: ("f", CASES[GL.RG16F][0]),
    GL.R32F: ("f", CASES[GL.R32F][0]), GL.RGBA32F: ("f", CASES[GL.RGBA32F][0]),
    GL.R11F_G11F_B10F: ("f", CASES[GL.R11F_G11F_B10F][0]),
}


@pytest.mark.parametrize("internalformat", list(CASES), ids=lambda f: fmt(f).name)
def test_every_pair_from_a_cleared_renderbuffer(internalformat):
    """The same values through a real framebuffer object, written by clearBuffer."""
    _, impl, pairs, _ = CASES[internalformat]
    gl = make(w=2, h=1)
    gl.getExtension("EXT_color_buffer_float")
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, internalformat, 2, 1)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    kind, value = CLEAR[internalformat]
    {"f": gl.clearBufferfv, "i": gl.clearBufferiv, "u": gl.clearBufferuiv}[kind](
        gl.COLOR, 0, np.array(value, {"f": np.float32, "i": np.int32, "u": np.uint32}[kind]))
    gl.pixelStorei(gl.PACK_ALIGNMENT, 1)
    assert gl.getError() == gl.NO_ERROR
    assert gl._implementation_read_pair() == impl
    for format, type, expected in pairs:
        out = _view_for(type, 2 * len(expected) + 4)
        gl.readPixels(-1, 0, 2, 1, format, type, out)        # x = -1 is outside
        assert gl.getError() == gl.NO_ERROR
        raw = out.view(np.uint8).tolist()
        n = len(expected)
        assert raw[:n] == [0xEE] * n and raw[n:2 * n] == expected, (format, type)


def test_pixels_outside_a_fbo_stay_untouched_for_every_kind():
    gl = make()
    fb = _fbo_with(GL.RGBA32I, [-5, 6, -7, 8])
    bind(gl, read=fb)
    out = np.full(3 * 4, 99, np.int32)
    gl.readPixels(-1, 0, 3, 1, gl.RGBA_INTEGER, gl.INT, out)
    assert gl.getError() == gl.NO_ERROR
    assert out.tolist() == [99] * 4 + [-5, 6, -7, 8] + [0, 0, 0, 0]   # x=1 stored 0


def test_default_framebuffer_rgba8_and_alpha_false():
    gl = make(w=2, h=2)
    gl.clearColor(1, 0.5, 0, 0.25)
    gl.clear(gl.COLOR_BUFFER_BIT)
    out, err = read(gl, 0, 0, 2, 2)
    assert err == gl.NO_ERROR and out.tolist() == [255, 128, 0, 64] * 4
    assert gl._implementation_read_pair() == (gl.RGBA, gl.UNSIGNED_BYTE)
    opaque = make("webgl", w=1, h=1, alpha=False)
    opaque._fb.color[3] = 7                      # whatever alpha is stored reads as 1
    out, err = read(opaque, 0, 0, 1, 1)
    assert err == gl.NO_ERROR and out.tolist() == [0, 0, 0, 255]
    assert opaque._implementation_read_pair() == (gl.RGBA, gl.UNSIGNED_BYTE)


def test_antialiased_default_framebuffer_resolves():
    gl = make(w=1, h=1, antialias=True)
    gl._fb.color[:] = [200, 0, 10, 255, 100, 0, 10, 255, 0, 0, 11, 255, 0, 0, 11, 255]
    out, err = read(gl, 0, 0, 1, 1)
    # llvmpipe's resolve: float mean of k/255, to unorm8 rounding half to even, so
    # (10+10+11+11)/4 = 10.5 gives 10 (the exact rounded mean would be 11)
    assert err == gl.NO_ERROR and out.tolist() == [75, 0, 10, 255]


def test_framebuffer_errors():
    gl = make()
    out = Uint8Array(16)
    for fb, code in ((FakeFramebuffer(1, 1, [GL.RGBA8], samples=4), gl.INVALID_OPERATION),
                     (FakeFramebuffer(1, 1, [GL.RGBA8], read_index=None),
                      gl.INVALID_OPERATION),
                     (FakeFramebuffer(1, 1, [GL.RGBA8],
                                      status=GL.FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
                      gl.INVALID_FRAMEBUFFER_OPERATION)):
        fb.colors[0].data[:] = 255
        bind(gl, read=fb)
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
        assert gl.getError() == code
        assert not out.any()
        pair = gl._implementation_read_pair()       # a MSAA FBO has one, only no reads
        assert pair == ((gl.RGBA, gl.UNSIGNED_BYTE) if fb.samples > 1 else None)
        assert gl.getError() == (gl.NO_ERROR if fb.samples > 1 else code)


def test_implementation_pair_errors():
    gl = make()
    bind(gl, read=FakeFramebuffer(1, 1, [GL.RGBA8], read_index=None))
    assert gl._implementation_read_format() is None
    assert gl.getError() == gl.INVALID_OPERATION
    bind(gl, read=FakeFramebuffer(1, 1, [GL.RGBA8], status=GL.FRAMEBUFFER_UNSUPPORTED))
    assert gl._implementation_read_type() is None
    assert gl.getError() == gl.INVALID_FRAMEBUFFER_OPERATION
    bind(gl, read=FakeFramebuffer(1, 1, [GL.RGBA4]))
    assert (gl._implementation_read_format(), gl._implementation_read_type()) == \
        (gl.RGBA, gl.UNSIGNED_SHORT_4_4_4_4)
    gl1 = make("webgl")
    bind(gl1, read=FakeFramebuffer(1, 1, [GL.RGBA16F]))
    assert gl1._implementation_read_pair() == (gl.RGBA, 0x8D61)   # HALF_FLOAT_OES


def _packed_fbo(w, h):
    """An RGB565 FBO whose pixel (x, y) has k = (x, y, 1): 2-byte pixels."""
    fb = FakeFramebuffer(w, h, [GL.RGB565])
    c = fb.color()
    for y in range(h):
        for x in range(w):
            c[y, x, 0] = [round(x * 255 / 31), round(y * 255 / 63), round(255 / 31), 255]
    return fb


def _px(x, y):
    return u16(x << 11 | y << 5 | 1)


def test_pack_alignment_with_2_byte_pixels():
    gl = make()
    bind(gl, read=_packed_fbo(3, 2))
    out = np.full(8 + 6, 0xAB, np.uint8).view(np.uint16)   # rows of 6 bytes -> stride 8
    gl.readPixels(0, 0, 3, 2, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, out)
    assert gl.getError() == gl.NO_ERROR
    raw = out.view(np.uint8).tolist()
    assert raw[:6] == _px(0, 0) + _px(1, 0) + _px(2, 0) and raw[6:8] == [0xAB] * 2
    assert raw[8:14] == _px(0, 1) + _px(1, 1) + _px(2, 1)
    gl.readPixels(0, 0, 3, 2, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, np.zeros(6, np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION         # 12 bytes < 14 needed


def test_pack_row_length_skip_pixels_skip_rows_exact_layout():
    gl = make()
    bind(gl, read=_packed_fbo(4, 3))
    gl.pixelStorei(gl.PACK_ALIGNMENT, 8)
    gl.pixelStorei(gl.PACK_ROW_LENGTH, 5)     # 10 bytes -> stride 16
    gl.pixelStorei(gl.PACK_SKIP_PIXELS, 2)
    gl.pixelStorei(gl.PACK_SKIP_ROWS, 1)
    need = 16 + 4 + 16 + 2 * 2                # skip row, skip 2 px, 1 full row + 2 px
    out = np.full(need // 2, 0xCDCD, np.uint16)
    gl.readPixels(1, 1, 2, 2, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, out)
    assert gl.getError() == gl.NO_ERROR
    raw = out.view(np.uint8).tolist()
    expected = [0xCD] * need
    expected[20:24] = _px(1, 1) + _px(2, 1)
    expected[36:40] = _px(1, 2) + _px(2, 2)
    assert raw == expected
    gl.readPixels(1, 1, 2, 2, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, np.zeros(need // 2 - 1,
                                                                           np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.pixelStorei(gl.PACK_SKIP_PIXELS, 4)    # 4 + 2 > ROW_LENGTH 5 (WebGL 2.0 §5.36)
    gl.readPixels(0, 0, 2, 1, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, np.zeros(64, np.uint16))
    assert gl.getError() == gl.INVALID_OPERATION


def test_partly_outside_rectangle_with_padding_leaves_bytes_untouched():
    gl = make()
    fb = FakeFramebuffer(2, 2, [GL.R8])
    fb.color()[..., 0, 0] = [[1, 2], [3, 4]]
    bind(gl, read=fb)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4)      # 3-byte rows -> stride 4
    out = np.full(4 * 2 + 3, 9, np.uint8)
    gl.readPixels(-1, 1, 3, 3, gl.RED, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.NO_ERROR
    assert out.tolist() == [9, 3, 4, 9] + [9] * 4 + [9, 9, 9]   # rows y = 2, 3 outside


def test_view_type_must_match_type():
    gl = make()
    bind(gl, read=_packed_fbo(1, 1))
    for view in (np.zeros(4, np.uint8), np.zeros(2, np.int16), np.zeros(1, np.uint32)):
        gl.readPixels(0, 0, 1, 1, gl.RGB, gl.UNSIGNED_SHORT_5_6_5, view)
        assert gl.getError() == gl.INVALID_OPERATION and not view.any()
    bind(gl, read=_fbo_with(GL.RGBA32F, np.float32([1, 2, 3, 4])))
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, np.zeros(16, np.uint8))
    assert gl.getError() == gl.INVALID_OPERATION
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, np.zeros(4, np.int32))
    assert gl.getError() == gl.INVALID_OPERATION


def test_dst_offset_counts_elements_of_the_view():
    gl = make()
    bind(gl, read=_fbo_with(GL.RGBA32F, np.float32([1, 2, 3, 4])))
    out = Float32Array(7)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out, 3)
    assert gl.getError() == gl.NO_ERROR and out.tolist() == [0, 0, 0, 1, 2, 3, 4]
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out, 4)
    assert gl.getError() == gl.INVALID_OPERATION             # 3 floats left
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out, 8)
    assert gl.getError() == gl.INVALID_VALUE                 # past the end


def test_size_errors_write_nothing():
    gl = make()
    out = Uint8Array(8)
    gl.readPixels(0, 0, -1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_VALUE
    gl.readPixels(0, 0, 1, -5, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_VALUE
    gl.clearColor(1, 1, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.readPixels(0, 0, 3, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_OPERATION and not out.any()
    gl.readPixels(0, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, Uint8Array(0))
    assert gl.getError() == gl.NO_ERROR


def test_pixel_pack_buffer_float_reads_with_offset():
    gl = make()
    bind(gl, read=_fbo_with(GL.RGBA32F, np.float32([1.5, 2, 3, -4])))
    pbo = gl.createBuffer()
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo)
    gl.bufferData(gl.PIXEL_PACK_BUFFER, 4 + 32, gl.STREAM_READ)
    gl.readPixels(0, 0, 2, 1, gl.RGBA, gl.FLOAT, 4)
    assert gl.getError() == gl.NO_ERROR
    back = Uint8Array(36)
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, back)
    assert back.tolist() == [0] * 4 + f32(1.5, 2, 3, -4) + f32(0, 0, 0, 0)
    gl.readPixels(0, 0, 2, 1, gl.RGBA, gl.FLOAT, 5)
    assert gl.getError() == gl.INVALID_OPERATION            # 1 byte past the end
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, 0)
    assert gl.getError() == gl.INVALID_OPERATION            # pair not allowed
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, Float32Array(4))
    assert gl.getError() == gl.INVALID_OPERATION            # a view while a PBO is bound


def test_webgl1_pairs_and_enums():
    gl = make("webgl", w=1, h=1)
    for format, type, code in ((GL.RGBA, GL.UNSIGNED_BYTE, GL.NO_ERROR),
                               (GL.RGB, GL.UNSIGNED_BYTE, GL.INVALID_OPERATION),
                               (GL.RED, GL.UNSIGNED_BYTE, GL.INVALID_ENUM),
                               (GL.RGBA, 0x8D61, GL.INVALID_ENUM)):
        gl.readPixels(0, 0, 1, 1, format, type, Uint16Array(4) if type == 0x8D61
                      else Uint8Array(4))
        assert gl.getError() == code, (format, type)
    gl.getExtension("OES_texture_half_float")
    gl.readPixels(0, 0, 1, 1, gl.RGBA, 0x8D61, Uint16Array(4))
    assert gl.getError() == gl.INVALID_OPERATION             # known now, not allowed


# ----------------------------------------------------------- copyTex* source --

def test_read_color_rect_converts_to_the_destination_format():
    gl = make()
    fb = FakeFramebuffer(2, 1, [GL.RGBA8])
    fb.color()[0, :, 0] = [[10, 20, 30, 40], [50, 60, 70, 80]]
    bind(gl, read=fb)
    for internal, expected in ((GL.RGB8, [[10, 20, 30, 255], [50, 60, 70, 255]]),
                               (GL.R8, [[10, 0, 0, 255], [50, 0, 0, 255]]),
                               (GL.RGBA8, [[10, 20, 30, 40], [50, 60, 70, 80]])):
        assert gl._copy_source_error(fmt(internal)) == 0
        got = gl._read_color_rect(0, 0, 2, 1, fmt(internal))
        assert got.dtype == np.uint8 and got[0].tolist() == expected
    outside = gl._read_color_rect(1, 0, 2, 2, fmt(GL.RGBA8))
    assert outside.tolist() == [[[50, 60, 70, 80], [0, 0, 0, 0]], [[0] * 4, [0] * 4]]


def test_read_color_rect_srgb_int_float():
    gl = make()
    srgb = _fbo_with(GL.SRGB8_ALPHA8, np.float32([SRGB_DECODED[77], 0, 1, 1]))
    bind(gl, read=srgb)
    got = gl._read_color_rect(0, 0, 1, 1, fmt(GL.SRGB8_ALPHA8))
    assert got.dtype == np.float32 and got[0, 0].tolist() == \
        np.float32([SRGB_DECODED[77], 0, 1, 1]).tolist()
    bind(gl, read=_fbo_with(GL.RGBA32I, [-9, 8, 7, 6]))
    assert gl._read_color_rect(0, 0, 1, 1, fmt(GL.RG32I))[0, 0].tolist() == [-9, 8, 0, 1]
    bind(gl, read=_fbo_with(GL.RGBA16F, np.float32([0.5, 2, 3, 4])))
    assert gl._read_color_rect(0, 0, 1, 1, fmt(GL.RGBA16F))[0, 0].tolist() == [0.5, 2, 3, 4]


def test_copy_source_errors_table_3_15():
    gl = make()
    cases = ((GL.RGBA8, GL.RGBA8, 0), (GL.RGBA8, GL.RGB8, 0),
             (GL.RGB8, GL.RGBA8, GL.INVALID_OPERATION),          # no alpha in the source
             (GL.RGBA8, GL.RGBA32F, GL.INVALID_OPERATION),       # fixed -> float
             (GL.RGBA8, GL.RGBA8UI, GL.INVALID_OPERATION),       # fixed -> integer
             (GL.RGBA8I, GL.RGBA8UI, GL.INVALID_OPERATION),      # signed -> unsigned
             (GL.RGBA8I, GL.R8I, 0), (GL.RGBA16I, GL.R8I, GL.INVALID_OPERATION),  # sizes
             (GL.RGBA8, GL.SRGB8_ALPHA8, GL.INVALID_OPERATION),  # linear -> sRGB
             (GL.SRGB8_ALPHA8, GL.SRGB8_ALPHA8, 0),
             (GL.RGB565, GL.RGB8, GL.INVALID_OPERATION), (GL.RGB565, GL.RGB565, 0),
             (GL.RGBA32F, GL.R32F, 0), (GL.RGBA32F, GL.R16F, GL.INVALID_OPERATION),
             (GL.RGBA8, GL.DEPTH_COMPONENT16, GL.INVALID_OPERATION))
    for source, dest, code in cases:
        bind(gl, read=FakeFramebuffer(1, 1, [source]))
        assert gl._copy_source_error(fmt(dest)) == code, (fmt(source).name, fmt(dest).name)
    bind(gl, read=FakeFramebuffer(1, 1, [GL.RGBA8], samples=4))
    assert gl._copy_source_error(fmt(GL.RGBA8)) == gl.INVALID_OPERATION
    bind(gl, read=FakeFramebuffer(1, 1, [GL.RGBA8], status=GL.FRAMEBUFFER_UNSUPPORTED))
    assert gl._copy_source_error(fmt(GL.RGBA8)) == gl.INVALID_FRAMEBUFFER_OPERATION


def test_read_buffer_none_and_incomplete_real_framebuffers():
    gl = make(w=1, h=1)
    out = Uint8Array(4)
    gl.readBuffer(gl.NONE)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_OPERATION
    gl.readBuffer(gl.BACK)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, gl.createFramebuffer())   # no attachment
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert gl.getError() == gl.INVALID_FRAMEBUFFER_OPERATION
    assert gl._implementation_read_pair() is None
    assert gl.getError() == gl.INVALID_FRAMEBUFFER_OPERATION
