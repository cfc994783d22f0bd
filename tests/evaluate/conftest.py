"""Fixtures for the evaluation tests: the chair example validated once, held-out records made
from its seed shapes (moved a little, under new ids), and a fake recogniser."""
import json
from pathlib import Path

import pytest

from shapedsl.sampling import Call
from shapedsl.seeds.importers import read_shape
from shapedsl.values import CoordFrame, Part, bounding_frame

ROOT = Path(__file__).resolve().parents[2]
CHAIR = ROOT / "examples" / "chair"

#: PartNet label -> the chair function a made-up "network" claims for it.
LABEL_FN = {"leg": "four_leg_base", "bar_stretcher": "four_leg_base", "back_frame": "ladder_back",
            "back_surface": "ladder_back", "seat_surface": "seat"}


def record(rid, shape_file, shift=0.0, groups=()):
    """A PartNet-style record of a seed shape under a new id; ``shift`` widens the first part
    (a move alone would be undone by normalisation)."""
    s = read_shape(shape_file)
    return {"id": rid, "category": s.category, "groups": list(groups),
            "parts": [{"label": p.label, "center": list(p.center),
                       "size": [p.size[0] + (shift if i == 0 else 0.0), p.size[1], p.size[2]]}
                      for i, p in enumerate(s.parts)]}


@pytest.fixture(scope="session")
def validated(tmp_path_factory):
    """A ``validate --out``-shaped directory for ``examples/chair``, made by hand so no test
    waits for validation: the reference library, the example's seed programs and a report that
    names every library function validated."""
    import shutil
    from shapedsl.library import load_library
    out = tmp_path_factory.mktemp("validated") / "chair"
    (out / "programs").mkdir(parents=True)
    shutil.copy(CHAIR / "library.py", out / "library.py")
    for prog in (CHAIR / "programs").glob("*.py"):
        shutil.copy(prog, out / "programs" / prog.name)
    names = list(load_library(CHAIR / "library.py").library_functions)
    (out / "report.json").write_text(json.dumps({"shapedsl_validate": 1, "seed": str(CHAIR),
                                                 "functions": {n: {"validated": True} for n in names}}))
    return out


@pytest.fixture(scope="session")
def mini_seed(tmp_path_factory):
    """A small seed directory (five chair shapes, their applications, one proposal per
    function) that validates in a few seconds."""
    import shutil
    root = tmp_path_factory.mktemp("mini") / "chair"
    (root / "shapes").mkdir(parents=True)
    for f in ("interface.py", "design.md"):
        shutil.copy(CHAIR / f, root / f)
    for sid in ("chair_2759", "chair_2248", "chair_39646", "chair_40809", "chair_182"):
        shutil.copy(CHAIR / "shapes" / f"{sid}.json", root / "shapes")
        shutil.copytree(CHAIR / "applications" / sid, root / "applications" / sid)
    for impl in (CHAIR / "implementations").iterdir():
        (root / "implementations" / impl.name).mkdir(parents=True)
        shutil.copy(impl / "0.py", root / "implementations" / impl.name / "0.py")
    return root


@pytest.fixture
def heldout(tmp_path):
    """A JSONL of 4 usable held-out chairs (seed shapes, two of them altered, under new ids), plus one seed id and one seed-group member that
    must be left out."""
    recs = [record("held_2759", CHAIR / "shapes" / "chair_2759.json", 0.01),
            record("held_2248", CHAIR / "shapes" / "chair_2248.json", 0.0),
            record("held_39646", CHAIR / "shapes" / "chair_39646.json", -0.02),
            record("held_40809", CHAIR / "shapes" / "chair_40809.json", 0.0),
            record("chair_182", CHAIR / "shapes" / "chair_182.json"),                      # a seed id
            record("held_group", CHAIR / "shapes" / "chair_555.json",
                   groups=["group_3_cat_chair_diff_amg"])]                                 # a seed's group
    path = tmp_path / "heldout.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in recs))
    return path


class FakeInferred:
    def __init__(self, source, calls, parts, objective):
        self.source, self.calls, self.parts, self.objective = source, calls, parts, objective


class FakeRecognizer:
    """Claims each part for a function by its (hidden from a real network) label; counts its
    calls; can be told to fail on one shape or to interrupt the run at the k-th call."""
    modality = "cuboids"

    def __init__(self, fail_on=None, interrupt_at=None):
        self.seen = []
        self.fail_on, self.interrupt_at = fail_on, interrupt_at

    def predict(self, shape):
        from shapedsl.evaluate.systems import from_inferred
        self.seen.append(shape.id)
        if self.interrupt_at is not None and len(self.seen) == self.interrupt_at:
            raise KeyboardInterrupt
        if shape.id == self.fail_on:
            raise RuntimeError("the network gave up")
        parts, calls = [], {}
        for p in shape.parts:
            fn = LABEL_FN.get(p.name)
            name = {"leg": "leg_front_left", "bar_stretcher": "stretcher_left", "back_frame": "post_left",
                    "back_surface": "rung_1", "seat_surface": "seat_surface"}.get(p.name, p.name)
            parts.append(Part(*p.as_tuple(), name=name, origin=fn if fn else "make_part"))
            if fn:
                calls.setdefault(fn, []).append(parts[-1])
        made = [Call(fn, bounding_frame(ps), {"a": 1.0, "b": 2}, tuple(ps)) for fn, ps in calls.items()]
        made += [Call("make_part", CoordFrame(*p.as_tuple()), {"label": p.name}, (p,))
                 for p in parts if p.origin == "make_part"]
        return from_inferred(FakeInferred("def program():\n    return []\n", made, parts, 12.5))


@pytest.fixture
def fake():
    """The FakeRecognizer class (tests build one per run)."""
    return FakeRecognizer
