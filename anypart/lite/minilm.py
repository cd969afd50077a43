"""all-MiniLM-L6-v2's BERT encoder run with torch alone, from the files its package ships (``model.safetensors``,
``config.json``, ``tokenizer.json``), without importing transformers.

Why: loading the encoder through ``transformers.AutoModel`` took 8.3 s on one core, 5-6 s of it importing
transformers; this path loads in about 2.4 s (torch, tokenizers, safetensors). It is the same function:
``tests/test_lite.py`` checks its last hidden states against transformers' BertModel on the lite vocabulary.

The forward is BERT's, as the weights' ``config.json`` states it (absolute positions, post-layer-norm, GELU with
erf, padding masked out of attention); nothing here is trained or changed.
"""
from __future__ import annotations

import json
import math
import os


class MiniLM:
    """``encode(texts, max_length)`` -> (last hidden states (B, L, H) float32 tensor, attention mask (B, L))."""

    def __init__(self, path: str):
        import torch
        from safetensors.torch import load_file
        from tokenizers import Tokenizer

        with open(os.path.join(path, "config.json")) as f:
            cfg = json.load(f)
        if cfg.get("model_type") != "bert" or cfg.get("position_embedding_type", "absolute") != "absolute" \
                or cfg.get("hidden_act") != "gelu":
            raise ValueError(f"{path}: not a BERT encoder this module runs ({cfg.get('model_type')!r}, "
                             f"{cfg.get('position_embedding_type')!r}, {cfg.get('hidden_act')!r})")
        self.torch = torch
        self.heads = int(cfg["num_attention_heads"])
        self.layers = int(cfg["num_hidden_layers"])
        self.eps = float(cfg["layer_norm_eps"])
        self.hidden = int(cfg["hidden_size"])
        w = load_file(os.path.join(path, "model.safetensors"))
        w = {k[5:] if k.startswith("bert.") else k: v.float() for k, v in w.items()}
        need = ["embeddings.word_embeddings.weight", "embeddings.position_embeddings.weight",
                "embeddings.token_type_embeddings.weight", "embeddings.LayerNorm.weight", "embeddings.LayerNorm.bias"]
        for i in range(self.layers):
            p = f"encoder.layer.{i}."
            need += [p + n + s for n in ("attention.self.query", "attention.self.key", "attention.self.value",
                                         "attention.output.dense", "attention.output.LayerNorm", "intermediate.dense",
                                         "output.dense", "output.LayerNorm") for s in (".weight", ".bias")]
        missing = [k for k in need if k not in w]
        if missing:
            raise ValueError(f"{path}: model.safetensors lacks {missing[:3]} ({len(missing)} tensors)")
        self.w = w
        self.tokenizer = Tokenizer.from_file(os.path.join(path, "tokenizer.json"))
        self.pad_id = int(cfg.get("pad_token_id", 0))

    def tokenize(self, texts: list[str], max_length: int):
        torch = self.torch
        tok = self.tokenizer
        tok.enable_truncation(max_length=max_length)
        tok.enable_padding(pad_id=self.pad_id, pad_token="[PAD]")
        enc = tok.encode_batch(list(texts))
        ids = torch.tensor([e.ids for e in enc], dtype=torch.long)
        mask = torch.tensor([e.attention_mask for e in enc], dtype=torch.long)
        return ids, mask

    def _ln(self, x, name: str):
        return self.torch.nn.functional.layer_norm(x, (self.hidden,), self.w[name + ".weight"],
                                                   self.w[name + ".bias"], self.eps)

    def _lin(self, x, name: str):
        return self.torch.nn.functional.linear(x, self.w[name + ".weight"], self.w[name + ".bias"])

    def encode(self, texts: list[str], max_length: int = 64):
        torch, F, w = self.torch, self.torch.nn.functional, self.w
        ids, mask = self.tokenize(texts, max_length)
        B, L = ids.shape
        x = (w["embeddings.word_embeddings.weight"][ids] + w["embeddings.position_embeddings.weight"][:L][None]
             + w["embeddings.token_type_embeddings.weight"][0])
        x = self._ln(x, "embeddings.LayerNorm")
        H, d = self.heads, self.hidden // self.heads
        # padding keys get the dtype's lowest value before the softmax (as transformers' extended mask)
        bias = (1.0 - mask[:, None, None, :].to(x.dtype)) * torch.finfo(x.dtype).min
        for i in range(self.layers):
            p = f"encoder.layer.{i}."
            q, k, v = (self._lin(x, p + f"attention.self.{n}").view(B, L, H, d).transpose(1, 2)
                       for n in ("query", "key", "value"))
            att = torch.softmax(q @ k.transpose(-1, -2) / math.sqrt(d) + bias, dim=-1)
            ctx = (att @ v).transpose(1, 2).reshape(B, L, self.hidden)
            x = self._ln(self._lin(ctx, p + "attention.output.dense") + x, p + "attention.output.LayerNorm")
            h = F.gelu(self._lin(x, p + "intermediate.dense"))  # erf GELU ("gelu" in config.json)
            x = self._ln(self._lin(h, p + "output.dense") + x, p + "output.LayerNorm")
        return x, mask
