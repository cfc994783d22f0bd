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
    lever_h = lever_height * CF.height
    body_h = CF.height - lever_h
    parts = []
    if direction == "back" or direction == "front":
        body_d = (1 - lever_length) * CF.depth
        # put the body towards the lever direction
        if direction == "back":
            body_z = CF.z_pos - CF.depth / 2 + body_d / 2
        else:
            body_z = CF.z_pos + CF.depth / 2 - body_d / 2
        parts.append(make_part("switch", CF.width, body_h, body_d, CF.x_pos, bottom + body_h / 2, body_z))
        parts.append(make_part("switch", CF.width * lever_width, lever_h, CF.depth, CF.x_pos, bottom + body_h + lever_h / 2, CF.z_pos))
    else:
        body_w = (1 - lever_length) * CF.width
        if direction == "right":
            body_x = CF.x_pos + CF.width / 2 - body_w / 2
        else:
            body_x = CF.x_pos - CF.width / 2 + body_w / 2
        parts.append(make_part("switch", body_w, body_h, CF.depth, body_x, bottom + body_h / 2, CF.z_pos))
        parts.append(make_part("switch", CF.width, lever_h, CF.depth * lever_width, CF.x_pos, bottom + body_h + lever_h / 2, CF.z_pos))
    return parts
