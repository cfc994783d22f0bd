"""The layout is a contract (README, Layout): stages are folders, imports only point down, no
import cycle anywhere in the package (a function-level import counts: grimp sees it), and the
sizes the style guide sets.  Moved modules keep their old names (CHANGELOG.md)."""
from __future__ import annotations

import ast
import importlib
import sys
import warnings
from pathlib import Path

import pytest

import shapedsl

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "shapedsl"
MAX_TOP_MODULES = 12
MAX_FILE_LINES = 650
MAX_FUNCTION_LINES = 60


def _graph():
    grimp = pytest.importorskip("grimp")
    return grimp.build_graph("shapedsl", include_external_packages=False)


def test_the_import_contract_holds():
    """import-linter's contracts in pyproject.toml: the layers and the backends' independence."""
    pytest.importorskip("importlinter")
    from importlinter.cli import lint_imports
    code = lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True, no_logo=True)
    assert code == 0, "import-linter found imports that point up (run `lint-imports` for the chains)"


def _cycles(graph) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iteratively)."""
    succ = {m: sorted(graph.find_modules_directly_imported_by(m)) for m in graph.modules}
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]
    for root in sorted(succ):
        if root in index:
            continue
        work = [(root, iter(succ[root]))]
        index[root] = low[root] = counter[0]; counter[0] += 1
        stack.append(root); on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]; counter[0] += 1
                    stack.append(w); on.add(w)
                    work.append((w, iter(succ[w])))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop(); on.discard(w); comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def test_no_import_cycle_between_modules():
    cycles = _cycles(_graph())
    assert not cycles, f"import cycles: {cycles}"


def test_the_cycle_finder_finds_a_cycle():
    grimp = pytest.importorskip("grimp")
    g = grimp.ImportGraph()
    for m in ("p", "p.a", "p.b", "p.c"):
        g.add_module(m)
    g.add_import(importer="p.a", imported="p.b")
    g.add_import(importer="p.b", imported="p.c")
    g.add_import(importer="p.c", imported="p.a")
    assert _cycles(g) == [["p.a", "p.b", "p.c"]]


def _sources():
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def test_few_modules_at_the_top_of_the_package():
    top = sorted(p.name for p in PACKAGE.glob("*.py") if p.name != "__init__.py")
    assert len(top) <= MAX_TOP_MODULES, top


def test_no_source_file_too_long():
    long = {str(p.relative_to(ROOT)): n for p in _sources()
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_FILE_LINES}
    assert not long, long


def test_no_function_too_long():
    long = []
    for p in _sources():
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    long.append(f"{p.relative_to(ROOT)}:{node.lineno} {node.name} ({n} lines)")
    assert not long, long


@pytest.mark.parametrize("old", sorted(shapedsl.MOVED))
def test_a_moved_module_imports_from_its_old_name(old):
    new = "shapedsl." + shapedsl.MOVED[old]
    target = importlib.import_module(new)
    sys.modules.pop("shapedsl." + old, None)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        module = importlib.import_module("shapedsl." + old)
    assert module is target and module.__spec__.name == new     # the module keeps its own spec
    assert any(issubclass(w.category, DeprecationWarning) and new in str(w.message) for w in caught)


def test_the_changelog_lists_every_move():
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    missing = [old for old, new in shapedsl.MOVED.items()
               if f"`shapedsl.{old}`" not in text or f"`shapedsl.{new}`" not in text]
    assert not missing, missing


def test_an_unknown_old_name_still_fails():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("shapedsl.no_such_module")
