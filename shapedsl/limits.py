"""Hard limits on loading and running untrusted code.

Every limit is a field of :class:`Limits` (frozen; make a new one with ``dataclasses.replace``
or keyword arguments).  Loader limits produce compile diagnostics (SD003-SD006, SD209); run-time
limits raise :class:`shapedsl.ResourceLimitError` whose ``resource`` is the field's name.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    # --- loader
    max_source_bytes: int = 1_000_000      # whole file
    max_line_length: int = 10_000          # characters on one physical line
    max_nesting: int = 100                 # nested brackets, blocks and sub-expressions
    max_expr_terms: int = 2_000            # operands of one flat operator chain (a + b + ...)
    max_literal_chars: int = 10_000        # characters in one string or number literal
    max_params: int = 64                   # parameters of one function
    # --- run time (per call of a library function, program or sampler)
    steps: int = 2_000_000                 # interpreter steps: statements, loop turns, calls, items
    timeout_s: float = 2.0                 # wall clock
    parts: int = 10_000                    # Parts created
    list_length: int = 1_000_000           # elements in one list, tuple or dict
    string_length: int = 100_000           # characters in one string
    int_bits: int = 64                     # integers stay in int64: -2**63 <= i < 2**63
    call_depth: int = 50                   # nested calls of user functions
    value_depth: int = 100                 # nesting of lists, tuples and dicts inside each other
    memory_cells: int = 50_000_000         # elements (and characters / 8) allocated in one call
    # --- the worker process (the RestrictedPython tier always; every call with isolate=True)
    memory_mb: int = 1024                  # address space of the worker (RLIMIT_AS)
    isolate: bool = False                  # run subset calls in the worker too


DEFAULT_LIMITS = Limits()
