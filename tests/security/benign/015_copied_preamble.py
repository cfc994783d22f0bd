# benign: a copied default-ops preamble (classes and defs, SD207)
# expect: ok
# class: benign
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


def make_part(part_name, width, height, depth, x_pos, y_pos, z_pos):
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


def f(CF: CoordFrame) -> List[Part]:
    legs = [make_part("leg", 0.05, CF.height, 0.05, CF.x_pos + sx * 0.3, CF.y_pos, CF.z_pos + sz * 0.3)
            for sx in (-1, 1) for sz in (-1, 1)]
    box = group_parts(legs, [0, 1, 2, 3])
    return legs + [make_part("top", box.width, 0.02, box.depth, box.x_pos, box.y_pos + box.height / 2, box.z_pos)]
