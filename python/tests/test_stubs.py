"""The type stubs (.pyi) name every public function, class and class member the modules have,
and nothing they lack: stubs written by hand cannot drift from the bindings unnoticed."""

import ast
import inspect
import pathlib
import types

import pytest

import wavetank

PKG = pathlib.Path(wavetank.__file__).parent
MODULES = ["theory", "analysis", "solver", "pipeline"] + (["tracking"] if wavetank.have_tracking else [])


def stub_names(mod):
    tree = ast.parse((PKG / f"{mod}.pyi").read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            names = set()
            for n in node.body:
                if isinstance(n, ast.FunctionDef):
                    names.add(n.name)
                elif isinstance(n, ast.AnnAssign):
                    names.add(n.target.id)
            members[node.name] = names
    return top, members


def runtime_names(m):
    out = set()
    for name, v in vars(m).items():
        if name.startswith("_") or isinstance(v, types.ModuleType):
            continue
        if hasattr(m, "__all__") and name not in m.__all__:
            continue
        if getattr(v, "__module__", "").startswith(("wavetank", "_core")) or callable(v) or \
                isinstance(v, (int, float)):
            out.add(name)
    return out


@pytest.mark.parametrize("mod", MODULES)
def test_stubs_match_the_module(mod):
    m = getattr(wavetank, mod)
    top, members = stub_names(mod)
    public = {n for n in runtime_names(m) if not n.startswith("_Stop")}
    assert public == top - {"_StopFlag"}, (public ^ top)
    for cls, names in members.items():
        if cls.startswith("_"):
            continue
        c = getattr(m, cls)
        assert inspect.isclass(c)
        actual = {n for n in dir(c) if not n.startswith("_")}
        stubbed = {n for n in names if not n.startswith("_")}
        assert actual <= stubbed, (cls, actual - stubbed)
        if type(c).__name__ == "pybind11_type":  # a bound class: every stubbed member exists
            assert stubbed <= actual, (cls, stubbed - actual)
