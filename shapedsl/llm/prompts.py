"""The prompt texts, as files under ``llm/prompts/`` (installed as package data), filled with
``{{name}}`` placeholders.  A placeholder without a value is a bug, never silently empty."""
from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

_SLOT = re.compile(r"\{\{(\w+)\}\}")


@lru_cache(maxsize=None)
def text(name: str) -> str:
    """The text of ``prompts/<name>`` (e.g. ``"preamble.txt"``, ``"toy/interface.py"``)."""
    node = resources.files("shapedsl.llm").joinpath("prompts")
    for part in name.split("/"):
        node = node.joinpath(part)
    return node.read_text(encoding="utf-8")


def render(name: str, **values: str) -> str:
    template = text(name)
    missing = sorted(set(_SLOT.findall(template)) - set(values))
    if missing:
        raise KeyError(f"prompt {name} needs {', '.join(missing)}")
    return _SLOT.sub(lambda m: str(values[m.group(1)]), template).rstrip() + "\n"


def system() -> dict:
    return {"role": "system", "content": text("preamble.txt").rstrip()}


def user(content) -> dict:
    return {"role": "user", "content": content}


def assistant(content: str) -> dict:
    return {"role": "assistant", "content": content}
