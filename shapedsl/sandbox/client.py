"""The parent side of the worker process: spawn it with rlimits, send one request at a time,
read the answer under a deadline and a size cap, kill and replace a worker that overruns."""
from __future__ import annotations

import json
import os
import resource
import select
import signal
import subprocess
import sys
import time
from typing import Optional

from shapedsl.diagnostics import (InvalidOutputError, ResourceLimitError, ShapeDSLError, Span,
                                  UserCodeError)
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.runtime.boundary import parts_from_wire

MAX_ANSWER = 8 * 1024 * 1024
STARTUP_S = 60.0          # interpreter start + imports of a fresh worker


def _rlimits(memory_mb: int):
    def apply():
        os.setsid()
        mem = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
        resource.setrlimit(resource.RLIMIT_CPU, (300, 300))        # the worker's lifetime budget
        resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))          # no file can be written
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


class Worker:
    def __init__(self, memory_mb: int):
        self.memory_mb = memory_mb
        self.proc: Optional[subprocess.Popen] = None

    def _start(self) -> subprocess.Popen:
        env = {"PATH": "/usr/bin:/bin", "PYTHONHASHSEED": "0", "LANG": "C.UTF-8", "SHAPEDSL_NO_FILE_CACHE": "1"}
        # numba/numpy would try to start threads: keep the worker single-threaded
        env.update({"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"})
        return subprocess.Popen([sys.executable, "-I", "-m", "shapedsl.sandbox.worker"],
                                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                close_fds=True, env=env, cwd="/", preexec_fn=_rlimits(self.memory_mb))

    def kill(self) -> None:
        if self.proc is not None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
            self.proc.wait()
            self.proc = None

    def _read_line(self, deadline: float, what: str) -> bytes:
        """One answer line from the worker before ``deadline``; the worker is killed otherwise."""
        proc = self.proc
        buf = bytearray()
        fd = proc.stdout.fileno()
        while not buf.endswith(b"\n"):
            left = deadline - time.monotonic()
            if left <= 0:
                self.kill()
                raise ResourceLimitError("timeout_s", f"{what} (worker killed)")
            ready, _, _ = select.select([fd], [], [], left)
            if not ready:
                continue
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                code = proc.wait()
                self.proc = None
                raise ResourceLimitError("memory_mb", f"the worker process died (status {code})")
            buf += chunk
            if len(buf) > MAX_ANSWER:
                self.kill()
                raise ResourceLimitError("parts", "the worker's answer is too large")
        return bytes(buf)

    def ensure_started(self) -> None:
        if self.proc is None or self.proc.poll() is not None:
            self.proc = self._start()
            # the interpreter start and imports are not the call's time: the worker says when
            # it is ready (a loaded machine can take seconds), then the call's deadline starts
            if self._read_line(time.monotonic() + STARTUP_S, "the worker did not start") != b"ready\n":
                self.kill()
                raise ShapeDSLError("the worker did not start")

    def request(self, req: dict, timeout_s: float) -> dict:
        self.ensure_started()
        proc = self.proc
        try:
            proc.stdin.write((json.dumps(req) + "\n").encode())
            proc.stdin.flush()
        except BrokenPipeError:
            self.kill()
            raise ResourceLimitError("memory_mb", "the worker process died") from None
        buf = self._read_line(time.monotonic() + timeout_s + 1.0,      # + loading the library
                              f"call took longer than {timeout_s} s")
        try:
            return json.loads(buf.decode("utf-8"))
        except ValueError:
            self.kill()
            raise ShapeDSLError("the worker sent a malformed answer") from None


_WORKERS: dict[int, Worker] = {}


def worker_for(limits: Limits) -> Worker:
    """The worker process that serves calls under ``limits`` (one per memory limit)."""
    return _WORKERS.setdefault(limits.memory_mb, Worker(limits.memory_mb))


def call(mode: str, source: str, filename: str, function: str, args: list, kwargs: dict, seed: int,
         limits: Limits = DEFAULT_LIMITS, search_dirs: tuple = ()) -> list:
    """Run one call in the worker; returns a list of shapedsl Parts or raises the usual errors."""
    from shapedsl.values import CoordFrame
    worker = worker_for(limits)
    wire_args = [{"frame": list(a.as_tuple())} if isinstance(a, CoordFrame) else a for a in args]
    req = {"mode": mode, "source": source, "filename": filename, "function": function,
           "args": wire_args, "kwargs": kwargs, "seed": seed,
           "search_dirs": [os.path.abspath(str(d)) for d in search_dirs],
           "limits": {k: getattr(limits, k) for k in limits.__dataclass_fields__}}
    ans = worker.request(req, limits.timeout_s)
    if ans.get("ok"):
        return parts_from_wire(ans.get("parts"), function, limits=limits)
    kind = ans.get("kind")
    msg = str(ans.get("message", ""))[:2000]
    if kind == "user":
        line = ans.get("line")
        span = Span(filename, int(line), 1) if isinstance(line, int) else None
        raise UserCodeError(str(ans.get("error_type", "Exception"))[:100], msg, span, call=function)
    if kind == "limit":
        res = ans.get("resource") if ans.get("resource") in Limits.__dataclass_fields__ else "memory_mb"
        raise ResourceLimitError(res, msg)
    if kind == "invalid":
        raise InvalidOutputError(msg if msg.startswith(f"{function}()") else f"{function}(): {msg}")
    raise ShapeDSLError(f"{function}(): {msg}")
