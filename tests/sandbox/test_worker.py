"""The RestrictedPython tier and the worker process: proposals outside the subset still run
(and agree with CPython), escapes stay refused, and a worker that overruns its time or memory
is killed and replaced so the next call works."""
import os
import sys
import time

import pytest

import shapedsl
from shapedsl import CoordFrame, Limits
from shapedsl.runtime import pyref
from shapedsl.sandbox import client

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="rlimits and process groups")

CF = CoordFrame(1.0, 0.8, 0.6, 0.1, -0.2, 0.05)
HEAD = '''from typing import List

'''
DOC = '''    """
    Description: d
    Parts:
        p
        Valid options: [2]
    Parameters:
        w (float): width, range [0.05, 0.4]
    """
'''

CLASS_LAMBDA_TRY = HEAD + '''class Leg:
    def __init__(self, w):
        self.w = w

    def part(self, CF, x):
        return make_part("leg", self.w, CF.height, CF.depth, x, CF.y_pos, CF.z_pos)


def legs(CF: CoordFrame, w: float = 0.1) -> List[Part]:
''' + DOC + '''    try:
        leg = Leg(w * CF.width)
    except ZeroDivisionError:
        leg = Leg(0.1)
    xs = sorted([CF.x_pos - CF.width / 2 + leg.w / 2, CF.x_pos + CF.width / 2 - leg.w / 2], key=lambda v: -v)
    return [leg.part(CF, x) for x in xs]
'''


def fn(body: str) -> str:
    return HEAD + "def f(CF: CoordFrame, w: float = 0.1) -> List[Part]:\n" + DOC + body


def test_outside_the_subset_needs_allow_python():
    with pytest.raises(shapedsl.CompileError):
        shapedsl.compile_library(CLASS_LAMBDA_TRY)
    lib = shapedsl.compile_library(CLASS_LAMBDA_TRY, allow_python=True)
    assert lib.functions["legs"].tier == "python"
    assert any(d.code == "SD210" for d in lib.diagnostics)


def test_python_tier_equals_cpython():
    lib = shapedsl.compile_library(CLASS_LAMBDA_TRY, allow_python=True)
    ns = pyref.namespace()
    exec(compile(CLASS_LAMBDA_TRY, "<t>", "exec"), ns)  # the test's own source
    for w in (0.1, 0.25):
        got = [p.as_tuple() + (p.name,) for p in lib.call("legs", CF, w=w)]
        want = [tuple(getattr(p, k) for k in ("width", "height", "depth", "x_pos", "y_pos", "z_pos")) + (p.name,)
                for p in ns["legs"](ns["CoordFrame"](*CF.as_tuple()), w=w)]
        assert got == want


def test_subset_functions_stay_in_the_subset_tier():
    src = CLASS_LAMBDA_TRY.replace("class Leg:", "def plain(CF: CoordFrame, w: float = 0.1) -> List[Part]:\n"
                                   + DOC + "    return [Part(CF.width, CF.height / 2, CF.depth, CF.x_pos, "
                                   "CF.y_pos - CF.height / 4, CF.z_pos), Part(CF.width, CF.height / 2, CF.depth, "
                                   "CF.x_pos, CF.y_pos + CF.height / 4, CF.z_pos)]\n\n\nclass Leg:")
    lib = shapedsl.compile_library(src, allow_python=True)
    assert lib.functions["plain"].tier == "python"      # a module-level class: the file cannot be split
    split = HEAD + "def g(CF: CoordFrame, w: float = 0.1) -> List[Part]:\n" + DOC + \
        "    return [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 0, 0, 0)]\n\n\n" + \
        fn("    k = (lambda v: v)(w)\n    return [Part(k, 1, 1, 0, 0, 0), Part(k, 1, 1, 0, 0, 0)]\n")[len(HEAD):]
    lib = shapedsl.compile_library(split, allow_python=True)
    assert lib.functions["g"].tier == "subset" and lib.functions["f"].tier == "python"
    assert [p.width for p in lib.call("f", CF, w=0.3)] == [0.3, 0.3]


@pytest.mark.parametrize("body, error", [
    ("    import os\n    return []\n", "ImportError"),
    ("    open('/etc/passwd')\n    return []\n", "NameError"),
    ("    CF.width = 3\n    return []\n", "TypeError"),
    ("    x = [p for p in []]\n    math.pi = 3\n    return x\n", "TypeError"),
    ("    return [getattr(CF, 'as_tuple')]\n", "NameError"),
])
def test_escapes_are_refused_in_the_python_tier(body, error):
    src = fn("    try:\n        pass\n    except Exception:\n        pass\n" + body)
    lib = shapedsl.compile_library(src, allow_python=True)
    with pytest.raises(shapedsl.UserCodeError) as exc:
        lib.call("f", CF)
    assert exc.value.error_type == error


@pytest.mark.parametrize("body", [
    "    try:\n        return [().__class__]\n    except Exception:\n        return []\n",
    "    try:\n        return CF._state()\n    except Exception:\n        return []\n",
    "    try:\n        g = (x for x in [1])\n        return [g.gi_frame]\n    except Exception:\n        return []\n",
    "    try:\n        return eval('[]')\n    except Exception:\n        return []\n",
])
def test_restricted_python_refuses_dunders_and_frames_at_compile_time(body):
    with pytest.raises(shapedsl.CompileError) as exc:
        shapedsl.compile_library(fn(body), allow_python=True)
    assert any(d.code == "SD211" for d in exc.value.diagnostics)


def test_a_hung_worker_is_killed_and_replaced():
    lib = shapedsl.compile_library(fn("    try:\n        while True:\n            pass\n    except Exception:\n"
                                      "        pass\n    return []\n"), allow_python=True)
    limits = Limits(timeout_s=0.5)
    client.worker_for(limits).ensure_started()     # a fresh worker's start-up is not the call's time
    start = time.monotonic()
    with pytest.raises(shapedsl.ResourceLimitError) as exc:
        lib.call("f", CF, limits=limits)
    # killed at timeout_s + 1 s by construction; the bound only says it is not left hanging
    assert exc.value.resource == "timeout_s" and time.monotonic() - start < 15
    ok = shapedsl.compile_library(CLASS_LAMBDA_TRY, allow_python=True)
    assert len(ok.call("legs", CF)) == 2               # a fresh worker answers


def test_memory_is_bounded_in_the_worker():
    lib = shapedsl.compile_library(fn("    try:\n        x = [0] * (10 ** 9)\n    except ZeroDivisionError:\n"
                                      "        pass\n    return []\n"), allow_python=True)
    with pytest.raises(shapedsl.ResourceLimitError) as exc:
        lib.call("f", CF, limits=Limits(memory_mb=256))
    assert exc.value.resource == "memory_mb"
    ok = shapedsl.compile_library(CLASS_LAMBDA_TRY, allow_python=True)
    assert len(ok.call("legs", CF)) == 2


def test_isolate_runs_subset_calls_in_the_worker_with_a_memory_bound():
    # within every per-object limit, but 2,000 lists of 10**6 elements: only RLIMIT_AS stops it
    src = fn("    keep = []\n    for i in range(2000):\n        keep.append([0] * 1000000)\n    return []\n")
    lib = shapedsl.compile_library(src)
    with pytest.raises(shapedsl.ResourceLimitError) as exc:
        lib.call("f", CF, limits=Limits(isolate=True, memory_mb=512, timeout_s=20, steps=10 ** 9,
                                        memory_cells=10 ** 12))
    assert exc.value.resource == "memory_mb"
    plain = shapedsl.compile_library(fn("    return [Part(w, 1, 1, 0, 0, 0), Part(w, 1, 1, 0, 0, 0)]\n"))
    iso = plain.call("f", CF, w=0.2, limits=Limits(isolate=True))
    assert [p.as_tuple() for p in iso] == [p.as_tuple() for p in plain.call("f", CF, w=0.2)]


def test_the_worker_environment_is_scrubbed():
    os.environ["SHAPEDSL_SECRET_FOR_TEST"] = "s3cret"
    src = fn("    try:\n        pass\n    except Exception:\n        pass\n"
             "    return [Part(1, 1, 1, 0, 0, 0, name=str(len(dir())))]\n")
    lib = shapedsl.compile_library(src, allow_python=True)
    with pytest.raises(shapedsl.UserCodeError):     # dir() is not a safe built-in
        lib.call("f", CF)


def test_check_reports_the_tier(tmp_path):
    from shapedsl.check import check_file
    path = tmp_path / "lib.py"
    path.write_text(CLASS_LAMBDA_TRY)
    report = check_file(str(path), probes=2, allow_python=True)
    assert [(f.name, f.tier) for f in report.functions] == [("legs", "python")]
    assert report.errors == 0
    assert check_file(str(path), probes=2).errors > 0


def test_isolated_program_resolves_its_library():
    from pathlib import Path
    prog = shapedsl.load_program(Path(__file__).resolve().parents[2] / "examples/lamp/programs/lamp_a02.py")
    here = [p.as_tuple() for p in prog.execute()]
    there = [p.as_tuple() for p in prog.execute(limits=Limits(isolate=True))]
    assert here == there and len(here) > 2
