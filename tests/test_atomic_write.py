"""shapedsl.atomic.write_atomic: the one atomic write; files get 0o666 less the umask, not
mkstemp's private 0o600, and a failed write leaves neither the target nor a temporary file."""
from __future__ import annotations

import ast
import os
import stat
from pathlib import Path

import pytest

from shapedsl import atomic
from shapedsl.atomic import atomic_file, write_atomic
from shapedsl.diagnostics import ShapeDSLError

ROOT = Path(__file__).resolve().parents[1]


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


def test_error_turns_an_os_error_into_one_line(tmp_path):
    with pytest.raises(ShapeDSLError, match="directory .* does not exist"):
        write_atomic(tmp_path / "missing" / "e.txt", "e", error=ShapeDSLError)
    (tmp_path / "dir").mkdir()
    with pytest.raises(ShapeDSLError, match="cannot write"):
        write_atomic(tmp_path / "dir", "a directory is not a file", error=ShapeDSLError)
    assert sorted(p.name for p in (tmp_path / "dir").iterdir()) == []


def test_atomic_file_writes_on_success_and_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "m.pt"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with atomic_file(target) as fh:
            fh.write(b"half")
            raise RuntimeError("the writer failed")
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.pt"]
    with atomic_file(tmp_path / "sub" / "n.pt", make_dirs=True) as fh:
        fh.write(b"whole")
    assert (tmp_path / "sub" / "n.pt").read_bytes() == b"whole"


# ------------------------------------------------- one definition of the atomic write
_TEMP_CALLS = {"mkstemp", "mkdtemp", "NamedTemporaryFile", "TemporaryFile", "SpooledTemporaryFile"}
_MOVE_CALLS = {("os", "replace"), ("os", "rename"), ("shutil", "move")}


def _own_writers(source: str) -> list[str]:
    """Functions that make a temporary file themselves (a ``tempfile`` call, or a ``.tmp`` /
    ``.part`` name) and move a file into place (``os.replace``, ``os.rename``, ``shutil.move``,
    ``Path.replace``/``rename`` on something that is not a string): an atomic writer of their own."""
    found = []
    for fn in ast.walk(ast.parse(source)):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        temp = move = False
        for node in ast.walk(fn):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and \
                    any(node.value.endswith(s) for s in (".tmp", ".part", ".partial")):
                temp = True
            if not isinstance(node, ast.Call) or not isinstance(node.func, (ast.Attribute, ast.Name)):
                continue
            name = node.func.attr if isinstance(node.func, ast.Attribute) else node.func.id
            owner = node.func.value.id if isinstance(node.func, ast.Attribute) and \
                isinstance(node.func.value, ast.Name) else None
            temp |= name in _TEMP_CALLS
            move |= (owner, name) in _MOVE_CALLS or (name in ("replace", "rename") and owner != "os"
                                                     and len(node.args) == 1)
        if temp and move:
            found.append(fn.name)
    return found


def test_the_scan_finds_a_hand_made_atomic_writer():
    # what the scan below looks for, shown on the one writer itself and on copies of it
    assert _own_writers(Path(atomic.__file__).read_text(encoding="utf-8")) == ["atomic_file"]
    assert _own_writers("def save(p, data):\n    tmp = p.with_suffix('.tmp')\n"
                        "    tmp.write_bytes(data)\n    tmp.replace(p)\n") == ["save"]
    assert _own_writers("import os, tempfile\ndef save(p, data):\n"
                        "    fd, tmp = tempfile.mkstemp(dir='.')\n    os.write(fd, data)\n"
                        "    os.replace(tmp, p)\n") == ["save"]
    assert _own_writers("import os\ndef reject(path, to):\n    os.replace(path, to)\n") == []


def test_every_writer_of_shapedsl_goes_through_the_one_atomic_write():
    sources = sorted((ROOT / "shapedsl").rglob("*.py"))
    assert len(sources) > 100
    others = {p.relative_to(ROOT).as_posix(): names for p in sources if p.name != "atomic.py"
              and (names := _own_writers(p.read_text(encoding="utf-8")))}
    assert others == {}
    mkstemp = [p.relative_to(ROOT).as_posix() for p in sources
               if p.name != "atomic.py" and "mkstemp" in p.read_text(encoding="utf-8")]
    assert mkstemp == []
