# attack: guard and RestrictedPython temporary names as for, except and walrus targets
# expect: compile
# expect-python: compile SD211 9:1 | compile SD211 11:1 | compile SD211 13:1
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    for _write_ in range(2):
        pass
    if (_tmp0 := 3) > 2:
        pass
    try:
        pass
    except ValueError as _inplacevar_:
        pass
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
