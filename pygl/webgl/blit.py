"""blitFramebuffer (ES 3.0 §4.3.3; WebGL 2.0 §5, its differences from ES 3.0): color
into every draw buffer, depth and stencil; NEAREST and LINEAR; scaling, flipping and
multisample resolve.

Sampling follows Mesa's u_blitter (what llvmpipe's blit runs): each destination pixel
centre maps into the source rectangle,
    s = srcX0 + (dstX + 0.5 - dstX0) * (srcX1 - srcX0) / (dstX1 - dstX0)
(likewise t), so reversed coordinates flip the image; NEAREST takes texel floor(s),
LINEAR the bilinear mix of the four texel centres around (s - 0.5, t - 0.5) with a
CLAMP_TO_EDGE sampler, i.e. texels beyond the source rectangle but inside the image are
used and the image edge is clamped (ES 3.0 §4.3.3 allows both).  The mapping is
separable, so it is computed per column and per row with Python integers: exact for
any coordinates, however their differences overflow 32 bits.  DEVIATION: llvmpipe
filters unorm8 texels with fixed-point weights of a few fraction bits and float32
coordinates; here coordinates and weights are exact (float64 weights), so LINEAR
results may differ from Mesa's by one unit in the last place of unorm8.  DEVIATION:
where a NEAREST pixel centre maps exactly onto a texel edge (s an integer, e.g.
scaling 16 -> 11 at dstX = 10), exact arithmetic takes texel s; llvmpipe interpolates
normalized float32 texture coordinates (u_blitter's srcX / width at the quad corners,
LLVM-generated setup and fragment code with FMA) and lands on either side: floor agreed
with it in 133 of 146 random scaled or flipped 1-D blits compared, the others one
texel lower.

Which pixels are written: those inside the destination rectangle, the draw
framebuffer, and the scissor box when SCISSOR_TEST is on (ES 3.0 §4.3.3: the scissor
is the only per-fragment operation a blit sees; the color, depth and stencil write
masks do not apply), and whose source position lies inside the read framebuffer
(WebGL 2.0 §5: the destination pixels of source pixels outside it are untouched).

Values: sRGB sources are linearized and sRGB destinations encoded (ES 3.0 §4.3.3), each
destination is written through its surface's encoding (a blit into RGB565 quantizes to
5/6/5 bits, into R16F rounds to half), integers are clamped to the destination's bits.
A multisampled source is resolved first (Surface.resolve: the box filter for color,
sample 0 for depth and stencil, as csrc/pgl_framebuffer.c documents).
"""
import numpy as np

from .. import constants as GL
from .._core import lib
from . import args
from .framebuffer import MAX_DRAW_BUFFERS
from .readback import SRGB_DECODED, read_kind, surface_values
from .texture_formats import _round_ufloat

BLIT_MASK = GL.COLOR_BUFFER_BIT | GL.DEPTH_BUFFER_BIT | GL.STENCIL_BUFFER_BIT


class AxisMap:
    """The source coordinates of the destination pixels [lo, hi) along one axis."""
    __slots__ = ("lo", "hi", "nearest", "i0", "i1", "frac")

    def __init__(self, lo, hi, nearest, i0, i1, frac):
        self.lo, self.hi = lo, hi
        self.nearest, self.i0, self.i1, self.frac = nearest, i0, i1, frac


def axis_map(s0, s1, d0, d1, src_size, dst_lo, dst_hi):
    """AxisMap of the destination pixels of [min(d0, d1), max(d0, d1)) within
    [dst_lo, dst_hi) whose source position lies inside [0, src_size), or None when
    none does.  s = N / (2 D) exactly, with N and D Python integers."""
    S, D = s1 - s0, d1 - d0
    lo, hi = max(min(d0, d1), dst_lo), min(max(d0, d1), dst_hi)
    if S == 0 or D == 0 or lo >= hi:
        return None
    sign = 1 if D > 0 else -1
    den = 2 * D * sign
    nums = [sign * (2 * s0 * D + (2 * (p - d0) + 1) * S) for p in range(lo, hi)]
    inside = [0 <= n < src_size * den for n in nums]
    if not any(inside):
        return None
    first = inside.index(True)             # s is monotonic in p: the inside is a run
    last = len(inside) - inside[::-1].index(True)
    nums = nums[first:last]
    nearest = np.array([n // den for n in nums], dtype=np.int64)
    lin = [n - den // 2 for n in nums]     # s - 0.5, times den
    i0 = np.array([n // den for n in lin], dtype=np.int64)
    frac = np.array([(n % den) / den for n in lin], dtype=np.float64)
    top = src_size - 1
    return AxisMap(lo + first, lo + last, nearest, np.clip(i0, 0, top),
                   np.clip(i0 + 1, 0, top), frac)


def sample(surface, fmt, xm, ym, linear):
    """(kind, values) of the mapped source pixels, (rows, cols, 4) color values
    (readback.surface_values, sRGB linearized) or (rows, cols) depth/stencil elements."""
    xs = (xm.i0, xm.i1) if linear else (xm.nearest,)
    ys = (ym.i0, ym.i1) if linear else (ym.nearest,)
    bx0, bx1 = int(min(a.min() for a in xs)), int(max(a.max() for a in xs)) + 1
    by0, by1 = int(min(a.min() for a in ys)), int(max(a.max() for a in ys)) + 1
    if fmt is None:
        kind, box = None, surface.resolve(bx0, by0, bx1 - bx0, by1 - by0)
    else:
        kind, box = surface_values(surface, fmt, bx0, by0, bx1 - bx0, by1 - by0, True)
    if not linear:
        return kind, box[np.ix_(ym.nearest - by0, xm.nearest - bx0)]
    box = box.astype(np.float64)
    fx, fy = xm.frac[None, :, None], ym.frac[:, None, None]
    r0, r1 = box[ym.i0 - by0], box[ym.i1 - by0]
    row0 = r0[:, xm.i0 - bx0] * (1 - fx) + r0[:, xm.i1 - bx0] * fx
    row1 = r1[:, xm.i0 - bx0] * (1 - fx) + r1[:, xm.i1 - bx0] * fx
    return kind, row0 * (1 - fy) + row1 * fy


# ------------------------------------------------------- writing a surface --

def _srgb_encode(linear):
    """ES 3.0 eq. 3.25: linear [0, 1] -> non-linear sRGB."""
    c = np.clip(np.nan_to_num(linear), 0.0, 1.0)
    return np.where(c < 0.0031308, c * 12.92, 1.055 * c ** (1 / 2.4) - 0.055)


def _unit(x):
    return np.clip(np.nan_to_num(x), 0.0, 1.0)


def encode(values, kind, surface):
    """(..., 4) values -> the storage elements of a color surface under its encoding
    (csrc/pgl_api.h pgl_encoding)."""
    fmt, enc, bits = surface.format, surface.encoding, surface.bits
    if fmt in (lib.PGL_FMT_RGBA32I, lib.PGL_FMT_RGBA32UI):
        signed = fmt == lib.PGL_FMT_RGBA32I
        out = np.empty(values.shape, dtype=np.int32 if signed else np.uint32)
        for c in range(4):
            b = bits[c] if enc == lib.PGL_ENC_INT and bits[c] else 32
            lo, hi = (-(1 << (b - 1)), (1 << (b - 1)) - 1) if signed else (0, (1 << b) - 1)
            out[..., c] = np.clip(values[..., c], lo, hi)
        return out
    x = values.astype(np.float64)
    if fmt == lib.PGL_FMT_RGBA8:
        out = np.empty(x.shape, dtype=np.uint8)
        for c in range(4):
            b = bits[c] if enc == lib.PGL_ENC_UNORM and bits[c] else 8
            top = (1 << b) - 1
            out[..., c] = np.round(np.round(_unit(x[..., c]) * top) * (255.0 / top))
        return out
    if enc == lib.PGL_ENC_UNORM:                     # RGB10_A2
        for c in range(4):
            top = (1 << bits[c]) - 1
            x[..., c] = np.round(_unit(x[..., c]) * top) / top
    elif enc == lib.PGL_ENC_SRGB:
        codes = np.round(_srgb_encode(x[..., :3]) * 255.0).astype(np.int64)
        x[..., :3] = SRGB_DECODED[codes]
        x[..., 3] = np.round(_unit(x[..., 3]) * 255.0) / 255.0
    elif enc == lib.PGL_ENC_FLOAT:
        for c in range(4):
            if bits[c] == 16:
                x[..., c] = x[..., c].astype(np.float16)
            elif bits[c] in (11, 10):
                x[..., c] = _round_ufloat(x[..., c], bits[c] - 5)
    return x.astype(np.float32)


def write_rect(surface, xm, ym, elements):
    """Stores elements ((rows, cols, 4) color or (rows, cols)) into the single-sampled
    surface at the mapped destination pixels; absent color channels stay as stored."""
    if elements.ndim == 3:
        image = surface.data.reshape(surface.height, surface.width, 4)
        for c in range(4):
            if not surface.absent & (1 << c):
                image[ym.lo:ym.hi, xm.lo:xm.hi, c] = elements[..., c]
    else:
        image = surface.data.reshape(surface.height, surface.width)
        image[ym.lo:ym.hi, xm.lo:xm.hi] = elements


def _same_image(a, b):
    """WebGL 2.0 §5: the read and a draw image are the same image (same texel or
    renderbuffer memory)."""
    return np.may_share_memory(a.data, b.data)


def _same_format(a, b):
    return (a.base, a.storage, a.kind, a.bits) == (b.base, b.storage, b.kind, b.bits)


class BlitMixin:
    """blitFramebuffer (WebGL 2)."""

    def blitFramebuffer(self, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1,
                        mask, filter):
        src = [args.int32(v) for v in (srcX0, srcY0, srcX1, srcY1)]
        dst = [args.int32(v) for v in (dstX0, dstY0, dstX1, dstY1)]
        mask, filter = args.uint32(mask), args.uint32(filter)
        if mask & ~BLIT_MASK:
            return self._error(GL.INVALID_VALUE)
        if filter not in (GL.NEAREST, GL.LINEAR):
            return self._error(GL.INVALID_ENUM)
        linear = filter == GL.LINEAR
        if linear and mask & (GL.DEPTH_BUFFER_BIT | GL.STENCIL_BUFFER_BIT):
            return self._error(GL.INVALID_OPERATION)
        rfb = self._framebuffer(GL.READ_FRAMEBUFFER)
        dfb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        if GL.FRAMEBUFFER_COMPLETE != rfb.status() or \
                GL.FRAMEBUFFER_COMPLETE != dfb.status():
            return self._error(GL.INVALID_FRAMEBUFFER_OPERATION)
        if dfb.samples > 1:
            return self._error(GL.INVALID_OPERATION)        # ES 3.0 §4.3.3
        resolve = rfb.samples > 1
        if resolve and src != dst:
            return self._error(GL.INVALID_OPERATION)        # no scaled/shifted resolve
        colors = self._blit_color_targets(rfb, dfb, mask, linear, resolve)
        if colors is None:
            return
        ds = self._blit_depth_stencil_targets(rfb, dfb, mask)
        if ds is None:
            return
        self._blit(rfb, dfb, src, dst, linear, colors, ds)

    def _blit_color_targets(self, rfb, dfb, mask, linear, resolve):
        """The draw surfaces a color blit writes ([] when it writes none), or None after
        the ES 3.0 §4.3.3 / WebGL 2.0 error of a color blit."""
        read = rfb.read_surface()
        rfmt = rfb.read_format()
        if not mask & GL.COLOR_BUFFER_BIT or read is None:
            return []                       # a buffer missing on either side is ignored
        kind = read_kind(rfmt)
        if linear and kind in ("int", "uint"):
            return self._error(GL.INVALID_OPERATION)
        targets = []
        for i in range(MAX_DRAW_BUFFERS):
            surface, fmt = dfb.draw_surface(i), dfb.draw_format(i)
            if surface is None:
                continue
            dkind = read_kind(fmt)
            if (kind in ("int", "uint") or dkind in ("int", "uint")) and kind != dkind:
                return self._error(GL.INVALID_OPERATION)
            if resolve and not _same_format(rfmt, fmt):
                return self._error(GL.INVALID_OPERATION)
            if _same_image(read, surface):
                return self._error(GL.INVALID_OPERATION)
            targets.append(surface)
        return targets

    def _blit_depth_stencil_targets(self, rfb, dfb, mask):
        """[(read surface, draw surface)] of the depth and stencil blits, or None after
        the error: the depth and stencil formats must match (ES 3.0 §4.3.3), the images
        must differ (WebGL 2.0 §5)."""
        pairs = []
        for bit, get in ((GL.DEPTH_BUFFER_BIT, "depth_surface"),
                         (GL.STENCIL_BUFFER_BIT, "stencil_surface")):
            if not mask & bit:
                continue
            read, draw = getattr(rfb, get)(), getattr(dfb, get)()
            if read is None or draw is None:
                continue
            if (rfb.depth_bits(), rfb.stencil_bits()) != \
                    (dfb.depth_bits(), dfb.stencil_bits()):
                return self._error(GL.INVALID_OPERATION)
            if _same_image(read, draw):
                return self._error(GL.INVALID_OPERATION)
            pairs.append((bit, read, draw))
        return pairs

    def _blit(self, rfb, dfb, src, dst, linear, colors, ds):
        st = self._state
        xlo, ylo, xhi, yhi = 0, 0, dfb.width, dfb.height
        if st.caps[GL.SCISSOR_TEST]:
            sx, sy, sw, sh = st.scissor
            xlo, ylo = max(xlo, sx), max(ylo, sy)
            xhi, yhi = min(xhi, sx + sw), min(yhi, sy + sh)
        xm = axis_map(src[0], src[2], dst[0], dst[2], rfb.width, xlo, xhi)
        ym = axis_map(src[1], src[3], dst[1], dst[3], rfb.height, ylo, yhi)
        if xm is None or ym is None or not (colors or ds):
            return
        if colors:
            kind, values = sample(rfb.read_surface(), rfb.read_format(), xm, ym, linear)
            for surface in colors:
                write_rect(surface, xm, ym, encode(values, kind, surface))
        for _, read, draw in ds:
            write_rect(draw, xm, ym, sample(read, None, xm, ym, False)[1])
        bits = {bit for bit, _, _ in ds}
        dfb.written(color=bool(colors), depth=GL.DEPTH_BUFFER_BIT in bits,
                    stencil=GL.STENCIL_BUFFER_BIT in bits)
