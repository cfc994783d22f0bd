"""The one atomic file write of shapedsl: every output file (meshes, pictures, seed shapes,
validation and evaluation reports, programs, model checkpoints) goes through
:func:`atomic_file`, most of them through :func:`write_atomic`."""
from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import BinaryIO, Iterator, Optional


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_file(path: str | os.PathLike, make_dirs: bool = False) -> Iterator[BinaryIO]:
    """A binary file to write ``path``'s new contents into, for writers that want a file
    (``torch.save``, ``PIL.Image.save``): a temporary file in the same directory, flushed,
    fsynced and ``os.replace``d onto ``path`` when the block ends, so a reader never sees a
    half-written file; when the block raises, the temporary file is removed and ``path`` is
    untouched.  The file gets the permissions of any newly created file (``0o666`` less the
    umask), not ``mkstemp``'s private ``0o600``.  ``make_dirs`` creates the directory first.
    Raises ``OSError``."""
    path = Path(path)
    directory = path.parent if str(path.parent) else Path(".")
    if make_dirs:
        directory.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), 0o666 & ~_umask())
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(path: str | os.PathLike, data: bytes | str, make_dirs: bool = False,
                 error: Optional[type[Exception]] = None) -> Path:
    """Write ``data`` (str as UTF-8) to ``path`` atomically (:func:`atomic_file`) and return the
    path.  Raises ``OSError``, or, with ``error`` (an exception class taking a message, e.g. a
    stage's :class:`~shapedsl.diagnostics.ShapeDSLError`), ``error("PATH: cannot write: ...")``
    so the command line prints one line instead of a traceback."""
    path = Path(path)
    if isinstance(data, str):
        data = data.encode("utf-8")
    directory = path.parent if str(path.parent) else Path(".")
    if error is not None and not make_dirs and not directory.is_dir():
        raise error(f"{path}: cannot write: directory {directory} does not exist")
    try:
        with atomic_file(path, make_dirs) as fh:
            fh.write(data)
    except OSError as exc:
        if error is None:
            raise
        raise error(f"{path}: cannot write: {exc.strerror or exc}") from None
    return path
