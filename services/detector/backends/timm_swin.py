"""A Swin Transformer with timm's module names and behaviour, for checkpoints saved with a timm backbone.

OmDet-Turbo's checkpoint (omlab/omdet-turbo-swin-tiny-hf) keeps its vision backbone as transformers'
``TimmBackbone``: timm's ``swin_tiny_patch4_window7_224`` built with ``features_only=True`` (module names
``patch_embed``, ``layers_0`` ... ``layers_3``; each stage's ``PatchMerging`` at the start of the stage),
NHWC feature maps out of ``out_indices``. timm needs torchvision, which does not import beside torch 2.13
here, so this module is that network in plain torch, with the same parameter names, shapes and
computation order (timm 1.0: cyclic shift before padding to whole windows, the attention mask built on
the padded grid, merging order (0,0), (1,0), (0,1), (1,1)). Tested against transformers' SwinModel on
grids where the two implementations agree by construction (window-divisible stages).
"""
from __future__ import annotations

import re

import torch
from torch import nn
from torch.nn import functional as F

# timm's Swin v1 variants: embed dim, depths, heads
VARIANTS = {"tiny": (96, (2, 2, 6, 2), (3, 6, 12, 24)), "small": (96, (2, 2, 18, 2), (3, 6, 12, 24)),
            "base": (128, (2, 2, 18, 2), (4, 8, 16, 32)), "large": (192, (2, 2, 18, 2), (6, 12, 24, 48))}


def parse_timm_name(name: str) -> dict:
    """'swin_tiny_patch4_window7_224' -> embed_dim, depths, num_heads, patch_size, window_size."""
    m = re.fullmatch(r"swin_(tiny|small|base|large)_patch(\d+)_window(\d+)_\d+(\..*)?", name)
    if not m:
        raise ValueError(f"not a timm Swin v1 name: {name!r}")
    embed, depths, heads = VARIANTS[m.group(1)]
    return dict(embed_dim=embed, depths=depths, num_heads=heads, patch_size=int(m.group(2)),
                window_size=int(m.group(3)))


def window_partition(x: torch.Tensor, w: int) -> torch.Tensor:
    b, h, wd, c = x.shape
    x = x.view(b, h // w, w, wd // w, w, c)
    return x.permute(0, 1, 3, 2, 4, 5).reshape(-1, w, w, c)


def window_reverse(windows: torch.Tensor, w: int, h: int, wd: int) -> torch.Tensor:
    c = windows.shape[-1]
    x = windows.view(-1, h // w, wd // w, w, w, c)
    return x.permute(0, 1, 3, 2, 4, 5).reshape(-1, h, wd, c)


def relative_position_index(w: int) -> torch.Tensor:
    coords = torch.stack(torch.meshgrid(torch.arange(w), torch.arange(w), indexing="ij")).flatten(1)  # 2, w*w
    rel = (coords[:, :, None] - coords[:, None, :]).permute(1, 2, 0) + (w - 1)
    return rel[..., 0] * (2 * w - 1) + rel[..., 1]


class PatchEmbed(nn.Module):
    def __init__(self, patch: int, dim: int):
        super().__init__()
        self.proj = nn.Conv2d(3, dim, patch, patch)
        self.norm = nn.LayerNorm(dim)

    def forward(self, x):  # (B, 3, H, W) -> (B, H/p, W/p, C)
        return self.norm(self.proj(x).permute(0, 2, 3, 1))


class WindowAttention(nn.Module):
    def __init__(self, dim: int, heads: int, window: int):
        super().__init__()
        self.heads, self.window = heads, window
        self.scale = (dim // heads) ** -0.5
        self.relative_position_bias_table = nn.Parameter(torch.zeros((2 * window - 1) ** 2, heads))
        self.register_buffer("relative_position_index", relative_position_index(window), persistent=False)
        self.qkv = nn.Linear(dim, 3 * dim)
        self.proj = nn.Linear(dim, dim)

    def forward(self, x, mask=None):  # x: (nW*B, N, C); mask: (nW, N, N) of 0 / -100
        bn, n, c = x.shape
        q, k, v = self.qkv(x).reshape(bn, n, 3, self.heads, -1).permute(2, 0, 3, 1, 4).unbind(0)
        attn = (q * self.scale) @ k.transpose(-2, -1)
        bias = self.relative_position_bias_table[self.relative_position_index.reshape(-1)].view(n, n, -1)
        attn = attn + bias.permute(2, 0, 1)[None]
        if mask is not None:
            nw = mask.shape[0]
            attn = attn.view(-1, nw, self.heads, n, n) + mask[None, :, None]
            attn = attn.view(-1, self.heads, n, n)
        out = attn.softmax(-1) @ v
        return self.proj(out.transpose(1, 2).reshape(bn, n, c))


class Mlp(nn.Module):
    def __init__(self, dim: int, hidden: int):
        super().__init__()
        self.fc1, self.act, self.fc2 = nn.Linear(dim, hidden), nn.GELU(), nn.Linear(hidden, dim)

    def forward(self, x):
        return self.fc2(self.act(self.fc1(x)))


class SwinBlock(nn.Module):
    def __init__(self, dim: int, heads: int, window: int, shift: int, resolution: tuple[int, int],
                 always_partition: bool, mlp_ratio: float = 4.0):
        super().__init__()
        if not always_partition and min(resolution) <= window:  # timm: a window no larger than the grid
            window, shift = min(resolution), 0
        self.window, self.shift = window, shift
        self.norm1 = nn.LayerNorm(dim)
        self.attn = WindowAttention(dim, heads, window)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = Mlp(dim, int(dim * mlp_ratio))

    def attn_mask(self, hp: int, wp: int, device, dtype):
        if not self.shift:
            return None
        w, s = self.window, self.shift
        img = torch.zeros((1, hp, wp, 1), device=device, dtype=dtype)
        cnt = 0
        for hs in ((0, -w), (-w, -s), (-s, None)):
            for ws in ((0, -w), (-w, -s), (-s, None)):
                img[:, hs[0]:hs[1], ws[0]:ws[1], :] = cnt
                cnt += 1
        mw = window_partition(img, w).view(-1, w * w)
        m = mw[:, None, :] - mw[:, :, None]
        return m.masked_fill(m != 0, -100.0).masked_fill(m == 0, 0.0)

    def _attn(self, x):
        b, h, w, c = x.shape
        ws = self.window
        if self.shift:
            x = torch.roll(x, shifts=(-self.shift, -self.shift), dims=(1, 2))
        pad_h, pad_w = (ws - h % ws) % ws, (ws - w % ws) % ws
        x = F.pad(x, (0, 0, 0, pad_w, 0, pad_h))
        hp, wp = x.shape[1], x.shape[2]
        win = window_partition(x, ws).view(-1, ws * ws, c)
        out = self.attn(win, self.attn_mask(hp, wp, x.device, x.dtype))
        x = window_reverse(out.view(-1, ws, ws, c), ws, hp, wp)[:, :h, :w, :].contiguous()
        if self.shift:
            x = torch.roll(x, shifts=(self.shift, self.shift), dims=(1, 2))
        return x

    def forward(self, x):  # (B, H, W, C)
        x = x + self._attn(self.norm1(x))
        return x + self.mlp(self.norm2(x))


class PatchMerging(nn.Module):
    def __init__(self, dim: int):
        super().__init__()
        self.norm = nn.LayerNorm(4 * dim)
        self.reduction = nn.Linear(4 * dim, 2 * dim, bias=False)

    def forward(self, x):
        b, h, w, c = x.shape
        x = F.pad(x, (0, 0, 0, w % 2, 0, h % 2))
        b, h, w, c = x.shape
        x = x.reshape(b, h // 2, 2, w // 2, 2, c).permute(0, 1, 3, 4, 2, 5).flatten(3)
        return self.reduction(self.norm(x))


class SwinStage(nn.Module):
    def __init__(self, dim: int, depth: int, heads: int, window: int, resolution: tuple[int, int],
                 downsample: bool, always_partition: bool):
        super().__init__()
        if downsample:
            self.downsample = PatchMerging(dim // 2)
            resolution = ((resolution[0] + 1) // 2, (resolution[1] + 1) // 2)
        else:
            self.downsample = nn.Identity()
        self.blocks = nn.Sequential(*[SwinBlock(dim, heads, window, 0 if i % 2 == 0 else window // 2, resolution,
                                                always_partition) for i in range(depth)])

    def forward(self, x):
        return self.blocks(self.downsample(x))


class TimmSwinFeatures(nn.Module):
    """timm ``SwinTransformer(features_only=True, out_indices=...)``: a list of NHWC feature maps."""

    def __init__(self, embed_dim: int = 96, depths=(2, 2, 6, 2), num_heads=(3, 6, 12, 24), patch_size: int = 4,
                 window_size: int = 7, img_size: int = 224, out_indices=(1, 2, 3), always_partition: bool = False):
        super().__init__()
        self.out_indices = tuple(out_indices)
        self.patch_embed = PatchEmbed(patch_size, embed_dim)
        res = (img_size // patch_size, img_size // patch_size)
        self.channels = []
        for i, (d, h) in enumerate(zip(depths, num_heads)):
            dim = embed_dim * 2 ** i
            setattr(self, f"layers_{i}", SwinStage(dim, d, h, window_size, res, i > 0, always_partition))
            if i > 0:
                res = ((res[0] + 1) // 2, (res[1] + 1) // 2)
            self.channels.append(dim)
        self.num_stages = max(self.out_indices) + 1
        for i in range(self.num_stages, len(depths)):  # features_only drops stages after the last output
            delattr(self, f"layers_{i}")

    def forward(self, x) -> list[torch.Tensor]:
        x = self.patch_embed(x)
        outs = []
        for i in range(self.num_stages):
            x = getattr(self, f"layers_{i}")(x)
            if i in self.out_indices:
                outs.append(x)
        return outs

