"""The first run after an install says that it compiles and, at its end, how long it took; a
run whose loops are in numba's cache says nothing (mpsframe/compile_notice.py, issue 23).

Numba's ``numba:compile`` event fires only when a dispatcher compiles (a cache load fires
none), so the notice needs no timing guess.  Checked here on a small cached function in a
module of its own with an empty cache (seconds), and on ``mpsframe run`` and ``mpsframe
compile`` with a cold core under ``-m validation`` (a minute each).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from conftest import CONFIGS, ROOT, cli

from mpsframe.compile_notice import ANNOUNCEMENT

SUMMARY = re.compile(r"^mpsframe: compiled (\d+) numba loops in [0-9.]+ s \(once: .*\)$")

_LOOPS = """
from numba import njit

@njit(cache=True)
def add_one(x):
    return x + 1.0

@njit(cache=True)
def twice(x):
    return 2.0 * add_one(x)

@njit(cache=True)
def other(x):
    return x * x

@njit
def uncached(x):
    return x - 1.0
"""

_PROBE = """
import sys
from mpsframe.compile_notice import CompileNotice
import loops
with CompileNotice(announce=sys.argv[1] == "announce") as notice:
    for name in sys.argv[2:]:
        getattr(loops, name)(1.0)
print(notice.loops)
"""


def _probe(tmp_path, *names: str, announce: bool = True) -> tuple[int, list[str]]:
    """Call the named functions of a module in ``tmp_path`` in a new process whose numba
    cache is ``tmp_path/cache``: (loops compiled, stderr lines)."""
    (tmp_path / "loops.py").write_text(_LOOPS)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"), "PYTHONPATH": str(tmp_path)}
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, "announce" if announce else "quiet", *names],
        capture_output=True, text=True, env=env, cwd=tmp_path, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return int(done.stdout.strip()), done.stderr.strip().splitlines()


def test_the_first_process_says_it_compiles_and_how_long_the_next_says_nothing(tmp_path):
    loops, err = _probe(tmp_path, "twice")
    assert loops == 2  # twice and the add_one it calls
    assert len(err) == 2 and err[0] == ANNOUNCEMENT
    assert SUMMARY.match(err[1]) and SUMMARY.match(err[1]).group(1) == "2"
    assert _probe(tmp_path, "twice") == (0, [])  # from the cache: not a word
    loops, err = _probe(tmp_path, "twice", "other")  # one loop not compiled yet
    assert loops == 1 and err[0] == ANNOUNCEMENT and SUMMARY.match(err[1]) and len(err) == 2


def test_functions_without_a_cache_and_quiet_runs_say_nothing(tmp_path):
    """``uncached`` compiles in every process: announcing it would be said on every run."""
    assert _probe(tmp_path, "uncached") == (0, [])
    assert _probe(tmp_path, "twice", announce=False) == (2, [])


def test_compile_writes_nothing_and_says_what_it_compiled(capsys, tmp_path, monkeypatch):
    import numba

    monkeypatch.chdir(tmp_path)
    threads = numba.get_num_threads()
    rc, out, err = cli(capsys, "compile", CONFIGS / "dam_break_l20.yaml", "--steps", "2")
    assert rc == 0 and err == ""
    assert numba.get_num_threads() == threads  # it steps on one thread, then gives them back
    (line,) = out.strip().splitlines()
    assert re.fullmatch(
        rf"{CONFIGS / 'dam_break_l20.yaml'}: (compiled \d+ numba loops in [0-9.]+ s|"
        r"nothing to compile \(its loops are in numba's cache\))", line
    )  # fmt: skip
    assert list(tmp_path.iterdir()) == []  # no run file, no runs/
    with pytest.raises(SystemExit) as refused:
        cli(capsys, "compile", CONFIGS / "dam_break_l20.yaml", "--steps", "-1")
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert refused.value.code == 2 and "--steps: expected a positive integer, got '-1'" in line


@pytest.mark.validation
def test_after_compile_the_first_run_compiles_nothing(tmp_path):
    """A cold cache: ``mpsframe compile`` compiles the loops of the dam break's first steps,
    and the run after it finds them all in the cache and says nothing."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    config = str(CONFIGS / "dam_break_l20.yaml")

    def mpsframe(*argv: str) -> subprocess.CompletedProcess:
        done = subprocess.run([sys.executable, "-m", "mpsframe", *argv], capture_output=True,
                              text=True, env=env, cwd=ROOT, check=False)  # fmt: skip
        assert done.returncode == 0, done.stderr[-2000:]
        return done

    compiled = mpsframe("compile", config)
    assert re.fullmatch(rf"{config}: compiled \d+ numba loops in [0-9.]+ s\n", compiled.stdout)
    run = mpsframe("run", config, "--set", "time.end=0.05", "-o", str(tmp_path / "a.h5"))
    assert ANNOUNCEMENT not in run.stderr and "numba loops" not in run.stderr
