"""The provider layer with the real openai client against the local server (tests/llm/conftest.py)."""
import socket
import threading

import pytest

from shapedsl.llm.cassette import Cassette
from shapedsl.llm.client import BudgetExceeded, ClientConfig, LLMClient, LLMError
from shapedsl.llm.run import Models, Run, Settings

MSG = [{"role": "system", "content": "You are an expert procedural modeller."},
       {"role": "user", "content": "Write f."}]
P = {"temperature": 0.0, "max_tokens": 64}


def client(server, cassette=None, **kw):
    cfg = dict(base_url=server.base_url, api_key="test-key", timeout=5.0, retries=3, backoff=0.01, backoff_max=0.02)
    cfg.update(kw)
    return LLMClient(ClientConfig(**cfg), cassette)


def test_answer_through_the_real_sdk(server):
    c = client(server)
    reply = c.chat("m", MSG, P, "t/1")
    assert reply.content == server.answer and reply.finish_reason == "stop"
    assert (reply.prompt_tokens, reply.completion_tokens) == (11, 7)
    assert c.usage.calls == 1 and c.usage.tokens == 18
    sent = server.requests[0]
    assert sent["model"] == "m" and sent["messages"] == MSG and sent["temperature"] == 0.0 and sent["max_tokens"] == 64


@pytest.mark.parametrize("faults", [["429"], ["500"], ["429", "500", "500"], ["garbage"], ["nochoices"]])
def test_transient_failures_are_retried(server, faults):
    server.faults = list(faults)
    c = client(server)
    assert c.chat("m", MSG, P, "t/1").content == server.answer
    assert len(server.requests) == len(faults) + 1
    assert c.usage.retries == len(faults)


def test_slow_answer_times_out_and_is_retried(server):
    """The slow answer never comes within the timeout (it waits for the server to close); the
    retry's answer has a second, which a loaded machine answers a local request well within."""
    server.faults = ["slow"]
    server.slow_seconds = 60.0
    c = client(server, timeout=1.0)
    assert c.chat("m", MSG, P, "t/1").content == server.answer
    assert c.usage.retries == 1


def test_retries_are_bounded(server):
    server.faults = ["500"] * 10
    c = client(server, retries=2)
    with pytest.raises(LLMError, match=r"failed 3 times; last: HTTP 500"):
        c.chat("m", MSG, P, "t/1")
    assert len(server.requests) == 3


def test_garbage_forever_is_a_clear_error(server):
    server.faults = ["garbage"] * 10
    with pytest.raises(LLMError, match="malformed response body"):
        client(server, retries=1).chat("m", MSG, P, "t/1")
    assert len(server.requests) == 2


def test_refusal_is_not_retried(server):
    server.faults = ["400"]
    with pytest.raises(LLMError, match=r"refused the request \(HTTP 400\)"):
        client(server).chat("m", MSG, P, "t/1")
    assert len(server.requests) == 1


def test_wrong_endpoint_is_a_clear_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    c = LLMClient(ClientConfig(base_url=f"http://127.0.0.1:{port}/v1", api_key="k", retries=1, backoff=0.01))
    with pytest.raises(LLMError, match="cannot connect"):
        c.chat("m", MSG, P, "t/1")


def test_budget_of_calls_and_tokens(server):
    c = client(server, max_calls=2)
    c.chat("m", MSG, P, "t/1")
    c.chat("m", MSG, P, "t/2")
    with pytest.raises(BudgetExceeded, match="--max-calls 2"):
        c.chat("m", MSG, P, "t/3")
    assert len(server.requests) == 2
    c = client(server, max_tokens=20)
    c.chat("m", MSG, P, "t/1")      # 18 tokens
    c.chat("m", MSG, P, "t/2")      # 36 now
    with pytest.raises(BudgetExceeded, match="tokens"):
        c.chat("m", MSG, P, "t/3")


def test_concurrency_limit(server, tmp_path):
    server.delay = 0.15
    c = client(server, concurrency=2)
    r = Run(tmp_path, c, Models(default="m"), Settings())
    out = r.map(lambda i: c.chat("m", MSG, dict(P, seed=i), f"t/{i}").content, range(6))
    assert out == [server.answer] * 6
    assert server.max_in_flight <= 2 and len(server.requests) == 6


def test_record_then_replay_offline(server, tmp_path):
    rec = client(server, Cassette(tmp_path / "cas", "record"))
    first = rec.chat("m", MSG, P, "stage/item/0").content
    assert len(server.requests) == 1
    # the recorded cassette answers without any network: the transport must never be used
    def no_network(*a, **k):
        raise AssertionError("replay touched the network")
    rep = LLMClient(ClientConfig(), Cassette(tmp_path / "cas", "replay"), transport=no_network)
    assert rep.chat("m", MSG, P, "stage/item/0").content == first
    assert rep.usage.replayed == 1 and rep.usage.tokens == 18
    with pytest.raises(LLMError, match=r"stage/item/0 .* differs in: message 2 \(user\)"):
        rep.chat("m", MSG[:1] + [{"role": "user", "content": "Write g."}], P, "stage/item/0")
    assert rep.chat("m", MSG, P, "stage/other/0").content == first     # the tag is not part of the key
    with pytest.raises(LLMError, match="nothing was recorded for this step"):
        rep.chat("m", MSG[:1], P, "stage/other/0")
    with pytest.raises(LLMError, match="differs in: params"):
        rep.chat("m", MSG, dict(P, seed=3), "stage/item/0")


def test_replay_needs_an_existing_cassette(tmp_path):
    from shapedsl.llm.cassette import CassetteError
    with pytest.raises(CassetteError, match="no such cassette"):
        Cassette(tmp_path / "missing", "replay")


def test_images_are_keyed_by_pixels(tmp_path):
    """Two PNG encodings of the same pixels give the same key."""
    import base64
    import io

    from PIL import Image

    from shapedsl.llm.cassette import request_key
    im = Image.new("RGB", (8, 8), (10, 200, 30))
    urls = []
    for level in (0, 9):
        buf = io.BytesIO()
        im.save(buf, format="PNG", compress_level=level)
        urls.append("data:image/png;base64," + base64.b64encode(buf.getvalue()).decode())
    assert urls[0] != urls[1]
    keys = [request_key("v", [{"role": "user", "content": [{"type": "image_url", "image_url": {"url": u}}]}], {})
            for u in urls]
    assert keys[0] == keys[1]


def test_backoff_doubles_up_to_its_cap():
    from shapedsl.llm.client import _Transient
    waits, calls = [], []

    def flaky(model, messages, params, timeout, tag):
        calls.append(tag)
        if len(calls) < 5:
            raise _Transient("HTTP 503: busy")
        return {"content": "ok", "finish_reason": "stop", "usage": {"prompt_tokens": 1, "completion_tokens": 1}}
    c = LLMClient(ClientConfig(retries=4, backoff=1.0, backoff_max=3.0), transport=flaky, sleep=waits.append)
    assert c.chat("m", MSG, P, "t/1").content == "ok"
    assert waits == [1.0, 2.0, 3.0, 3.0] and c.usage.retries == 4 and c.usage.calls == 1


@pytest.mark.parametrize("header,want", [("0.05", 0.05), ("120", 0.5), ("Wed, 21 Oct 2015 07:28:00 GMT", 0.01)])
def test_retry_after_of_a_429_is_honoured_up_to_the_cap(server, header, want):
    server.faults, server.retry_after = ["429"], header
    waits = []
    c = LLMClient(ClientConfig(base_url=server.base_url, api_key="k", retries=2, backoff=0.01, backoff_max=0.5),
                  sleep=waits.append)
    assert c.chat("m", MSG, P, "t/1").content == server.answer
    assert waits == [want]


def test_map_reports_progress_by_tenths(tmp_path):
    lines = []
    r = Run(tmp_path, LLMClient(ClientConfig(concurrency=3), transport=lambda *a: None), Models(default="m"),
            Settings(), progress=lines.append)
    assert r.map(lambda x: x * 2, range(20), "stage") == [x * 2 for x in range(20)]
    assert lines == [f"[stage] {n}/20" for n in range(2, 21, 2)]
    with pytest.raises(ZeroDivisionError):
        r.map(lambda x: 1 / (x - 3), range(8))
