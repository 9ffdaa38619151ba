"""The WebGL texture and sampler calls (pygl/webgl/textures.py): GL errors, the stored
texels of each format after upload (read from the texture's storage, which is what the
C sampler reads), unpack parameters, image sources, storage, mipmap generation, copies
from the framebuffer and completeness."""
import numpy as np
import pytest
from PIL import Image

import pygl
from pygl import constants as GL


def ctx(version="webgl2", **attrs):
    return pygl.Canvas(4, 4).getContext(version, **attrs)


def err(gl):
    e = gl.getError()
    assert gl.getError() == GL.NO_ERROR
    return e


def bound(gl, target=GL.TEXTURE_2D):
    t = gl.createTexture()
    gl.bindTexture(target, t)
    return t


def stored(tex, level=0, face=0):
    return tex._images[(face, level)].data


U8 = np.uint8


# ------------------------------------------------------------- objects --------

def test_create_bind_is_delete():
    gl = ctx()
    t = gl.createTexture()
    assert not gl.isTexture(t)
    gl.bindTexture(GL.TEXTURE_2D, t)
    assert gl.isTexture(t) and gl.getParameter(GL.TEXTURE_BINDING_2D) is t
    gl.bindTexture(GL.TEXTURE_CUBE_MAP, t)
    assert err(gl) == GL.INVALID_OPERATION          # target fixed by the first bind
    gl.activeTexture(GL.TEXTURE5)
    assert gl.getParameter(GL.TEXTURE_BINDING_2D) is None
    gl.bindTexture(GL.TEXTURE_2D, t)
    gl.deleteTexture(t)
    assert not gl.isTexture(t) and gl.getParameter(GL.TEXTURE_BINDING_2D) is None
    gl.activeTexture(GL.TEXTURE0)
    assert gl.getParameter(GL.TEXTURE_BINDING_2D) is None     # unbound from every unit
    gl.bindTexture(GL.TEXTURE_2D, t)
    assert err(gl) == GL.INVALID_OPERATION
    gl.bindTexture(GL.TEXTURE_3D + 1000, None)
    assert err(gl) == GL.INVALID_ENUM


def test_webgl1_has_no_3d_targets():
    gl = ctx("webgl")
    gl.bindTexture(GL.TEXTURE_3D, gl.createTexture())
    assert err(gl) == GL.INVALID_ENUM
    assert not hasattr(gl, "texImage3D") and not hasattr(gl, "createSampler")


def test_other_context_texture_is_invalid_operation():
    gl, other = ctx(), ctx()
    gl.bindTexture(GL.TEXTURE_2D, other.createTexture())
    assert err(gl) == GL.INVALID_OPERATION


# -------------------------------------------------------------- errors --------

def rgba(n=4):
    return np.arange(n * 4, dtype=U8)


@pytest.mark.parametrize("call,code", [
    (lambda gl: gl.texImage2D(GL.TEXTURE_3D, 0, GL.RGBA, 1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_ENUM),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, 0x80E0,  # BGR: not WebGL
                              GL.UNSIGNED_BYTE, None), GL.INVALID_ENUM),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, 0x1234, 1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_ENUM),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, -1, GL.RGBA, 1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 15, GL.RGBA, 1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 1, GL.RGBA, 8193, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, -1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 1, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL.RGBA, 2, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_VALUE),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA8, 1, 1, 0, GL.RGB,
                              GL.UNSIGNED_BYTE, None), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA8, 1, 1, 0, GL.RGBA,
                              GL.FLOAT, None), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA,
                              GL.FLOAT, None), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.R32F, 1, 1, 0, GL.RED_INTEGER,
                              GL.FLOAT, None), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, np.zeros(4, np.uint16)), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 2, 2, 0, GL.RGBA,
                              GL.UNSIGNED_BYTE, np.zeros(15, U8)), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 2, 2, 0, GL.RGBA,
                              GL.FLOAT, np.zeros(16, np.float64)), GL.INVALID_OPERATION),
    (lambda gl: gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 16384, 16384, 0, GL.RGBA,
                              GL.FLOAT, None), GL.OUT_OF_MEMORY),
])
def test_tex_image_2d_errors(call, code):
    gl = ctx()
    t = bound(gl)
    call(gl)
    assert err(gl) == code
    assert t._images == {}                            # nothing happened


def test_tex_image_without_texture_bound_is_invalid_operation():
    gl = ctx()
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.INVALID_OPERATION


def test_webgl1_rules():
    gl = ctx("webgl")
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGB, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.INVALID_OPERATION            # internalformat != format
    gl.texImage2D(GL.TEXTURE_2D, 1, GL.RGBA, 3, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.INVALID_VALUE                # NPOT mipmap level
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA8, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.INVALID_ENUM                 # no sized formats in WebGL 1
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.FLOAT, None)
    assert err(gl) == GL.INVALID_ENUM                 # OES_texture_float not enabled
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 3, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.NO_ERROR and t._images[(0, 0)].width == 3


def test_huge_row_length_with_tiny_array_is_invalid_operation():
    gl = ctx()
    t = bound(gl)
    gl.pixelStorei(GL.UNPACK_ROW_LENGTH, 1 << 30)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, rgba(2))
    assert err(gl) == GL.INVALID_OPERATION and t._images == {}
    gl.pixelStorei(GL.UNPACK_ROW_LENGTH, 1)
    gl.pixelStorei(GL.UNPACK_SKIP_PIXELS, 1)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, rgba(2))
    assert err(gl) == GL.INVALID_OPERATION            # skip + width > row length


# -------------------------------------------------------- formats: stored ------

def upload(internalformat, format, type, data, w=1, h=1, gl=None):
    gl = gl or ctx()
    t = bound(gl)
    gl.pixelStorei(GL.UNPACK_ALIGNMENT, 1)
    gl.texImage2D(GL.TEXTURE_2D, 0, internalformat, w, h, 0, format, type, data)
    assert err(gl) == GL.NO_ERROR
    return stored(t)[0]


def test_rgba8_and_unsized_formats_exact():
    assert upload(GL.RGBA8, GL.RGBA, GL.UNSIGNED_BYTE,
                  np.array([1, 2, 3, 4], U8))[0, 0].tolist() == [1, 2, 3, 4]
    assert upload(GL.RGB, GL.RGB, GL.UNSIGNED_BYTE,
                  np.array([1, 2, 3], U8))[0, 0].tolist() == [1, 2, 3, 255]
    assert upload(GL.LUMINANCE, GL.LUMINANCE, GL.UNSIGNED_BYTE,
                  np.array([9], U8))[0, 0].tolist() == [9, 9, 9, 255]
    assert upload(GL.ALPHA, GL.ALPHA, GL.UNSIGNED_BYTE,
                  np.array([9], U8))[0, 0].tolist() == [0, 0, 0, 9]
    assert upload(GL.LUMINANCE_ALPHA, GL.LUMINANCE_ALPHA, GL.UNSIGNED_BYTE,
                  np.array([9, 7], U8))[0, 0].tolist() == [9, 9, 9, 7]
    assert upload(GL.R8, GL.RED, GL.UNSIGNED_BYTE,
                  np.array([9], U8))[0, 0].tolist() == [9, 0, 0, 255]
    assert upload(GL.RG8, GL.RG, GL.UNSIGNED_BYTE,
                  np.array([9, 8], U8))[0, 0].tolist() == [9, 8, 0, 255]


def test_packed_formats_quantize_to_their_bits():
    # 16-bit packed formats: 8-bit texels, each channel rounded to its bits and widened
    # by bit replication (as Mesa unpacks them)
    v = upload(GL.RGBA4, GL.RGBA, GL.UNSIGNED_BYTE, np.array([255, 128, 8, 0], U8))
    assert v[0, 0].tolist() == [255, 136, 0, 0]
    v = upload(GL.RGB565, GL.RGB, GL.UNSIGNED_SHORT_5_6_5,
               np.array([(31 << 11) | (32 << 5) | 1], np.uint16))
    assert v[0, 0].tolist() == [255, 130, 8, 255]
    v = upload(GL.RGB565, GL.RGB, GL.UNSIGNED_BYTE, np.array([199, 7, 8], U8))
    assert v[0, 0].tolist() == [198, 8, 8, 255]          # 24 -> 198, 2 -> 8, 1 -> 8
    v = upload(GL.RGB5_A1, GL.RGBA, GL.UNSIGNED_SHORT_5_5_5_1,
               np.array([(1 << 11) | 1], np.uint16))
    assert v[0, 0].tolist() == [8, 0, 0, 255]
    v = upload(GL.RGB10_A2, GL.RGBA, GL.UNSIGNED_INT_2_10_10_10_REV,
               np.array([1023 | (512 << 10) | (3 << 30)], np.uint32))
    assert v[0, 0].tolist() == pytest.approx([1.0, 512 / 1023, 0.0, 1.0], abs=1e-7)


def test_snorm_half_float_and_shared_exponent():
    v = upload(GL.RGBA8_SNORM, GL.RGBA, GL.BYTE, np.array([-128, -127, 0, 127], np.int8))
    assert v[0, 0].tolist() == [-1.0, -1.0, 0.0, 1.0]
    half = np.array([1.0, 0.5, -2.0, 65504.0], np.float16).view(np.uint16)
    v = upload(GL.RGBA16F, GL.RGBA, GL.HALF_FLOAT, half)
    assert v[0, 0].tolist() == [1.0, 0.5, -2.0, 65504.0]
    v = upload(GL.RGBA16F, GL.RGBA, GL.FLOAT, np.array([1 / 3, 0, 0, 1], np.float32))
    assert v[0, 0, 0] == np.float32(np.float16(1 / 3))
    v = upload(GL.RGB9_E5, GL.RGB, GL.FLOAT, np.array([1.0, 0.5, 0.25], np.float32))
    assert v[0, 0].tolist() == [1.0, 0.5, 0.25, 1.0]
    packed = np.array([1 | ((15 + 9) << 27)], np.uint32)      # r = 1 * 2^(24-15-9)
    v = upload(GL.RGB9_E5, GL.RGB, GL.UNSIGNED_INT_5_9_9_9_REV, packed)
    assert v[0, 0].tolist() == [1.0, 0.0, 0.0, 1.0]
    v = upload(GL.R11F_G11F_B10F, GL.RGB, GL.FLOAT, np.array([1.0, -1.0, 1e9], np.float32))
    assert v[0, 0].tolist() == [1.0, 0.0, 64512.0, 1.0]


def test_srgb_is_decoded_to_linear():
    v = upload(GL.SRGB8_ALPHA8, GL.RGBA, GL.UNSIGNED_BYTE, np.array([0, 10, 255, 51], U8))
    assert v[0, 0].tolist() == pytest.approx(
        [0.0, 10 / 255 / 12.92, 1.0, 0.2], rel=1e-6)
    v = upload(GL.SRGB8, GL.RGB, GL.UNSIGNED_BYTE, np.array([128, 128, 128], U8))
    assert v[0, 0, 0] == pytest.approx(((128 / 255 + 0.055) / 1.055) ** 2.4, rel=1e-6)


def test_integer_formats_keep_their_values():
    v = upload(GL.RGBA8I, GL.RGBA_INTEGER, GL.BYTE, np.array([-128, -1, 0, 127], np.int8))
    assert v.dtype == np.int32 and v[0, 0].tolist() == [-128, -1, 0, 127]
    v = upload(GL.R32UI, GL.RED_INTEGER, GL.UNSIGNED_INT, np.array([0xFFFFFFFF], np.uint32))
    assert v.dtype == np.uint32 and v[0, 0].tolist() == [0xFFFFFFFF, 0, 0, 1]
    v = upload(GL.RGB10_A2UI, GL.RGBA_INTEGER, GL.UNSIGNED_INT_2_10_10_10_REV,
               np.array([1023 | (3 << 30)], np.uint32))
    assert v[0, 0].tolist() == [1023, 0, 0, 3]


def test_depth_formats():
    v = upload(GL.DEPTH_COMPONENT16, GL.DEPTH_COMPONENT, GL.UNSIGNED_SHORT,
               np.array([65535, 0], np.uint16), w=2)
    assert v[0].tolist() == [[1.0, 0, 0, 1], [0.0, 0, 0, 1]]
    v = upload(GL.DEPTH24_STENCIL8, GL.DEPTH_STENCIL, GL.UNSIGNED_INT_24_8,
               np.array([(1 << 31) | 0xAB], np.uint32))
    assert v[0, 0, 0] == pytest.approx(2 ** 23 / (2 ** 24 - 1), rel=1e-7)
    v = upload(GL.DEPTH_COMPONENT32F, GL.DEPTH_COMPONENT, GL.FLOAT,
               np.array([0.3, 7.0], np.float32), w=2)
    assert v[0, :, 0].tolist() == [np.float32(0.3), 1.0]
    gl = ctx()
    bound(gl, GL.TEXTURE_3D)
    gl.texImage3D(GL.TEXTURE_3D, 0, GL.DEPTH_COMPONENT16, 1, 1, 1, 0, GL.DEPTH_COMPONENT,
                  GL.UNSIGNED_SHORT, None)
    assert err(gl) == GL.INVALID_OPERATION


# --------------------------------------------------------------- unpack -------

def test_unpack_alignment_pads_rows():
    gl = ctx()
    t = bound(gl)
    data = np.array([1, 2, 3, 4, 5, 6, 0, 0, 7, 8, 9, 10, 11, 12], U8)   # 2x2 RGB, align 4
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGB, 2, 2, 0, GL.RGB, GL.UNSIGNED_BYTE, data)
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[0, :, :, :3].tolist() == [[[1, 2, 3], [4, 5, 6]],
                                               [[7, 8, 9], [10, 11, 12]]]
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGB, 2, 2, 0, GL.RGB, GL.UNSIGNED_BYTE, data[:13])
    assert err(gl) == GL.INVALID_OPERATION        # the last row needs 6 bytes


def test_row_length_and_skips():
    gl = ctx()
    t = bound(gl)
    gl.pixelStorei(GL.UNPACK_ALIGNMENT, 1)
    gl.pixelStorei(GL.UNPACK_ROW_LENGTH, 3)
    gl.pixelStorei(GL.UNPACK_SKIP_PIXELS, 1)
    gl.pixelStorei(GL.UNPACK_SKIP_ROWS, 1)
    src = np.arange(9, dtype=U8)                  # 3x3 LUMINANCE
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.LUMINANCE, 2, 2, 0, GL.LUMINANCE,
                  GL.UNSIGNED_BYTE, src)
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[0, :, :, 0].tolist() == [[4, 5], [7, 8]]


def test_src_offset_counts_elements():
    gl = ctx()
    t = bound(gl)
    src = np.array([0, 0, 1, 2, 3, 4], np.float32)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 1, 1, 0, GL.RGBA, GL.FLOAT, src, 2)
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 0, 0].tolist() == [1, 2, 3, 4]
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 1, 1, 0, GL.RGBA, GL.FLOAT, src, 3)
    assert err(gl) == GL.INVALID_OPERATION


def test_flip_y_and_premultiply_on_array_buffer_views():
    gl = ctx()
    t = bound(gl)
    gl.pixelStorei(GL.UNPACK_FLIP_Y_WEBGL, True)
    gl.pixelStorei(GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL, True)
    data = np.array([200, 100, 50, 255, 200, 100, 50, 128], U8)     # rows 0, 1
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, data)
    assert err(gl) == GL.NO_ERROR
    s = stored(t)[0, :, 0]
    assert s[0].tolist() == [100, 50, 25, 128]      # was row 1, premultiplied
    assert s[1].tolist() == [200, 100, 50, 255]
    bound(gl, GL.TEXTURE_3D)
    gl.texImage3D(GL.TEXTURE_3D, 0, GL.RGBA, 1, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, rgba(1))
    assert err(gl) == GL.INVALID_OPERATION          # WebGL 2.0: no flip/premultiply in 3D


def test_pixel_unpack_buffer_form():
    gl = ctx()
    t = bound(gl)
    b = gl.createBuffer()
    gl.bindBuffer(GL.PIXEL_UNPACK_BUFFER, b)
    gl.bufferData(GL.PIXEL_UNPACK_BUFFER, np.arange(8, dtype=U8), GL.STATIC_DRAW)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, 4)
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 0, 0].tolist() == [4, 5, 6, 7]
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, 5)
    assert err(gl) == GL.INVALID_OPERATION
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, rgba(1))
    assert err(gl) == GL.INVALID_OPERATION          # a view while a PBO is bound
    gl.bindBuffer(GL.PIXEL_UNPACK_BUFFER, None)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, 0)
    assert err(gl) == GL.INVALID_OPERATION          # an offset without a PBO


# -------------------------------------------------------------- image sources ---

def test_pil_image_and_numpy_sources():
    gl = ctx()
    t = bound(gl)
    img = Image.new("RGBA", (2, 1), (10, 20, 30, 40))
    img.putpixel((1, 0), (50, 60, 70, 80))
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, GL.RGBA, GL.UNSIGNED_BYTE, img)
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[0, 0].tolist() == [[10, 20, 30, 40], [50, 60, 70, 80]]
    arr = np.array([[[1, 2, 3]], [[4, 5, 6]]], U8)           # 2 rows, top first
    gl.pixelStorei(GL.UNPACK_FLIP_Y_WEBGL, True)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGB, GL.RGB, GL.UNSIGNED_BYTE, arr)
    assert stored(t)[0, :, 0].tolist() == [[4, 5, 6, 255], [1, 2, 3, 255]]
    gl.pixelStorei(GL.UNPACK_FLIP_Y_WEBGL, False)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, GL.RGBA, GL.FLOAT,
                  np.full((1, 1, 1), 0.5, np.float32))
    assert stored(t)[0, 0, 0].tolist() == [0.5, 0.5, 0.5, 1.0]


def test_image_source_sized_form_takes_the_skip_subrectangle():
    gl = ctx()
    t = bound(gl)
    arr = np.arange(9, dtype=U8).reshape(3, 3, 1)
    gl.pixelStorei(GL.UNPACK_SKIP_PIXELS, 1)
    gl.pixelStorei(GL.UNPACK_SKIP_ROWS, 2)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.R8, 2, 1, 0, GL.RED, GL.UNSIGNED_BYTE, arr)
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 0, :, 0].tolist() == [7, 8]
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.R8, 3, 1, 0, GL.RED, GL.UNSIGNED_BYTE, arr)
    assert err(gl) == GL.INVALID_OPERATION


def test_image_source_premultiply():
    gl = ctx()
    t = bound(gl)
    gl.pixelStorei(GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL, True)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, GL.RGBA, GL.UNSIGNED_BYTE,
                  np.array([[[255, 100, 0, 51]]], U8))
    assert stored(t)[0, 0, 0].tolist() == [51, 20, 0, 51]


@pytest.mark.parametrize("bad", [np.zeros((2, 2, 5), U8), np.zeros((2, 2, 3), np.int16)])
def test_bad_image_sources_raise_type_error(bad):
    gl = ctx()
    bound(gl)
    with pytest.raises(TypeError):
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, GL.RGBA, GL.UNSIGNED_BYTE, bad)
    with pytest.raises(TypeError):
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, "x")


# --------------------------------------------------------------- sub images ----

def test_tex_sub_image_2d():
    gl = ctx()
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 2, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    gl.texSubImage2D(GL.TEXTURE_2D, 0, 1, 1, 1, 1, GL.RGBA, GL.UNSIGNED_BYTE,
                     np.array([1, 2, 3, 4], U8))
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[0, 1, 1].tolist() == [1, 2, 3, 4]
    assert stored(t)[0, 0, 0].tolist() == [0, 0, 0, 0]
    gl.texSubImage2D(GL.TEXTURE_2D, 0, 1, 1, 2, 1, GL.RGBA, GL.UNSIGNED_BYTE, rgba(2))
    assert err(gl) == GL.INVALID_VALUE
    gl.texSubImage2D(GL.TEXTURE_2D, 1, 0, 0, 1, 1, GL.RGBA, GL.UNSIGNED_BYTE, rgba(1))
    assert err(gl) == GL.INVALID_OPERATION          # level 1 undefined
    gl.texSubImage2D(GL.TEXTURE_2D, 0, 0, 0, 1, 1, GL.RGBA, GL.FLOAT,
                     np.zeros(4, np.float32))
    assert err(gl) == GL.INVALID_OPERATION          # type not in RGBA8's table
    with pytest.raises(TypeError):
        gl.texSubImage2D(GL.TEXTURE_2D, 0, 0, 0, 1, 1, GL.RGBA, GL.UNSIGNED_BYTE, None)


def test_tex_image_and_sub_image_3d():
    gl = ctx()
    t = bound(gl, GL.TEXTURE_2D_ARRAY)
    data = np.arange(2 * 2 * 3, dtype=U8)            # 2x2, 3 layers of R8
    gl.pixelStorei(GL.UNPACK_ALIGNMENT, 1)
    gl.texImage3D(GL.TEXTURE_2D_ARRAY, 0, GL.R8, 2, 2, 3, 0, GL.RED, GL.UNSIGNED_BYTE, data)
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[:, :, :, 0].tolist() == data.reshape(3, 2, 2).tolist()
    gl.texSubImage3D(GL.TEXTURE_2D_ARRAY, 0, 0, 0, 2, 1, 1, 1, GL.RED, GL.UNSIGNED_BYTE,
                     np.array([99], U8))
    assert stored(t)[2, 0, 0, 0] == 99
    gl.texSubImage3D(GL.TEXTURE_2D_ARRAY, 0, 0, 0, 3, 1, 1, 1, GL.RED, GL.UNSIGNED_BYTE,
                     np.array([99], U8))
    assert err(gl) == GL.INVALID_VALUE


def test_image_height_and_skip_images():
    gl = ctx()
    t = bound(gl, GL.TEXTURE_3D)
    gl.pixelStorei(GL.UNPACK_ALIGNMENT, 1)
    gl.pixelStorei(GL.UNPACK_IMAGE_HEIGHT, 2)
    gl.pixelStorei(GL.UNPACK_SKIP_IMAGES, 1)
    data = np.arange(6, dtype=U8)                   # 3 images of 1x2
    gl.texImage3D(GL.TEXTURE_3D, 0, GL.R8, 1, 1, 2, 0, GL.RED, GL.UNSIGNED_BYTE, data)
    assert err(gl) == GL.NO_ERROR and stored(t)[:, 0, 0, 0].tolist() == [2, 4]


# ------------------------------------------------------------------ storage ----

def test_tex_storage_is_immutable():
    gl = ctx()
    t = bound(gl)
    gl.texStorage2D(GL.TEXTURE_2D, 3, GL.RGBA8, 4, 4)
    assert err(gl) == GL.NO_ERROR
    assert gl.getTexParameter(GL.TEXTURE_2D, GL.TEXTURE_IMMUTABLE_FORMAT) is True
    assert gl.getTexParameter(GL.TEXTURE_2D, GL.TEXTURE_IMMUTABLE_LEVELS) == 3
    assert [t._images[(0, k)].width for k in range(3)] == [4, 2, 1]
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert err(gl) == GL.INVALID_OPERATION
    gl.texStorage2D(GL.TEXTURE_2D, 1, GL.RGBA8, 4, 4)
    assert err(gl) == GL.INVALID_OPERATION
    gl.copyTexImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 0, 0, 1, 1, 0)
    assert err(gl) == GL.INVALID_OPERATION
    gl.texSubImage2D(GL.TEXTURE_2D, 2, 0, 0, 1, 1, GL.RGBA, GL.UNSIGNED_BYTE, rgba(1))
    assert err(gl) == GL.NO_ERROR


@pytest.mark.parametrize("call,code", [
    (lambda gl: gl.texStorage2D(GL.TEXTURE_2D, 4, GL.RGBA8, 4, 4), GL.INVALID_OPERATION),
    (lambda gl: gl.texStorage2D(GL.TEXTURE_2D, 0, GL.RGBA8, 4, 4), GL.INVALID_VALUE),
    (lambda gl: gl.texStorage2D(GL.TEXTURE_2D, 1, GL.RGBA8, 0, 4), GL.INVALID_VALUE),
    (lambda gl: gl.texStorage2D(GL.TEXTURE_2D, 1, GL.RGBA, 4, 4), GL.INVALID_ENUM),
    (lambda gl: gl.texStorage2D(GL.TEXTURE_3D, 1, GL.RGBA8, 4, 4), GL.INVALID_ENUM),
])
def test_tex_storage_errors(call, code):
    gl = ctx()
    bound(gl)
    call(gl)
    assert err(gl) == code


def test_tex_storage_3d_and_cube():
    gl = ctx()
    t = bound(gl, GL.TEXTURE_3D)
    gl.texStorage3D(GL.TEXTURE_3D, 3, GL.RGBA8, 4, 2, 4)
    assert [t._images[(0, k)].depth for k in range(3)] == [4, 2, 1]
    t = bound(gl, GL.TEXTURE_CUBE_MAP)
    gl.texStorage2D(GL.TEXTURE_CUBE_MAP, 2, GL.RGB8, 2, 2)
    assert err(gl) == GL.NO_ERROR and len(t._images) == 12
    assert stored(t, 1, 5)[0, 0, 0].tolist() == [0, 0, 0, 255]


# ------------------------------------------------------------------ mipmaps ----

def test_generate_mipmap_values():
    gl = ctx()
    t = bound(gl)
    data = np.array([[0, 255], [255, 255]], U8).reshape(-1)
    gl.pixelStorei(GL.UNPACK_ALIGNMENT, 1)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.LUMINANCE, 2, 2, 0, GL.LUMINANCE,
                  GL.UNSIGNED_BYTE, data)
    gl.generateMipmap(GL.TEXTURE_2D)
    assert err(gl) == GL.NO_ERROR
    # 8-bit rounding half lerps: x: 0 + (255 * 128 + 128 >> 8) = 128, 255;
    # y: 128 + (127 * 128 + 128 >> 8) = 192
    assert stored(t, 1)[0, 0, 0].tolist() == [192, 192, 192, 255]
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA16F, 4, 1, 0, GL.RGBA,
                  GL.FLOAT, np.arange(16, dtype=np.float32))
    gl.generateMipmap(GL.TEXTURE_2D)
    assert err(gl) == GL.INVALID_OPERATION            # RGBA16F is not color-renderable


@pytest.mark.parametrize("internalformat,format,type", [
    (GL.RGBA8UI, GL.RGBA_INTEGER, GL.UNSIGNED_BYTE), (GL.SRGB8, GL.RGB, GL.UNSIGNED_BYTE),
    (GL.RGBA8_SNORM, GL.RGBA, GL.BYTE),
    (GL.DEPTH_COMPONENT16, GL.DEPTH_COMPONENT, GL.UNSIGNED_SHORT),
    (GL.RGBA32F, GL.RGBA, GL.FLOAT)])
def test_generate_mipmap_format_rules(internalformat, format, type):
    gl = ctx()
    bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, internalformat, 2, 2, 0, format, type, None)
    gl.generateMipmap(GL.TEXTURE_2D)
    assert err(gl) == GL.INVALID_OPERATION


def test_generate_mipmap_needs_base_and_cube_completeness_and_pot_in_webgl1():
    gl = ctx()
    bound(gl)
    gl.generateMipmap(GL.TEXTURE_2D)
    assert err(gl) == GL.INVALID_OPERATION
    bound(gl, GL.TEXTURE_CUBE_MAP)
    gl.texImage2D(GL.TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL.RGBA, 2, 2, 0, GL.RGBA,
                  GL.UNSIGNED_BYTE, None)
    gl.generateMipmap(GL.TEXTURE_CUBE_MAP)
    assert err(gl) == GL.INVALID_OPERATION
    gl1 = ctx("webgl")
    bound(gl1)
    gl1.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 3, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    gl1.generateMipmap(GL.TEXTURE_2D)
    assert err(gl1) == GL.INVALID_OPERATION


def test_generate_mipmap_full_chain():
    gl = ctx()
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 8, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    gl.generateMipmap(GL.TEXTURE_2D)
    assert [(t._images[(0, k)].width, t._images[(0, k)].height) for k in range(4)] == \
        [(8, 2), (4, 1), (2, 1), (1, 1)]
    assert (0, 4) not in t._images


# --------------------------------------------------------------- parameters ----

def test_tex_parameters_defaults_set_and_errors():
    gl = ctx()
    bound(gl)
    g = lambda p: gl.getTexParameter(GL.TEXTURE_2D, p)   # noqa: E731
    assert g(GL.TEXTURE_MIN_FILTER) == GL.NEAREST_MIPMAP_LINEAR
    assert g(GL.TEXTURE_MAG_FILTER) == GL.LINEAR
    assert g(GL.TEXTURE_WRAP_R) == GL.REPEAT and g(GL.TEXTURE_MAX_LEVEL) == 1000
    assert g(GL.TEXTURE_MIN_LOD) == -1000.0 and g(GL.TEXTURE_COMPARE_FUNC) == GL.LEQUAL
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAG_FILTER, GL.NEAREST)
    gl.texParameterf(GL.TEXTURE_2D, GL.TEXTURE_MAX_LOD, 2.5)
    assert g(GL.TEXTURE_MAG_FILTER) == GL.NEAREST and g(GL.TEXTURE_MAX_LOD) == 2.5
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAG_FILTER, GL.LINEAR_MIPMAP_LINEAR)
    assert err(gl) == GL.INVALID_ENUM
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_BASE_LEVEL, -1)
    assert err(gl) == GL.INVALID_VALUE
    gl.texParameteri(GL.TEXTURE_2D, 0x1234, 0)
    assert err(gl) == GL.INVALID_ENUM
    gl.getTexParameter(GL.TEXTURE_2D, GL.TEXTURE_BINDING_2D)
    assert err(gl) == GL.INVALID_ENUM
    gl1 = ctx("webgl")
    bound(gl1)
    gl1.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_WRAP_R, GL.REPEAT)
    assert err(gl1) == GL.INVALID_ENUM


def test_sampler_objects():
    gl = ctx()
    s = gl.createSampler()
    assert gl.isSampler(s)
    assert gl.getSamplerParameter(s, GL.TEXTURE_MIN_FILTER) == GL.NEAREST_MIPMAP_LINEAR
    gl.samplerParameteri(s, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    gl.samplerParameterf(s, GL.TEXTURE_MIN_LOD, 1.5)
    assert gl.getSamplerParameter(s, GL.TEXTURE_MIN_FILTER) == GL.NEAREST
    assert gl.getSamplerParameter(s, GL.TEXTURE_MIN_LOD) == 1.5
    gl.samplerParameteri(s, GL.TEXTURE_BASE_LEVEL, 0)
    assert err(gl) == GL.INVALID_ENUM
    gl.activeTexture(GL.TEXTURE3)
    gl.bindSampler(3, s)
    assert gl.getParameter(GL.SAMPLER_BINDING) is s
    gl.bindSampler(32, s)
    assert err(gl) == GL.INVALID_VALUE
    gl.deleteSampler(s)
    assert not gl.isSampler(s) and gl.getParameter(GL.SAMPLER_BINDING) is None


# --------------------------------------------------------------- compressed ----

def test_compressed_uploads_are_rejected():
    gl = ctx()
    bound(gl)
    gl.compressedTexImage2D(GL.TEXTURE_2D, 0, GL.COMPRESSED_RGB8_ETC2, 4, 4, 0,
                            np.zeros(8, U8))
    assert err(gl) == GL.INVALID_ENUM
    gl.compressedTexSubImage3D(GL.TEXTURE_2D_ARRAY, 0, 0, 0, 0, 4, 4, 1,
                               GL.COMPRESSED_RGB8_ETC2, np.zeros(8, U8))
    assert err(gl) == GL.INVALID_ENUM
    assert gl.getParameter(GL.COMPRESSED_TEXTURE_FORMATS).size == 0


# ------------------------------------------------------------ copy from fb ----

def test_copy_tex_image_from_default_framebuffer():
    gl = ctx(antialias=False)
    gl.clearColor(1.0, 0.5, 0.0, 1.0)
    gl.clear(GL.COLOR_BUFFER_BIT)
    t = bound(gl)
    gl.copyTexImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 3, 3, 2, 2, 0)
    assert err(gl) == GL.NO_ERROR
    s = stored(t)[0]
    assert s[0, 0].tolist() == [255, 128, 0, 255]
    assert s[1, 1].tolist() == [0, 0, 0, 0]              # outside the framebuffer
    gl.copyTexSubImage2D(GL.TEXTURE_2D, 0, 1, 1, 0, 0, 1, 1)
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 1, 1].tolist() == [255, 128, 0, 255]
    gl.copyTexImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 0, 0, 1, 1, 0)
    assert err(gl) == GL.INVALID_OPERATION
    gl.copyTexSubImage2D(GL.TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2)
    assert err(gl) == GL.INVALID_VALUE
    gl2 = ctx(alpha=False)
    bound(gl2)
    gl2.copyTexImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 0, 0, 1, 1, 0)
    assert err(gl2) == GL.INVALID_OPERATION
    gl2.copyTexImage2D(GL.TEXTURE_2D, 0, GL.RGB, 0, 0, 1, 1, 0)
    assert err(gl2) == GL.NO_ERROR


def test_copy_tex_sub_image_3d():
    gl = ctx(antialias=False)
    gl.clearColor(0.0, 0.0, 1.0, 1.0)
    gl.clear(GL.COLOR_BUFFER_BIT)
    t = bound(gl, GL.TEXTURE_2D_ARRAY)
    gl.texStorage3D(GL.TEXTURE_2D_ARRAY, 1, GL.RGBA8, 2, 2, 2)
    gl.copyTexSubImage3D(GL.TEXTURE_2D_ARRAY, 0, 0, 0, 1, 0, 0, 1, 1)
    assert err(gl) == GL.NO_ERROR
    assert stored(t)[1, 0, 0].tolist() == [0, 0, 255, 255]
    assert stored(t)[0, 0, 0].tolist() == [0, 0, 0, 0]


# ---------------------------------------------------------------- completeness --

def completeness(gl, t, kind="float", shadow=False, sampler=None):
    params = dict(t._params)
    if sampler is not None:
        params.update(sampler._params)
    levels, complete = gl._completeness(t, params, kind, shadow)
    return complete, len(levels)


def test_completeness_rules():
    gl = ctx()
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 4, 4, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert completeness(gl, t) == (False, 1)              # mipmap filter, no mipmaps
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.LINEAR)
    assert completeness(gl, t) == (True, 1)
    assert completeness(gl, t, "int") == (False, 1)      # isampler on a float texture
    assert completeness(gl, t, shadow=True)[0] is False
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.LINEAR_MIPMAP_LINEAR)
    gl.generateMipmap(GL.TEXTURE_2D)
    assert completeness(gl, t) == (True, 3)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_BASE_LEVEL, 1)
    assert completeness(gl, t) == (True, 2)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAX_LEVEL, 0)
    assert completeness(gl, t)[0] is False               # base > max
    s = gl.createSampler()
    gl.samplerParameteri(s, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAX_LEVEL, 1000)
    gl.texImage2D(GL.TEXTURE_2D, 2, GL.RGBA, 2, 2, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    assert completeness(gl, t)[0] is False               # level 2 has the wrong size
    assert completeness(gl, t, sampler=s)[0] is True     # the sampler needs no mipmaps


def test_completeness_format_filter_rules():
    gl = ctx()
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.R32F, 1, 1, 0, GL.RED, GL.FLOAT, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    assert completeness(gl, t)[0] is False               # LINEAR mag on R32F
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAG_FILTER, GL.NEAREST)
    assert completeness(gl, t)[0] is True
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.R8UI, 1, 1, 0, GL.RED_INTEGER, GL.UNSIGNED_BYTE, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    assert completeness(gl, t, "uint")[0] is False       # LINEAR mag
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MAG_FILTER, GL.NEAREST)
    assert completeness(gl, t, "uint")[0] is True
    assert completeness(gl, t, "float")[0] is False
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.DEPTH_COMPONENT16, 1, 1, 0, GL.DEPTH_COMPONENT,
                  GL.UNSIGNED_SHORT, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.LINEAR)
    assert completeness(gl, t)[0] is False               # depth, compare NONE, LINEAR
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_COMPARE_MODE, GL.COMPARE_REF_TO_TEXTURE)
    assert completeness(gl, t, shadow=True)[0] is True


def test_webgl1_npot_completeness():
    gl = ctx("webgl")
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 3, 4, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.LINEAR)
    assert completeness(gl, t)[0] is False               # REPEAT on NPOT
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_WRAP_S, GL.CLAMP_TO_EDGE)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_WRAP_T, GL.CLAMP_TO_EDGE)
    assert completeness(gl, t)[0] is True


def test_cube_completeness():
    gl = ctx()
    t = bound(gl, GL.TEXTURE_CUBE_MAP)
    gl.texParameteri(GL.TEXTURE_CUBE_MAP, GL.TEXTURE_MIN_FILTER, GL.LINEAR)
    for face in range(5):
        gl.texImage2D(GL.TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL.RGBA, 2, 2, 0, GL.RGBA,
                      GL.UNSIGNED_BYTE, None)
    assert completeness(gl, t) == (False, 0)
    gl.texImage2D(GL.TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL.RGBA, 2, 2, 0, GL.RGBA,
                  GL.UNSIGNED_BYTE, None)
    assert completeness(gl, t) == (True, 1)
    levels, _ = gl._completeness(t, t._params, "float", False)
    assert levels[0][1].shape == (6, 2, 2, 4)


# ------------------------------------------------------------------ extensions --

def test_webgl1_float_half_float_and_depth_extensions():
    gl = ctx("webgl")
    # the texture extensions among them (tests/test_extensions.py checks the whole list)
    assert {"EXT_texture_filter_anisotropic", "OES_texture_float", "OES_texture_float_linear",
            "OES_texture_half_float", "OES_texture_half_float_linear",
            "WEBGL_depth_texture"} <= set(gl.getSupportedExtensions())
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.FLOAT, None)
    assert err(gl) == GL.INVALID_ENUM
    assert gl.getExtension("oes_texture_float") is gl.getExtension("OES_texture_float")
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.FLOAT,
                  np.array([0.25, 2, 3, 4], np.float32))
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 0, 0].tolist() == [0.25, 2, 3, 4]
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    assert completeness(gl, t)[0] is False             # float LINEAR mag, no _linear
    gl.getExtension("OES_texture_float_linear")
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 1, 1, 0, GL.RGBA, GL.FLOAT, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.NEAREST)
    assert completeness(gl, t)[0] is True
    half = gl.getExtension("OES_texture_half_float")
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.LUMINANCE, 1, 1, 0, GL.LUMINANCE, half.HALF_FLOAT_OES,
                  np.array([np.float16(0.5)]).view(np.uint16))
    assert err(gl) == GL.NO_ERROR and stored(t)[0, 0, 0].tolist() == [0.5, 0.5, 0.5, 1]
    depth = gl.getExtension("WEBGL_depth_texture")
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.DEPTH_STENCIL, 1, 1, 0, GL.DEPTH_STENCIL,
                  depth.UNSIGNED_INT_24_8_WEBGL, None)
    assert err(gl) == GL.NO_ERROR
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.DEPTH_COMPONENT, 1, 1, 0, GL.DEPTH_COMPONENT,
                  GL.UNSIGNED_SHORT, np.zeros(1, np.uint16))
    assert err(gl) == GL.INVALID_OPERATION             # depth data must be null
    bound(gl, GL.TEXTURE_CUBE_MAP)
    gl.texImage2D(GL.TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL.DEPTH_COMPONENT, 1, 1, 0,
                  GL.DEPTH_COMPONENT, GL.UNSIGNED_SHORT, None)
    assert err(gl) == GL.INVALID_OPERATION


def test_webgl2_float_linear_extension():
    gl = ctx()
    names = gl.getSupportedExtensions()      # the texture ones among them
    assert {"EXT_texture_filter_anisotropic", "OES_texture_float_linear"} <= set(names)
    assert not {"OES_texture_float", "OES_texture_half_float"} & set(names)
    assert gl.getExtension("OES_texture_float") is None
    t = bound(gl)
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.R32F, 1, 1, 0, GL.RED, GL.FLOAT, None)
    gl.texParameteri(GL.TEXTURE_2D, GL.TEXTURE_MIN_FILTER, GL.LINEAR)
    assert completeness(gl, t)[0] is False
    gl.getExtension("OES_texture_float_linear")
    assert completeness(gl, t)[0] is True


def test_anisotropic_extension_parameters():
    gl = ctx()
    t = bound(gl)
    gl.texParameterf(GL.TEXTURE_2D, 0x84FE, 4.0)
    assert err(gl) == GL.INVALID_ENUM                  # not enabled yet
    gl.getParameter(0x84FF)
    assert err(gl) == GL.INVALID_ENUM
    ext = gl.getExtension("EXT_texture_filter_anisotropic")
    assert gl.getParameter(ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT) == 16.0
    assert gl.getTexParameter(GL.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT) == 1.0
    gl.texParameterf(GL.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT, 4.0)
    assert gl.getTexParameter(GL.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT) == 4.0
    gl.texParameterf(GL.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT, 0.5)
    assert err(gl) == GL.INVALID_VALUE
    s = gl.createSampler()
    gl.samplerParameterf(s, ext.TEXTURE_MAX_ANISOTROPY_EXT, 99.0)
    assert gl.getSamplerParameter(s, ext.TEXTURE_MAX_ANISOTROPY_EXT) == 16.0
    assert t._params[ext.TEXTURE_MAX_ANISOTROPY_EXT] == 4.0


def test_memory_budget_counts_live_textures_only():
    import gc
    from pygl.webgl import textures
    gl = ctx()
    old = textures.MAX_TEXTURE_BYTES
    textures.MAX_TEXTURE_BYTES = 64 * 64 * 4 * 2
    try:
        a = bound(gl)
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 64, 64, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
        b = bound(gl)      # noqa: F841 -- kept alive: it counts
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 64, 64, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
        t = bound(gl)
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 64, 64, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
        assert err(gl) == GL.OUT_OF_MEMORY and t._images == {}
        gl.deleteTexture(a)
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 64, 64, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
        assert err(gl) == GL.NO_ERROR
        gl.bindTexture(GL.TEXTURE_2D, None)
        del t
        gc.collect()                     # dropped without deleteTexture: collected
        bound(gl)
        gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, 64, 64, 0, GL.RGBA, GL.UNSIGNED_BYTE, None)
        assert err(gl) == GL.NO_ERROR
    finally:
        textures.MAX_TEXTURE_BYTES = old


def test_random_uploads_give_gl_errors_never_exceptions():
    """Seeded random texImage/texSubImage 2D/3D calls under random unpack parameters
    with short, long or mistyped data: each either succeeds, storing an image of the
    requested size, or records one GL error; nothing raises."""
    from pygl.webgl import texture_formats as F
    rng = np.random.default_rng(5)
    gl = ctx()
    pnames = [GL.UNPACK_ALIGNMENT, GL.UNPACK_ROW_LENGTH, GL.UNPACK_SKIP_PIXELS,
              GL.UNPACK_SKIP_ROWS, GL.UNPACK_IMAGE_HEIGHT, GL.UNPACK_SKIP_IMAGES,
              GL.UNPACK_FLIP_Y_WEBGL, GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL]
    combos = [(i, f, t) for i, (fmt, pairs) in F.TABLE_2.items()
              for f, ts in pairs.items() for t in ts]
    dtypes = [np.uint8, np.int8, np.uint16, np.int16, np.uint32, np.int32, np.float32]
    codes = {GL.NO_ERROR, GL.INVALID_ENUM, GL.INVALID_VALUE, GL.INVALID_OPERATION}
    for _ in range(400):
        for p in pnames:
            v = int(rng.choice([0, 1, 2, 4, 8, 3, 1 << 20]))
            gl.pixelStorei(p, v if p != GL.UNPACK_ALIGNMENT else int(rng.choice([1, 2, 4, 8])))
        gl.getError()
        internalformat, format, type = combos[rng.integers(len(combos))]
        three = bool(rng.integers(2))
        target = GL.TEXTURE_2D_ARRAY if three else GL.TEXTURE_2D
        t = bound(gl, target)
        w, h, d = (int(x) for x in rng.integers(0, 5, 3))
        data = None if rng.integers(4) == 0 else \
            np.zeros(int(rng.integers(0, 400)), dtype=dtypes[rng.integers(len(dtypes))])
        if three:
            gl.texImage3D(target, 0, internalformat, w, h, d, 0, format, type, data)
        else:
            gl.texImage2D(target, 0, internalformat, w, h, 0, format, type, data)
        e = gl.getError()
        assert e in codes
        img = t._images.get((0, 0))
        assert (img is not None) == (e == GL.NO_ERROR)
        if img is not None:
            assert img.data.shape == ((d if three else 1), h, w, 4)
            if data is not None and w and h:
                x, y = (int(v) for v in rng.integers(0, 3, 2))
                sub = np.zeros(int(rng.integers(0, 100)), dtype=data.dtype)
                if three:
                    gl.texSubImage3D(target, 0, x, y, 0, 1, 1, 1, format, type, sub)
                else:
                    gl.texSubImage2D(target, 0, x, y, 1, 1, format, type, sub)
                assert gl.getError() in codes
                assert img.data.shape == ((d if three else 1), h, w, 4)
