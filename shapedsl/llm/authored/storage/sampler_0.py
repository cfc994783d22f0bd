import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random storage unit filling G_CF: a carcass on a plinth."""
    bottom = G_CF.y_pos - G_CF.height / 2
    plinth_h = random.uniform(0.04, 0.1) * G_CF.height
    body_h = G_CF.height - plinth_h
    plinth_cf = CoordFrame(G_CF.width, plinth_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h / 2, G_CF.z_pos)
    body_cf = CoordFrame(G_CF.width, body_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h + body_h / 2, G_CF.z_pos)
    if random.random() < 0.5:
        parts = shelves(body_cf, num_shelves=random.randint(2, 4))
    else:
        parts = box_frame(body_cf)
    return parts + plinth(plinth_cf)
