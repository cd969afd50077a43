"""The type recogniser the lite detector checks read prompts against: crops, prompt reading, committed weights, the
detector's refusals."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from anypart.lite import model as lite
from anypart.lite import recognizer as R

shipped = pytest.mark.skipif(not (lite.weights_present() and R.present()), reason="recogniser weights not shipped")


def test_a_crop_is_the_square_around_the_mask_with_relative_depth():
    rgb = np.zeros((120, 160, 3), np.uint8)
    rgb[40:60, 50:110] = (200, 30, 30)
    depth = np.full((120, 160), 0.6, np.float32)
    depth[40:60, 50:110] = 0.55
    mask = np.zeros((120, 160), bool)
    mask[40:60, 50:110] = True
    c = R.object_crop(rgb, depth, mask)
    assert c.shape == (5, R.CROP_PX, R.CROP_PX) and c.dtype == np.float32
    mid = R.CROP_PX // 2
    assert c[3, mid, mid] == 1 and c[3, 2, mid] == 0  # the mask: the object in the middle, none above it
    assert np.isclose(c[0, mid, mid], 200 / 255, atol=0.02) and c[1, mid, mid] < 0.2
    side = 60 * (1 + 2 * R.MARGIN)  # the longer side with its margin fills the crop
    assert abs(c[3].sum(1).max() - R.CROP_PX * 60 / side) <= 2
    assert c[4, mid, mid] == 0.0 and np.isclose(c[4, 2, mid], 0.05 / R.DEPTH_RANGE_M, atol=1e-3)
    assert not R.object_crop(rgb, None, mask)[4].any()  # without depth: zeros


def test_a_prompt_is_read_only_as_its_trained_types_names():
    types = ["mug", "bottle", "wine bottle", "spray bottle", "frying pan", "pot"]
    assert R.prompt_types("mug", types) == [0]
    assert R.prompt_types("coffee mug", types) == [0]  # a synonym the vocabulary gives
    assert R.prompt_types("bottle", types) == [1, 2, 3]  # may be any bottle
    assert R.prompt_types("Pan", types) == [4]
    assert R.prompt_types("kettle", types) is None  # a word it never read: left to the dense map
    assert R.prompt_types("red mug", types) is None  # the detector strips colour words before asking


@shipped
def test_committed_recogniser_loads_strictly_and_its_card_says_how_it_was_made(tmp_path):
    import shutil

    from safetensors.torch import load_file, save_file

    from anypart.errors import FailedPrecondition
    from anypart.lite.head_files import weights_sha256

    path = os.path.join(lite.WEIGHTS_DIR, R.WEIGHTS_FILE)
    assert os.path.getsize(path) <= 2 * 1024 * 1024
    r = R.Recognizer()
    card = r.card
    assert card["training"]["command"].startswith("anypart train recognizer")
    cal = card["calibration"]
    assert 0.0 < r.min_prob < 1.0 and cal["source"] == "views" and cal["min_prob"] == r.min_prob
    assert cal["keep"] >= 0.98 and "--keep" in cal["views"]["command"]
    assert all(v["present_kept"] >= 0.98 and v["absent_accepted"] <= 0.3 for k, v in cal["views"].items()
               if isinstance(v, dict))
    assert r.sha256 == weights_sha256(None, R.WEIGHTS_FILE)
    from anypart.robot.objects.split import group_of

    assert all(group_of(t) == "trained" for t in r.types)  # never a held-out type
    state = load_file(path)
    del state[sorted(state)[0]]
    save_file(state, str(tmp_path / R.WEIGHTS_FILE))
    shutil.copy(os.path.join(lite.WEIGHTS_DIR, R.CARD_FILE), tmp_path / R.CARD_FILE)
    with pytest.raises(FailedPrecondition, match="do not match"):
        R.Recognizer(str(tmp_path))


@shipped
@pytest.mark.slow
def test_committed_recogniser_names_fresh_objects_that_random_weights_cannot(tmp_path):
    """Objects of six trained types, variants and a seed nobody trained on, rendered now: the committed weights
    name the type of most of those wholly in view (0.71 of 21 when written); the same network with random weights
    about one in 35."""
    import torch
    from safetensors.torch import save_file

    from anypart.train.objects import render_frames
    from anypart.train.recognizer import crops_of_frames

    r = R.Recognizer()
    data = crops_of_frames(render_frames(16, 777, ["mug", "pot", "spatula", "bucket", "hammer", "bottle"]),
                           r.types, 777, jitter=False)
    whole = data["whole"]  # objects wholly in view (others are cut by the frame's border)
    assert whole.sum() >= 12
    crops, labels = data["crops"][whole], data["labels"][whole]
    top1 = float(np.mean(r.probabilities(crops).argmax(1) == labels))
    torch.manual_seed(0)
    save_file(R.build_net(len(r.types), tuple(r.card["channels"])).state_dict(), str(tmp_path / R.WEIGHTS_FILE))
    with open(tmp_path / R.CARD_FILE, "w") as f:
        json.dump(r.card, f)
    random_top1 = float(np.mean(R.Recognizer(str(tmp_path)).probabilities(crops).argmax(1) == labels))
    assert top1 >= 0.55 and top1 >= random_top1 + 0.35, (top1, random_top1)


@shipped
def test_the_recogniser_is_on_by_default_where_its_files_are_and_off_where_they_are_not(tmp_path):
    """With no option the lite detector asks the shipped recogniser (its hash in Describe); a weights folder without
    its files serves the dense map alone (auto), and ``recognizer=on`` there says which files are missing."""
    import shutil

    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.errors import MissingWeights

    d = DETECTOR_BACKENDS.create("lite")
    d.load()
    assert d.recognizer is not None and d.describe()["weights_sha256"].endswith("+" + d.recognizer.sha256)
    for name in os.listdir(lite.WEIGHTS_DIR):
        if not name.startswith("recognizer."):
            shutil.copy(os.path.join(lite.WEIGHTS_DIR, name), tmp_path / name)
    bare = DETECTOR_BACKENDS.create("lite", local_dir=str(tmp_path))
    bare.load()
    assert bare.recognizer is None and "+" not in bare.describe()["weights_sha256"]
    with pytest.raises(MissingWeights, match=R.WEIGHTS_FILE):
        DETECTOR_BACKENDS.create("lite", local_dir=str(tmp_path), recognizer="on").load()


def test_a_bad_recogniser_option_is_invalid_argument_naming_it():
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.errors import InvalidArgument

    d = DETECTOR_BACKENDS.create("lite", recognizer="maybe")
    with pytest.raises(InvalidArgument) as e:
        d.load()
    assert e.value.violations[0][0] == "recognizer"


@shipped
@pytest.mark.slow
def test_the_detector_refuses_a_trained_type_not_in_view_and_keeps_the_ones_in_view(two_object_frame):
    """A blue mug and a green spatula in view: their names find them; trained types that are not there are
    NOT_FOUND with the recogniser (their best score said), and the dense map alone takes an object in view for
    at least one of them."""
    from anypart.bench.vision import box_iou
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.detector.stage import detect

    f = two_object_frame
    d = DETECTOR_BACKENDS.create("lite", recognizer="on")
    d.load()
    assert d.recognizer is not None and "+" in d.describe()["weights_sha256"]
    for prompt, right, wrong in (("mug", "mug", "spatula"), ("spatula", "spatula", "mug"), ("blue mug", "mug", "spatula")):
        top = detect(d, f["rgb"], [prompt], 0.05, 0, f["depth"])
        assert top and box_iou(top[0].box, f["boxes"][right]) > 0.5 and box_iou(top[0].box, f["boxes"][wrong]) < 0.1, prompt
    absent = ("hammer", "bottle", "frying pan", "screwdriver", "bucket")
    for prompt in absent:
        got = detect(d, f["rgb"], [prompt], 0.0, 0, f["depth"])
        assert not got or max(g.score for g in got) < 0.05, (prompt, [g.score for g in got])
    off = DETECTOR_BACKENDS.create("lite", recognizer="off")
    off.load()
    assert off.recognizer is None and "+" not in off.describe()["weights_sha256"]
    assert any(detect(off, f["rgb"], [p], 0.05, 0, f["depth"]) for p in absent)  # the map alone accepts one


@shipped
def test_the_recogniser_reads_at_most_a_few_detections_per_prompt_and_the_rest_are_guesses():
    """A map of many components (a noisy frame) costs at most RECOGNIZER_MAX_CHECKS crops a prompt."""
    from anypart.detection import Detection
    from anypart.detector.backends import lite as L
    from anypart.detector.registry import DETECTOR_BACKENDS

    d = DETECTOR_BACKENDS.create("lite", recognizer="on")
    d.load()
    read = []

    class Counting:
        min_prob = 0.5

        def probabilities(self, crops):
            read.append(len(crops))
            return np.ones((len(crops), 1), np.float32)  # every one taken for the prompt's type

    d.recognizer = Counting()
    rgb = np.zeros((60, 80, 3), np.uint8)
    out = [Detection((k, 0, k + 2, 2), 0.5 + k / 100, "mug") for k in range(10)]
    masks = []
    for k in range(10):
        m = np.zeros((60, 80), bool)
        m[0:2, k:k + 2] = True
        masks.append(m)
    d._recognise(out, [(k, [0], masks[k]) for k in range(10)], rgb, None, (80, 60))
    assert read == [L.RECOGNIZER_MAX_CHECKS]
    kept = [o.score for o in out if o.score > 0.05]
    assert len(kept) == L.RECOGNIZER_MAX_CHECKS and min(kept) >= 0.5 + 6 / 100  # the best-scored four
