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
    body_y = bottom + body_h / 2
    lever_y = CF.y_pos + CF.height / 2 - lever_h / 2

    # The lever plate covers the whole top of the handle.
    lever = make_part("switch", CF.width, lever_h, CF.depth, CF.x_pos, lever_y, CF.z_pos)

    if direction == "back":
        d = CF.depth * (1 - lever_length)
        body = make_part("switch", CF.width, body_h, d, CF.x_pos, body_y, CF.z_pos + CF.depth / 2 - d / 2)
    elif direction == "front":
        d = CF.depth * (1 - lever_length)
        body = make_part("switch", CF.width, body_h, d, CF.x_pos, body_y, CF.z_pos - CF.depth / 2 + d / 2)
    elif direction == "right":
        w = CF.width * (1 - lever_length)
        body = make_part("switch", w, body_h, CF.depth, CF.x_pos - CF.width / 2 + w / 2, body_y, CF.z_pos)
    else:
        w = CF.width * (1 - lever_length)
        body = make_part("switch", w, body_h, CF.depth, CF.x_pos + CF.width / 2 - w / 2, body_y, CF.z_pos)
    return [body, lever]
