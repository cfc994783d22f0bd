"""shapedsl: a DSL compiler and sandboxed interpreter for LLM-authored shape libraries.

See README.md for the API; the language is documented in docs/language.md.
"""
from shapedsl.diagnostics import (CompileError, Diagnostic, InvalidOutputError, ResourceLimitError,
                                  Severity, ShapeDSLError, Span, UserCodeError)
from shapedsl.library import (FunctionInfo, Library, ParamInfo, Program, Signature, compile_library,
                              compile_program, load_library, load_program)
from shapedsl.limits import Limits
from shapedsl.values import CoordFrame, Part

__version__ = "0.1.0"

__all__ = [
    "CompileError", "CoordFrame", "Diagnostic", "FunctionInfo", "InvalidOutputError", "Library",
    "Limits", "ParamInfo", "Part", "Program", "ResourceLimitError", "Severity", "ShapeDSLError",
    "Signature", "Span", "UserCodeError", "compile_library", "compile_program", "load_library",
    "load_program",
]
