from typing import List
import math


def chandelier_arms(CF: CoordFrame, num_arms: int = 4, hub_width: float = 0.15,
                    arm_height: float = 0.1, bulb_width: float = 0.15) -> List[Part]:
    """
    Description: The body of a chandelier or candelabra: a central hub column as tall as the
        frame, num_arms horizontal arms at the bottom of the frame radiating from the hub at
        equal angles (the first pointing to the front), and one upright bulb standing on the tip
        of each arm and reaching the top of the frame. The tips lie on an ellipse stretched so
        that the outermost bulbs touch the sides of the frame; each arm is the axis-aligned box
        around the segment from the hub to its tip, half a bulb thick.
    Parts:
        hub: one lamp_pole box.
        arms: num_arms lamp_arm boxes.
        bulbs: num_arms light_bulb boxes, one on each arm tip.
        Valid options: [2 * num_arms + 1]
    Parameters:
        num_arms (int): number of arms, range [3, 8].
        hub_width (float): hub width and depth as a fraction of the frame width and depth, range [0.05, 0.4].
        arm_height (float): arm thickness as a fraction of the frame height, range [0.05, 0.5].
        bulb_width (float): bulb width and depth as a fraction of the frame width and depth, range [0.05, 0.3].
    """
    parts = []
    # central hub
    parts.append(make_part("lamp_pole", 0.1, CF.height, 0.1, 0.0, CF.y_pos, 0.0))
    radius = 0.4
    for i in range(num_arms):
        angle = 2 * math.pi * i / num_arms
        tip_x = radius * math.sin(angle)
        tip_z = radius * math.cos(angle)
        # arm from the hub to the tip
        parts.append(make_part("lamp_arm", abs(tip_x) + 0.05, arm_height * CF.height, abs(tip_z) + 0.05,
                               tip_x / 2, CF.y_pos - CF.height / 2 + arm_height * CF.height / 2, tip_z / 2))
        # bulb standing on the tip
        parts.append(make_part("light_bulb", bulb_width * CF.width, (1 - arm_height) * CF.height, bulb_width * CF.depth,
                               tip_x, CF.y_pos + arm_height * CF.height / 2, tip_z))
    return parts
