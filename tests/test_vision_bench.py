"""The vision benchmark's dataset layout, generation and evaluation (with the colour test doubles)."""
from __future__ import annotations

import json
import os

import cv2
import numpy as np
import pytest

from anypart.bench import vision


def _write(root, split, sid, rgb, mask, meta):
    d = os.path.join(root, split, sid)
    os.makedirs(d, exist_ok=True)
    cv2.imwrite(os.path.join(d, "rgb.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    cv2.imwrite(os.path.join(d, "part_mask.png"), mask.astype(np.uint8) * 255)
    with open(os.path.join(d, "meta.json"), "w") as f:
        json.dump(meta, f)


def test_evaluate_scores_a_perfect_pipeline_as_perfect(tmp_path, mug_scene):
    from anypart.detector.backends.synthetic import SyntheticDetector
    from anypart.segmenter.backends.synthetic import SyntheticSegmenter

    s = mug_scene
    rows, cols = np.nonzero(s.labels > 0)
    box = [float(cols.min()), float(rows.min()), float(cols.max() + 1), float(rows.max() + 1)]
    _write(tmp_path, "single", "0", s.rgb, s.mask("handle"), {"object": "mug", "part": "handle", "object_box": box})
    _write(tmp_path, "multi", "0", s.rgb, s.mask("body"), {"object": "mug", "part": "body", "object_box": box})
    _write(tmp_path, "multi", "1", s.rgb, s.mask("handle"), {"object": "banana", "part": "peel", "object_box": box})
    res = vision.evaluate(str(tmp_path), SyntheticDetector("c"), SyntheticSegmenter("c"))
    assert res["miou_single"] == pytest.approx(1.0)
    assert res["miou_multi"] == pytest.approx(0.5)  # the body is perfect, the banana is not found
    assert res["box_iou_lt_0.8"] == pytest.approx(1 / 3)
    assert res["n"] == {"single": 1, "multi": 2}


def test_augmentation_keeps_mask_and_box_together(mug_scene):
    s = mug_scene
    m = s.mask("handle")
    r, c = np.nonzero(m)
    box = [float(c.min()), float(r.min()), float(c.max() + 1), float(r.max() + 1)]
    rgb, m2, b2, _ = vision._augment(s.rgb, m, box, True, 0.0)
    np.testing.assert_array_equal(m2, m[:, ::-1])
    assert b2[0] == pytest.approx(640 - box[2]) and b2[2] == pytest.approx(640 - box[0])
    _, m3, b3, _ = vision._augment(s.rgb, m, box, False, 30.0)
    r, c = np.nonzero(m3)
    assert b3[0] <= c.min() + 1 and b3[2] >= c.max() and b3[1] <= r.min() + 1 and b3[3] >= r.max()


@pytest.mark.slow
def test_generate_from_the_simulator(tmp_path):
    n = vision.generate(str(tmp_path), n_single=1, n_multi=1, rotations=(0, 30), flips=(False, True))
    assert n == 8
    items = list(vision.read_dataset(str(tmp_path)))
    assert {i[0] for i in items} == {"single", "multi"}
    for _, _, rgb, mask, meta in items:
        assert rgb.shape[:2] == mask.shape and mask.any() and {"object", "part", "object_box"} <= set(meta)


def test_arch_only_rows_cover_every_detector_and_segmenter():
    fake = {a: {"median_ms": 10.0, "peak_mb": 100.0} for a in vision.ARCHS}
    rows = vision.table_rows(fake)
    dets = {r["detector"] for r in rows}
    segs = {r["segmenter"] for r in rows}
    assert {"owlv2-b16-ensemble", "grounding-dino-base", "omdet-turbo"} <= dets
    assert {"clipseg", "vlpart-r50", "vlpart-swinb"} <= segs
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    assert set(SEGMENTER_BACKENDS.names(mocks=False)) <= segs and set(DETECTOR_BACKENDS.names(mocks=False)) <= dets
    assert "synthetic" in DETECTOR_BACKENDS.names() and "synthetic" not in dets  # the mock runs no model
    gs = next(r for r in rows if r["segmenter"] == "grounded-sam2")
    assert gs["segmenter_ms"] == 20.0 and "owlv2-b16 on the crop" in gs["note"]  # SAM 2 + its detector
    assert all(r["miou_single"] is None for r in rows)
