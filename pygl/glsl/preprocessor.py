"""GLSL ES 1.00 / 3.00 preprocessor (section 3.4 of both specifications, with WebGL's
stricter rules where a browser is stricter).

preprocess(source, stage, diag) runs the directives, expands macros and classifies
the surviving tokens for the version the shader declares.  The structure follows
ANGLE's (the validator browsers run): a line reader feeds a directive processor,
which feeds the macro expander; directives met while a function-like macro collects
its arguments are processed in place.

Macro expansion uses Prosser's hide sets (the C standard's algorithm): a token carries
the names of the macros that produced it and is never expanded by one of them again,
which is the no-recursion rule of section 3.4 in the form every C preprocessor uses.
Arguments are fully expanded before substitution.  Expanded tokens take the location
of the invocation: an object-like macro's name, or the closing parenthesis of a
function-like invocation (as ANGLE does; dEQP predefined_macros.line_2 depends on it).
"""
from collections import deque
from dataclasses import dataclass
from typing import Optional, Tuple

from .lexer import (INT_RE, MAX_TOKEN_LENGTH, PPToken, Token, classify, parse_int_digits,
                    scan)

BEHAVIOURS = ("require", "enable", "warn", "disable")

# The shading-language versions in which an extension's #extension directive names a
# supported extension, as ANGLE's CheckExtensionVersion table has them
# (src/compiler/translator/ExtensionBehavior.cpp, LIST_EXTENSIONS: "OES_standard_derivatives,
# 100, 100").  GLSL ES 3.00 made derivatives core (section 8.8), so in a 300 es shader the
# directive falls through to "extension is not supported": an error for require, a warning
# otherwise, exactly as for an unknown name (ANGLE's TDirectiveHandler::handleExtension).
EXTENSION_VERSIONS = {"GL_OES_standard_derivatives": (100, 100)}

# Hostile-input bounds: a shader may not make the compiler do unbounded work.
MAX_EXPANDED_TOKENS = 200_000       # tokens produced by macro replacement, in total
MAX_ARGUMENT_NESTING = 64           # F(G(H(...))) pre-expansion depth (Python recursion)
MAX_EXPRESSION_NESTING = 128        # parentheses/unary operators in #if (Python recursion)

_CONDITIONALS = ("if", "ifdef", "ifndef", "elif", "else", "endif")
_DIRECTIVES = ("define", "undef", "version", "line", "error", "pragma", "extension")


@dataclass
class PreprocessResult:
    tokens: list            # [Token ...] ending with an EOF token
    version: int            # 100 or 300
    extensions: dict        # name -> behaviour in effect at the end ('all' if given)
    pragmas: list           # (line, text)


@dataclass
class Macro:
    name: str
    params: Optional[Tuple[str, ...]]   # None: object-like
    body: list                          # [PPToken], the first without leading space
    predefined: bool = False

    def same_as(self, other):
        """Section 3.4 / C99 6.10.3: a redefinition must be identical: same
        parameters, same replacement tokens, whitespace between them alike."""
        key = lambda m: [(t.kind, t.value, t.space) for t in m.body]  # noqa: E731
        return self.params == other.params and key(self) == key(other)


@dataclass
class _Cond:
    """One #if ... #endif block."""
    name: str               # "#if", "#ifdef", "#ifndef"
    line: int
    file: int
    parent_active: bool     # the enclosing group is being compiled
    active: bool            # the current group is being compiled
    taken: bool             # some group of this block was (or can no longer be) chosen
    else_seen: bool = False


class _ExprError(Exception):
    def __init__(self, tok, message):
        super().__init__(message)
        self.tok = tok
        self.message = message


def _wrap32(v):
    return ((v + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def _is_op(tok, value):
    return tok.kind == "OP" and tok.value == value


class _Expression:
    """Constant integer expressions of #if and #line (section 3.4): integer literals,
    parentheses, unary + - ~ !, and the binary operators in C precedence; no ternary,
    no comma.  Arithmetic is 32-bit two's complement.  Division by zero, a shift out of
    [0, 31] and an identifier that is not a macro (ES rejects what C reads as 0) are
    errors only where evaluated: ``#if 1 || AAA`` is valid (dEQP undefined_identifiers)."""

    BINARY = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7,
              "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}

    def __init__(self, tokens, end_tok, version, signed_literals=False):
        self.toks = tokens
        self.pos = 0
        self.end_tok = end_tok
        self.version = version
        self.signed_literals = signed_literals   # #line: literals must fit int32
        self.depth = 0

    def peek(self):
        return self.toks[self.pos] if self.pos < len(self.toks) else None

    def at_end(self):
        return self.pos >= len(self.toks)

    def take(self):
        tok = self.peek()
        if tok is None:
            raise _ExprError(self.end_tok, "unexpected end of expression")
        self.pos += 1
        return tok

    def parse(self, min_prec=1, live=True):
        value = self.unary(live)
        while True:
            tok = self.peek()
            prec = self.BINARY.get(tok.value) if tok is not None and tok.kind == "OP" else None
            if prec is None or prec < min_prec:
                return value
            self.pos += 1
            if tok.value == "&&":
                rhs = self.parse(prec + 1, live and value != 0)
            elif tok.value == "||":
                rhs = self.parse(prec + 1, live and value == 0)
            else:
                rhs = self.parse(prec + 1, live)
            value = self.binary(tok, value, rhs, live)

    def unary(self, live):
        tok = self.take()
        if tok.kind == "OP" and tok.value in ("+", "-", "~", "!", "("):
            self.depth += 1
            if self.depth > MAX_EXPRESSION_NESTING:
                raise _ExprError(tok, "preprocessor expression nested too deeply")
            if tok.value == "(":
                v = self.parse(1, live)
                close = self.take()
                if not _is_op(close, ")"):
                    raise _ExprError(close, "expected ')'")
            else:
                v = self.unary(live)
                v = {"+": v, "-": _wrap32(-v), "~": ~v, "!": int(v == 0)}[tok.value]
            self.depth -= 1
            return v
        if tok.kind == "NUMBER":
            return self.literal(tok)
        if tok.kind == "IDENT":
            if live:
                raise _ExprError(tok, "undefined identifier in preprocessor expression")
            return 0
        raise _ExprError(tok, "unexpected token in preprocessor expression")

    def literal(self, tok):
        m = INT_RE.match(tok.value)
        if not m or (m.group(2) and self.version < 300):
            raise _ExprError(tok, "invalid integer constant in preprocessor expression")
        value = parse_int_digits(m.group(1))
        if value > (0x7FFFFFFF if self.signed_literals else 0xFFFFFFFF):
            raise _ExprError(tok, "integer overflow")
        return _wrap32(value)

    @staticmethod
    def binary(tok, a, b, live):
        op = tok.value
        if op in ("/", "%"):
            if b == 0:
                if live:
                    raise _ExprError(tok, "division by zero")
                return 0
            q = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)
            return _wrap32(q) if op == "/" else _wrap32(a - b * q)
        if op in ("<<", ">>"):
            if not 0 <= b <= 31:
                if live:
                    raise _ExprError(tok, "shift by a negative amount or past 31 bits")
                return 0
            return _wrap32(a << b) if op == "<<" else a >> b
        return {"||": lambda: int(a != 0 or b != 0), "&&": lambda: int(a != 0 and b != 0),
                "|": lambda: a | b, "^": lambda: a ^ b, "&": lambda: a & b,
                "==": lambda: int(a == b), "!=": lambda: int(a != b),
                "<": lambda: int(a < b), ">": lambda: int(a > b),
                "<=": lambda: int(a <= b), ">=": lambda: int(a >= b),
                "+": lambda: _wrap32(a + b), "-": lambda: _wrap32(a - b),
                "*": lambda: _wrap32(a * b)}[op]()


class _ListReader:
    """Token source over a finite list (an argument, a directive line)."""

    def __init__(self, tokens, eof):
        self.stack = list(reversed(tokens))
        self.eof = eof

    def next(self):
        return self.stack.pop() if self.stack else self.eof

    def unget(self, tok):
        self.stack.append(tok)


class _SourceReader:
    """Token source over the rest of the shader: expansion output first, then the
    text lines, with directives processed as they are reached."""

    def __init__(self, pp):
        self.pp = pp
        self.stack = []

    def next(self):
        return self.stack.pop() if self.stack else self.pp.next_text_token()

    def unget(self, tok):
        self.stack.append(tok)


def _text(tokens):
    """Directive arguments as text (for #error, #pragma): single spaces where the
    source had whitespace or comments."""
    return "".join((" " if i and t.space else "") + t.value for i, t in enumerate(tokens))


class _Preprocessor:
    def __init__(self, source, stage, diag, extensions_supported, max_token_length,
                 webgl_version):
        self.diag = diag
        self.stage = stage
        self.webgl_version = webgl_version
        self.supported = frozenset(extensions_supported)
        self.toks = scan(source, max_token_length)
        self.pos = 0
        self.version = 100
        self.line_delta = 0         # logical line = physical line + line_delta (#line)
        self.file = 0
        self.last_newline = 0       # physical line of the newline that ended the last line
        self.macros = {}
        self.conds = []
        self.seen_token = False     # anything but whitespace/comments/#version so far
        self.seen_text = False      # a non-preprocessor token so far (skipped ones count)
        self.line_queue = deque()
        self.eof = None
        # GLSL ES §3.4: the compiler starts as if `#extension all : disable` was given
        self.extensions = dict.fromkeys(self.supported, "disable")
        self.pragmas = []
        self.expanded = 0
        self.arg_nesting = 0
        self._predefine()

    # ------------------------------------------------------------------ helpers

    def error(self, tok, message, token=None):
        self.diag.error(tok.line, tok.value if token is None else token, message, tok.file)

    def warning(self, tok, message, token=None):
        self.diag.warning(tok.line, tok.value if token is None else token, message, tok.file)

    def _predefine(self):
        # Section 3.4 predefined macros; __LINE__, __FILE__, __VERSION__ are computed
        # where they are expanded.  GL_FRAGMENT_PRECISION_HIGH: pygl's fragment stage
        # has highp, and GLSL ES 3.00 section 4.5.4 makes the macro available in both
        # languages (Mesa defines it in every ES stage of both versions too).
        for name in ("__LINE__", "__FILE__", "__VERSION__"):
            self.macros[name] = Macro(name, None, [], predefined=True)
        for name in ("GL_ES", "GL_FRAGMENT_PRECISION_HIGH", *sorted(self.supported)):
            self.macros[name] = Macro(name, None, [PPToken("NUMBER", "1", 0)], predefined=True)

    def active(self):
        return not self.conds or self.conds[-1].active

    # ------------------------------------------------------------------ line reading

    def _locate(self, tok):
        if tok.error:
            self.diag.error(tok.line + self.line_delta, tok.value, tok.error, self.file)
        return tok.relocated(tok.line + self.line_delta, self.file)

    def read_line(self):
        """The tokens of the next line (logical locations), or None at the end."""
        if self.eof is not None:
            return None
        line = []
        while True:
            tok = self.toks[self.pos]
            if tok.kind == "EOF":
                if not line:
                    self.eof = self._locate(tok)
                    return None
                return line         # the line had no newline: toks[pos - 1] shows it
            self.pos += 1
            if tok.kind == "NEWLINE":
                self.last_newline = tok.line
                return line
            line.append(self._locate(tok))

    def next_text_token(self):
        while not self.line_queue:
            line = self.read_line()
            if line is None:
                return self.eof
            if not line:
                continue
            if _is_op(line[0], "#"):
                self.directive(line[1:])
                if self.toks[self.pos - 1].kind != "NEWLINE":
                    # No newline ends the directive; ANGLE warns about it.
                    self.warning(line[-1], "unexpected end of file found in directive", "")
                continue
            self.seen_text = True
            if self.active():
                self.seen_token = True
                self.line_queue.extend(line)
        return self.line_queue.popleft()

    # ------------------------------------------------------------------ expansion

    def expand(self, reader, emit):
        while True:
            tok = reader.next()
            if tok.kind == "EOF":
                return
            if tok.kind == "IDENT" and tok.value not in tok.hide:
                macro = self.macros.get(tok.value)
                if macro is not None and self.expand_macro(macro, tok, reader):
                    continue
            emit(tok)

    def expand_list(self, tokens):
        out = []
        self.expand(_ListReader(tokens, PPToken("EOF", "", 0)), out.append)
        return out

    def expand_macro(self, macro, tok, reader):
        """Push the replacement of one invocation back onto the reader; False when
        the name is not an invocation (a function-like macro without '(')."""
        if self.expanded > MAX_EXPANDED_TOKENS:
            return False
        if macro.params is None:
            body = self.replacement(macro, tok, [], tok.hide | {macro.name}, tok)
        else:
            nxt = reader.next()
            if not _is_op(nxt, "("):
                if nxt.kind != "EOF":
                    reader.unget(nxt)
                return False
            args, close = self.collect_args(macro, tok, reader)
            if args is None:
                return True
            if self.arg_nesting >= MAX_ARGUMENT_NESTING:
                self.error(tok, "macro arguments nested too deeply")
                return True
            self.arg_nesting += 1
            args = [self.expand_list(a) for a in args]
            self.arg_nesting -= 1
            body = self.replacement(macro, tok, args, (tok.hide & close.hide) | {macro.name},
                                    close)
        self.expanded += len(body)
        if self.expanded > MAX_EXPANDED_TOKENS:
            self.error(tok, "macro expansion produces too many tokens")
        for t in reversed(body):
            reader.unget(t)
        return True

    def replacement(self, macro, tok, args, hide, loc):
        if macro.name == "__LINE__":
            return [PPToken("NUMBER", str(tok.line), tok.line, tok.file, tok.space, hide)]
        if macro.name == "__FILE__":
            return [PPToken("NUMBER", str(tok.file), tok.line, tok.file, tok.space, hide)]
        if macro.name == "__VERSION__":
            return [PPToken("NUMBER", str(self.version), tok.line, tok.file, tok.space, hide)]
        params = {p: i for i, p in enumerate(macro.params or ())}
        out = []
        for t in macro.body:
            if t.kind == "IDENT" and t.value in params:
                out.extend(a.relocated(loc.line, loc.file, a.hide | hide)
                           for a in args[params[t.value]])
            else:
                out.append(t.relocated(loc.line, loc.file, hide))
        return out

    def collect_args(self, macro, tok, reader):
        """Arguments of a function-like invocation, after its '(' -> (args, ')')."""
        args, depth = [[]], 0
        while True:
            t = reader.next()
            if t.kind == "EOF":
                self.error(tok, "unterminated macro invocation")
                return None, None
            if _is_op(t, "("):
                depth += 1
            elif _is_op(t, ")"):
                if depth == 0:
                    break
                depth -= 1
            elif _is_op(t, ",") and depth == 0:
                args.append([])
                continue
            args[-1].append(t)
        if not macro.params and args == [[]]:
            args = []
        if len(args) < len(macro.params):
            self.error(tok, "too few arguments for macro")
            return None, None
        if len(args) > len(macro.params):
            self.error(tok, "too many arguments for macro")
            return None, None
        return args, t

    # ------------------------------------------------------------------ directives

    def directive(self, args):
        """One directive line, the tokens after its #."""
        if not args:                        # the null directive
            self.seen_token = self.seen_token or self.active()
            return
        name_tok, rest = args[0], args[1:]
        name = name_tok.value if name_tok.kind == "IDENT" else None
        if name in _CONDITIONALS:
            self.seen_token = self.seen_token or self.active()
            getattr(self, "d_" + name)(name_tok, rest)
            return
        if not self.active():
            return                          # skipped groups only track conditionals
        if name not in _DIRECTIVES:
            self.error(name_tok, "invalid directive name")
            self.seen_token = True
            return
        if name != "version":
            self.seen_token = True
        getattr(self, "d_" + name)(name_tok, rest)

    def expect_end(self, rest):
        if rest:
            self.error(rest[0], "unexpected token after directive")
            return False
        return True

    # --- #define / #undef

    def macro_name(self, dtok, rest, what):
        """The identifier a #define/#undef names, or None after reporting."""
        if not rest:
            self.error(dtok, f"missing macro name in #{what}")
            return None
        tok = rest[0]
        if tok.kind != "IDENT":
            self.error(tok, "invalid macro name")
            return None
        if tok.value == "defined":
            self.error(tok, "'defined' cannot be used as a macro name")
            return None
        existing = self.macros.get(tok.value)
        if existing is not None and existing.predefined:
            self.error(tok, f"predefined macro {'re' if what == 'define' else 'un'}defined")
            return None
        return tok

    def d_define(self, dtok, rest):
        tok = self.macro_name(dtok, rest, "define")
        if tok is None:
            return
        name = tok.value
        if name.startswith("GL_"):
            # Section 3.4: names beginning GL_ are reserved; defining one is an error.
            self.error(tok, "macro name beginning with 'GL_' is reserved")
            return
        if "__" in name:
            # Section 3.4: reserved, "but may result in unintended behaviors"; not an
            # error (dEQP basic.identifier_with_double_underscore must compile).
            self.warning(tok, "macro name containing two consecutive underscores is "
                         "reserved; unintended behavior is possible")
        params, body = None, rest[1:]
        if body and _is_op(body[0], "(") and not body[0].space:
            params, body = self.macro_params(tok, body[1:])
            if params is None:
                return
        if body:
            first = body[0]
            body = [PPToken(first.kind, first.value, first.line, first.file, False)] + [
                PPToken(t.kind, t.value, t.line, t.file, t.space) for t in body[1:]]
        macro = Macro(name, params, body)
        old = self.macros.get(name)
        if old is not None and not old.same_as(macro):
            self.error(tok, "macro redefined with a different replacement list or parameters")
            return
        self.macros[name] = macro

    def macro_params(self, name_tok, toks):
        """Parameter list after '(' -> (params, remaining body), or (None, None)."""
        params, i = [], 0
        if i < len(toks) and _is_op(toks[i], ")"):
            return (), toks[1:]
        while True:
            if i >= len(toks) or toks[i].kind != "IDENT":
                self.error(toks[i] if i < len(toks) else name_tok,
                           "invalid macro parameter list")
                return None, None
            if toks[i].value in params:
                self.error(toks[i], "duplicate macro parameter name")
                return None, None
            params.append(toks[i].value)
            i += 1
            if i < len(toks) and _is_op(toks[i], ","):
                i += 1
                continue
            if i < len(toks) and _is_op(toks[i], ")"):
                return tuple(params), toks[i + 1:]
            self.error(toks[i] if i < len(toks) else name_tok, "invalid macro parameter list")
            return None, None

    def d_undef(self, dtok, rest):
        tok = self.macro_name(dtok, rest, "undef")
        if tok is not None and self.expect_end(rest[1:]):
            self.macros.pop(tok.value, None)

    # --- conditionals

    def push_cond(self, dtok, value):
        parent = self.active()
        self.conds.append(_Cond("#" + dtok.value, dtok.line, dtok.file, parent,
                                parent and value, value or not parent))

    def d_if(self, dtok, rest):
        self.push_cond(dtok, self.active() and self.eval_condition(dtok, rest))

    def d_ifdef(self, dtok, rest, negate=False):
        value = False
        if self.active():
            if not rest or rest[0].kind != "IDENT":
                self.error(rest[0] if rest else dtok, "expected a macro name")
            else:                   # extra tokens are an error, the test still holds
                value = (rest[0].value in self.macros) != negate
                self.expect_end(rest[1:])
        self.push_cond(dtok, value)

    def d_ifndef(self, dtok, rest):
        self.d_ifdef(dtok, rest, negate=True)

    def d_elif(self, dtok, rest):
        if not self.conds:
            self.error(dtok, "#elif without #if")
            return
        c = self.conds[-1]
        if not c.parent_active:
            return
        if c.else_seen:
            self.error(dtok, "#elif after #else")
            return
        if c.taken:
            c.active = False        # not evaluated, as in ANGLE and C
            return
        c.active = c.taken = self.eval_condition(dtok, rest)

    def d_else(self, dtok, rest):
        if not self.conds:
            self.error(dtok, "#else without #if")
            return
        c = self.conds[-1]
        if not c.parent_active:
            return
        if c.else_seen:
            self.error(dtok, "#else after #else")
            return
        c.else_seen = True
        c.active, c.taken = not c.taken, True
        self.expect_end(rest)

    def d_endif(self, dtok, rest):
        if not self.conds:
            self.error(dtok, "#endif without #if")
            return
        c = self.conds.pop()
        if c.parent_active:
            self.expect_end(rest)

    def eval_condition(self, dtok, rest):
        """#if/#elif expression -> bool; False after reporting an error."""
        if not rest:
            self.error(dtok, "expected an expression after #" + dtok.value)
            return False
        toks = self.resolve_defined(rest)
        if toks is None:
            return False
        toks = self.expand_list(toks)
        for t in toks:
            if t.kind == "IDENT" and t.value == "defined":
                # WebGL (KhronosGroup/WebGL#1523): 'defined' produced by macro
                # expansion is an error, where C leaves it undefined.
                self.error(t, "'defined' produced by macro expansion")
                return False
        expr = _Expression(toks, dtok, self.version)
        try:
            value = expr.parse()
            if not expr.at_end():
                raise _ExprError(expr.peek(), "unexpected token in preprocessor expression")
        except _ExprError as e:
            self.error(e.tok, e.message)
            return False
        return value != 0

    def resolve_defined(self, toks):
        """Replace 'defined X' / 'defined ( X )' by 1 or 0 before expansion."""
        out, i = [], 0
        while i < len(toks):
            t = toks[i]
            if not (t.kind == "IDENT" and t.value == "defined"):
                out.append(t)
                i += 1
                continue
            paren = i + 1 < len(toks) and _is_op(toks[i + 1], "(")
            j = i + 2 if paren else i + 1
            if j >= len(toks) or toks[j].kind != "IDENT":
                self.error(toks[j] if j < len(toks) else t, "expected a macro name after 'defined'")
                return None
            if paren and (j + 1 >= len(toks) or not _is_op(toks[j + 1], ")")):
                self.error(toks[j + 1] if j + 1 < len(toks) else toks[j], "expected ')'")
                return None
            out.append(PPToken("NUMBER", "1" if toks[j].value in self.macros else "0",
                               t.line, t.file, t.space))
            i = j + 2 if paren else j + 1
        return out

    # --- #version #line #error #pragma #extension

    def d_version(self, dtok, rest):
        # Section 3.4: #version must come before anything else but comments and
        # white space; 100 or "300 es", nothing after it.
        if self.seen_token:
            self.error(dtok, "#version directive must occur before anything else, "
                       "except for comments and white space")
            return
        self.seen_token = True
        if not rest or rest[0].kind != "NUMBER":
            self.error(rest[0] if rest else dtok, "invalid version number")
            return
        number, tail = rest[0], rest[1:]
        if number.value not in ("100", "300"):
            self.error(number, "version number not supported")
            return
        if number.value == "300":
            if not tail or tail[0].value != "es":
                self.error(tail[0] if tail else number,
                           "'#version 300' needs 'es': only GLSL ES 3.00 is supported")
                return
            tail = tail[1:]
        if not self.expect_end(tail):
            return
        if number.value == "300" and dtok.line > 1:
            # GLSL ES 3.00 section 3.4: "#version 300 es" must be on the first line
            # (a comment may precede it on that line); 1.00 allows earlier lines.
            self.error(dtok, "#version directive must occur on the first line of the "
                       "shader")
            return
        self.version = int(number.value)

    def d_line(self, dtok, rest):
        toks = self.expand_list(rest)
        if not toks:
            self.error(dtok, "expected a line number after #line")
            return
        expr = _Expression(toks, dtok, self.version, signed_literals=True)
        try:
            line = expr.parse()
            file = expr.parse() if not expr.at_end() else None
            if not expr.at_end():
                raise _ExprError(expr.peek(), "unexpected token after #line")
        except _ExprError as e:
            self.error(e.tok, e.message)
            return
        # The line after this directive is line `line` (section 3.4, as browsers do).
        self.line_delta = line - (self.last_newline + 1)
        if file is not None:
            self.file = file

    def d_error(self, dtok, rest):
        self.error(dtok, _text(rest), token="#error")

    def d_pragma(self, dtok, rest):
        """Section 3.4: #pragma is not macro expanded; STDGL pragmas are reserved,
        'optimize' and 'debug' take on/off, anything else is ignored (a warning)."""
        self.pragmas.append((dtok.line, _text(rest)))
        words = rest[1:] if rest and rest[0].value == "STDGL" else rest
        stdgl = words is not rest
        if not words:
            return
        valid_form = words[0].kind == "IDENT" and (
            len(words) == 1 or (len(words) == 4 and _is_op(words[1], "(")
                                and words[2].kind == "IDENT" and _is_op(words[3], ")")))
        if not valid_form:
            self.warning(words[0], "unrecognized pragma")
            return
        name, value = words[0].value, words[2].value if len(words) == 4 else None
        if stdgl:
            # GLSL ES 3.00 section 4.6.1: invariant(all) only in the vertex language.
            if (name, value) == ("invariant", "all") and self.version >= 300 \
                    and self.stage == "fragment":
                self.error(words[0], "#pragma STDGL invariant(all) can not be used in "
                           "fragment shader")
        elif name in ("optimize", "debug"):
            if value not in ("on", "off"):
                self.error(words[2] if value else words[0],
                           "invalid pragma value - 'on' or 'off' expected")
        else:
            self.warning(words[0], "unrecognized pragma")

    _EXTENSION_SHAPE = (lambda t: t.kind == "IDENT", lambda t: _is_op(t, ":"),
                        lambda t: t.kind == "IDENT")

    def d_extension(self, dtok, rest):
        """#extension name : behavior (section 3.4; not macro expanded)."""
        bad = None
        for i, fits in enumerate(self._EXTENSION_SHAPE):
            if i >= len(rest):
                bad = rest[-1] if rest else dtok
                break
            if not fits(rest[i]):
                bad = rest[i]
                break
        else:
            bad = rest[3] if len(rest) > 3 else None
        if bad is not None:
            self.error(bad, "invalid #extension directive: expected 'name : behavior'")
            return
        name, behaviour = rest[0].value, rest[2].value
        if behaviour not in BEHAVIOURS:
            self.error(rest[2], "invalid extension behavior")
            return
        if self.seen_text:
            # GLSL ES 3.00 section 3.4: #extension must precede all non-preprocessor
            # tokens.  GLSL ES 1.00 does not say so, but a WebGL 2 context (ANGLE's
            # WEBGL2 spec) applies the rule to 1.00 shaders too; only WebGL 1 warns.
            if self.webgl_version == 1 and self.version == 100:
                self.warning(dtok, "extension directive should occur before any "
                             "non-preprocessor tokens")
            else:
                self.error(dtok, "extension directive must occur before any "
                           "non-preprocessor tokens in ESSL")
                return
        if name == "all":
            if behaviour in ("require", "enable"):
                self.error(rest[2], f"extension 'all' cannot have '{behaviour}' behavior")
                return
            self.extensions["all"] = behaviour
            for ext in self.supported:
                self.extensions[ext] = behaviour
        elif name in self.supported and self._version_has(name):
            self.extensions[name] = behaviour
        elif behaviour == "require":
            self.error(rest[0], "extension is not supported")
        else:
            self.warning(rest[0], "extension is not supported")

    def _version_has(self, name):
        """Whether #extension may name `name` in the shader's version (ANGLE's
        CheckExtensionVersion; extensions not in the table have no version bound)."""
        low, high = EXTENSION_VERSIONS.get(name, (100, 300))
        return low <= self.version <= high

    # ------------------------------------------------------------------ driver

    def run(self):
        out = []
        self.expand(_SourceReader(self), out.append)
        if self.conds:     # ANGLE reports the innermost open block only
            c = self.conds[-1]
            self.diag.error(c.line, c.name, "unterminated conditional directive", c.file)
        tokens = [t for t in (classify(p, self.version, self.diag) for p in out) if t]
        tokens.append(Token("EOF", "", self.eof.line, self.eof.file))
        return PreprocessResult(tokens, self.version, self.extensions, self.pragmas)


def preprocess(source: str, stage: str, diag, extensions_supported=frozenset(),
               max_token_length=MAX_TOKEN_LENGTH, webgl_version=2) -> PreprocessResult:
    """Preprocess and tokenize one shader.  stage: "vertex" | "fragment";
    extensions_supported: GLSL extension names (e.g. "GL_OES_standard_derivatives")
    that #extension may enable; each is also predefined as a macro of value 1;
    max_token_length: the WebGL context's limit (lexer.MAX_TOKEN_LENGTH*);
    webgl_version: the context's (1 or 2), for the rules ANGLE applies per version."""
    if stage not in ("vertex", "fragment"):
        raise ValueError(f"stage must be 'vertex' or 'fragment', not {stage!r}")
    return _Preprocessor(source, stage, diag, extensions_supported, max_token_length,
                         webgl_version).run()
