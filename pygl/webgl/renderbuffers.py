"""Renderbuffers (ES 3.0 §4.4.2.1, §6.1.14-6.1.15; WebGL 1.0 §5.14.7; WebGL 2.0 §3.7.5):
objects, storage, the multisample sample counts and the parameter queries.

A renderbuffer owns its surfaces (surfaces.py): one color surface, or a depth and/or a
stencil surface (DEPTH24_STENCIL8 has both, as two arrays).  Storage starts as ES and
WebGL require it: color 0 (absent channels at G, B = 0, A = 1), depth 1.0, stencil 0.
DEVIATION: WebGL asks for renderbuffers "initialized to 0"; browsers clear depth to
1.0 as this does (it is what a first draw with LESS expects).

Sample counts: renderbufferStorageMultisample allocates the smallest supported count
at least the one asked for (ES 3.0 §4.4.2.1), from SAMPLE_COUNTS; samples 0 is single
sampled.  Integer formats cannot be multisampled in ES 3.0 (§4.4.2.1: samples > 0 is
INVALID_OPERATION; §6.1.15: they report no sample counts), as Mesa does on ES 3.0.

Memory: the surfaces of one context's live renderbuffers are limited to
MAX_RENDERBUFFER_BYTES; a storage call past it records OUT_OF_MEMORY and changes
nothing.
"""
import weakref

import numpy as np

from .. import constants as GL
from . import args
from . import surfaces as S
from . import texture_formats as F
from .objects import WebGLObject

MAX_RENDERBUFFER_SIZE = 16384
MAX_RENDERBUFFER_BYTES = 1 << 30
SAMPLE_COUNTS = (2, 4, 8, 16)           # supported counts beyond single sampling
MAX_SAMPLES = 16

STENCIL_INDEX8_FORMAT = F.Format("STENCIL_INDEX8", "S", F.UINT32, "stencil", (8,))
_DEPTH24_STENCIL8 = F.TABLE_2[GL.DEPTH24_STENCIL8][0]


def _color(name):
    return F.TABLE_2[getattr(GL, name)][0]


# internalformat -> Format (texture_formats), per version.  ES 3.0 table 3.13's
# color-renderable sized formats, the depth and stencil formats of table 3.14.
RENDERBUFFER_FORMATS_1 = {
    GL.RGBA4: _color("RGBA4"), GL.RGB565: _color("RGB565"), GL.RGB5_A1: _color("RGB5_A1"),
    GL.DEPTH_COMPONENT16: F.TABLE_2[GL.DEPTH_COMPONENT16][0],
    GL.STENCIL_INDEX8: STENCIL_INDEX8_FORMAT,
    # WebGL 1.0 §6.6: 24 depth + 8 stencil bits; WebGL 2 takes it too.  It stays the
    # RENDERBUFFER_INTERNAL_FORMAT (browsers differ: Chromium keeps it, Firefox
    # reports DEPTH24_STENCIL8)
    GL.DEPTH_STENCIL: _DEPTH24_STENCIL8,
}
RENDERBUFFER_FORMATS_2 = dict(RENDERBUFFER_FORMATS_1)
RENDERBUFFER_FORMATS_2.update({
    getattr(GL, n): _color(n) for n in (
        "R8", "RG8", "RGB8", "RGBA8", "RGB10_A2", "RGB10_A2UI", "SRGB8_ALPHA8",
        "R8I", "R8UI", "R16I", "R16UI", "R32I", "R32UI", "RG8I", "RG8UI", "RG16I",
        "RG16UI", "RG32I", "RG32UI", "RGBA8I", "RGBA8UI", "RGBA16I", "RGBA16UI",
        "RGBA32I", "RGBA32UI")})
RENDERBUFFER_FORMATS_2.update({
    GL.DEPTH_COMPONENT24: F.TABLE_2[GL.DEPTH_COMPONENT24][0],
    GL.DEPTH_COMPONENT32F: F.TABLE_2[GL.DEPTH_COMPONENT32F][0],
    GL.DEPTH24_STENCIL8: _DEPTH24_STENCIL8,
    GL.DEPTH32F_STENCIL8: F.TABLE_2[GL.DEPTH32F_STENCIL8][0],
})
# Color-renderable only with an extension (EXT_color_buffer_float in WebGL 2,
# EXT_color_buffer_half_float / WEBGL_color_buffer_float in WebGL 1).
FLOAT_FORMATS_2 = {getattr(GL, n): _color(n) for n in (
    "R16F", "RG16F", "RGBA16F", "R32F", "RG32F", "RGBA32F", "R11F_G11F_B10F")}
HALF_FLOAT_FORMATS_2 = {getattr(GL, n): _color(n) for n in ("R16F", "RG16F", "RGBA16F",
                                                            "RGB16F")}
FLOAT_FORMATS_1 = {
    "EXT_color_buffer_half_float": {GL.RGBA16F: _color("RGBA16F"),
                                    GL.RGB16F: _color("RGB16F")},
    "WEBGL_color_buffer_float": {GL.RGBA32F: _color("RGBA32F")},
}


def depth_bits(fmt):
    """Depth bits of a Format: 16, 24, 32 (32F) or 0."""
    return fmt.bits[0] if fmt is not None and fmt.kind == "depth" else 0


def stencil_bits(fmt):
    return 8 if fmt is not None and fmt.base in ("DS", "S") else 0


def is_color(fmt):
    return fmt.kind not in ("depth", "stencil")


def component_class(fmt):
    """"int", "uint" or "float": what a fragment output / clearBuffer* call must match
    (WebGL 2.0 §5.21: normalized and float formats are "float")."""
    return {"int": "int", "uint": "uint"}.get(fmt.kind, "float")


def integer_format(fmt):
    return fmt.kind in ("int", "uint")


def channel_bits(fmt):
    """(red, green, blue, alpha, depth, stencil) bits of a Format (ES 3.0 table 3.13,
    3.14; 0 for a channel it does not have)."""
    d, s = depth_bits(fmt), stencil_bits(fmt)
    if not is_color(fmt):
        return (0, 0, 0, 0, d, s)
    have = S._BASE_CHANNELS[fmt.base]
    if fmt.kind in ("int", "uint"):
        bits = S._int_bits(fmt)
    elif fmt.kind == "float":
        bits = {"16": (16,) * 4, "32": (32,) * 4, "11_11_10": (11, 11, 10, 0),
                "9e5": (9, 9, 9, 0)}[fmt.bits]
    elif fmt.bits:
        bits = tuple(fmt.bits)
    else:
        bits = (8, 8, 8, 8)
    return tuple(b if ch in have else 0 for b, ch in zip(bits, S.CHANNELS)) + (0, 0)


def allocated_samples(samples):
    """The sample count renderbufferStorageMultisample allocates for a request."""
    if samples == 0:
        return 0
    return next(n for n in SAMPLE_COUNTS if n >= samples)


class WebGLRenderbuffer(WebGLObject):
    __slots__ = ("_internalformat", "_fmt", "_width", "_height", "_samples", "_color",
                 "_depth", "_stencil", "_bound_once")

    def __init__(self, ctx):
        super().__init__(ctx)
        self._internalformat = GL.RGBA4       # ES 3.0 table 6.16 initial value
        self._fmt = None                     # Format once storage is given
        self._width = self._height = 0
        self._samples = 0                    # RENDERBUFFER_SAMPLES: 0 single-sampled
        self._color = self._depth = self._stencil = None
        self._bound_once = False

    def _surfaces(self):
        return (self._color, self._depth, self._stencil)

    def _allocate(self, internalformat, fmt, width, height, samples):
        n = max(samples, 1)
        self._color = S.color_surface(fmt, width, height, n) if is_color(fmt) else None
        bits = depth_bits(fmt)
        self._depth = S.depth_surface(bits, width, height, n) if bits else None
        self._stencil = S.stencil_surface(width, height, n) if stencil_bits(fmt) else None
        self._internalformat, self._fmt = internalformat, fmt
        self._width, self._height, self._samples = width, height, samples


def _storage_bytes(fmt, width, height, samples):
    """Bytes the surfaces of one storage take (before allocating them)."""
    per = (16 if fmt.storage != F.UNORM8 else 4) if is_color(fmt) else \
        (4 if depth_bits(fmt) else 0) + stencil_bits(fmt) // 8
    return width * height * max(samples, 1) * per


class RenderbufferMixin:
    """Renderbuffer objects and renderbufferStorage (WebGL 1 and 2)."""

    def _init_renderbuffers(self):
        self._renderbuffer = None
        self._renderbuffers = weakref.WeakSet()     # live renderbuffers: the budget

    def _renderbuffer_formats(self):
        """internalformat -> Format of what renderbufferStorage accepts now."""
        if self._webgl2:
            formats = dict(RENDERBUFFER_FORMATS_2)
            if self._ext_on("EXT_color_buffer_float"):
                formats.update(FLOAT_FORMATS_2)
            if self._ext_on("EXT_color_buffer_half_float"):
                formats.update(HALF_FLOAT_FORMATS_2)
            return formats
        formats = dict(RENDERBUFFER_FORMATS_1)
        for ext, more in FLOAT_FORMATS_1.items():
            if self._ext_on(ext):
                formats.update(more)
        return formats

    def _ext_on(self, name):
        """Whether extension `name` is enabled (extensions.py's _extension_enabled when
        the context has it; until then no color-buffer extension is)."""
        enabled = getattr(self, "_extension_enabled", None)
        return bool(enabled(name)) if enabled is not None else False

    def createRenderbuffer(self):
        rb = WebGLRenderbuffer(self)
        self._renderbuffers.add(rb)
        return rb

    def isRenderbuffer(self, renderbuffer):
        rb = args.obj(renderbuffer, WebGLRenderbuffer, "isRenderbuffer")
        return rb is not None and self._owns(rb) and not rb._deleted and rb._bound_once

    def bindRenderbuffer(self, target, renderbuffer):
        target = args.uint32(target)
        rb = args.obj(renderbuffer, WebGLRenderbuffer, "bindRenderbuffer")
        if target != GL.RENDERBUFFER:
            return self._error(GL.INVALID_ENUM)
        if rb is not None:
            if not self._check_bindable(rb):
                return
            rb._bound_once = True
        self._renderbuffer = rb

    def deleteRenderbuffer(self, renderbuffer):
        rb = args.obj(renderbuffer, WebGLRenderbuffer, "deleteRenderbuffer")
        if rb is None or not self._check_owned(rb) or rb._deleted:
            return
        rb._deleted = True
        if self._renderbuffer is rb:
            self._renderbuffer = None
        self._detach_from_bound_framebuffers(rb)

    def renderbufferStorage(self, target, internalformat, width, height):
        self._renderbuffer_storage(target, 0, internalformat, width, height, False)

    def _renderbuffer_storage(self, target, samples, internalformat, width, height,
                              multisample):
        target, internalformat = args.uint32(target), args.uint32(internalformat)
        samples, width, height = args.int32(samples), args.int32(width), args.int32(height)
        # error order as Mesa's renderbuffer_storage: target, format, size, samples,
        # then the binding
        if target != GL.RENDERBUFFER:
            return self._error(GL.INVALID_ENUM)
        fmt = self._renderbuffer_formats().get(internalformat)
        if fmt is None:
            return self._error(GL.INVALID_ENUM)
        if not (0 <= width <= MAX_RENDERBUFFER_SIZE and 0 <= height <= MAX_RENDERBUFFER_SIZE):
            return self._error(GL.INVALID_VALUE)
        if multisample:
            if samples < 0:
                return self._error(GL.INVALID_VALUE)
            # ES 3.0 §4.4.2.1: integer formats take no samples; more than the format's
            # maximum (getInternalformatParameter SAMPLES) is INVALID_OPERATION
            if samples > (0 if integer_format(fmt) else MAX_SAMPLES):
                return self._error(GL.INVALID_OPERATION)
        rb = self._renderbuffer
        if rb is None:
            return self._error(GL.INVALID_OPERATION)
        samples = allocated_samples(samples)
        used = sum(S.surface_bytes(r._surfaces()) for r in self._renderbuffers if r is not rb)
        if used + _storage_bytes(fmt, width, height, samples) > MAX_RENDERBUFFER_BYTES:
            return self._error(GL.OUT_OF_MEMORY)
        rb._allocate(internalformat, fmt, width, height, samples)

    def getRenderbufferParameter(self, target, pname):
        target, pname = args.uint32(target), args.uint32(pname)
        if target != GL.RENDERBUFFER:
            return self._error(GL.INVALID_ENUM)
        rb = self._renderbuffer
        if rb is None:
            return self._error(GL.INVALID_OPERATION)
        if pname == GL.RENDERBUFFER_WIDTH:
            return rb._width
        if pname == GL.RENDERBUFFER_HEIGHT:
            return rb._height
        if pname == GL.RENDERBUFFER_INTERNAL_FORMAT:
            return rb._internalformat
        if pname == GL.RENDERBUFFER_SAMPLES and self._webgl2:
            return rb._samples
        sizes = (GL.RENDERBUFFER_RED_SIZE, GL.RENDERBUFFER_GREEN_SIZE,
                 GL.RENDERBUFFER_BLUE_SIZE, GL.RENDERBUFFER_ALPHA_SIZE,
                 GL.RENDERBUFFER_DEPTH_SIZE, GL.RENDERBUFFER_STENCIL_SIZE)
        if pname in sizes:
            if rb._fmt is None:
                return 0
            return channel_bits(rb._fmt)[sizes.index(pname)]
        return self._error(GL.INVALID_ENUM)


class Renderbuffer2Mixin:
    """WebGL 2 only: multisampled storage and getInternalformatParameter."""

    def renderbufferStorageMultisample(self, target, samples, internalformat, width,
                                       height):
        self._renderbuffer_storage(target, samples, internalformat, width, height, True)

    def getInternalformatParameter(self, target, internalformat, pname):
        """ES 3.0 §6.1.15 / WebGL 2.0 §3.7.5: the sample counts a renderable format
        supports, highest first (an empty Int32Array for the integer formats)."""
        target, internalformat = args.uint32(target), args.uint32(internalformat)
        pname = args.uint32(pname)
        if target != GL.RENDERBUFFER:
            return self._error(GL.INVALID_ENUM)
        fmt = self._renderbuffer_formats().get(internalformat)
        if fmt is None or internalformat == GL.DEPTH_STENCIL:
            return self._error(GL.INVALID_ENUM)
        if pname != GL.SAMPLES:
            return self._error(GL.INVALID_ENUM)
        counts = () if integer_format(fmt) else tuple(reversed(SAMPLE_COUNTS))
        return np.array(counts, dtype=np.int32)
