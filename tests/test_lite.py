"""The lite perception: committed weights load strictly, beat random weights on fresh renders, served over gRPC."""
from __future__ import annotations

import json
import os
import shutil

import numpy as np
import pytest

from anypart.lite import model as lite

pytestmark = pytest.mark.skipif(not lite.weights_present(), reason="lite weights are not in the package")


@pytest.fixture(scope="module")
def random_weights_dir(tmp_path_factory):
    """The committed config with freshly initialised (random) weights, saved as the real ones are."""
    import torch
    from safetensors.torch import save_file

    from anypart.lite.net import LiteConfig, LiteNet

    d = tmp_path_factory.mktemp("lite-random")
    shutil.copy(os.path.join(lite.WEIGHTS_DIR, "config.json"), d / "config.json")
    with open(d / "config.json") as f:
        cfg = LiteConfig.from_dict(json.load(f)["config"])
    torch.manual_seed(0)
    save_file({k: v.contiguous() for k, v in LiteNet(cfg).state_dict().items()}, str(d / "lite.safetensors"))
    return str(d)


def test_committed_weights_are_small_and_load_strictly(tmp_path):
    from anypart.errors import FailedPrecondition

    size = os.path.getsize(os.path.join(lite.WEIGHTS_DIR, "lite.safetensors"))
    assert size <= 20 * 1024 * 1024
    card = json.load(open(os.path.join(lite.WEIGHTS_DIR, "config.json")))
    assert card["command"].startswith("anypart train lite") and "seed" in card and len(card["held_out_types"]) >= 3
    m = lite.LiteModel()
    assert m.net.training is False
    # a key missing from the file: FAILED_PRECONDITION naming it
    from safetensors.torch import load_file, save_file

    state = load_file(os.path.join(lite.WEIGHTS_DIR, "lite.safetensors"))
    dropped = sorted(state)[0]
    del state[dropped]
    save_file(state, str(tmp_path / "lite.safetensors"))
    shutil.copy(os.path.join(lite.WEIGHTS_DIR, "config.json"), tmp_path / "config.json")
    with pytest.raises(FailedPrecondition, match="missing"):
        lite.LiteModel(str(tmp_path))


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    """A few simulator scenes rendered now (fixed seed, variants nobody trained on, resting poses drawn by the
    seed), in the dataset layout: six of the world's trained types."""
    from anypart.bench import vision
    from anypart.robot.objects.families import generate_variants

    root = tmp_path_factory.mktemp("lite-renders")
    generate_variants(1, 11, root / "objects", types=["mug", "pot", "jug", "spatula", "bucket", "hammer"])
    vision.generate(str(root / "data"), n_single=6, n_multi=1, seed=3, rotations=(0,), flips=(False,),
                    objects=str(root / "objects"))
    return str(root / "data")


def _score(root, local_dir=None):
    from anypart.bench import vision
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    d = DETECTOR_BACKENDS.create("lite", local_dir=local_dir)
    s = SEGMENTER_BACKENDS.create("lite", local_dir=local_dir)
    d.load()
    s.load()
    r = vision.evaluate(root, d, s, absent=False)
    ious = [v for v in (r["miou_single"], r["miou_multi"]) if v is not None]
    return float(np.mean(ious)), r["box_iou_lt_0.8"]


@pytest.mark.slow
def test_trained_weights_segment_parts_that_random_weights_cannot(renders, random_weights_dir):
    miou, bad_boxes = _score(renders)
    miou_random, bad_random = _score(renders, random_weights_dir)
    assert miou > 0.3, miou  # the committed weights: 0.44 here (0.31 single, 0.57 clutter)
    assert miou_random < 0.1, miou_random  # the threshold is out of reach of an untrained network
    assert bad_boxes < 0.7 and bad_random > 0.9


@pytest.mark.slow
def test_both_roles_over_grpc_and_not_found_with_the_best_score(lite_cluster, mug_frame):
    import grpc

    from anypart.client import AnyPartClient
    from anypart.codec import encode_depth, encode_image
    from anypart.errors import InvalidArgument, NotFound
    from anypart.v1 import detector_pb2, detector_pb2_grpc, segmenter_pb2, segmenter_pb2_grpc

    f = mug_frame
    with grpc.insecure_channel(lite_cluster["detector"].address) as ch:
        r = detector_pb2_grpc.DetectorServiceStub(ch).Detect(detector_pb2.DetectRequest(
            image=encode_image(f["rgb"]), depth=encode_depth(f["depth"]), prompts=["blue mug"]), timeout=30)
    assert r.boxes and r.boxes[0].score >= 0.5
    b = r.boxes[0]
    x0, y0, x1, y1 = int(b.x0), int(b.y0), int(b.x1), int(b.y1)
    with grpc.insecure_channel(lite_cluster["segmenter"].address) as ch:
        s = segmenter_pb2_grpc.PartSegmenterServiceStub(ch).Segment(segmenter_pb2.SegmentRequest(
            image=encode_image(f["rgb"][y0:y1, x0:x1]), depth=encode_depth(f["depth"][y0:y1, x0:x1]),
            part_prompt="handle", object_prompt="blue mug"), timeout=30)
    assert s.mask.height == y1 - y0 and s.mask.width == x1 - x0
    with AnyPartClient(lite_cluster["orchestrator"].address) as c:
        res = c.grasp_part(f["rgb"], f["depth"], f["K"], "blue mug, handle", timeout=60)
        gt = f["gt_handle"]
        # random weights give 0 (the committed weights: 0.38 in make demo's frame)
        assert (res.mask & gt).sum() / max(1, (res.mask | gt).sum()) > 0.2
        with pytest.raises(NotFound) as e:
            # an absent type lite rejects on this frame (it takes the mug for many others: docs/perception.md)
            c.grasp_part(f["rgb"], f["depth"], f["K"], "bottle, cap", timeout=60)
        assert "best score" in e.value.message or "nothing" in e.value.message
        for bad in ("mug\x00, handle", "mug, " + "h" * 300):
            with pytest.raises(InvalidArgument):
                c.grasp_part(f["rgb"], f["depth"], f["K"], bad, timeout=60)


@pytest.mark.slow
def test_end_to_end_latency_with_lite_perception_reports_stages_and_memory():
    from anypart.bench.latency import run_perception

    res = run_perception(n=1, grasps=("antipodal",))
    row = res["configs"]["lite perception + antipodal"]
    assert {"detect", "segment", "prepare_scene", "predict_grasps"} <= set(row["stages_ms"])
    # one request (n=1): its round trip holds its sequential stages, detection, segmentation and the grasps (PrepareScene
    # overlaps perception, so it is not added)
    st = row["stages_ms"]
    assert row["median_ms"] >= st["detect"] + st["segment"] + st["predict_grasps"]
    assert set(row["peak_rss_mb"]) == {"detector", "segmenter", "grasp", "orchestrator"}


def test_the_text_encoder_is_transformers_bert_without_transformers(tmp_path):
    """anypart.lite.minilm runs all-MiniLM-L6-v2 with torch alone: the same token ids as transformers' tokenizer and
    the same last hidden states as its BertModel (measured: 3e-6 at most), on the lite vocabulary and odd prompts;
    the served embeddings (mean-pooled, unit) within 1e-5."""
    import torch
    from transformers import AutoModel, AutoTokenizer

    from anypart.lite import vocabulary as voc
    from anypart.lite.minilm import MiniLM
    from anypart.lite.text import TextEncoder, model_dir

    path = model_dir()
    texts = sorted({w for ws in voc.PART_SYNONYMS.values() for w in ws} | set(voc.TYPE_SYNONYMS))
    texts += ["pick up the red mug by its handle", "", "a " * 100, "\u00dcn\u00efc\u00f6d\u00e9  spaces\tand\nnewlines", "x"]
    tok = AutoTokenizer.from_pretrained(path, local_files_only=True)
    ref = AutoModel.from_pretrained(path, local_files_only=True).eval()
    ours = MiniLM(path)
    with torch.inference_mode():
        t = tok(texts, padding=True, truncation=True, max_length=64, return_tensors="pt")
        r = ref(**t).last_hidden_state
        o, mask = ours.encode(texts, 64)
    assert torch.equal(t["input_ids"], ours.tokenize(texts, 64)[0]) and torch.equal(t["attention_mask"], mask)
    assert (r - o)[mask.bool()].abs().max().item() < 1e-4
    m = t["attention_mask"].unsqueeze(-1).float()
    want = torch.nn.functional.normalize((r * m).sum(1) / m.sum(1).clamp(min=1e-9), dim=-1).numpy()
    assert np.abs(TextEncoder(path).encode(texts) - want).max() < 1e-5
    from safetensors.torch import load_file, save_file

    bad = tmp_path / "minilm"
    shutil.copytree(path, bad)
    w = load_file(os.path.join(path, "model.safetensors"))
    save_file({k: v for k, v in w.items() if "layer.5." not in k}, str(bad / "model.safetensors"))
    with pytest.raises(ValueError, match="lacks"):  # a weights file without a layer is refused, not run
        MiniLM(str(bad))


def test_training_prompts_never_read_a_held_out_word():
    """lite's training words come from the trained types only: no held-out type name or part word, and the words
    that stand for "no part" name no part of the world (anypart.lite.vocabulary)."""
    from anypart.lite import vocabulary as voc
    from anypart.lite.net import LiteConfig
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import HELD_OUT_PART_WORDS, HELD_OUT_TYPES
    from anypart.train import lite as tr

    held = set(HELD_OUT_TYPES) | set(HELD_OUT_PART_WORDS)
    assert not set(voc.TYPE_SYNONYMS) & set(HELD_OUT_TYPES)
    assert not {w for ws in voc.PART_SYNONYMS.values() for w in ws} & set(HELD_OUT_PART_WORDS)
    described = {w for ds in voc.PART_DESCRIPTIONS.values() for d in ds for w in d.replace("-", " ").split()}
    assert not described & {w for t in held for w in t.split()}  # descriptions read no held-out word either
    world_parts = {q for f in FAMILIES.values() for q in f.parts}
    assert not set(voc.NOT_PART_WORDS) & (world_parts | held)
    assert set(tr.trained_part_words()) <= world_parts - set(HELD_OUT_PART_WORDS)
    cfg = LiteConfig(channels=(4, 4, 4, 4), det_size=(48, 64), seg_size=(32, 32))
    det, seg = tr.render_dataset(3, 5, tr.training_types(), cfg, distractors=False)
    words = {w for p in det.prompts + seg.prompts for w in p.split()}
    assert not words & {w for t in held for w in t.split()} - {"body", "handle", "base"}, words
    # every kind of sample is there: targets and each reason for an empty one; an empty target is empty
    assert {"present", "absent"} <= set(det.kinds) and "present" in seg.kinds
    for s in (det, seg):
        empty = ~s.y.reshape(len(s.y), -1).any(1)
        assert all(empty[i] for i, k in enumerate(s.kinds) if k != "present")


def test_the_calibrated_score_turns_weak_answers_into_not_found():
    """A component below the weights' calibrated detector score is a guess (score < 0.05: NOT_FOUND at the default
    threshold); one above keeps its mean probability; the segmenter likewise returns no mask below its score."""
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    class Stub:  # the network answers one blob of probability 0.7
        config = type("C", (), {"det_size": (48, 64), "seg_size": (32, 32), "depth_clip_m": 0.5})()

        def __init__(self, det_min, seg_min):
            self.calibration = {"detector_min_score": det_min, "segmenter_min_score": seg_min}

        def predict(self, role, x, prompts):
            p = np.zeros((len(prompts),) + x.shape[-2:], np.float32)
            p[:, 8:30, 10:40] = 0.7
            return p

    img = np.zeros((96, 128, 3), np.uint8)
    for det_min, seg_min, accepted in ((0.6, 0.6, True), (0.8, 0.8, False)):
        d, s = DETECTOR_BACKENDS.create("lite"), SEGMENTER_BACKENDS.create("lite")
        d.model = s.model = Stub(det_min, seg_min)
        (box,) = d.detect(img, ["mug"])
        mask, score = s.segment(img[:64, :64], "handle", "mug")
        if accepted:
            assert box.score == pytest.approx(0.7, abs=0.03) and mask.any() and score == pytest.approx(0.7, abs=0.03)
        else:
            assert box.score < 0.05 and not mask.any() and score < 0.05


def test_absent_prompts_name_nothing_in_the_sample_and_are_the_same_each_run():
    from anypart.bench.vision import BENCH_NOT_PART_WORDS, absent_prompts
    from anypart.lite.vocabulary import NOT_PART_WORDS
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import group_of

    assert not set(BENCH_NOT_PART_WORDS) & set(NOT_PART_WORDS)  # the bench asks words training never used
    types = list(FAMILIES)
    meta = {"object": "red milk jug", "part": "handle", "parts": ["body", "handle", "neck", "cap"],
            "scene_objects": ["red milk jug", "blue mug", "green kettle"]}
    for sid in ("single/000_n+0", "multi/004_f-30", "multi/010_n+90"):
        a = absent_prompts(meta, sid, types)
        assert a == absent_prompts(meta, sid, types)
        assert group_of(a["absent trained type"]) == "trained" and group_of(a["absent held-out type"]) == "held-out"
        for t in (a["absent trained type"], a["absent held-out type"]):
            assert not {"milk", "jug", "mug", "kettle"} & set(t.split())
        assert a["absent part"] not in meta["parts"] and a["not a part"] in BENCH_NOT_PART_WORDS
        colour, _, type_ = a["wrong colour"].partition(" ")
        assert type_ == "milk jug" and colour not in {"red", "blue", "green"}


def test_the_large_configuration_for_a_gpu_machine_builds_runs_and_fits_the_weight_budget():
    """`anypart train lite --size large --device cuda` trains this network with the same code; its fp16 weights
    stay under the 20 MB budget, and both roles run on its input sizes."""
    import torch

    from anypart.lite.net import DETECTOR, SEGMENTER, LiteNet, n_parameters
    from anypart.train.lite import SIZES

    cfg = SIZES["large"]
    net = LiteNet(cfg).eval()
    assert n_parameters(net) * 2 < 20 * 1024 * 1024 and n_parameters(net) > 2 * n_parameters(LiteNet(SIZES["small"]))
    with torch.inference_mode():
        for role, size in ((DETECTOR, cfg.det_size), (SEGMENTER, cfg.seg_size)):
            out = net(torch.zeros(1, 5, *size), torch.zeros(1, cfg.text_dim), torch.full((1,), role))
            assert out.shape == (1, 1, *size)
