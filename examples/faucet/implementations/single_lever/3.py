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
    x0 = CF.x_pos - CF.width / 2
    x1 = CF.x_pos + CF.width / 2
    z0 = CF.z_pos - CF.depth / 2
    z1 = CF.z_pos + CF.depth / 2
    y0 = CF.y_pos - CF.height / 2
    y1 = CF.y_pos + CF.height / 2
    y_split = y1 - lever_height * CF.height
    keep = 1.0 - lever_length

    along_z = direction == "back" or direction == "front"
    if direction == "back":
        body = [x0, x1, z1 - keep * CF.depth, z1]
    elif direction == "front":
        body = [x0, x1, z0, z0 + keep * CF.depth]
    elif direction == "right":
        body = [x0, x0 + keep * CF.width, z0, z1]
    else:
        body = [x1 - keep * CF.width, x1, z0, z1]

    if along_z:
        half = CF.width * lever_width / 2
        lever = [CF.x_pos - half, CF.x_pos + half, z0, z1]
    else:
        half = CF.depth * lever_width / 2
        lever = [x0, x1, CF.z_pos - half, CF.z_pos + half]

    return [
        make_part("switch", body[1] - body[0], y_split - y0, body[3] - body[2],
                  (body[0] + body[1]) / 2, (y0 + y_split) / 2, (body[2] + body[3]) / 2),
        make_part("switch", lever[1] - lever[0], y1 - y_split, lever[3] - lever[2],
                  (lever[0] + lever[1]) / 2, (y_split + y1) / 2, (lever[2] + lever[3]) / 2),
    ]
