"""WebGL2 Samples' "fbo_multisample" idea, ported in the style of the tutorials: the
canvas itself is not antialiased (antialias: false); the scene is drawn into a
4-sample RGBA8 renderbuffer with a 4-sample depth buffer, and blitFramebuffer resolves
it -- averages each pixel's samples -- into the canvas.  The result has smooth edges
that the plain canvas would draw as stairs.

    python examples/msaa_resolve.py -o msaa.png
"""
import math
import sys

import pygl
from pygl import Float32Array

try:
    from webgl1_square import initShaderProgram
except ImportError:  # imported as examples.msaa_resolve
    from examples.webgl1_square import initShaderProgram

vsSource = """#version 300 es
in vec2 a_position;
in vec3 a_color;
uniform float u_angle;
out vec3 v_color;
void main() {
  // rotate the star around the centre of the canvas
  float c = cos(u_angle), s = sin(u_angle);
  gl_Position = vec4(mat2(c, s, -s, c) * a_position, 0.0, 1.0);
  v_color = a_color;
}
"""

fsSource = """#version 300 es
precision highp float;
in vec3 v_color;
out vec4 outColor;
void main() {
  outColor = vec4(v_color, 1.0);
}
"""

SAMPLES = 4


def starVertices(points=7, outer=0.9, inner=0.35):
    """A star as a fan of thin triangles: long, slanted edges alias badly."""
    data = []
    for i in range(points * 2):
        a0 = i * math.pi / points
        a1 = (i + 1) * math.pi / points
        r0, r1 = (outer, inner) if i % 2 == 0 else (inner, outer)
        hue = i / (points * 2)
        color = [0.5 + 0.5 * math.cos(6.283 * (hue + k / 3)) for k in range(3)]
        data += [0, 0] + color            # one colour per triangle: flat facets
        data += [r0 * math.cos(a0), r0 * math.sin(a0)] + color
        data += [r1 * math.cos(a1), r1 * math.sin(a1)] + color
    return data


def createMultisampleFramebuffer(gl, width, height, samples):
    # the color renderbuffer: 4 samples per pixel
    colorRenderbuffer = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, colorRenderbuffer)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA8, width, height)
    # a depth renderbuffer with the same number of samples (ES 3.0 4.4.4: they match)
    depthRenderbuffer = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, depthRenderbuffer)
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24,
                                      width, height)

    framebuffer = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER,
                               colorRenderbuffer)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER,
                               depthRenderbuffer)
    if gl.checkFramebufferStatus(gl.FRAMEBUFFER) != gl.FRAMEBUFFER_COMPLETE:
        raise RuntimeError("the multisampled framebuffer is incomplete")
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    return framebuffer


def main(canvas, angle=0.3, samples=SAMPLES):
    """Draw the star at `angle`; samples=0 makes the framebuffer single-sampled (the
    stairs the multisampling removes)."""
    # antialias: false -- the multisampling is ours, done in the framebuffer below
    gl = canvas.getContext("webgl2", antialias=False)
    program = initShaderProgram(gl, vsSource, fsSource)

    vao = gl.createVertexArray()
    gl.bindVertexArray(vao)
    buffer = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer)
    vertices = starVertices()
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(vertices), gl.STATIC_DRAW)
    positionLoc = gl.getAttribLocation(program, "a_position")
    colorLoc = gl.getAttribLocation(program, "a_color")
    stride = 5 * 4  # two position floats and three color floats per vertex
    gl.enableVertexAttribArray(positionLoc)
    gl.vertexAttribPointer(positionLoc, 2, gl.FLOAT, False, stride, 0)
    gl.enableVertexAttribArray(colorLoc)
    gl.vertexAttribPointer(colorLoc, 3, gl.FLOAT, False, stride, 2 * 4)

    width, height = gl.drawingBufferWidth, gl.drawingBufferHeight
    msaaFramebuffer = createMultisampleFramebuffer(gl, width, height, samples)

    # 1. draw into the multisampled framebuffer
    gl.bindFramebuffer(gl.FRAMEBUFFER, msaaFramebuffer)
    gl.viewport(0, 0, width, height)
    gl.clearColor(0.1, 0.1, 0.1, 1.0)
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
    gl.useProgram(program)
    gl.uniform1f(gl.getUniformLocation(program, "u_angle"), angle)
    gl.drawArrays(gl.TRIANGLES, 0, len(vertices) // 5)

    # 2. resolve: blit the samples into the canvas, averaging each pixel's four
    #    (the rectangles must be the same size: a multisample blit cannot scale)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, msaaFramebuffer)
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, None)
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT,
                       gl.NEAREST)
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, None)


if __name__ == "__main__":
    canvas = pygl.Canvas(640, 480)
    main(canvas)
    canvas.save(sys.argv[sys.argv.index("-o") + 1] if "-o" in sys.argv else "msaa.png")
