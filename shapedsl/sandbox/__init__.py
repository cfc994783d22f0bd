"""The process boundary: a worker process with rlimits runs the RestrictedPython tier, and any
call when ``Limits.isolate`` is set (see :mod:`shapedsl.sandbox.client`)."""
