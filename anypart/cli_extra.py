"""Commands whose modules are larger (benchmarks, demo, simulation); their imports happen per command."""
from __future__ import annotations

import fnmatch
import json
import os
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from anypart.cli import app, bench_app, console, sim_app, train_app


@app.command()
def demo(out_dir: str = typer.Option("out/demo"), grasp: Optional[str] = typer.Option(None),
         detector: Optional[str] = typer.Option(None), segmenter: Optional[str] = typer.Option(None),
         yaw: float = typer.Option(30.0, help="mug orientation, degrees")):
    """Start the local cluster, ask for "mug, handle" in simulation, execute, report."""
    from anypart.robot.demo import run_demo

    res = run_demo(out_dir, grasp, detector, segmenter, yaw, console=console)
    if res["outcome"] != "success":
        raise typer.Exit(1)


@sim_app.command("trials")
def sim_trials(
    objects: Optional[str] = typer.Option(None, help="a folder of object URDFs (default: the shipped library)"),
    variants: int = typer.Option(0, help="N > 0: trials on N generated instances of every object type instead"),
    variant_seed: int = typer.Option(2, help="seed of the generated instances (develop on one, report on another)"),
    scenes: str = typer.Option("both", help="single, multi or both"),
    perception: str = typer.Option("gt", help="gt (ground-truth part masks: perception isolated) or models"),
    protocol: str = typer.Option("robust", help="paper (top-ranked grasp only) or robust (ranked until feasible)"),
    depth_noise: str = typer.Option("d435", help="d435 (the sensor model) or none (exact depth)"),
    unobserved: str = typer.Option("free", help="unobserved space in the world model: free or occupied"),
    table_height: Optional[float] = typer.Option(None, help="known table height in the base frame, m (default: estimated)"),
    views: Optional[str] = typer.Option(None, help="a JSON file of observation views [[[eye x,y,z],[look-at x,y,z]], ...]"),
    grasp: Optional[str] = typer.Option(None, help="grasp backend"),
    grasp_ranking: str = typer.Option("auto", help="auto (quality for hybrid, else the backend's own score), quality or backend"),
    seed: int = typer.Option(0),
    limit: int = typer.Option(0, help="run at most this many trials (0: all)"),
    only: Optional[str] = typer.Option(None, help="comma-separated shell patterns of trial ids to run, "
                                                  "e.g. 'single/cup*/rim/*,multi/*'"),
    multi_scenes: int = typer.Option(10, help="number of cluttered scenes"),
    out_dir: str = typer.Option("out/trials"),
    server: Optional[str] = typer.Option(None, help="use a running cluster instead of starting one"),
    as_json: bool = typer.Option(False, "--json", help="last line: one JSON summary"),
):
    """The paper's trial protocol in simulation, decided only from the robot's own sensing; resumes from its JSONL."""
    from rich.progress import Progress

    from anypart.client import AnyPartClient
    from anypart.launcher import LocalCluster
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.objects import load_library
    from anypart.robot.objects.families import generate_variants
    from anypart.robot.trials import (DEFAULT_VIEWS, TrialConfig, TrialConfigError, TrialRunner, append_record,
                                      load_done, multi_object_trials, sankey_png, single_object_trials, summarise,
                                      validate_trials)
    from anypart.robot.world_model import WorldModelConfig

    if scenes not in ("single", "multi", "both"):
        raise typer.BadParameter("scenes must be single, multi or both", param_hint="--scenes")
    try:
        noise = DepthNoise.named(depth_noise)
        view_list = DEFAULT_VIEWS
        if views:
            with open(views) as f:
                view_list = tuple((tuple(map(float, e)), tuple(map(float, t))) for e, t in json.load(f))
        cfg = TrialConfig(protocol=protocol, depth_noise=noise, views=view_list,
                          world=WorldModelConfig(unobserved=unobserved, table_height_m=table_height)).validate()
    except (ValueError, OSError, TypeError) as e:
        raise typer.BadParameter(str(e)) from e
    objects_tag = "shipped" if not objects else os.path.basename(os.path.normpath(objects))
    if variants:
        vdir = os.path.join(out_dir, f"objects_v{variants}_seed{variant_seed}")
        generate_variants(variants, variant_seed, vdir)
        objects, objects_tag = vdir, f"variants{variants}-seed{variant_seed}"
    try:
        lib = load_library(objects)
    except (ValueError, FileNotFoundError) as e:
        raise typer.BadParameter(str(e), param_hint="--objects") from e
    specs = []
    if scenes in ("single", "both"):
        specs += single_object_trials(lib, seed)
    if scenes in ("multi", "both"):
        specs += multi_object_trials(lib, multi_scenes, seed=seed)
    if only:
        patterns = [p.strip() for p in only.split(",") if p.strip()]
        specs = [s for s in specs if any(fnmatch.fnmatchcase(s.trial_id, p) for p in patterns)]
        if not specs:
            raise typer.BadParameter(f"no trial id matches {only!r}", param_hint="--only")
    if limit:
        specs = specs[:limit]
    try:
        validate_trials(specs, lib)
    except TrialConfigError as e:
        raise typer.BadParameter(str(e)) from e
    os.makedirs(out_dir, exist_ok=True)
    cluster = None
    if server is None:
        console.print("starting the local cluster ...")
        cluster = LocalCluster(grasp=grasp, port=0, ephemeral=True,
                               env={"HF_HUB_OFFLINE": "1", "ANYPART_GRASP_RANKING": grasp_ranking}).start()
        server = cluster.address
    try:
        with AnyPartClient(server, timeout_s=120) as client:
            backend = next((b.name for b in client.list_backends() if b.stage == "grasp"), grasp or "")
            tag = "" if grasp_ranking == "auto" else f"_rank-{grasp_ranking}"
            path = os.path.join(out_dir, f"trials_{backend}{tag}_{perception}_{protocol}_{noise.name}_{objects_tag}.jsonl")
            done = load_done(path)
            runner = TrialRunner(client, lib, perception, backend, out_dir, config=cfg)
            records = [done[s.trial_id] for s in specs if s.trial_id in done]
            todo = [s for s in specs if s.trial_id not in done]
            console.print(f"{len(specs)} trials ({len(records)} already in {path}); protocol {protocol}, "
                          f"depth noise {noise.name}, objects {objects_tag}, {len(cfg.views)} views")
            with Progress(console=console, transient=True) as prog:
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
    summary["grasp_ranking"] = grasp_ranking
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
    console.print(f"records: {path}  sankey: {sankey}")
    if as_json:
        print(json.dumps(summary))


@bench_app.command("latency")
def bench_latency(n: int = typer.Option(10, help="requests per configuration"),
                  as_json: bool = typer.Option(False, "--json")):
    """In-process vs loopback cluster, with and without the PrepareScene overlap; the bare round trip."""
    from anypart.bench.latency import run

    res = run(n)
    if as_json:
        print(json.dumps(res))
        return
    t = Table(title=f"latency at 640x480 (median of {n}, ms)")
    for c in ("configuration", "median", "p95"):
        t.add_column(c)
    for k, v in res["configs"].items():
        t.add_row(k, f"{v['median_ms']:.1f}", f"{v['p95_ms']:.1f}")
    Console().print(t)
    st = Table(title="per-stage medians, cluster with overlap (ms)")
    st.add_column("stage")
    st.add_column("median")
    for k, v in res["stages_ms"].items():
        st.add_row(k, f"{v:.1f}")
    Console().print(st)
    Console().print(f"bare round trip {res['bare_roundtrip_ms']:.1f} ms; cluster overhead {res['overhead_ms']:.1f} ms "
                    f"({res['overhead_ratio_to_bare']:.2f}x a bare round trip); overlap ratio {res['overlap_ratio']:.2f}")


@bench_app.command("robustness")
def bench_robustness(n_fuzz: int = typer.Option(10000, help="fuzzed GraspPart requests"),
                     clients: int = typer.Option(8), seconds: float = typer.Option(60.0, help="load duration"),
                     grasp: str = typer.Option("antipodal"), as_json: bool = typer.Option(False, "--json")):
    """Fuzz, load with shared request ids (answers checked), peak memory per server, against a local cluster."""
    from rich.progress import Progress

    from anypart.bench.robustness import run

    with Progress(console=console, transient=True) as prog:
        task = prog.add_task("fuzzing", total=n_fuzz)
        res = run(n_fuzz, clients, seconds, grasp, progress=lambda i: prog.update(task, completed=i))
    print(json.dumps(res) if as_json else json.dumps(res, indent=1))


@bench_app.command("grasp")
def bench_grasp(repeats: int = typer.Option(5), as_json: bool = typer.Option(False, "--json"),
                no_reference: bool = typer.Option(False, help="skip timing cgn-pytorch's own code"),
                backends: str = typer.Option("antipodal,contact-graspnet,hybrid", help="comma-separated grasp backends"),
                sim: bool = typer.Option(True, help="also execute each backend's top-k grasps open-loop in pybullet"),
                sim_variant_seed: int = typer.Option(4, help="object variants of the open-loop cases (held out)"),
                sim_top_k: int = typer.Option(3, help="grasps executed per backend and case"),
                sim_yaws: str = typer.Option("0", help="comma-separated object yaws of the open-loop cases, degrees"),
                sim_types: str = typer.Option("", help="comma-separated object types to keep (default: all)")):
    """Per grasp backend: median / p95 time and grasps per call, the reference package in the same run, and
    open-loop success of its grasps in simulation on held-out variants."""
    from anypart.bench.grasp import run

    names = tuple(b.strip() for b in backends.split(",") if b.strip())
    res = run(repeats, backends=names, reference=not no_reference)
    if sim:
        from rich.progress import Progress

        from anypart.bench.grasp_sim import OpenLoopConfig, run as run_open_loop

        try:
            cfg = OpenLoopConfig(variant_seed=sim_variant_seed, top_k=sim_top_k,
                                 yaws_deg=tuple(float(y) for y in sim_yaws.split(",") if y.strip()),
                                 types=tuple(t.strip() for t in sim_types.split(",") if t.strip()))
        except ValueError as e:
            raise typer.BadParameter(str(e), param_hint="--sim-yaws") from e
        with Progress(console=console, transient=True, disable=as_json and not console.is_terminal) as prog:
            task = prog.add_task("open-loop grasps", total=None)
            res["open_loop"] = run_open_loop(names, cfg, progress=lambda d, n, label: prog.update(
                task, completed=d, total=n, description=f"open-loop: {label}"))
    if as_json:
        print(json.dumps(res))
        return
    t = Table(title=f"grasp backends ({res['device']}, {res['threads']} threads)")
    for c in ("backend", "median ms", "p95 ms", "grasps/call"):
        t.add_column(c)
    for k, v in res["backends"].items():
        if "error" in v:
            t.add_row(k, v["error"], "", "")
        else:
            t.add_row(k, f"{v['median_ms']:.1f}", f"{v['p95_ms']:.1f}", f"{v['grasps_per_call']:.1f}")
    if res.get("reference") and "median_ms" in res["reference"]:
        r = res["reference"]
        t.add_row("reference: " + r["what"], f"{r['median_ms']:.1f}", f"{r['p95_ms']:.1f}", "2048")
    Console().print(t)
    if "ratio_reference_over_ours" in res:
        Console().print(f"reference / ours (network on the bundled scenes): {res['ratio_reference_over_ours']:.2f}x")
    st = Table(title="per scene (median ms, grasps returned)")
    st.add_column("scene")
    names = sorted({b for v in res["scenes"].values() for b in v})
    for n in names:
        st.add_column(n)
    for scene, v in res["scenes"].items():
        st.add_row(scene, *[f"{v[n]['median_ms']:.0f} ({v[n]['grasps']})" if n in v else "" for n in names])
    Console().print(st)
    ol = res.get("open_loop")
    if ol:
        t = Table(title=f"open-loop success in simulation (variants seed {ol['variant_seed']}, top-{ol['top_k']}, "
                        f"depth {ol['depth_noise']})")
        for c in ("backend", "cases", "success@1", "executed", "success (executed)", "unreachable", "no grasp"):
            t.add_column(c)
        for k, v in ol["backends"].items():
            if "error" in v:
                t.add_row(k, v["error"], "", "", "", "", "")
                continue
            t.add_row(k, str(v["cases"]), f"{100 * v['success_at_1']:.1f}%", str(v["executed"]),
                      f"{100 * v['success_executed']:.1f}%", str(v["unreachable"]), str(v["no_grasp_cases"]))
        Console().print(t)


@bench_app.command("vision")
def bench_vision(arch_only: bool = typer.Option(False, "--arch-only", help="full-size random weights: timings and memory only"),
                 dataset: Optional[str] = typer.Option(None, help="an AnyPart-Vision layout folder"),
                 generate: Optional[str] = typer.Option(None, help="write a dataset from the simulator here, then stop"),
                 objects: Optional[str] = typer.Option(None, help="with --generate: a folder of object URDFs"),
                 variants: int = typer.Option(0, help="with --generate: N generated instances per type instead"),
                 variant_seed: int = typer.Option(7, help="with --generate: their seed"),
                 n_single: int = typer.Option(6, help="with --generate: single-object scenes"),
                 n_multi: int = typer.Option(3, help="with --generate: cluttered scenes"),
                 detector: list[str] = typer.Option([], help="detector backends to evaluate (with --dataset)"),
                 segmenter: list[str] = typer.Option([], help="segmenter backends to evaluate (with --dataset)"),
                 repeats: int = typer.Option(3), threads: int = typer.Option(2),
                 out_dir: str = typer.Option("out/bench"), as_json: bool = typer.Option(False, "--json")):
    """The paper's Table II for every detector x segmenter: mIoU single / multi, boxes with IoU < 0.8, times, memory."""
    from anypart.bench import vision

    os.makedirs(out_dir, exist_ok=True)
    if generate:
        if variants:
            from anypart.robot.objects.families import generate_variants

            objects = os.path.join(generate, "objects")
            generate_variants(variants, variant_seed, objects)
        n = vision.generate(generate, n_single, n_multi, objects=objects)
        console.print(f"wrote {n} images to {generate}")
        return
    if arch_only:
        results = vision.arch_only(repeats, threads)
        rows = vision.table_rows(results)
    elif dataset:
        from anypart.detector.registry import DETECTOR_BACKENDS, default_detector
        from anypart.segmenter.registry import SEGMENTER_BACKENDS, default_segmenter
        from anypart.train.lite import HELD_OUT_TYPES

        rows = []
        for dn in detector or [default_detector()]:
            for sn in segmenter or [default_segmenter()]:
                d, s = DETECTOR_BACKENDS.create(dn, threads=threads), SEGMENTER_BACKENDS.create(sn, threads=threads)
                d.load()
                s.load()
                r = vision.evaluate(dataset, d, s, held_out_types=HELD_OUT_TYPES if "lite" in (dn, sn) else ())
                rows.append({"detector": dn, "segmenter": sn, "peak_mb": r["peak_rss_mb"], "note": "", **r})
        results = {}
    else:
        raise typer.BadParameter("give --arch-only, --dataset DIR or --generate DIR")
    plots = vision.plot(rows, os.path.join(out_dir, "vision"))
    if as_json:
        print(json.dumps({"rows": rows, "architectures": results, "plots": plots}))
        return
    title = "vision backends" + (" (--arch-only: random weights, accuracy columns meaningless)" if arch_only else "")
    t = Table(title=title)
    for c in ("detector", "segmenter", "mIoU single", "mIoU multi", "IoU<0.8", "det ms", "seg ms", "peak MB", "note"):
        t.add_column(c)

    def f(v, fmt):
        return "n/a (random weights)" if (v is None and arch_only) else ("" if v is None else fmt.format(v))

    for r in rows:
        t.add_row(r["detector"], r["segmenter"], f(r["miou_single"], "{:.3f}"), f(r["miou_multi"], "{:.3f}"),
                  f(r["box_iou_lt_0.8"], "{:.3f}"), "" if r["detector_ms"] is None else f"{r['detector_ms']:.0f}",
                  "" if r["segmenter_ms"] is None else f"{r['segmenter_ms']:.0f}",
                  "" if not r["peak_mb"] else f"{r['peak_mb']:.0f}", r["note"][:60])
    Console().print(t)
    console.print("plots: " + ", ".join(plots))


@train_app.command("lite")
def train_lite(scenes: int = typer.Option(1500, help="randomised scenes to render (1-2 views each)"),
               steps: int = typer.Option(1800, help="optimiser steps (about 25 minutes on 2 CPU cores)"),
               seed: int = typer.Option(0, help="renders, initialisation and batches are deterministic from it"),
               threads: int = typer.Option(2, help="torch CPU threads"),
               out_dir: str = typer.Option(None, help="default: the package's anypart/lite/weights"),
               quiet: bool = typer.Option(False, "--quiet")):
    """Render a domain-randomised training set from the simulator and train the lite RGB-D perception."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    from anypart.lite.model import WEIGHTS_DIR
    from anypart.train.lite import train

    with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                  TimeElapsedColumn(), TimeRemainingColumn(), console=console, disable=quiet) as prog:
        def factory(what, total):
            task = prog.add_task(what, total=total)
            return lambda done: prog.update(task, completed=done)

        card = train(out_dir or WEIGHTS_DIR, scenes, steps, seed, threads=threads, say=console.print,
                     progress_factory=factory)
    print(json.dumps({k: card[k] for k in ("steps", "render_s", "train_s", "final_loss", "parameters", "command")}))
