"""``anypart train recognizer``: the type recogniser the lite detector checks read prompts against.

Frames are the lite trainer's renders (:func:`anypart.train.lite.render_scene`: trained types only, 1-4 objects
and 0-2 unlabelled distractors, upright or dropped, light and sensor noise) on seeds of their own: training frames
on the seed + ``FRAME_SEED_OFFSET``, calibration frames on the seed + ``CALIBRATION_SEED_OFFSET``. Each object in
view gives crops cut as the detector cuts them at inference (:func:`anypart.lite.recognizer.object_crop` around
the above-plane objects the object's pixels lie on, its own pixels where depth finds none), labelled with its
type. The gate (the card's ``calibration.min_prob``) is the probability that keeps ``KEEP_PRESENT`` of the
calibration objects' own prompts.
"""
from __future__ import annotations

import json
import os
import time

import numpy as np

from anypart.lite import recognizer as R

FRAME_SEED_OFFSET = 4000  # training frames: the seed + this (never a trial or benchmark seed)
CALIBRATION_SEED_OFFSET = 1000  # calibration frames: the seed + this, as the other lite heads' calibrations
CROPS_PER_OBJECT = 2  # training crops per object and view (each with its own margin and shift)
GT_MASK_SHARE = 0.25  # training crops whose mask is the object's own pixels instead of the above-plane objects
MIN_OBJECT_PX = 40  # objects with fewer pixels in a view (at the 320 x 240 render) give no crop
CHUNK_SEED_STEP = 100  # a rendering worker's seed step (chunk k: the frames' seed + 100 k)
CHANNELS = (24, 48, 72, 96)  # the network's channels per stage (anypart.lite.recognizer.build_net)
KEEP_PRESENT = 0.98  # the gate keeps this share of the calibration objects' own prompts


def inference_mask(obj_mask: np.ndarray, depth: np.ndarray | None) -> np.ndarray:
    """The mask the detector would crop for an object: the above-plane objects holding >= 20 % of its pixels
    (:class:`anypart.detector.backends.lite.LiteDetector`), its own pixels where depth finds none."""
    import cv2

    from anypart.lite.proposals import above_plane

    fg = above_plane(depth) if depth is not None else None
    if fg is None:
        return obj_mask
    h, w = obj_mask.shape
    fg = cv2.resize(fg.astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST)
    _, labels = cv2.connectedComponents(fg, connectivity=8)
    ids, counts = np.unique(labels[obj_mask], return_counts=True)
    objs = ids[(ids > 0) & (counts >= 0.2 * obj_mask.sum())]
    return np.isin(labels, objs) if len(objs) else obj_mask


def crops_of_frames(frames: list[tuple], types: list[str], seed: int, jitter: bool) -> dict:
    """(N, 5, CROP_PX, CROP_PX) float16 crops and (N,) type labels of every object in ``frames``
    (:func:`anypart.train.objects.render_frames`' tuples); ``jitter``: several crops each with random margins,
    shifts and masks (training), else one as at inference."""
    rng = np.random.default_rng(seed)
    crops, labels, frame_ids, whole = [], [], [], []
    for i, (rgb, depth, objects, _absent) in enumerate(frames):
        for m, t, _colours in objects:
            if m.sum() < MIN_OBJECT_PX or t not in types:
                continue
            inf = inference_mask(m, depth)
            for _ in range(CROPS_PER_OBJECT if jitter else 1):
                if jitter:
                    mask = m if rng.random() < GT_MASK_SHARE else inf
                    c = R.object_crop(rgb, depth, mask, margin=float(rng.uniform(0.03, 0.2)),
                                      shift=tuple(float(v) for v in rng.uniform(-0.06, 0.06, 2)))
                else:
                    c = R.object_crop(rgb, depth, inf)
                crops.append(c.astype(np.float16))
                labels.append(types.index(t))
                frame_ids.append(i)
                whole.append(bool(not (m[0].any() or m[-1].any() or m[:, 0].any() or m[:, -1].any())))
    return {"crops": np.stack(crops) if crops else np.zeros((0, 5, R.CROP_PX, R.CROP_PX), np.float16),
            "labels": np.array(labels, np.int64), "frames": np.array(frame_ids, np.int64),
            "whole": np.array(whole, bool)}  # whole: the object touches no border of the frame


def _render_chunk(args) -> dict:
    from anypart.train.objects import render_frames

    n_scenes, seed, types, jitter = args
    return crops_of_frames(render_frames(n_scenes, seed, types), types, seed, jitter)


def render_crops(n_scenes: int, seed: int, types: list[str], jitter: bool, cache: str | None = None,
                 workers: int = 1) -> dict:
    """Render ``n_scenes`` scenes and cut their crops (kept in ``cache``, an .npz, when given). With ``workers``
    processes, chunk k renders its share of the scenes on seed + CHUNK_SEED_STEP x k."""
    if cache and os.path.exists(cache):
        with np.load(cache) as z:
            return {k: z[k] for k in z.files}
    workers = max(1, min(int(workers), n_scenes))
    jobs = [(n_scenes // workers + (k < n_scenes % workers), seed + CHUNK_SEED_STEP * k, types, jitter)
            for k in range(workers)]
    if workers == 1:
        parts = [_render_chunk(jobs[0])]
    else:
        import multiprocessing as mp

        with mp.get_context("fork").Pool(workers) as pool:
            parts = pool.map(_render_chunk, jobs)
    out = {"crops": np.concatenate([p["crops"] for p in parts]), "labels": np.concatenate([p["labels"] for p in parts]),
           "frames": np.concatenate([p["frames"] + 1_000_000 * k for k, p in enumerate(parts)]),
           "whole": np.concatenate([p["whole"] for p in parts])}
    if cache:
        np.savez(cache, **out)
    return out


def _augment(torch, x, gen):
    """Flips, quarter turns and a per-crop colour change (hue order, gain): colour is no type's identity."""
    if torch.rand((), generator=gen) < 0.5:
        x = x.flip(3)
    x = torch.rot90(x, int(torch.randint(0, 4, (), generator=gen)), (2, 3))
    b = x.shape[0]
    perm = torch.stack([torch.randperm(3, generator=gen) for _ in range(b)])
    rgb = torch.gather(x[:, :3], 1, perm[:, :, None, None].expand(-1, -1, *x.shape[2:]))
    gain = 0.7 + 0.6 * torch.rand((b, 1, 1, 1), generator=gen)
    keep = torch.rand((b, 1, 1, 1), generator=gen) < 0.5  # half keep their own colours
    rgb = torch.where(keep, x[:, :3], (rgb * gain).clamp(0, 1))
    return torch.cat([rgb, x[:, 3:]], 1)


def train_net(data: dict, n_types: int, epochs: int = 16, batch: int = 128, lr: float = 3e-3, seed: int = 0,
              channels: tuple[int, ...] = CHANNELS, progress=None):
    import torch
    from torch.nn import functional as F

    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    net = R.build_net(n_types, channels)
    x_all = torch.from_numpy(data["crops"])
    y_all = torch.from_numpy(data["labels"])
    n = len(y_all)
    steps = epochs * max(1, n // batch)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=lr, total_steps=steps)
    net.train()
    for ep in range(epochs):
        order = torch.randperm(n, generator=gen)
        losses = []
        for i in range(0, n - batch + 1, batch):
            idx = order[i:i + batch]
            x = _augment(torch, x_all[idx].float(), gen)
            loss = F.cross_entropy(net(x), y_all[idx], label_smoothing=0.05)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            losses.append(float(loss.detach()))
        if progress:
            progress(ep + 1, float(np.mean(losses)))
    net.eval()
    return net


def half_state(net) -> dict:
    """The network's state with floating tensors in fp16 (the shipped file; loading turns them back to fp32)."""
    return {k: (v.half() if v.is_floating_point() else v).contiguous() for k, v in net.state_dict().items()}


def calibrate(probs: np.ndarray, labels: np.ndarray, types: list[str], keep: float = KEEP_PRESENT) -> dict:
    """The gate keeping ``keep`` of the objects' own prompts (each type's world name), with what it refuses of
    prompts naming another trained type (sharing no word with the object's type: the benchmark's absent types)."""
    from anypart.lite.vocabulary import type_names

    names = [type_names(t)[0] for t in types]
    reads = [R.prompt_types(n, types) for n in names]  # the types each type's world name may name
    words = [{w for n in type_names(t) for w in n.split()} for t in types]
    own, other = [], []
    for p, y in zip(probs, labels):
        for j, (name, s) in enumerate(zip(names, reads)):
            if s is None:
                continue
            ps = float(p[s].sum())
            if j == y:
                own.append(ps)
            elif not set(name.split()) & words[y]:
                other.append(ps)
    own, other = np.array(own), np.array(other)
    gate = float(np.quantile(own, 1.0 - keep)) if len(own) else 0.0
    return {"min_prob": gate, "keep_present": float(np.mean(own >= gate)) if len(own) else None,
            "accept_other_type": float(np.mean(other >= gate)) if len(other) else None,
            "top1": float(np.mean(probs.argmax(1) == labels)) if len(labels) else None,
            "n_objects": int(len(labels)), "n_other_prompts": int(len(other))}


def train(out_dir: str, n_scenes: int = 2000, cal_scenes: int = 300, epochs: int = 16, seed: int = 0,
          threads: int = 2, workers: int = 2, cache_dir: str | None = None, channels: tuple[int, ...] = CHANNELS,
          progress=print) -> dict:
    """Render, train, calibrate; writes recognizer.safetensors and recognizer.json in ``out_dir``."""
    import torch
    from safetensors.torch import save_file

    from anypart.train.lite import training_types

    torch.set_num_threads(threads)
    types = training_types()
    t0 = time.time()
    caches = [os.path.join(cache_dir, n) if cache_dir else None
              for n in (f"recog_train_{seed}_{n_scenes}_{workers}.npz", f"recog_cal_{seed}_{cal_scenes}_{workers}.npz")]
    cached = bool(cache_dir) and all(os.path.exists(c) for c in caches)
    tr = render_crops(n_scenes, seed + FRAME_SEED_OFFSET, types, True, caches[0], workers)
    cal = render_crops(cal_scenes, seed + CALIBRATION_SEED_OFFSET, types, False, caches[1], workers)
    t_render = time.time() - t0
    progress(f"crops: {len(tr['labels'])} training, {len(cal['labels'])} calibration ({t_render:.0f} s)")
    net = train_net(tr, len(types), epochs=epochs, seed=seed, channels=tuple(channels),
                    progress=lambda e, l: progress(f"epoch {e}/{epochs} loss {l:.3f}"))
    t_train = time.time() - t0 - t_render
    net.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in half_state(net).items()})
    calibration = calibrate(R.softmax_probabilities(net, cal["crops"]), cal["labels"], types)  # as shipped: fp16 weights
    os.makedirs(out_dir, exist_ok=True)
    save_file(half_state(net), os.path.join(out_dir, R.WEIGHTS_FILE))
    card = {"types": types, "channels": [int(c) for c in channels], "crop_px": R.CROP_PX, "margin": R.MARGIN,
            "calibration": calibration,
            "training": {"command": f"anypart train recognizer --scenes {n_scenes} --cal-scenes {cal_scenes} "
                                    f"--epochs {epochs} --seed {seed} --workers {workers} "
                                    f"--channels {','.join(str(c) for c in channels)}",
                         "frames_seed": seed + FRAME_SEED_OFFSET, "calibration_seed": seed + CALIBRATION_SEED_OFFSET,
                         "crops": int(len(tr["labels"])), "render_s": round(t_render, 1),
                         "crops_from_cache": cached,  # render_s then is the cache's load time
                         "train_s": round(t_train, 1)}}
    with open(os.path.join(out_dir, R.CARD_FILE), "w") as f:
        json.dump(card, f, indent=1)
    progress(json.dumps(calibration))
    return card


VIEW_ROTATIONS = (-60, 0, 60)  # the calibration views' in-plane turns (the benchmark's augmentation, fewer of them)


def generate_views(root: str, n_single: int = 90, n_multi: int = 15, seed: int = 0, variants: int = 3) -> list[str]:
    """Calibration sets of fresh variants of the trained types only (``variants`` instances of each: a type's tail is
    its hardest instances), on the seed + CALIBRATION_SEED_OFFSET, seen as the benchmark frames its objects
    (``anypart bench vision --generate``: the wrist camera framed on the target, turned in the image plane, flipped)
    and as the trials see them (their fixed views, unturned): the folders."""
    from anypart.bench import vision
    from anypart.robot.objects.families import generate_variants
    from anypart.train.lite import training_types

    s = seed + CALIBRATION_SEED_OFFSET
    generate_variants(variants, s, os.path.join(root, "objects"), types=training_types())
    out = []
    for name, kw in (("framed", {"rotations": VIEW_ROTATIONS}),
                     ("robot", {"rotations": (0,), "flips": (False,), "robot_views": True})):
        out.append(os.path.join(root, name))
        vision.generate(out[-1], n_single=n_single, n_multi=n_multi, seed=s, objects=os.path.join(root, "objects"),
                        **kw)
    return out


def view_scores(directory: str, data: str) -> dict:
    """On every image of a calibration set: the recogniser's probability for the types its prompt may name, on the
    best detection the dense network and the colour check pass, for the target's own name ("present") and for an
    absent trained type's (the benchmark's ``absent_prompts``); None where no detection reached the recogniser."""
    from anypart.bench.vision import absent_prompts, read_dataset
    from anypart.detector.registry import DETECTOR_BACKENDS
    from anypart.robot.objects.families import FAMILIES

    det = DETECTOR_BACKENDS.create("lite", local_dir=directory, recognizer="on")
    det.load()
    out: dict[str, list] = {"present": [], "absent": []}
    for split, sid, rgb, _mask, meta in read_dataset(data):
        absent = absent_prompts(meta, f"{split}/{sid}", list(FAMILIES)).get("absent trained type")
        for kind, prompt in (("present", meta["object"]), ("absent", absent)):
            if prompt is not None:
                out[kind].append(recognised_probability(det, rgb, meta.get("depth_m"), prompt))
    return out


def recognised_probabilities(det, rgb: np.ndarray, depth: np.ndarray | None, prompt: str,
                             threshold: float = 0.0) -> tuple[np.ndarray, list[int]] | None:
    """Everything a lite detector's recogniser (``recognizer=on``) said of a prompt on a frame: its class
    probabilities, one row per detection it checked (the best-scored first), and the types the prompt may name;
    None where no detection reached it or it does not read the prompt."""
    from anypart.detector.stage import detect
    from anypart.lite.text import without_colours

    rec = det.recognizer
    seen: list[np.ndarray] = []
    ask = rec.probabilities
    rec.probabilities = lambda crops: seen.append(ask(crops)) or seen[-1]  # this instance's own, for one call
    try:
        detect(det, rgb, [prompt], threshold, 0, depth)
    finally:
        rec.probabilities = ask
    types = rec.reads(without_colours(prompt))
    return (seen[0], types) if seen and types else None


def recognised_probability(det, rgb: np.ndarray, depth: np.ndarray | None, prompt: str) -> float | None:
    """What a lite detector's recogniser (``recognizer=on``) says of a prompt on a frame: the probability of the
    types the prompt may name on the best detection the dense network and the colour check passed; None where
    no detection reached it or it does not read the prompt."""
    got = recognised_probabilities(det, rgb, depth, prompt)
    return None if got is None else float(got[0][:, got[1]].sum(1).max())


def calibrate_views(directory: str, data: list[str] | None = None, n_single: int = 90, n_multi: int = 15,
                    seed: int = 0, keep: float = KEEP_PRESENT, variants: int = 3) -> dict:
    """Choose the card's ``min_prob`` on calibration views (:func:`generate_views`, or the ``data`` folders): the
    gate keeping ``keep`` of the present prompts that reach the recogniser over every set, each set weighing the
    same; written into the card's calibration."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="anypart-recognizer-cal-") as tmp:
        data = data or generate_views(tmp, n_single, n_multi, seed, variants)
        scores = {os.path.basename(os.path.normpath(d)): view_scores(directory, d) for d in data}
    present = {k: np.array([p for p in s["present"] if p is not None]) for k, s in scores.items()}
    absent = {k: np.array([p for p in s["absent"] if p is not None]) for k, s in scores.items()}
    # each set weighs the same: the gate is the lowest whose mean kept share over the sets reaches ``keep``
    cands = np.unique(np.concatenate([v for v in present.values() if len(v)] + [np.zeros(1)]))
    kept = lambda g: float(np.mean([np.mean(v >= g) for v in present.values() if len(v)]))  # noqa: E731
    gate = float(max([g for g in cands if kept(g) >= keep], default=0.0))
    path = os.path.join(directory, R.CARD_FILE)
    with open(path) as f:
        card = json.load(f)
    cal = card["calibration"]
    if "crops" not in cal:  # the training command's gate on its calibration crops, kept apart
        cal = card["calibration"] = {"crops": {("gate" if k == "min_prob" else k): v for k, v in cal.items()}}
    cal.update({"min_prob": gate, "source": "views", "keep": keep,
                "views": {"command": f"anypart train recognizer-calibrate WEIGHTS --n-single {n_single} "
                                     f"--n-multi {n_multi} --variants {variants} --seed {seed} --keep {keep}",
                          "seed": seed + CALIBRATION_SEED_OFFSET,
                          **{k: {"images": len(scores[k]["present"]), "present_checked": int(len(present[k])),
                                 "present_kept": float(np.mean(present[k] >= gate)) if len(present[k]) else None,
                                 "absent_checked": int(len(absent[k])),
                                 # of the absent trained types' prompts the dense network and the colour check pass
                                 "absent_accepted": float(np.mean(absent[k] >= gate)) if len(absent[k]) else None}
                             for k in scores}}})
    with open(path, "w") as f:
        json.dump(card, f, indent=1)
    return cal
