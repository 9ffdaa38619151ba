"""Draw calls: validation (ES 3.0 §2.8.3, WebGL 1.0 §6.4-6.6 and the WebGL 2.0 draw
rules: primitive restart, attribute types, instancing) and marshalling one draw into a
pgl_draw for the C pipeline (csrc/pgl_api.h).

Python's work is per draw, never per vertex: validate the state, compute the largest
index an indexed draw reads (numpy, cached per buffer contents), check it against every
enabled attribute the program consumes (instanced attributes against their divisor),
fill one pgl_draw and call pgl_draw_run, which releases the GIL.  Every pointer handed
to C is a view of a numpy array held alive by this frame or the executable.

Most of that is the same from one draw to the next, so it is done once per DrawSetup
(see _draw_setup): the checks that depend on the framebuffer, the VAO, the current
attribute values and the fixed-function state, and a filled pgl_draw (the C side keeps
nothing between calls and writes only the stats), reused while version counters and
object identities say none of those changed.  A change of fixed-function state redoes
only the checks and refills only the pgl_draw fields of its group (state.py's groups).
Whatever the key does not cover -- sampler units, textures, uniform blocks, the element
buffer and its contents, the index and attribute ranges of this draw's count -- is
checked on every draw.

A shader loop that runs past the loop budget ends the draw with PGL_ERR_LOOP_BUDGET;
the context is then lost (isContextLost() is True, getError() reports
CONTEXT_LOST_WEBGL once, every other call does nothing), as a browser loses a context
whose GPU work hung.
"""
from types import SimpleNamespace

import numpy as np

from .. import constants as GL
from .._core import draw_threads, ffi, lib
from . import args
from .buffers import bound_range
from .depth_attachments import sync_depth_texels
from .renderbuffers import component_class
from .state import BLEND_COLOR, BLEND_STATE, DEPTH_STENCIL, NGROUPS, OUTPUT, RASTER, VIEW, \
    plain_ints

MODES = frozenset((GL.POINTS, GL.LINES, GL.LINE_LOOP, GL.LINE_STRIP, GL.TRIANGLES,
                   GL.TRIANGLE_STRIP, GL.TRIANGLE_FAN))
INDEX_TYPES = {GL.UNSIGNED_BYTE: np.dtype(np.uint8), GL.UNSIGNED_SHORT: np.dtype(np.uint16),
               GL.UNSIGNED_INT: np.dtype(np.uint32)}
# Back edges one shader batch may take before the draw is abandoned and the context lost.
LOOP_BUDGET = 1 << 22
# DrawSetups an executable keeps (one per framebuffer it draws into; see _draw_setup)
MAX_SETUPS = 8

STAT_FIELDS = tuple(name for name, _ in ffi.typeof("pgl_stats").fields if name != "stages")
STAGES = {value: name[len("PGL_STAGE_"):].lower()
          for name, value in ffi.typeof("pgl_stage").relements.items()}


# the pgl_draw whose statistics a draw that draws nothing reports: never run, all 0
_NOTHING_DRAWN = ffi.new("pgl_draw *")


def _stats_dict(stats):
    out = {name: int(getattr(stats, name)) for name in STAT_FIELDS}
    ran = stats.stages
    out["stages"] = sorted(n for bit, n in STAGES.items() if ran & bit)
    out["skipped"] = sorted(n for bit, n in STAGES.items() if not ran & bit)
    return out


def _draw_cache(ex):
    """The C-side pieces of an executable, made on its first draw: a pgl_draw template
    holding everything the program decides (code and uniform pointers, which are views
    of the executable's arrays, special registers, varying tables, attribute registers,
    the color output), copied into each draw's pgl_draw."""
    if ex.draw_cache is not None:
        return ex.draw_cache
    L = ex.linked
    c = SimpleNamespace()
    c.keep = [np.ascontiguousarray(L.vs.code, dtype=np.uint32),
              np.ascontiguousarray(L.fs.code, dtype=np.uint32)]
    c.keep += [ffi.from_buffer("uint32_t[]", w) for w in c.keep]
    c.keep.append(ffi.from_buffer("uint32_t[]", ex.uniform_words))
    t = c.template = ffi.new("pgl_draw *")
    for prog, code, stage in ((t.vs, c.keep[2], L.vs), (t.fs, c.keep[3], L.fs)):
        prog.code, prog.ncode, prog.nregs = code, len(code) // lib.PGL_INSTR_WORDS, \
            stage.nregs
        prog.uniforms, prog.nuniforms = c.keep[4], L.uniform_words
    t.vertex_id_reg, t.instance_id_reg = L.vertex_id_reg, L.instance_id_reg
    t.position_reg, t.point_size_reg = L.position_reg, L.point_size_reg
    t.nvarying = len(L.vs_varying_regs)
    for field, values in (("vs_varying_regs", L.vs_varying_regs),
                          ("fs_varying_regs", L.fs_varying_regs),
                          ("varying_interp", L.varying_interp)):
        arr = ffi.new("int32_t[]", list(values) or [0])
        c.keep.append(arr)
        setattr(t, field, arr)
    t.frag_coord_reg, t.front_facing_reg = L.frag_coord_reg, L.front_facing_reg
    t.point_coord_reg, t.frag_depth_reg = L.point_coord_reg, L.frag_depth_reg
    t.discard_reg = L.discard_reg
    # attribute location -> (first VS register, base type) for each location consumed
    c.attrib_regs = {}
    for a in L.attributes:
        for i, reg in enumerate(a.regs):
            c.attrib_regs[a.location + i] = (reg, a.base_type)
    for loc in range(lib.PGL_MAX_ATTRIBS):
        t.attribs[loc].reg = c.attrib_regs.get(loc, (-1,))[0]
    # Draw buffer i takes fragment output i; gl_FragColor goes to every draw buffer
    # where it broadcasts (the linker says where), else to draw buffer 0.
    # Which draw buffers have a surface is the framebuffer's business (the default
    # framebuffer has one, BACK = draw buffer 0).
    outputs = {o.location: o for o in L.outputs}
    c.output0 = outputs.get(0)
    c.outputs = [c.output0 if L.frag_color_broadcast else outputs.get(i)
                 for i in range(lib.PGL_MAX_DRAW_BUFFERS)]
    for i, o in enumerate(c.outputs):
        t.color_regs[i] = o.regs_first if o is not None else -1
    ex.draw_cache = c
    return c


class DrawSetup:
    """What a draw needs that its key (DrawMixin._draw_setup) decides: the outcome of
    the checks that depend on it, the attribute ranges, and -- filled by the first
    draw that runs with it -- a pgl_draw holding the program, attribute, surface and
    fixed-function fields, which later draws reuse (the C side writes only its stats:
    pgl_api.h) with the per-draw fields set."""
    __slots__ = ("key", "ex", "fb", "cache", "formats", "fixed_point", "has_depth",
                 "has_stencil", "state_version", "checked", "filled", "stencil_ok",
                 "outputs_ok", "blend_ok", "fixed_error", "error", "late_error",
                 "zero_divisor", "buffers", "ranges", "d", "keep", "depth_written",
                 "stencil_written")

    def __init__(self, key, ex, fb, cache):
        self.key, self.ex, self.fb, self.cache = key, ex, fb, cache
        # the framebuffer's: each draw buffer's Format (or None), depth, stencil
        self.formats = [None] * lib.PGL_MAX_DRAW_BUFFERS
        self.fixed_point = True      # no draw buffer has a float format
        self.has_depth = self.has_stencil = False
        self.state_version = None    # GLState.version the checks are of
        # GLState.groups the checks (checked) and d's state fields (filled) are of;
        # -1: never done
        self.checked, self.filled = [-1] * NGROUPS, [-1] * NGROUPS
        # the outcomes of the checks of the state (see DrawMixin._check_setup)
        self.stencil_ok = self.outputs_ok = self.blend_ok = True
        self.fixed_error = self.error = self.late_error = 0
        self.zero_divisor = False
        self.buffers = []        # (buffer, its data array) the enabled arrays read
        self.ranges = []         # (offset, stride, element bytes, divisor, data bytes)
        self.d = None
        self.keep = []           # the cffi views d's attribute pointers are
        self.depth_written = self.stencil_written = False

    def buffers_current(self):
        for buffer, data in self.buffers:
            if buffer._data is not data:
                return False
        return True

    def ranges_ok(self, max_vertex, instances):
        """Every enabled, consumed array can supply vertex max_vertex (divisor 0) and
        instance instances-1 (divisor d): WebGL 1.0 §6.6 range checking."""
        for offset, stride, nbytes, divisor, size in self.ranges:
            n = max_vertex + 1 if divisor == 0 else (instances - 1) // divisor + 1
            if n > 0 and offset + (n - 1) * stride + nbytes > size:
                return False
        return True


class DrawMixin:
    """drawArrays, drawElements and the statistics of the last draw."""

    def drawArrays(self, mode, first, count):
        self._draw_arrays(mode, first, count, 1)

    def drawElements(self, mode, count, type, offset):
        self._draw_elements(mode, count, type, offset, 1)

    def pyglLastDrawStats(self):
        """What the last draw call that reached the pipeline did (pygl extension).

        Returns None before the first draw, else a dict with one int per pgl_stats
        counter of csrc/pgl_api.h -- vertices_fetched, vertices_shaded,
        primitives_assembled, primitives_clipped, primitives_after_clip,
        primitives_culled, primitives_rasterized, fragments_rasterized,
        fragments_scissored, fragments_stencil_failed, fragments_depth_failed,
        fragments_shaded, helper_lanes, fragments_discarded, fragments_blended,
        samples_written -- plus 'stages': the sorted names of the pipeline stages that
        ran (the PGL_STAGE_ names in lowercase: 'vertex_fetch', 'vertex_shader',
        'primitive_restart', 'clip', 'cull', 'raster', 'interpolate', 'scissor',
        'stencil', 'early_depth', 'fragment_shader', 'late_depth', 'blend',
        'color_mask', 'write', 'multisample', 'polygon_offset', 'sample_coverage',
        'alpha_to_coverage', 'dither') and 'skipped': the sorted names of the others.
        A stage the state disables is skipped and its counters stay 0 (e.g. blending
        off: 'blend' in 'skipped' and fragments_blended == 0).  A valid draw that
        draws nothing (count or instanceCount 0) reports all zeros; a draw that
        failed validation leaves the previous statistics in place."""
        return None if self._last_stats is None else _stats_dict(self._last_stats.stats)

    # ------------------------------------------------------------- validation --
    def _draw_program(self):
        """The DrawSetup to draw with after the checks every draw makes, or None
        after recording the error."""
        ex = self._current_exec
        if ex is None:
            return self._error(GL.INVALID_OPERATION)
        fb = self._framebuffer(GL.DRAW_FRAMEBUFFER)
        setup = self._draw_setup(ex, fb)
        if setup.error:
            return self._error(setup.error)
        if ex.sampler_slots != [] and self._sampler_bindings(ex) is None:
            # ES 3.0 §2.11.7: two sampler types on one texture unit (a program known
            # to have no samplers has nothing to check)
            return self._error(GL.INVALID_OPERATION)
        if not self._fill_uniform_blocks(ex):
            # WebGL 2.0 §5 "Active Uniform Block Backing": an active block needs a
            # buffer at its binding whose range holds UNIFORM_BLOCK_DATA_SIZE bytes
            return self._error(GL.INVALID_OPERATION)
        if setup.late_error:
            return self._error(setup.late_error)
        if not fb.is_default and self._feedback_loop(ex, fb):
            return self._error(GL.INVALID_OPERATION)
        return setup

    def _draw_setup(self, ex, fb):
        """The DrawSetup of (ex, fb) and the current state.  The executable keeps the
        last one it made per framebuffer (ex.setups), reused while its key holds: the
        framebuffer's layout_key (None when it cannot be cached: then a new setup is
        made for the draw), the VAO's and the current attribute values' version
        counters, the enabled extensions, and the data array of each buffer the
        consumed arrays read (bufferData replaces it).  When only the fixed-function
        state changed (GLState.version), the setup's checks and state fields of the
        groups that changed are redone (_restate).  Textures, samplers, uniform
        blocks and the element buffer are what every draw reads afresh."""
        layout = fb.layout_key()
        if layout is None:
            return self._new_setup(ex, fb, None)
        key = (layout, self._vao, self._vao.version, self._current_attribs_version,
               self._extensions_on)
        s = ex.setups.get(fb)
        if s is not None and s.key == key and s.buffers_current():
            if s.state_version != self._state.version:
                self._restate(s)
            return s
        s = self._new_setup(ex, fb, key)
        if len(ex.setups) >= MAX_SETUPS:
            ex.setups.clear()
        ex.setups[fb] = s
        return s

    def _new_setup(self, ex, fb, key):
        s = DrawSetup(key, ex, fb, _draw_cache(ex))
        s.fixed_error = self._fixed_error(s.cache, fb)
        if s.fixed_error != GL.INVALID_FRAMEBUFFER_OPERATION:
            s.formats = [fb.draw_format(i) for i in range(lib.PGL_MAX_DRAW_BUFFERS)]
            s.fixed_point = all(f.kind != "float" for f in s.formats if f is not None)
            s.has_depth, s.has_stencil = fb.depth_bits() > 0, fb.stencil_bits() > 0
        self._check_setup(s)
        attribs = self._vao.attribs
        s.zero_divisor = any(attribs[loc].divisor == 0 for loc in s.cache.attrib_regs)
        for loc in s.cache.attrib_regs:
            a = attribs[loc]
            if a.enabled and a.buffer is not None:   # without one: an error, for good
                s.buffers.append((a.buffer, a.buffer._data))
                s.ranges.append((a.offset, a.effective_stride(), a.element_bytes(),
                                 a.divisor, a.buffer._data.size))
        return s

    def _fixed_error(self, cache, fb):
        """The error of the checks that depend only on a DrawSetup's key, or 0."""
        if fb.status() != GL.FRAMEBUFFER_COMPLETE:
            return GL.INVALID_FRAMEBUFFER_OPERATION
        # WebGL 1.0 §6.5: an enabled array without a buffer cannot be drawn from, even
        # when the program does not read it.
        if any(a.enabled and a.buffer is None for a in self._vao.attribs):
            return GL.INVALID_OPERATION
        if self._webgl2 and not self._attrib_types_match(cache):
            return GL.INVALID_OPERATION
        return 0

    def _check_setup(self, s):
        """Sets s.error (the checks before the texture and uniform-block ones: the
        framebuffer's completeness first, then the INVALID_OPERATION ones) and
        s.late_error (those after them) for the current state, redoing the checks of
        the state groups changed since s.checked: the stencil faces (DEPTH_STENCIL),
        the outputs (OUTPUT: color mask, RASTER: rasterizer discard) and float
        blending (BLEND_STATE).  A setup whose key fails a check fails it for good."""
        st = self._state
        now, was = st.groups, s.checked
        s.state_version = st.version
        s.checked = now[:]
        if s.fixed_error:
            s.error = s.fixed_error
            return
        if was[DEPTH_STENCIL] != now[DEPTH_STENCIL]:
            s.stencil_ok = self._stencil_faces_consistent()
        if was[OUTPUT] != now[OUTPUT] or was[RASTER] != now[RASTER]:
            s.outputs_ok = self._outputs_match(s.cache, s.formats, s.fb)
        if was[BLEND_STATE] != now[BLEND_STATE]:
            s.blend_ok = self._float_blend_ok(s.formats)
        s.error = 0 if s.stencil_ok else GL.INVALID_OPERATION
        s.late_error = 0 if s.error or (s.outputs_ok and s.blend_ok) \
            else GL.INVALID_OPERATION

    def _restate(self, s):
        """Brings DrawSetup s, whose key holds, up to a changed fixed-function state:
        the checks of the groups that changed, and -- when it can draw -- their
        fields of its pgl_draw (those of the groups changed while it could not are
        refilled when it can again: s.filled)."""
        self._check_setup(s)
        if s.d is not None and not s.error and not s.late_error:
            self._fill_state(s.d, s)

    def _outputs_match(self, cache, formats, fb):
        """WebGL 2.0 §5.4 (Draw Buffers): each draw buffer that has an image (of a
        format in `formats`, else None) takes a fragment output of its component type
        (float for normalized and float formats, int, uint); a draw buffer of a
        framebuffer object with an image but no output is an error too, unless the
        color mask is all false (and, as the conformance suite's draw-buffers.html
        has it, unless RASTERIZER_DISCARD is on: nothing reaches the buffers).
        WebGL 1 (WEBGL_draw_buffers) has that rule for a shader whose gl_FragColor
        does not broadcast; a WebGL 1 shader that writes no color leaves the buffers
        untouched."""
        masked = not any(self._state.color_mask) or \
            self._state.caps.get(GL.RASTERIZER_DISCARD, False)
        strict = self._webgl2 or cache.output0 is not None
        for o, fmt in zip(cache.outputs, formats):
            if fmt is None:
                continue
            if o is None:
                if strict and not fb.is_default and not masked:
                    return False
            elif o.base_type != component_class(fmt):
                return False
        return True

    def _float_blend_ok(self, formats):
        """EXT_float_blend (WebGL 1 and 2 alike): with blending on, a draw buffer of a
        32-bit float format (formats: each draw buffer's, or None) makes a draw
        INVALID_OPERATION unless the extension is enabled (16-bit float buffers blend
        without it)."""
        if not self._state.caps[GL.BLEND] or self._extension_enabled("EXT_float_blend"):
            return True
        return not any(f is not None and f.kind == "float" and f.bits == "32"
                       for f in formats)

    def _feedback_loop(self, ex, fb):
        """Feedback loops (WebGL 1.0 §6.26, ES 3.0 §4.4.3): a texture image attached
        to the draw framebuffer that the program can sample -- bound to a unit one of
        its samplers uses, at a level a lookup reads: base..max with a mipmapping
        minification filter, the base level otherwise (ES 3.0 §3.8.10) -- makes the
        draw INVALID_OPERATION, whether or not the draw would write it."""
        if fb.is_default:
            return False
        attached = [a for a in fb._attachments.values() if a.is_texture]
        for unit, tex in self._sampled_textures(ex) if attached else ():
            sampler = self._sampler_units[unit]
            params = tex._params if sampler is None else sampler._params
            base, top = self._level_range(tex)
            if params[GL.TEXTURE_MIN_FILTER] in (GL.NEAREST, GL.LINEAR):
                top = base
            if any(a.obj is tex and base <= a.level <= top for a in attached):
                return True
        return False

    def _sampled_textures(self, ex):
        """[(unit, texture)] the program's samplers read."""
        out = []
        for _, unit, (target, _, _) in self._sampler_bindings(ex):
            tex = self._tex_units[unit].get(target) if unit < len(self._tex_units) else None
            if tex is not None:
                out.append((unit, tex))
        return out

    def _fill_uniform_blocks(self, ex):
        """Copies what the program's uniform blocks read into its uniform words: each
        block's bound UNIFORM_BUFFER range into the block's region, and depthRange
        into gl_DepthRange (near, far, diff = far - near in float32).  False when an
        active block has no buffer bound or too short a range.

        Copying at most the blocks' data sizes per draw is the simplest correct
        design: the C side keeps reading one uniform array (no new pointer, no VM
        change), and no pointer into a Python buffer reaches C beyond the draw, so
        bufferData / deleteBuffer between draws need no care."""
        L = ex.linked
        if L.depth_range_offset < 0 and not L.uniform_blocks:
            return True
        if L.depth_range_offset >= 0:
            near, far = (np.float32(v) for v in self._state.depth_range)
            o = L.depth_range_offset
            ex.uniform_words[o:o + 3] = np.array([near, far, far - near],
                                                 dtype=np.float32).view(np.uint32)
        points = self._indexed_buffers.get(GL.UNIFORM_BUFFER)
        for i, b in enumerate(L.uniform_blocks):
            buffer, start, avail = bound_range(points[ex.block_bindings[i]])
            if buffer is None or avail < b.data_size:
                return False
            if b.offset >= 0:
                ex.uniform_words[b.offset:b.offset + b.data_size // 4] = \
                    buffer._data[start:start + b.data_size].view(np.uint32)
        return True

    def _attrib_types_match(self, cache):
        """WebGL 2.0 vertex attribute data type rule: the float/int/uint type of each
        consumed attribute's source (array or current value) must match the shader's
        declaration."""
        for loc, (_, base) in cache.attrib_regs.items():
            a = self._vao.attribs[loc]
            source = a.base_type() if a.enabled else self._current_attribs[loc].base
            if source != base:
                return False
        return True

    def _draw_arrays(self, mode, first, count, instances, angle=False):
        if not plain_ints((mode, first, count, instances)):
            mode, first = args.uint32(mode), args.int32(first)
            count, instances = args.int32(count), args.int32(instances)
        if mode not in MODES:
            return self._error(GL.INVALID_ENUM)
        if first < 0 or count < 0 or instances < 0:
            return self._error(GL.INVALID_VALUE)
        setup = self._draw_program()
        if setup is None:
            return
        if angle and not setup.zero_divisor:
            return self._error(GL.INVALID_OPERATION)
        if count == 0 or instances == 0:
            self._last_stats = _NOTHING_DRAWN
            return
        if not setup.ranges_ok(first + count - 1, instances):
            return self._error(GL.INVALID_OPERATION)
        self._run_draw(setup, mode, first, count, instances, 0, None)

    def _draw_elements(self, mode, count, type, offset, instances, angle=False):
        if not plain_ints((mode, count, type, offset, instances)):
            mode, count, type = args.uint32(mode), args.int32(count), args.uint32(type)
            offset, instances = args.int64(offset), args.int32(instances)
        if mode not in MODES:
            return self._error(GL.INVALID_ENUM)
        # UNSIGNED_INT indices need OES_element_index_uint in WebGL 1 (core in WebGL 2).
        if type not in INDEX_TYPES or (type == GL.UNSIGNED_INT and
                                       not self._extension_enabled("OES_element_index_uint")):
            return self._error(GL.INVALID_ENUM)
        if count < 0 or offset < 0 or instances < 0:
            return self._error(GL.INVALID_VALUE)
        dtype = INDEX_TYPES[type]
        if offset % dtype.itemsize:      # WebGL 1.0 §6.4
            return self._error(GL.INVALID_OPERATION)
        setup = self._draw_program()
        if setup is None:
            return
        eb = self._vao.element_buffer
        if eb is None or (angle and not setup.zero_divisor):
            # ANGLE_instanced_arrays (what ANGLE validates for its instanced draws, for
            # Direct3D 9's sake): some attribute location the program consumes must
            # have divisor 0.  `angle` is False for the other draws.
            return self._error(GL.INVALID_OPERATION)
        if count == 0 or instances == 0:
            self._last_stats = _NOTHING_DRAWN
            return
        if offset + count * dtype.itemsize > eb._data.size:
            return self._error(GL.INVALID_OPERATION)
        max_index = self._max_index(eb, dtype, offset, count)
        if not setup.ranges_ok(max_index, instances):
            return self._error(GL.INVALID_OPERATION)
        indices = eb._data[offset:offset + count * dtype.itemsize]
        if not self._webgl2:
            indices, dtype = _without_restart(indices, dtype)
        self._run_draw(setup, mode, 0, count, instances, dtype.itemsize, indices)

    def _max_index(self, eb, dtype, offset, count):
        """The largest index read, primitive restart indices excluded in WebGL 2
        (§5.18: restart at the fixed index is always on); -1 when there is none."""
        key = (dtype.char, offset, count)
        m = eb._max_index_cache.get(key)
        if m is None:
            a = np.frombuffer(eb._data, dtype=dtype, count=count, offset=offset)
            if self._webgl2:
                a = a[a != np.iinfo(dtype).max]
            m = int(a.max()) if a.size else -1
            eb._max_index_cache[key] = m
        return m

    # ------------------------------------------------------------ marshalling --
    def _run_draw(self, setup, mode, first, count, instances, index_size, indices):
        ex = setup.ex
        d = setup.d
        fresh = d is None
        if fresh:
            d = ffi.new("pgl_draw *")
            d[0] = setup.cache.template[0]
            self._fill_attribs(d, setup.cache, setup.keep)
        if ex.sampler_slots and self._depth_images:
            for _, tex in self._sampled_textures(ex):
                sync_depth_texels(self, tex)    # depth rendered into a sampled texture
        if ex.sampler_slots:
            self._fill_textures(d, ex)
        if fresh:
            # after the depth texels are synced, as surfaces of depth textures load
            # from their texels
            self._fill_surfaces(d, setup.cache, setup.fb)
            self._fill_state(d, setup)
            d.loop_budget = LOOP_BUDGET
            setup.d = d
        d.mode, d.first, d.count, d.instance_count = mode, first, count, instances
        d.index_size = index_size
        if indices is not None:
            p = ffi.from_buffer("uint8_t[]", indices)    # alive until the call returns
            d.indices, d.indices_size = p, indices.size
        d.threads = draw_threads()
        status = lib.pgl_draw_run(d)
        if indices is not None:        # no pointer into a freed array stays in d
            d.indices, d.indices_size = ffi.NULL, 0
        # the statistics are read from d when asked for: the next draw that reaches
        # the pipeline with d rewrites them, and is then the last draw
        self._last_stats = d
        setup.fb.written(color=True, depth=setup.depth_written,
                         stencil=setup.stencil_written)
        if status == lib.PGL_ERR_LOOP_BUDGET:
            self._lose_context()
        elif status == lib.PGL_ERR_OUT_OF_MEMORY:
            self._error(GL.OUT_OF_MEMORY)
        elif status != lib.PGL_OK:
            raise RuntimeError(f"pygl internal error: pgl_draw_run returned {status} "
                               "(the VM rejected compiled code)")

    def _fill_attribs(self, d, cache, keep):
        for loc in cache.attrib_regs:
            s = d.attribs[loc]
            a = self._vao.attribs[loc]
            s.constant = self._current_attribs[loc].words.tolist()
            if not a.enabled:
                continue
            data = ffi.from_buffer("uint8_t[]", a.buffer._data)
            keep.append(data)
            s.enabled, s.type, s.size = 1, a.type, a.size
            s.normalized, s.integer = a.normalized, a.integer
            s.stride, s.offset, s.divisor = a.effective_stride(), a.offset, a.divisor
            s.data, s.data_size = data, a.buffer._data.size

    def _fill_surfaces(self, d, cache, fb):
        """Draw buffer i gets its image when an output writes it; a draw buffer no
        output writes (allowed when the color mask is all false, or on the default
        framebuffer) is left untouched."""
        for i, o in enumerate(cache.outputs):
            s = fb.draw_surface(i) if o is not None else None
            if s is None:
                d.color[i].format = lib.PGL_FMT_NONE
            else:
                s.fill(d.color[i])
        for surface, field in ((fb.depth_surface(), d.depth), (fb.stencil_surface(),
                                                                d.stencil)):
            if surface is None:
                field.format = lib.PGL_FMT_NONE
            else:
                surface.fill(field)

    def _fill_state(self, d, setup):
        """The fixed-function fields of d, for the framebuffer of DrawSetup setup: those
        of each state group changed since setup.filled (every group on the first
        fill)."""
        st = self._state
        now, filled = st.groups, setup.filled
        for group, fill in enumerate(_STATE_FILLS):
            if filled[group] != now[group]:
                fill(st, d, setup)
                filled[group] = now[group]


def _fill_view(st, d, setup):
    d.viewport = st.viewport
    d.depth_range = st.depth_range
    d.scissor_enable, d.scissor = st.caps[GL.SCISSOR_TEST], st.scissor


def _fill_blend(st, d, setup):
    d.blend_enable = st.caps[GL.BLEND]
    d.blend_eq_rgb, d.blend_eq_alpha = st.blend_eq
    (d.blend_src_rgb, d.blend_dst_rgb,
     d.blend_src_alpha, d.blend_dst_alpha) = st.blend_func


def _fill_blend_color(st, d, setup):
    # ES 3.0 §4.1.7: the constant color is clamped for a fixed-point buffer.
    # DEVIATION: one constant serves every draw buffer, so with a float buffer
    # among them it is left unclamped for all.
    if setup.fixed_point:
        d.blend_color = [args.clamp01(v) for v in st.blend_color]
    else:
        d.blend_color = st.blend_color


def _fill_depth_stencil(st, d, setup):
    """Sets the setup's depth_written and stencil_written too."""
    caps = st.caps
    # ES 3.0 §4.1.5/§4.1.6: without a depth (stencil) buffer the test always passes
    # and nothing is written, i.e. the stage does not exist.
    depth_test = caps[GL.DEPTH_TEST] and setup.has_depth
    depth_mask = st.depth_mask and setup.has_depth
    stencil_test = caps[GL.STENCIL_TEST] and setup.has_stencil
    d.depth_test, d.depth_func, d.depth_mask = depth_test, st.depth_func, depth_mask
    d.stencil_test = stencil_test
    setup.depth_written = bool(depth_test and depth_mask)
    setup.stencil_written = bool(stencil_test)
    for i, f in enumerate(st.stencil):
        s = d.stencil_face[i]
        s.func, s.ref = f.func, min(max(f.ref, 0), 255)   # ES 3.0 §4.1.5: clamped
        s.value_mask, s.write_mask = f.value_mask, f.write_mask
        s.sfail, s.dpfail, s.dppass = f.sfail, f.dpfail, f.dppass


def _fill_raster(st, d, setup):
    caps = st.caps
    d.cull_enable, d.cull_face, d.front_face = caps[GL.CULL_FACE], st.cull_face, \
        st.front_face
    d.polygon_offset_enable = caps[GL.POLYGON_OFFSET_FILL]
    d.polygon_offset_factor, d.polygon_offset_units = st.polygon_offset
    d.line_width = st.line_width
    d.rasterizer_discard = caps.get(GL.RASTERIZER_DISCARD, False)


def _fill_output(st, d, setup):
    caps = st.caps
    mask = [int(m) for m in st.color_mask]
    if setup.fb.is_default and not setup.fb.has_alpha:
        mask[3] = 0              # keeps the alpha of an alpha:false buffer at 1
    d.color_mask = mask
    d.sample_coverage_enable = caps[GL.SAMPLE_COVERAGE]
    d.sample_coverage_value, d.sample_coverage_invert = st.sample_coverage
    d.alpha_to_coverage = caps[GL.SAMPLE_ALPHA_TO_COVERAGE]
    d.dither = caps[GL.DITHER]


# what fills the pgl_draw fields of each state group, in group order
_STATE_FILLS = tuple({VIEW: _fill_view, BLEND_STATE: _fill_blend,
                      BLEND_COLOR: _fill_blend_color, DEPTH_STENCIL: _fill_depth_stencil,
                      RASTER: _fill_raster, OUTPUT: _fill_output}[g]
                     for g in range(NGROUPS))


def _without_restart(indices, dtype):
    """WebGL 1 has no primitive restart: an index equal to the type's maximum is an
    ordinary vertex.  The C pipeline always restarts at the fixed index, so such a
    draw is widened to the next index size, where that value is no longer special."""
    a = indices.view(dtype)
    if not np.any(a == np.iinfo(dtype).max):
        return indices, dtype
    wide = np.dtype(np.uint16 if dtype.itemsize == 1 else np.uint32)
    return a.astype(wide).view(np.uint8), wide


class Draw2Mixin:
    """WebGL 2 only: instanced and range draws."""

    def drawArraysInstanced(self, mode, first, count, instanceCount):
        self._draw_arrays(mode, first, count, instanceCount)

    def drawElementsInstanced(self, mode, count, type, offset, instanceCount):
        self._draw_elements(mode, count, type, offset, instanceCount)

    def drawRangeElements(self, mode, start, end, count, type, offset):
        start, end = args.uint32(start), args.uint32(end)
        if end < start:                 # ES 3.0 §2.8.3
            return self._error(GL.INVALID_VALUE)
        # The indices are validated as drawElements validates them: WebGL cannot trust
        # start/end, and reading outside them is undefined in ES, so it is not special.
        self._draw_elements(mode, count, type, offset, 1)
