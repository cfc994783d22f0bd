from typing import List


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
    w, h, d = CF.width, CF.height, CF.depth
    run_h = h * run_height
    tube_d = d * tube_depth
    run_y = CF.y_pos + h / 2 - run_h / 2
    tube_h = h - run_h

    riser = make_part("tube", w, tube_h, tube_d, CF.x_pos, CF.y_pos - h / 2 + tube_h / 2, CF.z_pos - d / 2 + tube_d / 2)
    run = make_part("spout", w, run_h, d, CF.x_pos, run_y, CF.z_pos)
    if not has_outlet:
        return [riser, run]
    outlet_h = h * outlet_height
    # the outlet is attached to the run at the front end
    outlet_y = run_y + (run_h + outlet_h) / 2
    outlet = make_part("spout", w, outlet_h, tube_d, CF.x_pos, outlet_y, CF.z_pos + d / 2 - tube_d / 2)
    return [riser, run, outlet]
