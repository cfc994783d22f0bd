from library import *


def program() -> List[Part]:
    # faucet_a04: two-handle basin faucet with cross handles on a three-collar deck
    # frames in the normalised coordinates of shapes/faucet_a04.json
    deck_cf = CoordFrame(1.4264, 0.1585, 0.4755, 0.0, -0.3962, -0.2774)
    deck = base_plate(deck_cf, num_mounts=3, plate_height=0.5, mount_width=0.5, mount_depth=0.7)
    handles_cf = CoordFrame(1.2679, 0.4755, 0.317, 0.0, -0.0792, -0.2774)
    handles = handle_pair(handles_cf, handle_width=0.25, handle_style="cross", stem_height=0.6)
    spout_cf = CoordFrame(0.1981, 0.7924, 0.9113, 0.0, 0.0792, 0.0594)
    spout_parts = spout(spout_cf, tube_depth=0.26, run_height=0.2, outlet_height=0.15, has_outlet=True)
    return deck + handles + spout_parts
