"""`anypart bench`: benchmarks, each with a --json summary."""
from __future__ import annotations

import json
import os
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from anypart.cli._common import console, progress

app = typer.Typer(no_args_is_help=True, help="Benchmarks.")


def _table(title: str, columns) -> Table:
    t = Table(title=title)
    for c in columns:
        t.add_column(c)
    return t


@app.command("latency")
def bench_latency(n: int = typer.Option(10, help="requests per configuration"),
                  perception: Optional[str] = typer.Option(None, help="lite: the whole round trip with this trained "
                                                                      "perception and each grasp backend"),
                  grasps: str = typer.Option("antipodal,contact-graspnet", help="grasp backends for --perception"),
                  runs: int = typer.Option(1, help="consecutive runs (the overhead of each is reported)"),
                  busy_core: bool = typer.Option(False, "--busy-core", help="a second process spins on CPU 0 meanwhile"),
                  shared_memory: bool = typer.Option(True, "--shared-memory/--no-shared-memory",
                                                     help="depth to the grasp server through /dev/shm (the local "
                                                          "cluster's default) or over the socket"),
                  as_json: bool = typer.Option(False, "--json")):
    """In-process vs loopback cluster, with and without the PrepareScene overlap; the bare round trip. With
    --perception: end to end with real perception models instead of the delayed synthetic backends."""
    if perception:
        from anypart.bench.latency import run_perception

        res = run_perception(n, perception, tuple(g.strip() for g in grasps.split(",") if g.strip()))
        if as_json:
            print(json.dumps(res))
            return
        t = Table(title=f"GraspPart end to end, {res['frame']} (median of {n}, ms)")
        for c in ("configuration", "median", "p95", "stages (median ms)"):
            t.add_column(c, overflow="fold")
        for k, v in res["configs"].items():
            t.add_row(k, f"{v['median_ms']:.0f}", f"{v['p95_ms']:.0f}",
                      ", ".join(f"{s} {x:.0f}" for s, x in v["stages_ms"].items()))
        Console().print(t)
        return
    from anypart.bench.latency import run_repeated

    res = run_repeated(n, runs, busy_core, shared_memory)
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
    if runs > 1:
        Console().print("cluster overhead per run (ms): " + ", ".join(f"{x:.1f}" for x in res["overhead_runs_ms"])
                        + "; paired: " + ", ".join(f"{x:.1f}" for x in res["overhead_paired_runs_ms"]))
    Console().print(f"bare round trip {res['bare_roundtrip_ms']:.1f} ms; cluster overhead {res['overhead_ms']:.1f} ms "
                    f"(median of the pairs' differences {res['overhead_paired_ms']:.1f} ms) "
                    f"({res['overhead_ratio_to_bare']:.2f}x a bare round trip); overlap ratio {res['overlap_ratio']:.2f}")


@app.command("throughput")
def bench_throughput(replicas: str = typer.Option("1,2", help="comma-separated grasp replica counts"),
                     concurrency: int = typer.Option(4, help="clients sending at once"),
                     seconds: float = typer.Option(15.0, help="duration per configuration"),
                     grasp: str = typer.Option("antipodal"),
                     perception: bool = typer.Option(False, "--perception", help="requests without a mask: synthetic "
                                                     "perception beside PrepareScene, then PredictGrasps"),
                     as_json: bool = typer.Option(False, "--json")):
    """GraspPart requests per second with 1 and more grasp replicas behind the orchestrator, p50 / p99, memory."""
    from anypart.bench.throughput import run

    res = run(tuple(int(r) for r in replicas.split(",") if r.strip()), concurrency, seconds, grasp, perception)
    if as_json:
        print(json.dumps(res))
        return
    t = Table(title=f"throughput, {grasp}, {concurrency} clients, {seconds:.0f} s each")
    for c in ("configuration", "requests/s", "p50 ms", "p99 ms", "errors"):
        t.add_column(c)
    for k, v in res["configs"].items():
        t.add_row(k, f"{v['rps']:.2f}", f"{v['p50_ms']:.0f}", f"{v['p99_ms']:.0f}", str(v["errors"]))
    Console().print(t)


@app.command("robustness")
def bench_robustness(n_fuzz: int = typer.Option(10000, help="fuzzed GraspPart requests"),
                     clients: int = typer.Option(8), seconds: float = typer.Option(60.0, help="load duration"),
                     grasp: str = typer.Option("antipodal"), as_json: bool = typer.Option(False, "--json")):
    """Fuzz, load with shared request ids (answers checked), peak memory per server, against a local cluster."""
    from anypart.bench.robustness import run
    from anypart.cli.sim import _code_version

    with progress(every=500) as prog:
        task = prog.add_task("fuzzing", total=n_fuzz)
        res = run(n_fuzz, clients, seconds, grasp, progress=lambda i: prog.update(task, completed=i))
    res.update(command="anypart bench robustness --json", code=_code_version())
    print(json.dumps(res) if as_json else json.dumps(res, indent=1))


@app.command("hand")
def bench_hand(frictions: str = typer.Option("0.4,0.6,1.0", help="object frictions to measure"),
               lever: float = typer.Option(0.08, help="the grasp's lever arm from the head's centre of mass, m"),
               as_json: bool = typer.Option(False, "--json")):
    """The torque about its closing axis the simulated Panda hand holds, per object friction (a bar with a heavy head
    on a test rig, lifted 15 cm and held 2 s); the effective torsion radius the grasp-quality model takes."""
    from anypart.bench.hand import run
    from anypart.cli.sim import _code_version

    res = run(tuple(float(f) for f in frictions.split(",") if f.strip()), lever)
    res.update(command=f"anypart bench hand --frictions {frictions} --lever {lever} --json", code=_code_version())
    rows = [(f"{r['friction']:g}", f"{r['held_nm']}", f"{r['slipped_nm']}",
             f"{1000 * r['torsion_radius_m']:.1f}" if r.get("torsion_radius_m") else "-") for r in res["rows"]]
    if as_json:
        print(json.dumps(res))
        return
    t = _table(f"torque held about the closing axis (grip {res['grip_force_n']:g} N, lever {lever} m)",
               ("friction", "held (N m)", "slipped (N m)", "torsion radius (mm)"))
    for row in rows:
        t.add_row(*row)
    Console().print(t)


@app.command("grasp")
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
        from anypart.bench.grasp_sim import OpenLoopConfig, run as run_open_loop

        try:
            cfg = OpenLoopConfig(variant_seed=sim_variant_seed, top_k=sim_top_k,
                                 yaws_deg=tuple(float(y) for y in sim_yaws.split(",") if y.strip()),
                                 types=tuple(t.strip() for t in sim_types.split(",") if t.strip()))
        except ValueError as e:
            raise typer.BadParameter(str(e), param_hint="--sim-yaws") from e
        with progress(every=5) as prog:
            task = prog.add_task("open-loop grasps", total=None)
            res["open_loop"] = run_open_loop(names, cfg, progress=lambda d, n, label: prog.update(
                task, completed=d, total=n, description=f"open-loop: {label}"))
    if as_json:
        print(json.dumps(res))
        return
    t = _table(f"grasp backends ({res['device']}, {res['threads']} threads)",
               ("backend", "median ms", "p95 ms", "grasps/call"))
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


@app.command("vision")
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
                 detector_option: list[str] = typer.Option([], help="KEY=VALUE for every detector backend, as "
                                                                    "`anypart serve --option`"),
                 segmenter_option: list[str] = typer.Option([], help="KEY=VALUE for every segmenter backend "
                                                                     "(lite-regions: prompt_words=part)"),
                 absent: bool = typer.Option(True, help="with --dataset: also ask each sample for absent objects and "
                                                        "parts (false-accept rates)"),
                 repeats: int = typer.Option(3), threads: int = typer.Option(2),
                 out_dir: str = typer.Option("out/bench"), as_json: bool = typer.Option(False, "--json")):
    """The paper's Table II for every detector x segmenter: mIoU single / multi, boxes with IoU < 0.8, times, memory."""
    from anypart.bench import vision
    from anypart.cli.sim import _code_version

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

        from anypart.cli.cluster import parse_options

        d_opts, s_opts = parse_options(detector_option), parse_options(segmenter_option)
        code = _code_version()  # the code this run imported, read before it runs (an edit meanwhile is not it)
        rows = []
        for dn in detector or [default_detector()]:
            for sn in segmenter or [default_segmenter()]:
                d = DETECTOR_BACKENDS.create(dn, threads=threads, **d_opts)
                s = SEGMENTER_BACKENDS.create(sn, threads=threads, **s_opts)
                d.load()
                s.load()
                ours = any(n.startswith("lite") for n in (dn, sn))  # trained here: held-out types reported apart
                r = vision.evaluate(dataset, d, s, held_out_types=HELD_OUT_TYPES if ours else (), absent=absent)
                sha = {role: b.describe().get("weights_sha256", "") for role, b in (("detector", d), ("segmenter", s))}
                rows.append({"detector": dn, "segmenter": sn, "peak_mb": r["peak_rss_mb"], "note": "", **r,
                             **({"options": {"detector": d_opts, "segmenter": s_opts}} if d_opts or s_opts else {}),
                             "weights_sha256": {k: v for k, v in sha.items() if v}})
        results = {"code": code, "dataset": os.path.abspath(dataset)}
    else:
        raise typer.BadParameter("give --arch-only, --dataset DIR or --generate DIR")
    plots = vision.plot(rows, os.path.join(out_dir, "vision"))
    if as_json:
        print(json.dumps({"rows": rows, "architectures": {} if dataset else results, "plots": plots,
                          **({"run": results} if dataset else {})}))
        return
    title = "vision backends" + (" (--arch-only: random weights, accuracy columns meaningless)" if arch_only else "")
    t = Table(title=title)
    for c in ("detector", "segmenter", "mIoU single", "mIoU multi", "IoU<0.8", "det ms", "seg ms", "peak MB",
              "absent obj accepted", "absent part accepted", "note"):
        t.add_column(c)

    def absent_rate(r, which):  # the false-accept share over every group and kind of absent prompt
        a = [(v["rate"] * v["n"], v["n"]) for g in r.get("by_group", {}).values()
             for k, v in g.get("false_accept", {}).items() if k.endswith("type") == (which == "object")]
        n = sum(b for _, b in a)
        return f"{sum(x for x, _ in a) / n:.1%}" if n else ""

    def f(v, fmt):
        return "n/a (random weights)" if (v is None and arch_only) else ("" if v is None else fmt.format(v))

    for r in rows:
        t.add_row(r["detector"], r["segmenter"], f(r["miou_single"], "{:.3f}"), f(r["miou_multi"], "{:.3f}"),
                  f(r["box_iou_lt_0.8"], "{:.3f}"), "" if r["detector_ms"] is None else f"{r['detector_ms']:.0f}",
                  "" if r["segmenter_ms"] is None else f"{r['segmenter_ms']:.0f}",
                  "" if not r["peak_mb"] else f"{r['peak_mb']:.0f}", absent_rate(r, "object"), absent_rate(r, "part"),
                  r["note"][:60])
    Console().print(t)
    console.print("plots: " + ", ".join(plots))


@app.command("instructions")
def bench_instructions(backend: str = typer.Option("rules", help="resolver backend"),
                       as_json: bool = typer.Option(False, "--json", help="last line: one JSON summary"),
                       show_wrong: bool = typer.Option(False, "--wrong", help="list every instruction resolved wrong")):
    """The instruction resolver on the development and held-out instruction sets, by phrasing kind."""
    import time

    from anypart.bench.instructions import SPLITS, evaluate
    from anypart.cli.sim import _code_version

    t0 = time.perf_counter()
    res = {s: evaluate(s, backend) for s in SPLITS}
    out = Console()
    for s, r in res.items():
        t = Table(title=f"{s}: {r['n']} instructions, backend {backend}, "
                        f"{r['ms_per_instruction']['median']:.2f} ms median per instruction")
        for col in ("kind", "n", "correct (first part)", "correct (first part the object has)"):
            t.add_column(col, justify="right" if col != "kind" else "left")
        for k, v in r["by_kind"].items():
            t.add_row(k, str(v["n"]), f"{100 * v['strict']:.1f}%", f"{100 * v['first_present']:.1f}%")
        out.print(t)
        if show_wrong:
            for w in r["wrong"]:
                out.print(f"  {s} {w['kind']}: {w['text']!r} -> {w['got']}")
    if as_json:
        summary = {"backend": backend, "code": _code_version(), "seconds": round(time.perf_counter() - t0, 2),
                   "splits": {s: {k: v for k, v in r.items() if k != "wrong"} | {"wrong": [
                       {"kind": w["kind"], "text": w["text"], "intended": [w["object"], w["part"]], "got": w["got"]}
                       for w in r["wrong"]]} for s, r in res.items()}}
        print(json.dumps(summary))
