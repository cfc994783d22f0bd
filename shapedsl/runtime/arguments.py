"""Arguments at the boundary: values a caller (``Library.call``, ``shapedsl run -p``, another
tool) passes to a library function, held to its typed signature before any library code runs.

:func:`check_arguments` raises :class:`ShapeDSLError` for a name the function does not have, a
value of the wrong type (a ``float`` parameter takes an int or a float, an ``int`` one an int,
``bool`` a bool, ``str`` a str), a string outside the documented Valid options of an enum, and
a NaN or infinite float; it returns the warnings (numbers outside the documented range), which
the API lets through and the CLI prints.  :func:`parse_cli_value` reads one ``-p`` value.
"""
from __future__ import annotations

import ast
import math
import re

from shapedsl.diagnostics import ShapeDSLError, error
from shapedsl.ir import T

_ACCEPTS = {T.FLOAT: (int, float), T.INT: (int,), T.BOOL: (bool,), T.STR: (str,)}
MAX_CLI_VALUE = 1000        # characters of one -p value
_INT = re.compile(r"[-+]?(?:0[xX][0-9a-fA-F_]+|0[oO][0-7_]+|0[bB][01_]+|\d[\d_]*)")
_FLOAT = re.compile(r"[-+]?(?:\d[\d_]*\.?[\d_]*|\.\d[\d_]*)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf|infinity)", re.I)


class ArgumentError(ShapeDSLError):
    """A caller's argument does not fit the function's typed signature (nothing ran)."""


def _fail(info, param, message: str, code: str = "SD304") -> ArgumentError:
    span = next((p.span for p in info.defn.params if p.name == param), info.span) if param else info.span
    return ArgumentError(f"{info.name}(): {message}", [error(code, span, f"{info.name}(): {message}")])


def check_arguments(info, args: tuple | list, kwargs: dict) -> list[str]:
    """Check the shape parameters of one call of library function ``info`` (a
    :class:`shapedsl.library.FunctionInfo`); ``args`` are the positional values after the frame."""
    params = info.signature.shape_params
    names = [p.name for p in params]
    if len(args) > len(params):
        raise _fail(info, None, f"takes {len(params)} parameters after the frame, {len(args)} were given")
    given = dict(zip(names, args))
    frame = info.signature.frame_param
    for k, v in kwargs.items():
        if frame is not None and k == frame.name:
            continue
        if k not in names:
            raise _fail(info, None, f"has no parameter '{k}' (its parameters are: {', '.join(names) or 'none'})",
                        "SD303")
        if k in given:
            raise _fail(info, k, f"parameter '{k}' is given twice")
        given[k] = v
    warnings = []
    for p in params:
        if p.name not in given:
            if not p.has_default and not p.default_outside_subset:
                raise _fail(info, p.name, f"parameter '{p.name}' has no default and is not given")
            continue
        v = given[p.name]
        accepts = _ACCEPTS.get(p.type)
        if accepts is not None and (type(v) not in accepts or (type(v) is bool and bool not in accepts)):
            raise _fail(info, p.name, f"parameter '{p.name}' expects {p.type.value}, got {type(v).__name__} {v!r}")
        if type(v) is float and not math.isfinite(v):
            raise _fail(info, p.name, f"parameter '{p.name}' must be a finite number, got {v!r}")
        if p.type is T.STR and p.options and v not in p.options:
            raise _fail(info, p.name, f"parameter '{p.name}' must be one of {', '.join(map(repr, p.options))}, "
                        f"got {v!r}")
        if p.range and type(v) in (int, float) and not p.range[0] <= v <= p.range[1]:
            warnings.append(f"{info.name}(): {p.name}={v!r} is outside its documented range "
                            f"[{p.range[0]:g}, {p.range[1]:g}]")
    return warnings


def parse_cli_value(text: str):
    """One ``-p name=value`` value: an int, a float (``nan``/``inf`` too, which the check then
    refuses), ``True``/``False``, a quoted string, or else the bare word as a string.  Lists and
    other nested literals are not parameter values: a ValueError, never a deep parse."""
    text = text.strip()
    if len(text) > MAX_CLI_VALUE:
        raise ValueError(f"value longer than {MAX_CLI_VALUE} characters")
    if text in ("True", "False"):
        return text == "True"
    if _INT.fullmatch(text):
        return int(text, 0)
    if _FLOAT.fullmatch(text):
        return float(text)
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        try:
            value = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            raise ValueError(f"{text!r} is not a valid quoted string") from None
        if isinstance(value, str):
            return value
    if text[:1] in "[({" or "\n" in text:
        raise ValueError(f"{text[:40]!r}{'...' if len(text) > 40 else ''}: parameter values are numbers, "
                         "True/False or strings")
    return text


def frame_from_cli(text: str):
    """``--frame width,height,depth,x,y,z``: six finite numbers with positive sizes."""
    from shapedsl.values import FIELDS, CoordFrame
    items = text.split(",")
    if len(items) != 6:
        raise ValueError(f"expects six comma-separated numbers, got {len(items)}")
    vals = []
    for k, item in zip(FIELDS, items):
        try:
            v = float(item)
        except ValueError:
            raise ValueError(f"{k} is not a number: {item.strip()!r}") from None
        if not math.isfinite(v):
            raise ValueError(f"{k} must be finite, got {item.strip()}")
        vals.append(v)
    for k, v in zip(FIELDS[:3], vals):
        if v <= 0:
            raise ValueError(f"{k} must be > 0, got {v:g}")
    return CoordFrame(*vals)


__all__ = ["ArgumentError", "check_arguments", "parse_cli_value", "frame_from_cli"]
