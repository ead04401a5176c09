"""Packaging, import cost, lint, and the notebooks' hygiene."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

import rotorlib as rl

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "chapters").rglob("*.ipynb"))


def test_import_does_not_pull_in_matplotlib_ipywidgets_or_mpmath():
    code = ("import sys, rotorlib as rl\n"
            "for m in ('vibration', 'beams', 'aero', 'flap', 'fem', 'results'): getattr(rl, m)\n"
            "print(*(m in sys.modules for m in ('matplotlib', 'ipywidgets', 'mpmath')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False", "False"]


def test_submodules_listed():
    assert {"aero", "beams", "fem", "flap", "plotting", "results", "vibration", "widgets"} <= set(dir(rl))


def test_ruff_is_clean():
    ruff = Path(sys.executable).with_name("ruff")
    if not ruff.exists():
        pytest.skip("ruff is not installed in this environment")
    result = subprocess.run([str(ruff), "check", str(ROOT)], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 2


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_committed_without_outputs(path):
    nb = json.loads(path.read_text())
    dirty = [i for i, c in enumerate(nb["cells"])
             if c["cell_type"] == "code" and (c.get("outputs") or c.get("execution_count"))]
    assert not dirty, f"{path.name}: cells {dirty} have outputs; clear them before committing"
    assert nb["metadata"]["kernelspec"]["name"] == "python3"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_is_in_the_book_and_checks_something(path):
    toc = (ROOT / "_toc.yml").read_text()
    assert path.relative_to(ROOT).with_suffix("").as_posix() in toc, f"{path.name} is not in _toc.yml"
    code = [("".join(c["source"])) for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]
    assert "import rotorlib as rl" in code[0], "the first code cell imports rotorlib"
    if path.parent.name == "validation":   # the report: one table, asserted as a whole
        assert any("assert not failed" in c for c in code), "the validation report must fail on a failed claim"
    else:
        assert sum("assert " in c for c in code) >= 2, "a chapter notebook needs check cells"
