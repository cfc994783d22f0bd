from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen faucet; the outlet is modelled as its own box.
    deck = base_plate(group_parts(parts_in_shape, [0, 1, 2]), num_mounts=2, plate_height=0.45, mount_width=0.55, mount_depth=0.65)
    spout_parts = spout(group_parts(parts_in_shape, [3, 4]), tube_depth=0.14, run_height=0.1, outlet_height=0.3, has_outlet=False)
    outlet = make_part("spout", 0.141, 0.422, 0.141, -0.187, 0.398, 0.539)
    lever = single_lever(group_parts(parts_in_shape, [6, 7]), lever_length=0.55, lever_height=0.25, lever_width=0.5, direction="back")
    return deck + spout_parts + [outlet] + lever
