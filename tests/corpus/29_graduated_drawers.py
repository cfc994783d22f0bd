# corpus: graduated chest of drawers: geometric heights with ** and sum() normalisation, reversed() stacking, sorted() comparison, f"{h:.3f}" names, split top drawer
# expect: ok
from typing import List


def graduated_chest(CF: CoordFrame, num_drawers: int = 4, growth: float = 1.25,
                    plinth_height: float = 0.08, side_thickness: float = 0.04,
                    split_top: bool = True) -> List[Part]:
    """
    Description: A chest with graduated drawers: each drawer front is the one above it times a
        constant factor (usually taller); the top drawer can be split into two half-width drawers.
        The case is two sides and a top on a plinth.
    Parts:
        case: left side, right side, top and plinth.
        drawers: drawer fronts, largest at the bottom.
        Valid options: [num_drawers + 4, num_drawers + 5]
    Parameters:
        num_drawers (int): number of drawer rows, range [2, 7].
        growth (float): height ratio between a drawer and the one above it, range [0.8, 1.6].
        plinth_height (float): plinth height as a fraction of the frame height, range [0.03, 0.15].
        side_thickness (float): side thickness as a fraction of the frame width, range [0.02, 0.08].
        split_top (bool): splits the top drawer row into two drawers.
    """
    st = CF.width * side_thickness
    ph = CF.height * plinth_height
    top_t = st
    floor = CF.y_pos - CF.height / 2
    front_d = CF.depth * 0.05
    case_d = CF.depth - front_d
    cz = CF.z_pos - CF.depth / 2 + case_d / 2
    inner_w = CF.width - 2 * st
    opening = CF.height - ph - top_t
    parts = [
        make_part("left_side", st, CF.height, case_d, CF.x_pos - (CF.width - st) / 2, CF.y_pos, cz),
        make_part("right_side", st, CF.height, case_d, CF.x_pos + (CF.width - st) / 2, CF.y_pos, cz),
        make_part("top", inner_w, top_t, case_d, CF.x_pos, floor + CF.height - top_t / 2, cz),
        make_part("plinth", inner_w, ph, case_d, CF.x_pos, floor + ph / 2, cz),
    ]
    weights = [growth ** i for i in range(num_drawers)]  # top drawer first
    scale = opening / sum(weights)
    heights = [w * scale for w in weights]
    if growth >= 1.0:
        assert sorted(heights) == heights
    fz = CF.z_pos + CF.depth / 2 - front_d / 2
    y = floor + ph
    for row, h in enumerate(reversed(heights)):
        yc = y + h / 2
        is_top = row == num_drawers - 1
        if is_top and split_top:
            for sign in (-1, 1):
                parts.append(make_part(f"drawer_{h:.3f}_{'l' if sign < 0 else 'r'}", inner_w / 2, h, front_d,
                                       CF.x_pos + sign * inner_w / 4, yc, fz))
        else:
            parts.append(make_part(f"drawer_{h:.3f}", inner_w, h, front_d, CF.x_pos, yc, fz))
        y += h
    return parts
