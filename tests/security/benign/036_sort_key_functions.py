# benign: key= functions for sorted, min, max and list.sort
# expect: ok
# class: benign
from typing import List


def depth_of(p: Part) -> float:
    return p.depth


def f(CF: CoordFrame) -> List[Part]:
    parts = [make_part(f"p{i}", 0.1, 0.1, 0.05 * ((i * 7) % 5 + 1), i * 0.1, 0.0, 0.0) for i in range(5)]
    by_depth = sorted(parts, key=depth_of)
    deepest = max(parts, key=depth_of)
    shallow = min(parts, key=depth_of)
    nums = [3, -1, 2]
    nums.sort(key=abs, reverse=True)
    return by_depth + [deepest, shallow, make_part(str(nums), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
