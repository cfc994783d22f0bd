"""Nothing a call does survives it, and nothing one library does reaches another: the attacks
of issue 9 that need more than one library or a Valid options entry, which the one-file cases of
test_security.py cannot express.  Each runs on every path that serves calls."""
from __future__ import annotations

import pytest

from shapedsl import Limits, ResourceLimitError, compile_library

FRAME = (1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
FORCE_PYTHON = "\n\nclass _ForcePythonTier:\n    pass\n"

# every channel a run might stash data in that outlives it in the worker: the classes and
# functions it is given, the facades, typing's objects, its own module and defaults
WRITER = '''from typing import List
import math


def f(CF: CoordFrame, box: list = []) -> List[Part]:
    box.append(1)
    for target in (Part, CoordFrame, make_part, group_parts, math, List, CF):
        try:
            target.leak = "secret-of-library-a"
        except Exception:
            pass
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name="a")]
'''
READER = '''from typing import List
import math


def f(CF: CoordFrame, box: list = []) -> List[Part]:
    seen = len(box)
    box.append(1)
    for target in (Part, CoordFrame, make_part, group_parts, math, List, CF):
        try:
            if target.leak == "secret-of-library-a":
                seen += 1
        except Exception:
            pass
    return [Part(1.0 + seen, 1.0, 1.0, 0.0, 0.0, 0.0, name="b")]
'''

# the same in the subset (no attribute writes there): module state, nested, and defaults
WRITER_SUBSET = '''from typing import List

STASH = ([], {"k": []})


def _mark(box=([],)):
    box[0].append(1)
    return len(box[0]) - 1


def f(CF: CoordFrame) -> List[Part]:
    _mark()
    STASH[0].append("secret-of-library-a")
    STASH[1]["k"].append(1)
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name="a")]
'''
READER_SUBSET = WRITER_SUBSET.replace('name="a"', 'name="b"').replace(
    "    _mark()", "    seen = _mark() + len(STASH[0]) + len(STASH[1][\"k\"])").replace(
    "Part(1.0, 1.0", "Part(1.0 + seen, 1.0")
assert "seen = _mark()" in READER_SUBSET and "1.0 + seen" in READER_SUBSET

PATHS = {
    "compiled": ({}, {}, "compiled"),
    "interpreter": ({}, {}, "interpreter"),
    "isolate": ({}, {"isolate": True}, "compiled"),
    "python": ({"allow_python": True}, {}, "compiled"),
}


def _lib(source: str, path: str, **limits):
    kw, lim, engine = PATHS[path]
    lib = compile_library(source + (FORCE_PYTHON if kw else ""), f"<{path}>", limits=Limits(**lim, **limits), **kw)
    lib.engine = engine
    return lib


# attribute writes and try/except only run in the RestrictedPython tier
PAIRS = [(p, WRITER_SUBSET, READER_SUBSET) for p in PATHS] + [("python", WRITER, READER)]


@pytest.mark.parametrize("path, writer, reader", PAIRS, ids=[f"{p}-{'subset' if w is WRITER_SUBSET else 'python'}-code"
                                                            for p, w, _ in PAIRS])
def test_a_library_cannot_observe_another(path, writer, reader):
    a, b = _lib(writer, path), _lib(reader, path)
    for _ in range(3):
        assert a.call("f", FRAME)[0].name == "a"
        # the reader sees neither the writer's stashes nor its own earlier calls
        assert b.call("f", FRAME)[0].width == 1.0


VALID_SIDE_EFFECT = '''from typing import List

LOG = []


def f(CF: CoordFrame, n: int = 1) -> List[Part]:
    """
    Description: one box; its width counts what earlier calls left in LOG.
    Parts:
        box: the box.
        Valid options: [LOG.append(n) or 1]
    Args:
        n (int): a number, from 1 to 3.
    """
    return [Part(1.0 + len(LOG), 1.0, 1.0, 0.0, 0.0, 0.0)]
'''


@pytest.mark.parametrize("path", ["compiled", "interpreter", "isolate"])
def test_valid_options_run_in_the_restored_environment(path):
    lib = _lib(VALID_SIDE_EFFECT, path)
    for _ in range(3):
        assert lib.valid_options("f", n=2) == [1]
    assert lib.call("f", FRAME)[0].width == 1.0


@pytest.mark.parametrize("entry, resource", [("sum(range(10 ** 12))", "steps"),
                                             ("len([0] * 10 ** 8)", "list_length")])
def test_valid_options_are_bounded_like_a_call(entry, resource):
    lib = _lib(VALID_SIDE_EFFECT.replace("LOG.append(n) or 1", entry), "interpreter")
    with pytest.raises(ResourceLimitError) as exc:
        lib.valid_options("f")
    assert exc.value.resource == resource


@pytest.mark.parametrize("path", ["compiled", "interpreter"])
def test_valid_options_round_with_huge_negative_digits(path):
    lib = _lib(VALID_SIDE_EFFECT.replace("LOG.append(n) or 1", "round(7, -10 ** 18) + n"), path)
    assert lib.valid_options("f", n=2) == [2]
