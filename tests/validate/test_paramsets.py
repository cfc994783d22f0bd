"""Expanded parameter sets: greedy float merging, enums and bools, int ranges, the cap."""
import shapedsl
from shapedsl.validate.paramsets import expand, merge_floats

LIB = '''
from typing import List

def f(CF: CoordFrame, w: float = 0.1, n: int = 3, flag: bool = False, style: str = "a") -> List[Part]:
    """
    Description: d
    Parts:
        p
        Valid options: [2]
    Parameters:
        w (float): width, range [0.0, 1.0]
        n (int): count, range [2, 5]
        flag (bool): a flag
        style (str): one of "a", "b", "c"
    """
    return [Part(1, 1, 1, 0, 0, 0), Part(1, 1, 1, 0, 0, 0)]
'''


def info():
    return shapedsl.compile_library(LIB).functions["f"]


def test_merge_floats_is_greedy_with_minimum_gap():
    assert merge_floats([0.1, 0.11, 0.12, 0.13, 0.2], 0.025) == [0.1, 0.13, 0.2]
    assert merge_floats([0.3, 0.3, 0.3], 0.025) == [0.3]


def test_product_of_candidates_with_proposed_first():
    proposed = [{"w": 0.2, "n": 4, "flag": True, "style": "b"}, {"w": 0.21, "n": 3, "flag": False, "style": "a"}]
    sets = expand(info(), proposed, gap=0.025, max_sets=10_000)
    assert sets[:2] == proposed
    # w: {0.2} (0.21 merged), n: 2..5, flag: 2, style: 3
    assert len(sets) == 1 * 4 * 2 * 3 + 1      # the product, plus the unmerged proposal 0.21
    assert len({tuple(sorted(s.items())) for s in sets}) == len(sets)


def test_cap_subsamples_deterministically():
    proposed = [{"w": 0.1 * i, "n": 3, "flag": False, "style": "a"} for i in range(10)]
    a = expand(info(), proposed, max_sets=20, seed=1)
    b = expand(info(), proposed, max_sets=20, seed=1)
    assert a == b and len(a) == 20 and a[:10] == proposed
