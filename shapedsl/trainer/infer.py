"""Inference: a trained network reads a shape and writes a program in the library's functions.

Public API (stable; used by ``shapedsl eval``)::

    rec = load_model("examples/chair/models/cuboids.pt")       # -> Recognizer
    rec.library_dir, rec.modality                              # Path, "cuboids" | "voxels" | "points"
    res = rec.infer(parts_or_shape_json, time_budget=4.0, max_samples=None, seed=0)
    res.source      # program text (``from library import *`` / ``def program()``) that shapedsl runs
    res.calls       # list of shapedsl.sampling.Call, in program order; make_part leftovers are
                    # Call(function="make_part", frame=<the part's box>, params={"label": ...})
    res.parts       # the executed parts, each with .origin = its function ("make_part" for leftovers)
    res.objective   # cuboids: the validation's objective (tokens + 10 x corner error, lower is better);
                    # voxels: 1 - IoU; points: Chamfer distance (see search.py)

Structured input (cuboids): programs are sampled under the grammar until ``time_budget`` seconds
or ``max_samples`` programs (whichever first), each scored by the objective, the best kept and
improved by the paper's merge search.  Unstructured input (voxels, points): ``max_samples``
(default 1000) nucleus samples (top-p 0.9) within the time budget, the best by IoU or Chamfer.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence, Union

import numpy as np
import torch

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.values import CoordFrame, Part, bounding_frame

from shapedsl.trainer import checkpoint
from shapedsl.trainer.data import collate, features
from shapedsl.trainer.programs import Executor, program_source
from shapedsl.trainer.search import Scorer, merge
from shapedsl.trainer.tokenizer import make_part_call
from shapedsl.trainer.unstructured import UNSTRUCTURED_SAMPLES, choose, points_input


@dataclass
class InferredProgram:
    source: str
    calls: list                     # of Call, make_part leftovers included
    parts: list                     # executed parts (origin = function)
    objective: float
    modality: str
    samples: int = 0                # programs sampled
    valid: int = 0                  # of which executed without error
    seconds: float = 0.0
    shape_id: Optional[str] = None
    extra: dict = field(default_factory=dict)


ShapeInput = Union[Sequence[Part], dict, np.ndarray]


def shape_parts(shape: ShapeInput) -> list[Part]:
    """Parts of a shape JSON object (seed format or ``shapedsl run`` output) or a part list."""
    if isinstance(shape, dict):
        from shapedsl.geometry.io import parts_from_json
        return parts_from_json(shape, shape.get("id") or "<shape>").parts
    parts = list(shape)
    if not parts or not all(isinstance(p, Part) for p in parts):
        raise ShapeDSLError("a shape is a non-empty list of Part values or a shape JSON object")
    return parts


class Recognizer:
    """A loaded model with its library: ``infer`` shapes into programs."""

    def __init__(self, path: str | Path, library: Optional[str] = None, device: Optional[str] = None):
        self.path = Path(path)
        self.device = device or ("cuda" if torch.cuda.is_available() else "cpu")
        if self.device == "cpu":
            torch.set_num_threads(1)      # sampling is latency-bound; more threads only contend
        self.model, self.tok, self.library, self.library_dir, self.state = checkpoint.load(
            self.path, library, self.device)
        self.cfg = self.model.cfg
        self.modality = self.cfg.modality
        self.executor = Executor(self.library)

    def _sample(self, batch, n: int, gen: torch.Generator, top_p: float) -> list[list[int]]:
        return self.model.sample(batch, self.tok, n, top_p=top_p, generator=gen)

    def _programs(self, seqs, bbox: CoordFrame, seen: dict) -> list:
        out = []
        for s in seqs:
            key = tuple(s)
            if key not in seen:
                calls = self.executor.run_all(self.tok.decode(s, bbox))
                seen[key] = calls
            out.append(seen[key])
        return out

    def infer(self, shape: ShapeInput, time_budget: float = 4.0, max_samples: Optional[int] = None,
              seed: int = 0, batch: int = 32, shape_id: Optional[str] = None,
              target_points: Optional[np.ndarray] = None) -> InferredProgram:
        """A program for one shape (see the module doc-string).  Unstructured models also take
        ``target_points`` (an (N, 3) surface sample, e.g. of a mesh) instead of parts."""
        start = time.perf_counter()
        gen = torch.Generator().manual_seed(seed)
        if target_points is not None:
            if self.modality == "cuboids":
                raise ShapeDSLError("a cuboid model needs cuboid input (a shape JSON), not a mesh")
            bbox, batch_in, target = points_input(np.asarray(target_points, dtype=np.float64), self.cfg, seed)
            parts = None
        else:
            parts = shape_parts(shape)
            bbox = bounding_frame(parts)
            batch_in = features(parts, self.cfg, seed=seed)
            target = None
        batch_in, _ = collate([dict(batch_in, tokens=np.zeros(1, dtype=np.int64))], self.device)
        if self.modality == "cuboids":
            res = self._structured(parts, bbox, batch_in, gen, time_budget, max_samples, batch, start)
        else:
            res = choose(self, parts, target, bbox, batch_in, gen, time_budget,
                         max_samples or UNSTRUCTURED_SAMPLES, batch, start)
        res.shape_id = shape_id
        res.seconds = time.perf_counter() - start
        return res

    def _structured(self, parts, bbox, batch_in, gen, budget, max_samples, batch, start) -> InferredProgram:
        scorer = Scorer(parts)
        seen: dict = {}
        best, best_obj, pool, n, valid = [], scorer.objective([]), [], 0, 0
        while True:
            k = batch if max_samples is None else min(batch, max_samples - n)
            if k <= 0:
                break
            for calls in self._programs(self._sample(batch_in, k, gen, 1.0), bbox, seen):
                n += 1
                if calls is None:
                    continue
                valid += 1
                chosen = scorer.program(calls)
                pool += [e for c in calls if (e := scorer.explain(c)) is not None]
                obj = scorer.objective(chosen)
                if obj < best_obj:
                    best, best_obj = chosen, obj
            if time.perf_counter() - start >= budget:
                break
        best = merge(scorer, best, pool)
        calls = [e.call for e in best]
        calls += [make_part_call(parts[i], parts[i].name or "part") for i in scorer.leftovers(best)]
        return self._result(calls, scorer.objective(best), n, valid,
                            {"corner_error": _mean_error(best, scorer.n)})

    def _result(self, calls, objective, n, valid, extra) -> InferredProgram:
        done = self.executor.run_all(calls) or []
        parts = [p if p.origin else p.with_origin(c.function) for c in done for p in c.parts]
        header = (f"Program inferred by {self.path.name} ({self.modality} input); objective {objective:.4f}, "
                  f"{n} programs sampled.")
        return InferredProgram(program_source(done, header), done, parts, float(objective), self.modality,
                               n, valid, extra=extra)


def _mean_error(chosen, n_targets: int) -> float:
    """Mean corner error over all target parts (leftovers count as exact)."""
    return sum(e.error * len(e.targets) for e in chosen) / max(n_targets, 1)


def load_model(path: str | Path, library: Optional[str] = None, device: Optional[str] = None) -> Recognizer:
    """A :class:`Recognizer` for a checkpoint; ``library`` (a library.py or its directory) is
    found from the checkpoint's location when omitted; a different library is refused."""
    return Recognizer(path, library, device)

