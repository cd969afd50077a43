"""`anypart demo` and `anypart sim trials`: the simulated Panda."""
from __future__ import annotations

import fnmatch
import json
import os
import re
import sys
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from anypart.cli._common import console, progress

app = typer.Typer(no_args_is_help=True, help="The simulated Panda.")


def _code_version() -> str:
    """The commit of the source tree the package runs from (a git checkout; "-dirty" when tracked files differ from
    it: a figure of code no commit holds), else the package version."""
    import subprocess

    import anypart

    here = os.path.dirname(os.path.abspath(anypart.__file__))
    try:
        sha = subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             timeout=5).stdout.strip()
        if sha and subprocess.run(["git", "-C", here, "status", "--porcelain", "--untracked-files=no"],
                                  capture_output=True, text=True, timeout=5).stdout.strip():
            sha += "-dirty"
    except (OSError, subprocess.SubprocessError):
        sha = ""
    return sha or anypart.__version__


def _lite_weights_sha() -> str:
    """The lite weights' content hash (which weights a models run measured: the folder ANYPART_LITE_DIR names,
    else the committed one)."""
    from anypart.lite import model

    return model.weights_sha256()


def demo(out_dir: str = typer.Option("out/demo"), grasp: Optional[str] = typer.Option(None),
         detector: Optional[str] = typer.Option(None), segmenter: Optional[str] = typer.Option(None),
         yaw: float = typer.Option(30.0, help="mug orientation, degrees")):
    """Start the local cluster, ask for "mug, handle" in simulation, execute, report."""
    from anypart.robot.demo import run_demo

    res = run_demo(out_dir, grasp, detector, segmenter, yaw, console=console)
    if res["outcome"] != "success":
        raise typer.Exit(1)


@app.command("trials")
def sim_trials(
    objects: Optional[str] = typer.Option(None, help="a folder of object URDFs (default: the shipped library)"),
    variants: int = typer.Option(0, help="N > 0: trials on N generated instances of every object type instead"),
    variant_seed: Optional[int] = typer.Option(None, help="seed of the generated instances (default: --seed)"),
    scenes: str = typer.Option("both", help="single, multi or both"),
    perception: str = typer.Option("gt", help="gt (ground-truth part masks: perception isolated) or models"),
    protocol: str = typer.Option("robust", help="paper (top-ranked grasp only) or robust (ranked until feasible)"),
    depth_noise: str = typer.Option("d435", help="d435 (the sensor model) or none (exact depth)"),
    unobserved: str = typer.Option("free", help="unobserved space in the world model: free or occupied"),
    view3d: str = typer.Option("failures", help="3D views (HTML under OUT_DIR/views) of: failures, all or none"),
    table_height: Optional[float] = typer.Option(None, help="known table height in the base frame, m (default: estimated)"),
    views: Optional[str] = typer.Option(None, help="a JSON file of observation views [[[eye x,y,z],[look-at x,y,z]], ...]"),
    grasp: Optional[str] = typer.Option(None, help="grasp backend"),
    detector: Optional[str] = typer.Option(None, help="with --perception models: the detector backend (default: "
                                                      "the detector server's default)"),
    segmenter: Optional[str] = typer.Option(None, help="with --perception models: the part segmenter backend"),
    detector_option: list[str] = typer.Option([], help="KEY=VALUE for the detector backend, as `anypart serve "
                                                       "--option` (e.g. colour_min_share=0)"),
    segmenter_option: list[str] = typer.Option([], help="KEY=VALUE for the part segmenter backend"),
    grasp_option: list[str] = typer.Option([], help="KEY=VALUE for the grasp backend (e.g. first_touch_m=inf)"),
    grasp_ranking: str = typer.Option("auto", help="auto (quality for hybrid, else the backend's own score), quality or backend"),
    seed: int = typer.Option(0, help="the trial seed: placements, yaws, resting poses, clutter layouts "
                                      "(and the instances, unless --variant-seed); see anypart.robot.objects.split"),
    limit: int = typer.Option(0, help="run at most this many trials (0: all)"),
    only: Optional[str] = typer.Option(None, help="comma-separated shell patterns of trial ids to run, "
                                                  "e.g. 'single/cup*/rim/*,multi/*'"),
    group: str = typer.Option("all", help="trials whose target is of: trained types, held-out types or all "
                                          "(anypart.robot.objects.split; develop on trained types only)"),
    multi_scenes: int = typer.Option(10, help="number of cluttered scenes"),
    orientations: int = typer.Option(5, help="single-object trials per part: 1-5 of the paper's five yaws, evenly spread"),
    distractors: int = typer.Option(1, help="unlabelled distractor objects per cluttered scene (pybullet_data's random objects)"),
    instructions: bool = typer.Option(False, "--instructions", help="say each trial's (object, part) as a random "
                                                                    "instruction (anypart.robot.trials.INSTRUCTION_TEMPLATES)"),
    regrasp: bool = typer.Option(False, "--regrasp", help="robust protocol: when the hand reads empty after the lift, "
                                                          "observe again and try once more (first try recorded)"),
    probe: bool = typer.Option(False, "--probe", help="robust protocol: lift 2 cm, weigh the load with the wrist "
                                                      "force-torque sensor, put it down when the pads would not hold "
                                                      "its torque and choose again with the measured mass "
                                                      "(anypart.robot.probe)"),
    hand_eye: Optional[str] = typer.Option(None, help="the camera mount the robot believes: a JSON file of "
                                                      "`anypart calibrate hand-eye --out` (default: the nominal mount)"),
    view_motion: str = typer.Option("planned", help="reach the observation views by: planned (checked trajectories, "
                                                    "as `anypart robot run`) or reset (the simulator's shortcut, as "
                                                    "the figures measured before this option)"),
    max_torque_ratio: Optional[float] = typer.Option(None, help="decline grasps whose estimated torque ratio is above "
                                                                "this: the outcome 'cannot hold' instead of a lift "
                                                                "(default: anypart.robot.executor.MAX_TORQUE_RATIO)"),
    mount_error_mm: float = typer.Option(0.0, help="the simulated camera's true mount: the nominal one moved this far, mm"),
    mount_error_deg: float = typer.Option(0.0, help="... and turned this much, degrees (directions: "
                                                    "anypart.robot.calibration.mounted_with_error, seed 0)"),
    feasibility: bool = typer.Option(True, "--feasibility/--no-feasibility",
                                     help="the judge's check of each request before the robot acts: could any "
                                          "parallel-jaw grasp meet it (anypart.robot.feasibility; judging only)"),
    out_dir: str = typer.Option("out/trials"),
    server: Optional[str] = typer.Option(None, help="use a running cluster instead of starting one"),
    as_json: bool = typer.Option(False, "--json", help="last line: one JSON summary"),
    quiet: bool = typer.Option(False, "--quiet", help="no progress lines"),
):
    """The paper's trial protocol in simulation, decided only from the robot's own sensing; resumes from its JSONL."""
    from anypart.client import AnyPartClient
    from anypart.cluster.launcher import LocalCluster
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import generate_variants
    from anypart.robot.executor import LIFT_M
    from anypart.robot.outcomes import LIFT_SUCCESS_M
    from anypart.robot.sim import ObjectRestError
    from dataclasses import asdict

    from anypart.robot.probe import ProbeConfig
    from anypart.robot.trials import DEFAULT_VIEWS, TrialConfig, TrialRunner
    from anypart.robot.report import sankey_png
    from anypart.robot.trial_records import append_record, load_done, summarise
    from anypart.robot.trial_specs import TrialConfigError, distractor_library, multi_object_trials, single_object_trials, validate_trials
    from anypart.robot.errors import RobotError
    from anypart.robot.world_model import WorldModelConfig

    if scenes not in ("single", "multi", "both"):
        raise typer.BadParameter("scenes must be single, multi or both", param_hint="--scenes")
    from anypart.cli.cluster import parse_options

    # before anything costs: a malformed pair fails here, naming its flag (the world's objects rest only after)
    # each service's backend options: (service, its short name in file names, the flag, the KEY=VALUE pairs)
    stage_options = (("detector", "det", "--detector-option", detector_option),
                     ("segmenter", "seg", "--segmenter-option", segmenter_option),
                     ("grasp", "grasp", "--grasp-option", grasp_option))
    for _, _, flag, opts in stage_options:
        parse_options(opts, flag)
    given = [flag for _, _, flag, opts in stage_options if opts]
    if server is not None and given:
        raise typer.BadParameter("a --server cluster runs its own backends' options", param_hint=given[0])
    try:
        noise = DepthNoise.named(depth_noise)
        view_list = DEFAULT_VIEWS
        if views:
            with open(views) as f:
                view_list = tuple((tuple(map(float, e)), tuple(map(float, t))) for e, t in json.load(f))
        T_hand_cam = None
        if hand_eye:
            from anypart.robot.calibration import load_hand_eye

            T_hand_cam = load_hand_eye(hand_eye)
        cfg = TrialConfig(protocol=protocol, depth_noise=noise, views=view_list, view3d=view3d, instructions=instructions,
                          regrasp=regrasp, T_hand_cam=T_hand_cam, mount_error_mm=mount_error_mm, view_motion=view_motion,
                          mount_error_deg=mount_error_deg, feasibility=feasibility,
                          probe=ProbeConfig() if probe else None,
                          **({} if max_torque_ratio is None else {"max_torque_ratio": max_torque_ratio}),
                          world=WorldModelConfig(unobserved=unobserved, table_height_m=table_height)).validate()
    except (ValueError, OSError, TypeError, RobotError) as e:  # TrialConfigError and CalibrationError among them
        raise typer.BadParameter(str(e)) from e
    objects_tag = "shipped" if not objects else os.path.basename(os.path.normpath(objects))
    variant_seed = seed if variant_seed is None else variant_seed
    if variants:
        vdir = os.path.join(out_dir, f"objects_v{variants}_seed{variant_seed}")
        generate_variants(variants, variant_seed, vdir)
        objects, objects_tag = vdir, f"variants{variants}-seed{variant_seed}"
    try:
        lib = load_library(objects, validate=bool(objects) and not variants)
    except (ValueError, FileNotFoundError) as e:
        raise typer.BadParameter(str(e), param_hint="--objects") from e
    specs = []
    distractor_specs = distractor_library(distractors * multi_scenes, seed) \
        if distractors > 0 and multi_scenes > 0 and scenes in ("multi", "both") else []
    try:
        if scenes in ("single", "both"):
            specs += single_object_trials(lib, seed, orientations=orientations)
        if scenes in ("multi", "both"):
            specs += multi_object_trials(lib, multi_scenes, seed=seed, distractors=distractor_specs,
                                         distractors_per_scene=distractors)
    except ObjectRestError as e:
        raise typer.BadParameter(str(e), param_hint="--objects") from e
    except TrialConfigError as e:
        raise typer.BadParameter(str(e)) from e
    if group not in ("all", "trained", "held-out"):
        raise typer.BadParameter("group must be trained, held-out or all", param_hint="--group")
    if group != "all":
        by_name = {o.name: o for o in lib}
        specs = [s for s in specs if by_name[s.target].group == group]
        if not specs:
            raise typer.BadParameter(f"no trial's target is of the {group} types", param_hint="--group")
    if only:
        patterns = [p.strip() for p in only.split(",") if p.strip()]
        specs = [s for s in specs if any(fnmatch.fnmatchcase(s.trial_id, p) for p in patterns)]
        if not specs:
            raise typer.BadParameter(f"no trial id matches {only!r}", param_hint="--only")
    if limit:
        specs = specs[:limit]
    try:
        validate_trials(specs, lib + distractor_specs, check_rest=True)
    except TrialConfigError as e:
        raise typer.BadParameter(str(e)) from e
    run_options = {"objects": objects_tag, "variants": variants, "variant_seed": variant_seed if variants else None,
                   "seed": seed, "group": group, "scenes": scenes, "multi_scenes": multi_scenes, "distractors": distractors,
                   "orientations": orientations, "instructions": instructions, "regrasp": regrasp,
                   "probe": None if cfg.probe is None else asdict(cfg.probe),
                   "perception": perception, "protocol": protocol, "depth_noise": noise.name,
                   "unobserved": unobserved, "table_height_m": table_height,
                   "views": [list(map(list, v)) for v in cfg.views], "grasp_ranking": grasp_ranking,
                   "top_k": cfg.top_k, "max_candidates": cfg.max_candidates, "hold_s": cfg.hold_s,
                   "lift_m": LIFT_M, "success_clearance_m": LIFT_SUCCESS_M,
                   "mount_error_mm": mount_error_mm, "mount_error_deg": mount_error_deg, "view_motion": view_motion,
                   "max_torque_ratio": None if cfg.max_torque_ratio == float("inf") else cfg.max_torque_ratio,
                   "T_hand_cam": None if T_hand_cam is None else [[round(float(v), 8) for v in row] for row in T_hand_cam],
                   "detector": detector, "segmenter": segmenter, "code": _code_version(),
                   # (the grasp's key only where given: runs recorded before it resume unchanged)
                   **({"backend_options": {stage: sorted(opts) for stage, _, _, opts in stage_options
                                           if opts or stage != "grasp"}} if given else {})}
    os.makedirs(out_dir, exist_ok=True)
    cluster = None
    if server is None:
        console.print("starting the local cluster ...")
        extra = {stage: [a for kv in opts for a in ("--option", kv)] for stage, _, _, opts in stage_options if opts}
        cluster = LocalCluster(grasp=grasp, detector=detector, segmenter=segmenter, port=0, ephemeral=True,
                               env={"HF_HUB_OFFLINE": "1", "ANYPART_GRASP_RANKING": grasp_ranking},
                               extra_args=extra).start()
        server = cluster.address
    try:
        with AnyPartClient(server, timeout_s=120) as client:
            listed = client.list_backends()
            backend = next((b.name for b in listed if b.stage == "grasp"), grasp or "")
            stage_backends = {b.stage: b.name for b in listed}
            for stage, want in (("detector", detector), ("segmenter", segmenter)):
                if want and stage_backends.get(stage) != want:  # a --server cluster runs its own backends
                    raise typer.BadParameter(f"the cluster's {stage} is {stage_backends.get(stage)!r}, not {want!r}",
                                             param_hint=f"--{stage}")
            tag = "" if grasp_ranking == "auto" else f"_rank-{grasp_ranking}"
            tag += "_instructions" if instructions else ""
            tag += "_regrasp" if regrasp else ""
            tag += "_probe" if probe else ""
            tag += "".join(f"_{k}-{v}" for k, v in (("det", detector), ("seg", segmenter)) if v)
            tag += "".join(f"_{stage}-{re.sub(r'[^A-Za-z0-9.]+', '-', kv)}"  # a file name, whatever the value
                           for _, stage, _, opts in stage_options for kv in sorted(opts))
            path = os.path.join(out_dir, f"trials_{backend}{tag}_{perception}_{protocol}_{noise.name}_{objects_tag}"
                                         f"_seed{seed}.jsonl")
            done = load_done(path, {**run_options, "grasp_backend": backend})
            runner = TrialRunner(client, lib + distractor_specs, perception, backend, out_dir, config=cfg)
            records = [done[s.trial_id] for s in specs if s.trial_id in done]
            todo = [s for s in specs if s.trial_id not in done]
            console.print(f"{len(specs)} trials ({len(records)} already in {path}); protocol {protocol}, "
                          f"depth noise {noise.name}, objects {objects_tag}, {len(cfg.views)} views")
            with progress(quiet) as prog:
                task = prog.add_task(f"{backend} trials", total=len(specs), completed=len(records))
                for s in todo:
                    records.append(append_record(path, runner.run(s)))
                    prog.advance(task)
    except TrialConfigError as e:
        raise typer.BadParameter(str(e)) from e
    finally:
        if cluster is not None:
            cluster.stop()
    out = Console()
    summary = summarise(records)
    summary["objects"] = objects_tag
    summary["seed"] = seed
    summary["orientations"] = orientations
    summary["variant_seed"] = variant_seed if variants else None
    summary["grasp_ranking"] = grasp_ranking
    summary["code"] = run_options["code"]  # the code the run started with (recorded in its JSONL's first line)
    summary["backends"] = stage_backends
    summary["camera_mount"] = {"mount_error_mm": mount_error_mm, "mount_error_deg": mount_error_deg,
                               "hand_eye": hand_eye}  # the simulated mount's error; the robot's belief
    if limit:
        summary["limit"] = limit  # the first N trials of the set
    summary["command"] = "anypart sim trials " + " ".join(sys.argv[3:])
    ours = any(str(stage_backends.get(k, "")).startswith("lite") for k in ("detector", "segmenter"))
    if perception == "models" and ours:
        # which weights the cluster ran: its own answer (Describe), else the folder this process would load
        served = {b.stage: b.weights_sha256 for b in listed if getattr(b, "weights_sha256", "")}
        summary["lite_weights_sha256"] = served.get("detector") or served.get("segmenter") or _lite_weights_sha()
        summary["weights_sha256"] = served  # each stage's own weights (lite-regions: a head file per stage)
    for scene, s in summary["by_scene"].items():
        t = Table(title=f"{scene}-object scenes ({backend}, perception {perception}, protocol {protocol}): "
                        f"{s['trials']} trials")
        t.add_column("outcome")
        t.add_column("count", justify="right")
        t.add_column("share", justify="right")
        for k, v in s["outcomes"].items():
            t.add_row(k, str(v), f"{100 * v / max(1, s['trials']):.1f}%")
        out.print(t)
    sankey = os.path.join(out_dir, f"sankey_{perception}_{protocol}.png")
    sankey_png({backend: records}, sankey)
    from anypart.robot.report import write_report

    report = write_report(records, out_dir, f"{backend}, perception {perception}, protocol {protocol}, {objects_tag}")
    console.print(f"records: {path}\nreport: {report}  (3D views of failed trials under {os.path.join(out_dir, 'views')})"
                  f"\nsankey: {sankey}")
    if as_json:
        print(json.dumps(summary))


def _run_library(run: dict, scratch: str) -> dict:
    """The objects a trial JSONL's run used, by name, from its header (the generated instances are written again
    under ``scratch``: the same seed gives the same files)."""
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import generate_variants
    from anypart.robot.trial_specs import distractor_library

    objects = None
    if run.get("variants"):
        objects = os.path.join(scratch, f"objects_v{run['variants']}_seed{run['variant_seed']}")
        generate_variants(run["variants"], run["variant_seed"], objects)
    elif run.get("objects") not in (None, "shipped"):
        raise typer.BadParameter(f"the run used the folder {run['objects']!r}: pass it with --objects")
    lib = load_library(objects)
    n = run.get("distractors", 0) * run.get("multi_scenes", 0)
    if n > 0 and run.get("scenes") in ("multi", "both"):
        lib += distractor_library(n, run["seed"])
    return {o.name: o for o in lib}


@app.command("feasibility")
def sim_feasibility(
    records: str = typer.Argument(..., help="a trial JSONL of `anypart sim trials`"),
    objects: Optional[str] = typer.Option(None, help="the object folder the run used, when it was not the shipped "
                                                     "library or generated instances"),
    out: Optional[str] = typer.Option(None, help="the records with each verdict added, as a JSONL (default: "
                                                 "RECORDS with .feasibility.jsonl; resumes from it)"),
    as_json: bool = typer.Option(False, "--json", help="last line: one JSON summary"),
    quiet: bool = typer.Option(False, "--quiet", help="no progress lines"),
):
    """The judge's feasibility verdict on every request of a finished run (its scenes rebuilt from the records'
    settled poses), summarised beside what the robot did: for runs recorded before the check ran in the trials."""
    import tempfile

    from anypart.robot.feasibility import judge_request, rebuild_scene
    from anypart.robot.objects import load_library
    from anypart.robot.sim import SimWorld
    from anypart.robot.trial_records import FEASIBILITY_COLUMNS, RUN_KEY, feasibility_rows, summarise

    with open(records) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    if not lines or RUN_KEY not in lines[0]:
        raise typer.BadParameter(f"{records} is not a trial JSONL (no run header)", param_hint="RECORDS")
    run, recs = lines[0][RUN_KEY], lines[1:]
    out = out or (records[:-len(".jsonl")] if records.endswith(".jsonl") else records) + ".feasibility.jsonl"
    done = {}
    if os.path.exists(out):
        with open(out) as f:
            done = {r["trial_id"]: r for r in map(json.loads, f) if "trial_id" in r}
    with tempfile.TemporaryDirectory() as scratch:
        if objects:
            lib = {o.name: o for o in load_library(objects)}
        else:
            lib = _run_library(run, scratch)
        todo = [r for r in recs if r["trial_id"] not in done]
        if not done:
            with open(out, "w") as f:
                f.write(json.dumps({RUN_KEY: {**run, "feasibility_code": _code_version()}}) + "\n")
        with progress(quiet) as prog, open(out, "a") as f:
            task = prog.add_task("feasibility", total=len(recs), completed=len(recs) - len(todo))
            for r in todo:
                world = SimWorld(seed=0)
                try:
                    placed = rebuild_scene(world, r["placements"], lib)
                    target = placed[r["target"]]
                    r["feasibility"] = judge_request(world, target.body, target.part_links(r["part"])).as_record()
                finally:
                    world.close()
                done[r["trial_id"]] = r
                f.write(json.dumps(r) + "\n")
                f.flush()
                prog.advance(task)
    judged = [done[r["trial_id"]] for r in recs]
    summary = summarise(judged)
    summary.update({k: run.get(k) for k in ("objects", "seed", "orientations", "variant_seed", "grasp_ranking")})
    summary.update(code=run.get("code"), records=records, run_code=run.get("code"), feasibility_code=_code_version(),
                   command="anypart sim feasibility " + " ".join(sys.argv[3:]))
    fz = summary["feasibility"]
    t = Table(title=f"the judge's verdicts on {fz['judged']} requests ({records})")
    for c in FEASIBILITY_COLUMNS:
        t.add_column(c, justify="left" if c in ("group", "verdict") else "right")
    for row in feasibility_rows(fz):
        t.add_row(*map(str, row))
    Console().print(t)
    if as_json:
        print(json.dumps(summary))


@app.command("objects")
def sim_objects(
    objects: Optional[str] = typer.Option(None, help="a folder of object files to list and validate instead "
                                                     "(URDFs, or meshes with a .parts.json beside them)"),
    as_json: bool = typer.Option(False, "--json", help="one JSON object"),
):
    """Every object type of the world: its parts, its part names and whether it is held out."""
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import HELD_OUT_PART_WORDS, HELD_OUT_TYPES, check_split, group_of

    check_split()
    if objects:
        from anypart.robot.objects import load_library

        try:
            lib = load_library(objects, validate=True)
        except (ValueError, FileNotFoundError) as e:
            raise typer.BadParameter(str(e), param_hint="--objects") from e
        types = {}
        for o in lib:
            types.setdefault(o.type, {"parts": list(o.parts), "held_out": group_of(o.type) == "held-out",
                                      "objects": []})["objects"].append(o.name)
    else:
        types = {t: {"parts": list(f.parts), "held_out": t in HELD_OUT_TYPES} for t, f in FAMILIES.items()}
    part_names = sorted({p for v in types.values() for p in v["parts"]})
    out = {"types": types, "n_types": len(types), "n_held_out": sum(v["held_out"] for v in types.values()),
           "part_names": part_names, "n_part_names": len(part_names),
           "held_out_part_words": [w for w in HELD_OUT_PART_WORDS if w in part_names]}
    if as_json:
        print(json.dumps(out))
        return
    t = Table(title=f"{out['n_types']} object types ({out['n_held_out']} held out), {out['n_part_names']} part names")
    t.add_column("type")
    t.add_column("parts")
    t.add_column("group")
    for name, v in types.items():
        t.add_row(name, ", ".join(v["parts"]), "held-out" if v["held_out"] else "trained")
    Console().print(t)
