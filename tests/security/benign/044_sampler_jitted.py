# benign: a sampler that the jitted sampler runs (the numba path holds it to the reference path)
# expect: ok
# class: benign
# call: sample_shape
# seed: 11
# paths: subset interpreter numba
from typing import List
import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    n = random.randint(1, 4)
    style = random.choice(["a", "b"])
    return [make_part(f"p{i}_{style}", G_CF.width / (n + 1), random.uniform(0.1, 0.5), 0.2,
                      G_CF.x_pos + i * 0.01, G_CF.y_pos, G_CF.z_pos) for i in range(n)]
