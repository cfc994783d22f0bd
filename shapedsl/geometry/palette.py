"""The colours of parts, shared by renders and mesh exports.

A part's colour key is the library function that produced it (``by="function"``, the part's
``origin``) or its label (``by="label"``).  Parts without a key (a bare ``make_part`` in a
program, or an unlabelled part) are grey.  Each key is hashed (CRC-32, stable across runs and
machines) to one of 20 distinguishable colours; when two keys of the same picture hash to the
same colour, the later key in sorted order takes the next free colour, so every key of one
picture (both panels of a comparison, all cells of a seed sheet, all nodes of an export) has
its own colour, and a key keeps its colour across pictures unless it collides.
"""
from __future__ import annotations

import zlib
from typing import Any, Iterable, Optional, Sequence

RGB = tuple[int, int, int]

#: Grey for parts without a key (origin None, label None).
GREY: RGB = (160, 160, 160)

#: Twenty distinguishable colours (Tableau-20-like, greys left out, reordered).
COLOURS: tuple[RGB, ...] = (
    (31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
    (140, 86, 75), (227, 119, 194), (188, 189, 34), (23, 190, 207), (174, 199, 232),
    (255, 187, 120), (152, 223, 138), (255, 152, 150), (197, 176, 213), (196, 156, 148),
    (247, 182, 210), (219, 219, 141), (158, 218, 229), (57, 59, 121), (99, 121, 57),
)

BY_CHOICES = ("function", "label")


def colour_key(part: Any, by: str = "function") -> Optional[str]:
    """The key that picks a part's colour: its origin (producing function) or its label."""
    if by == "function":
        return getattr(part, "origin", None)
    if by == "label":
        return getattr(part, "name", None)
    raise ValueError(f"by must be one of {BY_CHOICES}, got {by!r}")


def palette_for(keys: Iterable[Optional[str]]) -> dict[Optional[str], RGB]:
    """A colour for every key (None is grey); distinct for distinct keys up to 20 keys."""
    out: dict[Optional[str], RGB] = {}
    used: set[int] = set()
    for key in sorted({k for k in keys if k is not None}):
        slot = zlib.crc32(key.encode("utf-8")) % len(COLOURS)
        if len(used) < len(COLOURS):
            while slot in used:
                slot = (slot + 1) % len(COLOURS)
        used.add(slot)
        out[key] = COLOURS[slot]
    out[None] = GREY
    return out


def part_colours(parts: Sequence[Any], by: str = "function",
                 palette: Optional[dict[Optional[str], RGB]] = None) -> list[RGB]:
    """One colour per part (``palette`` defaults to :func:`palette_for` of these parts' keys)."""
    keys = [colour_key(p, by) for p in parts]
    palette = palette if palette is not None else palette_for(keys)
    return [palette.get(k, GREY) for k in keys]
