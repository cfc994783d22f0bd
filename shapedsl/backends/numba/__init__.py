"""The numba backend: IR → numba source (``codegen`` with ``expr``, ``calls``, ``ops``,
``random_calls``, ``sink``, ``trace`` and the representations in ``types``), the batched
executors (``executor``), jitted samplers (``sampler``), CPython-exact run-time helpers (``rt``,
``rt_batch``, ``rt_sample``) and CPython's ``random`` in numba (``nbrandom``).

numba itself is imported only by the modules that need it (the ``[fast]`` extra).
"""
