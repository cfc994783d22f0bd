"""Reference library for the faucet examples: the implementation of each function that
validation should keep.  Frame convention: y up, +z front (towards the user), x left-right with
+x called "right"; every function fills its frame exactly (the union bounding box of its parts
is the frame)."""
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
    back = CF.z_pos - CF.depth / 2
    front = CF.z_pos + CF.depth / 2
    tube_d = CF.depth * tube_depth
    run_h = CF.height * run_height
    riser_h = CF.height - run_h
    parts = [make_part("tube", CF.width, riser_h, tube_d, CF.x_pos, bottom + riser_h / 2, back + tube_d / 2),
             make_part("spout", CF.width, run_h, CF.depth, CF.x_pos, top - run_h / 2, CF.z_pos)]
    if has_outlet:
        out_h = CF.height * outlet_height
        parts.append(make_part("spout", CF.width, out_h, tube_d, CF.x_pos, top - run_h - out_h / 2, front - tube_d / 2))
    return parts


def handle_pair(CF: CoordFrame, handle_width: float = 0.25, handle_style: str = "cross",
                stem_height: float = 0.6) -> List[Part]:
    """
    Description: The two handles of a two-handle faucet (hot and cold), one at the left end and
        one at the right end of the frame, mirror images of each other, each handle_width of the
        frame wide. A "knob" handle is one block as tall and deep as the frame. A "cross" handle
        is a narrow stem (half the handle's width and depth) standing on the bottom of the frame
        under a cap that is as wide as the handle, as deep as the frame and reaches its top.
    Parts:
        handles: two switch boxes ("knob") or a stem and a cap per side ("cross").
        Valid options: [2 if handle_style == "knob" else 4]
    Parameters:
        handle_width (float): width of one handle as a fraction of the frame width, range [0.05, 0.45].
        handle_style (str): shape of the handles, one of "cross", "knob".
        stem_height (float): height of a cross handle's stem as a fraction of the frame height, range [0.1, 0.9].
    """
    left = CF.x_pos - CF.width / 2
    bottom = CF.y_pos - CF.height / 2
    hw = CF.width * handle_width
    parts = []
    for cx in [left + hw / 2, left + CF.width - hw / 2]:
        if handle_style == "knob":
            parts.append(make_part("switch", hw, CF.height, CF.depth, cx, CF.y_pos, CF.z_pos))
        else:
            stem_h = CF.height * stem_height
            cap_h = CF.height - stem_h
            parts.append(make_part("switch", hw / 2, stem_h, CF.depth / 2, cx, bottom + stem_h / 2, CF.z_pos))
            parts.append(make_part("switch", hw, cap_h, CF.depth, cx, bottom + stem_h + cap_h / 2, CF.z_pos))
    return parts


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
    lever_y = bottom + body_h + lever_h / 2
    if direction == "back" or direction == "front":
        body_d = CF.depth * (1 - lever_length)
        if direction == "back":
            body_z = CF.z_pos + CF.depth / 2 - body_d / 2
        else:
            body_z = CF.z_pos - CF.depth / 2 + body_d / 2
        body = make_part("switch", CF.width, body_h, body_d, CF.x_pos, body_y, body_z)
        lever = make_part("switch", CF.width * lever_width, lever_h, CF.depth, CF.x_pos, lever_y, CF.z_pos)
    else:
        body_w = CF.width * (1 - lever_length)
        if direction == "right":
            body_x = CF.x_pos - CF.width / 2 + body_w / 2
        else:
            body_x = CF.x_pos + CF.width / 2 - body_w / 2
        body = make_part("switch", body_w, body_h, CF.depth, body_x, body_y, CF.z_pos)
        lever = make_part("switch", CF.width, lever_h, CF.depth * lever_width, CF.x_pos, lever_y, CF.z_pos)
    return [body, lever]


def base_plate(CF: CoordFrame, num_mounts: int = 1, plate_height: float = 0.4,
               mount_width: float = 0.6, mount_depth: float = 0.5) -> List[Part]:
    """
    Description: The deck part of a faucet: a flat plate filling the bottom plate_height of the
        frame over its full width and depth, with num_mounts mounting collars standing on it and
        reaching the top of the frame. The width of the frame is split into num_mounts equal
        slots and each collar is centred in its slot (and in depth); a collar is mount_width of
        its slot wide and mount_depth of the frame deep. Spouts and handles sit on the collars.
    Parts:
        plate: one surface_base box.
        mounts: num_mounts surface_base boxes, left to right.
        Valid options: [num_mounts + 1]
    Parameters:
        num_mounts (int): number of mounting collars, range [1, 4].
        plate_height (float): plate thickness as a fraction of the frame height, range [0.1, 0.9].
        mount_width (float): collar width as a fraction of its slot width, range [0.1, 1.0].
        mount_depth (float): collar depth as a fraction of the frame depth, range [0.1, 1.0].
    """
    bottom = CF.y_pos - CF.height / 2
    left = CF.x_pos - CF.width / 2
    plate_h = CF.height * plate_height
    mount_h = CF.height - plate_h
    slot = CF.width / num_mounts
    parts = [make_part("surface_base", CF.width, plate_h, CF.depth, CF.x_pos, bottom + plate_h / 2, CF.z_pos)]
    for i in range(num_mounts):
        parts.append(make_part("surface_base", slot * mount_width, mount_h, CF.depth * mount_depth,
                               left + (i + 0.5) * slot, bottom + plate_h + mount_h / 2, CF.z_pos))
    return parts


def wall_mount(CF: CoordFrame, num_supports: int = 2, plate_depth: float = 0.2,
               support_size: float = 0.4) -> List[Part]:
    """
    Description: The wall fixing of a wall-mounted faucet: a back plate against the wall that
        fills the frame's width and height at the back of the frame, and num_supports horizontal
        supports (the inlet pipes) sticking out of the plate to the front of the frame. The width
        is split into num_supports equal slots; each support is centred in its slot and at
        mid-height, support_size of its slot wide and support_size of the frame tall.
    Parts:
        plate: one surface_base box.
        supports: num_supports horizontal_support boxes, left to right.
        Valid options: [num_supports + 1]
    Parameters:
        num_supports (int): number of horizontal supports, range [1, 4].
        plate_depth (float): plate thickness as a fraction of the frame depth, range [0.05, 0.9].
        support_size (float): support width (of its slot) and height (of the frame) as a fraction, range [0.1, 1.0].
    """
    left = CF.x_pos - CF.width / 2
    back = CF.z_pos - CF.depth / 2
    plate_d = CF.depth * plate_depth
    sup_d = CF.depth - plate_d
    slot = CF.width / num_supports
    parts = [make_part("surface_base", CF.width, CF.height, plate_d, CF.x_pos, CF.y_pos, back + plate_d / 2)]
    for i in range(num_supports):
        parts.append(make_part("horizontal_support", slot * support_size, CF.height * support_size, sup_d,
                               left + (i + 0.5) * slot, CF.y_pos, back + plate_d + sup_d / 2))
    return parts
