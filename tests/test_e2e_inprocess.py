"""An end-to-end request through all four real gRPC servers (in-process, 127.0.0.1, port 0)."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.client import AnyPartClient
from anypart.errors import InvalidArgument, NotFound
from anypart.geometry import project


def _on_mask(result, mask, K):
    """The stage's rule: each grasp's contact midpoint, or both its contacts, reproject onto the mask."""
    def hit(points):
        uv = np.round(project(points, K)).astype(int)
        return np.array([mask[max(0, min(v, mask.shape[0] - 1)), max(0, min(u, mask.shape[1] - 1))] for u, v in uv])

    c = result.grasps.contacts
    return hit(c.mean(axis=1)) | (hit(c[:, 0]) & hit(c[:, 1]))


@pytest.mark.parametrize("provided", ["mask", "box", "none"])
def test_grasp_part_on_the_handle(cluster, mug_scene, provided):
    s = mug_scene
    handle = s.mask("handle")
    kw = {}
    if provided == "mask":
        kw["mask"] = handle
    elif provided == "box":
        rows, cols = np.nonzero(s.labels > 0)
        kw["box"] = (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)
    T_base_cam = s.T_world_cam
    with AnyPartClient(cluster["orchestrator"].address) as c:
        r = c.grasp_part(s.rgb, s.depth, s.K, "mug, handle", T_base_cam=T_base_cam, top_k=5, **kw)
    assert len(r.grasps) >= 1
    # every grasp touches the handle: its contacts reproject onto it (dilated by 3 px for the mask edge)
    import cv2

    dil = cv2.dilate(handle.astype(np.uint8), np.ones((7, 7), np.uint8)) > 0
    assert _on_mask(r, dil, s.K).all()
    assert np.all(r.grasps.widths <= 0.08 + 1e-9)
    # the base-frame poses are the camera-frame poses moved by T_base_cam
    np.testing.assert_allclose(r.grasps_base.poses, T_base_cam[None] @ r.grasps.poses, atol=1e-6)
    assert r.grasps.scores[0] >= r.grasps.scores[-1]
    assert r.mask.shape == handle.shape
    if provided == "mask":
        assert r.box is None and "detect" not in r.timings_ms
    else:
        assert r.box is not None and "segment" in r.timings_ms
        assert (r.mask == handle).mean() > 0.99
    if provided == "mask":  # nothing to overlap: one PredictGrasps with the depth inline, no PrepareScene
        assert {"predict_grasps", "total"} <= set(r.timings_ms) and "prepare_scene" not in r.timings_ms
    else:
        assert {"prepare_scene", "predict_grasps", "total"} <= set(r.timings_ms)


def test_not_found_names_the_object(cluster, mug_scene):
    s = mug_scene
    with AnyPartClient(cluster["orchestrator"].address) as c:
        with pytest.raises(NotFound) as e:
            c.grasp_part(s.rgb, s.depth, s.K, "banana, peel")
    assert "banana" in e.value.message and e.value.reason == "OBJECT_NOT_FOUND"


def test_part_not_found(cluster, mug_scene):
    s = mug_scene
    with AnyPartClient(cluster["orchestrator"].address) as c:
        with pytest.raises(NotFound) as e:
            c.grasp_part(s.rgb, s.depth, s.K, "mug, lid")
    assert e.value.reason == "PART_NOT_FOUND"


def test_bad_prompt_is_invalid_argument(cluster, mug_scene):
    s = mug_scene
    with AnyPartClient(cluster["orchestrator"].address) as c:
        with pytest.raises(InvalidArgument) as e:
            c.grasp_part(s.rgb, s.depth, s.K, "   ")
    assert e.value.violations[0][0] == "prompt.text"


def test_list_backends(cluster):
    with AnyPartClient(cluster["orchestrator"].address) as c:
        infos = {b.stage: b for b in c.list_backends()}
    assert infos["grasp"].name == "antipodal" and infos["grasp"].loaded
    assert infos["detector"].model_id == "anypart/synthetic"
