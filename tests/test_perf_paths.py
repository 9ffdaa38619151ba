"""The fast paths of the C pipeline give exactly what the plain paths give.

1. Vertex shading on several threads (csrc/pgl_draw.c shade_instance): a draw of at
   least 2 x 2048 vertex records per instance is cut into contiguous chunks of shader
   batches, one per thread.  Rendered with PYGL_THREADS=1, 2 and 4, images and every
   pyglLastDrawStats counter must be identical -- also when the vertex shader's loop
   budget runs out in a middle chunk (the context is lost; the statistics count the
   batches before the first failing one, in vertex order).
2. Packed fragment batches (csrc/pgl_fragment.c): a fragment shader without
   derivatives shades only the live lanes.  The same shader with a dummy dFdx (which
   never changes the color, but makes the draw use 2x2 quads with helper lanes) must
   give identical pixels and statistics, helper_lanes apart: 0 when packed.
"""
import numpy as np
import pytest

import pygl
import pygl.webgl.draw as draw_module
from pygl.demo import make_program
from pygl.typedarrays import Float32Array, Int16Array, Uint8Array, Uint16Array, Uint32Array
from test_threads import Recorder

# --------------------------------------------------------------- vertex threads --

# Every vertex lands in its own place (gl_VertexID picks the cell), runs a loop whose
# trip count depends on the vertex (u_slow: which vertex takes u_trips trips), and
# reads a float, a normalized byte, an integer and an instanced attribute.
VERTEX_VS = """#version 300 es
in vec2 a_offset;
in vec4 a_color;
in ivec2 a_int;
in float a_inst;
uniform int u_slow;
uniform int u_trips;
out vec4 v_color;
flat out ivec2 v_int;
void main() {
  int id = gl_VertexID;
  int trips = id == u_slow ? u_trips : (id & 7);
  float acc = 0.0;
  for (int i = 0; i < trips; i++) acc += 0.125;
  int tri = id / 3;
  vec2 cell = vec2(float(tri % 64), float((tri / 64) % 64)) / 32.0 - 1.0;
  v_color = vec4(a_color.rgb, fract(acc + a_inst));
  v_int = a_int;
  gl_Position = vec4(cell + a_offset / 32.0 + vec2(a_inst * 0.01, 0.0),
                     float(gl_InstanceID) * 0.25, 1.0);
}
"""
VERTEX_FS = """#version 300 es
precision highp float;
in vec4 v_color;
flat in ivec2 v_int;
out vec4 o;
void main() { o = vec4(v_color.rgb, v_color.a) + vec4(float(v_int.x & 3) * 0.1); }
"""
NTRI = 4096            # 12288 vertex records: six chunks' worth with four threads


def vertex_buffers(gl, program, ntri, seed=5):
    rng = np.random.default_rng(seed)
    corner = np.array([[0.1, 0.1], [0.9, 0.2], [0.4, 0.9]])
    offsets = (np.tile(corner, (ntri, 1)) + rng.uniform(-0.05, 0.05, (3 * ntri, 2)))
    specs = (("a_offset", Float32Array(offsets.reshape(-1)), 2, gl.FLOAT, False),
             ("a_color", Uint8Array(rng.integers(0, 256, 12 * ntri)), 4,
              gl.UNSIGNED_BYTE, True),
             ("a_int", Int16Array(rng.integers(-300, 300, 6 * ntri)), 2, gl.SHORT, None),
             ("a_inst", Float32Array([0.0, 0.25, 0.5]), 1, gl.FLOAT, False))
    for name, data, size, gltype, normalized in specs:
        buf = gl.createBuffer()
        gl.bindBuffer(gl.ARRAY_BUFFER, buf)
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW)
        loc = gl.getAttribLocation(program, name)
        gl.enableVertexAttribArray(loc)
        if normalized is None:
            gl.vertexAttribIPointer(loc, size, gltype, 0, 0)
        else:
            gl.vertexAttribPointer(loc, size, gltype, normalized, 0, 0)
        if name == "a_inst":
            gl.vertexAttribDivisor(loc, 1)


def vertex_scene(gl, run, slow=-1, trips=0):
    program = make_program(gl, VERTEX_VS, VERTEX_FS)
    gl.useProgram(program)
    vertex_buffers(gl, program, NTRI)
    gl.uniform1i(gl.getUniformLocation(program, "u_slow"), slow)
    gl.uniform1i(gl.getUniformLocation(program, "u_trips"), trips)
    gl.clearColor(0.0, 0.0, 0.0, 0.0)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    gl.enable(gl.DEPTH_TEST)
    gl.depthFunc(gl.LEQUAL)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    run(gl.drawArrays, gl.TRIANGLES, 0, 3 * NTRI)
    run(gl.drawArraysInstanced, gl.TRIANGLES, 1, 3 * NTRI - 3, 3)
    # compact indices (the index range is shaded once), with restarts ...
    idx = (np.arange(3 * NTRI) ^ 5).astype(np.uint16)   # neighbours, shuffled
    idx[::97] = 0xFFFF
    ebuf = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ebuf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array(idx), gl.STATIC_DRAW)
    run(gl.drawElements, gl.TRIANGLE_STRIP, len(idx), gl.UNSIGNED_SHORT, 0)
    # ... and sparse ones (span > 2 x count: every index occurrence is shaded)
    sparse = np.arange(3 * NTRI - 1, 0, -3, dtype=np.uint32)
    sbuf = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, sbuf)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint32Array(sparse), gl.STATIC_DRAW)
    run(gl.drawElementsInstanced, gl.TRIANGLES, len(sparse), gl.UNSIGNED_INT, 0, 2)


def render(scene, threads, monkeypatch, size=(128, 128), **kw):
    canvas = pygl.Canvas(*size)
    gl = canvas.getContext("webgl2", antialias=False, stencil=True)
    run = Recorder(gl, monkeypatch, threads)
    scene(gl, run, **kw)
    return canvas.to_numpy(), run.stats, gl


def one_draw_scene(gl, run, slow, trips, instances=1, vs=VERTEX_VS):
    program = make_program(gl, vs, VERTEX_FS)
    gl.useProgram(program)
    vertex_buffers(gl, program, NTRI)
    gl.uniform1i(gl.getUniformLocation(program, "u_slow"), slow)
    gl.uniform1i(gl.getUniformLocation(program, "u_trips"), trips)
    run(gl.drawArraysInstanced, gl.TRIANGLES, 0, 3 * NTRI, instances)


def test_vertex_threads_give_the_image_and_stats_of_one(monkeypatch):
    one, stats_one, gl = render(vertex_scene, 1, monkeypatch)
    assert not gl.isContextLost()
    for threads in (2, 4):
        img, stats, _ = render(vertex_scene, threads, monkeypatch)
        assert stats == stats_one
        assert np.array_equal(img, one)
    # the draws were large enough to be cut into chunks, and drew
    assert [s["vertices_shaded"] for s in stats_one] == [12288, 3 * 12285, 12288, 2 * 4096]
    assert all(s["fragments_shaded"] > 100 for s in stats_one)
    assert len(np.unique(one.reshape(-1, 4), axis=0)) > 200


@pytest.mark.parametrize("slow", [3 * 2048 + 70, 12287])
def test_vertex_loop_budget_in_a_later_chunk_is_the_single_thread_failure(slow,
                                                                          monkeypatch):
    """The budget (1000 back edges per batch here) runs out at vertex `slow`: in a
    middle chunk (4 threads: chunks of 3072 records), or in the very last batch."""
    monkeypatch.setattr(draw_module, "LOOP_BUDGET", 1000)
    results = [render(one_draw_scene, t, monkeypatch, slow=slow, trips=5000)
               for t in (1, 2, 4)]
    img1, stats1, gl1 = results[0]
    assert gl1.isContextLost()
    for img, stats, gl in results[1:]:
        assert gl.isContextLost() and stats == stats1 and np.array_equal(img, img1)
    assert stats1[0]["vertices_shaded"] == 64 * (slow // 64)   # the batches before
    assert stats1[0]["primitives_assembled"] == 0
    assert not img1.any()
    # the same draw within the budget draws everything
    img, stats, gl = render(one_draw_scene, 4, monkeypatch, slow=slow, trips=900)
    assert not gl.isContextLost() and stats[0]["vertices_shaded"] == 12288 and img.any()


def test_vertex_loop_budget_first_failure_in_vertex_order_wins(monkeypatch):
    """Instance 0 is drawn; in instance 1 vertices 4200 and 11000 (other chunks) both
    run out of budget: the statistics are those of the failure at 4200."""
    monkeypatch.setattr(draw_module, "LOOP_BUDGET", 1000)
    vs = VERTEX_VS.replace("int trips = id == u_slow",
                           "int trips = (id == u_slow || id == 11000) && gl_InstanceID >= 1")
    assert vs != VERTEX_VS
    results = [render(one_draw_scene, t, monkeypatch, slow=4200, trips=5000, instances=3,
                      vs=vs) for t in (1, 2, 4)]
    img1, stats1, gl1 = results[0]
    assert gl1.isContextLost()
    for img, stats, gl in results[1:]:
        assert gl.isContextLost() and stats == stats1 and np.array_equal(img, img1)
    assert stats1[0]["vertices_shaded"] == 12288 + 64 * (4200 // 64)
    assert stats1[0]["primitives_assembled"] == NTRI      # instance 0 only
    assert img1.any()


# ------------------------------------------------------------ packed fragments --

PACK_VS = """#version 300 es
in vec2 a_position;
in vec4 a_color;
uniform float u_size;
out vec4 v_color;
flat out vec4 v_flat;
centroid out vec2 v_centroid;
void main() {
  v_color = a_color;
  v_flat = a_color.bgra;
  v_centroid = a_position;
  gl_PointSize = u_size;
  gl_Position = vec4(a_position, a_color.x * 2.0 - 1.0, 1.0);
}
"""
# DUMMY is empty, or a derivative that never changes the color.
PACK_FS = """#version 300 es
precision highp float;
in vec4 v_color;
flat in vec4 v_flat;
centroid in vec2 v_centroid;
uniform int u_mode;
uniform sampler2D u_tex;
layout(location = 0) out vec4 o;
layout(location = 1) out vec4 o1;
void main() {
  vec4 c = v_color;
  if (u_mode == 1) c = v_flat;
  else if (u_mode == 2) c = vec4(gl_PointCoord, 0.5, 1.0);
  else if (u_mode == 3) { if (v_color.r > 0.5) discard; }
  else if (u_mode == 4) { c = vec4(fract(gl_FragCoord.xy / 16.0), gl_FragCoord.z, 1.0);
                          gl_FragDepth = v_color.g; }
  else if (u_mode == 5) c = vec4(gl_FrontFacing ? 1.0 : 0.0, v_centroid * 0.5 + 0.5, 0.6);
  else if (u_mode == 6) c = textureLod(u_tex, v_color.xy * 3.0, 0.7);
  else if (u_mode == 7) { float a = 0.0;
                          for (int i = 0; i < int(v_color.b * 9.0); i++) a += 0.1;
                          c = vec4(a, texelFetch(u_tex, ivec2(v_color.xy * 8.0), 0).gb, 1.0); }
  o = c;
  o1 = c.abgr;
  %s
}
"""
DUMMY = "if (dFdx(v_color.r) > 1e30) o1 = vec4(0.5);"


def pack_scene(gl, run, dummy, antialias):
    program = make_program(gl, PACK_VS, PACK_FS % (DUMMY if dummy else ""))
    gl.useProgram(program)
    rng = np.random.default_rng(11)
    n = 300
    pos = (rng.uniform(-1, 1, (n, 1, 2)) + rng.uniform(-0.3, 0.3, (n, 3, 2))).reshape(-1)
    for name, data, size in (("a_position", pos, 2), ("a_color", rng.uniform(0, 1, 12 * n), 4)):
        buf = gl.createBuffer()
        gl.bindBuffer(gl.ARRAY_BUFFER, buf)
        gl.bufferData(gl.ARRAY_BUFFER, Float32Array(data), gl.STATIC_DRAW)
        loc = gl.getAttribLocation(program, name)
        gl.enableVertexAttribArray(loc)
        gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 8, 8, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  Uint8Array(rng.integers(0, 256, 256)))
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    # a second, float color buffer: the float write reads the scattered lanes too
    fbo = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo)
    w, h = gl.drawingBufferWidth, gl.drawingBufferHeight
    samples = 4 if antialias else 0
    for i, fmt in enumerate((gl.RGBA8, gl.RGBA16F)):
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, fmt, w, h)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i,
                                   gl.RENDERBUFFER, rb)
    ds = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, ds)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH24_STENCIL8, w, h)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1])
    mode = gl.getUniformLocation(program, "u_mode")
    gl.clearColor(0.1, 0.2, 0.3, 0.4)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 3, 0xFF)
    gl.stencilOp(gl.KEEP, gl.INCR, gl.INCR_WRAP)
    for m, first, count in ((0, 0, 300), (5, 300, 150), (6, 450, 150), (7, 600, 150)):
        gl.uniform1i(mode, m)
        run(gl.drawArrays, gl.TRIANGLES, first, count)          # early depth + stencil
    gl.stencilFunc(gl.LESS, 1, 0xFF)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA)
    gl.uniform1i(mode, 3)
    run(gl.drawArrays, gl.TRIANGLES, 300, 150)                  # discard: late depth
    gl.disable(gl.STENCIL_TEST)
    gl.colorMask(True, False, True, True)
    gl.uniform1i(mode, 4)
    run(gl.drawArrays, gl.TRIANGLES, 0, 150)                    # gl_FragDepth
    gl.colorMask(True, True, True, True)
    gl.disable(gl.BLEND)
    if antialias:
        gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE)
    gl.uniform1i(mode, 0)
    run(gl.drawArrays, gl.TRIANGLE_STRIP, 100, 200)
    gl.disable(gl.SAMPLE_ALPHA_TO_COVERAGE)
    gl.uniform1f(gl.getUniformLocation(program, "u_size"), 9.0)
    gl.uniform1i(mode, 2)
    run(gl.drawArrays, gl.POINTS, 0, 300)
    gl.uniform1i(mode, 1)
    run(gl.drawArrays, gl.LINES, 0, 300)
    out = []
    for i in range(2):
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + i)
        resolve = gl.createFramebuffer()
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, resolve)
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorage(gl.RENDERBUFFER, (gl.RGBA8, gl.RGBA16F)[i], w, h)
        gl.framebufferRenderbuffer(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
                                   gl.RENDERBUFFER, rb)
        gl.blitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.COLOR_BUFFER_BIT, gl.NEAREST)
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, resolve)
        px = np.zeros((h, w, 4), dtype=np.float32 if i else np.uint8)
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT if i else gl.UNSIGNED_BYTE, px)
        out.append(px)
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fbo)
    return out


def render_pack(dummy, threads, antialias, monkeypatch):
    canvas = pygl.Canvas(96, 80)
    gl = canvas.getContext("webgl2", antialias=False)
    assert gl.getExtension("EXT_color_buffer_float") is not None
    run = Recorder(gl, monkeypatch, threads)
    images = pack_scene(gl, run, dummy, antialias)
    assert gl.getError() == gl.NO_ERROR
    return images, run.stats


@pytest.mark.parametrize("threads", [1, 3])
@pytest.mark.parametrize("antialias", [False, True])
def test_packed_lanes_give_the_pixels_of_quads(antialias, threads, monkeypatch):
    packed, stats_packed = render_pack(False, threads, antialias, monkeypatch)
    quads, stats_quads = render_pack(True, threads, antialias, monkeypatch)
    for a, b in zip(packed, quads):
        assert np.array_equal(a.view(np.uint8), b.view(np.uint8))
    assert len(np.unique(packed[0].reshape(-1, 4), axis=0)) > 100
    for p, q in zip(stats_packed, stats_quads):
        assert p["helper_lanes"] == 0 and q["helper_lanes"] > 0
        assert p["fragments_shaded"] > 0
        p.pop("helper_lanes"), q.pop("helper_lanes")
        assert p == q


LOOKUPS = {  # fragment body -> 1 when the shader takes derivatives (helper lanes run)
    "o = vec4(v.x);": 0,
    "o = vec4(dFdx(v.x));": 1,
    "o = vec4(dFdy(v.x));": 1,
    "o = vec4(fwidth(v.x));": 1,
    "o = texture(u_tex, v);": 1,
    "o = texture(u_tex, v, 0.5);": 1,
    "o = textureLod(u_tex, v, 0.5);": 0,
    "o = textureGrad(u_tex, v, vec2(0.1), vec2(0.0, 0.1));": 0,
    "o = texelFetch(u_tex, ivec2(v * 4.0), 0);": 0,
    "o = vec4(vec2(textureSize(u_tex, 0)), 0.0, 1.0);": 0,
    "o = texture(u_shadow, vec3(v, 0.5)) * vec4(1.0);": 1,
    "o = vec4(textureLod(u_shadow, vec3(v, 0.5), 0.0));": 0,
}


@pytest.mark.parametrize("body", sorted(LOOKUPS))
def test_helper_lanes_only_for_derivatives(body):
    canvas = pygl.Canvas(40, 40)
    gl = canvas.getContext("webgl2", antialias=False)
    fs = ("#version 300 es\nprecision highp float;\nin vec2 v;\nuniform sampler2D u_tex;\n"
          "uniform highp sampler2DShadow u_shadow;\nout vec4 o;\nvoid main() { %s }\n" % body)
    vs = ("#version 300 es\nin vec2 p;\nout vec2 v;\n"
          "void main() { v = p; gl_Position = vec4(p, 0.0, 1.0); }\n")
    program = make_program(gl, vs, fs)
    gl.useProgram(program)
    gl.uniform1i(gl.getUniformLocation(program, "u_shadow"), 1)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array([-0.9, -0.8, 0.85, -0.9, -0.7, 0.9]),
                  gl.STATIC_DRAW)
    loc = gl.getAttribLocation(program, "p")
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    st = gl.pyglLastDrawStats()
    assert st["fragments_shaded"] == st["fragments_rasterized"] > 500
    assert (st["helper_lanes"] > 0) == bool(LOOKUPS[body])
