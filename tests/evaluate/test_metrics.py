"""Each metric of shapedsl eval on hand-made cases whose answers are known."""
import math

import pytest

from shapedsl.evaluate import metrics
from shapedsl.evaluate.metrics import Votes, match_parts, part_key, program_stats, reconstruction, semantic
from shapedsl.values import Part


def P(w, h, d, x, y, z, name=None, origin=None):
    return Part(w, h, d, x, y, z, name=name, origin=origin)


# a tiny "stool": three legs and a seat, in the unit-sphere frame
SEED = [P(0.1, 0.6, 0.1, -0.4, -0.3, -0.4, "leg"), P(0.1, 0.6, 0.1, 0.4, -0.3, -0.4, "leg"),
        P(0.1, 0.6, 0.1, 0.0, -0.3, 0.4, "foot"), P(0.9, 0.1, 0.9, 0.0, 0.05, 0.0, "seat_surface")]


def program_for(parts, names=("leg_0", "leg_1", "leg_2", "board"), origins=("base", "base", "base", "top")):
    return [P(*p.as_tuple(), name=n, origin=o) for p, n, o in zip(parts, names, origins)]


def test_part_key_drops_trailing_index_only():
    assert part_key("rung_3") == part_key("rung_0") == "rung"
    assert part_key("leg2") == "leg"
    assert part_key("post_left") == "post_left"
    assert part_key(None) is None


def test_match_parts_identity_and_threshold():
    assert sorted(match_parts(SEED, SEED)) == [(0, 0), (1, 1), (2, 2), (3, 3)]
    moved = [P(*SEED[0].as_tuple()[:3], 5.0, 5.0, 5.0)] + SEED[1:]
    pairs = match_parts(moved, SEED)
    assert (0, 0) not in pairs and len(pairs) == 3           # the far part is left unmatched
    # counts may differ: the extra target part stays unmatched
    assert sorted(match_parts(SEED[:2], SEED)) == [(0, 0), (1, 1)]
    assert match_parts([], SEED) == []


def test_voting_rule_majority_per_output_part_with_fallbacks():
    votes = Votes.from_programs([(program_for(SEED), SEED)])
    # leg_0, leg_1, leg_2 are one output part "leg": two votes leg, one foot
    assert dict(votes.by_part[("base", "leg")]) == {"leg": 2, "foot": 1}
    assert votes.label(P(1, 1, 1, 0, 0, 0, "leg_7", "base")) == "leg"
    assert votes.label(P(1, 1, 1, 0, 0, 0, "board", "top")) == "seat_surface"
    # an output part the seed programs never made: the function's majority over all its parts
    assert votes.label(P(1, 1, 1, 0, 0, 0, "brace", "base")) == "leg"
    # bare make_part and functions no seed program used carry no label
    assert votes.label(P(1, 1, 1, 0, 0, 0, "leg", None)) is None
    assert votes.label(P(1, 1, 1, 0, 0, 0, "leg", "make_part")) is None
    assert votes.label(P(1, 1, 1, 0, 0, 0, "leg", "unused_fn")) is None
    # ties go to the alphabetically first label
    tie = Votes.from_programs([(program_for(SEED[1:3], ("leg_0", "leg_1"), ("base", "base")), SEED[1:3])])
    assert tie.label(P(1, 1, 1, 0, 0, 0, "leg_0", "base")) == "foot"
    assert votes.to_json()["base"]["leg"] == {"label": "leg", "votes": {"leg": 2, "foot": 1}}


def test_seed_make_part_parts_give_no_votes():
    prog = program_for(SEED, origins=("base", "base", None, None))
    votes = Votes.from_programs([(prog, SEED)])
    assert set(votes.by_function) == {"base"}
    assert dict(votes.by_function["base"]) == {"leg": 2}


def test_semantic_identity_is_perfect_and_a_moved_part_lowers_it():
    votes = Votes.from_programs([(program_for(SEED), SEED)])
    # the held-out shape: the stool moved a little; the prediction reproduces it
    target = [P(*p.as_tuple()[:3], p.x_pos + 0.02, p.y_pos, p.z_pos, p.name) for p in SEED]
    target[2] = P(*target[2].as_tuple(), name="leg")           # here the third leg is a leg
    pred = program_for(target)
    s = semantic(pred, target, votes)
    assert (s.precision, s.recall, s.f1) == (1.0, 1.0, 1.0)
    assert (s.correct, s.labelled, s.targets) == (4, 4, 4)
    moved = list(pred)
    moved[0] = P(0.1, 0.6, 0.1, 3.0, 3.0, 3.0, "leg_0", "base")
    s2 = semantic(moved, target, votes)
    assert s2.precision == pytest.approx(3 / 4) and s2.recall == pytest.approx(3 / 4)
    assert s2.f1 < s.f1
    # a wrong vote: the seat claimed by the leg function
    wrong = pred[:3] + [P(*pred[3].as_tuple(), name="leg_0", origin="base")]
    s3 = semantic(wrong, target, votes)
    assert (s3.correct, s3.labelled) == (3, 4)


def test_semantic_of_all_make_part_has_no_precision_and_zero_recall():
    votes = Votes.from_programs([(program_for(SEED), SEED)])
    pred = [P(*p.as_tuple(), name=p.name, origin=None) for p in SEED]
    s = semantic(pred, SEED, votes)
    assert s.precision is None and s.recall == 0.0 and s.f1 == 0.0 and s.labelled == 0
    # an unlabelled target has no semantic scores at all
    blank = [P(*p.as_tuple()) for p in SEED]
    u = semantic(program_for(SEED), blank, votes)
    assert (u.precision, u.recall, u.f1) == (None, None, None)


def test_reconstruction_identity_moved_part_and_scale_invariance():
    r = reconstruction(SEED, SEED, n_points=2000)
    assert (r.fscore, r.chamfer, r.voxel_iou) == (1.0, 0.0, 1.0)
    moved = [P(0.9, 0.1, 0.9, 0.0, 0.3, 0.0, "seat_surface")] + SEED[:3]
    m = reconstruction(SEED, moved, n_points=2000)
    assert m.fscore < 0.9 and m.voxel_iou < 0.9 and m.chamfer > 0.01
    # the unit-bounding-box frame: scaling and moving both shapes changes nothing
    big = lambda ps: [P(*(2 * v for v in p.as_tuple()[:3]), *(2 * v + 1 for v in p.as_tuple()[3:])) for p in ps]
    b = reconstruction(big(SEED), big(moved), n_points=2000)
    # (up to the point sampling, which sees float-rounded union meshes)
    assert b.fscore == pytest.approx(m.fscore, abs=0.02) and b.voxel_iou == pytest.approx(m.voxel_iou, abs=0.005)
    assert b.chamfer == pytest.approx(m.chamfer, rel=0.05)


def test_unit_box_frame_uses_the_reference_transform():
    out = metrics.unit_box([P(2, 1, 1, 5, 0, 0)], [P(2, 1, 1, 5, 0, 0)])
    assert out[0].as_tuple() == pytest.approx((1.0, 0.5, 0.5, 0.0, 0.0, 0.0))
    # a prediction twice too big is not rescaled to fit
    pred = metrics.unit_box([P(4, 2, 2, 5, 0, 0)], [P(2, 1, 1, 5, 0, 0)])
    assert pred[0].width == pytest.approx(2.0)


def test_program_stats_counts_calls_and_dof():
    s = program_stats([("four_leg_base", 5), ("seat", 3)], make_parts=2)
    assert (s.functions, s.functions_no_make_part) == (4, 2)
    assert s.dof == (1 + 6 + 5) + (1 + 6 + 3) + 2 * 7
    only = program_stats([], make_parts=3)
    assert (only.functions, only.functions_no_make_part, only.dof) == (3, 0, 21)
    # make_part listed among the calls is not counted twice
    assert program_stats([("make_part", 1)], make_parts=1).functions == 1
    assert math.isfinite(s.dof)
