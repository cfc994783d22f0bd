"""Record and replay of chat-completion requests.

A request is keyed by the SHA-256 of its canonical JSON: the model, the messages and the
sampling parameters (sorted keys, no whitespace).  Images travel as PNG data URLs; in the key
each one is replaced by the hash of its decoded pixels, so a key does not depend on the zlib
build that compressed the PNG.

A cassette is a directory:

- ``<tag>.<key12>.json``: one entry per request: its tag (which stage and item asked, for
  people; not part of the key), the full key, the request (model, parameters, messages; a
  message text of at least ``BLOB_MIN`` characters by its hash ``@sha:<16 hex>`` only, since
  the prompts are rebuilt from the code and the inputs; images by their pixel hash) and the
  response (content, finish reason, token usage);
- ``blobs/<sha16>.txt.gz``: response texts of at least ``BLOB_MIN`` characters, gzip with a
  zero timestamp, shared by every entry that received the same text (``zcat`` shows them).

The message hashes are enough to say which message of a request changed when a replayed
request is not in the cassette, and keep a cassette small (a whole chair run is a few hundred
KB).

Writes are atomic; the same cassette always gives the same responses.
"""
from __future__ import annotations

import base64
import gzip
import hashlib
import io
import json
import re
import threading
from pathlib import Path
from typing import Any, Optional

from shapedsl.atomic import write_atomic

KEY_VERSION = 1
BLOB_MIN = 400
_SAFE = re.compile(r"[^A-Za-z0-9_.-]+")


class CassetteError(Exception):
    """A cassette that cannot be read, or a request it does not hold."""


def _pixel_hash(url: str) -> str:
    """``png:<sha>`` of the decoded RGBA pixels of a data URL (its bytes when PIL is missing)."""
    head, _, data = url.partition(",")
    raw = base64.b64decode(data) if ";base64" in head else data.encode()
    try:
        from PIL import Image
        with Image.open(io.BytesIO(raw)) as im:
            im = im.convert("RGBA")
            h = hashlib.sha256(f"{im.size[0]}x{im.size[1]}".encode() + im.tobytes())
        return "pixels:" + h.hexdigest()
    except Exception:
        return "bytes:" + hashlib.sha256(raw).hexdigest()


def _canonical_content(content: Any) -> Any:
    if isinstance(content, str):
        return content
    out = []
    for part in content:
        if part.get("type") == "image_url":
            url = part["image_url"]["url"]
            out.append({"type": "image", "image": _pixel_hash(url) if url.startswith("data:") else url})
        else:
            out.append(dict(part))
    return out


def canonical_request(model: str, messages: list[dict], params: dict) -> dict:
    return {"v": KEY_VERSION, "model": model, "params": dict(sorted(params.items())),
            "messages": [{"role": m["role"], "content": _canonical_content(m["content"])} for m in messages]}


def request_key(model: str, messages: list[dict], params: dict) -> str:
    text = json.dumps(canonical_request(model, messages, params), sort_keys=True, separators=(",", ":"),
                      ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _write_bytes(path: Path, data: bytes) -> None:
    write_atomic(path, data, make_dirs=True)


def _gz(text: str) -> bytes:
    buf = io.BytesIO()
    with gzip.GzipFile(fileobj=buf, mode="wb", mtime=0, filename="") as fh:
        fh.write(text.encode("utf-8"))
    return buf.getvalue()


class Cassette:
    """A cassette directory opened for replay (read only) or for recording (read and add)."""

    def __init__(self, root: str | Path, mode: str):
        if mode not in ("record", "replay"):
            raise ValueError(mode)
        self.root = Path(root)
        self.mode = mode
        self._lock = threading.Lock()
        self._by_key: dict[str, Path] = {}
        self._by_tag: dict[str, list[Path]] = {}
        if mode == "replay" and not self.root.is_dir():
            raise CassetteError(f"{self.root}: no such cassette directory (--replay needs one written by --record)")
        if self.root.is_dir():
            for p in sorted(self.root.glob("*.json")):
                try:
                    entry = json.loads(p.read_text(encoding="utf-8"))
                    key, tag = entry["key"], entry["tag"]
                    entry["response"]["content"]
                except (OSError, ValueError, KeyError, TypeError) as exc:
                    raise CassetteError(f"{p}: not a cassette entry ({type(exc).__name__}: {exc})") from None
                self._by_key[key] = p
                self._by_tag.setdefault(tag, []).append(p)

    def __len__(self) -> int:
        return len(self._by_key)

    def get(self, key: str) -> Optional[dict]:
        path = self._by_key.get(key)
        if path is None:
            return None
        response = dict(json.loads(path.read_text(encoding="utf-8"))["response"])
        content = response["content"]
        if isinstance(content, str) and content.startswith("@blob:"):
            try:
                response["content"] = self.blob(content[6:])
            except (OSError, EOFError, ValueError) as exc:
                raise CassetteError(f"{path}: its response blob {content[6:]} cannot be read: {exc}") from None
        return response

    def miss_message(self, key: str, tag: str, canonical: dict) -> str:
        """Why a replayed request is not in the cassette, as precisely as the entries allow."""
        msg = f"request {tag} (key {key[:12]}) is not in the cassette {self.root}"
        for path in self._by_tag.get(tag, []):
            old = json.loads(path.read_text(encoding="utf-8"))["request"]
            diffs = [f for f in ("model", "params") if old.get(f) != canonical[f]]
            new_msgs = [self._stored_content(m) for m in canonical["messages"]]
            if len(old["messages"]) != len(new_msgs):
                diffs.append(f"{len(old['messages'])} messages recorded, {len(new_msgs)} sent")
            else:
                diffs += [f"message {i + 1} ({m['role']})" for i, (o, m) in enumerate(zip(old["messages"], new_msgs))
                          if o != m]
            return msg + f"; {path.name} was recorded for the same step but differs in: " + ", ".join(diffs) \
                + " (the prompts or the inputs changed since it was recorded)"
        return msg + " (nothing was recorded for this step; record it with --record)"

    def _stored_content(self, message: dict, write: bool = False) -> dict:
        """A message as an entry stores it (``write``: a response, kept in full as a blob)."""
        def one(text: str) -> str:
            if len(text) < BLOB_MIN:
                return text
            sha = hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]
            if not write:
                return f"@sha:{sha}"
            blob = self.root / "blobs" / f"{sha}.txt.gz"
            if not blob.exists():
                _write_bytes(blob, _gz(text))
            return f"@blob:{sha}"
        content = message["content"]
        if isinstance(content, str):
            return dict(message, content=one(content))
        parts = [dict(p, text=one(p["text"])) if p.get("type") == "text" else p for p in content]
        return {"role": message["role"], "content": parts}

    def put(self, key: str, tag: str, canonical: dict, response: dict) -> None:
        if self.mode != "record":
            raise CassetteError("cassette opened for replay")
        with self._lock:
            request = dict(canonical, messages=[self._stored_content(m) for m in canonical["messages"]])
            stored = dict(response, content=self._stored_content({"content": response["content"]}, True)["content"])
            entry = {"tag": tag, "key": key, "request": request, "response": stored}
            name = f"{_SAFE.sub('_', tag)[:80]}.{key[:12]}.json"
            path = self.root / name
            write_atomic(path, json.dumps(entry, indent=1, ensure_ascii=False) + "\n", make_dirs=True)
            self._by_key[key] = path
            self._by_tag.setdefault(tag, []).append(path)

    def blob(self, sha: str) -> str:
        return gzip.decompress((self.root / "blobs" / f"{sha}.txt.gz").read_bytes()).decode("utf-8")

