from typing import List


def plinth(CF: CoordFrame, panels: str = "front_back", thickness: float = 0.05,
           front_setback: float = 0.05) -> List[Part]:
    """
    Description: The plinth (kick base) under a cabinet: two side boards at the left and right sides of the frame joined by a recessed front board and/or a back board, all as tall as the frame.
    Parts:
        sides: two boards along z flush with the left and right sides of the frame, as deep as the frame.
        front_back: boards along x between the sides: a front board set back from the front edge, a back board flush with the rear, or both ("front_back").
        Valid options: [4 if panels == "front_back" else 3]
    Parameters:
        panels (str): which boards join the sides, one of "front", "back", "front_back".
        thickness (float): board thickness as a fraction of the frame width (sides) or depth (front and back boards), range [0.01, 0.15].
        front_setback (float): distance of the front board behind the front edge of the frame as a fraction of the frame depth, range [0.0, 0.3].
    """
    if panels not in ["front", "back", "front_back"]:
        raise ValueError(f"unknown panels option {panels}")
    side_t = CF.width * thickness
    board_t = CF.depth * thickness
    boards = [make_part("base_panel", side_t, CF.height, CF.depth, CF.x_pos + s * (CF.width - side_t) / 2, CF.y_pos, CF.z_pos)
              for s in [-1, 1]]
    z_front = CF.z_pos + (CF.depth - board_t) / 2 - CF.depth * front_setback
    z_back = CF.z_pos - (CF.depth - board_t) / 2
    wanted = {"front": [z_front], "back": [z_back], "front_back": [z_front, z_back]}[panels]
    for z in wanted:
        boards.append(make_part("base_panel", CF.width - 2 * side_t, CF.height, board_t, CF.x_pos, CF.y_pos, z))
    return boards
