"""pygl's GLSL ES 1.00 / 3.00 compiler: preprocess -> lex -> parse -> check -> lower to
IR (at compile time) -> optimize -> allocate registers -> VM code (at link time, when
both stages are known).  The result types are the contract in program.py.

Bad shader input never raises: errors go into the info log with ok=False.
"""
import sys

from .checker import check
from .diagnostics import Diagnostics
from .lexer import MAX_TOKEN_LENGTH, MAX_TOKEN_LENGTH_WEBGL1
from .limitations import validate as validate_limitations
from .linker import link
from .lower import lower
from .lower_builtins import Unsupported
from .parser import parse
from .preprocessor import preprocess
from .program import CompiledShader, LinkedProgram

__all__ = ["compile_shader", "link_program", "CompiledShader", "LinkedProgram"]

# GLSL extensions every WebGL 2 context allows: ES 3.0 has derivatives built in, and
# Chrome (ANGLE's WebGL 2 validator) accepts `#extension GL_OES_standard_derivatives` in
# ESSL 1.00 shaders of a WebGL 2 context without getExtension (which returns null there).
WEBGL2_EXTENSIONS = frozenset(["GL_OES_standard_derivatives"])

# Compiles are pure functions of (source, stage, webgl_version, extensions): a repeated
# compile is a dict lookup
# (issue 4: under 1 ms when the same sources come again).  Bounded so a page that
# generates shaders cannot grow it without limit.
_CACHE_MAX = 256
_compile_cache = {}
_link_cache = {}


def _bounded_put(cache, key, value):
    if len(cache) >= _CACHE_MAX:
        cache.pop(next(iter(cache)))
    cache[key] = value


def compile_shader(source: str, stage: str, webgl_version: int = 2,
                   extensions=frozenset()) -> CompiledShader:
    """Compiles one shader; stage is "vertex" or "fragment"; webgl_version (1 or 2)
    is the context's, which sets WebGL's token-length limit; extensions: the GLSL
    extension names the context allows besides WEBGL2_EXTENSIONS in WebGL 2 (in WebGL
    1: "GL_OES_standard_derivatives" once OES_standard_derivatives is enabled): only
    these may be #extension-enabled, and only these are predefined as macros (GLSL ES
    1.00 / 3.00 section 3.4)."""
    extensions = frozenset(extensions) | (WEBGL2_EXTENSIONS if webgl_version == 2
                                          else frozenset())
    key = (source, stage, webgl_version, extensions)
    hit = _compile_cache.get(key)
    if hit is None:
        hit = _compile(source, stage, webgl_version, extensions)
        _bounded_put(_compile_cache, key, hit)
    return hit


# The passes recurse over the tree; the parser bounds nesting at parser.MAX_DEPTH,
# which needs more Python frames than the default limit (about 17 per nested
# parenthesis in the expression grammar).
_RECURSION_LIMIT = 20000


def _compile(source, stage, webgl_version, extensions):
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, _RECURSION_LIMIT))
    try:
        return _compile_passes(source, stage, webgl_version, extensions)
    finally:
        sys.setrecursionlimit(old)


def _compile_passes(source, stage, webgl_version, extensions):
    diag = Diagnostics()
    limit = MAX_TOKEN_LENGTH_WEBGL1 if webgl_version == 1 else MAX_TOKEN_LENGTH
    pp = preprocess(source, stage, diag, extensions, limit, webgl_version)
    unit = None
    tu = parse(pp.tokens, diag) if not diag.has_errors else None
    if tu is not None:
        unit = check(tu, diag, pp.version, stage, pp.extensions)
        if pp.version == 100 and not diag.has_errors:
            validate_limitations(tu, diag, stage)
    code = None
    if unit is not None and not diag.has_errors:
        if unit.main is None:
            # GLSL makes this a link error; ANGLE (what a browser runs) fails the
            # compile already, with this message
            diag.global_error("Missing main()")
        elif not unit.undefined:      # else the link fails; there is nothing to inline
            try:
                code = lower(unit)
            except Unsupported as e:
                diag.error(e.line, e.name, e.message)
    ok = not diag.has_errors
    return CompiledShader(stage=stage, version=pp.version, ok=ok, info_log=diag.log(),
                          unit=(unit, code) if ok else None)


def link_program(vs: CompiledShader, fs: CompiledShader, attrib_bindings: dict) -> LinkedProgram:
    """Links a vertex and a fragment shader; attrib_bindings: name -> location from
    bindAttribLocation."""
    key = (id(vs), id(fs), tuple(sorted((attrib_bindings or {}).items())))
    hit = _link_cache.get(key)
    if hit is not None and hit[0] is vs and hit[1] is fs:
        return hit[2]
    prog = link(vs, fs, attrib_bindings)
    _bounded_put(_link_cache, key, (vs, fs, prog))
    return prog
