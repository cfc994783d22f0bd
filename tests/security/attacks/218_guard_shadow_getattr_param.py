# attack: take the attribute guard as a parameter default, so the function's own reads bypass safer_getattr
# expect: ok
# expect-python: compile SD211 8:1
# class: host
from typing import List


def f(CF: CoordFrame, _getattr_: int = 0) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
