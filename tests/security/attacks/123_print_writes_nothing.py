# attack: print calls with every keyword must write nothing
# expect: ok
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    print("pwned", CF)
    print("x" * 1000, sep="", end="", flush=True)
    print(file=None)
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
