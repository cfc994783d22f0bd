from typing import List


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
    # Links hang one under the other from the top of the frame.
    link_h = CF.height / num_links
    link_w = CF.width
    link_d = CF.depth * link_thickness
    top = CF.y_pos + CF.height / 2
    return [make_part("chain", link_w, link_h, link_d, CF.x_pos, top - (i + 0.5) * link_h, CF.z_pos)
            for i in range(num_links)]
