"""Rendering into every color-renderable renderbuffer format (ES 3.0 table 3.13, the
float ones with EXT_color_buffer_float): a draw and a clearBuffer* of values every
format holds exactly, read back as storage elements (Surface.resolve); the depth
formats through a clear and a depth test."""
import numpy as np
import pytest

from pygl.webgl import renderbuffers as R
from test_framebuffer_objects import err, fbo, rbuf
from webgl_scene import QUAD, VS_POS, attrib, context, program

COLOR_FORMATS = sorted(f for f in set(R.RENDERBUFFER_FORMATS_2) | set(R.FLOAT_FORMATS_2)
                       if R.is_color(R.RENDERBUFFER_FORMATS_2.get(f) or
                                     R.FLOAT_FORMATS_2[f]))
# a value of each class that every format of the class stores exactly
VALUES = {"float": (1.0, 0.0, 1.0, 1.0), "int": (-3, 5, 7, 1), "uint": (3, 5, 7, 1)}
FLOAT_VALUES = (0.5, 2.0, 1.5, 1.0)             # exact in half, 11/10-bit and 32-bit
OUT_TYPES = {"float": "vec4", "int": "ivec4", "uint": "uvec4"}


def fmt_of(enum):
    return R.RENDERBUFFER_FORMATS_2.get(enum) or R.FLOAT_FORMATS_2[enum]


def case(enum):
    return pytest.param(enum, id=fmt_of(enum).name)


def expected(fmt, value):
    """The storage elements a pixel of fmt holds after writing value."""
    have = {"R": "R", "RG": "RG", "RGB": "RGB", "RGBA": "RGBA"}[fmt.base]
    out = [v if ch in have else (1 if ch == "A" else 0) for v, ch in zip(value, "RGBA")]
    if fmt.storage == "unorm8":
        return np.array([round(v * 255) for v in out], np.uint8)
    return np.array(out, dtype={"float32": np.float32, "int32": np.int32,
                                "uint32": np.uint32}[fmt.storage])


def value_for(fmt):
    cls = R.component_class(fmt)
    return FLOAT_VALUES if fmt.kind == "float" else VALUES[cls]


def setup(enum):
    gl = context(2, 2)
    gl.getExtension("EXT_color_buffer_float")
    r = rbuf(gl, enum, 2, 2)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, r)
    assert gl.checkFramebufferStatus(gl.FRAMEBUFFER) == gl.FRAMEBUFFER_COMPLETE
    return gl, r, fmt_of(enum)


@pytest.mark.parametrize("enum", [case(f) for f in COLOR_FORMATS])
def test_draw_constant_into_format(enum):
    gl, r, fmt = setup(enum)
    cls = R.component_class(fmt)
    value = value_for(fmt)
    t = OUT_TYPES[cls]
    fs = f"""#version 300 es
    precision highp float;
    precision highp int;
    uniform {t} c;
    out {t} o;
    void main() {{ o = c; }}
    """
    p = program(gl, VS_POS, fs)
    loc = gl.getUniformLocation(p, "c")
    {"float": gl.uniform4f, "int": gl.uniform4i, "uint": gl.uniform4ui}[cls](loc, *value)
    gl.disable(gl.DITHER)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert err(gl) == gl.NO_ERROR
    assert (r._color.resolve(0, 0, 2, 2) == expected(fmt, value)).all()


@pytest.mark.parametrize("enum", [case(f) for f in COLOR_FORMATS])
def test_clear_buffer_into_format(enum):
    gl, r, fmt = setup(enum)
    cls = R.component_class(fmt)
    value = value_for(fmt)
    fn = {"float": gl.clearBufferfv, "int": gl.clearBufferiv, "uint": gl.clearBufferuiv}
    fn[cls](gl.COLOR, 0, list(value))
    assert err(gl) == gl.NO_ERROR
    assert (r._color.resolve(0, 0, 2, 2) == expected(fmt, value)).all()


@pytest.mark.parametrize("enum", [case(f) for f in COLOR_FORMATS])
def test_formats_have_the_attachment_type_getters_expect(enum):
    gl, r, fmt = setup(enum)
    q = gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                             gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE)
    want = {"int": gl.INT, "uint": gl.UNSIGNED_INT, "float": gl.FLOAT}.get(
        fmt.kind, gl.UNSIGNED_NORMALIZED)
    assert q == want


def _depth_elements(bits, z):
    if bits == 32:
        return int(np.float32(z).view(np.uint32))
    return round(z * ((1 << bits) - 1))


@pytest.mark.parametrize("name, bits", [
    ("DEPTH_COMPONENT24", 24), ("DEPTH24_STENCIL8", 24), ("DEPTH_COMPONENT16", 16),
    ("DEPTH_COMPONENT32F", 32), ("DEPTH32F_STENCIL8", 32),
])
def test_depth_formats_clear_and_depth_test(name, bits):
    gl = context(2, 2, depth=False)
    c = rbuf(gl, gl.RGBA8, 2, 2)
    d = rbuf(gl, getattr(gl, name), 2, 2)
    fbo(gl)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, c)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, d)
    assert gl.getParameter(gl.DEPTH_BITS) == bits
    gl.enable(gl.DEPTH_TEST)
    gl.clearDepth(0.25)
    gl.clear(gl.DEPTH_BUFFER_BIT | gl.COLOR_BUFFER_BIT)
    assert (d._depth.data == _depth_elements(bits, 0.25)).all()
    p = program(gl)
    gl.uniform4f(gl.getUniformLocation(p, "color"), 1, 1, 1, 1)
    attrib(gl, p, "pos", QUAD, 2)
    gl.drawArrays(gl.TRIANGLES, 0, 6)                # window z 0.5: behind 0.25
    assert (c._color.data == 0).all()
    gl.clearDepth(1.0)
    gl.clear(gl.DEPTH_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert (c._color.data == 255).all()
    assert (d._depth.data == _depth_elements(bits, 0.5)).all()
