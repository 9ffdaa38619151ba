"""Upload conversions that match Mesa llvmpipe bit for bit (pygl/webgl/texture_formats.py
quantize): float32 -> half for RGBA16F (toward zero) and the other 16F formats (to
nearest even), the alpha of sRGB textures (code * float32(1 / 255)).  The expected
values were measured on llvmpipe 22.3 (Mesa 22.3.6, LLVM 15) through moderngl."""
import numpy as np
import pytest

import pygl
from pygl import constants as GL
from pygl.webgl import texture_formats as F

f32 = np.float32


def _fmt(internalformat):
    return F.TABLE_2[internalformat][0]


def _quantize(internalformat, rgba):
    return F.quantize(np.asarray(rgba, np.float64).reshape(1, 4), _fmt(internalformat))[0]


def _bits(v):
    return np.asarray(v, f32).view(np.uint32).tolist()


# float32 in -> (llvmpipe's RGBA16F texel, its R16F / RG16F / RGB16F texel)
HALF_CASES = [
    (-690.89, -690.5, -691.0),              # the case's texel: toward zero vs nearest
    (0.81, 1658 / 2048, 1659 / 2048),
    (65519.0, 65504.0, 65504.0),            # below the half-way point to 65536
    (65520.0, 65504.0, np.inf),             # finite overflow: the largest vs infinity
    (1e10, 65504.0, np.inf),
    (-1e10, -65504.0, -np.inf),
    (5e-8, 0.0, 2.0 ** -24),                # a denormal truncated vs rounded up
    (2.0 ** -24 * 1.75, 2.0 ** -24, 2.0 ** -23),
    (np.inf, np.inf, np.inf),
    (1.0, 1.0, 1.0),
]


@pytest.mark.parametrize("value,rgba16f,other", HALF_CASES)
def test_float_to_half_rounds_as_llvmpipe(value, rgba16f, other):
    v = f32(value)
    assert _bits(_quantize(GL.RGBA16F, [v] * 4)) == _bits([rgba16f] * 4)
    for ifmt in (GL.R16F, GL.RG16F, GL.RGB16F):
        assert _bits(_quantize(ifmt, [v] * 4)[:1]) == _bits([other])


def test_half_keeps_nan_and_negative_zero():
    out = _quantize(GL.RGBA16F, [np.nan, -0.0, -1e-9, 0.0])
    assert np.isnan(out[0])
    assert _bits(out[1:]) == _bits([-0.0, -0.0, 0.0])


def test_half_float_data_is_kept_exactly():
    h = np.array([0.1, -690.5, 65504.0, 2.0 ** -24], np.float16)
    out = F.quantize(h.astype(np.float64).reshape(1, 4), _fmt(GL.RGBA16F))[0]
    assert _bits(out) == _bits(h.astype(f32))


def test_srgb_alpha_is_code_times_float_reciprocal():
    one_255 = f32(1) / f32(255)
    codes = np.array([3, 6, 128, 255])
    for k in codes:
        out = _quantize(GL.SRGB8_ALPHA8, [0, 0, 0, k / 255.0])
        assert _bits(out[3]) == _bits(f32(k) * one_255)
    # code 3: the float reciprocal product is one ulp off the correctly rounded 3 / 255
    assert _bits(f32(3) * one_255) != _bits(f32(3 / 255))
    # RGB keeps ES 3.0 eq. 3.26 (see the DEVIATION in quantize)
    out = _quantize(GL.SRGB8_ALPHA8, [117 / 255, 10 / 255, 1.0, 1.0])
    assert _bits(out[:3]) == _bits([((117 / 255 + 0.055) / 1.055) ** 2.4,
                                    10 / 255 / 12.92, 1.0])


def _draw_rgba16f(data):
    """A 1 x 1 RGBA16F texture uploaded from float32 `data`, drawn onto a 1 x 1 canvas."""
    canvas = pygl.Canvas(1, 1)
    gl = canvas.getContext("webgl2", antialias=False)
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, "#version 300 es\nin vec2 p;\n"
                       "void main() { gl_Position = vec4(p, 0.0, 1.0); }"),
                      (gl.FRAGMENT_SHADER, "#version 300 es\nprecision highp float;\n"
                       "uniform highp sampler2D s; out vec4 o;\n"
                       "void main() { o = texture(s, vec2(0.5)); }")):
        sh = gl.createShader(kind)
        gl.shaderSource(sh, src)
        gl.compileShader(sh)
        gl.attachShader(prog, sh)
    gl.linkProgram(prog)
    gl.useProgram(prog)
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, np.array([-1, -1, 3, -1, -1, 3], f32), gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, 1, 1, 0, gl.RGBA, gl.FLOAT,
                  np.asarray(data, f32))
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == gl.NO_ERROR
    return canvas.to_numpy()[0, 0].tolist()


def test_rgba16f_float_upload_draws_as_llvmpipe():
    # 0.81 -> half 1658 / 2048 (toward zero) = 206.44 / 255; nearest would give
    # 1659 / 2048 = 206.57 / 255 -> 207.  llvmpipe draws 206.
    assert _draw_rgba16f([0.81, 0.0, 1.0, 1.0]) == [206, 0, 255, 255]
