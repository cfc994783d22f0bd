# corpus: table with legs and aprons: two library functions where one calls the other through a sub-frame, all() over a generator, annotated assignments, augmented assignment, module doc-string
# expect: ok
"""
Table library: apron-and-leg bases and a complete apron table.
All functions fill their CoordFrame exactly.
"""
from typing import List

APRON_SETBACK = 0.2  # fraction of the leg size


def apron_leg_base(CF: CoordFrame, leg_size: float = 0.07, apron_height: float = 0.15,
                   apron_thickness: float = 0.3) -> List[Part]:
    """
    Description: A table base: four square legs at the corners with an apron rail on each side
        running between the tops of the legs, set back a little from the leg faces.
    Parts:
        legs: four square legs as tall as the frame.
        aprons: front, back, left and right aprons at the top of the frame.
        Valid options: [8]
    Parameters:
        leg_size (float): leg side as a fraction of the frame width, range [0.03, 0.2].
        apron_height (float): apron height as a fraction of the frame height, range [0.05, 0.4].
        apron_thickness (float): apron thickness as a fraction of the leg size, range [0.1, 0.6].
    """
    s: float = min(CF.width * leg_size, CF.depth / 3)
    ah: float = CF.height * apron_height
    at: float = s * apron_thickness
    setback = s * APRON_SETBACK
    top = CF.y_pos + CF.height / 2
    y = top - ah / 2
    legs = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            legs.append(make_part("leg", s, CF.height, s, CF.x_pos + sx * (CF.width - s) / 2, CF.y_pos,
                                  CF.z_pos + sz * (CF.depth - s) / 2))
    aprons = []
    offset_z = CF.depth / 2 - setback - at / 2
    offset_x = CF.width / 2 - setback - at / 2
    aprons.append(make_part("front_apron", CF.width - 2 * s, ah, at, CF.x_pos, y, CF.z_pos + offset_z))
    aprons.append(make_part("back_apron", CF.width - 2 * s, ah, at, CF.x_pos, y, CF.z_pos - offset_z))
    aprons.append(make_part("left_apron", at, ah, CF.depth - 2 * s, CF.x_pos - offset_x, y, CF.z_pos))
    aprons.append(make_part("right_apron", at, ah, CF.depth - 2 * s, CF.x_pos + offset_x, y, CF.z_pos))
    assert all(a.height <= CF.height for a in aprons)
    return legs + aprons


def apron_table(CF: CoordFrame, top_thickness: float = 0.06, overhang: float = 0.05,
                leg_size: float = 0.07, apron_height: float = 0.15) -> List[Part]:
    """
    Description: A complete apron table: a table top slab covering the frame, and under it an
        apron-and-leg base inset from the edges of the top by the overhang.
    Parts:
        top: the table top.
        legs: four legs.
        aprons: four aprons.
        Valid options: [9]
    Parameters:
        top_thickness (float): top thickness as a fraction of the frame height, range [0.02, 0.15].
        overhang (float): overhang of the top on every side as a fraction of the frame width, range [0.0, 0.15].
        leg_size (float): leg side as a fraction of the base width, range [0.03, 0.2].
        apron_height (float): apron height as a fraction of the base height, range [0.05, 0.4].
    """
    th = CF.height * top_thickness
    oh = CF.width * overhang
    base_h = CF.height - th
    base_cf = CoordFrame(CF.width - 2 * oh, base_h, CF.depth - 2 * oh,
                         CF.x_pos, CF.y_pos - CF.height / 2 + base_h / 2, CF.z_pos)
    parts = [make_part("table_top", CF.width, th, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - th / 2, CF.z_pos)]
    parts += apron_leg_base(base_cf, leg_size=leg_size, apron_height=apron_height)
    return parts
