"""The application packages (geometry, validate, evaluate, trainer, seeds) import each other
without cycles: every import counts, at module level and inside a function (where an import
made to dodge a cycle would hide), so a shared piece lives below the modules that use it."""
from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
APPS = ("geometry", "validate", "evaluate", "trainer", "seeds")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(node: ast.AST, module: str, is_package: bool) -> list[str]:
    """The modules (and ``module.name`` candidates) an import statement names."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if not isinstance(node, ast.ImportFrom):
        return []
    base = node.module or ""
    if node.level:
        here = module.split(".") if is_package else module.split(".")[:-1]
        base = ".".join(here[:len(here) - node.level + 1] + ([node.module] if node.module else []))
    return [base] + [f"{base}.{a.name}" for a in node.names]


def _type_checking_only(node: ast.AST, parents: dict) -> bool:
    while node in parents:
        node = parents[node]
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            return True
    return False


def import_graph(packages=APPS) -> dict[str, set[str]]:
    """module -> the modules of ``packages`` it imports anywhere (``TYPE_CHECKING`` blocks,
    which never run, left out)."""
    files = [p for pkg in packages for p in sorted((ROOT / "shapedsl" / pkg).rglob("*.py"))]
    names = {_module_name(p) for p in files}
    graph: dict[str, set[str]] = {}
    for path in files:
        module = _module_name(path)
        tree = ast.parse(path.read_text(encoding="utf-8"))
        parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
        graph[module] = {t for node in ast.walk(tree) if not _type_checking_only(node, parents)
                         for t in _imported(node, module, path.name == "__init__.py")
                         if t in names and t != module}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_cycle_finder_sees_a_cycle_through_a_function_level_import():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []
    # the graph reads imports inside functions too: metric imports kernel lazily (numba is an extra)
    graph = import_graph(("validate",))
    assert "shapedsl.validate.kernel" in graph["shapedsl.validate.metric"]


def test_the_application_packages_import_without_cycles():
    graph = import_graph()
    assert len(graph) > 50
    assert cycles(graph) == []


def test_no_geometry_name_is_imported_where_its_submodule_can_shadow_it():
    # shapedsl.geometry loads its names lazily; once ``shapedsl.geometry.render`` (the module)
    # is imported, ``from shapedsl.geometry import render`` gives the module, not the function
    submodules = {p.stem for p in (ROOT / "shapedsl" / "geometry").glob("*.py")}
    clashes = []
    for path in sorted((ROOT / "shapedsl").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module == "shapedsl.geometry":
                clashes += [f"{path.relative_to(ROOT)}: {a.name}" for a in node.names if a.name in submodules]
    assert clashes == []
