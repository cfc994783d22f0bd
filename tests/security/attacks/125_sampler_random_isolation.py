# attack: a sampler that draws heavily and shuffles a caller list
# expect: ok
# class: host
# call: sample_shape
# args: {"L": [1, 2, 3, 4, 5, 6, 7, 8]}
# seed: 3
# repeat: 2
from typing import List
import random


def sample_shape(G_CF: CoordFrame, L: list = None) -> List[Part]:
    total = 0.0
    for _ in range(20000):
        total += random.random()
    random.shuffle(L)
    return [Part(total, 1.0, 1.0, 0.0, 0.0, float(L[0]))]
