"""Inference: a tiny network overfitted on five fixed programs gives them back exactly (greedy
decoding, and ``infer``'s search), and the shipped chair model, on a shipped shape, returns a
program that runs and is no worse than the all-``make_part`` program (API and ``shapedsl infer``)."""
from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from click.testing import CliRunner  # noqa: E402

from shapedsl.library import compile_program, load_library  # noqa: E402
from shapedsl.trainer import checkpoint  # noqa: E402
from shapedsl.trainer.config import preset  # noqa: E402
from shapedsl.trainer.data import collate, features, seed_extents  # noqa: E402
from shapedsl.trainer.infer import load_model  # noqa: E402
from shapedsl.trainer.model import Recognition  # noqa: E402
from shapedsl.trainer.programs import Executor, call_key  # noqa: E402
from shapedsl.trainer.search import Scorer  # noqa: E402
from shapedsl.trainer.tokenizer import MAKE_PART, Tokenizer, make_part_call, seed_labels, shape_bbox  # noqa: E402
from shapedsl.values import CoordFrame  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CHAIR = ROOT / "examples" / "chair"
SHIPPED = CHAIR / "models" / "cuboids.pt"


def _kept_calls(scorer: Scorer, executor: Executor, tok: Tokenizer, calls, bbox) -> Counter:
    """The library calls of a program that explain target parts (quantised, executed and matched
    as ``infer`` matches them), as a multiset of call keys."""
    done = executor.run_all(tok.quantise(calls, bbox))
    assert done is not None
    return Counter(call_key(e.call) for e in scorer.program([c for c in done if c.function != MAKE_PART]))


@pytest.fixture(scope="module")
def five():
    """Five fixed (parts, program) pairs drawn from the chair sampler (seeds 1..5, seed-shape frames)."""
    lib = load_library(CHAIR / "library.py")
    tok = Tokenizer(lib, seed_labels(CHAIR))
    ext = seed_extents(CHAIR)
    pairs = []
    for k in range(1, 6):
        parts, calls = lib.call_traced("sample_shape", CoordFrame(*ext[k % len(ext)], 0.0, 0.0, 0.0), seed=k)
        program = list(calls) + [make_part_call(p, tok.label_for(p.name)) for p in parts if p.origin is None]
        pairs.append((list(parts), program))
    return lib, tok, pairs


def test_tiny_model_overfits_five_programs_and_infer_recovers_them(five, tmp_path):
    lib, tok, pairs = five
    torch.manual_seed(0)
    cfg = preset("cpu", "cuboids").replace(d_model=32, n_layers=1, n_heads=4, d_ff=64, cuboid_noise=0.0,
                                            dropout=0.0, workers=0)
    exs = [dict(features(parts, cfg), tokens=np.array(tok.encode(prog, shape_bbox(parts)), dtype=np.int64))
           for parts, prog in pairs]
    batch, toks = collate(exs)
    model = Recognition(cfg, len(tok))
    opt = torch.optim.Adam(model.parameters(), lr=1e-2)
    for _ in range(600):
        loss = model.loss(batch, toks)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if float(loss.detach()) < 2e-3:
            break
    assert float(loss.detach()) < 2e-3
    model.eval()
    for i, ex in enumerate(exs):
        one, _ = collate([ex])
        assert model.sample(one, tok, 1, greedy=True)[0] == list(ex["tokens"])
    path = tmp_path / "five.pt"
    checkpoint.save(path, model, tok, lib, CHAIR, {"step": 0})
    rec = load_model(path)
    for parts, prog in pairs:
        res = rec.infer(parts, time_budget=60.0, max_samples=8, seed=1)
        bbox = shape_bbox(parts)
        scorer = Scorer(parts)
        want = _kept_calls(scorer, rec.executor, tok, prog, bbox)
        assert want, "the sampler's program explains some parts with library calls"
        assert Counter(call_key(c) for c in res.calls if c.function != MAKE_PART) == want
        assert res.valid == res.samples == 8
        assert res.objective < scorer.objective([])


def test_shipped_model_on_a_shipped_shape_is_no_worse_than_the_all_make_part_program(tmp_path):
    assert SHIPPED.exists(), "the chair cuboid model ships with the example"
    rec = load_model(SHIPPED)
    assert rec.library_dir.resolve() == CHAIR.resolve() and rec.modality == "cuboids"
    shape_file = sorted((CHAIR / "shapes").glob("*.json"))[0]
    shape = json.loads(shape_file.read_text())
    res = rec.infer(shape, time_budget=30.0, max_samples=32, seed=0)
    baseline = 8.0 * len(shape["parts"])          # the all-make_part program's objective
    assert res.samples == res.valid == 32         # the grammar's masks: every sample runs
    assert res.objective <= baseline
    # the written program runs next to the library and gives the inferred parts
    got = compile_program(res.source, "p.py", search_dirs=(CHAIR,)).execute()
    flat = lambda ps: [v for p in ps for v in p.as_tuple()]  # noqa: E731
    assert flat(got) == pytest.approx(flat(res.parts), abs=1e-6)

    from shapedsl.trainer.commands import infer
    out = tmp_path / "out"
    r = CliRunner().invoke(infer, [str(SHIPPED), str(shape_file), "--out", str(out), "--samples", "32"])
    assert r.exit_code == 0, r.output
    row = json.loads((out / "results.jsonl").read_text().splitlines()[0])
    assert (out / f"{shape_file.stem}.py").exists() and (out / f"{shape_file.stem}.png").exists()
    assert row["objective"] <= baseline
    parts = compile_program((out / f"{shape_file.stem}.py").read_text(), "q.py", search_dirs=(out,)).execute()
    assert len(parts) > 0
