"""Encoders, decoder and checkpoints: one training step per encoder, the KV cache agrees with
the full forward pass, a reloaded checkpoint gives identical outputs, another library is refused,
training resumes from its checkpoint."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from shapedsl.trainer import checkpoint  # noqa: E402
from shapedsl.trainer.config import Config, preset  # noqa: E402
from shapedsl.trainer.data import Generator, collate  # noqa: E402
from shapedsl.trainer.model import Recognition  # noqa: E402
from shapedsl.trainer.train import noisy  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CHAIR = ROOT / "examples" / "chair"


def tiny(modality: str) -> Config:
    return preset("cpu", modality).replace(d_model=32, n_layers=2, n_heads=2, d_ff=64, voxel_resolution=8,
                                           voxel_channels=(4, 4), points=64, val_programs=4, workers=0,
                                           batch_size=4)


def examples(cfg: Config, n: int = 4, seed: int = 0):
    gen = Generator(str(CHAIR / "library.py"), cfg)
    return gen, gen.many(n, np.random.default_rng(seed))


@pytest.mark.parametrize("modality", ["cuboids", "voxels", "points"])
def test_one_training_step_per_encoder(modality):
    torch.manual_seed(0)
    cfg = tiny(modality)
    gen, exs = examples(cfg)
    batch, toks = collate(exs)
    assert toks[:, 0].eq(1).all()
    model = Recognition(cfg, len(gen.tok))
    opt = torch.optim.Adam(model.parameters(), lr=1e-2)
    before = [p.detach().clone() for p in model.parameters()]
    loss = model.loss(noisy(batch, cfg), toks)
    assert torch.isfinite(loss) and float(loss) > 0
    opt.zero_grad()
    loss.backward()
    assert all(p.grad is not None for p in model.encoder.parameters())   # the encoder is trained too
    opt.step()
    assert any(not torch.equal(a, b) for a, b in zip(before, model.parameters()))
    assert float(model.loss(batch, toks)) < float(loss) + 1.0


def test_noise_only_in_training_and_only_on_cuboids():
    cfg = tiny("cuboids")
    _, exs = examples(cfg)
    batch, _ = collate(exs)
    n = noisy(batch, cfg)
    assert not torch.equal(n["boxes"], batch["boxes"])
    assert torch.equal(n["boxes"][~batch["valid"]], batch["boxes"][~batch["valid"]])   # padding stays 0
    assert noisy(batch, cfg.replace(cuboid_noise=0.0)) is batch


def test_kv_cache_sampling_matches_the_full_forward_pass():
    torch.manual_seed(1)
    cfg = tiny("cuboids")
    gen, exs = examples(cfg, 1)
    model = Recognition(cfg, len(gen.tok)).eval()
    batch, _ = collate(exs)
    seq = model.sample(batch, gen.tok, 1, greedy=True)[0]
    # the same greedy choice recomputed from scratch at every step, under the same masks
    st, toks = gen.tok.start(), [1]
    for t in seq:
        logits = model(batch, torch.tensor([toks]))[0, -1]
        logits[~torch.from_numpy(gen.tok.allowed(st))] = -float("inf")
        assert int(logits.argmax()) == t
        toks.append(t)
        st = gen.tok.step(st, t)
    assert st.done


def test_checkpoint_reload_gives_identical_outputs_and_refuses_another_library(tmp_path):
    torch.manual_seed(2)
    cfg = tiny("cuboids")
    gen, exs = examples(cfg)
    model = Recognition(cfg, len(gen.tok)).eval()
    batch, toks = collate(exs)
    path = tmp_path / "m.pt"
    checkpoint.save(path, model, gen.tok, gen.lib, CHAIR, {"step": 0})
    again, tok, lib, lib_dir, _ = checkpoint.load(path, library=str(CHAIR))
    assert lib_dir.resolve() == CHAIR.resolve() and tok.vocab == gen.tok.vocab
    with torch.no_grad():
        assert torch.equal(model(batch, toks), again(batch, toks))
    assert Config.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(checkpoint.CheckpointError, match="different library"):
        checkpoint.load(path, library=str(ROOT / "examples" / "table"))
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(checkpoint.CheckpointError, match="not a readable"):
        checkpoint.load(tmp_path / "junk.pt")


def test_training_resumes_where_it_stopped_and_refuses_other_settings(tmp_path):
    from shapedsl.trainer.train import train
    cfg = tiny("cuboids").replace(n_layers=1, val_every=2)
    out = tmp_path / "r.pt"
    lines: list[str] = []
    first = train(str(CHAIR), cfg, out, steps=2, log=lines.append)
    assert first["step"] == 2 and [h[0] for h in first["history"]] == [2] and len(first["runs"]) == 1
    assert out.exists() and Path(str(out) + ".optim").exists() and out.with_suffix(".loss.png").exists()
    again = train(str(CHAIR), cfg, out, steps=3, log=lines.append)
    assert any(line.startswith(f"resuming {out} at step 2") for line in lines)
    assert again["step"] == 3 and again["programs"] == 3 * cfg.batch_size
    assert [h[0] for h in again["history"]] == [2, 3] and [r["steps"] for r in again["runs"]] == [2, 1]
    with pytest.raises(checkpoint.CheckpointError, match="different settings"):
        train(str(CHAIR), cfg.replace(lr=cfg.lr * 2), out, steps=4, log=lines.append)
