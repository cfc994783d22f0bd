from library import *


def program() -> List[Part]:
    # faucet_a07: wall-mounted faucet: plate with two inlet supports, knob handles on them, spout from the wall
    # frames in the normalised coordinates of shapes/faucet_a07.json
    mount_cf = CoordFrame(1.4907, 0.5963, 0.4472, 0.0, 0.0, -0.3727)
    mount = wall_mount(mount_cf, num_supports=2, plate_depth=0.1667, support_size=0.3)
    handles_cf = CoordFrame(1.0435, 0.2236, 0.1863, 0.0, 0.0, -0.0559)
    handles = handle_pair(handles_cf, handle_width=0.2857, handle_style="knob", stem_height=0.5)
    spout_cf = CoordFrame(0.1789, 0.2981, 1.118, 0.0, -0.0745, 0.0373)
    spout_parts = spout(spout_cf, tube_depth=0.15, run_height=0.4, outlet_height=0.3, has_outlet=True)
    return mount + handles + spout_parts
