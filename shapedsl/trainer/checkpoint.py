"""Self-describing checkpoints: the config, the tokenizer's vocabulary, a hash of the library,
the weights; the optimiser state lives beside it (``MODEL.pt.optim``) so the shipped file stays
small and training can resume."""
from __future__ import annotations

import os
from pathlib import Path
from typing import Optional

import torch

from shapedsl.atomic import atomic_file
from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import Library, load_library

from shapedsl.trainer.config import Config
from shapedsl.trainer.model import Recognition
from shapedsl.trainer.tokenizer import Tokenizer, TokenizeError, library_hash

FORMAT = "shapedsl-recognition/1"


class CheckpointError(ShapeDSLError):
    """A checkpoint that cannot be read, or that belongs to another library."""


def atomic_save(obj, path: Path) -> None:
    """``torch.save`` through the one atomic writer: a reader never sees half a checkpoint."""
    with atomic_file(path, make_dirs=True) as fh:
        torch.save(obj, fh)


def save(path: Path, model: Recognition, tok: Tokenizer, lib: Library, library_dir: Path, state: dict,
         optimizer: Optional[torch.optim.Optimizer] = None) -> None:
    weights = {k: v.detach().cpu() for k, v in model.state_dict().items()}
    atomic_save({"format": FORMAT, "config": model.cfg.to_dict(), "tokenizer": tok.to_dict(),
                 "library_hash": library_hash(lib), "library_dir": str(Path(library_dir).resolve()),
                 "model": weights, "state": state}, path)
    if optimizer is not None:
        atomic_save(optimizer.state_dict(), Path(str(path) + ".optim"))


def read(path: str | os.PathLike) -> dict:
    p = Path(path)
    try:
        ck = torch.load(p, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CheckpointError(f"{p}: no such model file") from None
    except Exception as exc:       # torch raises many types for a corrupt or foreign file
        raise CheckpointError(f"{p}: not a readable model checkpoint ({type(exc).__name__}: {exc})") from None
    if not isinstance(ck, dict) or ck.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not a shapedsl recognition checkpoint")
    return ck


def library_for(path: Path, ck: dict, library: Optional[str]) -> tuple[Library, Path]:
    """The library a checkpoint was trained on: ``library`` when given, else ``<dir>/library.py``
    for a model at ``<dir>/models/MODEL.pt``, else the directory recorded at training time.
    Refuses a library whose source hash differs."""
    candidates = [Path(library)] if library else [path.resolve().parent.parent, Path(ck["library_dir"])]
    for c in candidates:
        f = c / "library.py" if c.is_dir() else c
        if f.is_file():
            lib = load_library(f)
            if library_hash(lib) != ck["library_hash"]:
                if library:
                    raise CheckpointError(f"{path} was trained on a different library than {f} "
                                          f"(library hash {ck['library_hash'][:12]} vs {library_hash(lib)[:12]})")
                continue
            return lib, f.parent
    raise CheckpointError(f"{path}: cannot find the library it was trained on (hash {ck['library_hash'][:12]}; "
                          f"looked in {', '.join(str(c) for c in candidates)}); pass it explicitly")


def load(path: str | os.PathLike, library: Optional[str] = None, device: str = "cpu"):
    """``(model, tokenizer, library, library_dir, state)`` of a checkpoint."""
    p = Path(path)
    ck = read(p)
    lib, lib_dir = library_for(p, ck, library)
    cfg = Config.from_dict(ck["config"])
    try:
        tok = Tokenizer.from_dict(lib, ck["tokenizer"])
    except TokenizeError as exc:
        raise CheckpointError(f"{p}: {exc}") from None
    model = Recognition(cfg, len(tok))
    model.load_state_dict(ck["model"])
    model.to(device)
    model.eval()
    return model, tok, lib, lib_dir, ck.get("state", {})
