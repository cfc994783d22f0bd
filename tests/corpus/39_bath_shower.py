# corpus: wall-mounted bath spout and shower column: two library functions, abs() of a signed offset, negative-index access parts[-2], min() with three arguments, bool-driven extras
# expect: ok
from typing import List


def wall_spout(CF: CoordFrame, flange_size: float = 0.8, spout_thickness: float = 0.3,
               has_diverter: bool = True) -> List[Part]:
    """
    Description: A wall-mounted bath spout: a square flange against the wall at the back of the
        frame, a spout body reaching forward to the front, and an optional diverter knob on
        top of the spout.
    Parts:
        flange: the wall flange.
        spout: the spout body and its outlet lip.
        diverter: optional pull-up diverter knob.
        Valid options: [3, 4]
    Parameters:
        flange_size (float): flange size as a fraction of the frame width, range [0.4, 1.0].
        spout_thickness (float): spout thickness as a fraction of the frame height, range [0.15, 0.5].
        has_diverter (bool): adds a diverter knob on top of the spout.
    """
    back = CF.z_pos - CF.depth / 2
    top = CF.y_pos + CF.height / 2
    fd = CF.depth * 0.1
    fs = CF.width * flange_size
    knob_h = CF.height * 0.25 if has_diverter else 0.0
    st = (CF.height - knob_h) * spout_thickness
    spout_y = top - knob_h - st / 2
    flange_h = min(fs, CF.height - knob_h, CF.height)
    parts = [make_part("flange", fs, flange_h, fd, CF.x_pos, top - knob_h - flange_h / 2, back + fd / 2)]
    body_d = CF.depth - fd
    parts.append(make_part("spout_body", CF.width, st, body_d, CF.x_pos, spout_y, back + fd + body_d / 2))
    lip_h = CF.height - knob_h - st
    lip_d = body_d * 0.2
    parts.append(make_part("spout_lip", CF.width * 0.9, lip_h, lip_d, CF.x_pos, CF.y_pos - CF.height / 2 + lip_h / 2,
                           CF.z_pos + CF.depth / 2 - lip_d / 2))
    if has_diverter:
        body = parts[-2]
        k = min(CF.width * 0.2, body_d * 0.5, knob_h)
        parts.append(make_part("diverter", k, knob_h, k, CF.x_pos, top - knob_h / 2, body.z_pos))
    return parts


def shower_column(CF: CoordFrame, head_depth: float = 0.5, pipe_width: float = 0.08,
                  mixer_width: float = 0.35, has_hand_shower: bool = False) -> List[Part]:
    """
    Description: An exposed shower column on the wall: a mixer valve at the bottom of the frame,
        a riser pipe up the wall to a shower arm at the top that reaches forward to a rain head
        as wide as the frame, and an optional hand shower in a holder on the riser.
    Parts:
        mixer: the mixer valve body.
        pipes: the riser pipe and the shower arm.
        head: the rain shower head.
        hand_shower: optional holder and hand shower.
        Valid options: [4, 6]
    Parameters:
        head_depth (float): rain head depth as a fraction of the frame depth, range [0.2, 0.7].
        pipe_width (float): pipe width as a fraction of the frame width, range [0.03, 0.15].
        mixer_width (float): mixer width as a fraction of the frame width, range [0.15, 0.6].
        has_hand_shower (bool): adds a hand shower on the riser.
    """
    back = CF.z_pos - CF.depth / 2
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    pw = min(CF.width * pipe_width, CF.depth * 0.1)
    mw = max(CF.width * mixer_width, pw * 1.5)
    mh = CF.height * 0.12
    md = pw * 2
    riser_z = back + pw / 2
    parts = [make_part("mixer", mw, mh, md, CF.x_pos, floor + mh / 2, back + md / 2)]
    riser_h = CF.height - mh
    parts.append(make_part("riser", pw, riser_h, pw, CF.x_pos, floor + mh + riser_h / 2, riser_z))
    hd = CF.depth * head_depth
    arm_d = CF.depth - pw - hd / 2
    parts.append(make_part("shower_arm", pw, pw, arm_d, CF.x_pos, top - pw / 2, back + pw + arm_d / 2))
    head_t = pw * 0.5
    parts.append(make_part("rain_head", CF.width, head_t, hd, CF.x_pos, top - pw - head_t / 2,
                           CF.z_pos + CF.depth / 2 - hd / 2))
    if has_hand_shower:
        riser = parts[1]
        hy = riser.y_pos
        offset = abs(-pw * 1.25)
        holder = make_part("holder", pw * 1.5, pw * 1.5, pw * 1.5, CF.x_pos + offset, hy, riser_z + pw * 0.25)
        hand_h = min(CF.height * 0.2, riser_h / 3)
        parts.append(holder)
        parts.append(make_part("hand_shower", pw * 1.2, hand_h, pw * 1.2, holder.x_pos,
                               hy - hand_h / 2, holder.z_pos + pw * 1.35))
    return parts
