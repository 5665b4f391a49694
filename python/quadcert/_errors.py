"""Exceptions of the quadcert module (raised by the C++ core through quadcert._quadcert)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One problem found in user input (common/errors.h): which field, its value, the rule broken."""

    field: str
    value: str
    rule: str
    line: int = 0  #: 1-based line in the parameter file (0: unknown)
    column: int = 0  #: 1-based column (0: unknown)

    def __str__(self) -> str:
        s = self.field
        if self.value:
            s += f" = {self.value}"
        s += f": {self.rule}"
        if self.line:
            s += f" (line {self.line}" + (f", column {self.column})" if self.column else ")")
        return s


class InputError(ValueError):
    """Bad user input. ``problems`` lists every problem found (a list of :class:`Problem`)."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("; ".join(str(p) for p in self.problems) or "invalid input")


class NumericalError(RuntimeError):
    """A computation that cannot produce a trustworthy result; ``time`` (s) and ``variable``."""

    def __init__(self, message: str, time: float = 0.0, variable: str = ""):
        self.time = time
        self.variable = variable
        super().__init__(message)
