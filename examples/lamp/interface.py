"""Library interface for the lamp examples: the signature and doc-string of every function.

Frame convention: y up, +z front, x left-right. Every function fills its frame CF exactly: the
union bounding box of the parts it returns is CF, and its parameters are fractions of CF."""
from typing import List


def stacked_base(CF: CoordFrame, num_tiers: int = 2, taper: float = 0.3) -> List[Part]:
    """
    Description: A lamp base made of num_tiers flat boxes (round discs approximated by boxes)
        stacked from the bottom of the frame to its top. All tiers are equally tall and centred
        on the vertical axis of the frame. The lowest tier fills the frame's width and depth;
        the tiers above shrink linearly so that the top tier is (1 - taper) as wide and deep.
    Parts:
        tiers: lamp_base_part boxes, listed bottom to top.
        Valid options: [num_tiers]
    Parameters:
        num_tiers (int): number of stacked tiers, range [2, 4].
        taper (float): how much smaller the top tier is than the bottom one, as a fraction of the frame width and depth, range [0.0, 0.9].
    """
    ...


def segmented_pole(CF: CoordFrame, num_segments: int = 2, segment_width: float = 0.5,
                   collar_height: float = 0.04) -> List[Part]:
    """
    Description: A vertical lamp pole as tall as the frame, made of num_segments equal rods
        joined end to end by short collars. The collars fill the frame's width and depth; the
        rods are thinner (segment_width of the frame's width and depth) and all parts are
        centred on the frame's vertical axis. The lowest rod stands on the bottom of the frame
        and the highest rod reaches its top.
    Parts:
        rods: num_segments lamp_pole boxes, bottom to top.
        collars: num_segments - 1 lamp_pole boxes, one between each pair of consecutive rods.
        Valid options: [2 * num_segments - 1]
    Parameters:
        num_segments (int): number of rods in the pole, range [2, 5].
        segment_width (float): rod width and depth as a fraction of the frame width and depth, range [0.2, 1.0].
        collar_height (float): height of each collar as a fraction of the frame height, range [0.01, 0.15].
    """
    ...


def shade_with_bulb(CF: CoordFrame, shade_height: float = 0.7, bulb_width: float = 0.4,
                    shade_style: str = "solid") -> List[Part]:
    """
    Description: A lamp head: a shade filling the top shade_height of the frame over its full
        width and depth, and a light bulb centred on the frame's vertical axis that reaches from
        the bottom of the frame up to the middle of the shade (it hangs out below a short shade
        and sits inside a full-height one). A "solid" shade is one box; an "open" shade is a
        ring of four thin walls (front, back, left, right) with a cross bar (the spider) across
        the middle at the top of the bulb, which the bulb hangs from.
    Parts:
        shade: one lamp_shade box ("solid") or four walls and a spider bar ("open").
        bulb: one light_bulb box.
        Valid options: [2 if shade_style == "solid" else 6]
    Parameters:
        shade_height (float): shade height as a fraction of the frame height, range [0.3, 1.0].
        bulb_width (float): bulb width and depth as a fraction of the frame width and depth, range [0.1, 0.7].
        shade_style (str): shape of the shade, one of "solid", "open".
    """
    ...


def hanging_chain(CF: CoordFrame, num_links: int = 4, link_thickness: float = 0.3) -> List[Part]:
    """
    Description: A chain hanging down the vertical axis of the frame, made of num_links equally
        tall links that touch end to end from the top of the frame to its bottom. Links alternate
        orientation: the first (top) link is as wide as the frame and link_thickness as deep,
        the next is link_thickness as wide and as deep as the frame, and so on.
    Parts:
        links: num_links chain boxes, top to bottom.
        Valid options: [num_links]
    Parameters:
        num_links (int): number of links, range [2, 12].
        link_thickness (float): thin side of a link as a fraction of the frame width or depth, range [0.1, 1.0].
    """
    ...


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
    ...
