from library import *


def program() -> List[Part]:
    # storage_46420: Two-door cabinet: an open box with one shelf, a pair of doors with the centre stile as mullion, face-frame bars and back rails.
    # frames in the normalised coordinates of shapes/storage_46420.json
    bookcase_cf = CoordFrame(1.3719, 1.0126, 1.0126, 0.0, 0.0, -0.0164)
    bookcase = shelves(bookcase_cf, num_shelves=1, panel_thickness=0.03, shelf_depth=0.96, has_back=False)
    door_parts_cf = CoordFrame(1.3719, 0.9917, 0.0655, 0.0, 0.0097, 0.4899)
    door_parts = doors(door_parts_cf, num_doors=2, gap=0.045, split="vertical", has_mullions=True)
    others = [
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, -0.443, -0.512),
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, 0.443, -0.512),
        make_part("frame_bar", 1.266, 0.063, 0.032, 0.0, 0.475, 0.475),
        make_part("frame_bar", 0.063, 1.013, 0.032, -0.664, 0.0, 0.475),
        make_part("frame_bar", 0.063, 1.013, 0.032, 0.664, 0.0, 0.475),
    ]
    return bookcase + door_parts + others
