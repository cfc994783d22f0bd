from typing import List


def _panel_from_extent(name: str, lo: List[float], hi: List[float]) -> Part:
    return make_part(name, hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2],
                     (hi[0] + lo[0]) / 2, (hi[1] + lo[1]) / 2, (hi[2] + lo[2]) / 2)


def box_frame(CF: CoordFrame, panel_thickness: float = 0.05, top_style: str = "inset",
              has_back: bool = True, back_inset: float = 0.0) -> List[Part]:
    """
    Description: The carcass of a cabinet or bookcase: left and right side panels, a top and a bottom panel, and an optional back panel closing the rear of the box; all panels share one thickness.
    Parts:
        sides: two vertical panels flush with the left and right sides of the frame, as deep as the frame.
        top_bottom: two horizontal panels flush with the top and the bottom of the frame, as deep as the frame, either between the sides ("inset") or across the full width with the sides between them ("overlay").
        back: an optional vertical panel filling the opening between sides, top and bottom at the rear of the box, set forward by back_inset.
        Valid options: [4 + (1 if has_back else 0)]
    Parameters:
        panel_thickness (float): panel thickness as a fraction of the smallest of the frame's width, height and depth, range [0.02, 0.4].
        top_style (str): how the top and bottom meet the sides, one of "inset", "overlay".
        has_back (bool): adds the back panel.
        back_inset (float): distance of the back panel from the rear of the frame as a fraction of the frame depth, range [0.0, 0.3].
    """
    if top_style not in ("inset", "overlay"):
        raise ValueError("top_style must be 'inset' or 'overlay'")
    t = panel_thickness * min(CF.width, CF.height, CF.depth)
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    sy0, sy1 = (y0 + t, y1 - t) if top_style == "overlay" else (y0, y1)
    hx0, hx1 = (x0, x1) if top_style == "overlay" else (x0 + t, x1 - t)
    parts = [
        _panel_from_extent("side_left", [x0, sy0, z0], [x0 + t, sy1, z1]),
        _panel_from_extent("side_right", [x1 - t, sy0, z0], [x1, sy1, z1]),
        _panel_from_extent("top", [hx0, y1 - t, z0], [hx1, y1, z1]),
        _panel_from_extent("bottom", [hx0, y0, z0], [hx1, y0 + t, z1]),
    ]
    if has_back:
        zb = z0 + back_inset * CF.depth
        parts.append(_panel_from_extent("back", [x0 + t, y0 + t, zb], [x1 - t, y1 - t, zb + t]))
    return parts
