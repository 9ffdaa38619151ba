"""Test support for readback, blit and presentation: framebuffers built straight from
surfaces (pygl/webgl/surfaces.py) that speak the fb_interface (ctx._framebuffer(target)
-> fb), so every format can be read and blitted with known stored values, and a context
whose class has the ReadbackMixin and BlitMixin first.

`bind(gl, read=fb, draw=fb)` makes gl._framebuffer return those framebuffers (None: the
real binding)."""
import numpy as np

import pygl
from pygl import constants as GL
from pygl.webgl import surfaces as S
from pygl.webgl import texture_formats as F
from pygl.webgl.blit import BlitMixin
from pygl.webgl.readback import ReadbackMixin

_classes = {}


def fmt(internalformat):
    return F.TABLE_2[internalformat][0]


class FakeFramebuffer:
    """A framebuffer object of color surfaces (draw buffer i = colors[i]; the read
    buffer is colors[read_index] or NONE when read_index is None), depth and stencil."""
    is_default = False

    def __init__(self, width, height, colors=(), depth=0, stencil=False, samples=1,
                 read_index=0, status=GL.FRAMEBUFFER_COMPLETE):
        self.width, self.height, self.samples = width, height, samples
        self.formats = [None if c is None else fmt(c) for c in colors]
        self.colors = [None if f is None else S.color_surface(f, width, height, samples)
                       for f in self.formats]
        self._depth_bits = depth
        self.depth = S.depth_surface(depth, width, height, samples) if depth else None
        self.stencil = S.stencil_surface(width, height, samples) if stencil else None
        self.read_index = read_index
        self._status = status
        self.writes = []

    def status(self):
        return self._status

    def read_surface(self):
        return None if self.read_index is None else self.colors[self.read_index]

    def read_format(self):
        return None if self.read_index is None else self.formats[self.read_index]

    def draw_surface(self, i):
        return self.colors[i] if i < len(self.colors) else None

    def draw_format(self, i):
        return self.formats[i] if i < len(self.formats) else None

    def depth_surface(self):
        return self.depth

    def stencil_surface(self):
        return self.stencil

    def depth_bits(self):
        return self._depth_bits

    def stencil_bits(self):
        return 8 if self.stencil is not None else 0

    def written(self, color=True, depth=False, stencil=False):
        self.writes.append((color, depth, stencil))

    # test helpers: the storage elements as (height, width, samples, 4)
    def color(self, i=0):
        c = self.colors[i]
        return c.data.reshape(self.height, self.width, self.samples, 4)


def _with_mixins(cls):
    if issubclass(cls, ReadbackMixin):
        return cls
    if cls not in _classes:
        _classes[cls] = type(cls.__name__, (ReadbackMixin, BlitMixin, cls), {})
    return _classes[cls]


def make(kind="webgl2", w=4, h=3, **attrs):
    """A context of a w x h canvas (antialias off unless asked) with the mixins."""
    attrs.setdefault("antialias", False)
    gl = pygl.Canvas(w, h).getContext(kind, **attrs)
    gl.__class__ = _with_mixins(type(gl))
    return gl


def bind(gl, read=None, draw=None):
    """gl._framebuffer returns `read` / `draw` (None: what it returns without this)."""
    native = type(gl)._framebuffer

    def framebuffer(target):
        chosen = read if target == GL.READ_FRAMEBUFFER else draw
        return chosen if chosen is not None else native(gl, target)
    gl._framebuffer = framebuffer


def read(gl, x, y, w, h, format=GL.RGBA, type=GL.UNSIGNED_BYTE, dtype=np.uint8, fill=0):
    """readPixels into a fresh array (PACK_ALIGNMENT 1 assumed by the caller or 4-byte
    pixels), returned with the GL error."""
    n = F.pixel_bytes(format, type)[0] * w * h // np.dtype(dtype).itemsize
    out = np.full(max(n, 1), fill, dtype=dtype)
    gl.readPixels(x, y, w, h, format, type, out)
    return out, gl.getError()
