"""Property tests over the registry of every public callable (``tests/registry``).

Each entry's valid example must give a finite result; each one-argument
mutation of it must be refused with a ValueError/TypeError naming the argument
or give a finite result; hypothesis then draws arbitrary numbers for every
numeric argument with the same requirement. A meta-test keeps the registry
complete.
"""

import math
import warnings

import numpy as np
import pytest
import registry
from hypothesis import assume, given
from hypothesis import settings as hsettings
from hypothesis import strategies as st

ENTRIES = registry.entries()
CASES = [(e, arg, label, value) for e in ENTRIES for arg, label, value in registry.mutations(e)]


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # convergence warnings are allowed; errors are what we test
        yield
    import matplotlib.pyplot as plt

    plt.close("all")


def test_every_public_callable_has_an_entry():
    missing = sorted(set(registry.public_callables()) - {e.name for e in ENTRIES})
    assert not missing, f"public callables without a registry entry (add them to tests/<area>/entries.py): {missing}"


def test_entries_are_found_on_disk_without_a_list(tmp_path):
    """A new area is collected from its ``entries.py`` alone; one area per tests/ subdirectory."""
    (tmp_path / "newarea").mkdir()
    (tmp_path / "newarea" / "entries.py").write_text("from registry import Entry\n\n"
                                                     "ENTRIES = [Entry(divmod, {}, call=lambda: divmod(7, 2))]\n")
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "readme.py").write_text("ENTRIES = 'not an entries file'\n")
    found = registry.entries(tmp_path)
    assert [e.name for e in found] == ["builtins.divmod"] and found[0].run() == (3, 1)
    areas = {p.parent.name for p in registry.entry_files()}
    assert {"timefe", "stability", "periodic", "rotor", "plotting", "widgets"} <= areas


def test_every_entry_is_public_and_unique():
    names = [e.name for e in ENTRIES]
    stale = sorted(set(names) - set(registry.public_callables()))
    assert not stale, f"registry entries that are not public names: {stale}"
    assert len(names) == len(set(names)), "duplicate registry entries"


def test_mutations_cover_every_entry():
    assert {e.name for e, *_ in CASES} == {e.name for e in ENTRIES if set(e.kwargs) - set(e.skip)}


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.name for e in ENTRIES])
def test_valid_example_is_finite(entry):
    registry.assert_finite(entry, entry.run(), f"{entry.name} (valid example)")


@pytest.mark.parametrize(("entry", "argument", "label", "value"), CASES,
                         ids=[f"{e.name}-{arg}-{label}" for e, arg, label, _ in CASES])
def test_mutated_argument_is_named_or_finite(entry, argument, label, value):
    assert registry.outcome(entry, argument, value) in (registry.NAMED, registry.FINITE)


NUMERIC = [(e, arg) for e in ENTRIES for arg, v in e.kwargs.items()
           if arg not in e.skip and registry._is_number(v)]
ANY_NUMBER = (st.floats(allow_nan=True, allow_infinity=True) | st.integers(-(2**70), 2**70)
              | st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1e-12, 1.0 - 1e-15, 1.0 + 1e-15, np.pi / 2]))


def _any_number(entry, argument, value):
    if argument in entry.counts and isinstance(value, int) and abs(value) > registry.HUGE_COUNT:
        value = registry.HUGE_COUNT
    if argument in entry.costly and isinstance(value, (int, float)) and math.isfinite(value) and value > 0:
        low, high = entry.costly[argument]
        assume(low <= value <= high)   # outside: a valid call whose only problem would be its run time
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert registry.outcome(entry, argument, value) in (registry.NAMED, registry.FINITE)


COMPUTING = [(e, a) for e, a in NUMERIC if not e.draws]
DRAWING = [(e, a) for e, a in NUMERIC if e.draws]


@pytest.mark.parametrize(("entry", "argument"), COMPUTING, ids=[f"{e.name}-{a}" for e, a in COMPUTING])
@hsettings(max_examples=25)
@given(value=ANY_NUMBER)
def test_any_number_is_named_or_finite(entry, argument, value):
    _any_number(entry, argument, value)


@pytest.mark.parametrize(("entry", "argument"), DRAWING, ids=[f"{e.name}-{a}" for e, a in DRAWING])
@hsettings(max_examples=6)
@given(value=ANY_NUMBER)
def test_any_number_is_named_or_drawn(entry, argument, value):
    # the same check on calls that draw a figure (tens of ms each): fewer examples keep the suite fast
    _any_number(entry, argument, value)
