"""WebGL2 Fundamentals' "Shadows", ported line by line in its simplest form: the scene
(a cube floating over a ground plane) is first drawn from the light into a depth
texture, then from the camera with a sampler2DShadow that compares each fragment's
depth as seen by the light with the stored one.  NEAREST filtering: one texel is
compared per lookup (no percentage-closer filtering), so shadow edges are hard.

    python examples/shadow_map.py -o shadow.png [--frames N]
"""
import math
import sys

import pygl
from pygl import Float32Array, Uint16Array

try:
    from glmatrix import mat4
    from rotating_cube import initPositionBuffer
    from webgl1_square import initShaderProgram
except ImportError:  # imported as examples.shadow_map
    from examples.glmatrix import mat4
    from examples.rotating_cube import initPositionBuffer
    from examples.webgl1_square import initShaderProgram

# the depth-only pass: positions as the light sees them
depthVS = """#version 300 es
in vec4 a_position;
uniform mat4 u_projection;
uniform mat4 u_view;
uniform mat4 u_world;
void main() {
  gl_Position = u_projection * u_view * u_world * a_position;
}
"""
depthFS = """#version 300 es
precision highp float;
out vec4 outColor;
void main() { outColor = vec4(1); }
"""

# the camera pass: v_projectedTexcoord is the fragment in the light's texture space
sceneVS = """#version 300 es
in vec4 a_position;
uniform mat4 u_projection;
uniform mat4 u_view;
uniform mat4 u_world;
uniform mat4 u_textureMatrix;
out vec4 v_projectedTexcoord;
void main() {
  vec4 worldPosition = u_world * a_position;
  gl_Position = u_projection * u_view * worldPosition;
  v_projectedTexcoord = u_textureMatrix * worldPosition;
}
"""
sceneFS = """#version 300 es
precision highp float;
precision highp sampler2DShadow;
in vec4 v_projectedTexcoord;
uniform vec4 u_colorMult;
uniform sampler2DShadow u_projectedTexture;
uniform float u_bias;
out vec4 outColor;
void main() {
  vec3 projectedTexcoord = v_projectedTexcoord.xyz / v_projectedTexcoord.w;
  float currentDepth = projectedTexcoord.z + u_bias;
  bool inRange = all(greaterThanEqual(projectedTexcoord.xy, vec2(0.0))) &&
                 all(lessThanEqual(projectedTexcoord.xy, vec2(1.0)));
  // 1.0 where the stored depth is >= ours (lit), 0.0 where something is in front
  float lit = texture(u_projectedTexture, vec3(projectedTexcoord.xy, currentDepth));
  float shadowLight = inRange ? lit : 1.0;
  outColor = vec4(u_colorMult.rgb * (0.4 + 0.6 * shadowLight), u_colorMult.a);
}
"""

depthTextureSize = 512


def createDepthTexture(gl):
    depthTexture = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, depthTexture)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.DEPTH_COMPONENT32F, depthTextureSize,
                  depthTextureSize, 0, gl.DEPTH_COMPONENT, gl.FLOAT, None)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE)
    # compare instead of returning the depth: what makes it a sampler2DShadow
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL)

    depthFramebuffer = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, depthFramebuffer)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D,
                            depthTexture, 0)
    gl.drawBuffers([gl.NONE])    # depth only: no color attachment is written
    return depthFramebuffer, depthTexture


def createScene(gl):
    """Vertex arrays of the cube (MDN's, 24 vertices) and the ground plane."""
    cube = gl.createVertexArray()
    gl.bindVertexArray(cube)
    initPositionBuffer(gl)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 0, 0)
    indices = []
    for face in range(6):
        b = face * 4
        indices += [b, b + 1, b + 2, b, b + 2, b + 3]
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array(indices), gl.STATIC_DRAW)

    plane = gl.createVertexArray()
    gl.bindVertexArray(plane)
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer())
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array([-6, 0, -6, -6, 0, 6, 6, 0, -6, 6, 0, 6]),
                  gl.STATIC_DRAW)
    gl.enableVertexAttribArray(0)
    gl.vertexAttribPointer(0, 3, gl.FLOAT, False, 0, 0)
    gl.bindVertexArray(None)
    return cube, plane


def drawScene(gl, program, cube, plane, projection, view, textureMatrix, rotation):
    gl.useProgram(program)

    def set(name, fn, *values):
        loc = gl.getUniformLocation(program, name)
        if loc is not None:
            fn(loc, *values)
    set("u_projection", gl.uniformMatrix4fv, False, projection)
    set("u_view", gl.uniformMatrix4fv, False, view)
    set("u_textureMatrix", gl.uniformMatrix4fv, False, textureMatrix)
    set("u_projectedTexture", gl.uniform1i, 0)
    set("u_bias", gl.uniform1f, -0.006)

    # the ground plane
    world = mat4.create()
    set("u_world", gl.uniformMatrix4fv, False, world)
    set("u_colorMult", gl.uniform4f, 0.5, 0.5, 1.0, 1.0)
    gl.bindVertexArray(plane)
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4)

    # the cube, 2 units over the plane
    mat4.translate(world, world, [0, 2, 0])
    mat4.rotate(world, world, rotation, [0, 1, 0])
    set("u_world", gl.uniformMatrix4fv, False, world)
    set("u_colorMult", gl.uniform4f, 1.0, 0.5, 0.5, 1.0)
    gl.bindVertexArray(cube)
    gl.drawElements(gl.TRIANGLES, 36, gl.UNSIGNED_SHORT, 0)


def main(canvas, frames=60, deltaTime=1 / 60):
    gl = canvas.getContext("webgl2")
    depthProgram = initShaderProgram(gl, depthVS, depthFS)
    sceneProgram = initShaderProgram(gl, sceneVS, sceneFS)
    for program in (depthProgram, sceneProgram):
        gl.bindAttribLocation(program, 0, "a_position")
        gl.linkProgram(program)
    cube, plane = createScene(gl)
    depthFramebuffer, depthTexture = createDepthTexture(gl)

    # the light: an orthographic projection looking down at the scene
    lightView = mat4.create()
    mat4.lookAt(lightView, [-4, 8, -2], [0, 0, 0], [0, 1, 0])
    lightProjection = mat4.create()
    mat4.ortho(lightProjection, -6, 6, -6, 6, 0.5, 20)
    # clip space [-1, 1] -> texture space [0, 1], then the light's view-projection
    textureMatrix = mat4.create()
    mat4.translate(textureMatrix, textureMatrix, [0.5, 0.5, 0.5])
    scale = mat4.create()
    scale[0] = scale[5] = scale[10] = 0.5
    mat4.multiply(textureMatrix, textureMatrix, scale)
    mat4.multiply(textureMatrix, textureMatrix, lightProjection)
    mat4.multiply(textureMatrix, textureMatrix, lightView)

    # the camera
    cameraProjection = mat4.create()
    mat4.perspective(cameraProjection, 60 * math.pi / 180,
                     gl.canvas.clientWidth / gl.canvas.clientHeight, 1, 50)
    cameraView = mat4.create()
    mat4.lookAt(cameraView, [6, 5, 7], [0, 1, 0], [0, 1, 0])

    rotation = 0.0
    for _ in range(frames):
        rotation += 0.8 * deltaTime
        gl.enable(gl.CULL_FACE)
        gl.enable(gl.DEPTH_TEST)

        # 1. draw from the light into the depth texture
        gl.bindFramebuffer(gl.FRAMEBUFFER, depthFramebuffer)
        gl.viewport(0, 0, depthTextureSize, depthTextureSize)
        gl.clear(gl.DEPTH_BUFFER_BIT)
        drawScene(gl, depthProgram, cube, plane, lightProjection, lightView,
                  textureMatrix, rotation)

        # 2. draw from the camera, looking the depth up in the shadow sampler
        gl.bindFramebuffer(gl.FRAMEBUFFER, None)
        gl.viewport(0, 0, gl.canvas.width, gl.canvas.height)
        gl.clearColor(0, 0, 0, 1)
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT)
        gl.activeTexture(gl.TEXTURE0)
        gl.bindTexture(gl.TEXTURE_2D, depthTexture)
        drawScene(gl, sceneProgram, cube, plane, cameraProjection, cameraView,
                  textureMatrix, rotation)


if __name__ == "__main__":
    frames = int(sys.argv[sys.argv.index("--frames") + 1]) if "--frames" in sys.argv else 60
    canvas = pygl.Canvas(640, 480)
    main(canvas, frames)
    canvas.save(sys.argv[sys.argv.index("-o") + 1] if "-o" in sys.argv else "shadow_frame.png")
