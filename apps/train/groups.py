"""``anypart train groups``: the region grouping head (:mod:`anypart.lite.groupnet`) and the accept rule it serves.

1. The folds of ``anypart train parts-folds`` (trained types only, split by type; crops of seed + 3000): per fold
   a part head (the shipped head's width) and a grouping head trained on the other folds' crops, both scored on
   this fold's crops, types neither head saw. Every rule of RULE_GRID is read there as the mean part IoU of the
   present prompts (ungated: grouping moves no gate), apart by whether the part word was in the head's training.
2. The grouping head trained on every fold's crops.
3. The rule, chosen with the part head that will serve beside it (``anypart train groups-rule``, also run by
   ``anypart train groups``): every rule is read again on fresh crops of the *trained* types (the part head's
   calibration seed), where that head knows the shapes; a rule may lose at most SEEN_TOLERANCE of part IoU there
   against the head's own rule, and among those the best pooled IoU of step 1 wins (the head's own rule among
   them: grouping serves only where it helps on unseen types without costing the seen ones).

No held-out type, held-out part word or trial seed is rendered or read.
"""
from __future__ import annotations

import json
import os
import time

import numpy as np

SEEN_TOLERANCE = 0.01  # a rule may lose at most this much part IoU on the trained types against the head's own rule
RULE_SEED_OFFSET = 1000  # step 3's crops: the part head's card seed + this (its calibration crops; no trial seed)
# the rules read on the folds: (rule, threshold, mix weight); "rule" is the part head's own accept rule
RULE_GRID = ([("rule", 0.0, 0.0)]
             + [(r, t, 0.0) for r in ("grow", "rule_or_grow", "rule_and_grow") for t in (0.3, 0.5, 0.7)]
             + [("mix", t, w) for w in (0.3, 0.5, 0.7) for t in (0.5, 0.6)])


UNSURE, OFF = -1, -2  # region labels: no part holds most of it but the parts cover it / the parts hardly cover it


def region_parts(samples: dict, n_crops: int) -> np.ndarray:
    """(n_crops, MAX_REGIONS) each region's part within its crop, from the present prompts' share targets
    (``anypart.train.parts.build_samples``): two regions have the same id when the same part holds more than half
    of each; OFF where the object's parts together hold less than half of it (a neighbour's or the table's
    pixels: on no part of this object), UNSURE otherwise (and on padding)."""
    labels = np.full((n_crops, samples["counts"].shape[1]), UNSURE, int)
    share = np.zeros(labels.shape, np.float32)
    cover = np.zeros(labels.shape, np.float32)
    ids: dict = {}
    for i, kind in enumerate(samples["kinds"]):
        if kind != "present":
            continue
        c, t = int(samples["crop"][i]), samples["targets"][i]
        key = (c, t.round(3).tobytes())  # prompts of one part share its targets
        if key not in ids:
            ids[key] = len(ids)
            cover[c] += t
        m = (t > 0.5) & (t > share[c])
        labels[c, m], share[c, m] = ids[key], t[m]
    seen = np.zeros(n_crops, bool)
    seen[[int(c) for c, _ in ids]] = True
    off = (cover < 0.5) & (samples["counts"][:n_crops] > 0) & seen[:, None]
    labels[off] = OFF
    return labels


def pair_targets(labels, valid):
    """(same part, pair weight) of every region pair of ``labels`` (B, R) (torch or numpy alike): a pair counts
    when neither region is UNSURE or padding and not both are OFF; it is the same part when both have one id."""
    known = (labels != UNSURE) & valid
    w = known[:, :, None] & known[:, None, :]
    w = w & ~((labels == OFF)[:, :, None] & (labels == OFF)[:, None, :])
    same = (labels[:, :, None] == labels[:, None, :]) & (labels >= 0)[:, :, None]
    return same, w


def train_group(features: np.ndarray, counts: np.ndarray, labels: np.ndarray, crops: np.ndarray,
                steps: int = 1500, batch: int = 32, seed: int = 0, lr: float = 2e-3, threads: int = 2,
                hidden: int = 64, n_features: int = 30, progress=None):
    """A GroupNet trained on the labelled region pairs of ``crops`` (indices into features / counts / labels):
    binary cross-entropy of same part against the pair's logit; returns (net, losses)."""
    import torch
    import torch.nn.functional as Fn

    from anypart.lite.groupnet import GroupNet, GroupNetConfig
    from anypart.train.lite import optimiser_step

    if len(crops) == 0:
        raise ValueError("no crops to train the grouping head on")
    torch.manual_seed(seed)
    torch.set_num_threads(threads)
    g = torch.Generator().manual_seed(seed)
    net = GroupNet(GroupNetConfig(n_features=n_features, hidden=hidden))
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=1e-4)
    F = torch.from_numpy(np.ascontiguousarray(features[..., :n_features]))
    A, L, C = torch.from_numpy(counts), torch.from_numpy(labels), torch.from_numpy(np.asarray(crops)).long()
    losses = []
    net.train()
    for step in range(steps):
        for pg in opt.param_groups:
            pg["lr"] = lr * (0.05 + 0.95 * 0.5 * (1 + np.cos(np.pi * step / steps)))
        c = C[torch.randint(0, len(C), (batch,), generator=g)]
        valid, lab = A[c] > 0, L[c]
        k = int(valid.any(0).nonzero().max()) + 1 if valid.any() else 1  # the batch's last region: pairs grow as k^2
        valid, lab, f = valid[:, :k], lab[:, :k], F[c][:, :k]
        same, w = pair_targets(lab, valid)
        same, w = same.float(), w.float()
        logit = net(f, valid)
        loss = (Fn.binary_cross_entropy_with_logits(logit, same, reduction="none") * w).sum() / w.sum().clamp(min=1)
        optimiser_step(opt, loss, losses, progress, step)
    net.eval()
    return net, losses


def affinities(net, features: np.ndarray, counts: np.ndarray, crops: np.ndarray) -> np.ndarray:
    """(len(crops), R, R) same-part probabilities of each crop's regions (0 where a region is padding)."""
    import torch

    out = []
    with torch.inference_mode():
        for i in range(0, len(crops), 256):
            c = torch.from_numpy(np.asarray(crops[i:i + 256])).long()
            f = torch.from_numpy(np.ascontiguousarray(features[..., :net.config.n_features]))[c]
            valid = torch.from_numpy(counts)[c] > 0
            a = torch.sigmoid(net(f, valid)) * (valid[:, :, None] & valid[:, None, :])
            out.append(a.numpy())
    return np.concatenate(out) if out else np.zeros((0,) + counts.shape[1:] * 2, np.float32)


def part_iou(accept: np.ndarray, counts: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Each sample's part IoU from its accepted regions, pixels weighted by each region's share on the part."""
    inter = (counts * targets * accept).sum(1)
    union = (counts * np.maximum(targets, accept)).sum(1)
    return np.where(union > 0, inter / np.maximum(union, 1e-9), 0.0)


def pair_accuracy(aff: np.ndarray, labels: np.ndarray, counts: np.ndarray) -> float:
    """The share of labelled region pairs (i != j; :func:`pair_targets`) whose affinity is on the right side of
    0.5."""
    same, w = pair_targets(labels, counts > 0)
    w = w & ~np.eye(labels.shape[1], dtype=bool)[None]
    return float(((aff >= 0.5) == same)[w].mean()) if w.any() else float("nan")


def rule_name(rule: str, threshold: float, weight: float) -> str:
    return "rule" if rule == "rule" else f"{rule}_{threshold:g}" + (f"_w{weight:g}" if rule == "mix" else "")


def fold_rules(n_scenes: int = 1500, steps: int = 1500, part_steps: int = 1500, seed: int = 0, folds: int = 2,
               hidden: int = 64, part_hidden: int = 128, threads: int = 2, say=print, progress_factory=None,
               cache: str | None = None, crops_cache: str | None = None, n_features: int = 30) -> tuple[dict, dict]:
    """Step 1 of the module docstring; returns (the result, the samples and their labels for step 3)."""
    from anypart.lite.groupnet import accept_regions
    from anypart.train.folds import (_exclusive_absent_parts, _names_a_word, _subset, _take, _trained_part_words,
                                     fold_samples)
    from anypart.train.parts import region_probabilities, train_head

    t0 = time.perf_counter()
    types, fold_of, samples, crop_types, crop_fold = fold_samples(n_scenes, seed, folds, cache, crops_cache,
                                                                  progress_factory, n_features)
    labels = region_parts(samples, len(crop_types))
    render_s = time.perf_counter() - t0
    ious: dict[str, list] = {rule_name(*r): [] for r in RULE_GRID}
    word_seen, per_fold = [], []
    F, A = samples["features"], samples["counts"]
    for f in range(folds):
        others = [t for t in types if fold_of[t] != f]
        train = _subset(samples, crop_fold != f)
        train = _take(train, np.nonzero(~_exclusive_absent_parts(train, [t for t in types if fold_of[t] == f],
                                                                  others))[0])
        test = _subset(samples, crop_fold == f)
        prog = progress_factory(f"fold {f + 1}/{folds}: part head", part_steps) if progress_factory else None
        head, _, _ = train_head(train, steps=part_steps, seed=seed + f, threads=threads, progress=prog,
                                hidden=part_hidden)
        prog = progress_factory(f"fold {f + 1}/{folds}: grouping", steps) if progress_factory else None
        gnet, losses = train_group(F, A, labels, np.nonzero(crop_fold != f)[0], steps, seed=seed + f,
                                   threads=threads, hidden=hidden, n_features=n_features, progress=prog)
        present = np.nonzero([k == "present" for k in test["kinds"]])[0]
        crops = test["crop"][present]
        P = region_probabilities(head, test)[present]
        C, Y = A[crops], test["targets"][present]
        test_crops = np.unique(crops)
        aff_by_crop = affinities(gnet, F, A, test_crops)
        aff = aff_by_crop[np.searchsorted(test_crops, crops)]
        for r in RULE_GRID:
            acc = accept_regions(P, aff, r[0], r[1], r[2], valid=C > 0)
            ious[rule_name(*r)].append(part_iou(acc, C, Y))
        word_seen.append(_names_a_word([test["prompts"][i] for i in present], _trained_part_words(others)))
        per_fold.append({"unseen_types": sorted(t for t in types if fold_of[t] == f),
                         "present_prompts": int(len(present)), "group_final_loss": float(np.mean(losses[-50:])),
                         "pair_accuracy": round(pair_accuracy(aff_by_crop, labels[test_crops], A[test_crops]), 4)})
        say(f"fold {f + 1}/{folds}: pair accuracy {per_fold[-1]['pair_accuracy']:.3f} on unseen types")
    ws = np.concatenate(word_seen)
    table = {}
    for name, v in ious.items():
        v = np.concatenate(v)
        table[name] = {"part_iou": round(float(v.mean()), 4), "trained_part_word": round(float(v[ws].mean()), 4),
                       "untrained_part_word": round(float(v[~ws].mean()), 4) if (~ws).any() else None}
    best = max(RULE_GRID, key=lambda r: (table[rule_name(*r)]["part_iou"], r[0] == "rule"))  # before step 3
    out = {"seed": seed, "scenes": n_scenes, "steps": steps, "part_steps": part_steps, "folds": per_fold,
           "hidden": hidden, "part_hidden": part_hidden, "n_features": n_features, "render_s": round(render_s, 1),
           "present_prompts": int(len(ws)), "trained_part_word_prompts": int(ws.sum()),
           "unseen_types_part_iou": table,
           "fold_best_rule": {"name": best[0], "threshold": best[1], "mix_weight": best[2], "fold_part_iou":
                    table[rule_name(*best)]["part_iou"], "part_head_rule_part_iou": table["rule"]["part_iou"]},
           "fold_best_rule_choice": "the best pooled part IoU of the folds' present prompts on types neither head "
                                    "saw (ungated; the part head's own rule wins ties), before step 3",
           "fold_wall_s": round(time.perf_counter() - t0, 1)}
    return out, {"samples": samples, "labels": labels}


def train(out_dir: str = "out/lite", n_scenes: int = 1500, steps: int = 1500, part_steps: int = 1500, seed: int = 0,
          folds: int = 2, hidden: int = 64, part_hidden: int = 128, threads: int = 2, say=print,
          progress_factory=None, cache: str | None = None, crops_cache: str | None = None,
          part_dir: str | None = None, rule_scenes: int = 250) -> dict:
    """Steps 1-3: the head trained on every fold's crops is written to ``out_dir`` (``groupnet.safetensors`` +
    ``groupnet.json``) with the rule chosen for the part head of ``part_dir`` (default: the shipped one); returns
    the card."""
    from anypart.lite.groupnet import GROUP_CARD_FILE, GROUP_WEIGHTS_FILE
    from anypart.train.parts import save_head

    t0 = time.perf_counter()
    folds_out, data = fold_rules(n_scenes, steps, part_steps, seed, folds, hidden, part_hidden, threads, say,
                                 progress_factory, cache, crops_cache)
    samples, labels = data["samples"], data["labels"]
    prog = progress_factory("grouping head", steps) if progress_factory else None
    t1 = time.perf_counter()
    net, losses = train_group(samples["features"], samples["counts"], labels, np.arange(len(labels)), steps,
                              seed=seed, threads=threads, hidden=hidden, n_features=folds_out["n_features"],
                              progress=prog)
    card = {"config": net.config.to_dict(), "seed": seed, "scenes": n_scenes, "steps": steps, "threads": threads,
            "crops": int(len(labels)), "train_s": round(time.perf_counter() - t1, 1),
            "final_loss": float(np.mean(losses[-50:])), "parameters": int(sum(p.numel() for p in net.parameters())),
            "rule": folds_out["fold_best_rule"], "folds": folds_out,
            "inputs": "region features only: no prompt, no type, no part word",
            "command": f"anypart train groups --scenes {n_scenes} --steps {steps} --part-steps {part_steps} "
                       f"--seed {seed} --folds {folds} --hidden {hidden} --part-hidden {part_hidden}",
            "wall_s": round(time.perf_counter() - t0, 1)}
    save_head(net, card, out_dir, GROUP_WEIGHTS_FILE, GROUP_CARD_FILE)
    card = choose_rule(out_dir, part_dir, rule_scenes, say=say)
    card["wall_s"] = round(time.perf_counter() - t0, 1)
    with open(os.path.join(out_dir, GROUP_CARD_FILE), "w") as f:
        json.dump(card, f, indent=1)
    say(f"grouping head -> {os.path.join(out_dir, GROUP_WEIGHTS_FILE)}; rule {json.dumps(card['rule'])}")
    return card


def choose_rule(group_dir: str, part_dir: str | None = None, scenes: int = 250, say=print) -> dict:
    """Step 3: every rule of RULE_GRID on fresh crops of the trained types with the part head of ``part_dir``
    (default: the shipped one) and the grouping head of ``group_dir``; the rule written into the grouping card
    (returned)."""
    from anypart.lite.groupnet import GROUP_CARD_FILE, accept_regions
    from anypart.lite.partnet import GroupModel, PartModel, weights_sha256
    from anypart.train.parts import build_samples, region_probabilities, render_crops

    with open(os.path.join(group_dir, GROUP_CARD_FILE)) as f:
        card = json.load(f)
    unseen = card["folds"]["unseen_types_part_iou"]
    head, group = PartModel(part_dir), GroupModel(group_dir)
    rule_seed = int(head.card.get("seed", 0)) + RULE_SEED_OFFSET
    samples = build_samples(render_crops(scenes, rule_seed), rule_seed)
    present = np.nonzero([k == "present" for k in samples["kinds"]])[0]
    crops = samples["crop"][present]
    P = region_probabilities(head.net, samples)[present]
    C, Y = samples["counts"][crops], samples["targets"][present]
    aff = affinities(group.net, samples["features"], samples["counts"], np.arange(len(samples["counts"])))[crops]
    seen = {}
    for r in RULE_GRID:
        seen[rule_name(*r)] = round(float(part_iou(accept_regions(P, aff, r[0], r[1], r[2], valid=C > 0), C,
                                                   Y).mean()), 4)
    floor = seen["rule"] - SEEN_TOLERANCE
    allowed = [r for r in RULE_GRID if seen[rule_name(*r)] >= floor]
    best = max(allowed, key=lambda r: (unseen[rule_name(*r)]["part_iou"], r[0] == "rule"))
    name = rule_name(*best)
    card["rule"] = {"name": best[0], "threshold": best[1], "mix_weight": best[2],
                    "fold_part_iou": unseen[name]["part_iou"], "seen_part_iou": seen[name],
                    "part_head_rule_fold_part_iou": unseen["rule"]["part_iou"],
                    "part_head_rule_seen_part_iou": seen["rule"]}
    card["rule_choice"] = (f"the best pooled part IoU on the folds' unseen types among the rules losing at most "
                           f"{SEEN_TOLERANCE} part IoU against the part head's own rule on {scenes} scenes of the "
                           f"trained types (seed {rule_seed}; ungated; the head's own rule wins ties)")
    card["seen_types_part_iou"] = {"scenes": scenes, "seed": rule_seed, "present_prompts": int(len(present)),
                                   "part_head_sha256": weights_sha256(part_dir), "by_rule": seen}
    with open(os.path.join(group_dir, GROUP_CARD_FILE), "w") as f:
        json.dump(card, f, indent=1)
    say(f"rule {name}: folds' unseen types {unseen[name]['part_iou']:.3f} (own rule {unseen['rule']['part_iou']:.3f}), "
        f"trained types {seen[name]:.3f} (own rule {seen['rule']:.3f})")
    return card
