# benign: isinstance checks and the whitelisted str, list and dict methods
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame, name: str = "  Leg_Front  ") -> List[Part]:
    n = name.strip().lower().replace("_", "-")
    words = "a,b,,c".split(",")
    ok = [isinstance(CF, CoordFrame), isinstance(1, (int, float)), isinstance("s", str), isinstance([], list)]
    flags = [n.startswith("leg"), n.endswith("front"), name.upper().lstrip().rstrip()]
    xs = [3, 1, 2]
    xs.insert(0, 9)
    xs.extend([7, 7])
    popped = xs.pop()
    idx = xs.index(1)
    cnt = xs.count(7)
    d = {"a": 1}
    got = [d.get("a"), d.get("z", 0), list(d.keys()), list(d.values()), list(d.items())]
    return [make_part("-".join(words) + n + str(ok) + str(flags) + str([xs, popped, idx, cnt]) + str(got),
                      0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
