from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs joined by an H stretcher but no aprons: nothing in the library fits, so all parts are explicit.
    parts = []
    parts.append(make_part("top_surface", 1.666, 0.045, 0.836, 0.0, 0.34, 0.0))
    parts.append(make_part("base_stretcher", 1.399, 0.037, 0.037, 0.003, -0.106, -0.018))
    parts.append(make_part("leg", 0.09, 0.68, 0.09, -0.723, -0.023, -0.313))
    parts.append(make_part("base_stretcher", 0.055, 0.055, 0.54, -0.721, -0.106, 0.0))
    parts.append(make_part("leg", 0.09, 0.68, 0.09, -0.723, -0.023, 0.311))
    parts.append(make_part("leg", 0.09, 0.68, 0.09, 0.733, -0.023, -0.313))
    parts.append(make_part("base_stretcher", 0.055, 0.055, 0.54, 0.731, -0.106, 0.0))
    parts.append(make_part("leg", 0.09, 0.68, 0.09, 0.733, -0.023, 0.311))
    return parts
