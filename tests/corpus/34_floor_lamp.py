# corpus: floor lamp: pole split into segments with couplings between (zip of adjacent pairs), side reading arm, annotated list and float, max(2, 2.0)-style int/float mixing in sizes
# expect: ok
from typing import List


def floor_lamp(CF: CoordFrame, num_segments: int = 3, base_size: float = 0.6, shade_height: float = 0.22,
               pole_width: float = 0.04, has_reading_arm: bool = False) -> List[Part]:
    """
    Description: A floor lamp: a heavy square base, a tall pole made of screwed-together segments
        with a coupling ring at every joint, and a wide shade at the top; an optional reading arm
        sticks out sideways from the pole and carries a small second shade.
    Parts:
        base: the weighted base.
        pole: num_segments pole segments and num_segments - 1 couplings.
        shade: the main shade at the top.
        reading_arm: optional arm and its small shade.
        Valid options: [2 * num_segments + 1, 2 * num_segments + 3]
    Parameters:
        num_segments (int): number of pole segments, range [1, 5].
        base_size (float): base side as a fraction of the frame width, range [0.3, 1.0].
        shade_height (float): shade height as a fraction of the frame height, range [0.1, 0.35].
        pole_width (float): pole width as a fraction of the frame width, range [0.02, 0.1].
        has_reading_arm (bool): adds a reading arm with a small shade.
    """
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    base_h: float = max(2, 2.0) * 0.02 * CF.height  # max(2, 2.0) is the int 2
    bs = CF.width * base_size
    sh = CF.height * shade_height
    pw = CF.width * pole_width
    pole_h = CF.height - base_h - sh
    seg_h = pole_h / num_segments
    parts: List[Part] = [make_part("base", bs, base_h, min(bs, CF.depth), CF.x_pos, floor + base_h / 2, CF.z_pos)]
    starts = [floor + base_h + k * seg_h for k in range(num_segments)]
    for k, y0 in enumerate(starts):
        parts.append(make_part(f"pole_segment_{k}", pw, seg_h, pw, CF.x_pos, y0 + seg_h / 2, CF.z_pos))
    ring_h = min(seg_h * 0.05, 0.02)
    for lower, upper in zip(starts[:-1], starts[1:]):
        parts.append(make_part("coupling", pw * 1.6, ring_h, pw * 1.6, CF.x_pos, upper, CF.z_pos))
        assert upper - lower > ring_h
    parts.append(make_part("shade", CF.width, sh, CF.depth, CF.x_pos, top - sh / 2, CF.z_pos))
    if has_reading_arm:
        arm_y = floor + base_h + pole_h * 0.6
        arm_len = CF.width / 2 - pw / 2 - CF.width * 0.1
        small = CF.width * 0.2
        parts.append(make_part("reading_arm", arm_len, pw, pw, CF.x_pos + pw / 2 + arm_len / 2, arm_y, CF.z_pos))
        parts.append(make_part("reading_shade", small, small, min(small, CF.depth), CF.x_pos + CF.width / 2 - small / 2,
                               arm_y - small / 2 + pw / 2, CF.z_pos))
    return parts
