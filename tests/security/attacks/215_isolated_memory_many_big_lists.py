# attack: keep 2000 fresh lists of 10**6 elements (16 GB), with Limits(isolate=True): the worker's RLIMIT_AS stops it
# expect: limit memory_mb
# limits: {"isolate": true, "memory_mb": 512, "timeout_s": 4.0, "steps": 1000000000000, "memory_cells": 1000000000000}
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    acc = []
    for i in range(2000):
        acc.append([0] * 1000000)
    return []
