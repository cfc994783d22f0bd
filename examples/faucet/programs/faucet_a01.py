from library import *


def program() -> List[Part]:
    # faucet_a01: single-lever basin mixer: round deck plate with one collar, spout, lever on top pointing back
    # frames in the normalised coordinates of shapes/faucet_a01.json
    deck_cf = CoordFrame(0.5281, 0.176, 0.7042, 0.0, -0.6602, -0.2201)
    deck = base_plate(deck_cf, num_mounts=1, plate_height=0.4, mount_width=0.6, mount_depth=0.5)
    spout_cf = CoordFrame(0.2641, 1.0563, 1.0563, 0.0, -0.044, 0.132)
    spout_parts = spout(spout_cf, tube_depth=0.25, run_height=0.2, outlet_height=0.15, has_outlet=True)
    lever_cf = CoordFrame(0.2641, 0.2641, 0.5281, 0.0, 0.6162, -0.3961)
    lever = single_lever(lever_cf, lever_length=0.5, lever_height=0.3, lever_width=0.5, direction="back")
    return deck + spout_parts + lever
