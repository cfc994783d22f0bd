"""Library interface for the faucet examples: the signature and doc-string of every function.

Frame convention: y up, +z front, x left-right. Every function fills its frame CF exactly: the
union bounding box of the parts it returns is CF, and its parameters are fractions of CF."""
from typing import List


def spout(CF: CoordFrame, tube_depth: float = 0.2, run_height: float = 0.2,
          outlet_height: float = 0.3, has_outlet: bool = True) -> List[Part]:
    """
    Description: A faucet spout seen as bent pipe: a vertical tube (the riser) standing at the
        back of the frame from its bottom up to the horizontal run, the run along the top of the
        frame from the back to the front, and an optional outlet dropping down from the front
        end of the run. All pieces are as wide as the frame (the pipe diameter); the riser and
        the outlet are tube_depth of the frame deep.
    Parts:
        tube: the riser, one tube box.
        run: one spout box across the full depth at the top.
        outlet: one spout box below the front end of the run, if has_outlet.
        Valid options: [2 + (1 if has_outlet else 0)]
    Parameters:
        tube_depth (float): depth of the riser and the outlet as a fraction of the frame depth, range [0.05, 0.5].
        run_height (float): thickness of the horizontal run as a fraction of the frame height, range [0.05, 0.5].
        outlet_height (float): length of the outlet as a fraction of the frame height, range [0.05, 0.5].
        has_outlet (bool): adds the downward outlet at the front end of the run.
    """
    ...


def handle_pair(CF: CoordFrame, handle_width: float = 0.25, handle_style: str = "cross",
                stem_height: float = 0.6) -> List[Part]:
    """
    Description: The two handles of a two-handle faucet (hot and cold), one at the left end and
        one at the right end of the frame, mirror images of each other, each handle_width of the
        frame wide. A "knob" handle is one block as tall and deep as the frame. A "cross" handle
        is a narrow stem (half the handle's width and depth) standing on the bottom of the frame
        under a cap that is as wide as the handle, as deep as the frame and reaches its top.
    Parts:
        handles: two switch boxes ("knob") or a stem and a cap per side ("cross").
        Valid options: [2 if handle_style == "knob" else 4]
    Parameters:
        handle_width (float): width of one handle as a fraction of the frame width, range [0.05, 0.45].
        handle_style (str): shape of the handles, one of "cross", "knob".
        stem_height (float): height of a cross handle's stem as a fraction of the frame height, range [0.1, 0.9].
    """
    ...


def single_lever(CF: CoordFrame, lever_length: float = 0.6, lever_height: float = 0.25,
                 lever_width: float = 0.4, direction: str = "back") -> List[Part]:
    """
    Description: A single-lever mixer handle: a body block standing on the bottom of the frame
        and a flat lever on top of it that sticks out of the body in the given direction to the
        far side of the frame. Along the lever's direction the body takes the (1 - lever_length)
        of the frame at the end opposite to the direction and the lever spans the whole frame;
        across it the body fills the frame and the lever is lever_width as wide, centred.
    Parts:
        body: one switch box.
        lever: one switch box on top of the body.
        Valid options: [2]
    Parameters:
        lever_length (float): how far the lever sticks out beyond the body as a fraction of the frame along its direction, range [0.2, 0.9].
        lever_height (float): lever thickness as a fraction of the frame height, range [0.1, 0.6].
        lever_width (float): lever width across its direction as a fraction of the frame, range [0.1, 1.0].
        direction (str): where the lever points, one of "back", "front", "left", "right" (right is +x).
    """
    ...


def base_plate(CF: CoordFrame, num_mounts: int = 1, plate_height: float = 0.4,
               mount_width: float = 0.6, mount_depth: float = 0.5) -> List[Part]:
    """
    Description: The deck part of a faucet: a flat plate filling the bottom plate_height of the
        frame over its full width and depth, with num_mounts mounting collars standing on it and
        reaching the top of the frame. The width of the frame is split into num_mounts equal
        slots and each collar is centred in its slot (and in depth); a collar is mount_width of
        its slot wide and mount_depth of the frame deep. Spouts and handles sit on the collars.
    Parts:
        plate: one surface_base box.
        mounts: num_mounts surface_base boxes, left to right.
        Valid options: [num_mounts + 1]
    Parameters:
        num_mounts (int): number of mounting collars, range [1, 4].
        plate_height (float): plate thickness as a fraction of the frame height, range [0.1, 0.9].
        mount_width (float): collar width as a fraction of its slot width, range [0.1, 1.0].
        mount_depth (float): collar depth as a fraction of the frame depth, range [0.1, 1.0].
    """
    ...


def wall_mount(CF: CoordFrame, num_supports: int = 2, plate_depth: float = 0.2,
               support_size: float = 0.4) -> List[Part]:
    """
    Description: The wall fixing of a wall-mounted faucet: a back plate against the wall that
        fills the frame's width and height at the back of the frame, and num_supports horizontal
        supports (the inlet pipes) sticking out of the plate to the front of the frame. The width
        is split into num_supports equal slots; each support is centred in its slot and at
        mid-height, support_size of its slot wide and support_size of the frame tall.
    Parts:
        plate: one surface_base box.
        supports: num_supports horizontal_support boxes, left to right.
        Valid options: [num_supports + 1]
    Parameters:
        num_supports (int): number of horizontal supports, range [1, 4].
        plate_depth (float): plate thickness as a fraction of the frame depth, range [0.05, 0.9].
        support_size (float): support width (of its slot) and height (of the frame) as a fraction, range [0.1, 1.0].
    """
    ...
