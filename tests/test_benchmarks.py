"""The benchmarks run, so that they cannot rot between two ``make bench`` runs.

``benchmarks/run.py --quick`` runs every benchmark once at small sizes, with its check (each compares the
candidate with its baseline or a reference) but no timing target judged: one run on a shared machine decides
nothing about speed, while a benchmark that crashes fails here.
"""

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_benchmark_runs_in_quick_mode():
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    done = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "run.py"), "--quick"], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    rows = [line for line in done.stdout.splitlines() if "(quick)" in line]
    spec = importlib.util.spec_from_file_location("benchmarks_run", ROOT / "benchmarks" / "run.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert len(rows) == len(module.BENCHMARKS), done.stdout      # every registered benchmark printed its row


def test_an_unknown_selection_is_an_error():
    done = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "run.py"), "--quick", "-k", "no-such-benchmark"],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "no benchmark name contains" in done.stdout
