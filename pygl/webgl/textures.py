"""Textures and samplers: the WebGL calls (ES 3.0 §3.7-3.8, WebGL 1.0 §5.14.8, WebGL
2.0 §3.7.6, §5.35-5.38), texture completeness (ES 3.0 §3.8.13) and the per-draw
descriptors the C sampler reads (pgl_texture in csrc/pgl_api.h).

Storage: each image (face, level) is a numpy array (depth, height, width, 4) in the
class the C sampler reads -- uint8 for 8-bit unorm formats and the 16-bit packed ones,
float32 for every other float format (already quantized to the format:
texture_formats.quantize), int32 / uint32 for integer formats.  Uploads are decoded with numpy once; a draw hands C
pointers to these arrays (a cube level's 6 faces are packed into one array, cached
until a face changes).

Image sources: a PIL.Image, a H x W x C numpy array (C = 1 gray, 2 gray+alpha, 3 RGB,
4 RGBA; uint8 0..255 or float 0..1) or any object numpy turns into one.  In the sized
(9-argument) texImage2D form a 3-D numpy array is an image source; 1-D and 2-D arrays
are ArrayBufferViews of raw pixel data.  Image sources are unpremultiplied; pixel store
parameters apply as WebGL 2.0 §5.35 says: FLIP_Y and PREMULTIPLY_ALPHA to every 2D
upload, SKIP_PIXELS/ROWS select the sub-rectangle of an image source, ALIGNMENT and
ROW_LENGTH only apply to ArrayBufferViews.  UNPACK_COLORSPACE_CONVERSION_WEBGL has no
effect: a PIL image's pixels are taken as they are (no ICC profile is applied), which is
what BROWSER_DEFAULT_WEBGL gives for an sRGB image on an sRGB canvas.

Memory: the texel storage of one context is limited to MAX_TEXTURE_BYTES; an upload
past it records OUT_OF_MEMORY and changes nothing.
"""
import weakref

import numpy as np

from .. import constants as GL
from .._core import ffi, lib
from . import args
from . import texture_formats as F
from .depth_attachments import sync_depth_texels
from .extensions import MAX_ANISOTROPY, TEXTURE_MAX_ANISOTROPY_EXT
from .objects import WebGLObject

MAX_TEXTURE_BYTES = 1 << 30
MAX_LEVEL_2D = 14            # log2(MAX_TEXTURE_SIZE 16384)
MAX_LEVEL_3D = 11            # log2(MAX_3D_TEXTURE_SIZE 2048)
MAX_SIZE_2D, MAX_SIZE_3D, MAX_LAYERS = 16384, 2048, 2048

CUBE_FACES = tuple(GL.TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
TARGET_INDEX = {GL.TEXTURE_2D: lib.PGL_TEX_2D, GL.TEXTURE_CUBE_MAP: lib.PGL_TEX_CUBE,
                GL.TEXTURE_3D: lib.PGL_TEX_3D, GL.TEXTURE_2D_ARRAY: lib.PGL_TEX_2D_ARRAY}
BINDING_PNAMES = {GL.TEXTURE_BINDING_2D: GL.TEXTURE_2D,
                  GL.TEXTURE_BINDING_CUBE_MAP: GL.TEXTURE_CUBE_MAP,
                  GL.TEXTURE_BINDING_3D: GL.TEXTURE_3D,
                  GL.TEXTURE_BINDING_2D_ARRAY: GL.TEXTURE_2D_ARRAY}
STORAGE_CLASS = {F.UNORM8: lib.PGL_TEXEL_UNORM8, F.FLOAT32: lib.PGL_TEXEL_FLOAT32,
                 F.INT32: lib.PGL_TEXEL_INT32, F.UINT32: lib.PGL_TEXEL_UINT32}
STORAGE_DTYPE = {F.UNORM8: np.uint8, F.FLOAT32: np.float32, F.INT32: np.int32,
                 F.UINT32: np.uint32}

# sampler uniform type -> (texture target, value kind, shadow)
SAMPLER_TYPES = {
    GL.SAMPLER_2D: (GL.TEXTURE_2D, "float", False),
    GL.SAMPLER_CUBE: (GL.TEXTURE_CUBE_MAP, "float", False),
    GL.SAMPLER_3D: (GL.TEXTURE_3D, "float", False),
    GL.SAMPLER_2D_ARRAY: (GL.TEXTURE_2D_ARRAY, "float", False),
    GL.SAMPLER_2D_SHADOW: (GL.TEXTURE_2D, "float", True),
    GL.SAMPLER_CUBE_SHADOW: (GL.TEXTURE_CUBE_MAP, "float", True),
    GL.SAMPLER_2D_ARRAY_SHADOW: (GL.TEXTURE_2D_ARRAY, "float", True),
    GL.INT_SAMPLER_2D: (GL.TEXTURE_2D, "int", False),
    GL.INT_SAMPLER_CUBE: (GL.TEXTURE_CUBE_MAP, "int", False),
    GL.INT_SAMPLER_3D: (GL.TEXTURE_3D, "int", False),
    GL.INT_SAMPLER_2D_ARRAY: (GL.TEXTURE_2D_ARRAY, "int", False),
    GL.UNSIGNED_INT_SAMPLER_2D: (GL.TEXTURE_2D, "uint", False),
    GL.UNSIGNED_INT_SAMPLER_CUBE: (GL.TEXTURE_CUBE_MAP, "uint", False),
    GL.UNSIGNED_INT_SAMPLER_3D: (GL.TEXTURE_3D, "uint", False),
    GL.UNSIGNED_INT_SAMPLER_2D_ARRAY: (GL.TEXTURE_2D_ARRAY, "uint", False),
}

# ------------------------------------------------------------- parameters --
MIN_FILTERS = frozenset((GL.NEAREST, GL.LINEAR, GL.NEAREST_MIPMAP_NEAREST,
                         GL.LINEAR_MIPMAP_NEAREST, GL.NEAREST_MIPMAP_LINEAR,
                         GL.LINEAR_MIPMAP_LINEAR))
NEAREST_ONLY = frozenset((GL.NEAREST, GL.NEAREST_MIPMAP_NEAREST))
WRAPS = frozenset((GL.REPEAT, GL.CLAMP_TO_EDGE, GL.MIRRORED_REPEAT))
COMPARE_FUNCS = frozenset((GL.NEVER, GL.LESS, GL.EQUAL, GL.LEQUAL, GL.GREATER,
                           GL.NOTEQUAL, GL.GEQUAL, GL.ALWAYS))
# pname -> allowed enum values (None: a number: a level (int >= 0) or a LOD (float))
SAMPLING_PARAMS_1 = {GL.TEXTURE_MIN_FILTER: MIN_FILTERS,
                     GL.TEXTURE_MAG_FILTER: frozenset((GL.NEAREST, GL.LINEAR)),
                     GL.TEXTURE_WRAP_S: WRAPS, GL.TEXTURE_WRAP_T: WRAPS}
SAMPLING_PARAMS_2 = dict(SAMPLING_PARAMS_1)
SAMPLING_PARAMS_2.update({
    GL.TEXTURE_WRAP_R: WRAPS, GL.TEXTURE_MIN_LOD: None, GL.TEXTURE_MAX_LOD: None,
    GL.TEXTURE_COMPARE_MODE: frozenset((GL.NONE, GL.COMPARE_REF_TO_TEXTURE)),
    GL.TEXTURE_COMPARE_FUNC: COMPARE_FUNCS})
TEXTURE_PARAMS_2 = dict(SAMPLING_PARAMS_2)
TEXTURE_PARAMS_2.update({GL.TEXTURE_BASE_LEVEL: None, GL.TEXTURE_MAX_LEVEL: None})
FLOAT_PARAMS = frozenset((GL.TEXTURE_MIN_LOD, GL.TEXTURE_MAX_LOD))
DEFAULT_PARAMS = {GL.TEXTURE_MIN_FILTER: GL.NEAREST_MIPMAP_LINEAR,
                  GL.TEXTURE_MAG_FILTER: GL.LINEAR, GL.TEXTURE_WRAP_S: GL.REPEAT,
                  GL.TEXTURE_WRAP_T: GL.REPEAT, GL.TEXTURE_WRAP_R: GL.REPEAT,
                  GL.TEXTURE_MIN_LOD: -1000.0, GL.TEXTURE_MAX_LOD: 1000.0,
                  GL.TEXTURE_BASE_LEVEL: 0, GL.TEXTURE_MAX_LEVEL: 1000,
                  GL.TEXTURE_COMPARE_MODE: GL.NONE, GL.TEXTURE_COMPARE_FUNC: GL.LEQUAL,
                  TEXTURE_MAX_ANISOTROPY_EXT: 1.0}


class TextureImage:
    """One (face, level) image: its size, format and texels (depth, h, w, 4)."""
    __slots__ = ("width", "height", "depth", "internalformat", "fmt", "data")

    def __init__(self, width, height, depth, internalformat, fmt):
        self.width, self.height, self.depth = width, height, depth
        self.internalformat, self.fmt = internalformat, fmt
        self.data = np.zeros((depth, height, width, 4), dtype=STORAGE_DTYPE[fmt.storage])


class WebGLTexture(WebGLObject):
    __slots__ = ("_target", "_images", "_params", "_immutable", "_immutable_levels",
                 "_version", "_cube_cache")

    def __init__(self, ctx):
        super().__init__(ctx)
        self._target = None          # fixed by the first bind (ES 3.0 §3.8.1)
        self._images = {}            # (face 0..5, level) -> TextureImage
        self._params = dict(DEFAULT_PARAMS)
        self._immutable = False
        self._immutable_levels = 0
        self._version = 0            # bumped on every change: draw-side caches
        self._cube_cache = {}        # level -> ((version), packed (6, h, w, 4))

    def _changed(self):
        self._version += 1
        self._cube_cache.clear()


class WebGLSampler(WebGLObject):
    __slots__ = ("_params", "_version")

    def __init__(self, ctx):
        super().__init__(ctx)
        self._version = 0            # bumped by samplerParameter: draw-side caches
        self._params = {k: v for k, v in DEFAULT_PARAMS.items()
                        if k not in (GL.TEXTURE_BASE_LEVEL, GL.TEXTURE_MAX_LEVEL)}


def _is_pot(n):
    return n > 0 and n & (n - 1) == 0


def _image_bytes(w, h, d, fmt):
    return w * h * d * (4 if fmt.storage == F.UNORM8 else 16)


# ------------------------------------------------------------- image sources --

def _is_image_source(x):
    """PIL images and 3-D array-likes (not plain buffers / typed arrays)."""
    if x is None or isinstance(x, (int, float, bytes, bytearray, memoryview)):
        return False
    if hasattr(x, "getbands") and hasattr(x, "convert"):      # PIL.Image.Image
        return True
    if isinstance(x, np.ndarray):
        return x.ndim == 3
    return hasattr(x, "__array__") or hasattr(x, "__array_interface__")


def _image_pixels(x, what):
    """An image source -> (H, W, 4) RGBA, top row first: uint8 for 8-bit images (kept
    as bytes: the common upload stays integer), float64 for float images (values as
    they are)."""
    if hasattr(x, "getbands") and hasattr(x, "convert"):
        x = np.asarray(x.convert("RGBA"))
    a = np.asarray(x)
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4):
        raise TypeError(f"{what}: an image source must be H x W x C with C in 1..4, "
                        f"got shape {a.shape}")
    if a.dtype != np.uint8 and a.dtype.kind != "f":
        raise TypeError(f"{what}: an image source must be uint8 or float, got {a.dtype}")
    v = a if a.dtype == np.uint8 else a.astype(np.float64)
    c = a.shape[2]
    if c == 4:
        return np.ascontiguousarray(v)
    out = np.empty(a.shape[:2] + (4,), dtype=v.dtype)
    out[..., 3] = 255 if v.dtype == np.uint8 else 1.0
    if c <= 2:
        out[..., :3] = v[..., :1]
        if c == 2:
            out[..., 3] = v[..., 1]
    else:
        out[..., :3] = v
    return out


def _format_components(rgba, format):
    """RGBA pixels -> the components of `format` (what a browser converts an image to)."""
    pick = {GL.RGBA: [0, 1, 2, 3], GL.RGB: [0, 1, 2], GL.RG: [0, 1], GL.RED: [0],
            GL.LUMINANCE: [0], GL.ALPHA: [3], GL.LUMINANCE_ALPHA: [0, 3],
            GL.RGBA_INTEGER: [0, 1, 2, 3], GL.RGB_INTEGER: [0, 1, 2], GL.RG_INTEGER: [0, 1],
            GL.RED_INTEGER: [0]}[format]
    return rgba[..., pick]


def _premultiply(comp, format):
    """UNPACK_PREMULTIPLY_ALPHA_WEBGL on decoded components (formats with alpha)."""
    if format == GL.RGBA:
        comp = comp.copy()
        comp[..., :3] *= comp[..., 3:4]
    elif format == GL.LUMINANCE_ALPHA:
        comp = comp.copy()
        comp[..., 0] *= comp[..., 1]
    return comp


# -------------------------------------------------------------------- the API --

class TextureMixin:
    """Texture objects, units and the WebGL 1 texture calls (WebGL 2 adds Texture2Mixin)."""

    def _init_textures(self):
        units = self._limits[GL.MAX_COMBINED_TEXTURE_IMAGE_UNITS]
        self._tex_units = [dict.fromkeys(self._texture_targets()) for _ in range(units)]
        self._sampler_units = [None] * units
        self._textures = weakref.WeakSet()   # live textures: the memory budget

    def _texture_targets(self):
        return (GL.TEXTURE_2D, GL.TEXTURE_CUBE_MAP) + (
            (GL.TEXTURE_3D, GL.TEXTURE_2D_ARRAY) if self._webgl2 else ())

    def _unit(self):
        return self._tex_units[self._state.active_texture - GL.TEXTURE0]

    def _texture_binding(self, pname):
        target = BINDING_PNAMES.get(pname)
        return self._unit().get(target)

    # ------------------------------------------------------------ objects --
    def createTexture(self):
        t = WebGLTexture(self)
        self._textures.add(t)
        return t

    def _texture_bytes(self):
        """Texel storage of the live textures (a texture the program dropped without
        deleteTexture stops counting when Python collects it, as a browser's GC frees
        it).  A deleted texture stops counting too, though a framebuffer that is not
        bound may still hold its images (ES 3.0 §4.4.2.3) until it lets them go."""
        return sum(i.data.nbytes for t in self._textures if not t._deleted
                   for i in t._images.values())

    def isTexture(self, texture):
        texture = args.obj(texture, WebGLTexture, "isTexture")
        return (texture is not None and self._owns(texture) and not texture._deleted
                and texture._target is not None)

    def deleteTexture(self, texture):
        texture = args.obj(texture, WebGLTexture, "deleteTexture")
        if texture is None or not self._check_owned(texture) or texture._deleted:
            return
        texture._deleted = True
        for unit in self._tex_units:      # ES 3.0 §3.8.1: unbound from every unit
            for target, bound in unit.items():
                if bound is texture:
                    unit[target] = None
        # the images stay: a framebuffer that is not bound keeps its attachment and so
        # the storage (ES 3.0 §4.4.2.3); the object goes when nothing refers to it
        texture._changed()

    def bindTexture(self, target, texture):
        target = args.uint32(target)
        texture = args.obj(texture, WebGLTexture, "bindTexture")
        if target not in self._texture_targets():
            return self._error(GL.INVALID_ENUM)
        if texture is not None:
            if not self._check_bindable(texture):
                return
            if texture._target not in (None, target):
                return self._error(GL.INVALID_OPERATION)
            texture._target = target
        self._unit()[target] = texture

    def _bound_texture(self, target):
        """The texture of the active unit for a (face) target, or None with the error."""
        tex = self._unit().get(GL.TEXTURE_CUBE_MAP if target in CUBE_FACES else target)
        if tex is None:
            self._error(GL.INVALID_OPERATION)
        return tex

    # --------------------------------------------------------- parameters --
    def _param_table(self):
        return TEXTURE_PARAMS_2 if self._webgl2 else SAMPLING_PARAMS_1

    def _check_param(self, table, pname, value):
        """The value to store, or None after recording the error."""
        if pname == TEXTURE_MAX_ANISOTROPY_EXT and \
                self._extension_enabled("EXT_texture_filter_anisotropic"):
            if not float(value) >= 1.0:          # the extension: INVALID_VALUE below 1
                return self._error(GL.INVALID_VALUE)
            return min(float(value), MAX_ANISOTROPY)
        if pname not in table:
            return self._error(GL.INVALID_ENUM)
        allowed = table[pname]
        if pname in FLOAT_PARAMS:
            return float(value)
        v = int(round(value)) if isinstance(value, float) and value == value else value
        if not isinstance(v, int):
            return self._error(GL.INVALID_ENUM)
        if allowed is None:                        # BASE_LEVEL, MAX_LEVEL
            if v < 0:
                return self._error(GL.INVALID_VALUE)
            return v
        if v not in allowed:
            return self._error(GL.INVALID_ENUM)
        return v

    def texParameteri(self, target, pname, param):
        self._tex_parameter(target, pname, args.int32(param))

    def texParameterf(self, target, pname, param):
        self._tex_parameter(target, pname, args.float32(param))

    def _tex_parameter(self, target, pname, value):
        target, pname = args.uint32(target), args.uint32(pname)
        if target not in self._texture_targets():
            return self._error(GL.INVALID_ENUM)
        tex = self._bound_texture(target)
        if tex is None:
            return
        v = self._check_param(self._param_table(), pname, value)
        if v is None:
            return
        tex._params[pname] = v
        tex._changed()

    def getTexParameter(self, target, pname):
        target, pname = args.uint32(target), args.uint32(pname)
        if target not in self._texture_targets():
            return self._error(GL.INVALID_ENUM)
        table = self._param_table()
        immutable_pnames = (GL.TEXTURE_IMMUTABLE_FORMAT, GL.TEXTURE_IMMUTABLE_LEVELS) \
            if self._webgl2 else ()
        if self._extension_enabled("EXT_texture_filter_anisotropic"):
            immutable_pnames += (TEXTURE_MAX_ANISOTROPY_EXT,)
        if pname not in table and pname not in immutable_pnames:
            return self._error(GL.INVALID_ENUM)
        tex = self._bound_texture(target)
        if tex is None:
            return None
        if pname == GL.TEXTURE_IMMUTABLE_FORMAT:
            return tex._immutable
        if pname == GL.TEXTURE_IMMUTABLE_LEVELS:
            return tex._immutable_levels
        return tex._params[pname]

    # ------------------------------------------------------------ uploads --
    def _level_limit(self, target):
        return MAX_LEVEL_3D if target == GL.TEXTURE_3D else MAX_LEVEL_2D

    def _image_target_ok(self, target, dims):
        """Targets of texImage2D (dims 2) / texImage3D (dims 3)."""
        if dims == 2:
            return target == GL.TEXTURE_2D or target in CUBE_FACES
        return self._webgl2 and target in (GL.TEXTURE_3D, GL.TEXTURE_2D_ARRAY)

    def _size_error(self, target, level, w, h, d):
        """INVALID_VALUE checks of level and size (ES 3.0 §3.8.3), 0 if fine."""
        if level < 0 or level > self._level_limit(target):
            return GL.INVALID_VALUE
        if w < 0 or h < 0 or d < 0:
            return GL.INVALID_VALUE
        if target == GL.TEXTURE_3D:
            limit = MAX_SIZE_3D >> level
            if max(w, h, d) > limit:
                return GL.INVALID_VALUE
        else:
            if max(w, h) > MAX_SIZE_2D >> level:
                return GL.INVALID_VALUE
            if target == GL.TEXTURE_2D_ARRAY and d > MAX_LAYERS:
                return GL.INVALID_VALUE
        if target in CUBE_FACES and w != h:
            return GL.INVALID_VALUE
        if not self._webgl2 and level > 0 and not (_is_pot(w) and _is_pot(h)):
            return GL.INVALID_VALUE              # WebGL 1.0 §5.14.8: NPOT mipmaps
        return 0

    def _resolve_format(self, internalformat, format, type, target):
        """(Format, error): the effective internal format of a specification, or the
        error: INVALID_ENUM for an enum no table knows, INVALID_OPERATION for a
        combination the tables do not list."""
        webgl2 = self._webgl2
        exts = self._enabled_extensions()
        formats = F.FORMAT_ENUMS_2 if webgl2 else F.FORMAT_ENUMS_1
        types = F.TYPE_ENUMS_2 if webgl2 else F.TYPE_ENUMS_1
        if "OES_texture_float" in exts:
            types = types | {GL.FLOAT}
        if "OES_texture_half_float" in exts:
            types = types | {F.HALF_FLOAT_OES}
        if "WEBGL_depth_texture" in exts:
            types = types | {GL.UNSIGNED_SHORT, GL.UNSIGNED_INT, F.UNSIGNED_INT_24_8_WEBGL}
        if format not in formats or type not in types:
            return None, GL.INVALID_ENUM
        if webgl2 and internalformat in F.TABLE_2:
            fmt, pairs = F.TABLE_2[internalformat]
            if type not in pairs.get(format, ()):
                return None, GL.INVALID_OPERATION
        elif internalformat in F._UNSIZED_BASE or internalformat in F.DEPTH_FORMATS_1:
            if internalformat != format:
                return None, GL.INVALID_OPERATION
            fmt = F.unsized_format(internalformat, type, exts)
            if fmt is None:
                return None, GL.INVALID_OPERATION
        else:
            return None, GL.INVALID_ENUM
        if fmt.kind == "depth":
            if target == GL.TEXTURE_3D:
                return None, GL.INVALID_OPERATION     # ES 3.0 §3.8.3
            if not webgl2 and target != GL.TEXTURE_2D:
                return None, GL.INVALID_OPERATION     # WEBGL_depth_texture: 2D only
        return fmt, 0

    def _face_level(self, target, level):
        face = target - GL.TEXTURE_CUBE_MAP_POSITIVE_X if target in CUBE_FACES else 0
        return face, level

    def _store_image(self, tex, target, level, img):
        """Replaces the image at (face, level), within the memory budget."""
        key = self._face_level(target, level)
        old = tex._images.get(key)
        delta = img.data.nbytes - (old.data.nbytes if old is not None else 0)
        if self._texture_bytes() + delta > MAX_TEXTURE_BYTES:
            return self._error(GL.OUT_OF_MEMORY)
        tex._images[key] = img
        tex._changed()
        return img

    def _fits_budget(self, tex, target, level, w, h, d, fmt):
        """Whether replacing the image at (target, level) by a w x h x d one of fmt stays
        within MAX_TEXTURE_BYTES; records OUT_OF_MEMORY if not (before allocating)."""
        old = tex._images.get(self._face_level(target, level))
        old_bytes = old.data.nbytes if old is not None else 0
        if self._texture_bytes() - old_bytes + _image_bytes(w, h, d, fmt) > MAX_TEXTURE_BYTES:
            self._error(GL.OUT_OF_MEMORY)
            return False
        return True

    def texImage2D(self, target, level, internalformat, *rest):
        if len(rest) == 3:                 # (format, type, source)
            format, type, source = rest
            pixels = _image_pixels(source, "texImage2D")
            h, w = pixels.shape[:2]
            self._tex_image(2, target, level, internalformat, w, h, 1, 0, format, type,
                            ("image", pixels, True))
            return
        if len(rest) not in (6, 7):
            raise TypeError("texImage2D: wrong number of arguments")
        width, height, border, format, type, pixels = rest[:6]
        src_offset = rest[6] if len(rest) == 7 else 0
        self._tex_image(2, target, level, internalformat, width, height, 1, border,
                        format, type, self._source(pixels, src_offset, "texImage2D"))

    def texSubImage2D(self, target, level, xoffset, yoffset, *rest):
        if len(rest) == 3:
            format, type, source = rest
            pixels = _image_pixels(source, "texSubImage2D")
            h, w = pixels.shape[:2]
            self._tex_sub_image(2, target, level, xoffset, yoffset, 0, w, h, 1, format,
                                type, ("image", pixels, True))
            return
        if len(rest) not in (5, 6):
            raise TypeError("texSubImage2D: wrong number of arguments")
        width, height, format, type, pixels = rest[:5]
        src_offset = rest[5] if len(rest) == 6 else 0
        src = self._source(pixels, src_offset, "texSubImage2D")
        if src[0] == "none":
            if self._webgl2:
                raise TypeError("texSubImage2D: pixels must not be None")
            return self._error(GL.INVALID_VALUE)
        self._tex_sub_image(2, target, level, xoffset, yoffset, 0, width, height, 1,
                            format, type, src)

    def _source(self, pixels, src_offset, what):
        """Classifies a pixel argument: ("none",), ("view", uint8 bytes, dtype),
        ("pbo", offset), ("image", rgba, sized)."""
        if pixels is None:
            return ("none",)
        if self._webgl2 and isinstance(pixels, (int, np.integer)) and \
                not isinstance(pixels, bool):
            return ("pbo", args.int64(pixels))
        if _is_image_source(pixels) and not (isinstance(pixels, np.ndarray)
                                             and pixels.ndim < 3):
            return ("image", _image_pixels(pixels, what), False)
        if not args.is_buffer_source(pixels):
            raise TypeError(f"{what}: pixels must be an ArrayBufferView, an image "
                            f"source or None")
        view, itemsize = args.view_bytes(pixels, what)
        off = args.uint32(src_offset) * itemsize if self._webgl2 else 0
        return ("view", view, args.dtype_of(pixels), off)

    def _tex_image(self, dims, target, level, internalformat, width, height, depth, border,
                   format, type, src):
        what = "texImage2D" if dims == 2 else "texImage3D"
        target, level = args.uint32(target), args.int32(level)
        internalformat = args.uint32(internalformat)
        w, h, d = args.int32(width), args.int32(height), args.int32(depth)
        border, format, type = args.int32(border), args.uint32(format), args.uint32(type)
        if not self._image_target_ok(target, dims):
            return self._error(GL.INVALID_ENUM)
        fmt, err = self._resolve_format(internalformat, format, type, target)
        if err == GL.INVALID_ENUM:
            return self._error(err)
        err2 = self._size_error(target, level, w, h, d)
        if err2:
            return self._error(err2)
        if border != 0:
            return self._error(GL.INVALID_VALUE)
        if err:
            return self._error(err)
        tex = self._bound_texture(target)
        if tex is None:
            return
        if tex._immutable:
            return self._error(GL.INVALID_OPERATION)
        if fmt.kind == "depth" and not self._webgl2 and src[0] != "none":
            return self._error(GL.INVALID_OPERATION)    # WEBGL_depth_texture
        if not self._fits_budget(tex, target, level, w, h, d, fmt):
            return
        texels = self._unpack(dims, w, h, d, format, type, fmt, src, what)
        if texels is None:
            return
        img = TextureImage(w, h, d, internalformat, fmt)
        img.data[...] = texels
        self._store_image(tex, target, level, img)

    def _tex_sub_image(self, dims, target, level, x, y, z, width, height, depth, format,
                       type, src):
        what = "texSubImage2D" if dims == 2 else "texSubImage3D"
        target, level = args.uint32(target), args.int32(level)
        x, y, z = args.int32(x), args.int32(y), args.int32(z)
        w, h, d = args.int32(width), args.int32(height), args.int32(depth)
        format, type = args.uint32(format), args.uint32(type)
        if not self._image_target_ok(target, dims):
            return self._error(GL.INVALID_ENUM)
        formats = F.FORMAT_ENUMS_2 if self._webgl2 else F.FORMAT_ENUMS_1
        if format not in formats or type not in F.TYPES:
            return self._error(GL.INVALID_ENUM)
        if level < 0 or level > self._level_limit(target):
            return self._error(GL.INVALID_VALUE)
        tex = self._bound_texture(target)
        if tex is None:
            return
        img = tex._images.get(self._face_level(target, level))
        if img is None:
            return self._error(GL.INVALID_OPERATION)
        if min(x, y, z, w, h, d) < 0 or x + w > img.width or y + h > img.height or \
                z + d > img.depth:
            return self._error(GL.INVALID_VALUE)
        fmt, err = self._resolve_format(img.internalformat if img.fmt.sized
                                        else format, format, type, target)
        if err or fmt is None or fmt.storage != img.fmt.storage or \
                fmt.bits != img.fmt.bits or fmt.base != img.fmt.base:
            return self._error(GL.INVALID_ENUM if err == GL.INVALID_ENUM
                               else GL.INVALID_OPERATION)
        if img.fmt.kind == "depth" and not self._webgl2:
            return self._error(GL.INVALID_OPERATION)
        texels = self._unpack(dims, w, h, d, format, type, img.fmt, src, what)
        if texels is None:
            return
        sync_depth_texels(self, tex)
        img.data[z:z + d, y:y + h, x:x + w] = texels
        tex._changed()

    # ---------------------------------------------------------------- unpack --
    def _unpack(self, dims, w, h, d, format, type, fmt, src, what):
        """The (d, h, w, 4) stored texels of an upload, or None after the error."""
        store = self._state.pixel_store
        flip = store[GL.UNPACK_FLIP_Y_WEBGL]
        premul = store[GL.UNPACK_PREMULTIPLY_ALPHA_WEBGL]
        kind = src[0]
        pbo = self._buffer_bindings.get(GL.PIXEL_UNPACK_BUFFER) if self._webgl2 else None
        if kind == "pbo" and pbo is None:
            return self._error(GL.INVALID_OPERATION)
        if kind in ("view", "none") and pbo is not None:
            return self._error(GL.INVALID_OPERATION)    # WebGL 2.0 §5.36: a PBO is bound
        if kind == "image":
            return self._unpack_image(dims, w, h, d, format, type, fmt, src, flip, premul)
        if kind == "none":                  # WebGL: initialized to 0
            return _initial_texel(fmt)
        if (flip or premul) and (dims == 3 or kind == "pbo"):
            return self._error(GL.INVALID_OPERATION)     # WebGL 2.0 §5.35
        if kind == "view":
            _, data, dtype, off = src
            if dtype.name not in F.VIEW_DTYPES[type]:    # the view's type must match
                return self._error(GL.INVALID_OPERATION)
            if off > data.size:
                return self._error(GL.INVALID_VALUE)
            data = data[off:]
        else:
            offset = src[1]
            if offset < 0:
                return self._error(GL.INVALID_VALUE)
            if offset % np.dtype(F.TYPES[type][0]).itemsize:
                return self._error(GL.INVALID_OPERATION)
            data = pbo._data[offset:] if offset <= pbo._data.size else pbo._data[:0]
        raw = self._gather(data, dims, w, h, d, format, type)
        if raw is None:
            return None
        if flip:
            raw = raw[:, ::-1]
        if type == GL.UNSIGNED_BYTE and fmt.storage == F.UNORM8 and not fmt.bits and \
                not premul:
            # bytes into an 8-bit format: no conversion through float
            return F.to_rgba(raw, fmt.base, True, one=255)
        comp = F.decode(np.ascontiguousarray(raw), format, type)
        if premul:
            comp = _premultiply(comp, format)
        return self._finish(comp, format, fmt)

    def _gather(self, data, dims, w, h, d, format, type):
        """The (d, h, w, bytes per pixel) bytes of an upload from `data` under the
        unpack parameters (ES 3.0 §3.7.4), or None after INVALID_OPERATION when the
        data is too short or the parameters contradict (WebGL 2.0 §5.35)."""
        store = self._state.pixel_store
        get = store.get
        bpp, elem = F.pixel_bytes(format, type)
        align = store[GL.UNPACK_ALIGNMENT]
        row_len = get(GL.UNPACK_ROW_LENGTH, 0) or w
        skip_px, skip_rows = get(GL.UNPACK_SKIP_PIXELS, 0), get(GL.UNPACK_SKIP_ROWS, 0)
        img_h = (get(GL.UNPACK_IMAGE_HEIGHT, 0) or h) if dims == 3 else h
        skip_img = get(GL.UNPACK_SKIP_IMAGES, 0) if dims == 3 else 0
        if get(GL.UNPACK_ROW_LENGTH, 0) and skip_px + w > row_len:
            return self._error(GL.INVALID_OPERATION)
        if dims == 3 and get(GL.UNPACK_IMAGE_HEIGHT, 0) and skip_rows + h > img_h:
            return self._error(GL.INVALID_OPERATION)
        stride = row_len * bpp if elem >= align else -(-row_len * bpp // align) * align
        img_stride = stride * img_h
        if w == 0 or h == 0 or d == 0:
            return np.zeros((d, h, w, bpp), dtype=np.uint8)
        first = skip_img * img_stride + skip_rows * stride + skip_px * bpp
        need = first + (d - 1) * img_stride + (h - 1) * stride + w * bpp
        if need > data.size:
            return self._error(GL.INVALID_OPERATION)
        view = np.lib.stride_tricks.as_strided(
            data[first:], shape=(d, h, w * bpp), strides=(img_stride, stride, 1),
            writeable=False)
        return view.reshape(d, h, w, bpp)

    def _unpack_image(self, dims, w, h, d, format, type, fmt, src, flip, premul):
        """An image source upload (WebGL 2.0 §5.35): the sized form takes the
        sub-rectangle at (SKIP_PIXELS, SKIP_ROWS); 3D uploads take d images of height
        IMAGE_HEIGHT (or h) stacked vertically.  The image is first converted to
        `type`, as a browser does: a half-float type rounds it to half (to nearest)."""
        _, rgba, whole = src
        store = self._state.pixel_store
        get = store.get
        if flip:
            rgba = rgba[::-1]
        if not whole:
            sx, sy = get(GL.UNPACK_SKIP_PIXELS, 0), get(GL.UNPACK_SKIP_ROWS, 0)
            img_h = (get(GL.UNPACK_IMAGE_HEIGHT, 0) or h) if dims == 3 else h
            si = get(GL.UNPACK_SKIP_IMAGES, 0) if dims == 3 else 0
            y0 = sy + si * img_h
            if sx + w > rgba.shape[1] or y0 + (d - 1) * img_h + h > rgba.shape[0]:
                return self._error(GL.INVALID_OPERATION)
            rgba = np.stack([rgba[y0 + k * img_h:y0 + k * img_h + h, sx:sx + w]
                             for k in range(d)]) if d else rgba[:0, :0][None]
        else:
            rgba = rgba[None]
        if rgba.dtype == np.uint8 and fmt.storage == F.UNORM8 and not fmt.bits and \
                not premul:
            # 8-bit image into an 8-bit format: bytes all the way
            return F.to_rgba(_format_components(rgba, format), fmt.base, True, one=255)
        if rgba.dtype == np.uint8:
            rgba = rgba / (1.0 if fmt.storage in (F.INT32, F.UINT32) else 255.0)
        if premul:
            rgba = rgba.copy()
            rgba[..., :3] *= rgba[..., 3:4] / (255.0 if fmt.storage in (F.INT32, F.UINT32)
                                               else 1.0)
        comp = _format_components(rgba, format)
        if type in (GL.HALF_FLOAT, F.HALF_FLOAT_OES):
            comp = comp.astype(np.float16).astype(np.float64)
        return self._finish(comp, format, fmt)

    def _finish(self, comp, format, fmt):
        integer = fmt.storage in (F.INT32, F.UINT32)
        return F.quantize(F.to_rgba(comp, fmt.base, integer), fmt)

    # ------------------------------------------------------------ mipmaps --
    def generateMipmap(self, target):
        target = args.uint32(target)
        if target not in self._texture_targets():
            return self._error(GL.INVALID_ENUM)
        tex = self._bound_texture(target)
        if tex is None:
            return
        base, top = self._level_range(tex)
        faces = range(6) if target == GL.TEXTURE_CUBE_MAP else (0,)
        imgs = [tex._images.get((f, base)) for f in faces]
        if any(i is None for i in imgs) or base > top:
            return self._error(GL.INVALID_OPERATION)
        b = imgs[0]
        if target == GL.TEXTURE_CUBE_MAP and not self._cube_complete(tex, base):
            return self._error(GL.INVALID_OPERATION)
        fmt = b.fmt
        if fmt.sized and not (fmt.renderable and fmt.filterable):
            return self._error(GL.INVALID_OPERATION)      # ES 3.0 §3.8.10.5
        if fmt.kind == "depth" or (not fmt.sized and fmt.kind == "float"
                                   and not fmt.filterable):
            return self._error(GL.INVALID_OPERATION)
        if not self._webgl2 and not (_is_pot(b.width) and _is_pot(b.height)):
            return self._error(GL.INVALID_OPERATION)
        dims3 = target == GL.TEXTURE_3D
        size = max(b.width, b.height, b.depth if dims3 else 1)
        last = base + size.bit_length() - 1
        if tex._immutable:
            last = min(last, tex._immutable_levels - 1)
        last = min(last, top)
        for f in faces:
            src = tex._images[(f, base)]
            for level in range(base + 1, last + 1):
                nxt = _downsample(src, dims3)
                if self._store_image(tex, CUBE_FACES[f] if len(faces) == 6 else target,
                                     level, nxt) is None:
                    return
                src = nxt

    def _level_range(self, tex):
        """(base, max) levels of ES 3.0 §3.8.10.4 (immutable textures clamp them)."""
        base = tex._params[GL.TEXTURE_BASE_LEVEL] if self._webgl2 else 0
        top = tex._params[GL.TEXTURE_MAX_LEVEL] if self._webgl2 else 1000
        if tex._immutable:
            base = min(base, tex._immutable_levels - 1)
            top = min(max(base, top), tex._immutable_levels - 1)
        return base, top

    def _cube_complete(self, tex, level):
        """ES 3.0 §3.8.13 cube completeness of one level: six square faces of one size
        and format."""
        imgs = [tex._images.get((f, level)) for f in range(6)]
        if any(i is None for i in imgs):
            return False
        i0 = imgs[0]
        return i0.width == i0.height and i0.width > 0 and all(
            (i.width, i.height, i.internalformat, i.fmt) ==
            (i0.width, i0.height, i0.internalformat, i0.fmt) for i in imgs)

    # ----------------------------------------------------------- compressed --
    def compressedTexImage2D(self, target, level, internalformat, width, height, border,
                             data, *more):
        self._compressed(target, 2)

    def compressedTexSubImage2D(self, target, level, xoffset, yoffset, width, height,
                                format, data, *more):
        self._compressed(target, 2)

    def _compressed(self, target, dims):
        """No compressed format is exposed (COMPRESSED_TEXTURE_FORMATS is empty): every
        internal format is an unknown enum (WebGL 1.0 §5.14.8)."""
        target = args.uint32(target)
        if not self._image_target_ok(target, dims):
            return self._error(GL.INVALID_ENUM)
        return self._error(GL.INVALID_ENUM)

    # ------------------------------------------------------ copy from the fb --
    def copyTexImage2D(self, target, level, internalformat, x, y, width, height, border):
        target, level = args.uint32(target), args.int32(level)
        internalformat = args.uint32(internalformat)
        x, y, w, h = (args.int32(v) for v in (x, y, width, height))
        border = args.int32(border)
        if not self._image_target_ok(target, 2):
            return self._error(GL.INVALID_ENUM)
        fmt = self._copy_format(internalformat)
        if fmt is None:
            return
        err = self._size_error(target, level, w, h, 1)
        if err or border != 0:
            return self._error(GL.INVALID_VALUE)
        err = self._copy_source_error(fmt)
        if err:
            return self._error(err)
        tex = self._bound_texture(target)
        if tex is None:
            return
        if tex._immutable or self._copy_feedback_loop(tex, *self._face_level(target, level)):
            return self._error(GL.INVALID_OPERATION)
        if not self._fits_budget(tex, target, level, w, h, 1, fmt):
            return
        img = TextureImage(w, h, 1, internalformat, fmt)
        img.data[0] = self._read_color_rect(x, y, w, h, fmt)
        self._store_image(tex, target, level, img)

    def copyTexSubImage2D(self, target, level, xoffset, yoffset, x, y, width, height):
        self._copy_sub(2, target, level, xoffset, yoffset, 0, x, y, width, height)

    def _copy_format(self, internalformat):
        """The Format copyTexImage2D makes (ES 3.0 §3.8.5: an unsized base format, or in
        WebGL 2 a sized color format), or None after the error.  Whether the read buffer
        can be copied into it is readback.py's _copy_source_error (table 3.15)."""
        unsized = {GL.RGBA: "RGBA", GL.RGB: "RGB", GL.LUMINANCE_ALPHA: "LA",
                   GL.LUMINANCE: "L", GL.ALPHA: "A"}
        base = unsized.get(internalformat)
        if base is not None:
            return F._f(base, base, F.UNORM8, "unorm", renderable=True, sized=False)
        entry = F.TABLE_2.get(internalformat) if self._webgl2 else None
        if entry is None:
            return self._error(GL.INVALID_ENUM)
        if entry[0].kind == "depth":
            return self._error(GL.INVALID_OPERATION)
        return entry[0]

    def _copy_sub(self, dims, target, level, xoffset, yoffset, zoffset, x, y, width,
                  height):
        target, level = args.uint32(target), args.int32(level)
        xo, yo, zo = args.int32(xoffset), args.int32(yoffset), args.int32(zoffset)
        x, y, w, h = (args.int32(v) for v in (x, y, width, height))
        if not self._image_target_ok(target, dims):
            return self._error(GL.INVALID_ENUM)
        if level < 0 or level > self._level_limit(target):
            return self._error(GL.INVALID_VALUE)
        tex = self._bound_texture(target)
        if tex is None:
            return
        img = tex._images.get(self._face_level(target, level))
        if img is None:
            return self._error(GL.INVALID_OPERATION)
        if min(xo, yo, zo, w, h) < 0 or xo + w > img.width or yo + h > img.height or \
                zo >= max(img.depth, 1):
            return self._error(GL.INVALID_VALUE)
        err = self._copy_source_error(img.fmt)
        if err:
            return self._error(err)
        face, _ = self._face_level(target, level)
        if self._copy_feedback_loop(tex, face, level, zo):
            return self._error(GL.INVALID_OPERATION)
        sync_depth_texels(self, tex)
        img.data[zo, yo:yo + h, xo:xo + w] = self._read_color_rect(x, y, w, h, img.fmt)
        tex._changed()

    # ---------------------------------------------------------------- draws --
    def _sampler_bindings(self, ex):
        """[(word index, unit, (target, kind, shadow))] of the program's sampler
        uniforms, or None when two sampler types share a unit (ES 3.0 §2.11.7 /
        WebGL: INVALID_OPERATION at draw).  The units are read from the uniform words
        at each call (uniform1i changes them); which words are samplers is fixed at
        link time and listed once per executable (ex.sampler_slots)."""
        slots = ex.sampler_slots
        if slots is None:
            slots = ex.sampler_slots = [
                (u.offset + i * u.stride, u.type, SAMPLER_TYPES[u.type])
                for u in ex.linked.uniforms
                if u.base_type == "sampler" and u.type in SAMPLER_TYPES
                for i in range(u.size)]
        if not slots:
            return []
        out, seen = [], {}
        words = ex.uniform_words
        for word, utype, st in slots:
            unit = int(words[word])
            if seen.setdefault(unit, utype) != utype:
                return None
            out.append((word, unit, st))
        return out

    def _fill_textures(self, d, ex):
        """Points both stages' pgl_program at a table of the bound textures the program
        samples, completeness decided per ES 3.0 §3.8.13 and the sampler type.

        The table is kept on the executable (ex.texture_table, with the cffi views
        its level pointers are) and reused while what it was made from holds: the
        units the sampler uniforms name, the texture bound at each (its _version
        counts every image, parameter and content change, draws into it included),
        the sampler object bound there (its _version counts samplerParameter calls)
        and the enabled extensions (OES_texture_float_linear)."""
        # (a program without samplers, known once _sampler_bindings listed them, has
        # no table to fill)
        samplers = self._sampler_bindings(ex) if ex.sampler_slots != [] else None
        if not samplers:
            return
        nunits = len(self._tex_units)
        used = [s for s in samplers if s[1] < nunits]
        bound = []
        for _, unit, (target, _, _) in used:
            tex = self._tex_units[unit].get(target)
            sampler = self._sampler_units[unit]
            bound.append((tex, None if tex is None else tex._version,
                          sampler, None if sampler is None else sampler._version))
        key = (tuple(used), tuple(bound), self._extensions_on)
        cached = ex.texture_table
        if cached is None or cached[0] != key:
            cached = ex.texture_table = (key,) + self._texture_table(used)
        _, table, size, _ = cached
        for prog in (d.vs, d.fs):
            prog.textures, prog.ntextures = table, size

    def _texture_table(self, used):
        """(table, its size, the cffi views it points into) for the sampler bindings
        `used`."""
        size = (max([s[1] for s in used], default=0) + 1) * lib.PGL_TEX_TARGETS
        table = ffi.new("pgl_texture[]", size)
        keep = []
        for _, unit, (target, kind, shadow) in used:
            tex = self._tex_units[unit].get(target)
            if tex is None:
                continue
            sampler = self._sampler_units[unit]
            params = dict(tex._params)
            if sampler is not None:
                params.update(sampler._params)
            self._describe(table[unit * lib.PGL_TEX_TARGETS + TARGET_INDEX[target]], tex,
                           params, kind, shadow, keep)
        return table, size, keep

    def _describe(self, t, tex, params, kind, shadow, keep):
        levels, complete = self._completeness(tex, params, kind, shadow)
        if not levels:
            return
        fmt = levels[0][0].fmt
        t.complete = int(complete)
        t.texel = STORAGE_CLASS[fmt.storage]
        t.nlevels = len(levels)
        for i, (img, data) in enumerate(levels):
            p = ffi.from_buffer("uint8_t[]", data)
            keep.append(p)
            L = t.levels[i]
            L.data, L.size = p, data.nbytes
            L.depth, L.height, L.width = data.shape[:3]
        t.min_filter, t.mag_filter = params[GL.TEXTURE_MIN_FILTER], \
            params[GL.TEXTURE_MAG_FILTER]
        t.wrap_s, t.wrap_t = params[GL.TEXTURE_WRAP_S], params[GL.TEXTURE_WRAP_T]
        t.wrap_r = params[GL.TEXTURE_WRAP_R]
        t.min_lod, t.max_lod = params[GL.TEXTURE_MIN_LOD], params[GL.TEXTURE_MAX_LOD]
        t.compare_mode = params[GL.TEXTURE_COMPARE_MODE] if shadow else GL.NONE
        t.compare_func = params[GL.TEXTURE_COMPARE_FUNC]
        t.depth_clamp = int(fmt.kind == "depth" and fmt.bits[0] < 32)
        t.max_anisotropy = params[TEXTURE_MAX_ANISOTROPY_EXT]

    def _level_data(self, tex, level):
        """(first image, the level's texels as C reads them): a cube's 6 faces packed."""
        if tex._target != GL.TEXTURE_CUBE_MAP:
            img = tex._images[(0, level)]
            return img, img.data
        packed = tex._cube_cache.get(level)
        if packed is None:
            packed = np.concatenate([tex._images[(f, level)].data for f in range(6)])
            tex._cube_cache[level] = packed
        return tex._images[(0, level)], packed

    def _completeness(self, tex, params, kind, shadow):
        """([(image, data)] for levels base..q that exist consistently, complete?)."""
        base, top = self._level_range(tex)
        cube = tex._target == GL.TEXTURE_CUBE_MAP
        b = tex._images.get((0, base))
        if b is None or b.width == 0 or b.height == 0 or b.depth == 0:
            return [], False
        if cube and not self._cube_complete(tex, base):
            return [], False
        fmt = b.fmt
        dims3 = tex._target == GL.TEXTURE_3D
        size = max(b.width, b.height, b.depth if dims3 else 1)
        q = min(base + size.bit_length() - 1, top, base + lib.PGL_MAX_TEXTURE_LEVELS - 1)
        levels = [self._level_data(tex, base)]
        chain_ok = True
        for lv in range(base + 1, q + 1):
            k = lv - base
            want = (max(b.width >> k, 1), max(b.height >> k, 1),
                    max(b.depth >> k, 1) if dims3 else b.depth)
            img = tex._images.get((0, lv))
            if img is None or (img.width, img.height, img.depth) != want or \
                    img.internalformat != b.internalformat or img.fmt != fmt or \
                    (cube and not self._cube_complete(tex, lv)):
                chain_ok = False
                break
            levels.append(self._level_data(tex, lv))
        minf, magf = params[GL.TEXTURE_MIN_FILTER], params[GL.TEXTURE_MAG_FILTER]
        mipmapped = minf not in (GL.NEAREST, GL.LINEAR)
        complete = base <= top if not tex._immutable else True
        if mipmapped and not chain_ok:
            complete = False
        integer = fmt.storage in (F.INT32, F.UINT32)
        nearest = minf in NEAREST_ONLY and magf == GL.NEAREST
        filterable = fmt.filterable or (fmt.kind == "float" and fmt.bits == "32" and
                                        self._extension_enabled(
                                            "OES_texture_float_linear"))
        if (integer or not filterable or (fmt.kind == "depth" and
                                          params[GL.TEXTURE_COMPARE_MODE] == GL.NONE)) \
                and not nearest:
            complete = False
        want_kind = {F.INT32: "int", F.UINT32: "uint"}.get(fmt.storage, "float")
        if kind != want_kind or (shadow and fmt.kind != "depth"):
            complete = False
        if not self._webgl2 and not (_is_pot(b.width) and _is_pot(b.height)) and (
                mipmapped or params[GL.TEXTURE_WRAP_S] != GL.CLAMP_TO_EDGE or
                params[GL.TEXTURE_WRAP_T] != GL.CLAMP_TO_EDGE):
            complete = False                         # WebGL 1.0 §5.13.8 NPOT rule
        return levels, complete


def _initial_texel(fmt):
    """The texel of zero-initialized storage (WebGL: all components 0, then ES 3.0
    table 3.24 fills the ones the format lacks)."""
    integer = fmt.storage in (F.INT32, F.UINT32)
    return F.quantize(F.to_rgba(np.zeros((1, 4)), fmt.base, integer), fmt)[0]


def _blit_taps(n, m, unorm8):
    """Bilinear taps of a linear blit from n texels to m along one axis, sampled at the
    destination texel centres: (i0, i1, weight of i1), the weight in 8 bits (as the
    UNORM8 sampler: round(u * 256)) or in float."""
    u = (np.arange(m) + 0.5) * (n / m) - 0.5
    if unorm8:
        fx = np.floor(u * 256 + 0.5).astype(np.int64)
        i0, w = fx >> 8, fx & 255
    else:
        i0 = np.floor(u).astype(np.int64)
        w = u - i0
    return np.clip(i0, 0, n - 1), np.clip(i0 + 1, 0, n - 1), w


def _downsample(src, dims3):
    """The next mip level of an image, as llvmpipe's blit-based generateMipmap makes
    it: a bilinear (3D: trilinear) lookup at each destination texel centre, clamped to
    the edge.  For even sizes that is the 2x2 mean with weights 1/2; an odd size gets
    the blit's uneven weights.  UNORM8 uses the sampler's 8-bit weights and rounding
    lerp a + ((b - a) * w + 128 >> 8) per axis; float formats float weights,
    re-quantized to the format (sRGB averaged in linear and re-encoded)."""
    w, h = max(src.width >> 1, 1), max(src.height >> 1, 1)
    dd = max(src.depth >> 1, 1) if dims3 else src.depth
    img = TextureImage(w, h, dd, src.internalformat, src.fmt)
    unorm8 = src.fmt.storage == F.UNORM8
    x = src.data.astype(np.int64 if unorm8 else np.float64)
    axes = ((2, src.width, w), (1, src.height, h)) + (((0, src.depth, dd),) if dims3 else ())
    for axis, n, m in axes:
        i0, i1, wt = _blit_taps(n, m, unorm8)
        p, q = np.take(x, i0, axis=axis), np.take(x, i1, axis=axis)
        shape = [1, 1, 1, 1]
        shape[axis] = m
        wt = wt.reshape(shape)
        x = p + (((q - p) * wt + 128) >> 8) if unorm8 else p + wt * (q - p)
    if unorm8:
        # packed formats re-pack their averages (RGB565: 5 bits, replicated)
        img.data[...] = F.quantize(x / 255.0, src.fmt) if src.fmt.bits else x.astype(np.uint8)
        return img
    if src.fmt.kind == "srgb":
        c = x[..., :3]
        x[..., :3] = np.where(c <= 0.0031308, c * 12.92, 1.055 * c ** (1 / 2.4) - 0.055)
    img.data[...] = F.quantize(x, src.fmt)
    return img


class Texture2Mixin:
    """WebGL 2 only: 3D and array textures, immutable storage, samplers."""

    def texImage3D(self, target, level, internalformat, width, height, depth, border,
                   format, type, source, srcOffset=0):
        self._tex_image(3, target, level, internalformat, width, height, depth, border,
                        format, type, self._source(source, srcOffset, "texImage3D"))

    def texSubImage3D(self, target, level, xoffset, yoffset, zoffset, width, height, depth,
                      format, type, source, srcOffset=0):
        src = self._source(source, srcOffset, "texSubImage3D")
        if src[0] == "none":
            raise TypeError("texSubImage3D: pixels must not be None")
        self._tex_sub_image(3, target, level, xoffset, yoffset, zoffset, width, height,
                            depth, format, type, src)

    def copyTexSubImage3D(self, target, level, xoffset, yoffset, zoffset, x, y, width,
                          height):
        self._copy_sub(3, target, level, xoffset, yoffset, zoffset, x, y, width, height)

    def compressedTexImage3D(self, target, level, internalformat, width, height, depth,
                             border, data, *more):
        self._compressed(target, 3)

    def compressedTexSubImage3D(self, target, level, xoffset, yoffset, zoffset, width,
                                height, depth, format, data, *more):
        self._compressed(target, 3)

    def texStorage2D(self, target, levels, internalformat, width, height):
        target = args.uint32(target)
        if target not in (GL.TEXTURE_2D, GL.TEXTURE_CUBE_MAP):
            return self._error(GL.INVALID_ENUM)
        self._tex_storage(target, levels, internalformat, width, height, 1)

    def texStorage3D(self, target, levels, internalformat, width, height, depth):
        target = args.uint32(target)
        if target not in (GL.TEXTURE_3D, GL.TEXTURE_2D_ARRAY):
            return self._error(GL.INVALID_ENUM)
        self._tex_storage(target, levels, internalformat, width, height, depth)

    def _tex_storage(self, target, levels, internalformat, width, height, depth):
        """ES 3.0 §3.8.4: all levels at once, immutable."""
        levels, internalformat = args.int32(levels), args.uint32(internalformat)
        w, h, d = args.int32(width), args.int32(height), args.int32(depth)
        entry = F.TABLE_2.get(internalformat)
        if entry is None:
            return self._error(GL.INVALID_ENUM)       # unsized or unknown
        fmt = entry[0]
        if levels < 1 or w < 1 or h < 1 or d < 1:
            return self._error(GL.INVALID_VALUE)
        face_target = CUBE_FACES[0] if target == GL.TEXTURE_CUBE_MAP else target
        if self._size_error(face_target, 0, w, h, d):
            return self._error(GL.INVALID_VALUE)
        dims3 = target == GL.TEXTURE_3D
        if levels > max(w, h, d if dims3 else 1).bit_length():
            return self._error(GL.INVALID_OPERATION)
        if fmt.kind == "depth" and dims3:
            return self._error(GL.INVALID_OPERATION)
        tex = self._bound_texture(target)
        if tex is None:
            return
        if tex._immutable:
            return self._error(GL.INVALID_OPERATION)
        faces = 6 if target == GL.TEXTURE_CUBE_MAP else 1
        total = sum(_image_bytes(max(w >> k, 1), max(h >> k, 1),
                                 max(d >> k, 1) if dims3 else d, fmt)
                    for k in range(levels)) * faces
        old = sum(i.data.nbytes for i in tex._images.values())
        if self._texture_bytes() - old + total > MAX_TEXTURE_BYTES:
            return self._error(GL.OUT_OF_MEMORY)
        tex._images.clear()
        initial = _initial_texel(fmt)
        for k in range(levels):
            lw, lh = max(w >> k, 1), max(h >> k, 1)
            ld = max(d >> k, 1) if dims3 else d
            for f in range(faces):
                img = TextureImage(lw, lh, ld, internalformat, fmt)
                img.data[...] = initial
                self._store_image(tex, CUBE_FACES[f] if faces == 6 else target, k, img)
        tex._immutable, tex._immutable_levels = True, levels
        tex._changed()

    # ------------------------------------------------------------ samplers --
    def createSampler(self):
        return WebGLSampler(self)

    def isSampler(self, sampler):
        sampler = args.obj(sampler, WebGLSampler, "isSampler")
        return sampler is not None and self._owns(sampler) and not sampler._deleted

    def deleteSampler(self, sampler):
        sampler = args.obj(sampler, WebGLSampler, "deleteSampler")
        if sampler is None or not self._check_owned(sampler) or sampler._deleted:
            return
        sampler._deleted = True
        self._sampler_units = [None if s is sampler else s for s in self._sampler_units]

    def bindSampler(self, unit, sampler):
        unit = args.uint32(unit)
        sampler = args.obj(sampler, WebGLSampler, "bindSampler")
        if unit >= len(self._sampler_units):
            return self._error(GL.INVALID_VALUE)
        if sampler is not None and not self._check_bindable(sampler):
            return
        self._sampler_units[unit] = sampler

    def samplerParameteri(self, sampler, pname, param):
        self._sampler_parameter(sampler, pname, args.int32(param))

    def samplerParameterf(self, sampler, pname, param):
        self._sampler_parameter(sampler, pname, args.float32(param))

    def _sampler_parameter(self, sampler, pname, value):
        sampler = args.obj(sampler, WebGLSampler, "samplerParameter", nullable=False)
        if not self._check_bindable(sampler):
            return
        pname = args.uint32(pname)
        v = self._check_param(SAMPLING_PARAMS_2, pname, value)
        if v is not None:
            sampler._params[pname] = v
            sampler._version += 1

    def getSamplerParameter(self, sampler, pname):
        sampler = args.obj(sampler, WebGLSampler, "getSamplerParameter", nullable=False)
        if not self._check_bindable(sampler):
            return None
        pname = args.uint32(pname)
        aniso = pname == TEXTURE_MAX_ANISOTROPY_EXT and \
            self._extension_enabled("EXT_texture_filter_anisotropic")
        if pname not in SAMPLING_PARAMS_2 and not aniso:
            return self._error(GL.INVALID_ENUM)
        return sampler._params[pname]

    def _sampler_binding(self):
        return self._sampler_units[self._state.active_texture - GL.TEXTURE0]
