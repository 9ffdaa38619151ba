"""Linking: interface matching, locations, the uniform layout and reflection names,
fragment outputs, and dead-output removal across stages."""
from pygl.glsl import compile_shader, link_program
from pygl.glsl.vmcode import listing

V3 = "#version 300 es\n"
FS100 = "precision mediump float;\n"


def link(vs, fs, bindings=None):
    v, f = compile_shader(vs, "vertex"), compile_shader(fs, "fragment")
    assert v.ok, v.info_log
    assert f.ok, f.info_log
    return link_program(v, f, bindings or {})


def link_error(vs, fs, bindings=None):
    p = link(vs, fs, bindings)
    assert not p.ok
    assert p.info_log.startswith("ERROR: ")
    return p.info_log


def test_varying_type_mismatch():
    assert "different types" in link_error(
        "varying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = vec4(0.0); }",
        FS100 + "varying vec2 v;\nvoid main() { gl_FragColor = vec4(v, 0.0, 1.0); }")


def test_fragment_input_not_written_by_vertex_shader():
    vs = "void main() { gl_Position = vec4(0.0); }"
    assert "'v'" in link_error(vs, FS100 + "varying vec2 v;\nvoid main() { gl_FragColor = vec4(v, 0.0, 1.0); }")
    p = link(vs, FS100 + "varying vec2 v;\nvoid main() { gl_FragColor = vec4(1.0); }")
    assert p.ok and p.vs_varying_regs == []


def test_interpolation_must_match_in_300():
    vs = V3 + "flat out float v;\nvoid main() { v = 1.0; gl_Position = vec4(0.0); }"
    fs = V3 + "precision mediump float;\nin float v;\nout vec4 o;\nvoid main() { o = vec4(v); }"
    assert "interpolation" in link_error(vs, fs)
    fs_flat = fs.replace("in float v", "flat in float v")
    p = link(vs, fs_flat)
    assert p.ok and p.varying_interp == [1]


def test_version_mismatch():
    assert "versions" in link_error(V3 + "void main() { gl_Position = vec4(0.0); }",
                                    FS100 + "void main() { gl_FragColor = vec4(1.0); }")


def test_uniform_type_mismatch_between_stages():
    assert "uniform 'u'" in link_error(
        "uniform vec4 u;\nvoid main() { gl_Position = u; }",
        FS100 + "uniform vec3 u;\nvoid main() { gl_FragColor = vec4(u, 1.0); }")


def test_uniform_precision_must_match_between_stages():
    # the vertex default is highp, the fragment one mediump here: a WebGL link error
    assert "precisions of uniform 'u'" in link_error(
        "uniform vec4 u;\nvoid main() { gl_Position = u; }",
        FS100 + "uniform vec4 u;\nvoid main() { gl_FragColor = u; }")
    assert "precisions of uniform 's'" in link_error(
        "struct S { mediump float f; };\nuniform S s;\nvoid main() { gl_Position = vec4(s.f); }",
        FS100 + "struct S { highp float f; };\nuniform S s;\nvoid main() { gl_FragColor = vec4(s.f); }")


def test_shared_uniform_is_one_entry_and_inactive_ones_are_absent():
    p = link("uniform vec4 u;\nuniform float unused;\nvoid main() { gl_Position = u; }",
             FS100 + "uniform highp vec4 u;\nuniform float w;\nvoid main() { gl_FragColor = u * w; }")
    assert [(u.name, u.offset, u.components) for u in p.uniforms] == [("u", 0, 4), ("w", 4, 1)]
    assert p.uniform_words == 5


def test_uniform_reflection_names_follow_webgl():
    vs = ("struct S { float f; vec2 g[2]; };\nuniform S s;\nuniform S sa[2];\n"
          "uniform mat3 m[2];\nuniform bool b;\nuniform ivec2 iv;\n"
          "void main() { gl_Position = vec4(s.f + sa[1].g[1].x + m[1][0][0] + float(iv.x), "
          "b ? 1.0 : 0.0, 0.0, 1.0); }")
    p = link(vs, FS100 + "void main() { gl_FragColor = vec4(1.0); }")
    got = [(u.name, u.size, u.offset, u.stride, u.components, u.base_type, hex(u.type))
           for u in p.uniforms]
    assert got == [
        ("s.f", 1, 0, 1, 1, "float", "0x1406"),
        ("s.g[0]", 2, 1, 2, 2, "float", "0x8b50"),
        ("sa[0].f", 1, 5, 1, 1, "float", "0x1406"),
        ("sa[0].g[0]", 2, 6, 2, 2, "float", "0x8b50"),
        ("sa[1].f", 1, 10, 1, 1, "float", "0x1406"),
        ("sa[1].g[0]", 2, 11, 2, 2, "float", "0x8b50"),
        ("m[0]", 2, 15, 9, 9, "float", "0x8b5b"),
        ("b", 1, 33, 1, 1, "bool", "0x8b56"),
        ("iv", 1, 34, 2, 2, "int", "0x8b53"),
    ]
    assert p.uniform_words == 36


ATTRS_VS = ("attribute vec4 a;\nattribute mat4 m;\nattribute vec2 b;\n"
            "void main() { gl_Position = m * a + vec4(b, 0.0, 0.0); }")


def test_attribute_locations_assigned_bound_and_consecutive_for_matrices():
    p = link(ATTRS_VS, FS100 + "void main() { gl_FragColor = vec4(1.0); }")
    locs = {a.name: (a.location, len(a.regs)) for a in p.attributes}
    assert locs == {"a": (0, 1), "m": (1, 4), "b": (5, 1)}
    p = link(ATTRS_VS, FS100 + "void main() { gl_FragColor = vec4(1.0); }", {"m": 2, "b": 0})
    locs = {a.name: a.location for a in p.attributes}
    assert locs == {"a": 1, "m": 2, "b": 0}
    m = [a for a in p.attributes if a.name == "m"][0]
    assert len(set(m.regs)) == 4 and m.type == 0x8B5C


def test_attribute_aliasing_and_limits():
    fs = FS100 + "void main() { gl_FragColor = vec4(1.0); }"
    assert "alias" in link_error(ATTRS_VS, fs, {"m": 0, "a": 3})
    assert "exceeds" in link_error(ATTRS_VS, fs, {"m": 14})


def test_explicit_locations_300():
    vs = (V3 + "layout(location = 4) in vec4 p;\nin vec4 q;\n"
          "void main() { gl_Position = p + q; }")
    fs = V3 + "precision mediump float;\nlayout(location = 2) out vec4 c;\nvoid main() { c = vec4(1.0); }"
    p = link(vs, fs, {"p": 0})
    assert {a.name: a.location for a in p.attributes} == {"p": 4, "q": 0}
    assert [(o.location, o.components) for o in p.outputs] == [(2, 4)]


def test_fragment_outputs():
    vs = "void main() { gl_Position = vec4(0.0); }"
    p = link(vs, FS100 + "void main() { gl_FragData[0] = vec4(1.0); }")
    assert p.ok and [o.location for o in p.outputs] == [0] and not p.frag_color_broadcast
    vs3 = V3 + "void main() { gl_Position = vec4(0.0); }"
    fs = V3 + "precision mediump float;\nout vec4 a;\nout vec4 b;\nvoid main() { a = b = vec4(1.0); }"
    assert "layout(location)" in link_error(vs3, fs)
    fs = V3 + "precision mediump float;\nlayout(location=0) out vec4 a;\n" \
        "layout(location=1) out ivec2 b[2];\nvoid main() { a = vec4(1.0); b[1] = ivec2(3); }"
    p = link(vs3, fs)
    assert [(o.location, o.base_type, o.components) for o in p.outputs] == \
        [(0, "float", 4), (1, "int", 2), (2, "int", 2)]


def test_unread_vertex_outputs_are_dropped_with_their_code():
    vs = ("attribute vec4 p;\nvarying vec4 used;\nvarying vec4 unused;\n"
          "void main() { used = p * 2.0; unused = sin(p); gl_Position = p; }")
    fs = FS100 + "varying vec4 used;\nvarying vec4 unused;\nvoid main() { gl_FragColor = used.xyzx; }"
    p = link(vs, fs)
    assert len(p.vs_varying_regs) == 3          # used.w is never read either
    text = listing(p.vs.code)
    assert "FSIN" not in text and text.count("FMUL") == 3


def test_gl_position_not_written_still_links():
    p = link("void main() { }", FS100 + "void main() { gl_FragColor = vec4(1.0); }")
    assert p.ok and p.position_reg >= 0


def test_special_registers():
    vs = V3 + "void main() { gl_PointSize = float(gl_VertexID); gl_Position = vec4(gl_InstanceID); }"
    fs = (V3 + "precision mediump float;\nout vec4 o;\nvoid main() { if (!gl_FrontFacing) discard; "
          "o = vec4(gl_FragCoord.xy, gl_PointCoord); gl_FragDepth = 0.5; }")
    p = link(vs, fs)
    regs = [p.vertex_id_reg, p.instance_id_reg, p.point_size_reg, p.frag_coord_reg,
            p.front_facing_reg, p.point_coord_reg, p.frag_depth_reg, p.discard_reg]
    assert all(r >= 0 for r in regs), regs
    assert len(set(regs[3:])) == 5


def test_missing_main_and_failed_shader():
    v = compile_shader("void main() {", "vertex")
    f = compile_shader(FS100 + "void main() { gl_FragColor = vec4(1.0); }", "fragment")
    p = link_program(v, f, {})
    assert not p.ok and "did not compile" in p.info_log


def test_uniform_and_varying_vector_limits():
    fs = FS100 + "void main() { gl_FragColor = vec4(1.0); }"
    assert link("uniform vec4 u[256];\nuniform vec4 unused[100];\n"
                "void main() { gl_Position = u[0]; }", fs).ok
    assert "too many uniforms in the vertex shader" in link_error(
        "uniform float u[257];\nuniform int k;\nvoid main() { gl_Position = vec4(u[k]); }", fs)
    many = "".join(f"uniform float f{i};\n" for i in range(400))   # packs 4 to a row
    assert link(many + "void main() { float s = 0.0; " +
                "".join(f"s += f{i}; " for i in range(400)) + "gl_Position = vec4(s); }", fs).ok
    vary = "varying vec4 v[16];\n"
    assert "too many varyings" in link_error(
        vary + "void main() { for (int i = 0; i < 16; i++) v[i] = vec4(1.0); "
        "gl_Position = vec4(0.0); }",
        FS100 + vary + "void main() { gl_FragColor = v[15] + v[3]; }")


def test_called_prototype_without_body_fails_at_link():
    p = link("float f(float x);\nvoid main() { gl_Position = vec4(f(1.0)); }",
             FS100 + "void main() { gl_FragColor = vec4(1.0); }")
    assert not p.ok and "never defined: f" in p.info_log
    assert link("float f(float x);\nvoid main() { gl_Position = vec4(1.0); }",
                FS100 + "void main() { gl_FragColor = vec4(1.0); }").ok


def test_static_use_of_an_unwritten_input_fails_even_when_dead():
    vs = "void main() { gl_Position = vec4(0.0); }"
    assert "'v'" in link_error(vs, FS100 + "varying float v;\n"
                               "void main() { float dead = v; gl_FragColor = vec4(1.0); }")


def test_discard_only_in_an_uncalled_function_is_no_discard():
    vs = "void main() { gl_Position = vec4(0.0); }"
    p = link(vs, FS100 + "void f() { discard; }\nvoid main() { gl_FragColor = vec4(1.0); }")
    assert p.discard_reg == -1
    p = link(vs, FS100 + "uniform bool b;\nvoid main() { if (b) discard; gl_FragColor = vec4(1.0); }")
    assert p.discard_reg >= 0
    p = link(vs, FS100 + "uniform int k;\nvoid main() { float a[4]; for (int i = 0; i < 4; i++) "
             "{ a[i] = float(i); if (a[i] > 2.0) discard; } gl_FragColor = vec4(a[2]); }")
    assert p.discard_reg >= 0
