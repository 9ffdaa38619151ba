"""The reference context's pixel calls: pixel store, readPixels and the drawing-buffer
snapshot, texture uploads and copies, sampler and texture parameter queries."""
from __future__ import annotations

import numpy as np

from . import gles3
from .reference_gl import _as_array, _buf, _ffi, _ptr
from .reference_pixels import (_LUMINANCE_FORMATS, _convert_image, _gl_format, _gl_type,
                               _image_rgba, _is_image_source, _luminance_storage,
                               _pixel_bytes, _premultiply_rows)

E = gles3.ENUMS


class TextureMixin:
    """Pixels and textures: the context provides _f, _fb, _flip_y, _premultiply,
    _colorspace, _webgl_error and (FramebufferMixin) _complete / _read_allowed."""

    # -- pixels ------------------------------------------------------------------

    def pixelStorei(self, pname, param):
        if pname == E["UNPACK_FLIP_Y_WEBGL"]:
            self._flip_y = bool(param)
        elif pname == E["UNPACK_PREMULTIPLY_ALPHA_WEBGL"]:
            self._premultiply = bool(param)
        elif pname == E["UNPACK_COLORSPACE_CONVERSION_WEBGL"]:
            self._colorspace = param
        else:
            self._f.glPixelStorei(pname, int(param))

    def readPixels(self, x, y, width, height, format, type, pixels, dstOffset=0):
        if not self._complete(E["READ_FRAMEBUFFER"]) or \
                not self._read_allowed(width, height, format, type, pixels, dstOffset):
            return
        read = _ffi.new("GLint[1]")
        self._f.glGetIntegerv(E["READ_FRAMEBUFFER_BINDING"], read)
        if read[0] == self._fb.fbo:
            self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], self._fb.read_fbo())
        if isinstance(pixels, (int, np.integer)):  # WebGL 2: into PIXEL_PACK_BUFFER
            dst = _ffi.cast("void *", int(pixels))
        else:
            arr = pixels.reshape(-1)
            if not arr.flags.c_contiguous or not np.shares_memory(arr, pixels):
                raise TypeError("readPixels needs a contiguous ArrayBufferView")
            dst = _buf(arr[dstOffset:]) if arr.size > dstOffset else _ffi.NULL
        self._f.glReadPixels(x, y, width, height, format, type, dst)
        self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read[0])

    def _snapshot(self):
        """The drawing buffer as H x W x 4 uint8, top row first; GL state untouched."""
        f = self._f
        saved = {}
        pack = ["PACK_ALIGNMENT", "PACK_ROW_LENGTH", "PACK_SKIP_PIXELS", "PACK_SKIP_ROWS",
                "PIXEL_PACK_BUFFER_BINDING", "READ_FRAMEBUFFER_BINDING"]
        for p in pack:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(E[p], out)
            saved[p] = out[0]
        for p in pack[:4]:
            f.glPixelStorei(E[p], 4 if p == "PACK_ALIGNMENT" else 0)
        f.glBindBuffer(E["PIXEL_PACK_BUFFER"], 0)
        read_fbo = self._fb.read_fbo()
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read_fbo)
        rb = _ffi.new("GLint[1]")
        f.glGetIntegerv(E["READ_BUFFER"], rb)
        f.glReadBuffer(E["COLOR_ATTACHMENT0"])
        w, h = self._fb.width, self._fb.height
        img = np.zeros((h, w, 4), np.uint8)
        f.glReadPixels(0, 0, w, h, E["RGBA"], E["UNSIGNED_BYTE"], _buf(img))
        f.glReadBuffer(rb[0])
        for p in pack[:4]:
            f.glPixelStorei(E[p], saved[p])
        f.glBindBuffer(E["PIXEL_PACK_BUFFER"], saved["PIXEL_PACK_BUFFER_BINDING"])
        f.glBindFramebuffer(E["READ_FRAMEBUFFER"], saved["READ_FRAMEBUFFER_BINDING"])
        return img[::-1].copy()

    # -- textures ------------------------------------------------------------------
    # What a browser does between the WebGL texture calls and GL (WebGL 1.0 5.14.8,
    # WebGL 2.0 5.35-5.38): the srcOffset of an ArrayBufferView; FLIP_Y and
    # PREMULTIPLY_ALPHA applied by the adapter to 2D uploads (it unpacks the rows under
    # the unpack parameters itself and hands GL tight rows); image sources (PIL images,
    # H x W x C arrays) converted to the upload's format and type; the WebGL 1 unsized
    # LUMINANCE / ALPHA / LUMINANCE_ALPHA formats, which a core profile lacks, stored
    # as R8 / RG8 with a texture swizzle (what ANGLE does); copies from the default
    # framebuffer reading its resolved color.

    def _upload_source(self, dims, rest, n_sized):
        """(width, height, depth, format, type, pixels, srcOffset, image) of the
        arguments after the offsets/internalformat; image: an RGBA array when the
        pixels are an image source (then width/height may come from it)."""
        if len(rest) == 3:      # the 6-argument image-source form (2D only)
            format, type, source = rest
            img = _image_rgba(source)
            return img.shape[1], img.shape[0], 1, format, type, None, 0, (img, True)
        sized, extra = rest[:n_sized], rest[n_sized:]
        pixels = extra[0] if extra else None
        offset = extra[1] if len(extra) > 1 else 0
        w, h = sized[0], sized[1]
        d = sized[2] if dims == 3 else 1
        format, type = sized[-2], sized[-1]
        if _is_image_source(pixels):
            return w, h, d, format, type, None, 0, (_image_rgba(pixels), False)
        return w, h, d, format, type, pixels, offset, None

    def _pixels(self, dims, w, h, d, format, type, pixels, offset, image):
        """(pointer, keep-alive, tight): the data GL reads; tight means the adapter
        already applied the unpack parameters (GL must read tight rows)."""
        if image is not None:
            return self._image_pixels(dims, w, h, d, format, type, *image)
        if pixels is None:
            return _ffi.NULL, None, False
        if isinstance(pixels, (int, np.integer)):      # PIXEL_UNPACK_BUFFER offset
            if self._flip_y or self._premultiply:
                return self._webgl_error(E["INVALID_OPERATION"])
            return _ffi.cast("void *", int(pixels)), None, False
        arr = _as_array(pixels)[offset:]
        if not (self._flip_y or self._premultiply):
            return _ptr(arr), arr, False
        if dims == 3:   # WebGL 2.0 5.35: no flip / premultiply of 3D buffer uploads
            return self._webgl_error(E["INVALID_OPERATION"])
        rows = self._gather_rows(arr.view(np.uint8), w, h, format, type)
        if rows is None:    # shorter than the parameters need: GL's own error
            return _ptr(arr), arr, False
        if self._flip_y:
            rows = rows[::-1]
        if self._premultiply:
            rows = _premultiply_rows(rows, format, type)
        rows = np.ascontiguousarray(rows).reshape(-1)
        return _ptr(rows), rows, True

    def _store(self, name):
        out = _ffi.new("GLint[1]")
        self._f.glGetIntegerv(E[name], out)
        return out[0]

    def _gather_rows(self, data, w, h, format, type):
        """The h x (w * bytes per pixel) rows of data under ES 3.0 3.7.4's unpack
        parameters, or None when data is too short."""
        bpp, elem = _pixel_bytes(format, type)
        align = self._store("UNPACK_ALIGNMENT")
        row_len = self._store("UNPACK_ROW_LENGTH") or w
        stride = row_len * bpp if elem >= align else -(-row_len * bpp // align) * align
        first = self._store("UNPACK_SKIP_ROWS") * stride + \
            self._store("UNPACK_SKIP_PIXELS") * bpp
        if w <= 0 or h <= 0 or first + (h - 1) * stride + w * bpp > data.size:
            return None
        return np.stack([data[first + r * stride:first + r * stride + w * bpp]
                         for r in range(h)])

    def _image_pixels(self, dims, w, h, d, format, type, rgba, whole):
        """An image source as tight (format, type) data: flipped, the sized form's
        sub-rectangle at SKIP_PIXELS/ROWS (3D: d images of IMAGE_HEIGHT rows stacked),
        premultiplied, converted as a browser converts it."""
        if self._flip_y:
            rgba = rgba[::-1]
        if whole:
            imgs = rgba[None]
        else:
            sx, sy = self._store("UNPACK_SKIP_PIXELS"), self._store("UNPACK_SKIP_ROWS")
            img_h = (self._store("UNPACK_IMAGE_HEIGHT") or h) if dims == 3 else h
            y0 = sy + (self._store("UNPACK_SKIP_IMAGES") * img_h if dims == 3 else 0)
            if sx + w > rgba.shape[1] or y0 + (d - 1) * img_h + h > rgba.shape[0]:
                return self._webgl_error(E["INVALID_OPERATION"])
            imgs = np.stack([rgba[y0 + k * img_h:y0 + k * img_h + h, sx:sx + w]
                             for k in range(d)])
        data = _convert_image(imgs, format, type, self._premultiply)
        return _ptr(data), data, True

    def _tight_call(self, tight, call):
        """call() with GL reading tight rows when the adapter unpacked the data."""
        if not tight:
            return call()
        names = ["UNPACK_ALIGNMENT", "UNPACK_ROW_LENGTH", "UNPACK_SKIP_PIXELS",
                 "UNPACK_SKIP_ROWS", "UNPACK_IMAGE_HEIGHT", "UNPACK_SKIP_IMAGES"]
        saved = [self._store(n) for n in names]
        for n in names:
            self._f.glPixelStorei(E[n], 1 if n == "UNPACK_ALIGNMENT" else 0)
        call()
        for n, v in zip(names, saved):
            self._f.glPixelStorei(E[n], v)

    def _swizzle(self, target, level, internalformat, type):
        """The internalformat GL gets; a level-0 upload sets the texture's swizzle
        (identity, or the luminance formats' as R8 / RG8)."""
        ifmt, swizzle = _luminance_storage(internalformat, type)
        if level == 0:
            faces = range(E["TEXTURE_CUBE_MAP_POSITIVE_X"], E["TEXTURE_CUBE_MAP_NEGATIVE_Z"] + 1)
            bind = E["TEXTURE_CUBE_MAP"] if target in faces else target
            for pname, value in zip("RGBA", swizzle):
                self._f.glTexParameteri(bind, E["TEXTURE_SWIZZLE_" + pname], E[value])
        return ifmt

    def _tex_image(self, dims, target, level, internalformat, rest):
        n_sized = 5 if dims == 2 else 6
        w, h, d, format, type, pixels, offset, image = self._upload_source(dims, rest,
                                                                           n_sized)
        border = rest[2 if dims == 2 else 3] if len(rest) > 3 else 0
        got = self._pixels(dims, w, h, d, format, type, pixels, offset, image)
        if got is None:
            return
        ptr, keep, tight = got
        ifmt = self._swizzle(target, level, internalformat, type)
        format, type = _gl_format(format), _gl_type(type)
        if dims == 2:
            self._tight_call(tight, lambda: self._f.glTexImage2D(
                target, level, ifmt, w, h, border, format, type, ptr))
        else:
            self._tight_call(tight, lambda: self._f.glTexImage3D(
                target, level, ifmt, w, h, d, border, format, type, ptr))
        del keep

    def _tex_sub_image(self, dims, target, level, offsets, rest):
        n_sized = 4 if dims == 2 else 5
        w, h, d, format, type, pixels, offset, image = self._upload_source(dims, rest,
                                                                           n_sized)
        got = self._pixels(dims, w, h, d, format, type, pixels, offset, image)
        if got is None:
            return
        ptr, keep, tight = got
        format, type = _gl_format(format), _gl_type(type)
        if dims == 2:
            self._tight_call(tight, lambda: self._f.glTexSubImage2D(
                target, level, *offsets, w, h, format, type, ptr))
        else:
            self._tight_call(tight, lambda: self._f.glTexSubImage3D(
                target, level, *offsets, w, h, d, format, type, ptr))
        del keep

    def texImage2D(self, target, level, internalformat, *rest):
        self._tex_image(2, target, level, internalformat, rest)

    def texImage3D(self, target, level, internalformat, *rest):
        self._tex_image(3, target, level, internalformat, rest)

    def texSubImage2D(self, target, level, x, y, *rest):
        self._tex_sub_image(2, target, level, (x, y), rest)

    def texSubImage3D(self, target, level, x, y, z, *rest):
        self._tex_sub_image(3, target, level, (x, y, z), rest)

    def _from_default_read(self, call):
        """call() with the default framebuffer's resolved color as the read source
        (nothing, and INVALID_FRAMEBUFFER_OPERATION, from an incomplete one)."""
        if not self._complete(E["READ_FRAMEBUFFER"]):
            return
        read = self._store("READ_FRAMEBUFFER_BINDING")
        if read == self._fb.fbo:
            self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], self._fb.read_fbo())
        call()
        self._f.glBindFramebuffer(E["READ_FRAMEBUFFER"], read)

    def copyTexImage2D(self, target, level, internalformat, x, y, width, height, border):
        if internalformat in _LUMINANCE_FORMATS:
            return self._copy_luminance(target, level, internalformat, x, y, width,
                                        height, border)
        ifmt = self._swizzle(target, level, internalformat, E["UNSIGNED_BYTE"])
        self._from_default_read(lambda: self._f.glCopyTexImage2D(
            target, level, ifmt, x, y, width, height, border))

    def _copy_luminance(self, target, level, internalformat, x, y, w, h, border):
        """A copy into LUMINANCE / ALPHA / LUMINANCE_ALPHA takes L from red and A from
        alpha (ES 3.0 table 3.15), which a copy into the R8 / RG8 stand-in cannot do
        (its G would come from green): the pixels are read and uploaded instead."""
        if self._store("READ_FRAMEBUFFER_BINDING") != self._fb.fbo:
            raise NotImplementedError("the reference copies luminance formats from the "
                                      "default framebuffer only")
        fb = self._snapshot()[::-1]     # bottom row first, as GL addresses it
        if x < 0 or y < 0 or x + w > fb.shape[1] or y + h > fb.shape[0]:
            raise NotImplementedError("the reference copies luminance formats from "
                                      "inside the framebuffer only")
        rgba = fb[None, y:y + h, x:x + w]
        data = _convert_image(rgba, internalformat, E["UNSIGNED_BYTE"], False)
        ifmt = self._swizzle(target, level, internalformat, E["UNSIGNED_BYTE"])
        self._tight_call(True, lambda: self._f.glTexImage2D(
            target, level, ifmt, w, h, border, _gl_format(internalformat),
            E["UNSIGNED_BYTE"], _ptr(data)))

    def copyTexSubImage2D(self, target, level, xoffset, yoffset, x, y, width, height):
        self._from_default_read(lambda: self._f.glCopyTexSubImage2D(
            target, level, xoffset, yoffset, x, y, width, height))

    def copyTexSubImage3D(self, target, level, xoffset, yoffset, zoffset, x, y, width,
                          height):
        self._from_default_read(lambda: self._f.glCopyTexSubImage3D(
            target, level, xoffset, yoffset, zoffset, x, y, width, height))

    def samplerParameteri(self, s, pname, param):
        self._f.glSamplerParameteri(s._name, pname, int(param))

    def samplerParameterf(self, s, pname, param):
        self._f.glSamplerParameterf(s._name, pname, float(param))

    def getSamplerParameter(self, s, pname):
        return self._get_tex_param(lambda out: self._f.glGetSamplerParameterfv(
            s._name, pname, out), lambda out: self._f.glGetSamplerParameteriv(
            s._name, pname, out), pname)

    def getTexParameter(self, target, pname):
        return self._get_tex_param(lambda out: self._f.glGetTexParameterfv(
            target, pname, out), lambda out: self._f.glGetTexParameteriv(
            target, pname, out), pname)

    @staticmethod
    def _get_tex_param(getf, geti, pname):
        if pname in (E["TEXTURE_MIN_LOD"], E["TEXTURE_MAX_LOD"]):
            out = _ffi.new("GLfloat[1]")
            getf(out)
            return out[0]
        out = _ffi.new("GLint[1]")
        geti(out)
        return bool(out[0]) if pname == E["TEXTURE_IMMUTABLE_FORMAT"] else out[0]
