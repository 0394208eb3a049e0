"""How the command line reports every failure: one line on stderr and an exit code.

Exit codes: 0 success, 2 bad input (config, files, the file system's refusals), 3 the run
diverged or its numbers broke inside a step (``MPSFRAME_TRACEBACK=1`` re-raises the latter).
"""

from __future__ import annotations

import argparse
import functools
import math
import re
import sys

EXIT_OK, EXIT_INPUT, EXIT_DIVERGED = 0, 2, 3


class InputError(Exception):
    """A user error reported in one line with exit code 2."""


class Parser(argparse.ArgumentParser):
    """argparse with its errors in one line (the usage is one ``--help`` away)."""

    def error(self, message: str):
        self.exit(EXIT_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def finite_number(value: str) -> float:
    """A finite number (``nan`` and ``inf`` are refused)."""
    try:
        number = float(value)
    except ValueError:
        number = math.nan
    if not math.isfinite(number):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {value!r}")
    return number


def positive_integer(value: str) -> int:
    """A positive integer (an argparse type)."""
    try:
        number = int(value)
    except ValueError:
        number = 0
    if number < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value!r}")
    return number


def os_error_text(exc: OSError) -> str:
    """An OSError in one line: the file(s) and the reason, without the errno."""
    if not exc.strerror:
        lines = str(exc).strip().splitlines()
        return lines[0] if lines else type(exc).__name__
    if exc.filename is None:
        return exc.strerror
    target = f" -> {exc.filename2}" if exc.filename2 is not None else ""
    return f"{exc.filename}{target}: {exc.strerror}"


def failure_text(exc: BaseException) -> str:
    """What broke, in one line: a jitted loop's error (numba reports it as a SystemError whose
    cause is the real one) names the loop."""
    inner, loop = exc, re.search(r"<function (\w+)", str(exc))
    while isinstance(inner, SystemError) and (inner.__cause__ or inner.__context__):
        inner = inner.__cause__ or inner.__context__
    lines = str(inner).strip().splitlines()
    text = f"{type(inner).__name__}: {lines[0]}" if lines else type(inner).__name__
    return text + (f" (in {loop.group(1)})" if loop and inner is not exc else "")


def output_command(fn):
    """Report an output command's bad input (missing or foreign file, bad option) in one line."""

    @functools.wraps(fn)
    def run(args) -> int:
        from mpsframe.output.summary import OutputError

        try:
            return fn(args)
        except OutputError as exc:
            raise InputError(str(exc).splitlines()[0] if str(exc) else repr(exc)) from None
        except OSError as exc:
            raise InputError(os_error_text(exc)) from None

    return run


def reporting_errors(fn):
    """``fn(args)`` with every refusal as one line on stderr and exit code 2: bad input, the
    file system's refusals (a directory, a file in the way, a lock), a resume that does not
    match, no memory left."""

    @functools.wraps(fn)
    def run(args) -> int:
        from mpsframe.config import ConfigError
        from mpsframe.config.errors import one_line
        from mpsframe.output.checkpoint import ResumeError
        from mpsframe.registry import RegistryError

        try:
            return fn(args)
        except ConfigError as exc:
            print(f"config error: {exc}", file=sys.stderr)
        except (InputError, RegistryError, ResumeError) as exc:
            print(f"error: {one_line(exc)}", file=sys.stderr)
        except BrokenPipeError:  # output piped into head & co.
            sys.stderr.close()
            return EXIT_OK
        except OSError as exc:  # the file system's refusals: a directory, a file in the way
            print(f"error: {one_line(os_error_text(exc))}", file=sys.stderr)
        except MemoryError:
            print("error: out of memory (a smaller scene: scene.l0, the fluid blocks)",
                  file=sys.stderr)  # fmt: skip
        return EXIT_INPUT

    return run
