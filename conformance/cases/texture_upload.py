"""Texture uploads: pixel store unpack parameters (ES 3.0 3.7.4: alignment, row length,
image height, skip pixels / rows / images; WebGL 1.0 5.14.8 / WebGL 2.0 5.35: flip Y
and premultiply alpha, which apply to 2D buffer uploads and image sources), srcOffset,
PIXEL_UNPACK_BUFFER uploads, image sources (PIL images and H x W x C arrays) in the
6-argument and sized forms, texSubImage2D/3D, texStorage2D/3D, copyTexImage2D,
copyTexSubImage2D/3D from the default framebuffer, and the errors of the unpack rules.

Every texture is drawn with NEAREST at texel interiors: exact.  Premultiplied values
are chosen so that round(c * a / 255) is unambiguous (browsers differ in how they round
it), and image pixels converted to the packed 16-bit types are bit-replicated values,
which truncation (what browsers do) and rounding map to the same bits.
"""
import numpy as np

from .util import (program, register, texture, tex_params, draw_uv, uniforms, VS_TEX,
                   rng, draw_solid, quad)


_FS = """#version 300 es
precision highp float;
uniform highp sampler2D u_tex;
in vec2 v_uv;
out vec4 o;
void main() { o = texture(u_tex, v_uv); }
"""
_FS_ARRAY = """#version 300 es
precision highp float;
uniform highp sampler2DArray u_tex;
uniform float u_layer;
in vec2 v_uv;
out vec4 o;
void main() { o = texture(u_tex, vec3(v_uv, u_layer)); }
"""


def _show(gl, target=None, layers=1):
    """Draw the bound texture of unit 0 over the canvas (an array: one strip a layer)."""
    target = target or gl.TEXTURE_2D
    tex_params(gl, target, (gl.NEAREST, gl.NEAREST))
    if target == gl.TEXTURE_2D:
        prog = program(gl, VS_TEX, _FS)
        uniforms(gl, prog, u_tex=0)
        draw_uv(gl, prog)
        return
    prog = program(gl, VS_TEX, _FS_ARRAY)
    uniforms(gl, prog, u_tex=0)
    w = gl.drawingBufferWidth // layers
    for k in range(layers):
        uniforms(gl, prog, u_layer=float(k))
        draw_uv(gl, prog, viewport=(k * w, 0, w, gl.drawingBufferHeight))


def _bytes(n):
    return rng().integers(0, 256, n).astype(np.uint8)


def _new_texture(gl, target=None):
    target = target or gl.TEXTURE_2D
    gl.activeTexture(gl.TEXTURE0)
    tex = gl.createTexture()
    gl.bindTexture(target, tex)
    return tex


# -- unpack parameters for buffer uploads ------------------------------------------------

def _store_case(w, h, format, store, n_bytes, flip=False, premultiply=False,
                sub=None):
    """Upload w x h `format`/UNSIGNED_BYTE from n_bytes random bytes under the pixel
    store values (ALIGNMENT, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS); sub: (x, y) to
    texSubImage2D into a cleared 8x8 texture instead."""
    def fn(gl, canvas):
        data = _bytes(n_bytes)
        if premultiply:     # alpha 0, 51, 102, 255 and colours multiples of 5
            n = 2 if format == "LUMINANCE_ALPHA" else 4
            data = (data // 5 * 5).astype(np.uint8)
            data[n - 1::n] = np.array([0, 51, 102, 255], np.uint8)[data[n - 1::n] % 4]
        _new_texture(gl)
        for name, value in store.items():
            gl.pixelStorei(getattr(gl, "UNPACK_" + name.upper()), value)
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flip)
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, premultiply)
        fmt = getattr(gl, format)
        ifmt = gl.RG8 if format == "RG" else fmt    # ES 3.0 has no unsized RG
        if sub is None:
            gl.texImage2D(gl.TEXTURE_2D, 0, ifmt, w, h, 0, fmt, gl.UNSIGNED_BYTE, data)
        else:
            gl.texImage2D(gl.TEXTURE_2D, 0, ifmt, 8, 8, 0, fmt, gl.UNSIGNED_BYTE, None)
            gl.texSubImage2D(gl.TEXTURE_2D, 0, sub[0], sub[1], w, h, fmt,
                             gl.UNSIGNED_BYTE, data)
        _show(gl)
    return fn


_STORE_CASES = {
    "alignment_1_rgb": (3, 5, "RGB", {"alignment": 1}, 45),
    "alignment_2_rgb": (3, 5, "RGB", {"alignment": 2}, 50),
    "alignment_4_rgb": (3, 5, "RGB", {}, 60),
    "alignment_8_luminance": (5, 4, "LUMINANCE", {"alignment": 8}, 32),
    "alignment_8_rgba": (3, 3, "RGBA", {"alignment": 8}, 48),
    "row_length": (3, 4, "RGBA", {"row_length": 7}, 7 * 4 * 4),
    "row_length_alignment_2_rgb": (3, 4, "RGB", {"row_length": 5, "alignment": 2}, 64),
    "skip_pixels_rows": (4, 3, "RGBA", {"row_length": 9, "skip_pixels": 3,
                                        "skip_rows": 2}, 9 * 5 * 4),
    "skip_rows_alignment_1_rg": (5, 3, "RG", {"alignment": 1, "skip_rows": 3}, 60),
}
for _name, _args in _STORE_CASES.items():
    register(f"texture_unpack_{_name}", _store_case(*_args), seeded=True)
register("texture_unpack_flip_y", _store_case(4, 4, "RGBA", {}, 64, flip=True),
         seeded=True)
register("texture_unpack_flip_y_with_row_length_and_skips", _store_case(
    3, 4, "RGB", {"alignment": 1, "row_length": 6, "skip_pixels": 2, "skip_rows": 1},
    6 * 5 * 3, flip=True), seeded=True)
register("texture_unpack_premultiply_alpha", _store_case(4, 4, "RGBA", {}, 64,
                                                         premultiply=True), seeded=True)
register("texture_unpack_premultiply_and_flip_y", _store_case(
    4, 4, "RGBA", {}, 64, flip=True, premultiply=True), seeded=True)
register("texture_unpack_premultiply_luminance_alpha", _store_case(
    4, 4, "LUMINANCE_ALPHA", {}, 32, premultiply=True), seeded=True)
register("texture_subimage_with_skips", _store_case(
    3, 2, "RGBA", {"row_length": 5, "skip_pixels": 1, "skip_rows": 1}, 5 * 3 * 4,
    sub=(4, 5)), seeded=True)
register("texture_subimage_flip_y", _store_case(5, 3, "RGBA", {}, 60, flip=True,
                                                sub=(1, 2)), seeded=True)


def _src_offset(gl, canvas):
    data = _bytes(4 * 4 * 4 + 12).view(np.uint8)
    _new_texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, data, 12)
    _show(gl)


def _src_offset_float(gl, canvas):
    # srcOffset counts elements of the view, not bytes
    data = rng().random(4 * 4 * 4 + 5).astype(np.float32)
    _new_texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, 4, 4, 0, gl.RGBA, gl.FLOAT, data, 5)
    _show(gl)


def _pbo(gl, canvas):
    data = _bytes(4 * 4 * 4 + 8)
    pbo = gl.createBuffer()
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, pbo)
    gl.bufferData(gl.PIXEL_UNPACK_BUFFER, data, gl.STATIC_DRAW)
    _new_texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, 8)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 1, 1, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, 0)
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, None)
    _show(gl)


def _flip_y_3d_error(gl, canvas):
    # WebGL 2.0 5.35: FLIP_Y / PREMULTIPLY with a 3D buffer upload: INVALID_OPERATION
    _new_texture(gl, gl.TEXTURE_2D_ARRAY)
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, True)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 2, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  _bytes(32))
    gl.clearColor(0.2, 0.4, 0.6, 1.0 if gl.getError() == gl.INVALID_OPERATION else 0.0)
    gl.clear(gl.COLOR_BUFFER_BIT)


register("texture_unpack_src_offset", _src_offset, seeded=True)
register("texture_unpack_src_offset_float_elements", _src_offset_float, seeded=True)
register("texture_unpack_pixel_unpack_buffer", _pbo, seeded=True)
register("texture_unpack_flip_y_3d_buffer_is_an_error", _flip_y_3d_error, seeded=True)


def _image_height_case(gl, canvas):
    """texImage3D with IMAGE_HEIGHT, SKIP_IMAGES, ROW_LENGTH and SKIP_PIXELS/ROWS."""
    data = _bytes(6 * 5 * 5 * 4)
    _new_texture(gl, gl.TEXTURE_2D_ARRAY)
    for name, v in (("ROW_LENGTH", 6), ("IMAGE_HEIGHT", 5), ("SKIP_IMAGES", 1),
                    ("SKIP_PIXELS", 2), ("SKIP_ROWS", 1)):
        gl.pixelStorei(getattr(gl, "UNPACK_" + name), v)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 4, 3, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  data)
    _show(gl, gl.TEXTURE_2D_ARRAY, 4)


register("texture_unpack_image_height_skip_images_3d", _image_height_case, seeded=True)

# -- image sources ---------------------------------------------------------------------


def _pil(mode, w, h):
    from PIL import Image
    r = rng()
    n = {"RGBA": 4, "RGB": 3, "L": 1, "LA": 2}[mode]
    arr = r.integers(0, 256, (h, w, n)).astype(np.uint8)
    return Image.fromarray(arr[..., 0] if n == 1 else arr, mode)


def _image_case(make, internalformat, format, type, sized=False, flip=False,
                premultiply=False, skips=None):
    def fn(gl, canvas):
        source = make()
        _new_texture(gl)
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flip)
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, premultiply)
        args = [getattr(gl, n) for n in (internalformat, format, type)]
        if skips:
            gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, skips[0])
            gl.pixelStorei(gl.UNPACK_SKIP_ROWS, skips[1])
        if sized:
            w, h = sized
            gl.texImage2D(gl.TEXTURE_2D, 0, args[0], w, h, 0, args[1], args[2], source)
        else:
            gl.texImage2D(gl.TEXTURE_2D, 0, *args, source)
        _show(gl)
    return fn


def _float_image():
    return rng().random((4, 4, 4)).astype(np.float32)


def _replicated(bits_per_channel):
    """An H x W x 4 uint8 image of bit-replicated values (exact in those bits)."""
    def make():
        r = rng()
        out = np.zeros((4, 4, 4), np.uint8)
        for c, bits in enumerate(bits_per_channel):
            v = r.integers(0, 1 << bits, (4, 4))
            full = v << (8 - bits)
            while bits < 8:
                full |= full >> bits
                bits *= 2
            out[..., c] = full & 255
        return out
    return make


def _premul_image():
    img = rng().integers(0, 52, (4, 4, 4)).astype(np.uint8) * 5
    img[..., 3] = np.array([0, 51, 102, 255], np.uint8)[np.arange(16).reshape(4, 4) % 4]
    return img


register("texture_image_pil_rgba", _image_case(lambda: _pil("RGBA", 4, 4), "RGBA", "RGBA",
                                               "UNSIGNED_BYTE"), seeded=True)
register("texture_image_pil_rgb_to_rgb8", _image_case(lambda: _pil("RGB", 5, 3), "RGB8",
                                                      "RGB", "UNSIGNED_BYTE"), seeded=True)
register("texture_image_pil_l_to_luminance", _image_case(
    lambda: _pil("L", 4, 4), "LUMINANCE", "LUMINANCE", "UNSIGNED_BYTE"), seeded=True)
register("texture_image_pil_la_to_rg8", _image_case(
    lambda: _pil("LA", 4, 4), "RG8", "RG", "UNSIGNED_BYTE"), seeded=True)
register("texture_image_numpy_float_to_rgba16f", _image_case(
    _float_image, "RGBA16F", "RGBA", "HALF_FLOAT"), seeded=True)
register("texture_image_numpy_float_to_rgba32f", _image_case(
    _float_image, "RGBA32F", "RGBA", "FLOAT"), seeded=True)
register("texture_image_numpy_rgb565", _image_case(
    _replicated((5, 6, 5, 8)), "RGB565", "RGB", "UNSIGNED_SHORT_5_6_5"), seeded=True)
register("texture_image_numpy_rgba4", _image_case(
    _replicated((4, 4, 4, 4)), "RGBA4", "RGBA", "UNSIGNED_SHORT_4_4_4_4"), seeded=True)
register("texture_image_numpy_rgb5_a1", _image_case(
    _replicated((5, 5, 5, 1)), "RGBA", "RGBA", "UNSIGNED_SHORT_5_5_5_1"), seeded=True)
register("texture_image_flip_y", _image_case(lambda: _pil("RGBA", 4, 4), "RGBA", "RGBA",
                                             "UNSIGNED_BYTE", flip=True), seeded=True)
register("texture_image_premultiply", _image_case(_premul_image, "RGBA", "RGBA",
                                                  "UNSIGNED_BYTE", premultiply=True),
         seeded=True)
register("texture_image_sized_form_sub_rectangle", _image_case(
    lambda: _pil("RGBA", 7, 6), "RGBA8", "RGBA", "UNSIGNED_BYTE", sized=(4, 3),
    skips=(2, 1)), seeded=True)
register("texture_image_rgba_to_r8_red", _image_case(
    lambda: _pil("RGBA", 4, 4), "R8", "RED", "UNSIGNED_BYTE"), seeded=True)


def _image_sub(gl, canvas):
    _new_texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 8, 8, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  _bytes(8 * 8 * 4))
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, True)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 3, 2, gl.RGBA, gl.UNSIGNED_BYTE, _pil("RGB", 4, 5))
    _show(gl)


register("texture_image_texsubimage2d_flip_y", _image_sub, seeded=True)

# -- sub-images and immutable storage -----------------------------------------------------


def _sub_3d(gl, canvas):
    _new_texture(gl, gl.TEXTURE_2D_ARRAY)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 4, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  _bytes(4 * 4 * 4 * 4))
    gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 1, 2, 1, 3, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE,
                     _bytes(3 * 2 * 2 * 4))
    _show(gl, gl.TEXTURE_2D_ARRAY, 4)


def _storage_2d(gl, canvas):
    _new_texture(gl)
    gl.texStorage2D(gl.TEXTURE_2D, 3, gl.RGBA8, 8, 8)
    for level, n in enumerate((8, 4, 2)):
        gl.texSubImage2D(gl.TEXTURE_2D, level, 0, 0, n, n, gl.RGBA, gl.UNSIGNED_BYTE,
                         _bytes(n * n * 4))
    tex_params(gl, gl.TEXTURE_2D, (gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST))
    prog = program(gl, VS_TEX, _FS.replace("texture(u_tex, v_uv)",
                                           "textureLod(u_tex, v_uv, floor(v_uv.x * 3.0))"))
    uniforms(gl, prog, u_tex=0)
    draw_uv(gl, prog)


def _storage_respecify(gl, canvas):
    # ES 3.0 3.8.4: an immutable texture cannot be respecified (INVALID_OPERATION)
    _new_texture(gl)
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 4, 4)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, _bytes(64))
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    err = gl.getError()
    _show(gl)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0, 0),
               (1, 0, 0, 1) if err == gl.INVALID_OPERATION else (0, 0, 1, 1))


def _storage_3d(gl, canvas):
    _new_texture(gl, gl.TEXTURE_2D_ARRAY)
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA16F, 4, 4, 3)
    gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, 0, 4, 4, 3, gl.RGBA, gl.FLOAT,
                     rng().random(4 * 4 * 3 * 4).astype(np.float32))
    _show(gl, gl.TEXTURE_2D_ARRAY, 3)


def _cube_face_sub(gl, canvas):
    # texSubImage2D on one face; the 2D view of it through a cube lookup of +Z
    r = rng()
    texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA8, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE,
            [r.integers(0, 256, 64).astype(np.uint8) for _ in range(6)])
    gl.texSubImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_Z, 0, 1, 1, 2, 3, gl.RGBA,
                     gl.UNSIGNED_BYTE, _bytes(24))
    fs = _FS.replace("sampler2D", "samplerCube").replace(
        "texture(u_tex, v_uv)", "texture(u_tex, vec3(v_uv * 2.0 - 1.0, 1.0) * vec3(1, -1, 1))")
    prog = program(gl, VS_TEX, fs)
    uniforms(gl, prog, u_tex=0)
    draw_uv(gl, prog)


register("texture_subimage_3d", _sub_3d, seeded=True)
register("texture_storage_2d_levels", _storage_2d, seeded=True)
register("texture_storage_respecify_is_an_error", _storage_respecify, seeded=True)
register("texture_storage_3d_half_float", _storage_3d, size=(24, 32), seeded=True)
register("texture_subimage_cube_face", _cube_face_sub, seeded=True)

# -- copies from the default framebuffer ----------------------------------------------------


def _scene(gl):
    """Something to copy: four coloured quadrants and a square, exact colours."""
    for (x0, y0), c in zip(((-1, -1), (0, -1), (-1, 0), (0, 0)),
                           ((1, 0, 0, 1), (0, 1, 0, 0.6), (0, 0, 1, 0.2), (1, 1, 0, 1))):
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(x0, y0, x0 + 1, y0 + 1), c)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-0.4, -0.2, 0.3, 0.5), (0.2, 0.8, 0.6, 0.4))


def _copy_case(internalformat, x, y, w, h, level=0):
    def fn(gl, canvas):
        _scene(gl)
        _new_texture(gl)
        gl.copyTexImage2D(gl.TEXTURE_2D, level, getattr(gl, internalformat), x, y, w, h, 0)
        tex_params(gl, gl.TEXTURE_2D, base_level=level, max_level=level)
        gl.clearColor(0, 0, 0, 0)
        gl.clear(gl.COLOR_BUFFER_BIT)
        _show(gl)
    return fn


register("texture_copyteximage2d_rgba", _copy_case("RGBA", 4, 2, 24, 28))
register("texture_copyteximage2d_rgb", _copy_case("RGB", 0, 0, 32, 32))
register("texture_copyteximage2d_rgba8_level_1", _copy_case("RGBA8", 8, 8, 16, 16, 1))
register("texture_copyteximage2d_luminance_alpha", _copy_case("LUMINANCE_ALPHA", 2, 3, 20, 16))
register("texture_copyteximage2d_alpha", _copy_case("ALPHA", 5, 5, 22, 22))


def _copy_sub(gl, canvas):
    _scene(gl)
    _new_texture(gl)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 16, 16, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  _bytes(16 * 16 * 4))
    gl.copyTexSubImage2D(gl.TEXTURE_2D, 0, 3, 2, 10, 9, 12, 11)
    gl.clear(gl.COLOR_BUFFER_BIT)
    _show(gl)


def _copy_sub_3d(gl, canvas):
    _scene(gl)
    _new_texture(gl, gl.TEXTURE_2D_ARRAY)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 8, 8, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  _bytes(8 * 8 * 3 * 4))
    gl.copyTexSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 1, 2, 1, 12, 14, 6, 5)
    gl.clear(gl.COLOR_BUFFER_BIT)
    _show(gl, gl.TEXTURE_2D_ARRAY, 3)


def _copy_cube_face(gl, canvas):
    _scene(gl)
    texture(gl, gl.TEXTURE_CUBE_MAP, gl.RGBA, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE, [None] * 6)
    gl.copyTexImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_Z, 0, gl.RGBA, 8, 8, 16, 16, 0)
    gl.clear(gl.COLOR_BUFFER_BIT)
    fs = _FS.replace("sampler2D", "samplerCube").replace(
        "texture(u_tex, v_uv)", "texture(u_tex, vec3(v_uv * 2.0 - 1.0, 1.0) * vec3(1, -1, 1))")
    prog = program(gl, VS_TEX, fs)
    uniforms(gl, prog, u_tex=0)
    draw_uv(gl, prog)


register("texture_copytexsubimage2d", _copy_sub, seeded=True)
register("texture_copytexsubimage3d", _copy_sub_3d, size=(24, 32), seeded=True)
register("texture_copyteximage2d_cube_face", _copy_cube_face)
register("texture_copyteximage2d_from_multisampled", _copy_case("RGBA", 4, 2, 24, 28),
         attrs={"antialias": True}, tol=1,
         why="the copy reads the MSAA-resolved colour: llvmpipe resolves 4x RGBA8 in float32, "
             "((s0 + s1) + s2) + s3 with s = k * float(1/255), times 0.25, back to 8 bits "
             "rounded to nearest even (measured with glBlitFramebuffer: exact on all 65536 "
             "sample pairs, 6 coverage masks); pygl (csrc pgl_resolve) rounds the integer "
             "mean, (sum + 2) / 4: samples (51, 51, 102, 102) give 76 vs 77: "
             "within 1/255")
