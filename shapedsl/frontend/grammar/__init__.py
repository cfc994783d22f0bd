"""The lark grammar of shapedsl as package data (`shapedsl.frontend.grammar`)."""
from importlib import resources


def grammar_source() -> str:
    return resources.files(__name__).joinpath("shapedsl.lark").read_text(encoding="utf-8")
