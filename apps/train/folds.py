"""``anypart train parts-folds``: how the part head's NOT_FOUND gate behaves on object types it never saw, measured
without the held-out types.

The gate of ``anypart train parts`` is calibrated on fresh crops of the *trained* types, so it says how far to
trust the head on shapes it learned. A held-out type is a shape it did not learn, and its best region scores
lower. This measures that shift on the trained types alone: they are split into folds (by a seeded permutation),
a head is trained on the other folds' crops and scored on this fold's, and the pooled scores of every fold give
the gate's curve on unseen types (present prompts kept, absent parts and words that are no part accepted, a
part-IoU proxy), and the threshold that best separates them there. ``anypart train regions-calibrate DIR
--gate-from FOLDS.json`` writes that threshold into a head's card.
"""
from __future__ import annotations

import time

import numpy as np

FOLD_SEED_OFFSET = 3000  # the folds' crops: the seed + this (neither a training, calibration nor trial seed)
GRID = np.round(np.arange(0.05, 0.96, 0.05), 2)  # gate thresholds the curve is read at
MAX_FALSE_ACCEPT = 0.05  # the false-accept target: the gate may accept at most this share of absent prompts
GATE_RULE = (f"the largest kept minus false-accept share on the folds' unseen types among thresholds accepting at "
             f"most {MAX_FALSE_ACCEPT:.0%} of absent prompts (none: the one accepting fewest)")


def choose_gate(curve: dict, max_false_accept: float = MAX_FALSE_ACCEPT) -> float:
    """The threshold of a ``gate_curve`` by GATE_RULE."""
    ok = [g for g, v in curve.items() if (v["false_accept"] or 0.0) <= max_false_accept]
    if not ok:
        return float(min(curve, key=lambda g: (curve[g]["false_accept"] or 0.0, -float(g))))
    return float(max(ok, key=lambda g: ((curve[g]["kept"] or 0.0) - (curve[g]["false_accept"] or 0.0), -float(g))))


def _take(samples: dict, rows: np.ndarray) -> dict:
    """The samples at ``rows`` (indices); features stay indexed by crop."""
    return {"features": samples["features"], "counts": samples["counts"], "crop": samples["crop"][rows],
            "prompts": [samples["prompts"][i] for i in rows], "targets": samples["targets"][rows],
            "kinds": [samples["kinds"][i] for i in rows]}


def _subset(samples: dict, keep: np.ndarray) -> dict:
    """The samples whose crop is in ``keep`` (a bool per crop)."""
    return _take(samples, np.nonzero(keep[samples["crop"]])[0])


def gate_curve(prob: np.ndarray, counts: np.ndarray, targets: np.ndarray, kinds: list[str]) -> dict:
    """For each threshold of GRID: present prompts kept, absent ones accepted, and the mean part IoU over present
    prompts (0 where the gate refuses; regions accepted as the served head does, their pixels weighted by the
    share of each on the part)."""
    from anypart.lite.groupnet import accept_regions

    best = prob.max(1)
    present = np.array([k == "present" for k in kinds])
    acc = accept_regions(prob, None, valid=counts > 0)
    inter = (counts * targets * acc).sum(1)
    union = (counts * np.maximum(targets, acc)).sum(1)
    iou = np.where(union > 0, inter / np.maximum(union, 1e-9), 0.0)
    curve = {}
    for g in GRID:
        passed = best >= g
        curve[f"{g:.2f}"] = {"kept": round(float(passed[present].mean()), 4) if present.any() else None,
                             "false_accept": round(float(passed[~present].mean()), 4) if (~present).any() else None,
                             "part_iou": round(float(np.where(passed[present], iou[present], 0.0).mean()), 4)
                             if present.any() else None}
    return curve


def _exclusive_absent_parts(samples: dict, types_of_fold: list[str], other_types: list[str]) -> np.ndarray:
    """Which samples are absent-part negatives naming a part word only the fold's types have (a head trained on
    the other folds must not have read those words: real held-out part words never appear in training)."""
    only = _trained_part_words(types_of_fold) - _trained_part_words(other_types)
    return np.array([k == "absent part" for k in samples["kinds"]], bool) & _names_a_word(samples["prompts"], only)


def _trained_part_words(types: list[str]) -> set[str]:
    """Every word the vocabulary has for the parts of ``types``."""
    from anypart.robot.objects.families import FAMILIES
    from anypart.lite.vocabulary import part_names

    return {w for t in types for q in FAMILIES[t].parts for w in part_names(q)}


READINGS = ("part", "object")  # the unseen types' prompts read otherwise: the part phrase alone, or after "object"


def read_prompt(prompt: str, type_: str, reading: str) -> str:
    """A test prompt as ``reading`` reads it: "kettle handle" -> "handle" ("part") or "object handle" ("object",
    the composites' object word); a prompt without the type's name is read as its part phrase."""
    from anypart.lite.vocabulary import COMPOSITE_NAMES, type_names

    if reading not in READINGS:
        raise ValueError(f"a reading is one of {READINGS}, not {reading!r}")
    rest = prompt
    for name in sorted(type_names(type_), key=len, reverse=True):
        if prompt.startswith(name + " "):
            rest = prompt[len(name) + 1:]
            break
    return rest if reading == "part" else f"{COMPOSITE_NAMES[0]} {rest}"


def _names_a_word(prompts: list[str], words: set[str]) -> np.ndarray:
    """Which prompts end in one of ``words`` (a part word, alone or after the object's name)."""
    return np.array([any(p == w or p.endswith(" " + w) for w in words) for p in prompts], bool)


def _samples(n_scenes: int, seed: int, types: list[str], cache: str | None, progress,
             crops_cache: str | None = None) -> tuple[dict, list[str]]:
    """The folds' samples and each crop's type, rendered or read back from ``cache`` (an .npz of the samples
    written the first time, keyed by scenes, seed and the regions' version); ``crops_cache``: the crops
    themselves (``render_crops``), so that a change of the regions is measured on the same crops."""
    import os

    from anypart.lite.regions import REGIONS_VERSION
    from anypart.train.parts import build_samples, render_crops

    if cache and os.path.exists(cache):
        with np.load(cache, allow_pickle=False) as z:
            version = str(z["regions"]) if "regions" in z.files else ""
            if int(z["scenes"]) == n_scenes and int(z["seed"]) == seed and version == REGIONS_VERSION:
                return ({"features": z["features"], "counts": z["counts"], "crop": z["crop"],
                         "prompts": [str(p) for p in z["prompts"]], "targets": z["targets"],
                         "kinds": [str(k) for k in z["kinds"]]}, [str(t) for t in z["crop_types"]])
    crops = render_crops(n_scenes, seed + FOLD_SEED_OFFSET, types, progress=progress, cache=crops_cache)
    samples = build_samples(crops, seed)
    crop_types = [c[3] for c in crops]
    if cache:
        np.savez_compressed(cache, scenes=n_scenes, seed=seed, regions=REGIONS_VERSION, features=samples["features"],
                            counts=samples["counts"], crop=samples["crop"], prompts=np.array(samples["prompts"]),
                            targets=samples["targets"], kinds=np.array(samples["kinds"]), crop_types=np.array(crop_types))
    return samples, crop_types


def fold_samples(n_scenes: int, seed: int, folds: int, cache: str | None, crops_cache: str | None,
                 progress_factory=None, n_features: int | None = None):
    """The folds' split and samples, as every fold trainer reads them: (trained types, fold of each type, samples
    with their first ``n_features`` features, each crop's type, each crop's fold)."""
    from anypart.train.lite import training_types
    from anypart.train.parts import first_features

    if folds < 2:
        raise ValueError("at least 2 folds")
    types = training_types()
    perm = [str(t) for t in np.random.default_rng(seed).permutation(types)]
    fold_of = {t: i % folds for i, t in enumerate(perm)}
    prog = progress_factory("rendering crops", n_scenes) if progress_factory else None
    samples, crop_types = _samples(n_scenes, seed, types, cache, prog, crops_cache)
    samples = first_features(samples, n_features)
    return types, fold_of, samples, crop_types, np.array([fold_of[t] for t in crop_types])


def fold_gate(n_scenes: int = 1500, steps: int = 1500, seed: int = 0, folds: int = 2, hidden: int = 128,
              threads: int = 2, say=print, progress_factory=None, cache: str | None = None,
              drop_features: tuple[int, ...] = (), crops_cache: str | None = None, n_features: int | None = None,
              text_noise: float = 0.0, snaps: tuple[tuple[int, float], ...] = (), descriptions: float = 0.0,
              composite_scenes: int = 0, composites_cache: str | None = None, readings: tuple[str, ...] = ()) -> dict:
    """Train a head per fold on the other folds' trained types, score this fold's crops; the pooled curve and the
    threshold GATE_RULE picks on types each head never saw (``cache``: an .npz of the rendered samples;
    ``drop_features``: region feature columns set to 0 everywhere, an ablation)."""
    from anypart.robot.objects.composites import is_composite
    from anypart.robot.objects.families import FAMILIES
    from anypart.train.parts import (COMPOSITE_SEED_OFFSET, build_samples, composite_crops, first_features,
                                     merge_samples, region_probabilities, train_head, with_descriptions)

    t0 = time.perf_counter()
    types, fold_of, samples, crop_types, crop_fold = fold_samples(n_scenes, seed, folds, cache, crops_cache,
                                                                  progress_factory, n_features)
    if composite_scenes:  # composites train every fold's head and test none (fold -1)
        prog = progress_factory("rendering composites", composite_scenes) if progress_factory else None
        more = composite_crops(composite_scenes, seed + FOLD_SEED_OFFSET, progress=prog, cache=composites_cache)
        samples = merge_samples(samples, first_features(build_samples(more, seed + FOLD_SEED_OFFSET
                                                                      + COMPOSITE_SEED_OFFSET), n_features))
        crop_types = list(crop_types) + [c[3] for c in more]
        crop_fold = np.concatenate([crop_fold, np.full(len(more), -1)])
        del more
    composite = np.array([is_composite(t) for t in crop_types], bool)
    if drop_features:
        width = samples["features"].shape[-1]
        if not all(0 <= i < width for i in drop_features):
            raise ValueError(f"feature columns are 0 .. {width - 1}")
        samples = {**samples, "features": samples["features"].copy()}
        samples["features"][..., list(drop_features)] = 0.0
    render_s = time.perf_counter() - t0
    say(f"{n_scenes} scenes -> {len(crop_fold)} crops, {len(samples['prompts'])} samples in {render_s:.0f} s")
    probs, counts, targets, kinds, seen, word_seen = [], [], [], [], [], []
    snapped: list[list] = [[] for _ in snaps]
    read: list[list] = [[] for _ in readings]
    per_fold = []
    for f in range(folds):
        train = _subset(samples, crop_fold != f)
        mine = [t for t in types if fold_of[t] == f]
        drop = _exclusive_absent_parts(train, mine, [t for t in types if fold_of[t] != f])
        # a composite's prompt naming a word only this fold's types have: dropped (the head must not read it)
        only = _trained_part_words(mine) - _trained_part_words([t for t in types if fold_of[t] != f])
        drop |= composite[train["crop"]] & _names_a_word(train["prompts"], only)
        train = _take(train, np.nonzero(~drop)[0])
        # descriptions of the parts this fold trains on only (the test prompts stay the cached names)
        train = with_descriptions(train, crop_types, descriptions, seed + f,
                                  {q for t in types if fold_of[t] != f for q in FAMILIES[t].parts})
        test = _subset(samples, crop_fold == f)
        prog = progress_factory(f"fold {f + 1}/{folds}", steps) if progress_factory else None
        net, _, losses = train_head(train, steps=steps, seed=seed + f, threads=threads, progress=prog, hidden=hidden,
                                    text_noise=text_noise)
        p = region_probabilities(net, test)
        if snaps:  # the same head, the test prompts read through the training prompts (anypart.lite.text.snap)
            from anypart.lite.text import shared_encoder, snap

            enc = shared_encoder()
            vocab = enc.encode_many(sorted(set(train["prompts"])))  # as the served head's vocabulary()
            keys = sorted(set(test["prompts"]))
            raw = enc.encode(keys)
            for j, (k, tau) in enumerate(snaps):
                E = dict(zip(keys, snap(raw, vocab, k, tau)))
                snapped[j].append(region_probabilities(net, test, E))
        for j, reading in enumerate(readings):  # the same head, the test prompts without their type's name
            read[j].append(region_probabilities(net, {**test, "prompts": [
                read_prompt(q, crop_types[int(c)], reading) for q, c in zip(test["prompts"], test["crop"])]}))
        probs.append(p), counts.append(test["counts"][test["crop"]]), targets.append(test["targets"])
        kinds += test["kinds"]
        word_seen.append(_names_a_word(test["prompts"], _trained_part_words([t for t in types if fold_of[t] != f])))
        # the same head on a sample of crops of the types it trained on (seen; their crops were trained on too)
        back = _subset(train, np.isin(np.arange(len(crop_fold)), np.nonzero((crop_fold != f) & (crop_fold >= 0))[0][::4]))
        seen.append((region_probabilities(net, back), back["counts"][back["crop"]], back["targets"], back["kinds"]))
        per_fold.append({"unseen_types": sorted(mine), "train_samples": len(train["prompts"]),
                         "dropped_absent_part_samples": int(drop.sum()),
                         "test_samples": len(test["prompts"]), "final_loss": float(np.mean(losses[-50:]))})
    C, Y = np.concatenate(counts), np.concatenate(targets)  # the unseen types' samples, every reading alike
    unseen = gate_curve(np.concatenate(probs), C, Y, kinds)
    # the unseen types' present prompts apart by whether their part word was in the head's training prompts
    # (a shape it never saw named by a word it read, or by a word it never read either)
    ws, present = np.concatenate(word_seen), np.array([k == "present" for k in kinds])

    def by_part_word(P):
        out = {}
        for name, m in (("trained part word", ws & present), ("untrained part word", ~ws & present)):
            sel = np.nonzero(m)[0]
            c = gate_curve(P[sel], C[sel], Y[sel], [kinds[i] for i in sel]) if len(sel) else {}
            out[name] = {"present_prompts": int(len(sel)), "at_0.50": c.get("0.50"),
                         "best_part_iou": max((v["part_iou"] or 0.0 for v in c.values()), default=None)}
        return out

    by_word = by_part_word(np.concatenate(probs))
    snap_out = []
    for (k, tau), ps in zip(snaps, snapped):
        P = np.concatenate(ps)
        c = gate_curve(P, C, Y, kinds)
        snap_out.append({"k": k, "tau": tau, "unseen_types": c, "unseen_types_by_part_word": by_part_word(P)})
    read_out = []
    for reading, ps in zip(readings, read):
        P = np.concatenate(ps)
        read_out.append({"reading": reading, "unseen_types": gate_curve(P, C, Y, kinds),
                         "unseen_types_by_part_word": by_part_word(P)})
    seen_curve = gate_curve(np.concatenate([s[0] for s in seen]), np.concatenate([s[1] for s in seen]),
                            np.concatenate([s[2] for s in seen]), [k for s in seen for k in s[3]])
    best = f"{choose_gate(unseen):.2f}"
    out = {"command": f"anypart train parts-folds --scenes {n_scenes} --steps {steps} --seed {seed} --folds {folds} "
                      f"--hidden {hidden}" + (f" --drop-features {','.join(map(str, drop_features))}"
                                              if drop_features else "")
                      + (f" --features {n_features}" if n_features else "")
                      + (f" --text-noise {text_noise}" if text_noise else "")
                      + (f" --descriptions {descriptions}" if descriptions else "")
                      + (f" --composite-scenes {composite_scenes}" if composite_scenes else "")
                      + "".join(f" --snap {k}:{tau}" for k, tau in snaps)
                      + "".join(f" --reading {r}" for r in readings),
           "hidden": hidden, "drop_features": list(drop_features), "n_features": int(samples["features"].shape[-1]),
           "text_noise": text_noise, "descriptions": descriptions, "composite_scenes": composite_scenes,
           "composite_crops": int(composite.sum()),
           "seed": seed, "scenes": n_scenes, "steps": steps, "folds": per_fold, "render_s": round(render_s, 1),
           "wall_s": round(time.perf_counter() - t0, 1), "unseen_types": unseen, "seen_types": seen_curve,
           "unseen_types_by_part_word": by_word, "absent_test_samples": int((~present).sum()),
           "snapped_readings": snap_out, "readings": read_out,
           "gate": float(best), "gate_rule": GATE_RULE}
    say(f"gate on unseen types: {best} (kept {unseen[best]['kept']:.1%}, absent accepted "
        f"{unseen[best]['false_accept']:.1%}, part IoU {unseen[best]['part_iou']:.3f}); wall {out['wall_s']:.0f} s")
    return out


def apply_gate(weights_dir: str, folds: dict, source: str = "") -> dict:
    """Write the threshold GATE_RULE picks from a ``fold_gate`` result's unseen-type curve into the part head's card
    (``calibration.segmenter_min_score``), keeping the trained-type calibration beside it; returns the card."""
    import json
    import os

    from anypart.lite.partnet import CARD_FILE

    gate = choose_gate(folds["unseen_types"])
    if not 0.0 < gate < 1.0:
        raise ValueError(f"a gate in (0, 1), got {gate}")
    path = os.path.join(weights_dir, CARD_FILE)
    with open(path) as f:
        card = json.load(f)
    cal = dict(card.get("calibration", {}))
    cal.setdefault("trained_types_min_score", cal.get("segmenter_min_score"))
    cal["segmenter_min_score"] = gate
    at = folds["unseen_types"][f"{gate:.2f}"]
    cal["gate_from_folds"] = {"file": source, "command": folds.get("command", ""), "gate": gate,
                              "rule": GATE_RULE, "unseen_types_at_gate": at,
                              "seen_types_at_gate": folds.get("seen_types", {}).get(f"{gate:.2f}")}
    card["calibration"] = cal
    with open(path, "w") as f:
        json.dump(card, f, indent=1)
    return card
