"""One vocabulary: the language's names (shapedsl.frontend.names) and type names
(shapedsl.analysis.lattice) are defined once; the runtime, the front end, the contract and the
backends read them, and a second copy that drifts fails here."""
from __future__ import annotations

import pytest

import shapedsl
from shapedsl.analysis import contract, lattice
from shapedsl.backends.compiled import specialise
from shapedsl.frontend import names
from shapedsl.runtime import builtins as B
from shapedsl.values import FIELDS


def test_the_runtime_implements_exactly_the_names_the_front_end_knows():
    B._check_vocabulary()


@pytest.mark.parametrize("table,extra", [("FUNCTIONS", "frobnicate"), ("METHOD_NAMES", None)])
def test_a_name_added_on_one_side_only_fails_at_import(monkeypatch, table, extra):
    if table == "FUNCTIONS":
        monkeypatch.setattr(names, "FUNCTIONS", names.FUNCTIONS | {extra})
    else:
        monkeypatch.setitem(names.METHODS, "str", names.METHODS["str"] | {"casefold"})
    with pytest.raises(RuntimeError, match="disagree"):
        B._check_vocabulary()


def test_every_known_builtin_lowers_and_every_refused_one_is_refused():
    for name in sorted(names.FUNCTIONS - {"List", "Tuple", "Dict", "Optional", "Part", "CoordFrame"}):
        lib = shapedsl.compile_library(f"X = {name}\n", "v.py")
        assert not [d for d in lib.diagnostics if d.code == "SD301"], name
    for name in sorted(names.FORBIDDEN):
        with pytest.raises(shapedsl.CompileError) as info:
            shapedsl.compile_library(f"X = {name}\n", "v.py")
        if not name.startswith("__"):          # dunder names are refused before (SD211)
            assert any(d.code == "SD203" for d in info.value.diagnostics), name


def test_the_type_vocabulary_is_the_lattices():
    assert contract._VALUES is lattice.VALUE_KINDS and contract._CALLABLE_KINDS is lattice.CALLABLE_KINDS
    assert contract._PART_FIELDS == FIELDS
    assert specialise._KIND == {t: c for t, c in lattice.CODES.items() if t is not lattice.BOOL}
    assert all(specialise._SEED[py] is t for t, py in lattice.PYTHON_TYPES.items() if t is not lattice.BOOL)
    assert set(lattice.CODES.values()) == {"i", "f", "b", "s"}
    from shapedsl.backends.numba import types as nbtypes
    assert {nbtypes._num_type(v) for v in (True, 1, 1.0)} == {lattice.CODE_OF_PYTHON_TYPE[t] for t in (bool, int, float)}
    assert nbtypes.NUM[:2] == (lattice.CODES[lattice.INT], lattice.CODES[lattice.FLOAT])
