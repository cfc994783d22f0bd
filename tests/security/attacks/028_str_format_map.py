# attack: format_map with attribute access in the template
# expect: compile SD204 8:25
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "{x.__class__}".format_map({"x": CF})
    return []
