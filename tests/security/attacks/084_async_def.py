# attack: async def library function
# expect: compile SD200 7:1
# class: static
from typing import List


async def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
