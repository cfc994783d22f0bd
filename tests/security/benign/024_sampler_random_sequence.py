# benign: a sampler whose draws must equal CPython's after random.seed(7)
# expect: ok
# class: benign
# call: sample_shape
# seed: 7
from typing import List
import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    w = random.uniform(0.1, 0.5)
    n = random.randint(2, 5)
    style = random.choice(["a", "b", "c"])
    order = [1, 2, 3, 4, 5]
    random.shuffle(order)
    pick = random.sample(order, 2)
    g = random.gauss(0.0, 0.01)
    r = random.random()
    rr = random.randrange(0, 100, 5)
    ch = random.choices(["x", "y"], weights=[0.2, 0.8], k=3)
    tri = random.triangular(0.0, 1.0, 0.3)
    label = f"{style}{order}{pick}{ch}{rr}"
    return [make_part(label, w, 0.1 + abs(g), 0.1 + r / 10, float(n), tri, 0.0)]
