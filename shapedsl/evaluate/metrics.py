"""The per-shape scores of ``shapedsl eval`` (docs/evaluation.md defines each one).

* Program statistics: functions per shape (with and without ``make_part``) and program DOF.
* Semantic precision / recall / F1 by the ShapeLib paper's voting rule: every output part of a
  library function gets the PartNet label that the seed parts it explains in the seed programs
  vote for; predicted and ground-truth parts are matched one to one by validation's corner
  distance (:mod:`shapedsl.validate.metric`).
* Reconstruction: F-score at tau = 0.03 and Chamfer distance on surface points, and voxel IoU on
  a 64^3 grid, with both shapes in the target's unit-bounding-box frame
  (:mod:`shapedsl.geometry.metrics`).
"""
from __future__ import annotations

import re
from collections import Counter, defaultdict
from dataclasses import dataclass
from typing import Iterable, Optional, Sequence

from shapedsl import boxes
from shapedsl.validate.metric import cost_matrix
from shapedsl.values import Part

#: Largest corner distance of a matched pair (validation's threshold, unit-sphere frame).
MATCH_THRESHOLD = 0.25
#: Reconstruction settings (the paper's): F-score threshold, voxel grid.
TAU = 0.03
VOXELS = 64
#: Numbers of a ``make_part`` call (w, h, d, x, y, z) and of a frame: each a degree of freedom.
FRAME_DOF = 6
MAKE_PART = "make_part"


def match_parts(pred: Sequence[Part], target: Sequence[Part],
                threshold: float = MATCH_THRESHOLD) -> list[tuple[int, int]]:
    """Pairs ``(i, j)`` of a one-to-one assignment of predicted part i to target part j that
    minimises the summed corner distance (validation's metric; the counts may differ, so some
    parts stay unmatched); pairs farther apart than ``threshold`` are dropped."""
    if not len(pred) or not len(target):
        return []
    from scipy.optimize import linear_sum_assignment   # validation's reference assignment
    cost = cost_matrix(boxes.from_parts(pred), boxes.from_parts(target))
    rows, cols = linear_sum_assignment(cost)
    return [(int(i), int(j)) for i, j in zip(rows, cols) if cost[i, j] <= threshold]


# ----------------------------------------------------------------- program statistics
@dataclass(frozen=True)
class ProgramStats:
    functions: int                 # library calls + make_part calls
    functions_no_make_part: int    # library calls only
    dof: int


def program_stats(calls: Sequence[tuple[str, int]], make_parts: int) -> ProgramStats:
    """``calls``: (function, number of its parameters besides the frame) for every library call
    of the program; ``make_parts``: its bare ``make_part`` calls.  DOF: each call is one, a
    library call adds its frame's 6 numbers and each of its parameters, a ``make_part`` its 6
    numbers (its label is not a degree of freedom)."""
    lib = [c for c in calls if c[0] != MAKE_PART]
    dof = sum(1 + FRAME_DOF + n for _, n in lib) + (1 + FRAME_DOF) * make_parts
    return ProgramStats(len(lib) + make_parts, len(lib), dof)


# ----------------------------------------------------------------- semantic voting
_INDEX = re.compile(r"(_?\d+)$")


def part_key(name: Optional[str]) -> Optional[str]:
    """The output-part key of a part name: the name with a trailing index dropped
    (``rung_3`` and ``rung_0`` are the same output part of a ladder back)."""
    return None if name is None else _INDEX.sub("", name) or name


class Votes:
    """Labels voted for each (function, output part) by the seed programs.

    For every seed program part produced by a library function and matched (one to one, by
    corner distance) to a labelled seed part, the seed part's label is one vote for
    ``(function, part_key(part name))``.  A part gets the majority label of its key; a key no
    seed program produced falls back to the majority over all of its function's parts; a
    function no seed program used gives no label.  Ties go to the alphabetically first label.
    """

    def __init__(self) -> None:
        self.by_part: dict[tuple[str, Optional[str]], Counter] = defaultdict(Counter)
        self.by_function: dict[str, Counter] = defaultdict(Counter)

    def add(self, program_parts: Sequence[Part], seed_parts: Sequence[Part],
            threshold: float = MATCH_THRESHOLD) -> None:
        for i, j in match_parts(program_parts, seed_parts, threshold):
            p, label = program_parts[i], seed_parts[j].name
            if p.origin is None or p.origin == MAKE_PART or label is None:
                continue
            self.by_part[(p.origin, part_key(p.name))][label] += 1
            self.by_function[p.origin][label] += 1

    @staticmethod
    def _majority(c: Counter) -> str:
        return min(c.items(), key=lambda kv: (-kv[1], kv[0]))[0]

    def label(self, part: Part) -> Optional[str]:
        """The voted label of a predicted part, or None (a bare ``make_part``, or a function
        no seed program used)."""
        if part.origin is None or part.origin == MAKE_PART:
            return None
        c = self.by_part.get((part.origin, part_key(part.name)))
        if c:
            return self._majority(c)
        c = self.by_function.get(part.origin)
        return self._majority(c) if c else None

    def to_json(self) -> dict:
        out: dict = {}
        for (fn, key), c in sorted(self.by_part.items(), key=lambda kv: (kv[0][0], str(kv[0][1]))):
            out.setdefault(fn, {})[str(key)] = {"label": self._majority(c), "votes": dict(c)}
        return out

    @classmethod
    def from_programs(cls, pairs: Iterable[tuple[Sequence[Part], Sequence[Part]]]) -> "Votes":
        """Votes from ``(executed seed program parts, seed shape parts)`` pairs."""
        v = cls()
        for prog, seed in pairs:
            v.add(prog, seed)
        return v


@dataclass(frozen=True)
class Semantic:
    precision: Optional[float]     # None when no predicted part carries a label
    recall: Optional[float]        # None (and F1 None) when the target carries no labels
    f1: Optional[float]
    correct: int
    labelled: int                  # predicted parts with a voted label
    targets: int                   # ground-truth parts


def semantic(pred: Sequence[Part], target: Sequence[Part], votes: Votes,
             threshold: float = MATCH_THRESHOLD) -> Semantic:
    """Precision = correct / predicted parts with a voted label; recall = correct / target
    parts; a predicted part is correct when it is matched to a target part whose label equals
    its vote.  Fractions in [0, 1]; F1 is 0 when precision is undefined or both are 0.  A target
    without labels (PartNet's unlabelled records) has no semantic scores (all None)."""
    if all(t.name is None for t in target):          # unlabelled data: nothing to score
        return Semantic(None, None, None, 0, 0, 0)
    labels = [votes.label(p) for p in pred]
    correct = sum(1 for i, j in match_parts(pred, target, threshold)
                  if labels[i] is not None and labels[i] == target[j].name)
    labelled = sum(lab is not None for lab in labels)
    precision = correct / labelled if labelled else None
    recall = correct / len(target) if len(target) else 0.0
    f1 = 0.0 if not precision or not recall else 2 * precision * recall / (precision + recall)
    return Semantic(precision, recall, f1, correct, labelled, len(target))


# ----------------------------------------------------------------- reconstruction
def unit_box(parts: Sequence[Part], reference: Sequence[Part]) -> list[Part]:
    """``parts`` in the reference's unit-bounding-box frame: the reference's bounding box
    centred at the origin and its longest side scaled to 1 (one transform for both shapes, so
    a prediction that is off in place or size is penalised)."""
    center, scale = boxes.unit_box(*boxes.envelope(boxes.from_parts(reference)))
    parts = list(parts)
    return boxes.to_parts(boxes.transform(boxes.from_parts(parts), center, scale), like=parts)


@dataclass(frozen=True)
class Reconstruction:
    fscore: float                  # [0, 1]
    chamfer: float                 # unit-bounding-box units
    voxel_iou: float               # [0, 1]


def reconstruction(target: Sequence[Part], pred: Sequence[Part], tau: float = TAU,
                   resolution: int = VOXELS, n_points: Optional[int] = None) -> Reconstruction:
    """F-score at ``tau`` and Chamfer distance (:func:`shapedsl.geometry.metrics.compare`:
    seeded surface points of each union, sum of the two directional mean distances) and voxel
    IoU on a ``resolution``^3 grid spanning the target's unit bounding cube [-0.5, 0.5]^3
    (prediction outside it is clipped), all in the target's unit-bounding-box frame."""
    from shapedsl.geometry.metrics import compare, voxel_iou
    from shapedsl.geometry.points import EVAL_POINTS
    from shapedsl.geometry.voxels import voxelize
    t, p = unit_box(target, target), unit_box(pred, target)
    m = compare(t, p, n_points=n_points or EVAL_POINTS, tau=tau, resolution=1)
    iou = voxel_iou(voxelize(t, resolution, bounds=(-0.5, 0.5)), voxelize(p, resolution, bounds=(-0.5, 0.5)))
    return Reconstruction(m.fscore, m.chamfer, iou)


__all__ = ["MATCH_THRESHOLD", "ProgramStats", "Reconstruction", "Semantic", "TAU", "VOXELS", "Votes",
           "match_parts", "part_key", "program_stats", "reconstruction", "semantic", "unit_box"]
