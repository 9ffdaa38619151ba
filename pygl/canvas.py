"""Canvas: what an HTMLCanvasElement is to WebGL, plus the ways out of it.

`Canvas(width=300, height=150)` (the HTML default size).  `getContext(type, ...)`
takes "webgl2", "webgl" or "experimental-webgl" and the WebGLContextAttributes as
keyword arguments or as one dict (a line-by-line port of `{antialias: false}`); it
returns the same context on every call with the same type and None for another type,
as browsers do.  Setting width or height reallocates and clears the drawing buffer,
which has the canvas's size unless that exceeds 16384 per side or the memory budget
of pygl/webgl/framebuffer.py (then it is smaller, as WebGL allows; see
gl.drawingBufferWidth/Height).

Output: to_numpy() gives the drawing buffer as it is stored (H x W x 4 uint8, top row
first, multisampled buffers resolved; premultiplied when premultipliedAlpha is true, as
drawn either way; alpha 255 for alpha:false); to_pil(), save(), toDataURL() and
_repr_png_ give the image a browser's toDataURL gives: colors un-premultiplied
(rounded c * 255 / a) when the context has premultipliedAlpha and alpha on, the stored
colors otherwise.

Presentation (WebGL 1.0 §2.2): each of to_numpy(), to_pil(), save(), toDataURL() and
_repr_png_ *presents* the drawing buffer, as a browser composites it at the end of a
frame.  With preserveDrawingBuffer:false (the default) the drawing buffer is then
cleared (color 0 -- alpha 1 with alpha:false --, depth 1, stencil 0), so the next draw,
clear or readPixels sees a cleared buffer, while what the call returned is what was
drawn; until something is drawn again, further calls return that same presented image
(the page keeps showing it).  preserveDrawingBuffer:true keeps the buffer as it is.
"""
import base64
import io

import numpy as np

_CONTEXT_TYPES = {"webgl2": "webgl2", "webgl": "webgl", "experimental-webgl": "webgl"}


def _dimension(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"Canvas.{what} must be an int, got {type(value).__name__}")
    if value < 0:
        raise ValueError(f"Canvas.{what} must be >= 0")
    return int(value)


def unpremultiply(rgba):
    """Straight-alpha copy of premultiplied RGBA8 (rounded c * 255 / a; a = 0 -> 0),
    as browsers un-premultiply the drawing buffer for toDataURL."""
    out = rgba.copy()
    a = rgba[..., 3:4].astype(np.uint32)
    c = rgba[..., :3].astype(np.uint32)
    safe = np.maximum(a, 1)
    straight = np.minimum((c * 255 + safe // 2) // safe, 255)
    out[..., :3] = np.where(a == 0, 0, straight).astype(np.uint8)
    return out


def _clear_drawing_buffer(fb):
    """What a browser does to a preserveDrawingBuffer:false drawing buffer once it is
    presented: color 0 (alpha 1 with alpha:false), depth 1, stencil 0, everything, with
    no mask or scissor."""
    from .webgl.framebuffer import DEPTH_ONE
    fb.color[:] = 0
    if not fb.has_alpha:
        fb.color[3::4] = 255
    if fb.depth is not None:
        fb.depth[:] = DEPTH_ONE
    if fb.stencil is not None:
        fb.stencil[:] = 0
    fb.written(color=True, depth=fb.depth is not None, stencil=fb.stencil is not None)


class Canvas:
    def __init__(self, width=300, height=150):
        self._width = _dimension(width, "width")
        self._height = _dimension(height, "height")
        self._context = None
        self._context_type = None
        self._shown = None               # the presented image and the drawing
        self._shown_version = None       # buffer's version when it was presented

    def __repr__(self):
        return f"<Canvas {self._width}x{self._height}>"

    @property
    def width(self):
        return self._width

    @width.setter
    def width(self, value):
        self._width = _dimension(value, "width")
        self._resized()

    @property
    def height(self):
        return self._height

    @height.setter
    def height(self, value):
        self._height = _dimension(value, "height")
        self._resized()

    @property
    def clientWidth(self):
        """The displayed width in CSS pixels: a canvas that is not laid out on a page
        shows at its own size, so this is width (tutorials compute aspect from it)."""
        return self._width

    @property
    def clientHeight(self):
        return self._height

    def _resized(self):
        self._shown = None               # the new drawing buffer was never presented
        if self._context is not None:
            self._context._resize(self._width, self._height)

    def getContext(self, contextType, attributes=None, **kwargs):
        """The WebGL context of this canvas (see the module docstring)."""
        from .webgl.context import (WebGL2RenderingContext, WebGLRenderingContext,
                                    context_attributes)
        if not isinstance(contextType, str):
            raise TypeError("getContext: contextType must be a str")
        kind = _CONTEXT_TYPES.get(contextType)
        if kind is None:
            return None
        if self._context is not None:
            return self._context if kind == self._context_type else None
        requested = dict(attributes or {}, **kwargs)
        cls = WebGL2RenderingContext if kind == "webgl2" else WebGLRenderingContext
        self._context = cls(self, context_attributes(requested))
        self._context_type = kind
        return self._context

    # -------------------------------------------------------------------- output --
    def to_numpy(self):
        """The presented drawing buffer, H x W x 4 uint8, top row first (multisampled
        buffers resolved; see the module docstring for presentation); transparent black
        before a context exists."""
        return self._present().copy()

    def _present(self):
        """Presents the drawing buffer (module docstring) and returns its image."""
        ctx = self._context
        if ctx is None:
            return np.zeros((self._height, self._width, 4), dtype=np.uint8)
        fb = ctx._fb
        # fb.version: how many times the drawing buffer was written (bumped by
        # DefaultFramebuffer.written and by a resize)
        version = fb.version
        if self._shown is not None and self._shown_version == version:
            return self._shown           # nothing drawn since it was presented
        image = fb.to_numpy()
        if not ctx._attrs["preserveDrawingBuffer"]:
            _clear_drawing_buffer(fb)
        self._shown, self._shown_version = image, fb.version
        return image

    def _display_rgba(self):
        rgba = self._present()
        ctx = self._context
        if ctx is not None:
            attrs = ctx._attrs
            if attrs["alpha"] and attrs["premultipliedAlpha"]:
                rgba = unpremultiply(rgba)
        return rgba

    def to_pil(self):
        """A PIL RGBA image of what the page would show (see toDataURL)."""
        from PIL import Image
        return Image.fromarray(self._display_rgba(), "RGBA")

    def save(self, path):
        """Writes a PNG of to_pil()'s image."""
        self.to_pil().save(path, format="PNG")

    def toDataURL(self, type="image/png"):
        """`canvas.toDataURL()`: the PNG as a data: URL (PNG is the only type here, as
        browsers fall back to PNG for types they do not support)."""
        return "data:image/png;base64," + base64.b64encode(self._repr_png_()).decode()

    def _repr_png_(self):
        buf = io.BytesIO()
        self.save(buf)
        return buf.getvalue()
