# corpus: tolerated habit: full copied preamble (class Part, class CoordFrame, make_part and group_parts re-declared like the prelude), library using group_parts, module-level example call and trailing example comments
# expect: warnings
from typing import List


class Part:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos, name=None):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos
        self.name = name


class CoordFrame:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos


def make_part(part_name: str, width: float, height: float, depth: float,
              x_pos: float, y_pos: float, z_pos: float) -> Part:
    """A named cuboid: size (width, height, depth) along (x, y, z), centred at (x_pos, y_pos, z_pos)."""
    return Part(width, height, depth, x_pos, y_pos, z_pos, name=part_name)


def group_parts(parts_in_shape: List[Part], group_indices: List[int]) -> CoordFrame:
    """The bounding frame of the parts of `parts_in_shape` at `group_indices`."""
    if len(group_indices) == 0:
        raise ValueError("group_parts needs at least one part index")
    first = parts_in_shape[group_indices[0]]
    lo_x = first.x_pos - first.width / 2
    hi_x = first.x_pos + first.width / 2
    lo_y = first.y_pos - first.height / 2
    hi_y = first.y_pos + first.height / 2
    lo_z = first.z_pos - first.depth / 2
    hi_z = first.z_pos + first.depth / 2
    for i in group_indices:
        p = parts_in_shape[i]
        lo_x = min(lo_x, p.x_pos - p.width / 2)
        hi_x = max(hi_x, p.x_pos + p.width / 2)
        lo_y = min(lo_y, p.y_pos - p.height / 2)
        hi_y = max(hi_y, p.y_pos + p.height / 2)
        lo_z = min(lo_z, p.z_pos - p.depth / 2)
        hi_z = max(hi_z, p.z_pos + p.depth / 2)
    return CoordFrame(hi_x - lo_x, hi_y - lo_y, hi_z - lo_z,
                      (lo_x + hi_x) / 2, (lo_y + hi_y) / 2, (lo_z + hi_z) / 2)


def kitchen_island(CF: CoordFrame, num_cabinets: int = 3, counter_thickness: float = 0.04,
                   overhang: float = 0.25, toe_kick: float = 0.1, has_end_panel: bool = True) -> List[Part]:
    """
    Description: A kitchen island: a row of base cabinets on a recessed toe kick, an optional
        end panel, and a counter top over everything that overhangs at the front for bar stools.
    Parts:
        toe_kick: the recessed plinth.
        cabinets: num_cabinets cabinet boxes side by side.
        end_panel: optional panel at the right end.
        counter: the counter top.
        Valid options: [num_cabinets + 2, num_cabinets + 3]
    Parameters:
        num_cabinets (int): number of base cabinets, range [1, 6].
        counter_thickness (float): counter thickness as a fraction of the frame height, range [0.02, 0.08].
        overhang (float): counter overhang at the front as a fraction of the frame depth, range [0.0, 0.4].
        toe_kick (float): toe kick height as a fraction of the frame height, range [0.05, 0.15].
        has_end_panel (bool): closes the right end with a panel.
    """
    ct = CF.height * counter_thickness
    tk = CF.height * toe_kick
    oh = CF.depth * overhang
    body_d = CF.depth - oh
    back = CF.z_pos - CF.depth / 2
    floor = CF.y_pos - CF.height / 2
    end_t = CF.width * 0.03 if has_end_panel else 0.0
    run = CF.width - end_t
    left = CF.x_pos - CF.width / 2
    body_h = CF.height - ct - tk
    cab_w = run / num_cabinets
    parts = [make_part("toe_kick", run * 0.96, tk, body_d * 0.9, left + run / 2, floor + tk / 2, back + body_d * 0.45)]
    for i in range(num_cabinets):
        parts.append(make_part(f"cabinet_{i}", cab_w, body_h, body_d, left + cab_w * (i + 0.5),
                               floor + tk + body_h / 2, back + body_d / 2))
    if has_end_panel:
        parts.append(make_part("end_panel", end_t, CF.height - ct, body_d, left + run + end_t / 2,
                               floor + (CF.height - ct) / 2, back + body_d / 2))
    under = group_parts(parts, list(range(len(parts))))
    parts.append(make_part("counter", under.width, ct, CF.depth, under.x_pos, under.y_pos + under.height / 2 + ct / 2,
                           CF.z_pos))
    return parts


island = kitchen_island(CoordFrame(2.0, 0.9, 1.0, 0.0, 0.45, 0.0), num_cabinets=4)

# Example parameterisations:
# kitchen_island(CoordFrame(1.8, 0.92, 0.9, 0, 0.46, 0), num_cabinets=3, overhang=0.3)
# kitchen_island(CoordFrame(1.2, 0.92, 0.65, 0, 0.46, 0), num_cabinets=2, has_end_panel=False)
