"""shapedsl: a DSL compiler and sandboxed interpreter for LLM-authored shape libraries.

See README.md for the API and the layout; the language is documented in docs/language.md.
"""
import importlib
import importlib.abc
import importlib.util
import sys
import warnings

# Modules that moved in 0.2 (CHANGELOG.md): old name -> new name, both under ``shapedsl.``.
# ``import shapedsl.infer`` still works, with a DeprecationWarning, and gives the very module
# ``shapedsl.analysis.typeinfer`` (one module object under two names, so patches and
# isinstance checks see the same thing).
MOVED = {
    "arguments": "runtime.arguments",
    "backends.bound": "analysis.bound",
    "backends.nbrt": "backends.numba.rt",
    "backends.nbrt_batch": "backends.numba.rt_batch",
    "backends.nbrt_sample": "backends.numba.rt_sample",
    "backends.numba_calls": "backends.numba.calls",
    "backends.numba_codegen": "backends.numba.codegen",
    "backends.numba_exec": "backends.numba.executor",
    "backends.numba_expr": "backends.numba.expr",
    "backends.numba_ops": "backends.numba.ops",
    "backends.numba_random": "backends.numba.random_calls",
    "backends.numba_sampler": "backends.numba.sampler",
    "backends.numba_sink": "backends.numba.sink",
    "backends.numba_trace": "backends.numba.trace",
    "backends.numba_types": "backends.numba.types",
    "backends.reference": "backends.per_call",
    "builtins": "runtime.builtins",
    "compiled": "backends.compiled.compiler",
    "compiled_calls": "backends.compiled.calls",
    "compiled_comp": "backends.compiled.comprehensions",
    "compiled_cost": "backends.compiled.segments",
    "compiled_ops": "backends.compiled.operators",
    "compiled_rt": "backends.compiled.runtime",
    "compiled_spec": "backends.compiled.specialise",
    "contract": "analysis.contract",
    "docstring": "frontend.docstring",
    "fastcall": "backends.compiled.callplan",
    "grammar": "frontend.grammar",
    "infer": "analysis.typeinfer",
    "interp": "runtime.interp",
    "lattice": "analysis.lattice",
    "lower": "frontend.lower",
    "lower_expr": "frontend.lower_expr",
    "nbrandom": "backends.numba.nbrandom",
    "parse": "frontend.parse",
    "preamble": "frontend.preamble",
    "probe_values": "check.probes",
    "pyref": "runtime.pyref",
    "state": "runtime.state",
    "strings": "frontend.strings",
    "tiers": "sandbox.tiers",
}


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds the old name of a moved module and hands back the module under its new name."""

    _specs: dict = {}

    def find_spec(self, fullname, path=None, target=None):
        old = fullname[len(__name__) + 1:] if fullname.startswith(__name__ + ".") else None
        if old not in MOVED:
            return None
        return importlib.util.spec_from_loader(fullname, self)

    def create_module(self, spec):
        new = __name__ + "." + MOVED[spec.name[len(__name__) + 1:]]
        warnings.warn(f"{spec.name} moved to {new} (see CHANGELOG.md); the old name will go",
                      DeprecationWarning, stacklevel=2)
        module = importlib.import_module(new)
        self._specs[id(module)] = module.__spec__
        return module

    def exec_module(self, module):
        # the import system sets __spec__ to the old name's spec: the module keeps its own
        module.__spec__ = self._specs.pop(id(module), module.__spec__)


if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
    sys.meta_path.insert(0, _MovedModuleFinder())

from shapedsl.diagnostics import (CompileError, Diagnostic, InvalidOutputError, ResourceLimitError,  # noqa: E402
                                  Severity, ShapeDSLError, Span, UserCodeError)
from shapedsl.library import (FunctionInfo, Library, ParamInfo, Program, Signature, compile_library,  # noqa: E402
                              compile_program, load_library, load_program)
from shapedsl.limits import Limits  # noqa: E402
from shapedsl.values import CoordFrame, Part  # noqa: E402

__version__ = "0.2.0"

__all__ = [
    "CompileError", "CoordFrame", "Diagnostic", "FunctionInfo", "InvalidOutputError", "Library",
    "Limits", "ParamInfo", "Part", "Program", "ResourceLimitError", "Severity", "ShapeDSLError",
    "Signature", "Span", "UserCodeError", "compile_library", "compile_program", "load_library",
    "load_program",
]
