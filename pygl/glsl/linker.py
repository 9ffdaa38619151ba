"""Linking two compiled stages into a LinkedProgram (program.py): interface matching
(GLSL ES 3.00 §4.3.4, ES 3.0 §2.12), attribute and output locations, the shared
uniform layout, then per-stage optimization and register allocation.

The fragment stage is optimized first: the varying words it really reads are the only
vertex outputs kept alive, so the vertex optimizer drops everything else.
"""
from . import emit
from .builtins import LIMITS
from .ir import defs_uses
from .optimize import optimize
from .program import Attribute, FragmentOutput, LinkedProgram, Uniform, UniformBlock
from .types import FLOAT, gl_enum, same_across_stages, same_precisions

MAX_ATTRIBS = 16
MAX_DRAW_BUFFERS = 8
MAX_VARYING_WORDS = 128
# MAX_VERTEX_UNIFORM_BLOCKS = MAX_FRAGMENT_UNIFORM_BLOCKS (webgl/context.py)
MAX_STAGE_BLOCKS = 12
DEPTH_RANGE = "gl_DepthRange"
# The fragment depth output: 3.00's gl_FragDepth, or EXT_frag_depth's gl_FragDepthEXT
# in 1.00 (the same output: the extension's ES 2.0 specification)
FRAG_DEPTH, FRAG_DEPTH_EXT = ("gl", "gl_FragDepth"), ("gl", "gl_FragDepthEXT")


class LinkError(Exception):
    pass


def _fail(msg):
    raise LinkError(msg)


def link(vs, fs, attrib_bindings):
    try:
        return _link(vs, fs, attrib_bindings or {})
    except LinkError as e:
        return LinkedProgram(ok=False, info_log=f"ERROR: Link failed: {e}\n")


def _check_stages(vs, fs):
    for sh, stage in ((vs, "vertex"), (fs, "fragment")):
        if sh is None or sh.stage != stage:
            _fail(f"missing {stage} shader")
        if not sh.ok:
            _fail(f"{stage} shader did not compile")
    if vs.version != fs.version:
        _fail("versions of the linked shaders differ")
    for sh in (vs, fs):
        if sh.unit[0].undefined:
            _fail(f"the {sh.stage} shader calls functions that are declared but never "
                  f"defined: {', '.join(sh.unit[0].undefined)}")


def _interp(v):
    return v.interp or "smooth"


def _interp_code(v):
    """The pgl_interp of a fragment input (csrc/pgl_api.h)."""
    if _interp(v) == "flat":
        return 1                    # PGL_INTERP_FLAT
    return 2 if v.centroid else 0   # PGL_INTERP_CENTROID, PGL_INTERP_SMOOTH


def _match_varyings(vunit, funit):
    outs = {v.name: v for v in vunit.outputs}
    for v in funit.inputs:
        o = outs.get(v.name)
        if o is None:
            if v.used:     # statically used (GLSL ES 3.00 §4.3.4), even if dead code
                _fail(f"varying '{v.name}' is read by the fragment shader but not declared "
                      "by the vertex shader")
            continue
        if not same_across_stages(o.type, v.type):
            _fail(f"varying '{v.name}' has different types in the two shaders")
        if vunit.version == 300 and _interp(o) != _interp(v):
            _fail(f"varying '{v.name}' has different interpolation qualifiers")
    return outs


def _min_rows(types):
    """A lower bound of the 4-component rows GLSL ES 1.00 Appendix A.7 packing needs
    for these types: at least their components / 4, and at least the rows of the
    longest array (array elements stack in one column; a matrix takes a row per
    column).  A bound that never exceeds the real packing, so no program a browser
    links is refused here."""
    words, tallest = 0, 0
    for t in types:
        words += t.words()
        n, e = (t.array, t.element()) if t.is_array else (1, t)
        tallest = max(tallest, n * (e.cols if not e.is_struct else 1))
    return max((words + 3) // 4, tallest)


def _check_limit(what, stage, types, limit_name):
    rows = _min_rows(types)
    if rows > LIMITS[limit_name]:
        _fail(f"too many {what} in the {stage} shader (at least {rows} vectors, "
              f"{limit_name} is {LIMITS[limit_name]})")


def _match_uniforms(vunit, funit):
    seen = {}
    for v in vunit.uniforms + funit.uniforms:
        prev = seen.get(v.name)
        if prev is not None and not same_across_stages(prev.type, v.type):
            _fail(f"uniform '{v.name}' has different types in the two shaders")
        if prev is not None and not same_precisions(prev.type, prev.precision, v.type,
                                                    v.precision):
            _fail(f"precisions of uniform '{v.name}' differ between the shaders")
        seen.setdefault(v.name, v)
    return seen


def _match_blocks(vunit, funit, uniforms):
    """Uniform blocks by name, in declaration order (vertex first), checked to agree
    between the stages (GLSL ES 3.00 §4.3.7) and against the MAX_*_UNIFORM_BLOCKS
    limits (ES 3.0 §2.12.6); a member without an instance name shares the global namespace with the
    default-block uniforms of both stages."""
    seen = {}
    for blk in vunit.blocks + funit.blocks:
        prev = seen.setdefault(blk.name, blk)
        why = prev.mismatch(blk) if prev is not blk else None
        if why:
            _fail(f"uniform block '{blk.name}' differs between the shaders: {why}")
        if blk.instance is None:
            for name, _, _ in blk.members:
                if name in uniforms:
                    _fail(f"'{name}' is both a uniform and a member of uniform block "
                          f"'{blk.name}'")
    # MAX_COMBINED_UNIFORM_BLOCKS (24) is the sum of the stage limits, so the stage
    # checks are the whole rule
    for unit, limit in ((vunit, "MAX_VERTEX_UNIFORM_BLOCKS"),
                        (funit, "MAX_FRAGMENT_UNIFORM_BLOCKS")):
        n = sum(len(b.element_names()) for b in unit.blocks)
        if n > MAX_STAGE_BLOCKS:
            _fail(f"too many uniform blocks in the {unit.stage} shader ({n}, {limit} is "
                  f"{MAX_STAGE_BLOCKS})")
    return list(seen.values())


def _place_blocks(prog, blocks, vread, fread, uoffsets):
    """Every declared block is active (std140, as Mesa reports it, even unread); each
    one a stage reads gets a region of the uniform words after the default block."""
    words = prog.uniform_words
    for blk in blocks:
        first = len(prog.uniform_blocks)
        indices = list(range(len(prog.uniforms), len(prog.uniforms) + len(blk.entries)))
        for e in blk.entries:
            prog.uniforms.append(Uniform(
                name=e.name, type=gl_enum(e.type), size=e.size, components=e.type.words(),
                base_type=e.type.base, block_index=first, block_offset=e.offset,
                array_stride=e.array_stride, matrix_stride=e.matrix_stride,
                row_major=e.row_major))
        for k, name in blk.element_names():
            key = ("block", blk.name, k)
            ub = UniformBlock(name=name, data_size=blk.data_size, uniform_indices=indices,
                              vertex=key in vread, fragment=key in fread)
            if ub.vertex or ub.fragment:
                ub.offset = uoffsets[key] = words
                words += blk.data_size // 4
            prog.uniform_blocks.append(ub)
    prog.uniform_words = words


def _place_depth_range(prog, uoffsets):
    """gl_DepthRange: three words after everything else, reported as Mesa reports
    it (gl_DepthRange.near/far/diff are active uniforms; their names have no location
    in WebGL, which reserves the gl_ prefix)."""
    prog.depth_range_offset = uoffsets[DEPTH_RANGE] = prog.uniform_words
    for k, name in enumerate(("near", "far", "diff")):
        prog.uniforms.append(Uniform(name=f"{DEPTH_RANGE}.{name}", type=gl_enum(FLOAT),
                                     size=1, offset=prog.uniform_words + k))
    prog.uniform_words += 3


def _frag_outputs(funit, fir):
    """[(location, vregs (4 each), base_type, components, name)] and broadcast flag."""
    outs = []
    has_color = ("gl", "gl_FragColor") in fir.outputs
    has_data = ("gl", "gl_FragData") in fir.outputs
    if has_color:
        outs.append((0, fir.outputs[("gl", "gl_FragColor")], "float", 4, ""))
    if has_data:
        regs = fir.outputs[("gl", "gl_FragData")]
        for i in range(len(regs) // 4):
            outs.append((i, regs[4 * i:4 * i + 4], "float", 4, ""))
    user = funit.outputs
    unlocated = [v for v in user if v.location is None]
    if len(user) > 1 and unlocated:
        _fail("when a shader has several outputs each needs a layout(location)")
    for v in user:
        loc = v.location or 0
        elem = v.type.element() if v.type.is_array else v.type
        n = v.type.array if v.type.is_array else 1
        regs = fir.outputs[("out", v.name)]
        for i in range(n):
            outs.append((loc + i, regs[i * elem.components:(i + 1) * elem.components],
                         elem.base, elem.components,
                         f"{v.name}[{i}]" if v.type.is_array else v.name))
    locs = [o[0] for o in outs]
    if len(set(locs)) != len(locs):
        _fail("fragment outputs overlap in location")
    if any(loc >= MAX_DRAW_BUFFERS for loc in locs):
        _fail("fragment output location exceeds MAX_DRAW_BUFFERS")
    return outs, has_color and funit.frag_color_to_all


class _Layout:
    """Places interface registers at fixed physical registers [0, n)."""

    def __init__(self):
        self.fixed = {}
        self.n = 0

    def block(self, vregs, size):
        first = self.n
        for k, r in enumerate(vregs):
            self.fixed[r] = first + k
        self.n += max(size, len(vregs))
        return first


def _leaf_uniforms(name, t, offset, out):
    """WebGL reflection entries: arrays of basic types report "name[0]" with their size,
    struct members "s.f", arrays of structs "a[i].f" (WebGL 2 §5.14.10)."""
    if t.is_array and not t.element().is_struct:
        e = t.element()
        out.append((f"{name}[0]", e, t.array, offset, e.words()))
    elif t.is_array:
        e = t.element()
        for i in range(t.array):
            _leaf_uniforms(f"{name}[{i}]", e, offset + i * e.words(), out)
    elif t.is_struct:
        off = offset
        for fname, ft in t.struct.fields:
            _leaf_uniforms(f"{name}.{fname}", ft, off, out)
            off += ft.words()
    else:
        out.append((name, t, 1, offset, t.words()))


def _base_type(t):
    return "sampler" if t.is_sampler else t.base


def _uniform_layout(uniforms, active_names):
    offsets, entries = {}, []
    words = 0
    for name, v in uniforms.items():
        if name not in active_names:
            continue
        offsets[name] = words
        leaves = []
        _leaf_uniforms(name, v.type, words, leaves)
        for lname, t, size, off, stride in leaves:
            entries.append(Uniform(name=lname, type=gl_enum(t), size=size, offset=off,
                                   stride=stride, components=t.words(),
                                   base_type=_base_type(t)))
        words += v.type.words()
    return offsets, entries, words


def _attributes(vunit, vir, used, bindings):
    attrs = []
    taken = {}
    pending = []
    for v in vunit.inputs:
        regs = vir.inputs[("in", v.name)]
        if not used & set(regs):
            continue
        nloc = v.type.cols
        loc = v.location if v.location is not None else bindings.get(v.name)
        (attrs if loc is not None else pending).append([v, loc, nloc])
    for a in attrs:
        _take(taken, a)
    for a in pending:
        for loc in range(MAX_ATTRIBS):
            if all(loc + k not in taken and loc + k < MAX_ATTRIBS for k in range(a[2])):
                a[1] = loc
                break
        else:
            _fail("too many vertex attributes")
        _take(taken, a)
    return sorted(attrs + pending, key=lambda a: a[1])


def _take(taken, a):
    v, loc, nloc = a
    for k in range(nloc):
        if loc + k >= MAX_ATTRIBS:
            _fail(f"attribute '{v.name}' location exceeds MAX_VERTEX_ATTRIBS")
        if loc + k in taken:
            _fail(f"attributes '{taken[loc + k]}' and '{v.name}' alias location {loc + k}")
        taken[loc + k] = v.name


def _link(vs, fs, bindings):
    _check_stages(vs, fs)
    vunit, vir = vs.unit
    funit, fir = fs.unit
    uniforms = _match_uniforms(vunit, funit)
    blocks = _match_blocks(vunit, funit, uniforms)
    outputs, broadcast = _frag_outputs(funit, fir)

    # fragment stage first: what it reads decides which vertex outputs stay alive
    f_live = [r for _, regs, _, _, _ in outputs for r in regs]
    for key in (FRAG_DEPTH, FRAG_DEPTH_EXT, ("gl", "discard")):
        f_live += fir.outputs.get(key, [])
    fcode = optimize(fir.code, fir.groups, f_live)
    discard = fir.outputs.get(("gl", "discard"), [None])[0]
    if discard is not None and _only_cleared(fcode, discard, fir.groups):
        # every discard was in code that is never reached (an uncalled function): a
        # shader that cannot discard keeps early depth testing
        discard = None
        fcode = optimize(fir.code, fir.groups, [r for r in f_live if r != fir.outputs[
            ("gl", "discard")][0]])
    f_used = emit.uses(fcode, fir.groups)
    vouts = _match_varyings(vunit, funit)

    # varying words: (vs vreg, fs vreg, PGL_INTERP_*) for each word the fragment shader
    # reads; the fragment shader's qualifiers decide how it is interpolated
    varyings = []
    for v in funit.inputs:
        if v.name not in vouts:
            continue
        fregs = fir.inputs[("in", v.name)]
        vregs = vir.outputs[("out", v.name)]
        for fr, vr in zip(fregs, vregs):
            if fr in f_used:
                varyings.append((vr, fr, _interp_code(v)))
    if len(varyings) > MAX_VARYING_WORDS:      # the VM's bound (pgl_api.h)
        _fail("too many varyings")
    linked = [v.type for v in funit.inputs if v.name in vouts]
    if vunit.version == 100:
        _check_limit("varyings", "vertex", linked, "gl_MaxVaryingVectors")
    else:
        _check_limit("varyings", "fragment", linked, "gl_MaxFragmentInputVectors")

    pos = vir.outputs.get(("gl", "gl_Position"), [])
    psize = vir.outputs.get(("gl", "gl_PointSize"), [])
    vcode = optimize(vir.code, vir.groups, pos + psize + [vr for vr, _, _ in varyings])
    v_used = emit.uses(vcode, vir.groups)

    # Active uniforms and attributes are those the optimized code still reads, as
    # Mesa reports them (a browser answers getActiveUniform from the driver).
    vread, fread = emit.uniform_names(vcode), emit.uniform_names(fcode)
    vnames, fnames = (names & uniforms.keys() for names in (vread, fread))
    _check_limit("uniforms", "vertex", [uniforms[n].type for n in vnames],
                 "gl_MaxVertexUniformVectors")
    _check_limit("uniforms", "fragment", [uniforms[n].type for n in fnames],
                 "gl_MaxFragmentUniformVectors")
    active = vnames | fnames
    uoffsets, uentries, uwords = _uniform_layout(uniforms, active)
    prog = LinkedProgram(ok=True, info_log="", uniforms=uentries, uniform_words=uwords)
    _place_blocks(prog, blocks, vread, fread, uoffsets)
    if DEPTH_RANGE in vread | fread:
        _place_depth_range(prog, uoffsets)

    _place_vertex(prog, vunit, vir, vcode, v_used, bindings, varyings, uoffsets)
    _place_fragment(prog, fir, fcode, f_used, outputs, varyings, uoffsets, discard)
    prog.frag_color_broadcast = broadcast
    return prog


def _place_vertex(prog, vunit, vir, vcode, v_used, bindings, varyings, uoffsets):
    lay = _Layout()
    for v, loc, nloc in _attributes(vunit, vir, v_used, bindings):
        regs = vir.inputs[("in", v.name)]
        per = v.type.rows
        firsts = [lay.block(regs[k * per:(k + 1) * per], 4) for k in range(nloc)]
        base = v.type.base
        prog.attributes.append(Attribute(name=v.name, type=gl_enum(v.type), size=1,
                                         location=loc, regs=firsts, base_type=base))
    prog.position_reg = lay.block(vir.outputs.get(("gl", "gl_Position"), []), 4)
    if ("gl", "gl_PointSize") in vir.outputs:
        prog.point_size_reg = lay.block(vir.outputs[("gl", "gl_PointSize")], 1)
    for key, attr in ((("gl", "gl_VertexID"), "vertex_id_reg"),
                      (("gl", "gl_InstanceID"), "instance_id_reg")):
        regs = vir.inputs.get(key)
        if regs and regs[0] in v_used:
            setattr(prog, attr, lay.block(regs, 1))
    for vr, _, _ in varyings:
        if vr not in lay.fixed:
            lay.block([vr], 1)
    prog.vs, mapping = emit.encode(vcode, vir.groups, lay.fixed, lay.n, uoffsets)
    prog.vs_varying_regs = [mapping[vr] for vr, _, _ in varyings]


def _only_cleared(code, reg, groups):
    """Whether the only write to reg is its initial CONST 0."""
    return sum(1 for ins in code if reg in defs_uses(ins, groups)[0]) <= 1


def _place_fragment(prog, fir, fcode, f_used, outputs, varyings, uoffsets, discard):
    lay = _Layout()
    for key, attr, size in ((("gl", "gl_FragCoord"), "frag_coord_reg", 4),
                            (("gl", "gl_FrontFacing"), "front_facing_reg", 1),
                            (("gl", "gl_PointCoord"), "point_coord_reg", 2)):
        regs = fir.inputs.get(key)
        if regs and f_used & set(regs):
            setattr(prog, attr, lay.block(regs, size))
    for _, fr, _ in varyings:
        if fr not in lay.fixed:
            lay.block([fr], 1)
    for loc, regs, base, comps, name in outputs:
        first = lay.block(regs, 4)
        prog.outputs.append(FragmentOutput(location=loc, regs_first=first, base_type=base,
                                           components=comps, name=name))
    depth = fir.outputs.get(FRAG_DEPTH) or fir.outputs.get(FRAG_DEPTH_EXT)
    if depth:
        prog.frag_depth_reg = lay.block(depth, 1)
    if discard is not None:
        prog.discard_reg = lay.block([discard], 1)
    prog.fs, mapping = emit.encode(fcode, fir.groups, lay.fixed, lay.n, uoffsets)
    prog.fs_varying_regs = [mapping[fr] for _, fr, _ in varyings]
    prog.varying_interp = [interp for _, _, interp in varyings]
