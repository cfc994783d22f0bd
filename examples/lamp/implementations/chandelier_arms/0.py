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
    x_min = CF.x_pos - CF.width / 2
    z_min = CF.z_pos - CF.depth / 2
    y_min = CF.y_pos - CF.height / 2
    bw = CF.width * bulb_width
    bd = CF.depth * bulb_width
    ah = CF.height * arm_height

    # unit directions of the arms, arm 0 towards the front (+z)
    angles = [2 * math.pi * i / num_arms for i in range(num_arms)]
    dx = [math.sin(a) for a in angles]
    dz = [math.cos(a) for a in angles]
    # stretch the directions so the outer bulbs touch the frame on every side
    sx = (CF.width - bw) / (max(dx) - min(dx))
    sz = (CF.depth - bd) / (max(dz) - min(dz))
    hub_x = x_min + bw / 2 - min(dx) * sx
    hub_z = z_min + bd / 2 - min(dz) * sz

    hub = make_part("lamp_pole", CF.width * hub_width, CF.height, CF.depth * hub_width, hub_x, CF.y_pos, hub_z)
    arms = []
    bulbs = []
    for i in range(num_arms):
        tx = hub_x + dx[i] * sx
        tz = hub_z + dz[i] * sz
        arm_w = abs(tx - hub_x) + bw / 2
        arm_d = abs(tz - hub_z) + bd / 2
        arms.append(make_part("lamp_arm", arm_w, ah, arm_d, (tx + hub_x) / 2, y_min + ah / 2, (tz + hub_z) / 2))
        bulbs.append(make_part("light_bulb", bw, CF.height - ah, bd, tx, y_min + ah + (CF.height - ah) / 2, tz))
    return [hub] + arms + bulbs
