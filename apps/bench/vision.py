"""Vision benchmark: every detector x part segmenter, the paper's Table II columns.

Two modes:
- ``--arch-only``: each architecture built at full size with random weights (no hub is needed),
  timed on inputs of the real sizes, one subprocess per model so that its peak memory is its own.
  The accuracy columns are meaningless there and are printed as "n/a (random weights)".
- with a dataset in the AnyPart-Vision layout (below) and real weights: mIoU single / multi, the
  fraction of boxes with IoU < 0.8, detector and segmenter time, peak memory.

Dataset layout (``DATASET/``)::

    single/<id>/rgb.png         the image (RGB)
    single/<id>/part_mask.png   the part's mask (non-zero = part), full resolution
    single/<id>/meta.json       {"object": "blue mug", "part": "handle", "object_box": [x0, y0, x1, y1]}
    multi/<id>/...              the same for cluttered scenes

``generate`` writes one from the simulator's part-annotated scenes with the paper's augmentations
(horizontal flip; rotations -90 to +90 degrees in 30 degree steps).
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import time

import numpy as np

from anypart.geometry import box_iou, iou  # noqa: F401  (re-exported: the benchmark's metrics)

# full-size architectures: (stage, backend names sharing it, builder key)
ARCHS = {
    "owlv2-b16": ("detector", ["owlv2-b16", "owlv2-b16-ensemble", "owlv2-b16-finetuned"]),
    "owlvit-b32": ("detector", ["owlvit-b32"]),
    "owlvit-l14": ("detector", ["owlvit-l14"]),
    "grounding-dino-tiny": ("detector", ["grounding-dino-tiny"]),
    "grounding-dino-base": ("detector", ["grounding-dino-base"]),
    "omdet-turbo": ("detector", ["omdet-turbo"]),
    "clipseg": ("segmenter", ["clipseg"]),
    "sam-vit-b": ("segmenter", ["grounded-sam"]),
    "sam2.1-hiera-t": ("segmenter", ["grounded-sam2"]),
    "lite-detector": ("detector", ["lite"]),  # ours: the network with its committed config, both roles
    "lite-segmenter": ("segmenter", ["lite"]),
    # ours: the regions or proposals of a synthetic RGB-D input and the head (the object head also reads the lite
    # detector's map: its row adds lite-detector's time)
    "lite-regions-segmenter": ("segmenter", ["lite-regions"]),
    "lite-regions-detector": ("detector", ["lite-regions"]),
}
# grounded-sam* run a detector on the crop before SAM: its time is added to theirs (its default detector)
SEGMENTER_DETECTOR = {"grounded-sam": "owlv2-b16", "grounded-sam2": "owlv2-b16"}
NOT_BUILDABLE = {
    "vlpart-r50": "needs detectron2 (not on PyPI)",
    "vlpart-swinb": "needs detectron2 (not on PyPI)",
    "vlpart-r50-joint": "needs detectron2 (not on PyPI)",
    "vlpart-swinb-joint": "needs detectron2 (not on PyPI)",
}


def _build(arch: str):
    """(model, inputs) at full size with random weights."""
    import torch
    from transformers import (CLIPSegConfig, CLIPSegForImageSegmentation, GroundingDinoConfig,
                              GroundingDinoForObjectDetection, Owlv2Config, Owlv2ForObjectDetection, OwlViTConfig,
                              OwlViTForObjectDetection)

    torch.manual_seed(0)
    ids = torch.randint(1, 1000, (2, 16))
    mask = torch.ones_like(ids)
    if arch == "owlv2-b16":
        m = Owlv2ForObjectDetection(Owlv2Config(vision_config={"image_size": 960, "patch_size": 16}))
        return m, {"pixel_values": torch.rand(1, 3, 960, 960), "input_ids": ids, "attention_mask": mask}
    if arch == "owlvit-b32":
        m = OwlViTForObjectDetection(OwlViTConfig())
        return m, {"pixel_values": torch.rand(1, 3, 768, 768), "input_ids": ids, "attention_mask": mask}
    if arch == "owlvit-l14":
        cfg = OwlViTConfig(text_config={"hidden_size": 768, "num_attention_heads": 12, "intermediate_size": 3072},
                           vision_config={"hidden_size": 1024, "num_hidden_layers": 24, "num_attention_heads": 16,
                                          "intermediate_size": 4096, "patch_size": 14, "image_size": 840},
                           projection_dim=768)
        return OwlViTForObjectDetection(cfg), {"pixel_values": torch.rand(1, 3, 840, 840), "input_ids": ids,
                                               "attention_mask": mask}
    if arch.startswith("grounding-dino"):
        kw = {}
        if arch.endswith("base"):
            kw["backbone_config"] = {"model_type": "swin", "embed_dim": 128, "depths": [2, 2, 18, 2],
                                     "num_heads": [4, 8, 16, 32], "window_size": 12, "image_size": 384,
                                     "out_indices": [2, 3, 4]}
        m = GroundingDinoForObjectDetection(GroundingDinoConfig(**kw))
        gids = torch.randint(1000, 2000, (1, 8))
        return m, {"pixel_values": torch.rand(1, 3, 800, 1066), "pixel_mask": torch.ones(1, 800, 1066, dtype=torch.long),
                   "input_ids": gids, "attention_mask": torch.ones_like(gids)}
    if arch == "clipseg":
        cfg = CLIPSegConfig(vision_config={"patch_size": 16, "image_size": 352}, reduce_dim=64,
                            use_complex_transposed_convolution=True)
        ids77 = torch.randint(1, 1000, (1, 77))
        return CLIPSegForImageSegmentation(cfg), {"pixel_values": torch.rand(1, 3, 352, 352), "input_ids": ids77,
                                                  "attention_mask": torch.ones_like(ids77)}
    if arch == "omdet-turbo":  # the checkpoint's config: Swin-T (timm layout) at 640, CLIP B/16 text, 900 queries
        from transformers import OmDetTurboConfig

        from anypart.detector.backends.omdet import build_model

        cids = torch.randint(1, 1000, (2, 77))
        tids = torch.randint(1, 1000, (1, 77))
        return build_model(OmDetTurboConfig()), {
            "pixel_values": torch.rand(1, 3, 640, 640), "classes_input_ids": cids,
            "classes_attention_mask": torch.ones_like(cids), "tasks_input_ids": tids,
            "tasks_attention_mask": torch.ones_like(tids), "classes_structure": torch.tensor([2])}
    if arch in ("sam-vit-b", "sam2.1-hiera-t"):  # the library defaults are these sizes; one box prompt
        from transformers import Sam2Config, Sam2Model, SamConfig, SamModel

        m = SamModel(SamConfig()) if arch == "sam-vit-b" else Sam2Model(Sam2Config())
        return m, {"pixel_values": torch.rand(1, 3, 1024, 1024),
                   "input_boxes": torch.tensor([[[200.0, 300.0, 600.0, 700.0]]]), "multimask_output": False}
    if arch.startswith("lite-regions-"):
        return _regions_model(arch == "lite-regions-detector")
    if arch.startswith("lite-"):  # the text embedding is computed once per prompt and cached: not timed
        import json as _json

        from anypart.lite.model import WEIGHTS_DIR
        from anypart.lite.net import DETECTOR, SEGMENTER, LiteConfig, LiteNet

        with open(os.path.join(WEIGHTS_DIR, "config.json")) as f:
            cfg = LiteConfig.from_dict(_json.load(f)["config"])
        det = arch == "lite-detector"
        h, w = cfg.det_size if det else cfg.seg_size
        return LiteNet(cfg).eval(), {"x": torch.rand(1, 5, h, w), "text": torch.rand(1, cfg.text_dim),
                                     "role": torch.tensor([DETECTOR if det else SEGMENTER])}
    raise KeyError(arch)


def _card_features() -> int:
    """The region features the committed part head reads (its card), all of today's without one."""
    import json
    import os

    from anypart.lite import regions
    from anypart.lite.model import weights_dir
    from anypart.lite.partnet import CARD_FILE

    path = os.path.join(weights_dir(None), CARD_FILE)
    if not os.path.isfile(path):
        return regions.N_FEATURES
    with open(path) as f:
        return int(json.load(f).get("config", {}).get("n_features", regions.N_FEATURES))


def _regions_model(detector: bool):
    """lite-regions as one timed call: proposals (or regions) of a synthetic RGB-D input, then the head with the
    committed card's config (random weights); the prompt embedding is cached in service and not timed."""
    import torch

    from anypart.lite import proposals, regions
    from anypart.lite.partnet import PartNet, PartNetConfig

    class Timed(torch.nn.Module):
        def __init__(self):
            super().__init__()
            n = proposals.N_OBJECT_FEATURES if detector else _card_features()
            self.n = n
            self.head = PartNet(PartNetConfig(n_features=n, hidden=128))

        def forward(self, rgb, depth, text):
            if detector:
                p = proposals.propose(rgb, depth)
                f = proposals.prompt_features(p, "red mug", None)
            else:
                f = regions.propose(rgb, depth, n_features=self.n).features[:, :self.n]
            x = torch.from_numpy(f)[None]
            return self.head(x, torch.ones(x.shape[:2], dtype=torch.bool), text)

    size = (480, 640) if detector else (160, 200)
    d = np.full(size, 0.6, np.float32)
    rgb = np.full(size + (3,), 150, np.uint8)
    h, w = size
    d[h // 4:3 * h // 4, w // 4:w // 2], rgb[h // 4:3 * h // 4, w // 4:w // 2] = 0.5, (200, 30, 30)
    d[h // 3:2 * h // 3, w // 2:w // 2 + w // 10], rgb[h // 3:2 * h // 3, w // 2:w // 2 + w // 10] = 0.52, (30, 40, 200)
    return Timed().eval(), {"rgb": rgb, "depth": d, "text": torch.rand(1, 384)}


def measure(arch: str, repeats: int = 3, threads: int = 2) -> dict:
    """In this process: build, warm up, time ``repeats`` forwards; peak RSS of the process."""
    import torch

    torch.set_flush_denormal(True)  # random weights make denormals that slow CPU maths 2-8x
    torch.set_num_threads(threads)
    device = "cuda" if torch.cuda.is_available() else "cpu"
    model, inputs = _build(arch)
    model = model.eval().to(device)
    inputs = {k: v.to(device) if hasattr(v, "to") else v for k, v in inputs.items()}
    params = sum(p.numel() for p in model.parameters()) / 1e6
    if device == "cuda":
        torch.cuda.reset_peak_memory_stats()
    ts = []
    with torch.inference_mode():
        model(**inputs)
        for _ in range(repeats):
            if device == "cuda":
                torch.cuda.synchronize()
            t = time.perf_counter()
            model(**inputs)
            if device == "cuda":
                torch.cuda.synchronize()
            ts.append((time.perf_counter() - t) * 1000)
    peak = (torch.cuda.max_memory_allocated() / 2 ** 20) if device == "cuda" else \
        resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"arch": arch, "median_ms": float(np.median(ts)), "params_m": params, "peak_mb": peak,
            "memory_kind": "GPU allocated" if device == "cuda" else "process peak RSS", "device": device,
            "input": {k: list(v.shape) for k, v in inputs.items() if k == "pixel_values"}}


def arch_only(repeats: int = 3, threads: int = 2, archs: list[str] | None = None) -> dict:
    out = {}
    for arch in archs or list(ARCHS):
        r = subprocess.run([sys.executable, "-m", "anypart.bench.vision", arch, str(repeats), str(threads)],
                           capture_output=True, text=True, timeout=1800)
        if r.returncode != 0:
            out[arch] = {"error": r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"rc {r.returncode}"}
        else:
            out[arch] = json.loads(r.stdout.strip().splitlines()[-1])
    return out


def table_rows(results: dict) -> list[dict]:
    """One row per detector x segmenter combination, from per-architecture measurements."""
    dets = [(name, arch) for arch, (stage, names) in ARCHS.items() if stage == "detector" for name in names]
    segs = [(name, arch) for arch, (stage, names) in ARCHS.items() if stage == "segmenter" for name in names]
    rows = []
    for dn, da in dets + [(n, None) for n in NOT_BUILDABLE if not n.startswith("vlpart")]:
        for sn, sa in segs + [(n, None) for n in NOT_BUILDABLE if n.startswith("vlpart")]:
            d, s = results.get(da, {}) if da else {}, results.get(sa, {}) if sa else {}
            seg_ms, note = s.get("median_ms"), ""
            inner = results.get(SEGMENTER_DETECTOR.get(sn, ""), {})
            if sn in SEGMENTER_DETECTOR and seg_ms is not None:
                seg_ms = seg_ms + inner["median_ms"] if inner.get("median_ms") is not None else None
                note = f"segmenter time includes its {SEGMENTER_DETECTOR[sn]} on the crop"
            rows.append({"detector": dn, "segmenter": sn,
                         "miou_single": None, "miou_multi": None, "box_iou_lt_0.8": None,
                         "detector_ms": d.get("median_ms"), "segmenter_ms": seg_ms,
                         "peak_mb": max(d.get("peak_mb", 0) or 0, s.get("peak_mb", 0) or 0,
                                        inner.get("peak_mb", 0) or 0 if sn in SEGMENTER_DETECTOR else 0) or None,
                         "note": NOT_BUILDABLE.get(dn) or NOT_BUILDABLE.get(sn) or d.get("error") or s.get("error")
                         or note})
    return rows


def plot(rows: list[dict], path_prefix: str) -> list[str]:
    """IoU-vs-time and IoU-vs-memory scatter plots (with --arch-only the IoU axis is empty, so time vs memory)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["detector_ms"] and r["segmenter_ms"]]
    paths = []
    have_iou = any(r["miou_single"] is not None for r in ok)
    fig, ax = plt.subplots(figsize=(7, 5))
    for r in ok:
        x = r["detector_ms"] + r["segmenter_ms"]
        y = r["miou_single"] if have_iou else r["peak_mb"]
        ax.scatter(x, y)
        ax.annotate(f"{r['detector']} + {r['segmenter']}", (x, y), fontsize=7)
    ax.set_xlabel("detector + segmenter time per image (ms)")
    ax.set_ylabel("mIoU (single)" if have_iou else "peak memory (MB)")
    ax.set_title("IoU vs time" if have_iou else "time vs memory (random weights: no IoU)")
    fig.tight_layout()
    p = f"{path_prefix}_{'iou_time' if have_iou else 'time_memory'}.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    if have_iou:
        fig, ax = plt.subplots(figsize=(7, 5))
        for r in ok:
            ax.scatter(r["peak_mb"], r["miou_single"])
            ax.annotate(f"{r['detector']} + {r['segmenter']}", (r["peak_mb"], r["miou_single"]), fontsize=7)
        ax.set_xlabel("peak memory (MB)")
        ax.set_ylabel("mIoU (single)")
        fig.tight_layout()
        p = f"{path_prefix}_iou_memory.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)
    return paths


# ------------------------------------------------------------------------------------------ datasets
def read_dataset(root: str):
    """Yield (split, id, rgb, part_mask, meta) from an AnyPart-Vision layout folder."""
    import cv2

    for split in ("single", "multi"):
        d = os.path.join(root, split)
        if not os.path.isdir(d):
            continue
        for sid in sorted(os.listdir(d)):
            p = os.path.join(d, sid)
            rgb = cv2.cvtColor(cv2.imread(os.path.join(p, "rgb.png")), cv2.COLOR_BGR2RGB)
            mask = cv2.imread(os.path.join(p, "part_mask.png"), cv2.IMREAD_GRAYSCALE) > 0
            with open(os.path.join(p, "meta.json")) as f:
                meta = json.load(f)
            dpath = os.path.join(p, "depth_mm.png")
            meta["depth_m"] = (cv2.imread(dpath, cv2.IMREAD_UNCHANGED).astype(np.float32) / 1000.0
                               if os.path.exists(dpath) else None)
            yield split, sid, rgb, mask, meta


# Words that name no part, asked of every sample (none is among lite's training words: anypart.lite.vocabulary)
BENCH_NOT_PART_WORDS = ("piano", "mountain", "letter", "garden", "sunset", "pocket")


BENCH_COLOURS = ("red", "blue", "green", "yellow", "black", "white", "orange", "purple", "grey", "brown", "pink",
                 "silver")  # the colours a wrong-colour prompt is drawn from


def absent_prompts(meta: dict, sid: str, types: list[str]) -> dict:
    """The prompts that name nothing in a sample, drawn from its id (the same every run): an absent type of each
    group (sharing no word with an object in the scene), a part the target object does not have (sharing no
    word with one it has), a word that is no part, and the target's type in a colour nothing in view is named
    by. ``types``: the library's types."""
    import zlib

    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import group_of
    from anypart.robot.trial_specs import object_type

    from anypart.lite.vocabulary import part_names, type_words

    rng = np.random.default_rng(zlib.crc32(sid.encode()))
    target = object_type(meta["object"])
    in_scene = {object_type(n) for n in meta.get("scene_objects", [meta["object"]])}
    words = set().union(*(type_words(t) for t in in_scene))  # synonyms too ("pan", "brush")
    out = {}
    for group in ("trained", "held-out"):
        cands = [t for t in types if group_of(t) == group and t not in in_scene and not words & type_words(t)]
        if cands:
            out[f"absent {group} type"] = cands[int(rng.integers(len(cands)))]
    own = set(meta.get("parts") or (FAMILIES[target].parts if target in FAMILIES else (meta["part"],)))
    own_words = {w for q in own for n in part_names(q) for w in n.split()}  # "lid" is a cap's word
    all_parts = sorted(q for q in {q for f in FAMILIES.values() for q in f.parts} - own
                       if not own_words & {w for n in part_names(q) for w in n.split()})
    if all_parts:
        out["absent part"] = all_parts[int(rng.integers(len(all_parts)))]
    out["not a part"] = BENCH_NOT_PART_WORDS[int(rng.integers(len(BENCH_NOT_PART_WORDS)))]
    # drawn last (the earlier draws stay those of earlier runs): the target's type in a colour no object in view
    # is named by (a two-tone object's second colour is not in the dataset, so a rare negative may name it)
    worn = {n.split()[0] for n in meta.get("scene_objects", [meta["object"]])}
    colours = [c for c in BENCH_COLOURS if c not in worn]
    out["wrong colour"] = f"{colours[int(rng.integers(len(colours)))]} {target}"
    return out


def evaluate(root: str, detector, segmenter, held_out_types=(), absent: bool = True) -> dict:
    """The pipeline's perception (top box, +5 %, crop, segment, paste) against the dataset's masks; depth goes to
    backends that use it when the dataset has it. ``held_out_types``: object types reported apart (``by_group``).

    ``absent``: each sample is also asked for prompts that name nothing in it (:func:`absent_prompts`); the
    share answered with a box (absent types) or a part mask (absent parts, words that are no part) is its
    false-accept rate, by the target's group; ``found`` is the share of present prompts answered at all."""
    import resource

    import asyncio

    from anypart.bench.inprocess import InProcessStages
    from anypart.orchestrator.pipeline import perceive
    from anypart.orchestrator.stages import Deadline
    from anypart.prompt import PartPrompt
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import HELD_OUT_PART_WORDS
    from anypart.robot.trial_specs import object_type
    from anypart.serving.metrics import StageClock

    stages = InProcessStages(detector, segmenter)
    res = {"single": [], "multi": []}
    groups: dict[str, list[float]] = {"trained types": [], "held-out types": []}
    found: dict[str, list[tuple[bool, bool]]] = {"trained types": [], "held-out types": []}
    accepts: dict[str, dict[str, list[bool]]] = {g: {} for g in groups}
    box_ious, t_det, t_seg = [], [], []
    words: dict[str, list[float]] = {}
    types = list(FAMILIES)

    async def run_all():  # one event loop (and one worker thread) for the whole dataset, as a server has
        for split, sid, rgb, gt, meta in read_dataset(root):
            depth = meta.get("depth_m")
            tm = StageClock(observe=False)
            seen = await perceive(stages, Deadline(600.0), "bench", PartPrompt(meta["object"], meta["part"]), rgb,
                                  depth, tm=tm, require_part=False)
            t_det.append(tm.ms.get("detect", 0.0))
            if "segment" in tm.ms:
                t_seg.append(tm.ms["segment"])
            if meta.get("object_box"):
                box_ious.append(box_iou(seen.box.box, meta["object_box"]) if seen.box is not None else 0.0)
            res[split].append(iou(seen.mask, gt))
            group = "held-out types" if object_type(meta["object"]) in held_out_types else "trained types"
            groups[group].append(res[split][-1])
            word = "held-out part words" if meta["part"] in HELD_OUT_PART_WORDS else "trained part words"
            words.setdefault(word, []).append(res[split][-1])
            found[group].append((seen.box is not None, bool(seen.mask.any())))
            if not absent:
                continue
            for kind, word in absent_prompts(meta, f"{split}/{sid}", types).items():
                is_object = kind.endswith("type") or kind == "wrong colour"
                prompt = PartPrompt(word, meta["part"]) if is_object else PartPrompt(meta["object"], word)
                got = await perceive(stages, Deadline(600.0), "bench", prompt, rgb, depth,
                                     tm=StageClock(observe=False), require_part=False)
                if is_object:
                    accepts[group].setdefault(kind, []).append(got.box is not None)
                elif got.box is not None:  # a part is asked of an object the detector found (else: not counted)
                    accepts[group].setdefault(kind, []).append(bool(got.mask.any()))

    asyncio.run(run_all())
    by_group = {}
    for k, v in groups.items():
        if not v:
            continue
        by_group[k] = {"miou": float(np.mean(v)), "n": len(v),
                       "object_found": float(np.mean([a for a, _ in found[k]])),
                       "part_found": float(np.mean([b for _, b in found[k]]))}
        if accepts[k]:
            by_group[k]["false_accept"] = {kind: {"rate": float(np.mean(a)), "n": len(a)}
                                           for kind, a in sorted(accepts[k].items())}
    return {"miou_single": float(np.mean(res["single"])) if res["single"] else None,
            "by_group": by_group,
            "by_part_word": {k: {"miou": float(np.mean(v)), "n": len(v)} for k, v in sorted(words.items())},
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
            "miou_multi": float(np.mean(res["multi"])) if res["multi"] else None,
            "box_iou_lt_0.8": float(np.mean(np.array(box_ious) < 0.8)) if box_ious else None,
            "detector_ms": float(np.median(t_det)) if t_det else None,
            "segmenter_ms": float(np.median(t_seg)) if t_seg else None,
            "n": {k: len(v) for k, v in res.items()}}


def _augment(rgb, mask, box, flip: bool, deg: float, depth=None):
    import cv2

    h, w = mask.shape
    if flip:
        rgb, mask = rgb[:, ::-1].copy(), mask[:, ::-1].copy()
        depth = None if depth is None else depth[:, ::-1].copy()
        box = [w - box[2], box[1], w - box[0], box[3]]
    if deg:
        M = cv2.getRotationMatrix2D(((w - 1) / 2, (h - 1) / 2), deg, 1.0)
        rgb = cv2.warpAffine(rgb, M, (w, h), flags=cv2.INTER_LINEAR, borderValue=(0, 0, 0))
        mask = cv2.warpAffine(mask.astype(np.uint8), M, (w, h), flags=cv2.INTER_NEAREST) > 0
        if depth is not None:
            depth = cv2.warpAffine(depth, M, (w, h), flags=cv2.INTER_NEAREST, borderValue=0)
        corners = np.array([[box[0], box[1], 1], [box[2], box[1], 1], [box[0], box[3], 1], [box[2], box[3], 1]])
        c = corners @ M.T
        box = [max(0, c[:, 0].min()), max(0, c[:, 1].min()), min(w, c[:, 0].max()), min(h, c[:, 1].max())]
    return rgb, mask, [float(v) for v in box], depth


def generate(root: str, n_single: int = 6, n_multi: int = 3, seed: int = 0,
             rotations=(-90, -60, -30, 0, 30, 60, 90), flips=(False, True), objects: str | None = None,
             depth_noise: bool = True, own_pose: bool = False, robot_views: bool = False) -> int:
    """Write an AnyPart-Vision dataset from simulated part-annotated scenes, with the paper's augmentations.

    Beside the layout's rgb.png, part_mask.png and meta.json, each sample has depth_mm.png (16-bit,
    millimetres, through the D435-like sensor model unless ``depth_noise`` is off) for RGB-D backends.
    ``objects``: a folder of object URDFs (e.g. generated variants) instead of the shipped library.
    ``own_pose``: every object in its file's own orientation (the previous world's), not a drawn resting pose.
    ``robot_views``: each scene from the trials' fixed views (``anypart.robot.trials.DEFAULT_VIEWS``, where the
    target is in view) instead of the wrist camera framed on the target."""
    import cv2

    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.objects import load_library
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.sim import SimWorld
    from anypart.robot.errors import RobotError
    from anypart.robot.trials import DEFAULT_VIEWS, view_q
    from anypart.robot.trial_specs import multi_object_trials, place_objects, single_object_trials

    lib = load_library(objects)
    kin = PandaKinematics()
    rng = np.random.default_rng(seed)
    noise = DepthNoise() if depth_noise else DepthNoise.none()
    singles = single_object_trials(lib, seed)
    specs = [singles[i] for i in rng.choice(len(singles), min(n_single, len(singles)), replace=False)]
    specs += multi_object_trials(lib, n_scenes=n_multi, per_scene=1, seed=seed)
    if own_pose:
        specs = [type(sp)(sp.trial_id, sp.scene, [(*o[:4], 0) for o in sp.objects], sp.target, sp.part, sp.seed)
                 for sp in specs]
    count = 0
    for k, spec in enumerate(specs):
        w = SimWorld(seed=spec.seed)
        try:
            placed, _ = place_objects(w, spec, {o.name: o for o in lib})
            tx, ty = next((x, y) for n, x, y, *_ in spec.objects if n == spec.target)
            # a dataset render framed on the object (data generation, not a robot decision); a target the wrist
            # camera cannot frame from there (too near the base) is left out of the dataset
            views = (list(enumerate(DEFAULT_VIEWS)) if robot_views
                     else [(None, ((tx - 0.2, ty * 0.6, 0.42), (tx, ty, 0.02)))])
            for v, (eye, at) in views:
                try:
                    w.reset_arm(view_q(kin, w.camera.T_hand_cam, eye, at))
                except RobotError:
                    continue
                f = w.capture()
                depth = noise.apply(f["depth"], f["K"].fx, f["K"].fy, rng)
                obj = placed[spec.target]
                mask = w.part_mask(f, obj, spec.part)
                whole = f["body"] == obj.body
                if not mask.any():
                    continue
                r, c = np.nonzero(whole)
                box = [float(c.min()), float(r.min()), float(c.max() + 1), float(r.max() + 1)]
                for flip in flips:
                    for deg in rotations:
                        rgb, m, b, dep = _augment(f["rgb"], mask, box, flip, deg, depth)
                        view = "" if v is None else f"v{v}"
                        d = os.path.join(root, spec.scene, f"{k:03d}{view}_{'f' if flip else 'n'}{deg:+d}")
                        os.makedirs(d, exist_ok=True)
                        cv2.imwrite(os.path.join(d, "rgb.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
                        cv2.imwrite(os.path.join(d, "part_mask.png"), m.astype(np.uint8) * 255)
                        cv2.imwrite(os.path.join(d, "depth_mm.png"),
                                    np.clip(np.round(dep * 1000), 0, 65535).astype(np.uint16))
                        with open(os.path.join(d, "meta.json"), "w") as fh:
                            json.dump({"object": spec.target, "part": spec.part, "object_box": b,
                                       "parts": list(obj.spec.parts), "scene_objects": sorted(placed)}, fh)
                        count += 1
        finally:
            w.close()
    return count


if __name__ == "__main__":  # worker: python -m anypart.bench.vision ARCH [REPEATS] [THREADS]
    arch = sys.argv[1]
    print(json.dumps(measure(arch, int(sys.argv[2]) if len(sys.argv) > 2 else 3,
                             int(sys.argv[3]) if len(sys.argv) > 3 else 2)))
