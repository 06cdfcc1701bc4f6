"""The type stubs describe the functions as they are, and every function has units in its docstring."""

import ast
import inspect
import pathlib

import svme_lab


def _stub_params():
    stub = pathlib.Path(svme_lab.__file__).with_suffix(".pyi")
    tree = ast.parse(stub.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            out[node.name] = [p.arg for p in a.posonlyargs + a.args] + ["*"] + [p.arg for p in a.kwonlyargs]
    return out


def test_stubs_match_the_functions():
    stubs = _stub_params()
    for name in ["curves", "mc", "sweep", "budget", "plan", "load_study"]:
        sig = inspect.signature(getattr(svme_lab, name))
        pos = [p.name for p in sig.parameters.values() if p.kind is p.POSITIONAL_OR_KEYWORD]
        kw = [p.name for p in sig.parameters.values() if p.kind is p.KEYWORD_ONLY]
        assert stubs[name] == pos + ["*"] + kw, name


def test_docstrings_give_units():
    for name, unit in [("curves", "Hz"), ("mc", "u/s"), ("sweep", "Hz"), ("plan", "m/s")]:
        doc = getattr(svme_lab, name).__doc__ or ""
        assert unit in doc, name
    assert (pathlib.Path(svme_lab.__file__).parent / "py.typed").exists()
