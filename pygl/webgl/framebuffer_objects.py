"""Framebuffer objects: attachments, completeness, bindings, draw and read buffers
(ES 3.0 §4.2.1, §4.3.1, §4.4, §4.5, §6.1.13; WebGL 1.0 §6.6; WebGL 2.0 §5.27,
§5.29, §5.34).

A WebGLFramebuffer holds one Attachment per attachment point; it answers the
framebuffer interface draw.py, readback.py and blit.py use (is_default, width, height,
samples, status(), read_surface(), draw_surface(i), depth_surface(), written() ...)
the same way DefaultFramebuffer (framebuffer.py) does, so draws, clears, reads and
blits never ask which kind is bound.

Attachment points: WebGL 2 has DEPTH and STENCIL; DEPTH_STENCIL_ATTACHMENT attaches
one image to both (ES 3.0 §4.4.2.3).  WebGL 1 has DEPTH_STENCIL_ATTACHMENT as a point
of its own and makes any two of the three depth/stencil points UNSUPPORTED (WebGL 1.0
§6.6).  Color texture images are rendered in place (surfaces.texture_surface);
depth texture images through depth_attachments.py.

Completeness (status) is computed on each call from the attached images, so any
change to an image (texImage2D, renderbufferStorage, deleteTexture) is seen at once;
draws reuse theirs while layout_key() is unchanged.
"""
from .. import constants as GL
from . import args
from . import surfaces as S
from .depth_attachments import depth_image, mark_written, new_depth_store
from .objects import WebGLObject
from .renderbuffers import WebGLRenderbuffer, channel_bits, depth_bits, is_color, \
    stencil_bits
from .textures import CUBE_FACES, MAX_LEVEL_2D, MAX_LEVEL_3D, MAX_LAYERS, MAX_SIZE_3D, \
    WebGLTexture

MAX_COLOR_ATTACHMENTS = 8
MAX_DRAW_BUFFERS = 8
COLOR_POINTS = tuple(GL.COLOR_ATTACHMENT0 + i for i in range(MAX_COLOR_ATTACHMENTS))
# COLOR_ATTACHMENT8..15 are enums of ES 3.0 past the limit: INVALID_OPERATION
COLOR_ENUMS = frozenset(GL.COLOR_ATTACHMENT0 + i for i in range(16))
DS_POINTS = (GL.DEPTH_ATTACHMENT, GL.STENCIL_ATTACHMENT, GL.DEPTH_STENCIL_ATTACHMENT)
NUM_SAMPLE_COUNTS = 0x9380
COLOR_RENDERABLE_FLOAT = {"EXT_color_buffer_float": ("16", "32", "11_11_10"),
                          "EXT_color_buffer_half_float": ("16",),
                          "WEBGL_color_buffer_float": ("32",)}


class Attachment:
    """What one attachment point names: a texture image (level, cube face index 0..5,
    layer of a 3D / array texture) or a renderbuffer."""
    __slots__ = ("obj", "level", "face", "layer", "_view")

    def __init__(self, obj, level=0, face=0, layer=0):
        self.obj, self.level, self.face, self.layer = obj, level, face, layer
        self._view = None            # (TextureImage, its color Surface)

    @property
    def is_texture(self):
        return isinstance(self.obj, WebGLTexture)

    def same_image(self, other):
        return (other is not None and self.obj is other.obj and self.level == other.level
                and self.face == other.face and self.layer == other.layer)

    def image(self):
        """(width, height, layers, Format, samples) of the image, or None when the
        texture has no image at the level (or a renderbuffer no storage yet: 0 x 0)."""
        if self.is_texture:
            img = self.obj._images.get((self.face, self.level))
            if img is None:
                return None
            return img.width, img.height, img.depth, img.fmt, 0
        rb = self.obj
        return rb._width, rb._height, 1, rb._fmt, rb._samples

    def fmt(self):
        im = self.image()
        return None if im is None else im[3]

    def color_surface(self):
        if not self.is_texture:
            return self.obj._color
        img = self.obj._images.get((self.face, self.level))
        if self._view is None or self._view[0] is not img:
            self._view = (img, S.texture_surface(img, self.layer))
        return self._view[1]

    def _depth_image(self, ctx):
        img = self.obj._images.get((self.face, self.level))
        return depth_image(ctx, self.obj, self.face, self.level, self.layer,
                           depth_bits(img.fmt), stencil_bits(img.fmt) > 0)

    def depth_surface(self, ctx):
        return self._depth_image(ctx).depth if self.is_texture else self.obj._depth

    def stencil_surface(self, ctx):
        return self._depth_image(ctx).stencil if self.is_texture else self.obj._stencil

    def written(self, ctx, depth):
        if not self.is_texture:
            return
        if depth:
            mark_written(ctx, self.obj, self.face, self.level, self.layer)
        else:
            self.obj._changed()


def color_renderable(ctx, fmt):
    """ES 3.0 table 3.13 (plus the float formats of the color-buffer extensions)."""
    if fmt.kind in ("unorm", "srgb"):
        return fmt.renderable
    if fmt.kind in ("int", "uint"):
        return fmt.base in ("R", "RG", "RGBA")          # no RGB integer formats
    if fmt.kind == "float":
        if fmt.base not in ("R", "RG", "RGBA", "RGB"):
            return False
        for ext, bits in COLOR_RENDERABLE_FLOAT.items():
            if fmt.bits in bits and ctx._ext_on(ext) and (
                    fmt.base != "RGB" or fmt.bits == "11_11_10" or
                    ext == "EXT_color_buffer_half_float"):
                return True
    return False


class WebGLFramebuffer(WebGLObject):
    __slots__ = ("_attachments", "_draw_buffers", "_read_buffer", "_bound_once")
    is_default = False

    def __init__(self, ctx):
        super().__init__(ctx)
        self._attachments = {}       # attachment point enum -> Attachment
        # ES 3.0 table 6.13 initial values
        self._draw_buffers = [GL.COLOR_ATTACHMENT0] + [GL.NONE] * (MAX_DRAW_BUFFERS - 1)
        self._read_buffer = GL.COLOR_ATTACHMENT0
        self._bound_once = False

    # ------------------------------------------------------------ attachments --
    def _depth_att(self):
        a = self._attachments
        return a.get(GL.DEPTH_ATTACHMENT) or a.get(GL.DEPTH_STENCIL_ATTACHMENT)

    def _stencil_att(self):
        a = self._attachments
        return a.get(GL.STENCIL_ATTACHMENT) or a.get(GL.DEPTH_STENCIL_ATTACHMENT)

    def _first_image(self):
        for att in self._attachments.values():
            im = att.image()
            if im is not None:
                return im
        return None

    @property
    def width(self):
        im = self._first_image()
        return im[0] if im else 0

    @property
    def height(self):
        im = self._first_image()
        return im[1] if im else 0

    @property
    def samples(self):
        im = self._first_image()
        return max(im[4], 1) if im else 1

    def empty(self):
        return self.width == 0 or self.height == 0

    # ----------------------------------------------------------- completeness --
    def status(self):
        """ES 3.0 §4.4.4.2 framebuffer completeness, with WebGL's additions."""
        atts = list(self._attachments.items())
        for point, att in atts:
            if not self._attachment_complete(point, att):
                return GL.FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        if not atts:
            return GL.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
        images = [att.image() for _, att in atts]
        # WebGL 1.0 §6.6 / WebGL 2.0 §5.27: every attachment the same size
        if len({(im[0], im[1]) for im in images}) > 1:
            return GL.FRAMEBUFFER_INCOMPLETE_DIMENSIONS
        # ES 3.0 §4.4.4.2: one RENDERBUFFER_SAMPLES for all (textures count as 0)
        if len({im[4] for im in images}) > 1:
            return GL.FRAMEBUFFER_INCOMPLETE_MULTISAMPLE
        if self._ctx._webgl2:
            # WebGL (1.0 §6.6's rule as WebGL 2 implementations keep it): depth and
            # stencil attachments, when both present, must be the same image
            d = self._attachments.get(GL.DEPTH_ATTACHMENT)
            s = self._attachments.get(GL.STENCIL_ATTACHMENT)
            if d is not None and s is not None and not d.same_image(s):
                return GL.FRAMEBUFFER_UNSUPPORTED
        elif sum(p in self._attachments for p in DS_POINTS) > 1:
            return GL.FRAMEBUFFER_UNSUPPORTED       # WebGL 1.0 §6.6
        # WebGL 2.0 §5.34 (and WEBGL_draw_buffers): one image at two color points
        colors = [a for p, a in atts if p in COLOR_POINTS]
        if any(a.same_image(b) for i, a in enumerate(colors) for b in colors[i + 1:]):
            return GL.FRAMEBUFFER_UNSUPPORTED
        return GL.FRAMEBUFFER_COMPLETE

    def layout_key(self):
        """What status() and the surfaces depend on here, for a draw's cached setup
        (draw.py DrawSetup): the draw buffers and, per attachment point, the
        Attachment (a new one for every framebufferTexture* / framebufferRenderbuffer)
        with the texture image it names (texImage* and texStorage* make new images;
        a TextureImage never changes its size or format) or the renderbuffer's
        storage (renderbufferStorage replaces it).  None when a depth or stencil
        texture image is attached: its surfaces reload from the texels whenever the
        texture changed (depth_attachments.py), so every draw asks for them afresh."""
        key = [tuple(self._draw_buffers)]
        for point, att in self._attachments.items():
            obj = att.obj
            if isinstance(obj, WebGLTexture):
                img = obj._images.get((att.face, att.level))
                if img is not None and (depth_bits(img.fmt) or stencil_bits(img.fmt)):
                    return None
                key.append((point, att, img))
            else:
                key.append((point, att, obj._fmt, obj._width, obj._height, obj._samples,
                            obj._color, obj._depth, obj._stencil))
        return tuple(key)

    def _attachment_complete(self, point, att):
        """ES 3.0 §4.4.4.1 attachment completeness (WebGL 1.0 §6.6 for the points)."""
        im = att.image()
        if im is None:
            return False
        width, height, layers, fmt, _ = im
        if width == 0 or height == 0 or fmt is None or att.layer >= layers:
            return False
        webgl2 = self._ctx._webgl2
        if point in COLOR_POINTS:
            return is_color(fmt) and color_renderable(self._ctx, fmt)
        d, s = depth_bits(fmt), stencil_bits(fmt)
        if point == GL.DEPTH_ATTACHMENT:
            return d > 0 and (webgl2 or s == 0)
        if point == GL.STENCIL_ATTACHMENT:
            return s > 0 and (webgl2 or d == 0)
        return d > 0 and s > 0                       # WebGL 1 DEPTH_STENCIL_ATTACHMENT

    # --------------------------------------------------------------- surfaces --
    def _color_att(self, point):
        att = self._attachments.get(point)
        if att is None or att.image() is None or att.fmt() is None:
            return None
        return att

    def draw_surface(self, i):
        att = self._color_att(self._draw_buffers[i]) if i < MAX_DRAW_BUFFERS else None
        return att.color_surface() if att else None

    def draw_format(self, i):
        att = self._color_att(self._draw_buffers[i]) if i < MAX_DRAW_BUFFERS else None
        return att.fmt() if att else None

    def read_surface(self):
        att = self._color_att(self._read_buffer)
        return att.color_surface() if att else None

    def read_format(self):
        att = self._color_att(self._read_buffer)
        return att.fmt() if att else None

    def _ds_att(self, att, bits):
        if att is None or att.image() is None or att.fmt() is None or not bits(att.fmt()):
            return None
        return att

    def depth_surface(self):
        att = self._ds_att(self._depth_att(), depth_bits)
        return att.depth_surface(self._ctx) if att else None

    def stencil_surface(self):
        att = self._ds_att(self._stencil_att(), stencil_bits)
        return att.stencil_surface(self._ctx) if att else None

    def depth_bits(self):
        att = self._ds_att(self._depth_att(), depth_bits)
        return depth_bits(att.fmt()) if att else 0

    def stencil_bits(self):
        return 8 if self._ds_att(self._stencil_att(), stencil_bits) else 0

    def color_bits(self):
        """(R, G, B, A) bits of the first color attachment (getParameter RED_BITS...:
        Mesa takes the framebuffer's visual from its first color buffer)."""
        for p in COLOR_POINTS:
            att = self._color_att(p)
            if att is not None:
                return channel_bits(att.fmt())[:4]
        return (0, 0, 0, 0)

    def written(self, color=True, depth=False, stencil=False):
        ctx = self._ctx
        if color:
            for i in range(MAX_DRAW_BUFFERS):
                att = self._color_att(self._draw_buffers[i])
                if att is not None:
                    att.written(ctx, False)
        if depth and self._ds_att(self._depth_att(), depth_bits):
            self._depth_att().written(ctx, True)
        if stencil and self._ds_att(self._stencil_att(), stencil_bits):
            self._stencil_att().written(ctx, False)

    def attached(self, tex):
        """[(attachment point, Attachment)] naming texture or renderbuffer `tex`."""
        return [(p, a) for p, a in self._attachments.items() if a.obj is tex]


class FramebufferObjectMixin:
    """Framebuffer objects, attachments and their queries (WebGL 1 and 2)."""

    def _init_framebuffers(self):
        self._draw_fbo = None
        self._read_fbo = None
        self._depth_images = new_depth_store()

    def _fb_targets(self):
        return (GL.FRAMEBUFFER, GL.DRAW_FRAMEBUFFER, GL.READ_FRAMEBUFFER) if self._webgl2 \
            else (GL.FRAMEBUFFER,)

    def _framebuffer(self, target):
        """The framebuffer bound to a target: the WebGLFramebuffer, or the default one
        (ctx._fb) when null is bound.  FRAMEBUFFER means the draw binding."""
        fbo = self._read_fbo if target == GL.READ_FRAMEBUFFER else self._draw_fbo
        return self._fb if fbo is None else fbo

    def _fbo_binding(self, target):
        return self._read_fbo if target == GL.READ_FRAMEBUFFER else self._draw_fbo

    # ------------------------------------------------------------ objects --
    def createFramebuffer(self):
        return WebGLFramebuffer(self)

    def isFramebuffer(self, framebuffer):
        fb = args.obj(framebuffer, WebGLFramebuffer, "isFramebuffer")
        return fb is not None and self._owns(fb) and not fb._deleted and fb._bound_once

    def bindFramebuffer(self, target, framebuffer):
        target = args.uint32(target)
        fb = args.obj(framebuffer, WebGLFramebuffer, "bindFramebuffer")
        if target not in self._fb_targets():
            return self._error(GL.INVALID_ENUM)
        if fb is not None:
            if not self._check_bindable(fb):
                return
            fb._bound_once = True
        if target in (GL.FRAMEBUFFER, GL.DRAW_FRAMEBUFFER):
            self._draw_fbo = fb
        if target in (GL.FRAMEBUFFER, GL.READ_FRAMEBUFFER):
            self._read_fbo = fb

    def deleteFramebuffer(self, framebuffer):
        fb = args.obj(framebuffer, WebGLFramebuffer, "deleteFramebuffer")
        if fb is None or not self._check_owned(fb) or fb._deleted:
            return
        fb._deleted = True
        # ES 3.0 §4.4.1: a bound framebuffer that is deleted reverts to the default
        if self._draw_fbo is fb:
            self._draw_fbo = None
        if self._read_fbo is fb:
            self._read_fbo = None

    def deleteTexture(self, texture):
        """ES 3.0 §4.4.2.3: a texture deleted while attached to a bound framebuffer is
        first detached from it (then textures.py deletes it)."""
        tex = args.obj(texture, WebGLTexture, "deleteTexture")
        if tex is not None and self._owns(tex) and not tex._deleted:
            self._detach_from_bound_framebuffers(tex)
        super().deleteTexture(texture)

    def _detach_from_bound_framebuffers(self, obj):
        for fbo in {id(f): f for f in (self._draw_fbo, self._read_fbo) if f}.values():
            for point, _ in fbo.attached(obj):
                del fbo._attachments[point]

    def _copy_feedback_loop(self, tex, face, level, layer=0):
        """Feedback loops (WebGL 1.0 §6.26, ES 3.0 §4.4.3): True when copyTexImage2D /
        copyTexSubImage* would write the image (tex, cube face index, level, layer)
        that the READ framebuffer reads (its READ_BUFFER attachment):
        INVALID_OPERATION.  THE HOOK for textures.py / readback.py's copy paths."""
        fbo = self._read_fbo
        att = fbo._attachments.get(fbo._read_buffer) if fbo is not None else None
        return att is not None and att.obj is tex and att.face == face and \
            att.level == level and att.layer == layer

    # ------------------------------------------------------------ attaching --
    def _attach_target(self, target, attachment):
        """The bound framebuffer object and the attachment points an attachment enum
        names, or None after recording the error."""
        if target not in self._fb_targets():
            return self._error(GL.INVALID_ENUM)
        points = self._attachment_points(attachment)
        if points is None:
            return None
        fbo = self._fbo_binding(target)
        if fbo is None:
            return self._error(GL.INVALID_OPERATION)     # the default framebuffer
        return fbo, points

    def _attachment_points(self, attachment):
        # WebGL 1 has COLOR_ATTACHMENT0 only, WEBGL_draw_buffers adds 1..7 (in WebGL 1,
        # past MAX_COLOR_ATTACHMENTS_WEBGL is INVALID_ENUM, as Chrome has it)
        many = self._webgl2 or self._extension_enabled("WEBGL_draw_buffers")
        if attachment in COLOR_POINTS[:MAX_COLOR_ATTACHMENTS if many else 1]:
            return (attachment,)
        if attachment in (GL.DEPTH_ATTACHMENT, GL.STENCIL_ATTACHMENT):
            return (attachment,)
        if attachment == GL.DEPTH_STENCIL_ATTACHMENT:
            return (GL.DEPTH_ATTACHMENT, GL.STENCIL_ATTACHMENT) if self._webgl2 \
                else (attachment,)
        if self._webgl2 and attachment in COLOR_ENUMS:
            return self._error(GL.INVALID_OPERATION)     # ES 3.0 §4.4.2.4: m >= max
        return self._error(GL.INVALID_ENUM)

    def _set_attachment(self, fbo, points, make):
        for p in points:
            if make is None:
                fbo._attachments.pop(p, None)
            else:
                fbo._attachments[p] = make()

    def framebufferTexture2D(self, target, attachment, textarget, texture, level):
        target, attachment = args.uint32(target), args.uint32(attachment)
        textarget, level = args.uint32(textarget), args.int32(level)
        tex = args.obj(texture, WebGLTexture, "framebufferTexture2D")
        bound = self._attach_target(target, attachment)
        if bound is None:
            return
        if textarget != GL.TEXTURE_2D and textarget not in CUBE_FACES:
            return self._error(GL.INVALID_ENUM)
        if tex is None:
            return self._set_attachment(*bound, None)
        if not self._check_bindable(tex):
            return
        want = GL.TEXTURE_2D if textarget == GL.TEXTURE_2D else GL.TEXTURE_CUBE_MAP
        if tex._target != want:
            return self._error(GL.INVALID_OPERATION)
        # WebGL 1.0 §6.6: level 0 only, unless OES_fbo_render_mipmap (core in WebGL 2,
        # CORE_2); ES 3.0 §4.4.2.4: 0..log2(max size)
        if level < 0 or level > (MAX_LEVEL_2D if self._extension_enabled(
                "OES_fbo_render_mipmap") else 0):
            return self._error(GL.INVALID_VALUE)
        face = CUBE_FACES.index(textarget) if textarget in CUBE_FACES else 0
        self._set_attachment(*bound, lambda: Attachment(tex, level, face))

    def framebufferRenderbuffer(self, target, attachment, renderbuffertarget,
                                renderbuffer):
        target, attachment = args.uint32(target), args.uint32(attachment)
        rbtarget = args.uint32(renderbuffertarget)
        rb = args.obj(renderbuffer, WebGLRenderbuffer, "framebufferRenderbuffer")
        bound = self._attach_target(target, attachment)
        if bound is None:
            return
        if rbtarget != GL.RENDERBUFFER:
            return self._error(GL.INVALID_ENUM)
        if rb is None:
            return self._set_attachment(*bound, None)
        if not self._check_bindable(rb):
            return
        if not rb._bound_once:       # a name never bound is not a renderbuffer yet
            return self._error(GL.INVALID_OPERATION)
        self._set_attachment(*bound, lambda: Attachment(rb))

    # ---------------------------------------------------------- draw buffers --
    def _set_draw_buffers(self, bufs):
        """ES 3.0 §4.2.1: the default framebuffer takes [BACK] or [NONE]; a framebuffer
        object COLOR_ATTACHMENTi at position i, or NONE."""
        if len(bufs) > MAX_DRAW_BUFFERS:
            return self._error(GL.INVALID_VALUE)
        fb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        for i, b in enumerate(bufs):
            if b not in COLOR_ENUMS and b not in (GL.NONE, GL.BACK):
                return self._error(GL.INVALID_ENUM)
            if fb.is_default:
                ok = len(bufs) == 1 and b in (GL.BACK, GL.NONE)
            else:
                ok = b == GL.NONE or b == GL.COLOR_ATTACHMENT0 + i
            if not ok:
                return self._error(GL.INVALID_OPERATION)
        fb._draw_buffers[:] = bufs + [GL.NONE] * (MAX_DRAW_BUFFERS - len(bufs))

    def _draw_buffers_webgl(self, buffers):
        """WEBGL_draw_buffers' drawBuffersWEBGL (EXT_draw_buffers): ES 3.0's rules,
        except that a default-framebuffer list of other than one entry is
        INVALID_VALUE, as Chrome and WebKit make it."""
        bufs = _buffer_list(buffers, "drawBuffersWEBGL")
        if self._draw_fbo is None and len(bufs) != 1:
            return self._error(GL.INVALID_VALUE)
        self._set_draw_buffers(bufs)

    # -------------------------------------------------------------- queries --
    def checkFramebufferStatus(self, target):
        target = args.uint32(target)
        if target not in self._fb_targets():
            self._error(GL.INVALID_ENUM)
            return 0
        return self._framebuffer(target).status()

    def getFramebufferAttachmentParameter(self, target, attachment, pname):
        target, attachment = args.uint32(target), args.uint32(attachment)
        pname = args.uint32(pname)
        if target not in self._fb_targets():
            return self._error(GL.INVALID_ENUM)
        fbo = self._fbo_binding(target)
        if fbo is None:
            if not self._webgl2:                     # ES 2.0 §6.1.3
                return self._error(GL.INVALID_OPERATION)
            return self._default_attachment_parameter(attachment, pname)
        points = self._attachment_points(attachment)
        if points is None:
            return None
        atts = [fbo._attachments.get(p) for p in points]
        att = atts[0]
        if len(atts) == 2:
            # ES 3.0 §6.1.13: DEPTH_STENCIL_ATTACHMENT names one image or is an error
            if (atts[0] is None) != (atts[1] is None) or \
                    (att is not None and not att.same_image(atts[1])):
                return self._error(GL.INVALID_OPERATION)
            if pname == GL.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
                return self._error(GL.INVALID_OPERATION)
        return self._attachment_parameter(att, points[0], pname)

    def _attachment_parameter(self, att, point, pname):
        if pname == GL.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
            if att is None:
                return GL.NONE
            return GL.TEXTURE if att.is_texture else GL.RENDERBUFFER
        if pname == GL.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
            return None if att is None else att.obj
        if att is None:
            # ES 3.0 §6.1.13: with no image, every other query is INVALID_OPERATION
            # (ES 2.0: INVALID_ENUM)
            return self._error(GL.INVALID_OPERATION if self._webgl2 else GL.INVALID_ENUM)
        if att.is_texture:
            tex = att.obj
            if pname == GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
                return att.level
            if pname == GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
                return CUBE_FACES[att.face] if tex._target == GL.TEXTURE_CUBE_MAP else 0
            if pname == GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER and self._webgl2:
                return att.layer if tex._target in (GL.TEXTURE_3D, GL.TEXTURE_2D_ARRAY) \
                    else 0
        if not self._webgl2:
            return self._error(GL.INVALID_ENUM)
        return self._format_parameter(att.fmt(), point, pname)

    def _format_parameter(self, fmt, point, pname):
        """The ES 3.0 table 6.14 format queries of an attached image (a missing image
        reads as zero sizes, as a zero-size image does)."""
        sizes = (GL.FRAMEBUFFER_ATTACHMENT_RED_SIZE, GL.FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
                 GL.FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, GL.FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                 GL.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                 GL.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE)
        if pname in sizes:
            return channel_bits(fmt)[sizes.index(pname)] if fmt is not None else 0
        if pname == GL.FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
            return GL.SRGB if fmt is not None and fmt.kind == "srgb" else GL.LINEAR
        if pname == GL.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
            return component_type(fmt, point)
        return self._error(GL.INVALID_ENUM)

    def _default_attachment_parameter(self, attachment, pname):
        """ES 3.0 §6.1.13 on the default framebuffer: BACK, DEPTH or STENCIL."""
        fb = self._fb
        if attachment not in (GL.BACK, GL.DEPTH, GL.STENCIL):
            return self._error(GL.INVALID_ENUM)
        exists = {GL.BACK: True, GL.DEPTH: fb.depth_bits() > 0,
                  GL.STENCIL: fb.stencil_bits() > 0}[attachment]
        if pname == GL.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
            return GL.FRAMEBUFFER_DEFAULT if exists else GL.NONE
        if not exists:
            if pname == GL.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
                return None
            return self._error(GL.INVALID_OPERATION)
        if pname in (GL.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                     GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
                     GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
                     GL.FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER):
            return self._error(GL.INVALID_ENUM)      # no object: Mesa's answer
        fmt = {GL.BACK: fb.color_format, GL.DEPTH: fb.depth_format,
               GL.STENCIL: fb.stencil_format}[attachment]
        point = {GL.BACK: GL.COLOR_ATTACHMENT0, GL.DEPTH: GL.DEPTH_ATTACHMENT,
                 GL.STENCIL: GL.STENCIL_ATTACHMENT}[attachment]
        return self._format_parameter(fmt, point, pname)


def component_type(fmt, point):
    """FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE (ES 3.0 §6.1.13, which gives no type for
    stencil).  Mesa answers desktop GL's INDEX for STENCIL_INDEX8 and for the stencil
    of DEPTH32F_STENCIL8, and the packed format's type (UNSIGNED_NORMALIZED) for the
    stencil of DEPTH24_STENCIL8; ANGLE answers UNSIGNED_NORMALIZED.  DEVIATION: INDEX
    is no ES / WebGL value, so those two say UNSIGNED_INT here (the stencil index is
    an unsigned integer); the conformance cases do not compare the stencil's type,
    since no specification defines it."""
    if fmt.kind == "stencil" or (point == GL.STENCIL_ATTACHMENT and fmt.bits[0] == 32):
        return GL.UNSIGNED_INT
    return {"int": GL.INT, "uint": GL.UNSIGNED_INT, "float": GL.FLOAT,
            "snorm": GL.SIGNED_NORMALIZED}.get(
        fmt.kind, GL.FLOAT if fmt.kind == "depth" and fmt.bits[0] == 32
        else GL.UNSIGNED_NORMALIZED)


class FramebufferObject2Mixin:
    """WebGL 2 only: layers, draw buffers, read buffer, invalidation."""

    def framebufferTextureLayer(self, target, attachment, texture, level, layer):
        target, attachment = args.uint32(target), args.uint32(attachment)
        level, layer = args.int32(level), args.int32(layer)
        tex = args.obj(texture, WebGLTexture, "framebufferTextureLayer")
        bound = self._attach_target(target, attachment)
        if bound is None:
            return
        if tex is None:
            return self._set_attachment(*bound, None)
        if not self._check_bindable(tex):
            return
        if tex._target == GL.TEXTURE_3D:
            max_level, max_layer = MAX_LEVEL_3D, MAX_SIZE_3D
        elif tex._target == GL.TEXTURE_2D_ARRAY:
            max_level, max_layer = MAX_LEVEL_2D, MAX_LAYERS
        else:
            return self._error(GL.INVALID_OPERATION)     # ES 3.0 §4.4.2.4
        if not (0 <= level <= max_level and 0 <= layer < max_layer):
            return self._error(GL.INVALID_VALUE)
        self._set_attachment(*bound, lambda: Attachment(tex, level, 0, layer))

    def drawBuffers(self, buffers):
        self._set_draw_buffers(_buffer_list(buffers, "drawBuffers"))

    def readBuffer(self, src):
        """ES 3.0 §4.3.1: BACK for the default framebuffer, COLOR_ATTACHMENTi (i below
        MAX_COLOR_ATTACHMENTS) for an object, NONE for either."""
        src = args.uint32(src)
        if src not in COLOR_ENUMS and src not in (GL.NONE, GL.BACK):
            return self._error(GL.INVALID_ENUM)
        fb = self._framebuffer(GL.READ_FRAMEBUFFER)
        ok = src in (GL.NONE, GL.BACK) if fb.is_default else \
            src == GL.NONE or src in COLOR_POINTS
        if not ok:
            return self._error(GL.INVALID_OPERATION)
        fb._read_buffer = src

    def invalidateFramebuffer(self, target, attachments):
        self._invalidate(target, attachments, None)

    def invalidateSubFramebuffer(self, target, attachments, x, y, width, height):
        self._invalidate(target, attachments, [args.int32(v) for v in (x, y, width, height)])

    def _invalidate(self, target, attachments, rect):
        """ES 3.0 §4.5: the contents become undefined; WebGL 2.0 §5.29 allows leaving
        them as they are, which pygl does."""
        target = args.uint32(target)
        names = [int(v) for v in
                 args.js_to_uint32(args.number_list(attachments, "invalidateFramebuffer"))]
        if target not in self._fb_targets():
            return self._error(GL.INVALID_ENUM)
        default = self._fbo_binding(target) is None
        for a in names:
            if default:
                if a not in (GL.COLOR, GL.DEPTH, GL.STENCIL):
                    return self._error(GL.INVALID_ENUM)
            elif a in COLOR_ENUMS and a not in COLOR_POINTS:
                return self._error(GL.INVALID_OPERATION)
            elif a not in COLOR_POINTS and a not in DS_POINTS:
                return self._error(GL.INVALID_ENUM)
        if rect is not None and (rect[2] < 0 or rect[3] < 0):
            return self._error(GL.INVALID_VALUE)


def _buffer_list(buffers, what):
    return [int(v) for v in args.js_to_uint32(args.number_list(buffers, what))]


def framebuffer_params(webgl2):
    """pname -> getter(ctx) of the framebuffer state for getParameter (context.py)."""
    draw = lambda c: c._framebuffer(GL.DRAW_FRAMEBUFFER)  # noqa: E731
    p = {
        GL.FRAMEBUFFER_BINDING: lambda c: c._draw_fbo,
        GL.RENDERBUFFER_BINDING: lambda c: c._renderbuffer,
        GL.DEPTH_BITS: lambda c: draw(c).depth_bits(),
        GL.STENCIL_BITS: lambda c: draw(c).stencil_bits(),
        GL.SAMPLE_BUFFERS: lambda c: 1 if draw(c).samples > 1 else 0,
        GL.SAMPLES: lambda c: draw(c).samples if draw(c).samples > 1 else 0,
    }
    for i, pname in enumerate((GL.RED_BITS, GL.GREEN_BITS, GL.BLUE_BITS, GL.ALPHA_BITS)):
        p[pname] = (lambda i: lambda c: draw(c).color_bits()[i])(i)
    if webgl2:
        p[GL.READ_FRAMEBUFFER_BINDING] = lambda c: c._read_fbo
        p[GL.READ_BUFFER] = lambda c: c._framebuffer(GL.READ_FRAMEBUFFER)._read_buffer
        p[GL.MAX_COLOR_ATTACHMENTS] = lambda c: MAX_COLOR_ATTACHMENTS
        p[GL.MAX_DRAW_BUFFERS] = lambda c: MAX_DRAW_BUFFERS
        for i in range(MAX_DRAW_BUFFERS):
            p[GL.DRAW_BUFFER0 + i] = (lambda i: lambda c: draw(c)._draw_buffers[i])(i)
    return p

