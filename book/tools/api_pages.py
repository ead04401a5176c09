"""Write the API reference pages (``book/api/*.md``) and its table of contents from the package itself.

Usage: ``python book/tools/api_pages.py`` (from the repository root; ``--check`` only reports pages that
differ). ``make book`` runs it before every build, so a new module of ``rotorlib`` gets its page and its
``_toc.yml`` entry without a hand edit; the test ``tests/test_pages.py::test_api_pages_are_written_by_the_tool``
fails, naming this command, while a committed page is missing or stale.

Each public module ``rotorlib.X`` gets ``book/api/X.md``: ``automodule`` over its ``__all__``; then every name
that one of its public submodules exports and ``rotorlib.X`` does not (a function, a class, or a limit such as
``rotorlib.fem.beam.MAX_ELEMENTS``); then its constants, each documented where it is assigned (autodoc reads the
``#:`` comment there). The index page's table is the ``Submodules`` section of ``rotorlib``'s docstring, in
its order (modules it does not list follow, with the first line of their own docstring).
"""

import importlib
import inspect
import pkgutil
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
API = ROOT / "book" / "api"
TOC = ROOT / "_toc.yml"
#: A constant whose repr is longer than this is shown without its value (``:no-value:``).
LONGEST_VALUE = 100

INDEX_HEAD = """# API reference

Every public name of `rotorlib`, rendered from its docstring: what it
computes, its parameters with their types, what it returns and what it
refuses. The chapter pages link here at the first mention of each name.

Submodules load on first use: after `import rotorlib as rl`, a call such as
`rl.fem.uniform_beam_frequencies(speed=12.0)` needs no other import.

<!-- Written by book/tools/api_pages.py from the package: edit the docstrings, then run it. -->

| module | what it holds |
|---|---|
"""


def _package():
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    return importlib.import_module("rotorlib")


def _submodules(module):
    """``module`` and every module below it (private ones too: constants may be assigned there)."""
    found = [module]
    for info in pkgutil.walk_packages(getattr(module, "__path__", []), module.__name__ + "."):
        found.append(importlib.import_module(info.name))
    return found


def _public(name):
    return not any(part.startswith("_") for part in name.split("."))


def _is_constant(obj):
    return not callable(obj) and not inspect.ismodule(obj)


def _assigned_in(modules, attr, obj):
    """The module whose source assigns ``attr`` (to this very object) at module level; None when none of
    ``modules`` does (a constant re-exported from another package is documented on that package's page)."""
    # ``NAME = ...``, ``NAME: type = ...`` or one target of ``A, NAME = ...``
    pattern = re.compile(rf"^(\w+\s*,\s*)*{re.escape(attr)}\s*(,[^=\n]*)?(:[^=]*)?=", re.MULTILINE)
    for module in sorted(modules, key=lambda m: -m.__name__.count(".")):   # the deepest first
        if getattr(module, attr, None) is obj and pattern.search(inspect.getsource(module)):
            return module
    return None


def _autodata(module, attr, obj):
    """The directive of a constant assigned in ``module`` (never the page's own module: its automodule documents
    those already, and a second entry would be a duplicate description)."""
    lines = [f".. autodata:: {module.__name__}.{attr}"]
    if len(repr(obj)) > LONGEST_VALUE:
        lines.append("   :no-value:")
    return "\n".join(lines)


def _home(obj):
    """The area (``rotorlib.<area>``) whose code defines a class or function; None for anything else."""
    module = getattr(obj, "__module__", None) if (inspect.isclass(obj) or inspect.isfunction(obj)) else None
    parts = (module or "").split(".")
    public = len(parts) > 1 and parts[0] == "rotorlib" and not parts[1].startswith("_")
    return parts[1] if public else None     # a private module's names are documented where they are exported


def _defined(obj):
    """The dotted name under which its home page documents ``obj`` (its area's public path)."""
    area = importlib.import_module(f"rotorlib.{_home(obj)}")
    return f"rotorlib.{_home(obj)}.{obj.__name__}" if getattr(area, obj.__name__, None) is obj \
        else f"{obj.__module__}.{obj.__qualname__}"


def module_page(name):
    """The Markdown text of ``book/api/<name>.md``."""
    _package()
    top = importlib.import_module(f"rotorlib.{name}")
    modules = _submodules(top)
    exported = {id(getattr(top, a)) for a in getattr(top, "__all__", ())}
    # a class or function re-exported from another area (``results`` is all of them) is documented on its
    # home page only, and listed here as a link: two descriptions of one object are a Sphinx warning
    foreign = [a for a in getattr(top, "__all__", ()) if _home(getattr(top, a)) not in (None, name)]
    automodule = f".. automodule:: rotorlib.{name}\n   :members:\n   :special-members: __call__"
    if foreign:
        automodule += "\n   :exclude-members: " + ", ".join(foreign)
    parts = [f"# rotorlib.{name}\n", "```{eval-rst}\n" + automodule + "\n```\n"]
    if foreign:
        links = [f"- {{py:{'class' if inspect.isclass(getattr(top, a)) else 'func'}}}`rotorlib.{name}.{a} "
                 f"<{_defined(getattr(top, a))}>`" for a in foreign]
        parts.append("## Re-exported here\n")
        parts.append(f"Importable from `rotorlib.{name}`; each is documented beside the code that defines it.\n")
        parts.append("\n".join(links) + "\n")
    extra, constants = [], []
    for attr in getattr(top, "__all__", ()):
        obj = getattr(top, attr)
        if _is_constant(obj) and (where := _assigned_in(modules, attr, obj)) not in (top, None):
            constants.append(_autodata(where, attr, obj))
    seen = set(exported)
    for module in modules[1:]:
        if not _public(module.__name__):
            continue
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr)
            if id(obj) in seen or inspect.ismodule(obj):
                continue
            seen.add(id(obj))
            if _is_constant(obj):
                if (where := _assigned_in(modules, attr, obj)) not in (top, None):
                    constants.append(_autodata(where, attr, obj))
            else:
                kind = "autoclass" if inspect.isclass(obj) else "autofunction"
                members = "\n   :members:" if inspect.isclass(obj) else ""     # its methods, documented here only
                extra.append(f".. {kind}:: {module.__name__}.{attr}{members}")
    if extra:
        parts.append("## Also in its submodules\n")
        parts.append("```{eval-rst}\n" + "\n\n".join(extra) + "\n```\n")
    if constants:
        parts.append("## Constants\n")
        parts.append(f"Importable from `rotorlib.{name}` or the submodule that exports them; each is documented "
                     "where it is defined.\n")
        parts.append("```{eval-rst}\n" + "\n\n".join(constants) + "\n```\n")
    return "\n".join(parts)


def _described():
    """(name, description) of every public module: the docstring's Submodules section first, in its order."""
    rl = _package()
    text = inspect.getdoc(rl)
    section = text.split("Submodules\n----------\n", 1)[1]
    described, name = {}, None
    for line in section.splitlines():
        if line and not line.startswith(" "):
            name = line.strip()
            described[name] = []
        elif name and line.strip():
            described[name].append(line.strip())
    out = [(n, " ".join(d)) for n, d in described.items() if n in rl._SUBMODULES]
    for n in rl._SUBMODULES:
        if n not in described:
            doc = inspect.getdoc(importlib.import_module(f"rotorlib.{n}")) or ""
            out.append((n, doc.split("\n\n")[0].replace("\n", " ")))
    return out


def index_page():
    """The Markdown text of ``book/api/index.md``."""
    rows = [f"| [`rotorlib.{n}`]({n}.md) | {d} |" for n, d in _described()]
    return INDEX_HEAD + "\n".join(rows) + "\n"


def toc_text(toc):
    """``_toc.yml`` with the API reference's sections listing every module page, in the index's order."""
    entries = "".join(f"          - file: book/api/{n}\n" for n, _ in _described())
    pattern = re.compile(r"(      - file: book/api/index\n        sections:\n)(?:          - file: book/api/.*\n)*")
    if not pattern.search(toc):
        raise ValueError("_toc.yml has no 'file: book/api/index' entry with sections")
    return pattern.sub(lambda m: m.group(1) + entries, toc, count=1)


def pages():
    """Every file this tool writes: {path: text}."""
    out = {API / "index.md": index_page(), TOC: toc_text(TOC.read_text())}
    for n, _ in _described():
        out[API / f"{n}.md"] = module_page(n)
    return out


def main(argv):
    check = "--check" in argv[1:]
    wanted = pages()
    stale = [p for p, text in wanted.items() if not p.exists() or p.read_text() != text]
    orphans = [p for p in API.glob("*.md") if p not in wanted]
    if check:
        for p in stale + orphans:
            print(f"api_pages: {p.relative_to(ROOT)} is {'stale' if p in stale else 'not a module page'}")
        return 1 if stale or orphans else 0
    for p in stale:
        p.write_text(wanted[p])
        print(f"api_pages: wrote {p.relative_to(ROOT)}")
    for p in orphans:
        p.unlink()
        print(f"api_pages: removed {p.relative_to(ROOT)} (no such module)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
