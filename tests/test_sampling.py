"""Library.sample / call_traced: the executed programs the recognition networks learn from."""
import random

import pytest

import shapedsl
import shapedsl.sampling
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def chair():
    return shapedsl.load_library(ROOT / "examples/chair/library.py")


def test_calls_cover_every_part_and_replay(chair):
    progs = list(chair.sample(20, seed=5))
    assert [p.seed for p in progs] == sorted({p.seed for p in progs}) and len(progs) == 20
    for prog in progs:
        assert prog.calls, "the chair sampler always calls library functions"
        # every part of the shape was returned by exactly one recorded call, in order
        assert [x.as_tuple() for c in prog.calls for x in c.parts] == [x.as_tuple() for x in prog.parts]
        for c in prog.calls:
            info = chair.functions[c.function]
            assert info.kind == "library"
            assert list(c.params) == [p.name for p in info.signature.shape_params]
            # re-running the call from its record gives the same parts
            again = chair.call(c.function, c.frame, **c.params)
            assert [x.as_tuple() for x in again] == [x.as_tuple() for x in c.parts]


def test_sample_is_call_with_the_same_seed(chair):
    prog = next(iter(chair.sample(1, seed=11)))
    parts = chair.call("sample_shape", shapedsl.CoordFrame(1, 1, 1, 0, 0, 0), seed=prog.seed)
    assert [x.as_tuple() for x in parts] == [x.as_tuple() for x in prog.parts]
    assert random.random() is not None   # host random untouched by construction (no seed() call)


def test_failing_seeds_are_skipped_and_bounded():
    lib = shapedsl.compile_library('''
import random
from typing import List
def sample_shape(CF) -> List[Part]:
    if random.random() < 0.5:
        raise ValueError("bad draw")
    return [make_part("box", CF.width, CF.height, CF.depth, 0, 0, 0)]
def never(CF) -> List[Part]:
    raise ValueError("always")
''', filename="s.py")
    progs = list(lib.sample(10, seed=0))
    assert len(progs) == 10 and all(len(p.parts) == 1 and p.calls == () for p in progs)
    assert list(lib.sample(5, sampler="never")) == []
    with pytest.raises(shapedsl.UserCodeError):
        next(iter(shapedsl.sampling.sample(lib, 1, sampler="never", skip_errors=False)))


def test_compiled_trace_equals_interpreter_trace():
    # the sampler extends a returned list in place: the record keeps what the call returned
    lib = shapedsl.compile_library('''
import random
from typing import List
def box(CF: CoordFrame, w: float = 0.5) -> List[Part]:
    return [make_part("a", w * CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
def sample_shape(CF) -> List[Part]:
    parts = box(CF, w=random.uniform(0.1, 0.9))
    parts += box(CF, w=random.choice([0.2, 0.3]))
    parts.append(make_part("b", 1, 1, 1, random.randint(0, 3), 0, 0))
    return parts
''', filename="t.py")
    def run(engine):
        lib.engine = engine
        try:
            return [(p.seed, [(c.function, c.frame.as_tuple(), c.params, [x._state() for x in c.parts])
                              for c in p.calls], [x._state() for x in p.parts]) for p in lib.sample(8, seed=3)]
        finally:
            lib.engine = "compiled"
    compiled, interpreted = run("compiled"), run("interpreter")
    assert compiled == interpreted
    assert all(len(calls[0][3]) == 1 for _, calls, _ in compiled)
