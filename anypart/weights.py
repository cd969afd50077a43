"""Where model weights come from: a local directory, or the Hugging Face cache, offline first.

No hub is contacted here. ``anypart models download NAME`` fetches on a machine with internet.
"""
from __future__ import annotations

import os
import pathlib

from anypart.errors import MissingWeights

MODELS_DIR_ENV = "ANYPART_MODELS_DIR"  # a folder of local model directories, one per backend name


def local_dir_for(name: str, model_id: str, local_dir: str | None = None) -> pathlib.Path | None:
    """A directory with a config.json for this backend: explicit, $ANYPART_MODELS_DIR/<name or id>, or a path id."""
    candidates = []
    if local_dir:
        candidates.append(pathlib.Path(local_dir))
    if os.path.isdir(model_id):
        candidates.append(pathlib.Path(model_id))
    root = os.environ.get(MODELS_DIR_ENV)
    if root:
        candidates += [pathlib.Path(root) / name, pathlib.Path(root) / model_id.replace("/", "--")]
    for c in candidates:
        if (c / "config.json").is_file():
            return c
    return None


def hf_cached_dir(model_id: str) -> pathlib.Path | None:
    """The snapshot directory of ``model_id`` in the HF cache, if its config and weights are there."""
    try:
        from huggingface_hub import try_to_load_from_cache
    except ImportError:
        return None
    cfg = try_to_load_from_cache(model_id, "config.json")
    if not isinstance(cfg, str):
        return None
    snap = pathlib.Path(cfg).parent
    if any(snap.glob("*.safetensors")) or any(snap.glob("*.bin")):
        return snap
    return None


def resolve(name: str, model_id: str, local_dir: str | None = None) -> pathlib.Path | None:
    return local_dir_for(name, model_id, local_dir) or (None if os.path.isdir(model_id) else hf_cached_dir(model_id))


def how_to_get(name: str, model_id: str) -> str:
    return (f"On a machine with internet run `anypart models download {name}` (or "
            f"`huggingface-cli download {model_id}`), then copy the HF cache (~/.cache/huggingface) here, "
            f"or put the model directory at ${MODELS_DIR_ENV}/{name}, or pass --model-dir.")


def require(name: str, model_id: str, local_dir: str | None = None) -> pathlib.Path:
    path = resolve(name, model_id, local_dir)
    if path is None:
        raise MissingWeights(name, model_id, how_to_get(name, model_id))
    return path
