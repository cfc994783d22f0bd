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
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2
    z_back = CF.z_pos - CF.depth / 2
    z_front = CF.z_pos + CF.depth / 2

    riser_d = CF.depth * tube_depth
    run_h = CF.height * run_height
    riser_h = CF.height - run_h

    parts = []
    # vertical riser at the back, up to the underside of the run
    parts.append(make_part("tube", CF.width, riser_h, riser_d, CF.x_pos, bottom + riser_h / 2, z_back + riser_d / 2))
    # horizontal run across the whole depth at the top
    parts.append(make_part("spout", CF.width, run_h, CF.depth, CF.x_pos, top - run_h / 2, CF.z_pos))
    if has_outlet:
        # outlet hanging down from the front end of the run
        outlet_h = CF.height * outlet_height
        parts.append(make_part("spout", CF.width, outlet_h, riser_d, CF.x_pos, top - run_h - outlet_h / 2, z_front - riser_d / 2))
    return parts
