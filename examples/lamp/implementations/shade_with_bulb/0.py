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
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2
    shade_h = CF.height * shade_height
    shade_cy = top - shade_h / 2

    # bulb: from the bottom of the frame to the middle of the shade
    bulb_top = shade_cy
    bulb_h = bulb_top - bottom
    bulb = make_part("light_bulb", CF.width * bulb_width, bulb_h, CF.depth * bulb_width,
                     CF.x_pos, bottom + bulb_h / 2, CF.z_pos)

    if shade_style == "solid":
        shade = make_part("lamp_shade", CF.width, shade_h, CF.depth, CF.x_pos, shade_cy, CF.z_pos)
        return [shade, bulb]

    # open drum shade: four thin walls plus the spider bar holding the bulb
    tw = CF.width * 0.1
    td = CF.depth * 0.1
    walls = [
        make_part("lamp_shade", CF.width, shade_h, td, CF.x_pos, shade_cy, CF.z_pos + (CF.depth - td) / 2),
        make_part("lamp_shade", CF.width, shade_h, td, CF.x_pos, shade_cy, CF.z_pos - (CF.depth - td) / 2),
        make_part("lamp_shade", tw, shade_h, CF.depth - 2 * td, CF.x_pos - (CF.width - tw) / 2, shade_cy, CF.z_pos),
        make_part("lamp_shade", tw, shade_h, CF.depth - 2 * td, CF.x_pos + (CF.width - tw) / 2, shade_cy, CF.z_pos),
    ]
    spider_h = shade_h * 0.1
    spider = make_part("lamp_shade", CF.width - 2 * tw, spider_h, CF.depth * bulb_width,
                       CF.x_pos, bulb_top - spider_h / 2, CF.z_pos)
    return walls + [spider, bulb]
