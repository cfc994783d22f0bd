"""The specification: the reference interpreter (``interp``), built-ins and the ``math`` /
``random`` facades (``builtins``), module state (``state``), arguments at the boundary
(``arguments``) and the CPython reference of the default operations (``pyref``).
"""
