"""The lite-regions heads' files in a weights folder, without torch: which files, whether they are there, their
SHA-256 (the model catalogue and the segmenter's default read these; `anypart.lite.partnet` loads them)."""
from __future__ import annotations

import hashlib
import os

from anypart.lite.model import weights_dir

WEIGHTS_FILE, CARD_FILE = "partnet.safetensors", "partnet.json"  # the part head (lite-regions segmenter)
OBJECT_WEIGHTS_FILE, OBJECT_CARD_FILE = "objnet.safetensors", "objnet.json"  # the object head (its detector)


def weights_present(directory: str | None = None, files: tuple[str, str] = (WEIGHTS_FILE, CARD_FILE)) -> bool:
    d = weights_dir(directory)
    return all(os.path.isfile(os.path.join(d, f)) for f in files)


def weights_sha256(directory: str | None = None, name: str = WEIGHTS_FILE) -> str:
    """The SHA-256 (hex) of a head's safetensors file in a weights folder."""
    h = hashlib.sha256()
    with open(os.path.join(weights_dir(directory), name), "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
