"""Semantic analysis: scopes, types, qualifiers, precision, constants (GLSL ES 1.00 /
3.00 chapters 4-6).  A visitor over the parser's AST that annotates every expression
with `type`, `const` (folded value or None) and `sym`, and reports errors the way
ANGLE words them.  ES has no implicit conversions: every operator's operand types are
matched exactly (§5.9).

Expressions are checked by the ExpressionChecker mixin (check_expr.py).  The result is
a Unit (symbols.py), the checked program lower.py consumes.
"""
from . import ast
from .builtins import DRAW_BUFFERS, builtin_functions, builtin_variables, function_extension
from .check_expr import ExpressionChecker
from .symbols import Func, TypeSym, Unit, Var
from .types import BOOL, FLOAT, INT, TYPE_NAMES, TYPES_300, UINT, VOID, StructDef, Type
from .uniform_blocks import UniformBlock, data_size

STORAGE = ("const", "attribute", "varying", "uniform", "in", "out", "inout")
INTERP = ("flat", "smooth")
PRECISION_WORDS = ("highp", "mediump", "lowp")
MAX_WORDS = 1 << 14      # scalar words of one variable (a browser refuses far less)
MAX_CALL_DEPTH = 256
_FRAG_OUTPUTS = ("gl_FragColor", "gl_FragData")
MAX_BLOCK_BYTES = 65536  # MAX_UNIFORM_BLOCK_SIZE (webgl/context.py reports the same)


class Checker(ExpressionChecker):
    def __init__(self, diag, version, stage, extensions=None):
        self.diag, self.version, self.stage = diag, version, stage
        self.unit = Unit(version, stage)
        self.extensions = extensions or {}
        # An extension's functions and variables exist while it is enabled (GLSL ES 1.00
        # §3.4); with 'warn' every use of one of its functions is a warning.  Every
        # extension a WebGL context offers to 1.00 shaders is for fragment shaders
        # (3.00 has what they add built in).
        on = frozenset(n for n, b in self.extensions.items()
                       if b in ("enable", "require", "warn")) \
            if version == 100 and stage == "fragment" else frozenset()
        # EXT_draw_buffers, as ANGLE applies it: where a 1.00 shader could enable
        # GL_EXT_draw_buffers (a WebGL 1 context with WEBGL_draw_buffers) and does not,
        # gl_FragColor writes draw buffer 0 only; elsewhere it goes to every draw buffer
        # (the linker's frag_color_broadcast)
        self.unit.frag_color_to_all = DRAW_BUFFERS in on or \
            DRAW_BUFFERS not in self.extensions
        self.builtin_funcs = builtin_functions(version, stage, on)
        warned = {n for n in on if self.extensions[n] == "warn"}
        self.warn_on_use = {f.name: function_extension(f)
                            for fs in self.builtin_funcs.values() for f in fs
                            if function_extension(f) in warned}
        self.scopes = [{}]
        self.precision = [{"int": "mediump" if stage == "fragment" else "highp",
                           "float": None if stage == "fragment" else "highp",
                           "sampler2D": "lowp", "samplerCube": "lowp"}]
        self.func = None            # Func being checked
        self.loop_depth = 0
        self.switch_depth = 0
        self.user_funcs = {}        # name -> [Func]
        self.block_names = set()    # uniform block names (nothing else may take them)
        self.block_row_major = False  # set by `layout(row_major) uniform;` (§4.3.8.3)
        self.block_base = None      # the Ident a member selection applies to (check_expr)
        variables = builtin_variables(version, stage, on, frozenset(self.extensions))
        for name, (t, access, value) in variables.items():
            kind = {"in": "builtin_in", "out": "builtin_out", "const": "builtin_const"}[access]
            v = Var(name, t, kind, 0, "highp")
            if value is not None:
                v.const = [value]
            v.readonly = access != "out"
            self.scopes[0][name] = v
        self.scopes[0]["gl_DepthRange"] = depth_range_var()
        self.scopes.append({})      # the shader's global scope

    def ex_Ident(self, e):
        t = super().ex_Ident(e)
        # GLSL ES 1.00 §7.2: not both gl_FragColor and gl_FragData; reported at each
        # use once both are used, as ANGLE does (the log needs a line: 0:LINE)
        b = self.unit.builtins
        if e.name in _FRAG_OUTPUTS and all(n in b for n in _FRAG_OUTPUTS):
            self.error(e.line, e.name, "cannot use both gl_FragData and gl_FragColor")
        return t

    def bind_call(self, e, f, arg_types):
        if f.builtin and f.name in self.warn_on_use:
            self.warning(e.line, self.warn_on_use[f.name], "extension is being used")  # ANGLE
        return super().bind_call(e, f, arg_types)

    # ---- diagnostics ---------------------------------------------------------------
    def error(self, line, token, msg):
        self.diag.error(line, token, msg)

    def warning(self, line, token, msg):
        self.diag.warning(line, token, msg)

    # ---- scopes --------------------------------------------------------------------
    def push(self):
        self.scopes.append({})
        self.precision.append({})

    def pop(self):
        self.scopes.pop()
        self.precision.pop()

    def lookup(self, name):
        for s in reversed(self.scopes):
            if name in s:
                return s[name]
        return None

    def declare(self, name, sym, line):
        scope = self.scopes[-1]
        if name.startswith("gl_"):
            self.error(line, name, "reserved built-in name")       # §3.8
            return False
        if "__" in name:
            self.error(line, name, "identifiers containing two consecutive underscores (__) "
                       "are reserved as possible future keywords")
            return False
        if name.startswith("webgl_") or name.startswith("_webgl_"):
            self.error(line, name, "identifiers starting with webgl_ or _webgl_ are reserved")
            return False
        if name in scope or (len(self.scopes) == 2 and name in self.block_names):
            # GLSL ES 3.00 §4.3.7: a block name is used at global scope for nothing else
            self.error(line, name, "redefinition")
            return False
        scope[name] = sym
        return True

    def default_precision(self, base):
        for p in reversed(self.precision):
            if base in p:
                return p[base]
        return None

    # ---- entry -----------------------------------------------------------------------
    def check(self, tu):
        for d in tu.decls:
            self.external(d)
        self.finish()
        return self.unit

    def external(self, d):
        if isinstance(d, ast.FunctionDecl):
            self.function(d)
        elif isinstance(d, ast.VarDecl):
            self.var_decl(d, top=True)
        elif isinstance(d, ast.Precision):
            self.precision_stmt(d)
        elif isinstance(d, ast.InvariantDecl):
            self.invariant_decl(d)
        elif isinstance(d, ast.InterfaceBlock):
            self.uniform_block(d)
        else:  # pragma: no cover - parser produces nothing else at top level
            raise AssertionError(d)

    # ---- uniform blocks (GLSL ES 3.00 §4.3.7) ---------------------------------------
    def block_layout(self, layout, line, member):
        """The row_major flag a layout qualifier on a block (or on `uniform;`, or on a
        member when `member`) gives, None when it says nothing; errors for the rest.
        WebGL 2 supports std140 only (WebGL 2.0 §5, as the WebGL dEQP case linkage.test
        uniform.block.layout_qualifier_mismatch_2 requires): shared and packed are
        compile errors."""
        row_major = None
        for word in (layout or {}):
            if word in ("row_major", "column_major"):
                row_major = word == "row_major"
            elif word == "std140" and not member:
                continue
            elif word in ("shared", "packed") and not member:
                self.error(line, word, "only the std140 uniform block layout is supported "
                           "in WebGL 2")
            else:
                self.error(line, word, "invalid layout qualifier for a uniform block")
        return row_major

    def uniform_block(self, d):
        """Checks a uniform block declaration, lays it out (uniform_blocks.py) and
        declares its members (or its instance) so that uses type-check."""
        if self.version == 100:
            self.error(d.line, d.name, "interface blocks are supported in GLSL ES 3.00 only")
            return
        q = self.qualifiers(d.qualifiers, "global")
        if q["storage"] != "uniform" or q["invariant"] or q["precision"] or q["interp"]:
            self.error(d.line, d.name, "only uniform blocks are allowed, with layout "
                       "qualifiers only")
            return
        if d.name in self.block_names:
            self.error(d.line, d.name, "redefinition of an interface block name")
            return
        if d.name in self.scopes[1]:
            self.error(d.line, d.name, "redefinition")
            return
        if d.name.startswith("gl_") or d.name.startswith("webgl_") or \
                d.name.startswith("_webgl_") or "__" in d.name:
            self.error(d.line, d.name, "reserved name")
            return
        self.block_names.add(d.name)
        row_major = self.block_layout(q["layout"], d.line, False)
        if row_major is None:
            row_major = self.block_row_major
        members, names = [], set()
        for m in d.members:
            r = self.block_member_type(m)
            if r is None:
                return
            t, mq = r
            rm = self.block_layout(mq["layout"], m.line, True)
            self.check_precision(t, mq["precision"] or m.type_spec.precision, m.line,
                                 m.declarators[0].name if m.declarators else "")
            for decl in m.declarators:
                ft = t
                if decl.array is not None:
                    if t.is_array:
                        self.error(decl.line, decl.name, "array of arrays is not allowed")
                        return
                    n = self.array_size(decl.array, decl.line)
                    if n is None or n == -1:
                        self.error(decl.line, decl.name, "block member arrays must be sized")
                        return
                    ft = t.with_array(n)
                if decl.name in names:
                    self.error(decl.line, decl.name, "duplicate member name in a block")
                    return
                names.add(decl.name)
                members.append((decl.name, ft, row_major if rm is None else rm))
        if not members:
            self.error(d.line, d.name, "uniform blocks must have at least one member")
            return
        array = None
        if d.instance is not None and d.instance.array is not None:
            array = self.array_size(d.instance.array, d.line)
            if array is None or array == -1:
                self.error(d.line, d.instance.name, "arrays of uniform blocks must be sized")
                return
        if data_size(members) > MAX_BLOCK_BYTES:
            self.error(d.line, d.name, "uniform block exceeds MAX_UNIFORM_BLOCK_SIZE")
            return
        blk = UniformBlock(d.name, None if d.instance is None else d.instance.name, array,
                           members, row_major, d.line)
        if d.instance is None:
            for i, (name, ft, _) in enumerate(members):
                v = Var(name, ft, "uniform", d.line, "highp")
                v.readonly, v.block = True, (blk, i)
                if not self.declare(name, v, d.line):
                    return
        else:
            t = Type("struct", struct=StructDef(d.name, [(n, ft) for n, ft, _ in members],
                                                d.line))
            v = Var(d.instance.name, t if array is None else t.with_array(array), "uniform",
                    d.line, "highp")
            v.readonly, v.block, v.block_instance = True, (blk, None), True
            if not self.declare(d.instance.name, v, d.line):
                return
        self.unit.blocks.append(blk)

    def block_member_type(self, m):
        mq = self.qualifiers(m.qualifiers, "global")
        if mq["storage"] not in (None, "uniform") or mq["invariant"] or mq["interp"] \
                or mq["centroid"]:
            self.error(m.line, m.qualifiers[0][0], "invalid qualifier on a block member")
            return None
        if m.type_spec.struct is not None:
            self.error(m.line, "struct", "structure definitions cannot be nested in a block")
            return None
        t = self.resolve_type(m.type_spec)
        if t is None:
            return None
        if t.contains(lambda x: x.is_sampler):
            self.error(m.line, str(t), "samplers cannot be members of a uniform block")
            return None
        return t, mq

    def finish(self):
        main = [f for f in self.user_funcs.get("main", []) if f.defn is not None]
        self.unit.main = main[0] if main else None
        if not self.check_recursion() and self.unit.main is not None:
            self.unit.undefined = self.undefined_calls(self.unit.main)
            self.check_call_depth(self.unit.main)

    def check_call_depth(self, main):
        """Browsers bound the call stack (ANGLE: 256 deep); it also bounds inlining's
        recursion here.  The graph is acyclic (checked before), so depth is a longest
        path, computed without recursion."""
        depth, order, stack = {}, [], [(main, False)]
        while stack:
            f, done = stack.pop()
            if done:
                depth[f] = 1 + max((depth[g] for g in f.callees), default=0)
                continue
            if f in depth or f in order:
                continue
            order.append(f)
            stack.append((f, True))
            stack.extend((g, False) for g in f.callees if g not in depth)
        if depth.get(main, 0) > MAX_CALL_DEPTH:
            self.error(main.line, main.name, "Call stack too deep")

    @staticmethod
    def undefined_calls(main):
        """Names of functions main reaches that have a prototype but no body: a link
        error (GLSL ES 3.00 §6.1), so the compile itself succeeds."""
        seen, todo, missing = set(), [main], []
        while todo:
            f = todo.pop()
            if f in seen:
                continue
            seen.add(f)
            if f.defn is None:
                missing.append(f.name)
            todo.extend(f.callees)
        return sorted(missing)

    def check_recursion(self):
        """Static recursion is an error (GLSL ES 1.00 §6.1, 3.00 §6.1)."""
        state = {}

        def visit(f, chain):
            if state.get(f) == 1:
                names = " -> ".join(g.name for g in chain + [f])
                self.error(f.line, f.name, f"Recursive function call in the following call "
                           f"chain: {names}")
                return True
            if state.get(f) == 2:
                return False
            state[f] = 1
            for g in f.callees:
                if visit(g, chain + [f]):
                    return True
            state[f] = 2
            return False

        for fs in self.user_funcs.values():
            for f in fs:
                if visit(f, []):
                    return True
        return False

    # ---- qualifiers ----------------------------------------------------------------
    def qualifiers(self, quals, where):
        """Validates a qualifier list; returns a dict of what it says.  where: "global",
        "local", "param", "struct"."""
        q = {"storage": None, "precision": None, "interp": None, "invariant": False,
             "const": False,
             "centroid": False, "layout": None, "line": quals[0][2] if quals else 0}
        rank100 = {"invariant": 0, "storage": 1, "precision": 2}
        rank300 = {"layout": 0, "invariant": 1, "interp": 2, "centroid": 3, "storage": 3,
                   "precision": 4}
        last = -1
        for word, args, line in quals:
            cls = ("storage" if word in STORAGE else "precision" if word in PRECISION_WORDS
                   else "interp" if word in INTERP else word)
            if self.version == 100 and word in ("in", "out", "inout") and where != "param":
                self.error(line, word, "storage qualifier supported in GLSL ES 3.00 only")
            rank = (rank100 if self.version == 100 else rank300).get(cls, 0)
            if rank < last:
                self.error(line, word, "qualifiers are in the wrong order")
            last = rank
            key = "layout" if cls == "layout" else cls
            if where == "param" and word == "const":
                # the parameter-type qualifier: before in/out/inout and the precision
                if q["storage"] is not None or q["precision"] is not None:
                    self.error(line, word, "qualifiers are in the wrong order")
                q["const"] = True
                last = rank
                continue
            if cls in ("storage", "precision", "interp") and q[key] is not None:
                self.error(line, word, f"multiple {cls} qualifiers")
            if cls == "storage":
                q["storage"] = word
            elif cls == "precision":
                q["precision"] = word
            elif cls == "interp":
                q["interp"] = word
            elif cls == "invariant":
                q["invariant"] = True
            elif cls == "centroid":
                q["centroid"] = True
            elif cls == "layout":
                q["layout"] = self.layout_ids(args, line)
        if where == "struct":
            for word, _, line in quals:
                if word not in PRECISION_WORDS:
                    self.error(line, word, "only precision qualifiers are allowed on struct "
                               "members")
        return q

    def layout_ids(self, ids, line):
        out = {}
        for name, value, ln in ids:
            if name == "location":
                if value is None:
                    self.error(ln, name, "location requires an argument")
                out["location"] = value
            elif name in ("std140", "shared", "packed", "row_major", "column_major"):
                out[name] = True
            else:
                self.error(ln, name, "invalid layout qualifier")
        return out

    # ---- types ---------------------------------------------------------------------
    def resolve_type(self, spec):
        """TypeSpec -> Type (None on error); declares an inline struct."""
        if spec.struct is not None:
            t = self.struct(spec.struct)
        else:
            name = spec.name
            if name in TYPE_NAMES:
                if self.version == 100 and name in TYPES_300:
                    self.error(spec.line, name, "type supported in GLSL ES 3.00 only")
                    return None
                t = TYPE_NAMES[name]
            else:
                sym = self.lookup(name)
                if not isinstance(sym, TypeSym):
                    self.error(spec.line, name, "not a type")   # pragma: no cover - parser
                    return None
                t = sym.type
        if spec.array is not None:
            n = self.array_size(spec.array, spec.line)
            if n is None:
                return None
            t = t.with_array(n)
        return t

    def array_size(self, expr, line):
        """Array sizes are integral constant expressions > 0 (§4.1.9); -1 = unsized."""
        if expr == -1:
            return -1
        t = self.expr(expr)
        if t is None:
            return None
        if t not in (INT, UINT) or expr.const is None:
            self.error(line, "", "array size must be a constant integer expression")
            return None
        n = expr.const[0]
        if n <= 0:
            self.error(line, "", "array size must be greater than zero")
            return None
        if n > MAX_WORDS:
            self.error(line, "", "array size too large")
            return None
        return n

    def too_large(self, t, line, name):
        """Values live in VM registers: a variable past MAX_WORDS words is refused."""
        if t.words() > MAX_WORDS:
            self.error(line, name, "variable too large")
            return True
        return False

    def struct(self, spec):
        fields = []
        names = set()
        precisions = {}
        for m in spec.members:
            mq = self.qualifiers(m.qualifiers, "struct")
            ft = self.resolve_type(m.type_spec)
            if ft is None:
                continue
            if ft.base == "void":
                self.error(m.line, "void", "illegal use of type 'void'")
            for d in m.declarators:
                t = ft
                if d.array is not None:
                    if t.is_array:
                        self.error(d.line, d.name, "array of arrays is not allowed")
                        continue
                    n = self.array_size(d.array, d.line)
                    if n is None:
                        continue
                    if n == -1:
                        self.error(d.line, d.name, "implicitly sized arrays are not allowed "
                                   "in structs")
                        continue
                    t = t.with_array(n)
                if d.name in names:
                    self.error(d.line, d.name, "duplicate field name in structure")
                names.add(d.name)
                fields.append((d.name, t))
                self.check_precision(t, mq["precision"] or m.type_spec.precision, d.line,
                                     d.name)
                precisions[d.name] = self.effective_precision(
                    t, mq["precision"] or m.type_spec.precision)
        if not fields:
            self.error(spec.line, spec.name or "", "structures must have at least one member")
        sdef = StructDef(spec.name or "", fields, spec.line, precisions)
        t = Type("struct", struct=sdef)
        if spec.name is not None:
            self.declare(spec.name, TypeSym(t, spec.line), spec.line)
        return t

    def needs_precision(self, t):
        base = t
        while base.is_array:
            base = base.element()
        return base.base if base.base in ("float", "int") or base.is_sampler else None

    def effective_precision(self, t, prec):
        base = self.needs_precision(t)
        return None if base is None else prec or self.default_precision(base)

    def check_precision(self, t, prec, line, name):
        """A float declaration with no precision in a fragment shader with no default
        float precision is an error (GLSL ES 1.00 §4.5.3, 3.00 §4.5.4)."""
        base = self.needs_precision(t)
        if base is None or prec is not None:
            return
        if self.default_precision(base) is None:
            self.error(line, name, f"No precision specified for ({base})")

    def precision_stmt(self, d):
        # §4.5.3: `precision` applies to float, int and the sampler types
        t = self.resolve_type(d.type_spec)
        if t is None:
            return
        if not (t in (FLOAT, INT) or t.is_sampler):
            self.error(d.line, str(t), "illegal type argument for default precision qualifier")
            return
        self.precision[-1][t.base] = d.precision

    def invariant_decl(self, d):
        for name in d.names:
            v = self.lookup(name)
            if not isinstance(v, Var) or v.kind not in ("output", "builtin_out") \
                    or (self.stage == "fragment" and v.kind == "builtin_out"):
                self.error(d.line, name, "undeclared identifier or not an output")
                continue
            v.invariant = True

    # ---- declarations --------------------------------------------------------------
    def var_decl(self, d, top):
        q = self.qualifiers(d.full_type.qualifiers, "global" if top else "local")
        if d.full_type.type_spec is None:
            if storage_only_layout(q, "uniform") and self.version == 300 and top:
                # `layout(std140, row_major) uniform;`: the default for later blocks
                rm = self.block_layout(q["layout"], d.line, False)
                if rm is not None:
                    self.block_row_major = rm
                return
            self.error(d.line, "", "declaration without a type")
            return
        base_t = self.resolve_type(d.full_type.type_spec)
        if base_t is None:
            return
        prec = q["precision"] or d.full_type.type_spec.precision
        storage = q["storage"]
        if not d.declarators:
            if base_t.is_array and base_t.array == -1:
                self.error(d.line, str(base_t), "implicitly sized array needs a size")
            if storage is not None and base_t.base != "struct":
                self.error(d.line, storage, "empty declaration with a qualifier")
            return
        if base_t.base == "void":
            self.error(d.line, d.declarators[0].name, "illegal use of type 'void'")
            return
        if not top and storage not in (None, "const"):
            self.error(d.line, storage, "only const qualifier is allowed on local variables")
            return
        if storage == "inout":
            self.error(d.line, storage, "inout is a parameter qualifier only")
            return
        for decl in d.declarators:
            self.declarator(decl, base_t, q, prec, top)

    def declarator(self, decl, base_t, q, prec, top):
        t = base_t
        if decl.array is not None:
            if t.is_array:
                self.error(decl.line, decl.name, "array of arrays is not allowed")
                return
            n = self.array_size(decl.array, decl.line)
            if n is None:
                return
            t = t.with_array(n)
        storage = q["storage"]
        init = decl.init
        init_t = self.expr(init) if init is not None else None
        if t.is_array and t.array == -1:
            if init_t is not None and init_t.is_array and init_t.element() == t.element():
                t = init_t
            else:
                self.error(decl.line, decl.name, "implicitly sized array needs an initializer")
                return
        if t.is_array and self.version == 100 and init is not None:
            self.error(decl.line, decl.name, "arrays cannot be initialized in GLSL ES 1.00")
            return
        if t.contains(lambda x: x.is_sampler) and storage != "uniform" and not q.get("param"):
            self.error(decl.line, decl.name, "samplers must be uniform")
            return
        kind = {None: "global" if top else "local", "const": "const", "uniform": "uniform",
                "attribute": "input", "varying": "output" if self.stage == "vertex" else "input",
                "in": "input", "out": "output"}[storage]
        if self.too_large(t, decl.line, decl.name):
            return
        v = Var(decl.name, t, kind, decl.line, self.effective_precision(t, prec))
        v.interp, v.centroid, v.invariant = q["interp"], q["centroid"], q["invariant"]
        v.location = (q["layout"] or {}).get("location")
        v.readonly = kind in ("uniform", "input", "const")
        self.check_precision(t, prec, decl.line, decl.name)
        if not self.check_storage(v, storage, q, init):
            return
        if init is not None and init_t is not None:
            if init_t != t:
                self.error(decl.line, "=", f"cannot convert from '{init_t}' to '{t}'")
                return
            if kind == "const" and init.const is None:
                self.error(decl.line, decl.name, "initializer must be a constant expression")
                return
            if top and kind == "global" and init.const is None:
                if self.version == 300:
                    self.error(decl.line, decl.name, "global variable initializers must be "
                               "constant expressions")
                    return
                self.warning(decl.line, decl.name, "global variable initializers should be "
                             "constant expressions")
            if kind == "const":
                v.const = init.const
        elif kind == "const":
            self.error(decl.line, decl.name, "variables with qualifier 'const' must be "
                       "initialized")
            return
        if not self.declare(decl.name, v, decl.line):
            return
        self.register(v, init, top)
        decl.sym = v

    def check_storage(self, v, storage, q, init):
        """Per-version storage rules (1.00 §4.3, 3.00 §4.3)."""
        t, line, name = v.type, v.line, v.name
        if v.kind in ("uniform", "input", "output") and init is not None:
            self.error(line, name, f"cannot initialize a variable qualified '{storage}'")
            return False
        if v.kind == "input" and self.stage == "vertex":
            if storage == "attribute" or self.version == 300:
                if t.is_array or t.base in ("struct", "bool"):
                    self.error(line, name, f"cannot be used with vertex shader inputs: '{t}'")
                    return False
                if self.version == 100 and t.base != "float":
                    self.error(line, name, "attribute must be of a floating-point type")
                    return False
        if storage == "attribute" and self.stage != "vertex":
            self.error(line, "attribute", "supported in vertex shaders only")
            return False
        if v.kind in ("input", "output") and not (v.kind == "input" and self.stage == "vertex"):
            if not (v.kind == "output" and self.stage == "fragment"):
                if t.contains(lambda x: x.base == "bool") or t.contains(lambda x: x.is_sampler):
                    self.error(line, name, f"varying cannot be of type '{t}'")
                    return False
                if self.version == 100 and (t.base != "float" or t.is_struct):
                    self.error(line, name, f"varying must be of a floating-point type")
                    return False
                if t.contains(lambda x: x.base in ("int", "uint")) and v.interp != "flat":
                    self.error(line, name, "integer varyings must be qualified flat")
                    return False
                if t.is_array and t.element().is_struct:
                    self.error(line, name, "varyings cannot be arrays of structs")
                    return False
                if t.is_struct and t.contains(lambda x: x.is_array or x.is_struct and x is not t):
                    self.error(line, name, "varying structs cannot hold arrays or structs")
                    return False
        if v.kind == "output" and self.stage == "fragment":
            if t.base in ("bool", "struct") or t.is_matrix or t.element().is_matrix:
                self.error(line, name, f"fragment output cannot be of type '{t}'")
                return False
        if (v.interp or v.centroid) and v.kind not in ("input", "output"):
            self.error(line, name, "interpolation qualifiers apply to shader inputs/outputs")
            return False
        if v.kind == "input" and self.stage == "vertex" and v.interp:
            self.error(line, name, "interpolation qualifiers cannot be used on vertex inputs")
            return False
        if v.location is not None:
            ok = (v.kind == "input" and self.stage == "vertex") or \
                 (v.kind == "output" and self.stage == "fragment")
            if not ok:
                self.error(line, "location", "layout(location) is only allowed on vertex "
                           "inputs and fragment outputs")
                return False
        if v.invariant and v.kind != "output" and not (
                v.kind == "input" and self.stage == "fragment" and self.version == 100):
            self.error(line, name, "invariant can only qualify shader outputs")
            return False
        return True

    def register(self, v, init, top):
        u = self.unit
        if v.kind == "uniform":
            u.uniforms.append(v)
        elif v.kind == "input":
            u.inputs.append(v)
        elif v.kind == "output":
            u.outputs.append(v)
        elif top:
            u.globals.append((v, init))

    # ---- functions -----------------------------------------------------------------
    def function(self, d):
        q = self.qualifiers(d.return_type.qualifiers, "global")
        if q["storage"] is not None:
            self.error(d.line, q["storage"], "no qualifiers allowed for function return")
        ret = self.resolve_type(d.return_type.type_spec)
        if ret is None:
            return
        if self.version == 100 and ret.contains(lambda x: x.is_array):
            self.error(d.line, d.name, "functions cannot return arrays in GLSL ES 1.00")
            return
        if self.too_large(ret, d.line, d.name):
            return
        if ret.contains(lambda x: x.is_sampler):
            self.error(d.line, d.name, "functions cannot return samplers")
            return
        self.check_precision(ret, q["precision"] or d.return_type.type_spec.precision,
                             d.line, d.name)
        params = []
        for p in d.params:
            v = self.parameter(p)
            if v is None:
                return
            params.append(v)
        if len(params) == 1 and params[0].type == VOID and params[0].name is None:
            params = []
        f = self.declare_function(d, ret, params)
        if f is None or d.body is None:
            return
        self.define_function(f, d)

    def parameter(self, p):
        q = self.qualifiers(p.qualifiers, "param")
        t = self.resolve_type(p.type_spec)
        if t is None:
            return None
        if p.array is not None:
            n = self.array_size(p.array, p.line)
            if n is None:
                return None
            t = t.with_array(n)
        if t.is_array and t.array == -1:
            self.error(p.line, p.name or "", "function parameter arrays must be sized")
            return None
        if self.too_large(t, p.line, p.name or ""):
            return None
        storage = q["storage"] or "in"
        const = q["const"]
        if storage not in ("in", "out", "inout"):
            self.error(p.line, storage, "invalid parameter qualifier")
            return None
        if const and storage != "in":
            self.error(p.line, "const", "const can only be used with in parameters")
            return None
        if t.base == "void" and (p.name is not None or t.is_array):
            self.error(p.line, "void", "illegal use of type 'void'")
            return None
        if t.is_sampler and storage != "in":
            self.error(p.line, p.name or "", "samplers cannot be out parameters")
            return None
        self.check_precision(t, q["precision"] or p.type_spec.precision, p.line, p.name or "")
        v = Var(p.name, t, "param", p.line, q["precision"])
        v.param_qual = storage
        v.readonly = const
        return v

    def declare_function(self, d, ret, params):
        name = d.name
        existing = self.lookup(name) if len(self.scopes) > 2 else self.scopes[1].get(name)
        if existing is not None and not isinstance(existing, list) or name in self.block_names:
            self.error(d.line, name, "redefinition: name is already a variable or type")
            return None
        # 3.00 §6.1: built-ins cannot be redeclared or overloaded; 1.00 allows new
        # overloads but not the built-in signatures themselves
        key = tuple(p.type for p in params)
        if name in self.builtin_funcs and (self.version == 300 or any(
                tuple(f.params) == key for f in self.builtin_funcs[name])):
            self.error(d.line, name, "cannot redefine or overload a built-in function")
            return None
        if name.startswith("gl_") or "__" in name or name.startswith("webgl_"):
            self.error(d.line, name, "reserved name")
            return None
        if name == "main" and (params or ret != VOID):
            self.error(d.line, name, "main function cannot return a value or take parameters")
            return None
        overloads = self.user_funcs.setdefault(name, [])
        self.scopes[1].setdefault(name, overloads)
        for f in overloads:
            if tuple(p.type for p in f.params) == key:
                if f.ret != ret:
                    self.error(d.line, name, "function return types cannot differ only in "
                               "return type")
                    return None
                if [p.param_qual for p in f.params] != [p.param_qual for p in params] or \
                        [p.readonly for p in f.params] != [p.readonly for p in params]:
                    self.error(d.line, name, "function redeclared with different qualifiers")
                    return None
                if d.body is not None:
                    if f.defn is not None:
                        self.error(d.line, name, "function already has a body")
                        return None
                    f.params = params     # the definition's parameter names are the ones used
                elif self.version == 100:
                    # GLSL ES 1.00 §6.1: a function is declared at most once
                    self.error(d.line, name, "function already declared")
                    return None
                return f
        if name == "main" and overloads:
            self.error(d.line, name, "main cannot be overloaded")
            return None
        f = Func(name, ret, params, d.line)
        overloads.append(f)
        return f

    def define_function(self, f, d):
        if len(self.scopes) > 2:  # pragma: no cover - the parser only allows top-level bodies
            return
        f.defn = d
        self.func = f
        self.push()
        for p in f.params:
            if p.name is not None:
                self.declare(p.name, p, p.line)
        d.sym = f
        self.block_stmts(d.body.stmts)
        self.pop()
        self.func = None

    # ---- statements ----------------------------------------------------------------
    def block_stmts(self, stmts):
        for s in stmts:
            self.stmt(s)

    def stmt(self, s):
        getattr(self, "stmt_" + type(s).__name__)(s)

    def stmt_Block(self, s):
        if s.new_scope:
            self.push()
        self.block_stmts(s.stmts)
        if s.new_scope:
            self.pop()

    def stmt_DeclStmt(self, s):
        d = s.decl
        if isinstance(d, ast.VarDecl):
            self.var_decl(d, top=False)
        elif isinstance(d, ast.Precision):
            self.precision_stmt(d)
        elif isinstance(d, ast.FunctionDecl):
            if d.body is not None:  # pragma: no cover - parser rejects nested bodies
                self.error(d.line, d.name, "function definitions must be global")
            else:
                self.error(d.line, d.name, "function prototypes must be global")
        else:
            self.error(d.line, "", "declaration not allowed here")

    def stmt_ExprStmt(self, s):
        if s.expr is not None:
            self.expr(s.expr)

    def bool_cond(self, e, line, what):
        t = self.expr(e)
        if t is not None and t != BOOL:
            self.error(line, what, "boolean expression expected")

    def stmt_If(self, s):
        self.bool_cond(s.cond, s.line, "if")
        self.scoped(s.then)
        if s.other is not None:
            self.scoped(s.other)

    def scoped(self, s):
        self.push()
        self.stmt(s)
        self.pop()

    def loop_cond(self, c, line, what):
        if isinstance(c, ast.CondDecl):
            q = self.qualifiers(c.full_type.qualifiers, "local")
            t = self.resolve_type(c.full_type.type_spec)
            it = self.expr(c.init)
            if t is None or it is None:
                return
            if t != BOOL or it != BOOL:
                self.error(line, what, "boolean expression expected")
                return
            v = Var(c.name, t, "const" if q["storage"] == "const" else "local", c.line)
            self.declare(c.name, v, c.line)
            c.sym = v
        elif c is not None:
            self.bool_cond(c, line, what)

    def loop_body(self, body):
        # §6.3: a for/while body shares the scope of the init / condition variable
        self.loop_depth += 1
        if isinstance(body, ast.Block):
            self.block_stmts(body.stmts)
        else:
            self.stmt(body)
        self.loop_depth -= 1

    def stmt_While(self, s):
        self.push()
        self.loop_cond(s.cond, s.line, "while")
        self.loop_body(s.body)
        self.pop()

    def stmt_DoWhile(self, s):
        self.push()
        self.loop_body(s.body)
        self.pop()
        self.bool_cond(s.cond, s.line, "while")

    def stmt_For(self, s):
        self.push()
        self.stmt(s.init)
        self.loop_cond(s.cond, s.line, "for")
        if s.step is not None:
            self.expr(s.step)
        self.loop_body(s.body)
        self.pop()

    def stmt_Switch(self, s):
        t = self.expr(s.expr)
        if t is not None and t not in (INT, UINT):
            self.error(s.line, "switch", "init-expression in a switch statement must be a "
                       "scalar integer")
            return
        stmts = s.body.stmts
        if stmts and not isinstance(stmts[0], ast.Case):
            self.error(stmts[0].line, "switch", "statement before the first label")
        if stmts and isinstance(stmts[-1], ast.Case):
            self.error(stmts[-1].line, "switch", "label at the end of a switch statement")
        seen = set()
        self.switch_depth += 1
        self.push()
        for st in stmts:
            if isinstance(st, ast.Case):
                self.case_label(st, t, seen)
            else:
                self.stmt(st)
        self.pop()
        self.switch_depth -= 1

    def case_label(self, st, t, seen):
        key = "default"
        if st.value is not None:
            ct = self.expr(st.value)
            if ct is None:
                return
            if st.value.const is None or ct not in (INT, UINT):
                self.error(st.line, "case", "case label must be a constant integer expression")
                return
            if t is not None and ct != t:
                self.error(st.line, "case", "case label type does not match the switch")
                return
            key = st.value.const[0]
        if key in seen:
            self.error(st.line, "case", "duplicate case label")
        seen.add(key)

    def stmt_Case(self, s):
        self.error(s.line, "case", "case label outside a switch statement")

    def stmt_Break(self, s):
        if self.loop_depth == 0 and self.switch_depth == 0:
            self.error(s.line, "break", "break statement only allowed in loops and switch "
                       "statements")

    def stmt_Continue(self, s):
        if self.loop_depth == 0:
            self.error(s.line, "continue", "continue statement only allowed in loops")

    def stmt_Discard(self, s):
        if self.stage != "fragment":
            self.error(s.line, "discard", "discard supported in fragment shaders only")
        self.unit.uses_discard = True

    def stmt_Return(self, s):
        ret = self.func.ret
        if s.value is None:
            if ret != VOID:
                self.error(s.line, "return", "non-void function must return a value")
            return
        t = self.expr(s.value)
        if t is None:
            return
        if ret == VOID:
            self.error(s.line, "return", "void function cannot return a value")
        elif t != ret:
            self.error(s.line, "return", "function return is not matching type")


def depth_range_var():
    """`uniform gl_DepthRangeParameters gl_DepthRange;` (GLSL ES 1.00 §7.5, 3.00 §7.4):
    a uniform the linker places and the draw fills from depthRange (webgl/draw.py)."""
    fields = [("near", FLOAT), ("far", FLOAT), ("diff", FLOAT)]
    sdef = StructDef("gl_DepthRangeParameters", fields, 0, {n: "highp" for n, _ in fields})
    v = Var("gl_DepthRange", Type("struct", struct=sdef), "uniform", 0, "highp")
    v.readonly = True
    return v


def storage_only_layout(q, storage):
    """Whether qualifiers are `layout(...) <storage>` and nothing else."""
    return q["storage"] == storage and q["layout"] is not None and not (
        q["precision"] or q["interp"] or q["invariant"] or q["centroid"])


def check(tu, diag, version, stage, extensions=None):
    return Checker(diag, version, stage, extensions).check(tu)
