from __future__ import annotations

import os


def _share_the_cpus_among_workers() -> None:
    """Under pytest-xdist (`make test` runs two workers) each worker, and every server or engine it starts, runs on
    CPUs of its own: two workers whose torch, BLAS and KD-tree pools each take every CPU would oversubscribe them.
    Set before numpy and torch load (their pools size themselves from this process's CPUs)."""
    worker, count = os.environ.get("PYTEST_XDIST_WORKER", ""), int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    if not worker.startswith("gw") or count < 2 or not hasattr(os, "sched_setaffinity"):
        return
    cpus, i = sorted(os.sched_getaffinity(0)), int(worker[2:]) % count
    # more workers than CPUs: shared in turn (measured slower than two: docs/tests.md)
    os.sched_setaffinity(0, cpus[i::count] if len(cpus) >= count else [cpus[i % len(cpus)]])


_share_the_cpus_among_workers()

import numpy as np  # noqa: E402
import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")


@pytest.fixture(scope="session")
def mug_scene():
    from anypart.synthetic import default_scene

    return default_scene("mug", yaw=0.3)


@pytest.fixture(scope="session")
def cluster(mug_scene):
    """detector, segmenter (colour doubles), grasp (antipodal) and orchestrator, in-process on port 0."""
    from anypart.detector.server import create as det
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints
    from anypart.segmenter.server import create as seg
    from anypart.detector.backends.synthetic import SyntheticDetector
    from anypart.segmenter.backends.synthetic import SyntheticSegmenter
    from tests.helpers import ServerThread, config

    d = ServerThread(*det(config=config(), backend=SyntheticDetector("synthetic")))
    s = ServerThread(*seg(config=config(), backend=SyntheticSegmenter("synthetic")))
    g = ServerThread(*gr("antipodal", config()))
    o = ServerThread(*orch(config(), endpoints=Endpoints(d.address, s.address, g.address)))
    yield {"detector": d, "segmenter": s, "grasp": g, "orchestrator": o}
    for t in (o, d, s, g):
        t.stop()


@pytest.fixture(scope="module")
def lite_cluster():
    """lite detector and segmenter, antipodal grasps, the orchestrator: in-process on port 0 (per module)."""
    from anypart.detector.server import create as det
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints
    from anypart.segmenter.server import create as seg
    from tests.helpers import ServerThread, config

    d = ServerThread(*det("lite", config()))
    s = ServerThread(*seg("lite", config()))
    g = ServerThread(*gr("antipodal", config()))
    o = ServerThread(*orch(config(), endpoints=Endpoints(d.address, s.address, g.address)))
    yield {"detector": d, "segmenter": s, "grasp": g, "orchestrator": o}
    for t in (o, d, s, g):
        t.stop()


@pytest.fixture
def rng():
    return np.random.default_rng(0)


def _wrist_frame(placements: list, then=None) -> dict:
    """Library objects ((name, (x, y) in metres, yaw in radians), ...) placed and settled, seen by the wrist camera
    from the first default view, depth through the sensor model; ``then(world, frame, objects)`` runs before the
    world closes (ground truth from the simulator)."""
    from anypart.robot.depth_sensor import DepthNoise
    from anypart.robot.objects import load_library
    from anypart.robot.panda import PandaKinematics
    from anypart.robot.sim import SimWorld
    from anypart.robot.trials import DEFAULT_VIEWS, view_q

    lib = {o.name: o for o in load_library()}
    w = SimWorld()
    try:
        objs = [w.add_object(lib[name], xy, yaw) for name, xy, yaw in placements]
        w.settle(240)
        w.reset_arm(view_q(PandaKinematics(), w.camera.T_hand_cam, *DEFAULT_VIEWS[0]))
        f = w.capture()
        f["depth"] = DepthNoise().apply(f["depth"], f["K"].fx, f["K"].fy, np.random.default_rng(0))  # the sensor
        if then is not None:
            then(w, f, objs)
        return f
    finally:
        w.close()


@pytest.fixture(scope="module")
def mug_frame():
    """The blue mug seen by the wrist camera from the first default view, depth through the sensor model."""

    def truth(w, f, objs):
        f["gt_handle"] = w.part_mask(f, objs[0], "handle")
        f["gt_mug"] = f["body"] == objs[0].body

    return _wrist_frame([("blue mug", (0.5, 0.0), 0.6)], truth)


def pytest_collection_modifyitems(config, items):
    """The `slow` tests first, then the real-engine deployment test, then the rest (stable within each rank).

    With `-n 2 --dist worksteal --prebuild-images` (make test) the long tests do not end up last on one worker
    while the other sits idle, and the deployment test comes when the images the session started building are
    (nearly) built: it waits for the build, so it should not be a worker's first test.
    """
    def rank(item):
        docker = item.get_closest_marker("docker") is not None
        return 1 if docker else 0 if item.get_closest_marker("slow") else 2

    items.sort(key=rank)


def pytest_addoption(parser):
    parser.addoption("--prebuild-images", action="store_true",
                     help="start the Docker engine and build the deployment test's images when the session starts, "
                          "beside the other tests (make test)")


_SESSION_BUILD = None


def pytest_sessionstart(session):
    """The controller (or the only process) starts the image build; workers inherit $ANYPART_TEST_ENGINE."""
    global _SESSION_BUILD
    if session.config.getoption("--prebuild-images") and not os.environ.get("PYTEST_XDIST_WORKER"):
        from tests import docker_engine

        if docker_engine.why_not() is None:
            _SESSION_BUILD = docker_engine.SessionBuild().start()


def pytest_sessionfinish(session):
    if _SESSION_BUILD is not None and not os.environ.get("PYTEST_XDIST_WORKER"):
        _SESSION_BUILD.finish()


@pytest.fixture(scope="module")
def two_object_frame():
    """A blue mug and a green spatula on the table, seen by the wrist camera through the sensor model."""

    def boxes(w, f, objs):
        f["boxes"] = {}
        for name, obj in zip(("mug", "spatula"), objs):
            rows, cols = np.nonzero(f["body"] == obj.body)
            f["boxes"][name] = (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)

    return _wrist_frame([("blue mug", (0.52, 0.10), 0.6), ("green spatula", (0.50, -0.12), 1.2)], boxes)
