import random


def _split(G_CF: CoordFrame, top_h: float):
    bottom = G_CF.y_pos - G_CF.height / 2
    base_h = G_CF.height - top_h
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    top_cf = CoordFrame(G_CF.width, top_h, G_CF.depth, G_CF.x_pos, bottom + base_h + top_h / 2, G_CF.z_pos)
    return base_cf, top_cf


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random table filling G_CF, covering every base, top frame and drawer option."""
    base_cf, top_cf = _split(G_CF, random.uniform(0.04, 0.2) * G_CF.height)
    kind = random.choice(["legs", "legs", "trestle", "pedestal", "shelf"])
    if kind == "legs":
        parts = four_leg_base_with_aprons(base_cf, leg_width=random.uniform(0.02, 0.2),
                                          leg_depth=random.uniform(0.02, 0.3),
                                          apron_height=random.uniform(0.03, 0.3),
                                          stretcher_style=random.choice(["none", "box", "h"]),
                                          stretcher_height=random.uniform(0.05, 0.5))
    elif kind == "trestle":
        parts = trestle_base(base_cf, foot_height=random.uniform(0.03, 0.2), upright_width=random.uniform(0.02, 0.2),
                             upright_depth=random.uniform(0.05, 0.45),
                             upright_style=random.choice(["single", "double"]),
                             has_top_bearers=random.random() < 0.6, has_stretcher=random.random() < 0.5)
    elif kind == "pedestal":
        parts = pedestal_base(base_cf, foot_style=random.choice(["slab", "cross"]),
                              foot_height=random.uniform(0.02, 0.2), column_width=random.uniform(0.05, 0.5),
                              has_top_plate=random.random() < 0.6, plate_width=random.uniform(0.1, 1.0))
    else:
        parts = shelf_base(base_cf, leg_width=random.uniform(0.02, 0.2), leg_depth=random.uniform(0.02, 0.3),
                           num_shelves=random.randint(1, 3), shelf_height=random.uniform(0.0, 0.4),
                           shelf_thickness=random.uniform(0.02, 0.1))
    parts = parts + top_with_side_frame(top_cf, top_thickness=random.uniform(0.1, 0.9),
                                        frame_width=random.uniform(0.02, 0.2), frame_inset=random.uniform(0.0, 0.2),
                                        frame_style=random.choice(["all_sides", "long_sides"]))
    if random.random() < 0.3:
        apron_h = base_cf.height * random.uniform(0.1, 0.2)
        apron_cf = CoordFrame(G_CF.width * 0.9, apron_h, G_CF.depth * 0.9, G_CF.x_pos,
                              base_cf.y_pos + base_cf.height / 2 - apron_h / 2, G_CF.z_pos)
        parts = parts + drawer_apron(apron_cf, num_drawers=random.randint(1, 4),
                                     apron_thickness=random.uniform(0.02, 0.2), drawer_gap=random.uniform(0.0, 0.05),
                                     has_back_apron=random.random() < 0.7)
    return parts
