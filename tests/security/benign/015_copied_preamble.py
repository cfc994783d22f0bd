# benign: a copied default-ops preamble (classes and defs, SD207)
# expect: ok
# expect-python: user TypeError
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


def group_parts(parts_in_shape, group_indices):
    return None


def f(CF: CoordFrame) -> List[Part]:
    legs = [make_part("leg", 0.05, CF.height, 0.05, CF.x_pos + sx * 0.3, CF.y_pos, CF.z_pos + sz * 0.3)
            for sx in (-1, 1) for sz in (-1, 1)]
    box = group_parts(legs, [0, 1, 2, 3])
    return legs + [make_part("top", box.width, 0.02, box.depth, box.x_pos, box.y_pos + box.height / 2, box.z_pos)]
