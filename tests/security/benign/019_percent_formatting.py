# benign: %-formatting with literal widths and precisions
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = "%5.2f|%-8s|%d%%|%x|%r|%+.3e" % (CF.width, "leg", 50, 255, "s", CF.depth)
    b = "%s-%s" % ("x", 3)
    c = "%(name)s=%(v).1f" % {"name": "w", "v": CF.height}
    return [make_part(a + b + c, 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
