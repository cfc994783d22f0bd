def sample_shape(G_CF: CoordFrame) -> List[Part]:
    base_h = random.uniform(0.3, 0.5) * G_CF.height
    head_d = random.uniform(0.04, 0.08) * G_CF.depth
    bottom = G_CF.y_pos - G_CF.height / 2
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth - head_d, G_CF.x_pos, bottom + base_h / 2,
                         G_CF.z_pos + head_d / 2)
    head_cf = CoordFrame(G_CF.width, G_CF.height, head_d, G_CF.x_pos, G_CF.y_pos,
                         G_CF.z_pos - G_CF.depth / 2 + head_d / 2)
    parts = bed_base(base_cf, num_legs=random.choice([4, 6, 8]), frame_height=random.uniform(0.2, 0.7))
    return parts + headboard(head_cf, style=random.choice(["panel", "slats"]), num_slats=random.randint(2, 8))
