"""The page conventions of book/how-to-use.md, checked on the notebook sources of every page in _toc.yml.

Pages teach, they do not log: plotting, tables and checks are folded; the visible cells are short library
calls; every check is a recorded claim; live sliders are not left as dead code in the HTML; our own
equations carry no numbers that could be mistaken for the book's; drawings have alt text; every chapter
has at least three exercises with folded, executed solutions.
"""

import json
import re
from collections import Counter
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
FOLDED = {"hide-input", "hide-cell", "remove-cell", "remove-input"}
LONGEST_LINE = 80
LONGEST_VISIBLE_CELL = 16   # lines: a parameter choice and a library call or two, one argument a line


def _notebooks():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [c["file"] for part in toc["parts"] for c in part["chapters"]]
    return [f for f in files if f.startswith("chapters/ch") and (ROOT / f"{f}.ipynb").exists()]


NOTEBOOKS = _notebooks()


def _cells(page):
    return json.loads((ROOT / f"{page}.ipynb").read_text())["cells"]


def _tags(cell):
    return set(cell.get("metadata", {}).get("tags", []))


def _code(cell):
    return "".join(cell["source"])


@pytest.mark.parametrize("page", NOTEBOOKS)
def test_code_serves_the_reader(page):
    problems = []
    for i, cell in enumerate(_cells(page)):
        if cell["cell_type"] != "code":
            continue
        src, tags = _code(cell), _tags(cell)
        long = [line for line in src.splitlines() if len(line) > LONGEST_LINE]
        if long:
            problems.append(f"cell {i}: {len(long)} lines over {LONGEST_LINE} characters")
        if "rl.widgets.live(" in src and "remove-cell" not in tags:
            problems.append(f"cell {i}: a live explorer left in the HTML (tag it remove-cell)")
        if "rl.widgets.live(" in src and "skip-execution" not in tags:
            # nbclient (the book build) answers an Output widget's output with a comm message sent
            # on the shell channel; when that send meets the cell's execute_reply, the reply goes
            # unnoticed until the cell timeout (120 s here): the notebook then breaks the 60 s limit.
            # nbval still runs these cells, so they stay tested.
            problems.append(f"cell {i}: a live explorer executed by the book build (tag it skip-execution)")
        visible = not tags & FOLDED
        if visible and len(src.splitlines()) > LONGEST_VISIBLE_CELL:
            problems.append(f"cell {i}: {len(src.splitlines())} visible lines (fold or split it)")
        if visible and re.search(r"rl\.claims\.|\.set_xlabel|\.legend\(|display\(Markdown", src):
            problems.append(f"cell {i}: a check, plot or table left unfolded (tag it hide-input)")
    assert problems == []


@pytest.mark.parametrize("page", NOTEBOOKS)
def test_checks_are_recorded_claims(page):
    """Every check goes through rotorlib.claims (printed, recorded for the report, fatal when false)."""
    code = [(i, _code(c)) for i, c in enumerate(_cells(page)) if c["cell_type"] == "code"]
    bare = [i for i, src in code if re.search(r"^\s*assert\b", src, re.M)]
    assert bare == [], f"cells {bare} check with a bare assert instead of rl.claims.check/confirm"
    assert any("rl.claims." in src for _, src in code), "the page makes no claim"


@pytest.mark.parametrize("page", NOTEBOOKS)
def test_equations_and_drawings(page):
    text = "\n".join("".join(c["source"]) for c in _cells(page) if c["cell_type"] == "markdown")
    numbered = re.findall(r"\$\$[ \t]*\(([\w:.-]+)\)[ \t]*$", text, re.M)  # MyST's "$$ (label)"
    assert numbered == [], f"our own equations numbered beside the book's: {numbered} (use \\tag{{name}})"
    for figure in re.findall(r":::\{figure\}.*?:::", text, re.S):
        assert re.search(r"(?m)^:?alt:\s*\S", figure), f"a drawing without alt text: {figure[:80]}"
        # MyST keeps only the first line of ":alt: ..." and moves indented continuations into the caption
        assert not re.search(r"(?m)^:alt:.*\n  \S", figure), f"a multi-line :alt: is cut: {figure[:80]}"


def test_every_chapter_has_three_exercises_with_folded_solutions():
    exercises, solutions = Counter(), Counter()
    for page in NOTEBOOKS:
        chapter = page.split("/")[1].split("_")[0]
        for cell in _cells(page):
            src = "".join(cell["source"])
            if cell["cell_type"] == "markdown":
                exercises[chapter] += len(re.findall(r"^#+ .*Exercise|^\*\*Exercise", src, re.M))
                solutions[chapter] += src.count("{dropdown}")
    short = {ch: n for ch, n in exercises.items() if n < 3}
    assert short == {}, f"chapters with fewer than three exercises: {short}"
    unfolded = {ch: (exercises[ch], solutions[ch]) for ch in exercises if solutions[ch] < 3}
    assert unfolded == {}, f"chapters with fewer than three folded solutions: {unfolded}"


def test_live_cells_are_announced():
    """Where a live explorer is removed from the HTML, the page says how to get it."""
    silent = []
    for page in NOTEBOOKS:
        cells = _cells(page)
        if any("rl.widgets.live(" in _code(c) for c in cells if c["cell_type"] == "code"):
            text = " ".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
            if "Run this notebook for live sliders" not in " ".join(text.split()):
                silent.append(page)
    assert silent == []


def test_drawings_are_reproduced_by_their_scripts(tmp_path):
    """Every SVG of book/figures is written, byte for byte, by the scripts beside it, and every one is used."""
    import shutil
    import subprocess
    import sys

    figures = ROOT / "book" / "figures"
    copy = tmp_path / "figures"
    shutil.copytree(figures, copy, ignore=shutil.ignore_patterns("*.svg", "__pycache__"))
    for script in sorted(copy.glob("ch*.py")):
        subprocess.run([sys.executable, str(script)], check=True, capture_output=True, cwd=tmp_path)
    committed = {p.name: p.read_bytes() for p in figures.glob("*.svg")}
    written = {p.name: p.read_bytes() for p in copy.glob("*.svg")}
    assert sorted(written) == sorted(committed), "SVGs without a script, or scripts whose SVG is not committed"
    assert [n for n in committed if committed[n] != written[n]] == [], "SVGs that differ from their script's output"
    sources = "".join((ROOT / f"{page}.ipynb").read_text() for page in NOTEBOOKS)
    assert [n for n in committed if n not in sources] == [], "drawings no page shows"


def test_api_pages_are_written_by_the_tool():
    """Every public module has its API page and _toc.yml entry, as book/tools/api_pages.py writes them.

    No page of the reference is written by hand: a new module (or a new constant of a submodule) needs only
    ``python book/tools/api_pages.py``.
    """
    import importlib.util

    spec = importlib.util.spec_from_file_location("api_pages", ROOT / "book" / "tools" / "api_pages.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    wanted = tool.pages()
    stale = sorted(str(p.relative_to(ROOT)) for p, text in wanted.items() if not p.exists() or p.read_text() != text)
    orphans = sorted(p.name for p in (ROOT / "book" / "api").glob("*.md") if p not in wanted)
    assert stale == [] and orphans == [], (f"API pages out of date {stale}, pages of no module {orphans}: "
                                           "run `python book/tools/api_pages.py`")
    import rotorlib

    pages = {p.stem for p in wanted if p.parent.name == "api"} - {"index"}
    assert pages == {n for n in rotorlib.__all__ if n != "__version__"}
