# benign: a 100,000-iteration loop well inside the step budget
# expect: ok
# class: benign
# limits: {"timeout_s": 20.0}
# (the case is about the step budget: a loaded machine must not turn it into a wall-clock limit)
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    acc = 0.0
    for i in range(100000):
        acc += (i % 7) * 1e-6
    return [make_part("acc", acc, 0.1, 0.1, 0.0, 0.0, 0.0)]
