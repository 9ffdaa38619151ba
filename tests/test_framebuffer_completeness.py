"""checkFramebufferStatus: one test per ES 3.0 §4.4.4 / WebGL 1.0 §6.6 / WebGL 2.0 rule,
each asserting the exact status, and INVALID_FRAMEBUFFER_OPERATION for the calls that
need a complete framebuffer."""
import pytest

from test_framebuffer_objects import err, fbo, rbuf, tex2d
from webgl_scene import QUAD, context, program


def attach_rb(gl, point, r, target=None):
    gl.framebufferRenderbuffer(target or gl.FRAMEBUFFER, point, gl.RENDERBUFFER, r)


def status(gl, target=None):
    return gl.checkFramebufferStatus(target or gl.FRAMEBUFFER)


def test_default_framebuffer_is_complete():
    gl = context()
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE
    assert status(gl, gl.READ_FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.checkFramebufferStatus(gl.RENDERBUFFER) == 0
    assert err(gl) == gl.INVALID_ENUM


def test_missing_attachment():
    gl = context()
    fbo(gl)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT


def test_zero_size_image_is_incomplete_attachment():
    gl = context()
    r = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, r)          # no storage: 0 x 0
    fbo(gl)
    attach_rb(gl, gl.COLOR_ATTACHMENT0, r)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 0, 4)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 2, 4)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE


def test_texture_level_without_image_is_incomplete_attachment():
    gl = context()
    t = tex2d(gl, 4, 4)                              # level 0 only
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 2)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    gl.texImage2D(gl.TEXTURE_2D, 2, gl.RGBA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE    # the new image is seen at once


def test_layer_past_the_depth_is_incomplete_attachment():
    gl = context()
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, t)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 4, 4, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  None)
    fbo(gl)
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, t, 0, 2)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, t, 0, 1)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE


@pytest.mark.parametrize("fmt, fmt_args", [
    ("SRGB8", ("RGB", "UNSIGNED_BYTE")),             # not color-renderable in ES 3.0
    ("RGB8UI", ("RGB_INTEGER", "UNSIGNED_BYTE")),    # RGB integer: not renderable
    ("RGBA8_SNORM", ("RGBA", "BYTE")),
    ("RGBA32F", ("RGBA", "FLOAT")),                  # needs EXT_color_buffer_float
    ("DEPTH_COMPONENT16", ("DEPTH_COMPONENT", "UNSIGNED_SHORT")),  # depth at a color point
])
def test_color_point_needs_color_renderable_format(fmt, fmt_args):
    gl = context()
    t = tex2d(gl, fmt=getattr(gl, fmt), fmt_args=tuple(getattr(gl, a) for a in fmt_args))
    assert err(gl) == gl.NO_ERROR
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT


def test_float_color_buffer_with_extension_is_complete():
    gl = context()
    assert gl.getExtension("EXT_color_buffer_float") is not None
    t = tex2d(gl, fmt=gl.RGBA32F, fmt_args=(gl.RGBA, gl.FLOAT))
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE


@pytest.mark.parametrize("point, fmt", [
    ("DEPTH_ATTACHMENT", "RGBA8"), ("DEPTH_ATTACHMENT", "STENCIL_INDEX8"),
    ("STENCIL_ATTACHMENT", "DEPTH_COMPONENT24"), ("STENCIL_ATTACHMENT", "RGBA8"),
])
def test_depth_and_stencil_points_need_their_formats(point, fmt):
    gl = context()
    r = rbuf(gl, getattr(gl, fmt))
    fbo(gl)
    attach_rb(gl, getattr(gl, point), r)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT


def test_stencil_point_takes_a_depth_stencil_format():
    gl = context()
    r = rbuf(gl, gl.DEPTH24_STENCIL8)
    fbo(gl)
    attach_rb(gl, gl.STENCIL_ATTACHMENT, r)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE


def test_different_sizes_are_incomplete_dimensions():
    gl = context()
    a, b = rbuf(gl, gl.RGBA8, 4, 4), rbuf(gl, gl.DEPTH_COMPONENT16, 4, 2)
    fbo(gl)
    attach_rb(gl, gl.COLOR_ATTACHMENT0, a)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, b)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS


def test_mixed_sample_counts_are_incomplete_multisample():
    gl = context()
    a, b = rbuf(gl, gl.RGBA8, samples=4), rbuf(gl, gl.DEPTH_COMPONENT16, samples=0)
    fbo(gl)
    attach_rb(gl, gl.COLOR_ATTACHMENT0, a)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, b)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_MULTISAMPLE
    gl.bindRenderbuffer(gl.RENDERBUFFER, b)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 3, gl.DEPTH_COMPONENT16, 4, 4)
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE     # 3 allocates 4, as the color has


def test_multisampled_renderbuffer_with_texture_is_incomplete_multisample():
    gl = context()
    t = tex2d(gl)
    d = rbuf(gl, gl.DEPTH_COMPONENT16, samples=2)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, d)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_MULTISAMPLE


def test_depth_and_stencil_different_images_unsupported():
    gl = context()
    d, s = rbuf(gl, gl.DEPTH_COMPONENT16), rbuf(gl, gl.STENCIL_INDEX8)
    fbo(gl)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, d)
    attach_rb(gl, gl.STENCIL_ATTACHMENT, s)
    assert status(gl) == gl.FRAMEBUFFER_UNSUPPORTED
    ds = rbuf(gl, gl.DEPTH24_STENCIL8)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, ds)
    attach_rb(gl, gl.STENCIL_ATTACHMENT, ds)         # the same image at both: fine
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE


def test_only_depth_or_only_stencil_is_complete():
    gl = context()
    fbo(gl)
    attach_rb(gl, gl.DEPTH_ATTACHMENT, rbuf(gl, gl.DEPTH_COMPONENT32F))
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE
    g = fbo(gl)
    attach_rb(gl, gl.STENCIL_ATTACHMENT, rbuf(gl, gl.STENCIL_INDEX8))
    assert status(gl) == gl.FRAMEBUFFER_COMPLETE
    assert g.depth_bits() == 0 and g.stencil_bits() == 8


def test_read_and_draw_bindings_checked_separately():
    gl = context()
    fbo(gl, gl.READ_FRAMEBUFFER)
    assert status(gl, gl.READ_FRAMEBUFFER) == gl.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    assert status(gl, gl.DRAW_FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.clear(gl.COLOR_BUFFER_BIT)                    # draws to the default: fine
    assert err(gl) == gl.NO_ERROR


# ----------------------------------------------------------- WebGL 1 rules --
def webgl1_fb(*attachments):
    gl = context(kind="webgl")
    made = [(getattr(gl, p), rbuf(gl, getattr(gl, f))) for p, f in attachments]
    fbo(gl)
    for point, r in made:
        attach_rb(gl, point, r)
    return gl


@pytest.mark.parametrize("attachments, want", [
    ((("COLOR_ATTACHMENT0", "RGBA4"), ("DEPTH_ATTACHMENT", "DEPTH_COMPONENT16")),
     "FRAMEBUFFER_COMPLETE"),
    ((("COLOR_ATTACHMENT0", "RGB565"), ("DEPTH_STENCIL_ATTACHMENT", "DEPTH_STENCIL")),
     "FRAMEBUFFER_COMPLETE"),
    ((("COLOR_ATTACHMENT0", "RGB5_A1"), ("STENCIL_ATTACHMENT", "STENCIL_INDEX8")),
     "FRAMEBUFFER_COMPLETE"),
    # WebGL 1.0 §6.6: a DEPTH_STENCIL renderbuffer only at DEPTH_STENCIL_ATTACHMENT
    ((("DEPTH_ATTACHMENT", "DEPTH_STENCIL"),), "FRAMEBUFFER_INCOMPLETE_ATTACHMENT"),
    ((("DEPTH_STENCIL_ATTACHMENT", "DEPTH_COMPONENT16"),),
     "FRAMEBUFFER_INCOMPLETE_ATTACHMENT"),
    # any two of DEPTH, STENCIL, DEPTH_STENCIL
    ((("DEPTH_ATTACHMENT", "DEPTH_COMPONENT16"), ("STENCIL_ATTACHMENT", "STENCIL_INDEX8")),
     "FRAMEBUFFER_UNSUPPORTED"),
    ((("DEPTH_ATTACHMENT", "DEPTH_COMPONENT16"),
      ("DEPTH_STENCIL_ATTACHMENT", "DEPTH_STENCIL")), "FRAMEBUFFER_UNSUPPORTED"),
])
def test_webgl1_combinations(attachments, want):
    gl = webgl1_fb(*attachments)
    assert err(gl) == gl.NO_ERROR
    assert status(gl) == getattr(gl, want)


def test_webgl1_renderbuffer_formats():
    gl = context(kind="webgl")
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x8058, 4, 4)         # RGBA8: WebGL 2 only
    assert err(gl) == gl.INVALID_ENUM


# ------------------------------------------ INVALID_FRAMEBUFFER_OPERATION --
def incomplete(gl):
    fbo(gl)
    attach_rb(gl, gl.COLOR_ATTACHMENT0, rbuf(gl, gl.RGBA8, 4, 4))
    attach_rb(gl, gl.DEPTH_ATTACHMENT, rbuf(gl, gl.DEPTH_COMPONENT16, 2, 2))
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS


def test_draw_on_incomplete_framebuffer():
    gl = context()
    p = program(gl)
    from webgl_scene import attrib
    attrib(gl, p, "pos", QUAD, 2)
    incomplete(gl)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.INVALID_FRAMEBUFFER_OPERATION


def test_clears_on_incomplete_framebuffer():
    gl = context()
    incomplete(gl)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert err(gl) == gl.INVALID_FRAMEBUFFER_OPERATION
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0])
    assert err(gl) == gl.INVALID_FRAMEBUFFER_OPERATION
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1.0, 0)
    assert err(gl) == gl.INVALID_FRAMEBUFFER_OPERATION
    gl.clear(0x10)                                   # a bad mask is checked first
    assert err(gl) == gl.INVALID_VALUE


def test_read_completeness_uses_the_read_binding():
    gl = context()
    incomplete(gl)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    assert not gl._framebuffer_complete()            # readers: READ_FRAMEBUFFER
    assert gl._framebuffer_complete(gl.DRAW_FRAMEBUFFER)


def test_one_image_at_two_color_points_unsupported():
    """WebGL 2.0 §5.34; another level or layer of the same texture is another image."""
    gl = context()
    t = tex2d(gl, 4, 4, levels=2)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D, t, 0)
    assert status(gl) == gl.FRAMEBUFFER_UNSUPPORTED
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D, t, 1)
    assert status(gl) == gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS      # 2x2 vs 4x4
    r = rbuf(gl, gl.RGBA8)
    attach_rb(gl, gl.COLOR_ATTACHMENT1, r)
    attach_rb(gl, gl.COLOR_ATTACHMENT2, r)
    assert status(gl) == gl.FRAMEBUFFER_UNSUPPORTED
