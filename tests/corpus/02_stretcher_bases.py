# corpus: two leg bases with H and box stretchers; nested helper def reading enclosing variables, list comprehension, tuple unpacking, annotated assignment, f-string names
# expect: ok
from typing import List, Tuple


def h_stretcher_base(CF: CoordFrame, leg_size: float = 0.1, stretcher_height: float = 0.3,
                     stretcher_thickness: float = 0.5) -> List[Part]:
    """
    Description: Four corner legs joined by an H-shaped stretcher: one bar on each side running
        front to back, and a cross bar between their midpoints.
    Parts:
        legs: four vertical legs at the corners.
        stretchers: two side bars and one cross bar.
        Valid options: [7]
    Parameters:
        leg_size (float): leg side as a fraction of the smaller of frame width and depth, range [0.04, 0.3].
        stretcher_height (float): height of the stretchers above the floor as a fraction of the frame height, range [0.1, 0.6].
        stretcher_thickness (float): stretcher thickness as a fraction of the leg size, range [0.2, 1.0].
    """
    side: float = min(CF.width, CF.depth) * leg_size
    bar: float = side * stretcher_thickness
    left, bottom, back = CF.x_pos - CF.width / 2, CF.y_pos - CF.height / 2, CF.z_pos - CF.depth / 2

    def leg_center(ix: int, iz: int) -> Tuple[float, float]:
        # ix, iz are 0 or 1; reads `side` and the frame from the enclosing function
        x = left + side / 2 + ix * (CF.width - side)
        z = back + side / 2 + iz * (CF.depth - side)
        return x, z

    corners = [(ix, iz) for ix in (0, 1) for iz in (0, 1)]
    parts = []
    for i, (ix, iz) in enumerate(corners):
        x, z = leg_center(ix, iz)
        parts.append(make_part(f"leg_{i}", side, CF.height, side, x, CF.y_pos, z))

    y = bottom + CF.height * stretcher_height
    run = CF.depth - 2 * side
    for ix in (0, 1):
        x, _ = leg_center(ix, 0)
        parts.append(make_part(f"side_stretcher_{ix}", bar, bar, run, x, y, CF.z_pos))
    cross = CF.width - side - bar
    parts.append(make_part("cross_stretcher", cross, bar, bar, CF.x_pos, y, CF.z_pos))
    return parts


def box_stretcher_base(CF: CoordFrame, leg_size: float = 0.09, staggered: bool = True) -> List[Part]:
    """
    Description: Four corner legs with a stretcher on every side; when staggered, the front and
        back stretchers sit lower than the side ones, as on many dining chairs.
    Parts:
        legs: four vertical legs at the corners.
        stretchers: front, back, left and right bars between the legs.
        Valid options: [8]
    Parameters:
        leg_size (float): leg side as a fraction of the frame width, range [0.04, 0.3].
        staggered (bool): puts the front and back stretchers lower than the side ones.
    """
    s = CF.width * leg_size
    d = min(s, CF.depth / 3)
    hw, hd = CF.width / 2 - s / 2, CF.depth / 2 - d / 2
    legs = [make_part("leg", s, CF.height, d, CF.x_pos + sx * hw, CF.y_pos, CF.z_pos + sz * hd)
            for sx in (-1, 1) for sz in (-1, 1)]
    floor = CF.y_pos - CF.height / 2
    side_y = floor + 0.35 * CF.height
    fb_y = floor + (0.2 if staggered else 0.35) * CF.height
    t = s * 0.6
    rails = []
    for name, sz in (("back", -1), ("front", 1)):
        rails.append(make_part(f"{name}_stretcher", CF.width - 2 * s, t, t, CF.x_pos, fb_y, CF.z_pos + sz * hd))
    for name, sx in (("left", -1), ("right", 1)):
        rails.append(make_part(f"{name}_stretcher", t, t, CF.depth - 2 * d, CF.x_pos + sx * hw, side_y, CF.z_pos))
    return legs + rails
