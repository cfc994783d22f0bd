"""The one settings object of the recognition networks, with the paper's and a CPU preset.

Every field has its default and the reason in a comment; ``preset(name, modality)`` gives the
ShapeLib paper's settings (``paper``) or the ones that train a useful model on two CPU cores in
under half an hour (``cpu``).  A checkpoint stores the config it was trained with.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

MODALITIES = ("cuboids", "voxels", "points")
PRESETS = ("cpu", "paper")


@dataclass(frozen=True)
class Config:
    modality: str = "cuboids"       # input: "cuboids" | "voxels" | "points"
    # --- tokenizer (bins are relative to the shape's bounding box; see tokenizer.py)
    size_bins: int = 40             # frame / part sizes: k/40 of the bbox extent, k = 1..40
    position_bins: int = 40         # frame / part centres: bbox min + k/40 of the extent, k = 0..40
    float_bins: int = 20            # float parameters: lo + k/20 (hi - lo) over the documented range
    max_program_tokens: int = 128   # program tokens incl. <end> (paper: 128)
    # --- encoders
    max_cuboids: int = 20           # cuboid tokens (paper: 20); larger shapes are truncated
    cuboid_noise: float = 0.05      # Gaussian noise on cuboid inputs, training only (paper: 0.05)
    voxel_resolution: int = 64      # occupancy grid (paper: 64^3)
    voxel_channels: tuple = (32, 64, 128, 256, 256)   # 3D CNN channels, one stride-2 stage each
    voxel_tokens: int = 8           # visual tokens from the voxel encoder (paper: 8)
    points: int = 2048              # surface points (paper: 2048)
    point_tokens: int = 4           # visual tokens from the point encoder (paper: 4)
    # --- decoder
    d_model: int = 256              # paper: 256
    n_layers: int = 4               # paper: 4
    n_heads: int = 4                # paper: 4
    d_ff: int = 1024                # paper: 1024
    dropout: float = 0.1            # paper: 0.1
    # --- optimisation
    lr: float = 1e-4                # Adam (paper: 1e-4)
    batch_size: int = 128           # paper: 128
    grad_clip: float = 1.0
    # --- data
    make_part_prob: float = 0.15    # per call: replace it by make_part leftovers of its parts
    frame_jitter: float = 0.15      # global frame: a seed shape's bbox times U(1 +- jitter) per axis
    workers: int = 1                # data worker processes (0: generate in the training process)
    val_programs: int = 256         # fixed held-out synthetic set for validation loss
    val_every: int = 200            # steps between validation losses
    seed: int = 0

    def replace(self, **kw) -> "Config":
        return dataclasses.replace(self, **kw)

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["voxel_channels"] = list(self.voxel_channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "Config":
        names = {f.name for f in dataclasses.fields(cls)}
        d = {k: v for k, v in d.items() if k in names}
        if "voxel_channels" in d:
            d["voxel_channels"] = tuple(d["voxel_channels"])
        return cls(**d)


def preset(name: str, modality: str = "cuboids") -> Config:
    """The ``paper`` settings, or ``cpu``: a smaller decoder (d_model 128, 2 layers, ff 256; about
    3.5x the training throughput of 3 layers / ff 512 on one shared core, which matters more than
    capacity for a half-hour run), lr 1e-3, batch 32, a 32^3 grid with 16-128 channels, 512 points."""
    if modality not in MODALITIES:
        raise ValueError(f"unknown input modality {modality!r} (one of {', '.join(MODALITIES)})")
    if name == "paper":
        return Config(modality=modality)
    if name == "cpu":
        return Config(modality=modality, d_model=128, n_layers=2, n_heads=4, d_ff=256, dropout=0.0,
                      lr=1e-3, batch_size=32, max_cuboids=32, voxel_resolution=32,
                      voxel_channels=(16, 32, 64, 128), points=512, val_programs=128, val_every=100)
    raise ValueError(f"unknown preset {name!r} (one of {', '.join(PRESETS)})")
