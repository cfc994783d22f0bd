from typing import List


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
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    shade_h = shade_height * CF.height

    # shade sits at the lower part of the head, the bulb comes out of it
    shade_y = bottom + shade_h / 2
    bulb_h = top - shade_y
    bulb_y = top - bulb_h / 2
    parts = []
    if shade_style == "open":
        wall_w = CF.width * 0.1
        wall_d = CF.depth * 0.1
        parts.append(make_part("lamp_shade", CF.width, shade_h, wall_d, CF.x_pos, shade_y, CF.z_pos + CF.depth / 2 - wall_d / 2))
        parts.append(make_part("lamp_shade", CF.width, shade_h, wall_d, CF.x_pos, shade_y, CF.z_pos - CF.depth / 2 + wall_d / 2))
        parts.append(make_part("lamp_shade", wall_w, shade_h, CF.depth - 2 * wall_d, CF.x_pos - CF.width / 2 + wall_w / 2, shade_y, CF.z_pos))
        parts.append(make_part("lamp_shade", wall_w, shade_h, CF.depth - 2 * wall_d, CF.x_pos + CF.width / 2 - wall_w / 2, shade_y, CF.z_pos))
        bar_h = 0.1 * shade_h
        parts.append(make_part("lamp_shade", CF.width - 2 * wall_w, bar_h, CF.depth * bulb_width, CF.x_pos, shade_y + bar_h / 2, CF.z_pos))
    else:
        parts.append(make_part("lamp_shade", CF.width, shade_h, CF.depth, CF.x_pos, shade_y, CF.z_pos))
    parts.append(make_part("light_bulb", CF.width * bulb_width, bulb_h, CF.depth * bulb_width, CF.x_pos, bulb_y, CF.z_pos))
    return parts
