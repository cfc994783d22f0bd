"""The training loop: streamed batches, teacher forcing, Adam, periodic validation loss on a
fixed held-out set, checkpoints (resumable), progress lines and a loss-curve PNG."""
from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Callable, Optional

import numpy as np
import torch

from shapedsl.boxes import SIZE
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import load_library

from shapedsl.trainer import checkpoint
from shapedsl.trainer.config import Config
from shapedsl.trainer.data import Stream, collate, held_out
from shapedsl.trainer.model import Recognition, n_params
from shapedsl.trainer.tokenizer import Tokenizer, library_hash, seed_labels


def device() -> str:
    return "cuda" if torch.cuda.is_available() else "cpu"


def noisy(batch: dict, cfg: Config) -> dict:
    """Training-only input noise on cuboids (Gaussian, std ``cuboid_noise``); sizes stay > 0."""
    if cfg.modality != "cuboids" or cfg.cuboid_noise <= 0:
        return batch
    b = dict(batch)
    rows = batch["boxes"] + cfg.cuboid_noise * torch.randn_like(batch["boxes"])
    rows[..., SIZE] = rows[..., SIZE].clamp(min=1e-3)
    b["boxes"] = rows * batch["valid"][..., None]
    return b


@torch.no_grad()
def evaluate(model: Recognition, val: list[dict], dev: str, batch_size: int = 64) -> float:
    model.eval()
    total, count = 0.0, 0
    for i in range(0, len(val), batch_size):
        batch, toks = collate(val[i:i + batch_size], dev)
        n = int((toks[:, 1:] != 0).sum())
        total += float(model.loss(batch, toks)) * n
        count += n
    model.train()
    return total / max(count, 1)


def _fresh_state() -> dict:
    return {"step": 0, "programs": 0, "seconds": 0.0, "history": [], "runs": []}


def _resume(out: Path, lib, cfg: Config, model: Recognition, opt, dev: str) -> dict:
    """Load the weights and optimiser state of the checkpoint at ``out`` into ``model`` and
    ``opt`` and return its training state; refuses another library or other settings."""
    ck = checkpoint.read(out)
    if ck["library_hash"] != library_hash(lib):
        raise checkpoint.CheckpointError(f"{out} was trained on a different library; use another --out")
    if Config.from_dict(ck["config"]) != cfg:
        raise checkpoint.CheckpointError(f"{out} was trained with different settings "
                                         f"(its config: {ck['config']}); use the same preset or another --out")
    model.load_state_dict(ck["model"])
    optim_path = Path(str(out) + ".optim")
    if optim_path.exists():
        opt.load_state_dict(torch.load(optim_path, map_location=dev, weights_only=True))
    return ck["state"]


def _step(model: Recognition, opt, stream: Stream, cfg: Config, dev: str) -> float:
    """One optimiser step on a streamed batch; returns its loss."""
    batch, toks = collate(stream.next(cfg.batch_size), dev)
    loss = model.loss(noisy(batch, cfg), toks)
    opt.zero_grad(set_to_none=True)
    loss.backward()
    torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
    opt.step()
    return float(loss.detach())


def _progress(state: dict, losses: list[float], cfg: Config, elapsed: float, run_steps: int,
              budget: float, target: float) -> str:
    """The progress line: step, recent loss, last validation loss, rate and time left."""
    rate = run_steps * cfg.batch_size / elapsed
    left = min(budget - elapsed, (target - state["step"]) * cfg.batch_size / rate if rate else math.inf)
    val_txt = f" val {state['history'][-1][2]:.3f}" if state["history"] else ""
    return (f"step {state['step']}  loss {np.mean(losses[-20:]):.3f}{val_txt}  {rate:.0f} programs/s  "
            f"ETA {_fmt(left)}")


def _end_run(state: dict, losses: list[float], cfg: Config, val_loss: Callable[[], float], run_start_step: int,
             elapsed: float, dev: str) -> None:
    """Close this run in ``state``: a last validation point (when steps were made since the
    last one) and the run's record."""
    if not state["history"] or state["history"][-1][0] != state["step"]:
        if state["step"] > run_start_step:
            state["history"].append([state["step"], float(np.mean(losses[-cfg.val_every:])),
                                     val_loss(), state["programs"], state["seconds"] + elapsed])
    state["runs"].append({"steps": state["step"] - run_start_step, "seconds": round(elapsed, 1), "device": dev})
    state["seconds"] += elapsed


def train(library_dir: str | Path, cfg: Config, out: str | Path, steps: Optional[int] = None,
          minutes: Optional[float] = None, resume: bool = True, log: Callable[[str], None] = print,
          save_every_s: float = 60.0) -> dict:
    """Train until ``steps`` total steps or ``minutes`` of this run (whichever first; at least one
    must be given).  Resumes from ``out`` when it exists (same library and config)."""
    if steps is None and minutes is None:
        raise ShapeDSLError("give --steps or --minutes (or both)")
    lib_path = Path(library_dir) / "library.py" if Path(library_dir).is_dir() else Path(library_dir)
    lib_dir, lib, out, dev = lib_path.parent, load_library(lib_path), Path(out), device()
    if dev == "cpu":
        torch.set_num_threads(1)      # measured: one thread beats two on a shared 2-core box
    torch.manual_seed(cfg.seed)
    tok = Tokenizer(lib, seed_labels(lib_dir), cfg.size_bins, cfg.position_bins, cfg.float_bins,
                    cfg.max_program_tokens)
    model = Recognition(cfg, len(tok)).to(dev)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, eps=1e-6)
    state = _fresh_state()
    if resume and out.exists():
        state = _resume(out, lib, cfg, model, opt, dev)
        log(f"resuming {out} at step {state['step']}")
    log(f"{lib_path}: {len(tok)} tokens, model {n_params(model) / 1e6:.2f} M parameters, {cfg.modality} "
        f"input, device {dev}")
    val = held_out(str(lib_path), cfg, tok)
    stream = Stream(str(lib_path), cfg, tok, seed=len(state["runs"]))
    start = last_save = last_log = time.perf_counter()
    budget = minutes * 60 if minutes is not None else math.inf
    target = steps if steps is not None else math.inf
    run_start_step = state["step"]
    losses: list[float] = []
    model.train()
    try:
        while state["step"] < target and time.perf_counter() - start < budget:
            losses.append(_step(model, opt, stream, cfg, dev))
            state["step"] += 1
            state["programs"] += cfg.batch_size
            now = time.perf_counter()
            if state["step"] % cfg.val_every == 0 or state["step"] == target:
                state["history"].append([state["step"], float(np.mean(losses[-cfg.val_every:])),
                                         evaluate(model, val, dev), state["programs"], state["seconds"] + now - start])
            if now - last_log > 10 or state["step"] == target:
                last_log = now
                log(_progress(state, losses, cfg, now - start, state["step"] - run_start_step, budget, target))
            if now - last_save > save_every_s:
                last_save = now
                _save(out, model, tok, lib, lib_dir, state, opt, start)
    finally:
        stream.close()
    _end_run(state, losses, cfg, lambda: evaluate(model, val, dev), run_start_step, time.perf_counter() - start, dev)
    _save(out, model, tok, lib, lib_dir, state, opt, None)
    png = loss_curve(state["history"], out.with_suffix(".loss.png"), title=f"{lib_dir.name} {cfg.modality}")
    final = state["history"][-1] if state["history"] else None
    log(f"saved {out} (step {state['step']}, {_fmt(state['seconds'])} in all"
        + (f", train loss {final[1]:.3f}, val loss {final[2]:.3f}" if final else "") + f"); loss curve {png}")
    return state


def _save(out, model, tok, lib, lib_dir, state, opt, start) -> None:
    st = dict(state)
    if start is not None:
        st["seconds"] = state["seconds"] + time.perf_counter() - start
    checkpoint.save(out, model, tok, lib, lib_dir, st, opt)


def _fmt(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = max(0, int(s))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


def loss_curve(history: list, path: Path, title: str = "") -> Optional[Path]:
    """Train and validation loss against step, as a PNG (pillow)."""
    if not history:
        return None
    from PIL import Image, ImageDraw
    from shapedsl.geometry.render import save_png
    W, H, m = 640, 400, 50
    img = Image.new("RGB", (W, H), "white")
    d = ImageDraw.Draw(img)
    steps = [h[0] for h in history]
    ys = [v for h in history for v in (h[1], h[2])]
    lo, hi = 0.0, max(ys) * 1.05
    x0, x1 = min(steps), max(max(steps), min(steps) + 1)

    def pt(s, v):
        return (m + (s - x0) / (x1 - x0) * (W - 2 * m), H - m - (v - lo) / (hi - lo) * (H - 2 * m))
    d.rectangle([m, m, W - m, H - m], outline=(160, 160, 160))
    for k in range(5):
        v = lo + k / 4 * (hi - lo)
        y = pt(x0, v)[1]
        d.line([(m - 4, y), (m, y)], fill=(0, 0, 0))
        d.text((4, y - 6), f"{v:.2f}", fill=(0, 0, 0))
    d.text((m, H - m + 8), f"step {x0}", fill=(0, 0, 0))
    d.text((W - m - 60, H - m + 8), f"step {x1}", fill=(0, 0, 0))
    for idx, colour, name in ((1, (31, 119, 180), "train"), (2, (214, 39, 40), "validation")):
        p = [pt(h[0], h[idx]) for h in history]
        if len(p) > 1:
            d.line(p, fill=colour, width=2)
        for q in p:
            d.ellipse([q[0] - 2, q[1] - 2, q[0] + 2, q[1] + 2], fill=colour)
        d.text((W - m - 120, m + 8 + 14 * (idx - 1)), f"{name} loss", fill=colour)
    d.text((m, 16), f"{title}: cross-entropy per program token", fill=(0, 0, 0))
    return save_png(img, path)
