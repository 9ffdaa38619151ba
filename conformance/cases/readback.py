"""Reading pixels back (ES 3.0 4.3.1, WebGL 2 5.14.12 readPixels): pack alignment, row
length and skips, sub-rectangles, rectangles reaching outside the framebuffer (the
outside part of the destination is left untouched), alpha: false, and a canvas resized
mid-program (the drawing buffer is reallocated and cleared).  The arrays read are
returned and compared as well as the image."""
import numpy as np

from .util import draw_colored, draw_solid, register, quad


def _scene(gl):
    # a pattern with a distinct value in every pixel: exact, no interpolation
    gl.enable(gl.SCISSOR_TEST)
    for y in range(8):
        for x in range(8):
            gl.scissor(x * 2, y * 2, 2, 2)
            gl.clearColor(x / 7.0, y / 7.0, ((x * y) % 5) / 4.0, 1.0 - x / 14.0)
            gl.clear(gl.COLOR_BUFFER_BIT)
    gl.disable(gl.SCISSOR_TEST)


def _read(x, y, w, h, alignment=4, row_length=0, skip_pixels=0, skip_rows=0, size=None):
    def fn(gl, canvas):
        _scene(gl)
        gl.pixelStorei(gl.PACK_ALIGNMENT, alignment)
        gl.pixelStorei(gl.PACK_ROW_LENGTH, row_length)
        gl.pixelStorei(gl.PACK_SKIP_PIXELS, skip_pixels)
        gl.pixelStorei(gl.PACK_SKIP_ROWS, skip_rows)
        row = (row_length or w) * 4
        stride = (row + alignment - 1) // alignment * alignment
        n = size or stride * (h + skip_rows)
        out = np.full(n, 0x5A, np.uint8)       # untouched bytes keep 0x5A
        gl.readPixels(x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out)
        return out
    return fn


for _name, _args in {
        "whole": (0, 0, 16, 16), "subrect": (3, 5, 7, 4),
        "align_1_odd_width": (1, 2, 5, 3, 1), "align_2_odd_width": (1, 2, 5, 3, 2),
        "align_8_odd_width": (2, 1, 3, 5, 8), "row_length": (2, 3, 4, 4, 4, 9),
        "skip_pixels_rows": (0, 0, 5, 5, 4, 8, 2, 3),
        "partly_outside": (-3, 12, 8, 8), "fully_outside": (20, 20, 4, 4)}.items():
    register(f"read_pixels_{_name}", _read(*_args), size=(16, 16))


def _read_alpha_false(gl, canvas):
    # alpha: false: alpha reads back as 1 whatever was written (WebGL 1.0 2.2)
    draw_colored(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)],
                 [(1, 0, 0, 0.2), (0, 1, 0, 0.5), (0, 0, 1, 0.0)])
    out = np.zeros(16 * 16 * 4, np.uint8)
    gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE, out)
    return out


register("read_pixels_alpha_false", _read_alpha_false, size=(16, 16),
         attrs={"alpha": False}, tol=1, why="interpolated colors within 1/255")


def _read_msaa(gl, canvas):
    # reading the antialiased drawing buffer reads the resolved samples
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (-1, 1)], [1, 1, 1, 1])
    out = np.zeros(16 * 16 * 4, np.uint8)
    gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE, out)
    return out


register("read_pixels_msaa_resolved", _read_msaa, size=(16, 16), attrs={"antialias": True},
         tol=64, tol_pixels=32, why="MSAA edge pixels may differ by one sample of four")


def _resize(gl, canvas):
    # setting canvas.width reallocates (and clears) the drawing buffer; the viewport
    # keeps its old value (WebGL 1.0 2.3)
    draw_solid(gl, gl.TRIANGLE_STRIP, quad(-1, -1, 1, 1), [1, 0, 0, 1])
    canvas.width = 24
    gl.clearColor(0, 0, 0.5, 1)
    gl.enable(gl.SCISSOR_TEST)
    gl.scissor(0, 0, 12, 32)
    gl.clear(gl.COLOR_BUFFER_BIT)
    gl.disable(gl.SCISSOR_TEST)
    draw_solid(gl, gl.TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [0, 1, 0, 1])
    return np.array([gl.drawingBufferWidth, gl.drawingBufferHeight], np.int32)


register("canvas_resize_reallocates", _resize)


# -- framebuffer objects (issue 6): PACK_* with other formats, pack buffers, errors -----

def _fbo_source(gl, fmt):
    from .framebuffer_util import color_target, float_pattern, int_pattern, pattern
    gl.getExtension("EXT_color_buffer_float")
    color_target(gl, fmt, 16, 16)
    if fmt == gl.RGBA8UI:           # an integer buffer takes a uvec4 output
        int_pattern(gl, True, (17, 17, 8, 1), (0, 0, 0, 30))
    elif fmt == gl.RGBA32F:
        float_pattern(gl)
    else:
        pattern(gl)


def _fbo_read(fmt, format, type, dtype, rect, alignment=4, row_length=0, skip_pixels=0,
              skip_rows=0):
    def fn(gl, canvas):
        _fbo_source(gl, getattr(gl, fmt))
        gl.pixelStorei(gl.PACK_ALIGNMENT, alignment)
        gl.pixelStorei(gl.PACK_ROW_LENGTH, row_length)
        gl.pixelStorei(gl.PACK_SKIP_PIXELS, skip_pixels)
        gl.pixelStorei(gl.PACK_SKIP_ROWS, skip_rows)
        x, y, w, h = rect
        comps = {"RED": 1, "RG": 2, "RGBA": 4, "RGBA_INTEGER": 4}[format]
        item = np.dtype(dtype).itemsize
        row = (row_length or w) * comps * item
        stride = row if item >= alignment else -(-row // alignment) * alignment
        n = (stride * (h + skip_rows) + item - 1) // item
        out = np.full(n, 0x5A, dtype)
        gl.readPixels(x, y, w, h, getattr(gl, format), getattr(gl, type), out)
        return [out, np.array([gl.getError()], np.int64)]
    return fn


for _name, _args in {
        "r8_red_align_1": ("R8", "RED", "UNSIGNED_BYTE", np.uint8, (1, 2, 5, 3), 1),
        "r8_red_align_8": ("R8", "RED", "UNSIGNED_BYTE", np.uint8, (1, 2, 5, 3), 8),
        "r8_red_row_length_skips": ("R8", "RED", "UNSIGNED_BYTE", np.uint8, (2, 3, 5, 4),
                                    2, 9, 3, 2),
        "rg8_row_length_align_8": ("RG8", "RG", "UNSIGNED_BYTE", np.uint8, (0, 1, 3, 5), 8, 7),
        "rgba32f_row_length_skips": ("RGBA32F", "RGBA", "FLOAT", np.float32, (3, 4, 6, 5),
                                     4, 11, 2, 3),
        "rgba8ui_partly_outside": ("RGBA8UI", "RGBA_INTEGER", "UNSIGNED_INT", np.uint32,
                                   (-3, 12, 8, 8)),
        "rgba32f_partly_outside": ("RGBA32F", "RGBA", "FLOAT", np.float32, (10, -2, 9, 7)),
        "rgba8_partly_outside_with_skips": ("RGBA8", "RGBA", "UNSIGNED_BYTE", np.uint8,
                                            (12, -3, 7, 8), 4, 10, 1, 2)}.items():
    register(f"read_pixels_fbo_{_name}", _fbo_read(*_args), size=(16, 16))


def _pack_buffer(gl, canvas):
    # WebGL 2: readPixels into PIXEL_PACK_BUFFER at a byte offset, read back with
    # getBufferSubData; the bytes before the offset keep their contents
    _fbo_source(gl, gl.RGBA8)
    buf = gl.createBuffer()
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buf)
    gl.bufferData(gl.PIXEL_PACK_BUFFER, np.full(600, 0x33, np.uint8), gl.STREAM_READ)
    gl.pixelStorei(gl.PACK_ALIGNMENT, 8)
    gl.readPixels(3, 2, 7, 5, gl.RGBA, gl.UNSIGNED_BYTE, 40)
    err = gl.getError()
    gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE, 8)       # past the end
    err_short = gl.getError()
    gl.readPixels(0, 0, 2, 2, gl.RGBA, gl.UNSIGNED_BYTE, np.zeros(16, np.uint8))
    err_view = gl.getError()          # a view while a pack buffer is bound
    out = np.zeros(600, np.uint8)
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, out)
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, None)
    return [out, np.array([err, err_short, err_view], np.int64)]


register("read_pixels_fbo_into_pack_buffer_offset", _pack_buffer, size=(16, 16))


def _read_errors(gl, canvas):
    from .framebuffer_util import color_target, errors
    gl.getExtension("EXT_color_buffer_float")
    u8, f32a, u32 = np.zeros(4096, np.uint8), np.zeros(4096, np.float32), \
        np.zeros(4096, np.uint32)

    def rp(format, type, view, w=2, h=2):
        return lambda: gl.readPixels(0, 0, w, h, getattr(gl, format), getattr(gl, type), view)
    steps = [rp("RGBA", "UNSIGNED_BYTE", u8), rp("RGBA", "FLOAT", f32a),   # RGBA8 canvas
             rp("RGB", "UNSIGNED_BYTE", u8),
             rp("RGBA", "UNSIGNED_BYTE", f32a), rp("RGBA", "UNSIGNED_BYTE", u8, -1, 2),
             rp("RGBA", "UNSIGNED_BYTE", np.zeros(15, np.uint8)),
             rp("RGBA", "UNSIGNED_BYTE", np.zeros(16, np.uint8)),
             rp("RGBA_INTEGER", "UNSIGNED_INT", u32), rp("DEPTH_COMPONENT", "FLOAT", f32a),
             lambda: color_target(gl, gl.RGBA32F, 4, 4),
             rp("RGBA", "FLOAT", f32a), rp("RGBA", "UNSIGNED_BYTE", u8),
             lambda: color_target(gl, gl.RGBA8UI, 4, 4),
             rp("RGBA_INTEGER", "UNSIGNED_INT", u32), rp("RGBA_INTEGER", "INT",
                                                         np.zeros(64, np.int32)),
             rp("RGBA", "UNSIGNED_BYTE", u8),
             lambda: gl.readBuffer(gl.NONE), rp("RGBA_INTEGER", "UNSIGNED_INT", u32),
             lambda: color_target(gl, gl.RGB10_A2, 4, 4),
             rp("RGBA", "UNSIGNED_INT_2_10_10_10_REV", u32), rp("RGBA", "UNSIGNED_BYTE", u8)]
    return errors(gl, steps)


register("read_pixels_format_type_errors", _read_errors, size=(16, 16))


def _implementation_pairs(gl, canvas):
    # IMPLEMENTATION_COLOR_READ_FORMAT / TYPE per read-buffer format (compared as
    # values: the reference reports Mesa's)
    from .framebuffer_util import color_target
    gl.getExtension("EXT_color_buffer_float")
    out = [gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT),
           gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE)]
    for fmt in ("R8", "RG8", "RGBA8", "RGB565", "RGBA4", "RGB10_A2", "R8I", "RG16UI",
                "RGBA32I", "R16F", "RGBA32F", "R11F_G11F_B10F"):
        color_target(gl, getattr(gl, fmt), 4, 4)
        out += [gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_FORMAT),
                gl.getParameter(gl.IMPLEMENTATION_COLOR_READ_TYPE)]
    return np.array(out, np.int64)


register("read_pixels_implementation_color_read_pairs", _implementation_pairs,
         size=(16, 16))
