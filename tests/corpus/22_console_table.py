# corpus: tolerated habit: a module-level example call (parts = console_table(CoordFrame(1, 1, 1, 0, 0, 0))) after the library; drawer fronts spread with integer division
# expect: warnings
from typing import List


def console_table(CF: CoordFrame, leg_size: float = 0.05, top_thickness: float = 0.05,
                  num_drawers: int = 2, drawer_height: float = 0.15,
                  has_shelf: bool = True) -> List[Part]:
    """
    Description: A narrow console table: a top on four slim legs, a row of drawer fronts under
        the front edge of the top and an optional low shelf between the legs.
    Parts:
        top: the table top.
        legs: four slim legs.
        drawers: drawer fronts under the top.
        shelf: optional low shelf.
        Valid options: [5 + num_drawers + (1 if has_shelf else 0)]
    Parameters:
        leg_size (float): leg side as a fraction of the frame width, range [0.02, 0.1].
        top_thickness (float): top thickness as a fraction of the frame height, range [0.02, 0.1].
        num_drawers (int): number of drawers in the row, range [1, 4].
        drawer_height (float): drawer front height as a fraction of the frame height, range [0.05, 0.3].
        has_shelf (bool): adds a low shelf between the legs.
    """
    s = CF.width * leg_size
    sd = min(s, CF.depth / 3)
    th = CF.height * top_thickness
    floor = CF.y_pos - CF.height / 2
    leg_h = CF.height - th
    parts = [make_part("top", CF.width, th, CF.depth, CF.x_pos, floor + leg_h + th / 2, CF.z_pos)]
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(make_part("leg", s, leg_h, sd, CF.x_pos + sx * (CF.width - s) / 2,
                                   floor + leg_h / 2, CF.z_pos + sz * (CF.depth - sd) / 2))
    dh = CF.height * drawer_height
    inner = CF.width - 2 * s
    gap = inner * 0.02
    dw = (inner - (num_drawers + 1) * gap) / num_drawers
    dd = sd * 0.5
    mid = num_drawers // 2
    for i in range(num_drawers):
        x = CF.x_pos + (i - mid) * (dw + gap)
        if num_drawers % 2 == 0:
            x += (dw + gap) / 2
        parts.append(make_part(f"drawer_{i + 1}of{num_drawers}", dw, dh, dd, x, floor + leg_h - dh / 2,
                               CF.z_pos + (CF.depth - dd) / 2))
    if has_shelf:
        st = th * 0.8
        parts.append(make_part("shelf", inner, st, CF.depth - 2 * sd, CF.x_pos, floor + leg_h * 0.2, CF.z_pos))
    return parts


parts = console_table(CoordFrame(1, 1, 1, 0, 0, 0))
