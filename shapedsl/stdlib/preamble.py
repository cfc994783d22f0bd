"""The default-ops preamble that LLM-written libraries copy (ShapeLib's prompt gives it).

shapedsl skips a copy of it (warning SD207) only when the copy is this text up to whitespace,
comments, doc-strings and annotations; ``make_part`` and ``group_parts`` are compared with
their definitions in prelude.py.  A copy that differs is an error (SD212).
"""


class Part:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos, name=None):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos
        self.name = name


class CoordFrame:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos
