"""The default framebuffer (the canvas's drawing buffer), clear and clearBuffer* on
any framebuffer, and readPixels (ES 3.0 §4.2.3, §4.3.2; WebGL 1.0 §2.2 and §5.14.12;
WebGL 2.0 §3.7.10, §5.10).

The drawing buffer is made of surfaces (surfaces.py), origin bottom-left: an RGBA8
color surface (RGB8 with alpha:false: the absent alpha stays 1, so reads and blending
see alpha 1 as WebGL 1.0 §2.2 requires), a D24 depth surface and an S8 stencil surface,
each only when the context attributes ask for it; antialias:true gives 4 samples per
pixel, resolved when pixels are read.  It answers the same framebuffer interface as a
WebGLFramebuffer (framebuffer_objects.py), so clears and draws take whichever is bound.
"""
import numpy as np

from .. import constants as GL
from .._core import ffi, lib
from . import args
from . import surfaces as S
from . import texture_formats as F
from .renderbuffers import STENCIL_INDEX8_FORMAT, channel_bits, component_class

MAX_DRAWING_BUFFER_DIM = 16384
# The documented memory budget of a drawing buffer, in samples (2^28: 1 GiB of color
# plus 1 GiB of depth at most).  A larger canvas gets a smaller drawing buffer of the
# same aspect, as WebGL 1.0 §2.2 allows and browsers do; drawingBufferWidth/Height
# report what was allocated.
MAX_DRAWING_BUFFER_SAMPLES = 1 << 28
DEPTH_ONE = (1 << 24) - 1
MAX_DRAW_BUFFERS = 8


class DefaultFramebuffer:
    is_default = True

    def __init__(self, width, height, attrs):
        self.samples = 4 if attrs["antialias"] else 1
        self.version = 0             # writes so far (see written)
        self.has_alpha = attrs["alpha"]
        self.has_depth = attrs["depth"]
        self.has_stencil = attrs["stencil"]
        self.color_format = F.TABLE_2[GL.RGBA8 if self.has_alpha else GL.RGB8][0]
        # depth and stencil together are one DEPTH24_STENCIL8 image (what the queries of
        # either attachment describe), as the reference's drawing buffer allocates it
        ds = F.TABLE_2[GL.DEPTH24_STENCIL8][0] if self.has_depth and self.has_stencil \
            else None
        self.depth_format = ds or (F.TABLE_2[GL.DEPTH_COMPONENT24][0] if self.has_depth
                                   else None)
        self.stencil_format = ds or (STENCIL_INDEX8_FORMAT if self.has_stencil else None)
        self._draw_buffers = [GL.BACK] + [GL.NONE] * (MAX_DRAW_BUFFERS - 1)
        self._read_buffer = GL.BACK
        self.resize(width, height)

    def resize(self, width, height):
        """Reallocates and clears every surface (HTML canvas: setting width or height
        resets the drawing buffer to transparent black, depth 1, stencil 0)."""
        w = min(max(int(width), 0), MAX_DRAWING_BUFFER_DIM)
        h = min(max(int(height), 0), MAX_DRAWING_BUFFER_DIM)
        if w * h * self.samples > MAX_DRAWING_BUFFER_SAMPLES:
            scale = (MAX_DRAWING_BUFFER_SAMPLES / (w * h * self.samples)) ** 0.5
            w, h = max(int(w * scale), 1), max(int(h * scale), 1)
        self.width, self.height = w, h
        n = self.samples
        self._color = S.color_surface(self.color_format, w, h, n)
        self._depth = S.depth_surface(24, w, h, n) if self.has_depth else None
        self._stencil = S.stencil_surface(w, h, n) if self.has_stencil else None
        self.version += 1

    # the arrays themselves (bottom row first, samples of a pixel adjacent)
    color = property(lambda self: self._color.data)
    depth = property(lambda self: None if self._depth is None else self._depth.data)
    stencil = property(lambda self: None if self._stencil is None else self._stencil.data)

    def empty(self):
        return self.width == 0 or self.height == 0

    # ------------------------------------------- the framebuffer interface --
    def status(self):
        return GL.FRAMEBUFFER_COMPLETE

    def layout_key(self):
        """What a draw's cached setup (draw.py DrawSetup) depends on here: the surfaces
        (resize replaces them) and the draw buffers; the formats are fixed."""
        return (self._color, self._depth, self._stencil, tuple(self._draw_buffers))

    def read_surface(self):
        return self._color if self._read_buffer == GL.BACK else None

    def read_format(self):
        return self.color_format if self._read_buffer == GL.BACK else None

    def draw_surface(self, i):
        return self._color if i < MAX_DRAW_BUFFERS and self._draw_buffers[i] == GL.BACK \
            else None

    def draw_format(self, i):
        return self.color_format if self.draw_surface(i) is not None else None

    def depth_surface(self):
        return self._depth

    def stencil_surface(self):
        return self._stencil

    def depth_bits(self):
        return 24 if self.has_depth else 0

    def stencil_bits(self):
        return 8 if self.has_stencil else 0

    def color_bits(self):
        return channel_bits(self.color_format)[:4]

    def written(self, color=True, depth=False, stencil=False):
        """Counts writes: the canvas presents (and with preserveDrawingBuffer:false
        clears) only a buffer drawn into since it was last presented."""
        self.version += 1

    def to_numpy(self):
        """H x W x 4 uint8, top row first (the resolved drawing buffer)."""
        if self.empty():
            return np.zeros((self.height, self.width, 4), dtype=np.uint8)
        out = self._color.resolve(0, 0, self.width, self.height)
        if not self.has_alpha:
            out[..., 3] = 255
        return out[::-1].copy()


class FramebufferMixin:
    """clear on the bound draw framebuffer (readback.py reads it)."""

    def _framebuffer_complete(self, target=GL.READ_FRAMEBUFFER):
        """The framebuffer bound to target is complete.  The default target is the read
        binding: the callers that pass none are the readers (readPixels,
        copyTexImage); draws and clears pass DRAW_FRAMEBUFFER."""
        return self._framebuffer(target).status() == GL.FRAMEBUFFER_COMPLETE

    def _draw_stencil_bits(self):
        return self._framebuffer(GL.DRAW_FRAMEBUFFER).stencil_bits()

    def clear(self, mask):
        mask = args.uint32(mask)
        if mask & ~(GL.COLOR_BUFFER_BIT | GL.DEPTH_BUFFER_BIT | GL.STENCIL_BUFFER_BIT):
            return self._error(GL.INVALID_VALUE)
        fb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        color = []
        if mask & GL.COLOR_BUFFER_BIT:
            color = [i for i in range(MAX_DRAW_BUFFERS) if fb.draw_format(i) is not None]
            # WebGL 2.0 §5.10 (Invalid Clears): no clear() of an integer buffer
            if any(component_class(fb.draw_format(i)) != "float" for i in color):
                return self._error(GL.INVALID_OPERATION)
        st = self._state
        # ES 3.0 §4.2.3 / §2.17: RASTERIZER_DISCARD discards clears too.
        if fb.empty() or st.caps.get(GL.RASTERIZER_DISCARD):
            return
        depth = st.clear_depth if mask & GL.DEPTH_BUFFER_BIT else None
        stencil = st.clear_stencil if mask & GL.STENCIL_BUFFER_BIT else None
        self._clear_fb(fb, color, "f", st.clear_color, depth, stencil)

    def _clear_fb(self, fb, draw_buffers, kind, value, depth, stencil):
        """Clears the draw buffers (value of clear type kind: "f", "i", "u"), the depth
        buffer to depth and the stencil buffer to stencil (None: not cleared), with the
        masks and scissor of ES 3.0 §4.2.3; then tells fb what was written."""
        st = self._state
        depth = depth if st.depth_mask and fb.depth_surface() is not None else None
        stencil = stencil if fb.stencil_surface() is not None else None
        calls = [(fb.draw_surface(i), fb.draw_format(i)) for i in draw_buffers] or \
            [(None, None)]
        for n, (surface, fmt) in enumerate(calls):
            c = ffi.new("pgl_clear_args *")
            for k in range(lib.PGL_MAX_DRAW_BUFFERS):
                c.color[k].format = lib.PGL_FMT_NONE
            c.depth.format = c.stencil.format = lib.PGL_FMT_NONE
            c.scissor_enable = int(st.caps[GL.SCISSOR_TEST])
            c.scissor = st.scissor
            if surface is not None:
                surface.fill(c.color[0])
                # a channel the format lacks keeps its table 3.24 value
                c.color_mask = [int(m and not surface.absent >> k & 1)
                                for k, m in enumerate(st.color_mask)]
                if kind == "f":
                    c.color_value = [args.clamp01(v) if _fixed_point(fmt) else v
                                     for v in value]
                else:
                    c.color_bits = [int(v) & 0xFFFFFFFF for v in value]
            if n == 0 and depth is not None:
                fb.depth_surface().fill(c.depth)
                c.depth_value = args.clamp01(depth)
            if n == 0 and stencil is not None:
                fb.stencil_surface().fill(c.stencil)
                c.stencil_value = stencil
                c.stencil_write_mask = st.stencil[0].write_mask   # ES 3.0 §4.2.3: front
            lib.pgl_clear(c)
        fb.written(color=bool(draw_buffers), depth=depth is not None,
                   stencil=stencil is not None)


def _fixed_point(fmt):
    """A normalized fixed-point format, whose clear color is clamped to [0, 1] (ES 3.0
    §4.2.3); float formats take it as given."""
    return fmt.kind in ("unorm", "srgb")


# ES 3.0 §4.2.3: the buffers each ClearBuffer{f,i,ui}v accepts, and the component
# class of the color buffer it may clear (WebGL 2.0 §5.10)
_CLEAR_BUFFERS = {"f": (GL.COLOR, GL.DEPTH), "i": (GL.COLOR, GL.STENCIL), "u": (GL.COLOR,)}
_CLEAR_CLASS = {"f": "float", "i": "int", "u": "uint"}


class Framebuffer2Mixin:
    """WebGL 2 only: clearBuffer*."""

    def clearBufferfv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("f", buffer, drawbuffer, values, srcOffset)

    def clearBufferiv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("i", buffer, drawbuffer, values, srcOffset)

    def clearBufferuiv(self, buffer, drawbuffer, values, srcOffset=0):
        self._clear_buffer("u", buffer, drawbuffer, values, srcOffset)

    def _clear_buffer(self, kind, buffer, drawbuffer, values, src_offset):
        """ES 3.0 §4.2.3 ClearBuffer{if ui}v with the type rule of
        WebGL 2.0 §5.10 (Invalid Clears)."""
        buffer, drawbuffer = args.uint32(buffer), args.int32(drawbuffer)
        src_offset = args.uint32(src_offset)
        v = args.number_list(values, "clearBuffer")
        if buffer not in _CLEAR_BUFFERS[kind]:
            return self._error(GL.INVALID_ENUM)
        if buffer == GL.COLOR:
            if not 0 <= drawbuffer < MAX_DRAW_BUFFERS:
                return self._error(GL.INVALID_VALUE)
        elif drawbuffer != 0:
            return self._error(GL.INVALID_VALUE)
        need = 4 if buffer == GL.COLOR else 1
        if v.size < need or src_offset > v.size - need:
            return self._error(GL.INVALID_VALUE)
        v = v[src_offset:src_offset + need]
        v = {"f": lambda a: a.astype(np.float32), "i": args.js_to_int32,
             "u": args.js_to_uint32}[kind](v)
        fb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        if buffer == GL.COLOR:
            fmt = fb.draw_format(drawbuffer)
            if fmt is None:
                return                      # draw buffer NONE or nothing attached
            if component_class(fmt) != _CLEAR_CLASS[kind]:
                return self._error(GL.INVALID_OPERATION)
        if fb.empty() or self._state.caps.get(GL.RASTERIZER_DISCARD):
            return
        if buffer == GL.COLOR:
            self._clear_fb(fb, [drawbuffer], kind, [x.item() for x in v], None, None)
        elif buffer == GL.DEPTH:
            self._clear_fb(fb, [], kind, None, float(v[0]), None)
        else:
            self._clear_fb(fb, [], kind, None, None, int(v[0]))

    def clearBufferfi(self, buffer, drawbuffer, depth, stencil):
        buffer, drawbuffer = args.uint32(buffer), args.int32(drawbuffer)
        depth, stencil = args.float32(depth), args.int32(stencil)
        if buffer != GL.DEPTH_STENCIL:
            return self._error(GL.INVALID_ENUM)
        if drawbuffer != 0:
            return self._error(GL.INVALID_VALUE)
        fb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        if fb.empty() or self._state.caps.get(GL.RASTERIZER_DISCARD):
            return
        self._clear_fb(fb, [], "f", None, depth, stencil)
