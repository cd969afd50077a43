"""Detector and part-segmenter backends on tiny random HF models, offline, through the real loading path."""
from __future__ import annotations

import grpc
import numpy as np
import pytest

pytest.importorskip("transformers")
from tests import hf_tiny  # noqa: E402

IMG = (np.random.default_rng(0).random((120, 160, 3)) * 255).astype(np.uint8)


@pytest.fixture(scope="module")
def model_dirs(tmp_path_factory):
    root = tmp_path_factory.mktemp("hf")
    return {
        "owlv2": hf_tiny.owl(str(root / "owlv2"), "owlv2"),
        "owlvit": hf_tiny.owl(str(root / "owlvit"), "owlvit"),
        "grounding-dino": hf_tiny.grounding_dino(str(root / "gdino")),
        "clipseg": hf_tiny.clipseg(str(root / "clipseg")),
        "sam": hf_tiny.sam(str(root / "sam")),
        "sam2": hf_tiny.sam2(str(root / "sam2")),
    }


def test_real_clip_tokenisation_offline():
    tok = hf_tiny.clip_tokenizer()
    assert len(hf_tiny.clip_vocab()[0]) == 49408
    assert tok("a photo of a cat")["input_ids"] == [49406, 320, 1125, 539, 320, 2368, 49407]


@pytest.mark.parametrize("family", ["owlv2", "owlvit", "grounding-dino"])
def test_detector_families_load_and_detect(model_dirs, family):
    from anypart.hf_detection import HFZeroShotDetector
    from anypart.detector.stage import detect

    b = HFZeroShotDetector(f"tiny-{family}", local_dir=model_dirs[family])
    assert b.weights_present()
    b.load()
    b.warmup()
    assert b.family == family
    boxes = detect(b, IMG, ["red mug", "cup"], max_boxes=5)
    assert 1 <= len(boxes) <= 5
    for bx in boxes:
        x0, y0, x1, y1 = bx.box
        assert 0 <= x0 < x1 <= 160 and 0 <= y0 < y1 <= 120 and bx.label in ("red mug", "cup")
    assert [bx.score for bx in boxes] == sorted((bx.score for bx in boxes), reverse=True)
    assert ("red mug", "cup") in b._text_cache  # the prompts' tokens are cached ...
    n = len(b._text_cache)
    detect(b, IMG, ["red mug", "cup"])
    assert len(b._text_cache) == n  # ... and reused


@pytest.mark.parametrize("family,expected", [
    ("owlv2", (256.0, 128.0, 384.0, 192.0)),  # OWLv2 pads 640x480 to a 640 square: y scales by 640
    ("owlvit", (256.0, 96.0, 384.0, 144.0)),  # OWL-ViT stretches: y scales by 480
])
def test_boxes_come_back_in_original_pixels(model_dirs, family, expected, monkeypatch):
    """A head output whose answer is known: one patch wins with box (cx, cy, w, h) = (.5, .25, .2, .1)."""
    import torch
    from types import SimpleNamespace

    from anypart.hf_detection import HFZeroShotDetector

    b = HFZeroShotDetector("t", local_dir=model_dirs[family])
    b.load()
    n = 16
    logits = torch.full((1, n, 2), -10.0)
    logits[0, 3, 0] = 5.0
    boxes = torch.tensor([[0.5, 0.25, 0.2, 0.1]]).repeat(1, n, 1)
    monkeypatch.setattr(b, "_owl_forward", lambda pixels, prompts: SimpleNamespace(logits=logits, pred_boxes=boxes))
    dets = b.detect(np.zeros((480, 640, 3), np.uint8), ["mug", "cup"])
    best = max(dets, key=lambda d: d.score)
    assert best.label == "mug" and best.score == pytest.approx(torch.sigmoid(torch.tensor(5.0)).item(), rel=1e-5)
    np.testing.assert_allclose(best.box, expected, atol=1e-3)


@pytest.mark.parametrize("family", ["owlv2", "owlvit"])
def test_cached_text_embeddings_give_the_models_own_forward(model_dirs, family):
    """The cached path (text tower once per prompt list, image tower + heads per request) equals forward()."""
    import torch
    from PIL import Image

    from anypart.hf_detection import HFZeroShotDetector

    b = HFZeroShotDetector("t", local_dir=model_dirs[family])
    b.load()
    prompts = ["red mug", "cup", "knife"]
    pixels = b.image_processor(images=Image.fromarray(IMG), return_tensors="pt")["pixel_values"]
    with torch.inference_mode():
        ref = b.model(pixel_values=pixels, **b._text_inputs(prompts))
    calls = b.text_tower_calls
    ours = b._owl_forward(pixels, prompts)
    torch.testing.assert_close(ours.logits, ref.logits, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(ours.pred_boxes, ref.pred_boxes, atol=1e-6, rtol=1e-6)
    assert b.text_tower_calls == calls + 1
    b.detect(IMG, prompts)
    b.detect(IMG, prompts)
    assert b.text_tower_calls == calls + 1  # the same prompts again: the text tower does not run
    b.detect(IMG, ["spoon"])
    assert b.text_tower_calls == calls + 2


def test_clipseg_preprocessing_matches_the_reference_processor():
    from PIL import Image
    from transformers import ViTImageProcessorPil

    from anypart.segmenter.backends.clipseg import CLIP_MEAN, CLIP_STD, preprocess

    ref = ViTImageProcessorPil(size={"height": 352, "width": 352}, image_mean=CLIP_MEAN.tolist(),
                               image_std=CLIP_STD.tolist(), resample=3)
    expected = ref(images=Image.fromarray(IMG), return_tensors="np")["pixel_values"]
    np.testing.assert_allclose(preprocess(IMG, 352), expected, atol=1e-6)


def test_clipseg_masks_at_crop_resolution(model_dirs):
    from anypart.segmenter.backends.clipseg import CLIPSegBackend
    from anypart.segmenter.stage import segment

    b = CLIPSegBackend(local_dir=model_dirs["clipseg"], threshold=0.5)
    b.load()
    b.warmup()
    prob = b.probabilities(IMG, "handle")
    mask, score = segment(b, IMG, "handle")
    assert mask.shape == IMG.shape[:2] and mask.dtype == bool
    np.testing.assert_array_equal(mask, prob >= 0.5)
    assert 0.0 <= score <= 1.0


def test_missing_weights_name_the_model_and_the_command(monkeypatch, tmp_path):
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.errors import MissingWeights

    monkeypatch.setenv("HF_HOME", str(tmp_path))  # an empty cache
    monkeypatch.delenv("ANYPART_MODELS_DIR", raising=False)
    b = DETECTOR_BACKENDS.create("owlv2-b16-ensemble")
    assert not b.weights_present()
    with pytest.raises(MissingWeights) as e:
        b.load()
    assert "google/owlv2-base-patch16-ensemble" in e.value.message
    assert "anypart models download owlv2-b16-ensemble" in e.value.message


def test_any_hub_id_or_directory_is_a_backend(model_dirs):
    from anypart.detector.registry import DETECTOR_BACKENDS

    b = DETECTOR_BACKENDS.create(model_dirs["owlv2"])
    assert b.weights_present()
    assert DETECTOR_BACKENDS.entry("someorg/some-detector").model_id == "someorg/some-detector"


def test_vlpart_without_detectron2_is_not_serving_with_a_clear_message():
    from anypart.detector.stage import detect  # noqa: F401  (module import must not need detectron2)
    from anypart.errors import FailedPrecondition
    from anypart.segmenter.registry import SEGMENTER_BACKENDS

    b = SEGMENTER_BACKENDS.create("vlpart-r50")
    with pytest.raises(FailedPrecondition, match="detectron2"):
        b.load()


def test_detector_and_segmenter_serve_tiny_models_over_grpc(model_dirs):
    from anypart.codec import decode_mask, encode_image
    from anypart.detector.backends.hf import HFDetector
    from anypart.detector.server import create as det
    from anypart.segmenter.backends.clipseg import CLIPSegBackend
    from anypart.segmenter.server import create as seg
    from anypart.v1 import detector_pb2, detector_pb2_grpc, segmenter_pb2, segmenter_pb2_grpc
    from tests.helpers import ServerThread, config

    d = ServerThread(*det(config=config(), backend=HFDetector("tiny", local_dir=model_dirs["owlv2"])))
    s = ServerThread(*seg(config=config(), backend=CLIPSegBackend(local_dir=model_dirs["clipseg"])))
    try:
        with grpc.insecure_channel(d.address) as ch:
            r = detector_pb2_grpc.DetectorServiceStub(ch).Detect(detector_pb2.DetectRequest(
                image=encode_image(IMG), prompts=["red mug"], max_boxes=3), timeout=30)
            assert 1 <= len(r.boxes) <= 3
        with grpc.insecure_channel(s.address) as ch:
            r = segmenter_pb2_grpc.PartSegmenterServiceStub(ch).Segment(segmenter_pb2.SegmentRequest(
                image=encode_image(IMG[:50, :70]), part_prompt="handle"), timeout=30)
            assert decode_mask(r.mask).shape == (50, 70)
    finally:
        d.stop()
        s.stop()


def test_grounded_sam_detects_the_part_then_masks_it(model_dirs, monkeypatch):
    from anypart.detection import Detection
    from anypart.segmenter.backends.grounded_sam import GroundedSamBackend
    from anypart.segmenter.stage import segment

    b = GroundedSamBackend(local_dir=model_dirs["sam"], detector_dir=model_dirs["owlv2"])
    assert b.weights_present()
    b.load()
    b.warmup()
    mask, score = segment(b, IMG, "handle", "mug")
    assert mask.shape == IMG.shape[:2] and mask.dtype == bool and 0.0 <= score
    seen = []
    monkeypatch.setattr(b.detector, "detect", lambda img, prompts: seen.append(prompts) or [
        Detection((10, 20, 60, 80), 0.9, prompts[0])])
    calls = []
    real = b.mask_for_box
    monkeypatch.setattr(b, "mask_for_box", lambda crop, box: calls.append(box) or real(crop, box))
    segment(b, IMG, "handle", "mug")
    assert seen[-1] == ["mug handle"] and calls[-1] == (10.0, 20.0, 60.0, 80.0)
    monkeypatch.setattr(b.detector, "detect", lambda img, prompts: [])
    mask, score = segment(b, IMG, "handle", "mug")
    assert not mask.any() and score == 0.0  # no box: the part is not found


def test_grounded_sam2_masks_the_detected_box_at_crop_resolution(model_dirs, monkeypatch):
    from anypart.detection import Detection
    from anypart.segmenter.registry import SEGMENTER_BACKENDS
    from anypart.segmenter.stage import segment

    assert SEGMENTER_BACKENDS.entry("grounded-sam2").model_id == "facebook/sam2.1-hiera-tiny"
    b = SEGMENTER_BACKENDS.create("grounded-sam2", local_dir=model_dirs["sam2"], detector_dir=model_dirs["owlv2"])
    b.load()
    b.warmup()
    assert b.family == "sam2" and b.processor.size == (128, 128)
    monkeypatch.setattr(b.detector, "detect", lambda img, prompts: [Detection((10, 20, 60, 80), 0.9, prompts[0])])
    seen = []
    real = b.sam.forward
    monkeypatch.setattr(b.sam, "forward", lambda **kw: seen.append(kw["input_boxes"]) or real(**kw))
    mask, score = segment(b, IMG, "handle", "mug")
    assert mask.shape == IMG.shape[:2] and mask.dtype == bool and 0.0 <= score
    # the box reaches the model in its 128 x 128 input frame: x * 128 / 160, y * 128 / 120
    np.testing.assert_allclose(seen[-1][0, 0].tolist(), [8.0, 20 * 128 / 120, 48.0, 80 * 128 / 120], rtol=1e-6)


def test_sam2_preprocessing_matches_the_reference_computation():
    """Sam2ImageProcessor (torchvision) = antialiased bilinear resize of uint8, /255, ImageNet mean/std.

    That resize is torch's antialiased bilinear kernel, which follows PIL's bilinear filter: checked against
    PIL (upsampling, the usual case for crops: equal; downsampling random noise: within 2 grey levels, mean
    under 0.1), then the normalisation exactly, then the mask upsampling on a known block.
    """
    import torch
    from PIL import Image

    from anypart.segmenter.backends.grounded_sam import Sam2Preprocess

    for (h, w), worst, mean in (((200, 300), 0.0, 0.0), ((96, 128), 2.0, 0.1)):
        pre = Sam2Preprocess((h, w))
        ref = np.asarray(Image.fromarray(IMG).resize((w, h), Image.BILINEAR), np.float32)
        ours = pre.pixels(IMG)[0].permute(1, 2, 0).numpy() * np.array(pre.std) + np.array(pre.mean)
        d = np.abs(np.round(ours * 255) - ref)
        assert d.max() <= worst and d.mean() <= mean, (h, w, d.max(), d.mean())
    flat = Sam2Preprocess((120, 160)).pixels(IMG)  # no resize: only rescale and normalise
    want = (IMG / 255.0 - np.array(pre.mean)) / np.array(pre.std)
    np.testing.assert_allclose(flat[0].permute(1, 2, 0).numpy(), want, atol=1e-5)
    low = torch.full((32, 32), -5.0)
    low[8:16, 4:12] = 5.0  # a block in the model's 32 x 32 frame
    m = Sam2Preprocess.mask(low, (120, 160))
    ys, xs = np.nonzero(m)
    assert abs(ys.min() - 30) <= 2 and abs(ys.max() - 59) <= 2 and abs(xs.min() - 20) <= 2 and abs(xs.max() - 59) <= 2


def _hf_swin_to_timm(sd: dict, depths) -> dict:
    """transformers SwinModel weights -> timm names (q, k, v stacked into qkv; merging moved to the next stage)."""
    import torch

    new = {"patch_embed.proj.weight": sd["embeddings.patch_embeddings.projection.weight"],
           "patch_embed.proj.bias": sd["embeddings.patch_embeddings.projection.bias"],
           "patch_embed.norm.weight": sd["embeddings.norm.weight"], "patch_embed.norm.bias": sd["embeddings.norm.bias"]}
    for i, depth in enumerate(depths):
        for j in range(depth):
            a, b = f"encoder.layers.{i}.blocks.{j}.", f"layers_{i}.blocks.{j}."
            for x, y in (("layernorm_before", "norm1"), ("layernorm_after", "norm2"), ("attention.o_proj", "attn.proj"),
                         ("mlp.fc1", "mlp.fc1"), ("mlp.fc2", "mlp.fc2")):
                for t in ("weight", "bias"):
                    new[f"{b}{y}.{t}"] = sd[f"{a}{x}.{t}"]
            new[b + "attn.relative_position_bias_table"] = sd[a + "attention.relative_position_bias.relative_position_bias_table"]
            for t in ("weight", "bias"):
                new[f"{b}attn.qkv.{t}"] = torch.cat([sd[f"{a}attention.{n}.{t}"] for n in ("q_proj", "k_proj", "v_proj")])
        if i + 1 < len(depths):
            new[f"layers_{i + 1}.downsample.reduction.weight"] = sd[f"encoder.layers.{i}.downsample.reduction.weight"]
            for t in ("weight", "bias"):
                new[f"layers_{i + 1}.downsample.norm.{t}"] = sd[f"encoder.layers.{i}.downsample.norm.{t}"]
    return new


def test_timm_named_swin_computes_what_transformers_swin_computes():
    """Same weights, same features (stage outputs before the next merge), shifted windows and masks included.

    On window-divisible grids the two implementations agree by construction; timm's order for other grids
    (shift, then pad) is followed literally in timm_swin.py.
    """
    import torch
    from transformers import SwinConfig, SwinModel

    from anypart.detector.backends.timm_swin import TimmSwinFeatures, parse_timm_name

    assert parse_timm_name("swin_tiny_patch4_window7_224") == dict(
        embed_dim=96, depths=(2, 2, 6, 2), num_heads=(3, 6, 12, 24), patch_size=4, window_size=7)
    torch.manual_seed(0)
    depths = (2, 2, 2, 2)
    hf = SwinModel(SwinConfig(image_size=64, patch_size=4, embed_dim=16, depths=list(depths), num_heads=[1, 2, 2, 4],
                              window_size=2)).eval()
    for prm in hf.parameters():
        prm.data.normal_(0, 0.2)
    ours = TimmSwinFeatures(16, depths, (1, 2, 2, 4), 4, 2, 64, (1, 2, 3)).eval()
    ours.load_state_dict(_hf_swin_to_timm(hf.state_dict(), depths), strict=True)
    x = torch.randn(2, 3, 64, 64)
    with torch.no_grad():
        ref = hf(pixel_values=x, output_hidden_states=True, output_hidden_states_before_downsampling=True)
        mine = ours(x)
    for k, stage in enumerate((1, 2, 3)):
        torch.testing.assert_close(mine[k], ref.reshaped_hidden_states[stage + 1].permute(0, 2, 3, 1),
                                   atol=2e-5, rtol=1e-5)


@pytest.fixture(scope="module")
def omdet_dir(tmp_path_factory):
    return hf_tiny.omdet_turbo(str(tmp_path_factory.mktemp("omdet")))


def test_omdet_turbo_loads_a_timm_backbone_checkpoint_and_detects(omdet_dir):
    import json

    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.detector.stage import detect

    assert json.load(open(f"{omdet_dir}/config.json"))["backbone_config"]["model_type"] == "timm_backbone"
    b = DETECTOR_BACKENDS.create("omdet-turbo", local_dir=omdet_dir)
    assert b.model_id == "omlab/omdet-turbo-swin-tiny-hf" and b.weights_present()
    b.load()
    b.warmup()
    boxes = detect(b, IMG, ["red mug", "cup"], max_boxes=5)
    assert 1 <= len(boxes) <= 5
    for bx in boxes:
        x0, y0, x1, y1 = bx.box
        assert 0 <= x0 <= x1 <= 160 and 0 <= y0 <= y1 <= 120 and bx.label in ("red mug", "cup")
    t = b._text_inputs(["red mug", "cup"])
    assert t["classes_input_ids"].shape == (2, 77) and t["classes_structure"].tolist() == [2]
    # the checkpoint's DetrImageProcessor settings: resize, then (pixel - mean) / std on 0-255 values
    from PIL import Image

    px = b.image_processor(images=Image.fromarray(IMG), return_tensors="pt")["pixel_values"][0].permute(1, 2, 0)
    ref = np.asarray(Image.fromarray(IMG).resize((64, 64), Image.BILINEAR), np.float32)
    np.testing.assert_allclose(px.numpy(), (ref - [123.675, 116.28, 103.53]) / [58.395, 57.12, 57.375], atol=1e-4)
    want = b.tokenizer("Detect red mug, cup.", padding="max_length", max_length=77)["input_ids"]
    assert t["tasks_input_ids"][0].tolist() == want  # OmDetTurboProcessor's default task


def test_omdet_turbo_refuses_a_checkpoint_that_does_not_match(omdet_dir, tmp_path):
    import shutil

    from safetensors.torch import load_file, save_file

    from anypart.detector.backends.omdet import OmDetTurboDetector
    from anypart.errors import FailedPrecondition

    bad = tmp_path / "bad"
    shutil.copytree(omdet_dir, bad)
    sd = load_file(str(bad / "model.safetensors"))
    sd.pop("vision_backbone.vision_backbone._backbone.layers_1.downsample.reduction.weight")
    save_file(sd, str(bad / "model.safetensors"), metadata={"format": "pt"})
    with pytest.raises(FailedPrecondition, match="1 missing"):
        OmDetTurboDetector(local_dir=str(bad)).load()


def test_omdet_post_processing_known_answer():
    """Sigmoid scores, top-k, threshold, NMS within a class only, pixels, clipping."""
    import torch

    from anypart.detector.backends.omdet import post_process

    boxes = torch.tensor([[0.5, 0.5, 0.2, 0.2], [0.51, 0.5, 0.2, 0.2], [0.5, 0.5, 0.2, 0.2], [0.95, 0.1, 0.2, 0.4]])
    logits = torch.full((4, 2), -10.0)
    logits[0, 0], logits[1, 0], logits[2, 1], logits[3, 0] = 3.0, 2.0, 1.0, 0.5
    b, s, l = post_process(boxes, logits, 2, (100, 200), threshold=0.3, nms_threshold=0.5)
    got = sorted(zip(s.tolist(), l.tolist(), [tuple(round(v, 3) for v in x) for x in b.tolist()]), reverse=True)
    sig = torch.sigmoid(torch.tensor([3.0, 1.0, 0.5])).tolist()
    assert [g[1] for g in got] == [0, 1, 0]  # query 1 (same class, IoU 0.9 with query 0) is suppressed
    assert got[0][0] == pytest.approx(sig[0]) and got[1][0] == pytest.approx(sig[1]) and got[2][0] == pytest.approx(sig[2])
    assert got[0][2] == (80.0, 40.0, 120.0, 60.0)
    assert got[2][2] == (170.0, 0.0, 200.0, 30.0)  # clipped to the 200 x 100 image
    assert post_process(boxes, logits, 1, (100, 200), threshold=0.3)[2].tolist() == [0, 0]  # class 1 not asked


def test_omdet_turbo_and_grounded_sam2_serve_over_grpc(omdet_dir, model_dirs):
    from anypart.codec import decode_mask, encode_image
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.detector.server import create as det
    from anypart.segmenter.registry import SEGMENTER_BACKENDS
    from anypart.segmenter.server import create as seg
    from anypart.v1 import detector_pb2, detector_pb2_grpc, segmenter_pb2, segmenter_pb2_grpc
    from tests.helpers import ServerThread, config

    d = ServerThread(*det(config=config(), backend=DETECTOR_BACKENDS.create("omdet-turbo", local_dir=omdet_dir)))
    s = ServerThread(*seg(config=config(), backend=SEGMENTER_BACKENDS.create(
        "grounded-sam2", local_dir=model_dirs["sam2"], detector_dir=model_dirs["owlv2"], box_threshold=0.0)))
    try:
        with grpc.insecure_channel(d.address) as ch:
            r = detector_pb2_grpc.DetectorServiceStub(ch).Detect(detector_pb2.DetectRequest(
                image=encode_image(IMG), prompts=["red mug"], max_boxes=3), timeout=30)
            assert 1 <= len(r.boxes) <= 3 and all(b.label == "red mug" for b in r.boxes)
        with grpc.insecure_channel(s.address) as ch:
            r = segmenter_pb2_grpc.PartSegmenterServiceStub(ch).Segment(segmenter_pb2.SegmentRequest(
                image=encode_image(IMG[:50, :70]), part_prompt="handle", object_prompt="mug"), timeout=30)
            assert decode_mask(r.mask).shape == (50, 70)
    finally:
        d.stop()
        s.stop()
