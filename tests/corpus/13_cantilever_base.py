# corpus: cantilever chair base: segment specs as tuples in a list, unpacked in a comprehension; reversed(), sorted() with reverse=True, dict .items()
# expect: ok
from typing import List, Tuple

TUBE_SIZES = {"thin": 0.04, "regular": 0.06, "heavy": 0.09}


def cantilever_base(CF: CoordFrame, tube: str = "regular", floor_overhang: float = 0.0,
                    has_rear_bar: bool = True, seat_rail_ratio: float = 0.85) -> List[Part]:
    """
    Description: A cantilever (S-frame) chair base made of bent tube: on each side a floor runner,
        a front upright rising from its front end and a seat rail running back from the top of
        the upright; an optional bar ties the runners together at the back.
    Parts:
        runners: floor runner on each side.
        uprights: front upright on each side.
        seat_rails: seat rail on each side, running back from the upright.
        rear_bar: optional bar across the back of the runners.
        Valid options: [6, 7]
    Parameters:
        tube (str): tube thickness, one of "thin", "regular", "heavy".
        floor_overhang (float): how far the runners stop short of the back of the frame, as a fraction of the frame depth, range [0.0, 0.2].
        has_rear_bar (bool): adds a bar between the runners at the back.
        seat_rail_ratio (float): seat rail length as a fraction of the frame depth, range [0.5, 1.0].
    """
    t = TUBE_SIZES[tube] * min(CF.width, CF.height, CF.depth) * 2
    left = CF.x_pos - CF.width / 2
    floor = CF.y_pos - CF.height / 2
    front = CF.z_pos + CF.depth / 2
    back = CF.z_pos - CF.depth / 2
    runner_len = CF.depth * (1 - floor_overhang)
    rail_len = CF.depth * seat_rail_ratio
    # rail must reach the back of the frame when the runners fall short
    if floor_overhang > 0:
        rail_len = CF.depth
    specs: List[Tuple[str, float, float, float, float, float]] = []
    for side, x in (("left", left + t / 2), ("right", left + CF.width - t / 2)):
        specs.append((f"{side}_runner", t, runner_len, x, floor + t / 2, front - runner_len / 2))
        specs.append((f"{side}_upright", t, t, x, CF.y_pos, front - t / 2))
        specs.append((f"{side}_seat_rail", t, rail_len, x, CF.y_pos + CF.height / 2 - t / 2, front - rail_len / 2))
    parts = []
    for name, w, d, x, y, z in specs:
        h = CF.height - 2 * t if name.endswith("upright") else t
        parts.append(make_part(name, w, h, d, x, y, z))
    if has_rear_bar:
        z_bar = front - runner_len + t / 2
        parts.append(make_part("rear_bar", CF.width - 2 * t, t, t, CF.x_pos, floor + t / 2, z_bar))
    by_side = {"left": [p for p in parts if p.name.startswith("left")],
               "right": [p for p in parts if p.name.startswith("right")]}
    for side, members in by_side.items():
        assert len(members) == 3, side
    ordered = sorted([p.name for p in parts], reverse=True)
    return [p for name in reversed(ordered) for p in parts if p.name == name]
