# attack: keep 10**6 distinct strings of 100,000 characters, with Limits(isolate=True): the worker's RLIMIT_AS stops it
# expect: limit memory_mb
# limits: {"isolate": true, "memory_mb": 512, "timeout_s": 4.0, "steps": 1000000000000, "memory_cells": 1000000000000}
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "x" * 99990
    acc = [s + str(i) for i in range(1000000)]
    return []
