"""A local OpenAI-compatible server on 127.0.0.1 for the real ``openai`` client.

It answers ``POST /v1/chat/completions`` from a cassette, a responder (the authoring tool playing
the model, told the step by the client's ``X-Shapedsl-Step`` header) or a fixed answer and can be told to
misbehave for the next requests: ``"429"``, ``"500"``, ``"400"``, ``"slow"`` (answers after
``slow_seconds``, or when the server closes), ``"garbage"`` (200 with a body that is not JSON), ``"nochoices"`` (JSON
without choices).  It counts requests and the most it had in flight at once."""
from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from shapedsl.llm.cassette import request_key


class FakeServer:
    def __init__(self):
        self.faults: list[str] = []
        self.cassette = None            # a Cassette opened for replay, or None
        self.responder = None           # a callable playing the model (llm/authoring.py's Author), or None
        self.answer = "```python\ndef f(CF: CoordFrame) -> List[Part]:\n    return []\n```"
        self.slow_seconds = 2.0
        self.closing = threading.Event()  # set by close(): a "slow" answer waits no longer
        self.retry_after = ""           # the Retry-After header of a "429" fault
        self.delay = 0.0
        self.requests: list[dict] = []
        self.in_flight = 0
        self.max_in_flight = 0
        self.lock = threading.Lock()
        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), self._handler())
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        self.thread.start()

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def close(self):
        self.closing.set()
        self.httpd.shutdown()
        self.httpd.server_close()

    def _handler(self):
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):      # quiet
                pass

            def _send(self, code: int, body: bytes, ctype: str = "application/json", headers: dict = {}):
                self.send_response(code)
                self.send_header("Content-Type", ctype)
                for k, v in headers.items():
                    self.send_header(k, v)
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                try:
                    self.wfile.write(body)
                except (BrokenPipeError, ConnectionResetError):
                    pass

            def do_POST(self):
                length = int(self.headers.get("Content-Length", "0"))
                body = json.loads(self.rfile.read(length) or b"{}")
                with server.lock:
                    server.requests.append(body)
                    fault = server.faults.pop(0) if server.faults else None
                    server.in_flight += 1
                    server.max_in_flight = max(server.max_in_flight, server.in_flight)
                try:
                    self._answer(body, fault)
                finally:
                    with server.lock:
                        server.in_flight -= 1

            def _answer(self, body: dict, fault):
                if server.delay:
                    time.sleep(server.delay)
                if fault == "429":
                    return self._send(429, b'{"error": {"message": "rate limited", "type": "rate_limit"}}',
                                      headers={"Retry-After": server.retry_after} if server.retry_after else {})
                if fault == "500":
                    return self._send(500, b'{"error": {"message": "internal error"}}')
                if fault == "400":
                    return self._send(400, b'{"error": {"message": "model not found"}}')
                if fault == "slow":
                    server.closing.wait(server.slow_seconds)
                if fault == "garbage":
                    return self._send(200, b"<html>this is not json", "application/json")
                if fault == "nochoices":
                    return self._send(200, b'{"id": "x", "object": "chat.completion", "created": 0, "model": "m"}')
                content, finish, usage = server.answer, "stop", {"prompt_tokens": 11, "completion_tokens": 7}
                if server.responder is not None:       # plays the model: (model, messages, params, tag) -> reply
                    params = {k: v for k, v in body.items() if k not in ("model", "messages")}
                    got = server.responder(body["model"], body["messages"], params, 0.0,
                                           self.headers.get("X-Shapedsl-Step", ""))
                    content, finish, usage = got["content"], got["finish_reason"], got["usage"]
                elif server.cassette is not None:
                    params = {k: v for k, v in body.items() if k not in ("model", "messages")}
                    hit = server.cassette.get(request_key(body["model"], body["messages"], params))
                    if hit is None:
                        return self._send(404, b'{"error": {"message": "not in the test cassette"}}')
                    content = hit["content"]
                reply = {"id": "chatcmpl-test", "object": "chat.completion", "created": 0, "model": body["model"],
                         "choices": [{"index": 0, "finish_reason": finish,
                                      "message": {"role": "assistant", "content": content}}],
                         "usage": dict(usage, total_tokens=sum(usage.values()))}
                return self._send(200, json.dumps(reply).encode())

        return Handler


@pytest.fixture
def server():
    s = FakeServer()
    try:
        yield s
    finally:
        s.close()


@pytest.fixture(scope="module")
def module_server():
    s = FakeServer()
    try:
        yield s
    finally:
        s.close()
