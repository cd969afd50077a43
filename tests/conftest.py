from __future__ import annotations

import os

import numpy as np
import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")


@pytest.fixture(scope="session")
def mug_scene():
    from anypart.grasp.synthetic import default_scene

    return default_scene("mug", yaw=0.3)


@pytest.fixture(scope="session")
def cluster(mug_scene):
    """detector, segmenter (colour doubles), grasp (antipodal) and orchestrator, in-process on port 0."""
    from anypart.detector.server import create as det
    from anypart.grasp.server import create as gr
    from anypart.orchestrator.server import create as orch
    from anypart.orchestrator.stages import Endpoints
    from anypart.segmenter.server import create as seg
    from tests.doubles import ColourDetector, ColourSegmenter
    from tests.helpers import ServerThread, config

    d = ServerThread(*det(config=config(), backend=ColourDetector("colour")))
    s = ServerThread(*seg(config=config(), backend=ColourSegmenter("colour")))
    g = ServerThread(*gr("antipodal", config()))
    o = ServerThread(*orch(config(), endpoints=Endpoints(d.address, s.address, g.address)))
    yield {"detector": d, "segmenter": s, "grasp": g, "orchestrator": o}
    for t in (o, d, s, g):
        t.stop()


@pytest.fixture
def rng():
    return np.random.default_rng(0)
