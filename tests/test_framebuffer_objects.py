"""Framebuffer objects: bindings, attaching (errors per ES 3.0 §4.4.2 / WebGL 1.0 §6.6),
getFramebufferAttachmentParameter for every pname, deleting attached objects, and
rendering into texture and renderbuffer attachments (RGBA8, depth, stencil)."""
import numpy as np
import pytest

from pygl.webgl.depth_attachments import sync_depth_texels
from webgl_scene import FS_COLOR, QUAD, VS_POS, context, draw, program


def tex2d(gl, w=4, h=4, fmt=None, levels=1, fmt_args=None):
    """A bound TEXTURE_2D with `levels` RGBA8 (or fmt) images."""
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, t)
    fmt = gl.RGBA8 if fmt is None else fmt
    f, ty = fmt_args or (gl.RGBA, gl.UNSIGNED_BYTE)
    for lv in range(levels):
        gl.texImage2D(gl.TEXTURE_2D, lv, fmt, max(w >> lv, 1), max(h >> lv, 1), 0, f, ty,
                      None)
    return t


def texels(t, level=0, face=0, layer=0):
    return t._images[(face, level)].data[layer]


def rbuf(gl, fmt, w=4, h=4, samples=None):
    r = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, r)
    if samples is None:
        gl.renderbufferStorage(gl.RENDERBUFFER, fmt, w, h)
    else:
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, fmt, w, h)
    return r


def fbo(gl, target=None):
    f = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER if target is None else target, f)
    return f


def err(gl):
    return gl.getError()


# ------------------------------------------------------------------ bindings --
def test_bindings_and_is_framebuffer():
    gl = context()
    f = gl.createFramebuffer()
    assert not gl.isFramebuffer(f)             # not until bound
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, f)
    assert gl.isFramebuffer(f)
    assert gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) is f
    assert gl.getParameter(gl.FRAMEBUFFER_BINDING) is f
    assert gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) is None
    g = fbo(gl, gl.READ_FRAMEBUFFER)
    assert gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) is g
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) is None
    assert gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) is None
    gl.bindFramebuffer(gl.RENDERBUFFER, f)
    assert err(gl) == gl.INVALID_ENUM


def test_delete_bound_framebuffer_rebinds_null():
    gl = context()
    f = fbo(gl)
    gl.deleteFramebuffer(f)
    assert not gl.isFramebuffer(f)
    assert gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) is None
    assert gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) is None
    gl.bindFramebuffer(gl.FRAMEBUFFER, f)
    assert err(gl) == gl.INVALID_OPERATION
    assert err(gl) == gl.NO_ERROR


def test_webgl1_has_only_framebuffer_target():
    gl = context(kind="webgl")
    f = gl.createFramebuffer()
    gl.bindFramebuffer(0x8CA9, f)               # DRAW_FRAMEBUFFER
    assert err(gl) == gl.INVALID_ENUM
    gl.bindFramebuffer(gl.FRAMEBUFFER, f)
    assert gl.getParameter(gl.FRAMEBUFFER_BINDING) is f
    assert not hasattr(gl, "drawBuffers")


def test_other_context_object_is_invalid_operation():
    gl, gl2 = context(), context()
    f = gl2.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, f)
    assert err(gl) == gl.INVALID_OPERATION


# ----------------------------------------------------------------- attaching --
def test_attach_to_default_framebuffer_is_invalid_operation():
    gl = context()
    t = tex2d(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert err(gl) == gl.INVALID_OPERATION


def test_framebuffer_texture2d_errors():
    gl = context()
    t = tex2d(gl, 8, 8)
    fbo(gl)
    cases = [
        ((gl.RENDERBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0), gl.INVALID_ENUM),
        ((gl.FRAMEBUFFER, gl.BACK, gl.TEXTURE_2D, t, 0), gl.INVALID_ENUM),
        ((gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 8, gl.TEXTURE_2D, t, 0),
         gl.INVALID_OPERATION),
        ((gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_3D, t, 0), gl.INVALID_ENUM),
        ((gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X, t, 0),
         gl.INVALID_OPERATION),
        ((gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, -1), gl.INVALID_VALUE),
        ((gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 15), gl.INVALID_VALUE),
    ]
    for a, e in cases:
        gl.framebufferTexture2D(*a)
        assert err(gl) == e, a
        assert gl.getFramebufferAttachmentParameter(
            gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
            gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 14)
    assert err(gl) == gl.NO_ERROR               # in range, even with no image there
    never_bound = gl.createTexture()
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D,
                            never_bound, 0)
    assert err(gl) == gl.INVALID_OPERATION
    gl.deleteTexture(t)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert err(gl) == gl.INVALID_OPERATION


def test_webgl1_level_must_be_zero_and_one_color_attachment():
    gl = context(kind="webgl")
    t = tex2d(gl, 4, 4, fmt=gl.RGBA, levels=2)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 1)
    assert err(gl) == gl.INVALID_VALUE
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 1, gl.TEXTURE_2D, t, 0)
    assert err(gl) == gl.INVALID_ENUM
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    assert err(gl) == gl.NO_ERROR
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE


def test_framebuffer_texture_layer_errors_and_queries():
    gl = context()
    t3 = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_3D, t3)
    gl.texImage3D(gl.TEXTURE_3D, 0, gl.RGBA8, 4, 4, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    t2 = tex2d(gl)
    fbo(gl)
    A = gl.COLOR_ATTACHMENT0
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, A, t2, 0, 0)
    assert err(gl) == gl.INVALID_OPERATION
    for level, layer in ((12, 0), (-1, 0), (0, -1), (0, 2048)):
        gl.framebufferTextureLayer(gl.FRAMEBUFFER, A, t3, level, layer)
        assert err(gl) == gl.INVALID_VALUE, (level, layer)
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, A, t3, 0, 2)
    assert err(gl) == gl.NO_ERROR
    q = lambda p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, A, p)  # noqa: E731
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.TEXTURE
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is t3
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER) == 2
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) == 0
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE) == 0
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, A, None, 0, 0)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE


def test_framebuffer_renderbuffer_errors():
    gl = context()
    r = rbuf(gl, gl.RGBA8)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, r)
    assert err(gl) == gl.INVALID_ENUM
    fresh = gl.createRenderbuffer()
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, fresh)
    assert err(gl) == gl.INVALID_OPERATION      # never bound: no renderbuffer yet
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    assert err(gl) == gl.NO_ERROR
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, None)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
        gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE


def test_depth_stencil_attachment_sets_both_points():
    gl = context()
    r = rbuf(gl, gl.DEPTH24_STENCIL8)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, r)
    for point in (gl.DEPTH_ATTACHMENT, gl.STENCIL_ATTACHMENT, gl.DEPTH_STENCIL_ATTACHMENT):
        assert gl.getFramebufferAttachmentParameter(
            gl.FRAMEBUFFER, point, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is r
    q = lambda a, p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, a, p)  # noqa
    assert q(gl.DEPTH_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE) == 24
    assert q(gl.DEPTH_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == \
        gl.UNSIGNED_NORMALIZED
    assert q(gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE) == 8
    assert q(gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == \
        gl.UNSIGNED_NORMALIZED                  # Mesa: the packed format's type
    assert err(gl) == gl.NO_ERROR
    # ES 3.0 §6.1.13: COMPONENT_TYPE of DEPTH_STENCIL_ATTACHMENT is an error
    assert q(gl.DEPTH_STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) is None
    assert err(gl) == gl.INVALID_OPERATION
    # different images at the two points: DEPTH_STENCIL_ATTACHMENT queries fail
    r2 = rbuf(gl, gl.STENCIL_INDEX8)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.STENCIL_ATTACHMENT, gl.RENDERBUFFER, r2)
    assert q(gl.DEPTH_STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is None
    assert err(gl) == gl.INVALID_OPERATION


# ------------------------------------------------------- attachment queries --
def test_attachment_parameters_of_a_cube_face_level():
    gl = context()
    t = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, t)
    for f in range(6):
        for lv in range(2):
            gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, lv, gl.SRGB8_ALPHA8,
                          4 >> lv, 4 >> lv, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    fbo(gl)
    face = gl.TEXTURE_CUBE_MAP_NEGATIVE_Y
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT3, face, t, 1)
    q = lambda p: gl.getFramebufferAttachmentParameter(  # noqa: E731
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT3, p)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL) == 1
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE) == face
    assert q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER) == 0
    assert q(gl.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING) == gl.SRGB
    assert q(gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == gl.UNSIGNED_NORMALIZED
    assert [q(getattr(gl, f"FRAMEBUFFER_ATTACHMENT_{c}_SIZE")) for c in
            ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH", "STENCIL")] == [8, 8, 8, 8, 0, 0]
    assert err(gl) == gl.NO_ERROR
    q(gl.RENDERBUFFER_WIDTH)
    assert err(gl) == gl.INVALID_ENUM


@pytest.mark.parametrize("fmt, ctype, sizes", [
    ("RGB565", "UNSIGNED_NORMALIZED", (5, 6, 5, 0)),
    ("RGB10_A2", "UNSIGNED_NORMALIZED", (10, 10, 10, 2)),
    ("RG16I", "INT", (16, 16, 0, 0)),
    ("R32UI", "UNSIGNED_INT", (32, 0, 0, 0)),
    ("RGB10_A2UI", "UNSIGNED_INT", (10, 10, 10, 2)),
])
def test_attachment_component_type_and_sizes(fmt, ctype, sizes):
    gl = context()
    r = rbuf(gl, getattr(gl, fmt))
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    q = lambda p: gl.getFramebufferAttachmentParameter(  # noqa: E731
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, p)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.RENDERBUFFER
    assert q(gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == getattr(gl, ctype)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING) == gl.LINEAR
    assert tuple(q(getattr(gl, f"FRAMEBUFFER_ATTACHMENT_{c}_SIZE"))
                 for c in ("RED", "GREEN", "BLUE", "ALPHA")) == sizes
    q(gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL)    # not a texture
    assert err(gl) == gl.INVALID_ENUM


def test_attachment_query_with_nothing_attached():
    gl = context()
    fbo(gl)
    q = lambda p: gl.getFramebufferAttachmentParameter(  # noqa: E731
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, p)
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    assert q(gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is None
    assert err(gl) == gl.NO_ERROR
    assert q(gl.FRAMEBUFFER_ATTACHMENT_RED_SIZE) is None
    assert err(gl) == gl.INVALID_OPERATION
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.BACK,
                                         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    assert err(gl) == gl.INVALID_ENUM
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + 9,
                                         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    assert err(gl) == gl.INVALID_OPERATION


def test_default_framebuffer_attachment_queries():
    gl = context(alpha=False, depth=True, stencil=False)
    q = lambda a, p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, a, p)  # noqa
    T = gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
    assert q(gl.BACK, T) == gl.FRAMEBUFFER_DEFAULT
    assert q(gl.DEPTH, T) == gl.FRAMEBUFFER_DEFAULT
    assert q(gl.STENCIL, T) == gl.NONE
    assert q(gl.BACK, gl.FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE) == 0
    assert q(gl.BACK, gl.FRAMEBUFFER_ATTACHMENT_RED_SIZE) == 8
    assert q(gl.DEPTH, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE) == 24
    assert q(gl.DEPTH, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE) == 0
    assert q(gl.BACK, gl.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING) == gl.LINEAR
    assert err(gl) == gl.NO_ERROR
    q(gl.STENCIL, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE)
    assert err(gl) == gl.INVALID_OPERATION
    q(gl.COLOR_ATTACHMENT0, T)
    assert err(gl) == gl.INVALID_ENUM
    q(gl.BACK, gl.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL)
    assert err(gl) == gl.INVALID_ENUM


def test_webgl1_attachment_queries():
    gl = context(kind="webgl")
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                         gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE)
    assert err(gl) == gl.INVALID_OPERATION      # default framebuffer bound
    r = rbuf(gl, gl.RGBA4)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is r
    gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                         0x8212)    # RED_SIZE: WebGL 2 only
    assert err(gl) == gl.INVALID_ENUM


# ------------------------------------------------------ deleting attachments --
def test_delete_attached_texture_detaches_from_bound_framebuffers():
    gl = context()
    t = tex2d(gl)
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT2, gl.TEXTURE_2D, t, 0)
    gl.deleteTexture(t)
    for a in (gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT2):
        assert gl.getFramebufferAttachmentParameter(
            gl.FRAMEBUFFER, a, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == \
        gl.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    assert f._attachments == {}


def test_delete_attached_renderbuffer_only_detaches_from_bound_framebuffers():
    gl = context()
    r = rbuf(gl, gl.RGBA8)
    unbound = fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    bound = fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    gl.deleteRenderbuffer(r)
    assert gl.getParameter(gl.RENDERBUFFER_BINDING) is None
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE
    assert bound._attachments == {}
    # ES 3.0 §4.4.2.3: an unbound framebuffer keeps it (and its storage)
    gl.bindFramebuffer(gl.FRAMEBUFFER, unbound)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) is r
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE


def test_delete_texture_attached_to_read_framebuffer():
    gl = context()
    t = tex2d(gl)
    fbo(gl, gl.READ_FRAMEBUFFER)
    gl.framebufferTexture2D(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.deleteTexture(t)
    assert gl.getFramebufferAttachmentParameter(
        gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
        gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) == gl.NONE


# ------------------------------------------------------------------ rendering --
def test_clear_and_draw_into_rgba8_texture():
    gl = context(4, 4)
    t = tex2d(gl)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.clearColor(0.2, 0.4, 0.6, 0.8)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (texels(t) == [51, 102, 153, 204]).all()
    p = program(gl)
    draw(gl, p, [-1, -1, 1, -1, -1, 1], color=(1, 0, 0, 1))   # lower-left triangle
    px = texels(t)
    assert px[0, 0].tolist() == [255, 0, 0, 255]
    assert px[3, 3].tolist() == [51, 102, 153, 204]
    # nothing reached the default framebuffer
    assert (gl._fb.color == 0).all()


def test_render_to_texture_then_sample_it():
    gl = context(4, 4)
    t = tex2d(gl)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    p = program(gl)
    gl.clearColor(0, 0, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    draw(gl, p, [-1, -1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0], color=(1, 1, 0, 1))
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    fs = """#version 300 es
    precision highp float;
    uniform sampler2D s;
    out vec4 o;
    void main() { o = texelFetch(s, ivec2(gl_FragCoord.xy), 0); }
    """
    q = program(gl, VS_POS, fs)
    draw(gl, q, QUAD)
    out = gl._fb.to_numpy()[::-1]              # GL order
    want = np.zeros((4, 4, 4), np.uint8)
    want[...] = [0, 0, 255, 255]
    want[:2, :2] = [255, 255, 0, 255]
    assert (out == want).all()
    assert f is not None


def test_draw_into_renderbuffer_resolves():
    gl = context(4, 4)
    r = rbuf(gl, gl.RGBA8)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    p = program(gl)
    draw(gl, p, QUAD, color=(0, 1, 0, 0.5))
    assert (r._color.resolve(0, 0, 4, 4) == [0, 255, 0, 128]).all()


def test_depth_renderbuffer_depth_test():
    gl = context(4, 4, depth=False)
    c = rbuf(gl, gl.RGBA8)
    d = rbuf(gl, gl.DEPTH_COMPONENT24)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, d)
    assert gl.getParameter(gl.DEPTH_BITS) == 24
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    vs = """#version 300 es
    in vec4 pos;
    uniform float z;
    void main() { gl_Position = vec4(pos.xy, z, 1.0); }
    """
    p = program(gl, vs, FS_COLOR)
    gl.uniform1f(gl.getUniformLocation(p, "z"), 0.5)
    draw(gl, p, QUAD, color=(1, 0, 0, 1))
    gl.uniform1f(gl.getUniformLocation(p, "z"), 0.75)           # behind: fails
    draw(gl, p, [-1, -1, 1, -1, -1, 1], color=(0, 1, 0, 1))
    gl.uniform1f(gl.getUniformLocation(p, "z"), -0.5)           # in front: passes
    draw(gl, p, [1, 1, -1, 1, 1, -1], color=(0, 0, 1, 1))
    px = c._color.resolve(0, 0, 4, 4)
    assert px[0, 0].tolist() == [255, 0, 0, 255]
    assert px[3, 3].tolist() == [0, 0, 255, 255]
    depth = d._depth.resolve(0, 0, 4, 4)
    assert depth[0, 0] == round(0.75 * 0xFFFFFF)                # window z of 0.5
    assert depth[3, 3] == round(0.25 * 0xFFFFFF)


def test_depth_texture_attachment_renders_and_samples():
    gl = context(4, 4, depth=False)
    c = tex2d(gl)
    dt = tex2d(gl, fmt=gl.DEPTH_COMPONENT24, fmt_args=(gl.DEPTH_COMPONENT, gl.UNSIGNED_INT))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, c, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dt, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.enable(gl.DEPTH_TEST)
    gl.clearDepth(1.0)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    vs = """#version 300 es
    in vec4 pos;
    void main() { gl_Position = vec4(pos.xy, 0.5, 1.0); }
    """
    p = program(gl, vs, FS_COLOR)
    draw(gl, p, [-1, -1, 1, -1, -1, 1], color=(1, 0, 0, 1))
    assert (texels(dt)[..., 0] == 0.0).all()   # lazily: texels not refreshed yet
    # sample the depth texture from the default framebuffer
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.disable(gl.DEPTH_TEST)
    fs = """#version 300 es
    precision highp float;
    uniform highp sampler2D s;
    out vec4 o;
    void main() { o = vec4(texelFetch(s, ivec2(gl_FragCoord.xy), 0).r); }
    """
    gl.bindTexture(gl.TEXTURE_2D, dt)
    q = program(gl, VS_POS, fs)
    draw(gl, q, QUAD)
    out = gl._fb.to_numpy()[::-1]
    assert out[0, 0, 0] == 191                  # 0.75 -> 191.25
    assert out[3, 3, 0] == 255                  # cleared 1.0 remains
    # the texels themselves hold what was rendered
    d = texels(dt)[..., 0]
    assert d[0, 0] == np.float32(round(0.75 * 0xFFFFFF) / 0xFFFFFF)
    assert d[3, 3] == 1.0


def test_depth_texture_upload_reaches_the_depth_surface():
    gl = context(2, 1, depth=False)
    dt = tex2d(gl, 2, 1, fmt=gl.DEPTH_COMPONENT16,
               fmt_args=(gl.DEPTH_COMPONENT, gl.UNSIGNED_SHORT))
    c = tex2d(gl, 2, 1)
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, c, 0)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dt, 0)
    gl.bindTexture(gl.TEXTURE_2D, dt)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 2, 1, gl.DEPTH_COMPONENT, gl.UNSIGNED_SHORT,
                     np.array([0, 0xFFFF], np.uint16))
    assert f.depth_surface().data.tolist() == [0, 0xFFFF]


def test_stencil_renderbuffer_stencil_test():
    gl = context(4, 4, depth=False, stencil=False)
    c = rbuf(gl, gl.RGBA8)
    ds = rbuf(gl, gl.DEPTH24_STENCIL8)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    assert gl.getParameter(gl.STENCIL_BITS) == 8
    gl.clearStencil(0)
    gl.clear(gl.STENCIL_BUFFER_BIT | gl.COLOR_BUFFER_BIT)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 5, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE)
    p = program(gl)
    draw(gl, p, [-1, -1, 1, -1, -1, 1], color=(0, 0, 0, 1))
    gl.stencilFunc(gl.EQUAL, 5, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP)
    draw(gl, p, QUAD, color=(0, 1, 0, 1))
    px = c._color.resolve(0, 0, 4, 4)
    assert px[0, 0].tolist() == [0, 255, 0, 255]
    assert px[3, 3].tolist() == [0, 0, 0, 0]
    assert ds._stencil.resolve(0, 0, 4, 4)[0, 0] == 5


def test_webgl1_depth_stencil_renderbuffer_renders():
    gl = context(4, 4, kind="webgl", depth=False)
    t = tex2d(gl, fmt=gl.RGBA)
    ds = rbuf(gl, gl.DEPTH_STENCIL)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert gl.getParameter(gl.DEPTH_BITS) == 24
    assert gl.getParameter(gl.STENCIL_BITS) == 8
    gl.clearDepth(0.25)
    gl.clearStencil(3)
    gl.clear(gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
    assert (ds._depth.data == round(0.25 * 0xFFFFFF)).all()
    assert (ds._stencil.data == 3).all()


# ----------------------------------------------------------- getParameter --
def test_bits_parameters_follow_the_draw_framebuffer():
    gl = context(depth=True)
    assert [gl.getParameter(getattr(gl, n + "_BITS")) for n in
            ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH", "STENCIL")] == [8, 8, 8, 8, 24, 0]
    r = rbuf(gl, gl.RGB565)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    assert [gl.getParameter(getattr(gl, n + "_BITS")) for n in
            ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH", "STENCIL")] == [5, 6, 5, 0, 0, 0]
    assert gl.getParameter(gl.SAMPLES) == 0
    m = rbuf(gl, gl.RGBA8, samples=4)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, m)
    assert gl.getParameter(gl.SAMPLES) == 4
    assert gl.getParameter(gl.SAMPLE_BUFFERS) == 1
    assert gl.getParameter(gl.MAX_COLOR_ATTACHMENTS) == 8
    assert gl.getParameter(gl.MAX_DRAW_BUFFERS) == 8


def test_render_into_cube_face_then_sample_the_cube():
    gl = context(2, 2)
    cube = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube)
    for f in range(6):
        gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA8, 2, 2, 0, gl.RGBA,
                      gl.UNSIGNED_BYTE, None)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    fs = """#version 300 es
    precision highp float;
    uniform samplerCube s;
    out vec4 o;
    void main() { o = texture(s, vec3(0.0, 0.0, -1.0)); }     // the -Z face
    """
    q = program(gl, VS_POS, fs)
    draw(gl, q, QUAD)                       # samples once: the packed faces are cached
    assert (gl._fb.to_numpy() == 0).all()
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                            gl.TEXTURE_CUBE_MAP_NEGATIVE_Z, cube, 0)
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (texels(cube, face=5) == [0, 255, 0, 255]).all()
    assert (texels(cube, face=4) == 0).all()
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    draw(gl, q, QUAD)
    assert (gl._fb.to_numpy() == [0, 255, 0, 255]).all()


def test_render_into_a_mip_level_and_an_array_layer():
    gl = context(4, 4)
    t = tex2d(gl, 4, 4, levels=2)
    arr = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, arr)
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 2, 2, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  None)
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 1)
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, arr, 0, 1)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    assert (f.width, f.height) == (2, 2)
    gl.viewport(0, 0, 2, 2)
    p = program(gl)
    draw(gl, p, QUAD, color=(1, 0, 1, 1))          # one output: draw buffer 0 only
    assert (texels(t, level=1) == [255, 0, 255, 255]).all()
    assert (texels(t, level=0) == 0).all()
    assert (texels(arr, layer=1) == 0).all()
    gl.drawBuffers([gl.NONE, gl.COLOR_ATTACHMENT1])
    gl.clearColor(0, 1, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (texels(t, level=1) == [255, 0, 255, 255]).all()
    assert (texels(arr, layer=1) == [0, 255, 255, 255]).all()
    assert (texels(arr, layer=0) == 0).all() and (texels(arr, layer=2) == 0).all()


def test_copy_feedback_loop_hook():
    gl = context()
    t = tex2d(gl, levels=2)
    fbo(gl, gl.READ_FRAMEBUFFER)
    gl.framebufferTexture2D(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 1)
    assert gl._copy_feedback_loop(t, 0, 1)
    assert not gl._copy_feedback_loop(t, 0, 0)
    gl.readBuffer(gl.NONE)
    assert not gl._copy_feedback_loop(t, 0, 1)


def test_texture_image_respecified_while_attached():
    gl = context(2, 2)
    t = tex2d(gl, 2, 2)
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 3, 3, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    assert (f.width, f.height) == (3, 3)
    gl.clearColor(1, 1, 1, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert (texels(t) == 255).all() and texels(t).shape == (3, 3, 4)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32I, 3, 3, 0, gl.RGBA_INTEGER, gl.INT, None)
    assert f.draw_format(0).name == "RGBA32I"
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert err(gl) == gl.INVALID_OPERATION


def test_draw_into_multisampled_renderbuffer():
    gl = context(4, 4)
    c = rbuf(gl, gl.RGBA8, samples=4)
    d = rbuf(gl, gl.DEPTH24_STENCIL8, samples=4)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, d)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    p = program(gl)
    draw(gl, p, QUAD, color=(0, 0, 1, 1))
    assert c._color.data.size == 4 * 4 * 4 * 4          # 4 samples of 4 bytes per pixel
    assert (c._color.data == np.tile([0, 0, 255, 255], 64).astype(np.uint8)).all()
    assert (d._depth.data == round(0.5 * 0xFFFFFF)).all()
    assert "multisample" in gl.pyglLastDrawStats()["stages"]


def test_depth_texels_refresh_hook_and_respecification():
    gl = context(2, 2, depth=False)
    dt = tex2d(gl, 2, 2, fmt=gl.DEPTH_COMPONENT24, fmt_args=(gl.DEPTH_COMPONENT, gl.UNSIGNED_INT))
    f = fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dt, 0)
    gl.clearDepth(0.25)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    version = dt._version
    assert (texels(dt)[..., 0] == 0.0).all()
    sync_depth_texels(gl, dt)                  # what textures.py calls before reading
    k = round(0.25 * 0xFFFFFF)
    assert (texels(dt)[..., 0] == np.float32(k / 0xFFFFFF)).all() and dt._version > version
    sync_depth_texels(gl, dt)                  # nothing dirty: no new version
    assert dt._version == version + 1
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.DEPTH_COMPONENT24, 3, 1, 0, gl.DEPTH_COMPONENT,
                  gl.UNSIGNED_INT, np.array([0, 0xFFFFFFFF, 0], np.uint32))
    assert f.depth_surface().data.tolist() == [0, 0xFFFFFF, 0]


def test_depth_only_pass_then_shadow_sampler():
    """A shadow-map pass: a framebuffer with only a depth texture, a fragment shader
    with no outputs, then sampler2DShadow compares against what it wrote."""
    gl = context(4, 4, depth=False)
    dt = tex2d(gl, fmt=gl.DEPTH_COMPONENT24, fmt_args=(gl.DEPTH_COMPONENT, gl.UNSIGNED_INT))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL)
    fbo(gl)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, dt, 0)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    gl.enable(gl.DEPTH_TEST)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    vs = """#version 300 es
    in vec4 pos;
    void main() { gl_Position = vec4(pos.xy, -0.5, 1.0); }      // window z 0.25
    """
    fs = """#version 300 es
    precision highp float;
    void main() {}
    """
    p = program(gl, vs, fs)
    draw(gl, p, [-1, -1, 0, -1, 0, 1, -1, -1, 0, 1, -1, 1])      # the left half
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.disable(gl.DEPTH_TEST)
    fs2 = """#version 300 es
    precision highp float;
    uniform highp sampler2DShadow s;
    out vec4 o;
    void main() {
        vec2 uv = gl_FragCoord.xy / 4.0;
        o = vec4(texture(s, vec3(uv, 0.5)));     // 0.5 <= stored depth?
    }
    """
    q = program(gl, VS_POS, fs2)
    draw(gl, q, QUAD)
    out = gl._fb.to_numpy()[::-1]
    assert (out[:, :2, 0] == 0).all()           # stored 0.25: the compare fails
    assert (out[:, 2:, 0] == 255).all()         # stored 1.0: passes


@pytest.mark.parametrize("fmt, point, want", [
    ("STENCIL_INDEX8", "STENCIL_ATTACHMENT", 0x1405),     # UNSIGNED_INT (Mesa: INDEX)
    ("DEPTH32F_STENCIL8", "STENCIL_ATTACHMENT", 0x1405),
    ("DEPTH32F_STENCIL8", "DEPTH_ATTACHMENT", 0x1406),    # FLOAT
    ("DEPTH_COMPONENT16", "DEPTH_ATTACHMENT", 0x8C17),    # UNSIGNED_NORMALIZED
])
def test_depth_stencil_component_types(fmt, point, want):
    gl = context()
    r = rbuf(gl, getattr(gl, fmt))
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, getattr(gl, point), gl.RENDERBUFFER, r)
    assert gl.getFramebufferAttachmentParameter(
        gl.FRAMEBUFFER, getattr(gl, point), gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) == want


def test_default_depth_and_stencil_are_one_image():
    gl = context(depth=True, stencil=True)
    q = lambda a, p: gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, a, p)  # noqa
    for point in (gl.DEPTH, gl.STENCIL):
        assert q(point, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE) == 24
        assert q(point, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE) == 8
    assert gl.getParameter(gl.STENCIL_BITS) == 8 and gl.getParameter(gl.DEPTH_BITS) == 24
