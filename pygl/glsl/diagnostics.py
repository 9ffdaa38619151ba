"""Errors and warnings of one shader compile, and the info log a browser would show.

Every pass (preprocessor, lexer, parser, checker) reports into the same Diagnostics;
compile status is false as soon as one error was reported.  The log format is the one
ANGLE gives through WebGL's getShaderInfoLog: ``ERROR: 0:12: 'foo' : message``, where
0 is the source-string number (changed by ``#line L S``) and 12 the line.  As in
ANGLE's TInfoSinkBase::location, a diagnostic without a line (line 0) reads
``ERROR: 0:? : 'foo' : message``, and a global error (TDiagnostics::globalError, e.g.
"Missing main()") has neither location nor token: ``ERROR: Missing main()``.
"""
from dataclasses import dataclass
from typing import Optional


@dataclass(frozen=True)
class Diagnostic:
    severity: str       # "ERROR" | "WARNING"
    line: int
    token: Optional[str]    # None: a global error (no location, no token)
    message: str
    file: int = 0       # source-string number (GLSL ES 3.00 section 3.4, #line)
    seq: int = 0        # order of reporting, keeps the log stable for equal lines

    def format(self):
        if self.token is None:
            return f"{self.severity}: {self.message}"
        where = f"{self.file}:{self.line}" if self.line else f"{self.file}:? "
        return f"{self.severity}: {where}: '{self.token}' : {self.message}"


class Diagnostics:
    """Collects the diagnostics of one compile.  ``errors``/``warnings`` hold
    Diagnostic records in reporting order."""

    def __init__(self):
        self.errors = []
        self.warnings = []
        self._seq = 0

    def _add(self, bucket, severity, line, token, message, file):
        self._seq += 1
        bucket.append(Diagnostic(severity, int(line), None if token is None else str(token),
                                 str(message), int(file), self._seq))

    def error(self, line: int, token: str, message: str, file: int = 0) -> None:
        self._add(self.errors, "ERROR", line, token, message, file)

    def warning(self, line: int, token: str, message: str, file: int = 0) -> None:
        self._add(self.warnings, "WARNING", line, token, message, file)

    def global_error(self, message: str) -> None:
        """An error of the whole shader (no location, no token)."""
        self._add(self.errors, "ERROR", 0, None, message, 0)

    @property
    def has_errors(self) -> bool:
        return bool(self.errors)

    def log(self) -> str:
        """One diagnostic per line, each ending in a newline, in source order (the
        passes run one after another, so reporting order alone would list every
        preprocessor error before the first parser error), global errors last (ANGLE
        reports them after the parse); "" when empty."""
        entries = sorted(self.errors + self.warnings,
                         key=lambda d: (d.token is None, d.line, d.seq))
        return "".join(d.format() + "\n" for d in entries)
