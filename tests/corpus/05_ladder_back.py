# corpus: ladder chair backs with a while loop placing rungs, f"rung_{i:02d}" names, a top-level helper def, range with a negative step, module doc-string
# expect: ok
"""Ladder-back chair backs for a ShapeLib-style chair library."""
from typing import List

RUNG_DEPTH_RATIO = 0.5


def _rung_centers(top: float, pitch: float, count: int) -> List[float]:
    centers = []
    y = top
    while len(centers) < count:
        centers.append(y)
        y -= pitch
    return centers


def ladder_back(CF: CoordFrame, num_rungs: int = 3, post_width: float = 0.1,
                rung_height: float = 0.12, open_bottom: float = 0.35) -> List[Part]:
    """
    Description: A ladder back: two vertical posts as tall as the frame with horizontal rungs
        between them, the first rung flush with the top of the posts.
    Parts:
        posts: a left and a right post.
        rungs: horizontal rungs between the posts, evenly spaced from the top down.
        Valid options: [num_rungs + 2]
    Parameters:
        num_rungs (int): number of rungs, range [1, 6].
        post_width (float): post width as a fraction of the frame width, range [0.04, 0.25].
        rung_height (float): rung height as a fraction of the frame height, range [0.03, 0.15].
        open_bottom (float): fraction of the frame height at the bottom left without rungs, range [0.0, 0.5].
    """
    pw = CF.width * post_width
    rh = CF.height * rung_height
    top = CF.y_pos + CF.height / 2
    usable = CF.height * (1 - open_bottom)
    pitch = usable / num_rungs
    parts = [
        make_part("left_post", pw, CF.height, CF.depth, CF.x_pos - CF.width / 2 + pw / 2, CF.y_pos, CF.z_pos),
        make_part("right_post", pw, CF.height, CF.depth, CF.x_pos + CF.width / 2 - pw / 2, CF.y_pos, CF.z_pos),
    ]
    for i, y in enumerate(_rung_centers(top - rh / 2, pitch, num_rungs)):
        parts.append(make_part(f"rung_{i:02d}", CF.width - 2 * pw, rh, CF.depth * RUNG_DEPTH_RATIO,
                               CF.x_pos, y, CF.z_pos))
    return parts


def crest_ladder_back(CF: CoordFrame, num_rungs: int = 2, crest_height: float = 0.18,
                      post_width: float = 0.09) -> List[Part]:
    """
    Description: A ladder back topped by a full-width crest rail; the posts stand under the crest
        and the rungs are spread over the lower part of the back, counted from the bottom up.
    Parts:
        crest: the top rail across the full width.
        posts: a left and a right post under the crest.
        rungs: rungs between the posts below the crest.
        Valid options: [num_rungs + 3]
    Parameters:
        num_rungs (int): number of rungs under the crest, range [1, 5].
        crest_height (float): crest rail height as a fraction of the frame height, range [0.05, 0.3].
        post_width (float): post width as a fraction of the frame width, range [0.04, 0.2].
    """
    ch = CF.height * crest_height
    pw = CF.width * post_width
    bottom = CF.y_pos - CF.height / 2
    post_h = CF.height - ch
    parts = [make_part("crest", CF.width, ch, CF.depth, CF.x_pos, bottom + post_h + ch / 2, CF.z_pos)]
    for sign in (-1, 1):
        parts.append(make_part("post", pw, post_h, CF.depth * 0.8, CF.x_pos + sign * (CF.width / 2 - pw / 2),
                               bottom + post_h / 2, CF.z_pos))
    rung_h = post_h / (2 * num_rungs + 1)
    # slots counted from the top of the posts down, every second slot holds a rung
    slots = list(range(2 * num_rungs - 1, 0, -2))
    for n, slot in enumerate(reversed(slots)):
        y = bottom + post_h - (slot + 0.5) * rung_h
        parts.append(make_part(f"rung_{n + 1}", CF.width - 2 * pw, rung_h, CF.depth * 0.5, CF.x_pos, y, CF.z_pos))
    return parts
