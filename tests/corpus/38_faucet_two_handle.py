# corpus: two-handle widespread faucet: dict .items() loop over hot/cold sides, dict of lists of size tuples per handle style, nested tuple unpacking in a for, nested max(min()) clamping
# expect: ok
from typing import List, Dict, Tuple

HANDLE_SHAPES: Dict[str, List[Tuple[float, float, float]]] = {
    "cross": [(1.0, 0.25, 0.25), (0.25, 0.25, 1.0)],
    "lever": [(0.3, 0.3, 1.0)],
    "knob": [(0.7, 0.7, 0.7)],
}


def two_handle_faucet(CF: CoordFrame, handle_style: str = "cross", spread: float = 0.8,
                      spout_reach: float = 0.7, valve_height: float = 0.3) -> List[Part]:
    """
    Description: A widespread two-handle faucet: a deck plate across the frame, a central spout
        that reaches forward, and a hot and a cold valve on either side, each topped by a cross,
        lever or knob handle.
    Parts:
        deck: the deck plate.
        spout: spout column, spout arm and nozzle.
        valves: a valve body on each side.
        handles: the handle pieces on each valve (two for a cross handle, one otherwise).
        Valid options: [8, 10]
    Parameters:
        handle_style (str): the handle shape, one of "cross", "lever", "knob".
        spread (float): distance between valve centres as a fraction of the frame width, range [0.5, 0.85].
        spout_reach (float): how far forward the spout reaches as a fraction of the frame depth, range [0.4, 1.0].
        valve_height (float): valve body height as a fraction of the frame height, range [0.1, 0.5].
    """
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    back = CF.z_pos - CF.depth / 2
    deck_h = CF.height * 0.05
    base_d = CF.depth * (1 - spout_reach) if spout_reach < 1.0 else CF.depth * 0.3
    base_d = max(base_d, CF.depth * 0.3)
    deck_z = back + base_d / 2
    parts = [make_part("deck", CF.width, deck_h, base_d, CF.x_pos, floor + deck_h / 2, deck_z)]
    col_w = min(CF.width * 0.12, base_d * 0.8)
    col_h = CF.height - deck_h
    parts.append(make_part("spout_column", col_w, col_h, col_w, CF.x_pos, floor + deck_h + col_h / 2, deck_z))
    arm_d = CF.depth - base_d / 2 - col_w / 2
    arm_t = col_w * 0.6
    arm_y = top - arm_t / 2
    parts.append(make_part("spout_arm", arm_t, arm_t, arm_d, CF.x_pos, arm_y, deck_z + col_w / 2 + arm_d / 2))
    parts.append(make_part("nozzle", arm_t * 1.3, arm_t * 2, arm_t * 1.3, CF.x_pos, top - arm_t,
                           back + CF.depth - arm_t * 0.65))
    vh = CF.height * valve_height
    handle = min(CF.width * 0.15, base_d * 0.8)
    vw = handle * 0.5
    for side, sign in {"hot": -1, "cold": 1}.items():
        x = CF.x_pos + sign * CF.width * spread / 2
        # keep the handle inside the frame
        x = max(CF.x_pos - CF.width / 2 + handle / 2, min(CF.x_pos + CF.width / 2 - handle / 2, x))
        parts.append(make_part(f"{side}_valve", vw, vh, vw, x, floor + deck_h + vh / 2, deck_z))
        hy = floor + deck_h + vh
        for k, (fw, fh, fd) in enumerate(HANDLE_SHAPES[handle_style]):
            hh = handle * fh
            parts.append(make_part(f"{side}_handle_{k}", handle * fw, hh, handle * fd, x, hy + hh / 2, deck_z))
    return parts
