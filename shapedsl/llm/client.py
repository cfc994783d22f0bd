"""The one provider layer: OpenAI-compatible chat completions through the ``openai`` SDK.

:class:`LLMClient` adds what the pipeline needs around one ``chat.completions.create`` call:
bounded retries with exponential backoff (or the server's ``Retry-After``, capped) on 429,
5xx, timeouts, connection errors and malformed bodies; a limit on requests in flight; a per-run budget (calls and tokens, counted
from the ``usage`` fields); and the cassette (``--record`` / ``--replay``).  Everything that
can go wrong ends as an :class:`LLMError` with a one-line message; nothing is retried forever.
"""
from __future__ import annotations

import os
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Optional

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.llm.cassette import Cassette, CassetteError, canonical_request, request_key


class LLMError(ShapeDSLError):
    """The endpoint, the budget or the cassette stopped the run (a clear message, no traceback)."""


class BudgetExceeded(LLMError):
    pass


class _Transient(Exception):
    """A failure worth retrying (429, 5xx, timeout, connection, malformed body); ``wait``: the
    seconds the server asked for (``Retry-After``), if it did."""

    def __init__(self, message: str, wait: Optional[float] = None):
        super().__init__(message)
        self.wait = wait


def retry_after(exc) -> Optional[float]:
    """The seconds of a ``Retry-After`` header (a number; an HTTP date is ignored), if any."""
    try:
        value = exc.response.headers.get("retry-after")
        wait = float(value) if value is not None else None
    except (AttributeError, TypeError, ValueError):
        return None
    return wait if wait is not None and 0 <= wait < float("inf") else None


@dataclass(frozen=True)
class Reply:
    content: str
    finish_reason: str
    prompt_tokens: int
    completion_tokens: int
    from_cassette: bool


@dataclass
class ClientConfig:
    base_url: Optional[str] = None
    api_key: Optional[str] = None          # default: $OPENAI_API_KEY
    timeout: float = 120.0                 # seconds per request
    retries: int = 4                       # extra attempts after the first
    backoff: float = 1.0                   # first wait; doubles per retry
    backoff_max: float = 30.0
    concurrency: int = 4                   # requests in flight at once
    max_calls: Optional[int] = None
    max_tokens: Optional[int] = None       # prompt + completion tokens over the run


@dataclass
class Usage:
    calls: int = 0
    replayed: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    retries: int = 0
    by_stage: dict = field(default_factory=dict)

    @property
    def tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens


Transport = Callable[[str, list, dict, float, str], dict]   # model, messages, params, timeout, tag


def openai_transport(config: ClientConfig) -> Transport:
    """A transport over the real SDK (built lazily: replay never needs a key or the network)."""
    state: dict = {}
    lock = threading.Lock()

    def client():
        with lock:
            if "c" not in state:
                import openai
                key = config.api_key or os.environ.get("OPENAI_API_KEY")
                if not key:
                    if config.base_url:
                        key = "not-needed"      # local servers (vLLM, Ollama, llama.cpp) take any key
                    else:
                        raise LLMError("no API key: set OPENAI_API_KEY (or pass --base-url for a local server)")
                state["c"] = openai.OpenAI(api_key=key, base_url=config.base_url, max_retries=0,
                                           timeout=config.timeout)
            return state["c"]

    def send(model: str, messages: list, params: dict, timeout: float, tag: str = "") -> dict:
        import openai
        c = client()
        extra = {k: v for k, v in params.items() if k not in ("temperature", "max_tokens", "seed", "top_p")}
        std = {k: v for k, v in params.items() if k in ("temperature", "max_tokens", "seed", "top_p")}
        try:
            resp = c.chat.completions.create(model=model, messages=messages, timeout=timeout,
                                             extra_body=extra or None, extra_headers={"X-Shapedsl-Step": tag},
                                             **std)
        except openai.RateLimitError as exc:
            raise _Transient(f"429 rate limited: {_short(exc)}", retry_after(exc)) from None
        except openai.APITimeoutError:
            raise _Transient(f"timed out after {timeout:g} s") from None
        except openai.APIConnectionError as exc:
            raise _Transient(f"cannot connect to {config.base_url or 'api.openai.com'}: {_short(exc)}") from None
        except openai.APIStatusError as exc:
            if exc.status_code >= 500 or exc.status_code == 408:
                raise _Transient(f"HTTP {exc.status_code}: {_short(exc)}", retry_after(exc)) from None
            raise LLMError(f"the endpoint refused the request (HTTP {exc.status_code}): {_short(exc)}") from None
        except openai.APIResponseValidationError as exc:
            raise _Transient(f"malformed response body: {_short(exc)}") from None
        except (ValueError, TypeError) as exc:     # a body that is not JSON
            raise _Transient(f"malformed response body: {type(exc).__name__}: {_short(exc)}") from None
        return _reply_dict(resp)

    return send


def _short(exc: Exception, n: int = 200) -> str:
    s = " ".join(str(exc).split())
    return s if len(s) <= n else s[:n] + "..."


def _reply_dict(resp) -> dict:
    """The fields the pipeline uses, checked: anything else is a malformed body."""
    try:
        choice = resp.choices[0]
        content = choice.message.content
        finish = choice.finish_reason or "stop"
    except (AttributeError, IndexError, TypeError, KeyError):
        raise _Transient(f"malformed response body: no choices[0].message ({type(resp).__name__})") from None
    if not isinstance(content, str):
        if content is None and finish == "content_filter":
            raise LLMError("the model refused (finish_reason content_filter)")
        raise _Transient("malformed response body: choices[0].message.content is not a string")
    usage = getattr(resp, "usage", None)
    pt = getattr(usage, "prompt_tokens", 0) or 0
    ct = getattr(usage, "completion_tokens", 0) or 0
    return {"content": content, "finish_reason": str(finish),
            "usage": {"prompt_tokens": int(pt), "completion_tokens": int(ct)}}


class LLMClient:
    def __init__(self, config: ClientConfig = ClientConfig(), cassette: Optional[Cassette] = None,
                 transport: Optional[Transport] = None, sleep: Callable[[float], None] = time.sleep):
        self.config = config
        self.cassette = cassette
        self.replay = cassette is not None and cassette.mode == "replay"
        self.transport = transport or openai_transport(config)
        self.usage = Usage()
        self._lock = threading.Lock()
        self._slots = threading.BoundedSemaphore(max(1, config.concurrency))
        self._sleep = sleep

    def _charge(self, stage: str, reply: dict, replayed: bool) -> None:
        with self._lock:
            u = reply.get("usage") or {}
            self.usage.prompt_tokens += int(u.get("prompt_tokens", 0))
            self.usage.completion_tokens += int(u.get("completion_tokens", 0))
            self.usage.replayed += replayed
            s = self.usage.by_stage.setdefault(stage, [0, 0])
            s[0] += 1
            s[1] += int(u.get("prompt_tokens", 0)) + int(u.get("completion_tokens", 0))

    def _reserve(self) -> None:
        with self._lock:
            c = self.config
            if c.max_calls is not None and self.usage.calls >= c.max_calls:
                raise BudgetExceeded(f"budget spent: {self.usage.calls} calls made, --max-calls {c.max_calls}")
            if c.max_tokens is not None and self.usage.tokens >= c.max_tokens:
                raise BudgetExceeded(f"budget spent: {self.usage.tokens} tokens used, --max-tokens {c.max_tokens}")
            self.usage.calls += 1

    def chat(self, model: str, messages: list[dict], params: dict, tag: str) -> Reply:
        """One chat completion; ``tag`` names the step (stage/item/sample) in cassettes and errors."""
        if not model:
            raise LLMError(f"{tag}: no model configured for this stage (--model)")
        key = request_key(model, messages, params)
        stage = tag.split("/", 1)[0]
        self._reserve()
        if self.cassette is not None:
            hit = self.cassette.get(key)
            if hit is not None:
                self._charge(stage, hit, True)
                return _to_reply(hit, True)
            if self.replay:
                raise LLMError("--replay: " + self.cassette.miss_message(
                    key, tag, canonical_request(model, messages, params)))
        reply = self._send(model, messages, params, tag)
        if self.cassette is not None:
            try:
                self.cassette.put(key, tag, canonical_request(model, messages, params), reply)
            except (OSError, CassetteError) as exc:
                raise LLMError(f"cannot record {tag} in {self.cassette.root}: {exc}") from None
        self._charge(stage, reply, False)
        return _to_reply(reply, False)

    def _send(self, model: str, messages: list, params: dict, tag: str) -> dict:
        c = self.config
        wait = c.backoff
        last = ""
        asked: Optional[float] = None
        for attempt in range(c.retries + 1):
            if attempt:
                with self._lock:
                    self.usage.retries += 1
                # the server's Retry-After when it gave one, else exponential backoff; never past the cap
                self._sleep(min(asked if asked is not None else wait, c.backoff_max))
                wait *= 2
            with self._slots:
                try:
                    return self.transport(model, messages, params, c.timeout, tag)
                except _Transient as exc:
                    last, asked = str(exc), exc.wait
        raise LLMError(f"{tag}: the endpoint failed {c.retries + 1} times; last: {last}")


def _to_reply(d: dict, cached: bool) -> Reply:
    u = d.get("usage") or {}
    return Reply(d["content"], d.get("finish_reason", "stop"), int(u.get("prompt_tokens", 0)),
                 int(u.get("completion_tokens", 0)), cached)
