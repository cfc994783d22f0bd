"""shapedsl: a DSL compiler and sandboxed interpreter for LLM-authored shape libraries."""
