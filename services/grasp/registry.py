"""Grasp backends by name. Heavy imports (torch) happen only when a backend is created."""
from __future__ import annotations

from anypart.backend import Registry

GRASP_BACKENDS = Registry("grasp")
GRASP_BACKENDS.register("antipodal", "anypart.grasp.backends.antipodal:AntipodalBackend", "analytic",
                        "analytic antipodal planner; no weights, CPU")
GRASP_BACKENDS.register("anygrasp", "anypart.grasp.backends.anygrasp:AnyGraspBackend", "anygrasp-sdk",
                        "AnyGrasp SDK (licensed) with the paper's mask post-filter")


def default_backend() -> str:
    """The grasp backend a server runs when none is named."""
    return "antipodal"
