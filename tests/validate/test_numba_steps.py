"""The numba backend charges the steps the reference paths charge (issue 20: one step-cost
table, ``shapedsl.steps``, read by every path).

What a call costs is observable as the fewest steps it needs: the smallest ``Limits(steps=k)``
under which it succeeds (every path fails a call exactly when its total passes the limit).  On
each example library function and example proposal the numba grid translates, with one frame and
the default parameters, and on the runs of jitted samplers seed by seed, that number is the same
on the compiled path, the interpreter and the numba backend; a module exercising every construct
the backend charges for runs by default beside the chair library and a slice of the proposals
(``SHAPEDSL_FULL_DIFFERENTIAL=1``: every one, and every example's sampler).  And no step charge
in ``shapedsl/backends/numba`` is a number of its own."""
from __future__ import annotations

import random
import re
from dataclasses import replace
from typing import Callable, Optional

import numpy as np
import pytest

import shapedsl
from differential import FRAMES, FULL_DIFFERENTIAL, in_default_slice, parameter_sets
from shapedsl.backends.base import Declined, get_backend, grid_strings, group_by_kinds
from shapedsl.backends.numba.sampler import compile_sampler
from shapedsl.limits import DEFAULT_LIMITS
from tests.conftest import ROOT

pytest.importorskip("numba")

PATHS = sorted(ROOT.glob("examples/*/library.py")) + sorted(ROOT.glob("examples/*/implementations/*/*.py"))
SAMPLERS = ["tests/corpus/45_chair_sampler.py"]
FULL_SAMPLERS = ["examples/chair/library.py", "examples/table/library.py", "examples/storage/library.py",
                 "examples/chair/llm-only/library.py", "examples/storage/llm-only/library.py",
                 "tests/corpus/46_table_sampler.py"]
FRAME = FRAMES[0]

# every construct the numba backend charges for: statements, calls, loop turns (for, while,
# comprehensions, generator expressions), make_part, items consumed by built-ins (sum/min/max
# of a list, of a generator, of arguments, any, 'in' a literal tuple), the keys of a constant
# table walked before they are hashed, slices, extend (typed lists and the part sink), and the
# draws of a sampler (choice of a list and of a tuple, choices, sample, shuffle)
EVERY_CHARGE = '''
from typing import List
import random

KINDS = ("a", "b")


def _ring(CF: CoordFrame, k: int) -> List[Part]:
    return [make_part("ring", CF.width / (i + 1), 0.1, CF.depth, CF.x_pos, CF.y_pos + 0.1 * i, CF.z_pos)
            for i in range(k)]


def every_charge(CF: CoordFrame, n: int = 3, style: str = "a") -> List[Part]:
    """
    Description: Every step charge of the numba backend.
    Parts:
        ring: rings, a slab, a top and a cap.
        Valid options: [n + 3]
    Parameters:
        n (int): number of rings, range [1, 6].
        style (str): one of "a", "b".
    """
    sizes = [CF.width * (j + 1) / 10 for j in range(n + 2)]
    total = sum(s for s in sizes if s > 0.0)
    widest = max(sizes)
    narrow = min(sizes[0], sizes[1], widest)
    more = []
    more.extend(sizes[1:3])
    k = 0
    while k < n:
        k += 1
    deep = 0.2 if style in ("a", "c", "d") else 0.3
    offsets = {(0, 1): 0.0, (1, 0): 0.01}
    for (a, b), off in offsets.items():
        deep = deep + off * (a + b)
    if any(s > 0.5 for s in sizes) or total > 100.0:
        deep = deep + 0.01
    parts = [Part(widest, narrow, deep, CF.x_pos, CF.y_pos, CF.z_pos)]
    parts.extend(_ring(CF, n))
    parts.append(make_part("top", more[0] + sum(more), 0.1, deep, CF.x_pos, CF.y_pos, CF.z_pos))
    parts += [make_part("cap", narrow, 0.1, deep, CF.x_pos, CF.y_pos, CF.z_pos)]
    return parts


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    widths = [0.1 * (j + 1) for j in range(random.randint(3, 6))]
    w = random.choice(widths)
    style = random.choice(("a", "b"))
    picked = random.choices(widths, weights=widths, k=2)
    some = random.sample(widths, 2)
    random.shuffle(widths)
    parts = every_charge(G_CF, n=random.randint(1, 4), style=style)
    parts += every_charge(G_CF, n=1, style=random.choice(KINDS))
    parts.append(make_part("extra", w + picked[0] + some[1] + widths[0], 0.1, 0.1, 0.0, 0.0, 0.0))
    return parts
'''


class Undecided(Exception):
    """The numba backend leaves the execution to the interpreter (nothing to compare)."""


def fewest_steps(ok: Callable[[int], bool], most: int = DEFAULT_LIMITS.steps) -> Optional[int]:
    """The smallest step limit k <= ``most`` under which ``ok(k)`` (monotone in k); None when even
    ``most`` is not enough."""
    if not ok(most):
        return None
    lo, hi = 0, most
    while lo < hi:
        mid = (lo + hi) // 2
        if ok(mid):
            hi = mid
        else:
            lo = mid + 1
    return lo


def same_cost(reference: Callable[[int], bool], others: dict, what: str) -> bool:
    """Every path of ``others`` needs exactly the steps ``reference`` (the compiled path) needs:
    each succeeds with that many and fails with one fewer.  False where the reference fails even
    under the default limits (nothing to compare)."""
    need = fewest_steps(reference)
    if need is None:
        return False
    for path, ok in others.items():
        if not (ok(need) and not ok(need - 1)):
            raise AssertionError(f"{what}: the compiled path needs {need} steps, {path} {fewest_steps(ok)}")
    return True


def _limits(k: int):
    return replace(DEFAULT_LIMITS, steps=k)


def _call_ok(lib, engine: str, name: str, params: dict, seed: int = 0) -> Callable[[int], bool]:
    """Whether ``name`` succeeds on ``engine`` ("compiled" or "interpreter") within k steps."""
    cf = shapedsl.CoordFrame(*(float(v) for v in FRAME))

    def ok(k: int) -> bool:
        lib.engine = engine
        try:
            lib.call(name, cf, seed=seed, limits=_limits(k), **params)
            return True
        except shapedsl.ShapeDSLError:
            return False
        finally:
            lib.engine = "compiled"
    return ok


def _grid_ok(ex, params: dict) -> Callable[[int], bool]:
    frames = np.array([FRAME], dtype=np.float64)

    def ok(k: int) -> bool:
        res = replace(ex, limits=_limits(k)).run(frames, [params])
        if len(res.redo):
            raise Undecided()
        return bool(res.ok[0])
    return ok


def _jitted_ok(ex, seed: int) -> Callable[[int], bool]:
    frames = np.array([FRAME], dtype=np.float64)

    def ok(k: int) -> bool:
        status = ex.batch(np.array([seed], dtype=np.int64), frames, k, DEFAULT_LIMITS.parts)[0][0]
        if status == 2:
            raise Undecided()
        return status == 1
    return ok


# ------------------------------------------------------------------ library functions on the grid
SLICE = 10          # besides the chair library, 1 in SLICE of the examples' functions by default


def _library_cases():
    for path in PATHS:
        lib = shapedsl.load_library(path)
        for name in lib.library_functions:
            case_id = f"{path.relative_to(ROOT)}::{name}"
            if in_default_slice(case_id, SLICE):
                yield pytest.param(path, name, id=case_id)


def _grid_on_every_path(lib, name: str, params: dict, what: str) -> None:
    info = lib.functions[name]
    (kinds, _), = group_by_kinds([p.name for p in info.signature.shape_params], [params]).items()
    try:
        ex = get_backend("numba").compile(lib, name, kinds, DEFAULT_LIMITS, grid_strings(info, [params]))
    except Declined as exc:
        pytest.skip(f"the numba backend declines {what}: {exc}")
    try:
        compared = same_cost(_call_ok(lib, "compiled", name, params),
                             {"the interpreter": _call_ok(lib, "interpreter", name, params),
                              "the numba grid": _grid_ok(ex, params)}, what)
    except Undecided:
        pytest.skip("the numba backend leaves this execution to the interpreter")
    if not compared:
        pytest.skip(f"{what} fails under the default limits")


@pytest.mark.parametrize("path,name", list(_library_cases()))
def test_grid_charges_what_the_reference_charges(path, name):
    lib = shapedsl.load_library(path)
    sets = parameter_sets(lib.functions[name], random.Random(0), n=0)    # the defaults (or typical values)
    if not sets:
        pytest.skip("no parameter values to call it with")
    _grid_on_every_path(lib, name, sets[0], f"{name} of {path.relative_to(ROOT)}")


@pytest.mark.parametrize("params", [{}, {"n": 1, "style": "b"}, {"n": 6}])
def test_every_charge_on_the_grid(params):
    lib = shapedsl.compile_library(EVERY_CHARGE, "every_charge.py")
    defaults = {p.name: p.default for p in lib.functions["every_charge"].signature.shape_params}
    _grid_on_every_path(lib, "every_charge", {**defaults, **params}, f"every_charge{params}")


# ------------------------------------------------------------------ jitted samplers, seed by seed
def _sampler_on_every_path(lib, seeds) -> int:
    """How many seeds were compared (a seed whose run fails, or that the jitted sampler leaves to
    the interpreter, is not)."""
    ex = compile_sampler(lib)
    compared = 0
    for seed in seeds:
        try:
            compared += same_cost(_call_ok(lib, "compiled", "sample_shape", {}, seed),
                                  {"the interpreter": _call_ok(lib, "interpreter", "sample_shape", {}, seed),
                                   "the jitted sampler": _jitted_ok(ex, seed)}, f"sample_shape, seed {seed}")
        except Undecided:
            continue
    return compared


@pytest.mark.parametrize("path", SAMPLERS + (FULL_SAMPLERS if FULL_DIFFERENTIAL else []))
def test_jitted_sampler_charges_what_the_reference_charges(path):
    assert _sampler_on_every_path(shapedsl.load_library(ROOT / path), range(6)) >= 3


def test_every_charge_in_a_sampler():
    assert _sampler_on_every_path(shapedsl.compile_library(EVERY_CHARGE, "every_charge.py"), range(8)) >= 6


# ------------------------------------------------------------------ no step cost of its own
NUMBA = ROOT / "shapedsl" / "backends" / "numba"
# the two charge primitives, whose cost is their parameter: the jitted ``chg(value, st, n)`` and
# the generator's ``charge(cost)``
PRIMITIVES = {("rt.py", "n"), ("iteration.py", "{cost}")}
_NAMED = re.compile(r"\bsteps\.[A-Z_]+\b|\bITEM\b")


def step_charges(text: str):
    """(line number, cost) of every step charge in a numba backend module: ``st[0] += cost`` (or
    ``steps += cost``) in a jitted helper or in generated code, ``chg(value, st, cost)`` in
    generated code, and the generator's ``self.charge(cost)``."""
    for n, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("def "):
            continue
        for pattern in (r"(?:st\[0\]|\bsteps) \+= ([^\"\n]+)", r"chg\(.*, st, (.*?)\)(?:[\"']|\s*$)",
                        r"\.charge\((.*?)\)"):
            for m in re.finditer(pattern, line):
                yield n, m.group(1).strip()


def test_no_step_charge_is_a_number_of_its_own():
    found = {}
    for path in sorted(NUMBA.glob("*.py")):
        for n, cost in step_charges(path.read_text()):
            found[f"{path.name}:{n}"] = cost
            assert (path.name, cost) in PRIMITIVES or _NAMED.search(cost), \
                f"{path.name}:{n} charges {cost!r}, not a cost of shapedsl.steps"
    # the scan sees the charges: statements, calls, loop turns, make_part, helpers' items
    assert len(found) >= 12 and any("steps.CALL_RETURN" in c for c in found.values())


def test_the_scan_catches_literal_charges():
    text = 'x = 1\n    st[0] += 1\n        self.emit("st[0] += 2")\n    st[0] += len(other)\n' \
        '        return f"chg({acc}, st, {len(codes)})", t\n    self.charge(1)\n    steps += 3\n'
    costs = [c for _, c in step_charges(text)]
    assert costs == ["1", "2", "len(other)", "{len(codes)}", "1", "3"]
    assert not any(_NAMED.search(c) for c in costs)
