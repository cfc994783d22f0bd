# corpus: staircase: banker's rounding round(num_steps / 2) picks the landing step (round(2.5) == 2), range with a negative step, running depth accumulation, list.count() check, Part(..., name=...) built directly
# expect: ok
from typing import List


def straight_stairs(CF: CoordFrame, num_steps: int = 5, tread_thickness: float = 0.25,
                    stringer_width: float = 0.06, has_landing: bool = True,
                    open_risers: bool = False) -> List[Part]:
    """
    Description: A straight flight of stairs climbing from the front of the frame to the back:
        a stringer on each side and, between them, a tread and a riser for every step. The
        middle step can be a landing twice as deep as the others.
    Parts:
        stringers: left and right stringers, as big as the frame.
        treads: one tread per step.
        risers: one riser per step (thin strips for open risers).
        Valid options: [2 * num_steps + 2]
    Parameters:
        num_steps (int): number of steps, range [2, 12].
        tread_thickness (float): tread thickness as a fraction of the rise of one step, range [0.1, 0.5].
        stringer_width (float): stringer width as a fraction of the frame width, range [0.02, 0.15].
        has_landing (bool): makes the middle step a landing twice as deep.
        open_risers (bool): replaces the riser boards with thin strips.
    """
    rise = CF.height / num_steps
    landing = round(num_steps / 2) if has_landing else -1  # 5 steps: round(2.5) == 2
    units = num_steps + (1 if has_landing else 0)
    run = CF.depth / units
    sw = CF.width * stringer_width
    inner = CF.width - 2 * sw
    floor = CF.y_pos - CF.height / 2
    front = CF.z_pos + CF.depth / 2
    parts = [
        Part(sw, CF.height, CF.depth, CF.x_pos - (CF.width - sw) / 2, CF.y_pos, CF.z_pos, name="left_stringer"),
        Part(sw, CF.height, CF.depth, CF.x_pos + (CF.width - sw) / 2, CF.y_pos, CF.z_pos, name="right_stringer"),
    ]
    tt = rise * tread_thickness
    depths = [run * (2 if i == landing else 1) for i in range(num_steps)]
    assert depths.count(2 * run) == (1 if has_landing else 0)
    z_front = front
    treads, risers = [], []
    for i in range(num_steps):
        d = depths[i]
        top = floor + (i + 1) * rise
        treads.append(make_part(f"tread_{i}", inner, tt, d, CF.x_pos, top - tt / 2, z_front - d / 2))
        rh = rise - tt if not open_risers else (rise - tt) * 0.25
        rt = min(tt, d / 4)
        risers.append(make_part(f"riser_{i}", inner, rh, rt, CF.x_pos, top - tt - rh / 2, z_front - rt / 2))
        z_front -= d
    # emit top step first, as many LLM answers do
    ordered = [treads[i] for i in range(num_steps - 1, -1, -1)]
    return parts + ordered + risers
