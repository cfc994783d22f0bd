from typing import List


def sled_base(CF: CoordFrame, runner_height: float = 0.1, rail_width: float = 0.08,
              upright_depth: float = 0.1, upright_style: str = "front_back",
              has_top_rails: bool = False) -> List[Part]:
    """
    Description: A sled (runner) base: two floor runners along z at the left and right sides of the frame, joined to the seat by vertical uprights rising from each runner, optionally capped by a top rail along z on each side.
    Parts:
        runners: two bars along z lying on the bottom of the frame, flush with its left and right sides and as deep as the frame.
        uprights: vertical bars standing on the runners, either at the front and back end of each runner ("front_back", four) or one in the middle of each runner ("single", two).
        top_rails: optional bars along z across the top of the frame above the runners (two).
        Valid options: [2 + (4 if upright_style == "front_back" else 2) + (2 if has_top_rails else 0)]
    Parameters:
        runner_height (float): height of the runners (and of the top rails) as a fraction of the frame height, range [0.03, 0.3].
        rail_width (float): width along x of the runners, uprights and top rails as a fraction of the frame width, range [0.03, 0.3].
        upright_depth (float): depth along z of each upright as a fraction of the frame depth, range [0.03, 0.4].
        upright_style (str): where the uprights stand, one of "front_back", "single".
        has_top_rails (bool): adds a rail along z on top of the uprights on each side.
    """
    rw = rail_width * CF.width
    rh = runner_height * CF.height
    ud = upright_depth * CF.depth
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    upright_top = top - rh if has_top_rails else top
    upright_h = upright_top - (bottom + rh)
    upright_y = (upright_top + bottom + rh) / 2

    if upright_style == "front_back":
        upright_zs = [CF.z_pos - CF.depth / 2 + ud / 2, CF.z_pos + CF.depth / 2 - ud / 2]
    else:
        upright_zs = [CF.z_pos]

    parts = []
    for side, x in [("left", CF.x_pos - CF.width / 2 + rw / 2), ("right", CF.x_pos + CF.width / 2 - rw / 2)]:
        parts.append(make_part(f"runner_{side}", rw, rh, CF.depth, x, bottom + rh / 2, CF.z_pos))
        for j, z in enumerate(upright_zs):
            parts.append(make_part(f"upright_{side}_{j}", rw, upright_h, ud, x, upright_y, z))
        if has_top_rails:
            parts.append(make_part(f"top_rail_{side}", rw, rh, CF.depth, x, top - rh / 2, CF.z_pos))
    return parts
