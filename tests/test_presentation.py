"""Presentation (pygl/canvas.py): to_numpy / to_pil / save / toDataURL / _repr_png_
present the drawing buffer; preserveDrawingBuffer:false then clears it (color 0, depth
1, stencil 0) while the presented image stays what was drawn; premultipliedAlpha
decides how the PNG un-premultiplies."""
import io

import numpy as np
import pytest
from PIL import Image

import pygl
from pygl.webgl.framebuffer import DEPTH_ONE


def canvas(w=2, h=1, **attrs):
    c = pygl.Canvas(w, h)
    attrs.setdefault("antialias", False)
    return c, c.getContext("webgl2", depth=True, stencil=True, **attrs)


def fill(gl, r, g, b, a, depth=0.25, stencil=3):
    gl.clearColor(r, g, b, a)
    gl.clearDepth(depth)
    gl.clearStencil(stencil)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)


def pixels(gl):
    out = np.zeros(gl.drawingBufferWidth * gl.drawingBufferHeight * 4, np.uint8)
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA,
                  gl.UNSIGNED_BYTE, out)
    return out.reshape(-1, 4).tolist()


def test_presenting_clears_the_drawing_buffer():
    c, gl = canvas()
    fill(gl, 1, 0, 0, 1)
    shown = c.to_numpy()
    assert shown.tolist() == [[[255, 0, 0, 255]] * 2]
    assert pixels(gl) == [[0, 0, 0, 0]] * 2                 # the next read sees it cleared
    assert (gl._fb.depth == DEPTH_ONE).all() and not gl._fb.stencil.any()
    shown[...] = 7                                          # the caller's copy
    assert c.to_numpy().tolist() == [[[255, 0, 0, 255]] * 2]   # nothing drawn: same image
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(1, 0, 1, 1)
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)                           # a partial frame
    assert c.to_numpy().tolist() == [[[0, 0, 0, 0], [0, 255, 0, 255]]]
    assert pixels(gl) == [[0, 0, 0, 0]] * 2


def test_alpha_false_clears_to_opaque_black():
    c, gl = canvas(alpha=False)
    fill(gl, 0.2, 0.4, 0.6, 0.5)
    assert c.to_numpy().tolist() == [[[51, 102, 153, 255]] * 2]
    assert pixels(gl) == [[0, 0, 0, 255]] * 2


def test_preserve_drawing_buffer_keeps_it():
    c, gl = canvas(preserveDrawingBuffer=True)
    fill(gl, 0, 0, 1, 1)
    assert c.to_numpy().tolist() == [[[0, 0, 255, 255]] * 2]
    assert pixels(gl) == [[0, 0, 255, 255]] * 2
    assert (gl._fb.depth == round(0.25 * DEPTH_ONE)).all() and (gl._fb.stencil == 3).all()
    assert c.to_numpy().tolist() == [[[0, 0, 255, 255]] * 2]


@pytest.mark.parametrize("present", [
    lambda c: c.to_pil(), lambda c: c._repr_png_(), lambda c: c.toDataURL(),
    lambda c: c.save(io.BytesIO())], ids=["to_pil", "_repr_png_", "toDataURL", "save"])
def test_every_output_presents(present):
    c, gl = canvas()
    fill(gl, 1, 1, 1, 1)
    present(c)
    assert pixels(gl) == [[0, 0, 0, 0]] * 2
    assert c.to_numpy().tolist() == [[[255] * 4] * 2]      # what was presented


def test_premultiplied_alpha_decides_the_png():
    c, gl = canvas()
    fill(gl, 0.5, 0.25, 0, 0.5)                            # premultiplied (255, 128, 0, 128)
    assert c.to_numpy()[0, 0].tolist() == [128, 64, 0, 128]   # stored bytes
    png = Image.open(io.BytesIO(c._repr_png_()))
    assert png.getpixel((0, 0)) == (255, 128, 0, 128)     # round(c * 255 / a)
    straight, gl2 = canvas(premultipliedAlpha=False)
    fill(gl2, 0.5, 0.25, 0, 0.5)
    assert straight.to_numpy()[0, 0].tolist() == [128, 64, 0, 128]
    assert straight.to_pil().getpixel((0, 0)) == (128, 64, 0, 128)   # saved as stored


def test_resize_after_presenting_shows_the_new_buffer():
    c, gl = canvas()
    fill(gl, 1, 0, 0, 1)
    c.to_numpy()
    c.width = 3
    assert c.to_numpy().tolist() == [[[0, 0, 0, 0]] * 3]


def test_antialiased_buffer_presents_resolved():
    c, gl = canvas(w=1, h=1, antialias=True)
    fill(gl, 0, 1, 0, 1)
    assert c.to_numpy().tolist() == [[[0, 255, 0, 255]]]
    assert not gl._fb.color[::4].any() and not gl._fb.color[1::4].any()   # every sample
