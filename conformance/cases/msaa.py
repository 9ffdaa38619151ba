"""The multisampled default framebuffer (antialias: true, the WebGL default): 4 samples
at the standard positions, resolved when read.  Tolerance: an edge pixel may differ
by one sample of four (64/255 of a full-intensity channel, issue 2's "edge pixels
within one sample"); interiors must match exactly (the count of differing pixels is
bounded by the edge length)."""
import numpy as np

from .util import draw_solid, draw_colored, register, quad, program, attribute, f32

_WHY = "MSAA edge pixels may differ by one sample of four (resolve is an average)"
_AA = {"antialias": True}


def _opts(edge_pixels, **extra):
    return dict(attrs={**_AA, **extra}, tol=64, tol_pixels=edge_pixels, why=_WHY)


def _triangles(gl, canvas):
    draw_solid(gl, gl.TRIANGLES, [(-0.93, -0.81), (0.87, -0.42), (-0.12, 0.91),
                                  (0.3, 0.95), (0.97, 0.2), (0.6, 0.9)], [1, 1, 1, 1])


register("msaa_triangle_edges", _triangles, **_opts(40))


def _fan(gl, canvas):
    n = 24
    ang = np.arange(n + 1) * 2 * np.pi / n
    ring = np.stack([0.9 * np.cos(ang), 0.9 * np.sin(ang)], -1)
    pts = [p for k in range(n) for p in ((0.0, 0.0), ring[k], ring[k + 1])]
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ONE, gl.ONE)
    draw_solid(gl, gl.TRIANGLES, pts, [0.25, 0.5, 1.0, 1.0])


# shared edges inside the fan must not show: each sample covered exactly once
register("msaa_fan_shared_edges_additive", _fan, **_opts(120))


def _thin(gl, canvas):
    draw_solid(gl, gl.TRIANGLES, [(-0.9, -0.8), (0.9, 0.7), (0.9, 0.72),
                                  (-0.9, 0.8), (-0.88, -0.8), (-0.85, 0.8)], [1, 0.5, 0, 1])


register("msaa_slivers", _thin, **_opts(90))


def _on_centres(gl, canvas):
    # axis-aligned edges exactly on pixel boundaries and centres
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-0.5, -0.5, 0.5, 0.5), [0, 1, 0, 1])
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(0.53125, -0.96875, 0.96875, 0.96875), [1, 0, 0, 1])


register("msaa_axis_aligned_edges", _on_centres, **_opts(0))


def _depth(gl, canvas):
    # per-sample depth: two interpenetrating triangles
    gl.enable(gl.DEPTH_TEST)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1, -0.8, 1), (1, -1, 0.7, 1), (0, 1, 0.05, 1)],
               [1, 1, 0, 1])
    draw_solid(gl, gl.TRIANGLES, [(-1, 0.9, 0.6, 1), (-0.9, -1, 0.3, 1),
                                  (1, 0.2, -0.65, 1)], [0, 0.5, 1, 1])


register("msaa_depth_intersection", _depth, **_opts(70, depth=True))


def _clear_and_scissor(gl, canvas):
    gl.clearColor(0.2, 0.4, 0.6, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(5, 5, 17, 11)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -0.6), (-0.3, 1)], [1, 1, 1, 1])


register("msaa_clear_and_scissored_draw", _clear_and_scissor, **_opts(30))


def _varying(gl, canvas):
    draw_colored(gl, gl.TRIANGLES, [(-0.9, -0.9), (0.9, -0.6), (0.1, 0.9)],
                 [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)])


register("msaa_varying_colors", _varying,
         attrs=_AA, tol=64, tol_pixels=40,
         why=_WHY + "; interior colors interpolated at the pixel centre within 1/255")


def _points_lines(gl, canvas):
    pts = [(-0.7, -0.7), (0.31, -0.62), (0.55, 0.4), (-0.4, 0.66)]
    draw_solid(gl, gl.POINTS, pts, [1, 1, 0, 1], point_size=4.0)
    draw_solid(gl, gl.LINE_LOOP, pts, [0, 1, 1, 1])


register("msaa_points_and_lines", _points_lines, **_opts(120))


def _sample_coverage(gl, canvas):
    # sampleCoverage(0.5): a coverage mask of 2 of 4 samples (ES 3.0 4.1.3); which
    # two is implementation-defined, the resolved intensity is not
    gl.enable(gl.SAMPLE_COVERAGE)
    gl.sampleCoverage(0.5, False)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0, 1), [1, 1, 1, 1])
    gl.sampleCoverage(0.5, True)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(0, -1, 1, 1), [1, 0, 0, 1])


register("msaa_sample_coverage", _sample_coverage, **_opts(0))


def _alpha_to_coverage(gl, canvas):
    gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE)
    prog = program(gl, """#version 300 es
in vec2 a_pos; void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }""", """#version 300 es
precision highp float; out vec4 o;
void main() { o = vec4(1.0, 1.0, 1.0, floor(gl_FragCoord.x / 8.0) / 4.0 + 0.125); }""")
    attribute(gl, prog, "a_pos", f32([-1, -1, 1, -1, -1, 1, 1, 1]), 2)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


register("msaa_alpha_to_coverage", _alpha_to_coverage,
         attrs=_AA, tol=64, tol_pixels=1024,
         why="MSAA: alpha-to-coverage masks are implementation-defined (ES 3.0 4.1.3): the "
             "resolved value may differ by one sample")


# -- multisampled framebuffer objects (issue 6) ------------------------------------------
# A 4-sample RGBA8 renderbuffer drawn, resolved by blitFramebuffer into a single-sample
# texture, and read back.  Tolerance: "within one sample on edges", a 1/4 step (64 of
# 255) per channel on edge pixels only (tol_pixels bounds them by the edge length);
# interiors exact.

_FBO_WHY = ("MSAA edge pixels within one sample of four (a 1/4 step, 64/255, per "
            "channel); interiors exact")


def _msaa_fbo(draw, size=32):
    def fn(gl, canvas):
        ms = gl.createFramebuffer()
        gl.bindFramebuffer(gl.FRAMEBUFFER, ms)
        rb = gl.createRenderbuffer()
        gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 4, gl.RGBA8, size, size)
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
        gl.viewport(0, 0, size, size)
        gl.clearColor(0, 0, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT)
        draw(gl)
        # resolve into the (single-sample) canvas and read it there
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, ms)
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
        gl.blitFramebuffer(0, 0, size, size, 0, 0, size, size, gl.COLOR_BUFFER_BIT,
                           gl.NEAREST)
        return np.array([gl.getError()], np.int64)
    return fn


def _edge_triangle(gl):
    draw_solid(gl, gl.TRIANGLES, [(-0.93, -0.81), (0.87, -0.42), (-0.12, 0.91)], [1, 1, 1, 1])


register("msaa_fbo_edge_coverage_resolved", _msaa_fbo(_edge_triangle),
         attrs={"antialias": False}, tol=64, tol_pixels=40, why=_FBO_WHY)


def _coverage_steps(gl):
    # SAMPLE_COVERAGE 0.25 / 0.5 / 0.75 / 1.0 in four bands: 1, 2, 3, 4 of 4 samples
    # (ES 3.0 4.1.3: which samples is implementation-defined, how many is not)
    gl.enable(gl.SAMPLE_COVERAGE)
    for k in range(4):
        gl.sampleCoverage((k + 1) / 4.0, False)
        draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1 + k * 0.5, -1, -0.5 + k * 0.5, 1),
                   [1, 1, 1, 1])


register("msaa_fbo_sample_coverage_counts", _msaa_fbo(_coverage_steps),
         attrs={"antialias": False})


def _coverage_invert(gl):
    # a mask and its inverse cover every sample exactly once: white + red halves
    gl.enable(gl.SAMPLE_COVERAGE)
    gl.sampleCoverage(0.5, False)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [1, 1, 1, 1])
    gl.sampleCoverage(0.5, True)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [1, 0, 0, 1])
    # the inverse of a 1-sample mask: 3 samples blue, leaving one of the first draw's;
    # that it is a white one assumes nested masks (the 1-sample mask inside the
    # 2-sample one), which ES 3.0 4.1.3 does not require but llvmpipe and GPUs do
    gl.sampleCoverage(0.25, True)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 0, 0), [0, 0, 1, 1])


register("msaa_fbo_sample_coverage_invert", _msaa_fbo(_coverage_invert),
         attrs={"antialias": False})


def _alpha_coverage(gl):
    # alpha-to-coverage in eight alpha bands; pygl copies llvmpipe's alpha -> mask
    # mapping (documented in pygl), so the resolved values must match exactly
    gl.enable(gl.SAMPLE_ALPHA_TO_COVERAGE)
    prog = program(gl, """#version 300 es
in vec2 a_pos; void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }""", """#version 300 es
precision highp float; out vec4 o;
void main() {
    float band = floor(gl_FragCoord.x / 4.0);
    o = vec4(1.0, 0.5, 0.25, band / 7.0 + (gl_FragCoord.y < 16.0 ? 0.0 : 0.06));
}""")
    attribute(gl, prog, "a_pos", f32([-1, -1, 1, -1, -1, 1, 1, 1]), 2)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)


register("msaa_fbo_alpha_to_coverage", _msaa_fbo(_alpha_coverage),
         attrs={"antialias": False})


def _centroid(centroid):
    qualifier = "centroid " if centroid else ""

    def draw(gl):
        # v = (x - 2.25) / 18 in window x: 0 at the left tip, 1 on the vertical right
        # edge at x = 20.25.  Pixel column 20 has one covered sample (x = 20.125 of the
        # standard 4-sample pattern) and its centre (20.5) outside, where v
        # extrapolates to 1.0139: red above the threshold 1.0035 (x = 20.31, far from
        # every centre and sample).  With centroid, v is taken at the covered sample
        # (0.9931): never red (ES 3.0 3.6.1, GLSL ES 3.00 4.3.9).
        prog = program(gl, f"""#version 300 es
in vec2 a_pos;
in float a_v;
{qualifier}out float v;
void main() {{ v = a_v; gl_Position = vec4(a_pos, 0.0, 1.0); }}""", f"""#version 300 es
precision highp float;
{qualifier}in float v;
out vec4 o;
void main() {{ o = v > 1.0035 ? vec4(1.0, 0.0, 0.0, 1.0) : vec4(0.0, v, 1.0 - v, 1.0); }}""")
        x = lambda wx: wx / 16.0 - 1.0                  # window x -> NDC (32 wide)
        attribute(gl, prog, "a_pos", f32([x(20.25), -1.125, x(20.25), 1.125, x(2.25), 0.0]), 2)
        attribute(gl, prog, "a_v", f32([1.0, 1.0, 0.0]), 1)
        gl.drawArrays(gl.TRIANGLES, 0, 3)
    return draw


_CENTROID_WHY = ("v interpolated within 1/255 of each other (at the same points: the "
                 "covered sample or the centre), 2/255 after the 4-sample average")
register("msaa_fbo_centroid_varying", _msaa_fbo(_centroid(True)),
         attrs={"antialias": False}, tol=2, why=_CENTROID_WHY)
register("msaa_fbo_center_varying_extrapolates", _msaa_fbo(_centroid(False)),
         attrs={"antialias": False}, tol=2, why=_CENTROID_WHY)


def _depth_stencil_msaa(gl):
    # per-sample depth and stencil in a 4-sample DEPTH24_STENCIL8 renderbuffer
    ds = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, ds)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, 4, gl.DEPTH24_STENCIL8, 32, 32)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT,
                               gl.RENDERBUFFER, ds)
    gl.clear(gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT)
    gl.enable(gl.DEPTH_TEST)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1, -0.8, 1), (1, -1, 0.7, 1), (0, 1, 0.05, 1)],
               [1, 1, 0, 1])
    draw_solid(gl, gl.TRIANGLES, [(-1, 0.9, 0.6, 1), (-0.9, -1, 0.3, 1),
                                  (1, 0.2, -0.65, 1)], [0, 0.5, 1, 1])
    gl.disable(gl.DEPTH_TEST)
    gl.stencilFunc(gl.EQUAL, 2, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [1, 0, 1, 1])
    gl.disable(gl.STENCIL_TEST)


register("msaa_fbo_depth_stencil_per_sample", _msaa_fbo(_depth_stencil_msaa),
         attrs={"antialias": False}, tol=64, tol_pixels=90, why=_FBO_WHY)
