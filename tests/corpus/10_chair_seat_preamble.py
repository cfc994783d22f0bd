# corpus: tolerated habit: copied Part/CoordFrame class preamble and make_part re-declared exactly like the prelude, plus trailing example-parameterisation comments
# expect: warnings
from typing import List
import math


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


def cushioned_seat(CF: CoordFrame, cushion_ratio: float = 0.45, num_cushions: int = 1,
                   has_front_rail: bool = True) -> List[Part]:
    """
    Description: A chair seat: a rigid seat board at the bottom of the frame with one or more
        cushions side by side on top of it, and an optional rail under the front edge.
    Parts:
        board: the seat board.
        cushions: cushions on top of the board.
        front_rail: optional rail under the front edge of the board.
        Valid options: [num_cushions + 1 + (1 if has_front_rail else 0)]
    Parameters:
        cushion_ratio (float): cushion height as a fraction of the frame height, range [0.2, 0.8].
        num_cushions (int): number of cushions side by side, range [1, 3].
        has_front_rail (bool): adds a rail under the front edge.
    """
    rail_h = CF.height * 0.2 if has_front_rail else 0.0
    cushion_h = (CF.height - rail_h) * cushion_ratio
    board_h = CF.height - rail_h - cushion_h
    bottom = CF.y_pos - CF.height / 2
    parts = [make_part("seat_board", CF.width, board_h, CF.depth, CF.x_pos, bottom + rail_h + board_h / 2, CF.z_pos)]
    cw = CF.width / num_cushions
    for i in range(num_cushions):
        x = CF.x_pos - CF.width / 2 + cw * (i + 0.5)
        parts.append(make_part(f"cushion_{i}", cw, cushion_h, CF.depth, x, CF.y_pos + CF.height / 2 - cushion_h / 2, CF.z_pos))
    if has_front_rail:
        rd = min(CF.depth * 0.1, 0.05)
        parts.append(make_part("front_rail", CF.width, rail_h, rd, CF.x_pos, bottom + rail_h / 2,
                               CF.z_pos + CF.depth / 2 - rd / 2))
    return parts


def round_leg_base(CF: CoordFrame, leg_diameter: float = 0.09, sides: int = 8) -> List[Part]:
    """
    Description: Four turned legs at the corners of the frame. A round leg is approximated by two
        crossed blocks whose sizes come from the inscribed polygon with the given number of sides.
    Parts:
        legs: two crossed blocks for each of the four legs.
        Valid options: [8]
    Parameters:
        leg_diameter (float): leg diameter as a fraction of the frame width, range [0.04, 0.25].
        sides (int): number of sides of the polygon approximating the leg section, range [4, 16].
    """
    dia = CF.width * leg_diameter
    # flat-to-flat size of a regular polygon with circumscribed diameter `dia`
    flat = dia * math.cos(math.pi / sides)
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x = CF.x_pos + sx * (CF.width / 2 - dia / 2)
            z = CF.z_pos + sz * (CF.depth / 2 - dia / 2)
            parts.append(make_part("leg_core", dia, CF.height, flat, x, CF.y_pos, z))
            parts.append(make_part("leg_cross", flat, CF.height, dia, x, CF.y_pos, z))
    return parts

# Example parameterisations:
# seat = cushioned_seat(CoordFrame(0.55, 0.12, 0.5, 0.0, 0.0, 0.0), cushion_ratio=0.5)
# base = round_leg_base(CoordFrame(0.55, 0.45, 0.5, 0.0, -0.285, 0.0), leg_diameter=0.1, sides=12)
# chair = seat + base
