"""The network: an encoder per input modality that turns a shape into a visual prefix, and a
Transformer decoder over program tokens (causal over the program, full over the prefix,
learned positions), with a KV cache for sampling under the grammar's masks."""
from __future__ import annotations

import math
from typing import Optional

import torch
import torch.nn as nn
import torch.nn.functional as F

from shapedsl.trainer.config import Config
from shapedsl.trainer.tokenizer import BOS, PAD, Tokenizer


# ------------------------------------------------------------------ encoders
class CuboidEncoder(nn.Module):
    """One token per cuboid (its 6 numbers, x-y-z ordered, padded to ``max_cuboids``) plus one
    token for the bounding box's proportions; padding is masked out of attention."""

    def __init__(self, cfg: Config):
        super().__init__()
        d = cfg.d_model
        self.box = nn.Sequential(nn.Linear(6, d), nn.ReLU(), nn.Linear(d, d))
        self.index = nn.Embedding(cfg.max_cuboids, d)
        self.aspect = nn.Linear(3, d)
        self.n_tokens = cfg.max_cuboids + 1

    def forward(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor]:
        boxes, valid, aspect = batch["boxes"], batch["valid"], batch["aspect"]
        idx = torch.arange(boxes.shape[1], device=boxes.device)
        tokens = self.box(boxes) + self.index(idx)[None]
        prefix = torch.cat([self.aspect(aspect)[:, None], tokens], dim=1)
        keep = torch.cat([torch.ones_like(valid[:, :1]), valid], dim=1)
        return prefix, keep


class VoxelEncoder(nn.Module):
    """A 3D CNN (one conv + max-pool stage per channel count) down to ``voxel_tokens`` cells,
    each cell one visual token."""

    def __init__(self, cfg: Config):
        super().__init__()
        layers, c_in = [], 1
        for c in cfg.voxel_channels:
            layers += [nn.Conv3d(c_in, c, 3, padding=1), nn.BatchNorm3d(c), nn.ReLU(), nn.MaxPool3d(2)]
            c_in = c
        self.cnn = nn.Sequential(*layers)
        cells = cfg.voxel_resolution // 2 ** len(cfg.voxel_channels)
        if cells ** 3 != cfg.voxel_tokens or cells * 2 ** len(cfg.voxel_channels) != cfg.voxel_resolution:
            raise ValueError(f"voxel_resolution {cfg.voxel_resolution} with {len(cfg.voxel_channels)} pooling "
                             f"stages does not give {cfg.voxel_tokens} cells")
        self.proj = nn.Linear(c_in, cfg.d_model)
        self.aspect = nn.Linear(3, cfg.d_model)
        self.n_tokens = cfg.voxel_tokens + 1

    def forward(self, batch: dict):
        x = self.cnn(batch["voxels"][:, None].float())            # (B, C, c, c, c)
        tokens = self.proj(x.flatten(2).transpose(1, 2))
        prefix = torch.cat([self.aspect(batch["aspect"])[:, None], tokens], dim=1)
        return prefix, torch.ones(prefix.shape[:2], dtype=torch.bool, device=prefix.device)


class PointEncoder(nn.Module):
    """PointNet: a shared per-point MLP, max-pooled, lifted to ``point_tokens`` tokens."""

    def __init__(self, cfg: Config):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(3, 64), nn.ReLU(), nn.Linear(64, 128), nn.ReLU(), nn.Linear(128, 256))
        self.k, self.d = cfg.point_tokens, cfg.d_model
        self.lift = nn.Sequential(nn.Linear(256, 256), nn.ReLU(), nn.Linear(256, self.k * self.d))
        self.aspect = nn.Linear(3, cfg.d_model)
        self.n_tokens = cfg.point_tokens + 1

    def forward(self, batch: dict):
        g = self.mlp(batch["points"]).max(dim=1).values
        tokens = self.lift(g).view(-1, self.k, self.d)
        prefix = torch.cat([self.aspect(batch["aspect"])[:, None], tokens], dim=1)
        return prefix, torch.ones(prefix.shape[:2], dtype=torch.bool, device=prefix.device)


ENCODERS = {"cuboids": CuboidEncoder, "voxels": VoxelEncoder, "points": PointEncoder}


# ------------------------------------------------------------------ decoder
class Block(nn.Module):
    def __init__(self, cfg: Config):
        super().__init__()
        d = cfg.d_model
        self.h = cfg.n_heads
        self.ln1, self.ln2 = nn.LayerNorm(d), nn.LayerNorm(d)
        self.qkv = nn.Linear(d, 3 * d)
        self.out = nn.Linear(d, d)
        self.ff = nn.Sequential(nn.Linear(d, cfg.d_ff), nn.GELU(), nn.Linear(cfg.d_ff, d))
        self.drop = nn.Dropout(cfg.dropout)
        self.p = cfg.dropout

    def forward(self, x, allow, cache: Optional[tuple] = None):
        """``allow`` (B, 1, Tq, Tk) says which keys each query sees; ``cache`` holds the
        keys and values of earlier positions (returned extended)."""
        B, T, D = x.shape
        q, k, v = self.qkv(self.ln1(x)).split(D, dim=2)
        q, k, v = (t.view(B, T, self.h, D // self.h).transpose(1, 2) for t in (q, k, v))
        if cache is not None:
            k = torch.cat([cache[0], k], dim=2)
            v = torch.cat([cache[1], v], dim=2)
        a = F.scaled_dot_product_attention(q, k, v, attn_mask=allow, dropout_p=self.p if self.training else 0.0)
        x = x + self.drop(self.out(a.transpose(1, 2).reshape(B, T, D)))
        x = x + self.drop(self.ff(self.ln2(x)))
        return x, (k, v)


class Recognition(nn.Module):
    """Encoder + decoder.  ``forward(batch, tokens)`` gives next-token logits for teacher forcing."""

    def __init__(self, cfg: Config, vocab_size: int):
        super().__init__()
        self.cfg = cfg
        self.encoder = ENCODERS[cfg.modality](cfg)
        d = cfg.d_model
        self.tok = nn.Embedding(vocab_size, d)
        self.pos = nn.Embedding(cfg.max_program_tokens + 1, d)      # <bos> + program
        self.prefix_pos = nn.Embedding(self.encoder.n_tokens, d)
        self.blocks = nn.ModuleList(Block(cfg) for _ in range(cfg.n_layers))
        self.ln = nn.LayerNorm(d)
        self.head = nn.Linear(d, vocab_size)
        self.drop = nn.Dropout(cfg.dropout)

    def encode(self, batch: dict):
        prefix, keep = self.encoder(batch)
        idx = torch.arange(prefix.shape[1], device=prefix.device)
        return prefix + self.prefix_pos(idx)[None], keep

    def _mask(self, keep: torch.Tensor, n_prog: int) -> torch.Tensor:
        B, P = keep.shape
        S = P + n_prog
        allow = torch.zeros(B, S, S, dtype=torch.bool, device=keep.device)
        allow[:, :, :P] = keep[:, None, :]                     # everyone sees the (valid) prefix
        allow[:, :P, P:] = False                               # the prefix never sees the program
        allow[:, P:, P:] = torch.tril(torch.ones(n_prog, n_prog, dtype=torch.bool, device=keep.device))
        # a padded prefix token still attends to itself, so no row is all False
        allow[:, torch.arange(P), torch.arange(P)] = True
        return allow[:, None]

    def forward(self, batch: dict, tokens: torch.Tensor) -> torch.Tensor:
        prefix, keep = self.encode(batch)
        P, L = prefix.shape[1], tokens.shape[1]
        x = torch.cat([prefix, self.tok(tokens) + self.pos(torch.arange(L, device=tokens.device))[None]], dim=1)
        x = self.drop(x)
        allow = self._mask(keep, L)
        for b in self.blocks:
            x, _ = b(x, allow)
        return self.head(self.ln(x[:, P:]))

    def loss(self, batch: dict, tokens: torch.Tensor) -> torch.Tensor:
        """Cross-entropy of teacher forcing: ``tokens`` is (B, L) starting with <bos>, PAD after <end>."""
        logits = self(batch, tokens[:, :-1])
        return F.cross_entropy(logits.reshape(-1, logits.shape[-1]), tokens[:, 1:].reshape(-1), ignore_index=PAD)

    # -------------------------------------------------------------- sampling
    @torch.no_grad()
    def sample(self, batch: dict, tok: Tokenizer, n: int, top_p: float = 1.0, temperature: float = 1.0,
               generator: Optional[torch.Generator] = None, greedy: bool = False) -> list[list[int]]:
        """``n`` programs for one shape (``batch`` holds one), each token drawn under the
        grammar's mask (nucleus ``top_p``), with a KV cache."""
        self.eval()
        prefix, keep = self.encode(batch)
        prefix, keep = prefix.expand(n, -1, -1), keep.expand(n, -1)
        P = prefix.shape[1]
        dev = prefix.device
        first = self.tok(torch.full((n, 1), BOS, device=dev)) + self.pos.weight[0]
        x = torch.cat([prefix, first], dim=1)
        allow = self._mask(keep, 1)
        caches = []
        for b in self.blocks:
            x, kv = b(x, allow, None)
            caches.append(kv)
        h = x[:, -1]
        states = [tok.start() for _ in range(n)]
        seqs: list[list[int]] = [[] for _ in range(n)]
        masks = torch.empty(n, len(tok), dtype=torch.bool)
        for step in range(tok.max_tokens):
            for i, st in enumerate(states):
                masks[i] = torch.from_numpy(tok.allowed(st)) if not st.done else _only(len(tok), PAD)
            logits = self.head(self.ln(h)).float().cpu() / max(temperature, 1e-6)
            logits = logits.masked_fill(~masks, -math.inf)
            if greedy:
                nxt = logits.argmax(dim=1)
            else:
                nxt = _nucleus(logits, top_p, generator)
            alive = False
            for i, st in enumerate(states):
                if st.done:
                    continue
                t = int(nxt[i])
                seqs[i].append(t)
                states[i] = tok.step(st, t)
                alive = alive or not states[i].done
            if not alive:
                break
            x = self.tok(nxt.to(dev)[:, None]) + self.pos.weight[step + 1]
            k_keep = torch.cat([keep, torch.ones(n, step + 2, dtype=torch.bool, device=dev)], dim=1)
            allow = k_keep[:, None, None, :]
            new = []
            for b, kv in zip(self.blocks, caches):
                x, kv = b(x, allow, kv)
                new.append(kv)
            caches = new
            h = x[:, -1]
        return seqs


def _only(n: int, idx: int) -> torch.Tensor:
    m = torch.zeros(n, dtype=torch.bool)
    m[idx] = True
    return m


def _nucleus(logits: torch.Tensor, top_p: float, generator) -> torch.Tensor:
    probs = torch.softmax(logits, dim=1)
    if top_p < 1.0:
        sp, si = probs.sort(dim=1, descending=True)
        cum = sp.cumsum(dim=1)
        drop = cum - sp > top_p
        sp = sp.masked_fill(drop, 0.0)
        probs = torch.zeros_like(probs).scatter(1, si, sp)
    return torch.multinomial(probs, 1, generator=generator)[:, 0]


def n_params(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())

