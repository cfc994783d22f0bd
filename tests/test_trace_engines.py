"""The compiled path traces a sampler's library calls as the reference interpreter does: the same
calls with the same parts, even when the sampler extends a returned list in place
(``parts += leg_pair(...)``), and a traced return expression runs once."""
from pathlib import Path

import pytest

from shapedsl.library import compile_library, load_library
from shapedsl.values import CoordFrame

ROOT = Path(__file__).resolve().parents[1]
SAMPLED = sorted(p for p in ROOT.glob("examples/*/library.py") if "def sample_shape" in p.read_text())


def _traced(lib, engine, name, *args, seed=0):
    lib.engine = engine
    parts, calls = lib.call_traced(name, *args, seed=seed)
    return [p.as_tuple() for p in parts], [(c.function, c.frame.as_tuple(), tuple(sorted(c.params.items())),
                                            tuple(p.as_tuple() for p in c.parts)) for c in calls]


@pytest.mark.parametrize("path", SAMPLED, ids=lambda p: p.parent.name)
def test_sampler_traces_agree_between_engines(path):
    lib = load_library(path)
    frame = CoordFrame(1.0, 1.4, 1.0, 0.0, 0.0, 0.0)
    for seed in range(3):
        assert _traced(lib, "compiled", "sample_shape", frame, seed=seed) == \
            _traced(lib, "interpreter", "sample_shape", frame, seed=seed)


SOURCE = '''
from typing import List


def pair(cf: CoordFrame) -> List[Part]:
    """Two boxes."""
    return [Part(0.1, 0.1, 0.1, 0.0, 0.0, 0.0), Part(0.1, 0.1, 0.1, 0.5, 0.0, 0.0)]


def twice(cf: CoordFrame) -> List[Part]:
    """A pair, returned through a call (evaluated once)."""
    return pair(cf)


def sample_shape(cf: CoordFrame) -> List[Part]:
    parts = twice(cf)
    parts += pair(cf)
    return parts
'''


def test_in_place_extension_does_not_change_the_recorded_parts():
    lib = compile_library(SOURCE, "lib.py")
    frame = CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    got = _traced(lib, "compiled", "sample_shape", frame)
    assert got == _traced(lib, "interpreter", "sample_shape", frame)
    assert [len(c[3]) for c in got[1]] == [2, 2] and len(got[0]) == 4
