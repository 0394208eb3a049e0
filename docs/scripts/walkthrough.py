"""The README's walkthrough as a new user types it: every fenced shell command of README.md and
then docs/usage.md, in the order written, in a fresh copy of the repository.

A fence whose previous non-blank line is ``<!-- walkthrough: skip: REASON -->`` is not run (the
install line, which made the environment this runs in; the test commands, which CI runs
around this; commands meant for other machines, such as ``dask scheduler``).  ```python fences
run with the interpreter that runs this.  Long runs are shortened through ``MPSFRAME_SET``
(:data:`SHORTEN`), which every config-reading command honours before its own ``--set``
(mpsframe/cli_env.py), so the commands run as written: a ``--set time.end=2.0`` on the
command line still wins, an extension still extends.

    python docs/scripts/walkthrough.py            # shortened, with the numba cache as it is
    python docs/scripts/walkthrough.py --fresh    # with an empty numba cache (a fresh install)

tests/test_walkthrough.py runs it under ``pytest -m validation``.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: the pages of the walkthrough, in order
PAGES = ("README.md", "docs/usage.md")
#: the marker on the line before a fence that is not run
SKIP = re.compile(r"^<!--\s*walkthrough:\s*skip:?\s*(?P<reason>.*?)\s*-->$")
FENCE = re.compile(r"^```(?P<lang>[A-Za-z]*)\s*$")
SHELL = {"bash", "sh", "shell", "console"}
#: the environment that shortens the walkthrough's runs: to 0.25 s of simulated time, past
#: two checkpoints at the README's 0.1 s interval (so a resume has steps to repeat) and the
#: snapshot the README draws at 0.2 s
SHORTEN = {"MPSFRAME_SET": "time.end=0.25"}


@dataclass(frozen=True)
class Command:
    """One command of a page: where it is, its text, how it runs, and why not, if skipped."""

    page: str
    line: int
    text: str
    kind: str  # "shell" or "python"
    skip: str | None = None

    def where(self) -> str:
        return f"{self.page}:{self.line}"


@dataclass(frozen=True)
class Outcome:
    """What a command did."""

    command: Command
    returncode: int
    stdout: str
    stderr: str
    seconds: float


class WalkthroughFailure(AssertionError):
    """The first command that did not exit 0, named with its page and line."""

    def __init__(self, outcome: Outcome) -> None:
        self.outcome = outcome
        c = outcome.command
        tail = "\n".join((outcome.stdout + outcome.stderr).replace("\r", "\n").splitlines()[-15:])
        super().__init__(f"{c.where()}: `{c.text}` exited {outcome.returncode}\n{tail}")


def commands(page: Path, name: str | None = None) -> list[Command]:
    """The commands of one markdown page: each line of a shell fence (comments and blank lines
    left out, backslash continuations joined) and each python fence whole."""
    name = name or page.name
    lines = page.read_text().splitlines()
    out: list[Command] = []
    i = 0
    while i < len(lines):
        fence = FENCE.match(lines[i].strip())
        if not fence or not fence["lang"]:
            i += 1
            continue
        lang = fence["lang"].lower()
        before = next((ln.strip() for ln in reversed(lines[:i]) if ln.strip()), "")
        marker = SKIP.match(before)
        skip = (marker["reason"] or "marked") if marker else None
        body: list[tuple[int, str]] = []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append((i + 1, lines[i]))
            i += 1
        i += 1
        if lang == "python" and body:
            code = "\n".join(text for _, text in body)
            out.append(Command(name, body[0][0], code, "python", skip))
        elif lang in SHELL:
            out.extend(_shell_lines(name, body, skip))
    return out


def _shell_lines(name: str, body: list[tuple[int, str]], skip: str | None) -> list[Command]:
    out, pending, start = [], "", 0
    for number, text in body:
        stripped = text.strip()
        if not pending and (not stripped or stripped.startswith("#")):
            continue
        if not pending:
            start = number
        if stripped.endswith("\\"):
            pending += stripped[:-1] + " "
            continue
        out.append(Command(name, start, pending + stripped, "shell", skip))
        pending = ""
    return out


def walkthrough(root: Path = ROOT, pages: tuple[str, ...] = PAGES) -> list[Command]:
    """Every command of ``pages``, in order."""
    return [c for page in pages for c in commands(root / page, page)]


def copy_repository(root: Path, dest: Path) -> Path:
    """The files a clone has (tracked, or new and not ignored: what the next commit holds) in
    ``dest``; no run outputs, caches or virtual environment of the working copy."""
    listed = subprocess.run(
        ["git", "-C", str(root), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        capture_output=True, check=False,
    )  # fmt: skip
    if listed.returncode == 0:
        for rel in filter(None, listed.stdout.decode().split("\0")):
            src = root / rel
            if src.is_file():
                (dest / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dest / rel)
        return dest
    ignore = shutil.ignore_patterns(".git", ".venv", "runs", "sweeps", "__pycache__", "*.h5")
    shutil.copytree(root, dest, ignore=ignore, dirs_exist_ok=True)
    return dest


def environment(extra: dict[str, str] | None = None) -> dict[str, str]:
    """This environment with this interpreter's scripts first on PATH (``mpsframe``, ``pytest``
    as the installed venv has them) and ``extra``."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env.update(extra or {})
    return env


def run(
    cmds: list[Command], cwd: Path, env: dict[str, str], timeout: float = 900, echo: bool = False
) -> list[Outcome]:
    """Run the commands not skipped, in order, in ``cwd``; raise WalkthroughFailure at the
    first that does not exit 0 (the ones after it are not run)."""
    done = []
    for c in cmds:
        if c.skip is not None:
            continue
        argv = ["bash", "-c", c.text] if c.kind == "shell" else [sys.executable, "-c", c.text]
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True,
                                  timeout=timeout, check=False)  # fmt: skip
            outcome = Outcome(c, proc.returncode, proc.stdout, proc.stderr,
                              time.perf_counter() - t0)  # fmt: skip
        except subprocess.TimeoutExpired as exc:
            text = exc.stdout.decode() if isinstance(exc.stdout, bytes) else exc.stdout or ""
            outcome = Outcome(c, -1, text, f"timed out after {timeout:g} s", timeout)
        if echo:
            print(f"{outcome.seconds:6.1f} s  {c.where()}  {c.text.splitlines()[0]}", flush=True)
        if outcome.returncode != 0:
            raise WalkthroughFailure(outcome)
        done.append(outcome)
    return done


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fresh", action="store_true", help="an empty numba cache")
    parser.add_argument("--keep", action="store_true", help="keep the copy (printed)")
    args = parser.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="mpsframe-walkthrough-"))
    extra = dict(SHORTEN)
    if args.fresh:
        extra["NUMBA_CACHE_DIR"] = str(tmp / "numba-cache")
    t0 = time.perf_counter()
    try:
        run(walkthrough(), copy_repository(ROOT, tmp / "repo"), environment(extra), echo=True)
    except WalkthroughFailure as exc:
        print(exc, file=sys.stderr)
        return 1
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    print(f"walkthrough done in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
