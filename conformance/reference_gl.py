"""The reference's GL session: moderngl's EGL context, GL entry points fetched with
eglGetProcAddress and called through cffi in ABI mode (declared on first use), and the
cffi marshalling of numpy data (see reference.py's docstring for the decisions)."""
from __future__ import annotations

import ctypes.util
import os
import re

import cffi
import numpy as np

from . import gles3


class ReferenceUnavailable(RuntimeError):
    """No usable GL driver: the reference side is skipped, and says so."""



_ffi = cffi.FFI()
_ffi.cdef(gles3.TYPEDEFS)
_ffi.cdef("void *eglGetProcAddress(const char *procname);")
_PROTO = re.compile(r"^(.*?)\s*\b(gl\w+)\((.*)\);$")
# name -> "typedef RET (*PFN_name)(ARGS);", declared to cffi on first use (parsing all
# 245 up front costs a second of start-up)
_PFN_DECLS = {}
for _line in gles3.PROTOTYPES.strip().splitlines():
    _ret, _fname, _args = _PROTO.match(_line).groups()
    _PFN_DECLS[_fname] = f"typedef {_ret} (*PFN_{_fname})({_args});"


class _Session:
    """The process-wide GL context and its function table."""

    def __init__(self, device_index, libegl):
        try:
            import moderngl
        except ImportError as exc:
            raise ReferenceUnavailable(f"moderngl is not installed ({exc})") from exc
        libegl = libegl or ctypes.util.find_library("EGL") or "libEGL.so.1"
        kwargs = {"backend": "egl", "libegl": libegl}
        if device_index is not None:
            kwargs["device_index"] = int(device_index)
        try:
            self.mgl = moderngl.create_standalone_context(**kwargs)
            self._egl = _ffi.dlopen(libegl)
        except Exception as exc:  # any failure means: no driver to compare against
            raise ReferenceUnavailable(
                f"no OpenGL driver: EGL context creation failed ({exc})") from exc
        self.device_index = device_index
        self._fns = {}
        self.current = None  # the live WebGL context on this GL context
        self.renderer = self.mgl.info["GL_RENDERER"]
        self.gl_version = self.mgl.info["GL_VERSION"]
        where = "default EGL display" if device_index is None else f"EGL device {device_index}"
        self.describe = f"{self.renderer} / {self.gl_version} ({where})"

    def fn(self, name):
        f = self._fns.get(name)
        if f is None:
            ptr = self._egl.eglGetProcAddress(name.encode())
            if ptr == _ffi.NULL:
                raise ReferenceUnavailable(f"the GL driver lacks {name}")
            _ffi.cdef(_PFN_DECLS[name])
            f = self._fns[name] = _ffi.cast(f"PFN_{name}", ptr)
        return f


_SESSION = None
_SESSION_ERROR = None


def session(device_index=None, libegl=None):
    """The process-wide reference GL session (created on first use)."""
    global _SESSION, _SESSION_ERROR
    if _SESSION is None and _SESSION_ERROR is None:
        if device_index is None:
            device_index = os.environ.get("PYGL_CONFORMANCE_EGL_DEVICE") or None
        libegl = libegl or os.environ.get("PYGL_CONFORMANCE_LIBEGL") or None
        try:
            _SESSION = _Session(device_index, libegl)
        except ReferenceUnavailable as exc:
            _SESSION_ERROR = exc
    if _SESSION is None:
        raise _SESSION_ERROR
    return _SESSION


class _GLFunctions:
    """`gl.glFoo(...)`: the raw entry point; retired contexts refuse every call."""

    def __init__(self, sess):
        self._sess = sess

    def __getattr__(self, name):
        f = self._sess.fn(name)
        setattr(self, name, f)
        return f


class _Retired:
    def __getattr__(self, name):
        raise RuntimeError("this reference WebGL context was retired: a newer context "
                           "took over the process's one GL context")



# -- numpy data as GL pointers ----------------------------------------------------

def _as_array(data):
    """Any ArrayBufferView / BufferSource as a flat contiguous numpy array."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1)
    try:
        return np.frombuffer(memoryview(data), dtype=np.uint8)
    except TypeError:
        raise TypeError(f"expected an ArrayBufferView, got {type(data).__name__}") from None


def _view(data, offset, length):
    arr = _as_array(data)
    end = offset + length if length else arr.size
    return arr[offset:end]


_CTYPES = {"f4": "GLfloat[]", "i4": "GLint[]", "u4": "GLuint[]"}


def _buf(arr):
    """A typed C pointer into a numpy array (cffi checks pointer types)."""
    return _ffi.from_buffer(_CTYPES.get(arr.dtype.str[1:], "char[]"), arr)


def _ptr(arr):
    return _buf(arr) if arr.size else _ffi.NULL
