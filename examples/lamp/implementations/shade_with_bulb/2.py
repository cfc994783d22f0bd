from typing import List


WALL = 0.1  # wall thickness of an open shade, fraction of the frame


def _drum_walls(x: float, y: float, z: float, w: float, h: float, d: float) -> List[Part]:
    """Front, back, left and right walls of an open shade centred at (x, y, z)."""
    tw = w * WALL
    td = d * WALL
    return [
        make_part("lamp_shade", w, h, td, x, y, z + d / 2 - td / 2),
        make_part("lamp_shade", w, h, td, x, y, z - d / 2 + td / 2),
        make_part("lamp_shade", tw, h, d - 2 * td, x - w / 2 + tw / 2, y, z),
        make_part("lamp_shade", tw, h, d - 2 * td, x + w / 2 - tw / 2, y, z),
    ]


def shade_with_bulb(CF: CoordFrame, shade_height: float = 0.7, bulb_width: float = 0.4,
                    shade_style: str = "solid") -> List[Part]:
    """
    Description: A lamp head: a shade filling the top shade_height of the frame over its full
        width and depth, and a light bulb centred on the frame's vertical axis that reaches from
        the bottom of the frame up to the middle of the shade (it hangs out below a short shade
        and sits inside a full-height one). A "solid" shade is one box; an "open" shade is a
        ring of four thin walls (front, back, left, right) with a cross bar (the spider) across
        the middle at the top of the bulb, which the bulb hangs from.
    Parts:
        shade: one lamp_shade box ("solid") or four walls and a spider bar ("open").
        bulb: one light_bulb box.
        Valid options: [2 if shade_style == "solid" else 6]
    Parameters:
        shade_height (float): shade height as a fraction of the frame height, range [0.3, 1.0].
        bulb_width (float): bulb width and depth as a fraction of the frame width and depth, range [0.1, 0.7].
        shade_style (str): shape of the shade, one of "solid", "open".
    """
    x, y, z = CF.position
    w, h, d = CF.dimensions
    top = y + h / 2
    sh = h * shade_height
    mid = top - sh / 2

    if shade_style == "open":
        parts = _drum_walls(x, mid, z, w, sh, d)
        bar_h = sh * 0.1
        parts.append(make_part("lamp_shade", w * 0.8, bar_h, d * bulb_width, x, mid - bar_h / 2, z))
    else:
        parts = [make_part("lamp_shade", w, sh, d, x, mid, z)]

    bulb_h = mid - (y - h / 2)
    parts.append(make_part("light_bulb", w * bulb_width, bulb_h, d * bulb_width, x, mid - bulb_h / 2, z))
    return parts
