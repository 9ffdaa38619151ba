"""Depth-format texture images as framebuffer attachments.

A depth texture's texels are float32 RGBA with the depth in R (textures.py: what the
sampler reads), while the pipeline renders into a depth surface of uint32 elements
(surfaces.py).  So each attached depth image gets its own depth surface (and, for the
DEPTH_STENCIL formats, a stencil surface: ES 3.0 has no stencil texturing, so the
stencil lives only here), kept in step with the texels lazily:

- rendering or reading the surface first reloads it from the texels when the texture
  changed since (tex._version) and the surface holds nothing newer;
- a write into the surface (fb.written(depth=True)) marks it dirty;
- before the texture is sampled or its texels are read or modified, sync_depth_texels
  stores the dirty surfaces back into the texels (R = surfaces.depth_to_float).

DEVIATION: the stencil of a DEPTH_STENCIL texture starts at 0 whenever the image is
(re)specified; uploaded stencil data is not kept by textures.py.
"""
import weakref

from . import surfaces as S


class DepthImage:
    """The surfaces of one (face, level, layer) of a depth texture."""
    __slots__ = ("img", "layer", "bits", "depth", "stencil", "version", "dirty")

    def __init__(self, img, layer, bits, has_stencil):
        self.img, self.layer, self.bits = img, layer, bits
        self.depth = S.depth_surface(bits, img.width, img.height, 1)
        self.stencil = S.stencil_surface(img.width, img.height, 1) if has_stencil else None
        self.version = None
        self.dirty = False

    def load(self, tex):
        """Surface <- texels."""
        self.depth.data[:] = S.float_to_depth(self.img.data[self.layer, ..., 0].reshape(-1),
                                              self.bits)
        self.version = tex._version

    def store(self):
        """Texels <- surface."""
        img = self.img
        img.data[self.layer, ..., 0] = S.depth_to_float(self.depth.data, self.bits).reshape(
            img.height, img.width)
        self.dirty = False


def new_depth_store():
    """A context's table (ctx._depth_images): texture -> {(face, level, layer):
    DepthImage}; weak on the texture, so a collected texture drops its surfaces."""
    return weakref.WeakKeyDictionary()


def depth_store(ctx):
    return ctx._depth_images


def depth_image(ctx, tex, face, level, layer, bits, has_stencil):
    """The up-to-date DepthImage of a texture image (made on first use)."""
    img = tex._images.get((face, level))
    table = depth_store(ctx).setdefault(tex, {})
    key = (face, level, layer)
    e = table.get(key)
    if e is None or e.img is not img:
        e = table[key] = DepthImage(img, layer, bits, has_stencil)
        e.load(tex)
    elif not e.dirty and e.version != tex._version:
        e.load(tex)
    return e


def mark_written(ctx, tex, face, level, layer):
    """A draw, clear or blit wrote depth into the surface of this image."""
    tex._changed()
    e = depth_store(ctx).get(tex, {}).get((face, level, layer))
    if e is not None:
        e.dirty = True
        e.version = tex._version


def sync_depth_texels(ctx, tex):
    """Stores the depth that rendering left in tex's attached depth images into its
    texels.  THE HOOK: call before tex is sampled (draw.py does) and before anything
    reads or modifies its texels (texSubImage*, copyTexSubImage*, generateMipmap)."""
    table = depth_store(ctx).get(tex)
    if not table or not any(e.dirty for e in table.values()):
        return
    in_step = []          # surfaces that hold what the texels will hold after this
    for (face, level, _), e in table.items():
        if e.dirty and tex._images.get((face, level)) is e.img:
            e.store()
            in_step.append(e)
        elif e.version == tex._version:
            in_step.append(e)
        e.dirty = False
    tex._changed()            # the texels changed: e.g. a cube's packed faces
    for e in in_step:
        e.version = tex._version
