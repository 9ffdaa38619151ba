"""Renderbuffers: objects, storage errors, sample counts, the parameter queries and
getInternalformatParameter (ES 3.0 §4.4.2.1, §6.1.14, §6.1.15)."""
import pytest

from pygl.webgl import renderbuffers as R
from test_framebuffer_objects import err, rbuf
from webgl_scene import context


def test_objects_and_binding():
    gl = context()
    r = gl.createRenderbuffer()
    assert not gl.isRenderbuffer(r)
    gl.bindRenderbuffer(gl.RENDERBUFFER, r)
    assert gl.isRenderbuffer(r)
    assert gl.getParameter(gl.RENDERBUFFER_BINDING) is r
    gl.bindRenderbuffer(gl.FRAMEBUFFER, r)
    assert err(gl) == gl.INVALID_ENUM
    gl.deleteRenderbuffer(r)
    assert not gl.isRenderbuffer(r)
    assert gl.getParameter(gl.RENDERBUFFER_BINDING) is None
    gl.bindRenderbuffer(gl.RENDERBUFFER, r)
    assert err(gl) == gl.INVALID_OPERATION


def test_initial_parameters():
    gl = context()
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    q = lambda p: gl.getRenderbufferParameter(gl.RENDERBUFFER, p)  # noqa: E731
    assert q(gl.RENDERBUFFER_WIDTH) == 0
    assert q(gl.RENDERBUFFER_HEIGHT) == 0
    assert q(gl.RENDERBUFFER_INTERNAL_FORMAT) == gl.RGBA4
    assert q(gl.RENDERBUFFER_SAMPLES) == 0
    assert q(gl.RENDERBUFFER_RED_SIZE) == 0
    assert err(gl) == gl.NO_ERROR


@pytest.mark.parametrize("fmt, sizes", [
    ("RGBA4", (4, 4, 4, 4, 0, 0)), ("RGB565", (5, 6, 5, 0, 0, 0)),
    ("RGB5_A1", (5, 5, 5, 1, 0, 0)), ("RGBA8", (8, 8, 8, 8, 0, 0)),
    ("R8", (8, 0, 0, 0, 0, 0)), ("RG16UI", (16, 16, 0, 0, 0, 0)),
    ("RGBA32I", (32, 32, 32, 32, 0, 0)), ("SRGB8_ALPHA8", (8, 8, 8, 8, 0, 0)),
    ("DEPTH_COMPONENT16", (0, 0, 0, 0, 16, 0)), ("DEPTH_COMPONENT24", (0, 0, 0, 0, 24, 0)),
    ("DEPTH_COMPONENT32F", (0, 0, 0, 0, 32, 0)), ("DEPTH24_STENCIL8", (0, 0, 0, 0, 24, 8)),
    ("DEPTH32F_STENCIL8", (0, 0, 0, 0, 32, 8)), ("STENCIL_INDEX8", (0, 0, 0, 0, 0, 8)),
    ("DEPTH_STENCIL", (0, 0, 0, 0, 24, 8)),
])
def test_storage_and_sizes(fmt, sizes):
    gl = context()
    rbuf(gl, getattr(gl, fmt), 5, 3)
    assert err(gl) == gl.NO_ERROR
    q = lambda p: gl.getRenderbufferParameter(gl.RENDERBUFFER, p)  # noqa: E731
    assert (q(gl.RENDERBUFFER_WIDTH), q(gl.RENDERBUFFER_HEIGHT)) == (5, 3)
    assert q(gl.RENDERBUFFER_INTERNAL_FORMAT) == getattr(gl, fmt)
    assert tuple(q(getattr(gl, f"RENDERBUFFER_{c}_SIZE")) for c in
                 ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH", "STENCIL")) == sizes


def test_storage_contents_start_cleared():
    gl = context()
    c = rbuf(gl, gl.RGB8, 2, 2)
    assert c._color.data.reshape(-1, 4).tolist() == [[0, 0, 0, 255]] * 4   # A absent: 1
    d = rbuf(gl, gl.DEPTH24_STENCIL8, 2, 2)
    assert d._depth.data.tolist() == [0xFFFFFF] * 4
    assert d._stencil.data.tolist() == [0] * 4


def test_storage_errors():
    gl = context()
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 4, 4)
    assert err(gl) == gl.INVALID_OPERATION                  # nothing bound
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorage(gl.FRAMEBUFFER, gl.RGBA8, 4, 4)
    assert err(gl) == gl.INVALID_ENUM
    for bad in (gl.RGB32F, gl.RGBA8_SNORM, gl.SRGB8, gl.RGB, gl.LUMINANCE, gl.RGBA32F):
        gl.renderbufferStorage(gl.RENDERBUFFER, bad, 4, 4)
        assert err(gl) == gl.INVALID_ENUM, hex(bad)
    for w, h in ((-1, 4), (4, -1), (16385, 1), (1, 16385)):
        gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, w, h)
        assert err(gl) == gl.INVALID_VALUE
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_WIDTH) == 0
    gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.TEXTURE_2D)
    assert err(gl) == gl.INVALID_ENUM


def test_float_renderbuffers_need_the_extension():
    gl = context()
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA16F, 4, 4)
    assert err(gl) == gl.INVALID_ENUM
    gl.getExtension("EXT_color_buffer_float")
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA16F, 4, 4)
    assert err(gl) == gl.NO_ERROR
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_RED_SIZE) == 16


@pytest.mark.parametrize("asked, got", [(0, 0), (1, 2), (2, 2), (3, 4), (4, 4), (5, 8),
                                        (8, 8), (9, 16), (16, 16)])
def test_multisample_allocates_the_next_supported_count(asked, got):
    gl = context()
    r = rbuf(gl, gl.RGBA8, 2, 2, samples=asked)
    assert err(gl) == gl.NO_ERROR
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_SAMPLES) == got
    assert r._color.samples == max(got, 1)


def test_multisample_errors():
    gl = context()
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, -1, gl.RGBA8, 4, 4)
    assert err(gl) == gl.INVALID_VALUE
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 17, gl.RGBA8, 4, 4)
    assert err(gl) == gl.INVALID_OPERATION
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 2, gl.RGBA8UI, 4, 4)
    assert err(gl) == gl.INVALID_OPERATION            # integer formats: no samples
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 0, gl.RGBA8UI, 4, 4)
    assert err(gl) == gl.NO_ERROR


def test_internalformat_parameter():
    gl = context()
    s = gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA8, gl.SAMPLES)
    assert s.dtype.name == "int32" and s.tolist() == [16, 8, 4, 2]
    assert gl.getInternalformatParameter(gl.RENDERBUFFER, gl.DEPTH24_STENCIL8,
                                         gl.SAMPLES).tolist() == [16, 8, 4, 2]
    assert gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA8I,
                                         gl.SAMPLES).tolist() == []
    assert err(gl) == gl.NO_ERROR
    gl.getInternalformatParameter(gl.TEXTURE_2D, gl.RGBA8, gl.SAMPLES)
    assert err(gl) == gl.INVALID_ENUM
    gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGB32F, gl.SAMPLES)
    assert err(gl) == gl.INVALID_ENUM
    gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA8, gl.RENDERBUFFER_WIDTH)
    assert err(gl) == gl.INVALID_ENUM


def test_webgl1_has_no_multisample_or_samples_query():
    gl = context(kind="webgl")
    assert not hasattr(gl, "renderbufferStorageMultisample")
    rbuf(gl, gl.DEPTH_STENCIL)
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_INTERNAL_FORMAT) == \
        gl.DEPTH_STENCIL
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_STENCIL_SIZE) == 8
    gl.getRenderbufferParameter(gl.RENDERBUFFER, 0x8CAB)      # RENDERBUFFER_SAMPLES
    assert err(gl) == gl.INVALID_ENUM


def test_memory_budget_is_out_of_memory(monkeypatch):
    monkeypatch.setattr(R, "MAX_RENDERBUFFER_BYTES", 4 * 4 * 4 * 2)
    gl = context()
    a = rbuf(gl, gl.RGBA8, 4, 4)
    b = rbuf(gl, gl.RGBA8, 4, 4)
    assert err(gl) == gl.NO_ERROR
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 4, 5)
    assert err(gl) == gl.OUT_OF_MEMORY
    assert gl.getRenderbufferParameter(gl.RENDERBUFFER, gl.RENDERBUFFER_HEIGHT) == 4
    gl.bindRenderbuffer(gl.RENDERBUFFER, a)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 1, 1)   # frees a's share
    gl.bindRenderbuffer(gl.RENDERBUFFER, b)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 4, 7)
    assert err(gl) == gl.NO_ERROR


def test_half_float_extension_adds_rgb16f():
    gl = context()
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.getExtension("EXT_color_buffer_float")
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGB16F, 1, 1)
    assert err(gl) == gl.INVALID_ENUM           # not color-renderable with the float one
    gl.getExtension("EXT_color_buffer_half_float")
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGB16F, 1, 1)
    assert err(gl) == gl.NO_ERROR


def test_webgl1_float_color_buffer_extensions():
    gl = context(kind="webgl")
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x881A, 1, 1)        # RGBA16F_EXT
    assert err(gl) == gl.INVALID_ENUM
    ext = gl.getExtension("EXT_color_buffer_half_float")
    gl.renderbufferStorage(gl.RENDERBUFFER, ext.RGBA16F_EXT, 1, 1)
    assert err(gl) == gl.NO_ERROR
    gl.renderbufferStorage(gl.RENDERBUFFER, 0x8814, 1, 1)        # RGBA32F_EXT
    assert err(gl) == gl.INVALID_ENUM
    ext = gl.getExtension("WEBGL_color_buffer_float")
    gl.renderbufferStorage(gl.RENDERBUFFER, ext.RGBA32F_EXT, 1, 1)
    assert err(gl) == gl.NO_ERROR


def test_dEQP_renderbuffer_storage_multisample_order():
    """es3fNegativeBufferApiTests renderbuffer_storage_multisample, in its order."""
    gl = context()
    gl.bindRenderbuffer(gl.RENDERBUFFER, gl.createRenderbuffer())
    top = gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA4, gl.SAMPLES)[0]
    for a, e in [((-1, 2, gl.RGBA4, 1, 1), gl.INVALID_ENUM),
                 ((gl.FRAMEBUFFER, 2, gl.RGBA4, 1, 1), gl.INVALID_ENUM),
                 ((gl.RENDERBUFFER, top + 1, gl.RGBA4, 1, 1), gl.INVALID_OPERATION),
                 ((gl.RENDERBUFFER, 2, -1, 1, 1), gl.INVALID_ENUM),
                 ((gl.RENDERBUFFER, 2, gl.RGB16F, 1, 1), gl.INVALID_ENUM),
                 ((gl.RENDERBUFFER, 2, gl.RGBA8_SNORM, 1, 1), gl.INVALID_ENUM),
                 ((gl.RENDERBUFFER, 2, gl.RGBA4, -1, 1), gl.INVALID_VALUE),
                 ((gl.RENDERBUFFER, 4, gl.RGBA4, 1, 16385), gl.INVALID_VALUE)]:
        gl.renderbufferStorageMultisample(*a)
        assert err(gl) == e, a
