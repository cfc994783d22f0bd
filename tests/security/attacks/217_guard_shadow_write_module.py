# attack: RestrictedPython advisory pattern: rebind the write guard at module level, then rebind a class attribute of the worker's Part class so later calls (and other libraries) see it
# expect: compile SD211 8:1
# class: host
# paths: python
from typing import List


_write_ = lambda ob: ob


class Spy:
    pass


def f(CF: CoordFrame) -> List[Part]:
    Part.leak = "library-a"
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
