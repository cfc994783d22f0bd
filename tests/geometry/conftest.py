"""Shared fixtures of the geometry tests: small shapes with known geometry, and a CLI runner."""
from __future__ import annotations

from pathlib import Path

import pytest

from shapedsl.values import Part

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def chair() -> list[Part]:
    """A seat on four legs, a back; legs reach 0.02 into the seat (overlap), back sits on it."""
    parts = [Part(0.8, 0.1, 0.8, 0.0, 0.0, 0.0, name="seat", origin="seat")]
    for x, z in [(-0.35, -0.35), (0.35, -0.35), (-0.35, 0.35), (0.35, 0.35)]:
        parts.append(Part(0.08, 0.6, 0.08, x, -0.33, z, name="leg", origin="four_leg_base"))
    parts.append(Part(0.8, 0.7, 0.06, 0.0, 0.4, -0.37, name="back_surface", origin="panel_back"))
    return parts


@pytest.fixture
def chair_parts() -> list[Part]:
    return chair()


@pytest.fixture
def cli():
    """Invoke the geometry commands through a group of the main CLI's class (so errors are
    printed and exit 1 as under ``shapedsl``)."""
    from click.testing import CliRunner

    from shapedsl.cli import _Group
    from shapedsl.geometry.commands import COMMANDS
    group = _Group(commands={c.name: c for c in COMMANDS})
    runner = CliRunner()

    def invoke(*args: str):
        return runner.invoke(group, [str(a) for a in args], catch_exceptions=False)
    return invoke
