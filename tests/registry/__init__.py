"""A registry of every public callable of rotorlib, each with one valid example call.

The property tests (``tests/test_properties.py``) take each entry, change one
argument at a time to something bad (NaN, ±inf, negative, zero, empty, wrong
shape, wrong type, a huge count) and require either a ``ValueError``/``TypeError``
whose message names that argument, or a result whose every number is finite.
A meta-test fails when a name in any ``__all__`` of rotorlib has no entry, so a
new public function is covered from its first commit.

The tests mirror the package: ``tests/<area>/`` holds the tests of ``rotorlib.<area>`` and its
``entries.py``, which defines ``ENTRIES``, a list of :class:`Entry`. This package finds every
``tests/*/entries.py`` on disk (no list to keep: a new area's entries are collected from its first commit).
Run ``python tests/registry`` (from the repository root) to print the mutation tally.
"""

import dataclasses
import importlib
import importlib.util
import inspect
import math
import numbers
import pkgutil
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

#: The directory whose subdirectories hold the areas' ``entries.py``.
TESTS = Path(__file__).resolve().parents[1]


def qualified(obj):
    """``module.qualname`` of a function, class, method or classmethod."""
    obj = getattr(obj, "__func__", obj)
    return f"{obj.__module__}.{obj.__qualname__}"


@dataclass(frozen=True)
class Entry:
    """One public callable and a valid example call.

    Attributes
    ----------
    target
        The function, class, or method (``Class.method``) this entry covers.
    kwargs
        A valid example: every argument the mutations exercise, by name.
    call
        ``call(**kwargs)`` performs the call; defaults to ``target`` itself. For a
        method, a function that builds an instance and calls the method.
    counts
        Names of integer count arguments (they also get huge values).
    aliases
        Argument name -> other words an error message may use to name it.
    skip
        Argument name -> why it is not mutated (for example a plotting Axes).
    allow_inf
        The result may hold infinities by design (say why in a comment).
    costly
        Argument name -> (low, high): hypothesis draws of a *valid* value outside this range would only cost
        time (a million Python-level steps, say); such draws are skipped. The fixed mutations still try them.
    draws
        The call draws a matplotlib figure (tens of ms each): the hypothesis test
        gives it fewer examples, so the suite stays fast.
    """

    target: Any
    kwargs: dict
    call: Callable | None = None
    counts: tuple = ()
    aliases: dict = field(default_factory=dict)
    skip: dict = field(default_factory=dict)
    allow_inf: bool = False
    draws: bool = False
    costly: dict = field(default_factory=dict)

    @property
    def name(self):
        return qualified(self.target)

    def run(self, **overrides):
        func = self.call if self.call is not None else self.target
        return func(**{**self.kwargs, **overrides})


def cleared(figure, draw):
    """``draw(**kw)`` on a figure shared by many entries, its Axes cleared now and then so drawings do not pile up."""
    def call(**kw):
        for ax in figure.axes:
            if len(ax.get_children()) > 200:
                ax.cla()
        return draw(**kw)
    return call


def entry_files(root=TESTS):
    """Every ``<area>/entries.py`` under ``root``, sorted by area."""
    return sorted(root.glob("*/entries.py"))


def load_entries(path):
    """The ``ENTRIES`` of one ``entries.py`` (imported once, under the name ``entries_<area>``)."""
    name = f"entries_{path.parent.name}"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise
    return list(sys.modules[name].ENTRIES)


def entries(root=TESTS):
    """Every registered entry, from every area's ``entries.py``."""
    return [entry for path in entry_files(root) for entry in load_entries(path)]


def public_callables():
    """``{qualified name: object}`` of every public callable reachable from an ``__all__`` of rotorlib.

    Functions, classes (their constructor), the public methods a class defines
    (plus ``__call__``), classmethods and staticmethods. Modules, constants,
    exceptions and warnings are left out.
    """
    import rotorlib

    found = {}
    for info in pkgutil.walk_packages(rotorlib.__path__, "rotorlib."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        module = importlib.import_module(info.name)
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr)
            if inspect.ismodule(obj) or not callable(obj):
                continue
            if inspect.isclass(obj):
                if issubclass(obj, BaseException):
                    continue
                found[qualified(obj)] = obj
                for key, value in vars(obj).items():
                    if key.startswith("_") and key != "__call__":
                        continue
                    if inspect.isfunction(value) or isinstance(value, (classmethod, staticmethod)):
                        found[f"{qualified(obj)}.{key}"] = getattr(obj, key)
            else:
                found[qualified(obj)] = obj
    return found


# ---------------------------------------------------------------------------------------------------------
# Mutations: bad values derived from a valid one.

HUGE_COUNT = 10**9


class _Opaque:
    """An object of no expected type."""

    def __repr__(self):
        return "<opaque>"


def _is_number(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def mutations(entry):
    """``[(argument, label, bad value), ...]`` for every mutated argument of ``entry``."""
    out = []
    for name, value in entry.kwargs.items():
        if name in entry.skip:
            continue
        cases = [("none", None), ("opaque", _Opaque())]
        if name in entry.counts:
            cases += [("zero", 0), ("negative", -3), ("huge", HUGE_COUNT), ("float", 2.5), ("bool", True),
                      ("text", "3")]
        elif isinstance(value, bool):
            cases += [("text", "False"), ("int", 0), ("float", 1.0)]
        elif _is_number(value):
            cases += [("nan", math.nan), ("inf", math.inf), ("-inf", -math.inf), ("negative", -abs(value) - 1.0),
                      ("zero", 0.0), ("huge", 1e300), ("text", "1"), ("complex", 1 + 1j), ("bool", True),
                      ("pair", [value, value]), ("empty", [])]
        elif isinstance(value, str):
            cases += [("unknown", "no-such-option"), ("number", 3)]
        elif isinstance(value, (np.ndarray, list, tuple)) and _numeric_array(value):
            array = np.array(value, dtype=float)
            cases += [("text", "1"), ("empty", np.array([])), ("scalar", 0.5), ("complex", array + 1j)]
            if array.size:
                for label, bad in (("nan", math.nan), ("inf", math.inf), ("-inf", -math.inf)):
                    broken = array.copy()
                    broken.flat[-1] = bad
                    cases.append((f"{label}-entry", broken))
                cases += [("negated", -array - 1.0), ("zeros", np.zeros_like(array)), ("huge", array * 1e300),
                          ("wrong-shape", np.ones((*array.shape, 2, 3))), ("flat", array.ravel()[:1])]
        elif callable(value):
            # (a callback's own exception propagates unchanged, so it is not a case here)
            cases += [("returns-nan", lambda *a, **k: math.nan), ("returns-text", lambda *a, **k: "x"),
                      ("returns-empty", lambda *a, **k: np.array([])), ("text", "f"),
                      ("returns-ragged", lambda *a, **k: [[1.0, 2.0], [3.0]]),
                      ("no-arguments", lambda: 1.0), ("three-arguments", lambda a, b, c: 1.0)]
        else:   # an object argument: a beam, a forcing, an inflow, a result
            cases += [("text", "x"), ("number", 1.5), ("list", [value])]
        out.extend((name, label, bad) for label, bad in cases)
    return out


def _numeric_array(value):
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        return False
    return array.dtype.kind in "iuf" and array.dtype != bool


# ---------------------------------------------------------------------------------------------------------
# Outcomes.

NAMED, FINITE = "named error", "finite result"


class Unacceptable(AssertionError):
    """A call that neither refused by name nor returned finite numbers."""


def numbers_in(result, depth=0):
    """Every float array reachable in ``result`` (arrays, numbers, dataclasses, tuples, lists, dicts)."""
    if depth > 4 or result is None or isinstance(result, (str, bytes, bool)):
        return []
    if isinstance(result, (numbers.Number, np.number)):
        return [np.asarray(result, dtype=complex if isinstance(result, complex) else float)]
    if isinstance(result, np.ndarray):
        return [result] if result.dtype.kind in "iufc" else []
    if dataclasses.is_dataclass(result) and not isinstance(result, type):
        return [a for f in dataclasses.fields(result) for a in numbers_in(getattr(result, f.name), depth + 1)]
    if isinstance(result, (list, tuple)):
        return [a for item in result for a in numbers_in(item, depth + 1)]
    if isinstance(result, dict):
        return [a for item in result.values() for a in numbers_in(item, depth + 1)]
    return []   # other objects (figures, widgets, callables) carry no numbers we check


def outcome(entry, argument, value):
    """Call ``entry`` with ``argument=value``; return NAMED or FINITE, or raise :class:`Unacceptable`."""
    words = (argument, *entry.aliases.get(argument, ()))
    try:
        result = entry.run(**{argument: value})
    except (ValueError, TypeError) as exc:
        if any(word in str(exc) for word in words):
            return NAMED
        raise Unacceptable(f"{entry.name}({argument}={_short(value)}): {type(exc).__name__} does not name "
                           f"{argument!r}: {exc}") from exc
    except Exception as exc:
        raise Unacceptable(f"{entry.name}({argument}={_short(value)}) raised {type(exc).__name__}: {exc}") from exc
    assert_finite(entry, result, f"{entry.name}({argument}={_short(value)})")
    return FINITE


def assert_finite(entry, result, where):
    for array in numbers_in(result):
        bad = np.isnan(array) if entry.allow_inf else ~np.isfinite(array)
        if np.any(bad):
            raise Unacceptable(f"{where} returned a non-finite number without an error")


def _short(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."
