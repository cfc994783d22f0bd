"""One pipeline run: the output directory (which is the state), the client, the models per
stage, the settings, per-item records and a bounded parallel map.

Every item a stage finishes is recorded as ``pipeline/<stage>/<item>.json`` after its outputs
are written (all atomically), so a run that is killed resumes where it stopped: items with a
record are skipped, items without one are redone (their outputs overwritten)."""
from __future__ import annotations

import json
import re
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Optional

from shapedsl.llm.client import LLMClient, Reply
from shapedsl.atomic import write_atomic

STAGES = ("describe", "interface", "applications", "implementations", "validate", "sampler")


@dataclass
class Models:
    """The model of every stage (the paper's split: a reasoning model for the interface, the
    first application per shape and the implementations, a cheaper one for the others)."""
    default: str = ""
    describe: str = ""           # the VLM
    interface: str = ""
    apps_first: str = ""
    apps_extra: str = ""
    implementations: str = ""
    sampler: str = ""

    def of(self, stage: str) -> str:
        return getattr(self, stage) or self.default


@dataclass
class Settings:
    k_apps: int = 5
    k_impls: int = 4
    repair_rounds: int = 2
    sampler_rounds: int = 2
    sampler_samples: int = 200
    max_examples: int = 4
    temperature: float = 0.8
    max_tokens: int = 4096
    validate: dict = field(default_factory=dict)     # options for shapedsl validate


def params(settings: Settings, sample: Optional[int] = None) -> dict:
    p = {"temperature": settings.temperature, "max_tokens": settings.max_tokens}
    if sample is not None:
        p["seed"] = sample
    return p


_ITEM = re.compile(r"[^A-Za-z0-9_.-]+")


class Run:
    def __init__(self, out: Path, client: LLMClient, models: Models, settings: Settings,
                 progress: Callable[[str], None] = lambda s: None):
        self.out = Path(out)
        self.client = client
        self.models = models
        self.settings = settings
        self.progress = progress
        self.category = ""
        self._lock = threading.Lock()
        # the requests of a stage run concurrently; what is done with their answers (parsing,
        # checking, writing) runs one at a time, so shapedsl's caches see one caller at a time
        self.work = threading.Lock()
        self.started = time.perf_counter()

    # ------------------------------------------------------------------ state
    def record_path(self, stage: str, item: str) -> Path:
        return self.out / "pipeline" / stage / f"{_ITEM.sub('_', item)}.json"

    def done(self, stage: str, item: str) -> Optional[dict]:
        p = self.record_path(stage, item)
        if not p.is_file():
            return None
        try:
            return json.loads(p.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None              # a damaged record: redo the item

    def record(self, stage: str, item: str, data: dict) -> None:
        write_atomic(self.record_path(stage, item), json.dumps(data, indent=1, sort_keys=True) + "\n",
                     make_dirs=True)

    def write(self, rel: str, text: str) -> Path:
        path = self.out / rel
        write_atomic(path, text, make_dirs=True)
        return path

    # ------------------------------------------------------------------ calls
    def ask(self, tag: str, model_stage: str, messages: list, sample: Optional[int] = None) -> Reply:
        return self.client.chat(self.models.of(model_stage), messages, params(self.settings, sample), tag)

    def map(self, fn: Callable, items: Iterable, stage: str = "") -> list:
        """``fn`` over ``items`` with at most ``concurrency`` at once; results in input order.
        The first error stops new items and is raised once the running ones end.  With a
        ``stage``, progress is reported at every tenth of the items."""
        items = list(items)
        total, finished = len(items), [0]

        def counted(x):
            result = fn(x)
            with self._lock:
                finished[0] += 1
                n = finished[0]
            if stage and total >= 10 and n * 10 // total != (n - 1) * 10 // total:
                self.progress(f"[{stage}] {n}/{total}")
            return result
        workers = max(1, min(self.client.config.concurrency, total or 1))
        if workers == 1:
            return [counted(x) for x in items]
        stop = threading.Event()

        def guarded(x):
            if stop.is_set():
                return None
            try:
                return counted(x)
            except BaseException:
                stop.set()
                raise

        with ThreadPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(guarded, x) for x in items]
            results, first = [], None
            for f in futures:
                try:
                    results.append(f.result())
                except BaseException as exc:   # noqa: BLE001 - re-raised below
                    first = first or exc
                    results.append(None)
        if first is not None:
            raise first
        return results
