"""WebGL2 Fundamentals' "Render to Texture", ported line by line: a spinning cube is
drawn into a 256x256 texture through a framebuffer, and that texture is then used on a
second spinning cube drawn to the canvas.  The tutorial's cube vertices and texture
coordinates are MDN's (shared with textured_cube.py); its shaders are GLSL ES 3.00.

    python examples/render_to_texture.py -o rtt.png [--frames N]
"""
import math
import sys

import pygl
from pygl import Uint8Array

try:
    from glmatrix import mat4
    from rotating_cube import initIndexBuffer, initPositionBuffer
    from textured_cube import initTextureBuffer
    from webgl1_square import initShaderProgram
except ImportError:  # imported as examples.render_to_texture
    from examples.glmatrix import mat4
    from examples.rotating_cube import initIndexBuffer, initPositionBuffer
    from examples.textured_cube import initTextureBuffer
    from examples.webgl1_square import initShaderProgram

vertexShaderSource = """#version 300 es
in vec4 a_position;
in vec2 a_texcoord;

uniform mat4 u_matrix;

out vec2 v_texcoord;

void main() {
  // Multiply the position by the matrix.
  gl_Position = u_matrix * a_position;
  // Pass the texcoord to the fragment shader.
  v_texcoord = a_texcoord;
}
"""

fragmentShaderSource = """#version 300 es
precision highp float;

in vec2 v_texcoord;
uniform sampler2D u_texture;
out vec4 outColor;

void main() {
  outColor = texture(u_texture, v_texcoord);
}
"""

targetTextureWidth = 256
targetTextureHeight = 256


def createCheckerTexture(gl):
    """The tutorial's 3x2 LUMINANCE texture, as RGBA (WebGL 2's R8 would do too)."""
    texture = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, texture)
    data = []
    for v in (128, 64, 128, 0, 192, 0):
        data += [v, v, v, 255]
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 3, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  Uint8Array(data))
    # set the filtering so we don't need mips and it's not filtered
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    return texture


def createRenderTarget(gl):
    # create to render to
    targetTexture = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, targetTexture)
    # define size and format of level 0 (no data: the framebuffer will write it)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, targetTextureWidth, targetTextureHeight, 0,
                  gl.RGBA, gl.UNSIGNED_BYTE, None)
    # set the filtering so we don't need mips
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)

    # Create and bind the framebuffer
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    # attach the texture as the first color attachment
    attachmentPoint = gl.COLOR_ATTACHMENT0
    gl.framebufferTexture2D(gl.FRAMEBUFFER, attachmentPoint, gl.TEXTURE_2D, targetTexture, 0)

    # create a depth renderbuffer of the same size and attach it
    depthBuffer = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, depthBuffer)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, targetTextureWidth,
                           targetTextureHeight)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER,
                               depthBuffer)
    return fb, targetTexture


def drawCube(gl, program, vao, aspect, rotation):
    """One cube: the tutorial's drawCube(aspect)."""
    gl.useProgram(program["program"])
    gl.bindVertexArray(vao)

    projectionMatrix = mat4.create()
    mat4.perspective(projectionMatrix, 60 * math.pi / 180, aspect, 1, 2000)
    # the camera 4 units back looking at the origin (MDN's cube is 2 units wide)
    viewMatrix = mat4.create()
    mat4.lookAt(viewMatrix, [0, 0, 4], [0, 0, 0], [0, 1, 0])
    matrix = mat4.create()
    mat4.multiply(matrix, projectionMatrix, viewMatrix)
    mat4.rotate(matrix, matrix, rotation[0], [1, 0, 0])
    mat4.rotate(matrix, matrix, rotation[1], [0, 1, 0])

    gl.uniformMatrix4fv(program["u_matrix"], False, matrix)
    # Tell the shader to use texture unit 0 for u_texture
    gl.uniform1i(program["u_texture"], 0)
    gl.drawElements(gl.TRIANGLES, 36, gl.UNSIGNED_SHORT, 0)


def main(canvas, frames=60, deltaTime=1 / 60):
    gl = canvas.getContext("webgl2")
    shaderProgram = initShaderProgram(gl, vertexShaderSource, fragmentShaderSource)
    program = {
        "program": shaderProgram,
        "u_matrix": gl.getUniformLocation(shaderProgram, "u_matrix"),
        "u_texture": gl.getUniformLocation(shaderProgram, "u_texture"),
    }

    # a vertex array with the cube's positions, texture coordinates and indices
    vao = gl.createVertexArray()
    gl.bindVertexArray(vao)
    initPositionBuffer(gl)
    positionLoc = gl.getAttribLocation(shaderProgram, "a_position")
    gl.enableVertexAttribArray(positionLoc)
    gl.vertexAttribPointer(positionLoc, 3, gl.FLOAT, False, 0, 0)
    initTextureBuffer(gl)
    texcoordLoc = gl.getAttribLocation(shaderProgram, "a_texcoord")
    gl.enableVertexAttribArray(texcoordLoc)
    gl.vertexAttribPointer(texcoordLoc, 2, gl.FLOAT, True, 0, 0)
    initIndexBuffer(gl)

    texture = createCheckerTexture(gl)
    fb, targetTexture = createRenderTarget(gl)

    modelXRotationRadians = 0.0
    modelYRotationRadians = 0.0
    for _ in range(frames):                     # requestAnimationFrame(drawScene)
        # Animate the rotation
        modelYRotationRadians += -0.7 * deltaTime
        modelXRotationRadians += -0.4 * deltaTime
        rotation = (modelXRotationRadians, modelYRotationRadians)

        gl.enable(gl.CULL_FACE)
        gl.enable(gl.DEPTH_TEST)

        # render to our targetTexture by binding the framebuffer
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
        # render cube with our 3x2 texture
        gl.bindTexture(gl.TEXTURE_2D, texture)
        # Tell WebGL how to convert from clip space to pixels
        gl.viewport(0, 0, targetTextureWidth, targetTextureHeight)
        # Clear the attachment(s).
        gl.clearColor(0, 0, 1, 1)  # clear to blue
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        drawCube(gl, program, vao, targetTextureWidth / targetTextureHeight, rotation)

        # render to the canvas
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        # render the cube with the texture we just rendered to
        gl.bindTexture(gl.TEXTURE_2D, targetTexture)
        gl.viewport(0, 0, gl.canvas.width, gl.canvas.height)
        gl.clearColor(1, 1, 1, 1)  # clear to white
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        drawCube(gl, program, vao, gl.canvas.clientWidth / gl.canvas.clientHeight, rotation)


if __name__ == "__main__":
    frames = int(sys.argv[sys.argv.index("--frames") + 1]) if "--frames" in sys.argv else 60
    canvas = pygl.Canvas(640, 480)
    main(canvas, frames)
    canvas.save(sys.argv[sys.argv.index("-o") + 1] if "-o" in sys.argv else "rtt_frame.png")
