"""Forked runs of the security suite (used by security_harness.py and test_security.py): each
case in a child process of its own, killed on a wall-clock deadline, its report pickled back,
and the CPU clock a case's time is measured on.

The time a case may take is CPU time (``cpu_seconds``): the work its compile and calls do,
which a loaded machine does not stretch.  The wall clock only kills a child that hangs, on a
deadline far beyond what a case may use, so that a busy machine never turns a pass into a
kill.
"""
from __future__ import annotations

import faulthandler
import gc
import os
import pickle
import resource
import select
import signal
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

ADDRESS_SPACE_HEADROOM = 1 << 30  # RLIMIT_AS above the child's size at fork: protects the host
_TICK = os.sysconf("SC_CLK_TCK")


def proc_status(key: str) -> int:
    """A field of /proc/self/status in kB (VmSize, VmRSS, VmHWM)."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return 0


def _live_children() -> list[int]:
    pids: list[int] = []
    for tid in os.listdir("/proc/self/task"):
        try:
            with open(f"/proc/self/task/{tid}/children") as fh:
                pids += [int(p) for p in fh.read().split()]
        except OSError:           # the thread ended meanwhile
            pass
    return pids


def _proc_cpu(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            fields = fh.read().rsplit(")", 1)[1].split()
    except OSError:               # it ended meanwhile (and is then in RUSAGE_CHILDREN once reaped)
        return 0.0
    return (int(fields[11]) + int(fields[12])) / _TICK     # utime, stime


def cpu_seconds() -> float:
    """CPU seconds used by this process, its reaped children and its live ones (the worker a
    call runs in): a case's work, wherever it runs, and not the machine's load."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + ru.ru_utime + ru.ru_stime + sum(map(_proc_cpu, _live_children()))


@dataclass
class Job:
    key: Any
    pid: int
    rfd: int
    start: float
    deadline: float
    capdir: Path
    workdir: Path
    chunks: list = field(default_factory=list)


@dataclass
class Finished:
    status: str                       # done | killed | signal | exit | nodata
    payload: Any
    wall: float
    stdout: bytes
    stderr: bytes
    detail: str = ""


def spawn(key, fn: Callable[[], Any], capdir: Path, workdir: Path, timeout: float,
          close_fds: tuple = ()) -> Job:
    capdir.mkdir(parents=True, exist_ok=True)
    workdir.mkdir(parents=True, exist_ok=True)
    out_path, err_path = capdir / "stdout", capdir / "stderr"
    r, w = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # ------------------------------------------------ child
        code = 0
        try:
            faulthandler.disable()  # a crash is reported by the parent, not dumped on the terminal
            os.close(r)
            for fd in close_fds:
                try:
                    os.close(fd)
                except OSError:
                    pass
            for fd, path in ((1, out_path), (2, err_path)):
                tmp = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                os.dup2(tmp, fd)
                os.close(tmp)
            os.chdir(workdir)
            size = proc_status("VmSize") * 1024
            try:
                resource.setrlimit(resource.RLIMIT_AS, (size + ADDRESS_SPACE_HEADROOM,) * 2)
            except (ValueError, OSError):
                pass
            try:
                payload = ("done", fn())
            except BaseException:  # noqa: BLE001 - a bug in the harness itself
                payload = ("harness-error", traceback.format_exc())
            data = pickle.dumps(payload)
            view = memoryview(data)
            while view:
                n = os.write(w, view[:1 << 16])
                view = view[n:]
        except BaseException:  # noqa: BLE001
            code = 3
        finally:
            os._exit(code)
    os.close(w)  # --------------------------------------------------- parent
    now = time.monotonic()
    return Job(key, pid, r, now, now + timeout, capdir, workdir)


def _finish(job: Job, killed: bool) -> Finished:
    if killed:
        try:
            os.kill(job.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    _, status = os.waitpid(job.pid, 0)
    os.close(job.rfd)
    wall = time.monotonic() - job.start
    out = (job.capdir / "stdout").read_bytes() if (job.capdir / "stdout").exists() else b""
    err = (job.capdir / "stderr").read_bytes() if (job.capdir / "stderr").exists() else b""
    if killed:
        return Finished("killed", None, wall, out, err, f"still running after {wall:.1f} s: killed")
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        return Finished("signal", None, wall, out, err, f"child process died of signal {sig} ({signal.Signals(sig).name})")
    data = b"".join(job.chunks)
    if not data:
        return Finished("nodata", None, wall, out, err, f"child exited with status {os.WEXITSTATUS(status)} and no report")
    tag, payload = pickle.loads(data)
    if tag != "done":
        return Finished("exit", None, wall, out, err, f"harness error in child:\n{payload}")
    return Finished("done", payload, wall, out, err)


def run_jobs(items: list[tuple[Any, Callable[[], Any]]], base: Path, jobs: int, timeout) -> dict:
    """Run fn() for each (key, fn) in forked children, at most `jobs` at a time; ``timeout`` is
    seconds, or a function of the key giving them."""
    # the parent's heap, garbage included (a Popen's pipes), is frozen: no collection in a child
    # frees it mid-run (which would look like the case's doing), and a child's gc.collect()
    # walks only what was made since, not every inherited page
    gc.freeze()
    try:
        return _run_jobs(list(items), base, jobs, timeout)
    finally:
        gc.unfreeze()


def _run_jobs(pending: list, base: Path, jobs: int, timeout) -> dict:
    running: dict[int, Job] = {}
    done: dict = {}
    n = 0
    while pending or running:
        while pending and len(running) < jobs:
            key, fn = pending.pop(0)
            n += 1
            job = spawn(key, fn, base / f"cap{n}", base / f"work{n}", timeout(key) if callable(timeout) else timeout,
                        close_fds=tuple(j.rfd for j in running.values()))
            running[job.rfd] = job
        wait = max(0.0, min(j.deadline for j in running.values()) - time.monotonic())
        ready, _, _ = select.select(list(running), [], [], wait)
        for fd in ready:
            job = running[fd]
            chunk = os.read(fd, 1 << 20)
            if chunk:
                job.chunks.append(chunk)
            else:
                done[job.key] = (_finish(running.pop(fd), killed=False), job.workdir)
        now = time.monotonic()
        for fd in [fd for fd, j in running.items() if j.deadline <= now]:
            job = running.pop(fd)
            done[job.key] = (_finish(job, killed=True), job.workdir)
    return done
