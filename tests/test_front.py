"""The geometry front end (csrc/pgl_draw.c, pgl_fetch.c, pgl_assemble.c, pgl_clip.c) in
isolation: the four files are compiled with gcc, with the project's warning flags, into
a private shared library together with a fake shader VM (MOV and a budgeted JANY only)
and a fake back end that records every primitive it receives.  Python drives it through
cffi in ABI mode and asserts the exact words that reach the back end.

The real pipeline (real VM, real back end) is tested through the WebGL facade.
"""
import math
import os
import re
import shutil
import struct
import subprocess

import numpy as np
import pytest
from cffi import FFI

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSRC = os.path.join(ROOT, "csrc")
SOURCES = ["pgl_draw.c", "pgl_fetch.c", "pgl_assemble.c", "pgl_clip.c"]
CFLAGS = ["-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-ffp-contract=off",
          "-fno-math-errno", "-fno-strict-aliasing"]

GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 0, 1, 2, 3
GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 4, 5, 6
GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_HALF_FLOAT = 0x1404, 0x1405, 0x1406, 0x140B
GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV = 0x8D9F, 0x8368


def _opcode(name):
    """An opcode's number, counted from the pgl_opcode enum in pgl_api.h."""
    with open(os.path.join(CSRC, "pgl_api.h")) as f:
        text = f.read()
    body = text[text.index("PGL_OP_END = 0"):text.index("PGL_OP_COUNT")]
    return re.findall(r"PGL_OP_\w+", re.sub(r"/\*.*?\*/", "", body, flags=re.S)).index(name)


OP_MOV, OP_JANY = _opcode("PGL_OP_MOV"), _opcode("PGL_OP_JANY")   # all the fake VM runs

STAGE_VERTEX_FETCH, STAGE_VERTEX_SHADER, STAGE_PRIMITIVE_RESTART, STAGE_CLIP = 1, 2, 4, 8
OK, ERR_INVALID_PROGRAM, ERR_LOOP_BUDGET, ERR_OUT_OF_MEMORY = 0, 1, 2, 3

FAKE_C = r"""
#include <stdlib.h>
#include <string.h>
#include "pgl_internal.h"

/* ---- fake VM: MOV d a; JANY spends one unit of budget (never jumps); END stops ---- */
int32_t fake_jany_op = 0;
int64_t fake_vm_calls = 0, fake_vm_lanes = 0;

int32_t pgl_vm_validate(const pgl_program *p) { return p->ncode >= 0 ? PGL_OK : PGL_ERR_INVALID_PROGRAM; }

int32_t pgl_vm_run(const pgl_program *p, uint32_t *regs, int32_t nlanes, int64_t *budget)
{
    fake_vm_calls++;
    fake_vm_lanes += nlanes;
    for (int32_t i = 0; i < p->ncode; i++) {
        const uint32_t *in = p->code + (size_t)i * PGL_INSTR_WORDS;
        if (in[0] == PGL_OP_END)
            break;
        if (in[0] == PGL_OP_MOV)
            for (int32_t l = 0; l < nlanes; l++)
                regs[in[1] * PGL_LANES + (uint32_t)l] = regs[in[2] * PGL_LANES + (uint32_t)l];
        if (in[0] == (uint32_t)fake_jany_op) {
            if (*budget <= 0)
                return PGL_ERR_LOOP_BUDGET;
            (*budget)--;
        }
    }
    return PGL_OK;
}

/* ---- fake back end: [kind, vertices (x y z inv_w point_size vary...), flat...] ---- */
struct pgl_backend { int32_t nvary; };
static struct pgl_backend the_backend;
static uint32_t *words;
static int64_t nwords, capw;
int32_t fake_begin_fails = 0, fake_end_status = 0, fake_begins = 0, fake_ends = 0;

static void put(uint32_t w)
{
    if (nwords == capw) {
        capw = capw ? 2 * capw : 4096;
        words = realloc(words, (size_t)capw * sizeof *words);
    }
    words[nwords++] = w;
}

static void putf(float f) { uint32_t u; memcpy(&u, &f, 4); put(u); }

static void put_vertex(const pgl_vertex_out *v, int32_t nvary)
{
    putf(v->x); putf(v->y); putf(v->z); putf(v->inv_w); putf(v->point_size);
    for (int32_t k = 0; k < nvary; k++)
        put(v->vary[k]);
}

static void put_flat(const uint32_t *flat, int32_t nvary)
{
    for (int32_t k = 0; k < nvary; k++)
        put(flat[k]);
}

void fake_reset(void) { nwords = 0; fake_begins = fake_ends = 0; fake_vm_calls = fake_vm_lanes = 0; }
const uint32_t *fake_words(void) { return words; }
int64_t fake_nwords(void) { return nwords; }

pgl_backend *pgl_backend_begin(pgl_draw *d)
{
    fake_begins++;
    the_backend.nvary = d->nvarying;
    return fake_begin_fails ? NULL : &the_backend;
}

void pgl_backend_triangle(pgl_backend *b, const pgl_vertex_out *v0, const pgl_vertex_out *v1,
                          const pgl_vertex_out *v2, const uint32_t *flat)
{
    put(3); put_vertex(v0, b->nvary); put_vertex(v1, b->nvary); put_vertex(v2, b->nvary);
    put_flat(flat, b->nvary);
}

void pgl_backend_line(pgl_backend *b, const pgl_vertex_out *v0, const pgl_vertex_out *v1,
                      const uint32_t *flat)
{
    put(2); put_vertex(v0, b->nvary); put_vertex(v1, b->nvary); put_flat(flat, b->nvary);
}

void pgl_backend_point(pgl_backend *b, const pgl_vertex_out *v) { put(1); put_vertex(v, b->nvary); }

int32_t pgl_backend_end(pgl_backend *b) { (void)b; fake_ends++; return fake_end_status; }
"""

FAKE_CDEF = """
extern int32_t fake_jany_op, fake_begin_fails, fake_end_status, fake_begins, fake_ends;
extern int64_t fake_vm_calls, fake_vm_lanes;
void fake_reset(void);
const uint32_t *fake_words(void);
int64_t fake_nwords(void);
"""


def f32(x):
    return float(np.float32(x))


def fbits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def bitsf(u):
    return struct.unpack("<f", struct.pack("<I", u & 0xFFFFFFFF))[0]


class Harness:
    """Builds a pgl_draw from keyword arguments, runs it, decodes what the back end got."""

    def __init__(self, ffi, lib):
        self.ffi, self.lib = ffi, lib

    def attrib(self, reg, data=b"", type=GL_FLOAT, size=4, stride=None, offset=0,
               normalized=0, integer=0, divisor=0, enabled=1, constant=(0, 0, 0, 0),
               data_size=None):
        return dict(reg=reg, data=bytes(data), type=type, size=size, stride=stride,
                    offset=offset, normalized=normalized, integer=integer, divisor=divisor,
                    enabled=enabled, constant=constant, data_size=data_size)

    def run(self, mode, count, attribs=(), first=0, indices=None, index_size=0,
            indices_size=None, instance_count=1, position_reg=0, point_size_reg=-1,
            vertex_id_reg=-1, instance_id_reg=-1, varying_regs=(), varying_flat=None,
            nregs=32, code=(), viewport=(0, 0, 100, 100), depth_range=(0.0, 1.0),
            loop_budget=1000, rasterizer_discard=0, begin_fails=0, end_status=0):
        ffi, lib = self.ffi, self.lib
        keep = []
        d = ffi.new("pgl_draw *")
        words = [w for ins in code for w in (list(ins) + [0] * 8)[:8]] or [0] * 8
        c = ffi.new("uint32_t[]", words)
        keep.append(c)
        d.vs.code, d.vs.ncode, d.vs.nregs = c, len(code), nregs
        for i in range(16):
            d.attribs[i].reg = -1
        for i, a in enumerate(attribs):
            t = d.attribs[i]
            buf = ffi.new("uint8_t[]", a["data"] or b"\0")
            keep.append(buf)
            t.enabled, t.type, t.size = a["enabled"], a["type"], a["size"]
            t.normalized, t.integer, t.divisor = a["normalized"], a["integer"], a["divisor"]
            t.stride = a["stride"] or 16
            t.offset = a["offset"]
            t.data = buf
            t.data_size = len(a["data"]) if a["data_size"] is None else a["data_size"]
            for k in range(4):
                t.constant[k] = a["constant"][k]
            t.reg = a["reg"]
        d.vertex_id_reg, d.instance_id_reg = vertex_id_reg, instance_id_reg
        d.position_reg, d.point_size_reg = position_reg, point_size_reg
        d.nvarying = len(varying_regs)
        vr = ffi.new("int32_t[]", list(varying_regs) or [0])
        vf = ffi.new("int32_t[]", list(varying_flat or [0] * len(varying_regs)) or [0])
        keep += [vr, vf]
        d.vs_varying_regs, d.fs_varying_regs, d.varying_interp = vr, vr, vf
        d.mode, d.first, d.count, d.instance_count = mode, first, count, instance_count
        d.index_size = index_size
        if indices is not None:
            fmt = {1: "B", 2: "H", 4: "I"}[index_size]
            raw = struct.pack("<%d%s" % (len(indices), fmt), *indices)
            ib = ffi.new("uint8_t[]", raw or b"\0")
            keep.append(ib)
            d.indices = ib
            d.indices_size = len(raw) if indices_size is None else indices_size
        for k in range(4):
            d.viewport[k] = viewport[k]
        d.depth_range[0], d.depth_range[1] = depth_range
        d.loop_budget = loop_budget
        d.rasterizer_discard = rasterizer_discard
        lib.fake_reset()
        lib.fake_jany_op = OP_JANY
        lib.fake_begin_fails, lib.fake_end_status = begin_fails, end_status
        status = lib.pgl_draw_run(d)
        self.stats = d.stats
        self.begins, self.ends = lib.fake_begins, lib.fake_ends
        self.vm_calls = lib.fake_vm_calls
        return status, self.decode(len(varying_regs))

    def decode(self, nvary):
        n = self.lib.fake_nwords()
        w = list(self.ffi.unpack(self.lib.fake_words(), n)) if n else []
        prims, i = [], 0

        def vertex():
            nonlocal i
            v = [bitsf(x) for x in w[i:i + 5]] + [tuple(w[i + 5:i + 5 + nvary])]
            i += 5 + nvary
            return tuple(v)

        while i < n:
            kind = w[i]
            i += 1
            verts = [vertex() for _ in range(kind)]
            flat = None
            if kind > 1:
                flat = tuple(w[i:i + nvary])
                i += nvary
            prims.append((kind, verts, flat))
        return prims


@pytest.fixture(scope="module")
def h(tmp_path_factory):
    gcc = shutil.which("gcc")
    if gcc is None:
        pytest.skip("gcc not available")
    tmp = tmp_path_factory.mktemp("front")
    fake = tmp / "fake.c"
    fake.write_text(FAKE_C)
    so = tmp / "libfront.so"
    cmd = [gcc] + CFLAGS + ["-fPIC", "-shared", "-I", CSRC, "-o", str(so)]
    cmd += [os.path.join(CSRC, s) for s in SOURCES] + [str(fake), "-lm"]
    subprocess.run(cmd, check=True, capture_output=True)
    ffi = FFI()
    with open(os.path.join(CSRC, "pgl_api.h")) as f:
        ffi.cdef(f.read())
    ffi.cdef(FAKE_CDEF)
    return Harness(ffi, ffi.dlopen(str(so)))


# ------------------------------------------------------------------ vertex fetch ----

def fetch(h, type, rows, size=4, normalized=0, integer=0, **kw):
    """Fetches one attribute (register 4) per point and returns the 4 words per vertex."""
    fmt = {GL_BYTE: "b", GL_UNSIGNED_BYTE: "B", GL_SHORT: "h", GL_UNSIGNED_SHORT: "H",
           GL_INT: "i", GL_UNSIGNED_INT: "I", GL_FLOAT: "f", GL_HALF_FLOAT: "H",
           GL_INT_2_10_10_10_REV: "I", GL_UNSIGNED_INT_2_10_10_10_REV: "I"}[type]
    data = b"".join(struct.pack("<%d%s" % (len(r), fmt), *r) for r in rows)
    stride = len(data) // len(rows)
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    a = h.attrib(4, data, type=type, size=size, stride=stride, normalized=normalized,
                 integer=integer, **kw)
    st, prims = h.run(GL_POINTS, len(rows), [pos, a], varying_regs=(4, 5, 6, 7))
    assert st == OK
    return [p[1][0][5] for p in prims]


def floats(ws):
    return [[bitsf(w) for w in v] for v in ws]


def test_fetch_float_and_defaults(h):
    assert floats(fetch(h, GL_FLOAT, [(1.5, -2.0, 3.25, 4.0)])) == [[1.5, -2.0, 3.25, 4.0]]
    assert floats(fetch(h, GL_FLOAT, [(7.0,), (8.0,)], size=1)) == [[7, 0, 0, 1], [8, 0, 0, 1]]
    assert floats(fetch(h, GL_FLOAT, [(7.0, 9.0, 1.0)], size=3)) == [[7, 9, 1, 1]]
    # integer attributes default w to integer 1, not the bits of 1.0
    assert fetch(h, GL_INT, [(-3, 5)], size=2, integer=1) == [(0xFFFFFFFD, 5, 0, 1)]


def test_fetch_unsigned_normalized(h):
    got = floats(fetch(h, GL_UNSIGNED_BYTE, [(0, 1, 128, 255)], normalized=1))
    assert got == [[0.0, f32(1 / 255), f32(128 / 255), 1.0]]
    got = floats(fetch(h, GL_UNSIGNED_SHORT, [(0, 1, 65534, 65535)], normalized=1))
    assert got == [[0.0, f32(1 / 65535), f32(65534 / 65535), 1.0]]
    got = floats(fetch(h, GL_UNSIGNED_INT, [(0, 1, 0x80000000, 0xFFFFFFFF)], normalized=1))
    assert got == [[0.0, f32(1 / 4294967295), f32(2147483648 / 4294967295), 1.0]]


def test_fetch_signed_normalized_es3_rule(h):
    # ES 3.0 eq. 2.2: max(c / (2^(b-1) - 1), -1): both -128 and -127 give -1.0
    got = floats(fetch(h, GL_BYTE, [(-128, -127, 127, 1)], normalized=1))
    assert got == [[-1.0, -1.0, 1.0, f32(1 / 127)]]
    got = floats(fetch(h, GL_SHORT, [(-32768, -32767, 32767, -1)], normalized=1))
    assert got == [[-1.0, -1.0, 1.0, f32(-1 / 32767)]]
    got = floats(fetch(h, GL_INT, [(-2**31, -2**31 + 1, 2**31 - 1, 1000)], normalized=1))
    assert got == [[-1.0, -1.0, 1.0, f32(1000 / (2**31 - 1))]]


def test_fetch_integer_to_float_and_integer_bits(h):
    assert floats(fetch(h, GL_BYTE, [(-5, 127, -128, 0)])) == [[-5, 127, -128, 0]]
    assert floats(fetch(h, GL_UNSIGNED_INT, [(0xFFFFFFFF, 16777217, 3, 0)])) == \
        [[4294967296.0, 16777216.0, 3, 0]]
    assert fetch(h, GL_BYTE, [(-5, 127, -128, 0)], integer=1) == \
        [(0xFFFFFFFB, 127, 0xFFFFFF80, 0)]
    assert fetch(h, GL_UNSIGNED_BYTE, [(250, 0, 1, 255)], integer=1) == [(250, 0, 1, 255)]
    assert fetch(h, GL_SHORT, [(-2, 0x7FFF, -32768, 1)], integer=1) == \
        [(0xFFFFFFFE, 0x7FFF, 0xFFFF8000, 1)]
    assert fetch(h, GL_UNSIGNED_SHORT, [(0xFFFF, 0, 2, 3)], integer=1) == [(0xFFFF, 0, 2, 3)]
    assert fetch(h, GL_UNSIGNED_INT, [(0xDEADBEEF, 1, 2, 3)], integer=1) == \
        [(0xDEADBEEF, 1, 2, 3)]


def test_fetch_half_float_exact(h):
    halves = [0x3C00, 0x0001, 0x03FF, 0x7BFF, 0x7C00, 0xFC00, 0x7E01, 0x8000, 0xC000,
              0x8001, 0x0400, 0x3555]
    got = [w for v in fetch(h, GL_HALF_FLOAT, [halves[i:i + 4] for i in range(0, 12, 4)])
           for w in v]
    want = [fbits(1.0), fbits(2.0**-24), fbits(1023 * 2.0**-24), fbits(65504.0),
            0x7F800000, 0xFF800000, 0x7FC02000, 0x80000000, fbits(-2.0),
            fbits(-2.0**-24), fbits(2.0**-14), fbits(float(np.float16(1 / 3)))]
    assert got == want
    # every finite half converts exactly (numpy's float16 -> float32 is exact)
    allh = np.arange(0, 65536, dtype=np.uint32)
    finite = allh[(allh & 0x7C00) != 0x7C00][::97]
    rows = [tuple(int(x) for x in finite[i:i + 4]) for i in range(0, len(finite) - 3, 4)]
    got = [w for v in fetch(h, GL_HALF_FLOAT, rows) for w in v]
    want = np.array([x for r in rows for x in r], np.uint16).view(np.float16)
    assert got == [int(x) for x in want.astype(np.float32).view(np.uint32)]


def pack_2_10_10_10(x, y, z, w):
    return (x & 0x3FF) | (y & 0x3FF) << 10 | (z & 0x3FF) << 20 | (w & 3) << 30


def test_fetch_packed_2_10_10_10(h):
    s = [(pack_2_10_10_10(-512, 511, -1, -2),), (pack_2_10_10_10(0, -511, 1, 1),)]
    assert floats(fetch(h, GL_INT_2_10_10_10_REV, s)) == [[-512, 511, -1, -2], [0, -511, 1, 1]]
    assert floats(fetch(h, GL_INT_2_10_10_10_REV, s, normalized=1)) == \
        [[-1.0, 1.0, f32(-1 / 511), -1.0], [0.0, -1.0, f32(1 / 511), 1.0]]
    u = [(pack_2_10_10_10(1023, 0, 512, 3),), (pack_2_10_10_10(1, 2, 3, 2),)]
    assert floats(fetch(h, GL_UNSIGNED_INT_2_10_10_10_REV, u)) == [[1023, 0, 512, 3],
                                                                   [1, 2, 3, 2]]
    assert floats(fetch(h, GL_UNSIGNED_INT_2_10_10_10_REV, u, normalized=1)) == \
        [[1.0, 0.0, f32(512 / 1023), 1.0], [f32(1 / 1023), f32(2 / 1023), f32(3 / 1023),
                                            f32(2 / 3)]]


def test_fetch_stride_offset_bounds_constant_divisor(h):
    data = struct.pack("<12f", *range(12))
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    # stride 12, offset 4: vertex i reads floats 3i+1, 3i+2
    a = h.attrib(4, data, size=2, stride=12, offset=4)
    const = h.attrib(8, enabled=0, constant=(1, 2, 3, 4))
    st, prims = h.run(GL_POINTS, 5, [pos, a, const], varying_regs=(4, 5, 6, 7, 8, 11))
    assert st == OK
    got = [p[1][0][5] for p in prims]
    one = fbits(1.0)
    assert got[:3] == [(fbits(1), fbits(2), 0, one, 1, 4), (fbits(4), fbits(5), 0, one, 1, 4),
                       (fbits(7), fbits(8), 0, one, 1, 4)]
    # vertex 3 reads bytes 40..47, the last two floats; vertex 4 would read 52..59: zeros
    assert got[3] == (fbits(10), fbits(11), 0, one, 1, 4)
    assert got[4] == (0, 0, 0, one, 1, 4)
    # a size-4 read past the end yields four zeros (the bytes read as zero)
    a4 = h.attrib(4, data, size=4, stride=16, data_size=40)
    st, prims = h.run(GL_POINTS, 3, [pos, a4], varying_regs=(4, 5, 6, 7))
    assert [p[1][0][5] for p in prims] == [
        tuple(fbits(x) for x in (0, 1, 2, 3)), tuple(fbits(x) for x in (4, 5, 6, 7)),
        (0, 0, 0, 0)]
    # instanced attribute: divisor 2 -> element instance // 2
    inst = h.attrib(4, struct.pack("<3f", 10, 20, 30), size=1, stride=4, divisor=2)
    st, prims = h.run(GL_POINTS, 2, [pos, inst], varying_regs=(4,), instance_count=5,
                      instance_id_reg=9)
    assert st == OK
    assert [bitsf(p[1][0][5][0]) for p in prims] == [10, 10, 10, 10, 20, 20, 20, 20, 30, 30]
    assert h.stats.vertices_shaded == 10 and h.stats.vertices_fetched == 10


def test_fetch_stage_counts(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    st, prims = h.run(GL_POINTS, 3, [pos])
    assert st == OK and len(prims) == 3
    assert h.stats.vertices_fetched == 0 and h.stats.vertices_shaded == 3
    assert h.stats.stages == STAGE_VERTEX_SHADER
    a = h.attrib(0, struct.pack("<12f", *([0, 0, 0, 1] * 3)))
    st, prims = h.run(GL_POINTS, 3, [a])
    assert h.stats.vertices_fetched == 3
    assert h.stats.stages == STAGE_VERTEX_SHADER | STAGE_VERTEX_FETCH


# ------------------------------------------------------------ primitive assembly ----

def ids(h, mode, count, **kw):
    """Runs `mode` with every vertex at the centre; returns per primitive the
    gl_VertexID of each vertex and of the flat (provoking) words."""
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    st, prims = h.run(mode, count, [pos], vertex_id_reg=9, varying_regs=(9,), **kw)
    assert st == OK
    out = []
    for kind, verts, flat in prims:
        vs = tuple(v[5][0] for v in verts)
        if flat is not None:
            assert flat == (vs[-1],)   # provoking vertex = last (ES 3.0 table 2.12)
        out.append(vs)
    return out


def test_assembly_modes_arrays(h):
    assert ids(h, GL_POINTS, 3, first=2) == [(2,), (3,), (4,)]
    assert ids(h, GL_LINES, 5) == [(0, 1), (2, 3)]
    assert ids(h, GL_LINE_STRIP, 4) == [(0, 1), (1, 2), (2, 3)]
    assert ids(h, GL_LINE_LOOP, 4) == [(0, 1), (1, 2), (2, 3), (3, 0)]
    assert ids(h, GL_TRIANGLES, 8) == [(0, 1, 2), (3, 4, 5)]
    assert ids(h, GL_TRIANGLE_STRIP, 6) == [(0, 1, 2), (2, 1, 3), (2, 3, 4), (4, 3, 5)]
    assert ids(h, GL_TRIANGLE_FAN, 5) == [(0, 1, 2), (0, 2, 3), (0, 3, 4)]
    assert h.stats.primitives_assembled == 3 and h.stats.primitives_after_clip == 3


def test_assembly_incomplete_primitives(h):
    assert ids(h, GL_LINES, 1) == []
    assert ids(h, GL_LINE_LOOP, 1) == []
    assert ids(h, GL_LINE_STRIP, 1) == []
    assert ids(h, GL_LINE_LOOP, 2) == [(0, 1), (1, 0)]
    assert ids(h, GL_TRIANGLES, 2) == []
    assert ids(h, GL_TRIANGLE_STRIP, 2) == []
    assert ids(h, GL_TRIANGLE_FAN, 2) == []
    assert h.stats.primitives_assembled == 0


def test_assembly_indexed_and_restart(h):
    got = ids(h, GL_TRIANGLE_STRIP, 8, indices=[10, 11, 12, 13, 0xFFFF, 14, 15, 16],
              index_size=2)
    assert got == [(10, 11, 12), (12, 11, 13), (14, 15, 16)]
    assert h.stats.stages & STAGE_PRIMITIVE_RESTART
    got = ids(h, GL_LINE_LOOP, 7, indices=[0, 1, 2, 255, 3, 4, 5], index_size=1)
    assert got == [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3)]
    got = ids(h, GL_TRIANGLE_FAN, 7, indices=[7, 8, 9, 2**32 - 1, 1, 2, 3], index_size=4)
    assert got == [(7, 8, 9), (1, 2, 3)]
    # restart drops the incomplete triangle before it and starts a new TRIANGLES list
    got = ids(h, GL_TRIANGLES, 7, indices=[1, 2, 0xFF, 3, 4, 5, 6], index_size=1)
    assert got == [(3, 4, 5)]
    # 0xFF is an ordinary index for 2-byte indices
    got = ids(h, GL_LINE_STRIP, 3, indices=[0xFF, 0, 0xFFFF], index_size=2)
    assert got == [(0xFF, 0)]
    assert h.stats.stages & STAGE_PRIMITIVE_RESTART
    got = ids(h, GL_POINTS, 2, indices=[0xFF, 0], index_size=2)
    assert got == [(0xFF,), (0,)] and not h.stats.stages & STAGE_PRIMITIVE_RESTART
    got = ids(h, GL_POINTS, 2, indices=[0xFFFF, 0xFFFF], index_size=2)
    assert got == [] and h.stats.vertices_shaded == 0


def test_index_range_versus_occurrence_shading(h):
    # compact indices: the range [5, 7] is shaded once
    assert ids(h, GL_TRIANGLES, 6, indices=[5, 6, 7, 7, 6, 5], index_size=2) == \
        [(5, 6, 7), (7, 6, 5)]
    assert h.stats.vertices_shaded == 3
    # sparse indices: span 1000001 > 2 * count -> each occurrence shaded
    assert ids(h, GL_TRIANGLES, 3, indices=[0, 1000000, 1], index_size=4) == \
        [(0, 1000000, 1)]
    assert h.stats.vertices_shaded == 3
    # index reads stop at indices_size
    assert ids(h, GL_TRIANGLES, 6, indices=[1, 2, 3, 4, 5, 6], index_size=2,
               indices_size=10) == [(1, 2, 3)]


def test_instances_repeat_assembly(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    st, prims = h.run(GL_LINES, 2, [pos], vertex_id_reg=9, instance_id_reg=10,
                      varying_regs=(9, 10), instance_count=3)
    assert st == OK
    assert [tuple(v[5] for v in p[1]) for p in prims] == [
        ((0, 0), (1, 0)), ((0, 1), (1, 1)), ((0, 2), (1, 2))]
    assert h.stats.primitives_assembled == 3 and h.stats.vertices_shaded == 6


# ---------------------------------------------------------------------- clipping ----

def clip_run(h, mode, verts, vary=None, **kw):
    """Positions (x, y, z, w) per vertex; optional one float varying per vertex."""
    data = struct.pack("<%df" % (4 * len(verts)), *[c for v in verts for c in v])
    attribs = [h.attrib(0, data, stride=16)]
    regs = ()
    if vary is not None:
        attribs.append(h.attrib(4, struct.pack("<%df" % len(vary), *vary), size=1, stride=4))
        regs = (4,)
    return h.run(mode, len(verts), attribs, varying_regs=regs, **kw)


def window_xy(p):
    return [(v[0], v[1]) for v in p[1]]


AXES = {"x": 0, "y": 1, "z": 2}


@pytest.mark.parametrize("axis,sign", [("x", 1), ("x", -1), ("y", 1), ("y", -1),
                                       ("z", 1), ("z", -1)])
def test_triangle_crossing_each_plane(h, axis, sign):
    a = AXES[axis]
    b = 1 if a == 0 else 0            # a second axis spans the triangle
    def vert(u, v):
        p = [0.0, 0.0, 0.0, 1.0]
        p[a], p[b] = u, v
        return p
    tri = [vert(0, 0), vert(2 * sign, 0), vert(0, 1)]
    st, prims = clip_run(h, GL_TRIANGLES, tri, vary=[0.0, 8.0, 4.0])
    assert st == OK
    assert h.stats.primitives_clipped == 1 and h.stats.stages & STAGE_CLIP
    assert h.stats.primitives_after_clip == 2 and len(prims) == 2
    # polygon (0,0) (s,0) (s,0.5) (0,1) fanned around its first vertex, which each
    # triangle lists last (Mesa's order)
    poly = [(0, 0), (sign, 0), (sign, 0.5), (0, 1)]
    want = [[poly[1], poly[2], poly[0]], [poly[2], poly[3], poly[0]]]
    def win(u, v):
        w = [50.0, 50.0, 0.5]
        w[a] = u * (50.0 if a < 2 else 0.5) + w[a]
        w[b] = v * (50.0 if b < 2 else 0.5) + w[b]
        return tuple(w)
    for (kind, verts, flat), tri_want in zip(prims, want):
        assert kind == 3 and flat == (fbits(4.0),)
        assert [tuple(v[:3]) for v in verts] == [win(*p) for p in tri_want]
        assert all(v[3] == 1.0 for v in verts)
    # varyings interpolated with the same t: (s,0) is the midpoint of 0 and 8 -> 4,
    # (s,0.5) the midpoint of 4 (at (0,1)) and 8 -> 6
    assert [bitsf(v[5][0]) for v in prims[0][1]] == [4.0, 6.0, 0.0]
    assert [bitsf(v[5][0]) for v in prims[1][1]] == [6.0, 4.0, 0.0]


def test_inside_fast_path_and_trivial_reject(h):
    st, prims = clip_run(h, GL_TRIANGLES, [(0, 0, 0, 1), (1, 0, 0, 1), (0, 1, 0, 1)])
    assert st == OK and len(prims) == 1
    assert h.stats.primitives_clipped == 0 and not h.stats.stages & STAGE_CLIP
    assert window_xy(prims[0]) == [(50, 50), (100, 50), (50, 100)]
    st, prims = clip_run(h, GL_TRIANGLES, [(2, 0, 0, 1), (3, 0, 0, 1), (2, 1, 0, 1)])
    assert prims == [] and h.stats.primitives_clipped == 1
    assert h.stats.primitives_after_clip == 0


def test_viewport_and_depth_range(h):
    st, prims = clip_run(h, GL_POINTS, [(0.5, -0.5, 0.5, 2.0)], viewport=(10, 20, 200, 100),
                         depth_range=(0.25, 0.75))
    x, y, z, inv_w, ps, _ = prims[0][1][0]
    assert (x, y, z, inv_w, ps) == (135.0, 57.5, 0.5625, 0.5, 1.0)


def random_quads(seed, n):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = [rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-0.9, 0.9), 1.0]
        b = [rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-5, -1.5),
             rng.uniform(0.7, 1.4)]
        c = [rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-0.5, 0.5), 1.0]
        d = [rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-5, 0.5), 1.0]
        out.append([[f32(x) for x in v] for v in (a, b, c, d)])
    return out


def test_shared_edge_bit_identical(h):
    """Triangles (A, B, C) and (B, A, D) share edge AB, walked in opposite directions;
    AB crosses the near plane.  The new vertex on AB must have the same bits in both."""
    for a, b, c, d in random_quads(7, 60):
        st, prims = clip_run(h, GL_TRIANGLES, [a, b, c, b, a, d], vary=[1, 2, 3, 2, 1, 4])
        assert st == OK
        n1 = h.stats.primitives_after_clip
        assert n1 == len(prims) >= 2
        # the canonical rule: from the inside vertex A toward B, t and the lerp in
        # double, rounded to float32, z snapped onto z = -w; then x * (1/w) * 50 + 50
        da, db = a[2] + a[3], b[2] + b[3]
        t = da / (da - db)
        p = [f32(a[k] + t * (b[k] - a[k])) for k in range(4)]
        oow = f32(1 / p[3])
        exact = tuple(f32(f32(f32(p[k] * oow) * 50) + 50) for k in range(2))
        want = (p[0] / p[3] * 50 + 50, p[1] / p[3] * 50 + 50)
        first, second = set(), set()
        for kind, verts, flat in prims:
            side = first if flat == (fbits(3),) else second
            for v in verts:
                if math.isclose(v[0], want[0], abs_tol=1e-3) and \
                        math.isclose(v[1], want[1], abs_tol=1e-3) and v[2] < 1e-6:
                    side.add((v[:5], v[5]))
        assert len(first) == 1 and first == second
        (v, vary), = first
        assert v[:2] == exact and v[3] == oow and vary == (fbits(f32(1 + t)),)


def test_w_never_divided_at_or_below_zero(h):
    tris = [
        [(0, 0, 0, 0), (0.5, 0, 0, 1), (0, 0.5, 0, 1)],           # w = 0 at the origin
        [(0, 0, 0.5, 1), (0.5, 0, 0.5, 1), (0, 0.5, -1, -1)],     # a vertex behind the eye
        [(0, 0, 0, 1e-30), (0.5, 0, 0, 1), (0, 0.5, 0, 1)],       # 1/w would overflow
        [(-1e-39, 1e-39, 0, 1e-39), (0.5, 0, 0, 1), (0, 0.5, 0, 1)],   # denormal w
    ]
    for tri in tris:
        st, prims = clip_run(h, GL_TRIANGLES, tri)
        assert st == OK and prims and h.stats.primitives_clipped == 1
        for _, verts, _ in prims:
            for v in verts:
                assert all(math.isfinite(c) for c in v[:5])
                assert 0 < v[3] <= 2.0**40
                assert 0 <= v[0] <= 100 and 0 <= v[1] <= 100 and 0 <= v[2] <= 1
    # the new vertices made on the guard plane lie exactly on it: 1/w = 2^40
    st, prims = clip_run(h, GL_TRIANGLES, tris[0])
    assert sorted({v[3] for _, verts, _ in prims for v in verts}) == [1.0, 2.0**40]
    # (w = 99.255..., -86.008...: the lerp alone lands 1.6% below the plane)
    w0, w1 = 99.25508880615234, -86.00865936279297
    st, prims = clip_run(h, GL_TRIANGLES, [(0, 0, 0, w0), (0, 0, 0, w0), (0, 0, 0, w1)])
    assert sorted({v[3] for _, verts, _ in prims for v in verts}) == [f32(1 / w0), 2.0**40]
    # every vertex behind the eye: nothing
    st, prims = clip_run(h, GL_TRIANGLES, [(0, 0, 0, -1), (0.1, 0, 0, -1), (0, 0.1, 0, -2)])
    assert prims == []


def test_non_finite_positions_dropped(h):
    nan, inf = float("nan"), float("inf")
    for bad in [(nan, 0, 0, 1), (0, inf, 0, 1), (0, 0, -inf, 1), (0, 0, 0, nan)]:
        st, prims = clip_run(h, GL_TRIANGLE_STRIP,
                             [(0, 0, 0, 1), (1, 0, 0, 1), (0, 1, 0, 1), bad, (1, 1, 0, 1)])
        assert st == OK
        # only the first strip triangle avoids the bad vertex
        assert len(prims) == 1 and h.stats.primitives_clipped == 2
        assert window_xy(prims[0]) == [(50, 50), (100, 50), (50, 100)]
        st, prims = clip_run(h, GL_LINES, [(0, 0, 0, 1), bad])
        assert prims == []
        st, prims = clip_run(h, GL_POINTS, [bad, (0, 0, 0, 1)])
        assert len(prims) == 1


def test_points_clipped_by_position(h):
    pts = [(0, 0, 0, 1), (1, 1, 1, 1), (-1, -1, -1, 1), (1.0001, 0, 0, 1), (0, 0, 2, 1),
           (0, 0, 0, 0), (0, 0, 0, -1), (0.5, 0.5, 0, 2)]
    st, prims = clip_run(h, GL_POINTS, pts)
    assert [tuple(p[1][0][:3]) for p in prims] == [(50, 50, 0.5), (100, 100, 1), (0, 0, 0),
                                                  (62.5, 62.5, 0.5)]
    assert h.stats.primitives_clipped == 4 and h.stats.primitives_after_clip == 4


def test_point_size_passed(h):
    data = struct.pack("<8f", 0, 0, 0, 1, 0, 0, 0, 1)
    sizes = struct.pack("<2f", 7.5, float("nan"))
    st, prims = h.run(GL_POINTS, 2, [h.attrib(0, data), h.attrib(4, sizes, size=1, stride=4)],
                      point_size_reg=4)
    assert [p[1][0][4] for p in prims] == [7.5, 1.0]


def test_line_clipping_canonical(h):
    st, prims = clip_run(h, GL_LINES, [(0, 0, 0, 1), (2, 0, 0, 1)], vary=[0, 8])
    assert window_xy(prims[0]) == [(50, 50), (100, 50)]
    assert [bitsf(v[5][0]) for v in prims[0][1]] == [0.0, 4.0]
    assert prims[0][2] == (fbits(8.0),)   # flat: the provoking (last) original vertex
    assert h.stats.primitives_clipped == 1
    # both ends outside, crossing the volume
    st, prims = clip_run(h, GL_LINES, [(-3, 0.5, 0, 1), (3, -0.5, 0, 1)])
    # y = +-1/6 at the crossings, then float32 steps: y * (1/w) * 50 + 50
    assert window_xy(prims[0]) == [(0, f32(f32(f32(1 / 6) * 50) + 50)),
                                   (100, f32(f32(f32(-1 / 6) * 50) + 50))]
    # missing the volume
    st, prims = clip_run(h, GL_LINES, [(-3, 0, 0, 1), (0, 3, 0, 1)])
    assert prims == [] and h.stats.primitives_clipped == 1
    # the same segment walked both ways gives the same clipped endpoints
    for a, b, _, _ in random_quads(3, 40):
        _, p1 = clip_run(h, GL_LINES, [a, b])
        _, p2 = clip_run(h, GL_LINES, [b, a])
        assert p1[0][1][0][:5] == p2[0][1][1][:5] and p1[0][1][1][:5] == p2[0][1][0][:5]


def test_fuzz_no_nan_reaches_back_end(h):
    rng = np.random.default_rng(1)
    scale = np.array([1e-38, 1e-20, 1e-3, 1, 1e3, 1e20, 3e38])
    vals = rng.uniform(-1, 1, (600, 4)) * rng.choice(scale, (600, 4))
    vals = vals.astype(np.float32)
    vals[::37, 3] = 0.0
    verts = [tuple(float(c) for c in v) for v in vals]
    for mode in (GL_TRIANGLES, GL_LINES, GL_TRIANGLE_FAN):
        st, prims = clip_run(h, mode, verts, vary=list(range(600)))
        assert st == OK
        for _, vs, _ in prims:
            for v in vs:
                assert all(math.isfinite(c) for c in v[:5])
                assert 0 < v[3] <= 2.0**40
                assert 0 <= v[0] <= 100 and 0 <= v[1] <= 100 and 0 <= v[2] <= 1


# --------------------------------------------------------------- draw behaviour ----

def test_empty_draws_touch_nothing(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    for kw in (dict(count=0), dict(count=3, instance_count=0)):
        count = kw.pop("count")
        st, prims = h.run(GL_TRIANGLES, count, [pos], **kw)
        assert st == OK and prims == [] and h.begins == 0 and h.vm_calls == 0
        assert h.stats.vertices_shaded == 0 and h.stats.stages == 0


def test_backend_status_and_failures(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    st, prims = h.run(GL_TRIANGLES, 3, [pos], begin_fails=1)
    assert st == ERR_OUT_OF_MEMORY and h.ends == 0 and h.vm_calls == 0
    st, prims = h.run(GL_TRIANGLES, 3, [pos], end_status=ERR_LOOP_BUDGET)
    assert st == ERR_LOOP_BUDGET and h.begins == 1 and h.ends == 1 and len(prims) == 1


def test_loop_budget_per_batch(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    code = [(OP_JANY, 0, 0, 0)]
    # 200 vertices = 4 batches; each batch gets a fresh budget of 1
    st, prims = h.run(GL_POINTS, 200, [pos], code=code, loop_budget=1)
    assert st == OK and len(prims) == 200 and h.vm_calls == 4
    st, prims = h.run(GL_POINTS, 200, [pos], code=code, loop_budget=0)
    assert st == ERR_LOOP_BUDGET and prims == [] and h.vm_calls == 1 and h.ends == 1


def test_vs_output_registers(h):
    # the fake VM copies: position <- r4..r7, varying word <- r8
    data = struct.pack("<5f", 0.5, 0.25, 0.0, 1.0, 9.0)
    code = [(OP_MOV, 0, 4), (OP_MOV, 1, 5), (OP_MOV, 2, 6), (OP_MOV, 3, 7), (OP_MOV, 12, 8)]
    st, prims = h.run(GL_POINTS, 1, [h.attrib(4, data, size=4, stride=20),
                                     h.attrib(8, data[16:], size=1, stride=20)],
                      code=code, varying_regs=(12,))
    assert st == OK
    assert prims[0][1][0][:4] == (75.0, 62.5, 0.5, 1.0)
    assert prims[0][1][0][5] == (fbits(9.0),)


def test_rasterizer_discard(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    st, prims = h.run(GL_TRIANGLES, 6, [pos], rasterizer_discard=1)
    assert st == OK and prims == [] and h.begins == 0
    assert h.stats.primitives_assembled == 2 and h.stats.vertices_shaded == 6
    assert h.stats.primitives_after_clip == 0


def test_bad_registers_rejected(h):
    pos = h.attrib(0, enabled=0, constant=(0, 0, 0, fbits(1.0)))
    for kw in (dict(position_reg=30), dict(varying_regs=(32,)), dict(vertex_id_reg=-2),
               dict(point_size_reg=99)):
        st, prims = h.run(GL_TRIANGLES, 3, [pos], **kw)
        assert st == ERR_INVALID_PROGRAM and h.begins == 0


def test_degenerate_and_huge_triangles(h):
    cases = [
        [(2, 0, 0, 1)] * 3,                                   # one point, outside
        [(0, 0, 0, 1), (1, 0, 0, 1), (3, 0, 0, 1)],           # collinear, crossing x = w
        [(0, 0, 0, 1), (0, 0, 0, 1), (5, 5, 5, 1)],           # two equal vertices
        [(3e38, 0, 0, 1), (-3e38, 1, 0, 1), (0, -3e38, 3e38, 3e38)],
    ]
    for tri in cases:
        st, prims = clip_run(h, GL_TRIANGLES, tri)
        assert st == OK and h.stats.primitives_clipped == 1
        for _, verts, _ in prims:
            for v in verts:
                assert all(math.isfinite(c) for c in v[:5])
                assert 0 <= v[0] <= 100 and 0 <= v[1] <= 100 and 0 <= v[2] <= 1
    # the huge triangle covers the centre: something is left of it
    assert len(prims) >= 1
