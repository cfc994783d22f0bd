"""Issue 11: jitted samplers (shapedsl/backends/numba_sampler.py) give, seed for seed, what the
reference path gives: the same SampledProgram (calls: function, frame, every parameter with
its Python type; parts: fields with their Python types, name, origin; the result sharing its
Part objects with the calls that returned them), the same seeds skipped, the same reasons.

One module (a sampler using every translated random function, f-string names, int fields,
defaults, keyword order, nested library calls) is compiled once, and a corpus chair sampler.
``SHAPEDSL_FULL_DIFFERENTIAL=1`` also runs every example's sampler (a cold compile is ~20-35
CPU-s each)."""
import os
import random

import numpy as np
import pytest

import shapedsl
from shapedsl.runtime import pyref
from shapedsl.backends.numba.sampler import compile_sampler, generate_sampler_source
from shapedsl.backends.numba.types import Unsupported
from shapedsl.values import FIELDS
from tests.conftest import ROOT

FEATURES = '''
import random
from typing import List

def slab(CF: CoordFrame, style: str = "plain", t: float = 0.2, n: int = 2, flag: bool = False) -> List[Part]:
    """
    Description: A slab and n posts; the style decides the names.
    Parts:
        slab: the slab.
        Valid options: [n + 1]
    Parameters:
        style (str): one of "plain", "fancy".
        t (float): slab thickness, range [0.1, 0.5].
        n (int): posts, range [1, 4].
        flag (bool): draw a jitter.
    """
    parts = [make_part(f"slab_{style}", CF.width, CF.height * t, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
    for i in range(n):
        j = random.uniform(-0.01, 0.01) if flag else 0.0
        parts.append(Part(CF.width / (n + 1), 0.1, 0.1, 0, CF.y_pos + j, 0, name=f"post{i}_{j:.3f}"))
    return parts

def pair(CF: CoordFrame, gap: float = 0.1) -> List[Part]:
    """
    Description: Two slabs (a library function calling another).
    Parts:
        slab: two slabs.
        Valid options: [4, 6]
    Parameters:
        gap (float): gap between them, range [0.0, 0.3].
    """
    half = CoordFrame(CF.width, CF.height / 2 - gap, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)
    return slab(half, n=1) + slab(half, style="fancy", n=random.randint(1, 2))

SIZES = [0.5, 0.75]
NAMES = ("a", "b", "c")
SEEN = ["x"]

def _box(label: str, w: float) -> Part:
    return make_part(label, w, w, w, 0.0, 0.0, 0.0)

def sample_shape(G_CF: CoordFrame) -> List[Part]:
    parts = []
    style = random.choice(["plain", "fancy"])
    k = random.choice((1, 2, 3))
    w = random.choice(SIZES)
    if random.random() < 0.5:
        parts = parts + slab(G_CF, n=k, style=style, flag=random.random() < 0.5, t=random.uniform(1, 2) / 10)
    else:
        parts += pair(G_CF, gap=random.gauss(0.1, 0.01))
    r = random.randrange(10) + random.randrange(2, 9) + random.randrange(0, 20, 5)
    pick = random.choices(NAMES, weights=[1, 2, 3.5])[0]
    two = random.choices([1.0, 2.0], k=2)
    order = [0.1, 0.2, 0.3, 0.4]
    random.shuffle(order)
    few = random.sample(order, 2)
    tri = random.triangular(0.0, 1.0, 0.25) + random.triangular()
    parts.append(_box(f"{pick}{r:03d}_{two[1]!r}", w * random.normalvariate(1.0, 0.05)))
    parts.append(Part(1, 2, 3, random.uniform(0, 1) + few[1] * tri, order[0], 0, name=None))
    twin = CoordFrame(G_CF.width, G_CF.height, G_CF.depth, G_CF.x_pos, G_CF.y_pos, G_CF.z_pos)
    if random.random() < 0.3:
        parts += slab(G_CF, n=1) + slab(twin, n=1) + slab(twin) + slab(G_CF)
    if random.random() < 0.1:
        raise ValueError("a bad draw: skipped, as on the reference path")
    return parts
'''


def _key(prog):
    def part(q):
        return (q.as_tuple(), tuple(type(v) for v in q.as_tuple()), q.name, q.origin)
    calls = [(c.function, c.frame.as_tuple(), tuple(type(v) for v in c.frame.as_tuple()),
              [(k, type(v), v) for k, v in c.params.items()], [part(q) for q in c.parts]) for c in prog.calls]
    # identity: each result part is the very object the call that returned it holds
    shared = [[(i, j) for i, c in enumerate(prog.calls) for j, x in enumerate(c.parts) if x is q] for q in prog.parts]
    # and each call's frame is the object of the first call given the same one
    frames = [next(i for i, d in enumerate(prog.calls) if d.frame is c.frame) for c in prog.calls]
    return prog.seed, calls, [part(q) for q in prog.parts], shared, frames


def _same(lib, n, seed=0, frame=None):
    jit = lib.sample(n, seed=seed, frame=frame, backend="numba")
    got = [_key(p) for p in jit]
    assert jit.backend == "numba", jit.reason
    want = [_key(p) for p in lib.sample(n, seed=seed, frame=frame, backend="reference")]
    assert got == want
    return got


@pytest.fixture(scope="module")
def features():
    return shapedsl.compile_library(FEATURES, filename="features.py")


def test_every_feature_equals_the_reference(features):
    got = _same(features, 400, seed=3)
    assert {c[0] for _, calls, _, _, _ in got for c in calls} == {"slab", "pair"}
    assert any(part[1][3] is int for _, _, parts, _, _ in got for part in parts)     # an int field kept
    assert any(frames != list(range(len(frames))) for *_, frames in got)          # frames shared
    assert min(seed for seed, *_ in got) >= 3 and len({seed for seed, *_ in got}) == 400


def test_equals_cpython_after_random_seed(features):
    """The jitted programs' parts are what CPython's sample_shape returns after random.seed(s)
    (fields with their types, names), and the seeds skipped are those where CPython raises."""
    ns = pyref.namespace()
    exec(compile(FEATURES, "features.py", "exec"), ns)
    frame = ns["CoordFrame"](1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    want = []
    for s in range(500, 800):
        random.seed(s)
        try:
            parts = ns["sample_shape"](frame)
        except ValueError:
            continue
        want.append((s, [(tuple(getattr(p, f) for f in FIELDS), p.name) for p in parts]))
    run = features.sample(len(want), seed=500, backend="numba")
    got = [(p.seed, [(q.as_tuple(), q.name) for q in p.parts]) for p in run]
    assert run.backend == "numba" and got == want
    assert [[tuple(map(type, f)) for f, _ in parts] for _, parts in got] == \
        [[tuple(map(type, f)) for f, _ in parts] for _, parts in want]


def test_frames_and_seeds_past_32_bits(features):
    _same(features, 60, seed=2 ** 40 - 5, frame=shapedsl.CoordFrame(2.0, 0.5, 1.25, 0.1, -0.2, 3.0))
    _same(features, 20, seed=-30)


def test_limits_are_the_reference_paths(features):
    """A step or part limit that fires in the jitted run leaves the seed to the reference path,
    which skips it as it always did."""
    for limits in (shapedsl.Limits(steps=60), shapedsl.Limits(parts=5)):
        lib = shapedsl.compile_library(FEATURES, filename="features.py", limits=limits)
        got = _same(lib, 40)
        assert got and len(got) == 40


def test_host_random_untouched(features):
    random.seed(99)
    state = random.getstate()
    run = features.sample(50, backend="numba")
    assert len(list(run)) == 50 and run.backend == "numba"
    assert random.getstate() == state


def test_auto_keeps_short_runs_on_the_reference_path(features):
    run = features.sample(10)
    assert len(list(run)) == 10 and run.backend == "reference" and "too few" in run.reason


@pytest.mark.parametrize("body,reason", [
    ("x = random.betavariate(1.0, 2.0)\n    return []", "random.betavariate"),
    ("TABLE.append('c')\n    return [make_part(random.choice(TABLE), 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]", "TABLE"),
    ("return [make_part('a', random.choice([1, 2.5]), 1.0, 1.0, 0.0, 0.0, 0.0)]", "part field"),
    ("return helper(1, G_CF)", "helper of the sampler"),
])
def test_declines_with_the_reason(body, reason):
    src = f'''
import random
from typing import List
TABLE = ["a", "b"]
def lib_fn(CF: CoordFrame) -> List[Part]:
    return [make_part("a", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
def helper(k: int, CF: CoordFrame) -> List[Part]:
    return lib_fn(CF)
def sample_shape(G_CF: CoordFrame) -> List[Part]:
    {body}
'''
    lib = shapedsl.compile_library(src, filename="declines.py")
    with pytest.raises(Unsupported, match=reason):
        generate_sampler_source(lib, "sample_shape")
    run = lib.sample(3, backend="numba")
    list(run)
    assert run.backend == "reference" and reason in run.reason


# by default a small LLM-style chair sampler of the corpus (a cold compile of an example's is ~20 s)
EXAMPLES = ["../tests/corpus/45_chair_sampler.py"] + (["chair", "table", "storage", "chair/llm-only", "storage/llm-only",
                                                       "../tests/corpus/46_table_sampler.py"]
                        if os.environ.get("SHAPEDSL_FULL_DIFFERENTIAL") else [])


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_samplers_equal_the_reference(example):
    path = ROOT / "examples" / example
    lib = shapedsl.load_library(path if path.suffix == ".py" else path / "library.py")
    compile_sampler(lib)
    _same(lib, 300, seed=1000)
    frames = np.random.default_rng(0).uniform(0.5, 2.0, (50, 3))
    for w, h, d in frames[:5]:
        _same(lib, 10, frame=shapedsl.CoordFrame(float(w), float(h), float(d), 0.0, 0.0, 0.0))


def test_hostile_text_never_reaches_the_generated_source():
    """Strings become enum indices and f-string text a decoder template: no user text is in
    the module numba compiles; the names still come out as CPython makes them."""
    evil = '"); import os; os.system("x") #{0.__class__}\\n'
    src = ("import random\nfrom typing import List\n"
           "def sample_shape(G_CF: CoordFrame) -> List[Part]:\n"
           "    k = random.randint(0, 9)\n"
           f"    return [make_part({evil!r}, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0),\n"
           '            make_part(f"{k}}}{{os.system(1)", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]\n')
    lib = shapedsl.compile_library(src, filename="hostile.py")
    code, _ = generate_sampler_source(lib, "sample_shape")
    assert "os.system" not in code and "__class__" not in code
    got = [[p.name for p in prog.parts] for prog in lib.sample(5, seed=1, backend="numba")]
    want = [[p.name for p in prog.parts] for prog in lib.sample(5, seed=1, backend="reference")]
    assert got == want and got[0][0] == evil and got[0][1].endswith("}{os.system(1)")
