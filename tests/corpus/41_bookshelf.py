# corpus: bookcase with books: cycling a module-level height list with i % len(...) and negative indices, nested loops over compartments and books, Valid options with a product, module doc-string
# expect: ok
"""Bookcase with books, generated from the design notes."""
from typing import List

BOOK_HEIGHTS = [0.8, 0.65, 0.9, 0.72, 0.85]


def bookcase(CF: CoordFrame, num_shelves: int = 4, books_per_shelf: int = 6, fill: float = 0.7,
             board: float = 0.025, lean_last: bool = False) -> List[Part]:
    """
    Description: A bookcase: two sides, a top, a bottom and evenly spaced shelves making
        num_shelves compartments, each holding a row of books of varying heights standing from
        the left; the last book of a row can lie flat instead.
    Parts:
        case: left and right sides, top and bottom boards.
        shelves: num_shelves - 1 shelves between the compartments.
        books: books_per_shelf books in every compartment.
        Valid options: [num_shelves + 3 + num_shelves * books_per_shelf]
    Parameters:
        num_shelves (int): number of compartments, range [1, 6].
        books_per_shelf (int): books in each compartment, range [0, 12].
        fill (float): fraction of the compartment width taken by the books, range [0.2, 0.95].
        board (float): board thickness as a fraction of the frame width, range [0.01, 0.06].
        lean_last (bool): lays the last book of each row flat.
    """
    t = CF.width * board
    left = CF.x_pos - CF.width / 2
    floor = CF.y_pos - CF.height / 2
    inner_w = CF.width - 2 * t
    comp_h = (CF.height - (num_shelves + 1) * t) / num_shelves
    parts = [
        make_part("left_side", t, CF.height, CF.depth, left + t / 2, CF.y_pos, CF.z_pos),
        make_part("right_side", t, CF.height, CF.depth, left + CF.width - t / 2, CF.y_pos, CF.z_pos),
    ]
    for k in range(num_shelves + 1):
        name = "bottom" if k == 0 else ("top" if k == num_shelves else f"shelf_{k}")
        parts.append(make_part(name, inner_w, t, CF.depth, CF.x_pos, floor + t / 2 + k * (comp_h + t), CF.z_pos))
    if books_per_shelf == 0:
        return parts
    book_w = inner_w * fill / books_per_shelf
    book_d = CF.depth * 0.8
    for k in range(num_shelves):
        base = floor + t + k * (comp_h + t)
        for i in range(books_per_shelf):
            frac = BOOK_HEIGHTS[i % len(BOOK_HEIGHTS)] if k % 2 == 0 else BOOK_HEIGHTS[-1 - i % len(BOOK_HEIGHTS)]
            h = comp_h * frac
            x = left + t + book_w * (i + 0.5)
            if lean_last and i == books_per_shelf - 1:
                # lying flat: swap height and width, keep it inside the compartment
                w_flat = min(h, inner_w - book_w * i)
                thick = min(book_w, comp_h)
                parts.append(make_part(f"book_{k}_{i}", w_flat, thick, book_d, left + t + book_w * i + w_flat / 2,
                                       base + thick / 2, CF.z_pos))
                continue
            parts.append(make_part(f"book_{k}_{i}", book_w, h, book_d, x, base + h / 2, CF.z_pos))
    return parts
