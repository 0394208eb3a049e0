"""The measured tables of docs/ and the README against the configs they were measured with.

``docs/tables.yaml`` lists every table of ``docs/*.md`` (by its header row) and the measured
paragraphs of the README and docs pages (by a snippet): a reference table says what it is, a
measured one names the commit its numbers were measured on and its runs, each a config with
the ``--set`` overrides the measurement used (``set``) and the settings the numbers depend on
with the values they had (``runs``; their values, recorded by ``record``, in
``docs/tables.lock.yaml``).
``tests/test_doc_tables.py`` fails when

- a table of docs/ has no entry, or an entry no table;
- a measured table's note (the line under it, written by ``notes``) or a README paragraph does
  not name its commit and runs;
- a config a measured table cites now gives another value for a setting the table depends on.

After re-measuring a table: give its entry the new commit (and drop the ``set`` values the
configs now hold), then::

    python docs/scripts/tables.py record    # the runs' settings from the configs as they are
    python docs/scripts/tables.py notes     # the line under every measured table
    python docs/scripts/tables.py check     # what the test checks
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[2]
MANIFEST = ROOT / "docs" / "tables.yaml"
#: the values of each run's settings as measured (written by ``record``)
LOCK = ROOT / "docs" / "tables.lock.yaml"
NOTE = re.compile(r"^<sub>(Measured at|Describes the configs at) .*</sub>$")


@dataclass(frozen=True)
class Table:
    """A markdown table: its file, the line of its header row (1-based) and that row."""

    doc: str
    line: int
    header: str


def find_tables(root: Path = ROOT) -> list[Table]:
    """Every markdown table of docs/*.md, in file order."""
    out = []
    for path in sorted((root / "docs").glob("*.md")):
        lines = path.read_text().splitlines()
        for i, line in enumerate(lines):
            if line.startswith("|") and (i == 0 or not lines[i - 1].startswith("|")):
                out.append(Table(str(path.relative_to(root)), i + 1, line.strip()))
    return out


def load_manifest(path: Path = MANIFEST) -> dict[str, Any]:
    """The manifest with each run's recorded settings (from the lock file beside it)."""
    manifest = yaml.safe_load(path.read_text())
    lock_path = path.with_name(LOCK.name)
    lock = yaml.safe_load(lock_path.read_text()) if lock_path.exists() else {}
    for name, run in manifest["runs"].items():
        run["settings"] = (lock or {}).get(name, {})
    return manifest


def flatten(node: Any, at: str = "", depth: int = 2) -> dict[str, Any]:
    """Nested mappings as dotted paths, ``depth`` levels deep (``method.pressure``,
    ``scene.l0``); what lies below stays a mapping or list."""
    if isinstance(node, dict) and node and depth > 0:
        out: dict[str, Any] = {}
        for key, value in node.items():
            out.update(flatten(value, f"{at}.{key}" if at else str(key), depth - 1))
        return out
    return {at: node}


def run_config(run: dict[str, Any]) -> tuple[Path, dict[str, Any], list[str]]:
    """(config file, overrides, paths the run does not fix) of a run: a config with its
    ``set``, or a sweep's base with the sweep's overrides and ``set``, whose axes and variants
    are the table's rows, not its settings."""
    if "sweep" not in run:
        return ROOT / run["config"], dict(run.get("set") or {}), []
    path = ROOT / run["sweep"]
    spec = yaml.safe_load(path.read_text())
    free = [*spec.get("axes", {}), *(k for v in (spec.get("variants") or {}).values() for k in v)]
    return (path.parent / spec["base"]).resolve(), {**spec.get("overrides", {}),
                                                     **(run.get("set") or {})}, free  # fmt: skip


def resolved_settings(run: dict[str, Any], depends: list[str]) -> dict[str, Any]:
    """The settings of ``depends`` (dotted paths, sections or values) of a run, resolved by the
    schema and flattened to dotted leaves."""
    from mpsframe.config import dump_config, load_config

    path, overrides, free = run_config(run)
    config = yaml.safe_load(dump_config(load_config(path, overrides)))
    flat = flatten(config)
    return {k: v for k, v in flat.items()
            if any(k == d or k.startswith(d + ".") for d in depends)
            and not any(k == f or k.startswith(f + ".") for f in free)}  # fmt: skip


def difference(recorded: Any, now: Any, at: str) -> tuple[str, Any, Any] | None:
    """(path, recorded, now) of the first difference below a setting, or None."""
    sys.path.insert(0, str(ROOT))
    from mpsframe.config.compare import first_difference

    found = first_difference(recorded, now)
    if found is None:
        return None
    where, was, is_now = found
    return ".".join([at, *map(str, where)]), was, is_now


def _text(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True, width=1000).strip().removesuffix(
        "\n..."
    ).removesuffix(" ...")


def note(entry: dict[str, Any], runs: dict[str, Any]) -> str:
    """The line under a measured table: commit, configs and their overrides, the entry."""
    parts = []
    for name in entry["runs"]:
        run = runs[name]
        sets = " ".join(f"{k}={_text(v)}" for k, v in (run.get("set") or {}).items())
        source = run.get("sweep") or run["config"]
        parts.append(f"`{Path(source).name}`" + (f" with `{sets}`" if sets else ""))
    extra = f"; {entry['note']}" if entry.get("note") else ""
    verb = "Describes the configs at" if entry.get("describes") else "Measured at"
    return (f"<sub>{verb} `{entry['commit']}`: {'; '.join(parts)}{extra} "
            f"(docs/tables.yaml `{entry['id']}`)</sub>")  # fmt: skip


def table_problems(manifest: dict[str, Any], root: Path = ROOT) -> list[str]:
    """Tables of docs/ without an entry, and entries without their table."""
    problems = []
    tables = find_tables(root)
    keys = [(e["doc"], e["table"].strip()) for e in manifest["tables"] if "table" in e]
    for t in tables:
        if (t.doc, t.header) not in keys:
            problems.append(f"{t.doc}:{t.line}: table {t.header[:60]!r} has no entry in "
                            "docs/tables.yaml (commit and runs, or measured: false)")  # fmt: skip
    present = {(t.doc, t.header) for t in tables}
    for doc, header in sorted(set(keys) - present):
        problems.append(f"docs/tables.yaml: no table {header[:60]!r} in {doc}")
    return problems


def measured(manifest: dict[str, Any]) -> list[dict[str, Any]]:
    return [e for e in manifest["tables"] if e.get("measured") is not False]


def note_problems(manifest: dict[str, Any], root: Path = ROOT) -> list[str]:
    """Measured tables whose note (the line under them) is not the manifest's, and README
    paragraphs that do not name their commit."""
    problems = []
    for entry in measured(manifest):
        where = f"{entry['doc']} `{entry['id']}`"
        text = (root / entry["doc"]).read_text()
        if "table" not in entry:
            start = text.find(entry["anchor"])
            if start < 0:
                problems.append(f"{where}: no paragraph holds {entry['anchor']!r}")
                continue
            ends = [i for i in (text.find("\n\n", start), text.find("\n- ", start)) if i >= 0]
            if entry["commit"] not in text[start : min(ends, default=len(text))]:
                problems.append(f"{where}: the paragraph does not name commit {entry['commit']}")
            continue
        lines = text.splitlines()
        for i, line in enumerate(lines):
            if line.strip() != entry["table"].strip() or lines[i - 1].startswith("|"):
                continue
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            if (lines[j + 1] if j + 1 < len(lines) else "") != note(entry, manifest["runs"]):
                problems.append(f"{where}: the line under the table is not its note "
                                "(python docs/scripts/tables.py notes)")  # fmt: skip
    return problems


def setting_problems(manifest: dict[str, Any], entries=None) -> list[str]:
    """Settings a measured table depends on that its configs now give another value."""
    runs, depends = manifest["runs"], manifest["depends"]
    problems = []
    resolved: dict[str, dict[str, Any]] = {}
    for entry in entries or measured(manifest):
        where = f"{entry['doc']} `{entry['id']}`"
        for name in entry["runs"]:
            run = runs[name]
            if name not in resolved:
                resolved[name] = resolved_settings(run, depends)
            now, source = resolved[name], run.get("sweep") or run["config"]
            for path, value in run["settings"].items():
                found = difference(value, now.get(path, "(no such setting)"), path)
                if found is not None:
                    problems.append(
                        f"{where} (measured at {entry['commit']}) depends on {source} "
                        f"{found[0]} = {found[1]!r}, the config now gives {found[2]!r}: "
                        "re-measure the table and record it, or give the measured value in "
                        f"the set of run {name}"
                    )
            for path in sorted(set(now) - set(run["settings"])):
                problems.append(f"{where}: {source} has a setting {path} = {now[path]!r} "
                                "its record lacks (docs/scripts/tables.py record)")  # fmt: skip
    return problems


def check(root: Path = ROOT) -> list[str]:
    """Every problem the test reports, one line each."""
    manifest = load_manifest(root / "docs" / "tables.yaml")
    return [*table_problems(manifest, root), *note_problems(manifest, root),
            *setting_problems(manifest)]  # fmt: skip


def record(path: Path = MANIFEST) -> None:
    """Write every run's settings, from the configs as they are now, to the lock file."""
    manifest = load_manifest(path)
    lock = {name: resolved_settings(run, manifest["depends"])
            for name, run in manifest["runs"].items()}  # fmt: skip
    text = yaml.safe_dump(lock, sort_keys=False, width=100, default_flow_style=None)
    path.with_name(LOCK.name).write_text(
        "# Written by `python docs/scripts/tables.py record`: the settings each run of\n"
        "# docs/tables.yaml was measured with (tests/test_doc_tables.py compares them with the\n"
        "# configs).  Do not edit by hand.\n" + text
    )


def write_notes(root: Path = ROOT) -> None:
    """Put each measured table's note on the line under it (after one blank line)."""
    manifest = load_manifest(root / "docs" / "tables.yaml")
    for doc in sorted({e["doc"] for e in manifest["tables"] if "table" in e}):
        path = root / doc
        lines = path.read_text().splitlines()
        for entry in manifest["tables"]:
            if entry["doc"] != doc or "table" not in entry or entry.get("measured") is False:
                continue
            i = 0
            while i < len(lines):
                if lines[i].strip() == entry["table"].strip() and not lines[i - 1].startswith("|"):
                    j = i
                    while j < len(lines) and lines[j].startswith("|"):
                        j += 1
                    if j + 1 < len(lines) and NOTE.match(lines[j + 1]):
                        lines[j + 1] = note(entry, manifest["runs"])
                    else:
                        lines[j:j] = ["", note(entry, manifest["runs"])]
                    i = j
                i += 1
        path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else "check"
    if command == "record":
        record()
    elif command == "notes":
        write_notes()
    else:
        found = check()
        print("\n".join(found) or "docs/tables.yaml: every table matches its configs")
        sys.exit(1 if found else 0)
