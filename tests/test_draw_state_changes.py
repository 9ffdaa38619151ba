"""State changed between two draws is seen by the second (draw.py reuses a DrawSetup --
validation outcome and a filled pgl_draw -- while its key holds): each test draws
once to warm the reuse, changes one piece of state, draws again and checks the exact
pixels or the exact GL error.  The range checks are WebGL's security boundary (WebGL
1.0 §6.6), so the ones that must now fail are checked by error code."""
import numpy as np
import pytest

import pygl
from pygl import Float32Array, Uint8Array, Uint16Array
from webgl_scene import FS_COLOR, QUAD, VS_POS, attrib, context, pixels, program, \
    set_color

GL = pygl.constants

RED, GREEN, BLUE = (1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)
RED8, GREEN8, BLUE8 = [255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]
# the left half of the viewport: x in [-1, 0]
LEFT = [-1, -1, 0, -1, 0, 1, -1, -1, 0, 1, -1, 1]

VS_TEX = """#version 300 es
in vec4 pos;
out vec2 uv;
void main() { uv = pos.xy * 0.5 + 0.5; gl_Position = pos; }
"""
FS_TEX = """#version 300 es
precision highp float;
uniform sampler2D t;
in vec2 uv;
out vec4 o;
void main() { o = texture(t, uv); }
"""
FS_TWO_SAMPLERS = """#version 300 es
precision highp float;
uniform sampler2D t;
uniform highp isampler2D ti;
in vec2 uv;
out vec4 o;
void main() { o = texture(t, uv) + vec4(texture(ti, uv)); }
"""
VS_CONST = """#version 300 es
in vec4 pos;
in vec4 col;
out vec4 v;
void main() { v = col; gl_Position = pos; }
"""
VS_INT = """#version 300 es
in vec4 pos;
in ivec4 k;
flat out ivec4 v;
void main() { v = k; gl_Position = pos; }
"""
FS_INT = """#version 300 es
precision highp float;
flat in ivec4 v;
out vec4 o;
void main() { o = vec4(v) / 255.0; }
"""
FS_VARY = """#version 300 es
precision highp float;
in vec4 v;
out vec4 o;
void main() { o = v; }
"""


def setup(w=4, h=4, **attrs):
    gl = context(w, h, **attrs)
    prog = program(gl)
    buf = attrib(gl, prog, "pos", QUAD, 2)
    set_color(gl, prog, RED)
    return gl, prog, buf


def draw_twice(gl, change, count=6):
    """Draws, applies change(gl), draws again; returns the second draw's GL error."""
    gl.drawArrays(gl.TRIANGLES, 0, count)
    assert gl.getError() == gl.NO_ERROR
    change(gl)
    assert gl.getError() == gl.NO_ERROR
    gl.drawArrays(gl.TRIANGLES, 0, count)
    return gl.getError()


def all_pixels(gl, rgba):
    px = pixels(gl)
    return bool((px == np.array(rgba, np.uint8)).all())


def texture(gl, unit, rgba, size=1, internal=GL.RGBA8, fmt=GL.RGBA,
            type=GL.UNSIGNED_BYTE):
    gl.activeTexture(gl.TEXTURE0 + unit)
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    data = np.array(rgba * (size * size), np.uint8 if type == GL.UNSIGNED_BYTE else
                    np.int8)
    gl.texImage2D(gl.TEXTURE_2D, 0, internal, size, size, 0, fmt, type, data)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST)
    return tex


# ---------------------------------------------------------------- buffers --
def test_buffer_data_resized_smaller_fails_the_range_check():
    gl, _, _ = setup()
    err = draw_twice(gl, lambda gl: gl.bufferData(gl.ARRAY_BUFFER, Float32Array(QUAD[:10]),
                                                  gl.STATIC_DRAW))
    assert err == GL.INVALID_OPERATION


def test_buffer_data_resized_to_zero_fails_the_range_check():
    gl, _, _ = setup()
    assert draw_twice(gl, lambda gl: gl.bufferData(gl.ARRAY_BUFFER, 0, gl.STATIC_DRAW)) \
        == GL.INVALID_OPERATION


def test_buffer_data_replaced_draws_the_new_vertices():
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(LEFT), gl.STATIC_DRAW)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()


def test_buffer_sub_data_in_place_draws_the_new_vertices():
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, Float32Array(LEFT))
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()


def test_deleted_attribute_buffer_is_detached():
    gl, _, buf = setup()
    assert draw_twice(gl, lambda gl: gl.deleteBuffer(buf)) == GL.INVALID_OPERATION


# ------------------------------------------------------------- attributes --
def test_attribute_pointer_offset_past_the_data_fails():
    gl, prog, _ = setup()
    loc = gl.getAttribLocation(prog, "pos")
    assert draw_twice(gl, lambda gl: gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 8)) \
        == GL.INVALID_OPERATION
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR


def test_attribute_pointer_stride_change_is_range_checked():
    gl, prog, _ = setup()
    loc = gl.getAttribLocation(prog, "pos")
    assert draw_twice(gl, lambda gl: gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 16, 0)) \
        == GL.INVALID_OPERATION


def test_attribute_pointer_size_change_is_range_checked():
    gl, prog, _ = setup()
    loc = gl.getAttribLocation(prog, "pos")
    assert draw_twice(gl, lambda gl: gl.vertexAttribPointer(loc, 4, gl.FLOAT, False, 0, 0)) \
        == GL.INVALID_OPERATION


def test_enabling_an_unbuffered_array_fails():
    gl, _, _ = setup()
    assert draw_twice(gl, lambda gl: gl.enableVertexAttribArray(7)) == GL.INVALID_OPERATION


def test_divisor_change_is_range_checked():
    gl, prog, _ = setup()
    loc = gl.getAttribLocation(prog, "pos")
    gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, 8)
    assert gl.getError() == gl.NO_ERROR
    gl.vertexAttribDivisor(loc, 1)     # now instance i reads vertex i: 8 > 6 vertices
    gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, 8)
    assert gl.getError() == GL.INVALID_OPERATION


def test_current_attribute_value_change_is_drawn():
    gl = context(4, 4)
    prog = program(gl, VS_CONST, FS_VARY)
    attrib(gl, prog, "pos", QUAD, 2)
    loc = gl.getAttribLocation(prog, "col")
    gl.vertexAttrib4f(loc, *GREEN)
    assert draw_twice(gl, lambda gl: gl.vertexAttrib4f(loc, *BLUE)) == GL.NO_ERROR
    assert all_pixels(gl, BLUE8)


def test_disabling_an_array_draws_the_current_value():
    gl = context(4, 4)
    prog = program(gl, VS_CONST, FS_VARY)
    attrib(gl, prog, "pos", QUAD, 2)
    attrib(gl, prog, "col", [0, 1, 0, 1] * 6, 4)
    loc = gl.getAttribLocation(prog, "col")
    gl.vertexAttrib4f(loc, *BLUE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)
    assert draw_twice(gl, lambda gl: gl.disableVertexAttribArray(loc)) == GL.NO_ERROR
    assert all_pixels(gl, BLUE8)


def test_current_value_type_change_fails_the_type_rule():
    gl = context(4, 4)
    prog = program(gl, VS_INT, FS_INT)
    attrib(gl, prog, "pos", QUAD, 2)
    loc = gl.getAttribLocation(prog, "k")
    gl.vertexAttribI4i(loc, 0, 255, 0, 255)
    assert draw_twice(gl, lambda gl: gl.vertexAttrib4f(loc, 0, 1, 0, 1)) \
        == GL.INVALID_OPERATION
    gl.vertexAttribI4i(loc, 0, 0, 255, 255)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, BLUE8)


def test_vao_switch_uses_the_other_arrays():
    gl, prog, _ = setup()
    loc = gl.getAttribLocation(prog, "pos")
    vao = gl.createVertexArray()
    gl.bindVertexArray(vao)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(LEFT[:8]), gl.STATIC_DRAW)  # 4 vertices
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, False, 0, 0)
    gl.enableVertexAttribArray(loc)
    gl.bindVertexArray(None)
    assert draw_twice(gl, lambda gl: gl.bindVertexArray(vao)) == GL.INVALID_OPERATION
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(LEFT), gl.STATIC_DRAW)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()
    gl.bindVertexArray(None)                 # back to the default VAO's full quad
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)


# ---------------------------------------------------------- element buffer --
def element_setup():
    gl, _, _ = setup()
    eb = gl.createBuffer()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, eb)
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array([0, 1, 2, 3, 4, 5]), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert gl.getError() == gl.NO_ERROR
    return gl, eb


def test_element_contents_past_the_vertices_fail():
    gl, _ = element_setup()
    gl.bufferSubData(gl.ELEMENT_ARRAY_BUFFER, 2, Uint16Array([6]))
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert gl.getError() == GL.INVALID_OPERATION


def test_element_buffer_shrunk_fails():
    gl, _ = element_setup()
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, Uint16Array([0, 1, 2]), gl.STATIC_DRAW)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert gl.getError() == GL.INVALID_OPERATION


def test_element_contents_change_is_drawn():
    gl, _ = element_setup()
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bufferSubData(gl.ELEMENT_ARRAY_BUFFER, 0, Uint16Array([0, 1, 2, 0, 0, 0]))
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert gl.getError() == gl.NO_ERROR
    px = pixels(gl)
    # only the quad's first triangle: the pixels right of the diagonal and those
    # whose centers lie on it (the full quad drew them as this triangle's)
    want = np.array([[x >= y for x in range(4)] for y in range(4)])
    assert ((px[..., 0] == 255) == want).all()


def test_element_buffer_unbound_fails():
    gl, _ = element_setup()
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, None)
    gl.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0)
    assert gl.getError() == GL.INVALID_OPERATION


def test_arrays_draw_after_an_elements_draw():
    gl, _ = element_setup()
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)
    assert gl.pyglLastDrawStats()["vertices_fetched"] == 6


# --------------------------------------------------------- program, uniforms --
def test_uniform_change_is_drawn():
    gl, prog, _ = setup()
    assert draw_twice(gl, lambda gl: set_color(gl, prog, GREEN)) == GL.NO_ERROR
    assert all_pixels(gl, GREEN8)


def test_program_switch_is_drawn():
    gl, _, _ = setup()
    other = program(gl, VS_POS, FS_COLOR.replace("o = color;", "o = vec4(0, 0, 1, 1);"))
    gl.useProgram(None)
    gl.useProgram(program(gl))   # a third program, color uniform 0
    gl.useProgram(other)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, BLUE8)


def test_alternating_programs_see_changes_made_while_the_other_drew():
    gl, red, buf = setup()
    blue = program(gl, VS_POS, FS_COLOR.replace("o = color;", "o = vec4(0, 0, 1, 1);"))
    for p in (red, blue, red, blue):
        gl.useProgram(p)
        gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.viewport(0, 0, 2, 4)                   # while blue is current
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.useProgram(red)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()
    gl.useProgram(blue)
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(QUAD[:6]), gl.STATIC_DRAW)
    gl.useProgram(red)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION


def test_relink_is_drawn():
    gl, prog, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    s = gl.createShader(gl.FRAGMENT_SHADER)
    gl.shaderSource(s, FS_COLOR.replace("o = color;", "o = vec4(0, 1, 0, 1);"))
    gl.compileShader(s)
    for old in gl.getAttachedShaders(prog):
        if gl.getShaderParameter(old, gl.SHADER_TYPE) == gl.FRAGMENT_SHADER:
            gl.detachShader(prog, old)
    gl.attachShader(prog, s)
    gl.linkProgram(prog)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)


def test_no_program_fails():
    gl, _, _ = setup()
    assert draw_twice(gl, lambda gl: gl.useProgram(None)) == GL.INVALID_OPERATION


# ---------------------------------------------------------------- textures --
def texture_setup():
    gl = context(4, 4)
    prog = program(gl, VS_TEX, FS_TEX)
    attrib(gl, prog, "pos", QUAD, 2)
    red = texture(gl, 0, RED8)
    green = texture(gl, 1, GREEN8)
    gl.uniform1i(gl.getUniformLocation(prog, "t"), 0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)
    return gl, prog, red, green


def test_sampler_unit_change_samples_the_other_texture():
    gl, prog, _, _ = texture_setup()
    gl.uniform1i(gl.getUniformLocation(prog, "t"), 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)


def test_texture_respecification_is_sampled():
    gl, _, red, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  Uint8Array(BLUE8 * 4))
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, BLUE8)


def test_texture_sub_image_is_sampled():
    gl, _, _, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE,
                     Uint8Array(GREEN8))
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)


def test_texture_made_incomplete_samples_black():
    gl, _, _, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  Uint8Array(BLUE8 * 4))       # level 1 missing: incomplete
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 255])


def test_texture_unbound_samples_black():
    gl, _, _, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.bindTexture(gl.TEXTURE_2D, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 255])


def test_texture_parameter_change_is_sampled():
    gl, _, _, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 1)    # no level 1: incomplete
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 255])
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, 0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)


def test_sampler_object_and_its_parameters_are_sampled():
    gl, _, _, _ = texture_setup()
    gl.activeTexture(gl.TEXTURE0)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 2, 2, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  Uint8Array(GREEN8 * 4))
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)
    sampler = gl.createSampler()        # MIN_FILTER NEAREST_MIPMAP_LINEAR, no mipmaps
    gl.bindSampler(0, sampler)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 255])
    gl.samplerParameteri(sampler, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)
    gl.samplerParameteri(sampler, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 255])
    gl.bindSampler(0, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)


def test_deleted_texture_samples_black():
    gl, _, red, _ = texture_setup()
    gl.deleteTexture(red)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, [0, 0, 0, 255])


def test_two_sampler_types_on_one_unit_fail():
    gl = context(4, 4)
    prog = program(gl, VS_TEX, FS_TWO_SAMPLERS)
    attrib(gl, prog, "pos", QUAD, 2)
    gl.uniform1i(gl.getUniformLocation(prog, "t"), 0)
    gl.uniform1i(gl.getUniformLocation(prog, "ti"), 1)
    assert draw_twice(gl, lambda gl: gl.uniform1i(gl.getUniformLocation(prog, "ti"), 0)) \
        == GL.INVALID_OPERATION


# ------------------------------------------------------------ framebuffers --
def fbo_with(gl, tex):
    fb = gl.createFramebuffer()
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0)
    return fb


def target_texture(gl):
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    return tex


def test_binding_a_framebuffer_draws_into_it():
    gl, _, _ = setup()
    tex = target_texture(gl)
    assert draw_twice(gl, lambda gl: fbo_with(gl, tex)) == GL.NO_ERROR
    assert all_pixels(gl, RED8)                    # readPixels reads the FBO
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    assert all_pixels(gl, [0, 0, 0, 0])


def test_attachment_change_draws_into_the_new_image():
    gl, prog, _ = setup()
    a, b = target_texture(gl), target_texture(gl)
    fbo_with(gl, a)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, b, 0)
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, a, 0)
    assert all_pixels(gl, RED8)


def test_attachment_respecified_incomplete_fails():
    gl, _, _ = setup()
    tex = target_texture(gl)
    fbo_with(gl, tex)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_FRAMEBUFFER_OPERATION


def test_attachment_removed_fails():
    gl, _, _ = setup()
    fbo_with(gl, target_texture(gl))
    assert draw_twice(gl, lambda gl: gl.framebufferTexture2D(
        gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, None, 0)) \
        == GL.INVALID_FRAMEBUFFER_OPERATION


def test_attachment_sampled_is_a_feedback_loop():
    gl, prog, _, _ = texture_setup()
    tex = target_texture(gl)
    fbo_with(gl, tex)
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    gl.activeTexture(gl.TEXTURE0)
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION


def test_draw_buffer_none_on_the_default_framebuffer_writes_nothing():
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.drawBuffers([gl.NONE])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    gl.drawBuffers([gl.BACK])
    assert all_pixels(gl, [0, 0, 0, 0])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)


def test_canvas_resize_draws_into_the_new_buffer():
    canvas = pygl.Canvas(4, 4)
    gl = canvas.getContext("webgl2", antialias=False)
    prog = program(gl)
    attrib(gl, prog, "pos", QUAD, 2)
    set_color(gl, prog, RED)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    canvas.width = 6
    gl.viewport(0, 0, 6, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    px = pixels(gl)
    assert px.shape == (4, 6, 4) and (px == RED8).all()


# ----------------------------------------------------- fixed-function state --
def test_viewport_change_is_drawn():
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.viewport(0, 0, 2, 4)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()


def test_scissor_change_is_drawn():
    gl, _, _ = setup()
    gl.enable(gl.SCISSOR_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.scissor(0, 0, 4, 1)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert (px[:1] == RED8).all() and (px[1:] == 0).all()
    gl.disable(gl.SCISSOR_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)


def test_blend_change_is_drawn():
    gl, prog, _ = setup()
    assert draw_twice(gl, lambda gl: (gl.enable(gl.BLEND), gl.blendFunc(gl.ONE, gl.ONE),
                                      set_color(gl, prog, GREEN))) == GL.NO_ERROR
    assert all_pixels(gl, [255, 255, 0, 255])
    gl.blendEquation(gl.FUNC_REVERSE_SUBTRACT)       # dst - src
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [255, 0, 0, 0])
    gl.blendColor(0.0, 0.0, 0.0, 0.0)
    gl.blendFunc(gl.CONSTANT_COLOR, gl.ONE)
    gl.blendEquation(gl.FUNC_ADD)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [255, 0, 0, 0])


def test_color_mask_change_is_drawn():
    gl, prog, _ = setup()
    assert draw_twice(gl, lambda gl: (gl.colorMask(False, True, False, True),
                                      set_color(gl, prog, (0.0, 1.0, 1.0, 1.0)))) \
        == GL.NO_ERROR
    assert all_pixels(gl, [255, 255, 0, 255])


def test_cull_change_is_drawn():
    gl, prog, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.CULL_FACE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)          # CCW quad: front, kept
    assert all_pixels(gl, RED8)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.frontFace(gl.CW)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, [0, 0, 0, 0])
    gl.cullFace(gl.FRONT)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)


def test_depth_state_change_is_drawn():
    gl, prog, _ = setup(depth=True)
    gl.enable(gl.DEPTH_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)              # z = 0 -> depth 0.5 written
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)              # LESS: 0.5 < 0.5 fails
    assert all_pixels(gl, RED8)
    gl.depthFunc(gl.LEQUAL)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)
    gl.depthRange(0.6, 1.0)                         # now depth 0.8 > 0.5: fails
    set_color(gl, prog, BLUE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)


def test_stencil_state_change_is_drawn():
    gl, prog, _ = setup(stencil=True)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 1, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # stencil = 1 everywhere
    gl.stencilFunc(gl.EQUAL, 2, 0xFF)
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)
    gl.stencilFunc(gl.EQUAL, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, GREEN8)


def test_webgl1_stencil_faces_made_inconsistent_fail():
    gl = context(4, 4, "webgl", stencil=True)
    prog = program(gl, VS_POS.replace("#version 300 es\nin", "attribute"),
                   "precision highp float; uniform vec4 color;"
                   " void main() { gl_FragColor = color; }")
    attrib(gl, prog, "pos", QUAD, 2)
    assert draw_twice(gl, lambda gl: gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, 1, 0xFF)) \
        == GL.INVALID_OPERATION


def test_webgl1_stencil_faces_made_consistent_again_draw():
    gl = context(4, 4, "webgl", stencil=True)
    prog = program(gl, VS_POS.replace("#version 300 es\nin", "attribute"),
                   "precision highp float; uniform vec4 color;"
                   " void main() { gl_FragColor = color; }")
    attrib(gl, prog, "pos", QUAD, 2)
    set_color(gl, prog, RED)
    gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION and all_pixels(gl, [0, 0, 0, 0])
    gl.stencilFuncSeparate(gl.FRONT, gl.ALWAYS, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)


@pytest.mark.parametrize("when", ["before", "after"])
def test_rasterizer_discard_is_honoured(when):
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.RASTERIZER_DISCARD)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.disable(gl.RASTERIZER_DISCARD)
    assert all_pixels(gl, [0, 0, 0, 0])
    if when == "after":
        gl.drawArrays(gl.TRIANGLES, 0, 6)
        assert all_pixels(gl, RED8)


def test_failed_draw_keeps_the_previous_stats():
    gl, _, _ = setup()
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    before = gl.pyglLastDrawStats()
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array(QUAD[:4]), gl.STATIC_DRAW)
    gl.drawArrays(gl.TRIANGLES, 0, 3)
    assert gl.getError() == GL.INVALID_OPERATION
    assert gl.pyglLastDrawStats() == before and before["vertices_fetched"] == 3


def renderbuffer(gl, fmt, w=4, h=4):
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, fmt, w, h)
    return rb


def test_renderbuffer_restorage_draws_into_the_new_storage():
    gl, prog, _ = setup()
    gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer())
    rb = renderbuffer(gl, gl.RGBA8)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 2, 2)    # new, cleared storage
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    out = np.zeros(2 * 2 * 4, np.uint8)
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, out)
    assert (out.reshape(-1, 4) == GREEN8).all()


def test_renderbuffer_resized_makes_the_framebuffer_incomplete():
    gl, _, _ = setup()
    fbo_with(gl, target_texture(gl))
    rb = renderbuffer(gl, gl.DEPTH_COMPONENT16)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    assert draw_twice(gl, lambda gl: gl.renderbufferStorage(
        gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 2, 2)) == GL.INVALID_FRAMEBUFFER_OPERATION


def test_depth_renderbuffer_attached_is_depth_tested():
    gl, prog, _ = setup()
    fbo_with(gl, target_texture(gl))
    gl.enable(gl.DEPTH_TEST)
    gl.depthRange(0.5, 0.5)
    rb = gl.createRenderbuffer()
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # no depth buffer: test passes
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb)
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, 4, 4)   # depth 1
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # depth 0.5 written
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # LESS fails
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)


def test_framebuffer_draw_buffers_change_is_honoured():
    gl, _, _ = setup()
    tex = target_texture(gl)
    fbo_with(gl, tex)
    assert draw_twice(gl, lambda gl: (gl.clear(gl.COLOR_BUFFER_BIT),
                                      gl.drawBuffers([gl.NONE]))) == GL.NO_ERROR
    assert all_pixels(gl, [0, 0, 0, 0])
    gl.drawBuffers([gl.COLOR_ATTACHMENT0])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert all_pixels(gl, RED8)


def test_enabling_a_color_buffer_extension_completes_a_float_attachment():
    gl, _, _ = setup()
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 4, 4, 0, gl.RGBA, gl.FLOAT, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    fbo_with(gl, tex)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_FRAMEBUFFER_OPERATION
    assert gl.getExtension("EXT_color_buffer_float") is not None
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    out = np.zeros(4 * 4 * 4, np.float32)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.FLOAT, out)
    assert (out.reshape(-1, 4) == RED).all()


def test_depth_texture_upload_between_draws_is_depth_tested():
    gl, prog, _ = setup()
    fbo_with(gl, target_texture(gl))
    depth = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, depth)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.DEPTH_COMPONENT16, 4, 4, 0, gl.DEPTH_COMPONENT,
                  gl.UNSIGNED_SHORT, Uint16Array([0] * 16))
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth, 0)
    gl.enable(gl.DEPTH_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # 0.5 < 0 fails: nothing drawn
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, [0, 0, 0, 0])
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, 4, gl.DEPTH_COMPONENT, gl.UNSIGNED_SHORT,
                     Uint16Array([0xFFFF] * 16))
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # 0.5 < 1 passes
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)


# ------------------------------------------------------------- state groups --
# Each group of state.py's fixed-function state (VIEW, BLEND_STATE, DEPTH_STENCIL,
# RASTER, OUTPUT) is rechecked and refilled on its own: each test changes one group
# only between two draws (uniforms and clears aside).
WEBGL1_FS = ("precision highp float; uniform vec4 color;"
             " void main() { gl_FragColor = color; }")


def webgl1_setup(**attrs):
    gl = context(4, 4, "webgl", **attrs)
    prog = program(gl, VS_POS.replace("#version 300 es\nin", "attribute"), WEBGL1_FS)
    attrib(gl, prog, "pos", QUAD, 2)
    set_color(gl, prog, RED)
    return gl, prog


def read_float(gl):
    out = np.zeros(4 * 4 * 4, np.float32)
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.FLOAT, out)
    return out.reshape(-1, 4)


def test_depth_range_alone_is_drawn():
    gl, prog, _ = setup(depth=True)
    gl.enable(gl.DEPTH_TEST)
    gl.drawArrays(gl.TRIANGLES, 0, 6)              # z = 0 -> depth 0.5 written
    set_color(gl, prog, GREEN)
    gl.depthRange(0.0, 0.5)                         # depth 0.25 < 0.5: passes
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)


def test_viewport_changed_while_draws_failed_is_drawn():
    gl, _ = webgl1_setup(stencil=True)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    gl.stencilFuncSeparate(gl.BACK, gl.ALWAYS, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION
    gl.viewport(0, 0, 2, 4)                         # while the setup cannot draw
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.stencilFuncSeparate(gl.FRONT, gl.ALWAYS, 1, 0xFF)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    px = pixels(gl)
    assert gl.getError() == gl.NO_ERROR
    assert (px[:, :2] == RED8).all() and (px[:, 2:] == 0).all()


def test_scissor_change_reaches_each_framebuffer():
    gl, prog, _ = setup()
    gl.enable(gl.SCISSOR_TEST)
    fb = fbo_with(gl, target_texture(gl))
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # a setup for the FBO
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # and one for the default
    gl.scissor(0, 0, 4, 1)
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # the default's first
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    for target in (fb, None):
        gl.bindFramebuffer(gl.FRAMEBUFFER, target)
        px = pixels(gl)
        assert (px[:1] == GREEN8).all() and (px[1:] == RED8).all()


@pytest.mark.parametrize("internal, fmt, clear, second", [
    # ES 3.0 §4.1.7: clamped to [0, 1] for a fixed-point buffer: 102 * 1
    (GL.RGBA8, GL.UNSIGNED_BYTE, 0.4, [102] * 4),
    # and left as it is for a float one: 0.25 * 2
    (GL.RGBA16F, GL.FLOAT, 0.25, [0.5] * 4)])
def test_blend_color_alone_is_clamped_for_fixed_point_targets(internal, fmt, clear,
                                                               second):
    gl, _, _ = setup()
    assert gl.getExtension("EXT_color_buffer_float") is not None
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, internal, 4, 4, 0, gl.RGBA, fmt, None)
    fbo_with(gl, tex)
    gl.clearColor(clear, clear, clear, clear)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.enable(gl.BLEND)
    gl.blendFunc(gl.ZERO, gl.CONSTANT_COLOR)        # dst * constant
    gl.blendColor(1.0, 1.0, 1.0, 1.0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # dst unchanged
    gl.blendColor(2.0, 2.0, 2.0, 2.0)               # WebGL 2 stores it unclamped
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR
    if fmt == GL.FLOAT:
        assert (read_float(gl) == second).all()
    else:
        assert all_pixels(gl, second)


def test_enabling_blend_alone_on_a_32bit_float_target_fails():
    gl, _, _ = setup()
    assert gl.getExtension("EXT_color_buffer_float") is not None
    tex = gl.createTexture()
    gl.bindTexture(gl.TEXTURE_2D, tex)
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 4, 4, 0, gl.RGBA, gl.FLOAT, None)
    fbo_with(gl, tex)
    assert draw_twice(gl, lambda gl: gl.enable(gl.BLEND)) == GL.INVALID_OPERATION
    gl.disable(gl.BLEND)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and (read_float(gl) == RED).all()


def test_webgl1_stencil_write_masks_agree_within_the_stencil_bits():
    gl, prog = webgl1_setup(stencil=True)
    # WebGL 1.0 §6.10: 0xFF00 & 0xFF (8 stencil bits) differs from the front's 0xFF
    assert draw_twice(gl, lambda gl: gl.stencilMaskSeparate(gl.BACK, 0xFF00)) \
        == GL.INVALID_OPERATION
    gl.stencilMaskSeparate(gl.BACK, 0x1FF)          # 0xFF within the bits: agrees
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)


def test_webgl1_stencil_refs_agree_once_clamped():
    gl, prog = webgl1_setup(stencil=True)
    gl.enable(gl.STENCIL_TEST)
    gl.stencilFunc(gl.ALWAYS, 255, 0xFF)
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)               # stencil = 255 everywhere
    # back ref 1000 clamps to 255 (the front's): consistent; front EQUAL 255 passes
    gl.stencilFuncSeparate(gl.BACK, gl.EQUAL, 1000, 0xFF)
    gl.stencilFuncSeparate(gl.FRONT, gl.EQUAL, 255, 0xFF)
    set_color(gl, prog, GREEN)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)
    gl.stencilFuncSeparate(gl.BACK, gl.EQUAL, 254, 0xFF)
    set_color(gl, prog, BLUE)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION and all_pixels(gl, GREEN8)


def test_polygon_offset_alone_is_drawn():
    gl, prog, _ = setup(depth=True)
    gl.enable(gl.DEPTH_TEST)
    gl.polygonOffset(0.0, -1000.0)
    gl.drawArrays(gl.TRIANGLES, 0, 6)              # depth 0.5 written
    set_color(gl, prog, GREEN)
    gl.enable(gl.POLYGON_OFFSET_FILL)              # nearer: LESS passes
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)
    set_color(gl, prog, BLUE)
    gl.polygonOffset(0.0, 1000.0)                  # farther than 0.5: fails
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, GREEN8)


def test_output_rule_follows_the_color_mask_and_rasterizer_discard():
    gl, _, _ = setup()
    fbo_with(gl, target_texture(gl))
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D,
                            target_texture(gl), 0)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1])
    gl.drawArrays(gl.TRIANGLES, 0, 6)              # draw buffer 1 has no output
    assert gl.getError() == GL.INVALID_OPERATION
    gl.colorMask(False, False, False, False)       # OUTPUT alone: allowed
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, [0, 0, 0, 0])
    gl.colorMask(True, True, True, True)
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == GL.INVALID_OPERATION
    gl.enable(gl.RASTERIZER_DISCARD)               # RASTER alone: allowed
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, [0, 0, 0, 0])
    gl.disable(gl.RASTERIZER_DISCARD)
    gl.drawBuffers([gl.COLOR_ATTACHMENT0])
    gl.drawArrays(gl.TRIANGLES, 0, 6)
    assert gl.getError() == gl.NO_ERROR and all_pixels(gl, RED8)
