"""Test support for the WebGL facade tests: hand-built LinkedPrograms and a stand-in
compiler, so program/uniform/draw validation is tested without the GLSL compiler, and a
recording stand-in for pgl_draw_run to inspect what a draw marshals."""
import numpy as np

import pygl
import pygl.glsl
import pygl.webgl.draw
from pygl import constants as GL
from pygl.glsl.program import (Attribute, CompiledShader, FragmentOutput, LinkedProgram,
                               StageCode, Uniform)
from pygl.glsl.vmcode import encode


def attribute(name, location, type=GL.FLOAT_VEC4, regs=None, base_type="float"):
    return Attribute(name=name, type=type, size=1, location=location,
                     regs=regs if regs is not None else [4 * (location + 1)],
                     base_type=base_type)


def uniform(name, type, offset, components, base_type="float", size=1, stride=None):
    return Uniform(name=name, type=type, size=size, offset=offset,
                   stride=stride if stride is not None else components,
                   components=components, base_type=base_type)


def linked(attributes=(), uniforms=(), outputs=None, **extra):
    words = max([u.offset + u.stride * (u.size - 1) + u.components for u in uniforms] + [0])
    code = StageCode(code=encode([("END",)]), nregs=80)
    lp = LinkedProgram(ok=True, info_log="", attributes=list(attributes),
                       uniforms=list(uniforms), uniform_words=words, vs=code, fs=code,
                       position_reg=0,
                       outputs=outputs if outputs is not None else
                       [FragmentOutput(location=0, regs_first=0, base_type="float",
                                       components=4)])
    for k, v in extra.items():
        setattr(lp, k, v)
    return lp


class FakeCompiler:
    """compile_shader: ok unless the source contains "error"; version 300 when the
    source starts with "#version 300 es".  link_program returns self.result (a
    LinkedProgram, or a function of (vs, fs, bindings)) and records the bindings."""

    def __init__(self, result=None):
        self.result = result if result is not None else linked()
        self.bindings = None

    def compile_shader(self, source, stage, webgl_version=2, extensions=frozenset()):
        ok = "error" not in source
        return CompiledShader(stage=stage, version=300 if source.startswith(
            "#version 300 es") else 100, ok=ok,
            info_log="" if ok else "ERROR: 0:1: 'error' : syntax error\n", unit=source)

    def link_program(self, vs, fs, bindings):
        self.bindings = bindings
        return self.result(vs, fs, bindings) if callable(self.result) else self.result


def install(monkeypatch, result=None):
    fake = FakeCompiler(result)
    monkeypatch.setattr(pygl.glsl, "compile_shader", fake.compile_shader, raising=False)
    monkeypatch.setattr(pygl.glsl, "link_program", fake.link_program, raising=False)
    return fake


def make_program(gl, vs_source="void main(){}", fs_source="void main(){}"):
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, vs_source), (gl.FRAGMENT_SHADER, fs_source)):
        sh = gl.createShader(kind)
        gl.shaderSource(sh, src)
        gl.compileShader(sh)
        gl.attachShader(prog, sh)
    gl.linkProgram(prog)
    return prog


class RecordingLib:
    """Stands in for the cffi lib in draw.py: pgl_draw_run records a copy of the
    interesting pgl_draw fields and returns `status`."""

    def __init__(self, real, status=0):
        self._real = real
        self.status = status
        self.draws = []

    def __getattr__(self, name):
        return getattr(self._real, name)

    def pgl_draw_run(self, d):
        rec = {name: getattr(d, name) for name in (
            "mode", "first", "count", "instance_count", "index_size", "indices_size",
            "depth_test", "depth_func", "depth_mask", "stencil_test", "blend_enable",
            "blend_eq_rgb", "blend_eq_alpha", "blend_src_rgb", "blend_dst_rgb",
            "blend_src_alpha", "blend_dst_alpha", "cull_enable", "cull_face",
            "front_face", "scissor_enable", "polygon_offset_enable", "line_width",
            "dither", "rasterizer_discard", "loop_budget", "nvarying", "position_reg",
            "sample_coverage_enable", "sample_coverage_invert", "alpha_to_coverage")}
        rec["viewport"] = list(d.viewport)
        rec["scissor"] = list(d.scissor)
        rec["depth_range"] = list(d.depth_range)
        rec["blend_color"] = list(d.blend_color)
        rec["color_mask"] = list(d.color_mask)
        rec["color_regs"] = list(d.color_regs)
        rec["color_format"] = d.color[0].format
        rec["color_samples"] = d.color[0].samples
        rec["depth_format"] = d.depth.format
        rec["stencil_format"] = d.stencil.format
        rec["stencil"] = [(f.func, f.ref, f.value_mask, f.write_mask, f.sfail, f.dpfail,
                           f.dppass) for f in d.stencil_face]
        rec["attribs"] = [
            {k: getattr(a, k) for k in ("enabled", "type", "size", "normalized",
                                        "integer", "stride", "offset", "divisor",
                                        "data_size", "reg")} | {
                "constant": list(a.constant)} for a in d.attribs]
        if d.index_size:
            rec["indices"] = bytes(self._real_ffi.buffer(d.indices, d.indices_size))
        rec["uniforms"] = [d.vs.uniforms[i] for i in range(d.vs.nuniforms)]
        self.draws.append(rec)
        d.stats.stages = 1 | 2
        d.stats.vertices_shaded = d.count
        return self.status


def record_draws(monkeypatch, status=0):
    from pygl._core import ffi, lib
    rec = RecordingLib(lib, status)
    rec._real_ffi = ffi
    monkeypatch.setattr(pygl.webgl.draw, "lib", rec)
    return rec


def f32_bits(*values):
    return [int(w) for w in np.array(values, dtype=np.float32).view(np.uint32)]
