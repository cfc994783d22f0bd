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
from shapedsl.values import ATTRIBUTES, CoordFrame, Part

_CONTAINERS = (list, tuple, dict)
_ALLOCATED = (list, tuple, dict, str)
_PY_ERRORS = (ArithmeticError, ValueError, TypeError, LookupError, AttributeError, AssertionError,
              NameError, RuntimeError)
_BREAK, _CONTINUE, _RETURN = object(), object(), object()
_UNSEEDED = object()


class _Raised(Exception):
    """A user-level exception in flight: CPython class name, message, where."""

    def __init__(self, type_name: str, message: str, span: Span):
        super().__init__(message)
        self.type_name, self.message, self.span = type_name, message, span


GUARDED = (_Raised, LimitExceeded, RecursionError, MemoryError)   # what ends a run, made public by _guard


class Env:
    __slots__ = ("vars", "parent")

    def __init__(self, vars: dict, parent: Optional["Env"]):
        self.vars, self.parent = vars, parent


class ModuleState:
    """A loaded module: its globals (functions, constants, facades, imported names)."""

    def __init__(self, module: ir.Module, globals_: dict):
        self.module = module
        self.globals = globals_
        self.types = None         # shapedsl.analysis.typeinfer.ModuleTypes: the loader's (compiled_spec infers it if absent)


class UserFunction:
    __slots__ = ("defn", "module", "env", "defaults", "is_library")

    def __init__(self, defn: ir.FunctionDef, module: ModuleState, env: Optional[Env], defaults: tuple):
        self.defn, self.module, self.env, self.defaults = defn, module, env, defaults
        # parts are attributed to the outermost library function below a program or sampler
        self.is_library = defn.kind == "library"

    @property
    def name(self) -> str:
        return self.defn.name

    def __repr__(self) -> str:
        return f"<function {self.defn.name}>"


def _pyerr(exc: BaseException, span: Span) -> _Raised:
    if isinstance(exc, RecursionError):
        raise LimitExceeded("call_depth", "nesting too deep at run time")
    return _Raised(type(exc).__name__, str(exc), span)


def unbound_error(name: str, depth: int, span: Span) -> _Raised:
    """Reading a local (``depth`` 0) or enclosing variable that has no value yet."""
    if depth == 0:
        return _Raised("UnboundLocalError", f"cannot access local variable '{name}' "
                       "where it is not associated with a value", span)
    return _Raised("NameError", f"cannot access free variable '{name}' where it is not "
                   "associated with a value in enclosing scope", span)


def bind_args(fn: UserFunction, args: list, kwargs: dict, span: Span) -> dict:
    """Bind a call's arguments to ``fn``'s parameters (defaults filled in), as CPython does,
    raising its TypeError for a bad call."""
    d = fn.defn
    params = d.params
    if len(args) > len(params):
        raise _Raised("TypeError", f"{d.name}() takes {len(params)} positional argument"
                      f"{'s' if len(params) != 1 else ''} but {len(args)} were given", span)
    bound = {p.name: a for p, a in zip(params, args)}
    for k, v in kwargs.items():
        if not any(p.name == k for p in params):
            raise _Raised("TypeError", f"{d.name}() got an unexpected keyword argument '{k}'", span)
        if k in bound:
            raise _Raised("TypeError", f"{d.name}() got multiple values for argument '{k}'", span)
        bound[k] = v
    n_required = len(params) - len(fn.defaults)
    missing = [p.name for p in params[:n_required] if p.name not in bound]
    if missing:
        raise _Raised("TypeError", f"{d.name}() missing {len(missing)} required positional argument"
                      f"{'s' if len(missing) > 1 else ''}: " + " and ".join(f"'{m}'" for m in missing), span)
    for p, default in zip(params[n_required:], fn.defaults):
        bound.setdefault(p.name, default)
    return bound


class Interpreter:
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

    # ------------------------------------------------------------ expressions
    def eval(self, node):
        return _EVAL[type(node)](self, node)

    def truth(self, value, span: Span) -> bool:
        try:
            return bool(value)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def _str(self, value, span: Span) -> str:
        self.deep_check(value)
        try:
            return check_size(str(value), self.limits)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def e_Const(self, node):
        return node.value

    def e_Name(self, node: ir.Name):
        scope = node.scope
        if scope is Scope.LOCAL:
            env = self.env
            for _ in range(node.depth):
                env = env.parent
            try:
                return env.vars[node.id]
            except KeyError:
                raise unbound_error(node.id, node.depth, node.span) from None
        if scope is Scope.GLOBAL:
            try:
                return self.globals[node.id]
            except KeyError:
                raise _Raised("NameError", f"name '{node.id}' is not defined", node.span) from None
        return B.FUNCTIONS[node.id]

    def e_BinOp(self, node: ir.BinOp):
        # a + b + c + ... is a left-deep chain: walk its spine iteratively (same order as
        # CPython: the leftmost operand first, then each right operand), so long sums
        # never exhaust the Python stack
        spine = []
        while type(node) is ir.BinOp:
            spine.append(node)
            node = node.left
        acc = self.eval(node)
        for n in reversed(spine):
            b = self.eval(n.right)
            try:
                acc = apply(n.op, (acc, b), self.limits)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, n.span) from None
            if type(acc) in _ALLOCATED:
                self.alloc(acc)
        return acc

    def deep_check(self, value) -> None:
        """Walk a value's nested containers (iteratively, charging a step per item) before
        CPython's C code walks them: aliased structures like [[[0]*1000]*1000]*1000 would
        otherwise make str(), == or hashing run for hours, and deep nesting crash the C stack."""
        if type(value) not in _CONTAINERS:
            return
        stack = [(value, 1)]
        while stack:
            v, depth = stack.pop()
            if depth > self.limits.value_depth:
                raise LimitExceeded("value_depth", f"values nested more than {self.limits.value_depth} deep")
            items = v.values() if type(v) is dict else v
            self.charge(len(v) + (len(v) if type(v) is dict else 0))
            for item in (list(v.keys()) + list(items)) if type(v) is dict else items:
                if type(item) in _CONTAINERS:
                    stack.append((item, depth + 1))

    def key_check(self, key) -> None:
        """A value CPython is about to hash and compare as a dict key (``d[k]``, ``d.get(k)``,
        a dict display or comprehension, ``dict(pairs)``): a tuple doubled 60 times hashes for
        ever in C, so its graph is charged first."""
        if type(key) in _CONTAINERS:
            self.deep_check(key)

    def e_UnaryOp(self, node: ir.UnaryOp):
        v = self.eval(node.operand)
        if node.op is Op.NOT:
            return not self.truth(v, node.span)
        try:
            return apply(node.op, (v,), self.limits)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, node.span) from None

    def e_Compare(self, node: ir.Compare):
        left = self.eval(node.left)
        result = True
        for op, comp in zip(node.ops, node.comparators):
            right = self.eval(comp)
            if type(left) in _CONTAINERS or type(right) in _CONTAINERS:
                self.deep_check(left)
                self.deep_check(right)
            try:
                result = apply(op, (left, right), self.limits)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, node.span) from None
            if not self.truth(result, node.span):
                return result
            left = right
        return result

    def e_BoolOp(self, node: ir.BoolOp):
        value = None
        for v in node.values:
            value = self.eval(v)
            truth = self.truth(value, node.span)
            if node.is_and and not truth or not node.is_and and truth:
                return value
        return value

    def e_IfExp(self, node: ir.IfExp):
        return self.eval(node.body if self.truth(self.eval(node.test), node.span) else node.orelse)

    def e_Call(self, node: ir.Call):
        f = node.func
        if type(f) is ir.Attribute:
            recv = self.eval(f.value)
            if isinstance(recv, B.Facade):
                fn = recv.attrs[f.attr]
            else:
                table = B.METHODS.get(type(recv))
                impl = table.get(f.attr) if table else None
                if impl is None:
                    fn = self._getattr(recv, f.attr, f.span)
                else:
                    args = [self.eval(a) for a in node.args]
                    kwargs = {k.name: self.eval(k.value) for k in node.keywords}
                    return self.call_method(impl, recv, f.attr, args, kwargs, node.span)
        else:
            fn = self.eval(f)
        args = [self.eval(a) for a in node.args]
        kwargs = {k.name: self.eval(k.value) for k in node.keywords}
        return self.call_value(fn, args, kwargs, node.span)

    def call_method(self, impl, recv, attr: str, args: list, kwargs: dict, span: Span):
        """A method of a built-in value (``impl`` from ``builtins.METHODS``), its growth charged."""
        try:
            result = impl(self, recv, args, kwargs)
            if result is None and type(recv) is list and attr in ("append", "insert"):
                self.cells += 1
            elif result is None and type(recv) is list and attr == "extend" and args \
                    and hasattr(args[0], "__len__"):
                self.cells += len(args[0])
            return self.alloc(result)
        except (_Raised, LimitExceeded):
            raise
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def _getattr(self, recv, attr: str, span: Span):
        if isinstance(recv, B.Facade):
            return recv.attrs[attr]
        allowed = ATTRIBUTES.get(type(recv))
        if allowed is not None and attr in allowed:
            return getattr(recv, attr)
        raise _Raised("AttributeError", f"'{type(recv).__name__}' object has no attribute '{attr}'", span)

    def e_Attribute(self, node: ir.Attribute):
        return self._getattr(self.eval(node.value), node.attr, node.span)

    def e_Subscript(self, node: ir.Subscript):
        return self.subscript(self.eval(node.value), self.eval(node.index), node.span)

    def subscript(self, value, index, span: Span):
        try:
            if isinstance(value, (Part, CoordFrame, B.Builtin, B.Facade, UserFunction)):
                raise TypeError(f"'{type(value).__name__}' object is not subscriptable")
            if type(value) is dict:
                self.key_check(index)
            result = value[index]
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None
        if type(index) is slice and isinstance(result, (list, tuple, str)):
            self.charge(len(result))
            self.alloc(result)
        return result

    def e_Slice(self, node: ir.Slice):
        return slice(*(self.eval(x) if x is not None else None for x in (node.lower, node.upper, node.step)))

    def e_ListExpr(self, node: ir.ListExpr):
        return self.alloc([self.eval(e) for e in node.elts])

    def e_TupleExpr(self, node: ir.TupleExpr):
        return self.alloc(tuple(self.eval(e) for e in node.elts))

    def e_DictExpr(self, node: ir.DictExpr):
        out = {}
        for k, v in zip(node.keys, node.values):
            key = self.eval(k)
            value = self.eval(v)
            self.key_check(key)
            try:
                out[key] = value
            except _PY_ERRORS as exc:
                raise _pyerr(exc, k.span) from None
        return out

    def e_Comprehension(self, node: ir.Comprehension):
        gens = node.generators
        first = self.eval(gens[0].iter)          # evaluated in the enclosing scope, eagerly
        try:
            first_iter = iter(first)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, gens[0].span) from None
        scope = Env({}, self.env)
        if node.kind is ir.CompKind.GEN:
            return self._generate(node, first_iter, scope)
        out: Any = {} if node.kind is ir.CompKind.DICT else []
        for item in self._produce(node, first_iter, scope):
            if node.kind is ir.CompKind.DICT:
                self.key_check(item[0])
                try:
                    out[item[0]] = item[1]
                except _PY_ERRORS as exc:
                    raise _pyerr(exc, node.span) from None
            else:
                out.append(item)
        return self.alloc(check_size(out, self.limits))

    def _generate(self, node, first_iter, scope):
        # A generator expression runs lazily, like CPython's, and restores the caller's scope
        # between items, since the consumer (sum, any, ...) runs in between.
        it = self._produce(node, first_iter, scope)
        while True:
            try:
                yield next(it)
            except StopIteration:
                return

    def _produce(self, node: ir.Comprehension, first_iter, scope: Env, level: int = 0):
        gen = node.generators[level]
        iterator = first_iter if level == 0 else None
        if iterator is None:
            saved = self.env
            self.env = scope
            try:
                iterable = self.eval(gen.iter)
            finally:
                self.env = saved
            try:
                iterator = iter(iterable)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, gen.span) from None
        last = level == len(node.generators) - 1
        while True:
            try:
                item = next(iterator)
            except StopIteration:
                return
            except _PY_ERRORS as exc:
                raise _pyerr(exc, gen.span) from None
            self.charge(STEPS.LOOP_TURN)
            saved = self.env
            self.env = scope
            try:
                self.assign(gen.target, item)
                if not all(self.truth(self.eval(c), gen.span) for c in gen.ifs):
                    continue
                if not last:
                    produced = None
                else:
                    produced = ((self.eval(node.elt), self.eval(node.value))
                                if node.kind is ir.CompKind.DICT else self.eval(node.elt))
            finally:
                self.env = saved
            if last:
                yield produced
            else:
                yield from self._produce(node, None, scope, level + 1)

    def e_FString(self, node: ir.FString):
        out = []
        for part in node.parts:
            if type(part) is str:
                out.append(part)
                continue
            out.append(self.format_value(self.eval(part.value), part.conversion, part.spec, part.span))
        return self.alloc(check_size("".join(out), self.limits))

    def format_value(self, value, conversion: str, spec: str, span: Span) -> str:
        """One ``{value!conversion:spec}`` of an f-string."""
        value = B.plain(value)
        self.deep_check(value)
        try:
            if conversion == "r":
                value = repr(value)
            elif conversion == "s":
                value = str(value)
            elif conversion == "a":
                value = ascii(value)
            _check_spec(spec, self.limits)
            return format(value, spec)
        except LimitExceeded:
            raise
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None


def _check_spec(spec: str, limits: Limits) -> None:
    digits = "".join(c if c.isdigit() else " " for c in spec).split()
    if any(len(d) > 6 or int(d) > limits.string_length for d in digits):
        raise LimitExceeded("string_length", f"format spec {spec!r} asks for too wide a field")


_EXEC = {cls: getattr(Interpreter, f"s_{cls.__name__}") for cls in (
    ir.Assign, ir.AugAssign, ir.ExprStmt, ir.If, ir.For, ir.While, ir.Break, ir.Continue, ir.Pass,
    ir.Return, ir.Assert, ir.Raise, ir.FunctionDef)}
_EVAL = {cls: getattr(Interpreter, f"e_{cls.__name__}") for cls in (
    ir.Const, ir.Name, ir.BinOp, ir.UnaryOp, ir.Compare, ir.BoolOp, ir.IfExp, ir.Call, ir.Attribute,
    ir.Subscript, ir.Slice, ir.ListExpr, ir.TupleExpr, ir.DictExpr, ir.Comprehension, ir.FString)}
