"""The DSL prelude as package data (`shapedsl.stdlib`)."""
from importlib import resources


def prelude_source() -> str:
    return resources.files(__name__).joinpath("prelude.py").read_text(encoding="utf-8")
