"""The cffi binding: loads the compiled C core and checks that it matches this package.

Marshalling of one draw's state into pgl_draw lives in pygl/webgl/ (it knows the GL
state); this module only owns the loaded library.
"""
import os

from . import __version__

try:
    from _pygl_c import ffi, lib
except ImportError as e:  # pragma: no cover - only without a build
    raise ImportError(
        "pygl's C core (_pygl_c) is not built: run `pip install .` "
        "(or `python setup.py build_ext --inplace` in a checkout)") from e

_c_version = ffi.string(lib.pgl_version()).decode()
if _c_version != __version__:
    raise ImportError(
        f"pygl {__version__} found a C core built as {_c_version}: rebuild it "
        "(`pip install .` or `python setup.py build_ext --inplace`)")

# the CPUs this process may run on (its affinity where the OS has one), at most 8
_CPU_THREADS = min(len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                   else os.cpu_count() or 1, 8)


def draw_threads():
    """Threads a draw may use (pgl_draw.threads): PYGL_THREADS when it is an integer >= 1
    (read at each draw, so a program or test may change it), else the CPU count capped
    at 8 (looked up once; C's own lookup costs about 5 us a draw)."""
    env = os.environ.get("PYGL_THREADS", "")
    return int(env) if env.isdigit() and int(env) >= 1 else _CPU_THREADS


__all__ = ["draw_threads", "ffi", "lib"]
