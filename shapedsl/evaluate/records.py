"""What one ``shapedsl eval`` run is asked (:class:`EvalConfig`) and what it holds as it goes
(:class:`EvalRun`), and how a stored result row gives back its parts: the records that the
driver (:mod:`~shapedsl.evaluate.run`), the outputs (:mod:`~shapedsl.evaluate.report`) and the
contact sheets (:mod:`~shapedsl.evaluate.sheets`) share, below all three of them."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from shapedsl.evaluate.data import HeldOut
from shapedsl.evaluate.libdir import LibraryDir
from shapedsl.geometry.io import part_from_json
from shapedsl.values import Part


@dataclass(frozen=True)
class EvalConfig:
    library_dir: str
    shapes: str
    out: str
    model: Optional[str] = None
    category: Optional[str] = None
    limit: Optional[int] = None
    time_budget: float = 4.0
    max_samples: Optional[int] = None
    baselines: tuple[str, ...] = ()
    seed: int = 0
    exclude_groups: bool = True          # leave out the seed shapes' PartNet group members too
    n_points: Optional[int] = None       # surface points per shape (None: geometry's EVAL_POINTS)
    sheet_rows: int = 4                  # worst and best shapes per metric on each contact sheet
    restart: bool = False
    baseline_library: Optional[str] = None   # --baseline llm-only: its library directory
    baseline_model: Optional[str] = None     # and its model [default: DIR/models/cuboids.pt]


@dataclass
class EvalRun:
    config: EvalConfig
    library: LibraryDir
    shapes: list[HeldOut]
    excluded: int
    systems: list[str]
    rows: list[dict] = field(default_factory=list)
    seconds: float = 0.0
    model_info: dict = field(default_factory=dict)
    baseline_info: dict = field(default_factory=dict)   # system -> its library, model, fns_per_lib


def pred_parts(row: dict) -> list[Part]:
    """The executed parts of a prediction as stored in its progress line."""
    return [part_from_json(p, i, row["id"]) for i, p in enumerate(row.get("pred_parts") or [])]


__all__ = ["EvalConfig", "EvalRun", "pred_parts"]
