"""The reference context's getParameter: each WebGL pname read back as the type
WebGL 2 returns (objects for bindings, booleans, Float32Array / Int32Array, GLint64
for GLuint and 64-bit state), with the WebGL-only state the adapter keeps itself."""
from __future__ import annotations

import numpy as np

from . import gles3
from .reference_gl import _buf, _ffi

E = gles3.ENUMS

# getParameter: pname -> (kind of object the binding names)
_BINDING_PNAMES = {
    "ARRAY_BUFFER_BINDING": "buffer", "ELEMENT_ARRAY_BUFFER_BINDING": "buffer",
    "COPY_READ_BUFFER_BINDING": "buffer", "COPY_WRITE_BUFFER_BINDING": "buffer",
    "PIXEL_PACK_BUFFER_BINDING": "buffer", "PIXEL_UNPACK_BUFFER_BINDING": "buffer",
    "UNIFORM_BUFFER_BINDING": "buffer", "TRANSFORM_FEEDBACK_BUFFER_BINDING": "buffer",
    "CURRENT_PROGRAM": "program", "DRAW_FRAMEBUFFER_BINDING": "framebuffer",
    "READ_FRAMEBUFFER_BINDING": "framebuffer", "RENDERBUFFER_BINDING": "renderbuffer",
    "TEXTURE_BINDING_2D": "texture", "TEXTURE_BINDING_CUBE_MAP": "texture",
    "TEXTURE_BINDING_3D": "texture", "TEXTURE_BINDING_2D_ARRAY": "texture",
    "VERTEX_ARRAY_BINDING": "vertexarray", "SAMPLER_BINDING": "sampler",
    "TRANSFORM_FEEDBACK_BINDING": "transformfeedback",
}
_BOOL_PNAMES = {
    "BLEND", "CULL_FACE", "DEPTH_TEST", "DITHER", "POLYGON_OFFSET_FILL",
    "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_COVERAGE", "SCISSOR_TEST", "STENCIL_TEST",
    "RASTERIZER_DISCARD", "DEPTH_WRITEMASK", "SAMPLE_COVERAGE_INVERT",
    "TRANSFORM_FEEDBACK_ACTIVE", "TRANSFORM_FEEDBACK_PAUSED",
}
_FLOAT_PNAMES = {
    "DEPTH_CLEAR_VALUE": 1, "LINE_WIDTH": 1, "POLYGON_OFFSET_FACTOR": 1,
    "POLYGON_OFFSET_UNITS": 1, "SAMPLE_COVERAGE_VALUE": 1, "MAX_TEXTURE_LOD_BIAS": 1,
    "ALIASED_LINE_WIDTH_RANGE": 2, "ALIASED_POINT_SIZE_RANGE": 2, "DEPTH_RANGE": 2,
    "BLEND_COLOR": 4, "COLOR_CLEAR_VALUE": 4,
}
_INT_ARRAY_PNAMES = {"SCISSOR_BOX": 4, "VIEWPORT": 4, "MAX_VIEWPORT_DIMS": 2}
# GLuint state: read as int64, GetIntegerv would clamp 0xFFFFFFFF to INT_MAX
_UNSIGNED_PNAMES = {"STENCIL_WRITEMASK", "STENCIL_BACK_WRITEMASK", "STENCIL_VALUE_MASK",
                    "STENCIL_BACK_VALUE_MASK"}
_INT64_PNAMES = {"MAX_ELEMENT_INDEX", "MAX_SERVER_WAIT_TIMEOUT",
                 "MAX_UNIFORM_BLOCK_SIZE", "MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS",
                 "MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS"}


class StateQueryMixin:
    """getParameter: the context provides _f, _sess, _fb, _objects, _default_vao,
    _default_bound, the WebGL pixel-store state and (FramebufferMixin)
    _implementation_read_pair."""

    def getParameter(self, pname):
        f = self._f
        names = _PNAME_NAMES.get(pname)
        if names is None:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(pname, out)  # unknown to WebGL: GL records INVALID_ENUM
            return None
        if names in ("VENDOR", "RENDERER"):
            return _ffi.string(_ffi.cast("char *", f.glGetString(pname))).decode()
        if names == "VERSION":
            return f"WebGL 2.0 (reference: {self._sess.gl_version})"
        if names == "SHADING_LANGUAGE_VERSION":
            return "WebGL GLSL ES 3.00 (reference)"
        if names in ("UNPACK_FLIP_Y_WEBGL", "UNPACK_PREMULTIPLY_ALPHA_WEBGL"):
            return self._flip_y if names == "UNPACK_FLIP_Y_WEBGL" else self._premultiply
        if names == "UNPACK_COLORSPACE_CONVERSION_WEBGL":
            return self._colorspace
        if names == "GENERATE_MIPMAP_HINT":
            return self._mipmap_hint
        if names in _BINDING_PNAMES:
            out = _ffi.new("GLint[1]")
            f.glGetIntegerv(pname, out)
            name = out[0]
            if names.endswith("FRAMEBUFFER_BINDING") and name == self._fb.fbo:
                return None
            if names == "VERTEX_ARRAY_BINDING" and name == self._default_vao:
                return None
            return self._objects.get((_BINDING_PNAMES[names], name))
        if names in _BOOL_PNAMES:
            return bool(f.glIsEnabled(pname)) if names not in (
                "DEPTH_WRITEMASK", "SAMPLE_COVERAGE_INVERT", "TRANSFORM_FEEDBACK_ACTIVE",
                "TRANSFORM_FEEDBACK_PAUSED") else self._get_bools(pname, 1)[0]
        if names == "COLOR_WRITEMASK":
            return self._get_bools(pname, 4)
        if names in _FLOAT_PNAMES:
            n = _FLOAT_PNAMES[names]
            out = np.zeros(n, np.float32)
            f.glGetFloatv(pname, _buf(out))
            return out[0].item() if n == 1 else out
        if names in _INT_ARRAY_PNAMES:
            out = np.zeros(_INT_ARRAY_PNAMES[names], np.int32)
            f.glGetIntegerv(pname, _buf(out))
            return out
        if names in _INT64_PNAMES or names in _UNSIGNED_PNAMES:
            out = _ffi.new("GLint64[1]")
            f.glGetInteger64v(pname, out)
            return out[0]
        out = _ffi.new("GLint[1]")
        f.glGetIntegerv(pname, out)
        if names.startswith("DRAW_BUFFER") and out[0] == E["COLOR_ATTACHMENT0"] \
                and self._default_bound("DRAW_FRAMEBUFFER_BINDING"):
            return E["BACK"]
        if names == "READ_BUFFER" and out[0] == E["COLOR_ATTACHMENT0"] \
                and self._default_bound("READ_FRAMEBUFFER_BINDING"):
            return E["BACK"]
        if names == "IMPLEMENTATION_COLOR_READ_TYPE":
            return self._implementation_read_pair()[1]
        return out[0]

    def _get_bools(self, pname, n):
        out = _ffi.new(f"GLboolean[{n}]")
        self._f.glGetBooleanv(pname, out)
        return [bool(v) for v in out]


# pname value -> its WebGL name, for getParameter
_PNAME_NAMES = {}
for _name, _value in E.items():
    _PNAME_NAMES.setdefault(_value, _name)
# several enums share a value; the getParameter names win
for _name in list(_BINDING_PNAMES) + list(_BOOL_PNAMES) + list(_FLOAT_PNAMES) + \
        list(_INT_ARRAY_PNAMES) + list(_UNSIGNED_PNAMES) + list(_INT64_PNAMES) + \
        ["COLOR_WRITEMASK", "VENDOR", "RENDERER", "VERSION", "SHADING_LANGUAGE_VERSION",
         "UNPACK_FLIP_Y_WEBGL", "UNPACK_PREMULTIPLY_ALPHA_WEBGL",
         "UNPACK_COLORSPACE_CONVERSION_WEBGL", "GENERATE_MIPMAP_HINT"]:
    _PNAME_NAMES[E[_name]] = _name
