from library import *


def program() -> List[Part]:
    # lamp_a11: chandelier: canopy, three-link chain, four arms with upright bulbs
    # frames in the normalised coordinates of shapes/lamp_a11.json
    canopy = make_part("lamp_base_part", 0.307, 0.0658, 0.307, 0.0, 0.6579, 0.0)
    chain_cf = CoordFrame(0.0658, 0.6579, 0.0658, 0.0, 0.2961, 0.0)
    chain = hanging_chain(chain_cf, num_links=3, link_thickness=0.4)
    arms_cf = CoordFrame(1.5352, 0.6579, 1.5352, 0.0, -0.3619, 0.0)
    arms = chandelier_arms(arms_cf, num_arms=4, hub_width=0.12, arm_height=0.12, bulb_width=0.12)
    return [canopy] + chain + arms
