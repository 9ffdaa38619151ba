"""The C back end (csrc/pgl_setup.c ... pgl_framebuffer.c) driven directly.

A standalone harness: the back end's C files, a fake VM (MOV/CONST/END only: the
fragment "shaders" here copy varyings or constants into the outputs) and a tiny driver
are compiled with gcc into a shared library that cffi opens in ABI mode, so these tests
depend on neither the real VM nor the front end.  Expectations are exact: pixel sets
from an independent Python model of the fill rule, 8-bit colors, depth and stencil
words, statistics.
"""
import os
import shutil
import subprocess

import numpy as np
import pytest
from cffi import FFI

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSRC = os.path.join(ROOT, "csrc")
BACKEND_FILES = ["pgl_setup.c", "pgl_rasterize.c", "pgl_line.c", "pgl_point.c",
                 "pgl_fragment.c", "pgl_depth_stencil.c", "pgl_blend.c", "pgl_framebuffer.c",
                 "pgl_bands.c", "pgl_color_formats.c"]

FAKE_VM = r"""
#include "pgl_internal.h"
int32_t pgl_vm_validate(const pgl_program *p) { (void)p; return PGL_OK; }
/* MOV d a, CONST d k, END; any other opcode fails (so a test can provoke an error). */
int32_t pgl_vm_run(const pgl_program *p, uint32_t *regs, int32_t nlanes, int64_t *budget)
{
    (void)budget;
    harness_fs_runs++;
    harness_fs_lanes += nlanes;
    for (int32_t i = 0; i < p->ncode; i++) {
        const uint32_t *w = p->code + 8 * i;
        if (w[0] == PGL_OP_END)
            break;
        if (w[0] != PGL_OP_MOV && w[0] != PGL_OP_CONST)
            return PGL_ERR_LOOP_BUDGET;
        for (int32_t l = 0; l < nlanes; l++)
            regs[w[1] * PGL_LANES + l] = w[0] == PGL_OP_MOV ? regs[w[2] * PGL_LANES + l] : w[2];
    }
    return PGL_OK;
}
"""

DRIVER = r"""
#include "pgl_internal.h"
int64_t harness_fs_runs, harness_fs_lanes;
/* Each vertex: x, y, z, inv_w, point_size, then nvary words (float bits). */
int32_t harness_draw(pgl_draw *d, int32_t kind, const float *v, int32_t n, int32_t nvary)
{
    pgl_vertex_out vo[64];
    int32_t stride = 5 + nvary;
    if (n > 64)
        return -1;
    for (int32_t i = 0; i < n; i++) {
        const float *f = v + i * stride;
        vo[i].x = f[0]; vo[i].y = f[1]; vo[i].z = f[2]; vo[i].inv_w = f[3];
        vo[i].point_size = f[4];
        vo[i].vary = (const uint32_t *)(const void *)(f + 5);
    }
    pgl_backend *b = pgl_backend_begin(d);
    if (!b)
        return -2;
    if (kind == 0)
        for (int32_t i = 0; i + 2 < n; i += 3)
            pgl_backend_triangle(b, &vo[i], &vo[i + 1], &vo[i + 2], vo[i + 2].vary);
    else if (kind == 1)
        for (int32_t i = 0; i + 1 < n; i += 2)
            pgl_backend_line(b, &vo[i], &vo[i + 1], vo[i + 1].vary);
    else
        for (int32_t i = 0; i < n; i++)
            pgl_backend_point(b, &vo[i]);
    return pgl_backend_end(b);
}
"""

GL = dict(NEVER=0x200, LESS=0x201, EQUAL=0x202, LEQUAL=0x203, GREATER=0x204,
          NOTEQUAL=0x205, GEQUAL=0x206, ALWAYS=0x207, FRONT=0x404, BACK=0x405,
          FRONT_AND_BACK=0x408, CW=0x900, CCW=0x901, KEEP=0x1E00, ZERO=0,
          REPLACE=0x1E01, INCR=0x1E02, DECR=0x1E03, INVERT=0x150A, INCR_WRAP=0x8507,
          DECR_WRAP=0x8508, ONE=1, SRC_COLOR=0x300, ONE_MINUS_SRC_COLOR=0x301,
          SRC_ALPHA=0x302, ONE_MINUS_SRC_ALPHA=0x303, DST_ALPHA=0x304,
          ONE_MINUS_DST_ALPHA=0x305, DST_COLOR=0x306, ONE_MINUS_DST_COLOR=0x307,
          SRC_ALPHA_SATURATE=0x308, CONSTANT_COLOR=0x8001, ONE_MINUS_CONSTANT_COLOR=0x8002,
          CONSTANT_ALPHA=0x8003, ONE_MINUS_CONSTANT_ALPHA=0x8004, FUNC_ADD=0x8006,
          MIN=0x8007, MAX=0x8008, FUNC_SUBTRACT=0x800A, FUNC_REVERSE_SUBTRACT=0x800B)
S = {  # stage bits (pgl_api.h pgl_stage)
    "CULL": 1 << 4, "RASTER": 1 << 5, "INTERPOLATE": 1 << 6, "SCISSOR": 1 << 7,
    "STENCIL": 1 << 8, "EARLY_DEPTH": 1 << 9, "FRAGMENT_SHADER": 1 << 10,
    "LATE_DEPTH": 1 << 11, "BLEND": 1 << 12, "COLOR_MASK": 1 << 13, "WRITE": 1 << 14,
    "MULTISAMPLE": 1 << 15, "POLYGON_OFFSET": 1 << 16, "SAMPLE_COVERAGE": 1 << 17,
    "ALPHA_TO_COVERAGE": 1 << 18}
OP_MOV, OP_CONST = 1, 4


def build_harness(d, name, extra_cdef=""):
    """Compiles the back end with the fake VM and the driver into d/lib<name>.so: (ffi,
    lib) with pgl_api.h, the harness functions and extra_cdef (more functions of the
    C files) declared."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc not available")
    (d / "fakevm.c").write_text("#include <stdint.h>\n"
                                "extern int64_t harness_fs_runs, harness_fs_lanes;\n" + FAKE_VM)
    (d / "driver.c").write_text(DRIVER)
    so = d / f"lib{name}.so"
    cmd = ["gcc", "-std=c11", "-O1", "-Wall", "-Wextra", "-Werror", "-ffp-contract=off",
           "-fno-math-errno", "-shared", "-fPIC", "-I", CSRC, "-o", str(so),
           str(d / "fakevm.c"), str(d / "driver.c")]
    cmd += [os.path.join(CSRC, f) for f in BACKEND_FILES] + ["-lm"]
    cmd += os.environ.get("PGL_TEST_CFLAGS", "").split()   # e.g. -fsanitize=undefined
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    ffi = FFI()
    with open(os.path.join(CSRC, "pgl_api.h")) as f:
        ffi.cdef(f.read())
    ffi.cdef("int32_t harness_draw(pgl_draw *d, int32_t kind, const float *v, int32_t n,"
             " int32_t nvary); extern int64_t harness_fs_runs, harness_fs_lanes;" + extra_cdef)
    return ffi, ffi.dlopen(str(so))


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return build_harness(tmp_path_factory.mktemp("backend"), "backend")


class Target:
    """A framebuffer (numpy arrays) and a draw whose fragment shader outputs either
    the 4 smooth varyings (copied) or a constant color."""

    def __init__(self, lib, w=16, h=16, samples=1, depth=False, stencil=False):
        self.ffi, self.lib = lib
        self.w, self.h, self.samples = w, h, samples
        self.color = np.zeros((h, w, samples, 4), np.uint8)
        self.depth = np.zeros((h, w, samples), np.uint32) if depth else None
        self.stencil = np.zeros((h, w, samples), np.uint8) if stencil else None
        self.keep = []
        d = self.d = self.ffi.new("pgl_draw *")
        d.viewport = [0, 0, w, h]
        d.depth_range = [0.0, 1.0]
        d.cull_face, d.front_face = GL["BACK"], GL["CCW"]
        d.line_width = 1.0
        d.depth_func, d.depth_mask = GL["LESS"], 1
        for f in d.stencil_face:
            f.func, f.ref, f.value_mask, f.write_mask = GL["ALWAYS"], 0, 0xFF, 0xFF
            f.sfail = f.dpfail = f.dppass = GL["KEEP"]
        d.blend_eq_rgb = d.blend_eq_alpha = GL["FUNC_ADD"]
        d.blend_src_rgb = d.blend_src_alpha = GL["ONE"]
        d.blend_dst_rgb = d.blend_dst_alpha = GL["ZERO"]
        d.color_mask = [1, 1, 1, 1]
        d.loop_budget = 1000
        d.frag_coord_reg = d.front_facing_reg = d.point_coord_reg = -1
        d.frag_depth_reg = d.discard_reg = -1
        d.color_regs = [8] + [-1] * 7
        self._surface(d.color[0], self.color, 1)
        if depth:
            self._surface(d.depth, self.depth, 2)
        if stencil:
            self._surface(d.stencil, self.stencil, 3)
        self.shader_varyings(4)

    def _surface(self, s, arr, fmt):
        s.data = self.ffi.cast("uint8_t *", self.ffi.from_buffer(arr))
        s.width, s.height, s.samples, s.format = self.w, self.h, self.samples, fmt

    def _program(self, instrs, nregs=16):
        code = []
        for ins in instrs:
            code += list(ins) + [0] * (8 - len(ins))
        code += [0] * 8
        c = self.ffi.new("uint32_t[]", code)
        self.keep.append(c)
        self.d.fs.code, self.d.fs.ncode, self.d.fs.nregs = c, len(instrs) + 1, nregs

    def shader_varyings(self, nvary, flat=()):
        """nvary varying words land in FS regs 0..nvary-1; color = regs 0..3."""
        self.nvary = nvary
        fs_regs = self.ffi.new("int32_t[]", list(range(nvary)) or [0])
        fl = self.ffi.new("int32_t[]", [1 if k in flat else 0 for k in range(nvary)] or [0])
        self.keep += [fs_regs, fl]
        self.d.nvarying, self.d.fs_varying_regs, self.d.varying_interp = nvary, fs_regs, fl
        self._program([(OP_MOV, 8 + c, c) for c in range(4)])

    def shader_const(self, rgba):
        self.shader_varyings(0)
        bits = np.array(rgba, np.float32).view(np.uint32)
        self._program([(OP_CONST, 8 + c, int(bits[c])) for c in range(4)])

    def draw(self, kind, verts):
        """verts: rows of x, y[, z[, inv_w[, size]]] followed by varying words."""
        rows = []
        for v in verts:
            pos = list(v[:5]) if len(v) >= 5 else list(v[:len(v)])
            base = [0.0, 0.0, 0.5, 1.0, 1.0]
            base[:len(pos)] = pos
            vary = list(v[5:]) if len(v) > 5 else []
            vary = (vary + [0.0] * self.nvary)[:self.nvary]
            rows.append(base + vary)
        arr = np.array(rows, np.float32).ravel()
        self.d.stats = self.ffi.new("pgl_stats *")[0]
        return self.lib.harness_draw(self.d, {"tri": 0, "line": 1, "point": 2}[kind],
                                     self.ffi.cast("float *", self.ffi.from_buffer(arr)),
                                     len(rows), self.nvary)

    def tri(self, *pts, z=0.5, rgba=(1.0, 1.0, 1.0, 1.0)):
        return self.draw("tri", [(x, y, z, 1.0, 1.0) + tuple(rgba) for x, y in pts])

    def read(self):
        out = np.zeros((self.h, self.w, 4), np.uint8)
        s = self.ffi.new("pgl_surface *")
        self._surface(s, self.color, 1)
        self.lib.pgl_resolve(s, 0, 0, self.w, self.h,
                                self.ffi.cast("uint8_t *", self.ffi.from_buffer(out)),
                                self.w * 4)
        return out

    def covered(self):
        """(y, x) -> True where sample 0's red channel is nonzero."""
        return self.color[:, :, 0, 0] != 0

    def stats(self):
        return self.d.stats


# ------------------------------------------------------------------ Python model ----
def snap(v):
    """llvmpipe's single-sample triangle snap: rint(256 * (v - 0.5)) + 128 in float32
    (SSE2 conversion, ties to even)"""
    return int(np.rint((np.float32(v) - np.float32(0.5)) * np.float32(256))) + 128


def model_triangle(pts, w, h, sample=(128, 128)):
    """Pixels (y, x) whose sample is covered by the bottom-left rule, y up; CW input is
    walked reversed.  Independent of the C code: direct edge tests per pixel."""
    P = [(snap(x), snap(y)) for x, y in pts]
    area = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0])
    if area == 0:
        return np.zeros((h, w), bool)
    if area < 0:
        P = [P[0], P[2], P[1]]
    out = np.zeros((h, w), bool)
    for y in range(h):
        for x in range(w):
            px, py = x * 256 + sample[0], y * 256 + sample[1]
            ok = True
            for i in range(3):
                (xa, ya), (xb, yb) = P[i], P[(i + 1) % 3]
                e = (xb - xa) * (py - ya) - (yb - ya) * (px - xa)
                if e < 0 or (e == 0 and not (yb - ya < 0 or (yb == ya and xb - xa > 0))):
                    ok = False
            out[y, x] = ok
    return out


def count_target(lib, w=32, h=32, **kw):
    """A target whose fragments add 1 to red: blend ONE, ONE with color 1/255."""
    t = Target(lib, w, h, **kw)
    t.shader_const((1 / 255, 0, 0, 0))
    t.d.blend_enable = 1
    t.d.blend_dst_rgb = t.d.blend_dst_alpha = GL["ONE"]
    return t


# ------------------------------------------------------------------ coverage --------
def test_shared_edge_every_pixel_once(lib):
    t = count_target(lib)
    a, b, c, d = (1.3, 2.7), (29.9, 4.1), (27.2, 30.6), (3.05, 25.5)
    assert t.draw("tri", [a, b, c, a, c, d]) == 0      # one draw, two triangles
    counts = t.color[:, :, 0, 0]
    ref = model_triangle([a, b, c], 32, 32).astype(int) + model_triangle([a, c, d], 32, 32)
    assert counts.max() == 1
    np.testing.assert_array_equal(counts, ref)
    assert t.stats().fragments_rasterized == ref.sum()


def test_fan_of_16_every_pixel_once(lib):
    t = count_target(lib, 40, 40)
    cx, cy = 20.5, 20.5        # the shared vertex exactly on a pixel centre
    ring = [(cx + 17 * np.cos(2 * np.pi * k / 16), cy + 15 * np.sin(2 * np.pi * k / 16))
            for k in range(16)]
    ref = np.zeros((40, 40), int)
    for k in range(16):
        p, q = ring[k], ring[(k + 1) % 16]
        assert t.tri((cx, cy), p, q) == 0
        ref += model_triangle([(cx, cy), p, q], 40, 40)
    counts = t.color[:, :, 0, 0].astype(int)
    assert ref.max() == 1 and counts.max() == 1
    np.testing.assert_array_equal(counts, ref)
    assert counts[20, 20] == 1
    assert counts.sum() > 600


def test_axis_aligned_edges_follow_bottom_left(lib):
    # square with edges exactly through pixel centres: x in [2.5, 6.5], y in [1.5, 4.5]
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.tri((2.5, 1.5), (6.5, 1.5), (6.5, 4.5))
    t.tri((2.5, 1.5), (6.5, 4.5), (2.5, 4.5))
    ys, xs = np.nonzero(t.covered())
    # left edge x=2.5 included, right x=6.5 excluded; bottom y=1.5 included, top
    # excluded (llvmpipe's rule on GL framebuffer objects)
    assert set(xs) == {2, 3, 4, 5} and set(ys) == {1, 2, 3}
    assert t.covered().sum() == 12


def test_snap_ties_follow_llvmpipe(lib):
    # 256 * (x - 0.5) = 512.5 for x = 2.5 + 1/512: triangles round the tie to even, so
    # the vertical left edge lands exactly on the centre x = 2.5 (inclusive: covered);
    # points round ties away from zero: a centre at 5 + 1/512 snaps to 5 + 1/256 and
    # its square [4.5 + 1/256, 5.5 + 1/256) leaves the centre 4.5 out (checked on
    # llvmpipe)
    t = Target(lib, 8, 4)
    t.shader_const((1, 1, 1, 1))
    e = 1 / 512
    t.tri((2.5 + e, 0), (4, 0), (2.5 + e, 4))
    assert t.covered()[0, 2] and snap(2.5 + e) == 640
    t.color[:] = 0
    t.draw("point", [(5 + e, 2.5, 0.5, 1, 1)])
    assert _pixels(t) == [(5, 2)]


def test_tiny_triangles(lib):
    t = count_target(lib)
    t.tri((5.4, 5.4), (5.6, 5.4), (5.5, 5.6))      # contains the centre (5.5, 5.5)
    assert t.color[5, 5, 0, 0] == 1 and t.color[:, :, 0, 0].sum() == 1
    t.tri((8.1, 8.1), (8.3, 8.1), (8.2, 8.3))      # contains no centre
    assert t.color[:, :, 0, 0].sum() == 1
    assert t.stats().primitives_rasterized == 1 and t.stats().fragments_rasterized == 0
    t.tri((1, 1), (2, 2), (3, 3))                    # zero area
    assert t.stats().primitives_culled == 1 and t.stats().primitives_rasterized == 0


@pytest.mark.parametrize("cull_face,front_face,drawn", [
    ("BACK", "CCW", {"ccw"}), ("FRONT", "CCW", {"cw"}), ("FRONT_AND_BACK", "CCW", set()),
    ("BACK", "CW", {"cw"}), ("FRONT", "CW", {"ccw"}), (None, "CCW", {"ccw", "cw"})])
def test_culling(lib, cull_face, front_face, drawn):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.d.cull_enable = cull_face is not None
    t.d.cull_face = GL[cull_face or "BACK"]
    t.d.front_face = GL[front_face]
    t.tri((0, 0), (8, 0), (0, 8))                    # counter-clockwise, lower left
    got = set()
    if t.covered()[1, 1]:
        got.add("ccw")
    t.tri((16, 16), (16, 8), (8, 16))                # clockwise, upper right
    if t.covered()[14, 14]:
        got.add("cw")
    assert got == drawn
    assert bool(t.stats().stages & S["CULL"]) == (cull_face is not None)


def test_front_facing_register(lib):
    # gl_FrontFacing used as the kill mask: front faces (0xFFFFFFFF) are discarded
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.d.front_facing_reg = t.d.discard_reg = 3
    t.tri((0, 0), (8, 0), (0, 8))
    assert t.stats().fragments_discarded == 28 and not t.covered().any()
    t.tri((16, 16), (16, 8), (8, 16))
    assert t.covered()[14, 14] and t.stats().fragments_discarded == 0


# ------------------------------------------------------------------ interpolation ---
def test_perspective_correct_varyings_and_flat(lib):
    t = Target(lib, 8, 8)
    t.shader_varyings(4, flat={3})
    # inv_w differs per vertex: red goes 0 -> 1 along x with w = 1 at x=0, w = 3 at x=8
    flat_a = float(np.uint32(0x3F000000).view(np.float32))  # 0.5 as a flat bit pattern
    verts = [(0, 0, 0.5, 1.0, 1, 0.0, 0, 0, 0.25), (8, 0, 0.5, 1 / 3, 1, 1.0, 0, 0, 0.75),
             (0, 8, 0.5, 1.0, 1, 0.0, 0, 0, flat_a)]
    t.draw("tri", verts)
    # at pixel (x, 0) centre: screen-space s = (x+0.5)/8 along the bottom edge, the
    # perspective-correct value is (s/3) / ((1-s) + s/3)
    for x in range(7):
        s = np.float32((x + 0.5) / 8)
        expect = (s / 3) / ((1 - s) + s / 3)
        assert abs(int(t.color[0, x, 0, 0]) - round(float(expect) * 255)) <= 1
    assert (t.color[0, :7, 0, 3] == 128).all()     # flat: the provoking vertex's bits
    assert t.stats().stages & S["INTERPOLATE"]


def test_frag_coord(lib):
    t = Target(lib, 4, 4)
    t.shader_varyings(0)
    t.d.frag_coord_reg = 4
    # color = (x/1, y/1, z, w) is >= 1 for x, y: use w and z only
    t._program([(OP_MOV, 8, 6), (OP_MOV, 9, 7), (OP_CONST, 10, 0), (OP_CONST, 11, 0x3F800000)])
    t.draw("tri", [(0, 0, 0.25, 0.5), (8, 0, 0.25, 0.5), (0, 8, 0.25, 0.5)])
    assert tuple(t.color[0, 0, 0]) == (64, 128, 0, 255)   # z = 0.25, w = 1/w_clip = 0.5


# ------------------------------------------------------------------ depth -----------
@pytest.mark.parametrize("func,passes", [
    ("NEVER", [0, 0, 0]), ("LESS", [1, 0, 0]), ("EQUAL", [0, 1, 0]), ("LEQUAL", [1, 1, 0]),
    ("GREATER", [0, 0, 1]), ("NOTEQUAL", [1, 0, 1]), ("GEQUAL", [0, 1, 1]),
    ("ALWAYS", [1, 1, 1])])
def test_depth_funcs(lib, func, passes):
    t = Target(lib, 6, 2, depth=True)
    t.shader_const((1, 1, 1, 1))
    stored = int(np.rint(np.float32(0.5) * np.float32(16777215)))
    t.depth[:] = stored
    t.d.depth_test, t.d.depth_func = 1, GL[func]
    # three 2x2 squares at depth below, equal to, above the stored 0.5
    for i, z in enumerate([0.25, 0.5, 0.75]):
        x = 2 * i
        t.draw("tri", [(x, 0, z), (x + 2, 0, z), (x + 2, 2, z),
                       (x, 0, z), (x + 2, 2, z), (x, 2, z)])
    for i, z in enumerate([0.25, 0.5, 0.75]):
        assert bool(t.color[0, 2 * i, 0, 0]) == bool(passes[i])
        zi = int(np.rint(np.float32(z) * np.float32(16777215)))
        assert t.depth[1, 2 * i + 1, 0] == (zi if passes[i] else stored)
    assert t.stats().stages & S["EARLY_DEPTH"] and not t.stats().stages & S["LATE_DEPTH"]
    assert t.stats().fragments_depth_failed == (0 if passes[2] else 4)   # the last draw


@pytest.mark.parametrize("samples", [1, 4])
def test_early_and_late_depth_stencil_agree(lib, samples):
    # the same overlapping scene, once with early tests and once forced late (a
    # discard register that never kills): every buffer must come out identical
    out = []
    for late in (False, True):
        t = Target(lib, 16, 16, samples=samples, depth=True, stencil=True)
        t.shader_varyings(5, flat={4})
        t.d.depth_test, t.d.depth_func, t.d.stencil_test = 1, GL["LEQUAL"], 1
        t.depth[:] = 0xC00000
        f = t.d.stencil_face[0]
        f.func, f.ref, f.value_mask = GL["NOTEQUAL"], 2, 0xFF
        f.sfail, f.dpfail, f.dppass = GL["INCR"], GL["DECR_WRAP"], GL["INCR"]
        t.d.stencil_face[1].func = GL["ALWAYS"]
        t.d.stencil_face[1].dppass = GL["INVERT"]
        if late:
            t.d.discard_reg = 4
        verts = []
        for k in range(6):
            z0, z1 = 0.1 * k, 0.9 - 0.1 * k
            c = (0.1 * k, 1 - 0.1 * k, 0.5, 1, 0)
            tri = [(1 + k, 1, z0), (15, 2 + k, z1), (3, 15 - k, z0)]
            if k % 2:
                tri = tri[::-1]
            verts += [p + (1.0, 1.0) + c for p in tri]
        assert t.draw("tri", verts) == 0
        st = t.stats().stages
        assert bool(st & S["LATE_DEPTH"]) == late and bool(st & S["EARLY_DEPTH"]) == (not late)
        out.append((t.color.copy(), t.depth.copy(), t.stencil.copy()))
    for a, b in zip(*out):
        np.testing.assert_array_equal(a, b)
    assert (out[0][2] != 0).any() and (out[0][0] != 0).any() and (out[0][1] != 0xC00000).any()


def test_depth_mask_and_d24_rounding(lib):
    t = Target(lib, 2, 2, depth=True)
    t.shader_const((1, 1, 1, 1))
    t.d.depth_test, t.d.depth_func, t.d.depth_mask = 1, GL["ALWAYS"], 0
    t.depth[:] = 7
    t.draw("tri", [(0, 0, 0.3), (4, 0, 0.3), (0, 4, 0.3)])
    assert (t.depth == 7).all() and t.color[0, 0, 0, 0] == 255
    t.d.depth_mask = 1
    t.draw("tri", [(0, 0, 0.3), (4, 0, 0.3), (0, 4, 0.3)])
    assert t.depth[0, 0, 0] == int(np.rint(np.float32(0.3) * np.float32(16777215)))
    t.draw("tri", [(0, 0, 1.5), (4, 0, 1.5), (0, 4, 1.5)])   # clamped to 1
    assert t.depth[0, 0, 0] == 0xFFFFFF


def test_no_depth_stage_without_test_or_buffer(lib):
    t = Target(lib, 4, 4, depth=True)
    t.shader_const((1, 1, 1, 1))
    t.depth[:] = 123
    t.tri((0, 0), (8, 0), (0, 8))
    assert (t.depth == 123).all()
    st = t.stats().stages
    assert not st & (S["EARLY_DEPTH"] | S["LATE_DEPTH"] | S["STENCIL"] | S["BLEND"])
    assert st & S["WRITE"] and st & S["FRAGMENT_SHADER"] and not st & S["COLOR_MASK"]
    t2 = Target(lib, 4, 4)            # depth test on but no depth buffer: no stage
    t2.shader_const((1, 1, 1, 1))
    t2.d.depth_test = 1
    t2.tri((0, 0), (8, 0), (0, 8))
    assert not t2.stats().stages & (S["EARLY_DEPTH"] | S["LATE_DEPTH"])


def test_late_depth_with_frag_depth_and_discard(lib):
    t = Target(lib, 4, 2, depth=True)
    t.shader_varyings(6)          # varying 4 = gl_FragDepth, varying 5 = kill flag
    t.d.frag_depth_reg, t.d.discard_reg = 4, 5
    t.d.depth_test, t.d.depth_func = 1, GL["LESS"]
    t.depth[:] = 0xFFFFFF
    kill = float(np.uint32(0xFFFFFFFF).view(np.float32))
    # left square: depth 0.25 from the shader (vertex z 0.9 ignored); right: killed
    t.draw("tri", [(0, 0, 0.9, 1, 1, 1, 1, 1, 1, 0.25, 0), (2, 0, 0.9, 1, 1, 1, 1, 1, 1, 0.25, 0),
                   (0, 2, 0.9, 1, 1, 1, 1, 1, 1, 0.25, 0)])
    t.shader_varyings(6, flat={5})
    t.d.frag_depth_reg, t.d.discard_reg = 4, 5
    t.draw("tri", [(2, 0, 0.1, 1, 1, 1, 1, 1, 1, 0.1, 0), (4, 0, 0.1, 1, 1, 1, 1, 1, 1, 0.1, 0),
                   (2, 2, 0.1, 1, 1, 1, 1, 1, 1, 0.1, kill)])
    assert t.depth[0, 0, 0] == int(np.rint(np.float32(0.25) * np.float32(16777215)))
    assert t.color[0, 0, 0, 0] == 255
    assert t.depth[0, 2, 0] == 0xFFFFFF and t.color[0, 2, 0, 0] == 0
    st = t.stats()
    assert st.stages & S["LATE_DEPTH"] and not st.stages & S["EARLY_DEPTH"]
    assert st.fragments_discarded == 1


def test_depth_only_pass_runs_no_shader(lib):
    t = Target(lib, 4, 4, depth=True)
    t.shader_const((1, 1, 1, 1))
    t.d.depth_test, t.d.color_mask = 1, [0, 0, 0, 0]
    t.depth[:] = 0xFFFFFF
    runs = t.lib.harness_fs_runs
    t.tri((0, 0), (8, 0), (0, 8))
    st = t.stats()
    assert t.lib.harness_fs_runs == runs          # the VM was never called
    assert st.fragments_shaded == 0 and not st.stages & S["FRAGMENT_SHADER"]
    assert st.stages & S["EARLY_DEPTH"] and (t.depth[0, 0] == 0x7FFFFF + 1).all()
    assert (t.color == 0).all()


def test_polygon_offset(lib):
    t = Target(lib, 4, 4, depth=True)
    t.shader_const((1, 1, 1, 1))
    t.d.depth_test, t.d.depth_func = 1, GL["ALWAYS"]
    t.d.polygon_offset_enable, t.d.polygon_offset_factor, t.d.polygon_offset_units = 1, 2.0, 3.0
    # z = 0.25 + x/64: dz/dx = 1/64 per pixel (z0 at x = 0), DZ = 1/64
    t.draw("tri", [(0, 0, 0.25), (64, 0, 1.25), (0, 64, 0.25)])
    z = np.float32(0.25) + np.float32(0.5 / 64) + np.float32(2 / 64 + 3 * 2 / (2 ** 24 - 1))
    assert abs(int(t.depth[0, 0, 0]) - int(np.rint(z * np.float32(16777215)))) <= 1
    assert t.stats().stages & S["POLYGON_OFFSET"]


# ------------------------------------------------------------------ stencil ---------
def _stencil_draw(t, z=0.5):
    t.draw("tri", [(0, 0, z), (8, 0, z), (0, 8, z)])


@pytest.mark.parametrize("func,ref,stored,passes", [
    ("NEVER", 5, 5, 0), ("LESS", 4, 5, 1), ("LESS", 5, 5, 0), ("EQUAL", 5, 5, 1),
    ("LEQUAL", 5, 5, 1), ("LEQUAL", 6, 5, 0), ("GREATER", 6, 5, 1), ("GREATER", 5, 5, 0),
    ("NOTEQUAL", 5, 5, 0), ("NOTEQUAL", 4, 5, 1), ("GEQUAL", 5, 5, 1), ("GEQUAL", 4, 5, 0),
    ("ALWAYS", 0, 5, 1)])
def test_stencil_funcs(lib, func, ref, stored, passes):
    t = Target(lib, 2, 2, stencil=True)
    t.shader_const((1, 1, 1, 1))
    t.stencil[:] = stored
    t.d.stencil_test = 1
    f = t.d.stencil_face[0]
    f.func, f.ref = GL[func], ref
    f.sfail, f.dppass = GL["ZERO"], GL["INCR"]
    _stencil_draw(t)
    assert bool(t.color[0, 0, 0, 0]) == bool(passes)
    assert t.stencil[0, 0, 0] == (stored + 1 if passes else 0)
    assert t.stats().fragments_stencil_failed == (0 if passes else 4)


def test_stencil_value_mask(lib):
    t = Target(lib, 2, 2, stencil=True)
    t.shader_const((1, 1, 1, 1))
    t.stencil[:] = 0xF5
    t.d.stencil_test = 1
    f = t.d.stencil_face[0]
    f.func, f.ref, f.value_mask = GL["EQUAL"], 0x05, 0x0F     # 0x05 == 0xF5 & 0x0F
    _stencil_draw(t)
    assert t.color[0, 0, 0, 0] == 255


@pytest.mark.parametrize("op,old,new", [
    ("KEEP", 7, 7), ("ZERO", 7, 0), ("REPLACE", 7, 0x3C), ("INCR", 7, 8), ("INCR", 255, 255),
    ("DECR", 7, 6), ("DECR", 0, 0), ("INVERT", 0x0F, 0xF0), ("INCR_WRAP", 255, 0),
    ("DECR_WRAP", 0, 255)])
@pytest.mark.parametrize("outcome", ["sfail", "dpfail", "dppass"])
def test_stencil_ops(lib, op, old, new, outcome):
    t = Target(lib, 2, 2, depth=True, stencil=True)
    t.shader_const((1, 1, 1, 1))
    t.stencil[:] = old
    t.depth[:] = 0x800000
    t.d.stencil_test, t.d.depth_test = 1, 1
    f = t.d.stencil_face[0]
    f.ref = 0x3C
    f.func = GL["NEVER" if outcome == "sfail" else "ALWAYS"]
    setattr(f, outcome, GL[op])
    _stencil_draw(t, z=0.9 if outcome == "dpfail" else 0.1)
    assert t.stencil[0, 0, 0] == new
    assert bool(t.color[0, 0, 0, 0]) == (outcome == "dppass")


def test_stencil_write_mask_and_back_face(lib):
    t = Target(lib, 16, 16, stencil=True)
    t.shader_const((1, 1, 1, 1))
    t.d.stencil_test = 1
    front, back = t.d.stencil_face[0], t.d.stencil_face[1]
    front.dppass, front.ref, front.write_mask = GL["REPLACE"], 0xFF, 0x0F
    back.dppass, back.ref, back.write_mask = GL["REPLACE"], 0x77, 0xFF
    t.stencil[:] = 0x80
    t.tri((0, 0), (8, 0), (0, 8))                  # front
    t.tri((16, 16), (16, 8), (8, 16))              # back
    assert t.stencil[1, 1, 0] == 0x8F and t.stencil[14, 14, 0] == 0x77
    assert t.stencil[8, 8, 0] == 0x80


# ------------------------------------------------------------------ blending --------
F32 = np.float32


def unorm8(v):
    v = F32(min(max(float(v), 0.0), 1.0))
    t = F32(v * F32(255 / 256)) + F32(32768.0)
    return int(np.array([t], np.float32).view(np.uint32)[0] & 0xFF)


def mul8(a, b):
    """round(a * b / 255), Blinn's formula (llvmpipe's lp_build_mul_norm)"""
    t = a * b
    return (t + (t >> 8) + 0x80) >> 8


def model_blend(src, dst8, const, eq, sf, df):
    """llvmpipe's unorm8 blend: 8-bit operands, exact products, saturating sums."""
    s = [unorm8(c) for c in src]
    d = [int(c) for c in dst8]
    k = [unorm8(c) for c in const]

    def fac(f, c):
        return {"ZERO": 0, "ONE": 255, "SRC_COLOR": s[c], "ONE_MINUS_SRC_COLOR": 255 - s[c],
                "DST_COLOR": d[c], "ONE_MINUS_DST_COLOR": 255 - d[c], "SRC_ALPHA": s[3],
                "ONE_MINUS_SRC_ALPHA": 255 - s[3], "DST_ALPHA": d[3],
                "ONE_MINUS_DST_ALPHA": 255 - d[3], "CONSTANT_COLOR": k[c],
                "ONE_MINUS_CONSTANT_COLOR": 255 - k[c], "CONSTANT_ALPHA": k[3],
                "ONE_MINUS_CONSTANT_ALPHA": 255 - k[3],
                "SRC_ALPHA_SATURATE": 255 if c == 3 else min(s[3], 255 - d[3])}[f]
    out = []
    for c in range(4):
        a, b = mul8(s[c], fac(sf, c)), mul8(d[c], fac(df, c))
        out.append({"FUNC_ADD": min(a + b, 255), "FUNC_SUBTRACT": max(a - b, 0),
                    "FUNC_REVERSE_SUBTRACT": max(b - a, 0), "MIN": min(s[c], d[c]),
                    "MAX": max(s[c], d[c])}[eq])
    return tuple(out)


FACTORS = ["ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR",
           "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
           "ONE_MINUS_DST_ALPHA", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR",
           "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE"]
SRC = (0.8, 0.4, 1.5, 0.6)           # blue above 1: clamped before blending
DST = (51, 204, 102, 153)
CONST = (0.2, 0.5, 0.7, 0.3)


def _blend_target(lib, eq, sf, df):
    t = Target(lib, 2, 2)
    t.shader_const(SRC)
    t.color[:] = DST
    d = t.d
    d.blend_enable = 1
    d.blend_eq_rgb = d.blend_eq_alpha = GL[eq]
    d.blend_src_rgb = d.blend_src_alpha = GL[sf]
    d.blend_dst_rgb = d.blend_dst_alpha = GL[df]
    d.blend_color = CONST
    t.tri((0, 0), (4, 0), (0, 4))
    return t


@pytest.mark.parametrize("factor", FACTORS)
@pytest.mark.parametrize("side", ["src", "dst"])
def test_blend_factors(lib, factor, side):
    sf, df = (factor, "ONE") if side == "src" else ("ONE", factor)
    t = _blend_target(lib, "FUNC_ADD" if side == "src" else "FUNC_REVERSE_SUBTRACT", sf, df)
    eq = "FUNC_ADD" if side == "src" else "FUNC_REVERSE_SUBTRACT"
    assert tuple(t.color[0, 0, 0]) == model_blend(SRC, DST, CONST, eq, sf, df)
    assert t.stats().stages & S["BLEND"] and t.stats().fragments_blended == 4


@pytest.mark.parametrize("eq,expect", [
    ("FUNC_ADD", (255, 255, 255, 255)), ("FUNC_SUBTRACT", (153, 0, 153, 0)),
    ("FUNC_REVERSE_SUBTRACT", (0, 102, 0, 0)), ("MIN", (51, 102, 102, 153)),
    ("MAX", (204, 204, 255, 153))])
def test_blend_equations(lib, eq, expect):
    t = Target(lib, 2, 2)
    t.shader_const((0.8, 0.4, 1.5, 0.6))
    t.color[:] = DST
    d = t.d
    d.blend_enable = 1
    d.blend_eq_rgb = d.blend_eq_alpha = GL[eq]
    d.blend_src_rgb = d.blend_src_alpha = GL["ONE"]
    d.blend_dst_rgb = d.blend_dst_alpha = GL["ONE"]
    t.tri((0, 0), (4, 0), (0, 4))
    # hand-computed: s = (204, 102, 255, 153) after the clamp and conversion
    assert tuple(t.color[0, 0, 0]) == expect
    assert expect == model_blend((0.8, 0.4, 1.5, 0.6), DST, (0, 0, 0, 0), eq, "ONE", "ONE")


def test_blend_separate_alpha(lib):
    t = Target(lib, 2, 2)
    t.shader_const((1.0, 0.0, 0.0, 0.5))
    t.color[:] = (0, 0, 255, 255)
    d = t.d
    d.blend_enable = 1
    d.blend_src_rgb, d.blend_dst_rgb = GL["SRC_ALPHA"], GL["ONE_MINUS_SRC_ALPHA"]
    d.blend_src_alpha, d.blend_dst_alpha = GL["ZERO"], GL["ZERO"]
    t.tri((0, 0), (4, 0), (0, 4))
    # 255*128/255 = 128 and 255*127/255 = 127: blue keeps 127, not 128 (8-bit blend)
    assert tuple(t.color[0, 0, 0]) == (128, 0, 127, 0)


def test_unorm8_conversion_and_nan(lib):
    t = Target(lib, 2, 2)
    nan = float("nan")
    t.shader_const((0.5, 0.001, nan, -3.0))
    t.tri((0, 0), (4, 0), (0, 4))
    assert tuple(t.color[0, 0, 0]) == (128, 0, 0, 0)
    t.shader_const((0.2, 0.998, 0.0019, 2.0))
    t.tri((0, 0), (4, 0), (0, 4))
    assert tuple(t.color[0, 0, 0]) == (51, 254, 0, 255)


# ------------------------------------------------------------------ scissor, mask ---
def test_scissor(lib):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.d.scissor_enable, t.d.scissor = 1, [3, 5, 4, 2]
    t.tri((0, 0), (32, 0), (0, 32))
    ys, xs = np.nonzero(t.covered())
    assert set(xs) == {3, 4, 5, 6} and set(ys) == {5, 6}
    assert t.stats().fragments_rasterized == 8 and t.stats().stages & S["SCISSOR"]
    t.d.scissor_enable = 0
    t.tri((0, 0), (32, 0), (0, 32))
    assert t.covered().all() and not t.stats().stages & S["SCISSOR"]


def test_viewport_limits_coverage(lib):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.d.viewport = [2, 2, 4, 4]
    t.tri((0, 0), (32, 0), (0, 32))
    assert t.covered().sum() == 16 and t.covered()[2:6, 2:6].all()


def test_color_mask(lib):
    t = Target(lib, 2, 2)
    t.shader_const((1, 1, 1, 1))
    t.color[:] = (10, 20, 30, 40)
    t.d.color_mask = [1, 0, 1, 0]
    t.tri((0, 0), (4, 0), (0, 4))
    assert tuple(t.color[0, 0, 0]) == (255, 20, 255, 40)
    assert t.stats().stages & S["COLOR_MASK"]
    t.d.color_mask = [0, 0, 0, 0]
    t.shader_const((0, 0, 0, 0))
    t.tri((0, 0), (4, 0), (0, 4))
    assert tuple(t.color[0, 0, 0]) == (255, 20, 255, 40)
    assert not t.stats().stages & (S["WRITE"] | S["COLOR_MASK"])
    assert t.stats().samples_written == 0


# ------------------------------------------------------------------ clear, read -----
def _clear(t, color=None, mask=(1, 1, 1, 1), depth=None, stencil=None, wmask=0xFF,
           scissor=None):
    ffi = t.ffi
    c = ffi.new("pgl_clear_args *")
    if color is not None:
        t._surface(c.color[0], t.color, 1)
        c.color_value = color
        c.color_mask = list(mask)
    if depth is not None:
        t._surface(c.depth, t.depth, 2)
        c.depth_value = depth
    if stencil is not None:
        t._surface(c.stencil, t.stencil, 3)
        c.stencil_value, c.stencil_write_mask = stencil, wmask
    if scissor:
        c.scissor_enable, c.scissor = 1, scissor
    t.lib.pgl_clear(c)


def test_clear_scissor_and_masks(lib):
    t = Target(lib, 8, 6, samples=4, depth=True, stencil=True)
    t.color[:] = (1, 2, 3, 4)
    t.stencil[:] = 0xF0
    _clear(t, color=(1.0, 0.5, 0.2, 1.0), mask=(1, 1, 0, 1), depth=0.5, stencil=0x3C,
           wmask=0x0F, scissor=[2, 1, 3, 10])
    inside = np.zeros((6, 8), bool)
    inside[1:6, 2:5] = True
    assert (t.color[inside] == (255, 128, 3, 255)).all()
    assert (t.color[~inside] == (1, 2, 3, 4)).all()
    assert (t.depth[inside] == 0x800000).all() and (t.depth[~inside] == 0).all()
    assert (t.stencil[inside] == 0xFC).all() and (t.stencil[~inside] == 0xF0).all()
    _clear(t, depth=2.0)
    assert (t.depth == 0xFFFFFF).all()


def test_read_rgba8_rows_and_resolve(lib):
    t = Target(lib, 3, 2, samples=4)
    t.color[1, 2] = [(255, 0, 0, 255), (255, 0, 0, 255), (0, 0, 0, 0), (0, 0, 1, 0)]
    out = np.full((2, 16), 7, np.uint8)       # row stride 16 bytes, 12 used
    s = t.ffi.new("pgl_surface *")
    t._surface(s, t.color, 1)
    t.lib.pgl_resolve(s, 1, 0, 2, 2, t.ffi.cast("uint8_t *", t.ffi.from_buffer(out)), 16)
    # bottom row first; (2,1) resolves to the rounded mean (510+2)/4 = 128, (1+2)/4 = 0
    assert tuple(out[1, 4:8]) == (128, 0, 0, 128)
    assert (out[:, 8:] == 7).all() and (out[0, :8] == 0).all()


# ------------------------------------------------------------------ multisampling ---
def test_msaa_half_covered_pixel_and_resolve(lib):
    t = Target(lib, 4, 4, samples=4)
    t.shader_const((1, 1, 1, 1))
    # vertical edge at x = 1.5: pixel 1 has samples at x offsets .375 .875 .125 .625
    t.draw("tri", [(0, 0), (1.5, 0), (1.5, 4), (0, 0), (1.5, 4), (0, 4)])
    px = t.color[2, 1, :, 0]
    assert list(px != 0) == [True, False, True, False]
    assert (t.color[2, 0, :, 0] == 255).all() and (t.color[2, 2, :, 0] == 0).all()
    out = t.read()
    assert tuple(out[2, 1]) == (128, 128, 128, 128)   # (2*255 + 2) // 4
    st = t.stats()
    assert st.stages & S["MULTISAMPLE"]
    assert st.samples_written == 4 * 4 + 2 * 4       # column 0 full, column 1 half


@pytest.mark.parametrize("samples,covered", [
    (2, [1]), (4, [0, 2]), (8, [1, 3, 4, 5]), (16, [1, 2, 4, 8, 10, 11, 12, 15])])
def test_standard_sample_positions(lib, samples, covered):
    # the left half of pixel 0 (x < 0.5): the samples left of the centre; 16x sample 9
    # sits exactly on the (exclusive, right) edge
    t = Target(lib, 2, 2, samples=samples)
    t.shader_const((1, 1, 1, 1))
    t.draw("tri", [(0, 0), (0.5, 0), (0.5, 2), (0, 0), (0.5, 2), (0, 2)])
    got = np.nonzero(t.color[0, 0, :, 0])[0].tolist()
    assert got == covered


def test_msaa_per_sample_depth(lib):
    t = Target(lib, 2, 2, samples=4, depth=True)
    t.shader_const((1, 1, 1, 1))
    t.d.depth_test, t.d.depth_func = 1, GL["ALWAYS"]
    # z = x / 2 over the pixel: each sample gets z at its own position
    t.draw("tri", [(0, 0, 0.0), (2, 0, 1.0), (0, 2, 0.0)])
    z = t.depth[0, 0, :].astype(np.int64)
    expect = [int(np.rint(np.float32(x / 2) * np.float32(16777215)))
              for x in (0.375, 0.875, 0.125, 0.625)]
    assert all(abs(a - b) <= 2 for a, b in zip(z, expect))


def test_sample_coverage_and_alpha_to_coverage(lib):
    t = Target(lib, 2, 2, samples=4)
    t.shader_const((1, 1, 1, 0.5))
    t.d.sample_coverage_enable, t.d.sample_coverage_value = 1, 0.5
    t.tri((0, 0), (4, 0), (0, 4))
    assert list(t.color[0, 0, :, 0] != 0) == [True, True, False, False]
    assert t.stats().stages & S["SAMPLE_COVERAGE"]
    t.color[:] = 0
    t.d.sample_coverage_invert = 1
    t.tri((0, 0), (4, 0), (0, 4))
    assert list(t.color[0, 0, :, 0] != 0) == [False, False, True, True]
    t.color[:] = 0
    t.d.sample_coverage_enable = 0
    t.d.alpha_to_coverage = 1
    t.shader_const((1, 1, 1, 0.75))
    t.tri((0, 0), (4, 0), (0, 4))
    assert list(t.color[0, 0, :, 0] != 0) == [True, True, True, False]
    t.color[:] = 0
    t.shader_const((1, 1, 1, 0.3))      # ceil(0.3 * 4) = 2 samples, as llvmpipe
    t.tri((0, 0), (4, 0), (0, 4))
    assert list(t.color[0, 0, :, 0] != 0) == [True, True, False, False]
    st = t.stats().stages
    assert st & S["ALPHA_TO_COVERAGE"] and not st & S["SAMPLE_COVERAGE"]


def test_single_sample_runs_no_multisample_stages(lib):
    t = Target(lib, 2, 2)
    t.shader_const((1, 1, 1, 0.5))
    t.d.sample_coverage_enable, t.d.sample_coverage_value = 1, 0.0
    t.d.alpha_to_coverage = 1
    t.tri((0, 0), (4, 0), (0, 4))
    assert t.color[0, 0, 0, 0] == 255
    assert not t.stats().stages & (S["MULTISAMPLE"] | S["SAMPLE_COVERAGE"] | S["ALPHA_TO_COVERAGE"])


# ------------------------------------------------------------------ points, lines ---
def _pixels(t):
    ys, xs = np.nonzero(t.covered())
    return sorted(zip(xs.tolist(), ys.tolist()))


def test_points(lib):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.draw("point", [(5.5, 5.5, 0.5, 1, 1), (10.0, 10.0, 0.5, 1, 1)])
    # (10, 10) size 1: left edge x = 9.5 and bottom edge y = 9.5 are inclusive
    assert _pixels(t) == [(5, 5), (9, 9)]
    t.color[:] = 0
    t.draw("point", [(8.0, 8.0, 0.5, 1, 4), (2.3, 13.7, 0.5, 1, 0.1)])   # 4x4; size -> 1
    assert _pixels(t) == sorted([(x, y) for x in range(6, 10) for y in range(6, 10)] + [(2, 13)])


def test_point_coord(lib):
    t = Target(lib)
    t.shader_varyings(0)
    t.d.point_coord_reg = 2
    t._program([(OP_MOV, 8, 2), (OP_MOV, 9, 3), (OP_CONST, 10, 0), (OP_CONST, 11, 0x3F800000)])
    t.draw("point", [(8.0, 8.0, 0.5, 1, 4)])
    # pixel (6, 9) is the upper left: s = 0.5 + (6.5 - 8)/4 = 0.125, t = 0.5 - (9.5-8)/4
    assert tuple(t.color[9, 6, 0]) == (unorm8(0.125), unorm8(0.125), 0, 255)
    assert tuple(t.color[6, 9, 0]) == (unorm8(0.875), unorm8(0.875), 0, 255)


def test_lines_diamond_exit(lib):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.draw("line", [(0.5, 0.5), (4.5, 0.5)])          # centre to centre: 4 pixels
    assert _pixels(t) == [(0, 0), (1, 0), (2, 0), (3, 0)]
    t.color[:] = 0
    t.draw("line", [(4.5, 3.5), (0.5, 3.5)])          # reversed: end pixel dropped
    assert _pixels(t) == [(1, 3), (2, 3), (3, 3), (4, 3)]
    t.color[:] = 0
    t.draw("line", [(2.5, 2.5), (2.5, 9.5)])          # vertical, y-major
    assert _pixels(t) == [(2, y) for y in range(2, 9)]
    t.color[:] = 0
    t.draw("line", [(0.0, 0.0), (8.0, 8.0)])          # diagonal through pixel corners
    assert len(_pixels(t)) == 8
    assert all(x == y for x, y in _pixels(t))


@pytest.mark.parametrize("p0,p1,pixels", [
    # cases where llvmpipe (Mesa 22.3, FBO) differs from the exact diamond-exit rule
    ((25.0, 12.5), (25.0, 11.5), [(24, 11), (24, 12)]),
    ((25.5, 12.5), (25.5, 11.5), []),
    ((25.5, 11.5), (25.5, 12.5), [(25, 11)]),
    ((25.0, 12.5), (25.0, 10.5), [(24, 10), (24, 11), (24, 12)]),
    ((11.5, 25.0), (12.5, 25.0), [(11, 24)]),
    ((12.5, 25.0), (11.5, 25.0), [])])
def test_lines_match_llvmpipe_ties(lib, p0, p1, pixels):
    t = Target(lib, 32, 32)
    t.shader_const((1, 1, 1, 1))
    t.draw("line", [p0, p1])
    assert _pixels(t) == pixels


def test_line_through_row_boundaries_keeps_slope(lib):
    # (0,0)-(47.5,40) crosses y = 8 exactly at column 9's centre: the end is not moved,
    # so the exact tie goes to the row above (the parallelogram's upper edge is left)
    t = Target(lib, 64, 64)
    t.shader_const((1, 1, 1, 1))
    t.draw("line", [(0.0, 0.0), (47.5, 40.0)])
    assert t.covered()[8, 9] and not t.covered()[7, 9]
    assert t.covered().sum() == 47


def test_line_strip_shared_endpoint_no_duplicates(lib):
    t = count_target(lib)
    t.draw("line", [(1.2, 1.7), (9.6, 4.3), (9.6, 4.3), (20.1, 6.9)])
    counts = t.color[:, :, 0, 0]
    assert counts.max() == 1
    cols = np.nonzero(counts)[1]
    assert len(cols) == len(set(cols.tolist()))    # x-major: one fragment per column
    assert sorted(set(cols.tolist())) == list(range(1, 20))


def test_line_interpolation(lib):
    t = Target(lib, 16, 2)
    t.shader_varyings(4)
    t.draw("line", [(0.5, 0.5, 0.5, 1, 1, 0, 0, 0, 1), (8.5, 0.5, 0.5, 1, 1, 1, 0, 0, 1)])
    assert [int(v) for v in t.color[0, :8, 0, 0]] == [unorm8(x / 8) for x in range(8)]


def test_wide_and_multisampled_lines(lib):
    t = Target(lib)
    t.shader_const((1, 1, 1, 1))
    t.d.line_width = 3.0
    t.draw("line", [(2.0, 8.0), (10.0, 8.0)])
    # y in [6.5, 9.5]: the centre 6.5 is on the (inclusive) bottom edge, 9.5 on the top
    assert _pixels(t) == sorted((x, y) for x in range(2, 10) for y in (6, 7, 8))
    m = Target(lib, 8, 4, samples=4)
    m.shader_const((1, 1, 1, 1))
    m.draw("line", [(1.0, 2.0), (7.0, 2.0)])           # 1 wide: y in [1.5, 2.5)
    cov = (m.color[:, :, :, 0] != 0).sum(axis=2)
    assert (cov[2, 1:7] == 2).all() and (cov[1, 1:7] == 2).all()   # samples .625/.875 / .125/.375
    assert cov.sum() == 24


# ------------------------------------------------------------------ robustness ------
def test_shader_error_stops_the_draw(lib):
    t = Target(lib, 4, 4)
    t._program([(9, 8, 0, 0)])                          # FADD: the fake VM fails
    assert t.tri((0, 0), (8, 0), (0, 8)) == 2         # PGL_ERR_LOOP_BUDGET from the VM
    assert (t.color == 0).all()


def test_hostile_coordinates_stay_in_bounds(lib):
    t = count_target(lib, 8, 8)
    big, nan = 3e38, float("nan")
    t.tri((-big, -big), (big, -big), (0, big))        # clamped to the guard range
    assert (t.color[:, :, 0, 0] == 1).all()
    t.tri((nan, 0), (4, nan), (2, 2))
    t.draw("tri", [(0, 0, nan), (8, 0, nan), (0, 8, nan)])
    t.draw("point", [(4.0, 4.0, 0.5, 1, 1e30), (nan, nan, 0.5, 1, nan)])
    t.draw("line", [(-1e30, 3.5), (1e30, 3.5)])
    assert t.color[:, :, 0, 0].max() <= 6 and t.color[3, :, 0, 0].min() >= 3


def test_batches_span_primitives_and_count_lanes(lib):
    t = count_target(lib, 64, 64)
    verts = []
    for i in range(20):       # one draw of 20 tiny one-pixel triangles in 20 quads
        x, y = 3 * i + 0.5, 0.5
        verts += [(x - 0.3, y - 0.3), (x + 0.3, y - 0.3), (x, y + 0.3)]
    runs, lanes = t.lib.harness_fs_runs, t.lib.harness_fs_lanes
    t.draw("tri", verts)
    st = t.stats()
    # the fake shader takes no derivatives: live lanes are packed, no helper runs
    assert st.fragments_shaded == 20 and st.helper_lanes == 0
    assert t.lib.harness_fs_lanes - lanes == 20 and t.lib.harness_fs_runs - runs == 1
    assert t.color[:, :, 0, 0].sum() == 20
