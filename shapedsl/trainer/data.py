"""Training pairs (shape, program), sampled on the fly from a library's samplers.

Every ``sample_shape*`` function of the library (the sampler versions) is a source; each pair
picks one uniformly (the paper's mixture), a global frame (the bounding box of a random seed
shape of the library, each axis jittered by ``frame_jitter``), and a sampler seed; the sampler
runs in shapedsl, its outermost calls are the program (each call replaced, with probability
``make_part_prob``, by ``make_part`` leftovers of its parts so the network learns leftovers),
and the executed parts become the input modality.  :class:`Stream` runs this in worker
processes and hands batches to the training loop; :func:`held_out` is the fixed validation set.
"""
from __future__ import annotations

import json
import multiprocessing as mp
import queue
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from shapedsl import boxes
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import Library, load_library
from shapedsl.values import CoordFrame, Part, bounding_frame

from shapedsl.trainer.config import Config
from shapedsl.trainer.tokenizer import BOS, PAD, TokenizeError, Tokenizer, make_part_call, seed_labels

VAL_SEEDS = 1 << 31          # held-out sampler seeds are below this, training seeds above
#: The networks see every shape in its unit box with this longest side: [-1, 1] on that axis.
NETWORK_SIDE = 2.0


def samplers(lib: Library) -> list[str]:
    """The sampler versions: functions named ``sample_shape*`` taking only a frame."""
    out = [n for n, f in lib.functions.items() if n.startswith("sample_shape")
           and f.signature.frame_param is not None and len(f.signature.params) == 1]
    return sorted(out)


def seed_extents(library_dir: str | Path) -> list[tuple[float, float, float]]:
    """Bounding-box sizes of the seed shapes beside the library (the frames samplers fill)."""
    out = []
    for f in sorted(Path(library_dir).glob("shapes/*.json")):
        try:
            obj = json.loads(f.read_text(encoding="utf-8"))
            parts = obj["parts"]
            lo, hi = boxes.envelope(boxes.make([p["center"] for p in parts], [p["size"] for p in parts]))
            out.append(tuple((hi - lo).tolist()))
        except (OSError, ValueError, KeyError, TypeError):
            continue
    return out or [(1.0, 1.0, 1.0)]


# ------------------------------------------------------------------ input features
def normalised_boxes(parts: Sequence[Part]) -> tuple[np.ndarray, CoordFrame, np.ndarray]:
    """Rows (w, h, d, x, y, z) with the bounding box centred and its longest side 2, ordered by
    x, then y, then z of the centre; the bounding box; its proportions (extent / longest)."""
    rows = boxes.from_parts(parts)
    lo, hi = boxes.envelope(rows)
    rows = boxes.transform(rows, *boxes.unit_box(lo, hi, NETWORK_SIDE))
    order = np.lexsort((rows[:, boxes.Z].round(3), rows[:, boxes.Y].round(3), rows[:, boxes.X].round(3)))
    return rows[order], bounding_frame(parts), (hi - lo) / (hi - lo).max()


def features(parts: Sequence[Part], cfg: Config, seed: int = 0) -> dict:
    """The network input of one shape (numpy arrays; see ``collate``)."""
    rows, _, aspect = normalised_boxes(parts)
    out = {"aspect": aspect.astype(np.float32)}
    if cfg.modality == "cuboids":
        n = min(len(rows), cfg.max_cuboids)
        b = np.zeros((cfg.max_cuboids, 6), dtype=np.float32)
        b[:n] = rows[:n]
        v = np.zeros(cfg.max_cuboids, dtype=bool)
        v[:n] = True
        out.update(boxes=b, valid=v)
    else:
        norm = boxes.to_parts(rows)
        if cfg.modality == "voxels":
            from shapedsl.geometry import voxelize
            out["voxels"] = voxelize(norm, cfg.voxel_resolution)
        else:
            from shapedsl.geometry import sample_surface
            out["points"] = sample_surface(norm, cfg.points, seed=seed).astype(np.float32)
    return out


def collate(examples: list[dict], device=None) -> tuple[dict, "object"]:
    """Stack examples into tensors: the input batch and (B, L) tokens ``<bos> ... <end> <pad>*``."""
    import torch
    keys = [k for k in examples[0] if k != "tokens"]
    batch = {k: torch.from_numpy(np.stack([e[k] for e in examples])) for k in keys}
    if "valid" in batch:            # drop the cuboid slots no example in the batch uses
        used = max(1, int(batch["valid"].sum(dim=1).max()))
        batch["boxes"], batch["valid"] = batch["boxes"][:, :used], batch["valid"][:, :used]
    L = max(len(e["tokens"]) for e in examples) + 1
    toks = torch.full((len(examples), L), PAD, dtype=torch.long)
    for i, e in enumerate(examples):
        toks[i, 0] = BOS
        toks[i, 1:1 + len(e["tokens"])] = torch.tensor(e["tokens"], dtype=torch.long)
    if device is not None:
        batch = {k: v.to(device) for k, v in batch.items()}
        toks = toks.to(device)
    return batch, toks


# ------------------------------------------------------------------ programs
class Generator:
    """Draws training pairs from a library's samplers (one per process)."""

    def __init__(self, library_path: str, cfg: Config, tok: Optional[Tokenizer] = None):
        self.lib = load_library(library_path)
        self.cfg = cfg
        d = Path(library_path).parent
        self.tok = tok or Tokenizer(self.lib, seed_labels(d), cfg.size_bins, cfg.position_bins,
                                    cfg.float_bins, cfg.max_program_tokens)
        self.samplers = samplers(self.lib)
        if not self.samplers:
            raise ShapeDSLError(f"{library_path} has no sampler (a function sample_shape(CF) -> List[Part])")
        self.extents = seed_extents(d)
        self.tried = self.made = 0

    def draw(self, rng: np.random.Generator, held_out: bool = False) -> Optional[dict]:
        """One example, or None when the sampler raised or the program does not fit."""
        self.tried += 1
        cfg = self.cfg
        ext = np.array(self.extents[rng.integers(len(self.extents))])
        ext = ext * rng.uniform(1 - cfg.frame_jitter, 1 + cfg.frame_jitter, 3)
        frame = CoordFrame(*(float(v) for v in ext), 0.0, 0.0, 0.0)
        name = self.samplers[rng.integers(len(self.samplers))]
        seed = int(rng.integers(0, VAL_SEEDS) if held_out else rng.integers(VAL_SEEDS, 1 << 62))
        try:
            parts, calls = self.lib.call_traced(name, frame, seed=seed)
        except ShapeDSLError:
            return None
        if not calls or not parts:
            return None
        if cfg.modality == "cuboids" and len(parts) > cfg.max_cuboids:
            return None
        program = []
        # parts the sampler made itself (make_part, no library function) are leftovers
        leftovers = [make_part_call(p, self.tok.label_for(p.name)) for p in parts if p.origin is None]
        for c in calls:
            if rng.random() < cfg.make_part_prob:
                program += [make_part_call(p, self.tok.label_for(p.name)) for p in c.parts]
            else:
                program.append(c)
        program += leftovers
        try:
            tokens = self.tok.encode(program, bounding_frame(parts))
        except TokenizeError:
            return None
        ex = features(parts, cfg, seed=seed % (1 << 31))
        ex["tokens"] = np.array(tokens, dtype=np.int64)
        self.made += 1
        return ex

    def many(self, n: int, rng: np.random.Generator, held_out: bool = False) -> list[dict]:
        out, tries = [], 0
        while len(out) < n and tries < 20 * n + 100:
            tries += 1
            ex = self.draw(rng, held_out)
            if ex is not None:
                out.append(ex)
        if not out:
            raise ShapeDSLError("the sampler produced no program the tokenizer can express")
        return out


def held_out(library_path: str, cfg: Config, tok: Tokenizer) -> list[dict]:
    """The fixed validation set: ``cfg.val_programs`` pairs from held-out seeds."""
    return Generator(library_path, cfg, tok).many(cfg.val_programs, np.random.default_rng([cfg.seed, 7]),
                                                  held_out=True)


def _worker(library_path: str, cfg_dict: dict, wid: int, q, stop, chunk: int) -> None:
    import os
    try:
        os.nice(5)
    except OSError:
        pass
    cfg = Config.from_dict(cfg_dict)
    gen = Generator(library_path, cfg)
    rng = np.random.default_rng([cfg.seed, 1000 + wid, os.getpid()])
    parent = os.getppid()

    def wanted() -> bool:       # a killed trainer never sets ``stop``: its workers end with it
        return not stop.is_set() and os.getppid() == parent
    while wanted():
        items = gen.many(chunk, rng)
        while wanted():
            try:
                q.put(items, timeout=0.5)
                break
            except queue.Full:
                continue


class Stream:
    """Batches of training examples from ``cfg.workers`` processes (0: in this process)."""

    def __init__(self, library_path: str, cfg: Config, tok: Tokenizer, seed: int = 0):
        self.cfg, self.path, self.tok = cfg, library_path, tok
        self.buffer: list[dict] = []
        self.procs: list = []
        self.made = 0
        if cfg.workers <= 0:
            self.gen = Generator(library_path, cfg, tok)
            self.rng = np.random.default_rng([cfg.seed, seed])
            return
        ctx = mp.get_context("spawn")
        self.q = ctx.Queue(maxsize=16)
        self.stop = ctx.Event()
        for w in range(cfg.workers):
            p = ctx.Process(target=_worker, args=(library_path, cfg.to_dict(), w + 100 * seed, self.q,
                                                  self.stop, 64), daemon=True)
            p.start()
            self.procs.append(p)

    def next(self, n: int) -> list[dict]:
        while len(self.buffer) < n:
            if not self.procs:
                self.buffer += self.gen.many(n, self.rng)
            else:
                try:
                    self.buffer += self.q.get(timeout=120)
                except queue.Empty:
                    raise ShapeDSLError("the data workers produced nothing for 120 s") from None
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        self.made += len(out)
        return out

    def close(self) -> None:
        if self.procs:
            self.stop.set()
            for p in self.procs:
                p.join(timeout=5)
                if p.is_alive():
                    p.terminate()
            self.procs = []
