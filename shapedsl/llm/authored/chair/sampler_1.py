import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random chair filling G_CF: a base, a seat, a back and sometimes armrests."""
    bottom = G_CF.y_pos - G_CF.height / 2
    back_d = random.uniform(0.08, 0.18) * G_CF.depth
    base_h = random.uniform(0.35, 0.5) * G_CF.height
    seat_h = random.uniform(0.05, 0.12) * G_CF.height
    back_h = G_CF.height - base_h - seat_h
    front_d = G_CF.depth - back_d
    seat_z = G_CF.z_pos + G_CF.depth / 2 - front_d / 2
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    seat_cf = CoordFrame(G_CF.width, seat_h, G_CF.depth, G_CF.x_pos, bottom + base_h + seat_h / 2, G_CF.z_pos)
    back_cf = CoordFrame(G_CF.width, back_h, back_d, G_CF.x_pos, bottom + base_h + seat_h + back_h / 2,
                         G_CF.z_pos - G_CF.depth / 2 + back_d / 2)
    kind = random.choice(["four_leg", "four_leg", "four_leg", "sled", "pedestal"])
    if kind == "four_leg":
        parts = four_leg_base(base_cf, leg_width=random.uniform(0.05, 0.2), leg_depth=random.uniform(0.05, 0.2),
                              stretcher_style=random.choice(["none", "none", "side", "h", "box"]),
                              stretcher_height=random.uniform(0.15, 0.5))
    elif kind == "sled":
        parts = sled_base(base_cf, runner_height=random.uniform(0.05, 0.2), rail_width=random.uniform(0.05, 0.2),
                          upright_style=random.choice(["front_back", "single"]), has_top_rails=random.random() < 0.5)
    else:
        parts = pedestal_base(base_cf, base_style=random.choice(["star", "star", "disc"]),
                              num_legs=random.randint(3, 6), has_mount_plate=random.random() < 0.7)
    parts = parts + seat(seat_cf, surface_thickness=random.uniform(0.3, 0.7),
                         support_style=random.choice(["slab", "side_rails", "apron"]))
    back = random.choice(["ladder", "slats", "panel", "panel"])
    if back == "ladder":
        parts = parts + ladder_back(back_cf, num_rungs=random.randint(1, 6), post_width=random.uniform(0.06, 0.15))
    elif back == "slats":
        parts = parts + slat_back(back_cf, num_slats=random.randint(2, 7), has_bottom_rail=random.random() < 0.4)
    else:
        parts = parts + panel_back_with_frame(back_cf, panel_height=random.uniform(0.4, 0.9),
                                              has_top_rail=random.random() < 0.3)
    if random.random() < 0.3:
        arm_cf = CoordFrame(G_CF.width, back_h * 0.4, front_d, G_CF.x_pos,
                            bottom + base_h + seat_h + back_h * 0.2, seat_z)
        parts = parts + armrests(arm_cf, style=random.choice(["post", "two_post"]))
    return parts
