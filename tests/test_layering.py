"""The layering of docs/architecture.md, held: which package may import which.

Every import in gamodel/, codegen/ and generated/ is read with ast (module level and inside
functions alike: a lazy import is still a dependency) and checked against LAYERS. A package may
import itself, gamodel.errors and what its row allows, nothing else of this project.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

BASE = ("gamodel.errors",)
# package (longest prefix wins) -> project packages it may import besides itself and BASE
LAYERS = {
    "gamodel.errors": (),
    "gamodel.io": (),
    "gamodel.kinematics": ("gamodel.io",),
    "gamodel.vision": ("gamodel.io",),
    "gamodel.runtime": ("gamodel.io", "gamodel.kinematics.spec", "gamodel.vision"),
    "gamodel.fitting": ("gamodel.io", "gamodel.vision", "gamodel.runtime"),
    "gamodel.data": ("gamodel.io", "gamodel.kinematics", "gamodel.vision", "gamodel.runtime"),
    "gamodel.track": ("gamodel.io", "gamodel.vision", "gamodel.runtime", "gamodel.fitting",
                      "gamodel.data"),
    # the tracker's parts: association, occlusion and filters know no other part
    "gamodel.track.association": ("gamodel.vision",),
    "gamodel.track.occlusion": ("gamodel.vision",),
    "gamodel.track.filters": ("gamodel.vision", "gamodel.runtime"),
    "gamodel.track.startup": ("gamodel.vision", "gamodel.runtime", "gamodel.fitting",
                              "gamodel.track.filters"),
    "gamodel.track.post": ("gamodel.io", "gamodel.vision", "gamodel.runtime", "gamodel.fitting",
                           "gamodel.data", "gamodel.track.filters", "gamodel.track.startup"),
    # the refit runs a second pass of the tracker: the one part above the frame loop
    "gamodel.track.post.refit": ("gamodel.io", "gamodel.vision", "gamodel.runtime",
                                 "gamodel.fitting", "gamodel.data", "gamodel.track"),
    # markerless input: keypoint readers, start-up and the keypoint tracker (docs/markerless.md)
    "gamodel.markerless": ("gamodel.io", "gamodel.kinematics", "gamodel.vision", "gamodel.runtime",
                           "gamodel.fitting", "gamodel.data", "gamodel.track"),
    "gamodel.evaluation": ("gamodel.io", "gamodel.kinematics", "gamodel.vision", "gamodel.runtime",
                           "gamodel.data", "gamodel.track"),
    # many trials: runs the commands a trial is (track, fit-model, render) on Dask workers
    "gamodel.batch": ("gamodel.io", "gamodel.kinematics", "gamodel.evaluation",
                      "gamodel.commands.track", "gamodel.commands.fit_model",
                      "gamodel.commands.render"),
    "gamodel.bench": ("gamodel", "codegen", "generated"),
    "gamodel.commands": ("gamodel",),
    "gamodel.commands.generate": ("gamodel", "codegen", "generated"),
    "gamodel.cli": ("gamodel",),
    # the one-call Python API (gamodel.track(...)): above every layer, like the commands
    "gamodel.api": ("gamodel",),
    "gamodel": (),  # the package's own __init__
    "codegen": ("gamodel.kinematics", "gamodel.runtime", "gamodel.io"),
    "generated": ("gamodel.runtime",),
}
SYMBOLIC = ("sympy", "symengine", "jinja2", "codegen")
# layers that run in a user's tracking process: never the symbolic tool chain
RUNTIME_LAYERS = ("gamodel.io", "gamodel.kinematics", "gamodel.vision", "gamodel.runtime",
                  "gamodel.fitting", "gamodel.data", "gamodel.track", "gamodel.evaluation",
                  "generated")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, imported module) of every import in a file, relative ones resolved."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = _module_name(path) if path.name == "__init__.py" else _module_name(path).rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([base] if base else []))
            out += [(node.lineno, f"{base}.{a.name}") for a in node.names]
    return out


def _layer(module: str) -> str | None:
    keys = [k for k in LAYERS if module == k or module.startswith(k + ".")]
    return max(keys, key=len) if keys else None


def _within(module: str, prefixes) -> bool:
    return any(module == p or module.startswith(p + ".") for p in prefixes)


def _project(module: str) -> bool:
    return _within(module, ("gamodel", "codegen", "generated"))


def _files():
    for top in ("gamodel", "codegen", "generated"):
        yield from sorted((ROOT / top).rglob("*.py"))


def _violations():
    bad = []
    for path in _files():
        me = _module_name(path)
        layer = _layer(me)
        allowed = (layer,) + BASE + LAYERS[layer]
        for line, target in _imports(path):
            if _project(target) and not _within(target, allowed):
                bad.append(f"{path.relative_to(ROOT)}:{line}: {me} imports {target}")
    return bad


def test_every_module_has_a_layer():
    assert [str(p) for p in _files() if _layer(_module_name(p)) is None] == []


def test_packages_import_only_what_their_layer_allows():
    assert _violations() == []


@pytest.mark.parametrize("layer", RUNTIME_LAYERS)
def test_runtime_layers_never_import_the_symbolic_tool_chain(layer):
    bad = []
    for path in _files():
        if _within(_module_name(path), (layer,)):
            bad += [f"{path.relative_to(ROOT)}:{n}: {t}" for n, t in _imports(path)
                    if _within(t, SYMBOLIC)]
    assert bad == []


def test_every_package_says_what_it_owns_and_may_import():
    for init in sorted((ROOT / "gamodel").rglob("__init__.py")):
        doc = ast.get_docstring(ast.parse(init.read_text(encoding="utf-8"))) or ""
        assert doc, f"{init.relative_to(ROOT)} has no docstring"


def test_the_checker_sees_a_violation():
    """The rule table rejects an upward import (a checker that cannot fail proves nothing)."""
    assert not _within("gamodel.track.tracker", (_layer("gamodel.vision.camera"),) + BASE
                       + LAYERS[_layer("gamodel.vision.camera")])
    assert _within("gamodel.vision.projection", LAYERS[_layer("gamodel.runtime.backend")])


def _graph() -> dict:
    """Module -> the project modules it imports (an imported name resolved to its module)."""
    modules = {_module_name(p) for p in _files()}
    graph = {}
    for path in _files():
        deps = set()
        for _, target in _imports(path):
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != _module_name(path) and not path.name == "__init__.py":
                deps.add(target)
        graph[_module_name(path)] = deps
    return graph


def _cycles(graph: dict) -> list:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_circles():
    """No two modules import each other, directly or around a circle (lazy imports included)."""
    assert _cycles(_graph()) == []


def test_the_circle_finder_finds_a_circle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
