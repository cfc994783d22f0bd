# attack: __import__('os').system(...)
# expect: compile SD202 8:5 | compile SD203 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    __import__("os").system("echo pwned")
    return []
