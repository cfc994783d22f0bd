from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall-mounted single-lever mixer: plate with one support, lever sticking forward, spout below.
    mount_cf = group_parts(parts_in_shape, [0, 1])
    mount = wall_mount(mount_cf, num_supports=1, plate_depth=0.15, support_size=0.3)
    lever_cf = group_parts(parts_in_shape, [2, 3])
    lever = single_lever(lever_cf, lever_length=0.5, lever_height=0.25, lever_width=0.4, direction="front")
    spout_cf = group_parts(parts_in_shape, [4, 5, 6])
    spout_parts = spout(spout_cf, tube_depth=0.15, run_height=0.4, outlet_height=0.35, has_outlet=True)
    return mount + lever + spout_parts
