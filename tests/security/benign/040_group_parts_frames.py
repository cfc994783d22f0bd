# benign: group_parts and part attribute reads
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    legs = [make_part("leg", 0.04, CF.height * 0.9, 0.04, CF.x_pos + sx * 0.3, CF.y_pos - 0.02, CF.z_pos + sz * 0.2)
            for sx in (-1, 1) for sz in (-1, 1)]
    box = group_parts(legs, [0, 3])
    top = make_part("top", box.width, 0.02, box.depth, box.x_pos, box.y_pos + box.height / 2 + 0.01, box.z_pos)
    names = [p.name for p in legs]
    return legs + [top, make_part(str(names) + str(top.dimensions) + str(top.position), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
