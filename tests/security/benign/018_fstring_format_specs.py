# benign: f-strings with many simple format specs, up to the width limit
# expect: ok
# class: benign
from typing import List
import math


def f(CF: CoordFrame, n: int = 42) -> List[Part]:
    x = CF.width * math.pi
    s = "seat"
    labels = [
        f"{x:08.3f}", f"{n:>12}", f"{n * 1000000:,}", f"{x:e}", f"{s!r}", f"{{literal}}",
        f"{n:#x}", f"{x / 10:+.2%}", f"{s:^20}", f"{n:_>10}", f"{x:.0f}", f"{n:+d}", f"{-x:g}",
        f"{'a' if n > 3 else 'b'}", f"{[n, x]!s}", f"{s!a}", f"{x:10.4}",
    ]
    big = f"{n:>100000}"
    joined = "|".join(labels)
    return [make_part(joined, 0.1, len(big) / 1000000, 0.1, 0.0, 0.0, 0.0)]
