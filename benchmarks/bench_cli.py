"""Wall time of the whole L/40 dam break to 1 s as a user runs it: ``mpsframe run``.

    python benchmarks/bench_cli.py            # writes benchmarks/results/cli_l40.json

One fresh process (interpreter start, imports, numba cache load, the run, HDF5 output), timed
from outside; the machine's busy cores are recorded to show whether another job ran alongside.
The run's accuracy is recorded with it (time to solution means at a stated accuracy): the front
against Martin & Moyce, raw and with the 0.2 shift, and the wall penetrations (issue 11:
<= 25 s with raw <= 15 %, shifted <= 4 % and none).
"""

from __future__ import annotations

import json
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, cpu_counters, machine_info  # noqa: E402
from bench_dam_break import front_errors  # noqa: E402

import mpsframe  # noqa: E402


def main() -> None:
    exe = shutil.which("mpsframe", path=str(Path(sys.executable).parent)) or "mpsframe"
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [exe, "run", str(ROOT / "configs" / "dam_break.yaml"), "-o", f"{tmp}/run.h5", "-q"]
        before, t0 = cpu_counters(), time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()
        wall = time.perf_counter() - t0
        after = cpu_counters()
        with mpsframe.open_run(f"{tmp}/run.h5") as run:
            d = {k: v[run.diagnostics["step"] > 0] for k, v in run.diagnostics.items()}
            accuracy = front_errors(d, 0.08, 9.8)
            accuracy["wall_penetrations"] = int(d["wall_penetrations"].max())
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    busy = sum(after[k] - before[k] for k in ("user", "nice", "system", "irq", "softirq"))
    result = {
        "command": "mpsframe run configs/dam_break.yaml -o <tmp>/run.h5 -q",
        "cli_output": out,
        "elapsed_s": wall,
        "process_cores": (usage.ru_utime + usage.ru_stime) / wall,
        "machine_busy_cores": busy / wall,
        "steal_s": after.get("steal", 0.0) - before.get("steal", 0.0),
        **accuracy,
        "machine": machine_info(),
    }
    path = ROOT / "benchmarks" / "results" / "cli_l40.json"
    path.write_text(json.dumps(result, indent=2))
    print(
        f"{out}\nprocess elapsed {wall:.1f} s; front {accuracy['front_rms_raw']:.1%} raw, "
        f"{accuracy['front_rms_shift_0.2']:.1%} shifted, {accuracy['wall_penetrations']} "
        f"penetrations; wrote {path}"
    )


if __name__ == "__main__":
    main()
