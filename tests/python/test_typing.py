"""The package's typing: a stub (__init__.pyi) and py.typed beside it, the stub declaring every
public name, and each command's keywords in the stub those of its real signature."""

import ast
import inspect
import os

import mintime

PACKAGE = os.path.dirname(mintime.__file__)


def stub():
    with open(os.path.join(PACKAGE, "__init__.pyi"), encoding="utf-8") as f:
        return ast.parse(f.read())


def test_the_package_is_typed():
    assert os.path.isfile(os.path.join(PACKAGE, "py.typed"))
    declared = {n.name for n in stub().body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(mintime.__all__) <= declared, set(mintime.__all__) - declared


def test_the_stubs_keywords_are_the_signatures():
    functions = {n.name: n for n in stub().body if isinstance(n, ast.FunctionDef)}
    for name in ("solve", "verify", "reproduce", "merge"):
        node = functions[name]
        stubbed = [a.arg for a in node.args.args + node.args.kwonlyargs]
        assert stubbed == list(inspect.signature(getattr(mintime, name)).parameters), name
    problem = next(n for n in stub().body if isinstance(n, ast.ClassDef) and n.name == "Problem")
    init = next(n for n in problem.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    assert "dynamics" in [a.arg for a in init.args.args] and "guess" in [a.arg for a in init.args.kwonlyargs]
