"""Texture formats: the WebGL 2 / ES 3.0 format tables (ES 3.0 tables 3.2, 3.3, 3.13;
WebGL 1.0 §5.14.8 and its extensions) and the conversion of pixel data into the
storage the C sampler reads (csrc/pgl_texture.c: 4 x uint8, 4 x float32, 4 x int32 or
4 x uint32 per texel).

The pipeline of one upload: raw bytes of (format, type) -> components as numbers
(`decode`) -> RGBA per the base format (ES 3.0 table 3.24: missing G, B = 0, A = 1) ->
quantized to the internal format's precision (`quantize`: e.g. RGBA4 keeps 4 bits, sRGB
is decoded to linear, half floats are rounded to half) -> stored.  Everything is numpy
on whole images: no per-texel Python.
"""
from dataclasses import dataclass

import numpy as np

from .. import constants as GL

HALF_FLOAT_OES = 0x8D61          # OES_texture_half_float (WebGL 1)
UNSIGNED_INT_24_8_WEBGL = 0x84FA  # WEBGL_depth_texture (same value as UNSIGNED_INT_24_8)

UNORM8, FLOAT32, INT32, UINT32 = "unorm8", "float32", "int32", "uint32"


@dataclass(frozen=True)
class Format:
    """One internal format."""
    name: str
    base: str                 # "R" "RG" "RGB" "RGBA" "L" "A" "LA" "D" "DS"
    storage: str              # UNORM8 | FLOAT32 | INT32 | UINT32
    kind: str                 # "unorm" "snorm" "srgb" "float" "int" "uint" "depth"
    bits: tuple = ()          # unorm packed: bits per RGBA channel; float: "16" etc.
    filterable: bool = True   # without extensions
    renderable: bool = False  # color-renderable (generateMipmap's rule)
    sized: bool = True


def _f(name, base, storage, kind, bits=(), filterable=True, renderable=False, sized=True):
    return Format(name, base, storage, kind, bits, filterable, renderable, sized)


# internalformat -> (Format, {format: (types...)})  (ES 3.0 table 3.2; unsized: 3.3)
TABLE_2 = {
    GL.R8: (_f("R8", "R", UNORM8, "unorm", renderable=True), {GL.RED: (GL.UNSIGNED_BYTE,)}),
    GL.R8_SNORM: (_f("R8_SNORM", "R", FLOAT32, "snorm"), {GL.RED: (GL.BYTE,)}),
    GL.R16F: (_f("R16F", "R", FLOAT32, "float", "16"), {GL.RED: (GL.HALF_FLOAT, GL.FLOAT)}),
    GL.R32F: (_f("R32F", "R", FLOAT32, "float", "32", filterable=False),
              {GL.RED: (GL.FLOAT,)}),
    GL.R8UI: (_f("R8UI", "R", UINT32, "uint"), {GL.RED_INTEGER: (GL.UNSIGNED_BYTE,)}),
    GL.R8I: (_f("R8I", "R", INT32, "int"), {GL.RED_INTEGER: (GL.BYTE,)}),
    GL.R16UI: (_f("R16UI", "R", UINT32, "uint"), {GL.RED_INTEGER: (GL.UNSIGNED_SHORT,)}),
    GL.R16I: (_f("R16I", "R", INT32, "int"), {GL.RED_INTEGER: (GL.SHORT,)}),
    GL.R32UI: (_f("R32UI", "R", UINT32, "uint"), {GL.RED_INTEGER: (GL.UNSIGNED_INT,)}),
    GL.R32I: (_f("R32I", "R", INT32, "int"), {GL.RED_INTEGER: (GL.INT,)}),
    GL.RG8: (_f("RG8", "RG", UNORM8, "unorm", renderable=True), {GL.RG: (GL.UNSIGNED_BYTE,)}),
    GL.RG8_SNORM: (_f("RG8_SNORM", "RG", FLOAT32, "snorm"), {GL.RG: (GL.BYTE,)}),
    GL.RG16F: (_f("RG16F", "RG", FLOAT32, "float", "16"), {GL.RG: (GL.HALF_FLOAT, GL.FLOAT)}),
    GL.RG32F: (_f("RG32F", "RG", FLOAT32, "float", "32", filterable=False),
               {GL.RG: (GL.FLOAT,)}),
    GL.RG8UI: (_f("RG8UI", "RG", UINT32, "uint"), {GL.RG_INTEGER: (GL.UNSIGNED_BYTE,)}),
    GL.RG8I: (_f("RG8I", "RG", INT32, "int"), {GL.RG_INTEGER: (GL.BYTE,)}),
    GL.RG16UI: (_f("RG16UI", "RG", UINT32, "uint"), {GL.RG_INTEGER: (GL.UNSIGNED_SHORT,)}),
    GL.RG16I: (_f("RG16I", "RG", INT32, "int"), {GL.RG_INTEGER: (GL.SHORT,)}),
    GL.RG32UI: (_f("RG32UI", "RG", UINT32, "uint"), {GL.RG_INTEGER: (GL.UNSIGNED_INT,)}),
    GL.RG32I: (_f("RG32I", "RG", INT32, "int"), {GL.RG_INTEGER: (GL.INT,)}),
    GL.RGB8: (_f("RGB8", "RGB", UNORM8, "unorm", renderable=True),
              {GL.RGB: (GL.UNSIGNED_BYTE,)}),
    GL.SRGB8: (_f("SRGB8", "RGB", FLOAT32, "srgb"), {GL.RGB: (GL.UNSIGNED_BYTE,)}),
    GL.RGB565: (_f("RGB565", "RGB", UNORM8, "unorm", (5, 6, 5, 0), renderable=True),
                {GL.RGB: (GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_5_6_5)}),
    GL.RGB8_SNORM: (_f("RGB8_SNORM", "RGB", FLOAT32, "snorm"), {GL.RGB: (GL.BYTE,)}),
    GL.R11F_G11F_B10F: (_f("R11F_G11F_B10F", "RGB", FLOAT32, "float", "11_11_10"),
                        {GL.RGB: (GL.UNSIGNED_INT_10F_11F_11F_REV, GL.HALF_FLOAT, GL.FLOAT)}),
    GL.RGB9_E5: (_f("RGB9_E5", "RGB", FLOAT32, "float", "9e5"),
                 {GL.RGB: (GL.UNSIGNED_INT_5_9_9_9_REV, GL.HALF_FLOAT, GL.FLOAT)}),
    GL.RGB16F: (_f("RGB16F", "RGB", FLOAT32, "float", "16"),
                {GL.RGB: (GL.HALF_FLOAT, GL.FLOAT)}),
    GL.RGB32F: (_f("RGB32F", "RGB", FLOAT32, "float", "32", filterable=False),
                {GL.RGB: (GL.FLOAT,)}),
    GL.RGB8UI: (_f("RGB8UI", "RGB", UINT32, "uint"), {GL.RGB_INTEGER: (GL.UNSIGNED_BYTE,)}),
    GL.RGB8I: (_f("RGB8I", "RGB", INT32, "int"), {GL.RGB_INTEGER: (GL.BYTE,)}),
    GL.RGB16UI: (_f("RGB16UI", "RGB", UINT32, "uint"), {GL.RGB_INTEGER: (GL.UNSIGNED_SHORT,)}),
    GL.RGB16I: (_f("RGB16I", "RGB", INT32, "int"), {GL.RGB_INTEGER: (GL.SHORT,)}),
    GL.RGB32UI: (_f("RGB32UI", "RGB", UINT32, "uint"), {GL.RGB_INTEGER: (GL.UNSIGNED_INT,)}),
    GL.RGB32I: (_f("RGB32I", "RGB", INT32, "int"), {GL.RGB_INTEGER: (GL.INT,)}),
    GL.RGBA8: (_f("RGBA8", "RGBA", UNORM8, "unorm", renderable=True),
               {GL.RGBA: (GL.UNSIGNED_BYTE,)}),
    GL.SRGB8_ALPHA8: (_f("SRGB8_ALPHA8", "RGBA", FLOAT32, "srgb", renderable=True),
                      {GL.RGBA: (GL.UNSIGNED_BYTE,)}),
    GL.RGBA8_SNORM: (_f("RGBA8_SNORM", "RGBA", FLOAT32, "snorm"), {GL.RGBA: (GL.BYTE,)}),
    GL.RGB5_A1: (_f("RGB5_A1", "RGBA", UNORM8, "unorm", (5, 5, 5, 1), renderable=True),
                 {GL.RGBA: (GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_5_5_5_1,
                            GL.UNSIGNED_INT_2_10_10_10_REV)}),
    GL.RGBA4: (_f("RGBA4", "RGBA", UNORM8, "unorm", (4, 4, 4, 4), renderable=True),
               {GL.RGBA: (GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_4_4_4_4)}),
    GL.RGB10_A2: (_f("RGB10_A2", "RGBA", FLOAT32, "unorm", (10, 10, 10, 2), renderable=True),
                  {GL.RGBA: (GL.UNSIGNED_INT_2_10_10_10_REV,)}),
    GL.RGBA16F: (_f("RGBA16F", "RGBA", FLOAT32, "float", "16"),
                 {GL.RGBA: (GL.HALF_FLOAT, GL.FLOAT)}),
    GL.RGBA32F: (_f("RGBA32F", "RGBA", FLOAT32, "float", "32", filterable=False),
                 {GL.RGBA: (GL.FLOAT,)}),
    GL.RGBA8UI: (_f("RGBA8UI", "RGBA", UINT32, "uint"), {GL.RGBA_INTEGER: (GL.UNSIGNED_BYTE,)}),
    GL.RGBA8I: (_f("RGBA8I", "RGBA", INT32, "int"), {GL.RGBA_INTEGER: (GL.BYTE,)}),
    GL.RGB10_A2UI: (_f("RGB10_A2UI", "RGBA", UINT32, "uint"),
                    {GL.RGBA_INTEGER: (GL.UNSIGNED_INT_2_10_10_10_REV,)}),
    GL.RGBA16UI: (_f("RGBA16UI", "RGBA", UINT32, "uint"),
                  {GL.RGBA_INTEGER: (GL.UNSIGNED_SHORT,)}),
    GL.RGBA16I: (_f("RGBA16I", "RGBA", INT32, "int"), {GL.RGBA_INTEGER: (GL.SHORT,)}),
    GL.RGBA32I: (_f("RGBA32I", "RGBA", INT32, "int"), {GL.RGBA_INTEGER: (GL.INT,)}),
    GL.RGBA32UI: (_f("RGBA32UI", "RGBA", UINT32, "uint"), {GL.RGBA_INTEGER: (GL.UNSIGNED_INT,)}),
    GL.DEPTH_COMPONENT16: (_f("DEPTH_COMPONENT16", "D", FLOAT32, "depth", (16,)),
                           {GL.DEPTH_COMPONENT: (GL.UNSIGNED_SHORT, GL.UNSIGNED_INT)}),
    GL.DEPTH_COMPONENT24: (_f("DEPTH_COMPONENT24", "D", FLOAT32, "depth", (24,)),
                           {GL.DEPTH_COMPONENT: (GL.UNSIGNED_INT,)}),
    GL.DEPTH_COMPONENT32F: (_f("DEPTH_COMPONENT32F", "D", FLOAT32, "depth", (32,)),
                            {GL.DEPTH_COMPONENT: (GL.FLOAT,)}),
    GL.DEPTH24_STENCIL8: (_f("DEPTH24_STENCIL8", "DS", FLOAT32, "depth", (24,)),
                          {GL.DEPTH_STENCIL: (GL.UNSIGNED_INT_24_8,)}),
    GL.DEPTH32F_STENCIL8: (_f("DEPTH32F_STENCIL8", "DS", FLOAT32, "depth", (32,)),
                           {GL.DEPTH_STENCIL: (GL.FLOAT_32_UNSIGNED_INT_24_8_REV,)}),
}

# Unsized internal formats (internalformat == format): type -> the effective sized
# format (ES 3.0 table 3.12), for both WebGL versions; the float types only with the
# WebGL 1 extensions (see unsized_table).
_UNSIZED_BASE = {GL.RGBA: "RGBA", GL.RGB: "RGB", GL.LUMINANCE_ALPHA: "LA",
                 GL.LUMINANCE: "L", GL.ALPHA: "A"}
_UNSIZED_TYPES = {
    GL.RGBA: {GL.UNSIGNED_BYTE: (UNORM8, ()), GL.UNSIGNED_SHORT_4_4_4_4: (UNORM8, (4,) * 4),
              GL.UNSIGNED_SHORT_5_5_5_1: (UNORM8, (5, 5, 5, 1))},
    GL.RGB: {GL.UNSIGNED_BYTE: (UNORM8, ()), GL.UNSIGNED_SHORT_5_6_5: (UNORM8, (5, 6, 5, 0))},
    GL.LUMINANCE_ALPHA: {GL.UNSIGNED_BYTE: (UNORM8, ())},
    GL.LUMINANCE: {GL.UNSIGNED_BYTE: (UNORM8, ())},
    GL.ALPHA: {GL.UNSIGNED_BYTE: (UNORM8, ())},
}
DEPTH_FORMATS_1 = {GL.DEPTH_COMPONENT: {GL.UNSIGNED_SHORT: 16, GL.UNSIGNED_INT: 24},
                   GL.DEPTH_STENCIL: {UNSIGNED_INT_24_8_WEBGL: 24}}


def unsized_format(internalformat, type, exts):
    """The Format of an unsized upload, or None when the type is not allowed for it
    (`exts`: the enabled extension names)."""
    base = _UNSIZED_BASE.get(internalformat)
    if base is not None:
        t = _UNSIZED_TYPES[internalformat].get(type)
        if t is not None:
            storage, bits = t
            return _f(base, base, storage, "unorm", bits,
                      renderable=internalformat in (GL.RGBA, GL.RGB), sized=False)
        floats = {GL.FLOAT: ("OES_texture_float", "32", "OES_texture_float_linear"),
                  HALF_FLOAT_OES: ("OES_texture_half_float", "16",
                                   "OES_texture_half_float_linear")}
        if type in floats and floats[type][0] in exts:
            ext, bits, linear = floats[type]
            return _f(base, base, FLOAT32, "float", bits, filterable=linear in exts,
                      sized=False)
        return None
    depth = DEPTH_FORMATS_1.get(internalformat)
    if depth is not None and "WEBGL_depth_texture" in exts and type in depth:
        return _f("DEPTH", "D" if internalformat == GL.DEPTH_COMPONENT else "DS", FLOAT32,
                  "depth", (depth[type],), sized=False)
    return None


FORMAT_ENUMS_1 = frozenset((GL.RGBA, GL.RGB, GL.LUMINANCE_ALPHA, GL.LUMINANCE, GL.ALPHA,
                            GL.DEPTH_COMPONENT, GL.DEPTH_STENCIL))
FORMAT_ENUMS_2 = FORMAT_ENUMS_1 | {GL.RED, GL.RG, GL.RED_INTEGER, GL.RG_INTEGER,
                                   GL.RGB_INTEGER, GL.RGBA_INTEGER}
TYPE_ENUMS_1 = frozenset((GL.UNSIGNED_BYTE, GL.UNSIGNED_SHORT_5_6_5,
                          GL.UNSIGNED_SHORT_4_4_4_4, GL.UNSIGNED_SHORT_5_5_5_1))
TYPE_ENUMS_2 = TYPE_ENUMS_1 | {GL.BYTE, GL.UNSIGNED_SHORT, GL.SHORT, GL.UNSIGNED_INT,
                               GL.INT, GL.HALF_FLOAT, GL.FLOAT,
                               GL.UNSIGNED_INT_2_10_10_10_REV,
                               GL.UNSIGNED_INT_10F_11F_11F_REV,
                               GL.UNSIGNED_INT_5_9_9_9_REV, GL.UNSIGNED_INT_24_8,
                               GL.FLOAT_32_UNSIGNED_INT_24_8_REV}

# components per pixel of each format
COMPONENTS = {GL.RED: 1, GL.RED_INTEGER: 1, GL.RG: 2, GL.RG_INTEGER: 2, GL.RGB: 3,
              GL.RGB_INTEGER: 3, GL.RGBA: 4, GL.RGBA_INTEGER: 4, GL.LUMINANCE: 1,
              GL.ALPHA: 1, GL.LUMINANCE_ALPHA: 2, GL.DEPTH_COMPONENT: 1,
              GL.DEPTH_STENCIL: 2}
# type -> (numpy dtype of one element, components packed in one element or 0)
TYPES = {
    GL.UNSIGNED_BYTE: (np.uint8, 0), GL.BYTE: (np.int8, 0),
    GL.UNSIGNED_SHORT: (np.uint16, 0), GL.SHORT: (np.int16, 0),
    GL.UNSIGNED_INT: (np.uint32, 0), GL.INT: (np.int32, 0),
    GL.HALF_FLOAT: (np.uint16, 0), HALF_FLOAT_OES: (np.uint16, 0), GL.FLOAT: (np.float32, 0),
    GL.UNSIGNED_SHORT_5_6_5: (np.uint16, 3), GL.UNSIGNED_SHORT_4_4_4_4: (np.uint16, 4),
    GL.UNSIGNED_SHORT_5_5_5_1: (np.uint16, 4), GL.UNSIGNED_INT_2_10_10_10_REV: (np.uint32, 4),
    GL.UNSIGNED_INT_10F_11F_11F_REV: (np.uint32, 3), GL.UNSIGNED_INT_5_9_9_9_REV: (np.uint32, 3),
    GL.UNSIGNED_INT_24_8: (np.uint32, 2), GL.FLOAT_32_UNSIGNED_INT_24_8_REV: (np.uint32, 0),
}
# WebGL 2.0 §3.7.6 / WebGL 1.0 §5.14.8: the ArrayBufferView type each type requires
VIEW_DTYPES = {GL.UNSIGNED_BYTE: ("uint8",), GL.BYTE: ("int8",),
               GL.UNSIGNED_SHORT: ("uint16",), GL.SHORT: ("int16",),
               GL.UNSIGNED_INT: ("uint32",), GL.INT: ("int32",),
               GL.HALF_FLOAT: ("uint16",), HALF_FLOAT_OES: ("uint16",),
               GL.FLOAT: ("float32",), GL.UNSIGNED_SHORT_5_6_5: ("uint16",),
               GL.UNSIGNED_SHORT_4_4_4_4: ("uint16",), GL.UNSIGNED_SHORT_5_5_5_1: ("uint16",),
               GL.UNSIGNED_INT_2_10_10_10_REV: ("uint32",),
               GL.UNSIGNED_INT_10F_11F_11F_REV: ("uint32",),
               GL.UNSIGNED_INT_5_9_9_9_REV: ("uint32",), GL.UNSIGNED_INT_24_8: ("uint32",),
               GL.FLOAT_32_UNSIGNED_INT_24_8_REV: ()}   # only null / a PBO (WebGL 2.0)


def pixel_bytes(format, type):
    """Bytes per pixel of (format, type) and the element size used by UNPACK_ALIGNMENT."""
    dtype, packed = TYPES[type]
    size = np.dtype(dtype).itemsize
    if type == GL.FLOAT_32_UNSIGNED_INT_24_8_REV:
        return 8, 4
    if packed:
        return size, size
    return size * COMPONENTS[format], size


# ------------------------------------------------------------------ decoding --

def _bits(v, shift, n):
    return (v >> np.uint32(shift)) & np.uint32((1 << n) - 1)


def _ufloat(bits, mbits):
    """Unsigned small float (5-bit exponent, bias 15; ES 3.0 §2.1.3-4) -> float32."""
    bits = bits.astype(np.uint32)
    e = (bits >> np.uint32(mbits)).astype(np.int32)
    m = (bits & np.uint32((1 << mbits) - 1)).astype(np.float64)
    normal = np.ldexp(1.0 + m / (1 << mbits), e - 15)
    denorm = np.ldexp(m / (1 << mbits), -14)
    out = np.where(e == 0, denorm, np.where(e == 31, np.where(m == 0, np.inf, np.nan), normal))
    return out.astype(np.float32)


def decode(raw, format, type):
    """(d, h, w, bytes) uint8 pixel data -> (d, h, w, n) float64 (normalized and float
    types) or int64 (integer formats) components, in the order of `format`."""
    dtype, packed = TYPES[type]
    integer = format in (GL.RED_INTEGER, GL.RG_INTEGER, GL.RGB_INTEGER, GL.RGBA_INTEGER)
    shape = raw.shape[:3]
    if type == GL.FLOAT_32_UNSIGNED_INT_24_8_REV:
        w = raw.reshape(*shape, 8).view(np.uint32)
        d = np.clip(w[..., 0].view(np.float32).astype(np.float64), 0.0, 1.0)
        return np.stack([d, (w[..., 1] & 0xFF).astype(np.float64)], axis=-1)
    v = raw.view(dtype)
    if not packed:
        n = COMPONENTS[format]
        v = v.reshape(*shape, n)
        if integer:
            return v.astype(np.int64)
        if type in (GL.HALF_FLOAT, HALF_FLOAT_OES):
            return v.view(np.float16).astype(np.float64)
        if type == GL.FLOAT:
            return v.astype(np.float64)
        if type == GL.BYTE:
            return np.maximum(v / 127.0, -1.0)
        return v / float(np.iinfo(dtype).max)        # unorm, depth
    v = v.reshape(shape).astype(np.uint32)
    if type == GL.UNSIGNED_SHORT_5_6_5:
        return np.stack([_bits(v, 11, 5) / 31.0, _bits(v, 5, 6) / 63.0, _bits(v, 0, 5) / 31.0],
                        axis=-1)
    if type == GL.UNSIGNED_SHORT_4_4_4_4:
        return np.stack([_bits(v, s, 4) / 15.0 for s in (12, 8, 4, 0)], axis=-1)
    if type == GL.UNSIGNED_SHORT_5_5_5_1:
        return np.stack([_bits(v, 11, 5) / 31.0, _bits(v, 6, 5) / 31.0, _bits(v, 1, 5) / 31.0,
                         _bits(v, 0, 1) / 1.0], axis=-1)
    if type == GL.UNSIGNED_INT_2_10_10_10_REV:
        c = [_bits(v, 0, 10), _bits(v, 10, 10), _bits(v, 20, 10), _bits(v, 30, 2)]
        if integer:
            return np.stack(c, axis=-1).astype(np.int64)
        return np.stack([c[0] / 1023.0, c[1] / 1023.0, c[2] / 1023.0, c[3] / 3.0], axis=-1)
    if type == GL.UNSIGNED_INT_10F_11F_11F_REV:
        return np.stack([_ufloat(_bits(v, 0, 11), 6), _ufloat(_bits(v, 11, 11), 6),
                         _ufloat(_bits(v, 22, 10), 5)], axis=-1).astype(np.float64)
    if type == GL.UNSIGNED_INT_5_9_9_9_REV:
        e = _bits(v, 27, 5).astype(np.int32) - 15 - 9
        return np.stack([np.ldexp(_bits(v, s, 9).astype(np.float64), e) for s in (0, 9, 18)],
                        axis=-1)
    # UNSIGNED_INT_24_8
    return np.stack([(v >> np.uint32(8)) / float((1 << 24) - 1),
                     (v & np.uint32(0xFF)).astype(np.float64)], axis=-1)


# components of `format` -> RGBA (ES 3.0 table 3.24)
def to_rgba(comp, base, integer, one=None):
    """(..., n) components -> (..., 4) RGBA of the base internal format; `one` is the
    value of a missing alpha (1 or 1.0 by default, 255 for 8-bit data)."""
    if one is None:
        one = 1 if integer else 1.0
    out = np.zeros(comp.shape[:-1] + (4,), dtype=comp.dtype)
    out[..., 3] = one
    if base in ("L", "LA"):
        out[..., 0:3] = comp[..., 0:1]
        if base == "LA":
            out[..., 3] = comp[..., 1]
    elif base == "A":
        out[..., 3] = comp[..., 0]
    elif base in ("D", "DS"):
        out[..., 0] = comp[..., 0]
    else:
        n = {"R": 1, "RG": 2, "RGB": 3, "RGBA": 4}[base]
        out[..., :n] = comp[..., :n]
    return out


def _round_ufloat(x, mbits, ebits=5):
    """Non-negative values to an unsigned float with mbits mantissa bits
    (R11F_G11F_B10F channels), truncating the mantissa as Mesa's f32 -> uf11/uf10
    conversion does (ES 3.0 §2.1.3 allows either rounding): negatives and NaN -> 0,
    overflow -> the largest."""
    x = np.nan_to_num(np.maximum(x, 0.0), nan=0.0, posinf=np.inf)
    largest = (2.0 - 2.0 ** -mbits) * 2.0 ** 15
    m, e = np.frexp(np.minimum(x, largest))          # x = m * 2^e, m in [0.5, 1)
    e = np.maximum(e, -13)                            # denormals below 2^-14
    q = np.ldexp(np.floor(np.ldexp(x, mbits + 1 - e)), e - mbits - 1)
    return np.minimum(q, largest)


def _rgb9e5(rgb):
    """ES 3.0 §3.8.3.2: the shared-exponent encoding, decoded back."""
    mx = 65408.0                                      # (2^9 - 1) / 2^9 * 2^16
    c = np.clip(np.nan_to_num(rgb, nan=0.0), 0.0, mx)
    m = c.max(axis=-1, keepdims=True)
    e = np.maximum(-16, np.floor(np.log2(np.maximum(m, 2.0 ** -30)))) + 1 + 15
    e = np.where(np.floor(m / 2.0 ** (e - 15 - 9) + 0.5) == 512, e + 1, e)
    return np.floor(c / 2.0 ** (e - 15 - 9) + 0.5) * 2.0 ** (e - 15 - 9)


def _srgb_to_linear(c):
    """ES 3.0 eq. 3.26 exactly (double); the reference of csrc's pgl_srgb_decode."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _half_rtz(x):
    """Values -> float16 rounded toward zero (finite overflow -> +-65504, inf and NaN
    kept, denormals truncated), through float32 first, the type llvmpipe converts
    from.  ES 3.0 §2.1.2 leaves the rounding open."""
    with np.errstate(over="ignore", invalid="ignore"):
        x32 = x.astype(np.float32)
        h = x32.astype(np.float16)
        away = np.abs(h.astype(np.float32)) > np.abs(x32)   # rounded away from zero
    bits = h.view(np.uint16).copy()
    bits[away] -= np.uint16(1)                        # one half ulp toward zero
    return bits.view(np.float16)


def expand_bits(q, b):
    """An n-bit unorm value as 8 bits by bit replication (v << 3 | v >> 2 for 5 bits):
    how Mesa unpacks RGB565 / RGBA4 / RGB5_A1 for its 8-bit sampler."""
    if b >= 8:
        return q
    if b == 1:
        return q * 255
    out = q << (8 - b)
    shift = 8 - b
    while shift > 0:
        out |= (q << max(shift - b, 0)) >> max(b - shift, 0)
        shift -= b
    return out


def quantize(rgba, fmt):
    """RGBA values -> the stored texels of `fmt` (uint8 / float32 / int32 / uint32).

    The packed 16-bit formats (RGB565, RGBA4, RGB5_A1) are stored as 8-bit texels:
    each channel rounded to its bits, then widened by bit replication, which is what
    llvmpipe samples (Mesa unpacks them to 8 bits that way).  DEVIATION: ES 3.0 §2.1.6
    would give v / 31 exactly; the two differ by at most 1/255."""
    if fmt.storage == UNORM8:
        x = np.clip(np.nan_to_num(rgba), 0.0, 1.0)
        if not fmt.bits:
            return np.round(x * 255.0).astype(np.uint8)
        # Mesa converts to b bits through 8: round(x * 255), then round(v8 * (2^b - 1)
        # / 255) (measured: all 1024 10-bit values, RGB5_A1 <- 2_10_10_10_REV; no
        # ties occur); for 8-bit sources the same as rounding x to b bits directly.
        # The result is one of the two nearest b-bit values, which ES 3.0 §2.1.6.2
        # allows (rounding to nearest is only preferred), so pygl does as Mesa does.
        v8 = np.round(x * 255.0)
        out = np.empty(x.shape, dtype=np.uint8)
        for c, b in enumerate(fmt.bits):
            if b == 0:
                out[..., c] = 255
                continue
            q = np.round(v8[..., c] * ((1 << b) - 1) / 255.0).astype(np.int64)
            out[..., c] = expand_bits(q, b)
        return out
    if fmt.storage == INT32:
        return np.clip(rgba, -2**31, 2**31 - 1).astype(np.int32)
    if fmt.storage == UINT32:
        return np.clip(rgba, 0, 2**32 - 1).astype(np.uint32)
    x = rgba.astype(np.float64)
    if fmt.kind == "unorm":                           # packed unorm formats
        x = np.clip(np.nan_to_num(x), 0.0, 1.0)
        for c, b in enumerate(fmt.bits):
            if b:
                x[..., c] = np.round(x[..., c] * ((1 << b) - 1)) / ((1 << b) - 1)
    elif fmt.kind == "snorm":
        x = np.round(np.clip(np.nan_to_num(x), -1.0, 1.0) * 127.0) / 127.0
    elif fmt.kind == "srgb":
        # alpha: code * float32(1 / 255), as llvmpipe converts an 8-bit unorm
        # (measured: 126 of the 256 codes differ from the correctly rounded code / 255
        # by an ulp, which LINEAR filtering can carry to the output).  RGB: ES 3.0 eq.
        # 3.26.  DEVIATION: llvmpipe decodes with a cubic (lp_bld_format_srgb.c), e.g.
        # 117 -> 45.58 / 255 where eq. 3.26 gives 45.36 / 255; kept exact here because
        # csrc's pgl_srgb_decode (rendered sRGB texels) is generated from this function.
        codes = np.round(np.clip(np.nan_to_num(x), 0.0, 1.0) * 255.0)
        x = codes.astype(np.float32) * (np.float32(1) / np.float32(255))
        x[..., :3] = _srgb_to_linear(codes[..., :3] / 255.0)
    elif fmt.kind == "depth":
        b = fmt.bits[0]
        d = np.clip(np.nan_to_num(x[..., 0]), 0.0, 1.0)
        if b < 32:
            d = np.round(d * ((1 << b) - 1)) / ((1 << b) - 1)
        x[..., 0] = d
    elif fmt.bits == "16":
        # Measured on llvmpipe 22.3 (4096 random float32 each, bit-exact): a FLOAT
        # upload to RGBA16F rounds toward zero (-690.89 -> -690.5), as its render
        # target writes to every 16F format do; R16F / RG16F / RGB16F uploads round
        # to nearest even.  (Which Mesa upload path makes RGBA differ: not traced.)
        with np.errstate(over="ignore"):              # overflow: +-inf (nearest)
            x = _half_rtz(x) if fmt.base == "RGBA" else x.astype(np.float16)
    elif fmt.bits == "11_11_10":
        for c, mb in enumerate((6, 6, 5)):
            x[..., c] = _round_ufloat(x[..., c], mb)
    elif fmt.bits == "9e5":
        x[..., :3] = _rgb9e5(x[..., :3])
    return x.astype(np.float32)
