"""The default framebuffer (the canvas's drawing buffer), clear and readPixels
(ES 3.0 §4.2.3, §4.3.2; WebGL 1.0 §2.2 and §5.14.12; WebGL 2.0 §3.7.10).

Surfaces are numpy arrays the C core reads and writes in place, origin bottom-left:
RGBA8 color, a D24 depth buffer (uint32 per sample) and an S8 stencil buffer (uint8 per
sample), each only when the context attributes ask for it; antialias:true gives 4
samples per pixel, resolved when pixels are read.  With alpha:false the color buffer
keeps alpha at 255 (clears write 1, draws never write alpha), so reads and blending
see alpha 1 as WebGL 1.0 §2.2 requires.
"""
import numpy as np

from .. import constants as GL
from .._core import ffi, lib
from . import args

MAX_DRAWING_BUFFER_DIM = 16384
# The documented memory budget of a drawing buffer, in samples (2^28: 1 GiB of color
# plus 1 GiB of depth at most).  A larger canvas gets a smaller drawing buffer of the
# same aspect, as WebGL 1.0 §2.2 allows and browsers do; drawingBufferWidth/Height
# report what was allocated.
MAX_DRAWING_BUFFER_SAMPLES = 1 << 28
DEPTH_ONE = (1 << 24) - 1


class DefaultFramebuffer:
    def __init__(self, width, height, attrs):
        self.samples = 4 if attrs["antialias"] else 1
        self.has_alpha = attrs["alpha"]
        self.has_depth = attrs["depth"]
        self.has_stencil = attrs["stencil"]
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
        n = w * h * self.samples
        self.color = np.zeros(n * 4, dtype=np.uint8)
        if not self.has_alpha:
            self.color[3::4] = 255
        self.depth = np.full(n, DEPTH_ONE, dtype=np.uint32) if self.has_depth else None
        self.stencil = np.zeros(n, dtype=np.uint8) if self.has_stencil else None
        # cffi views of the arrays, made once per allocation and kept alive with them
        self._ptrs = {name: ffi.from_buffer("uint8_t[]", a) for name, a in
                      (("color", self.color), ("depth", self.depth),
                       ("stencil", self.stencil)) if a is not None}

    def empty(self):
        return self.width == 0 or self.height == 0

    def fill_surface(self, s, which):
        """Fills a pgl_surface (a cdata struct field) with one of the surfaces, or
        leaves it PGL_FMT_NONE when the buffer does not exist."""
        ptr = self._ptrs.get(which)
        if ptr is None:
            s.format = lib.PGL_FMT_NONE
            return
        s.data = ptr
        s.width, s.height, s.samples = self.width, self.height, self.samples
        s.format = {"color": lib.PGL_FMT_RGBA8, "depth": lib.PGL_FMT_D24,
                    "stencil": lib.PGL_FMT_S8}[which]

    def read_rgba8(self, x, y, w, h, out, row_bytes):
        """Resolved RGBA8 of a rectangle inside the surface into the cdata pointer out,
        bottom row first."""
        s = ffi.new("pgl_surface *")
        self.fill_surface(s, "color")
        lib.pgl_resolve(s, x, y, w, h, out, row_bytes)

    def to_numpy(self):
        """H x W x 4 uint8, top row first (the resolved drawing buffer)."""
        out = np.zeros((self.height, self.width, 4), dtype=np.uint8)
        if not self.empty():
            self.read_rgba8(0, 0, self.width, self.height,
                            ffi.from_buffer("uint8_t[]", out), self.width * 4)
        if not self.has_alpha:
            out[..., 3] = 255
        return out[::-1].copy()


def pack_layout(store, width, height, webgl2):
    """(first byte, row stride, bytes needed) of a width x height RGBA8 readback under
    the pack parameters (ES 3.0 §4.3.2, table 4.9), or None when WebGL 2.0 §5.36 makes
    it INVALID_OPERATION (PACK_SKIP_PIXELS + width > a nonzero PACK_ROW_LENGTH)."""
    row_length = store.get(GL.PACK_ROW_LENGTH, 0) if webgl2 else 0
    skip_px = store.get(GL.PACK_SKIP_PIXELS, 0) if webgl2 else 0
    skip_rows = store.get(GL.PACK_SKIP_ROWS, 0) if webgl2 else 0
    if row_length and skip_px + width > row_length:
        return None
    align = store[GL.PACK_ALIGNMENT]
    stride = -(-(row_length or width) * 4 // align) * align
    first = skip_rows * stride + skip_px * 4
    if width == 0 or height == 0:
        return first, stride, 0
    return first, stride, first + (height - 1) * stride + width * 4


class FramebufferMixin:
    """clear and readPixels on the default framebuffer."""

    def _framebuffer_complete(self):
        """The bound draw/read framebuffer is complete: always for the default one
        (INVALID_FRAMEBUFFER_OPERATION comes with framebuffer objects)."""
        return True

    def _draw_stencil_bits(self):
        return 8 if self._fb.has_stencil else 0

    def clear(self, mask):
        mask = args.uint32(mask)
        if mask & ~(GL.COLOR_BUFFER_BIT | GL.DEPTH_BUFFER_BIT | GL.STENCIL_BUFFER_BIT):
            return self._error(GL.INVALID_VALUE)
        if not self._framebuffer_complete():
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        st, fb = self._state, self._fb
        # ES 3.0 §4.2.3 / §2.17: RASTERIZER_DISCARD discards clears too.
        if fb.empty() or st.caps.get(GL.RASTERIZER_DISCARD):
            return
        c = ffi.new("pgl_clear_args *")
        for i in range(8):
            c.color[i].format = lib.PGL_FMT_NONE
        if mask & GL.COLOR_BUFFER_BIT:
            fb.fill_surface(c.color[0], "color")
            c.color_mask = [int(m) for m in st.color_mask]
            c.color_value = [args.clamp01(v) for v in st.clear_color]
            if not fb.has_alpha:     # the alpha channel of an alpha:false buffer is 1
                c.color_mask[3], c.color_value[3] = 1, 1.0
        c.depth.format = c.stencil.format = lib.PGL_FMT_NONE
        if mask & GL.DEPTH_BUFFER_BIT and st.depth_mask:
            fb.fill_surface(c.depth, "depth")
            c.depth_value = st.clear_depth
        if mask & GL.STENCIL_BUFFER_BIT:
            fb.fill_surface(c.stencil, "stencil")
            c.stencil_value = st.clear_stencil
            c.stencil_write_mask = st.stencil[0].write_mask   # ES 3.0 §4.2.3: front mask
        c.scissor_enable = int(st.caps[GL.SCISSOR_TEST])
        c.scissor = st.scissor
        lib.pgl_clear(c)

    def readPixels(self, x, y, width, height, format, type, pixels, dstOffset=0):
        x, y = args.int32(x), args.int32(y)
        width, height = args.int32(width), args.int32(height)
        format, type = args.uint32(format), args.uint32(type)
        into_pack_buffer = self._webgl2 and isinstance(pixels, (int, np.integer)) and \
            not isinstance(pixels, bool)
        if not into_pack_buffer and pixels is not None and \
                not args.is_buffer_source(pixels):
            raise TypeError("readPixels: pixels must be an ArrayBufferView or None")
        if width < 0 or height < 0:
            return self._error(GL.INVALID_VALUE)
        err = self._read_format_error(format, type)
        if err:
            return self._error(err)
        if into_pack_buffer:
            return self._read_into_pack_buffer(x, y, width, height, args.int64(pixels))
        if pixels is None:
            return self._error(GL.INVALID_VALUE)
        if self._webgl2 and self._buffer_bindings.get(GL.PIXEL_PACK_BUFFER) is not None:
            return self._error(GL.INVALID_OPERATION)    # WebGL 2.0 §3.7.10
        if args.dtype_of(pixels) != np.uint8:            # the view type must match type
            return self._error(GL.INVALID_OPERATION)
        if not self._framebuffer_complete():
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        view, _ = args.view_bytes(pixels, "readPixels", writable=True)
        offset = args.uint32(dstOffset) if self._webgl2 else 0
        if offset > view.size:
            return self._error(GL.INVALID_VALUE)
        layout = pack_layout(self._state.pixel_store, width, height, self._webgl2)
        if layout is None or layout[2] > view.size - offset:
            return self._error(GL.INVALID_OPERATION)
        self._read_into(view, offset + layout[0], layout[1], x, y, width, height)

    def _read_into_pack_buffer(self, x, y, width, height, offset):
        """WebGL 2 readPixels(..., offset) into the PIXEL_PACK_BUFFER."""
        buffer = self._buffer_bindings.get(GL.PIXEL_PACK_BUFFER)
        if buffer is None:
            return self._error(GL.INVALID_OPERATION)
        if offset < 0:
            return self._error(GL.INVALID_VALUE)
        if not self._framebuffer_complete():
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        layout = pack_layout(self._state.pixel_store, width, height, True)
        if layout is None or offset + layout[2] > buffer._data.size:
            return self._error(GL.INVALID_OPERATION)
        self._read_into(buffer._data, offset + layout[0], layout[1], x, y, width, height)
        buffer._max_index_cache.clear()

    def _read_format_error(self, format, type):
        """0, or the error of a format/type pair for the RGBA8 default framebuffer:
        RGBA/UNSIGNED_BYTE and the IMPLEMENTATION_COLOR_READ pair (the same) only."""
        if self._webgl2:
            formats = (GL.RED, GL.RG, GL.RGB, GL.RGBA, GL.RED_INTEGER, GL.RG_INTEGER,
                       GL.RGB_INTEGER, GL.RGBA_INTEGER, GL.ALPHA, GL.LUMINANCE,
                       GL.LUMINANCE_ALPHA)
            types = (GL.UNSIGNED_BYTE, GL.BYTE, GL.UNSIGNED_SHORT, GL.SHORT,
                     GL.UNSIGNED_INT, GL.INT, GL.HALF_FLOAT, GL.FLOAT,
                     GL.UNSIGNED_SHORT_5_6_5, GL.UNSIGNED_SHORT_4_4_4_4,
                     GL.UNSIGNED_SHORT_5_5_5_1, GL.UNSIGNED_INT_2_10_10_10_REV,
                     GL.UNSIGNED_INT_10F_11F_11F_REV, GL.UNSIGNED_INT_5_9_9_9_REV)
        else:
            formats = (GL.ALPHA, GL.RGB, GL.RGBA)
            types = (GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_5_6_5, GL.UNSIGNED_SHORT_4_4_4_4,
                     GL.UNSIGNED_SHORT_5_5_5_1, GL.FLOAT)
        if format not in formats or type not in types:
            return GL.INVALID_ENUM
        if (format, type) != (GL.RGBA, GL.UNSIGNED_BYTE):
            return GL.INVALID_OPERATION
        return 0

    def _read_into(self, view, first, stride, x, y, width, height):
        """Copies the part of the rectangle inside the framebuffer; destination bytes
        for pixels outside it stay untouched (WebGL 1.0 §5.14.12)."""
        fb = self._fb
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
        if x0 >= x1 or y0 >= y1:
            return
        out = ffi.from_buffer("uint8_t[]", view)
        start = first + (y0 - y) * stride + (x0 - x) * 4
        fb.read_rgba8(x0, y0, x1 - x0, y1 - y0, out + start, stride)
