"""Readback: readPixels in every WebGL 1/2 overload (ES 3.0 §4.3.2; WebGL 1.0 §5.14.12;
WebGL 2.0 §3.7.10, §5.36) and the color reads of copyTexImage2D / copyTexSubImage*
(ES 3.0 §3.8.5), from the READ framebuffer (fb_interface: ctx._framebuffer).

A read takes the resolved storage elements of the read buffer (Surface.resolve), turns
them into the values the format stands for and packs those into the (format, type) the
caller asked for, all numpy on the whole rectangle:

- fixed-point buffers (unorm, packed unorm, RGB10_A2, sRGB) give normalized values in
  [0, 1]; an sRGB buffer gives its stored, encoded values (ES 3.0 §4.3.2: ReadPixels does
  no sRGB conversion), recovered exactly from the linear floats the surface keeps;
- float buffers give float32 (HALF_FLOAT rounds to half), integer buffers int64;
- channels the format lacks read G, B = 0, A = 1 (ES 3.0 table 3.24), so an alpha:false
  drawing buffer reads alpha 1 (WebGL 1.0 §2.2).

Which pairs are accepted (ES 3.0 §4.3.2): RGBA/UNSIGNED_BYTE for fixed-point buffers,
RGBA_INTEGER/INT or UNSIGNED_INT for signed/unsigned integer buffers, RGBA/FLOAT for
float buffers (EXT_color_buffer_float), plus the implementation pair of the read buffer
(getParameter(IMPLEMENTATION_COLOR_READ_FORMAT/TYPE)), which is what Mesa reports
(main/framebuffer.c _mesa_get_color_read_format/type): RED / RG for one- and two-channel
formats, RGB for RGB565 and R11F_G11F_B10F, RGBA otherwise (the _INTEGER form for integer
formats), with the format's own type (RGBA4 -> UNSIGNED_SHORT_4_4_4_4, RGB10_A2 ->
UNSIGNED_INT_2_10_10_10_REV, RGBA16F -> HALF_FLOAT, R8I -> BYTE, ...).  An RGB8 buffer
(and the alpha:false drawing buffer) reports RGBA/UNSIGNED_BYTE, as llvmpipe stores RGB8
as RGBX8.
"""
import numpy as np

from .. import constants as GL
from . import args
from . import texture_formats as F
from .surfaces import CHANNELS, _int_bits, color_layout
from .textures import _format_components

HALF_FLOAT_OES = F.HALF_FLOAT_OES

# WebGL 1.0 §5.14.12 / WebGL 2.0 §3.7.10: enums readPixels knows (INVALID_ENUM otherwise)
READ_FORMATS_1 = frozenset((GL.ALPHA, GL.RGB, GL.RGBA))
READ_TYPES_1 = frozenset((GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_5_6_5, GL.UNSIGNED_SHORT_4_4_4_4,
                          GL.UNSIGNED_SHORT_5_5_5_1, GL.FLOAT))
READ_FORMATS_2 = frozenset((GL.RED, GL.RG, GL.RGB, GL.RGBA, GL.RED_INTEGER, GL.RG_INTEGER,
                            GL.RGB_INTEGER, GL.RGBA_INTEGER, GL.ALPHA, GL.LUMINANCE,
                            GL.LUMINANCE_ALPHA))
READ_TYPES_2 = frozenset((GL.UNSIGNED_BYTE, GL.BYTE, GL.UNSIGNED_SHORT, GL.SHORT,
                          GL.UNSIGNED_INT, GL.INT, GL.HALF_FLOAT, GL.FLOAT,
                          GL.UNSIGNED_SHORT_5_6_5, GL.UNSIGNED_SHORT_4_4_4_4,
                          GL.UNSIGNED_SHORT_5_5_5_1, GL.UNSIGNED_INT_2_10_10_10_REV,
                          GL.UNSIGNED_INT_10F_11F_11F_REV, GL.UNSIGNED_INT_5_9_9_9_REV))

# packed types: (shift, bits) of R, G, B[, A] in one element (ES 3.0 tables 3.6-3.7)
PACKED = {
    GL.UNSIGNED_SHORT_5_6_5: ((11, 5), (5, 6), (0, 5)),
    GL.UNSIGNED_SHORT_4_4_4_4: ((12, 4), (8, 4), (4, 4), (0, 4)),
    GL.UNSIGNED_SHORT_5_5_5_1: ((11, 5), (6, 5), (1, 5), (0, 1)),
    GL.UNSIGNED_INT_2_10_10_10_REV: ((0, 10), (10, 10), (20, 10), (30, 2)),
}
_PACKED_TYPE_OF_BITS = {(5, 6, 5, 0): GL.UNSIGNED_SHORT_5_6_5,
                        (4, 4, 4, 4): GL.UNSIGNED_SHORT_4_4_4_4,
                        (5, 5, 5, 1): GL.UNSIGNED_SHORT_5_5_5_1,
                        (10, 10, 10, 2): GL.UNSIGNED_INT_2_10_10_10_REV}
_INT_TYPES = {("int", 8): GL.BYTE, ("int", 16): GL.SHORT, ("int", 32): GL.INT,
              ("uint", 8): GL.UNSIGNED_BYTE, ("uint", 16): GL.UNSIGNED_SHORT,
              ("uint", 32): GL.UNSIGNED_INT}
_INTEGER_FORMAT = {GL.RED: GL.RED_INTEGER, GL.RG: GL.RG_INTEGER, GL.RGB: GL.RGB_INTEGER,
                   GL.RGBA: GL.RGBA_INTEGER}

# The float32 linear value an sRGB surface holds for each 8-bit code (texture_formats'
# decode), and the midpoints between them: a stored value maps back to its code by
# searching the midpoints, which is exact even if a writer rounded the last bit apart.
SRGB_DECODED = F.quantize(np.repeat(np.arange(256.0)[:, None] / 255.0, 4, axis=1),
                          F.TABLE_2[GL.SRGB8_ALPHA8][0])[:, 0].astype(np.float64)
_SRGB_MIDPOINTS = (SRGB_DECODED[1:] + SRGB_DECODED[:-1]) / 2


def read_kind(fmt):
    """How a color format reads: "fixed" (unorm, packed, RGB10_A2, sRGB), "float",
    "int" or "uint" (ES 3.0 §4.3.2's classes of rendering surface)."""
    if fmt.kind in ("int", "uint", "float"):
        return fmt.kind
    return "fixed"


def implementation_read_pair(fmt, webgl2):
    """(format, type) of IMPLEMENTATION_COLOR_READ_FORMAT/TYPE for a read buffer of
    Format fmt, as Mesa answers them (see the module docstring)."""
    kind = read_kind(fmt)
    channels = fmt.base if fmt.base in ("R", "RG") else "RGBA"
    if fmt.bits in ((5, 6, 5, 0), "11_11_10"):
        channels = "RGB"
    format = {"R": GL.RED, "RG": GL.RG, "RGB": GL.RGB, "RGBA": GL.RGBA}[channels]
    if kind in ("int", "uint"):
        format = _INTEGER_FORMAT[format]
        if fmt.name == "RGB10_A2UI":
            return format, GL.UNSIGNED_INT_2_10_10_10_REV
        return format, _INT_TYPES[kind, _int_bits(fmt)[0]]
    if kind == "float":
        type = {"16": GL.HALF_FLOAT if webgl2 else HALF_FLOAT_OES, "32": GL.FLOAT,
                "11_11_10": GL.UNSIGNED_INT_10F_11F_11F_REV}[fmt.bits]
        return format, type
    return format, _PACKED_TYPE_OF_BITS.get(tuple(fmt.bits), GL.UNSIGNED_BYTE)


def allowed_read_pairs(fmt, webgl2):
    """The (format, type) pairs readPixels accepts for a read buffer of Format fmt."""
    first = {"fixed": (GL.RGBA, GL.UNSIGNED_BYTE), "float": (GL.RGBA, GL.FLOAT),
             "int": (GL.RGBA_INTEGER, GL.INT),
             "uint": (GL.RGBA_INTEGER, GL.UNSIGNED_INT)}[read_kind(fmt)]
    return {first, implementation_read_pair(fmt, webgl2)}


def pack_layout(store, width, height, pixel_bytes, webgl2):
    """(first byte, row stride, bytes needed) of a width x height readback of
    pixel_bytes-byte pixels under the pack parameters (ES 3.0 §4.3.2 and §3.7.4: rows
    of PACK_ROW_LENGTH or width pixels padded to PACK_ALIGNMENT; the last row is not
    padded), or None when WebGL 2.0 §5.36 makes it INVALID_OPERATION (PACK_SKIP_PIXELS
    + width > a nonzero PACK_ROW_LENGTH).  ceil(bytes / align) * align is §3.7.4's
    rule for every element size: an alignment not above the element size divides the
    row bytes already."""
    row_length = store.get(GL.PACK_ROW_LENGTH, 0) if webgl2 else 0
    skip_px = store.get(GL.PACK_SKIP_PIXELS, 0) if webgl2 else 0
    skip_rows = store.get(GL.PACK_SKIP_ROWS, 0) if webgl2 else 0
    if row_length and skip_px + width > row_length:
        return None
    align = store[GL.PACK_ALIGNMENT]
    stride = -(-(row_length or width) * pixel_bytes // align) * align
    first = skip_rows * stride + skip_px * pixel_bytes
    if width == 0 or height == 0:
        return first, stride, 0
    return first, stride, first + (height - 1) * stride + width * pixel_bytes


def pixel_bytes(format, type):
    """Bytes per pixel of a readPixels (format, type)."""
    return F.pixel_bytes(format, type)[0]


# ---------------------------------------------------------- surface -> values --

def surface_values(surface, fmt, x, y, w, h, linear=False):
    """(kind, values) of [x, x+w) x [y, y+h) (inside the surface) of a color surface of
    Format fmt, bottom row first, (h, w, 4): float64 normalized values in [0, 1] for
    "fixed" (sRGB: the encoded values, or with `linear` the linear ones a blit
    filters), float32 for "float", int64 for "int"/"uint"; absent channels G, B = 0,
    A = 1."""
    kind = read_kind(fmt)
    raw = surface.resolve(x, y, w, h)
    if kind in ("int", "uint"):
        values = raw.astype(np.int64)
    elif kind == "float":
        values = raw.astype(np.float32)
    else:
        values = _fixed_values(raw, fmt, linear)
    absent = color_layout(fmt)[3]
    for c in range(4):
        if absent & (1 << c):
            values[..., c] = 1 if c == 3 else 0
    return kind, values


def _fixed_values(raw, fmt, linear):
    """Normalized values of a fixed-point surface's elements."""
    if raw.dtype == np.uint8:
        # an n-bit channel is stored widened to 8 bits by bit replication, which is
        # what Mesa reads it as (pgl_api.h): the stored byte is the value
        return raw.astype(np.float64) / 255.0
    v = raw.astype(np.float64)
    if fmt.kind == "srgb":        # the stored codes: ES 3.0 §4.3.2 does not linearize
        if not linear:
            v[..., :3] = np.searchsorted(_SRGB_MIDPOINTS, v[..., :3]) / 255.0
        v[..., 3] = np.round(v[..., 3] * 255.0) / 255.0
        return v
    for c, b in enumerate(fmt.bits):   # RGB10_A2: float32 of k / (2^b - 1)
        top = (1 << b) - 1
        v[..., c] = np.round(np.clip(v[..., c], 0.0, 1.0) * top) / top
    return v


# ------------------------------------------------------------ values -> bytes --

def pack_pixels(kind, values, format, type):
    """(h, w, 4) values of a read (surface_values) -> (h, w, bytes) uint8 of
    (format, type), for an allowed pair."""
    comp = _format_components(values, format)
    h, w = values.shape[:2]
    if type in PACKED:
        out = np.zeros((h, w), dtype=np.uint32)
        for c, (shift, bits) in enumerate(PACKED[type]):
            if kind == "fixed":
                k = np.round(np.clip(comp[..., c], 0.0, 1.0) * ((1 << bits) - 1))
            else:
                k = comp[..., c] & ((1 << bits) - 1)
            out |= k.astype(np.uint32) << np.uint32(shift)
        dtype = np.uint16 if type != GL.UNSIGNED_INT_2_10_10_10_REV else np.uint32
        return out.astype(dtype).view(np.uint8).reshape(h, w, -1)
    if type == GL.UNSIGNED_INT_10F_11F_11F_REV:
        # Each value is already an 11/10-bit unsigned float (the surface's encoding);
        # those are float16 with the low mantissa bits zero, so the bits are float16's
        # shifted (inf and NaN included).
        half = np.maximum(comp, 0).astype(np.float16).view(np.uint16).astype(np.uint32)
        out = (half[..., 0] >> 4) | ((half[..., 1] >> 4) << 11) | ((half[..., 2] >> 5) << 22)
        return out.astype(np.uint32).view(np.uint8).reshape(h, w, -1)
    if type in (GL.HALF_FLOAT, HALF_FLOAT_OES):
        out = comp.astype(np.float16)
    elif type == GL.FLOAT:
        out = comp.astype(np.float32)
    elif kind == "fixed":                     # UNSIGNED_BYTE
        out = np.round(np.clip(comp, 0.0, 1.0) * 255.0).astype(np.uint8)
    else:                                     # integer types of integer buffers
        out = comp.astype(F.TYPES[type][0])
    return np.ascontiguousarray(out).view(np.uint8).reshape(h, w, -1)


def clip_rect(x, y, w, h, width, height):
    """The part of [x, x+w) x [y, y+h) inside a width x height image, as (x0, y0, x1,
    y1), or None when it is empty."""
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + w, width), min(y + h, height)
    if x0 >= x1 or y0 >= y1:
        return None
    return x0, y0, x1, y1


class ReadbackMixin:
    """readPixels, the implementation read pair and the copyTex* source read.  Comes
    before FramebufferMixin in the context's bases."""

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
        if not self._read_enums_ok(format, type):
            return self._error(GL.INVALID_ENUM)
        pack_buffer = self._buffer_bindings.get(GL.PIXEL_PACK_BUFFER) \
            if self._webgl2 else None
        if into_pack_buffer:
            offset = args.int64(pixels)
            if pack_buffer is None:
                return self._error(GL.INVALID_OPERATION)
            if offset < 0:
                return self._error(GL.INVALID_VALUE)
            dest, start = pack_buffer._data, offset
        else:
            if pixels is None:
                return self._error(GL.INVALID_VALUE)
            if pack_buffer is not None:                 # WebGL 2.0 §3.7.10
                return self._error(GL.INVALID_OPERATION)
            if args.dtype_of(pixels).name not in F.VIEW_DTYPES.get(type, ()):
                return self._error(GL.INVALID_OPERATION)   # the view type must match
            dest, item = args.view_bytes(pixels, "readPixels", writable=True)
            start = (args.uint32(dstOffset) if self._webgl2 else 0) * item
            if start > dest.size:
                return self._error(GL.INVALID_VALUE)
        fb = self._read_framebuffer_checked(format, type)
        if fb is None:
            return
        layout = pack_layout(self._state.pixel_store, width, height,
                             pixel_bytes(format, type), self._webgl2)
        if layout is None or start + layout[2] > dest.size:
            return self._error(GL.INVALID_OPERATION)
        self._read_into(fb, dest, start + layout[0], layout[1], x, y, width, height,
                        format, type)
        if into_pack_buffer:
            pack_buffer._max_index_cache.clear()

    def _read_enums_ok(self, format, type):
        if self._webgl2:
            return format in READ_FORMATS_2 and type in READ_TYPES_2
        types = READ_TYPES_1 | ({HALF_FLOAT_OES} if self._extension_enabled(
            "OES_texture_half_float") else set())
        return format in READ_FORMATS_1 and type in types

    def _read_framebuffer_checked(self, format, type):
        """The READ framebuffer when readPixels may read (format, type) from it, or None
        after the error: incomplete -> INVALID_FRAMEBUFFER_OPERATION; READ_BUFFER NONE,
        a pair the buffer does not allow, or a multisampled framebuffer object (ES 3.0
        §4.3.2: SAMPLE_BUFFERS > 0; the antialiased drawing buffer is resolved, WebGL)
        -> INVALID_OPERATION."""
        fb, fmt = self._read_image()
        if fmt is None:
            return None
        if (format, type) not in allowed_read_pairs(fmt, self._webgl2):
            return self._error(GL.INVALID_OPERATION)
        if not fb.is_default and fb.samples > 1:
            return self._error(GL.INVALID_OPERATION)
        return fb

    def _read_into(self, fb, dest, first, stride, x, y, width, height, format, type):
        """Packs the part of the rectangle inside the framebuffer into the uint8 array
        dest (rows `stride` bytes apart from byte `first`); the bytes of pixels outside
        it stay untouched (WebGL 1.0 §5.14.12)."""
        inside = clip_rect(x, y, width, height, fb.width, fb.height)
        if inside is None:
            return
        x0, y0, x1, y1 = inside
        kind, values = surface_values(fb.read_surface(), fb.read_format(), x0, y0,
                                      x1 - x0, y1 - y0)
        packed = pack_pixels(kind, values, format, type)
        bpp = packed.shape[2]
        at = first + (y0 - y) * stride + (x0 - x) * bpp
        rows = np.lib.stride_tricks.as_strided(dest[at:], shape=(y1 - y0, (x1 - x0) * bpp),
                                               strides=(stride, 1), writeable=True)
        rows[...] = packed.reshape(y1 - y0, -1)

    # ---------------------------------------------- IMPLEMENTATION_COLOR_READ_* --
    def _implementation_read_pair(self):
        """(format, type) for getParameter(IMPLEMENTATION_COLOR_READ_FORMAT/TYPE) of
        the READ framebuffer, or None after the error Chrome gives: an incomplete
        framebuffer INVALID_FRAMEBUFFER_OPERATION, no read image INVALID_OPERATION."""
        fmt = self._read_image()[1]
        return None if fmt is None else implementation_read_pair(fmt, self._webgl2)

    def _read_image(self):
        """(READ framebuffer, Format of its read image), or (fb, None) after the error:
        an incomplete framebuffer INVALID_FRAMEBUFFER_OPERATION, READ_BUFFER NONE (no
        read image) INVALID_OPERATION."""
        fb = self._framebuffer(GL.READ_FRAMEBUFFER)
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return fb, self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        fmt = fb.read_format()
        if fb.read_surface() is None or fmt is None:
            return fb, self._error(GL.INVALID_OPERATION)
        return fb, fmt

    def _implementation_read_format(self):
        pair = self._implementation_read_pair()
        return None if pair is None else pair[0]

    def _implementation_read_type(self):
        pair = self._implementation_read_pair()
        return None if pair is None else pair[1]

    # ------------------------------------------------------- copyTex* sources --
    def _copy_source_error(self, fmt):
        """0, or the error a copyTexImage2D / copyTexSubImage* into Format fmt from the
        READ framebuffer gets (ES 3.0 §3.8.5, table 3.15): an incomplete framebuffer
        INVALID_FRAMEBUFFER_OPERATION; no read image, a multisampled framebuffer object,
        integer vs non-integer or signed vs unsigned classes, float vs fixed-point,
        linear vs sRGB encoding, a component the source lacks, or a sized format whose
        component sizes differ from the source's: INVALID_OPERATION."""
        fb = self._framebuffer(GL.READ_FRAMEBUFFER)
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return GL.INVALID_FRAMEBUFFER_OPERATION
        src = fb.read_format()
        if fb.read_surface() is None or src is None or \
                (not fb.is_default and fb.samples > 1):
            return GL.INVALID_OPERATION
        if fmt.base not in _BASE_CHANNELS or fmt.kind == "snorm" or \
                read_kind(src) != read_kind(fmt) or \
                (src.kind == "srgb") != (fmt.kind == "srgb"):
            return GL.INVALID_OPERATION
        have = set(_BASE_CHANNELS[src.base])
        if not set(_BASE_CHANNELS[fmt.base]) <= have:
            return GL.INVALID_OPERATION
        if fmt.sized and _component_bits(fmt) is not None and \
                _component_bits(fmt) != _component_bits(src, _BASE_CHANNELS[fmt.base]):
            return GL.INVALID_OPERATION
        return 0

    def _read_color_rect(self, x, y, w, h, fmt):
        """(h, w, 4) stored texels of Format fmt from [x, x+w) x [y, y+h) of the READ
        framebuffer's read buffer (the caller checked _copy_source_error); texels
        outside the framebuffer are 0 (WebGL 1.0 §5.14.8).  Values convert as ES 3.0
        §3.8.5 says: the source's values (sRGB: encoded, the encodings match) take the
        destination's components (L from R, table 3.15) and its precision."""
        fb = self._framebuffer(GL.READ_FRAMEBUFFER)
        src = fb.read_format()
        kind = read_kind(src)
        dtype = np.int64 if kind in ("int", "uint") else np.float64
        values = np.zeros((h, w, 4), dtype=dtype)
        inside = clip_rect(x, y, w, h, fb.width, fb.height)
        if inside is not None:
            x0, y0, x1, y1 = inside
            values[y0 - y:y1 - y, x0 - x:x1 - x] = surface_values(
                fb.read_surface(), src, x0, y0, x1 - x0, y1 - y0)[1]
        comp = _format_components(values, _BASE_FORMAT_ENUM[fmt.base])
        rgba = F.to_rgba(comp, fmt.base, kind in ("int", "uint"))
        return F.quantize(rgba, fmt)


# the channels of each color base format, as table 3.15 matches a copy's source and
# destination (luminance is R)
_BASE_CHANNELS = {"R": "R", "RG": "RG", "RGB": "RGB", "RGBA": "RGBA", "L": "R", "A": "A",
                  "LA": "RA"}
_BASE_FORMAT_ENUM = {"RGBA": GL.RGBA, "RGB": GL.RGB, "RG": GL.RG, "R": GL.RED,
                     "LA": GL.LUMINANCE_ALPHA, "L": GL.LUMINANCE, "A": GL.ALPHA}


def _component_bits(fmt, channels=None):
    """Bits of each of `channels` (default: fmt's own) of a sized color format, or None
    where the format does not say (unsized formats)."""
    if not fmt.sized:
        return None
    channels = channels or _BASE_CHANNELS[fmt.base]
    if fmt.kind in ("int", "uint"):
        per = dict(zip(CHANNELS, _int_bits(fmt)))
    elif isinstance(fmt.bits, tuple) and fmt.bits:
        per = dict(zip(CHANNELS, fmt.bits))
    elif fmt.kind == "float":
        per = dict.fromkeys(CHANNELS, fmt.bits)
    else:
        per = dict.fromkeys(CHANNELS, 8)
    return tuple(per[c] for c in channels)
