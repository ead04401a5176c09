"""Every public name of the redesign's start still resolves (see ``tests/public_surface.py``)."""

from pathlib import Path

from public_surface import resolves

PINNED = Path(__file__).with_name("public_surface.txt")


def test_every_pinned_name_resolves():
    pinned = PINNED.read_text().split()
    missing = [line for line in pinned if not resolves(line)]
    assert len(pinned) > 500, "the pin lost its lines"
    assert not missing, f"{len(missing)} pinned public names no longer resolve: {missing[:20]}"


def test_a_removed_name_is_noticed():
    assert not resolves("rotorlib.timefe:no_such_solver")
    assert not resolves("rotorlib.no_such_module:")

