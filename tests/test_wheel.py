"""The wheel is the package: build it from the tracked sources, install it into a fresh virtual
environment (no editable install, no repository on the path) and run `shapedsl check` and
`shapedsl validate` on an example from there.  A subpackage or data file (grammar, prelude,
prompts) left out of the wheel fails here."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A fresh venv whose shapedsl is the built wheel; its dependencies come from this
    interpreter's site-packages through a .pth line (its .pth files, the editable install's
    among them, are not run from there, so the repository never leaks in)."""
    work = tmp_path_factory.mktemp("wheel")
    src = work / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    shutil.copytree(ROOT / "shapedsl", src / "shapedsl", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    dist = work / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                    "-w", str(dist), str(src)], check=True, capture_output=True, timeout=300)
    wheel = next(dist.glob("shapedsl-*.whl"))
    env_dir = work / "venv"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    py = env_dir / "bin" / "python"
    purelib = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    with zipfile.ZipFile(wheel) as zf:       # a wheel is a zip of site-packages: install by unpacking
        zf.extractall(purelib)
    Path(purelib, "_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n", encoding="utf-8")
    (env_dir / "bin" / "shapedsl").write_text(
        f"#!{py}\nimport sys\nfrom shapedsl.cli import main\nsys.exit(main())\n", encoding="utf-8")
    (env_dir / "bin" / "shapedsl").chmod(0o755)
    return env_dir


def _run(env_dir: Path, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    return subprocess.run([str(env_dir / "bin" / "shapedsl"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=600)


def test_the_wheel_holds_every_subpackage_and_data_file(installed):
    py = installed / "bin" / "python"
    out = subprocess.run([str(py), "-I", "-c", (
        "import shapedsl, pkgutil, importlib.resources as r;"
        "print(shapedsl.__file__);"
        "print(sorted(m.name for m in pkgutil.walk_packages(shapedsl.__path__, 'shapedsl.') if m.ispkg));"
        "print(r.files('shapedsl.frontend.grammar').joinpath('shapedsl.lark').is_file(),"
        " r.files('shapedsl.stdlib').joinpath('prelude.py').is_file(),"
        " r.files('shapedsl.llm').joinpath('prompts').is_dir())")],
        capture_output=True, text=True, timeout=120, cwd=installed)
    assert out.returncode == 0, out.stderr
    first, packages, data = out.stdout.splitlines()
    assert str(installed) in first and str(ROOT) not in first
    expected = sorted("shapedsl." + str(p.parent.relative_to(ROOT / "shapedsl")).replace(os.sep, ".")
                      for p in (ROOT / "shapedsl").rglob("__init__.py") if p.parent != ROOT / "shapedsl")
    assert eval(packages) == expected
    assert data == "True True True"


def test_check_and_validate_run_from_the_installed_wheel(installed, tmp_path):
    example = tmp_path / "chair"
    shutil.copytree(ROOT / "examples" / "chair", example,
                    ignore=shutil.ignore_patterns("models", "cassettes", "llm-only", "out"))
    check = _run(installed, "check", "--probes", "0", str(example / "library.py"), cwd=tmp_path)
    assert check.returncode == 0, check.stdout + check.stderr
    validate = _run(installed, "validate", "--seed", str(example), "--out", str(tmp_path / "out"),
                    "--jobs", "1", cwd=tmp_path)
    assert validate.returncode in (0, 1), validate.stdout + validate.stderr
    assert (tmp_path / "out" / "report.json").is_file()
    assert (tmp_path / "out" / "library.py").is_file()
