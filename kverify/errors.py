"""Exceptions of kverify: one root, and the input error every command reports as exit status 2.

Examples
--------
>>> str(InputError("cfg.json", "robots[1][0]", "not a number: 'x'"))
"cfg.json: robots[1][0]: not a number: 'x'"
"""

from __future__ import annotations

__all__ = ["KverifyError", "InputError", "NumberError", "EXIT_OK", "EXIT_FAILURE", "EXIT_INPUT",
           "EXIT_INCOMPLETE", "EXIT_INTERRUPTED", "EXIT_CODES"]


EXIT_OK = 0
"""Success: verified, final and stable, reproduced, found nothing wrong."""
EXIT_FAILURE = 1
"""A counterexample, a failed search, a replay that does not reproduce, a simulation that ends
stuck, unstable or with a collision (and internal errors)."""
EXIT_INPUT = 2
"""Bad input: one line ``error: FILE: field: problem`` on stderr."""
EXIT_INCOMPLETE = 3
"""Incomplete: a budget (states, depth, time, memory, events) ran out before a verdict."""
EXIT_INTERRUPTED = 130
"""Interrupted (Ctrl-C or SIGTERM); what was established is kept and reported."""

EXIT_CODES = {EXIT_OK: "success", EXIT_FAILURE: "failure (counterexample, stuck, collision, "
              "no reproduction)", EXIT_INPUT: "bad input", EXIT_INCOMPLETE: "incomplete (a budget "
              "ran out)", EXIT_INTERRUPTED: "interrupted"}
"""Every command's exit statuses (README, ``kverify --help``)."""


class KverifyError(Exception):
    """Root of every exception kverify raises on purpose."""


class InputError(KverifyError):
    """Bad user input: names the file, the field and the problem.

    The command-line interface prints it as ``error: FILE: field: problem`` and exits with 2.
    """

    def __init__(self, file: str | None, field: str | None, problem: str) -> None:
        self.file = file
        self.field = field
        self.problem = problem
        super().__init__(self._text())

    def _text(self) -> str:
        parts = [p for p in (self.file, self.field) if p]
        return ": ".join(parts + [self.problem])

    def located(self, file: str | None = None, field: str | None = None) -> "InputError":
        """Return a copy with the file and/or an outer field prefix filled in."""
        inner = self.field
        if field:
            inner = f"{field}{inner}" if inner and inner.startswith("[") else (
                f"{field}.{inner}" if inner else field)
        return InputError(file if file is not None else self.file, inner, self.problem)


class NumberError(InputError):
    """A number string that the safe parser refuses, or an operation with no exact real result."""

    def __init__(self, problem: str) -> None:
        super().__init__(None, None, problem)
