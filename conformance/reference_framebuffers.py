"""The framebuffer half of the reference adapter: what a browser's WebGL layer checks
for framebuffers, renderbuffers, blits and readPixels before desktop GL sees a call.

Desktop GL 4.5 is more permissive than ES 3.0 + WebGL 2 here, so the adapter applies
the stricter rules itself, the way ANGLE's front end does for Chromium (its
Framebuffer::checkStatusWithGLFrontEnd is the model), and forwards everything else to
Mesa, whose own statuses and errors come back unchanged:

* checkFramebufferStatus: first Mesa's status; then, in ANGLE's order:
  - an attachment whose format ES 3.0 does not make renderable at that point (ES 3.0
    table 3.13: SNORM, RGB9_E5, SRGB8, RGB16F/32F, integer RGB, the WebGL 1 luminance
    formats -- stored as swizzled R8/RG8 here -- and, unless EXT_color_buffer_float
    was enabled, the 16F/32F/R11F_G11F_B10F formats) -> INCOMPLETE_ATTACHMENT;
  - depth and stencil attachments that are not the same image -> UNSUPPORTED
    (ES 3.0 4.4.4.2; desktop GL allows separate images);
  - attachments of different sizes -> INCOMPLETE_DIMENSIONS (WebGL 1.0's rule, which
    browsers keep for WebGL 2 -- ANGLE: "In ES 2.0 and WebGL, all color attachments
    must have the same width and height"; ES 3.0 itself would draw into the smallest
    common size);
  - one image attached at two color points -> UNSUPPORTED (WebGL; ANGLE's
    colorAttachmentsAreUniqueImages);
  - WebGL 1 only (WebGL 1.0 6.6): a depth-stencil image at DEPTH_ATTACHMENT alone, or
    one with depth at STENCIL_ATTACHMENT alone -> INCOMPLETE_ATTACHMENT.
  Draws, clears, readPixels, copyTex* and blits on a framebuffer this finds
  incomplete get INVALID_FRAMEBUFFER_OPERATION and do nothing.
* clear(COLOR_BUFFER_BIT) with an integer draw buffer, and clearBuffer{f,i,ui}v on a
  color buffer of another type -> INVALID_OPERATION (WebGL 2.0 section 5, "Invalid
  Clears"; ES 3.0 leaves
  the result undefined, GL clears anyway).
* renderbufferStorage[Multisample]: only the ES 3.0 sized renderable formats (plus
  WebGL's DEPTH_STENCIL, stored as DEPTH24_STENCIL8, and the float formats once
  EXT_color_buffer_float is on; WebGL 1: RGBA4, RGB565, RGB5_A1, DEPTH_COMPONENT16,
  STENCIL_INDEX8 and DEPTH_STENCIL, WebGL 1.0 5.14.7), else INVALID_ENUM (desktop GL takes unsized and SNORM
  formats); integer formats with samples > 0 -> INVALID_OPERATION (ES 3.0 4.4.2.1).
  getInternalformatParameter(SAMPLES) reports no counts for integer formats (ES 3.0
  6.1.15) and Mesa's counts otherwise.
* readPixels: ES 3.0 4.3.1's format/type pairs per read-buffer class (RGBA /
  UNSIGNED_BYTE for normalized, RGBA / UNSIGNED_INT_2_10_10_10_REV too for RGB10_A2,
  RGBA / FLOAT for float, RGBA_INTEGER / INT or UNSIGNED_INT for integer) plus the
  IMPLEMENTATION_COLOR_READ pair, else INVALID_OPERATION (a format or type ES does
  not list for readPixels, e.g. DEPTH_COMPONENT: INVALID_ENUM); an ArrayBufferView
  whose element type does not match `type`, or one too small for the rectangle under
  the PACK_* parameters -> INVALID_OPERATION (WebGL 1.0 5.14.12 readPixels; GL would
  write past it).
  IMPLEMENTATION_COLOR_READ_FORMAT/TYPE are Mesa's, with its desktop-only
  UNSIGNED_SHORT_1_5_5_5_REV (for RGB5_A1) reported as ES's UNSIGNED_SHORT_5_5_5_1.
* blitFramebuffer: read and draw images that are the same image -> INVALID_OPERATION
  (WebGL 2.0 section 5, "Blitting a framebuffer onto itself"); a multisampled draw
  framebuffer, a multisampled read whose color format differs from a draw buffer's
  or whose rectangles are not the same bounds (a mirrored resolve) ->
  INVALID_OPERATION (ES 3.0 4.3.3; GL 4.5 allows all three, ANGLE checks them).  A blit from
  the default framebuffer reads its multisampled buffers directly, so ES's resolve
  rules (same rectangles, no scaling) apply to an antialiased canvas as in a browser.
* The default framebuffer's attachment names (BACK, DEPTH, STENCIL) are mapped to
  the offscreen framebuffer's for getFramebufferAttachmentParameter (which reports
  FRAMEBUFFER_DEFAULT as the object type) and invalidate[Sub]Framebuffer.
  FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE of a stencil image is Mesa's answer (GL's
  INDEX; ES 3.0 6.1.13 names no type for stencil, "only color buffers may have
  integer components").  A renderbuffer allocated as WebGL's DEPTH_STENCIL reports GL's DEPTH24_STENCIL8 as
  its RENDERBUFFER_INTERNAL_FORMAT, as Firefox does (Chromium may report
  DEPTH_STENCIL: browsers differ, so no case depends on it).

* A draw whose program samples a texture (through a sampler uniform's unit) that is
  attached to the draw framebuffer at a level the texture can sample -- [BASE_LEVEL,
  MAX_LEVEL] with a mipmapping minification filter, BASE_LEVEL otherwise -- is a
  feedback loop: INVALID_OPERATION, nothing drawn (WebGL 2.0 section 5, "Feedback
  Loops Between Textures and the Framebuffer"; GL leaves the result undefined).

* A draw whose fragment shader output at location i is float / int / uint while
  draw buffer i holds an image of another type (normalized and float formats count
  as float) -> INVALID_OPERATION, nothing drawn (WebGL 2.0 section 5, "Fragment
  Shader Output Types"; ES 3.0 leaves the values undefined).  A GLSL ES 1.00
  program's gl_FragColor is a float output at location 0.

* A draw with BLEND enabled into a 32-bit float draw buffer (R32F, RG32F, RGBA32F)
  before getExtension("EXT_float_blend") -> INVALID_OPERATION, nothing drawn (the
  EXT_float_blend specification; GL blends float32 natively).
"""
from __future__ import annotations

import numpy as np

from . import gles3
from .reference_pixels import _pixel_bytes

E = gles3.ENUMS
# desktop-only enums the queries need (not WebGL enums)
_TEXTURE_WIDTH, _TEXTURE_HEIGHT, _TEXTURE_INTERNAL_FORMAT = 0x1000, 0x1001, 0x1003
_UNSIGNED_SHORT_1_5_5_5_REV = 0x8366


def _set(names):
    return frozenset(E[n] for n in names.split())


# ES 3.0 table 3.13's color-renderable formats, the unsized ones of table 3.3 too
_COLOR_RENDERABLE = _set(
    "R8 RG8 RGB8 RGB565 RGBA4 RGB5_A1 RGBA8 RGB10_A2 RGB10_A2UI SRGB8_ALPHA8 R8I R8UI "
    "R16I R16UI R32I R32UI RG8I RG8UI RG16I RG16UI RG32I RG32UI RGBA8I RGBA8UI RGBA16I "
    "RGBA16UI RGBA32I RGBA32UI RGB RGBA")
# color-renderable with EXT_color_buffer_float (WebGL 2 extension registry)
_FLOAT_RENDERABLE = _set("R16F RG16F RGBA16F R32F RG32F RGBA32F R11F_G11F_B10F")
_SIGNED_INT = _set("R8I R16I R32I RG8I RG16I RG32I RGB8I RGB16I RGB32I RGBA8I RGBA16I "
                   "RGBA32I")
_UNSIGNED_INT = _set("R8UI R16UI R32UI RG8UI RG16UI RG32UI RGB8UI RGB16UI RGB32UI "
                     "RGBA8UI RGBA16UI RGBA32UI RGB10_A2UI")
_FLOAT32 = _set("R32F RG32F RGBA32F")
_FLOAT = _set("R16F RG16F RGB16F RGBA16F R32F RG32F RGB32F RGBA32F R11F_G11F_B10F "
              "RGB9_E5")
_DEPTH_RENDERABLE = _set("DEPTH_COMPONENT16 DEPTH_COMPONENT24 DEPTH_COMPONENT32F "
                         "DEPTH24_STENCIL8 DEPTH32F_STENCIL8 DEPTH_COMPONENT DEPTH_STENCIL")
_STENCIL_RENDERABLE = _set("STENCIL_INDEX8 DEPTH24_STENCIL8 DEPTH32F_STENCIL8 DEPTH_STENCIL")
# renderbufferStorage: the sized formats (unsized RGB/RGBA are texture-only)
_RENDERBUFFER_FORMATS = (_COLOR_RENDERABLE - _set("RGB RGBA")) | \
    (_DEPTH_RENDERABLE - _set("DEPTH_COMPONENT")) | _STENCIL_RENDERABLE
_WEBGL1_RENDERBUFFER_FORMATS = _set("RGBA4 RGB565 RGB5_A1 DEPTH_COMPONENT16 STENCIL_INDEX8 "
                                    "DEPTH_STENCIL")
_COLOR_POINTS = tuple(E["COLOR_ATTACHMENT0"] + i for i in range(8))
_DEPTH, _STENCIL = E["DEPTH_ATTACHMENT"], E["STENCIL_ATTACHMENT"]
_CUBE_FACES = range(E["TEXTURE_CUBE_MAP_POSITIVE_X"], E["TEXTURE_CUBE_MAP_NEGATIVE_Z"] + 1)
# WebGL's default-framebuffer attachment names -> the offscreen framebuffer's
_DEFAULT_POINTS = {E["BACK"]: E["COLOR_ATTACHMENT0"], E["COLOR"]: E["COLOR_ATTACHMENT0"],
                   E["DEPTH"]: _DEPTH, E["STENCIL"]: _STENCIL}
# ES 3.0 4.3.1: the formats and types readPixels knows (others: INVALID_ENUM)
_READ_FORMATS = _set("RGBA RGB RG RED RGBA_INTEGER RGB_INTEGER RG_INTEGER RED_INTEGER "
                     "ALPHA LUMINANCE LUMINANCE_ALPHA")
_READ_TYPES = _set("UNSIGNED_BYTE BYTE UNSIGNED_SHORT SHORT UNSIGNED_INT INT HALF_FLOAT "
                   "FLOAT UNSIGNED_SHORT_5_6_5 UNSIGNED_SHORT_4_4_4_4 UNSIGNED_SHORT_5_5_5_1 "
                   "UNSIGNED_INT_2_10_10_10_REV UNSIGNED_INT_10F_11F_11F_REV "
                   "UNSIGNED_INT_5_9_9_9_REV")
# sampler uniform types -> the texture binding their unit is read through
_SAMPLER_BINDINGS = {}
for _names, _binding in (
        ("SAMPLER_2D SAMPLER_2D_SHADOW INT_SAMPLER_2D UNSIGNED_INT_SAMPLER_2D",
         "TEXTURE_BINDING_2D"),
        ("SAMPLER_3D INT_SAMPLER_3D UNSIGNED_INT_SAMPLER_3D", "TEXTURE_BINDING_3D"),
        ("SAMPLER_CUBE SAMPLER_CUBE_SHADOW INT_SAMPLER_CUBE UNSIGNED_INT_SAMPLER_CUBE",
         "TEXTURE_BINDING_CUBE_MAP"),
        ("SAMPLER_2D_ARRAY SAMPLER_2D_ARRAY_SHADOW INT_SAMPLER_2D_ARRAY "
         "UNSIGNED_INT_SAMPLER_2D_ARRAY", "TEXTURE_BINDING_2D_ARRAY")):
    for _t in _names.split():
        _SAMPLER_BINDINGS[E[_t]] = _binding
# GL 4.3 program-interface queries (desktop; not WebGL enums)
_PROGRAM_OUTPUT, _ACTIVE_RESOURCES = 0x92E4, 0x92F5
_RESOURCE_TYPE, _RESOURCE_ARRAY_SIZE, _RESOURCE_LOCATION = 0x92FA, 0x92FB, 0x930E
_OUTPUT_KINDS = {}
for _names, _kind in (("FLOAT FLOAT_VEC2 FLOAT_VEC3 FLOAT_VEC4", "f4"),
                      ("INT INT_VEC2 INT_VEC3 INT_VEC4", "i4"),
                      ("UNSIGNED_INT UNSIGNED_INT_VEC2 UNSIGNED_INT_VEC3 "
                       "UNSIGNED_INT_VEC4", "u4")):
    for _t in _names.split():
        _OUTPUT_KINDS[E[_t]] = _kind
_MIPMAP_FILTERS = _set("NEAREST_MIPMAP_NEAREST LINEAR_MIPMAP_NEAREST NEAREST_MIPMAP_LINEAR "
                       "LINEAR_MIPMAP_LINEAR")

# the ArrayBufferView element type each readPixels type needs (WebGL 1.0 5.14.12)
_VIEW_DTYPES = {E["UNSIGNED_BYTE"]: "u1", E["BYTE"]: "i1", E["UNSIGNED_SHORT"]: "u2",
                E["SHORT"]: "i2", E["UNSIGNED_INT"]: "u4", E["INT"]: "i4",
                E["HALF_FLOAT"]: "u2", E["FLOAT"]: "f4", E["UNSIGNED_SHORT_5_6_5"]: "u2",
                E["UNSIGNED_SHORT_4_4_4_4"]: "u2", E["UNSIGNED_SHORT_5_5_5_1"]: "u2",
                E["UNSIGNED_INT_2_10_10_10_REV"]: "u4",
                E["UNSIGNED_INT_10F_11F_11F_REV"]: "u4", E["UNSIGNED_INT_5_9_9_9_REV"]: "u4"}


class _Image:
    """One attached image: what completeness, reads and blits look at."""
    __slots__ = ("key", "format", "width", "height", "samples", "swizzled")

    def __init__(self, key, format, width, height, samples, swizzled=False):
        self.key = key                  # (object type, name, level, face or layer)
        self.format, self.width, self.height = format, width, height
        self.samples, self.swizzled = samples, swizzled


class FramebufferMixin:
    """Framebuffer, renderbuffer, blit and readPixels calls of the reference context
    (see the module docstring); the context provides _f, _ffi, _fb, _kind, _objects,
    _store, _webgl_error and _failed."""

    _color_buffer_float = False
    _float_blend = False

    # -- what is attached ----------------------------------------------------------

    def _is_default(self, target):
        pname = "READ_FRAMEBUFFER_BINDING" if target == E["READ_FRAMEBUFFER"] \
            else "DRAW_FRAMEBUFFER_BINDING"
        return self._store(pname) == self._fb.fbo

    def _fap(self, target, attachment, pname):
        out = self._ffi.new("GLint[1]")
        self._f.glGetFramebufferAttachmentParameteriv(target, attachment, pname, out)
        return out[0]

    def _image(self, target, attachment):
        """The image at `attachment` of the user framebuffer bound to target, or None."""
        kind = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE"])
        if kind == E["NONE"]:
            return None
        name = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_OBJECT_NAME"])
        q = self._ffi.new("GLint[4]")
        if kind == E["RENDERBUFFER"]:
            for i, p in enumerate(("RENDERBUFFER_INTERNAL_FORMAT", "RENDERBUFFER_WIDTH",
                                   "RENDERBUFFER_HEIGHT", "RENDERBUFFER_SAMPLES")):
                self._f.glGetNamedRenderbufferParameteriv(name, E[p], q + i)
            return _Image((kind, name, 0, 0), q[0], q[1], q[2], q[3])
        level = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL"])
        face = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE"])
        layer = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER"])
        self._texture_level(name, level, face, q)
        swizzle = self._ffi.new("GLint[1]")
        swizzled = False
        for pname, identity in zip("RGBA", ("RED", "GREEN", "BLUE", "ALPHA")):
            self._f.glGetTextureParameteriv(name, E["TEXTURE_SWIZZLE_" + pname], swizzle)
            swizzled |= swizzle[0] != E[identity]
        return _Image((kind, name, level, face or layer), q[0], q[1], q[2], 0, swizzled)

    def _texture_level(self, name, level, face, q):
        """q[0:3] = internal format, width, height of a texture level (a cube face is
        queried through its binding: GL 4.5's by-name query does not take faces)."""
        pnames = (_TEXTURE_INTERNAL_FORMAT, _TEXTURE_WIDTH, _TEXTURE_HEIGHT)
        if face not in _CUBE_FACES:
            for i, p in enumerate(pnames):
                self._f.glGetTextureLevelParameteriv(name, level, p, q + i)
            return
        saved = self._store("TEXTURE_BINDING_CUBE_MAP")
        self._f.glBindTexture(E["TEXTURE_CUBE_MAP"], name)
        for i, p in enumerate(pnames):
            self._f.glGetTexLevelParameteriv(face, level, p, q + i)
        self._f.glBindTexture(E["TEXTURE_CUBE_MAP"], saved)

    def _default_images(self):
        fb = self._fb
        color = _Image(("default", 0, 0, 0), fb.color_format, fb.width, fb.height,
                       fb.samples)
        images = {E["COLOR_ATTACHMENT0"]: color}
        if fb.ds:
            fmt, point = fb.ds
            ds = _Image(("default", 1, 0, 0), fmt, fb.width, fb.height, fb.samples)
            if point in (_DEPTH, E["DEPTH_STENCIL_ATTACHMENT"]):
                images[_DEPTH] = ds
            if point in (_STENCIL, E["DEPTH_STENCIL_ATTACHMENT"]):
                images[_STENCIL] = ds
        return images

    def _images(self, target):
        """{attachment point: _Image} of the framebuffer bound to target."""
        if self._is_default(target):
            return self._default_images()
        points = _COLOR_POINTS + (_DEPTH, _STENCIL)
        return {p: img for p in points if (img := self._image(target, p)) is not None}

    def _read_image(self):
        """The READ_BUFFER's image of the read framebuffer, or None."""
        src = self._store("READ_BUFFER")
        return self._images(E["READ_FRAMEBUFFER"]).get(src)

    def _draw_images(self):
        """The images the draw buffers of the draw framebuffer write (in order)."""
        images = self._images(E["DRAW_FRAMEBUFFER"])
        out = []
        for i in range(8):
            buf = self._store(f"DRAW_BUFFER{i}")
            if buf != E["NONE"] and buf in images:
                out.append(images[buf])
        return out

    # -- completeness ----------------------------------------------------------------

    def _renderable(self, point, img):
        if point == _DEPTH:
            return img.format in _DEPTH_RENDERABLE
        if point == _STENCIL:
            return img.format in _STENCIL_RENDERABLE
        if img.swizzled:        # a WebGL 1 luminance format stored as R8 / RG8
            return False
        return img.format in _COLOR_RENDERABLE or (
            self._color_buffer_float and img.format in _FLOAT_RENDERABLE)

    def _webgl_status(self, target):
        """checkFramebufferStatus as WebGL 2 defines it (the module docstring)."""
        mesa = self._f.glCheckFramebufferStatus(target)
        if mesa == 0 or self._is_default(target):
            return mesa
        images = self._images(target)
        if any(not self._renderable(p, img) for p, img in images.items()):
            return E["FRAMEBUFFER_INCOMPLETE_ATTACHMENT"]
        if mesa != E["FRAMEBUFFER_COMPLETE"]:
            return mesa
        depth, stencil = images.get(_DEPTH), images.get(_STENCIL)
        if depth and stencil and depth.key != stencil.key:
            return E["FRAMEBUFFER_UNSUPPORTED"]
        if len({(img.width, img.height) for img in images.values()}) > 1:
            return E["FRAMEBUFFER_INCOMPLETE_DIMENSIONS"]
        colors = [images[p].key for p in _COLOR_POINTS if p in images]
        if len(set(colors)) != len(colors):
            return E["FRAMEBUFFER_UNSUPPORTED"]
        if self._kind != "webgl2" and self._webgl1_depth_stencil_mismatch(depth, stencil):
            return E["FRAMEBUFFER_INCOMPLETE_ATTACHMENT"]
        return E["FRAMEBUFFER_COMPLETE"]

    @staticmethod
    def _webgl1_depth_stencil_mismatch(depth, stencil):
        """WebGL 1.0 6.6: a depth-stencil image must be at both points (as
        DEPTH_STENCIL_ATTACHMENT); a depth-only one cannot be at STENCIL_ATTACHMENT."""
        if depth and stencil:
            return False
        if depth:
            return depth.format in _STENCIL_RENDERABLE
        return bool(stencil) and stencil.format in _DEPTH_RENDERABLE

    def checkFramebufferStatus(self, target):
        if target not in (E["FRAMEBUFFER"], E["DRAW_FRAMEBUFFER"], E["READ_FRAMEBUFFER"]):
            return self._f.glCheckFramebufferStatus(target)     # GL's INVALID_ENUM, 0
        return self._webgl_status(target)

    def _complete(self, *targets):
        """Whether the framebuffers bound to targets are complete; if not, records
        INVALID_FRAMEBUFFER_OPERATION (ES 3.0 4.4.4.4) for the caller to return."""
        for target in targets:
            if not self._is_default(target) and \
                    self._webgl_status(target) != E["FRAMEBUFFER_COMPLETE"]:
                self._webgl_error(E["INVALID_FRAMEBUFFER_OPERATION"])
                return False
        return True

    # -- feedback loops ----------------------------------------------------------------

    def _sampled_textures(self):
        """{texture name} the current program's sampler uniforms read."""
        program = self._objects.get(("program", self._store("CURRENT_PROGRAM")))
        if program is None:
            return set()
        unit = self._ffi.new("GLint[1]")
        active = self._store("ACTIVE_TEXTURE")
        names = set()
        for loc, type in program.uniform_types.items():
            binding = _SAMPLER_BINDINGS.get(type)
            if binding is None:
                continue
            self._f.glGetUniformiv(program._name, loc, unit)
            self._f.glActiveTexture(E["TEXTURE0"] + unit[0])
            names.add(self._store(binding))
        self._f.glActiveTexture(active)
        names.discard(0)
        return names

    def _sampled_levels(self, name):
        """The levels of texture `name` a lookup can read (the module docstring)."""
        q = self._ffi.new("GLint[1]")
        values = []
        for pname in ("TEXTURE_BASE_LEVEL", "TEXTURE_MAX_LEVEL", "TEXTURE_MIN_FILTER"):
            self._f.glGetTextureParameteriv(name, E[pname], q)
            values.append(q[0])
        base, top, filter = values
        return range(base, top + 1) if filter in _MIPMAP_FILTERS else range(base, base + 1)

    def _feedback_loop(self):
        """Whether a draw now would sample a texture image it renders into (then
        INVALID_OPERATION is recorded)."""
        if self._is_default(E["DRAW_FRAMEBUFFER"]):
            return False
        attached = [img.key for img in self._images(E["DRAW_FRAMEBUFFER"]).values()
                    if img.key[0] == E["TEXTURE"]]
        if not attached:
            return False
        sampled = self._sampled_textures()
        for _, name, level, _ in attached:
            if name in sampled and level in self._sampled_levels(name):
                self._webgl_error(E["INVALID_OPERATION"])
                return True
        return False

    # -- fragment output types ------------------------------------------------------

    def _output_kinds(self, program):
        """{location: "f4" | "i4" | "u4"} of the program's fragment outputs."""
        if program.output_kinds is None:
            f, name = self._f, program._name
            n = self._ffi.new("GLint[1]")
            f.glGetProgramInterfaceiv(name, _PROGRAM_OUTPUT, _ACTIVE_RESOURCES, n)
            props = self._ffi.new("GLenum[3]", [_RESOURCE_TYPE, _RESOURCE_ARRAY_SIZE,
                                                _RESOURCE_LOCATION])
            values = self._ffi.new("GLint[3]")
            kinds = {}
            for index in range(n[0]):
                f.glGetProgramResourceiv(name, _PROGRAM_OUTPUT, index, 3, props, 3,
                                         self._ffi.NULL, values)
                type, size, location = values[0], values[1], values[2]
                for k in range(max(size, 1)):
                    kinds[max(location, 0) + k] = _OUTPUT_KINDS.get(type, "f4")
            program.output_kinds = kinds or {0: "f4"}       # ES 1.00: gl_FragColor
        return program.output_kinds

    def _outputs_match(self):
        """Whether each draw buffer's type matches the output written to it, and no
        32-bit float buffer is blended without EXT_float_blend (else INVALID_OPERATION
        is recorded)."""
        if self._is_default(E["DRAW_FRAMEBUFFER"]):
            return True
        program = self._objects.get(("program", self._store("CURRENT_PROGRAM")))
        if program is None:
            return True
        kinds = self._output_kinds(program)
        images = self._images(E["DRAW_FRAMEBUFFER"])
        blend = not self._float_blend and self._f.glIsEnabled(E["BLEND"])
        for i in range(8):
            img = images.get(self._store(f"DRAW_BUFFER{i}"))
            if img is None:
                continue
            if (i in kinds and self._color_class(img.format) != kinds[i]) or \
                    (blend and img.format in _FLOAT32):
                self._webgl_error(E["INVALID_OPERATION"])
                return False
        return True

    # -- binding, attaching, querying ------------------------------------------------

    def bindFramebuffer(self, target, fb):
        self._f.glBindFramebuffer(target, self._fb.fbo if fb is None else fb._name)

    def deleteFramebuffer(self, fb):
        """Deleting a bound framebuffer binds the default one (ES 3.0 4.4.1): GL's
        0 here would be no framebuffer at all, so the adapter rebinds its own."""
        if fb is None or fb._deleted:
            return
        bound = [t for t, p in ((E["DRAW_FRAMEBUFFER"], "DRAW_FRAMEBUFFER_BINDING"),
                                (E["READ_FRAMEBUFFER"], "READ_FRAMEBUFFER_BINDING"))
                 if self._store(p) == fb._name]
        self._delete("framebuffer", fb)
        for target in bound:
            self._f.glBindFramebuffer(target, self._fb.fbo)

    def _attachable(self, target):
        """Attaching to the default framebuffer is INVALID_OPERATION (ES 3.0 4.4.2);
        the adapter's stand-in is a real framebuffer object GL would let it change."""
        if target in (E["FRAMEBUFFER"], E["DRAW_FRAMEBUFFER"], E["READ_FRAMEBUFFER"]) \
                and self._is_default(target):
            self._webgl_error(E["INVALID_OPERATION"])
            return False
        return True

    def framebufferRenderbuffer(self, target, attachment, rbtarget, rb):
        if self._attachable(target):
            self._f.glFramebufferRenderbuffer(target, attachment, rbtarget, self._n(rb))

    def framebufferTexture2D(self, target, attachment, textarget, tex, level):
        if self._attachable(target):
            self._f.glFramebufferTexture2D(target, attachment, textarget, self._n(tex),
                                           level)

    def framebufferTextureLayer(self, target, attachment, tex, level, layer):
        if self._attachable(target):
            self._f.glFramebufferTextureLayer(target, attachment, self._n(tex), level,
                                              layer)

    def drawBuffers(self, buffers):
        """ES 3.0 4.2.1: a framebuffer object takes NONE or COLOR_ATTACHMENTi as
        buffer i, the default framebuffer one buffer, BACK or NONE (its BACK is the
        stand-in's COLOR_ATTACHMENT0); anything else is INVALID_OPERATION (GL is
        laxer).  Too many buffers: GL's INVALID_VALUE."""
        buffers = list(buffers)
        default = self._is_default(E["DRAW_FRAMEBUFFER"])
        if default:
            ok = len(buffers) == 1 and buffers[0] in (E["BACK"], E["NONE"])
            buffers = [E["COLOR_ATTACHMENT0"] if b == E["BACK"] else b for b in buffers]
        else:
            ok = all(b in (E["NONE"], E["COLOR_ATTACHMENT0"] + i)
                     for i, b in enumerate(buffers))
        if not ok and len(buffers) <= 8:
            return self._webgl_error(E["INVALID_OPERATION"])
        self._f.glDrawBuffers(len(buffers), self._ffi.new("GLenum[]", buffers or [0]))

    def readBuffer(self, src):
        """The default framebuffer reads BACK or NONE (ES 3.0 4.3.1), mapped to the
        stand-in's COLOR_ATTACHMENT0; a color attachment there is INVALID_OPERATION."""
        if self._is_default(E["READ_FRAMEBUFFER"]):
            if src == E["BACK"]:
                src = E["COLOR_ATTACHMENT0"]
            elif src in _COLOR_POINTS:
                return self._webgl_error(E["INVALID_OPERATION"])
        self._f.glReadBuffer(src)

    def getFramebufferAttachmentParameter(self, target, attachment, pname):
        """The attached WebGLTexture / WebGLRenderbuffer for OBJECT_NAME, a number
        otherwise; on the default framebuffer BACK/DEPTH/STENCIL, FRAMEBUFFER_DEFAULT."""
        default = self._is_default(target) if target in (
            E["FRAMEBUFFER"], E["DRAW_FRAMEBUFFER"], E["READ_FRAMEBUFFER"]) else False
        if default:
            if attachment not in _DEFAULT_POINTS:
                return self._webgl_error(E["INVALID_ENUM"])
            attachment = _DEFAULT_POINTS[attachment]
        value = self._fap(target, attachment, pname)
        if self._failed():
            return None
        if pname == E["FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE"]:
            return E["FRAMEBUFFER_DEFAULT"] if default and value != E["NONE"] else value
        if pname == E["FRAMEBUFFER_ATTACHMENT_OBJECT_NAME"]:
            if default:
                return None
            kind = self._fap(target, attachment, E["FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE"])
            if kind == E["NONE"]:
                return None
            return self._objects.get(
                ("renderbuffer" if kind == E["RENDERBUFFER"] else "texture", value))
        return value

    def _invalidate_points(self, target, attachments):
        """The attachments GL gets, or None after INVALID_ENUM: the default
        framebuffer names COLOR / DEPTH / STENCIL only (ES 3.0 4.5)."""
        attachments = list(attachments)
        if target in (E["FRAMEBUFFER"], E["DRAW_FRAMEBUFFER"], E["READ_FRAMEBUFFER"]) \
                and self._is_default(target):
            if any(a not in (E["COLOR"], E["DEPTH"], E["STENCIL"]) for a in attachments):
                return self._webgl_error(E["INVALID_ENUM"])
            return [_DEFAULT_POINTS[a] for a in attachments]
        return attachments

    def invalidateFramebuffer(self, target, attachments):
        points = self._invalidate_points(target, attachments)
        if points is not None:
            self._f.glInvalidateFramebuffer(target, len(points),
                                            self._ffi.new("GLenum[]", points or [0]))

    def invalidateSubFramebuffer(self, target, attachments, x, y, width, height):
        points = self._invalidate_points(target, attachments)
        if points is not None:
            self._f.glInvalidateSubFramebuffer(target, len(points),
                                               self._ffi.new("GLenum[]", points or [0]),
                                               x, y, width, height)

    # -- renderbuffers ---------------------------------------------------------------

    def _storage_format(self, internalformat):
        """The format GL gets, or None after recording INVALID_ENUM."""
        if self._kind != "webgl2" and internalformat not in _WEBGL1_RENDERBUFFER_FORMATS:
            return self._webgl_error(E["INVALID_ENUM"])
        if internalformat in _RENDERBUFFER_FORMATS or (
                self._color_buffer_float and internalformat in _FLOAT_RENDERABLE):
            return E["DEPTH24_STENCIL8"] if internalformat == E["DEPTH_STENCIL"] \
                else internalformat
        return self._webgl_error(E["INVALID_ENUM"])

    def renderbufferStorage(self, target, internalformat, width, height):
        fmt = self._storage_format(internalformat)
        if fmt is not None:
            self._f.glRenderbufferStorage(target, fmt, width, height)

    def renderbufferStorageMultisample(self, target, samples, internalformat, width, height):
        fmt = self._storage_format(internalformat)
        if fmt is None:
            return
        if samples > 0 and fmt in (_SIGNED_INT | _UNSIGNED_INT):
            return self._webgl_error(E["INVALID_OPERATION"])
        self._f.glRenderbufferStorageMultisample(target, samples, fmt, width, height)

    def getRenderbufferParameter(self, target, pname):
        out = self._ffi.new("GLint[1]")
        self._f.glGetRenderbufferParameteriv(target, pname, out)
        return None if self._failed() else out[0]

    def getInternalformatParameter(self, target, internalformat, pname):
        """SAMPLES: an Int32Array of the counts, largest first (none for integer
        formats, ES 3.0 6.1.15)."""
        if internalformat not in _RENDERBUFFER_FORMATS and not (
                self._color_buffer_float and internalformat in _FLOAT_RENDERABLE):
            return self._webgl_error(E["INVALID_ENUM"])
        if pname != E["SAMPLES"] or target != E["RENDERBUFFER"]:
            return self._webgl_error(E["INVALID_ENUM"])
        if internalformat in (_SIGNED_INT | _UNSIGNED_INT):
            return np.zeros(0, np.int32)
        n = self._ffi.new("GLint[1]")
        self._f.glGetInternalformativ(target, internalformat, E["NUM_SAMPLE_COUNTS"], 1, n)
        out = np.zeros(max(n[0], 1), np.int32)
        self._f.glGetInternalformativ(target, internalformat, pname, out.size,
                                      self._ffi.from_buffer("GLint[]", out))
        return out[:n[0]]

    # -- reading -----------------------------------------------------------------------

    def _read_pairs(self, img):
        """The (format, type) pairs ES 3.0 4.3.1 lets readPixels use on img."""
        fmt = img.format
        if fmt in _SIGNED_INT:
            pairs = {(E["RGBA_INTEGER"], E["INT"])}
        elif fmt in _UNSIGNED_INT:
            pairs = {(E["RGBA_INTEGER"], E["UNSIGNED_INT"])}
        elif fmt in _FLOAT:
            pairs = {(E["RGBA"], E["FLOAT"])}
        else:
            pairs = {(E["RGBA"], E["UNSIGNED_BYTE"])}
            if fmt == E["RGB10_A2"]:
                pairs.add((E["RGBA"], E["UNSIGNED_INT_2_10_10_10_REV"]))
        pairs.add(self._implementation_read_pair())
        return pairs

    def _implementation_read_pair(self):
        fmt = self._store("IMPLEMENTATION_COLOR_READ_FORMAT")
        type = self._store("IMPLEMENTATION_COLOR_READ_TYPE")
        return fmt, E["UNSIGNED_SHORT_5_5_5_1"] if type == _UNSIGNED_SHORT_1_5_5_5_REV else type

    def _read_allowed(self, width, height, format, type, pixels, offset):
        """Whether readPixels(format, type, pixels) may go to GL (else an error is
        recorded).  A missing read buffer is left to GL."""
        if format not in _READ_FORMATS or type not in _READ_TYPES:
            # e.g. DEPTH_COMPONENT, which desktop GL reads and ES does not know
            self._webgl_error(E["INVALID_ENUM"])
            return False
        if not isinstance(pixels, (int, np.integer)):
            view = np.asarray(pixels)
            if view.dtype.str[1:] != _VIEW_DTYPES[type] or \
                    (view.size - offset) * view.itemsize < \
                    self._pack_bytes(width, height, format, type):
                self._webgl_error(E["INVALID_OPERATION"])
                return False
        img = self._read_image()
        if img is not None and (format, type) not in self._read_pairs(img):
            self._webgl_error(E["INVALID_OPERATION"])
            return False
        return True

    def _pack_bytes(self, width, height, format, type):
        """Bytes readPixels writes up to the last pixel (ES 3.0 4.3.2 pack rules)."""
        if width <= 0 or height <= 0:
            return 0
        bpp, elem = _pixel_bytes(format, type)
        align = self._store("PACK_ALIGNMENT")
        row = (self._store("PACK_ROW_LENGTH") or width) * bpp
        stride = row if elem >= align else -(-row // align) * align
        return (self._store("PACK_SKIP_ROWS") + height - 1) * stride + \
            (self._store("PACK_SKIP_PIXELS") + width) * bpp

    # -- clears --------------------------------------------------------------------

    def _color_class(self, fmt):
        if fmt in _SIGNED_INT:
            return "i4"
        return "u4" if fmt in _UNSIGNED_INT else "f4"

    def _clear_allowed(self, mask):
        if mask & E["COLOR_BUFFER_BIT"] and any(
                self._color_class(img.format) != "f4" for img in self._draw_images()):
            self._webgl_error(E["INVALID_OPERATION"])
            return False
        return True

    def _clear_buffer_allowed(self, buffer, drawbuffer, dtype):
        """clearBuffer{f,i,ui}v(COLOR, i) must match draw buffer i's type."""
        if buffer != E["COLOR"] or not 0 <= drawbuffer < 8:
            return True             # depth / stencil and bad indices: GL's rules
        images = self._images(E["DRAW_FRAMEBUFFER"])
        img = images.get(self._store(f"DRAW_BUFFER{drawbuffer}"))
        if img is not None and self._color_class(img.format) != dtype:
            self._webgl_error(E["INVALID_OPERATION"])
            return False
        return True

    # -- blits -------------------------------------------------------------------------

    def _blit_error(self, mask, src, dst):
        """INVALID_OPERATION for the blits WebGL 2 / ES 3.0 forbid and GL 4.5 allows."""
        read = self._images(E["READ_FRAMEBUFFER"])
        draw = self._images(E["DRAW_FRAMEBUFFER"])
        if any(img.samples for img in read.values()) and src != dst:
            return True         # ES 3.0 4.3.3: a resolve keeps the same bounds
        pairs = []
        if mask & E["COLOR_BUFFER_BIT"]:
            src = read.get(self._store("READ_BUFFER"))
            pairs += [(src, dst, True) for dst in self._draw_images()]
        for bit, point in (("DEPTH_BUFFER_BIT", _DEPTH), ("STENCIL_BUFFER_BIT", _STENCIL)):
            if mask & E[bit]:
                pairs.append((read.get(point), draw.get(point), False))
        if any(img.samples for img in draw.values()):      # ES 3.0 4.3.3
            return True
        for src, dst, color in pairs:
            if src is None or dst is None:
                continue
            if src.key == dst.key:                  # WebGL 2.0 section 5
                return True
            if color and src.samples and src.format != dst.format:   # ES 3.0 4.3.3
                return True
        return False

    def blitFramebuffer(self, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1,
                        mask, filter):
        if not self._complete(E["READ_FRAMEBUFFER"], E["DRAW_FRAMEBUFFER"]):
            return
        if self._blit_error(mask, (srcX0, srcY0, srcX1, srcY1),
                            (dstX0, dstY0, dstX1, dstY1)):
            return self._webgl_error(E["INVALID_OPERATION"])
        self._f.glBlitFramebuffer(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1,
                                  mask, filter)
