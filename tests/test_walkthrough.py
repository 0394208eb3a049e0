"""The README as a walkthrough that works (issue 23): every shell command of README.md and then
docs/usage.md runs, in the order written, in a fresh copy of the repository, after the install
line (docs/scripts/walkthrough.py).

Shortening: the runs are cut to 0.25 s of simulated time by ``MPSFRAME_SET`` (extra ``--set``
overrides every config-reading command applies before its own) rather than by rewriting the
commands: the commands run exactly as written, a ``--set`` they carry still wins (the
extension's ``time.end=2.0`` really extends), and the variable is a documented feature users
have too (docs/usage.md#shortening-runs-mpsframe_set), tested in tests/test_cli_env.py.  0.25 s
passes two checkpoints at the README's 0.1 s interval, so the resume really resumes.  The
numba cache starts empty, as after an install, so the first run must say it compiles.
"""

from __future__ import annotations

import re

import pytest
from conftest import ROOT, load_script

TOOL = load_script("walkthrough", ROOT / "docs" / "scripts" / "walkthrough.py")
COMMANDS = TOOL.walkthrough()
NOTICE = "mpsframe: compiling the numba loops once after install"
COMPILED = re.compile(r"mpsframe: compiled \d+ numba loops in [0-9.]+ s")


@pytest.mark.validation
def test_every_command_of_the_walkthrough_runs_in_order(tmp_path):
    repo = TOOL.copy_repository(ROOT, tmp_path / "repo")
    env = TOOL.environment({**TOOL.SHORTEN, "NUMBA_CACHE_DIR": str(tmp_path / "numba-cache")})
    done = TOOL.run(COMMANDS, repo, env)  # raises naming the first command that fails
    assert len(done) == sum(c.skip is None for c in COMMANDS) >= 20

    runs = [o for o in done if o.command.text.startswith("mpsframe run ")]
    first, later = runs[0], runs[1:]
    assert first.command.page == "README.md"
    # the first run says it compiles and, at its end, for how long; no later run says anything
    assert first.stderr.count(NOTICE) == 1 and len(COMPILED.findall(first.stderr)) == 1
    for o in later:
        assert NOTICE not in o.stderr and not COMPILED.search(o.stderr), o.command.text

    # the resume starts from a checkpoint before the end and the extension runs past it
    resumed = [o for o in done if "--resume" in o.command.text]
    assert len(resumed) == 2
    at = re.search(r"from its checkpoint at t = ([0-9.]+) s", resumed[0].stdout)
    assert at and 0 < float(at.group(1)) < 0.25, resumed[0].stdout
    assert "to t = 0.25 s" in resumed[0].stdout
    assert "time.end=2.0" in resumed[1].command.text and "to t = 2 s" in resumed[1].stdout
    for name in ("avsp_obstacle.h5", "dam_break.h5", "dam_break_l20.h5", "restart.h5"):
        assert (repo / "runs" / name).is_file(), name


def test_a_failing_command_is_named_and_stops_the_walkthrough(tmp_path):
    """A tiny README: the marked block is skipped, the first command that exits non-zero is
    named with its page and line, and nothing after it runs."""
    (tmp_path / "docs").mkdir()
    (tmp_path / "README.md").write_text(
        "# fake\n\n```bash\necho one > first.txt   # runs\n# a comment\n```\n\n"
        "<!-- walkthrough: skip: another machine -->\n```bash\nfalse\n```\n\n"
        "```python\nopen('second.txt', 'w').write('two')\n```\n\n"
        "```bash\ntest -f first.txt && \\\n  ls no-such-file\ntouch never.txt\n```\n"
    )  # fmt: skip
    (tmp_path / "docs" / "usage.md").write_text("```bash\ntouch later.txt\n```\n")
    cmds = TOOL.walkthrough(tmp_path)
    assert [(c.page, c.line, c.kind, c.skip) for c in cmds] == [
        ("README.md", 4, "shell", None),
        ("README.md", 10, "shell", "another machine"),
        ("README.md", 14, "python", None),
        ("README.md", 18, "shell", None),
        ("README.md", 20, "shell", None),
        ("docs/usage.md", 2, "shell", None),
    ]
    assert cmds[3].text == "test -f first.txt &&  ls no-such-file"
    with pytest.raises(TOOL.WalkthroughFailure) as failed:
        TOOL.run(cmds, tmp_path, TOOL.environment())
    message = str(failed.value)
    assert message.startswith("README.md:18: `test -f first.txt &&  ls no-such-file` exited 2")
    assert "no-such-file" in message.splitlines()[1]
    assert (tmp_path / "first.txt").is_file() and (tmp_path / "second.txt").is_file()
    assert not (tmp_path / "never.txt").exists() and not (tmp_path / "later.txt").exists()


def test_only_the_install_the_tests_and_other_machines_are_skipped():
    """The README's install line and test commands are CI's (.ci/run runs them itself), the
    dask cluster's lines are marked for other machines, and every other command runs."""
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    skipped = [c for c in COMMANDS if c.skip is not None]
    readme = [c.text for c in skipped if c.page == "README.md"]
    assert readme == [
        'python3 -m venv .venv && . .venv/bin/activate && pip install -e ".[test,distributed]"',
        "pytest",
        "pytest -m validation",
    ]
    assert "python3 -m venv .venv" in ci and "pytest" in ci and "pytest -m validation" in ci
    assert 'pip install -e ".[test,distributed]"' in ci and ". .venv/bin/activate" in ci
    others = [c.text for c in skipped if c.page != "README.md"]
    assert len(others) == 3 and all("dask" in text for text in others)
    assert all("another machine" in c.skip or "other machines" in c.skip
               for c in skipped if c.page != "README.md")  # fmt: skip
    for c in COMMANDS:
        if re.search(r"dask (scheduler|worker)|--dask tcp://", c.text):
            assert c.skip is not None, c.where()


def test_the_docs_index_lists_every_page():
    """docs/README.md names every page of docs/ and the usage material that left the README."""
    index = (ROOT / "docs" / "README.md").read_text()
    for page in sorted((ROOT / "docs").glob("*.md")):
        if page.name != "README.md":
            assert f"]({page.name})" in index, page.name
    for anchor in re.findall(r"^## (.+)$", (ROOT / "docs" / "usage.md").read_text(), re.M):
        slug = re.sub(r"[^a-z0-9 _-]", "", anchor.lower()).replace(" ", "-")
        assert f"usage.md#{slug}" in index, anchor
