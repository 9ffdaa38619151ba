"""What a browser converts before GL sees texture data: the ES 3.0 3.7.4 pixel sizes,
the WebGL 1 luminance formats' stand-ins and swizzles, PREMULTIPLY_ALPHA_WEBGL on rows,
and image sources (PIL images, H x W x C arrays) converted to an upload's format and
type (WebGL 1.0 section 5.14.8, WebGL 2.0 sections 5.35-5.38)."""
from __future__ import annotations

import numpy as np

from . import gles3

E = gles3.ENUMS

_COMPONENTS = {"RED": 1, "RG": 2, "RGB": 3, "RGBA": 4, "LUMINANCE": 1, "ALPHA": 1,
               "LUMINANCE_ALPHA": 2, "RED_INTEGER": 1, "RG_INTEGER": 2, "RGB_INTEGER": 3,
               "RGBA_INTEGER": 4, "DEPTH_COMPONENT": 1, "DEPTH_STENCIL": 1}
_COMPONENTS = {E[k]: v for k, v in _COMPONENTS.items()}
_HALF_FLOAT_OES = 0x8D61
_TYPE_BYTES = {"UNSIGNED_BYTE": 1, "BYTE": 1, "UNSIGNED_SHORT": 2, "SHORT": 2,
               "UNSIGNED_INT": 4, "INT": 4, "HALF_FLOAT": 2, "FLOAT": 4}
_TYPE_BYTES = {E[k]: v for k, v in _TYPE_BYTES.items()}
_TYPE_BYTES[_HALF_FLOAT_OES] = 2
_PACKED_BYTES = {"UNSIGNED_SHORT_5_6_5": 2, "UNSIGNED_SHORT_4_4_4_4": 2,
                 "UNSIGNED_SHORT_5_5_5_1": 2, "UNSIGNED_INT_2_10_10_10_REV": 4,
                 "UNSIGNED_INT_10F_11F_11F_REV": 4, "UNSIGNED_INT_5_9_9_9_REV": 4,
                 "UNSIGNED_INT_24_8": 4, "FLOAT_32_UNSIGNED_INT_24_8_REV": 8}
_PACKED_BYTES = {E[k]: v for k, v in _PACKED_BYTES.items()}
# the unsized WebGL 1 luminance formats: (format GL reads, swizzle)
_LUMINANCE_FORMATS = {E["LUMINANCE"]: ("RED", ("RED", "RED", "RED", "ONE")),
                      E["ALPHA"]: ("RED", ("ZERO", "ZERO", "ZERO", "RED")),
                      E["LUMINANCE_ALPHA"]: ("RG", ("RED", "RED", "RED", "GREEN"))}
_IDENTITY = ("RED", "GREEN", "BLUE", "ALPHA")
# the sized format standing in for an unsized luminance format, by upload type
_LUMINANCE_SIZED = {("RED", "b"): "R8", ("RG", "b"): "RG8", ("RED", "h"): "R16F",
                    ("RG", "h"): "RG16F", ("RED", "f"): "R32F", ("RG", "f"): "RG32F"}
_PICK = {"RGBA": [0, 1, 2, 3], "RGB": [0, 1, 2], "RG": [0, 1], "RED": [0],
         "LUMINANCE": [0], "ALPHA": [3], "LUMINANCE_ALPHA": [0, 3],
         "RGBA_INTEGER": [0, 1, 2, 3], "RGB_INTEGER": [0, 1, 2], "RG_INTEGER": [0, 1],
         "RED_INTEGER": [0]}
_PICK = {E[k]: v for k, v in _PICK.items()}
# 16-bit packed types: the bits of each component, first component in the high bits
_PACKED_SHORTS = {E["UNSIGNED_SHORT_5_6_5"]: (5, 6, 5), E["UNSIGNED_SHORT_4_4_4_4"]:
                  (4, 4, 4, 4), E["UNSIGNED_SHORT_5_5_5_1"]: (5, 5, 5, 1)}


def _gl_format(format):
    return E[_LUMINANCE_FORMATS[format][0]] if format in _LUMINANCE_FORMATS else format


def _gl_type(type):
    return E["HALF_FLOAT"] if type == _HALF_FLOAT_OES else type


def _luminance_storage(internalformat, type):
    """(internalformat GL gets, swizzle) of an upload's internalformat."""
    if internalformat not in _LUMINANCE_FORMATS:
        return internalformat, _IDENTITY
    base, swizzle = _LUMINANCE_FORMATS[internalformat]
    kind = {E["FLOAT"]: "f", E["HALF_FLOAT"]: "h", _HALF_FLOAT_OES: "h"}.get(type, "b")
    return E[_LUMINANCE_SIZED[(base, kind)]], swizzle


def _pixel_bytes(format, type):
    """(bytes per pixel, bytes per element) of ES 3.0 3.7.4."""
    if type in _PACKED_BYTES:
        return _PACKED_BYTES[type], _PACKED_BYTES[type]
    return _COMPONENTS[format] * _TYPE_BYTES[type], _TYPE_BYTES[type]


def _premultiply_rows(rows, format, type):
    """PREMULTIPLY_ALPHA_WEBGL on h x bytes rows (formats with alpha; others as they
    are).  8-bit: round(c * a / 255), exactly ((c * a + 127) // 255)."""
    n = {E["RGBA"]: 4, E["LUMINANCE_ALPHA"]: 2}.get(format)
    if n is None:
        return rows
    dtype = {E["UNSIGNED_BYTE"]: np.uint8, E["FLOAT"]: np.float32,
             E["HALF_FLOAT"]: np.float16, _HALF_FLOAT_OES: np.float16}.get(type)
    if dtype is None:
        raise NotImplementedError("the reference premultiplies 8-bit and float data only")
    px = rows.copy().view(dtype).reshape(rows.shape[0], -1, n)
    if dtype == np.uint8:
        a = px[..., -1:].astype(np.uint32)
        px[..., :-1] = (px[..., :-1] * a + 127) // 255
    else:
        px[..., :-1] *= px[..., -1:]
    return px.reshape(rows.shape[0], -1).view(np.uint8)


def _is_image_source(x):
    """A PIL image or an H x W x C array (1-D/2-D arrays are ArrayBufferViews)."""
    if hasattr(x, "getbands") and hasattr(x, "convert"):
        return True
    return isinstance(x, np.ndarray) and x.ndim == 3


def _image_rgba(x):
    """An image source as H x W x 4, top row first: uint8, or float32 for float
    arrays (C = 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA)."""
    if hasattr(x, "getbands") and hasattr(x, "convert"):
        x = np.asarray(x.convert("RGBA"))
    a = np.asarray(x)
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4) or \
            not (a.dtype == np.uint8 or a.dtype.kind == "f"):
        raise TypeError(f"an image source must be H x W x C uint8 or float, got "
                        f"{a.shape} {a.dtype}")
    a = a if a.dtype == np.uint8 else a.astype(np.float32)
    one = 255 if a.dtype == np.uint8 else 1.0
    out = np.full(a.shape[:2] + (4,), one, a.dtype)
    c = a.shape[2]
    out[..., :3] = a[..., :3] if c >= 3 else a[..., :1]
    if c in (2, 4):
        out[..., 3] = a[..., c - 1]
    return out


def _convert_image(imgs, format, type, premultiply):
    """d x h x w x 4 image pixels as tight (format, type) data.  Conversions as
    Chromium and Firefox do them (WebGL leaves them open): 8-bit values to the packed
    16-bit types by truncation (c >> (8 - bits)), float to 8 bits rounded."""
    if premultiply:
        if imgs.dtype == np.uint8:
            a = imgs[..., 3:].astype(np.uint32)
            imgs = np.concatenate([((imgs[..., :3] * a + 127) // 255).astype(np.uint8),
                                   imgs[..., 3:]], axis=-1)
        else:
            imgs = np.concatenate([imgs[..., :3] * imgs[..., 3:], imgs[..., 3:]], axis=-1)
    comp = imgs[..., _PICK[format]]
    as8 = comp if comp.dtype == np.uint8 else \
        np.round(np.clip(comp, 0, 1) * 255).astype(np.uint8)
    if type == E["UNSIGNED_BYTE"]:
        return np.ascontiguousarray(as8).reshape(-1)
    if type in (E["FLOAT"], E["HALF_FLOAT"], _HALF_FLOAT_OES):
        f = comp.astype(np.float32) / 255 if comp.dtype == np.uint8 else comp
        dt = np.float32 if type == E["FLOAT"] else np.float16
        return np.ascontiguousarray(f.astype(dt)).reshape(-1)
    if type in _PACKED_SHORTS:
        out = np.zeros(as8.shape[:-1], np.uint32)
        for i, bits in enumerate(_PACKED_SHORTS[type]):
            out = (out << bits) | (as8[..., i].astype(np.uint32) >> (8 - bits))
        return out.astype(np.uint16).reshape(-1)
    raise NotImplementedError(f"the reference converts no image source to type 0x{type:x}")
