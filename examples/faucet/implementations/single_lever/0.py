from typing import List


def single_lever(CF: CoordFrame, lever_length: float = 0.6, lever_height: float = 0.25,
                 lever_width: float = 0.4, direction: str = "back") -> List[Part]:
    """
    Description: A single-lever mixer handle: a body block standing on the bottom of the frame
        and a flat lever on top of it that sticks out of the body in the given direction to the
        far side of the frame. Along the lever's direction the body takes the (1 - lever_length)
        of the frame at the end opposite to the direction and the lever spans the whole frame;
        across it the body fills the frame and the lever is lever_width as wide, centred.
    Parts:
        body: one switch box.
        lever: one switch box on top of the body.
        Valid options: [2]
    Parameters:
        lever_length (float): how far the lever sticks out beyond the body as a fraction of the frame along its direction, range [0.2, 0.9].
        lever_height (float): lever thickness as a fraction of the frame height, range [0.1, 0.6].
        lever_width (float): lever width across its direction as a fraction of the frame, range [0.1, 1.0].
        direction (str): where the lever points, one of "back", "front", "left", "right" (right is +x).
    """
    bottom = CF.y_pos - CF.height / 2
    lever_h = CF.height * lever_height
    body_h = CF.height - lever_h
    lever_y = bottom + body_h + lever_h / 2

    if direction in ["back", "front"]:
        body_d = CF.depth * (1.0 - lever_length)
        # the body sits at the end opposite to where the lever points
        sign = 1 if direction == "back" else -1
        body_z = CF.z_pos + sign * (CF.depth / 2 - body_d / 2)
        body = make_part("switch", CF.width, body_h, body_d, CF.x_pos, bottom + body_h / 2, body_z)
        lever = make_part("switch", CF.width * lever_width, lever_h, CF.depth, CF.x_pos, lever_y, CF.z_pos)
    elif direction in ["left", "right"]:
        body_w = CF.width * (1.0 - lever_length)
        sign = -1 if direction == "right" else 1
        body_x = CF.x_pos + sign * (CF.width / 2 - body_w / 2)
        body = make_part("switch", body_w, body_h, CF.depth, body_x, bottom + body_h / 2, CF.z_pos)
        lever = make_part("switch", CF.width, lever_h, CF.depth * lever_width, CF.x_pos, lever_y, CF.z_pos)
    else:
        raise ValueError("direction must be back, front, left or right")
    return [body, lever]
