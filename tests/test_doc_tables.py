"""The measured tables of docs/ and the README name the commit and settings they were measured
with, and fail here when a config they cite changes a setting they depend on (docs/tables.yaml,
docs/scripts/tables.py; issue 24, point 6)."""

from __future__ import annotations

import pytest
import yaml
from conftest import CONFIGS, ROOT, load_script

TOOL = load_script("doc_tables", ROOT / "docs" / "scripts" / "tables.py")
MANIFEST = TOOL.load_manifest()


def test_every_table_of_the_docs_has_an_entry():
    assert TOOL.table_problems(MANIFEST) == []
    assert len(TOOL.find_tables()) == sum("table" in e for e in MANIFEST["tables"])


def test_every_measured_table_names_its_commit_and_runs():
    """The line under each measured table (and each README paragraph) names its commit."""
    assert TOOL.note_problems(MANIFEST) == []
    for entry in TOOL.measured(MANIFEST):
        assert len(entry["commit"]) >= 7 and entry["runs"], entry["id"]


@pytest.mark.parametrize("entry", TOOL.measured(MANIFEST), ids=lambda e: e["id"])
def test_the_configs_still_give_what_the_table_was_measured_with(entry):
    assert TOOL.setting_problems(MANIFEST, [entry]) == []


def test_a_config_that_changes_a_setting_a_table_depends_on_fails(tmp_path):
    """What the other tests guard against: the VSP cost table's fine run with another Courant
    number (as if dam_break_fine.yaml had changed) is reported, naming table, file and value."""
    changed = tmp_path / "dam_break_fine.yaml"
    changed.write_text(f"extends: {CONFIGS / 'dam_break_fine.yaml'}\nmethod:\n  kernel: "
                       "{h_factor: 2.2}\n")  # fmt: skip
    manifest = TOOL.load_manifest()
    entry = next(e for e in manifest["tables"] if e["id"] == "vsp-cost")
    fine = next(n for n in entry["runs"] if "dam_break_fine" in n)
    manifest["runs"][fine]["config"] = str(changed)
    problems = TOOL.setting_problems(manifest, [entry])
    assert problems == [
        f"docs/vsp.md `vsp-cost` (measured at 29f9181) depends on {changed} "
        "method.kernel.h_factor = 2.1, the config now gives 2.2: re-measure the table and record "
        f"it, or give the measured value in the set of run {fine}"
    ]


def test_the_vsp_cost_table_states_the_settings_it_was_measured_with():
    """Issue 24: docs/vsp.md's 0.66x / 0.62x were measured when the fine run took cfl 0.2, the
    PPE to 1e-8 and the end-of-step collision; the manifest says so, and the README, which
    quoted them as the shipped configs' cost, now quotes the configs at their own defaults
    (issue 20: 0.94x; the paragraph moved to docs/measurements.md with issue 23)."""
    entry = next(e for e in MANIFEST["tables"] if e["id"] == "vsp-cost")
    fine = MANIFEST["runs"][next(n for n in entry["runs"] if "dam_break_fine" in n)]
    assert fine["set"]["time.cfl"] == 0.2 and fine["set"]["method.pressure.tol"] == 1e-8
    assert fine["set"]["method.collision.swept"] is False
    readme = " ".join((ROOT / "README.md").read_text().split())
    summary = " ".join((ROOT / "docs" / "measurements.md").read_text().split())
    assert "0.66x" not in readme + summary and "costs 0.94x the fine run to 1 s" in summary


def test_the_lock_file_is_what_record_writes(tmp_path):
    """docs/tables.lock.yaml holds exactly the runs of the manifest."""
    lock = yaml.safe_load((ROOT / "docs" / "tables.lock.yaml").read_text())
    assert set(lock) == set(MANIFEST["runs"])
