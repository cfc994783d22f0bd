"""The DSL prelude as package data (`shapedsl.stdlib`)."""
from importlib import resources


def prelude_source() -> str:
    return resources.files(__name__).joinpath("prelude.py").read_text(encoding="utf-8")


def preamble_source() -> str:
    """The documented default-ops preamble (the classes LLMs copy; see preamble.py)."""
    return resources.files(__name__).joinpath("preamble.py").read_text(encoding="utf-8")
