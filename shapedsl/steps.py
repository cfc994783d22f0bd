"""The step-cost model: what each construct charges to ``Limits.steps``.

One table, read by the reference interpreter and by every backend's generator, so a step limit
fires on every path for the same programs.  Built-ins charge ``ITEM`` per item they consume
(``shapedsl.runtime.builtins``); comparing or formatting a container charges ``ITEM`` per element.

The numba backend renders these costs into the source it generates and its jitted run-time
helpers read them as module constants, which numba freezes when it compiles them: numba's
on-disk cache of a helper is keyed on the helper's own file, so after changing a cost here,
clear that cache (``__pycache__/*.nbi``, ``*.nbc`` under ``shapedsl/backends/numba``).
"""
from __future__ import annotations

STATEMENT = 1      # every statement executed
CALL = 1           # every call of a user function (the prelude's make_part too)
LOOP_TURN = 1      # every turn of a for / while loop, every item a comprehension produces
ITEM = 1           # every item a built-in consumes or a container comparison walks
CALL_RETURN = CALL + STATEMENT   # a call whose body is one return statement (the prelude's make_part)
FIRST_CHECK = 1024  # the interpreter looks at the clock every this many steps (and at the limit)

COSTS = {"statement": STATEMENT, "call": CALL, "loop_turn": LOOP_TURN, "item": ITEM, "call_return": CALL_RETURN}
