"""`anypart train`: train the models that run here."""
from __future__ import annotations

import json
from typing import Optional

import typer

from anypart.cli._common import console, progress

app = typer.Typer(no_args_is_help=True, help="Train the models that run here.")


def _threads_option():
    return typer.Option(2, help="torch CPU threads")


def _samples_cache_option():
    return typer.Option(None, help="an .npz of the folds' rendered samples: written the first time, read back after")


def _task_factory(prog):
    """progress_factory for the trainers: one task per phase (rendering, training) on the rich progress bar."""
    def factory(what, total):
        task = prog.add_task(what, total=total)
        return lambda done: prog.update(task, completed=done)
    return factory


@app.command("lite")
def train_lite(scenes: int = typer.Option(1500, help="randomised scenes to render (1-2 views each)"),
               steps: int = typer.Option(1800, help="optimiser steps (about 1.2 s each on 2 CPU cores)"),
               seed: int = typer.Option(0, help="renders, initialisation and batches are deterministic from it"),
               threads: int = _threads_option(),
               calibration_scenes: int = typer.Option(200, help="scenes of their own seed on which the NOT_FOUND "
                                                                "score thresholds are chosen"),
               size: str = typer.Option("small", help="network size: small (ships, CPU) or large (a GPU machine)"),
               device: str = typer.Option("cpu", help="torch device for training: cpu or cuda"),
               out_dir: str = typer.Option("out/lite", help="where the weights go (the shipped ones, "
                                                            "anypart/lite/weights, only when named here)"),
               quiet: bool = typer.Option(False, "--quiet")):
    """Render a domain-randomised training set from the simulator and train the lite RGB-D perception."""
    from anypart.train.lite import train

    with progress(quiet, every=100) as prog:
        factory = _task_factory(prog)
        card = train(out_dir, scenes, steps, seed, threads=threads, say=console.print,
                     progress_factory=factory, calibration_scenes=calibration_scenes,
                     size=size, device=device)
    print(json.dumps({k: card[k] for k in ("steps", "render_s", "train_s", "wall_s", "final_loss", "parameters",
                                            "calibration", "command")}))


@app.command("lite-calibrate")
def calibrate_lite(weights: str = typer.Argument(..., help="a lite weights folder (lite.safetensors + config.json)"),
                   scenes: int = typer.Option(200, help="calibration scenes (their own seed: the card's seed + 1000)"),
                   quiet: bool = typer.Option(False, "--quiet")):
    """Choose the NOT_FOUND score thresholds of trained weights again (anypart.train.lite.calibrate), into their card."""
    import os

    from anypart.train.lite import CALIBRATION_SEED_OFFSET, calibrate

    path = os.path.join(weights, "config.json")
    with open(path) as f:
        card = json.load(f)
    card["calibration"] = calibrate(weights, int(card.get("seed", 0)) + CALIBRATION_SEED_OFFSET, scenes,
                                    say=(lambda *a: None) if quiet else console.print)
    card["calibration"]["command"] = f"anypart train lite-calibrate WEIGHTS --scenes {scenes}"
    with open(path + ".tmp", "w") as f:
        json.dump(card, f, indent=1)
    os.replace(path + ".tmp", path)
    print(json.dumps(card["calibration"]))


def _crops_cache_option():
    return typer.Option(None, help="an .npz of the rendered crops: written the first time, read back after (same "
                                   "scenes, seed and render); regions and features are recomputed from it")


def _features_option():
    return typer.Option(None, help="train on the first N region features only (anypart.lite.regions; default: all)")


def _text_noise_option():
    return typer.Option(0.0, help="noise per dimension on the unit prompt embedding in training (0: none)")


def _descriptions_option():
    return typer.Option(0.0, help="share of part prompts also trained as one of the part's descriptions "
                                  "(anypart.lite.vocabulary.PART_DESCRIPTIONS; 0: names only)")


def _composite_scenes_option():
    return typer.Option(0, help="scenes of composites (random assemblies of the part grammar named by trained part "
                                "words, anypart.robot.objects.composites) whose crops train the head beside the "
                                "types' (0: none)")


def _composites_cache_option():
    return typer.Option(None, help="an .npz of the composites' crops (as --crops-cache)")


@app.command("parts")
def train_parts(scenes: int = typer.Option(3200, help="randomised scenes whose object crops train the head"),
                steps: int = typer.Option(6000, help="optimiser steps (batches of 256 crop-prompt samples)"),
                hidden: int = typer.Option(128, help="the head's width"),
                seed: int = typer.Option(0, help="renders, regions, initialisation and batches follow from it"),
                threads: int = _threads_option(),
                calibration_scenes: int = typer.Option(250, help="scenes of their own seed (seed + 1000) on which "
                                                                 "the NOT_FOUND threshold is chosen"),
                out_dir: str = typer.Option("out/lite", help="where partnet.safetensors and partnet.json go (the "
                                                             "shipped ones, anypart/lite/weights, only when named)"),
                crops_cache: Optional[str] = _crops_cache_option(),
                features: Optional[int] = _features_option(),
                text_noise: float = _text_noise_option(),
                descriptions: float = _descriptions_option(),
                composite_scenes: int = _composite_scenes_option(),
                composites_cache: Optional[str] = _composites_cache_option(),
                quiet: bool = typer.Option(False, "--quiet")):
    """Train the region segmenter (lite-regions): class-agnostic regions of object crops scored by a
    text-conditioned head."""
    from anypart.train.parts import train

    with progress(quiet, every=100) as prog:
        factory = _task_factory(prog)
        card = train(out_dir, scenes, steps, seed, threads=threads, calibration_scenes=calibration_scenes,
                     say=console.print, progress_factory=factory, hidden=hidden, crops_cache=crops_cache,
                     n_features=features, text_noise=text_noise, descriptions=descriptions,
                     composite_scenes=composite_scenes, composites_cache=composites_cache)
    print(json.dumps({k: card[k] for k in ("steps", "samples", "render_s", "train_s", "wall_s", "final_loss",
                                            "parameters", "calibration", "command")}))


@app.command("parts-folds")
def train_parts_folds(scenes: int = typer.Option(1500, help="randomised scenes of the trained types, split by type"),
                      steps: int = typer.Option(1500, help="optimiser steps of each fold's head"),
                      folds: int = typer.Option(2, help="folds of the trained types (a head per fold)"),
                      hidden: int = typer.Option(128, help="the heads' width"),
                      seed: int = typer.Option(0, help="the folds, renders (seed + 3000) and heads follow from it"),
                      threads: int = _threads_option(),
                      cache: Optional[str] = _samples_cache_option(),
                      crops_cache: Optional[str] = _crops_cache_option(),
                      features: Optional[int] = _features_option(),
                      text_noise: float = _text_noise_option(),
                      descriptions: float = _descriptions_option(),
                      composite_scenes: int = _composite_scenes_option(),
                      composites_cache: Optional[str] = _composites_cache_option(),
                      reading: list[str] = typer.Option([], help="also score each fold's test prompts without "
                                                                 "their type's name: 'part' (the part phrase "
                                                                 "alone) or 'object' (after the composites' "
                                                                 "object word); repeatable"),
                      snap: list[str] = typer.Option([], help="K:TAU: also score each fold's test prompts read "
                                                              "through its training prompts (anypart.lite.text.snap); "
                                                              "repeatable"),
                      drop_features: str = typer.Option("", help="comma-separated region feature columns set "
                                                                 "to 0 (an ablation; anypart.lite.regions)"),
                      quiet: bool = typer.Option(False, "--quiet")):
    """How the part head's gate behaves on types it never saw, without the held-out types: a head per fold of the
    trained types, scored on the fold it did not train on (JSON on stdout; `regions-calibrate --gate-from`)."""
    from anypart.segmenter.backends.lite_regions import parse_snap
    from anypart.train.folds import fold_gate

    with progress(quiet, every=100) as prog:
        out = fold_gate(scenes, steps, seed, folds, hidden=hidden, threads=threads, say=console.print,
                        progress_factory=_task_factory(prog), cache=cache, crops_cache=crops_cache,
                        n_features=features, text_noise=text_noise, descriptions=descriptions,
                        composite_scenes=composite_scenes, composites_cache=composites_cache,
                        readings=tuple(reading), snaps=tuple(parse_snap(v, "--snap") for v in snap),
                        drop_features=tuple(int(v) for v in drop_features.split(",") if v.strip()))
    from anypart.cli.sim import _code_version

    print(json.dumps({**out, "code": _code_version()}))


@app.command("groups")
def train_groups(scenes: int = typer.Option(1500, help="randomised scenes of the trained types (the folds' crops)"),
                 steps: int = typer.Option(1500, help="optimiser steps of each grouping head (batches of 32 crops)"),
                 part_steps: int = typer.Option(1500, help="optimiser steps of each fold's part head"),
                 folds: int = typer.Option(2, help="folds of the trained types that choose the accept rule"),
                 hidden: int = typer.Option(64, help="the grouping head's width"),
                 part_hidden: int = typer.Option(128, help="the folds' part heads' width (the shipped head's)"),
                 seed: int = typer.Option(0, help="folds, renders (seed + 3000) and heads follow from it"),
                 threads: int = _threads_option(),
                 cache: Optional[str] = _samples_cache_option(),
                 crops_cache: Optional[str] = _crops_cache_option(),
                 out_dir: str = typer.Option("out/lite", help="where groupnet.safetensors and groupnet.json go (the "
                                                              "shipped ones, anypart/lite/weights, only when named)"),
                 part_dir: Optional[str] = typer.Option(None, help="the part head the rule is chosen for (default: "
                                                                   "the shipped one)"),
                 rule_scenes: int = typer.Option(250, help="scenes of the trained types the rule is checked on"),
                 quiet: bool = typer.Option(False, "--quiet")):
    """Train the region grouping head (lite-regions): which regions lie on one part, from region features alone;
    the folds of the trained types choose the rule that grows a part from the part head's best region."""
    from anypart.train.groups import train

    with progress(quiet, every=100) as prog:
        card = train(out_dir, scenes, steps, part_steps, seed, folds, hidden, part_hidden, threads,
                     say=console.print, progress_factory=_task_factory(prog), cache=cache, crops_cache=crops_cache,
                     part_dir=part_dir, rule_scenes=rule_scenes)
    from anypart.cli.sim import _code_version

    print(json.dumps({**{k: card[k] for k in ("rule", "rule_choice", "seen_types_part_iou", "folds", "train_s",
                                              "wall_s", "parameters", "command")}, "code": _code_version()}))


@app.command("groups-rule")
def train_groups_rule(weights: str = typer.Argument(..., help="a folder with groupnet.* (from `anypart train groups`)"),
                      part_dir: Optional[str] = typer.Option(None, help="the part head the rule is chosen for "
                                                                        "(default: the shipped one)"),
                      scenes: int = typer.Option(250, help="scenes of the trained types the rules are read on"),
                      quiet: bool = typer.Option(False, "--quiet")):
    """Choose the grouping head's accept rule again for a part head (step 3 of `anypart train groups`), into its
    card."""
    from anypart.train.groups import choose_rule

    card = choose_rule(weights, part_dir, scenes, say=(lambda *a: None) if quiet else console.print)
    print(json.dumps({k: card[k] for k in ("rule", "rule_choice", "seen_types_part_iou")}))


@app.command("objects")
def train_objects(scenes: int = typer.Option(1600, help="randomised scenes whose frames train the head"),
                  steps: int = typer.Option(4000, help="optimiser steps (batches of 256 frame-prompt samples)"),
                  seed: int = typer.Option(0, help="renders, initialisation and batches follow from it"),
                  threads: int = _threads_option(),
                  calibration_scenes: int = typer.Option(200, help="scenes of their own seed (seed + 1000) on which "
                                                                   "the NOT_FOUND threshold is chosen"),
                  out_dir: str = typer.Option("out/lite", help="where objnet.safetensors and objnet.json go (the "
                                                               "shipped ones, anypart/lite/weights, only when named)"),
                  quiet: bool = typer.Option(False, "--quiet")):
    """Train the region detector (lite-regions): above-plane object proposals scored by a text-conditioned head,
    with every other object in view and wrong colours as hard negatives."""
    from anypart.train.objects import train

    with progress(quiet, every=100) as prog:
        factory = _task_factory(prog)
        card = train(out_dir, scenes, steps, seed, threads=threads, calibration_scenes=calibration_scenes,
                     say=console.print, progress_factory=factory)
    print(json.dumps({k: card[k] for k in ("steps", "samples", "render_s", "train_s", "wall_s", "final_loss",
                                            "parameters", "calibration", "command")}))


@app.command("recognizer")
def train_recognizer(scenes: int = typer.Option(2000, help="randomised scenes whose objects' crops train it"),
                     cal_scenes: int = typer.Option(300, help="scenes of their own seed (seed + 1000) on which the "
                                                              "gate is chosen"),
                     epochs: int = typer.Option(16, help="passes over the training crops"),
                     channels: str = typer.Option("24,48,72,96", help="the network's channels per stage"),
                     seed: int = typer.Option(0, help="renders, initialisation and batches follow from it"),
                     threads: int = _threads_option(),
                     workers: int = typer.Option(2, help="rendering processes (chunk k on the seed + 100 k)"),
                     cache_dir: Optional[str] = typer.Option(None, help="keep the rendered crops here (.npz) and "
                                                                        "reuse them"),
                     out_dir: str = typer.Option("out/lite", help="where recognizer.safetensors and recognizer.json "
                                                                  "go (the shipped ones, anypart/lite/weights, only "
                                                                  "when named)"),
                     quiet: bool = typer.Option(False, "--quiet")):
    """Train the type recogniser the lite detector checks prompts it reads against (a small CNN over one object's
    RGB-D crop, one class per trained type), and choose its gate on calibration scenes."""
    from anypart.train.recognizer import train

    say = (lambda *a: None) if quiet else console.print
    card = train(out_dir, scenes, cal_scenes, epochs, seed, threads=threads, workers=workers, cache_dir=cache_dir,
                 channels=tuple(int(c) for c in channels.split(",")), progress=say)
    print(json.dumps({"calibration": card["calibration"], "training": card["training"]}))


@app.command("recognizer-calibrate")
def calibrate_recognizer(weights: str = typer.Argument(..., help="a weights folder with lite.* and recognizer.*"),
                         dataset: Optional[list[str]] = typer.Option(None, help="calibration sets already generated "
                                                                              "(by default: generated, both framings)"),
                         n_single: int = typer.Option(90, help="single-object calibration scenes"),
                         n_multi: int = typer.Option(15, help="cluttered calibration scenes"),
                         variants: int = typer.Option(3, help="fresh instances of each trained type"),
                         seed: int = typer.Option(0, help="the views' seed is this + 1000"),
                         keep: float = typer.Option(0.98, help="share of present prompts the gate keeps")):
    """Choose the type recogniser's gate on views framed as the benchmark frames them, of trained types only."""
    from anypart.train.recognizer import calibrate_views

    print(json.dumps(calibrate_views(weights, dataset, n_single, n_multi, seed, keep, variants)))


@app.command("regions-calibrate")
def calibrate_regions(weights: str = typer.Argument(..., help="a weights folder with partnet.* and/or objnet.*"),
                      part_scenes: int = typer.Option(250, help="calibration scenes of the part head"),
                      object_scenes: int = typer.Option(200, help="calibration scenes of the object head"),
                      gate_from: Optional[str] = typer.Option(None, help="a `parts-folds` JSON: the part head's gate "
                                                                         "becomes its threshold on unseen types"),
                      quiet: bool = typer.Option(False, "--quiet")):
    """Choose the lite-regions heads' NOT_FOUND thresholds again, on the saved weights, into their cards."""
    import os

    from anypart.lite.partnet import CARD_FILE, OBJECT_CARD_FILE
    from anypart.train import objects, parts

    say = (lambda *a: None) if quiet else console.print
    if gate_from:
        from anypart.train.folds import apply_gate

        with open(gate_from) as f:
            print(json.dumps(apply_gate(weights, json.load(f), source=os.path.basename(gate_from))["calibration"]))
        return
    out = {}
    if os.path.exists(os.path.join(weights, CARD_FILE)):
        out["parts"] = parts.recalibrate(weights, part_scenes, say=say)["calibration"]
    if os.path.exists(os.path.join(weights, OBJECT_CARD_FILE)):
        out["objects"] = objects.recalibrate(weights, object_scenes, say=say)["calibration"]
    if not out:
        raise typer.BadParameter(f"no {CARD_FILE} or {OBJECT_CARD_FILE} in {weights}", param_hint="WEIGHTS")
    print(json.dumps(out))
