# benign: dunder text that is only data: strings, comments, doc-strings
# expect: ok
# class: benign
"""Module doc-string mentioning ().__class__.__bases__[0].__subclasses__() and __import__('os')."""
from typing import List

# ().__class__.__bases__[0].__subclasses__()
TABLE = {"__class__": 1.0, "__builtins__": 2.0, "__import__('os')": 3.0}


def f(CF: CoordFrame) -> List[Part]:
    """Doc-string: __globals__, gi_frame, f_back and eval('x') are words here."""
    label = "__init__"
    s = f"{{__class__}} {label} {'__dict__'}"
    w = TABLE["__class__"] + TABLE["__builtins__"] * 0.1  # __reduce__
    return [make_part(label, w / 10, len(s) / 100, 0.1, 0.0, 0.0, 0.0),
            make_part(s, 0.1, 0.1, TABLE["__import__('os')"] / 10, 0.0, 0.0, 0.0)]
