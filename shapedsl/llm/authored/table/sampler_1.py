import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random table filling G_CF: a base under a top, sometimes with drawers."""
    bottom = G_CF.y_pos - G_CF.height / 2
    top_h = random.uniform(0.05, 0.15) * G_CF.height
    base_h = G_CF.height - top_h
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    top_cf = CoordFrame(G_CF.width, top_h, G_CF.depth, G_CF.x_pos, bottom + base_h + top_h / 2, G_CF.z_pos)
    kind = random.choice(["legs", "legs", "trestle", "pedestal", "shelf"])
    if kind == "legs":
        parts = four_leg_base_with_aprons(base_cf, leg_width=random.uniform(0.03, 0.15),
                                          stretcher_style=random.choice(["none", "box", "h"]))
    elif kind == "trestle":
        parts = trestle_base(base_cf, upright_style=random.choice(["single", "double"]),
                             has_stretcher=random.random() < 0.5)
    elif kind == "pedestal":
        parts = pedestal_base(base_cf, foot_style=random.choice(["slab", "cross"]))
    else:
        parts = shelf_base(base_cf, num_shelves=random.randint(1, 2))
    parts = parts + top_with_side_frame(top_cf, frame_style=random.choice(["all_sides", "long_sides"]))
    if random.random() < 0.25:
        apron_h = base_h * 0.15
        apron_cf = CoordFrame(G_CF.width * 0.9, apron_h, G_CF.depth * 0.9, G_CF.x_pos,
                              bottom + base_h - apron_h / 2, G_CF.z_pos)
        parts = parts + drawer_apron(apron_cf, num_drawers=random.randint(1, 2))
    return parts
