"""rotorlib's import graph, read from the source: what the architecture rules of DESIGN §3 measure.

``python tests/architecture.py`` prints every violation; ``tests/test_architecture.py`` requires none:

- no import cycle among rotorlib's modules, counting imports inside functions;
- no import of a rotorlib module inside a function (the real graph is the one at module level);
- no underscore name imported from another module that is not itself private (``_validation`` may serve
  its siblings; ``timefe._periodic`` may not be called from ``rotor``);
- no underscore attribute read on an object other than ``self``/``cls`` unless this module defines that
  name (``beam._m`` from ``rotor``, ``_v._describe`` from anywhere but ``_validation``: a private helper
  that serves other modules is a public name of a private module);
- no module over ``MAX_LINES`` lines.

A package's ``__init__`` counts as a module; importing ``pkg.sub`` is an edge to ``pkg.sub`` (Python runs
``pkg/__init__`` first, but that edge is the package's own business and would make every package a cycle).
"""

import ast
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "rotorlib"
MAX_LINES = 500


@dataclass
class Graph:
    files: dict = field(default_factory=dict)          # module name -> Path
    edges: dict = field(default_factory=dict)          # module name -> set of module names
    local: list = field(default_factory=list)          # (module, line, imported module) inside a function
    private: list = field(default_factory=list)        # (module, line, source module, name)
    reach: list = field(default_factory=list)          # (module, line, expression) reading another's _name


def _module_name(path, root):
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _target(module, node, is_package):
    if node.level == 0:
        return node.module or ""
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _private_module(name):
    return any(part.startswith("_") for part in name.split(".")[1:])


def read(root=ROOT):
    """The :class:`Graph` of the package at ``root``."""
    graph = Graph()
    for path in sorted(root.rglob("*.py")):
        graph.files[_module_name(path, root)] = path
    for module, path in graph.files.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        inside = {id(n) for f in ast.walk(tree) if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
                  for n in ast.walk(f) if isinstance(n, (ast.Import, ast.ImportFrom))}
        out = graph.edges.setdefault(module, set())
        defined = {n.name for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
        defined |= {t.id for n in ast.walk(tree) if isinstance(n, (ast.Assign, ast.AnnAssign))
                    for t in (n.targets if isinstance(n, ast.Assign) else [n.target]) if isinstance(t, ast.Name)}
        defined |= {t.attr for n in ast.walk(tree) if isinstance(n, (ast.Assign, ast.AnnAssign))
                    for t in (n.targets if isinstance(n, ast.Assign) else [n.target]) if isinstance(t, ast.Attribute)}
        defined |= {a.arg for n in ast.walk(tree) if isinstance(n, ast.arguments)
                    for a in [*n.args, *n.kwonlyargs]}
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")
                    and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))
                    and node.attr not in defined):
                graph.reach.append((module, node.lineno, ast.unparse(node)))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                source = _target(module, node, path.name == "__init__.py")
                if source.split(".")[0] != "rotorlib":
                    continue
                targets = []
                for alias in node.names:
                    if f"{source}.{alias.name}" in graph.files:
                        targets.append(f"{source}.{alias.name}")
                        continue
                    targets.append(source)
                    if (alias.name.startswith("_") and not alias.name.startswith("__")
                            and not _private_module(source) and source != module):
                        graph.private.append((module, node.lineno, source, alias.name))
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names if a.name.split(".")[0] == "rotorlib"]
            else:
                continue
            for target in targets:
                if target in graph.files and target != module:
                    out.add(target)
                    if id(node) in inside:
                        graph.local.append((module, node.lineno, target))
    return graph


def cycles(graph):
    """The strongly connected components of more than one module (Tarjan's algorithm, iterative)."""
    index, low, stack, on, found = {}, {}, [], set(), []
    counter = 0
    for root in graph.files:
        if root in index:
            continue
        work = [(root, iter(sorted(graph.edges[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on.add(child)
                    work.append((child, iter(sorted(graph.edges[child]))))
                elif child in on:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def long_modules(graph, limit=MAX_LINES):
    """(module, lines) of every module longer than ``limit`` lines."""
    lengths = {m: len(p.read_text().splitlines()) for m, p in graph.files.items()}
    return sorted((m, n) for m, n in lengths.items() if n > limit)


def report(graph):
    lines = [f"{len(graph.files)} modules"]
    for component in cycles(graph):
        lines.append(f"cycle of {len(component)}: {' '.join(component)}")
    lines += [f"function-local import: {m}:{n} imports {t}" for m, n, t in graph.local]
    lines += [f"private name: {m}:{n} imports {name} from {s}" for m, n, s, name in graph.private]
    lines += [f"private reach-in: {m}:{n} reads {expr}" for m, n, expr in graph.reach]
    lines += [f"long module: {m} has {n} lines" for m, n in long_modules(graph)]
    return "\n".join(lines)


if __name__ == "__main__":
    graph = read()
    print(report(graph))
    sys.exit(bool(cycles(graph) or graph.local or graph.private or graph.reach or long_modules(graph)))
