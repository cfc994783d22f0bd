"""The one atomic file write of shapedsl: every output file (meshes, pictures, seed shapes,
validation reports and programs) goes through :func:`write_atomic`."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike, data: bytes | str, make_dirs: bool = False) -> Path:
    """Write ``data`` (str as UTF-8) to ``path`` atomically: a temporary file in the same
    directory, flushed and fsynced, then ``os.replace``d onto the target, so a reader never sees
    a half-written file and a failed write leaves none behind.  The file gets the permissions
    of any newly created file (``0o666`` less the umask), not ``mkstemp``'s private ``0o600``.
    ``make_dirs`` creates the directory first.  Raises ``OSError``."""
    path = Path(path)
    if isinstance(data, str):
        data = data.encode("utf-8")
    directory = path.parent if str(path.parent) else Path(".")
    if make_dirs:
        directory.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), 0o666 & ~_umask())
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
