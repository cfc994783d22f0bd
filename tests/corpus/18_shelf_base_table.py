# corpus: table base with under-shelves: module tuple constant sliced by a parameter, list()/tuple() conversions, negative index [-1], enumerate with start
# expect: ok
from typing import List

SHELF_LEVELS = (0.12, 0.45, 0.7)


def shelf_base(CF: CoordFrame, leg_size: float = 0.06, num_shelves: int = 1,
               shelf_thickness: float = 0.04, has_top: bool = True) -> List[Part]:
    """
    Description: An occasional-table base: four legs with one to three shelves between them
        at fixed levels, and optionally a top slab over the legs.
    Parts:
        legs: four corner legs.
        shelves: shelves between the legs.
        top: optional top slab.
        Valid options: [4 + num_shelves + (1 if has_top else 0)]
    Parameters:
        leg_size (float): leg side as a fraction of the frame width, range [0.03, 0.15].
        num_shelves (int): number of shelves, range [1, 3].
        shelf_thickness (float): shelf thickness as a fraction of the frame height, range [0.02, 0.08].
        has_top (bool): adds a top slab over the legs.
    """
    s = CF.width * leg_size
    sd = min(s, CF.depth / 4)
    st = CF.height * shelf_thickness
    floor = CF.y_pos - CF.height / 2
    leg_h = CF.height - st if has_top else CF.height
    legs = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            legs.append(make_part("leg", s, leg_h, sd, CF.x_pos + sx * (CF.width - s) / 2,
                                  floor + leg_h / 2, CF.z_pos + sz * (CF.depth - sd) / 2))
    levels = list(SHELF_LEVELS[:num_shelves])
    shelves = []
    for n, level in enumerate(levels, start=1):
        y = floor + leg_h * level + st / 2
        shelves.append(make_part(f"shelf_{n}", CF.width - 2 * s, st, CF.depth, CF.x_pos, y, CF.z_pos))
    highest = shelves[-1]
    assert highest.y_pos + st / 2 <= floor + leg_h
    parts = legs + shelves
    if has_top:
        parts.append(make_part("top", CF.width, st, CF.depth, CF.x_pos, floor + leg_h + st / 2, CF.z_pos))
    return list(tuple(parts))
