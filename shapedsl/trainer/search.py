"""Choosing programs for structured (cuboid) input: the validation's objective and the paper's
merge search.

The objective of a program for target cuboids T is the validation's (``shapedsl.validate``):

    sum over calls (call_tokens + error_weight x its corner error) + MAKE_PART_TOKENS x leftovers

where each library call explains a disjoint set of target parts (its parts assigned to them one
to one by the corner distance, every assigned distance under the threshold; its error is the mean
assigned distance) and the target parts no call explains are ``make_part`` leftovers, written
exactly as given (error 0).  A call is kept only when it is cheaper than the leftovers it
replaces, so a chosen program is never worse than the all-``make_part`` program.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from shapedsl.boxes import from_parts
from shapedsl.sampling import Call
from shapedsl.validate import metric
from shapedsl.validate.pipeline import MAKE_PART_TOKENS, Options, call_tokens

from shapedsl.trainer.programs import call_key
from shapedsl.trainer.tokenizer import MAKE_PART

DEFAULTS = Options()


@dataclass(frozen=True, eq=False)
class Explained:
    """A call, the target parts it explains (sorted indices) and its cost."""
    call: Call
    targets: tuple
    error: float
    cost: float


def tokens_of(call: Call) -> int:
    return MAKE_PART_TOKENS if call.function == MAKE_PART else call_tokens(call.params)


class Scorer:
    """Matches calls against one target shape (memoised per call)."""

    def __init__(self, target_parts: Sequence, options: Options = DEFAULTS):
        from scipy.optimize import linear_sum_assignment
        self._lsa = linear_sum_assignment
        self.target = from_parts(target_parts)
        self.n = len(self.target)
        self.opt = options
        self.memo: dict = {}

    def explain(self, call: Call) -> Optional[Explained]:
        """The call matched alone against the whole target (None: no valid match, or a call no
        cheaper than the leftovers it would replace)."""
        key = call_key(call)
        if key in self.memo:
            return self.memo[key]
        out = None
        pb = from_parts(call.parts)
        if 0 < len(pb) <= self.n:
            cost = metric.cost_matrix(pb, self.target)
            rows, cols = self._lsa(cost)
            d = cost[rows, cols]
            if d.max() <= self.opt.threshold:
                out = self._make(call, tuple(sorted(int(c) for c in cols)), float(d.mean()))
        self.memo[key] = out
        return out

    def _make(self, call: Call, targets: tuple, err: float) -> Optional[Explained]:
        c = self.opt.token_weight * tokens_of(call) + self.opt.error_weight * err
        if c >= self.opt.token_weight * MAKE_PART_TOKENS * len(targets):
            return None
        return Explained(call, targets, err, c)

    def program(self, calls: Sequence[Call]) -> list[Explained]:
        """A sampled program's calls matched jointly (all its parts against the target at once);
        calls with a part left unassigned or too far are dropped."""
        parts = [(i, p) for i, c in enumerate(calls) for p in c.parts]
        if not parts:
            return []
        cost = metric.cost_matrix(from_parts([p for _, p in parts]), self.target)
        rows, cols = self._lsa(cost)
        got: dict[int, list] = {}
        for r, c in zip(rows, cols):
            got.setdefault(parts[r][0], []).append((int(c), float(cost[r, c])))
        out = []
        for i, call in enumerate(calls):
            a = got.get(i, [])
            if len(a) != len(call.parts) or max(d for _, d in a) > self.opt.threshold:
                continue
            e = self._make(call, tuple(sorted(c for c, _ in a)), float(np.mean([d for _, d in a])))
            if e is not None:
                out.append(e)
        return out

    def objective(self, chosen: Sequence[Explained]) -> float:
        covered = sum(len(e.targets) for e in chosen)
        return sum(e.cost for e in chosen) + self.opt.token_weight * MAKE_PART_TOKENS * (self.n - covered)

    def leftovers(self, chosen: Sequence[Explained]) -> list[int]:
        covered = {t for e in chosen for t in e.targets}
        return [i for i in range(self.n) if i not in covered]


def merge(scorer: Scorer, best: list[Explained], pool: Sequence[Explained], rounds: int = 2) -> list[Explained]:
    """The merge search: a call from another sample replaces the calls it overlaps in the best
    program (or joins it when it overlaps none) whenever that lowers the objective."""
    best = list(best)
    current = scorer.objective(best)
    unique = {(call_key(e.call), e.targets): e for e in pool}
    order = sorted(unique.values(), key=lambda e: (e.cost / len(e.targets), e.targets, repr(e.call.frame)))
    for _ in range(rounds):
        improved = False
        for cand in order:
            if any(e is cand for e in best):
                continue
            ts = set(cand.targets)
            trial = [e for e in best if ts.isdisjoint(e.targets)] + [cand]
            obj = scorer.objective(trial)
            if obj < current - 1e-12:
                best, current, improved = trial, obj, True
        if not improved:
            break
    return best
