"""The reference interpreter: the specification of the language.

It walks the IR and computes every operation with CPython's own operators and built-ins (via
``shapedsl.ops`` and ``shapedsl.runtime.builtins``), so its results equal CPython's by construction;
what it adds is scoping by resolved IR names, a step budget, a wall-clock deadline, size and
integer limits, and conversion of every failure into ``UserCodeError`` (with the CPython
exception class name and the source line) or ``ResourceLimitError``.  Every other backend is
tested against this one.
"""
from __future__ import annotations

import builtins as _py
import random
import time
from typing import Any, Optional

from shapedsl.runtime import builtins as B
from shapedsl import ir
from shapedsl.diagnostics import ResourceLimitError, Span, UserCodeError
from shapedsl import steps as STEPS
from shapedsl.ir import Scope
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.ops import LimitExceeded, Op, apply, check_size
from shapedsl.runtime.interp_expr import Expressions
from shapedsl.runtime.objects import (  # noqa: F401  (the names other modules import from here)
    _ALLOCATED, _CONTAINERS, _PY_ERRORS, GUARDED, Env, ModuleState, UserFunction, _pyerr, _Raised, bind_args, unbound_error)

_BREAK, _CONTINUE, _RETURN = object(), object(), object()
_UNSEEDED = object()


class Interpreter(Expressions):
    """One run: a call of a library function, a program or a sampler, under ``limits``."""

    def __init__(self, limits: Limits = DEFAULT_LIMITS, seed: Optional[int] = 0):
        self.limits = limits
        self.reset(seed)

    def reset(self, seed: Optional[int], _first=STEPS.FIRST_CHECK, _clock=time.monotonic) -> None:
        """Every field of a run as a new run starts (``shapedsl.backends.compiled.callplan`` reuses a runtime
        whose run ended normally for the next call under the same limits)."""
        limits = self.limits
        self._seed = seed
        self._rng = _UNSEEDED                 # made on first use: seeding costs ~9 us a call
        self.steps = 0
        self.cells = 0
        n = limits.steps + 1                  # Limits(steps=N) binds for small N
        self.next_check = n if n < _first else _first
        self.parts = 0
        self.depth = 0
        self.deadline = _clock() + limits.timeout_s
        self.env: Optional[Env] = None
        self.globals: dict = {}
        self.origin: Optional[str] = None
        self.trace: Optional[list] = None     # (function, bound arguments, result) of outermost library calls
        self.span: Optional[Span] = None      # the statement running; None before the first
        self.retval: Any = None

    @property
    def rng(self) -> Optional[random.Random]:
        if self._rng is _UNSEEDED:
            self._rng = random.Random(self._seed) if self._seed is not None else None
        return self._rng

    # ------------------------------------------------------------ budget (used by builtins too)
    def charge(self, n: int = 1) -> None:
        self.steps += n
        if self.steps >= self.next_check:
            self._check_budget()

    def _check_budget(self) -> None:
        if self.steps > self.limits.steps:
            raise LimitExceeded("steps", f"more than {self.limits.steps} interpreter steps")
        if time.monotonic() > self.deadline:
            raise LimitExceeded("timeout_s", f"call took longer than {self.limits.timeout_s} s")
        self.next_check = min(self.steps + STEPS.FIRST_CHECK, self.limits.steps + 1)

    def alloc(self, value):
        """Charge a new list, tuple, dict or string to the call's allocation budget, so that
        the total memory of a run is bounded in-process too (not just each object's size)."""
        t = type(value)
        if t is str:
            self.cells += (len(value) >> 3) + 1
        elif t in _CONTAINERS:
            self.cells += len(value) + 1
        else:
            return value
        if self.cells > self.limits.memory_cells:
            raise LimitExceeded("memory_cells", f"more than {self.limits.memory_cells} cells allocated in one call")
        return value

    def count_part(self) -> None:
        self.parts += 1
        if self.parts > self.limits.parts:
            raise LimitExceeded("parts", f"more than {self.limits.parts} parts")

    def current_origin(self) -> Optional[str]:
        return self.origin

    # ------------------------------------------------------------ entry points
    def run(self, fn: Any, args: list, kwargs: dict, call_name: str = ""):
        """Call ``fn`` and translate every failure into the public exceptions."""
        return self._guard(lambda: self.call_value(fn, list(args), dict(kwargs), self.span), call_name)

    def evaluate(self, expr, variables: dict, globals_: dict, what: str = "<expression>"):
        """Evaluate one IR expression with ``variables`` as its (only) local scope."""
        self.env, self.globals = Env(dict(variables), None), globals_
        return self._guard(lambda: self.eval(expr), what)

    def _guard(self, thunk, call_name: str):
        try:
            return thunk()
        except GUARDED as exc:
            raise self.public_error(exc, call_name) from None

    def public_error(self, exc: BaseException, call_name: str):
        """The public exception for one of :data:`GUARDED` that ended a run."""
        if isinstance(exc, _Raised):
            return UserCodeError(exc.type_name, exc.message, exc.span, call=call_name)
        if isinstance(exc, LimitExceeded):
            return ResourceLimitError(exc.resource, str(exc), self.span)
        if isinstance(exc, RecursionError):
            return ResourceLimitError("call_depth", "nesting too deep at run time", self.span)
        return ResourceLimitError("memory_mb", "out of memory", self.span)

    def init_module(self, module: ir.Module, globals_: dict) -> ModuleState:
        """Bind a module's functions and evaluate its constants, in source order."""
        state = ModuleState(module, globals_)
        self.globals = globals_
        items = [(f.span.line, 1, f) for f in module.functions.values()] + \
                [(c.span.line, 0, c) for c in module.constants]
        try:
            for _, _, item in sorted(items, key=lambda t: (t[0], t[1])):
                if isinstance(item, ir.FunctionDef):
                    globals_[item.name] = self.make_function(item, state, None)
                else:
                    self.span = item.span
                    self.s_Assign(item)
        except _Raised as exc:
            raise UserCodeError(exc.type_name, exc.message, exc.span, call="<module>") from None
        except LimitExceeded as exc:
            raise ResourceLimitError(exc.resource, str(exc), self.span) from None
        return state

    def make_function(self, defn: ir.FunctionDef, state: ModuleState, env: Optional[Env]) -> UserFunction:
        defaults = tuple(self.eval(p.default) for p in defn.params if p.default is not None)
        return UserFunction(defn, state, env, defaults)

    # ------------------------------------------------------------ calls
    def call_value(self, fn, args: list, kwargs: dict, span: Span):
        if isinstance(fn, UserFunction):
            return self.call_user(fn, args, kwargs, span)
        if isinstance(fn, B.Builtin):
            try:
                return self.alloc(fn.impl(self, args, kwargs))
            except (_Raised, LimitExceeded):
                raise
            except _PY_ERRORS as exc:
                raise _pyerr(exc, span) from None
        raise _Raised("TypeError", f"'{type(fn).__name__}' object is not callable", span)

    def call_user(self, fn: UserFunction, args: list, kwargs: dict, span: Span):
        d = fn.defn
        bound = bind_args(fn, args, kwargs, span)
        self.depth += 1
        if self.depth > self.limits.call_depth:
            self.depth -= 1
            raise LimitExceeded("call_depth", f"more than {self.limits.call_depth} nested calls")
        self.charge(STEPS.CALL)
        saved = (self.env, self.globals, self.origin)
        traced = self.trace is not None and self.origin is None and fn.is_library
        if traced:
            args_in = dict(bound)
        self.env, self.globals = Env(bound, fn.env), fn.module.globals
        if self.origin is None and fn.is_library:
            self.origin = d.name
        try:
            signal = self.exec_block(d.body)
            result = self.retval if signal is _RETURN else None
            if traced:     # a sampler's call of a library function: what a program is made of
                # a shallow copy: the caller may extend the returned list in place (parts += ...)
                self.trace.append((d.name, args_in, list(result) if isinstance(result, list) else result))
            return result
        finally:
            self.depth -= 1
            self.env, self.globals, self.origin = saved
            self.retval = None

    # ------------------------------------------------------------ statements
    def exec_block(self, stmts: tuple):
        for st in stmts:
            self.steps += STEPS.STATEMENT
            if self.steps >= self.next_check:
                self._check_budget()
            self.span = st.span
            signal = _EXEC[type(st)](self, st)
            if signal is not None:
                return signal
        return None

    def s_Assign(self, st: ir.Assign):
        value = self.eval(st.value)
        for t in st.targets:
            self.assign(t, value)

    def s_AugAssign(self, st: ir.AugAssign):
        t = st.target
        if isinstance(t, ir.Name):
            current = self.e_Name(t)
            value = self.eval(st.value)
            self.assign(t, self._inplace(st.op, current, value, st.span))
        else:
            container, index = self.eval(t.value), self.eval(t.index)
            try:
                current = container[index]
            except _PY_ERRORS as exc:
                raise _pyerr(exc, t.span) from None
            value = self.eval(st.value)
            result = self._inplace(st.op, current, value, st.span)
            try:
                container[index] = result
            except _PY_ERRORS as exc:
                raise _pyerr(exc, t.span) from None

    def _inplace(self, op: Op, current, value, span: Span):
        if type(current) is list and op is Op.ADD and not isinstance(value, (list, tuple, str, range, dict)):
            return self._extend_lazily(current, value, span)
        try:
            result = apply(op, (current, value), self.limits, inplace=True)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None
        if type(result) in _ALLOCATED:
            self.alloc(value if result is current else result)     # `lst += x` grows by len(x)
        return result

    def _extend_lazily(self, current: list, value, span: Span) -> list:
        """``lst += iterable`` as CPython's list.extend: item by item, so a generator over lst
        itself sees what it adds (CPython never ends; here the list or step limit stops it), and
        a non-iterable raises TypeError at the statement."""
        try:
            for item in B.iterate(self, value):
                if len(current) >= self.limits.list_length:
                    raise LimitExceeded("list_length", f"list longer than {self.limits.list_length} elements")
                current.append(item)
                self.cells += 1
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None
        self.alloc(None)
        if self.cells > self.limits.memory_cells:
            raise LimitExceeded("memory_cells", f"more than {self.limits.memory_cells} cells allocated in one call")
        return current

    def s_ExprStmt(self, st: ir.ExprStmt):
        self.eval(st.value)

    def s_If(self, st: ir.If):
        return self.exec_block(st.body if self.truth(self.eval(st.test), st.span) else st.orelse)

    def s_For(self, st: ir.For):
        iterable = self.eval(st.iter)
        try:
            for item in iterable:
                self.charge(STEPS.LOOP_TURN)
                self.assign(st.target, item)
                signal = self.exec_block(st.body)
                if signal is not None:
                    if signal is _BREAK:
                        return None
                    if signal is _RETURN:
                        return signal
        except _PY_ERRORS as exc:
            raise _pyerr(exc, st.span) from None
        return self.exec_block(st.orelse)

    def s_While(self, st: ir.While):
        while self.truth(self.eval(st.test), st.span):
            self.charge(STEPS.LOOP_TURN)
            signal = self.exec_block(st.body)
            if signal is not None:
                if signal is _BREAK:
                    return None
                if signal is _RETURN:
                    return signal
        return self.exec_block(st.orelse)

    def s_Break(self, st):
        return _BREAK

    def s_Continue(self, st):
        return _CONTINUE

    def s_Pass(self, st):
        return None

    def s_Return(self, st: ir.Return):
        self.retval = self.eval(st.value) if st.value is not None else None
        return _RETURN

    def s_Assert(self, st: ir.Assert):
        if not self.truth(self.eval(st.test), st.span):
            msg = self.eval(st.msg) if st.msg is not None else None
            raise _Raised("AssertionError", "" if msg is None else self._str(msg, st.span), st.span)

    def s_Raise(self, st: ir.Raise):
        raise self.user_exception(st.exc_class, [self.eval(a) for a in st.args], st.span)

    def user_exception(self, exc_class: str, args: list, span: Span) -> _Raised:
        """What ``raise exc_class(*args)`` raises."""
        for a in args:
            self.deep_check(a)
        try:
            message = str(getattr(_py, exc_class)(*args))
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None
        return _Raised(exc_class, message, span)

    def s_FunctionDef(self, st: ir.FunctionDef):
        self.env.vars[st.name] = self.make_function(st, ModuleState(None, self.globals), self.env)

    # ------------------------------------------------------------ targets
    def assign(self, t, value) -> None:
        kind = type(t)
        if kind is ir.Name:
            if t.scope is Scope.GLOBAL:
                self.globals[t.id] = value
            else:
                self.env.vars[t.id] = value
        elif kind is ir.TupleTarget:
            for sub, v in zip(t.elts, self.unpack(value, len(t.elts), t.span)):
                self.assign(sub, v)
        else:  # Subscript
            self.setitem(self.eval(t.value), self.eval(t.index), value, t.span)

    def unpack(self, value, n: int, span: Span):
        """The ``n`` items of ``a, b = value``, or CPython's error."""
        if isinstance(value, (list, tuple)):
            items = value
        else:
            try:
                items = list(B.iterate(self, value))
            except TypeError:
                raise _Raised("TypeError", f"cannot unpack non-iterable {type(value).__name__} object", span)
        if len(items) != n:
            msg = (f"too many values to unpack (expected {n})" if len(items) > n
                   else f"not enough values to unpack (expected {n}, got {len(items)})")
            raise _Raised("ValueError", msg, span)
        return items

    def setitem(self, container, index, value, span: Span) -> None:
        """``container[index] = value``: lists and dicts only."""
        try:
            if type(container) is list or type(container) is dict:
                if type(container) is dict:
                    self.key_check(index)
                container[index] = value
                if type(container) is dict:
                    check_size(container, self.limits)
            else:
                raise TypeError(f"'{type(container).__name__}' object does not support item assignment")
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None


_EXEC = {cls: getattr(Interpreter, f"s_{cls.__name__}") for cls in (
    ir.Assign, ir.AugAssign, ir.ExprStmt, ir.If, ir.For, ir.While, ir.Break, ir.Continue, ir.Pass,
    ir.Return, ir.Assert, ir.Raise, ir.FunctionDef)}
