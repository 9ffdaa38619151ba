"""Benchmarks: the same WebGL program timed on pygl and on moderngl/llvmpipe in one run.

    python -m benchmarks [--frames N] [--size 1024] [--only NAME]

Prints the median milliseconds per frame on each and the pygl/llvmpipe ratio, then the
fixed costs (context creation, a trivial draw, compile+link) and shader execution speed
(ns per fragment and per vertex for a flat, a Phong, a bilinear texture lookup and a
50-iteration-loop shader) and texture lookups per second (nearest, bilinear and
trilinear 2D, a bilinear cube lookup: one lookup per fragment).  The
reference runs through conformance/reference.py (WebGL calls over real GL), so both
sides execute exactly the same calls.  Each frame ends with finish() and a 1-pixel
readPixels so an asynchronous GL driver has really finished.
"""
import argparse
import os
import statistics
import time

import numpy as np

from pygl.demo import TorusScene, make_program
from pygl.typedarrays import Float32Array

FLAT_VS = """#version 300 es
in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
"""
FLAT_FS = """#version 300 es
precision mediump float;
uniform vec4 u_color;
out vec4 outColor;
void main() { outColor = u_color; }
"""
COLOR_VS = """#version 300 es
in vec2 a_position;
in vec3 a_color;
out vec3 v_color;
void main() { v_color = a_color; gl_Position = vec4(a_position, 0.0, 1.0); }
"""
COLOR_FS = """#version 300 es
precision mediump float;
in vec3 v_color;
out vec4 outColor;
void main() { outColor = vec4(v_color, 1.0); }
"""
TUTORIAL_VS = """#version 300 es
in vec4 a_position;
in vec3 a_normal;
uniform mat4 u_matrix;
uniform mat3 u_normalMatrix;
out vec3 v_normal;
void main() {
  gl_Position = u_matrix * a_position;
  v_normal = u_normalMatrix * a_normal;
}
"""
TUTORIAL_FS = """#version 300 es
precision highp float;
in vec3 v_normal;
uniform vec3 u_reverseLightDirection;
uniform vec4 u_color;
out vec4 outColor;
void main() {
  vec3 normal = normalize(v_normal);
  float light = dot(normal, u_reverseLightDirection);
  outColor = u_color;
  outColor.rgb *= max(light, 0.0);
}
"""


def bind_floats(gl, program, name, data, size):
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(data), gl.STATIC_DRAW)
    loc = gl.getAttribLocation(program, name)
    gl.enableVertexAttribArray(loc)
    gl.vertexAttribPointer(loc, size, gl.FLOAT, False, 0, 0)


class FlatQuads:
    """(a) a full-screen flat-colour quad drawn 100 times per frame."""
    name = "flat_quad_x100"

    def __init__(self, gl):
        self.gl = gl
        self.program = make_program(gl, FLAT_VS, FLAT_FS)
        self.vao = gl.createVertexArray()
        gl.bindVertexArray(self.vao)
        bind_floats(gl, self.program, "a_position", [-1, -1, 1, -1, -1, 1, 1, 1], 2)
        self.color = gl.getUniformLocation(self.program, "u_color")

    def draw(self):
        gl = self.gl
        gl.useProgram(self.program)
        gl.bindVertexArray(self.vao)
        for i in range(100):
            gl.uniform4f(self.color, (i % 10) / 10, 0.5, 0.25, 1.0)
            gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


class RandomTriangles:
    """(b) 10,000 small seeded random triangles with a varying colour."""
    name = "random_triangles_10k"

    def __init__(self, gl, seed=1):
        rng = np.random.default_rng(seed)
        centres = rng.uniform(-1, 1, (10000, 1, 2))
        pos = (centres + rng.uniform(-0.03, 0.03, (10000, 3, 2))).reshape(-1)
        self.gl = gl
        self.program = make_program(gl, COLOR_VS, COLOR_FS)
        self.vao = gl.createVertexArray()
        gl.bindVertexArray(self.vao)
        bind_floats(gl, self.program, "a_position", pos, 2)
        bind_floats(gl, self.program, "a_color", rng.uniform(0, 1, 30000 * 3), 3)

    def draw(self):
        self.gl.useProgram(self.program)
        self.gl.bindVertexArray(self.vao)
        self.gl.drawArrays(self.gl.TRIANGLES, 0, 30000)


class Torus:
    """(c) a 20,000-triangle Phong-lit, depth-tested torus."""
    name = "phong_torus_20k"

    def __init__(self, gl):
        self.scene = TorusScene(gl, rings=100, sides=100)

    def draw(self):
        self.scene.draw()


SCENES = [FlatQuads, RandomTriangles, Torus]

# Shader execution speed (issue 4): each fragment shader over every pixel of a full-
# screen quad, each vertex shader over 2^18 points that land outside the clip volume
# (so no fragment runs).  Reported as ns per fragment / per vertex, whole pipeline.
LIGHTING = """
  vec3 n = normalize(v_in);
  vec3 l = normalize(vec3(0.3, 0.5, 0.8) - v_in);
  vec3 r = reflect(-l, n);
  vec3 c = vec3(0.8, 0.4, 0.2) * (0.15 + 0.75 * max(dot(n, l), 0.0))
         + vec3(0.6) * pow(max(dot(r, normalize(-v_in)), 0.0), 32.0);
"""
LOOP50 = """
  vec3 c = vec3(0.0);
  for (int i = 0; i < 50; i++) { c = fract(c * 1.7 + v_in * 0.31 + float(i) * 0.01); }
"""
TEXTURE = "  vec3 c = texture(u_tex, v_in.xy * 0.37 + 0.5).rgb;\n"  # bilinear, 256x256
SHADER_BODIES = {"flat": "  vec3 c = vec3(0.25, 0.5, 0.75);\n", "phong": LIGHTING,
                 "texture": TEXTURE, "loop50": LOOP50}
# Texture lookups (issue 5): name -> (fragment body, 2D minification filter).  The 2D
# texture is 256x256 and mipmapped; "trilinear" scales the coordinates so that at
# 1024x1024 a pixel spans about 2.8 texels (LOD 1.5: two levels blended).
TRILINEAR = "  vec3 c = texture(u_tex, v_in.xy * 5.66 + 0.5).rgb;\n"
CUBE = "  vec3 c = texture(u_cube, vec3(v_in.xy, 1.0)).rgb;\n"
TEXTURE_LOOKUPS = {"nearest": (TEXTURE, 0x2600), "bilinear": (TEXTURE, 0x2601),
                   "trilinear": (TRILINEAR, 0x2703), "cube": (CUBE, 0x2601)}
QUAD_VS = """#version 300 es
in vec2 a_position;
out vec3 v_in;
void main() { v_in = vec3(a_position, 1.5); gl_Position = vec4(a_position, 0.0, 1.0); }
"""
BODY_FS = """#version 300 es
precision highp float;
uniform sampler2D u_tex;
uniform samplerCube u_cube;
in vec3 v_in;
out vec4 outColor;
void main() {
%s  outColor = vec4(c, 1.0);
}
"""
BODY_VS = """#version 300 es
in vec2 a_position;
uniform highp sampler2D u_tex;
out vec3 v_c;
void main() {
  vec3 v_in = vec3(a_position, 1.5);
%s  v_c = c;
  gl_Position = vec4(a_position, 2.0, 1.0);  // z > w: clipped, no fragment runs
}
"""
COPY_FS = """#version 300 es
precision highp float;
in vec3 v_c;
out vec4 outColor;
void main() { outColor = vec4(v_c, 1.0); }
"""
VERTEX_COUNT = 1 << 18


class ShaderRun:
    """One shader over the full screen (fragment) or over VERTEX_COUNT points (vertex),
    with a 256x256 mipmapped RGBA8 texture on unit 0 (minification filter min_filter)
    and a 64x64 RGBA8 cube map on unit 1."""

    def __init__(self, gl, stage, body, min_filter=0x2601):
        self.gl, self.stage = gl, stage
        if stage == "fragment":
            self.program = make_program(gl, QUAD_VS, BODY_FS % body)
            data, self.mode, self.count = [-1, -1, 1, -1, -1, 1, 1, 1], gl.TRIANGLE_STRIP, 4
        else:
            self.program = make_program(gl, BODY_VS % body, COPY_FS)
            rng = np.random.default_rng(2)
            data, self.mode, self.count = rng.uniform(-1, 1, 2 * VERTEX_COUNT), gl.POINTS, VERTEX_COUNT
        self.vao = gl.createVertexArray()
        gl.bindVertexArray(self.vao)
        bind_floats(gl, self.program, "a_position", data, 2)
        rng = np.random.default_rng(3)
        gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 256, 256, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                      rng.integers(0, 256, (256, 256, 4), dtype=np.uint8))
        gl.generateMipmap(gl.TEXTURE_2D)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min_filter)
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER,
                         gl.NEAREST if min_filter == gl.NEAREST else gl.LINEAR)
        gl.activeTexture(gl.TEXTURE1)
        gl.bindTexture(gl.TEXTURE_CUBE_MAP, gl.createTexture())
        for face in range(6):
            gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.RGBA8, 64, 64, 0,
                          gl.RGBA, gl.UNSIGNED_BYTE,
                          rng.integers(0, 256, (64, 64, 4), dtype=np.uint8))
        gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
        gl.activeTexture(gl.TEXTURE0)
        gl.useProgram(self.program)
        gl.uniform1i(gl.getUniformLocation(self.program, "u_cube"), 1)

    def draw(self):
        self.gl.useProgram(self.program)
        self.gl.bindVertexArray(self.vao)
        self.gl.drawArrays(self.mode, 0, self.count)


def shader_speed(canvas_factory, size, frames):
    """ns per fragment and per vertex for each shader body."""
    out = {}
    for stage, work in (("fragment", size * size), ("vertex", VERTEX_COUNT)):
        for name, body in SHADER_BODIES.items():
            ms = frame_ms(canvas_factory, lambda gl: ShaderRun(gl, stage, body), size, frames)
            out[f"{stage}_{name}_ns"] = ms * 1e6 / work
    return out


def texture_speed(canvas_factory, size, frames):
    """Million texture lookups per second (one per fragment, whole pipeline included)."""
    out = {}
    for name, (body, min_filter) in TEXTURE_LOOKUPS.items():
        ms = frame_ms(canvas_factory, lambda gl: ShaderRun(gl, "fragment", body, min_filter),
                      size, frames)
        out[f"lookups_{name}_M_per_s"] = size * size / (ms * 1e3)
    return out


def frame_ms(canvas_factory, scene_cls, size, frames):
    canvas = canvas_factory(size, size)
    gl = canvas.getContext("webgl2", antialias=False)
    scene = scene_cls(gl)
    out = np.zeros(4, dtype=np.uint8)
    times = []
    for i in range(frames + 1):
        t0 = time.perf_counter()
        gl.clearColor(0, 0, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        scene.draw()
        gl.finish()
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out)
        if i:  # the first frame warms caches (and llvmpipe's shader JIT)
            times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def overheads(canvas_factory, repeats=200):
    """Context creation, per-draw overhead of a trivial draw, compile+link cold/warm."""
    t0 = time.perf_counter()
    for _ in range(5):
        gl = canvas_factory(64, 64).getContext("webgl2", antialias=False)
    create = (time.perf_counter() - t0) / 5 * 1e3
    program = make_program(gl, FLAT_VS, FLAT_FS)
    gl.useProgram(program)
    gl.bindVertexArray(gl.createVertexArray())
    bind_floats(gl, program, "a_position", [0, 0, 0.01, 0, 0, 0.01], 2)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.finish()
    t0 = time.perf_counter()
    for _ in range(repeats):
        gl.drawArrays(gl.TRIANGLES, 0, 3)
    gl.finish()
    draw = (time.perf_counter() - t0) / repeats * 1e3
    cold = []
    for i in range(10):  # a new comment makes every source new to any cache
        t0 = time.perf_counter()
        make_program(gl, TUTORIAL_VS + f"// {i} {time.time()}\n", TUTORIAL_FS)
        cold.append((time.perf_counter() - t0) * 1e3)
    t0 = time.perf_counter()
    for _ in range(10):
        make_program(gl, TUTORIAL_VS, TUTORIAL_FS)
    warm = (time.perf_counter() - t0) / 10 * 1e3
    return {"context_create_ms": create, "trivial_draw_ms": draw,
            "compile_link_cold_ms": statistics.median(cold), "compile_link_warm_ms": warm}


def main():
    parser = argparse.ArgumentParser(prog="python -m benchmarks")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--only", default=None, help="run one scene by name")
    args = parser.parse_args()

    import pygl
    from conformance.reference import Canvas as ReferenceCanvas

    lp_threads = os.environ.get("LP_NUM_THREADS", str(os.cpu_count()))
    # pygl/_core.py draw_threads: PYGL_THREADS, else the CPU count capped at 8
    our_threads = os.environ.get("PYGL_THREADS", str(min(os.cpu_count(), 8)))
    print(f"{args.size}x{args.size}, antialias off, median of {args.frames} frames; "
          f"threads: llvmpipe {lp_threads} (LP_NUM_THREADS), pygl {our_threads} (PYGL_THREADS)")
    print(f"{'scene':24s} {'pygl ms':>10s} {'llvmpipe ms':>12s} {'ratio':>7s}")
    for scene in SCENES:
        if args.only and scene.name != args.only:
            continue
        ours = frame_ms(pygl.Canvas, scene, args.size, args.frames)
        ref = frame_ms(ReferenceCanvas, scene, args.size, args.frames)
        print(f"{scene.name:24s} {ours:10.1f} {ref:12.1f} {ours / ref:7.2f}")
    if not args.only:
        for measure in (overheads, lambda f: shader_speed(f, args.size, args.frames),
                        lambda f: texture_speed(f, args.size, args.frames)):
            ours, ref = measure(pygl.Canvas), measure(ReferenceCanvas)
            for key in ours:
                print(f"{key:24s} {ours[key]:10.3f} {ref[key]:12.3f} {ours[key] / ref[key]:7.2f}")


if __name__ == "__main__":
    main()
