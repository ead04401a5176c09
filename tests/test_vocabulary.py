"""The parameter vocabulary of rotorlib/DESIGN.md §3, applied to every public signature.

The table in DESIGN.md is the single source: this test reads it, so the document and the rule cannot drift.
"""

import importlib
import inspect
import re
from pathlib import Path

import pytest
from public_surface import public_modules

DESIGN = Path(__file__).resolve().parents[1] / "rotorlib" / "DESIGN.md"
KINDS = ("keyword", "leading", "any")


def vocabulary(text=None):
    """``{name: (kind, synonyms)}`` from the table of DESIGN.md §3."""
    text = DESIGN.read_text() if text is None else text
    section = text.split("## 3.", 1)[1].split("\n## ", 1)[0]
    out = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 5 or not cells[0].startswith("`"):
            continue
        names, kind, banned = re.findall(r"`([^`]+)`", cells[0]), cells[3], re.findall(r"`([^`]+)`", cells[4])
        assert kind in KINDS, f"DESIGN.md §3: kind {kind!r} of {names} is not one of {KINDS}"
        for name in names:
            assert name not in out, f"DESIGN.md §3 lists {name!r} twice"
            out[name] = (kind, tuple(banned))
    return out


def _records():
    results = importlib.import_module("rotorlib.results")
    return {id(getattr(results, n)) for n in results.__all__}


def signatures():
    """``[(where, area, signature)]`` of every public function, method and input-class constructor."""
    records, seen, out = _records(), set(), []

    def add(obj, where):
        if id(obj) in seen:
            return
        seen.add(id(obj))
        try:
            sig = inspect.signature(obj)
        except (TypeError, ValueError):
            return
        module = getattr(obj, "__module__", "") or ""
        out.append((where, module.split(".")[1] if module.count(".") else module, sig))

    for modname in public_modules():
        module = importlib.import_module(modname)
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if not (getattr(obj, "__module__", "") or "").startswith("rotorlib") or inspect.ismodule(obj):
                continue
            if inspect.isclass(obj):
                if issubclass(obj, BaseException):
                    continue
                if id(obj) not in records:
                    add(obj, f"{obj.__module__}.{obj.__qualname__}")
                for key, value in vars(obj).items():
                    if not key.startswith("_") and (inspect.isfunction(value)
                                                    or isinstance(value, (classmethod, staticmethod))):
                        add(getattr(obj, key), f"{obj.__module__}.{obj.__qualname__}.{key}")
            elif callable(obj):
                add(obj, f"{obj.__module__}.{obj.__qualname__}")
    return out


def violations(words=None, found=None):
    """Every breach of the four rules of DESIGN.md §3, as readable lines."""
    words = vocabulary() if words is None else words
    found = signatures() if found is None else found
    banned = {b: name for name, (_, synonyms) in words.items() for b in synonyms}
    areas, problems = {}, []
    for where, area, sig in found:
        params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")
                  and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
        subjects = True     # still in the leading run of subjects
        for p in params:
            areas.setdefault(p.name, set()).add(area)
            if p.name in banned:
                problems.append(f"{where}: parameter {p.name!r} — the vocabulary's word is {banned[p.name]!r}")
            kind = words.get(p.name, ("any",))[0]
            positional = p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
            subjects = subjects and kind == "leading"
            if area != "plotting" and positional and (kind == "keyword" or (kind == "leading" and not subjects)):
                problems.append(f"{where}: {p.name!r} must be keyword-only ({kind} in DESIGN.md §3)")
    for name, where in sorted(areas.items()):
        if len(where) > 1 and name not in words and not name.startswith("_"):
            problems.append(f"{name!r} is a parameter in {sorted(where)}: give it a row in DESIGN.md §3")
    return problems


def test_every_public_signature_speaks_the_vocabulary():
    problems = violations()
    assert not problems, f"{len(problems)} breaches of DESIGN.md §3:\n" + "\n".join(problems)


def test_the_vocabulary_table_is_read():
    words = vocabulary()
    assert len(words) > 60
    assert words["advance_ratio"] == ("keyword", ("mu",))
    assert words["system"][0] == "leading"


def test_each_rule_can_fail():
    def f(system, speed, *, time_elements=1, other=2):
        """A function breaking three rules."""

    def g(x, system, *, beam):
        """``system`` leads only in the leading run."""

    words = {"system": ("leading", ()), "speed": ("keyword", ()), "n_elements": ("keyword", ("time_elements",)),
             "beam": ("leading", ())}
    found = [("f", "timefe", inspect.signature(f)), ("g", "fem", inspect.signature(g)),
             ("h", "aero", inspect.signature(lambda *, other: None))]
    problems = violations(words, found)
    assert any("'speed' must be keyword-only" in p for p in problems)
    assert any("'time_elements'" in p and "'n_elements'" in p for p in problems)
    assert any("g: 'system' must be keyword-only" in p for p in problems)
    assert any("'other' is a parameter in ['aero', 'timefe']" in p for p in problems)
    assert not any(p.startswith("f: 'system'") for p in problems)
    assert not violations(words, [("two", "rotor", inspect.signature(lambda beam, system, *, speed: None))])


@pytest.mark.parametrize("bad", ["| `x` | m | u | sometimes | |"])
def test_an_unknown_kind_is_refused(bad):
    with pytest.raises(AssertionError, match="kind 'sometimes'"):
        vocabulary(f"## 3. V\n\n{bad}\n\n## 4. next\n")
