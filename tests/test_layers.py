"""The package's imports run one way: from the leaves up through the layers below.

Each module of `prr` sits in one layer; a module may import from its own layer or a
lower one, never a higher one, and never in a circle. Every import is parsed, those
inside functions included, so a deferred import cannot hide an upward dependency.
"""
import ast
import importlib
import pathlib
import subprocess
import sys

import pytest

SRC = pathlib.Path(__file__).resolve().parents[1] / "src" / "prr"

LAYERS = [
    ("leaves", {"params", "validate", "progressbar", "tables", "pages", "files"}),
    ("core maths", {"quasipoly", "rootfinder", "tuning", "symbolic", "dde", "error_dynamics", "verdicts"}),
    ("analysis", {"regions", "decay", "crossing"}),
    ("robot", {"arm", "arm_checks", "trajectory", "bounds", "motor"}),
    ("control", {"control", "frequency"}),
    ("simulation", {"simulate", "kernel", "hardware", "metrics"}),
    ("experiments", {"experiments", "statistics", "sensitivity", "sweep"}),
    ("presentation", {"plots", "widgets", "tracking_explorer", "cli", "__main__"}),
]
LAYER = {name: i for i, (_, names) in enumerate(LAYERS) for name in names}
MODULES = sorted(p.stem for p in SRC.glob("*.py") if p.stem != "__init__")


def imports(name):
    """The prr modules that module `name` imports, anywhere in its body."""
    found = set()
    for node in ast.walk(ast.parse((SRC / f"{name}.py").read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            found |= {node.module.split(".")[0]} if node.module else {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("prr."):
            found.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            found |= {a.name.split(".")[1] for a in node.names if a.name.startswith("prr.")}
    return found - {name}


def test_every_module_has_a_layer():
    assert sorted(set(MODULES) - set(LAYER)) == []


@pytest.mark.parametrize("name", MODULES)
def test_no_upward_import(name):
    upward = {m: LAYERS[LAYER[m]][0] for m in imports(name) if LAYER[m] > LAYER[name]}
    assert upward == {}, f"prr.{name} ({LAYERS[LAYER[name]][0]}) imports from higher layers: {upward}"


def test_no_circle():
    graph = {name: imports(name) for name in MODULES}
    state = {}

    def visit(u, path):
        state[u] = "open"
        for v in sorted(graph[u]):
            assert state.get(v) != "open", "import circle: " + " -> ".join(path + [u, v])
            if v not in state:
                visit(v, path + [u])
        state[u] = "done"

    for name in MODULES:
        if name not in state:
            visit(name, [])


def test_the_package_root_imports_leaves_and_core_only():
    tree = ast.parse((SRC / "__init__.py").read_text())
    used = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 1}
    assert all(LAYER[m] <= LAYER["tuning"] for m in used), used


@pytest.mark.parametrize("name", [m for m in MODULES if m != "__main__"])
def test_each_module_imports_on_its_own(name):
    out = subprocess.run([sys.executable, "-c", f"import prr.{name}"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_the_test_sees_deferred_imports(tmp_path, monkeypatch):
    # The parser finds an import inside a function, the kind that once hid a circle.
    (tmp_path / "probe.py").write_text("def f():\n    from . import plots\n")
    monkeypatch.setattr(sys.modules[__name__], "SRC", tmp_path)
    assert imports("probe") == {"plots"}
    assert importlib.import_module("prr").__name__ == "prr"
