from typing import List


def _span_part(name: str, lo: List[float], hi: List[float]) -> Part:
    return make_part(name, hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2],
                     (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2)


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
    lo = [CF.x_pos - CF.width / 2, CF.y_pos - CF.height / 2, CF.z_pos - CF.depth / 2]
    hi = [CF.x_pos + CF.width / 2, CF.y_pos + CF.height / 2, CF.z_pos + CF.depth / 2]
    rw = CF.width * rail_width
    rh = CF.height * runner_height
    ud = CF.depth * upright_depth

    x_ranges = [(lo[0], lo[0] + rw), (hi[0] - rw, hi[0])]
    post_y0 = lo[1] + rh
    post_y1 = hi[1] - rh if has_top_rails else hi[1]
    if upright_style == "front_back":
        z_ranges = [(lo[2], lo[2] + ud), (hi[2] - ud, hi[2])]
    else:
        z_ranges = [(CF.z_pos - ud / 2, CF.z_pos + ud / 2)]

    parts = []
    for i, (xa, xb) in enumerate(x_ranges):
        parts.append(_span_part(f"runner_{i}", [xa, lo[1], lo[2]], [xb, lo[1] + rh, hi[2]]))
        for j, (za, zb) in enumerate(z_ranges):
            parts.append(_span_part(f"upright_{i}_{j}", [xa, post_y0, za], [xb, post_y1, zb]))
        if has_top_rails:
            parts.append(_span_part(f"top_rail_{i}", [xa, hi[1] - rh, lo[2]], [xb, hi[1], hi[2]]))
    return parts
