# corpus: sled chair base: per-side loop over zip of names and signs, tuple unpacking, dict enum table inside the function, ternary, optional cross bar
# expect: ok
from typing import List


def sled_base(CF: CoordFrame, tube_size: float = 0.06, upright_inset: float = 0.1,
              runner_profile: str = "flat", has_cross_bar: bool = True) -> List[Part]:
    """
    Description: A sled base made of two closed side loops: a floor runner, two uprights and a
        top rail on each side, optionally tied together by a cross bar at the back.
    Parts:
        runners: a runner on the floor on each side, front to back.
        uprights: a front and a back upright on each side.
        top_rails: a rail on top of each side, under the seat.
        cross_bar: optional bar between the two back uprights.
        Valid options: [8, 9]
    Parameters:
        tube_size (float): tube thickness as a fraction of the frame width, range [0.02, 0.15].
        upright_inset (float): how far the uprights sit in from the runner ends, as a fraction of the frame depth, range [0.0, 0.3].
        runner_profile (str): shape of the floor runners, one of "flat", "tall".
        has_cross_bar (bool): adds a bar between the back uprights.
    """
    profiles = {"flat": 1.0, "tall": 1.8}
    t = CF.width * tube_size
    runner_h = t * profiles[runner_profile]
    top_h = t
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    upright_h = CF.height - runner_h - top_h
    upright_y = floor + runner_h + upright_h / 2
    inset = CF.depth * upright_inset
    z_front = CF.z_pos + CF.depth / 2 - inset - t / 2
    z_back = CF.z_pos - CF.depth / 2 + inset + t / 2
    rail_depth = CF.depth - 2 * inset

    parts: List[Part] = []
    for side, sign in zip(("left", "right"), (-1, 1)):
        x = CF.x_pos + sign * (CF.width / 2 - t / 2)
        parts.append(make_part(f"{side}_runner", t, runner_h, CF.depth, x, floor + runner_h / 2, CF.z_pos))
        for end, z in (("front", z_front), ("back", z_back)):
            parts.append(make_part(f"{side}_{end}_upright", t, upright_h, t, x, upright_y, z))
        parts.append(make_part(f"{side}_top_rail", t, top_h, rail_depth, x, top - top_h / 2, CF.z_pos))
    if has_cross_bar:
        bar_w = CF.width - 2 * t
        bar_y = upright_y if runner_profile == "flat" else floor + runner_h + t
        parts.append(make_part("cross_bar", bar_w, t, t, CF.x_pos, bar_y, z_back))
    return parts
