from typing import List


def _bounds(cf: CoordFrame) -> List[float]:
    return [cf.x_pos - cf.width / 2, cf.x_pos + cf.width / 2,
            cf.y_pos - cf.height / 2, cf.y_pos + cf.height / 2,
            cf.z_pos - cf.depth / 2, cf.z_pos + cf.depth / 2]


def _box(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    """A named part given by its min/max corners."""
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)


def spout(CF: CoordFrame, tube_depth: float = 0.2, run_height: float = 0.2,
          outlet_height: float = 0.3, has_outlet: bool = True) -> List[Part]:
    """
    Description: A faucet spout seen as bent pipe: a vertical tube (the riser) standing at the
        back of the frame from its bottom up to the horizontal run, the run along the top of the
        frame from the back to the front, and an optional outlet dropping down from the front
        end of the run. All pieces are as wide as the frame (the pipe diameter); the riser and
        the outlet are tube_depth of the frame deep.
    Parts:
        tube: the riser, one tube box.
        run: one spout box across the full depth at the top.
        outlet: one spout box below the front end of the run, if has_outlet.
        Valid options: [2 + (1 if has_outlet else 0)]
    Parameters:
        tube_depth (float): depth of the riser and the outlet as a fraction of the frame depth, range [0.05, 0.5].
        run_height (float): thickness of the horizontal run as a fraction of the frame height, range [0.05, 0.5].
        outlet_height (float): length of the outlet as a fraction of the frame height, range [0.05, 0.5].
        has_outlet (bool): adds the downward outlet at the front end of the run.
    """
    x0, x1, y0, y1, z0, z1 = _bounds(CF)
    t = (z1 - z0) * tube_depth
    r = (y1 - y0) * run_height
    parts = [_box("tube", x0, x1, y0, y1 - r, z0, z0 + t), _box("spout", x0, x1, y1 - r, y1, z0, z1)]
    if has_outlet:
        o = (y1 - y0) * outlet_height
        parts.append(_box("spout", x0, x1, y1 - r - o, y1 - r, z1 - t, z1))
    return parts
