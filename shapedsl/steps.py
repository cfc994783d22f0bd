"""The step-cost model: what each construct charges to ``Limits.steps``.

One table, read by the reference interpreter and by every backend's generator, so a step limit
fires on every path for the same programs.  Built-ins charge ``ITEM`` per item they consume
(``shapedsl.runtime.builtins``); comparing or formatting a container charges ``ITEM`` per element.
"""
from __future__ import annotations

STATEMENT = 1      # every statement executed
CALL = 1           # every call of a user function (the prelude's make_part too)
LOOP_TURN = 1      # every turn of a for / while loop, every item a comprehension produces
ITEM = 1           # every item a built-in consumes or a container comparison walks
FIRST_CHECK = 1024  # the interpreter looks at the clock every this many steps (and at the limit)

COSTS = {"statement": STATEMENT, "call": CALL, "loop_turn": LOOP_TURN, "item": ITEM}
