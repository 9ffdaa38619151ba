"""The texture sampler's UNORM8 2D and cube fast paths (csrc/pgl_texture_fast.c) give
bit for bit what its general path (csrc/pgl_texture.c) gives, for any coordinate and
LOD, whatever the batch size or thread count, and read nothing outside the levels.

tests/test_texture_speed_paths.c compares the two paths lane by lane under ASan and
UBSan (built with SSE2 and the cube filter's FMA3 variant, with SSE2 alone,
-DPGL_TEX_NO_FMA, and with the scalar fallback, -DPGL_TEX_NO_SSE2); the drawing
tests compare whole images through WebGL, where a max anisotropy of 1.5 (one sample,
exactly isotropic filtering) sends the same lookups through the general path."""
import os
import shutil
import subprocess

import numpy as np
import pytest

import pygl
from pygl import constants as GL

HERE = os.path.dirname(os.path.abspath(__file__))
CSRC = os.path.join(os.path.dirname(HERE), "csrc")
MAX_ANISOTROPY = 0x84FE      # TEXTURE_MAX_ANISOTROPY_EXT


@pytest.mark.parametrize("defines", [[], ["-DPGL_TEX_NO_FMA"], ["-DPGL_TEX_NO_SSE2"]],
                         ids=["simd", "simd-no-fma", "scalar"])
def test_fast_path_equals_general_path_lane_by_lane(tmp_path, defines):
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    exe = tmp_path / "paths"
    cmd = [cc, "-std=c11", "-O1", "-g", "-fsanitize=address,undefined",
           "-fno-sanitize-recover=all", "-ffp-contract=off", *defines, "-I", CSRC,
           os.path.join(HERE, "test_texture_speed_paths.c"),
           os.path.join(CSRC, "pgl_texture.c"), os.path.join(CSRC, "pgl_texture_fast.c"),
           os.path.join(CSRC, "pgl_vm.c"), "-lm", "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    if build.returncode != 0:
        if "sanitize" in build.stderr or "asan" in build.stderr.lower():
            pytest.skip(f"the compiler has no sanitizers: {build.stderr[:200]}")
        raise AssertionError(build.stderr)
    run = subprocess.run([str(exe), "2000"], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, ASAN_OPTIONS="detect_leaks=1"))
    assert run.returncode == 0, run.stdout + run.stderr
    ok, cases, lanes, fast, cube = run.stdout.split()
    # every case compared, half of them cube maps; most of them on a fast path (the
    # others: a 2D per-lane LOD with different min and mag image filters, llvmpipe's
    # float path)
    assert ok == "ok" and int(cases) == 2000 and int(cube) == 1000
    assert int(lanes) > 50000 and int(fast) > 1500


VS = """#version 300 es
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }"""

# Per 2x2 quad: a hashed base coordinate and scale (2^-10 .. 2^5 texels per pixel:
# every LOD), with the scale per axis; a few quads divide by zero (infinities, NaN) or
# go beyond 1e9.  The LOD mode by `mode`.
FS = """#version 300 es
precision highp float;
uniform sampler2D u_tex;
uniform int mode;
out vec4 o;
float h(vec2 p, float k) { return fract(sin(dot(p, vec2(12.9898, 78.233)) + k) * 43758.5453); }
void main() {
  vec2 p = gl_FragCoord.xy, q = floor(p / 2.0);
  vec2 scale = exp2(vec2(h(q, 4.0), h(q, 5.0)) * 15.0 - 10.0) / vec2(37.0, 23.0);
  vec2 uv = vec2(h(q, 1.0), h(q, 2.0)) * 9.0 - 4.5 + (p - 2.0 * q) * scale;
  float pick = h(q, 0.0);
  if (pick < 0.05) uv = vec2(p.x - 20.0, p.y - 30.0) / 0.0;
  else if (pick < 0.1) uv = uv * 1e9;
  float e = h(p, 3.0) * 12.0 - 4.0;
  if (mode == 0) o = texture(u_tex, uv);
  else if (mode == 1) o = texture(u_tex, uv, e);
  else if (mode == 2) o = textureLod(u_tex, uv, e);
  else o = textureGrad(u_tex, uv, vec2(e * 0.02, 0.01), vec2(0.003, e * 0.01));
}"""

QUAD = np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32)


def quad_context(fs, mode, anisotropy, size):
    """A size x size WebGL 2 context set up to draw a full-screen quad with the fragment
    shader fs (its uniform `mode` set), with anisotropic filtering available when
    `anisotropy` is given."""
    gl = pygl.Canvas(size, size).getContext("webgl2", antialias=False)
    if anisotropy is not None:
        assert gl.getExtension("EXT_texture_filter_anisotropic") is not None
    p = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, VS), (gl.FRAGMENT_SHADER, fs)):
        s = gl.createShader(kind)
        gl.shaderSource(s, src)
        gl.compileShader(s)
        assert gl.getShaderParameter(s, gl.COMPILE_STATUS), gl.getShaderInfoLog(s)
        gl.attachShader(p, s)
    gl.bindAttribLocation(p, 0, "pos")
    gl.linkProgram(p)
    assert gl.getProgramParameter(p, gl.LINK_STATUS), gl.getProgramInfoLog(p)
    gl.useProgram(p)
    gl.uniform1i(gl.getUniformLocation(p, "mode"), mode)
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, QUAD, gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 2, gl.FLOAT, False, 0, 0)
    return gl


def draw_quad(gl, size):
    """Draws the quad and reads the size x size pixels back."""
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)
    out = np.zeros((size, size, 4), np.uint8)
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, out)
    return out


def draw(mode, min_filter, mag_filter, wrap, anisotropy=None, size=64):
    gl = quad_context(FS, mode, anisotropy, size)
    texels = np.random.default_rng(5).integers(0, 256, (23, 37, 4), dtype=np.uint8)
    gl.bindTexture(gl.TEXTURE_2D, gl.createTexture())
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 37, 23, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels)
    gl.generateMipmap(gl.TEXTURE_2D)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min_filter)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, mag_filter)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap[0])
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap[1])
    if anisotropy is not None:
        gl.texParameterf(gl.TEXTURE_2D, MAX_ANISOTROPY, anisotropy)
    return draw_quad(gl, size)


CASES = [(0, GL.LINEAR_MIPMAP_LINEAR, GL.LINEAR, (GL.REPEAT, GL.REPEAT)),
         (0, GL.NEAREST_MIPMAP_LINEAR, GL.NEAREST, (GL.CLAMP_TO_EDGE, GL.REPEAT)),
         (0, GL.LINEAR, GL.NEAREST, (GL.REPEAT, GL.CLAMP_TO_EDGE)),
         (1, GL.LINEAR_MIPMAP_NEAREST, GL.LINEAR, (GL.REPEAT, GL.REPEAT)),
         (2, GL.LINEAR_MIPMAP_LINEAR, GL.LINEAR, (GL.CLAMP_TO_EDGE, GL.CLAMP_TO_EDGE)),
         (3, GL.NEAREST_MIPMAP_NEAREST, GL.NEAREST, (GL.REPEAT, GL.REPEAT))]


@pytest.mark.parametrize("mode,min_filter,mag_filter,wrap", CASES)
def test_fast_path_image_equals_general_path_image(mode, min_filter, mag_filter, wrap):
    fast = draw(mode, min_filter, mag_filter, wrap)
    general = draw(mode, min_filter, mag_filter, wrap, anisotropy=1.5)
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 500   # a busy image
    assert np.array_equal(fast, general)


def test_fast_path_image_does_not_depend_on_the_thread_count(monkeypatch):
    images = []
    for threads in ("1", "2", "3"):
        monkeypatch.setenv("PYGL_THREADS", threads)
        images.append(draw(0, GL.LINEAR_MIPMAP_LINEAR, GL.LINEAR, (GL.REPEAT, GL.REPEAT),
                           size=96))
    assert np.array_equal(images[0], images[1]) and np.array_equal(images[0], images[2])


# Per 2x2 quad: a hashed direction (every face, edges and corners) and a hashed scale
# (magnified to minified past the last level); the LOD mode by `mode`.
CUBE_FS = """#version 300 es
precision highp float;
uniform samplerCube u_tex;
uniform int mode;
out vec4 o;
float h(vec2 p, float k) { return fract(sin(dot(p, vec2(12.9898, 78.233)) + k) * 43758.5453); }
void main() {
  vec2 p = gl_FragCoord.xy, q = floor(p / 2.0);
  vec3 d = vec3(h(q, 1.0), h(q, 2.0), h(q, 3.0)) * 2.0 - 1.0;
  if (h(q, 6.0) < 0.3) d = sign(d) * vec3(1.0, 1.0, 0.999);    // near a corner
  float scale = exp2(h(q, 4.0) * 12.0 - 9.0);
  d += vec3(p - 2.0 * q, 0.0) * scale;
  float e = h(p, 5.0) * 8.0 - 2.0;
  if (mode == 0) o = texture(u_tex, d);
  else if (mode == 1) o = texture(u_tex, d, e);
  else o = textureLod(u_tex, d, e);
}"""


def draw_cube(mode, min_filter, mag_filter, anisotropy=None, size=64):
    gl = quad_context(CUBE_FS, mode, anisotropy, size)
    rng = np.random.default_rng(7)
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, gl.createTexture())
    for face in range(6):
        texels = rng.integers(0, 256, (13, 13, 4), dtype=np.uint8)
        gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.RGBA8, 13, 13, 0, gl.RGBA,
                      gl.UNSIGNED_BYTE, texels)
    gl.generateMipmap(gl.TEXTURE_CUBE_MAP)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, min_filter)
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, mag_filter)
    if anisotropy is not None:
        gl.texParameterf(gl.TEXTURE_CUBE_MAP, MAX_ANISOTROPY, anisotropy)
    return draw_quad(gl, size)


@pytest.mark.parametrize("mode,min_filter,mag_filter", [
    (0, GL.LINEAR_MIPMAP_LINEAR, GL.LINEAR), (0, GL.NEAREST_MIPMAP_NEAREST, GL.LINEAR),
    (1, GL.LINEAR_MIPMAP_NEAREST, GL.NEAREST), (2, GL.NEAREST_MIPMAP_LINEAR, GL.LINEAR)])
def test_cube_fast_path_image_equals_general_path_image(mode, min_filter, mag_filter):
    fast = draw_cube(mode, min_filter, mag_filter)
    general = draw_cube(mode, min_filter, mag_filter, anisotropy=1.5)
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 500   # a busy image
    assert np.array_equal(fast, general)
