"""The front end: bytes to IR.

``parse`` (bytes → checked text → lark tree, with the grammar as data in ``grammar/``),
``strings`` (literals and f-strings), ``lower`` / ``lower_expr`` (the one visitor from syntax to
:mod:`shapedsl.ir`), ``docstring`` (the doc-string schema) and ``preamble`` (copied default-ops
preambles).  Nothing here imports the analysis, the runtime or the backends.
"""
