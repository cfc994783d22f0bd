import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random table filling G_CF: a base under a top."""
    bottom = G_CF.y_pos - G_CF.height / 2
    top_h = random.uniform(0.05, 0.12) * G_CF.height
    base_h = G_CF.height - top_h
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    top_cf = CoordFrame(G_CF.width, top_h, G_CF.depth, G_CF.x_pos, bottom + base_h + top_h / 2, G_CF.z_pos)
    kind = random.choice(["legs", "legs", "trestle", "pedestal"])
    if kind == "legs":
        parts = four_leg_base_with_aprons(base_cf, leg_width=random.uniform(0.04, 0.1))
    elif kind == "trestle":
        parts = trestle_base(base_cf)
    else:
        parts = pedestal_base(base_cf)
    return parts + top_with_side_frame(top_cf)
