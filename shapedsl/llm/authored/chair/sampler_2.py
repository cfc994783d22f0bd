import random


def _frames(G_CF: CoordFrame, base_h: float, seat_h: float, back_d: float):
    bottom = G_CF.y_pos - G_CF.height / 2
    back_h = G_CF.height - base_h - seat_h
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    seat_cf = CoordFrame(G_CF.width, seat_h, G_CF.depth, G_CF.x_pos, bottom + base_h + seat_h / 2, G_CF.z_pos)
    back_cf = CoordFrame(G_CF.width, back_h, back_d, G_CF.x_pos, bottom + base_h + seat_h + back_h / 2,
                         G_CF.z_pos - G_CF.depth / 2 + back_d / 2)
    return base_cf, seat_cf, back_cf


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random chair filling G_CF, covering every base, seat support, back and arm style."""
    back_d = random.uniform(0.06, 0.2) * G_CF.depth
    base_h = random.uniform(0.3, 0.55) * G_CF.height
    seat_h = random.uniform(0.04, 0.14) * G_CF.height
    base_cf, seat_cf, back_cf = _frames(G_CF, base_h, seat_h, back_d)
    kind = random.choice(["four_leg", "four_leg", "four_leg", "sled", "pedestal"])
    if kind == "four_leg":
        parts = four_leg_base(base_cf, leg_width=random.uniform(0.04, 0.3), leg_depth=random.uniform(0.04, 0.3),
                              stretcher_style=random.choice(["none", "none", "side", "h", "box"]),
                              stretcher_height=random.uniform(0.1, 0.6),
                              stretcher_thickness=random.uniform(0.02, 0.1))
    elif kind == "sled":
        parts = sled_base(base_cf, runner_height=random.uniform(0.03, 0.3), rail_width=random.uniform(0.03, 0.3),
                          upright_depth=random.uniform(0.03, 0.4),
                          upright_style=random.choice(["front_back", "single"]), has_top_rails=random.random() < 0.5)
    else:
        parts = pedestal_base(base_cf, base_style=random.choice(["star", "star", "disc"]),
                              num_legs=random.randint(3, 6), column_width=random.uniform(0.05, 0.3),
                              leg_height=random.uniform(0.05, 0.3), leg_width=random.uniform(0.03, 0.2),
                              has_mount_plate=random.random() < 0.7)
    parts = parts + seat(seat_cf, surface_thickness=random.uniform(0.2, 0.8),
                         support_style=random.choice(["slab", "side_rails", "apron"]),
                         rail_width=random.uniform(0.03, 0.2))
    back = random.choice(["ladder", "slats", "panel", "panel"])
    if back == "ladder":
        parts = parts + ladder_back(back_cf, num_rungs=random.randint(1, 8), post_width=random.uniform(0.03, 0.25),
                                    rung_height=random.uniform(0.01, 0.15), rung_depth=random.uniform(0.2, 1.0),
                                    bottom_gap=random.uniform(0.0, 0.6))
    elif back == "slats":
        parts = parts + slat_back(back_cf, num_slats=random.randint(1, 9), post_width=random.uniform(0.03, 0.2),
                                  top_rail_height=random.uniform(0.05, 0.3), slat_fill=random.uniform(0.1, 0.9),
                                  has_bottom_rail=random.random() < 0.4)
    else:
        parts = parts + panel_back_with_frame(back_cf, post_width=random.uniform(0.03, 0.3),
                                              panel_height=random.uniform(0.2, 1.0),
                                              panel_depth=random.uniform(0.2, 1.0),
                                              has_top_rail=random.random() < 0.3)
    if random.random() < 0.35:
        front_d = G_CF.depth - back_d
        arm_h = back_cf.height * random.uniform(0.3, 0.5)
        arm_cf = CoordFrame(G_CF.width, arm_h, front_d, G_CF.x_pos, seat_cf.y_pos + seat_h / 2 + arm_h / 2,
                            G_CF.z_pos + G_CF.depth / 2 - front_d / 2)
        parts = parts + armrests(arm_cf, arm_width=random.uniform(0.05, 0.45),
                                 style=random.choice(["solid", "post", "two_post"]),
                                 rest_height=random.uniform(0.05, 0.5), support_depth=random.uniform(0.03, 0.4))
    return parts
