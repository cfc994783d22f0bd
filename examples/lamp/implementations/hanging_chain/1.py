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
    parts = []
    link_height = CF.height / num_links
    y = CF.y_pos + CF.height / 2 - link_height / 2  # centre of the top link
    for i in range(num_links):
        flat = i % 2 == 0  # links alternate between facing front and facing sideways
        width = CF.width if flat else CF.width * link_thickness
        depth = CF.depth * link_thickness if flat else CF.depth
        parts.append(make_part("chain", width, link_height, depth, CF.x_pos, y, CF.z_pos))
        y -= link_height
    return parts
