"""shapedsl.atomic.write_atomic: the one atomic write; files get 0o666 less the umask, not
mkstemp's private 0o600, and a failed write leaves neither the target nor a temporary file."""
from __future__ import annotations

import os
import stat

import pytest

from shapedsl.atomic import write_atomic


@pytest.fixture
def umask():
    def set_(mask):
        old = os.umask(mask)
        restore.append(old)
    restore: list[int] = []
    yield set_
    if restore:
        os.umask(restore[0])


@pytest.mark.parametrize("mask, mode", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_written_file_honours_the_umask(tmp_path, umask, mask, mode):
    umask(mask)
    path = write_atomic(tmp_path / "a.txt", "hello")
    assert stat.S_IMODE(path.stat().st_mode) == mode
    assert path.read_text() == "hello"


def test_replaces_an_existing_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "b.bin"
    target.write_bytes(b"old")
    write_atomic(target, b"new")
    assert target.read_bytes() == b"new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.bin"]


def test_make_dirs_and_missing_directory(tmp_path):
    assert write_atomic(tmp_path / "x" / "y" / "c.txt", "c", make_dirs=True).read_text() == "c"
    with pytest.raises(OSError):
        write_atomic(tmp_path / "missing" / "d.txt", "d")
    assert not (tmp_path / "missing").exists()



def test_every_writer_of_shapedsl_goes_through_write_atomic():
    # one definition of the atomic write: no other module makes its own temporary file
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    sources = [*(root / "shapedsl").rglob("*.py"), *(root / "trainer").rglob("*.py"),
               *(root / "llm").rglob("*.py")]
    assert len(sources) > 50
    others = [p.relative_to(root).as_posix() for p in sources
              if p.name != "atomic.py" and "mkstemp" in p.read_text(encoding="utf-8")]
    assert others == []
