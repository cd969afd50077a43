"""The VLPart adapter against stand-ins of VLPart's modules: the demo's two-argument reset_cls_test, a D x C
embedding from VLPart's text encoder built once and cached per vocabulary (detectron2 is not installable here)."""
from __future__ import annotations

import sys
import types

import numpy as np
import pytest


@pytest.fixture
def fake_vlpart(monkeypatch, tmp_path):
    import torch

    calls = {"encoder_texts": [], "reset": []}

    class Encoder:
        def eval(self):
            return self

        def __call__(self, texts):
            calls["encoder_texts"].append(list(texts))
            return torch.ones(len(texts), 1024)  # C x D, as CLIP's text tower returns

    def reset_cls_test(model, cls_path):  # VLPart demo/predictor.py: exactly two arguments
        calls["reset"].append(cls_path)

    class Instances:
        def __init__(self):
            self.scores = torch.tensor([0.9])
            self.pred_masks = torch.ones(1, 4, 6, dtype=torch.bool)

        def to(self, _):
            return self

        def __len__(self):
            return 1

    class Predictor:
        def __init__(self, cfg):
            self.model = object()

        def __call__(self, image):
            return {"instances": Instances()}

    class Cfg(types.SimpleNamespace):
        def merge_from_file(self, path):
            calls["config"] = path

    mods = {
        "detectron2": types.ModuleType("detectron2"),
        "detectron2.config": types.SimpleNamespace(get_cfg=lambda: Cfg(MODEL=types.SimpleNamespace())),
        "detectron2.engine": types.SimpleNamespace(DefaultPredictor=Predictor),
        "vlpart": types.ModuleType("vlpart"),
        "vlpart.config": types.SimpleNamespace(add_vlpart_config=lambda cfg: None),
        "vlpart.modeling.text_encoder.text_encoder": types.SimpleNamespace(build_text_encoder=lambda pretrain: Encoder()),
        "demo.predictor": types.SimpleNamespace(reset_cls_test=reset_cls_test),
    }
    for k, v in mods.items():
        monkeypatch.setitem(sys.modules, k, v)
    (tmp_path / "vlpart-swinb-joint.pth").write_bytes(b"x")
    monkeypatch.chdir(tmp_path)
    return calls, tmp_path


def test_vlpart_adapter_calls_the_demo_api_and_caches_embeddings(fake_vlpart):
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    calls, d = fake_vlpart
    b = SEGMENTER_BACKENDS.create("vlpart-swinb-joint", local_dir=str(d), vlpart_home=str(d))
    b.load()
    assert calls["config"] == "configs/joint/swinbase_cascade_lvis_paco_pascalpart_partimagenet.yaml"
    crop = np.zeros((4, 6, 3), np.uint8)
    for _ in range(3):
        mask, score = b.segment(crop, "handle", "mug")
    assert mask.shape == (4, 6) and mask.all() and score == pytest.approx(0.9)
    assert calls["encoder_texts"] == [["a mug handle"]]  # built once, the demo's "a " + name with ':' -> ' '
    emb = calls["reset"][0]
    assert tuple(emb.shape) == (1024, 1) and len(calls["reset"]) == 3  # D x C, two-argument call
    b.segment(crop, "rim", "mug")
    assert calls["encoder_texts"][-1] == ["a mug rim"]
