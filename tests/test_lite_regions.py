"""The region segmenter (lite-regions): class-agnostic regions, the text-conditioned head, its committed weights."""
from __future__ import annotations

import json
import os
import shutil

import numpy as np
import pytest

from anypart.lite import model as lite
from anypart.lite import regions as R


def _crop(handle_colour=(40, 60, 200)):
    """A 96 x 96 RGB-D crop: a table at 0.60 m, a red body standing 8 cm above it and a thin handle beside it."""
    d = np.full((96, 96), 0.60, np.float32)
    rgb = np.full((96, 96, 3), 150, np.uint8)
    d[25:75, 15:60], rgb[25:75, 15:60] = 0.52, (200, 40, 40)
    d[40:60, 60:72], rgb[40:60, 60:72] = 0.55, handle_colour
    d[45:55, 60:66], rgb[45:55, 60:66] = 0.60, 150  # the handle's hole shows the table
    return rgb, d


def test_regions_cover_the_object_not_the_table_and_are_deterministic():
    rgb, d = _crop()
    a, b = R.propose(rgb, d, seed=3), R.propose(rgb, d, seed=3)
    assert np.array_equal(a.labels, b.labels) and np.allclose(a.features, b.features)
    on_object = d < 0.59
    assert (a.object_mask == on_object).mean() > 0.97  # the border ring's plane is the table
    assert np.all(a.labels[~a.object_mask] == -1) and np.all(a.labels[a.object_mask] >= 0)
    assert a.features.shape == (a.n, R.N_FEATURES) and np.isfinite(a.features).all()
    # the handle's regions (blue) and the body's (red) are never one region
    handle = (rgb[..., 2] == 200)
    body = (rgb[..., 0] == 200)
    for j in range(a.n):
        m = a.labels == j
        assert not (handle[m].mean() > 0.2 and body[m].mean() > 0.2)
    # the thin handle is narrower and nearer the outline than the body's middle
    hj = np.bincount(a.labels[handle], minlength=a.n).argmax()
    bj = np.bincount(a.labels[body & (np.abs(np.arange(96) - 37)[None, :] < 6)], minlength=a.n).argmax()
    assert a.features[hj, 5] < a.features[bj, 5] and a.features[hj, 8] < a.features[bj, 8]


def test_shape_class_features_tell_a_loop_handle_from_the_body():
    rgb, d = _crop()
    a = R.propose(rgb, d, seed=3)
    handle, body = (rgb[..., 2] == 200), (rgb[..., 0] == 200)
    hj = np.bincount(a.labels[handle], minlength=a.n).argmax()
    bj = np.bincount(a.labels[body & (np.abs(np.arange(96) - 37)[None, :] < 6)], minlength=a.n).argmax()
    fh, fb = a.features[hj], a.features[bj]
    assert fh[37] > 0.2 and fb[37] == 0.0  # beside the opening the table shows through: a loop
    assert abs(fh[30] - 5 / 8) < 0.1 and abs(fb[30] - 1.0) < 0.05  # 5 and 8 cm above the table, of 8
    assert fh[32] > fb[32]  # the handle is farther from the body's thick middle, inside the object
    assert fh[38] > 0.5 and fb[38] == 0.0  # in front of the opening; the body's middle has no occluding edge
    assert fb[39] < 0.05  # the body's top is flat
    # a reader of the first 30 features gets the same 30, and no shape-class work is done for it
    b = R.propose(rgb, d, seed=3, n_features=30)
    assert np.array_equal(b.features[:, :30], a.features[:, :30]) and not b.features[:, 30:].any()
    # a pixel-step geodesic on an L: the far end of the arm is as far as the path, not the straight line
    L = np.zeros((20, 20), bool)
    L[2:18, 2:5], L[15:18, 2:18] = True, True
    g = R.geodesic(L, (2, 3))
    assert g[16, 17] >= 22 and g[0, 0] == -1  # 14 steps as the crow flies (8-connected), 25 round the corner


def test_without_depth_or_plane_the_whole_crop_is_the_object():
    rgb, _ = _crop()
    r = R.propose(rgb, None)
    assert r.object_mask.all() and r.n >= 1
    flat = R.propose(rgb, np.full((96, 96), 0.5, np.float32))  # a plane only: nothing stands above it
    assert flat.n == 0 and not flat.object_mask.any() and flat.features.shape == (0, R.N_FEATURES)


def test_a_crop_of_noise_costs_a_bounded_number_of_regions():
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (300, 300, 3)).astype(np.uint8)  # any size: analysed at WORK_SIZE
    d = (0.5 + 0.1 * rng.random((300, 300))).astype(np.float32)
    r = R.propose(rgb, d)
    assert 0 < r.n <= R.MAX_PIECES and r.labels.max() == r.n - 1 and np.isfinite(r.features).all()


def test_paste_returns_the_union_of_accepted_regions_at_the_crop_size():
    rgb, d = _crop()
    r = R.propose(rgb, d)
    acc = np.zeros(r.n, bool)
    acc[0] = True
    m = R.paste(r, acc, (48, 200))
    assert m.shape == (48, 200) and m.any()
    assert not R.paste(r, np.zeros(r.n, bool), (48, 200)).any()


def test_the_head_scores_each_region_and_ignores_padding():
    import torch

    from anypart.lite.partnet import PartNet, PartNetConfig

    torch.manual_seed(0)
    net = PartNet(PartNetConfig(n_features=R.N_FEATURES, hidden=16))
    f = torch.randn(2, 6, R.N_FEATURES)
    valid = torch.tensor([[True] * 6, [True] * 3 + [False] * 3])
    t = torch.randn(2, 384)
    out = net(f, valid, t)
    f2 = f.clone()
    f2[1, 3:] = 1e3  # padding changes nothing for the valid regions
    assert torch.allclose(out[1, :3], net(f2, valid, t)[1, :3], atol=1e-5)
    assert out.shape == (2, 6)


# ------------------------------------------------------------------------------------------ committed weights
from anypart.lite import partnet  # noqa: E402

weights = pytest.mark.skipif(not partnet.weights_present(), reason="the part head's weights are not in the package")
object_weights = pytest.mark.skipif(not partnet.weights_present(files=(partnet.OBJECT_WEIGHTS_FILE,
                                                                       partnet.OBJECT_CARD_FILE)),
                                    reason="the object head's weights are not in the package")


def _strict_load_refuses_a_missing_key(tmp_path, model, weights_file, card_file):
    from safetensors.torch import load_file, save_file

    from anypart.errors import FailedPrecondition

    state = load_file(os.path.join(lite.WEIGHTS_DIR, weights_file))
    dropped = sorted(state)[0]
    del state[dropped]
    save_file(state, str(tmp_path / weights_file))
    shutil.copy(os.path.join(lite.WEIGHTS_DIR, card_file), tmp_path / card_file)
    with pytest.raises(FailedPrecondition, match=f"missing \\['{dropped}'\\]"):
        model(str(tmp_path))


@weights
def test_committed_part_head_is_small_loads_strictly_and_matches_the_recorded_hash(tmp_path):
    path = os.path.join(lite.WEIGHTS_DIR, partnet.WEIGHTS_FILE)
    assert os.path.getsize(path) <= 20 * 1024 * 1024
    card = json.load(open(os.path.join(lite.WEIGHTS_DIR, partnet.CARD_FILE)))
    assert card["command"].startswith("anypart train parts") and len(card["held_out_types"]) >= 3
    assert set(card["training_types"]).isdisjoint(card["held_out_types"])
    assert 0.5 <= card["calibration"]["segmenter_min_score"] < 1.0
    m = partnet.PartModel()
    assert not m.net.training and m.sha256 == partnet.weights_sha256()
    # the README's vision figures were measured with these weights (their JSON records the hash)
    rec = json.load(open(os.path.join(os.path.dirname(__file__), "..", "docs", "results", "perception",
                                      "vision_lite_regions_seed11.json")))
    row = rec["rows"][0]
    assert row["segmenter"] == "lite-regions" and row["weights_sha256"]["segmenter"] == m.sha256
    _strict_load_refuses_a_missing_key(tmp_path, partnet.PartModel, partnet.WEIGHTS_FILE, partnet.CARD_FILE)


@object_weights
def test_committed_object_head_loads_strictly_and_reads_the_shipped_dense_weights(tmp_path):
    o = partnet.ObjectModel()
    card = json.load(open(os.path.join(lite.WEIGHTS_DIR, partnet.OBJECT_CARD_FILE)))
    assert card["command"].startswith("anypart train objects") and 0.5 <= o.min_score < 1.0
    assert card["dense_weights_sha256"] == lite.weights_sha256()  # the dense map it reads is the shipped one
    assert os.path.getsize(os.path.join(lite.WEIGHTS_DIR, partnet.OBJECT_WEIGHTS_FILE)) <= 20 * 1024 * 1024
    _strict_load_refuses_a_missing_key(tmp_path, partnet.ObjectModel, partnet.OBJECT_WEIGHTS_FILE,
                                       partnet.OBJECT_CARD_FILE)


@pytest.fixture(scope="module")
def held_out_renders(tmp_path_factory):
    """Scenes of held-out types rendered now (variants of seed 11, a render seed of their own), dataset layout."""
    from anypart.bench import vision
    from anypart.robot.objects.families import generate_variants

    root = tmp_path_factory.mktemp("regions-renders")
    generate_variants(1, 11, root / "objects", types=["kettle", "axe", "watering can", "thermos", "hair dryer",
                                                       "drill"])
    vision.generate(str(root / "data"), n_single=8, n_multi=0, seed=4, rotations=(0,), flips=(False,),
                    objects=str(root / "objects"))
    return str(root / "data")


def _gt_box_miou(root, model) -> float:
    """Part IoU with the true object box (+5 %) as the crop: the segmenter alone."""
    from anypart.bench.vision import iou, read_dataset
    from anypart.lite.text import without_colours

    out = []
    for _, _, rgb, gt, meta in read_dataset(root):
        H, W = gt.shape
        x0, y0, x1, y1 = meta["object_box"]
        cx, cy, bw, bh = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) * 1.05, (y1 - y0) * 1.05
        c0, r0 = int(max(0, cx - bw / 2)), int(max(0, cy - bh / 2))
        c1, r1 = int(min(W, np.ceil(cx + bw / 2))), int(min(H, np.ceil(cy + bh / 2)))
        m, _, _ = model.segment(rgb[r0:r1, c0:c1], meta["depth_m"][r0:r1, c0:c1],
                                f"{without_colours(meta['object'])} {meta['part']}")
        full = np.zeros((H, W), bool)
        full[r0:r1, c0:c1] = m
        out.append(iou(full, gt))
    return float(np.mean(out))


@weights
@pytest.mark.slow
def test_trained_head_beats_random_heads_on_held_out_types(held_out_renders, tmp_path):
    """On held-out types (never rendered in training), the trained head against three random heads with the same
    card and calibration: random regions accepted at random cannot reach the trained head's part IoU."""
    import torch
    from safetensors.torch import save_file

    trained = _gt_box_miou(held_out_renders, partnet.PartModel())
    randoms = []
    for seed in range(3):
        d = tmp_path / f"random{seed}"
        d.mkdir()
        shutil.copy(os.path.join(lite.WEIGHTS_DIR, partnet.CARD_FILE), d / partnet.CARD_FILE)
        card = json.load(open(d / partnet.CARD_FILE))
        torch.manual_seed(seed)
        net = partnet.PartNet(partnet.PartNetConfig.from_dict(card["config"]))
        save_file({k: v.contiguous() for k, v in net.state_dict().items()}, str(d / partnet.WEIGHTS_FILE))
        randoms.append(_gt_box_miou(held_out_renders, partnet.PartModel(str(d))))
    assert trained > max(randoms) + 0.15, (trained, randoms)


@weights
def test_absent_parts_and_words_that_are_no_part_are_not_found_with_their_best_score(mug_frame_regions):
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    s = SEGMENTER_BACKENDS.create("lite-regions")
    s.load()
    rgb, depth, gt = mug_frame_regions
    mask, score = s.segment(rgb, "handle", "blue mug", depth)
    assert mask.any() and score >= 0.5
    inter = (mask & gt).sum() / max((mask | gt).sum(), 1)
    assert inter > 0.3, inter
    for word in ("piano", "sunset", "bristles"):  # no part at all; a part a mug does not have
        m, sc = s.segment(rgb, word, "blue mug", depth)
        assert not m.any() and 0.0 <= sc < 0.05, (word, sc)
    assert s.describe()["weights_sha256"] == partnet.weights_sha256()


def test_prompt_readings_follow_the_mode_and_reject_an_unknown_one():
    from anypart.segmenter.backends.lite_regions import prompt_readings

    assert prompt_readings("handle", "blue kettle", "object-part") == ["kettle handle"]
    assert prompt_readings("handle", "blue kettle", "part") == ["handle"]
    assert prompt_readings("handle", "blue kettle", "both") == ["kettle handle", "handle"]
    assert prompt_readings("handle", "", "both") == ["handle"]
    read = partnet.shared_head(partnet.PartModel).reads  # the shipped head's card: the 35 trained types' names
    assert prompt_readings("handle", "blue kettle", "read", read) == ["handle"]  # a name it never read
    assert prompt_readings("handle", "blue coffee mug", "read", read) == ["coffee mug handle"]
    with pytest.raises(ValueError, match="prompt_words"):
        prompt_readings("handle", "mug", "parts")


@weights
def test_several_readings_average_their_region_probabilities(mug_frame_regions):
    rgb, depth, _ = mug_frame_regions
    m = partnet.shared_head(partnet.PartModel)
    reg = R.propose(rgb, depth, seed=0)
    a, b = m.score(reg.features, "mug handle"), m.score(reg.features, "handle")
    assert not np.allclose(a, b)  # the object word moves the scores
    _, score, passed = m.segment(rgb, depth, ["mug handle", "handle"])
    mean = (a + b) / 2
    accept = mean >= min(partnet.ACCEPT_PROB, partnet.ACCEPT_REL * mean.max())
    assert passed == (mean.max() >= m.min_score)
    assert score == pytest.approx(float(mean[accept].mean()), rel=1e-5)


@pytest.fixture(scope="module")
def mug_frame_regions(mug_frame):
    """The blue mug's frame (conftest) cropped to its true box (+5 %)."""
    f = mug_frame
    rows, cols = np.nonzero(f["gt_mug"])
    pad_r, pad_c = int(0.025 * (np.ptp(rows) + 1)) + 1, int(0.025 * (np.ptp(cols) + 1)) + 1
    r0, r1 = max(0, rows.min() - pad_r), rows.max() + 1 + pad_r
    c0, c1 = max(0, cols.min() - pad_c), cols.max() + 1 + pad_c
    return f["rgb"][r0:r1, c0:c1], f["depth"][r0:r1, c0:c1], f["gt_handle"][r0:r1, c0:c1]


# ------------------------------------------------------------------------------------------ object proposals
def _frame():
    """A 480 x 640 RGB-D frame: a table at 0.60 m, a red block and a blue block standing on it."""
    d = np.full((480, 640), 0.60, np.float32)
    rgb = np.full((480, 640, 3), 150, np.uint8)
    d[100:200, 100:250], rgb[100:200, 100:250] = 0.50, (200, 30, 30)
    d[300:380, 400:460], rgb[300:380, 400:460] = 0.52, (30, 40, 200)
    return rgb, d


def test_proposals_are_the_objects_above_the_table_with_their_boxes():
    from anypart.lite import proposals as P

    rgb, d = _frame()
    p = P.propose(rgb, d)
    assert p.n == 2 and p.base.shape == (2, P.N_BASE_FEATURES) and np.isfinite(p.base).all()
    boxes = sorted(map(tuple, np.round(p.boxes)))
    assert boxes[0] == pytest.approx((100, 100, 252, 200), abs=5) and boxes[1] == pytest.approx((400, 300, 460, 380), abs=5)
    assert P.propose(rgb, np.zeros_like(d)).n == 0  # no depth, no plane: nothing proposed


def test_colour_words_match_the_proposal_of_that_colour():
    from anypart.lite import proposals as P

    rgb, d = _frame()
    p = P.propose(rgb, d)
    red = int(np.argmin(p.boxes[:, 0]))
    f_red, f_blue, f_none = (P.prompt_features(p, q) for q in ("red mug", "blue mug", "mug"))
    assert f_red.shape == (2, P.N_OBJECT_FEATURES)
    c = P.N_BASE_FEATURES  # 31 has colour, 32 share of the colour, 33 distance to it
    assert f_red[red, c + 1] > 0.8 and f_red[1 - red, c + 1] < 0.1 and f_red[red, c + 2] < f_red[1 - red, c + 2]
    assert f_blue[1 - red, c + 1] > 0.8 and f_blue[red, c + 1] < 0.1
    assert np.all(f_none[:, c:] == 0) and P.colour_words("Gray bowl") == ["grey"]
    dense = np.zeros((96, 128), np.float32)
    dense[20:40, 20:50] = 0.9  # the dense map on the red block
    f = P.prompt_features(p, "mug", dense)
    assert f[red, c + 3] > 0.5 and f[1 - red, c + 3] < 0.01 and f[red, c + 5] > 0.9


def test_the_colour_check_reads_hue_not_lightness():
    """Shading darkens a colour without turning it: a yellow at a third of its brightness is still yellow (its
    nearest name is olive), a white in shade still white (one family with grey and silver); another hue is not."""
    from anypart.lite import proposals as P

    def lab(rgb, scale=1.0):
        return P._lab(np.clip(np.array([rgb] * 10, np.float32) * scale, 0, 255).astype(np.uint8))

    yellow, white, blue = P.COLOUR_RGB["yellow"], P.COLOUR_RGB["white"], P.COLOUR_RGB["blue"]
    dark_yellow = lab(yellow, 0.45)
    assert P.nearest_colour_share(dark_yellow, ["yellow"]) == 0.0  # the name table alone says "olive"
    assert P.colour_match(dark_yellow, ["yellow"]) == 1.0 and P.colour_match(dark_yellow, ["green"]) == 0.0
    assert P.colour_match(lab(white, 0.6), ["white"]) == 1.0 == P.colour_match(lab(white, 0.6), ["grey"])
    assert P.colour_match(lab(white, 0.6), ["black"]) == 0.0 and P.colour_match(lab(white, 0.05), ["black"]) == 1.0
    assert P.colour_match(lab(blue), ["red", "yellow"]) == 0.0 and P.colour_match(lab(blue), ["red", "blue"]) == 1.0
    half = np.concatenate([lab(blue), lab(P.COLOUR_RGB["red"])])  # a two-tone object: the word names half of it
    assert P.colour_match(half, ["red"]) == 0.5 and P.colour_match(half, []) == 1.0
    assert P.colour_match(np.zeros((0, 3)), ["red"]) == 0.0


def test_a_request_read_by_its_part_word_alone_meets_that_readings_own_gate(tmp_path):
    """prompt_words=read: "kettle handle" (a name the head never read) is read as "handle" and gated by the card's
    part-word gate; "mug handle" keeps the object-part reading and its gate."""
    from anypart.lite import model as lite
    from anypart.segmenter.backends.lite_regions import LiteRegionsSegmenter

    for f in (partnet.WEIGHTS_FILE, partnet.CARD_FILE):
        shutil.copy(os.path.join(lite.WEIGHTS_DIR, f), tmp_path / f)
    rgb, depth = _crop()
    seg = LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path), prompt_words="read", grouping="off")
    seg.load()
    found, s_found = seg.segment(rgb, "handle", "kettle", depth)
    read, s_read = seg.segment(rgb, "handle", "mug", depth)
    assert found.any() and read.any() and s_found > 0.05 and s_read > 0.05
    card = json.load(open(tmp_path / partnet.CARD_FILE))
    card["calibration"]["segmenter_min_score_part_word"] = 1.01  # no part-word reading passes (probabilities <= 1)
    json.dump(card, open(tmp_path / partnet.CARD_FILE, "w"))
    strict = LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path), prompt_words="read", grouping="off")
    strict.model = partnet.PartModel(str(tmp_path))  # not the shared head loaded above
    strict.loaded = True
    gone, s_gone = strict.segment(rgb, "handle", "kettle", depth)
    kept, s_kept = strict.segment(rgb, "handle", "mug", depth)
    assert not gone.any() and s_gone < 0.05 and (kept == read).all() and s_kept == pytest.approx(s_read)


def test_detector_options_are_checked_before_serving():
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.errors import FailedPrecondition, InvalidArgument

    for bad in ("off", 1.5, -0.1, None):
        d = DETECTOR_BACKENDS.create("lite", colour_min_share=bad)
        if bad is None:  # not given: the default
            assert d.colour_min_share == 0.2
            continue
        with pytest.raises(InvalidArgument) as e:
            d.load()
        assert e.value.violations[0][0] == "colour_min_share"
    assert DETECTOR_BACKENDS.create("lite", colour_min_share="0.3").colour_min_share == 0.3  # a CLI string
    for key, bad in (("read", "maybe"), ("unread", "dense-ish")):
        with pytest.raises(InvalidArgument) as e:
            _ = DETECTOR_BACKENDS.create("lite-regions", **{key: bad}).routes
        assert e.value.violations[0][0] == key
    assert DETECTOR_BACKENDS.create("lite-regions").routes == ("choose", "dense")

    class NoTypes:  # a card that does not say which names the head read
        card = {}
        retrain = "anypart train objects"
        reads = partnet.ObjectModel.reads

    with pytest.raises(FailedPrecondition, match="training types"):
        NoTypes().reads("mug")


def test_the_region_detector_gates_on_its_calibrated_score_and_needs_depth_for_proposals():
    from anypart.detector.registry import DETECTOR_BACKENDS

    class Stub:  # the head answers fixed probabilities: the red block 0.9, the blue one 0.3
        card = {"training_types": ["mug", "frying pan"]}  # it read "mug", "coffee mug", "pan", "skillet", ...
        reads = partnet.ObjectModel.reads

        def __init__(self, min_score):
            self.min_score = min_score

        def detect(self, props, prompt, dense=None):
            red = int(np.argmin(props.boxes[:, 0]))
            p = [0.9 if i == red else 0.3 for i in range(props.n)]
            return [(tuple(props.boxes[i]), p[i]) for i in range(props.n)], max(p) >= self.min_score

    rgb, d = _frame()
    det = DETECTOR_BACKENDS.create("lite-regions")

    class Dense:  # the dense network: a confident blob on the blue block only
        config = type("C", (), {"det_size": (48, 64), "depth_clip_m": 0.5})()
        calibration = {"detector_min_score": 0.5, "segmenter_min_score": 0.5}

        def predict(self, role, x, prompts):
            p = np.zeros((len(prompts), 48, 64), np.float32)
            p[:, 31:38, 41:45] = 0.9
            return p

    det.dense = Dense()
    (dense_box,) = det.detect(rgb, ["blue mug"])  # without depth: the dense network's box alone
    assert dense_box.box[0] == pytest.approx(410, abs=15) and 0.5 < dense_box.score <= 0.9  # not a guess
    (red_on_blue,) = det.detect(rgb, ["red mug"])  # the same blob for a red prompt: its pixels are blue
    assert red_on_blue.box == dense_box.box and red_on_blue.score < 0.05
    det.model = Stub(0.6)
    (box,) = det.detect(rgb, ["red mug"], d)  # the blue block stays below the gate
    assert box.score == pytest.approx(0.9) and box.box[0] == pytest.approx(100, abs=5)
    det.model = Stub(0.95)
    (guess,) = det.detect(rgb, ["red mug"], d)  # nothing passes: the best as a guess, NOT_FOUND at 0.05
    assert guess.score < 0.05 and guess.box[0] == pytest.approx(100, abs=5)
    assert det.model.reads("Blue Coffee Mug") and det.model.reads("grey skillet") and not det.model.reads("kettle")
    (unread,) = det.detect(rgb, ["blue kettle"], d)  # a name the head never read: the dense network's box
    assert unread.box[0] == pytest.approx(410, abs=15) and 0.5 < unread.score <= 0.9
    det.options["unread"] = "head"  # every prompt to the head: its guess
    (headed,) = det.detect(rgb, ["blue kettle"], d)
    assert headed.score < 0.05 and headed.box[0] == pytest.approx(100, abs=5)
    det.options.update(unread="dense", read="veto")  # the dense network chooses, the head may refuse
    det.model = Stub(0.6)
    (refused,) = det.detect(rgb, ["blue mug"], d)  # the head scores the blue block 0.3 for it: refused
    assert refused.box[0] == pytest.approx(410, abs=15) and refused.score < 0.05
    det.model = Stub(0.2)
    (kept,) = det.detect(rgb, ["blue mug"], d)
    assert kept.box == refused.box and 0.5 < kept.score <= 0.9


@pytest.mark.slow
def test_both_trainers_write_weights_and_cards_the_backends_load(tmp_path):
    """A tiny run of each trainer (2 scenes, a few steps): files, card, calibration; the served models load them."""
    from anypart.train import objects, parts

    pc = parts.train(str(tmp_path), n_scenes=3, steps=3, calibration_scenes=2, say=lambda *a: None, hidden=16)
    oc = objects.train(str(tmp_path), n_scenes=2, steps=3, calibration_scenes=2, say=lambda *a: None)
    assert pc["command"].startswith("anypart train parts") and oc["command"].startswith("anypart train objects")
    assert "segmenter_min_score" in pc["calibration"] and "detector_min_score" in oc["calibration"]
    assert set(pc["training_types"]).isdisjoint(pc["held_out_types"])
    pm, om = partnet.PartModel(str(tmp_path)), partnet.ObjectModel(str(tmp_path))
    assert pm.sha256 != om.sha256 and pm.net.config.hidden == 16
    rgb, d = _crop()
    mask, score, passed = pm.segment(rgb, d, "mug handle")
    assert mask.shape == (96, 96) and 0.0 <= score <= 1.0


@object_weights
@pytest.mark.slow
def test_the_detector_returns_the_object_the_prompt_names_and_not_found_for_an_absent_one(two_object_frame):
    from anypart.bench.vision import box_iou
    from anypart.detector.stage import detect
    from anypart.detector.registry import DETECTOR_BACKENDS

    d = DETECTOR_BACKENDS.create("lite-regions")
    d.load()
    f = two_object_frame
    assert f["boxes"]["mug"] and f["boxes"]["spatula"]
    for prompt, right, wrong in (("blue mug", "mug", "spatula"), ("spatula", "spatula", "mug"),
                                 ("green spatula", "spatula", "mug")):
        top = detect(d, f["rgb"], [prompt], 0.05, 0, f["depth"])[0]
        assert box_iou(top.box, f["boxes"][right]) > 0.5 and box_iou(top.box, f["boxes"][wrong]) < 0.1, prompt
    for absent in ("yellow screwdriver", "red mug"):  # an absent type; the right type in a wrong colour
        got = detect(d, f["rgb"], [absent], 0.0, 0, f["depth"])
        assert got and max(g.score for g in got) < 0.05, (absent, [g.score for g in got])


@pytest.mark.slow
def test_the_shipped_detector_refuses_a_prompt_in_a_colour_its_object_is_not(two_object_frame):
    """The dense network's map names the mug for "red mug" as for "blue mug"; the pixels do not: with the colour
    check the red prompt is NOT_FOUND (its best score said), without it (``colour_min_share=0``, and the type
    recogniser off) an object in view is returned for it."""
    from anypart.bench.vision import box_iou
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.detector.stage import detect

    f = two_object_frame
    d = DETECTOR_BACKENDS.create("lite")
    d.load()
    for prompt, right in (("blue mug", "mug"), ("green spatula", "spatula")):
        top = detect(d, f["rgb"], [prompt], 0.05, 0, f["depth"])
        assert top and box_iou(top[0].box, f["boxes"][right]) > 0.5, prompt
    for wrong in ("red mug", "yellow mug", "purple spatula"):
        got = detect(d, f["rgb"], [wrong], 0.0, 0, f["depth"])
        assert not got or max(g.score for g in got) < 0.05, (wrong, [g.score for g in got])
    off = DETECTOR_BACKENDS.create("lite", colour_min_share=0, recognizer="off")  # the map alone, no colour check
    off.load()
    top = detect(off, f["rgb"], ["red mug"], 0.05, 0, f["depth"])
    assert top and max(box_iou(top[0].box, b) for b in f["boxes"].values()) > 0.5  # the map alone accepts it


def test_the_gate_curve_counts_kept_and_false_accepted_prompts_and_the_part_iou():
    from anypart.train.folds import gate_curve

    # two regions of 10 px each; prompt 0 names region 0 (scored 0.9), prompt 1 an absent part (best 0.3)
    prob = np.array([[0.9, 0.1], [0.3, 0.2]], np.float32)
    counts = np.full((2, 2), 10.0, np.float32)
    targets = np.array([[1.0, 0.0], [0.0, 0.0]], np.float32)
    c = gate_curve(prob, counts, targets, ["present", "absent part"])
    assert c["0.25"] == {"kept": 1.0, "false_accept": 1.0, "part_iou": 1.0}
    assert c["0.50"] == {"kept": 1.0, "false_accept": 0.0, "part_iou": 1.0}
    assert c["0.95"] == {"kept": 0.0, "false_accept": 0.0, "part_iou": 0.0}


def test_a_fold_gate_is_written_into_the_card_beside_the_trained_types_calibration(tmp_path):
    from anypart.train.folds import apply_gate

    shutil.copy(os.path.join(lite.WEIGHTS_DIR, partnet.CARD_FILE), tmp_path / partnet.CARD_FILE)
    shutil.copy(os.path.join(lite.WEIGHTS_DIR, partnet.WEIGHTS_FILE), tmp_path / partnet.WEIGHTS_FILE)
    before = json.load(open(tmp_path / partnet.CARD_FILE))["calibration"]["segmenter_min_score"]
    curve = {"0.25": {"kept": 0.8, "false_accept": 0.12, "part_iou": 0.35},  # best kept - accepted, but > 5 %
             "0.35": {"kept": 0.6, "false_accept": 0.04, "part_iou": 0.3},
             "0.45": {"kept": 0.5, "false_accept": 0.01, "part_iou": 0.28}}
    folds = {"gate": 0.25, "command": "anypart train parts-folds ...", "unseen_types": curve, "seen_types": {}}
    apply_gate(str(tmp_path), folds, "f.json")
    m = partnet.PartModel(str(tmp_path))
    assert m.min_score == 0.35 and m.card["calibration"]["trained_types_min_score"] == before
    assert m.card["calibration"]["gate_from_folds"]["unseen_types_at_gate"]["false_accept"] == 0.04
    with pytest.raises(ValueError, match="gate"):
        apply_gate(str(tmp_path), {**folds, "unseen_types": {"1.50": {"kept": 1, "false_accept": 0, "part_iou": 1}}})


@pytest.mark.slow
def test_fold_gate_trains_a_head_per_fold_and_never_renders_a_held_out_type(tmp_path):
    from anypart.robot.objects.split import HELD_OUT_TYPES
    from anypart.train.folds import GRID, fold_gate

    out = fold_gate(n_scenes=8, steps=3, seed=0, folds=2, hidden=16, say=lambda *a: None, cache=str(tmp_path / "s.npz"))
    again = fold_gate(n_scenes=8, steps=3, seed=0, folds=2, hidden=16, say=lambda *a: None, cache=str(tmp_path / "s.npz"))
    assert again["unseen_types"] == out["unseen_types"] and again["render_s"] < out["render_s"]
    unseen = [t for f in out["folds"] for t in f["unseen_types"]]
    assert len(out["folds"]) == 2 and not set(unseen) & set(HELD_OUT_TYPES) and len(set(unseen)) == len(unseen)
    assert set(out["unseen_types"]) == {f"{g:.2f}" for g in GRID} and f"{out['gate']:.2f}" in out["unseen_types"]
    kept = [out["unseen_types"][f"{g:.2f}"]["kept"] for g in GRID]
    assert all(a >= b for a, b in zip(kept, kept[1:]))  # a higher gate never keeps more
    assert set(out["unseen_types_by_part_word"]) == {"trained part word", "untrained part word"}


def test_a_part_word_only_the_unseen_fold_has_counts_as_untrained():
    from anypart.train.folds import _exclusive_absent_parts, _names_a_word, _trained_part_words

    words = _trained_part_words(["mug", "knife"])
    assert {"handle", "grip", "blade"} <= words and "bristles" not in words
    got = _names_a_word(["mug handle", "grip", "paint brush bristles", "knife handles", "bristles"], words)
    assert got.tolist() == [True, True, False, False, False]
    samples = {"prompts": ["mug bristles", "mug blade", "paint brush bristles"],
               "kinds": ["absent part", "absent part", "present"]}
    # a negative naming a word only the unseen fold's types have is dropped from training; others stay
    assert _exclusive_absent_parts(samples, ["paint brush"], ["mug", "knife"]).tolist() == [True, False, False]


def test_descriptions_copy_part_samples_with_their_targets_and_name_no_part():
    from anypart.lite.vocabulary import PART_DESCRIPTIONS, part_descriptions
    from anypart.robot.objects.families import FAMILIES
    from anypart.train.lite import trained_part_words
    from anypart.train.parts import prompt_part, with_descriptions

    # every trained part has descriptions, and none of them holds a word that is a part of the world: a part word
    # a fold never trained on is not read through another part's description
    world_parts = {q for f in FAMILIES.values() for q in f.parts}
    assert set(trained_part_words()) <= set(PART_DESCRIPTIONS)
    assert not {w for ds in PART_DESCRIPTIONS.values() for d in ds for w in d.replace("-", " ").split()} & world_parts
    # the part a prompt names: by the type's own parts when present, among the others when absent
    assert prompt_part("bottle lid", "bottle", "present") == "cap" and prompt_part("lid", "pot", "present") == "lid"
    assert prompt_part("mug cover", "mug", "absent part") == "lid" and prompt_part("mug", "mug", "present") is None
    assert prompt_part("mug cover", "mug", "absent part", words={"handle", "cap"}) is None
    t = np.eye(4, dtype=np.float32)
    samples = {"features": np.zeros((2, 4, 3), np.float32), "counts": np.ones((2, 4), np.float32),
               "crop": np.array([0, 0, 1, 1]), "prompts": ["mug handle", "mug banana", "knife blade", "knife spout"],
               "kinds": ["present", "not a part", "present", "absent part"], "targets": t}
    assert with_descriptions(samples, ["mug", "knife"], 0.0, 0) is samples
    out = with_descriptions(samples, ["mug", "knife"], 1.0, 0)
    assert out["prompts"][:4] == samples["prompts"] and len(out["prompts"]) == 7  # "not a part" is never described
    for prompt, row, part, type_ in zip(out["prompts"][4:], out["targets"][4:], ("handle", "blade", "spout"),
                                        ("mug", "knife", "knife")):
        assert any(prompt == d or prompt == f"{n} {d}" for d in part_descriptions(part)
                   for n in ("mug", "coffee mug", "knife", "kitchen knife")), prompt
    np.testing.assert_array_equal(out["targets"][4:], t[[0, 2, 3]])
    assert out["kinds"][4:] == ["present", "present", "absent part"] and out["crop"][4:].tolist() == [0, 1, 1]
    with pytest.raises(ValueError, match="descriptions"):
        with_descriptions(samples, ["mug", "knife"], 1.5, 0)


def test_the_crop_cache_reads_back_the_crops_it_wrote_and_only_for_its_key(tmp_path):
    from anypart.train.parts import load_crops, save_crops

    rng = np.random.default_rng(0)
    crops = [(rng.integers(0, 255, (96, 96, 3)).astype(np.uint8), rng.random((96, 96)).astype(np.float32),
              {"handle": rng.random((96, 96)) > 0.5, "body": rng.random((96, 96)) > 0.7}, "mug"),
             (rng.integers(0, 255, (96, 96, 3)).astype(np.uint8), rng.random((96, 96)).astype(np.float32), {},
              "bowl")]
    key = {"scenes": 2, "seed": 7, "types": "bowl,mug", "work_size": R.WORK_SIZE}
    path = str(tmp_path / "crops.npz")
    save_crops(path, crops, key)
    back = load_crops(path, dict(key))
    assert len(back) == 2 and [c[3] for c in back] == ["mug", "bowl"] and back[1][2] == {}
    for a, b in zip(crops, back):
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and set(a[2]) == set(b[2])
        assert all(np.array_equal(a[2][q], b[2][q]) for q in a[2])
    assert load_crops(path, {**key, "seed": 8}) is None  # another render: not these crops


def test_a_head_reads_the_first_features_of_its_card_from_regions_of_a_later_version(tmp_path):
    """Features are only ever appended: a head trained on the first 30 scores today's 40-column regions on those 30
    (the same probabilities as the 30 columns alone), and a head of all of them reads all."""
    import torch

    from anypart.lite.partnet import PartNet, PartNetConfig
    from anypart.train.parts import save_head

    torch.manual_seed(0)
    rgb, d = _crop()
    feats = R.propose(rgb, d, seed=3).features
    assert feats.shape[1] == R.N_FEATURES > 30
    other = feats.copy()
    other[:, 30:] = 7.0
    for n in (30, R.N_FEATURES):
        net = PartNet(PartNetConfig(n_features=n, hidden=16))
        save_head(net, {"config": net.config.to_dict(), "calibration": {"segmenter_min_score": 0.1}}, str(tmp_path / str(n)),
                  partnet.WEIGHTS_FILE, partnet.CARD_FILE)
        m = partnet.PartModel(str(tmp_path / str(n)))
        p = m.score(feats, "mug handle")
        assert p.shape == (len(feats),)
        # what the last columns say reaches only a head that read them
        assert np.allclose(m.score(other, "mug handle"), p) == (n == 30)
    # training's own scoring (calibration, folds) reads a head's columns the same way
    from anypart.train.parts import region_probabilities

    small = partnet.PartModel(str(tmp_path / "30"))
    samples = {"features": feats[None].astype(np.float32), "counts": np.ones((1, len(feats)), np.float32),
               "crop": np.array([0]), "prompts": ["mug handle"]}
    assert np.allclose(region_probabilities(small.net, samples)[0], small.score(feats, "mug handle"), atol=1e-5)


def test_snap_reads_a_prompt_through_its_nearest_vocabulary_rows():
    from anypart.lite.text import snap

    rng = np.random.default_rng(0)
    V = rng.normal(size=(20, 16)).astype(np.float32)
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    assert np.allclose(snap(V[:3], V, k=5, tau=0.01), V[:3], atol=1e-3)  # a vocabulary row stays itself
    q = V[4] + V[7]
    q = (q / np.linalg.norm(q))[None]
    s = snap(q, V, k=2, tau=10.0)  # the two nearest rows, nearly equal weights: their mean direction
    m = (V[4] + V[7]) / np.linalg.norm(V[4] + V[7])
    assert np.allclose(s[0], m, atol=1e-2) and np.isclose(np.linalg.norm(s[0]), 1.0)
    assert snap(q, V, k=100).shape == (1, 16)  # k beyond the vocabulary: all of it
    assert np.array_equal(snap(q, np.zeros((0, 16), np.float32)), q.astype(np.float32))


def test_prompt_snap_reads_a_prompt_through_the_cards_training_prompts(tmp_path):
    import torch

    from anypart.errors import FailedPrecondition, InvalidArgument
    from anypart.lite.partnet import PartNet, PartNetConfig
    from anypart.segmenter.backends.lite_regions import LiteRegionsSegmenter
    from anypart.train.parts import save_head

    torch.manual_seed(0)
    net = PartNet(PartNetConfig(n_features=R.N_FEATURES, hidden=16))
    card = {"config": net.config.to_dict(), "calibration": {"segmenter_min_score": 0.0}}
    save_head(net, card, str(tmp_path / "bare"), partnet.WEIGHTS_FILE, partnet.CARD_FILE)
    save_head(net, {**card, "prompts": ["mug handle", "knife blade", "pot lid"]}, str(tmp_path / "vocab"),
              partnet.WEIGHTS_FILE, partnet.CARD_FILE)
    for bad in ("16", "x:0.1", "0:0.1", "8:0"):
        with pytest.raises(InvalidArgument) as e:
            LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path / "vocab"), prompt_snap=bad).load()
        assert e.value.violations[0][0] == "prompt_snap"
    with pytest.raises(FailedPrecondition, match="training prompts"):  # nothing to snap to: refused at load
        LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path / "bare"), prompt_snap="2:0.05").load()
    m = partnet.PartModel(str(tmp_path / "vocab"))
    feats = R.propose(*_crop(), seed=3).features
    # a training prompt reads as itself; k = 1 reads any prompt as its nearest training prompt
    assert np.abs(m.score(feats, "mug handle", snap=(3, 0.001)) - m.score(feats, "mug handle")).max() < 1e-6
    near = m.score(feats, "mug handle")
    assert np.abs(m.score(feats, "cup grip", snap=(1, 0.05)) - near).max() < 1e-6
    assert np.abs(m.score(feats, "cup grip") - near).max() > 1e-5  # as written it reads otherwise


@pytest.mark.slow
def test_unread_objectness_answers_a_word_the_network_never_read_from_the_objects_in_view(two_object_frame,
                                                                                           monkeypatch):
    """``unread=objectness``: where the map fails the gate (forced here) and the object word is one the network never
    read, the answer is an above-plane object, the one the colour word names, scored in (0.05, 0.5]; a word it read
    stays a guess, and the default (``unread=map``) answers nothing."""
    from anypart.bench.vision import box_iou
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.detector.stage import detect
    from anypart.errors import InvalidArgument

    f = two_object_frame
    with pytest.raises(InvalidArgument) as e:
        DETECTOR_BACKENDS.create("lite", unread="guess").load()
    assert e.value.violations[0][0] == "unread"
    d = DETECTOR_BACKENDS.create("lite", unread="objectness")
    d.load()
    assert d.reads_object("green spatula") and d.reads_object("mug") and not d.reads_object("green blicket")
    monkeypatch.setitem(d.model.calibration, "detector_min_score", 1.01)  # no map passes the gate
    for prompt, right, wrong in (("green blicket", "spatula", "mug"), ("blue blicket", "mug", "spatula")):
        top = detect(d, f["rgb"], [prompt], 0.05, 0, f["depth"])
        assert top and 0.05 < top[0].score <= 0.5, (prompt, top)
        assert box_iou(top[0].box, f["boxes"][right]) > 0.5 and box_iou(top[0].box, f["boxes"][wrong]) < 0.1, prompt
    top = detect(d, f["rgb"], ["blicket"], 0.05, 0, f["depth"])
    assert top and max(box_iou(top[0].box, b) for b in f["boxes"].values()) > 0.5
    for read in ("green spatula", "mug", "purple blicket"):  # read words, and a colour no object in view has
        got = detect(d, f["rgb"], [read], 0.0, 0, f["depth"])
        assert not got or max(g.score for g in got) < 0.05, (read, got)
    default = DETECTOR_BACKENDS.create("lite")
    default.load()
    monkeypatch.setitem(default.model.calibration, "detector_min_score", 1.01)
    got = detect(default, f["rgb"], ["green blicket"], 0.0, 0, f["depth"])
    assert not got or max(g.score for g in got) < 0.05
