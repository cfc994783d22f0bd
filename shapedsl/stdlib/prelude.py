"""The shapedsl prelude: default ops given to every library, written in shapedsl itself.

`Part` and `CoordFrame` are built-in value types (the language has no classes); everything
else a library gets for free is defined here, in the same subset user code is held to, so the
reference interpreter, the fast backends and CPython all run the very same definitions.
"""
from typing import List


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
