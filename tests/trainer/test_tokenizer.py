"""The IR-derived tokenizer: exact round trip (up to quantisation) on every seed program and
every application program of every example, and grammar masks that only admit programs
shapedsl compiles."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("torch")

from shapedsl.diagnostics import ShapeDSLError  # noqa: E402
from shapedsl.library import compile_program, load_library  # noqa: E402
from shapedsl.trainer.programs import Executor, program_source, traced_program  # noqa: E402
from shapedsl.trainer.tokenizer import END, MAKE_PART, Tokenizer, TokenizeError, seed_labels, shape_bbox  # noqa: E402
from shapedsl.validate import metric  # noqa: E402
from shapedsl.values import Part  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted(p.parent for p in ROOT.glob("examples/*/library.py"))
SEED_PROGRAMS = sorted(ROOT.glob("examples/*/programs/*.py"))
APPLICATIONS = sorted(ROOT.glob("examples/*/applications/*/*.py"))


def _tokenizer(example: Path) -> tuple:
    lib = load_library(example / "library.py")
    return lib, Tokenizer(lib, seed_labels(example))


def _check_call(tok: Tokenizer, orig, back, bbox) -> bool:
    """Decoded values within half a bin of the original (clamped to the bins' range); returns
    whether every original value was inside its range (then the parts are compared too)."""
    assert back.function == orig.function
    inside = True
    for axis in range(3):
        ext = bbox.dimensions[axis]
        lo = bbox.position[axis] - ext / 2
        size, pos = orig.frame.dimensions[axis], orig.frame.position[axis]
        want_size = min(max(size, ext / tok.size_bins), ext)
        want_pos = min(max(pos, lo), lo + ext)
        inside &= want_pos == pos and size <= ext     # sizes under one bin round up to it
        assert abs(back.frame.dimensions[axis] - want_size) <= ext / tok.size_bins / 2 + 1e-6
        assert abs(back.frame.position[axis] - want_pos) <= ext / tok.position_bins / 2 + 1e-6
    for s in tok.slots[orig.function]:
        if s.kind in ("size", "pos"):
            continue
        v, b = (orig.params.get("label"), back.params["label"]) if s.kind == "label" else (orig.params[s.name], back.params[s.name])
        if s.kind == "float":
            want = min(max(v, s.lo), s.hi)
            inside &= want == v
            assert abs(b - want) <= (s.hi - s.lo) / tok.float_bins / 2 + 1e-6, (s.name, v, b)
        elif s.kind == "int":
            inside &= v in s.values
            assert b == min(s.values, key=lambda x: (abs(x - v), x))
        elif s.kind == "label":
            assert b == tok.label_for(v)
        else:
            assert b == v, (s.name, v, b)
    return inside


def _round_trip(lib, tok, parts, calls) -> tuple[bool, float]:
    bbox = shape_bbox(parts)
    ids = tok.encode(calls, bbox)
    assert ids[-1] == END and len(ids) <= tok.max_tokens
    back = tok.decode(ids, bbox)
    assert len(back) == len(calls)
    inside = all([_check_call(tok, a, b, bbox) for a, b in zip(calls, back)])
    assert tok.encode(back, bbox) == ids            # quantised programs are fixed points
    done = Executor(lib).run_all(back)
    assert done is not None
    if not inside:           # a value outside its documented range was clamped
        return False, np.nan
    assert sum(len(c.parts) for c in done) == len(parts)
    # executed parts within the quantisation error: each call's parts against the original's
    tol = 3 * (0.5 / tok.size_bins + 0.5 / tok.position_bins + 0.5 / tok.float_bins) * max(bbox.dimensions)
    err = []
    for a, b in zip(calls, done):
        pa = np.array([p.as_tuple() for p in a.parts])
        pb = np.array([p.as_tuple() for p in b.parts])
        e = metric.match_reference(pb, pa, threshold=tol)
        assert np.isfinite(e), (a.function, tol)
        err.append(e)
    return True, float(np.mean(err))


@pytest.mark.parametrize("path", SEED_PROGRAMS, ids=lambda p: f"{p.parent.parent.name}/{p.stem}")
def test_seed_program_round_trip(path):
    lib, tok = _tokenizer(path.parent.parent)
    parts, calls = traced_program(lib, path)
    assert any(c.function != MAKE_PART for c in calls)
    inside, _ = _round_trip(lib, tok, parts, calls)
    assert inside          # the seed programs use documented ranges only


def test_application_programs_round_trip():
    """Every application program of every example (the programs validation checks), run on its
    seed shape against the reference library; those that raise there are bad proposals."""
    ran = compared = 0
    for path in APPLICATIONS:
        example = path.parents[2]
        lib, tok = _tokenizer(example)
        shape = json.loads((example / "shapes" / f"{path.parent.name}.json").read_text())
        target = [Part(*p["size"], *p["center"], name=p["label"]) for p in shape["parts"]]
        source = path.read_text().replace("from interface import", "from library import")
        try:
            parts, calls = traced_program(lib, path, (target,), source)
        except ShapeDSLError:
            continue
        ran += 1
        inside, _ = _round_trip(lib, tok, parts, calls)
        compared += inside
    assert ran >= 200 and compared >= 100, (ran, compared)


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_masked_sequences_are_programs_that_compile_and_run(example):
    lib, tok = _tokenizer(example)
    rng = np.random.default_rng(0)
    bbox = shape_bbox([Part(1.2, 1.6, 0.9, 0.0, 0.0, 0.1)])
    ran = 0
    for _ in range(60):
        st, ids = tok.start(), []
        while not st.done:
            allowed = np.flatnonzero(tok.allowed(st))
            assert len(allowed)
            t = int(rng.choice(allowed))
            ids.append(t)
            st = tok.step(st, t)
        assert ids[-1] == END and len(ids) <= tok.max_tokens
        calls = tok.decode(ids, bbox)
        source = program_source(calls)
        prog = compile_program(source, search_dirs=(example,))   # raises if it does not compile
        try:
            prog.execute()
            ran += 1
        except ShapeDSLError:
            pass          # a well-typed call the library itself rejects for these values
    assert ran >= 45, ran


def test_wrong_tokens_and_unknown_functions_are_refused():
    lib, tok = _tokenizer(ROOT / "examples" / "chair")
    bbox = shape_bbox([Part(1, 1, 1, 0, 0, 0)])
    with pytest.raises(TokenizeError):
        tok.decode([tok.index["size:3"]], bbox)          # a value where a function must start
    from shapedsl.sampling import Call
    with pytest.raises(TokenizeError):
        tok.encode([Call("no_such_function", bbox, {}, ())], bbox)
    with pytest.raises(TokenizeError):
        tok.encode([Call("seat", bbox, {"surface_thickness": 0.5, "support_style": "bogus", "rail_width": 0.1}, ())],
                   bbox)
    assert "fn:sample_shape" not in tok.index        # samplers are not program calls
