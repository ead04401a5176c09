"""The public surface of rotorlib, pinned: every public module, name and class attribute of the redesign's start.

``python tests/public_surface.py`` prints the surface of the current code (one ``module:name`` or
``module:Class.attribute`` per line); ``tests/public_surface.txt`` holds the surface of the redesign's start
(issue 20), and ``tests/test_public_surface.py`` requires each of its lines to resolve still. New names need
no entry: the registry's meta-test already covers them. A name may move to another
module (re-exported where it was); removing one is an API break and must be a decision, made by deleting
its line here with a reason in the commit message.
"""

import importlib
import inspect
import pkgutil
import sys
from pathlib import Path

import rotorlib


def public_modules():
    """The names of rotorlib's modules without an underscore in any part."""
    names = ["rotorlib"]
    for info in pkgutil.walk_packages(rotorlib.__path__, "rotorlib."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return sorted(names)


def _public(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in vars(module) if not n.startswith("_") and not inspect.ismodule(getattr(module, n))]
    return sorted(names)


def surface():
    """Every ``module:name`` and ``module:Class.attribute`` of the public modules."""
    lines = set()
    for modname in public_modules():
        module = importlib.import_module(modname)
        lines.add(f"{modname}:")
        for name in _public(module):
            value = getattr(module, name)
            lines.add(f"{modname}:{name}")
            if inspect.isclass(value) and value.__module__.startswith("rotorlib"):
                fields = getattr(value, "__dataclass_fields__", {})
                for attribute in {*dir(value), *fields}:
                    if not attribute.startswith("_"):
                        lines.add(f"{modname}:{name}.{attribute}")
    return sorted(lines)


def resolves(line):
    """Whether ``module:dotted.name`` imports and resolves (a dataclass field counts as an attribute)."""
    modname, _, dotted = line.partition(":")
    try:
        value = importlib.import_module(modname)
    except ImportError:
        return False
    for part in filter(None, dotted.split(".")):
        if not (hasattr(value, part) or part in getattr(value, "__dataclass_fields__", {})):
            return False
        value = getattr(value, part, None)
    return True


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    print("\n".join(surface()))
