"""cgn-pytorch's own network, runnable here: the torch-cluster ops it imports, supplied in plain torch.

cgn_pytorch 0.4.3 takes fps / radius / knn from torch-cluster (through torch-geometric), which needs
pyg-lib and does not install on these machines. These functions have torch-cluster's semantics
(greedy FPS from index 0 instead of a random start; the first ``max_num_neighbors`` points by index
within r; exact kNN), vectorised so that timing the reference is fair (the radius query on a KD-tree since
release 3: the reference's forward runs about 2.7x faster than with the brute-force distance matrix before, 6.9 s
-> 2.6 s a bundled scene on one core, so reference timings and ratios in docs/benchmarks.md, all measured before,
are not comparable with later ones). Used by the equivalence test
and ``anypart bench grasp``; needs ``pip install torch-geometric==2.4.0`` (the dev extra).
"""
from __future__ import annotations

import importlib.util
import pathlib
import sys
import types

import numpy as np
import torch


def package_dir() -> pathlib.Path | None:
    spec = importlib.util.find_spec("cgn_pytorch")
    return pathlib.Path(spec.origin).parent if spec is not None and spec.origin else None


def ref_fps(pos, batch=None, ratio=0.5, random_start=False):
    n = int(np.ceil(ratio * pos.shape[0] - 1e-9))
    idx = torch.empty(n, dtype=torch.long)
    dist = torch.full((pos.shape[0],), float("inf"), dtype=pos.dtype)
    j = 0
    for i in range(n):
        idx[i] = j
        dist = torch.minimum(dist, ((pos - pos[j]) ** 2).sum(1))
        j = int(torch.argmax(dist))
    return idx


def ref_radius(x, y, r, batch_x=None, batch_y=None, max_num_neighbors=32, num_workers=1):
    """(row: index into y, col: index into x) for the first max_num_neighbors x within r of each y (a KD-tree in
    float64: the same pairs as a brute-force distance matrix, without its 20k-column passes)."""
    from scipy.spatial import cKDTree

    found = cKDTree(x.detach().double().numpy()).query_ball_point(y.detach().double().numpy(), float(r),
                                                                  return_sorted=True)
    kept = [f[:max_num_neighbors] for f in found]  # by index, as torch-cluster keeps them
    rows = np.repeat(np.arange(len(kept)), [len(f) for f in kept])
    cols = np.fromiter((c for f in kept for c in f), dtype=np.int64, count=len(rows))
    return torch.from_numpy(rows.astype(np.int64)), torch.from_numpy(cols)


def ref_knn(x, y, k, batch_x=None, batch_y=None, num_workers=1, **kw):
    d2 = torch.cdist(y.double(), x.double())
    j = torch.topk(d2, k, dim=1, largest=False).indices
    return torch.stack([torch.arange(y.shape[0]).repeat_interleave(k), j.flatten()])


def _stub_visualisation_imports() -> None:
    """cgn_pytorch imports meshcat and trimesh for visualisation only; they are not needed to run the net."""
    for name in ("meshcat", "meshcat.geometry", "trimesh", "trimesh.transformations"):
        top = name.split(".")[0]
        if top in sys.modules or importlib.util.find_spec(top) is None:
            sys.modules.setdefault(name, types.ModuleType(name))
    if isinstance(sys.modules.get("trimesh"), types.ModuleType):
        sys.modules["trimesh"].transformations = sys.modules["trimesh.transformations"]
    if importlib.util.find_spec("importlib_resources") is None:
        import importlib.resources as ir

        sys.modules.setdefault("importlib_resources", ir)


def knn_module():
    """The module whose ``knn`` PyG's knn_interpolate calls (its name is shadowed by the function)."""
    import torch_geometric.nn  # noqa: F401

    return sys.modules["torch_geometric.nn.unpool.knn_interpolate"]


def load_reference():
    """cgn_pytorch's ``CGN`` with the trained checkpoint, on the CPU, in eval mode."""
    _stub_visualisation_imports()
    import cgn_pytorch.pointnet2 as pn2
    from cgn_pytorch.contact_graspnet import CGN
    from cgn_pytorch.util.config_utils import load_config

    pn2.fps, pn2.radius = ref_fps, ref_radius
    knn_module().knn = ref_knn
    model = CGN(load_config(), torch.device("cpu"))
    ck = torch.load(package_dir() / "checkpoints" / "current.pth", map_location="cpu", weights_only=True)
    model.load_state_dict(ck["state_dict"])
    return model.eval()


def run_reference(model, pts: torch.Tensor, idx0: torch.Tensor):
    with torch.inference_mode():
        return model(pts[:, 3:], pcd_poses=pts, batch=torch.zeros(len(pts), dtype=torch.long), idxs=idx0,
                     gripper_depth=0.1034, gripper_width=0.08)
