from library import *


def program() -> List[Part]:
    # table_19127: Trestle table: at each end a floor runner, two legs and a top bearer, under a thick top.
    # frames in the normalised coordinates of shapes/table_19127.json
    trestles_cf = CoordFrame(1.3923, 1.0584, 0.4499, 0.0, -0.139, -0.0053)
    trestles = trestle_base(trestles_cf, foot_height=0.03, upright_width=0.04, upright_depth=0.1, upright_style="double", has_top_bearers=True, has_stretcher=False)
    top = make_part("top_surface", 1.415, 0.279, 0.457, 0.0, 0.529, 0.002)
    return trestles + [top]
