"""Grasp benchmark: each backend on cgn-pytorch's bundled scenes and on rendered scenes, against the reference.

- bundled scenes (20k-point clouds): the network call itself, ours vs cgn-pytorch's own code (same
  points, same first-level sample), measured in the same run;
- rendered scenes (synthetic 640x480 depth, mug handle / mug body / box, and a pybullet frame): the
  whole stage, ``predict_grasps`` (candidates, on-part filter, collision check, NMS), per backend.
"""
from __future__ import annotations

import time

import numpy as np


def _stats(ts):
    a = np.asarray(ts) * 1000.0
    return float(np.median(a)), float(np.percentile(a, 95))


def _rendered_scenes():
    from anypart.synthetic import default_scene

    scenes = []
    for kind, part, yaw in (("mug", "handle", 0.3), ("mug", "body", -0.6), ("box", "box", 0.4)):
        s = default_scene(kind, yaw=yaw)
        scenes.append((f"synthetic {kind}/{part}", s.depth, s.K, s.mask(part)))
    try:
        from anypart.robot.objects import load_library
        from anypart.robot.sim import SimWorld
        from anypart.robot.trials import DEFAULT_VIEWS, view_q
        from anypart.robot.panda import PandaKinematics

        lib = {o.name: o for o in load_library()}
        w = SimWorld()
        obj = w.add_object(lib["blue mug"], (0.5, 0.0), 0.5)
        w.settle(240)
        w.reset_arm(view_q(PandaKinematics(), w.camera.T_hand_cam, *DEFAULT_VIEWS[0]))  # the trials' first fixed view
        f = w.capture()
        scenes.append(("pybullet mug/handle", f["depth"], f["K"], w.part_mask(f, obj, "handle")))
        w.close()
    except ImportError:
        pass
    return scenes


def ready_backends(names) -> tuple[dict, dict]:
    """Grasp backends by name, loaded and warmed up; and ``{name: {"error": ...}}`` for those without weights."""
    from anypart.grasp.registry import GRASP_BACKENDS

    loaded, missing = {}, {}
    for name in names:
        b = GRASP_BACKENDS.create(name)
        if not b.weights_present():
            missing[name] = {"error": "weights not present"}
            continue
        b.load()
        b.warmup()
        loaded[name] = b
    return loaded, missing


def run(repeats: int = 5, backends: tuple[str, ...] = ("antipodal", "contact-graspnet"), reference: bool = True) -> dict:
    import torch

    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import Mode, predict_grasps, resolve_ranking
    from anypart.options import DEFAULT_TOP_K

    from anypart.serving.threads import ThreadBudget, apply

    apply(ThreadBudget.for_service("grasp"))  # as the grasp server runs: BLAS 1, torch and KD-trees every CPU
    torch.set_flush_denormal(True)
    out: dict = {"backends": {}, "reference": None, "device": "cuda" if torch.cuda.is_available() else "cpu",
                 "threads": torch.get_num_threads(), "scenes": {}}
    scenes = [(n, prepare_scene(d, K), m) for n, d, K, m in _rendered_scenes()]
    loaded, missing = ready_backends(backends)
    out["backends"].update(missing)
    for name, b in loaded.items():
        ts, counts = [], []
        for label, scene, mask in scenes:
            per = []
            for r in range(repeats):
                t = time.perf_counter()
                g = predict_grasps(b, scene, mask, Mode.MASK, top_k=DEFAULT_TOP_K, seed=r, ranking=resolve_ranking(b))
                per.append(time.perf_counter() - t)
                counts.append(len(g))
            ts += per
            out["scenes"].setdefault(label, {})[name] = {"median_ms": _stats(per)[0], "grasps": len(g)}
        med, p95 = _stats(ts)
        out["backends"][name] = {"median_ms": med, "p95_ms": p95, "grasps_per_call": float(np.mean(counts))}
    # the network alone on the bundled scenes, ours vs the reference, same points
    from anypart.bench.reference_cgn import package_dir

    pkg = package_dir()
    if pkg is not None and "contact-graspnet" in backends:
        from anypart.grasp.backends.contact_graspnet.model import (FoldedContactGraspNet, farthest_point_sample,
                                                                   load_checkpoint)

        ours = load_checkpoint(pkg / "checkpoints" / "current.pth")
        served = FoldedContactGraspNet(ours)
        clouds = [torch.from_numpy(np.load(p, allow_pickle=True)["arr_0"][0]).float()
                  for p in sorted((pkg / "scenes").glob("*.npz"))]
        times: dict[str, list[float]] = {"module": [], "served": []}
        for _ in range(repeats):  # interleaved, so both see the same machine
            for pts in clouds:
                for key, net in (("module", ours), ("served", served)):
                    t = time.perf_counter()
                    idx0 = farthest_point_sample(pts, 2048)
                    with torch.inference_mode():
                        net(pts, idx0)
                    times[key].append(time.perf_counter() - t)
        med, p95 = _stats(times["served"])
        out["backends"]["contact-graspnet (network as served: folded, bundled scenes)"] = {
            "median_ms": med, "p95_ms": p95, "grasps_per_call": 2048.0}
        mmed, mp95 = _stats(times["module"])
        out["backends"]["contact-graspnet (network module, unfolded, bundled scenes)"] = {
            "median_ms": mmed, "p95_ms": mp95, "grasps_per_call": 2048.0}
        if reference:
            try:
                from anypart.bench.reference_cgn import load_reference, ref_fps, run_reference

                ref = load_reference()
                t_ref = []
                for pts in clouds:
                    for _ in range(max(1, repeats // 2)):
                        t = time.perf_counter()
                        run_reference(ref, pts, ref_fps(pts, ratio=2048 / len(pts)))
                        t_ref.append(time.perf_counter() - t)
                rmed, rp95 = _stats(t_ref)
                out["reference"] = {"median_ms": rmed, "p95_ms": rp95, "what": "cgn_pytorch 0.4.3 CGN.forward + FPS"}
                out["ratio_reference_over_ours"] = rmed / med  # the served network
            except ImportError as e:
                out["reference"] = {"error": f"reference not runnable: {e} (pip install torch-geometric==2.4.0)"}
    import resource

    out["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # this process: every backend
    return out
