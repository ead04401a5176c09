"""The import rules of rotorlib/DESIGN.md §1, measured on the source (see ``tests/architecture.py``)."""

import textwrap

import architecture


def test_no_import_cycle_counting_function_local_imports():
    graph = architecture.read()
    assert len(graph.files) > 40, "the package was not found"
    assert architecture.cycles(graph) == []


def test_no_rotorlib_module_is_imported_inside_a_function():
    assert architecture.read().local == []


def test_no_private_name_is_taken_from_another_module():
    graph = architecture.read()
    assert graph.private == []
    assert graph.reach == []


def test_no_module_is_over_500_lines():
    assert architecture.long_modules(architecture.read()) == []


def test_each_rule_can_fail(tmp_path):
    """A small package breaking every rule once is caught by each measure."""
    package = tmp_path / "rotorlib"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("from . import b\n")
    (package / "b.py").write_text(textwrap.dedent("""
        def f():
            from . import a
            from .sub.c import _hidden
            return a, _hidden
        """))
    (package / "sub" / "__init__.py").write_text("")
    (package / "sub" / "c.py").write_text("def _hidden(beam):\n    return beam\n" + "x = 1\n" * 500)
    (package / "d.py").write_text("def g(beam):\n    return beam._m\n")
    graph = architecture.read(package)
    assert architecture.cycles(graph) == [["rotorlib.a", "rotorlib.b"]]
    assert [(m, t) for m, _, t in graph.local] == [("rotorlib.b", "rotorlib.a"), ("rotorlib.b", "rotorlib.sub.c")]
    assert [(m, name) for m, _, _, name in graph.private] == [("rotorlib.b", "_hidden")]
    assert [(m, e) for m, _, e in graph.reach] == [("rotorlib.d", "beam._m")]
    assert architecture.long_modules(graph) == [("rotorlib.sub.c", 502)]


def test_the_tests_mirror_the_package():
    """Each public area of rotorlib has its tests in tests/<area>/ (found there, not listed anywhere)."""
    from pathlib import Path

    import rotorlib

    tests = Path(__file__).resolve().parent
    missing = [area for area in rotorlib._SUBMODULES if not any((tests / area).glob("test_*.py"))]
    assert missing == [], f"areas without a tests/<area>/test_*.py: {missing}"
