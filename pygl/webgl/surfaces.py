"""Render surfaces: the images the pipeline draws into and reads back (a pgl_surface of
csrc/pgl_api.h over a numpy array), and how each internal format is stored in one.

A color surface's storage is the texture texel class of its format (texture_formats:
UNORM8 -> PGL_FMT_RGBA8, FLOAT32 -> PGL_FMT_RGBA32F, INT32/UINT32 -> PGL_FMT_RGBA32I/UI),
so a single-sampled texture image is a surface without a copy: the surface's array is
a view of the texture's texels (same layout: rows bottom-up, 4 channels).  Depth is a
uint32 per sample (D16, D24 or the float bits of D32F) and stencil a uint8 per sample,
each its own array even for the combined formats.
"""
import numpy as np

from .._core import ffi, lib
from . import texture_formats as F

CHANNELS = "RGBA"
# the channels each base format has (ES 3.0 table 3.24); the others are `absent`
_BASE_CHANNELS = {"R": "R", "RG": "RG", "RGB": "RGB", "RGBA": "RGBA", "L": "RGB",
                  "A": "A", "LA": "RGBA"}
_STORAGE = {F.UNORM8: (lib.PGL_FMT_RGBA8, np.uint8), F.FLOAT32: (lib.PGL_FMT_RGBA32F, np.float32),
            F.INT32: (lib.PGL_FMT_RGBA32I, np.int32), F.UINT32: (lib.PGL_FMT_RGBA32UI, np.uint32)}
COLOR_FORMATS = frozenset(f for f, _ in _STORAGE.values())
DEPTH_FORMATS = {16: lib.PGL_FMT_D16, 24: lib.PGL_FMT_D24, 32: lib.PGL_FMT_D32F}


def _int_bits(fmt):
    """Bits per channel of an integer format, from its name (R8I, RGBA16UI, RGB10_A2UI)."""
    if fmt.name == "RGB10_A2UI":
        return (10, 10, 10, 2)
    n = int("".join(ch for ch in fmt.name if ch.isdigit()))
    return (n,) * 4


def color_layout(fmt):
    """(pgl_format, encoding, bits, absent) of a color Format (texture_formats)."""
    have = _BASE_CHANNELS[fmt.base]
    absent = sum(1 << c for c, ch in enumerate(CHANNELS) if ch not in have)
    storage = _STORAGE[fmt.storage][0]
    if fmt.storage in (F.INT32, F.UINT32):
        return storage, lib.PGL_ENC_INT, _int_bits(fmt), absent
    if fmt.kind == "srgb":
        return storage, lib.PGL_ENC_SRGB, (8, 8, 8, 8), absent
    if fmt.kind == "float":
        bits = {"16": (16,) * 4, "32": (32,) * 4, "11_11_10": (11, 11, 10, 0)}[fmt.bits]
        return storage, lib.PGL_ENC_FLOAT, bits, absent
    if fmt.bits:   # packed unorm: RGBA4, RGB5_A1, RGB565 (RGBA8 storage), RGB10_A2
        return storage, lib.PGL_ENC_UNORM, tuple(fmt.bits), absent
    return storage, lib.PGL_ENC_DEFAULT, (0, 0, 0, 0), absent


class Surface:
    """One render image: width x height pixels of `samples` samples, elements of the
    pgl_format `format` in `data` (a flat numpy array or a view of a texture's texels,
    which the surface then writes in place)."""
    __slots__ = ("width", "height", "samples", "format", "encoding", "bits", "absent",
                 "data", "_ptr")

    def __init__(self, width, height, samples, format, data, encoding=0, bits=(0,) * 4,
                 absent=0):
        self.width, self.height, self.samples = width, height, samples
        self.format, self.encoding, self.bits, self.absent = format, encoding, bits, absent
        self.data = data
        self._ptr = ffi.from_buffer("uint8_t[]", data) if data.size else None

    def fill(self, s):
        """Fills the cdata pgl_surface s (a struct field) to describe this surface."""
        if self._ptr is None:
            s.format = lib.PGL_FMT_NONE
            return
        s.data, s.width, s.height, s.samples = self._ptr, self.width, self.height, \
            self.samples
        s.format, s.encoding, s.bits, s.absent = self.format, self.encoding, \
            list(self.bits), self.absent

    def resolve(self, x, y, w, h):
        """The resolved elements of [x, x+w) x [y, y+h) (inside the surface), bottom row
        first: (h, w, 4) of the storage dtype for color, (h, w) for depth/stencil."""
        shape = (h, w, 4) if self.format in COLOR_FORMATS else (h, w)
        out = np.zeros(shape, dtype=self.data.dtype)
        s = ffi.new("pgl_surface *")
        self.fill(s)
        lib.pgl_resolve(s, x, y, w, h, ffi.from_buffer("uint8_t[]", out, require_writable=True),
                        out.strides[0] if h else 0)
        return out


def color_surface(fmt, width, height, samples):
    """A new color surface of Format fmt, cleared to 0 with the absent channels at their
    ES 3.0 table 3.24 values (G, B = 0, A = 1)."""
    storage, encoding, bits, absent = color_layout(fmt)
    dtype = _STORAGE[fmt.storage][1]
    data = np.zeros((height * width * samples, 4), dtype=dtype)
    if absent & 8:
        data[:, 3] = 255 if dtype == np.uint8 else 1
    return Surface(width, height, samples, storage, data.reshape(-1), encoding, bits, absent)


def texture_surface(img, layer):
    """The color surface over layer `layer` (a cube face, a 3D slice or an array layer)
    of a TextureImage: a view of its texels, written in place."""
    storage, encoding, bits, absent = color_layout(img.fmt)
    return Surface(img.width, img.height, 1, storage, img.data[layer].reshape(-1), encoding,
                   bits, absent)


def depth_surface(bits, width, height, samples):
    """A depth surface of 16, 24 or 32 (float) bits, cleared to 1.0."""
    one = np.float32(1.0).view(np.uint32) if bits == 32 else (1 << bits) - 1
    return Surface(width, height, samples, DEPTH_FORMATS[bits],
                   np.full(width * height * samples, one, dtype=np.uint32))


def stencil_surface(width, height, samples):
    """An 8-bit stencil surface, cleared to 0."""
    return Surface(width, height, samples, lib.PGL_FMT_S8,
                   np.zeros(width * height * samples, dtype=np.uint8))


def depth_to_float(surface_values, bits):
    """Depth surface elements (uint32) -> depth values as float32 (what a depth texture
    samples): k / (2^bits - 1) for the fixed-point formats, the bits themselves for 32F."""
    if bits == 32:
        return surface_values.view(np.float32)
    return (surface_values.astype(np.float64) / ((1 << bits) - 1)).astype(np.float32)



def float_to_depth(depth, bits):
    """Depth values in [0, 1] (float32, what a depth texture stores) -> depth surface
    elements (uint32), the inverse of depth_to_float: round(d * (2^bits - 1)) for the
    fixed-point formats (ES 3.0 §2.1.6.1 conversion), the float bits for 32F."""
    d = np.clip(np.asarray(depth, dtype=np.float32), 0.0, 1.0)
    if bits == 32:
        return d.astype(np.float32).view(np.uint32).copy()
    return np.floor(d.astype(np.float64) * ((1 << bits) - 1) + 0.5).astype(np.uint32)


def surface_bytes(surfaces):
    """Bytes of storage the given surfaces (None ignored) hold: the memory budgets."""
    return sum(s.data.nbytes for s in surfaces if s is not None)
