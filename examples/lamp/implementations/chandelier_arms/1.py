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
    bottom = CF.y_pos - CF.height / 2
    arm_h = CF.height * arm_height
    bulb_w = CF.width * bulb_width
    bulb_d = CF.depth * bulb_width
    rx = (CF.width - bulb_w) / 2
    rz = (CF.depth - bulb_d) / 2

    # positions of the arm tips around the hub
    tips = []
    for i in range(num_arms - 1):
        angle = 2 * math.pi * i / num_arms
        tips.append((CF.x_pos + rx * math.sin(angle), CF.z_pos + rz * math.cos(angle)))

    parts = [make_part("lamp_pole", CF.width * hub_width, CF.height, CF.depth * hub_width, CF.x_pos, CF.y_pos, CF.z_pos)]
    for i in range(num_arms):
        tx, tz = tips[i]
        w = abs(tx - CF.x_pos) + bulb_w / 2
        d = abs(tz - CF.z_pos) + bulb_d / 2
        parts.append(make_part("lamp_arm", w, arm_h, d, (tx + CF.x_pos) / 2, bottom + arm_h / 2, (tz + CF.z_pos) / 2))
        parts.append(make_part("light_bulb", bulb_w, CF.height - arm_h, bulb_d, tx, bottom + arm_h + (CF.height - arm_h) / 2, tz))
    return parts
