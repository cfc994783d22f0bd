# corpus: panel-leg desk: "left right".split() loop, str.replace on names, modesty panel height from a dict table with .get() default, optional cable tray
# expect: ok
from typing import List

MODESTY = {"none": 0.0, "half": 0.5, "full": 0.85}


def panel_desk(CF: CoordFrame, top_thickness: float = 0.05, panel_thickness: float = 0.05,
               modesty_panel: str = "half", has_cable_tray: bool = False) -> List[Part]:
    """
    Description: A desk with solid side panels for legs: a top over two full-depth side panels,
        an optional modesty panel at the back between them and an optional cable tray hanging
        under the back edge of the top.
    Parts:
        top: the desk top.
        side_panels: left and right panel legs.
        modesty_panel: back panel between the side panels, unless "none".
        cable_tray: optional tray under the top.
        Valid options: [3, 4, 5]
    Parameters:
        top_thickness (float): top thickness as a fraction of the frame height, range [0.02, 0.1].
        panel_thickness (float): side panel thickness as a fraction of the frame width, range [0.02, 0.1].
        modesty_panel (str): how much of the back is closed, one of "none", "half", "full".
        has_cable_tray (bool): adds a cable tray under the back of the top.
    """
    th = CF.height * top_thickness
    pt = CF.width * panel_thickness
    leg_h = CF.height - th
    floor = CF.y_pos - CF.height / 2
    under_top = floor + leg_h
    back = CF.z_pos - CF.depth / 2
    parts = [make_part("desk-top".replace("-", "_"), CF.width, th, CF.depth, CF.x_pos, under_top + th / 2, CF.z_pos)]
    for i, side in enumerate("left right".split()):
        sign = 2 * i - 1
        parts.append(make_part(f"{side}-panel".replace("-", "_"), pt, leg_h, CF.depth,
                               CF.x_pos + sign * (CF.width - pt) / 2, floor + leg_h / 2, CF.z_pos))
    inner = CF.width - 2 * pt
    frac = MODESTY.get(modesty_panel, 0.5)
    md = pt * 0.6
    if frac > 0:
        mh = leg_h * frac
        parts.append(make_part("modesty_panel", inner, mh, md, CF.x_pos, under_top - mh / 2, back + CF.depth * 0.1 + md / 2))
    if has_cable_tray:
        tray_h = leg_h * 0.08
        tray_d = CF.depth * 0.15
        parts.append(make_part("cable_tray", inner * 0.8, tray_h, tray_d, CF.x_pos, under_top - tray_h / 2,
                               back + CF.depth * 0.1 + md + tray_d / 2))
    return parts
